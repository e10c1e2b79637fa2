#!/usr/bin/env python3
"""Bone-length priors of a category: per joint, the median and the standard deviation of the
distance to its parent (a left joint pooled with its right image), in canonical units (the shape's bounding radius about its vertex mean
is 1), over shapes that `supple generate` wrote (mesh .ply + skeleton .json pairs); and of the
distance between the two joints of each mirror pair that shares its parent (collars, hips); and
per joint the least cosine between its bone and its parent's bone (how far a chain bends there).
Prints the three C++ tables of src/category/bone_lengths.cpp (bone_lengths, pair_separations,
bend_limits), then, per joint with one child, where it lies between its parent and its child: the
median and the standard deviation of (joint - parent).(child - parent) / |child - parent|^2, the
fractions of measured_chain_fractions (src/skeleton/chain_fractions.cpp).
Usage: python3 scripts/bone_lengths.py DIR"""
import json, math, os, statistics, struct, sys

sys.path.insert(0, os.path.dirname(__file__))
from vectors import dot, sub  # noqa: E402


def vertices(ply):
    data = open(ply, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode()
    assert "binary_little_endian" in header, ply + ": expected the binary PLY supple writes"
    count = int(next(l for l in header.split("\n") if l.startswith("element vertex")).split()[-1])
    return [struct.unpack_from("<3f", data, end + 12 * i) for i in range(count)]


def mirrored(name):
    """The joint's mirror image's name (its own when it has none)."""
    for a, b in (("left", "right"), ("right", "left")):
        if a in name:
            return name.replace(a, b, 1)
    return name


def both_sides(samples, names, k):
    """The samples of joint k pooled with those of its mirror image (its own when it has none)."""
    m = mirrored(names[k])
    return samples.get(k, []) + (samples.get(names.index(m), []) if m != names[k] else [])


def main(folder):
    lengths, separations, bends, fractions = {}, {}, {}, {}
    names = None
    for f in sorted(x for x in os.listdir(folder) if x.endswith(".json")):
        joints = json.load(open(os.path.join(folder, f)))["joints"]
        names = [j["name"] for j in joints]
        v = vertices(os.path.join(folder, f[:-5] + ".ply"))
        c = [sum(p[i] for p in v) / len(v) for i in range(3)]
        radius = max(math.dist(p, c) for p in v)
        for k, j in enumerate(joints):
            if j["parent"] >= 0:
                d = math.dist(j["pos"], joints[j["parent"]]["pos"]) / radius
                lengths.setdefault(k, []).append(d)
        for k, j in enumerate(joints):
            p = j["parent"]
            if p >= 0 and joints[p]["parent"] >= 0:
                a = [x - y for x, y in zip(joints[p]["pos"], joints[joints[p]["parent"]]["pos"])]
                b = [x - y for x, y in zip(j["pos"], joints[p]["pos"])]
                norms = math.hypot(*a) * math.hypot(*b)
                if norms > 0:
                    bends.setdefault(k, []).append(sum(x * y for x, y in zip(a, b)) / norms)
        for k, j in enumerate(joints):
            children = [c for c in joints if c["parent"] == k]
            if j["parent"] >= 0 and len(children) == 1:
                q = joints[j["parent"]]["pos"]
                line = sub(children[0]["pos"], q)
                if dot(line, line) > 0:
                    fractions.setdefault(k, []).append(dot(sub(j["pos"], q), line) / dot(line, line))
        for k, j in enumerate(joints):
            m = names.index(mirrored(j["name"])) if mirrored(j["name"]) in names else k
            if m != k and j["parent"] >= 0 and joints[m]["parent"] == j["parent"]:
                separations.setdefault(k, []).append(math.dist(j["pos"], joints[m]["pos"]) / radius)
    # a left joint and its right image pool their bones (which side is which is the networks' guess)
    rows = []
    for k, name in enumerate(names):
        if k in lengths:
            pooled = both_sides(lengths, names, k)
            rows.append(f"{{{statistics.median(pooled):.4f}, {statistics.pstdev(pooled):.4f}}},  // {name}")
        else:
            rows.append(f"{{0, 0}},  // {name} (root)")
    print(f"// {len(os.listdir(folder)) // 2} shapes of {folder}")
    print("\n".join(rows))
    print("// pair_separations")
    print("\n".join(
        f"{{{statistics.median(separations[k]):.4f}, {statistics.pstdev(separations[k]):.4f}}},  // {name}" if k in separations
        else f"{{0, 0}},  // {name}" for k, name in enumerate(names)))
    print("// bend_limits")
    rows = []
    for k, name in enumerate(names):
        pooled = both_sides(bends, names, k)
        rows.append(f"{min(pooled):.4f},  // {name}" if pooled else f"-1,  // {name} (no parent bone)")
    print("\n".join(rows))
    print("// chain fractions (joints with one child): median, standard deviation")
    for k, name in enumerate(names):
        if k in fractions:
            pooled = both_sides(fractions, names, k)
            print(f'{{"{name}", {statistics.median(pooled):.4f}}},  // spread {statistics.pstdev(pooled):.4f}')


if __name__ == "__main__":
    main(sys.argv[1])
