#!/usr/bin/env python3
"""Crossed mirror chains in skeleton JSON files (`supple extract` output, or ground truth): a
left/right pair of joints with distinct parents whose joints lie nearer the other's parent
(the left knee on the right leg's chain). Prints the pairs looked at, how many are crossed, and
which (file, joint).
Usage: python3 scripts/crossed_pairs.py DIR"""
import json, math, os, sys

sys.path.insert(0, os.path.dirname(__file__))
from bone_lengths import mirrored  # noqa: E402


def crossed(a, b, x, y):
    """True when matching x to b and y to a is shorter than x to a and y to b."""
    return math.dist(a, y) + math.dist(b, x) < math.dist(a, x) + math.dist(b, y)


def main(folder):
    pairs, hits = 0, []
    for f in sorted(os.listdir(folder)):
        if not f.endswith(".json"):
            continue
        try:
            joints = json.load(open(os.path.join(folder, f)))["joints"]
        except (ValueError, KeyError) as e:
            sys.exit(f"{os.path.join(folder, f)}: not a skeleton JSON ({e})")
        index = {j["name"]: i for i, j in enumerate(joints)}
        for i, j in enumerate(joints):
            m = index.get(mirrored(j["name"]))
            if m is None or m <= i:
                continue
            pj, pm = j["parent"], joints[m]["parent"]
            if pj < 0 or pm < 0 or pj == pm:
                continue
            pairs += 1
            if crossed(joints[pj]["pos"], joints[pm]["pos"], j["pos"], joints[m]["pos"]):
                hits.append(f"{f}:{j['name']}")
    print(f"{pairs} mirror pairs with distinct parents, {len(hits)} crossed")
    for h in hits:
        print("  " + h)


if __name__ == "__main__":
    if len(sys.argv) != 2 or not os.path.isdir(sys.argv[1]):
        sys.exit(__doc__)
    main(sys.argv[1])
