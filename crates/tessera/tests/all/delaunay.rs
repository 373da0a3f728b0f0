//! `tessera::delaunay::triangulate`: exact structural validation, a brute-force empty-circle
//! oracle on thousands of small random and degenerate sets, order independence of the
//! cocircular tie rule, extreme scales, and the real data in ../shared/data.
//!
//! Heavy checks run in release: `cargo test --release -p tessera --test all delaunay`.
//! The timing report is `#[ignore]`d:
//! `cargo test --release -p tessera --test all delaunay::timing -- --ignored --nocapture`.

use crate::data_text;
use proptest::prelude::*;
use std::collections::{HashMap, HashSet};
use tessera::delaunay::triangulate;
use tessera::hull::{convex_hull_with, Algorithm, HullOptions};
use tessera::predicates::{incircle, orient2d, CircleSide, Orientation};
use tessera::triangulation::{next, NONE};
use tessera::{Error, Triangulation};
use tessera_testing::{gen2, rng::Rng};

fn lowest(points: &[[f64; 2]], ids: impl Iterator<Item = u32>) -> Option<u32> {
    ids.min_by(|&i, &j| {
        let (p, q) = (points[i as usize], points[j as usize]);
        (p[1] + 0.0)
            .total_cmp(&(q[1] + 0.0))
            .then((p[0] + 0.0).total_cmp(&(q[0] + 0.0)))
    })
}

/// Exact structural check of a triangulation of `points`; returns the distinct point ids.
fn check_structure(points: &[[f64; 2]], t: &Triangulation) -> Vec<u32> {
    let n = points.len();
    assert_eq!(t.num_points(), n);
    // Duplicates: exactly the input's, and only kept indices are vertices.
    assert_eq!(
        t.duplicates(),
        tessera::input::duplicates(points).as_slice()
    );
    let dropped: HashSet<u32> = t.duplicates().iter().map(|d| d[0]).collect();
    let distinct: Vec<u32> = (0..n as u32).filter(|i| !dropped.contains(i)).collect();
    let tris = t.triangles();
    let he = t.halfedges();
    assert_eq!(he.len(), 3 * tris.len());
    let v = |e: u32| tris[(e / 3) as usize][(e % 3) as usize];
    let mut used = HashSet::new();
    for tri in tris {
        for &x in tri {
            assert!(!dropped.contains(&x), "dropped duplicate {x} used");
            used.insert(x);
        }
        let [a, b, c] = tri.map(|i| points[i as usize]);
        assert_eq!(
            orient2d(a, b, c),
            Orientation::Ccw,
            "triangle {tri:?} not strictly CCW"
        );
    }
    // Twins are symmetric and join the same two vertices in opposite directions.
    let mut boundary: HashMap<u32, u32> = HashMap::new();
    let mut edges = HashSet::new();
    for e in 0..he.len() as u32 {
        let (a, b) = (v(e), v(next(e)));
        assert!(edges.insert((a, b)), "directed edge {a}->{b} twice");
        let f = he[e as usize];
        if f == NONE {
            assert!(
                boundary.insert(a, b).is_none(),
                "two boundary edges from {a}"
            );
        } else {
            assert_eq!(he[f as usize], e);
            assert_eq!((v(f), v(next(f))), (b, a));
        }
    }
    let hull = t.hull();
    if tris.is_empty() {
        // All collinear: the distinct points along the line from the lowest.
        assert_eq!(hull.len(), distinct.len());
        let mut sorted = distinct.clone();
        sorted.sort_by(|&i, &j| {
            let (p, q) = (points[i as usize], points[j as usize]);
            (p[1] + 0.0)
                .total_cmp(&(q[1] + 0.0))
                .then((p[0] + 0.0).total_cmp(&(q[0] + 0.0)))
        });
        assert_eq!(hull, sorted.as_slice());
        for w in distinct.windows(3) {
            let [a, b, c] = [w[0], w[1], w[2]].map(|i| points[i as usize]);
            assert_eq!(orient2d(a, b, c), Orientation::Collinear);
        }
        return distinct;
    }
    // Every distinct point is a vertex; counting identities.
    assert_eq!(used.len(), distinct.len(), "some distinct point unused");
    let (nd, h) = (distinct.len(), hull.len());
    assert_eq!(tris.len(), 2 * nd - 2 - h, "t = 2n - 2 - h");
    assert_eq!(
        (he.len() + boundary.len()) / 2,
        3 * nd - 3 - h,
        "e = 3n - 3 - h"
    );
    // The boundary edges form exactly the hull cycle, which starts at the lowest point and
    // equals the independent convex hull with collinear points kept.
    assert_eq!(boundary.len(), h);
    for k in 0..h {
        assert_eq!(
            boundary.get(&hull[k]),
            Some(&hull[(k + 1) % h]),
            "hull edge {k}"
        );
    }
    assert_eq!(Some(hull[0]), lowest(points, distinct.iter().copied()));
    let reference = convex_hull_with(
        points,
        HullOptions {
            algorithm: Algorithm::Monotone,
            keep_collinear: true,
        },
    )
    .expect("valid input");
    assert_eq!(
        hull,
        reference.as_slice(),
        "hull differs from the convex hull: {:?} vs {:?}",
        points[hull[0] as usize],
        points[reference[0] as usize]
    );
    distinct
}

