# Blender 3.4 Cycles side of bench/ao_vs_cycles.sh: the issue-14 occlusion scene (Cornell
# box + bunny + 1M-triangle bumpy ball) rendered on the CPU with the AO pass written to a
# multilayer float EXR.
#
# Run: blender -b --factory-startup --python-exit-code 1 -P ao_vs_cycles_blender.py -- \
#        CORNELL.obj BUNNY.obj BUMPY.obj OUT.exr SPP SEED WIDTH HEIGHT THREADS AO_DISTANCE
#
# What is matched to passforge's mib_amb_occlusion (spread 1, max_distance 0):
# - Cycles' AO pass (kernel/integrator/shade_surface.h, integrate_surface_ao) traces one
#   cosine-weighted ray about the shading normal per camera sample and writes the path
#   throughput (1 at a camera hit of an opaque surface) when nothing is hit within the
#   world's AO distance (world.light_settings.distance): a binary, cosine-weighted
#   unoccluded fraction. passforge's spread 1.0 is the same cosine hemisphere about N, and
#   max_distance 0 makes any hit occlude fully; an AO distance longer than the scene's
#   bounding-box diagonal (checked below) makes Cycles' "within the distance" the same as
#   "at any distance".
# - 0 bounces, no denoising, no adaptive sampling: the AO pass is the raw mean of the
#   per-sample AO rays. The white world and white diffuse material do not enter the AO
#   pass; they keep the combined pass sane.
# - Pixel filter: a 1-pixel box, like passforge's film (every camera sample weighs
#   1/samples in its own pixel), so edges average the same coverage.
# - Camera: passforge's (0, 1, 3.9) looking at (0, 1, 0), Y up, vertical fov 40, through
#   the OBJ importer's axis change (OBJ/passforge (x, y, z) -> Blender (x, -z, y)).
import math
import sys
import time

import bmesh
import bpy
from mathutils import Matrix, Vector

T_START = time.time()
argv = sys.argv[sys.argv.index("--") + 1:]
if len(argv) != 10:
    raise SystemExit("usage: ... -- CORNELL BUNNY BUMPY OUT.exr SPP SEED W H THREADS AO_DISTANCE")
cornell, bunny, bumpy, out = argv[0:4]
spp, seed, width, height, threads = (int(v) for v in argv[4:9])
ao_distance = float(argv[9])


def to_blender(p):
    """A passforge/OBJ point (Y up) in Blender's frame (Z up), as the importer maps it."""
    return Vector((p[0], -p[2], p[1]))


scene = bpy.context.scene
for obj in list(bpy.data.objects):  # the factory cube, light and camera
    bpy.data.objects.remove(obj, do_unlink=True)

material = bpy.data.materials.new("ao_white")
material.use_nodes = True
nodes = material.node_tree.nodes
nodes.clear()
diffuse = nodes.new("ShaderNodeBsdfDiffuse")
diffuse.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
output = nodes.new("ShaderNodeOutputMaterial")
material.node_tree.links.new(diffuse.outputs["BSDF"], output.inputs["Surface"])


def remove_duplicate_faces(mesh):
    """Deletes faces that repeat another face's vertices; returns how many.

    CornellBox-Original.obj lists the short box's right face and the tall box's front face
    twice (its "Bottom Face" lines reuse the relative indices -12..-9). Cycles skips only the
    shading primitive itself on AO rays, so the coincident copy occludes every ray and the
    face renders black; passforge starts its probes off the surface along Ng, past the
    copy. One copy is the geometry the file means, in both renderers."""
    bm = bmesh.new()
    bm.from_mesh(mesh)
    seen, duplicates = set(), []
    for face in bm.faces:
        key = tuple(sorted(v.index for v in face.verts))
        if key in seen:
            duplicates.append(face)
        seen.add(key)
    bmesh.ops.delete(bm, geom=duplicates, context="FACES_ONLY")
    bm.to_mesh(mesh)
    bm.free()
    return len(duplicates)


