//! 2D convex hulls and hull measures: every algorithm against the brute-force oracle, against
//! each other, on the degenerate families and on real data (qhull rbox sets, delaunator
//! fixtures, Natural Earth polygons).
//!
//! Heavy checks run in release: `cargo test --release -p tessera --test all hull`.
//! The timing report is `#[ignore]`d:
//! `cargo test --release -p tessera --test all hull::timing -- --ignored --nocapture`.

use crate::data_path;
use proptest::prelude::*;
use std::cmp::Ordering;
use tessera::hull::measures::{
    area, closest_pair, farthest_pair, farthest_pair_of_hull, locate_in_convex, min_area_rect,
    min_area_rect_of_hull, perimeter, width, width_of_hull, Containment,
};
use tessera::hull::melkman::polyline_hull;
use tessera::hull::{convex_hull, convex_hull_with, Algorithm, HullOptions};
use tessera::predicates::{orient2d, Orientation};
use tessera::Error;
use tessera_testing::{gen2, oracle2};

const ALL: [Algorithm; 9] = [
    Algorithm::GiftWrap,
    Algorithm::Graham,
    Algorithm::Monotone,
    Algorithm::DivideConquer,
    Algorithm::Quickhull,
    Algorithm::Chan,
    Algorithm::AklToussaint,
    Algorithm::Melkman,
    Algorithm::Auto,
];

fn run(points: &[[f64; 2]], algorithm: Algorithm, keep_collinear: bool) -> Vec<u32> {
    convex_hull_with(
        points,
        HullOptions {
            algorithm,
            keep_collinear,
        },
    )
    .unwrap_or_else(|e| panic!("{algorithm:?} failed on valid input: {e}"))
}

/// Every algorithm, with and without collinear points, equals the oracle.
fn check_against_oracle(points: &[[f64; 2]]) {
    for kc in [false, true] {
        let want = oracle2::hull(points, kc);
        for alg in ALL {
            let got = run(points, alg, kc);
            assert_eq!(
                got, want,
                "{alg:?} keep_collinear={kc} differs from the oracle on {points:?}"
            );
        }
    }
}

/// Exact validation of a strict hull: convex (every turn strictly left), every input point
/// inside or on it, every vertex the smallest index of its coordinates, start at the lowest.
fn validate(points: &[[f64; 2]], hull: &[u32]) {
    let pt = |i: u32| points[i as usize];
    let h = hull.len();
    assert!(h >= 1);
    if h >= 3 {
        for k in 0..h {
            assert_eq!(
                orient2d(pt(hull[k]), pt(hull[(k + 1) % h]), pt(hull[(k + 2) % h])),
                Orientation::Ccw,
                "turn at hull position {} is not strictly convex",
                (k + 1) % h
            );
        }
        for (i, &p) in points.iter().enumerate() {
            assert_ne!(
                locate_in_convex(points, hull, p),
                Containment::Outside,
                "point {i} is outside the hull"
            );
        }
    } else if h == 2 {
        for &p in points {
            assert_eq!(
                orient2d(pt(hull[0]), pt(hull[1]), p),
                Orientation::Collinear
            );
        }
    }
    for &v in hull {
        let first = points.iter().position(|&p| p == pt(v)).unwrap() as u32;
        assert_eq!(
            v, first,
            "vertex {v} is not the smallest index of its point"
        );
    }
    for &p in points {
        let low = pt(hull[0]);
        assert!(p[1] > low[1] || (p[1] == low[1] && p[0] >= low[0]));
    }
}

/// All algorithms agree (gift wrapping only when `gift_wrap` is cheap enough) and the result
/// is valid; returns the common hull.
fn check_agree(points: &[[f64; 2]], gift_wrap: bool) -> Vec<u32> {
    let reference = run(points, Algorithm::Monotone, false);
    validate(points, &reference);
    let reference_kc = run(points, Algorithm::Monotone, true);
    for alg in ALL {
        if alg == Algorithm::GiftWrap && !gift_wrap {
            continue;
        }
        assert_eq!(run(points, alg, false), reference, "{alg:?} disagrees");
        assert_eq!(
            run(points, alg, true),
            reference_kc,
            "{alg:?} keep_collinear disagrees"
        );
    }
    reference
}

