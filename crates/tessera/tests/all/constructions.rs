//! The lecture's constructions (scan, split, incremental, greedy): exact validity on random
//! and degenerate sets, greedy against a brute-force greedy, real data.
//!
//! Timings: `cargo test --release -p tessera --test all constructions::timings -- --ignored --nocapture`.

use crate::data_path;
use std::collections::{BTreeSet, HashSet};

use tessera::hull::{convex_hull_with, Algorithm, HullOptions};
use tessera::predicates::{cmp_dist2, orient2d, Orientation};
use tessera::triangulate::{triangulate, Method};
use tessera::triangulation::NONE;
use tessera::Triangulation;
use tessera_testing::gen2;
use tessera_testing::rng::Rng;

const METHODS: [Method; 4] = [
    Method::Scan,
    Method::Split,
    Method::Incremental,
    Method::Greedy,
];

/// Exact validity of `t` as a triangulation of `pts`; the pairwise overlap test only for
/// `t.triangles().len() <= overlap_limit`.
fn check(pts: &[[f64; 2]], t: &Triangulation, overlap_limit: usize) {
    let n = pts.len();
    assert_eq!(t.num_points(), n);
    assert_eq!(t.duplicates(), tessera::input::duplicates(pts).as_slice());
    let dropped: HashSet<u32> = t.duplicates().iter().map(|d| d[0]).collect();
    let distinct: Vec<u32> = (0..n as u32).filter(|i| !dropped.contains(i)).collect();
    let m = distinct.len();
    let tris = t.triangles();
    let he = t.halfedges();
    assert_eq!(he.len(), 3 * tris.len());
    let p = |i: u32| pts[i as usize];
    let collinear = m < 3
        || distinct[2..]
            .iter()
            .all(|&i| orient2d(p(distinct[0]), p(distinct[1]), p(i)) == Orientation::Collinear);
    if collinear {
        assert!(tris.is_empty());
        let mut want = distinct.clone();
        want.sort_by(|&a, &b| {
            let (a, b) = (p(a), p(b));
            a[1].partial_cmp(&b[1])
                .unwrap()
                .then(a[0].partial_cmp(&b[0]).unwrap())
        });
        assert_eq!(t.hull(), want.as_slice());
        return;
    }
    // Counter-clockwise, non-degenerate triangles on distinct kept points.
    let mut used = vec![false; n];
    for tri in tris {
        assert_eq!(
            orient2d(p(tri[0]), p(tri[1]), p(tri[2])),
            Orientation::Ccw,
            "{tri:?}"
        );
        for &v in tri {
            assert!(!dropped.contains(&v));
            used[v as usize] = true;
        }
    }
    for &v in &distinct {
        assert!(used[v as usize], "point {v} is not a vertex");
    }
    // Half-edge symmetry; the directed edges are unique (manifold).
    let mut directed = HashSet::new();
    let mut boundary = 0;
    for e in 0..he.len() {
        let (a, b) = (tris[e / 3][e % 3], tris[e / 3][(e % 3 + 1) % 3]);
        assert!(directed.insert((a, b)), "directed edge {a}->{b} twice");
        let o = he[e];
        if o == NONE {
            boundary += 1;
        } else {
            let o = o as usize;
            assert_eq!(he[o] as usize, e);
            let (c, d) = (tris[o / 3][o % 3], tris[o / 3][(o % 3 + 1) % 3]);
            assert_eq!((c, d), (b, a));
        }
    }
    // Hull = the convex hull with collinear points; the boundary half-edges are its edges.
    let hull = convex_hull_with(
        pts,
        HullOptions {
            algorithm: Algorithm::Monotone,
            keep_collinear: true,
        },
    )
    .unwrap();
    assert_eq!(t.hull(), hull.as_slice());
    let h = hull.len();
    assert_eq!(boundary, h);
    for k in 0..h {
        let (a, b) = (hull[k], hull[(k + 1) % h]);
        assert!(directed.contains(&(a, b)), "hull edge {a}->{b} missing");
    }
    // Counting identities.
    assert_eq!(tris.len(), 2 * m - 2 - h);
    let edges = (he.len() + boundary) / 2;
    assert_eq!(edges, 3 * m - 3 - h);
    if tris.len() <= overlap_limit {
        for (i, s) in tris.iter().enumerate() {
            for u in &tris[i + 1..] {
                assert!(
                    separated(pts, s, u) || separated(pts, u, s),
                    "{s:?} overlaps {u:?}"
                );
            }
        }
    }
}

