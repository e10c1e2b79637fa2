#!/usr/bin/env bash
# End-to-end checks of the supple CLI: outputs of `convert`, and one-line errors with a non-zero
# exit and no output for bad input.
set -u
supple=$1
root=$2
source "$(dirname "$0")/check.sh"

# convert writes the four outputs
"$supple" convert "$root/examples/base_character.obj" -o "$tmp/out" --size 64 > "$tmp/log" 2>&1
check "convert exits 0" test $? -eq 0
for f in profile.npy profile.png points.ply transform.json; do check "convert writes $f" test -s "$tmp/out/$f"; done
check "npy shape" grep -aq "'shape': (3, 64, 64)" "$tmp/out/profile.npy"
check "npy size" test "$(stat -c %s "$tmp/out/profile.npy")" -eq $((128 + 3 * 64 * 64 * 4))
check "png magic" bash -c "head -c 8 '$tmp/out/profile.png' | od -An -c | grep -q 'P   N   G'"
check "transform has lambda" grep -q '"lambda"' "$tmp/out/transform.json"
check "no temporaries" bash -c "! ls '$tmp/out' | grep -q tmp"

# the same input gives byte-identical outputs, for any thread count
"$supple" --threads 1 convert "$root/examples/base_character.obj" -o "$tmp/one" --size 64 > /dev/null
"$supple" --threads 2 convert "$root/examples/base_character.obj" -o "$tmp/two" --size 64 > /dev/null
for f in profile.npy points.ply transform.json; do check "deterministic $f" cmp -s "$tmp/one/$f" "$tmp/two/$f"; done

# bad input: non-zero exit, one line naming the file and the problem, nothing written
bad() {  # bad NAME FILE EXPECTED-FRAGMENT [CONVERT-OPTIONS...]
  local name=$1 file=$2 fragment=$3
  shift 3
  "$supple" convert "$file" -o "$tmp/bad_$name" "$@" > "$tmp/stdout" 2> "$tmp/stderr"
  local rc=$?
  check "$name: non-zero exit" test $rc -ne 0
  check "$name: one line" test "$(wc -l < "$tmp/stderr")" -eq 1
  check "$name: names the file" grep -qF "$file" "$tmp/stderr"
  check "$name: says why ($fragment)" grep -qi "$fragment" "$tmp/stderr"
  check "$name: writes nothing" test ! -e "$tmp/bad_$name"
}
printf '' > "$tmp/empty.obj"
printf 'v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n' > "$tmp/nan.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n' > "$tmp/range.obj"
printf 'v 0 0 0\nv 1 0 0\n' > "$tmp/nofaces.obj"
head -c 300 /dev/urandom > "$tmp/garbage.stl"
bad missing "$tmp/missing.obj" "no such file"
bad empty "$tmp/empty.obj" "empty"
bad nan "$tmp/nan.obj" "non-finite"
bad range "$tmp/range.obj" "refers to vertex 7 of 3"
bad nofaces "$tmp/nofaces.obj" "no triangle faces"
bad garbage "$tmp/garbage.stl" "$tmp/garbage.stl"
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 30000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n0123456789' > "$tmp/declared.ply"
bad declared "$tmp/declared.ply" "truncated"
bad limit "$root/examples/base_character.obj" "more than 100 vertices" --max-vertices 100

# an unwritable output directory
"$supple" convert "$root/examples/base_character.obj" -o /proc/supple-cannot-write --size 16 > /dev/null 2> "$tmp/stderr"
check "unwritable output: non-zero exit" test $? -ne 0
check "unwritable output: names it" grep -q "/proc/supple-cannot-write" "$tmp/stderr"

# bench and coverage run
"$supple" bench convert --json --repeat 1 --realdata /nonexistent --reference-budget 1e6 > "$tmp/bench" 2>&1
check "bench exits 0" test $? -eq 0
check "bench json lines" test "$(grep -c '"fast_ms"' "$tmp/bench")" -eq 16
"$supple" coverage "$root/examples/base_character.obj" --size 32 --json > "$tmp/cov" 2>&1
check "coverage rows" test "$(grep -c '"total"' "$tmp/cov")" -eq 3

