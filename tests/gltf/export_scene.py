# Blender 3.4: builds a small shot (a textured floor, a cube under a rotated parent, a metal
# ball, point, spot and sun lights, a 16:9 camera), exports it as glTF (binary) and writes
# what Blender itself says of it, in glTF's Y-up world, as a JSON "truth" file that
# gltf_blender_test compares passforge's reading against.
# Run: blender -b --factory-startup -P export_scene.py -- TEXTURE OUT.glb TRUTH.json
import json
import math
import sys

import bpy
from mathutils import Matrix, Vector

texture, out_path, truth_path = sys.argv[sys.argv.index("--") + 1:][:3]
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene


def principled(name, color, metallic=0.0, roughness=0.5):
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    bsdf = mat.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = color
    bsdf.inputs["Metallic"].default_value = metallic
    bsdf.inputs["Roughness"].default_value = roughness
    return mat, bsdf


bpy.ops.mesh.primitive_plane_add(size=4, location=(0, 0, 0))
floor = bpy.context.object
floor.name = "floor"
wood, bsdf = principled("wood", (1, 1, 1, 1))
tex = wood.node_tree.nodes.new("ShaderNodeTexImage")
tex.image = bpy.data.images.load(texture)
wood.node_tree.links.new(tex.outputs["Color"], bsdf.inputs["Base Color"])
floor.data.materials.append(wood)

bpy.ops.object.empty_add(location=(0, 0, 0.5))
parent = bpy.context.object
parent.name = "turntable"
parent.rotation_euler = (0, 0, math.radians(45))
bpy.ops.mesh.primitive_cube_add(size=1, location=(1, 0, 0))
cube = bpy.context.object
cube.name = "cube"
cube.parent = parent
cube.data.materials.append(principled("red", (0.8, 0.1, 0.05, 1))[0])

bpy.ops.mesh.primitive_uv_sphere_add(radius=0.4, location=(-0.8, -0.5, 0.4))
ball = bpy.context.object
ball.name = "ball"
ball.data.materials.append(principled("gold", (1.0, 0.7, 0.3, 1), metallic=1.0, roughness=0.3)[0])
bpy.ops.object.shade_smooth()

bpy.ops.object.light_add(type='POINT', location=(2, -2, 3))
bpy.context.object.name = "key"
bpy.context.object.data.energy = 1000
bpy.ops.object.light_add(type='SPOT', location=(-2, -2, 3))
spot = bpy.context.object
spot.name = "spot"
spot.data.energy = 500
spot.data.spot_size = math.radians(60)
spot.data.spot_blend = 0.2
spot.rotation_euler = (math.radians(35), 0, math.radians(-45))
bpy.ops.object.light_add(type='SUN', location=(0, 0, 5))
bpy.context.object.name = "sun"
bpy.context.object.rotation_euler = (math.radians(20), 0, 0)
bpy.ops.object.camera_add(location=(0, -5, 3))
cam = bpy.context.object
cam.name = "shotcam"
cam.rotation_euler = (math.radians(60), 0, 0)
cam.data.lens = 35
scene.camera = cam
scene.render.resolution_x = 320
scene.render.resolution_y = 180
bpy.context.view_layer.update()

bpy.ops.export_scene.gltf(filepath=out_path, export_format='GLB', export_cameras=True,
                          export_lights=True)

# Blender is Z-up; glTF Y-up: (x, y, z) -> (x, z, -y).
to_y_up = Matrix(((1, 0, 0, 0), (0, 0, 1, 0), (0, -1, 0, 0), (0, 0, 0, 1)))


def point(v):
    return list(to_y_up @ v.to_4d())[:3]


def direction(obj):  # lights and cameras look down their local -Z
    d = obj.matrix_world.to_3x3() @ Vector((0, 0, -1))
    return list((to_y_up.to_3x3() @ d).normalized())


def corners(obj):
    return [point(obj.matrix_world @ v.co) for v in obj.data.vertices]


truth = {
    "camera": {"position": point(cam.matrix_world.translation), "forward": direction(cam),
               "up": list((to_y_up.to_3x3() @ (cam.matrix_world.to_3x3() @ Vector((0, 1, 0))))
                          .normalized()),
               "yfov_degrees": math.degrees(2 * math.atan(
                   math.tan(cam.data.angle_x / 2) * scene.render.resolution_y /
                   scene.render.resolution_x)),
               "aspect": scene.render.resolution_x / scene.render.resolution_y},
    "lights": {o.name: {"type": o.data.type, "position": point(o.matrix_world.translation),
                        "direction": direction(o)}
               for o in scene.objects if o.type == 'LIGHT'},
    "spot_size_degrees": math.degrees(spot.data.spot_size),
    "vertices": {o.name: corners(o) for o in scene.objects if o.type == 'MESH'},
    "materials": {"red": [0.8, 0.1, 0.05], "gold": [1.0, 0.7, 0.3]},
}
with open(truth_path, "w") as f:
    json.dump(truth, f, indent=1)
