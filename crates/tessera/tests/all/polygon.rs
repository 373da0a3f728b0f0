//! `polygon::triangulate` against an exact oracle: the triangles, all strictly
//! counter-clockwise, must form a 2-chain whose boundary is exactly the rings (each ring edge
//! used once, in the direction that keeps the polygon on its left; every other edge used once
//! in each direction). With positive triangles that means they cover the polygon exactly once:
//! no overlap, no gap. Plus every ring vertex a corner, on thousands of random star-shaped polygons
//! with holes (integer grids: collinear vertices everywhere), degenerate families, awkward
//! scales, the mapbox/earcut fixtures, and the error cases.

use std::collections::HashMap;
use tessera::polygon::triangulate;
use tessera::predicates::{orient2d, Orientation};
use tessera::{Error, PolygonDefect, RingEdge};
use tessera_testing::rng::Rng;

type P = [f64; 2];

/// The ring's vertex indices (flattened) with consecutive repeats dropped, oriented with the
/// polygon's interior on the left (outer counter-clockwise, holes clockwise; decided with
/// zero-width spikes left out), with the spikes (their two edges cancel) and without.
fn oriented(rings: &[Vec<P>]) -> Vec<(Vec<u32>, Vec<u32>)> {
    let flat: Vec<P> = rings.iter().flatten().copied().collect();
    let mut base = 0u32;
    let mut out = Vec::new();
    for (r, ring) in rings.iter().enumerate() {
        let mut v: Vec<u32> = Vec::new();
        for i in 0..ring.len() as u32 {
            let id = base + i;
            if v.last()
                .map_or(true, |&l| flat[l as usize] != flat[id as usize])
            {
                v.push(id);
            }
        }
        while v.len() > 1 && flat[v[0] as usize] == flat[v[v.len() - 1] as usize] {
            v.pop();
        }
        let mut raw = v.clone();
        // Zero-width spikes a → b → a are removed (map data has them).
        while v.len() >= 3 {
            let n = v.len();
            let p = |k: usize| flat[v[k % n] as usize];
            let Some(i) = (0..n).find(|&i| p(i + n - 1) == p(i + 1) || p(i) == p(i + 1)) else {
                break;
            };
            if p(i) == p(i + 1) {
                v.remove((i + 1) % n);
            } else {
                let (a, b) = (i.max((i + 1) % n), i.min((i + 1) % n));
                v.remove(a);
                v.remove(b);
            }
        }
        base += ring.len() as u32;
        if v.len() < 3 {
            assert!(r > 0, "the outer ring is proper");
            continue;
        }
        // The orientation at the lowest, then leftmost, vertex.
        let n = v.len();
        let low = (0..n)
            .min_by(|&i, &j| {
                let (a, b) = (flat[v[i] as usize], flat[v[j] as usize]);
                (a[1], a[0]).partial_cmp(&(b[1], b[0])).expect("finite")
            })
            .expect("a ring");
        let o = orient2d(
            flat[v[(low + n - 1) % n] as usize],
            flat[v[low] as usize],
            flat[v[(low + 1) % n] as usize],
        );
        if o == Orientation::Collinear {
            continue; // a flat hole covers nothing
        }
        if (o == Orientation::Ccw) != (r == 0) {
            raw.reverse();
        }
        out.push((raw, v));
    }
    out
}