/// Local Delaunay: no interior edge has its opposite apex strictly inside the circle.
fn check_local_delaunay(points: &[[f64; 2]], t: &Triangulation) {
    let tris = t.triangles();
    let he = t.halfedges();
    for e in 0..he.len() {
        let f = he[e];
        if f == NONE {
            continue;
        }
        let tri = tris[e / 3];
        let apex = tris[f as usize / 3][(f as usize % 3 + 2) % 3];
        let [a, b, c] = tri.map(|i| points[i as usize]);
        assert_ne!(
            incircle(a, b, c, points[apex as usize]),
            CircleSide::Inside,
            "edge {e} not locally Delaunay"
        );
    }
}

/// Brute-force oracle: no distinct point strictly inside any circumcircle.
fn check_empty_circles(points: &[[f64; 2]], t: &Triangulation, distinct: &[u32]) {
    for tri in t.triangles() {
        let [a, b, c] = tri.map(|i| points[i as usize]);
        for &d in distinct {
            assert_ne!(
                incircle(a, b, c, points[d as usize]),
                CircleSide::Inside,
                "point {d} inside the circle of {tri:?}"
            );
        }
    }
}

/// The full check: structure plus the brute-force empty-circle oracle.
fn check(points: &[[f64; 2]]) -> Triangulation {
    let t = triangulate(points).expect("valid input");
    let distinct = check_structure(points, &t);
    check_empty_circles(points, &t, &distinct);
    t
}

/// The triangles as coordinate triples, each rotated to start at its smallest vertex (bits of
/// x then y), sorted: equal for two triangulations of the same point set up to relabelling.
fn canonical(points: &[[f64; 2]], t: &Triangulation) -> Vec<[[u64; 2]; 3]> {
    let key = |i: u32| points[i as usize].map(|c| (c + 0.0).to_bits());
    let mut out: Vec<[[u64; 2]; 3]> = t
        .triangles()
        .iter()
        .map(|tri| {
            let k = tri.map(key);
            let m = (0..3).min_by_key(|&i| k[i]).unwrap_or(0);
            [k[m], k[(m + 1) % 3], k[(m + 2) % 3]]
        })
        .collect();
    out.sort_unstable();
    out
}

fn shuffled(points: &[[f64; 2]], seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    let mut v = points.to_vec();
    for i in (1..v.len()).rev() {
        let j = r.below(i as u64 + 1) as usize;
        v.swap(i, j);
    }
    v
}

/// Order independence: shuffles (and a reversal) give the same triangles by coordinates.
fn check_order_independent(points: &[[f64; 2]], seed: u64) {
    let base = canonical(points, &triangulate(points).expect("valid input"));
    let mut rev = points.to_vec();
    rev.reverse();
    assert_eq!(canonical(&rev, &triangulate(&rev).expect("valid")), base);
    for s in 0..3 {
        let p = shuffled(points, seed * 7 + s);
        let t = triangulate(&p).expect("valid input");
        assert_eq!(
            canonical(&p, &t),
            base,
            "shuffle {s} changed the triangulation"
        );
    }
}

type Family = fn(usize, u64) -> Vec<[f64; 2]>;

