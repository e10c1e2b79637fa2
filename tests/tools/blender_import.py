# Imports a GLB or BVH into an empty Blender scene and writes its armature's bones as JSON:
# {"bones": {name: [x, y, z]}} with each bone's head in world coordinates, converted back to
# the file's Y-up axes (Blender is Z-up: file (x, y, z) = Blender (x, z, -y)).
# Usage: blender -b --factory-startup --python blender_import.py -- FILE OUT.json
import builtins
import json
import sys

import bpy
import numpy

# Debian's Blender 3.4 glTF add-on still uses numpy.bool, which numpy 1.24 removed
if not hasattr(numpy, "bool"):
    numpy.bool = bool
# and its BVH add-on opens files with mode "rU", which Python 3.11 removed
_open = builtins.open
builtins.open = lambda file, mode="r", *a, **k: _open(file, mode.replace("U", ""), *a, **k)

path, out = sys.argv[sys.argv.index("--") + 1:][:2]
bpy.ops.wm.read_factory_settings(use_empty=True)
if path.lower().endswith((".glb", ".gltf")):
    bpy.ops.import_scene.gltf(filepath=path)
else:
    bpy.ops.import_anim.bvh(filepath=path)
armatures = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
bones = {}
for arm in armatures:
    for b in arm.data.bones:
        h = arm.matrix_world @ b.head_local
        bones[b.name] = [h.x, h.z, -h.y]
meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
with open(out, "w") as f:
    json.dump({"armatures": len(armatures), "meshes": len(meshes), "bones": bones}, f)