/// Whether an edge line of the counter-clockwise triangle `s` has all of `u` on its closed
/// right side: then the interiors are disjoint (for two triangles such an edge exists in one
/// of them whenever the interiors are disjoint).
fn separated(pts: &[[f64; 2]], s: &[u32; 3], u: &[u32; 3]) -> bool {
    (0..3).any(|k| {
        let (a, b) = (pts[s[k] as usize], pts[s[(k + 1) % 3] as usize]);
        u.iter()
            .all(|&v| orient2d(a, b, pts[v as usize]) != Orientation::Ccw)
    })
}

fn check_all(pts: &[[f64; 2]], overlap_limit: usize) {
    for m in METHODS {
        let t = triangulate(pts, m).unwrap_or_else(|e| panic!("{m:?}: {e}"));
        check(pts, &t, overlap_limit);
    }
}

/// Small integer sets: many exact collinear and cocircular configurations.
fn tiny_integer(n: usize, range: u64, seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    (0..n)
        .map(|_| [r.below(range) as f64, r.below(range) as f64])
        .collect()
}

#[test]
fn random_small_sets() {
    for seed in 0..1500u64 {
        let n = 3 + (seed % 28) as usize;
        check_all(&gen2::uniform(n, seed), usize::MAX);
    }
}

#[test]
fn tiny_integer_sets() {
    for seed in 0..3000u64 {
        let n = 1 + (seed % 20) as usize;
        let range = 2 + seed % 5;
        check_all(&tiny_integer(n, range, seed), usize::MAX);
    }
}

#[test]
fn degenerate_families() {
    type Gen = fn(usize, u64) -> Vec<[f64; 2]>;
    let families: [(&str, Gen); 12] = [
        ("grid", gen2::grid),
        ("collinear", gen2::collinear),
        ("cocircular", gen2::cocircular),
        ("circle", gen2::circle),
        ("all_equal", gen2::all_equal),
        ("on_hull_edges", gen2::on_hull_edges),
        ("duplicates", gen2::duplicates),
        ("mixed", gen2::mixed),
        ("gaussian", gen2::gaussian),
        ("axes", gen2::axes),
        ("centred_grid", gen2::centred_grid),
        ("on_hull_edges ±0", |n, s| {
            gen2::signed_zeros(&gen2::on_hull_edges(n, s), s)
        }),
    ];
    for (name, g) in families {
        for seed in 0..60u64 {
            for n in [1usize, 2, 3, 4, 5, 8, 13, 25, 40] {
                let pts = g(n, seed);
                for m in METHODS {
                    let t = triangulate(&pts, m).unwrap_or_else(|e| panic!("{name} {m:?}: {e}"));
                    check(&pts, &t, 2000);
                }
            }
        }
    }
    for r in 1..12 {
        check_all(&gen2::lattice_circle(r), 2000);
    }
}

/// Many points on rays from the lowest point: the fan has degenerate triangles to avoid.
#[test]
fn rays_from_the_lowest_point() {
    let mut r = Rng::new(5);
    for case in 0..400 {
        let mut pts = vec![[0.0, 0.0]];
        let rays = 1 + case % 5;
        for _ in 0..rays {
            let (dx, dy) = (r.below(7) as f64 - 3.0, r.below(4) as f64);
            let (dx, dy) = if dy == 0.0 {
                (dx.abs().max(1.0), 0.0)
            } else {
                (dx, dy)
            };
            for k in 1..=(1 + r.below(5)) {
                pts.push([dx * k as f64, dy * k as f64]);
            }
        }
        // A few extra points, sometimes on the same rays.
        for _ in 0..r.below(4) {
            pts.push([r.below(9) as f64 - 4.0, r.below(5) as f64]);
        }
        let mut r2 = Rng::new(case as u64);
        for i in (1..pts.len()).rev() {
            pts.swap(i, r2.below(i as u64 + 1) as usize);
        }
        check_all(&pts, usize::MAX);
    }
}