fn families() -> Vec<(&'static str, Family)> {
    vec![
        ("uniform", gen2::uniform),
        ("gaussian", gen2::gaussian),
        ("disk", gen2::disk),
        ("circle", gen2::circle),
        ("cocircular", gen2::cocircular),
        ("grid", gen2::grid),
        ("collinear", gen2::collinear),
        ("all_equal", gen2::all_equal),
        ("on_hull_edges", gen2::on_hull_edges),
        ("duplicates", gen2::duplicates),
        ("mixed", gen2::mixed),
        ("small_ints", small_ints),
        ("near_line", near_line),
        ("near_circle", near_circle),
        ("axes", gen2::axes),
        ("centred_grid", gen2::centred_grid),
        ("grid ±0", |n, s| gen2::signed_zeros(&gen2::grid(n, s), s)),
        ("collinear ±0", |n, s| {
            gen2::signed_zeros(&gen2::collinear(n, s), s)
        }),
        ("on_hull_edges ±0", |n, s| {
            gen2::signed_zeros(&gen2::on_hull_edges(n, s), s)
        }),
    ]
}

/// Integer points in a 4 × 4 box: dense duplicates, collinear and cocircular subsets.
fn small_ints(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    (0..n)
        .map(|_| [r.below(4) as f64, r.below(4) as f64])
        .collect()
}

/// Points on the line y = x/3 (not representable) nudged by a few ulps either way.
fn near_line(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    (0..n)
        .map(|_| {
            let x = r.range(-1.0, 1.0);
            let y = x / 3.0;
            let bits = y.to_bits() as i64 + r.below(5) as i64 - 2;
            [x, f64::from_bits(bits as u64)]
        })
        .collect()
}

/// Points a few ulps off the unit circle.
fn near_circle(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    (0..n)
        .map(|_| {
            let a = r.range(0.0, std::f64::consts::TAU);
            let (x, y) = (a.cos(), a.sin());
            let bits = x.to_bits() as i64 + r.below(5) as i64 - 2;
            [f64::from_bits(bits as u64), y]
        })
        .collect()
}

#[test]
fn errors_and_tiny_inputs() {
    assert!(matches!(
        triangulate(&[]),
        Err(Error::TooFewPoints {
            needed: 1,
            found: 0
        })
    ));
    assert_eq!(
        triangulate(&[[0.0, 0.0], [f64::NAN, 1.0]]),
        Err(Error::NonFinite { index: 1 })
    );
    assert_eq!(
        triangulate(&[[0.0, f64::INFINITY]]),
        Err(Error::NonFinite { index: 0 })
    );
    let one = triangulate(&[[3.0, 4.0]]).expect("one point");
    assert!(one.triangles().is_empty());
    assert_eq!(one.hull(), &[0]);
    let two = triangulate(&[[1.0, 1.0], [0.0, 0.0], [1.0, 1.0]]).expect("two points");
    assert_eq!(two.hull(), &[1, 0]);
    assert_eq!(two.duplicates(), &[[2, 0]]);
    // delaunator's inline degenerate cases.
    let line = triangulate(&[[0.0, 0.0], [1.0, 0.0], [3.0, 0.0], [2.0, 0.0]]).expect("line");
    assert!(line.triangles().is_empty());
    assert_eq!(line.hull(), &[0, 1, 3, 2]);
    let tri = triangulate(&[[5.0, 5.0], [7.0, 5.0], [7.0, 6.0]]).expect("triangle");
    assert_eq!(tri.triangles().len(), 1);
    let mut v = tri.triangles()[0];
    let m = (0..3).min_by_key(|&k| v[k]).unwrap_or(0);
    v.rotate_left(m);
    assert_eq!(v, [0, 1, 2], "CCW, any rotation");
    // delaunator-rs issue 24: collinear hull points in order.
    let t = check(&[[0.0, 0.0], [1.0, -1.0], [1.0, 0.0], [1.0, 1.0]]);
    assert_eq!(t.hull(), &[1, 2, 3, 0]);
}

#[test]
fn unit_square_with_centre() {
    let pts = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.5, 0.5]];
    let t = check(&pts);
    assert_eq!(t.triangles().len(), 4);
    assert_eq!(t.hull(), &[0, 1, 2, 3]);
}