fn families(n: usize, seed: u64) -> Vec<(&'static str, Vec<[f64; 2]>)> {
    let u = gen2::uniform(n, seed);
    let c = gen2::cocircular(n, seed);
    vec![
        ("uniform", u.clone()),
        ("gaussian", gen2::gaussian(n, seed)),
        ("disk", gen2::disk(n, seed)),
        ("circle", gen2::circle(n, seed)),
        ("cocircular", c.clone()),
        ("grid", gen2::grid(n, seed)),
        ("collinear", gen2::collinear(n, seed)),
        ("all_equal", gen2::all_equal(n, seed)),
        ("on_hull_edges", gen2::on_hull_edges(n, seed)),
        ("duplicates", gen2::duplicates(n, seed)),
        ("axes", gen2::axes(n, seed)),
        ("centred_grid", gen2::centred_grid(n, seed)),
        (
            "on_hull_edges ±0",
            gen2::signed_zeros(&gen2::on_hull_edges(n, seed), seed),
        ),
        (
            "collinear ±0",
            gen2::signed_zeros(&gen2::collinear(n, seed), seed),
        ),
        ("uniform*1e-300", gen2::scaled(&u, 1e-300, 0.0)),
        ("uniform*1e300", gen2::scaled(&u, 1e300, 0.0)),
        ("uniform+1e15", gen2::scaled(&u, 1.0, 1e15)),
        (
            "grid*1e-300",
            gen2::scaled(&gen2::grid(n, seed), 1e-300, 0.0),
        ),
        ("cocircular*1e300", gen2::scaled(&c, 1e300, 0.0)),
        (
            "edges*2^-1070",
            gen2::scaled(&gen2::on_hull_edges(n, seed), 2f64.powi(-1070), 0.0),
        ),
    ]
}

#[test]
fn small_examples() {
    let sq = [
        [0.0, 0.0],
        [1.0, 0.0],
        [1.0, 1.0],
        [0.0, 1.0],
        [0.5, 0.5],
        [0.5, 0.0],
    ];
    for alg in ALL {
        assert_eq!(run(&sq, alg, false), vec![0, 1, 2, 3], "{alg:?}");
        assert_eq!(run(&sq, alg, true), vec![0, 5, 1, 2, 3], "{alg:?}");
        // One point, duplicates: the smallest index.
        assert_eq!(
            run(&[[2.0, 3.0], [2.0, 3.0]], alg, false),
            vec![0],
            "{alg:?}"
        );
        assert_eq!(run(&[[2.0, 3.0]], alg, true), vec![0], "{alg:?}");
        // Collinear: the extremes, lowest first; with keep_collinear all, from the lowest.
        let line = [[2.0, 2.0], [0.0, 0.0], [3.0, 3.0], [1.0, 1.0], [0.0, 0.0]];
        assert_eq!(run(&line, alg, false), vec![1, 2], "{alg:?}");
        assert_eq!(run(&line, alg, true), vec![1, 3, 0, 2], "{alg:?}");
        // Zero signs: -0.0 and 0.0 are the same point.
        let z = [[1.0, 1.0], [-0.0, 0.0], [0.0, -0.0], [2.0, 0.0]];
        assert_eq!(run(&z, alg, false), vec![1, 3, 0], "{alg:?}");
        // delaunator-rs issue24: [[0,0],[1,-1],[1,0],[1,1]].
        let i24 = [[0.0, 0.0], [1.0, -1.0], [1.0, 0.0], [1.0, 1.0]];
        assert_eq!(run(&i24, alg, false), vec![1, 3, 0], "{alg:?}");
        assert_eq!(run(&i24, alg, true), vec![1, 2, 3, 0], "{alg:?}");
    }
}

#[test]
fn errors() {
    for alg in ALL {
        assert_eq!(
            convex_hull(&[], alg),
            Err(Error::TooFewPoints {
                needed: 1,
                found: 0
            })
        );
        assert_eq!(
            convex_hull(&[[0.0, 0.0], [f64::NAN, 1.0]], alg),
            Err(Error::NonFinite { index: 1 })
        );
        assert_eq!(
            convex_hull(&[[f64::INFINITY, 0.0]], alg),
            Err(Error::NonFinite { index: 0 })
        );
    }
    let pts = [[0.0, 0.0], [1.0, 0.0]];
    assert!(matches!(
        polyline_hull(&pts, &[0, 2]),
        Err(Error::InvalidArgument { .. })
    ));
    assert!(matches!(
        polyline_hull(&pts, &[]),
        Err(Error::TooFewPoints { .. })
    ));
    assert!(matches!(
        farthest_pair(&pts[..1]),
        Err(Error::TooFewPoints {
            needed: 2,
            found: 1
        })
    ));
    assert!(matches!(closest_pair(&[]), Err(Error::TooFewPoints { .. })));
    assert!(matches!(width(&[]), Err(Error::TooFewPoints { .. })));
    assert!(matches!(
        min_area_rect(&[[f64::NAN, 0.0]]),
        Err(Error::NonFinite { index: 0 })
    ));
    // Out-of-range polygon indices never panic.
    assert_eq!(
        locate_in_convex(&pts, &[0, 1, 7], [0.5, 0.1]),
        Containment::Outside
    );
    assert_eq!(area(&pts, &[0, 9, 1]), 0.0);
}