/// The exact oracle; panics with a description on the first failure.
fn check(rings: &[Vec<P>]) -> Vec<[u32; 3]> {
    let tris = triangulate(rings).unwrap_or_else(|e| panic!("{e}: {rings:?}"));
    let flat: Vec<P> = rings.iter().flatten().copied().collect();
    let (ring_ids, clean): (Vec<_>, Vec<_>) = oriented(rings).into_iter().unzip();
    // Where rings touch, either ring's copy of the shared point may be used: edges are
    // compared by position (the smallest index with the same coordinates).
    let mut first: HashMap<[u64; 2], u32> = HashMap::new();
    let canon: Vec<u32> = (0..flat.len() as u32)
        .map(|i| {
            let p = flat[i as usize];
            *first
                .entry([(p[0] + 0.0).to_bits(), (p[1] + 0.0).to_bits()])
                .or_insert(i)
        })
        .collect();
    let c = |i: u32| canon[i as usize];
    // The 2-chain's boundary, as a net count per undirected edge (+1 for a → b with a < b).
    let mut net: HashMap<(u32, u32), i32> = HashMap::new();
    let mut add = |a: u32, b: u32, k: i32| {
        let (key, k) = if a < b { ((a, b), k) } else { ((b, a), -k) };
        *net.entry(key).or_default() += k;
    };
    for t in &tris {
        let [a, b, cc] = t.map(|i| flat[i as usize]);
        assert_eq!(
            orient2d(a, b, cc),
            Orientation::Ccw,
            "triangle {t:?} of {rings:?}"
        );
        for e in 0..3 {
            add(c(t[e]), c(t[(e + 1) % 3]), 1);
        }
    }
    // Less the rings' chain, each edge split at the ring vertices on it (the triangulation
    // uses them as corners): what is left must be zero everywhere. With every triangle
    // counter-clockwise that is coverage exactly once, no overlap, no gap.
    let mut by_x: Vec<u32> = ring_ids.iter().flatten().map(|&v| c(v)).collect();
    by_x.sort_by(|&i, &j| flat[i as usize][0].total_cmp(&flat[j as usize][0]));
    by_x.dedup();
    for v in &ring_ids {
        for i in 0..v.len() {
            let (a, b) = (c(v[i]), c(v[(i + 1) % v.len()]));
            let (pa, pb) = (flat[a as usize], flat[b as usize]);
            let (x0, x1) = (pa[0].min(pb[0]), pa[0].max(pb[0]));
            let (y0, y1) = (pa[1].min(pb[1]), pa[1].max(pb[1]));
            let start = by_x.partition_point(|&k| flat[k as usize][0] < x0);
            let mut on: Vec<u32> = by_x[start..]
                .iter()
                .take_while(|&&k| flat[k as usize][0] <= x1)
                .copied()
                .filter(|&k| {
                    let p = flat[k as usize];
                    k != a
                        && k != b
                        && (y0..=y1).contains(&p[1])
                        && orient2d(pa, pb, p) == Orientation::Collinear
                })
                .collect();
            let along = |k: &u32| {
                let p = flat[*k as usize];
                ((p[0] - pa[0]).abs(), (p[1] - pa[1]).abs())
            };
            on.sort_by(|p, q| along(p).partial_cmp(&along(q)).expect("finite"));
            let mut from = a;
            for k in on.into_iter().chain([b]) {
                add(from, k, -1);
                from = k;
            }
        }
    }
    for (&(a, b), &k) in &net {
        assert_eq!(
            k, 0,
            "edge {a}–{b}: the triangles' boundary and the rings differ by {k}: {rings:?}"
        );
    }
    // Every ring vertex but the tips of spikes is a corner (the CDT also uses isolated points
    // and the tips of spikes inside; ear clipping skipped them).
    let used: std::collections::HashSet<u32> = tris.iter().flatten().map(|&i| c(i)).collect();
    for v in clean.iter().flatten() {
        assert!(used.contains(&c(*v)), "ring vertex {v} unused: {rings:?}");
    }
    tris
}

/// A star-shaped ring around `c`: `m` angles in order, integer radii in `[rmin, rmax]`,
/// rounded to a grid of step `step` (so collinear and repeated vertices are common).
fn star(r: &mut Rng, c: P, m: usize, rmin: f64, rmax: f64, step: f64) -> Vec<P> {
    let mut angles: Vec<f64> = (0..m)
        .map(|_| r.range(0.0, std::f64::consts::TAU))
        .collect();
    angles.sort_by(f64::total_cmp);
    angles.dedup();
    angles
        .into_iter()
        .map(|a| {
            let rad = r.range(rmin, rmax);
            let p = [c[0] + rad * a.cos(), c[1] + rad * a.sin()];
            [(p[0] / step).round() * step, (p[1] / step).round() * step]
        })
        .collect()
}

