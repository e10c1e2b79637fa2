#!/usr/bin/env python3
"""Where a leaf joint's label lies in the reach of its bone: per leaf named, the fraction
(t - p).u / r, with t the leaf, p its parent, u the unit bone p -> t and r the farthest reach
along u of the surface beyond it, over the shapes `supple generate` wrote (mesh .ply + skeleton
.json pairs). r is taken over the mesh vertices v whose nearest bone of the skeleton is the
leaf's and that lie within the cone (v - p).u >= CONE |v - p| (0.5 unless given), as
`place_leaves_by_reach` (src/skeleton/collapsed_tips.h) takes it. A left joint is pooled with its
right image.

Prints, per leaf, the median fraction, its standard deviation and how many shapes gave one; then
the C++ table of `measured_leaf_reaches`.
Usage: python3 scripts/leaf_reach.py DIR JOINT... [--cone C]"""
import json, os, statistics, sys

sys.path.insert(0, os.path.dirname(__file__))
from bone_lengths import vertices  # noqa: E402
from bone_offsets import pooled  # noqa: E402
from vectors import dot, sub, unit  # noqa: E402


def segment_distance2(v, a, b):
    ab, av = sub(b, a), sub(v, a)
    t = max(0.0, min(1.0, dot(av, ab) / dot(ab, ab))) if dot(ab, ab) > 0 else 0.0
    d = [x - t * y for x, y in zip(av, ab)]
    return dot(d, d)


def main(folder, named, cone):
    fractions, names = {}, {}
    for f in sorted(x for x in os.listdir(folder) if x.endswith(".json")):
        joints = json.load(open(os.path.join(folder, f)))["joints"]
        verts = vertices(os.path.join(folder, f[:-5] + ".ply"))
        bones = [(k, joints[j["parent"]]["pos"], j["pos"]) for k, j in enumerate(joints) if j["parent"] >= 0]
        for k, j in enumerate(joints):
            if pooled(j["name"]) not in named or j["parent"] < 0:
                continue
            p = joints[j["parent"]]["pos"]
            u = unit(sub(j["pos"], p))
            if u is None:
                continue
            reach = None
            for v in verts:
                d = sub(v, p)
                along = dot(d, u)
                if along < cone * dot(d, d) ** 0.5 or (reach is not None and along <= reach):
                    continue
                if min(bones, key=lambda b: segment_distance2(v, b[1], b[2]))[0] == k:
                    reach = along
            if reach:
                fractions.setdefault(pooled(j["name"]), []).append(dot(sub(j["pos"], p), u) / reach)
                names.setdefault(pooled(j["name"]), set()).add(j["name"])
    for name in named:
        values = fractions.get(name, [])
        if values:
            print(f"{name:14s} median {statistics.median(values):.4f}  spread {statistics.pstdev(values):.4f}  shapes {len(values)}")
    print("table:")
    for name in named:
        for joint in sorted(names.get(name, ())):
            print(f'      {{"{joint}", {statistics.median(fractions[name]):.4f}}},')


if __name__ == "__main__":
    args = sys.argv[1:]
    cone = 0.5
    if "--cone" in args:
        i = args.index("--cone")
        cone = float(args[i + 1])
        del args[i:i + 2]
    if len(args) < 2:
        sys.exit(__doc__)
    main(args[0], args[1:], cone)