#[test]
fn small_random_and_degenerate_sets_against_oracle() {
    let mut cases = 0;
    for (name, gen) in families() {
        for seed in 0..150u64 {
            let n = 1 + (seed as usize * 7) % 40;
            let pts = gen(n, seed);
            let t = triangulate(&pts).unwrap_or_else(|e| panic!("{name} {seed}: {e}"));
            let distinct = check_structure(&pts, &t);
            check_empty_circles(&pts, &t, &distinct);
            cases += 1;
        }
    }
    assert!(cases >= 2000);
}

#[test]
fn extreme_scales_and_offsets() {
    let scales: [(f64, f64); 6] = [
        (1e-300, 0.0),
        (1e300, 0.0),
        (1.0, 1e15),
        (1e-10, 1e15),
        (1e-310, 0.0),
        (1e307, -1e308),
    ];
    for (name, gen) in families() {
        for seed in 0..12u64 {
            let base = gen(3 + seed as usize * 3, seed);
            for &(s, o) in &scales {
                let pts = gen2::scaled(&base, s, o);
                if pts.iter().any(|p| !p[0].is_finite() || !p[1].is_finite()) {
                    continue;
                }
                let t = triangulate(&pts).unwrap_or_else(|e| panic!("{name} {seed} {s}: {e}"));
                let distinct = check_structure(&pts, &t);
                check_empty_circles(&pts, &t, &distinct);
            }
        }
    }
    // Mixed magnitudes in one set.
    for seed in 0..20 {
        let mut r = Rng::new(seed);
        let pts: Vec<[f64; 2]> = (0..30)
            .map(|_| {
                let e = [1e-300, 1e-150, 1.0, 1e150, 1e300][r.below(5) as usize];
                [r.range(-1.0, 1.0) * e, r.range(-1.0, 1.0) * e]
            })
            .collect();
        check(&pts);
    }
}

#[test]
fn cocircular_and_grids_order_independent() {
    for r in [5i64, 25, 65, 325, 1105] {
        let pts = gen2::lattice_circle(r);
        let t = check(&pts);
        assert_eq!(t.triangles().len(), pts.len() - 2, "lattice circle {r}");
        assert_eq!(t.hull().len(), pts.len());
        check_order_independent(&pts, r as u64);
    }
    for (n, seed) in [(16, 1), (25, 2), (100, 3), (400, 4), (1000, 5)] {
        let pts = gen2::grid(n, seed);
        check(&pts);
        check_order_independent(&pts, seed);
    }
    for (name, gen) in families() {
        for seed in 0..40u64 {
            let pts = gen(4 + seed as usize % 30, seed);
            check_order_independent(&pts, seed);
        }
        let _ = name;
    }
    // A lattice circle plus its centre and a grid inside it.
    let mut pts = gen2::lattice_circle(65);
    pts.push([0.0, 0.0]);
    for x in -3..=3 {
        for y in -3..=3 {
            pts.push([x as f64 * 10.0, y as f64 * 10.0]);
        }
    }
    check(&pts);
    check_order_independent(&pts, 9);
}

#[test]
fn large_sets_locally_delaunay() {
    for (name, pts) in [
        ("uniform", gen2::uniform(100_000, 1)),
        ("gaussian", gen2::gaussian(50_000, 2)),
        ("grid", gen2::grid(50_000, 3)),
        ("circle", gen2::circle(20_000, 4)),
        ("cocircular", gen2::cocircular(972, 5)),
        ("duplicates", gen2::duplicates(20_000, 6)),
    ] {
        let t = triangulate(&pts).unwrap_or_else(|e| panic!("{name}: {e}"));
        check_structure(&pts, &t);
        check_local_delaunay(&pts, &t);
    }
}

fn read_json_points(path: &str) -> Option<Vec<[f64; 2]>> {
    let text = data_text(path)?;
    // Parsed by hand: `str::parse` rounds correctly, serde_json without `float_roundtrip`
    // can be an ulp off and would merge robustness1's near duplicates.
    let nums: Vec<f64> = text
        .split(|c: char| !(c.is_ascii_digit() || "+-.eE".contains(c)))
        .filter(|s| !s.is_empty())
        .map(|s| s.parse::<f64>().expect("fixture number"))
        .collect();
    assert_eq!(nums.len() % 2, 0, "{path}: odd number of coordinates");
    Some(nums.chunks(2).map(|c| [c[0], c[1]]).collect())
}