/// Star-shaped polygons, some with square holes in the middle; rejected draws (a rounded star
/// can self-touch) are fine as long as they are errors, never panics.
#[test]
fn random_star_polygons_with_holes() {
    let mut r = Rng::new(77);
    let (mut ok, mut rejected) = (0, 0);
    let runs = if cfg!(debug_assertions) { 300 } else { 3000 };
    for run in 0..runs {
        let m = 3 + r.below(40) as usize;
        let step = [1.0, 0.5, 1e-3][run % 3];
        let outer = star(&mut r, [0.0, 0.0], m, 6.0, 20.0, step);
        let mut rings = vec![outer];
        // Up to four small square or triangular holes inside the radius-6 disk, apart.
        for (i, c) in [[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0]]
            .iter()
            .enumerate()
        {
            if r.below(2) == 0 {
                let hole = if i % 2 == 0 {
                    vec![
                        [c[0] - 1.0, c[1] - 1.0],
                        [c[0] + 1.0, c[1] - 1.0],
                        [c[0] + 1.0, c[1] + 1.0],
                        [c[0] - 1.0, c[1] + 1.0],
                    ]
                } else {
                    vec![
                        [c[0], c[1] + 1.0],
                        [c[0] - 1.0, c[1] - 1.0],
                        [c[0] + 1.0, c[1] - 0.5],
                    ]
                };
                rings.push(hole);
            }
        }
        match triangulate(&rings) {
            Ok(_) => {
                check(&rings);
                ok += 1;
            }
            Err(
                Error::InvalidPolygon(_) | Error::Degenerate { .. } | Error::TooFewPoints { .. },
            ) => rejected += 1,
            Err(e) => panic!("unexpected {e}"),
        }
    }
    assert!(
        ok > runs * 3 / 4,
        "most draws are simple: {ok} ok, {rejected} rejected"
    );
}

/// Rotations by quarter turns (exact), scalings by powers of two and large offsets give the
/// same number of triangles and stay valid.
#[test]
fn transforms_keep_it_valid() {
    let mut r = Rng::new(5);
    for _ in 0..200 {
        let outer = star(&mut r, [0.0, 0.0], 25, 6.0, 20.0, 1.0);
        let hole = vec![[-1.0, -1.0], [-1.0, 1.0], [1.0, 1.0], [1.0, -1.0]];
        let rings = vec![outer, hole];
        let Ok(base) = triangulate(&rings) else {
            continue;
        };
        let maps: [fn(P) -> P; 6] = [
            |p| [-p[1], p[0]],
            |p| [-p[0], -p[1]],
            |p| [p[1], -p[0]],
            |p| [p[0] * 2f64.powi(-1000), p[1] * 2f64.powi(-1000)],
            |p| [p[0] * 2f64.powi(1000), p[1] * 2f64.powi(1000)],
            |p| [p[0] + 1e15, p[1] - 3e15],
        ];
        for f in maps {
            let t: Vec<Vec<P>> = rings
                .iter()
                .map(|ring| ring.iter().map(|&p| f(p)).collect())
                .collect();
            if f([1.0, 0.0])[0] == 1.0 + 1e15 {
                // The offset rounds coordinates: the polygon may change; only check validity.
                if triangulate(&t).is_ok() {
                    check(&t);
                }
                continue;
            }
            assert_eq!(check(&t).len(), base.len());
        }
        // The same polygon with its zeros' signs flipped at random (−0.0 == 0.0): the same
        // triangles, index for index.
        for seed in 0..4 {
            let t: Vec<Vec<P>> = rings
                .iter()
                .map(|ring| tessera_testing::gen2::signed_zeros(ring, seed))
                .collect();
            assert_eq!(check(&t), base, "signed zeros, seed {seed}");
        }
    }
}

