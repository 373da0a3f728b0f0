#!/usr/bin/env python3
"""Writes the seed corpus fuzz/corpus/<target>/ for every fuzz target.

Each seed is a tiny byte string in the encoding of tessera::testing::fuzz (see its module
docs): two header bytes (scale, offset), then one tagged value per coordinate. The seeds
cover the degenerate families the checks care about, so the fuzzer starts from them instead
of from random bytes. Run from anywhere: python3 fuzz/gen_corpus.py (it replaces the files
it writes and leaves others, such as minimised crashes, alone).
"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

# Header indices (see SCALES / OFFSETS in testing/fuzz.rs).
SCALE = {"1": 0, "2^-30": 2, "2^30": 3, "2^-520": 4, "2^520": 5, "2^-1074": 6, "2^960": 7}
OFFSET = {"0": 0, "2^20": 3, "-2^40": 4, "2^50": 5}


def small(v):
    """An integer in -4..=4 (tag 0x00) or -64..=63 (tag 0x60)."""
    if -4 <= v <= 4:
        return bytes([0x00, v + 4])
    assert -64 <= v <= 63, v
    return bytes([0x60, v + 64])


def nudged(v, steps):
    """An integer in -4..=4 moved by `steps` ulps (tags 0xa0..=0xbf, steps = tag % 7 - 3)."""
    tag = next(t for t in range(0xA0, 0xC0) if t % 7 == steps + 3)
    return bytes([tag, v + 4])


def raw(x):
    return bytes([0xE0]) + struct.pack(">d", x)


def special(i):
    """SPECIALS[i] for i < 14; 252.. are NaN, +inf, -inf, -NaN."""
    return bytes([0xD0, i])


def pts(points, scale="1", offset="0", enc=small):
    out = bytes([SCALE[scale], OFFSET[offset]])
    for p in points:
        for c in p:
            out += enc(c) if not isinstance(c, bytes) else c
    return out


def family(n, seed, scale=0, extra=b""):
    """A generated family (testing::gen2::mixed or a gen3 family) of n + 8 points, then extras."""
    return bytes([0x80 | scale, 0, n - 8, seed]) + extra


def grid(w, h):
    return [(x, y) for y in range(h) for x in range(w)]


CIRCLE5 = [(5, 0), (4, 3), (3, 4), (0, 5), (-3, 4), (-4, 3), (-5, 0), (-4, -3),
           (-3, -4), (0, -5), (3, -4), (4, -3)]


def seeds2():
    s = {}
    s["empty"] = b""
    s["one_point"] = pts([(1, 2)])
    s["two_points"] = pts([(0, 0), (3, 1)])
    s["triangle"] = pts([(0, 0), (4, 0), (0, 4)])
    s["square_centre"] = pts([(0, 0), (4, 0), (4, 4), (0, 4), (2, 2)])
    s["duplicates"] = pts([(1, 1), (1, 1), (2, 3), (1, 1), (2, 3), (0, 4)])
    s["all_equal"] = pts([(3, 3)] * 6)
    s["collinear"] = pts([(i, 2 * i - 3) for i in range(-2, 4)])
    s["collinear_unsorted"] = pts([(3, 3), (-1, -1), (2, 2), (0, 0), (1, 1)])
    s["grid_3x3"] = pts(grid(3, 3))
    s["grid_5x4"] = pts(grid(5, 4))
    s["grid_8x8"] = pts([(x - 4, y - 4) for x, y in grid(8, 8)])
    s["circle_r5"] = pts(CIRCLE5)
    s["circle_r5_centre"] = pts(CIRCLE5 + [(0, 0), (1, 1)])
    s["circle_r5_dups"] = pts(CIRCLE5 + CIRCLE5[:4])
    s["hull_edge_points"] = pts([(0, 0), (2, 0), (4, 0), (4, 2), (4, 4), (2, 4), (0, 4), (0, 2)])
    s["tiny_scale"] = pts(grid(3, 3), scale="2^-1074")
    s["small_scale"] = pts(CIRCLE5, scale="2^-520")
    s["huge_scale"] = pts(CIRCLE5 + [(0, 0)], scale="2^960")
    s["big_scale_grid"] = pts(grid(4, 3), scale="2^520")
    s["offset_2_50"] = pts(grid(3, 3), offset="2^50")
    s["offset_neg_2_40"] = pts(CIRCLE5, offset="-2^40", scale="2^-30")
    s["nudged_line"] = bytes([0, 0]) + small(0) + small(0) + small(2) + nudged(2, 1) \
        + small(4) + small(4) + small(1) + nudged(1, -1) + small(3) + small(3)
    s["nudged_circle"] = bytes([0, 0]) + small(4) + small(0) + small(0) + small(4) + small(-4) \
        + small(0) + nudged(0, 1) + nudged(-4, -1) + small(3) + nudged(3, 2)
    s["raw_mixed_magnitudes"] = pts([(raw(1e-300), raw(1e300)), (raw(-1e300), raw(1e-300)),
                                     (raw(0.5), raw(0.25)), (raw(1e300), raw(1e300))])
    s["raw_near_collinear"] = pts([(raw(0.1), raw(0.1)), (raw(0.2), raw(0.2)),
                                   (raw(0.30000000000000004), raw(0.3)), (raw(0.7), raw(0.1))])
    s["specials"] = pts([(special(0), special(1)), (special(4), special(5)),
                         (special(6), special(7)), (special(2), special(3)), (special(10), special(11))])
    s["max_min"] = pts([(special(6), special(6)), (special(7), special(7)),
                        (special(6), special(7)), (special(7), special(6)), (small(0), small(0))])
    s["nan"] = pts([(0, 0), (1, 0), (special(252), small(1)), (0, 1)])
    s["infinity"] = pts([(special(253), small(0)), (1, 0), (0, 1)])
    s["copied_coordinates"] = bytes([0, 0]) + raw(0.1) + raw(0.7) + bytes([0xC0, 1, 0xC0, 0]) \
        + bytes([0xC0, 0, 0xC0, 0]) + bytes([0xC0, 1, 0xC0, 1]) + raw(0.3) + bytes([0xC0, 0])
    s["wide_ints"] = pts([(-64, -64), (63, -64), (63, 63), (-64, 63), (0, 0), (-60, 61), (17, -33)])
    for seed in (0, 1, 2, 3, 5, 6):
        s["family_%d" % seed] = family(100, seed)
    # Points copied from the family's coordinates (tag 0xc0) and nudged ones next to them.
    s["family_plus_copies"] = family(60, 4, extra=bytes([0xC0, 0, 0xC0, 1, 0xC0, 2, 0xC0, 5])
                                     + nudged(0, 1) + nudged(0, -1))
    return s


def seeds3():
    s = {}
    cube = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
    s["empty"] = b""
    s["three_points"] = pts([(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    s["tetrahedron"] = pts([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)])
    s["cube"] = pts(cube)
    s["cube_centre_dups"] = pts(cube + [(0, 0, 0), (1, 1, 1)] + cube[:3])
    s["cube_3"] = pts([(x - 1, y - 1, z - 1) for z in range(3) for y in range(3) for x in range(3)])
    s["coplanar"] = pts([(x, y, 2) for x, y in grid(3, 3)])
    s["collinear"] = pts([(i, 2 * i, -i) for i in range(-2, 3)])
    s["all_equal"] = pts([(1, 2, 3)] * 5)
    s["square_pyramid"] = pts([(0, 0, 0), (2, 0, 0), (2, 2, 0), (0, 2, 0), (1, 1, 2), (1, 1, 0)])
    s["octahedron"] = pts([(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1), (0, 0, 0)])
    s["sphere_r3"] = pts([(3, 0, 0), (-3, 0, 0), (0, 3, 0), (0, -3, 0), (0, 0, 3), (0, 0, -3),
                          (1, 2, 2), (-2, 1, 2), (2, -2, 1), (-1, -2, -2), (2, 2, -1)])
    s["edge_midpoints"] = pts([(0, 0, 0), (2, 0, 0), (0, 2, 0), (0, 0, 2), (1, 0, 0), (1, 1, 0), (0, 1, 1)])
    s["tiny_scale"] = pts(cube, scale="2^-1074")
    s["huge_scale"] = pts(cube + [(0, 0, 0)], scale="2^960")
    s["offset"] = pts(cube, offset="2^50")
    s["nearly_flat"] = bytes([0, 0]) + b"".join(small(x) + small(y) + small(0) for x, y in grid(3, 2)) \
        + small(1) + small(1) + nudged(0, 1)
    s["raw_mixed"] = pts([(raw(1e-300), raw(0.0), raw(1e300)), (raw(1.0), raw(1e-300), raw(0.5)),
                          (raw(-1e300), raw(1.0), raw(0.0)), (raw(0.0), raw(-1.0), raw(1e-300)),
                          (raw(0.3), raw(0.3), raw(0.3))])
    s["nan"] = pts([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, special(252))])
    s["infinity"] = pts([(special(254), small(0), small(0)), (1, 0, 0), (0, 1, 0), (0, 0, 1)])
    for seed in range(7):
        s["family_%d" % seed] = family(60, seed)
    return s


def ring_seeds():
    """Rings for the polygon, medial and fracture checks (see fuzz::rings): mode byte < 64
    raw rings (count byte, then a length byte and the vertices of each ring), otherwise a
    star-shaped outer ring with (mode % 5) holes, a factor byte, vertex bytes; then edits."""
    s = {}
    s["empty"] = b""
    s["no_rings"] = bytes([0, 0, 0])
    def raw_rings(rings, scale="1", offset="0"):
        out = bytes([SCALE[scale], OFFSET[offset], 0, len(rings) - 1])
        for r in rings:
            out += bytes([len(r)]) + b"".join(small(x) + small(y) for x, y in r)
        return out
    s["triangle"] = raw_rings([[(0, 0), (4, 0), (0, 4)]])
    s["square_hole"] = raw_rings([[(-4, -4), (4, -4), (4, 4), (-4, 4)], [(-1, -1), (-1, 1), (1, 1), (1, -1)]])
    s["l_shape_collinear"] = raw_rings([[(0, 0), (2, 0), (4, 0), (4, 2), (2, 2), (2, 4), (0, 4), (0, 2)]])
    s["bow_tie"] = raw_rings([[(0, 0), (2, 2), (2, 0), (0, 2)]])
    s["hole_outside"] = raw_rings([[(0, 0), (2, 0), (0, 2)], [(3, 3), (4, 3), (3, 4)]])
    s["hole_touching"] = raw_rings([[(-4, -4), (4, -4), (4, 4), (-4, 4)], [(-4, 0), (0, 1), (0, -1)]])
    s["two_points"] = raw_rings([[(0, 0), (1, 1)]])
    s["flat_ring"] = raw_rings([[(0, 0), (1, 1), (2, 2), (3, 3)]])
    s["tiny_square"] = raw_rings([[(0, 0), (1, 0), (1, 1), (0, 1)]], scale="2^-1074")
    s["huge_square"] = raw_rings([[(0, 0), (3, 0), (3, 3), (0, 3)]], scale="2^960")
    s["offset_square"] = raw_rings([[(0, 0), (3, 0), (3, 3), (0, 3)]], offset="2^50")
    s["nan_vertex"] = bytes([0, 0, 0, 0, 3]) + small(0) + small(0) + special(252) + small(0) + small(0) + small(1)
    for holes in range(5):
        # Mode 64 + holes: a star with that many holes; factor 1; 6 extra outer vertices.
        s["star_%d_holes" % holes] = bytes([0, 0, 64 + holes, 0, 6]) + bytes(range(40, 52)) \
            + bytes([3, 9, 27, 81, 200, 17, 5]) * 2
    s["star_reversed"] = bytes([0, 0, 66, 1, 4]) + bytes(range(1, 20)) + bytes([0x00, 0])
    s["star_spike"] = bytes([0, 0, 65, 0, 3]) + bytes(range(7, 20)) + bytes([0x06, 0]) + small(0) + small(0)
    s["star_moved_vertex"] = bytes([0, 0, 67, 2, 5]) + bytes(range(60, 90)) + bytes([0x14, 1]) + small(4) + small(4)
    s["star_closing_vertex"] = bytes([0, 0, 68, 3, 2]) + bytes(range(3, 40)) + bytes([0x02, 0, 0x02, 1])
    s["star_huge"] = bytes([7, 0, 66, 1, 8]) + bytes(range(100, 140))
    s["star_tiny"] = bytes([6, 0, 64, 0, 8]) + bytes(range(100, 120))
    s["star_offset"] = bytes([0, 5, 65, 0, 8]) + bytes(range(100, 120))
    return s


def write(target, seeds):
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    for name, data in seeds.items():
        with open(os.path.join(d, "seed_" + name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    two, three = seeds2(), seeds3()
    for target in ["hull", "delaunay", "triangulate", "voronoi", "emst", "nearest", "proximity",
                   "flip", "measures", "validate", "cdt"]:
        write(target, two)
    for target in ["polygon", "medial", "fracture"]:
        write(target, ring_seeds())
    # The predicate check reads the bytes both as 2D and 3D points.
    write("predicates", {**two, **{"3d_" + k: v for k, v in three.items()}})
    write("hull3d", three)