#[test]
fn extreme_scales() {
    for seed in 0..80u64 {
        let base = tiny_integer(3 + (seed % 15) as usize, 4, seed);
        let uni = gen2::uniform(3 + (seed % 20) as usize, seed);
        for (scale, off) in [(1e-300, 0.0), (1e300, 0.0), (1e-300, 1e-290), (1.0, 1e15)] {
            check_all(&gen2::scaled(&base, scale, off), usize::MAX);
            check_all(&gen2::scaled(&uni, scale, off), usize::MAX);
        }
    }
}

#[test]
fn errors_not_panics() {
    for m in METHODS {
        assert!(matches!(
            triangulate(&[], m),
            Err(tessera::Error::TooFewPoints { .. })
        ));
        assert_eq!(
            triangulate(&[[0.0, 0.0], [f64::NAN, 1.0]], m),
            Err(tessera::Error::NonFinite { index: 1 })
        );
        assert_eq!(
            triangulate(&[[0.0, f64::INFINITY]], m),
            Err(tessera::Error::NonFinite { index: 0 })
        );
        let one = triangulate(&[[1.0, 2.0]], m).unwrap();
        assert_eq!(one.hull(), &[0]);
        let dup = triangulate(&[[1.0, 2.0], [1.0, 2.0], [-0.0, 0.0], [0.0, 0.0]], m).unwrap();
        assert_eq!(dup.hull(), &[2, 0]);
        assert_eq!(dup.duplicates(), &[[1, 0], [3, 2]]);
    }
}

/// The greedy triangulation by its definition: every pair by (exact length, indices), taken
/// when it meets no taken segment except at a shared endpoint and passes through no point.
fn brute_greedy(pts: &[[f64; 2]]) -> BTreeSet<[u32; 2]> {
    let dropped: HashSet<u32> = tessera::input::duplicates(pts)
        .iter()
        .map(|d| d[0])
        .collect();
    let ids: Vec<u32> = (0..pts.len() as u32)
        .filter(|i| !dropped.contains(i))
        .collect();
    let p = |i: u32| pts[i as usize];
    let mut pairs = Vec::new();
    for (k, &a) in ids.iter().enumerate() {
        for &b in &ids[k + 1..] {
            pairs.push([a, b]);
        }
    }
    pairs.sort_by(|x, y| cmp_dist2(p(x[0]), p(x[1]), p(y[0]), p(y[1])).then(x.cmp(y)));
    let mut taken: Vec<[u32; 2]> = Vec::new();
    for [a, b] in pairs {
        // No point strictly inside the segment.
        if ids
            .iter()
            .any(|&c| c != a && c != b && on_open_segment(p(a), p(b), p(c)))
        {
            continue;
        }
        let ok = taken.iter().all(|&[c, d]| {
            let shared = [a, b].iter().filter(|v| **v == c || **v == d).count();
            if shared > 0 {
                // Sharing an endpoint: meeting elsewhere means overlapping, i.e. the far
                // endpoint of one lies on the other.
                !(on_open_segment(p(a), p(b), p(c))
                    || on_open_segment(p(a), p(b), p(d))
                    || on_open_segment(p(c), p(d), p(a))
                    || on_open_segment(p(c), p(d), p(b)))
            } else {
                !segments_meet(p(a), p(b), p(c), p(d))
            }
        });
        if ok {
            taken.push([a, b]);
        }
    }
    taken.into_iter().collect()
}