#[test]
fn degenerate_families() {
    // A square with every integer point of its 30 × 30 boundary (collinear runs) and two holes,
    // as earcut's collinear-rich test.
    let mut outer = Vec::new();
    for i in 0..30 {
        outer.push([i as f64, 0.0]);
    }
    for i in 0..30 {
        outer.push([30.0, i as f64]);
    }
    for i in 0..30 {
        outer.push([30.0 - i as f64, 30.0]);
    }
    for i in 0..30 {
        outer.push([0.0, 30.0 - i as f64]);
    }
    let rect =
        |x: f64, y: f64, w: f64, h: f64| vec![[x, y], [x, y + h], [x + w, y + h], [x + w, y]];
    check(&[
        outer.clone(),
        rect(5.0, 5.0, 2.0, 4.0),
        rect(2.0, 23.0, 1.0, 1.0),
    ]);
    check(&[outer]);
    // A comb: long thin teeth, many reflex vertices.
    let mut comb = vec![[0.0, 0.0], [41.0, 0.0], [41.0, 10.0]];
    for t in (0..20).rev() {
        let x = 2.0 * t as f64;
        comb.extend([
            [x + 2.0, 10.0],
            [x + 2.0, 1.0],
            [x + 1.0, 1.0],
            [x + 1.0, 10.0],
        ]);
    }
    comb.push([0.0, 10.0]);
    check(&[comb]);
    // A spiral.
    let mut spiral = Vec::new();
    let mut inner = Vec::new();
    for i in 0..200 {
        let a = i as f64 * 0.15;
        let rad = 1.0 + a;
        spiral.push([rad * a.cos(), rad * a.sin()]);
        inner.push([(rad - 0.5) * a.cos(), (rad - 0.5) * a.sin()]);
    }
    inner.reverse();
    spiral.extend(inner);
    check(&[spiral]);
    // Cocircular vertices (a regular 64-gon on the unit circle) and a closing repeat.
    let mut circle: Vec<P> = (0..64)
        .map(|i| {
            let a = i as f64 * std::f64::consts::TAU / 64.0;
            [a.cos(), a.sin()]
        })
        .collect();
    circle.push(circle[0]);
    check(&[circle]);
    // Points a few ulps off an edge.
    let ulp = [
        [0.0, 0.0],
        [1.0, 0.0],
        [1.0, 1.0],
        [0.5, 0.5 + f64::EPSILON],
        [0.0, 1.0],
    ];
    check(&[ulp.to_vec()]);
    // A hole with a vertex a hair away from the outer boundary.
    let outer = vec![[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]];
    let near = vec![[5.0, 1e-300], [6.0, 1.0], [4.0, 1.0]];
    check(&[outer, near]);
}

