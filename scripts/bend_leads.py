#!/usr/bin/env python3
"""Bend leads of a category: how far a bent joint's label lies from the centre of its limb's
cross-section, toward the outside of the bend, as a line in the bend angle.

For each joint named, with a parent bone and one child bone, over shapes that `supple generate`
wrote (mesh .ply + skeleton .json pairs), in canonical units (the shape's bounding radius about
its vertex mean is 1):
  - the label is centred as `centre_joints_in_limbs` (src/skeleton/limb_centring.h) centres a
    joint: rays in the plane through it normal to the bisector of its two bones, the rounds of
    `cross_section_centre` with the default LimbCentringOptions; labels it does not move are left
    out;
  - the lead is (label - centre) along the outward bend direction (the parent bone's unit
    direction less the child bone's, normal to the bisector), the bend the angle between the two
    bones (radians);
  - a least-squares line lead = base + per_radian * bend, a left joint pooled with its right image.

Prints, per joint, the fit with its residual spread and the share of the spread it explains,
and the C++ table of `bend_leads` in src/category/bone_lengths.cpp for the joints named.
Usage: python3 scripts/bend_leads.py DIR JOINT..."""
import json, math, os, statistics, struct, sys

sys.path.insert(0, os.path.dirname(__file__))
from bone_lengths import mirrored, vertices  # noqa: E402
from vectors import cross, dot, sub, unit  # noqa: E402

# as LimbCentringOptions: rays in the section plane, the farthest hit that counts, the least
# number of opposite pairs that must hit, rounds of re-centring, the farthest a joint may move
RAYS, MAX_HIT, MIN_PAIRS, ROUNDS, REACH = 16, 0.25, 6, 3, 0.04


