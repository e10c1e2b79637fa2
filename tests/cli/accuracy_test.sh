#!/usr/bin/env bash
# End-to-end accuracy of the shipped models: generate held-out shapes (run seed 4242, disjoint
# from the training run seed 1 and the validation seed 0x56414c) with holes and a random rigid
# transform, extract with the default method, and require the mean CDJ (% of the bounding
# radius) to stay under a per-category bound, with no failure; then every bundled example
# extracts with its category's full layout.
# Usage: accuracy_test.sh SUPPLE_BINARY SOURCE_DIR
supple=$1
root=$2
source "$(dirname "$0")/check.sh"

# category, shapes, CDJ bound, bound on the percent of left/right joints named on their true side
# (the networks alone name about half of them right, the skeleton's own up and forward
# (skeleton/anatomical_sides.h) the rest: body 96.5 and quadruped 99.4 here; for the hand the
# percent of hands told the hand they are, from the palm: 100 here). The CDJ bounds sit 20-25 %
# above what the shipped models measured on these sets with the default extraction: body 1.84
# (58000 steps and the zoom module's views of the wrists, 30000 steps; 1.83 with its step 20000,
# 1.92 without them; 2.03
# without the chain fractions, offsets apart and leaf reach too, 2.02 at 52000, 1.97 at 41500), hand 2.90 (25 joints, 18000 steps, fingers kept apart in the view
# combination; 2.96 without), quadruped 1.25 (38 joints, 18000 steps, the tail ends at their
# cap's centre, the bone offsets, the ears' chain fractions and the ear tips' tip reach; 1.28
# with the tail ends one leaf distance short and no tip reach, 1.29 without the chain fractions
# and the offsets apart, 1.31 without the offsets, 1.32 without them and the tail ends),
# with the bend leads of limb centring (skeleton/limb_centring.h; body 2.01 without them) and the
# views turned about the long axis (ExtractOptions::long_axis_turns; 2.27, 3.10 and 1.41 without
# them; before the chain choice's bend prior, partner bones and six candidates: 2.27,
# 3.21, 1.59 with the quadruped of 12000 steps; before limb joints were centred in their
# cross-sections: 2.64, 3.87, 1.71 with older models), so a broken model, parser, loader or
# coordinate mapping fails.
while read -r category count bound sides; do
  data="$tmp/$category"
  "$supple" generate --category "$category" --count "$count" --seed 4242 -o "$data" \
    --augment holes=0.05,rigid --makehuman "$root/../shared/makehuman" -q
  "$supple" eval --category "$category" --data "$data" --models "$root/models" --json \
    > "$tmp/$category.json" 2> "$tmp/$category.err"
  check "$category eval exits 0" test $? -eq 0
  summary=$(tail -n 1 "$tmp/$category.json")
  echo "$category: $summary"
  check "$category no failures" python3 -c 'import json,sys; sys.exit(json.loads(sys.argv[1])["failures"] != 0)' "$summary"
  check "$category mean CDJ <= $bound" python3 -c 'import json,sys; sys.exit(not json.loads(sys.argv[1])["cdj_mean"] <= float(sys.argv[2]))' "$summary" "$bound"
  [ "$sides" = - ] || check "$category sides named right >= $sides %" python3 -c \
    'import json,sys; s=json.loads(sys.argv[1]); sys.exit(not (s["sides_meshes"] == s["meshes"] and s["sides_mean"] >= float(sys.argv[2])))' "$summary" "$sides"
done <<'EOF'
body 16 2.2 85
hand 16 3.5 85
quadruped 16 1.5 90
EOF

# every bundled example (examples/README.md) runs out of the box with its category's shipped
# model and gets the category's full layout (and a hand is told left or right)
while read -r example category joints hand; do
  "$supple" extract "$root/examples/$example.obj" --category "$category" --models "$root/models" \
    -o "$tmp/$example.json" > /dev/null 2> "$tmp/$example.err"
  check "example $example extracts" test $? -eq 0
  check "example $example has $joints joints" test "$(grep -c '"parent"' "$tmp/$example.json")" -eq "$joints"
  [ "$hand" = - ] || check "example $example is a $hand hand" grep -q "\"hand\": \"$hand\"" "$tmp/$example.json"
done <<'EOF'
base_character body 24 -
hand_left hand 25 left
wolf quadruped 38 -
EOF
# the left hand mirrored (x -> -x) is a right hand
awk '$1 == "v" { $2 = -$2 } { print }' "$root/examples/hand_left.obj" > "$tmp/hand_mirrored.obj"
"$supple" extract "$tmp/hand_mirrored.obj" --category hand --models "$root/models" -o "$tmp/hand_mirrored.json" > /dev/null 2>&1
check "the mirrored left hand is a right hand" grep -q '"hand": "right"' "$tmp/hand_mirrored.json"
finish
