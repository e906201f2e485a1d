# Imports a glTF file into an empty Blender scene and prints its armatures' bones as JSON, in
# glTF's axes (Blender's importer turns Y-up into Z-up; this turns it back):
#   blender -b --factory-startup --python blender_bones.py -- FILE.glb
#   -> a line "BONES [{"name": N, "parent": P or null, "head": [x, y, z]}, ...]"
import json
import sys

import bpy
import numpy

# Debian 12's Blender 3.4 glTF importer still says numpy.bool, which Debian's NumPy 1.24 no longer
# has (its mesh import stops on smooth shading): give the alias back.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

path = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
bones = []
for obj in bpy.context.scene.objects:
    if obj.type != "ARMATURE":
        continue
    for b in obj.data.bones:
        h = obj.matrix_world @ b.head_local
        bones.append({"name": b.name, "parent": b.parent.name if b.parent else None, "head": [h.x, h.z, -h.y]})
print("BONES " + json.dumps(bones))