#[test]
fn errors_not_panics() {
    let sq = vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
    let bow = vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]];
    assert!(matches!(
        triangulate(&[bow]),
        Err(Error::InvalidPolygon(PolygonDefect::Crossing { .. }))
    ));
    assert!(matches!(triangulate(&[]), Err(Error::TooFewPoints { .. })));
    assert!(matches!(
        triangulate(&[vec![[0.0, 0.0], [1.0, 1.0], [0.0, 0.0]]]),
        Err(Error::TooFewPoints { .. })
    ));
    assert!(matches!(
        triangulate(&[vec![[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]]),
        Err(Error::InvalidPolygon(PolygonDefect::Collinear { ring: 0 }))
    ));
    assert!(matches!(
        triangulate(&[vec![[0.0, 0.0], [f64::NAN, 1.0], [2.0, 0.0]]]),
        Err(Error::NonFinite { index: 1 })
    ));
    // A hole outside, a hole in a hole, touching rings, a ring touching itself.
    let far = vec![[10.0, 10.0], [11.0, 10.0], [11.0, 11.0]];
    let e = triangulate(&[sq.clone(), far]).expect_err("outside");
    assert!(e.to_string().contains("outside the outer ring"), "{e}");
    let big = vec![[0.5, 0.5], [3.5, 0.5], [3.5, 3.5], [0.5, 3.5]];
    let small = vec![[1.0, 1.0], [2.0, 1.0], [2.0, 2.0]];
    let e = triangulate(&[sq.clone(), big, small]).expect_err("nested");
    assert!(e.to_string().contains("inside hole"), "{e}");
    // A hole touching the outer ring at a corner is a valid (OGC) polygon.
    let touch = vec![[0.0, 0.0], [1.0, 1.0], [2.0, 1.0]];
    check(&[sq.clone(), touch]);
    // A hole whose edge runs along the outer ring's is not.
    let along = vec![[1.0, 0.0], [2.0, 0.0], [1.5, 1.0]];
    assert!(triangulate(&[sq.clone(), along]).is_err());
    // A ring pinched at a vertex into two lobes of the same orientation is weakly simple.
    let pinch = vec![
        [0.0, 0.0],
        [2.0, 0.0],
        [1.0, 1.0],
        [2.0, 2.0],
        [0.0, 2.0],
        [1.0, 1.0],
    ];
    assert_eq!(check(&[pinch]).len(), 2);
    // Lobes of opposite orientations (a figure eight) are not.
    let eight = vec![
        [0.0, 0.0],
        [2.0, 0.0],
        [1.0, 1.0],
        [0.0, 2.0],
        [2.0, 2.0],
        [1.0, 1.0],
    ];
    assert!(triangulate(&[eight]).is_err());
    let spike = vec![
        [0.0, 0.0],
        [4.0, 0.0],
        [4.0, 4.0],
        [4.0, 6.0],
        [4.0, 5.0],
        [0.0, 4.0],
    ];
    assert!(triangulate(&[spike]).is_err());
}

