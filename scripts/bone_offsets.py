#!/usr/bin/env python3
"""Offsets of extracted joints from their true places, as fractions of their extracted bones:
how far each joint lies short of (+) or past (-) its true place along its bone, and how far
its true place lies further from (+) or nearer to (-) its mirror partner across the bone.

Reads the per-joint CSV of `supple eval --joints-csv` (run with --no-bone-offsets
--no-chain-fractions, on shapes of the training seed): for every joint matched to the truth whose
parent is matched too, with the extracted joint p, its extracted parent q and the true joint t,
along = (t - p).(p - q) / |p - q|^2; where its mirror partner m (left <-> right) is matched as
well, apart = (t - p).u / |p - q|, u the unit part of p - m across the bone. A left joint is
pooled with its right image.

Prints, per joint, the median of each, the share of shapes whose value has the median's sign,
and how many shapes gave one; then the C++ table of `measured_bone_offsets`
(src/skeleton/bone_offsets.cpp) for the joints named: JOINT for both parts, JOINT:along or
JOINT:apart for one.
Usage: python3 scripts/bone_offsets.py CSV [JOINT[:along|:apart]...]"""
import csv, os, statistics, sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(__file__))
from bone_lengths import mirrored  # noqa: E402
from vectors import dot, sub, unit  # noqa: E402


def pooled(name):
    """A joint's name with its side taken off (left_ear1 and right_ear1 both give ear1)."""
    for side in ("left_", "right_"):
        if side in name:
            return name.replace(side, "")
    return name


def extracted(row):
    """The extracted joint matched to a row's true joint: its position plus the error."""
    return [float(row[k]) + float(row[d]) for k, d in zip("xyz", ("dx", "dy", "dz"))]


def matched(row):
    return row is not None and row["error"] != ""


def summary(kind, name, values):
    median = statistics.median(values)
    same = sum(1 for v in values if (v > 0) == (median > 0)) / len(values)
    print(f"{name:14s} {kind:5s} median {median:+.4f}  same sign {100 * same:4.0f} %  shapes {len(values)}")
    return median


def main(path, named):
    shapes = defaultdict(dict)
    for row in csv.DictReader(open(path)):
        shapes[row["mesh"]][row["joint"]] = row
    along, apart, names = defaultdict(list), defaultdict(list), defaultdict(set)
    for joints in shapes.values():
        for name, row in joints.items():
            parent = joints.get(row["parent"])
            if not matched(row) or not matched(parent):
                continue
            truth, p = [float(row[k]) for k in "xyz"], extracted(row)
            bone = sub(p, extracted(parent))
            length2 = dot(bone, bone)
            if length2 <= 1e-12:
                continue
            along[pooled(name)].append(dot(sub(truth, p), bone) / length2)
            names[pooled(name)].add(name)
            partner = joints.get(mirrored(name))
            if mirrored(name) != name and matched(partner):
                away = sub(p, extracted(partner))
                u = unit(sub(away, [dot(away, bone) / length2 * b for b in bone]))
                if u is not None:
                    apart[pooled(name)].append(dot(sub(truth, p), u) / length2 ** 0.5)
    medians = {}
    for name in along:
        medians[name] = (summary("along", name, along[name]),
                         summary("apart", name, apart[name]) if apart[name] else 0.0)
    if named:
        print("table:")
        for spec in named:
            name, _, part = spec.partition(":")
            a, b = medians[name]
            a, b = (a, 0.0) if part == "along" else (0.0, b) if part == "apart" else (a, b)
            for joint in sorted(names[name]):
                print(f'      {{"{joint}", {a:.4f}, {b:.4f}}},')


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
