# Compares the bones Blender imported (blender_import.py's JSON) with a skeleton JSON: same
# count, same names, heads within `tol` times the skeleton's radius (largest joint distance from
# the joints' mean). Usage: python3 compare_bones.py SKELETON.json BONES.json [tol]
import json
import math
import sys

skeleton = json.load(open(sys.argv[1]))["joints"]
bones = json.load(open(sys.argv[2]))["bones"]
tol = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-4
mean = [sum(j["pos"][a] for j in skeleton) / len(skeleton) for a in range(3)]
radius = max(math.dist(j["pos"], mean) for j in skeleton)
worst = 0.0
ok = len(bones) == len(skeleton)
for j in skeleton:
    if j["name"] not in bones:
        print(f"missing bone {j['name']}")
        ok = False
        continue
    worst = max(worst, math.dist(j["pos"], bones[j["name"]]) / radius)
print(f"{len(bones)} bones for {len(skeleton)} joints, worst head error {worst:.2e} of the radius")
sys.exit(0 if ok and worst <= tol else 1)
