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
# (skeleton/anatomical_sides.h) the rest: body 98.6 and quadruped 98.3 here; for the hand the
# percent of hands told the hand they are, from the palm: 100 here). The CDJ bounds sit 18-20 %
# above what the shipped models measured on these sets with the default extraction (body 2.27
# with the 41500-step model and the chain choice's bend prior, partner bones and six candidates
# per channel (2.27 before them; 2.26 with the 34000-step one, 2.36 with the 26000-step one),
# hand 3.10 with the 25-joint one of 18000 steps and fingertip labels at the fingertips' centres
# (3.21 before those rules; the hand of 14000 steps on the labels before: 3.57), 3.26 with the
# one of 10000 steps and the metacarpal row (skeleton/metacarpal_row.h; 3.76 with the step-5000
# one before the row; the 21-joint hand of 24000 steps: 3.78 on that layout's labels),
# quadruped 1.41 with the 38-joint model of 18000 steps (1.59 with the one of 12000 steps before
# those rules); the 20000-step body model: 2.50; before the collars were parted
# from the neck and each other: body 2.58; before limb joints were centred in their cross-sections: 2.64, 3.87, 1.71; before
# the chosen joints were refined on their maps: 2.72, 3.94, 1.82), so a broken model, parser,
# loader or coordinate mapping fails.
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
body 16 2.7 85
hand 16 3.7 85
quadruped 16 1.7 90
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