def import_obj(path, scale, translate, dedupe=False):
    before = set(bpy.data.objects)
    bpy.ops.wm.obj_import(filepath=path, forward_axis="NEGATIVE_Z", up_axis="Y")
    new = [o for o in bpy.data.objects if o not in before]
    if not new:
        raise SystemExit("ao_vs_cycles: importing %s created no object" % path)
    placement = Matrix.Translation(to_blender(translate)) @ Matrix.Scale(scale, 4)
    for obj in new:
        # World placement after the importer's own axis change (baked or in matrix_world).
        obj.matrix_world = placement @ obj.matrix_world
        if obj.type == "MESH":
            if dedupe:
                print("AO_VS_CYCLES %s: removed %d duplicate faces" %
                      (obj.name, remove_duplicate_faces(obj.data)))
            if not obj.material_slots:
                obj.data.materials.append(material)
            for slot in obj.material_slots:
                slot.material = material
    return new


t_import = time.time()
imported = []
imported += import_obj(cornell, 1.0, (0.0, 0.0, 0.0), dedupe=True)
imported += import_obj(bunny, 4.0, (-0.45, 0.28, 0.45))
imported += import_obj(bumpy, 0.35, (0.33, 0.98, 0.3))
t_import = time.time() - t_import
bpy.context.view_layer.update()

# The AO distance must exceed every possible hit distance: the scene's bounding diagonal.
corners = [o.matrix_world @ Vector(c) for o in imported if o.type == "MESH" for c in o.bound_box]
lo = Vector([min(c[i] for c in corners) for i in range(3)])
hi = Vector([max(c[i] for c in corners) for i in range(3)])
diagonal = (hi - lo).length
if ao_distance <= diagonal:
    raise SystemExit("ao_vs_cycles: AO distance %g <= scene diagonal %g" % (ao_distance, diagonal))
meshes = [o.data for o in imported if o.type == "MESH"]
for mesh in meshes:
    mesh.calc_loop_triangles()
triangles = sum(len(mesh.loop_triangles) for mesh in meshes)

camera_data = bpy.data.cameras.new("camera")
camera_data.sensor_fit = "VERTICAL"
camera_data.angle_y = math.radians(40.0)
camera = bpy.data.objects.new("camera", camera_data)
scene.collection.objects.link(camera)
camera.location = to_blender((0.0, 1.0, 3.9))
# Blender cameras look down local -Z with +Y up; +90 degrees about X looks along +Y
# (passforge's -Z, towards the target) with +Z (passforge's +Y) up.
camera.rotation_euler = (math.radians(90.0), 0.0, 0.0)
scene.camera = camera

world = bpy.data.worlds.new("white")
world.use_nodes = True
background = world.node_tree.nodes["Background"]
background.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
background.inputs["Strength"].default_value = 1.0
world.light_settings.distance = ao_distance
scene.world = world

render = scene.render
render.engine = "CYCLES"
render.resolution_x, render.resolution_y = width, height
render.resolution_percentage = 100
render.threads_mode = "FIXED"
render.threads = threads
render.film_transparent = False
render.use_compositing = False
render.use_sequencer = False
cycles = scene.cycles
cycles.device = "CPU"
cycles.samples = spp
cycles.seed = seed
cycles.use_animated_seed = False
cycles.use_adaptive_sampling = False
cycles.use_denoising = False
cycles.max_bounces = 0
cycles.diffuse_bounces = cycles.glossy_bounces = cycles.transmission_bounces = 0
cycles.volume_bounces = cycles.transparent_max_bounces = 0
cycles.pixel_filter_type = "BOX"
cycles.filter_width = 1.0
scene.view_layers[0].use_pass_ambient_occlusion = True

settings = render.image_settings
settings.file_format = "OPEN_EXR_MULTILAYER"
settings.color_depth = "32"
settings.exr_codec = "ZIP"
render.use_file_extension = False
render.filepath = out

t_render = time.time()
bpy.ops.render.render(write_still=True)
t_render = time.time() - t_render
print("AO_VS_CYCLES import_s=%.3f render_s=%.3f triangles=%d diagonal=%.3f angle_y_deg=%.3f "
      "script_s=%.3f" % (t_import, t_render, triangles, diagonal,
                         math.degrees(camera_data.angle_y), time.time() - T_START))