#[test]
fn oracle_on_degenerate_families() {
    for seed in 0..6 {
        for n in [1, 2, 3, 4, 5, 8, 13, 30] {
            for (name, pts) in families(n, seed) {
                let _ = name;
                check_against_oracle(&pts);
            }
        }
    }
}

#[test]
fn oracle_on_mixed_random_sets() {
    // 2000 seeded sets from every family, scale and offset.
    for seed in 0..2000u64 {
        let n = 1 + (seed % 24) as usize;
        check_against_oracle(&gen2::mixed(n, seed));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1500, ..ProptestConfig::default() })]

    /// Tiny integer coordinates: duplicates, collinear runs and cocircular sets everywhere.
    #[test]
    fn prop_small_integer_sets(raw in prop::collection::vec((-3i32..=3, -3i32..=3), 1..28)) {
        let pts: Vec<[f64; 2]> = raw.iter().map(|&(x, y)| [x as f64, y as f64]).collect();
        check_against_oracle(&pts);
    }

    /// Random floats near a line: the hull must still be exact.
    #[test]
    fn prop_near_collinear(seed in any::<u64>(), n in 3usize..20) {
        let mut r = tessera_testing::rng::Rng::new(seed);
        let pts: Vec<[f64; 2]> = (0..n).map(|_| {
            let t = r.f64();
            let x = 0.1 + t * 0.7;
            let mut y = x * 0.3 + 0.2;
            for _ in 0..r.below(3) { y = if r.below(2) == 0 { y.next_up() } else { y.next_down() }; }
            [x, y]
        }).collect();
        check_against_oracle(&pts);
    }
}

proptest! {
    // Fewer cases: most predicate calls here take the slow exact stage.
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    /// Arbitrary floats from a pool of awkward values (signed zeros, subnormals, huge).
    #[test]
    fn prop_awkward_floats(raw in prop::collection::vec((0usize..12, 0usize..12), 1..20)) {
        const POOL: [f64; 12] = [0.0, -0.0, 1.0, -1.0, 0.5, 3.0, 5e-324, -5e-324, 1e-300, 1e300, -1e300, 0.1];
        let pts: Vec<[f64; 2]> = raw.iter().map(|&(i, j)| [POOL[i], POOL[j]]).collect();
        check_against_oracle(&pts);
    }

}

#[test]
fn all_algorithms_agree_on_larger_sets() {
    for (seed, n) in [(0, 100), (1, 100), (0, 1000), (1, 1000), (2, 20_000)] {
        for (name, pts) in families(n, seed) {
            // Gift wrapping is O(nh): skip it on the big all-on-hull sets.
            let h_large = name.starts_with("cocircular") || name == "circle";
            check_agree(&pts, !(h_large && n > 1000));
        }
    }
}

#[test]
fn auto_fast_path_on_large_sets() {
    // Above the fast-path threshold (2^15) Auto filters with a sampled polygon.
    for (name, pts) in families(100_000, 3) {
        let want = run(&pts, Algorithm::Monotone, false);
        assert_eq!(run(&pts, Algorithm::Auto, false), want, "{name}");
        assert_eq!(run(&pts, Algorithm::AklToussaint, false), want, "{name}");
        assert_eq!(run(&pts, Algorithm::Quickhull, false), want, "{name}");
        assert_eq!(run(&pts, Algorithm::Chan, false), want, "{name}");
        assert_eq!(
            run(&pts, Algorithm::Auto, true),
            run(&pts, Algorithm::Monotone, true),
            "{name} keep_collinear"
        );
    }
}