/// The mapbox/earcut fixtures: each is triangulated exactly (checked by the oracle) or refused
/// with an error when it is not a simple polygon with disjoint holes (touching holes,
/// self-tangent rings: those are documented limits), never a panic; the real map data
/// (water, building, rain, the simplified US border) must succeed.
/// Rings through one point more than once, and rings touching at a vertex: accepted when
/// the passes only touch (the edges alternate outgoing, incoming around the point), rejected
/// when they cross there, which no pair of edges shows (they only share the point).
#[test]
fn passes_through_one_point_touch_or_cross() {
    let crossing = |rings: &[Vec<P>]| match triangulate(rings) {
        Err(e @ Error::InvalidPolygon(_)) => {
            assert!(e.to_string().contains("not simple"), "{e}: {rings:?}");
        }
        other => panic!("{rings:?} crosses itself, got {other:?}"),
    };
    // Two lobes meeting at the origin, both counter-clockwise: a figure eight.
    check(&[vec![
        [0.0, 0.0],
        [2.0, -1.0],
        [2.0, 1.0],
        [0.0, 0.0],
        [-2.0, 1.0],
        [-2.0, -1.0],
    ]]);
    // The second lobe clockwise: a bow tie whose crossing is a vertex.
    crossing(&[vec![
        [0.0, 0.0],
        [2.0, -1.0],
        [2.0, 1.0],
        [0.0, 0.0],
        [-2.0, -1.0],
        [-2.0, 1.0],
    ]]);
    // A loop inside the ring, through one of its corners: clockwise it cuts a notch...
    let square = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
    let mut notch = square.to_vec();
    notch.extend([[0.0, 0.0], [1.0, 2.0], [2.0, 1.0]]);
    check(&[notch]);
    // ... counter-clockwise it would cover its inside twice.
    let mut twice = square.to_vec();
    twice.extend([[0.0, 0.0], [2.0, 1.0], [1.0, 2.0]]);
    crossing(&[twice]);
    // A hole touching the outer ring at a corner from inside, and one poking out there (its
    // other edge then crosses the ring).
    check(&[square.to_vec(), vec![[0.0, 0.0], [1.0, 1.0], [2.0, 1.0]]]);
    crossing(&[square.to_vec(), vec![[0.0, 0.0], [-1.0, 1.0], [1.0, 2.0]]]);
    // Two holes touching at a vertex, and two whose wedges there overlap.
    let big = vec![[-9.0, -9.0], [9.0, -9.0], [9.0, 9.0], [-9.0, 9.0]];
    check(&[
        big.clone(),
        vec![[0.0, 0.0], [2.0, -1.0], [2.0, 1.0]],
        vec![[0.0, 0.0], [-2.0, 1.0], [-2.0, -1.0]],
    ]);
    crossing(&[
        big,
        vec![[0.0, 0.0], [2.0, -1.0], [2.0, 1.0]],
        vec![[0.0, 0.0], [3.0, -2.0], [1.0, 3.0]],
    ]);
    // Found by the medial-axis tests: a star ring through (16, 5) twice, the second pass's
    // wedge overlapping the first's.
    crossing(&[vec![
        [8.0, 1.0],
        [16.0, 5.0],
        [6.0, 2.0],
        [7.0, 2.0],
        [16.0, 5.0],
        [3.0, 3.0],
        [5.0, 6.0],
        [4.0, 9.0],
        [-1.0, 14.0],
        [-0.0, 3.0],
        [-1.0, 6.0],
        [-4.0, 18.0],
        [-4.0, 12.0],
        [-5.0, 12.0],
        [-6.0, 14.0],
        [-6.0, 12.0],
        [-16.0, 5.0],
        [-3.0, -0.0],
        [-8.0, -2.0],
        [-11.0, -7.0],
        [-11.0, -9.0],
        [-7.0, -6.0],
        [-8.0, -11.0],
        [-1.0, -2.0],
        [-3.0, -6.0],
        [-8.0, -17.0],
        [-4.0, -15.0],
        [-4.0, -16.0],
        [-0.0, -15.0],
        [2.0, -6.0],
        [1.0, -2.0],
        [3.0, -4.0],
        [3.0, -3.0],
        [12.0, -7.0],
        [10.0, -3.0],
        [6.0, -1.0],
        [4.0, -0.0],
    ]]);
}

fn edge(ring: usize, from: usize, to: usize) -> RingEdge {
    RingEdge { ring, from, to }
}

fn defect(rings: &[Vec<P>]) -> PolygonDefect {
    match triangulate(rings) {
        Err(Error::InvalidPolygon(d)) => d,
        other => panic!("{rings:?}: expected a polygon defect, got {other:?}"),
    }
}

