#!/usr/bin/env python3
"""The hand's metacarpal-row prior (src/skeleton/metacarpal_row.h), measured on hands that
`supple generate --category hand` wrote (.json skeletons): where the four metacarpal bases lie
given the wrist W and the four knuckles k_f (index1 .. pinky1). With u = mean(k) - W (along the
palm) and v = k_pinky - k_index (across it), the bases' centre c is W + along * u + across * v
plus an offset out of the palm; each base is c + spread * (k_f - mean(k)). Prints the three
means (least squares per hand, then the mean over hands) and their standard deviations.
Usage: python3 scripts/metacarpal_row.py DIR"""
import json, os, statistics, sys

sys.path.insert(0, os.path.dirname(__file__))
from vectors import cross, dot, sub  # noqa: E402

FINGERS = ("index", "middle", "ring", "pinky")


def mean(points):
    return [sum(p[i] for p in points) / len(points) for i in range(3)]


def solve3(columns, y):
    """x with sum_i x_i columns[i] = y (Cramer's rule)."""
    a, b, c = columns
    det = dot(a, cross(b, c))
    return [dot(y, cross(b, c)) / det, dot(a, cross(y, c)) / det, dot(a, cross(b, y)) / det]


def main(folder):
    along, across, spread = [], [], []
    for f in sorted(x for x in os.listdir(folder) if x.endswith(".json")):
        joints = {j["name"]: j["pos"] for j in json.load(open(os.path.join(folder, f)))["joints"]}
        wrist = joints["wrist"]
        knuckles = [joints[name + "1"] for name in FINGERS]
        bases = [joints[name + "0"] for name in FINGERS]
        kbar, centre = mean(knuckles), mean(bases)
        u, v = sub(kbar, wrist), sub(knuckles[3], knuckles[0])
        a, b, _ = solve3((u, v, cross(u, v)), sub(centre, wrist))
        along.append(a)
        across.append(b)
        rel_k = [sub(k, kbar) for k in knuckles]
        rel_b = [sub(p, centre) for p in bases]
        spread.append(sum(dot(p, k) for p, k in zip(rel_b, rel_k)) / sum(dot(k, k) for k in rel_k))
    print(f"// {len(along)} hands of {folder}")
    for name, values in (("along", along), ("across", across), ("spread", spread)):
        print(f"{name} = {statistics.mean(values):.4f}  (sd {statistics.pstdev(values):.4f})")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