#[test]
fn scale_sweep() {
    // One input rescaled from 1e-300 to 1e300 keeps the same hull (powers of two are exact).
    let base = gen2::on_hull_edges(300, 5);
    let want = run(&base, Algorithm::Auto, true);
    for e in (-990..=990).step_by(90) {
        let s = 2f64.powi(e);
        let pts = gen2::scaled(&base, s, 0.0);
        for alg in ALL {
            assert_eq!(run(&pts, alg, true), want, "{alg:?} at 2^{e}");
        }
    }
}

#[test]
fn extreme_magnitudes() {
    // Coordinate differences overflow f64 and products underflow: decisions stay exact and
    // nothing panics; the constructed measures may be infinite.
    let m = f64::MAX;
    let sets: [Vec<[f64; 2]>; 3] = [
        vec![
            [m, 0.0],
            [-m, 0.0],
            [0.0, m],
            [0.0, -m],
            [m / 2.0, m / 2.0],
            [0.0, 0.0],
            [-m, 0.0],
        ],
        vec![
            [5e-324, 0.0],
            [0.0, 5e-324],
            [-5e-324, 0.0],
            [0.0, -5e-324],
            [0.0, 0.0],
            [1e-320, 1e-320],
        ],
        vec![
            [m, m],
            [-m, -m],
            [1e-300, -1e-300],
            [-m, m],
            [5e-324, 5e-324],
            [m, -m],
            [0.0, 0.0],
        ],
    ];
    for pts in &sets {
        check_against_oracle(pts);
        let _ = farthest_pair(pts).unwrap();
        let _ = closest_pair(pts).unwrap();
        let _ = width(pts).unwrap();
        let _ = min_area_rect(pts).unwrap();
    }
    for pts in &sets {
        let (i, j, _) = farthest_pair(pts).unwrap();
        let (bi, bj) = oracle2::farthest_pair(pts).unwrap();
        assert_eq!(
            d2_exact(pts[i as usize], pts[j as usize]),
            d2_exact(pts[bi as usize], pts[bj as usize])
        );
    }
    let (i, j, d) = closest_pair(&sets[0]).unwrap();
    assert_eq!((i, j, d), (1, 6, 0.0));
}

// ---------------------------------------------------------------------------------------------
// Real data.

fn read_rbox(path: &str) -> Vec<[f64; 2]> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    lines.next();
    let n: usize = lines.next().unwrap().trim().parse().unwrap();
    let pts: Vec<[f64; 2]> = lines
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|t| t.parse().unwrap()).collect();
            [v[0], v[1]]
        })
        .collect();
    assert_eq!(pts.len(), n);
    pts
}

#[test]
fn qhull_rbox_sets() {
    let Some(exp) = data_path("qhull-rbox/qhull_expected.json") else {
        return;
    };
    let exp: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(exp).unwrap()).unwrap();
    let mut matched = 0;
    for (name, v) in exp.as_object().unwrap() {
        if v["dim"] != 2 {
            continue;
        }
        let Some(path) = data_path(&format!("qhull-rbox/{name}.txt")) else {
            continue;
        };
        let pts = read_rbox(&path);
        let hull = check_agree(&pts, true);
        let fx: Vec<u32> = v["qconvex Fx (extreme point indices, CCW order)"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap() as u32)
            .collect();
        // qhull merges within its roundoff on the near-degenerate sets (W1e-13, C1,1e-13):
        // there only validity is expected; everywhere else the exact answer is qhull's.
        if name.contains("near") {
            continue;
        }
        let mut fx = fx;
        let low = fx
            .iter()
            .enumerate()
            .min_by(|a, b| {
                let (p, q) = (pts[*a.1 as usize], pts[*b.1 as usize]);
                p[1].total_cmp(&q[1]).then(p[0].total_cmp(&q[0]))
            })
            .unwrap()
            .0;
        fx.rotate_left(low);
        assert_eq!(hull, fx, "{name}: differs from qconvex Fx");
        let a = area(&pts, &hull);
        let want = v["qconvex s FA"]["volume"].as_f64().unwrap();
        assert!(
            (a - want).abs() <= 1e-6 * want.abs().max(1.0),
            "{name}: area {a} vs {want}"
        );
        let p = perimeter(&pts, &hull);
        let want = v["qconvex s FA"]["area"].as_f64().unwrap();
        assert!(
            (p - want).abs() <= 1e-6 * want.max(1.0),
            "{name}: perimeter {p} vs {want}"
        );
        matched += 1;
    }
    assert!(matched >= 7, "only {matched} qhull sets compared");
}

