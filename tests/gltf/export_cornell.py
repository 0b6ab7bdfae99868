# Blender 3.4: imports the shared Cornell box OBJ and exports it as glTF (binary), the way an
# artist would hand it on. Run: blender -b --factory-startup -P export_cornell.py -- OBJ OUT.glb
import sys

import bpy

obj_path, out_path = sys.argv[sys.argv.index("--") + 1:][:2]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.wm.obj_import(filepath=obj_path, forward_axis='NEGATIVE_Z', up_axis='Y')
bpy.ops.export_scene.gltf(filepath=out_path, export_format='GLB')
