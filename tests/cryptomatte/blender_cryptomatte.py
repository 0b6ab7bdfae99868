# Blender 3.4 background script: a passforge EXR through Blender's own Cryptomatte node.
# Loads the EXR as a MultiLayer image; for each case builds a fresh compositor tree
# Image -> Cryptomatte (source Image, the given layer, matte_id = the given names) ->
# Composite, renders it and writes the matte as a float EXR. One Blender start serves every
# case (each start costs seconds); no node survives from one case to the next.
# Usage: blender -b --factory-startup --python blender_cryptomatte.py -- IN.exr WxH \
#            LAYER NAMES OUT.exr [LAYER NAMES OUT.exr]...
import sys

import bpy

argv = sys.argv[sys.argv.index("--") + 1:]
exr, resolution, cases = argv[0], argv[1], argv[2:]
if not cases or len(cases) % 3:
    raise SystemExit("usage: ... -- IN.exr WxH LAYER NAMES OUT.exr [LAYER NAMES OUT.exr]...")
width, height = (int(v) for v in resolution.split("x"))

image = bpy.data.images.load(exr)
try:
    image.update()  # reads the file; a MULTILAYER image has no single buffer, hence the error
except RuntimeError:
    pass
if image.type != "MULTILAYER":
    raise SystemExit(f"{exr}: Blender reads it as {image.type}, not MULTILAYER")

scene = bpy.context.scene
for obj in list(scene.objects):  # nothing to render but the compositor
    bpy.data.objects.remove(obj)
scene.render.engine = "BLENDER_WORKBENCH"
scene.render.resolution_x = width  # a MULTILAYER image's size is (0, 0)
scene.render.resolution_y = height
scene.render.resolution_percentage = 100
scene.render.image_settings.file_format = "OPEN_EXR"
scene.render.image_settings.color_depth = "32"
scene.render.image_settings.exr_codec = "ZIP"
scene.render.image_settings.color_mode = "RGB"
scene.view_settings.view_transform = "Standard"
scene.view_settings.look = "None"
scene.render.dither_intensity = 0.0
scene.use_nodes = True
tree = scene.node_tree

for layer, names, out in zip(cases[0::3], cases[1::3], cases[2::3]):
    for node in list(tree.nodes):
        tree.nodes.remove(node)
    source = tree.nodes.new("CompositorNodeImage")
    source.image = image
    crypto = tree.nodes.new("CompositorNodeCryptomatteV2")
    crypto.source = "IMAGE"
    crypto.image = image
    try:
        crypto.layer_name = layer
    except TypeError as e:  # the message lists the layers Blender found in the metadata
        raise SystemExit(f"layer {layer!r} not offered by the Cryptomatte node: {e}")
    crypto.matte_id = names
    composite = tree.nodes.new("CompositorNodeComposite")
    print("image node outputs:", [o.name for o in source.outputs], flush=True)
    tree.links.new(source.outputs[0], crypto.inputs["Image"])
    tree.links.new(crypto.outputs["Matte"], composite.inputs["Image"])
    print("cryptomatte layer:", crypto.layer_name, "matte_id:", crypto.matte_id, flush=True)
    scene.render.filepath = out
    bpy.ops.render.render(write_still=True)
    print("wrote", out, flush=True)
