#!/usr/bin/env bash
# Rigged-asset exports checked by the tools users import them with: `supple skin` binds the
# bundled example's skeleton; the Khronos glTF validator must report no errors, and headless
# Blender must import the GLB and the BVH with one bone per joint at the joint positions
# (within 1e-4 of the skeleton's radius). Bad input: one-line error, non-zero exit, no output.
set -u
supple=$1
root=$2
tools=$3  # directory holding node_modules/gltf-validator
source "$(dirname "$0")/check.sh"
here="$root/tests/tools"
mesh="$root/examples/base_character.obj"
skel="$root/examples/base_character.skeleton.json"

"$supple" skin "$mesh" --skeleton "$skel" --glb "$tmp/a.glb" --bvh "$tmp/a.bvh" --rig "$tmp/a.txt" --render "$tmp/a.png" > "$tmp/log" 2>&1
check "skin exits 0" test $? -eq 0
for f in a.glb a.bvh a.txt a.png; do check "skin writes $f" test -s "$tmp/$f"; done
vertices=$(sed -n 's/.* bound to \([0-9]*\) vertices.*/\1/p' "$tmp/log")
check "rig has one skin line per vertex" test "$(grep -c '^skin ' "$tmp/a.txt")" -eq "${vertices:-0}"

NODE_PATH="$tools/node_modules" node "$here/validate_gltf.js" "$tmp/a.glb" > "$tmp/validator" 2>&1
check "glTF validator: no errors" test $? -eq 0
cat "$tmp/validator"

for f in glb bvh; do
  blender -b --factory-startup --python "$here/blender_import.py" -- "$tmp/a.$f" "$tmp/$f.json" > "$tmp/blender-$f.log" 2>&1
  check "blender imports the $f" test -s "$tmp/$f.json"
  python3 "$here/compare_bones.py" "$skel" "$tmp/$f.json" 1e-4
  check "blender's $f bones match the joints" test $? -eq 0
done

# bad input
"$supple" skin "$mesh" --skeleton "$skel" > /dev/null 2> "$tmp/stderr"
check "skin without outputs fails" test $? -ne 0
printf '{"joints": [{"name": "a", "parent": 3, "pos": [0, 0, 0]}]}' > "$tmp/bad.json"
"$supple" skin "$mesh" --skeleton "$tmp/bad.json" --glb "$tmp/bad.glb" > /dev/null 2> "$tmp/stderr"
check "bad skeleton fails" test $? -ne 0
check "bad skeleton named" grep -q "bad.json" "$tmp/stderr"
check "bad skeleton: one line" test "$(wc -l < "$tmp/stderr")" -eq 1
check "bad skeleton writes nothing" test ! -e "$tmp/bad.glb"

finish