fn read_points_json(path: &str) -> Vec<[f64; 2]> {
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    v.as_array()
        .unwrap()
        .iter()
        .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
        .collect()
}

#[test]
fn delaunator_fixtures() {
    let names = [
        "delaunator/fixtures/ukraine.json",
        "delaunator/fixtures/issue13.json",
        "delaunator/fixtures/issue43.json",
        "delaunator/fixtures/issue44.json",
        "delaunator/fixtures/robustness1.json",
        "delaunator/fixtures/robustness2.json",
        "delaunator/fixtures/robustness3.json",
        "delaunator/fixtures/robustness4.json",
        "delaunator-rs/fixtures/grid.json",
        "delaunator-rs/fixtures/issue10.json",
        "delaunator-rs/fixtures/issue24.json",
        "delaunator-rs/fixtures/robust2.json",
        "delaunator-rs/fixtures/robust6.json",
        "delaunator-rs/fixtures/issue11js.json",
        "delaunator-rs/fixtures/issue24js.json",
    ];
    for name in names {
        let Some(path) = data_path(name) else {
            continue;
        };
        let pts = read_points_json(&path);
        check_agree(&pts, true);
        if pts.len() <= 80 {
            check_against_oracle(&pts);
        }
        // robustness1 is also checked scaled by 1e-9, 1e-2, 1e2 and 1e9 (as delaunator does).
        if name.ends_with("robustness1.json") {
            for s in [1e-9, 1e-2, 1e2, 1e9] {
                check_agree(&gen2::scaled(&pts, s, 0.0), true);
            }
        }
    }
    // delaunator-rs asserts for issue24 the hull [0, 3, 2, 1] (clockwise in its y-down view);
    // in tessera's normal form (CCW from the lowest point) that is [1, 2, 3, 0] with the
    // collinear point kept.
    if let Some(path) = data_path("delaunator-rs/fixtures/issue24.json") {
        let pts = read_points_json(&path);
        assert_eq!(run(&pts, Algorithm::Auto, true), vec![1, 2, 3, 0]);
    }
}

/// Rings of a GeoJSON-like array-of-rings file (earcut format).
fn read_rings(path: &str) -> Vec<Vec<[f64; 2]>> {
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    v.as_array()
        .unwrap()
        .iter()
        .map(|r| {
            r.as_array()
                .unwrap()
                .iter()
                .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
                .collect()
        })
        .collect()
}