def faces(ply, count):
    """The triangles of a binary PLY that supple wrote, as vertex index triples."""
    data = open(ply, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n") + 12 * count
    n = int(next(l for l in data[:end].decode(errors="replace").split("\n") if l.startswith("element face")).split()[-1])
    return [struct.unpack_from("<3i", data, end + 13 * i + 1) for i in range(n)]


def section(tris, p, axis, e1, e2):
    """The segments, in the plane's coordinates about p, where the triangles cross the plane
    through p normal to axis."""
    out = []
    for t in tris:
        h = [dot(sub(v, p), axis) for v in t]
        if all(x > 0 for x in h) or all(x < 0 for x in h):
            continue
        ends = []
        for i in range(3):
            k = (i + 1) % 3
            if (h[i] < 0) == (h[k] < 0) and h[i] != 0:
                continue
            d = h[i] - h[k]
            s = 0 if d == 0 else h[i] / d
            q = [a + s * (b - a) for a, b in zip(t[i], t[k])]
            if len(ends) < 2 and (not ends or q != ends[0]):
                ends.append(q)
        if len(ends) == 2:
            out.append([(dot(sub(q, p), e1), dot(sub(q, p), e2)) for q in ends])
    return out


def nearest_hit(segments, u):
    best = math.inf
    for (ax, ay), (bx, by) in segments:
        abx, aby = bx - ax, by - ay
        den = u[0] * aby - u[1] * abx
        if den == 0:
            continue
        t = (ax * aby - ay * abx) / den
        s = (ax * u[1] - ay * u[0]) / den
        if t > 0 and 0 <= s <= 1 and t < best:
            best = t
    return best


def centre(tris, p, axis):
    """cross_section_centre's rounds (src/skeleton/limb_centring.h) from p; None where it does
    not move p or moves it beyond REACH."""
    e1 = unit(cross(axis, [1, 0, 0] if abs(axis[0]) < 0.9 else [0, 1, 0]))
    e2 = cross(axis, e1)
    q = p
    for _ in range(ROUNDS):
        segments = section(tris, q, axis, e1, e2)
        n11 = n12 = n22 = r1 = r2 = 0.0
        hits = 0
        for k in range(RAYS // 2):
            a = math.pi * k / (RAYS // 2)
            u = (math.cos(a), math.sin(a))
            f, b = nearest_hit(segments, u), nearest_hit(segments, (-u[0], -u[1]))
            if f > MAX_HIT or b > MAX_HIT:
                continue
            n11, n12, n22 = n11 + u[0] * u[0], n12 + u[0] * u[1], n22 + u[1] * u[1]
            r1, r2 = r1 + 0.5 * (f - b) * u[0], r2 + 0.5 * (f - b) * u[1]
            hits += 1
        if hits < MIN_PAIRS:
            break
        det = n11 * n22 - n12 * n12
        c1, c2 = (n22 * r1 - n12 * r2) / det, (n11 * r2 - n12 * r1) / det
        q = [x + c1 * a + c2 * b for x, a, b in zip(q, e1, e2)]
        if math.dist(q, p) > REACH:
            return None
    return None if q == p else q


def lead(tris, label, parent, child):
    """(bend in radians, lead in canonical units) of one joint; None where it does not bend or
    is not centred."""
    u1, u2 = unit(sub(label, parent)), unit(sub(child, label))
    if u1 is None or u2 is None:
        return None
    axis = unit([a + b for a, b in zip(u1, u2)])
    if axis is None:
        return None
    out = unit(sub(u1, u2))  # normal to the bisector, u1 and u2 being unit
    if out is None:
        return None
    c = centre(tris, label, axis)
    if c is None:
        return None
    return math.acos(max(-1.0, min(1.0, dot(u1, u2)))), dot(sub(label, c), out)


def fit(samples):
    """Least-squares base and per_radian of lead over bend, the residual spread and the share
    of the lead's variance the line explains."""
    xs, ys = [b for b, _ in samples], [l for _, l in samples]
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else 0.0
    base = my - slope * mx
    residual = statistics.pstdev([y - base - slope * x for x, y in zip(xs, ys)])
    spread = statistics.pstdev(ys)
    return base, slope, residual, 1 - (residual / spread) ** 2 if spread > 0 else 0.0


def main(folder, named):
    samples, names = {}, None
    files = sorted(x for x in os.listdir(folder) if x.endswith(".json"))
    if not files:
        sys.exit(f"{folder}: no .json skeletons (expected the output of supple generate)")
    for f in files:
        joints = json.load(open(os.path.join(folder, f)))["joints"]
        names = [j["name"] for j in joints]
        verts = vertices(os.path.join(folder, f[:-5] + ".ply"))
        c = [sum(p[i] for p in verts) / len(verts) for i in range(3)]
        radius = max(math.dist(p, c) for p in verts)
        verts = [[(x - y) / radius for x, y in zip(p, c)] for p in verts]
        pos = [[(x - y) / radius for x, y in zip(j["pos"], c)] for j in joints]
        tris = faces(os.path.join(folder, f[:-5] + ".ply"), len(verts))
        children = [[k for k, j in enumerate(joints) if j["parent"] == i] for i in range(len(joints))]
        for k, j in enumerate(joints):
            if j["parent"] < 0 or len(children[k]) != 1 or not (j["name"] in named or mirrored(j["name"]) in named):
                continue
            near = {i for i, v in enumerate(verts) if math.dist(v, pos[k]) < 2 * (MAX_HIT + REACH)}
            got = lead([[verts[i] for i in t] for t in tris if t[0] in near or t[1] in near or t[2] in near],
                       pos[k], pos[j["parent"]], pos[children[k][0]])
            if got:
                samples.setdefault(mirrored(j["name"]) if "right" in j["name"] else j["name"], []).append(got)
    print(f"// {len(files)} shapes of {folder}; lead = base + per_radian * bend (canonical units)")
    fits = {}
    for name, s in samples.items():
        fits[name] = fit(s)
        base, slope, residual, explained = fits[name]
        bends = sorted(b for b, _ in s)
        print(f"// {name}: n {len(s)}, bend {math.degrees(bends[len(bends) // 2]):.0f} deg median,"
              f" base {base:.4f} per_radian {slope:.4f}, residual {residual:.4f}, explains {100 * explained:.0f} %")
    print("// bend_leads")
    for name in names:
        key = mirrored(name) if "right" in name else name
        if key in fits and (name in named or mirrored(name) in named):
            base, slope, _, _ = fits[key]
            print(f"{{{base:.4f}, {slope:.4f}}},  // {name}")
        else:
            print(f"{{0, 0}},  // {name}")


if __name__ == "__main__":
    main(sys.argv[1], set(sys.argv[2:]))