#[test]
fn delaunator_fixtures() {
    let expected: Option<serde_json::Value> = data_text("delaunator/delaunator-5.1.0-run.json")
        .map(|s| serde_json::from_str(&s).expect("delaunator run json"));
    for (dir, prefix, files) in [
        (
            "delaunator/fixtures/",
            "",
            &[
                "ukraine.json",
                "issue13.json",
                "issue43.json",
                "issue44.json",
                "robustness1.json",
                "robustness2.json",
                "robustness3.json",
                "robustness4.json",
            ][..],
        ),
        (
            "delaunator-rs/fixtures/",
            "rs:",
            &[
                "grid.json",
                "issue10.json",
                "issue11js.json",
                "issue24.json",
                "issue24js.json",
                "robust2.json",
                "robust6.json",
            ][..],
        ),
    ] {
        for f in files {
            let Some(pts) = read_json_points(&format!("{dir}{f}")) else {
                continue;
            };
            let t = check(&pts);
            check_order_independent(&pts, 3);
            if let Some(e) = expected
                .as_ref()
                .and_then(|e| e.get(format!("{prefix}{f}")))
            {
                assert_eq!(
                    Some(pts.len() - t.duplicates().len()),
                    e["unique"].as_u64().map(|u| u as usize),
                    "{f} unique"
                );
            }
            for s in [1e-9, 1e-2, 1e2, 1e9] {
                check(&gen2::scaled(&pts, s, 0.0));
            }
        }
    }
    if let Some(pts) = read_json_points("delaunator/fixtures/ukraine.json") {
        let t = triangulate(&pts).expect("ukraine");
        assert_eq!(t.triangles().len(), 1711);
        assert_eq!(t.hull().len(), 21);
    }
    if let Some(pts) = read_json_points("delaunator/fixtures/issue44.json") {
        let t = triangulate(&pts).expect("issue44");
        assert_eq!(t.triangles().len(), 5599);
        assert_eq!(t.hull().len(), 55);
    }
}

#[test]
fn scipy_degenerate_pointset() {
    let Some(text) = data_text("scipy-spatial/degenerate_pointset.csv") else {
        return;
    };
    let pts: Vec<[f64; 2]> = text
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let mut it = l
                .split(',')
                .map(|c| c.trim().parse::<f64>().expect("number"));
            [it.next().expect("x"), it.next().expect("y")]
        })
        .collect();
    assert_eq!(pts.len(), 9473);
    let t = triangulate(&pts).expect("valid");
    check_structure(&pts, &t);
    check_local_delaunay(&pts, &t);
    // qhull (scipy) reports 18846 triangles and 98 hull edges: its tolerance keeps 9 nearly
    // collinear points slightly inside the exact hull on the boundary. Exactly, the hull has
    // 89 vertices including collinear boundary points (57 strictly convex; checked above
    // against `convex_hull_with` and independently with rational arithmetic), so
    // 2·9473 − 2 − 89 = 18855.
    assert_eq!(t.hull().len(), 89);
    assert_eq!(t.triangles().len(), 18855);
}

fn read_rbox(name: &str) -> Option<Vec<[f64; 2]>> {
    let text = data_text(&format!("qhull-rbox/{name}"))?;
    Some(
        text.lines()
            .skip(2)
            .filter(|l| !l.trim().is_empty())
            .map(|l| {
                let mut it = l
                    .split_whitespace()
                    .map(|c| c.parse::<f64>().expect("number"));
                [it.next().expect("x"), it.next().expect("y")]
            })
            .collect(),
    )
}