#[test]
fn melkman_on_simple_polygons() {
    // Real simple polygons (outer rings of valid Natural Earth shapes and earcut fixtures).
    for name in [
        "naturalearth/derived/south_africa_with_lesotho_hole.json",
        "naturalearth/derived/lake_superior_50m_9_holes.json",
        "naturalearth/derived/afro_eurasia_110m_caspian_hole.json",
        "earcut/fixtures/dude.json",
        "earcut/fixtures/water.json",
        "earcut/fixtures/building.json",
        "earcut/fixtures/hilbert.json",
    ] {
        let Some(path) = data_path(name) else {
            continue;
        };
        let outer = read_rings(&path).swap_remove(0);
        let order: Vec<u32> = (0..outer.len() as u32).collect();
        let want = run(&outer, Algorithm::Monotone, false);
        assert_eq!(polyline_hull(&outer, &order).unwrap(), want, "{name}");
        // Reversed and rotated traversals of the same polygon.
        let mut rev = order.clone();
        rev.reverse();
        rev.rotate_left(outer.len() / 3);
        assert_eq!(
            polyline_hull(&outer, &rev).unwrap(),
            want,
            "{name} reversed"
        );
    }
    // Star-shaped simple polygons around a non-lattice centre, on an integer grid: exact
    // angular sort, many collinear and repeated vertices. The diamond keeps the centre in
    // the kernel (every angular gap below π), so the polygon is simple.
    for seed in 0..300u64 {
        let mut r = tessera_testing::rng::Rng::new(seed);
        let n = 3 + (seed % 40) as usize;
        let mut pts: Vec<[f64; 2]> = vec![[4.0, 0.0], [8.0, 4.0], [4.0, 8.0], [0.0, 4.0]];
        pts.extend((0..n).map(|_| [r.below(9) as f64, r.below(9) as f64]));
        let n = pts.len();
        let c = [4.25, 4.375];
        let mut order: Vec<u32> = (0..n as u32).filter(|&i| pts[i as usize] != c).collect();
        let half = |p: [f64; 2]| p[1] < c[1] || (p[1] == c[1] && p[0] < c[0]);
        order.sort_by(|&i, &j| {
            let (p, q) = (pts[i as usize], pts[j as usize]);
            half(p).cmp(&half(q)).then_with(|| match orient2d(c, p, q) {
                Orientation::Ccw => Ordering::Less,
                Orientation::Cw => Ordering::Greater,
                Orientation::Collinear => {
                    let d = |a: [f64; 2]| (a[0] - c[0]).abs() + (a[1] - c[1]).abs();
                    d(p).total_cmp(&d(q))
                }
            })
        });
        assert_eq!(
            polyline_hull(&pts, &order).unwrap(),
            oracle2::hull(&pts, false),
            "star polygon seed {seed}: {pts:?} order {order:?}"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Measures.

fn d2_exact(a: [f64; 2], b: [f64; 2]) -> num_rational::BigRational {
    use num_rational::BigRational;
    let r = |x: f64| BigRational::from_float(x).unwrap();
    let (dx, dy) = (r(a[0]) - r(b[0]), r(a[1]) - r(b[1]));
    &dx * &dx + &dy * &dy
}

#[test]
fn pairs_against_brute_force() {
    for seed in 0..1000u64 {
        let n = 2 + (seed % 30) as usize;
        let pts = gen2::mixed(n, seed);
        let (i, j, d) = farthest_pair(&pts).unwrap();
        let (bi, bj) = oracle2::farthest_pair(&pts).unwrap();
        assert!(i < j);
        assert_eq!(
            d2_exact(pts[i as usize], pts[j as usize]),
            d2_exact(pts[bi as usize], pts[bj as usize]),
            "farthest pair, seed {seed}"
        );
        assert_eq!(d, tessera::point::dist2(pts[i as usize], pts[j as usize]));
        let (i, j, d) = closest_pair(&pts).unwrap();
        assert!(i < j);
        let (bi, bj) = oracle2::closest_pair(&pts).unwrap();
        assert_eq!(
            d2_exact(pts[i as usize], pts[j as usize]),
            d2_exact(pts[bi as usize], pts[bj as usize]),
            "closest pair, seed {seed}"
        );
        assert_eq!(d, tessera::point::dist2(pts[i as usize], pts[j as usize]));
    }
    // Larger: closest pair by divide and conquer vs brute force.
    for seed in 0..4 {
        for pts in [
            gen2::uniform(3000, seed),
            gen2::grid(2000, seed),
            gen2::duplicates(500, seed),
        ] {
            let (i, j, _) = closest_pair(&pts).unwrap();
            let (bi, bj) = oracle2::closest_pair(&pts).unwrap();
            assert_eq!(
                d2_exact(pts[i as usize], pts[j as usize]),
                d2_exact(pts[bi as usize], pts[bj as usize])
            );
            let (i, j, _) = farthest_pair(&pts).unwrap();
            let (bi, bj) = oracle2::farthest_pair(&pts).unwrap();
            assert_eq!(
                d2_exact(pts[i as usize], pts[j as usize]),
                d2_exact(pts[bi as usize], pts[bj as usize])
            );
        }
    }
    // Duplicates give distance 0.
    assert_eq!(
        closest_pair(&[[1.0, 1.0], [0.0, 0.0], [1.0, 1.0]]).unwrap(),
        (0, 2, 0.0)
    );
}

/// Width and minimum rectangle by brute force over hull edges (floating point, as the
/// library's results are constructions).
fn brute_edge_measures(pts: &[[f64; 2]]) -> (f64, f64) {
    let h = oracle2::hull(pts, false);
    if h.len() < 3 {
        return (0.0, 0.0);
    }
    let (mut w, mut a) = (f64::INFINITY, f64::INFINITY);
    for k in 0..h.len() {
        let (p, q) = (pts[h[k] as usize], pts[h[(k + 1) % h.len()] as usize]);
        let len = (q[0] - p[0]).hypot(q[1] - p[1]);
        let u = [(q[0] - p[0]) / len, (q[1] - p[1]) / len];
        let (mut lo, mut hi, mut top) = (f64::INFINITY, f64::NEG_INFINITY, 0f64);
        for s in pts {
            let along = u[0] * (s[0] - p[0]) + u[1] * (s[1] - p[1]);
            let up = u[0] * (s[1] - p[1]) - u[1] * (s[0] - p[0]);
            lo = lo.min(along);
            hi = hi.max(along);
            top = top.max(up);
        }
        w = w.min(top);
        a = a.min((hi - lo) * top);
    }
    (w, a)
}

#[test]
fn width_and_rectangle_against_brute_force() {
    for seed in 0..800u64 {
        let n = 1 + (seed % 25) as usize;
        let mut pts = gen2::mixed(n, seed);
        if pts.iter().any(|p| p[0].abs() > 1e200) {
            pts = gen2::uniform(n, seed); // keep the float brute force away from overflow
        }
        let (bw, ba) = brute_edge_measures(&pts);
        let w = width(&pts).unwrap();
        let r = min_area_rect(&pts).unwrap();
        let tol = |x: f64| 1e-9 * x.abs() + 1e-300;
        assert!((w - bw).abs() <= tol(bw), "width {w} vs {bw}, seed {seed}");
        assert!(
            (r.area - ba).abs() <= tol(ba),
            "rect area {} vs {ba}, seed {seed}",
            r.area
        );
        // The corners are counter-clockwise (or degenerate) and enclose every point.
        let c = r.corners;
        let sz = pts
            .iter()
            .fold(0f64, |m, p| m.max(p[0].abs()).max(p[1].abs()));
        for k in 0..4 {
            let (a, b) = (c[k], c[(k + 1) % 4]);
            let len = (b[0] - a[0]).hypot(b[1] - a[1]);
            if len == 0.0 {
                continue;
            }
            for p in &pts {
                let cross = ((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])) / len;
                assert!(
                    cross >= -1e-9 * sz.max(1e-300),
                    "point outside the rectangle, seed {seed}"
                );
            }
        }
    }
}

/// The measures of a computed hull equal the measures that compute the hull themselves, for
/// hulls with and without the collinear boundary points (which the hull forms skip), on the
/// mixed families, collinear sets and single points included.
#[test]
fn measures_of_a_computed_hull_match_the_point_forms() {
    for seed in 0..600u64 {
        let n = 1 + (seed % 40) as usize;
        let pts = match seed % 4 {
            0 => gen2::collinear(n, seed),
            1 => gen2::grid(n, seed),
            _ => gen2::mixed(n, seed),
        };
        for keep_collinear in [false, true] {
            let hull = convex_hull_with(
                &pts,
                HullOptions {
                    algorithm: Algorithm::Auto,
                    keep_collinear,
                },
            )
            .unwrap();
            let w = width_of_hull(&pts, &hull);
            assert_eq!(w.to_bits(), width(&pts).unwrap().to_bits(), "seed {seed}");
            assert_eq!(
                min_area_rect_of_hull(&pts, &hull),
                Some(min_area_rect(&pts).unwrap()),
                "seed {seed}"
            );
            match farthest_pair_of_hull(&pts, &hull) {
                Some(p) => assert_eq!(p, farthest_pair(&pts).unwrap(), "seed {seed}"),
                // One distinct point: the point form says 0 between its first two copies.
                None => assert!(hull.len() < 2, "seed {seed}"),
            }
            // Area and perimeter of the hull polygon do not depend on collinear vertices
            // (beyond rounding).
            let strict = convex_hull(&pts, Algorithm::Auto).unwrap();
            // (Huge mixed-family coordinates overflow the rounded shoelace: skipped.)
            let near = |a: f64, b: f64| {
                !(a.is_finite() && b.is_finite()) || (a - b).abs() <= 1e-12 * b.abs()
            };
            let (a, b) = (area(&pts, &hull), area(&pts, &strict));
            assert!(near(a, b), "seed {seed}: {a} {b}");
            let (a, b) = (perimeter(&pts, &hull), perimeter(&pts, &strict));
            assert!(near(a, b), "seed {seed}: {a} {b}");
        }
    }
    assert_eq!(width_of_hull(&[], &[]), 0.0);
    assert_eq!(min_area_rect_of_hull(&[], &[]), None);
    assert_eq!(farthest_pair_of_hull(&[[1.0, 2.0]], &[0]), None);
}

#[test]
fn locate_against_brute_force() {
    for seed in 0..400u64 {
        let pts = gen2::mixed(3 + (seed % 30) as usize, seed);
        let hull = convex_hull(&pts, Algorithm::Auto).unwrap();
        let mut r = tessera_testing::rng::Rng::new(seed);
        // Queries: the points themselves, midpoints (often on edges), random points nearby.
        let mut qs: Vec<[f64; 2]> = pts.clone();
        for _ in 0..40 {
            let (a, b) = (
                pts[r.below(pts.len() as u64) as usize],
                pts[r.below(pts.len() as u64) as usize],
            );
            qs.push([0.5 * a[0] + 0.5 * b[0], 0.5 * a[1] + 0.5 * b[1]]);
            qs.push([2.0 * a[0] - b[0], 2.0 * a[1] - b[1]]);
        }
        for q in qs {
            let want = brute_locate(&pts, &hull, q);
            assert_eq!(
                locate_in_convex(&pts, &hull, q),
                want,
                "seed {seed} q {q:?} hull {hull:?}"
            );
        }
    }
}

fn brute_locate(pts: &[[f64; 2]], hull: &[u32], q: [f64; 2]) -> Containment {
    let h = hull.len();
    let c = |k: usize| pts[hull[k % h] as usize];
    let on_seg = |a: [f64; 2], b: [f64; 2]| {
        orient2d(a, b, q) == Orientation::Collinear
            && a[0].min(b[0]) <= q[0]
            && q[0] <= a[0].max(b[0])
            && a[1].min(b[1]) <= q[1]
            && q[1] <= a[1].max(b[1])
    };
    if h == 1 {
        return if c(0) == q {
            Containment::Boundary
        } else {
            Containment::Outside
        };
    }
    if (0..h).any(|k| on_seg(c(k), c(k + 1))) {
        return Containment::Boundary;
    }
    if h >= 3 && (0..h).all(|k| orient2d(c(k), c(k + 1), q) == Orientation::Ccw) {
        Containment::Inside
    } else {
        Containment::Outside
    }
}

#[test]
fn sorting_by_hull() {
    // The reduction of the lecture: lift to the parabola, the hull order sorts.
    let mut r = tessera_testing::rng::Rng::new(9);
    let xs: Vec<f64> = (0..500).map(|_| 1.0 + r.below(1_000_000) as f64).collect();
    let lifted: Vec<[f64; 2]> = xs.iter().map(|&x| [x, x * x]).collect();
    let mut want = xs.clone();
    want.sort_by(f64::total_cmp);
    want.dedup();
    for alg in ALL {
        let got: Vec<f64> = run(&lifted, alg, false)
            .iter()
            .map(|&i| xs[i as usize])
            .collect();
        assert_eq!(got, want, "{alg:?}");
    }
}

#[test]
#[ignore = "timing report: cargo test --release -p tessera --test all hull::timing -- --ignored --nocapture"]
fn timing() {
    use std::time::Instant;
    let time = |pts: &[[f64; 2]], alg: Algorithm| {
        let t = Instant::now();
        let h = convex_hull(pts, alg).unwrap();
        (t.elapsed().as_secs_f64() * 1e3, h.len())
    };
    let only_big = std::env::var("TESSERA_TIMING_BIG_ONLY").is_ok();
    for (name, pts) in [
        ("uniform 1e6", gen2::uniform(1_000_000, 1)),
        ("disk 1e6", gen2::disk(1_000_000, 1)),
        ("gaussian 1e6", gen2::gaussian(1_000_000, 1)),
        ("circle 1e5", gen2::circle(100_000, 1)),
    ] {
        if only_big {
            break;
        }
        for alg in ALL {
            if alg == Algorithm::GiftWrap && name.starts_with("circle") {
                continue;
            }
            let (ms, h) = time(&pts, alg);
            println!("{name:>13} {alg:>14?}: {ms:9.1} ms  (h = {h})");
        }
    }
    let big = gen2::uniform(10_000_000, 1);
    // The floor: one pass over the 160 MB (the finiteness check every entry point does).
    for _ in 0..3 {
        let t = Instant::now();
        tessera::input::check_points(&big).unwrap();
        println!(
            "  uniform 1e7 one pass (check_points): {:6.1} ms",
            t.elapsed().as_secs_f64() * 1e3
        );
    }
    for alg in [
        Algorithm::Auto,
        Algorithm::AklToussaint,
        Algorithm::Quickhull,
        Algorithm::Chan,
        Algorithm::Monotone,
    ] {
        for _ in 0..2 {
            let (ms, h) = time(&big, alg);
            println!("  uniform 1e7 {alg:>14?}: {ms:9.1} ms  (h = {h})");
        }
    }
}