# generate: deterministic by seed, one mesh and one skeleton per shape, a contact sheet
if [ -f "$root/../shared/makehuman/base.obj" ]; then
  for run in a b; do
    "$supple" generate --category hand --count 3 --seed 7 -o "$tmp/gen_$run" --makehuman "$root/../shared/makehuman" --sheet "$tmp/sheet_$run.png" -q
    check "generate exits 0 ($run)" test $? -eq 0
  done
  check "generate writes meshes" test "$(ls "$tmp/gen_a" | grep -c '\.ply$')" -eq 3
  check "generate writes skeletons" grep -q '"category": "hand"' "$tmp/gen_a/hand_000002.json"
  check "generate is deterministic" diff -r "$tmp/gen_a" "$tmp/gen_b"
  check "generate writes a sheet" test -s "$tmp/sheet_a.png"
  "$supple" generate --category dragon --count 1 -o "$tmp/gen_bad" 2> "$tmp/stderr"
  check "unknown category fails" test $? -ne 0
  check "unknown category named" grep -q "dragon" "$tmp/stderr"
fi

# the share options reach the generator (a carried tail changes the animal) and are range-checked
"$supple" generate --category quadruped --count 1 --seed 7 -o "$tmp/q_plain" -q
"$supple" generate --category quadruped --count 1 --seed 7 -o "$tmp/q_tail" --tail-carriage-share 1 -q
check "a share changes the shapes" bash -c "! cmp -s '$tmp/q_plain/quadruped_000000.ply' '$tmp/q_tail/quadruped_000000.ply'"
"$supple" generate --category quadruped --count 1 --seed 7 -o "$tmp/q_bad" --stocky-share 1.5 -q 2> "$tmp/stderr"
check "a share out of range fails" test $? -ne 0
check "the share out of range is named" grep -q "stocky-share" "$tmp/stderr"
check "nothing written for a bad share" test ! -e "$tmp/q_bad"