/// Each kind of refusal names what it says: the rings and vertex positions as given (repeated
/// vertices counted), the crossing point, the shared piece; and says it in one line.
#[test]
fn each_defect_names_rings_vertices_and_points() {
    let sq = vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
    // A proper crossing: a bow tie, with a repeated vertex (the edge leaves from the first
    // copy and skips the second).
    let bow = vec![[0.0, 0.0], [0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]];
    assert_eq!(
        defect(&[bow]),
        PolygonDefect::Crossing {
            edges: [edge(0, 0, 2), edge(0, 3, 4)],
            at: [1.0, 1.0]
        }
    );
    // A crossing between a hole and the outer ring, at a point that needs rounding.
    let poke = vec![[1.0, 1.0], [5.0, 2.0], [1.0, 3.0]];
    let d = defect(&[sq.clone(), poke]);
    let PolygonDefect::Crossing { edges, at } = d.clone() else {
        panic!("{d:?}");
    };
    assert_eq!(edges, [edge(0, 1, 2), edge(1, 0, 1)]);
    assert_eq!(at[0], 4.0);
    assert!((at[1] - 1.75).abs() < 1e-15, "{at:?}");
    assert!(d
        .to_string()
        .contains("ring 0 edge 1→2 crosses ring 1 edge 0→1 at about (4, 1.75)"));
    // A vertex inside another edge (a T-junction): the edge whose end it is comes first.
    let t = vec![[2.0, 0.0], [3.0, 1.0], [1.0, 1.0]];
    assert_eq!(
        defect(&[sq.clone(), t]),
        PolygonDefect::Touching {
            edges: [edge(1, 2, 0), edge(0, 0, 1)],
            at: [2.0, 0.0]
        }
    );
    // Edges along each other: a hole whose side lies on the outer ring's, the shared piece.
    let along = vec![[1.0, 0.0], [3.0, 0.0], [2.0, 1.0]];
    assert_eq!(
        defect(&[sq.clone(), along]),
        PolygonDefect::Overlap {
            edges: [edge(0, 0, 1), edge(1, 0, 1)],
            from: [1.0, 0.0],
            to: [3.0, 0.0]
        }
    );
    // A ring that doubles back on itself at its lowest vertex (water2's shape): not "no
    // area", but two edges running along each other from that vertex.
    let back = vec![[0.0, 0.0], [0.0, 2.0], [1.0, 3.0], [3.0, 3.0], [0.0, 5.0]];
    let d = defect(&[back]);
    assert_eq!(
        d,
        PolygonDefect::Overlap {
            edges: [edge(0, 4, 0), edge(0, 0, 1)],
            from: [0.0, 0.0],
            to: [0.0, 2.0]
        }
    );
    assert_eq!(
        d.to_string(),
        "polygon not simple: ring 0 edge 4→0 runs along ring 0 edge 0→1 from (0, 0) to (0, 2)"
    );
    // Passes through a shared point that cross there.
    let eight = vec![
        [0.0, 0.0],
        [2.0, -1.0],
        [2.0, 1.0],
        [0.0, 0.0],
        [-2.0, -1.0],
        [-2.0, 1.0],
    ];
    let d = defect(&[eight]);
    assert_eq!(
        d,
        PolygonDefect::CrossingAtVertex {
            rings: [0, 0],
            vertices: [0, 3],
            at: [0.0, 0.0]
        }
    );
    assert!(
        d.to_string().contains("ring 0 crosses itself at (0, 0)"),
        "{d}"
    );
    let big = vec![[-9.0, -9.0], [9.0, -9.0], [9.0, 9.0], [-9.0, 9.0]];
    // Two holes through (0, 0), the second's wedge inside the first's: no edges cross, the
    // passes do.
    let d = defect(&[
        big,
        vec![[0.0, 0.0], [4.0, -2.0], [4.0, 2.0]],
        vec![[2.0, 0.5], [0.0, 0.0], [2.0, -0.5]],
    ]);
    assert_eq!(
        d,
        PolygonDefect::CrossingAtVertex {
            rings: [1, 2],
            vertices: [0, 1],
            at: [0.0, 0.0]
        }
    );
    assert!(d
        .to_string()
        .contains("rings 1 and 2 cross at their common vertex (0, 0)"));
    // No area: every vertex on one line (spikes removed first would leave too few).
    let flat = vec![[0.0, 0.0], [1.0, 1.0], [3.0, 3.0], [2.0, 2.0]];
    let d = defect(&[flat]);
    assert_eq!(d, PolygonDefect::Collinear { ring: 0 });
    assert_eq!(
        d.to_string(),
        "ring 0 has no area: it lies on one line (zero-width spikes aside)"
    );
    // Holes outside the outer ring and inside another hole, named by ring and position.
    let far = vec![[10.0, 10.0], [11.0, 10.0], [11.0, 11.0]];
    let d = defect(&[sq.clone(), vec![[1.0, 1.0], [2.0, 1.0], [1.0, 2.0]], far]);
    assert_eq!(d, PolygonDefect::HoleOutside { hole: 2, vertex: 0 });
    assert!(d
        .to_string()
        .contains("hole ring 2 lies outside the outer ring"));
    let ring_hole = vec![[0.5, 0.5], [3.5, 0.5], [3.5, 3.5], [0.5, 3.5]];
    let inner = vec![[1.0, 1.0], [2.0, 1.0], [2.0, 2.0]];
    let d = defect(&[sq.clone(), ring_hole, inner]);
    assert_eq!(
        d,
        PolygonDefect::HoleInHole {
            hole: 2,
            vertex: 0,
            other: 1
        }
    );
    // Every message is one line.
    for e in [
        Error::InvalidPolygon(d),
        triangulate(&[vec![[0.0, 0.0], [1.0, 0.0]]]).expect_err("two vertices"),
    ] {
        assert!(!e.to_string().contains('\n'), "{e}");
    }
}