fn on_open_segment(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> bool {
    orient2d(a, b, c) == Orientation::Collinear
        && c != a
        && c != b
        && (a[0].min(b[0])..=a[0].max(b[0])).contains(&c[0])
        && (a[1].min(b[1])..=a[1].max(b[1])).contains(&c[1])
}

fn segments_meet(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let s = |o: Orientation| match o {
        Orientation::Ccw => 1,
        Orientation::Cw => -1,
        Orientation::Collinear => 0,
    };
    let (d1, d2) = (s(orient2d(a, b, c)), s(orient2d(a, b, d)));
    let (d3, d4) = (s(orient2d(c, d, a)), s(orient2d(c, d, b)));
    if d1 * d2 < 0 && d3 * d4 < 0 {
        return true;
    }
    let on = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        orient2d(a, b, c) == Orientation::Collinear
            && (a[0].min(b[0])..=a[0].max(b[0])).contains(&c[0])
            && (a[1].min(b[1])..=a[1].max(b[1])).contains(&c[1])
    };
    on(a, b, c) || on(a, b, d) || on(c, d, a) || on(c, d, b)
}

fn edge_set(t: &Triangulation) -> BTreeSet<[u32; 2]> {
    let mut s = BTreeSet::new();
    for tri in t.triangles() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            s.insert([a.min(b), a.max(b)]);
        }
    }
    s
}

#[test]
fn greedy_matches_brute_force() {
    for seed in 0..700u64 {
        let n = 3 + (seed % 22) as usize;
        let pts = match seed % 4 {
            0 => gen2::uniform(n, seed),
            1 => tiny_integer(n, 2 + seed % 5, seed),
            2 => gen2::grid(n, seed),
            _ => gen2::mixed(n, seed),
        };
        // The extreme scales make the floating-point sort keys underflow or overflow, so the
        // exact re-sort of near ties decides everything.
        let (scale, off) =
            [(1.0, 0.0), (1e-300, 0.0), (1e300, 0.0), (1.0, 1e15)][(seed / 4 % 4) as usize];
        let scaled = gen2::scaled(&pts, scale, off);
        // (mixed sets already hold huge coordinates: keep those unscaled when they overflow)
        let pts = if scaled.iter().flatten().all(|c| c.is_finite()) {
            scaled
        } else {
            pts
        };
        let t = triangulate(&pts, Method::Greedy).unwrap();
        check(&pts, &t, usize::MAX);
        if !t.triangles().is_empty() {
            assert_eq!(edge_set(&t), brute_greedy(&pts), "seed {seed}");
        }
    }
    for (name, pts) in [
        ("cocircular", gen2::cocircular(20, 3)),
        ("lattice_circle", gen2::lattice_circle(5)),
        ("on_hull_edges", gen2::on_hull_edges(25, 4)),
        ("duplicates", gen2::duplicates(25, 5)),
    ] {
        let t = triangulate(&pts, Method::Greedy).unwrap();
        check(&pts, &t, usize::MAX);
        assert_eq!(edge_set(&t), brute_greedy(&pts), "{name}");
    }
}

/// Larger degenerate sets: every check but the quadratic overlap test.
#[test]
fn larger_degenerate_sets() {
    let sets = [
        ("grid", gen2::grid(3000, 1)),
        ("on_hull_edges", gen2::on_hull_edges(3000, 2)),
        ("duplicates", gen2::duplicates(3000, 3)),
        ("cocircular", gen2::cocircular(1000, 4)),
        ("lattice_circle", gen2::lattice_circle(60)),
        ("mixed", gen2::mixed(3000, 5)),
        ("tiny", tiny_integer(3000, 30, 6)),
    ];
    for (name, pts) in &sets {
        for m in [Method::Scan, Method::Split, Method::Incremental] {
            let t = triangulate(pts, m).unwrap_or_else(|e| panic!("{name} {m:?}: {e}"));
            check(pts, &t, 0);
        }
        let small = &pts[..pts.len().min(600)];
        check(small, &triangulate(small, Method::Greedy).unwrap(), 0);
    }
}

fn read_rbox(path: &str) -> Vec<[f64; 2]> {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .skip(2)
        .filter_map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            (v.len() == 2).then(|| [v[0], v[1]])
        })
        .collect()
}

fn read_json(path: &str) -> Vec<[f64; 2]> {
    let v: Vec<Vec<f64>> = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    v.into_iter().map(|p| [p[0], p[1]]).collect()
}