# extract: end to end with (barely) trained models; clear errors without them
if "$supple" train --help > /dev/null 2>&1 && [ -f "$root/../shared/makehuman/base.obj" ]; then
  for m in locnet filter mounter joints; do
    "$supple" train --category hand --module $m --steps 2 --batch 2 --validate-every 2 --validation-shapes 2 -q \
      --makehuman "$root/../shared/makehuman" -o "$tmp/models/hand" > /dev/null 2>&1
  done
  "$supple" train --category hand --module eraser --steps 2 --batch 2 --validate-every 2 --validation-shapes 2 -q \
    -o "$tmp/models/eraser" > /dev/null 2>&1
  "$supple" extract "$root/examples/base_character.obj" --category hand --models "$tmp/models" -o "$tmp/skel.json" \
    --rig "$tmp/skel.txt" --glb "$tmp/skel.glb" --bvh "$tmp/skel.bvh" --png "$tmp/pics" --render "$tmp/render.png" > /dev/null 2>&1
  check "extract exits 0" test $? -eq 0
  for f in skel.glb skel.bvh pics/profile.png pics/heatmaps.png pics/skeleton.png render.png; do
    check "extract writes $f" test -s "$tmp/$f"
  done
  check "extract writes joints" grep -q '"joints"' "$tmp/skel.json"
  check "extract writes timing" grep -q '"embed"' "$tmp/skel.json"
  check "extract writes a RigNet root" grep -q '^root ' "$tmp/skel.txt"
  # batch: a directory with one broken file; the others complete, the failure is named, exit 1
  mkdir -p "$tmp/batch"
  cp "$root/examples/base_character.obj" "$tmp/batch/a.obj"
  cp "$root/examples/base_character.obj" "$tmp/batch/b.obj"
  echo "not a mesh" > "$tmp/batch/c.obj"
  "$supple" extract "$tmp/batch" --category hand --models "$tmp/models" -o "$tmp/batchout" --also bvh,render --jobs 2 -q \
    > "$tmp/batchlog" 2> "$tmp/batcherr"
  check "batch with a bad file exits non-zero" test $? -ne 0
  for f in a.json b.json a.bvh b.png; do check "batch writes $f" test -s "$tmp/batchout/$f"; done
  check "batch skips the bad file" test ! -e "$tmp/batchout/c.json"
  check "batch names the bad file" grep -q "c.obj" "$tmp/batcherr"
  check "batch summary" grep -q "2 of 3 meshes" "$tmp/batchlog"
  printf 'a.obj\n# a comment\nb.obj\n' > "$tmp/batch/list.txt"
  "$supple" extract --manifest "$tmp/batch/list.txt" --shard 1/2 --category hand --models "$tmp/models" -o "$tmp/shard" -q > /dev/null 2>&1
  check "shard exits 0" test $? -eq 0
  check "shard 1/2 takes the second half" bash -c "test -s '$tmp/shard/b.json' && test ! -e '$tmp/shard/a.json'"
  "$supple" extract --manifest "$tmp/batch/list.txt" --shard 2/2 --category hand --models "$tmp/models" -o "$tmp/shard" -q 2> "$tmp/stderr"
  check "bad shard fails" test $? -ne 0
  check "bad shard explained" grep -q "shard" "$tmp/stderr"
  # the same input and models give the same skeleton, for any thread count
  "$supple" --threads 1 extract "$root/examples/base_character.obj" --category hand --models "$tmp/models" -o "$tmp/t1.json" --bvh "$tmp/t1.bvh" > /dev/null
  "$supple" --threads 2 extract "$root/examples/base_character.obj" --category hand --models "$tmp/models" -o "$tmp/t2.json" --bvh "$tmp/t2.bvh" > /dev/null
  check "extract deterministic (joints)" bash -c "diff <(grep -v '\"load\"\|\"convert\"\|\"embed\"' '$tmp/t1.json') <(grep -v '\"load\"\|\"convert\"\|\"embed\"' '$tmp/t2.json')"
  check "extract deterministic (bvh)" cmp -s "$tmp/t1.bvh" "$tmp/t2.bvh"
  # the views turned about the long axis: other angles give another skeleton, none or
  # --single-pass run, an angle out of range is refused
  "$supple" extract "$root/examples/base_character.obj" --category hand --models "$tmp/models" -o "$tmp/turns.json" --long-axis-turns 8,-8 > /dev/null
  check "extract --long-axis-turns 8,-8 gives another skeleton" bash -c "! diff -q <(grep -v '\"load\"\|\"convert\"\|\"embed\"' '$tmp/t1.json') <(grep -v '\"load\"\|\"convert\"\|\"embed\"' '$tmp/turns.json') > /dev/null"
  "$supple" extract "$root/examples/base_character.obj" --category hand --models "$tmp/models" -o "$tmp/noturns.json" --long-axis-turns > /dev/null
  check "extract without turned views exits 0" test $? -eq 0
  "$supple" extract "$root/examples/base_character.obj" --category hand --models "$tmp/models" -o "$tmp/single.json" --single-pass > /dev/null
  check "extract --single-pass exits 0" test $? -eq 0
  "$supple" extract "$root/examples/base_character.obj" --category hand --models "$tmp/models" -o "$tmp/none.json" --long-axis-turns 400 2> "$tmp/stderr"
  check "extract refuses a turn out of range" test $? -ne 0
  check "the refusal names the option" grep -q -- "--long-axis-turns" "$tmp/stderr"
  # eval: a tiny run on generated hands with ground truth
  "$supple" generate --category hand --count 2 --seed 99 -o "$tmp/evaldata" --makehuman "$root/../shared/makehuman" -q
  "$supple" eval --category hand --data "$tmp/evaldata" --models "$tmp/models" --json --csv "$tmp/eval.csv" \
    --joints-csv "$tmp/eval_joints.csv" > "$tmp/eval.json" 2>/dev/null
  check "eval exits 0" test $? -eq 0
  check "eval summary" grep -q '"cdj_mean"' "$tmp/eval.json"
  check "eval per-mesh csv" test "$(wc -l < "$tmp/eval.csv")" -eq 3
  check "eval per-joint csv: a header and 25 rows per hand" test "$(wc -l < "$tmp/eval_joints.csv")" -eq 51
  check "eval: each hand is told left or right against its truth" grep -q '"sides_meshes":2' "$tmp/eval.json"
  # the recurrent branch assembly runs too
  "$supple" extract "$root/examples/base_character.obj" --category hand --method branches --models "$tmp/models" -o "$tmp/branches.json" > /dev/null 2>&1
  check "extract --method branches exits 0" test $? -eq 0
  check "extract --method branches writes joints" grep -q '"joints"' "$tmp/branches.json"
  # the Cartesian baseline (ablations): trained and extracted on P_xyz; a branch method that mixes
  # P_xyz modules with a SUPPLE eraser is refused, naming the file, and writes nothing
  for m in joints locnet filter mounter; do
    "$supple" train --category hand --module $m --profile cartesian --steps 2 --batch 2 --validate-every 2 --validation-shapes 2 -q \
      --splayed-share 0.25 --makehuman "$root/../shared/makehuman" -o "$tmp/xyz/hand" > /dev/null 2>&1
  done
  check "train --profile cartesian records it" grep -q '"profile": "cartesian"' "$tmp/xyz/hand/joints.json"
  check "train records its shares" grep -q '"splayed_share": 0.25' "$tmp/xyz/hand/joints.json"
  "$supple" extract "$root/examples/base_character.obj" --category hand --models "$tmp/xyz" -o "$tmp/xyz.json" --png "$tmp/xyzpics" > /dev/null 2>&1
  check "extract with a P_xyz model exits 0" test $? -eq 0
  check "extract with a P_xyz model writes joints" grep -q '"joints"' "$tmp/xyz.json"
  check "extract with a P_xyz model draws it" test -s "$tmp/xyzpics/skeleton.png"
  cp -r "$tmp/models/eraser" "$tmp/xyz/eraser"
  "$supple" extract "$root/examples/base_character.obj" --category hand --method branches --models "$tmp/xyz" -o "$tmp/mixed.json" 2> "$tmp/stderr"
  check "branch method on mixed images fails" test $? -ne 0
  check "mixed images: the file is named" grep -q "locnet.json" "$tmp/stderr"
  check "mixed images: nothing written" test ! -e "$tmp/mixed.json"
  "$supple" extract "$root/examples/base_character.obj" --category hand --method guess --models "$tmp/models" -o "$tmp/none.json" 2> "$tmp/stderr"
  check "unknown method fails" test $? -ne 0
  check "unknown method explained" grep -q "joints or branches" "$tmp/stderr"
  "$supple" extract "$root/examples/base_character.obj" --category body --models "$tmp/models" -o "$tmp/none.json" 2> "$tmp/stderr"
  check "missing model fails" test $? -ne 0
  check "missing model named" grep -q "joints.safetensors" "$tmp/stderr"
  check "missing model writes nothing" test ! -e "$tmp/none.json"
  "$supple" extract "$root/examples/base_character.obj" --category body --method branches --models "$tmp/models" -o "$tmp/none.json" 2> "$tmp/stderr"
  check "missing branch model named" grep -q "locnet.safetensors" "$tmp/stderr"
  # a corrupt weight file: one line naming it, nothing written
  mkdir -p "$tmp/badmodels/hand"
  cp "$tmp/models/hand/joints.json" "$tmp/badmodels/hand/"
  head -c 5000 "$tmp/models/hand/joints.safetensors" > "$tmp/badmodels/hand/joints.safetensors"
  "$supple" extract "$root/examples/base_character.obj" --category hand --models "$tmp/badmodels" -o "$tmp/none.json" 2> "$tmp/stderr"
  check "truncated model fails" test $? -ne 0
  check "truncated model named" grep -q "joints.safetensors: weight file" "$tmp/stderr"
  check "truncated model writes nothing" test ! -e "$tmp/none.json"
  # a model whose record maps other joints than the layout's (trained for another layout)
  cp "$tmp/models/hand/joints.safetensors" "$tmp/badmodels/hand/"
  sed 's/"thumb1"/"thumb0"/' "$tmp/models/hand/joints.json" > "$tmp/badmodels/hand/joints.json"
  check "the record names the joints" grep -q '"thumb1"' "$tmp/models/hand/joints.json"
  "$supple" extract "$root/examples/base_character.obj" --category hand --models "$tmp/badmodels" -o "$tmp/none.json" 2> "$tmp/stderr"
  check "model of another layout fails" test $? -ne 0
  check "model of another layout named" grep -q "joints.json: model maps other joints" "$tmp/stderr"
  check "model of another layout writes nothing" test ! -e "$tmp/none.json"
fi

finish
