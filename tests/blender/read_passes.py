# Loads EXRs in Blender as MultiLayer images and writes every pass of each as Blender's
# compositor sees it: an Image node, each enabled output socket into a File Output node
# (multilayer EXR, float), one compositing run per file. The manifest says, per file, which
# socket went to which output layer and the socket's type; blender_read_check compares.
# Usage: blender -b --factory-startup -P read_passes.py -- MANIFEST.json OUT_DIR IN.exr...
import json
import os
import sys

import bpy

argv = sys.argv[sys.argv.index("--") + 1:]
manifest_path, out_dir, inputs = argv[0], argv[1], argv[2:]
scene = bpy.context.scene
scene.use_nodes = True
# Compositing only: without a Render Layers node nothing of the 3D scene is rendered.
scene.render.use_compositing = True
tree = scene.node_tree
manifest = []
for index, source in enumerate(inputs):
    for node in list(tree.nodes):
        tree.nodes.remove(node)
    image = bpy.data.images.load(source)
    reader = tree.nodes.new("CompositorNodeImage")
    reader.image = image
    writer = tree.nodes.new("CompositorNodeOutputFile")
    stem = "%02d-%s" % (index, os.path.splitext(os.path.basename(source))[0])
    writer.base_path = os.path.join(out_dir, stem + "-blender-")
    writer.format.file_format = "OPEN_EXR_MULTILAYER"
    writer.format.color_depth = "32"
    writer.format.exr_codec = "ZIP"
    writer.layer_slots.clear()
    sockets = []
    for s, socket in enumerate(reader.outputs):
        if not socket.enabled:
            continue
        slot = "s%03d" % s
        writer.layer_slots.new(slot)
        tree.links.new(socket, writer.inputs[slot])
        sockets.append({"socket": socket.name, "type": socket.type, "layer": slot})
    scene.frame_current = 1
    bpy.ops.render.render(write_still=False)
    manifest.append({"source": source, "imageType": image.type, "sockets": sockets,
                     "output": writer.base_path + "0001.exr"})
    bpy.data.images.remove(image)
with open(manifest_path, "w") as f:
    json.dump(manifest, f, indent=1)
print("read_passes: %d files" % len(manifest))
