#!/usr/bin/env python3
"""Where a leaf joint's label lies in the reach of its bone: per leaf named, the fraction
(t - p).u / r, with t the leaf, p its parent, u the unit bone p -> t and r the farthest reach
along u of the surface beyond it, over the shapes `supple generate` wrote (mesh .ply + skeleton
.json pairs). r is taken over the mesh vertices v whose nearest bone of the skeleton is the
leaf's and that lie within the cone (v - p).u >= CONE |v - p| (0.5 unless given), as
`place_leaves_by_reach` (src/skeleton/collapsed_tips.h) takes it. A left joint is pooled with its
right image.

JOINT@BASE names a chain end by its tip reach instead, as `place_at_tip_reach` takes it: with b
the joint BASE above it and u the unit b -> t, the tip v is the vertex of farthest (v - b).u
among those in the cone whose nearest bone is one of the chain's (below b down to t), and the
fraction is (t - b).w / |v - b|, w the unit b -> v.

Prints, per joint named, the median fraction, its standard deviation and how many shapes gave
one; then the C++ tables of `measured_leaf_reaches` and `measured_tip_reaches`.
Usage: python3 scripts/leaf_reach.py DIR JOINT[@BASE]... [--cone C]"""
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


def chain_below(joints, k, base):
    """The joints from k up to, not including, the one named `base`; None when it is no ancestor."""
    chain = []
    while k >= 0 and joints[k]["name"] != base:
        chain.append(k)
        k = joints[k]["parent"]
    return chain if k >= 0 and chain else None


def fraction(joints, bones, verts, k, base, cone):
    """The fraction of joint k's reach (from its parent) or tip reach (from `base`); None without one.
    `bones`: (joint index, parent position, position) of every joint with a parent."""
    chain = [k] if base is None else chain_below(joints, k, base)
    if chain is None:
        return None
    b = joints[joints[chain[-1]]["parent"]]["pos"]
    t = joints[k]["pos"]
    u = unit(sub(t, b))
    if u is None:
        return None
    reach, tip = None, None
    for v in verts:
        d = sub(v, b)
        along = dot(d, u)
        if along < cone * dot(d, d) ** 0.5 or (reach is not None and along <= reach):
            continue
        if min(bones, key=lambda e: segment_distance2(v, e[1], e[2]))[0] in chain:
            reach, tip = along, v
    if not reach:
        return None
    if base is None:
        return dot(sub(t, b), u) / reach
    w = sub(tip, b)
    return dot(sub(t, b), w) / dot(w, w)


def main(folder, named, cone):
    fractions, names = {}, {}
    specs = [spec.partition("@") for spec in named]
    for f in sorted(x for x in os.listdir(folder) if x.endswith(".json")):
        joints = json.load(open(os.path.join(folder, f)))["joints"]
        verts = vertices(os.path.join(folder, f[:-5] + ".ply"))
        bones = [(i, joints[j["parent"]]["pos"], j["pos"]) for i, j in enumerate(joints) if j["parent"] >= 0]
        for k, j in enumerate(joints):
            for name, at, base in specs:
                if pooled(j["name"]) != name or j["parent"] < 0:
                    continue
                side_base = (j["name"].replace(name, base) if at else None)
                value = fraction(joints, bones, verts, k, side_base, cone)
                if value is not None:
                    spec = name + at + base
                    fractions.setdefault(spec, []).append(value)
                    names.setdefault(spec, set()).add((j["name"], side_base))
    for name, at, base in specs:
        values = fractions.get(name + at + base, [])
        if values:
            print(f"{name + at + base:14s} median {statistics.median(values):.4f}  spread {statistics.pstdev(values):.4f}  shapes {len(values)}")
    for table, tip in (("measured_leaf_reaches", False), ("measured_tip_reaches", True)):
        rows = [(spec, joint, base) for spec in fractions if ("@" in spec) == tip for joint, base in sorted(names[spec])]
        if rows:
            print(f"{table}:")
        for spec, joint, base in rows:
            median = statistics.median(fractions[spec])
            print(f'      {{"{joint}", "{base}", {median:.4f}}},' if tip else f'      {{"{joint}", {median:.4f}}},')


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