#[test]
fn qhull_rbox_sets() {
    for (name, expected) in [
        ("square_random_1000_2d.txt", Some(1986)),
        ("circle_1000_2d.txt", None),
        ("lattice_rotated_100_2d.txt", Some(162)),
        ("regular_polygon_100_2d.txt", None),
        ("square_boundary_1000_2d.txt", None),
        ("square_near_boundary_1000_2d.txt", None),
        ("square_diamond_2d.txt", None),
        ("near_dup_100_2d.txt", None),
        ("square_plus_center_2d.txt", Some(4)),
    ] {
        let Some(pts) = read_rbox(name) else { continue };
        let t = check(&pts);
        check_order_independent(&pts, 5);
        if let Some(e) = expected {
            assert_eq!(t.triangles().len(), e, "{name}");
        }
        println!(
            "{name}: {} points, {} triangles, hull {}",
            pts.len(),
            t.triangles().len(),
            t.hull().len()
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1500, ..ProptestConfig::default() })]

    /// Tiny integer coordinates: duplicates, collinear runs and cocircular sets everywhere;
    /// the brute-force oracle, and a shuffle gives the same triangles.
    #[test]
    fn prop_small_integer_sets(raw in prop::collection::vec((-3i32..=3, -3i32..=3), 1..40), seed in any::<u64>()) {
        let pts: Vec<[f64; 2]> = raw.iter().map(|&(x, y)| [x as f64, y as f64]).collect();
        let t = check(&pts);
        let p = shuffled(&pts, seed);
        prop_assert_eq!(canonical(&p, &triangulate(&p).expect("valid")), canonical(&pts, &t));
    }
}

proptest! {
    // Fewer cases: most predicate calls here take the slow exact stage.
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    /// Arbitrary floats from a pool of awkward values (signed zeros, subnormals, huge).
    #[test]
    fn prop_awkward_floats(raw in prop::collection::vec((0usize..12, 0usize..12), 1..24)) {
        const POOL: [f64; 12] = [0.0, -0.0, 1.0, -1.0, 0.5, 3.0, 5e-324, -5e-324, 1e-300, 1e300, -1e300, 0.1];
        let pts: Vec<[f64; 2]> = raw.iter().map(|&(i, j)| [POOL[i], POOL[j]]).collect();
        check(&pts);
        check_order_independent(&pts, raw.len() as u64);
    }
}

#[test]
fn large_degenerate_shapes() {
    // 10^5 collinear points and one apex: a fan; the apex first, last or in the middle.
    let line: Vec<[f64; 2]> = (0..100_000)
        .map(|i| [i as f64 * 0.5, i as f64 * 0.25])
        .collect();
    for at in [0, 50_000, 100_000] {
        let mut pts = line.clone();
        pts.insert(at, [3.0, 1000.0]);
        let t = triangulate(&pts).expect("valid");
        check_structure(&pts, &t);
        check_local_delaunay(&pts, &t);
        assert_eq!(t.triangles().len(), 99_999);
    }
    // Two parallel lines (every quadrilateral between them is a trapezoid, many cocircular).
    let mut pts: Vec<[f64; 2]> = (0..20_000).map(|i| [i as f64, 0.0]).collect();
    pts.extend((0..20_000).map(|i| [i as f64, 1.0]));
    let t = triangulate(&pts).expect("valid");
    check_structure(&pts, &t);
    check_local_delaunay(&pts, &t);
    // All collinear, 10^5 points with duplicates: no triangles, hull along the line.
    let mut pts = gen2::collinear(100_000, 7);
    pts.extend_from_within(..1000);
    let t = triangulate(&pts).expect("valid");
    assert!(t.triangles().is_empty());
    check_structure(&pts, &t);
}

/// Timings (release): `cargo test --release -p tessera --test all delaunay::timing --
/// --ignored --nocapture`.
#[test]
#[ignore]
fn timing() {
    for (name, gen) in [
        ("uniform", gen2::uniform as Family),
        ("gaussian", gen2::gaussian),
        ("grid", gen2::grid),
        ("circle", gen2::circle),
    ] {
        for n in [100_000, 1_000_000] {
            let pts = gen(n, 1);
            // Best of three: the machine is shared, the minimum is the least disturbed run.
            let mut best = f64::INFINITY;
            let mut triangles = 0;
            for _ in 0..3 {
                let start = std::time::Instant::now();
                let t = triangulate(&pts).expect("valid");
                best = best.min(start.elapsed().as_secs_f64());
                triangles = t.triangles().len();
            }
            println!("{name} {n}: {best:.3} s (best of 3), {triangles} triangles");
        }
    }
}

/// Peak memory probe: one 10^6-point triangulation and nothing else, so the process's maximum
/// resident size is the input, the output and the construction's peak. Run with
/// `/usr/bin/time -v target/release/deps/all-* delaunay::memory_probe --ignored`.
#[test]
#[ignore]
fn memory_probe() {
    let pts = gen2::uniform(1_000_000, 1);
    let t = triangulate(&pts).expect("valid");
    println!("{} triangles", t.triangles().len());
}
