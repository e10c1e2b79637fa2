#!/usr/bin/env python3
"""Along-bone offsets of extracted joints: how far, as a fraction of its extracted bone, each
joint lies short of (+) or past (-) its true place along that bone.

Reads the per-joint CSV of `supple eval --joints-csv` (run with --no-bone-offsets, on shapes of
the training seed): for every joint matched to the truth whose parent is matched too, with the
extracted joint p, its extracted parent q and the true joint t, the fraction
(t - p).(p - q) / |p - q|^2. A left joint is pooled with its right image.

Prints, per joint, the median fraction, the share of shapes whose fraction has the median's
sign, and how many shapes gave one; then the C++ table of `measured_bone_offsets`
(src/skeleton/bone_offsets.cpp) for the joints named.
Usage: python3 scripts/bone_offsets.py CSV [JOINT...]"""
import csv, os, statistics, sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(__file__))
from vectors import dot, sub  # noqa: E402


def pooled(name):
    """A joint's name with its side taken off (left_ear1 and right_ear1 both give ear1)."""
    for side in ("left_", "right_"):
        if side in name:
            return name.replace(side, "")
    return name


def extracted(row):
    """The extracted joint matched to a row's true joint: its position plus the error."""
    return [float(row[k]) + float(row[d]) for k, d in zip("xyz", ("dx", "dy", "dz"))]


def main(path, named):
    shapes = defaultdict(dict)
    for row in csv.DictReader(open(path)):
        shapes[row["mesh"]][row["joint"]] = row
    fractions, names = defaultdict(list), defaultdict(set)
    for joints in shapes.values():
        for name, row in joints.items():
            parent = joints.get(row["parent"])
            if row["error"] == "" or parent is None or parent["error"] == "":
                continue
            truth, p = [float(row[k]) for k in "xyz"], extracted(row)
            bone = sub(p, extracted(parent))
            length2 = dot(bone, bone)
            if length2 > 1e-12:
                fractions[pooled(name)].append(dot(sub(truth, p), bone) / length2)
                names[pooled(name)].add(name)
    medians = {}
    for name, values in fractions.items():
        median = statistics.median(values)
        medians[name] = median
        same = sum(1 for v in values if (v > 0) == (median > 0)) / len(values)
        print(f"{name:14s} median {median:+.4f}  same sign {100 * same:4.0f} %  shapes {len(values)}")
    if named:
        print("table:")
        for name in named:
            for joint in sorted(names[name]):
                print(f'      {{"{joint}", {medians[name]:.4f}}},')


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