#[test]
fn real_data() {
    let mut sets: Vec<(String, Vec<[f64; 2]>)> = Vec::new();
    for f in [
        "circle_1000_2d",
        "lattice_rotated_100_2d",
        "near_dup_100_2d",
        "regular_polygon_100_2d",
        "square_boundary_1000_2d",
        "square_diamond_2d",
        "square_near_boundary_1000_2d",
        "square_plus_center_2d",
        "square_random_1000_2d",
    ] {
        if let Some(p) = data_path(&format!("qhull-rbox/{f}.txt")) {
            sets.push((f.to_string(), read_rbox(&p)));
        }
    }
    for f in [
        "delaunator/fixtures/issue13",
        "delaunator/fixtures/issue43",
        "delaunator/fixtures/issue44",
        "delaunator/fixtures/robustness1",
        "delaunator/fixtures/robustness2",
        "delaunator/fixtures/robustness3",
        "delaunator/fixtures/robustness4",
        "delaunator/fixtures/ukraine",
        "delaunator-rs/fixtures/grid",
        "delaunator-rs/fixtures/issue10",
        "delaunator-rs/fixtures/issue11js",
        "delaunator-rs/fixtures/issue24",
        "delaunator-rs/fixtures/issue24js",
        "delaunator-rs/fixtures/robust2",
        "delaunator-rs/fixtures/robust6",
    ] {
        if let Some(p) = data_path(&format!("{f}.json")) {
            sets.push((f.to_string(), read_json(&p)));
        }
    }
    for (name, pts) in &sets {
        for m in METHODS {
            let t = triangulate(pts, m).unwrap_or_else(|e| panic!("{name} {m:?}: {e}"));
            check(pts, &t, 300);
        }
    }
    // ukraine: 867 distinct points, 21 on the hull, so 2·867 − 2 − 21 = 1711 triangles.
    if let Some(p) = data_path("delaunator/fixtures/ukraine.json") {
        let t = triangulate(&read_json(&p), Method::Scan).unwrap();
        assert_eq!(t.triangles().len(), 1711);
    }
}

#[test]
#[ignore = "timings; run with --release -- --ignored --nocapture"]
fn timings() {
    for n in [10_000usize, 100_000] {
        let pts = gen2::uniform(n, 1);
        for m in [Method::Scan, Method::Split, Method::Incremental] {
            let t0 = std::time::Instant::now();
            let t = triangulate(&pts, m).unwrap();
            let dt = t0.elapsed();
            println!(
                "{m:?} uniform n={n}: {:?} ({} triangles)",
                dt,
                t.triangles().len()
            );
            check(&pts, &t, 0);
        }
    }
    for (name, pts) in [
        ("grid", gen2::grid(100_000, 1)),
        ("circle", gen2::circle(100_000, 1)),
        ("on_hull_edges", gen2::on_hull_edges(100_000, 1)),
    ] {
        for m in [Method::Scan, Method::Split, Method::Incremental] {
            let t0 = std::time::Instant::now();
            let t = triangulate(&pts, m).unwrap();
            println!(
                "{m:?} {name} n=100000: {:?} ({} triangles)",
                t0.elapsed(),
                t.triangles().len()
            );
            check(&pts, &t, 0);
        }
    }
    for n in [1000usize, 2000, 5000] {
        let pts = gen2::uniform(n, 1);
        let t0 = std::time::Instant::now();
        let t = triangulate(&pts, Method::Greedy).unwrap();
        println!(
            "Greedy uniform n={n}: {:?} ({} triangles)",
            t0.elapsed(),
            t.triangles().len()
        );
        check(&pts, &t, 0);
    }
    for (name, pts) in [
        ("grid", gen2::grid(5000, 1)),
        (
            "uniform scaled 1e-300",
            gen2::scaled(&gen2::uniform(2000, 1), 1e-300, 0.0),
        ),
    ] {
        let t0 = std::time::Instant::now();
        let t = triangulate(&pts, Method::Greedy).unwrap();
        println!(
            "Greedy {name} n={}: {:?} ({} triangles)",
            pts.len(),
            t0.elapsed(),
            t.triangles().len()
        );
        check(&pts, &t, 0);
    }
}