/// earcut's water2 (area 7.6e6) was refused as "the outer ring has no area": its lowest vertex
/// (−128, −128) is where the ring, clipped at a map tile's border, runs back along x = −128.
/// The refusal names that: ring 0's edge from position 1004 to 0 and its edge from 0 (three
/// repeated copies, positions 0 to 2) to 3 run along each other up to (−128, 1998).
#[test]
fn water2_is_refused_for_its_overlap_not_for_no_area() {
    let Some(path) = crate::data_path("earcut/fixtures/water2.json") else {
        return;
    };
    let text = std::fs::read_to_string(path).expect("readable fixture");
    let rings: Vec<Vec<P>> = serde_json::from_str::<Vec<Vec<[f64; 2]>>>(&text).expect("rings");
    assert_eq!(
        defect(&rings),
        PolygonDefect::Overlap {
            edges: [edge(0, 1004, 0), edge(0, 0, 3)],
            from: [-128.0, -128.0],
            to: [-128.0, 1998.0]
        }
    );
}

#[test]
fn earcut_fixtures() {
    let Some(dir) = crate::data_path("earcut/fixtures") else {
        return;
    };
    let entries = std::fs::read_dir(&dir).expect("readable fixture folder");
    let mut names: Vec<_> = entries.flatten().map(|e| e.path()).collect();
    names.sort();
    let (mut ok, mut refused) = (Vec::new(), Vec::new());
    for path in names {
        let text = std::fs::read_to_string(&path).expect("readable fixture");
        let rings: Vec<Vec<P>> = serde_json::from_str::<Vec<Vec<Vec<f64>>>>(&text)
            .expect("rings of points")
            .into_iter()
            .map(|ring| ring.into_iter().map(|p| [p[0], p[1]]).collect())
            .collect();
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("?")
            .to_string();
        match triangulate(&rings) {
            Ok(_) => {
                check(&rings);
                ok.push(name);
            }
            Err(e) => refused.push(format!("{name}: {e}")),
        }
    }
    println!(
        "earcut fixtures: {} triangulated, {} refused",
        ok.len(),
        refused.len()
    );
    println!("  triangulated: {ok:?}");
    for r in &refused {
        println!("  refused {r}");
    }
    // The refused ones have crossing edges (checked by hand for water: edges 1532–1533 and
    // 1542–1543 cross), collinear overlaps, or no area; earcut answers them approximately.
    for must in [
        "building",
        "dude",
        "earcut",
        "hilbert",
        "eberly-3",
        "eberly-6",
        "rain",
        "water-huge3",
        "hole-touching-outer",
        "touching-holes",
        "touching-holes6",
        "self-tangent-4",
        "self-touching",
        "hourglass",
    ] {
        assert!(
            ok.iter().any(|n| n == must),
            "{must} should triangulate: {refused:?}"
        );
    }
}