/// Triangles as a set of vertex triples rotated to start at the smallest, through `map`.
fn normalized(t: &Triangulation, map: &[u32]) -> BTreeSet<[u32; 3]> {
    t.triangles()
        .iter()
        .map(|tri| {
            let v = tri.map(|i| map[i as usize]);
            let k = (0..3).min_by_key(|&k| v[k]).unwrap();
            [v[k], v[(k + 1) % 3], v[(k + 2) % 3]]
        })
        .collect()
}

/// Every construction depends on the point set only (no ties in general position), not on
/// the input order: the sorts are total orders and the split's walk only finds the unique
/// containing triangle.
#[test]
fn independent_of_input_order() {
    for seed in 0..200u64 {
        let pts = gen2::uniform(5 + (seed % 40) as usize, seed);
        let mut perm: Vec<u32> = (0..pts.len() as u32).collect();
        let mut r = Rng::new(seed + 1000);
        for i in (1..perm.len()).rev() {
            perm.swap(i, r.below(i as u64 + 1) as usize);
        }
        // shuffled[j] = pts[perm[j]]
        let shuffled: Vec<[f64; 2]> = perm.iter().map(|&i| pts[i as usize]).collect();
        let id: Vec<u32> = (0..pts.len() as u32).collect();
        for m in METHODS {
            let a = triangulate(&pts, m).unwrap();
            let b = triangulate(&shuffled, m).unwrap();
            assert_eq!(
                normalized(&a, &id),
                normalized(&b, &perm),
                "{m:?} seed {seed}"
            );
        }
    }
}

/// The brute-force overlap test itself: it must see overlaps, touching is not overlapping.
#[test]
fn overlap_test_detects_overlap() {
    let pts = [
        [0.0, 0.0],
        [2.0, 0.0],
        [2.0, 2.0],
        [0.0, 2.0],
        [1.0, 1.0],
        [3.0, 0.0],
    ];
    let (a, b, c) = ([0u32, 1, 2], [0u32, 2, 3], [0u32, 1, 4]);
    // Sharing the diagonal 0-2: disjoint interiors.
    assert!(separated(&pts, &a, &b) || separated(&pts, &b, &a));
    // [0, 1, 4] lies inside [0, 1, 2].
    assert!(!separated(&pts, &a, &c) && !separated(&pts, &c, &a));
    // Sharing only the vertex 1 with a triangle to the right.
    let d = [1u32, 5, 2];
    assert!(separated(&pts, &a, &d) || separated(&pts, &d, &a));
}

/// Lawson from every construction ends at the Delaunay triangulation; in general position
/// (random reals: no four cocircular points) it is unique, so all equal the production one.
#[test]
fn lawson_from_every_construction_reaches_delaunay() {
    use tessera::triangulate::lawson;
    let canon = |t: &tessera::Triangulation| {
        let mut v: Vec<[u32; 3]> = t
            .triangles()
            .iter()
            .map(|&[a, b, c]| {
                // Rotate so the smallest index comes first (orientation kept).
                if a < b && a < c {
                    [a, b, c]
                } else if b < c {
                    [b, c, a]
                } else {
                    [c, a, b]
                }
            })
            .collect();
        v.sort_unstable();
        v
    };
    for seed in 0..150u64 {
        let n = 3 + (seed as usize % 60);
        let pts = tessera_testing::gen2::uniform(n, seed);
        let want = tessera::delaunay::triangulate(&pts).unwrap();
        for from in [
            Method::Scan,
            Method::Split,
            Method::Incremental,
            Method::Greedy,
        ] {
            let (t, _flips) = lawson(&pts, from).unwrap();
            tessera::validate::validate_delaunay(&pts, &t).unwrap();
            assert_eq!(canon(&t), canon(&want), "seed {seed}, from {from:?}");
        }
        let via_method = triangulate(&pts, Method::Lawson).unwrap();
        assert_eq!(canon(&via_method), canon(&want));
        assert_eq!(
            canon(&triangulate(&pts, Method::Delaunay).unwrap()),
            canon(&want)
        );
    }
}
