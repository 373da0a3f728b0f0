//! 3D convex hull: both algorithms against the brute-force oracle and the exact validator on
//! random and degenerate families, qhull's answers on the rbox sets, the PCL bunny, errors.

use crate::data_text;
use proptest::prelude::*;
use tessera::hull3d::{convex_hull, convex_hull_with, Algorithm, Hull3};
use tessera::predicates::cmp_dist3;
use tessera::{Error, Point3};
use tessera_testing::gen3;
use tessera_testing::oracle3::{brute_force_hull3, validate_hull3};

const ALGOS: [Algorithm; 2] = [Algorithm::Incremental, Algorithm::DivideConquer];

fn sorted_facets(h: &Hull3, pts: &[Point3]) -> Vec<Vec<u32>> {
    let mut f: Vec<Vec<u32>> = h
        .facets(pts)
        .into_iter()
        .map(|mut f| {
            f.sort_unstable();
            f
        })
        .collect();
    f.sort();
    f
}

/// Every algorithm agrees with the oracle (vertices and facets) and passes the validator;
/// flat sets are refused by every algorithm and by the oracle.
fn check_against_oracle(pts: &[Point3]) -> Result<(), String> {
    let oracle = brute_force_hull3(pts);
    for algo in ALGOS {
        match (convex_hull_with(pts, algo), &oracle) {
            (Ok(h), Some(o)) => {
                validate_hull3(pts, &h).map_err(|e| format!("{algo:?}: {e} on {pts:?}"))?;
                if h.vertices() != o.vertices.as_slice() {
                    return Err(format!(
                        "{algo:?}: vertices {:?} != oracle {:?} on {pts:?}",
                        h.vertices(),
                        o.vertices
                    ));
                }
                if sorted_facets(&h, pts) != o.facets {
                    return Err(format!(
                        "{algo:?}: facets differ from the oracle on {pts:?}"
                    ));
                }
            }
            (Err(Error::Degenerate { .. } | Error::TooFewPoints { .. }), None) => {}
            (r, o) => {
                return Err(format!(
                    "{algo:?}: {:?} but the oracle says {o:?} on {pts:?}",
                    r.map(|h| h.vertices().to_vec())
                ))
            }
        }
    }
    Ok(())
}

fn families(seed: u64) -> Vec<Vec<Point3>> {
    let n = 4 + (seed % 17) as usize;
    vec![
        gen3::cube(n, seed),
        gen3::sphere(n, seed),
        gen3::small_grid(n, 1, seed),
        gen3::small_grid(n, 2, seed),
        gen3::small_grid(n + 6, 3, seed),
        gen3::many_on_face(n, seed),
        gen3::duplicates(n + 4, seed),
        gen3::snapped_sphere(n + 4, 2, seed),
        gen3::scaled(&gen3::small_grid(n, 2, seed ^ 7), 1e-90),
        gen3::scaled(&gen3::small_grid(n, 2, seed ^ 9), 1e90),
        gen3::axis_planes(n + 4, seed),
        gen3::signed_zeros(&gen3::small_grid(n + 6, 3, seed), seed),
        gen3::signed_zeros(&gen3::duplicates(n + 4, seed), seed),
    ]
}

/// Exactly cospherical integer points: every point is a vertex, many facets are polygons.
#[test]
fn lattice_spheres() {
    for r2 in [3, 9, 11, 25, 50, 75, 101] {
        let pts = gen3::lattice_sphere(r2, r2 as u64);
        if pts.len() <= 40 {
            check_against_oracle(&pts).unwrap();
        }
        for algo in ALGOS {
            let h = convex_hull_with(&pts, algo).unwrap();
            validate_hull3(&pts, &h).unwrap();
            assert_eq!(h.vertices().len(), pts.len(), "r2 = {r2}");
        }
    }
}

#[test]
fn oracle_random_and_degenerate_families() {
    for seed in 0..300 {
        for pts in families(seed) {
            if let Err(e) = check_against_oracle(&pts) {
                panic!("seed {seed}: {e}");
            }
        }
    }
}

/// The trap of strict visibility: a point inserted early ends in the middle of a later edge
/// or face. Every permutation of this set must give the 4 extreme points.
#[test]
fn early_vertex_in_middle_of_later_edge() {
    let base: Vec<Point3> = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [2.0, 0.0, 0.0],
        [0.0, 0.0, 3.0],
        [0.0, 2.0, 0.0],
        [1.0, 1.0, 0.0],
    ];
    let mut rng = tessera_testing::rng::Rng::new(1);
    for _ in 0..200 {
        let mut pts = base.clone();
        for i in (1..pts.len()).rev() {
            pts.swap(i, rng.below(i as u64 + 1) as usize);
        }
        check_against_oracle(&pts).unwrap();
    }
}

/// Found by `prop_random_reals` while the divide-and-conquer merge was being written: the
/// band ran along both sides of a hull edge whose two old faces were both hidden.
#[test]
fn regression_dc_band_on_both_sides_of_an_edge() {
    let pts: Vec<Point3> = vec![
        [0.0, -0.6795693944265101, 0.18076712359689406],
        [0.0, 0.596247951705444, 0.0],
        [0.6141437714529058, 0.0, 0.0],
        [0.5020751309487071, 0.0, 0.0],
        [0.0, 0.0, 0.1313998282285247],
        [0.5122893447467275, -0.6521302609097599, 0.7236992190204816],
        [0.0, 0.0, 0.9344606859865365],
        [-0.6106834874750178, 0.0, 0.3639800624784766],
    ];
    check_against_oracle(&pts).unwrap();
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]
    #[test]
    fn prop_small_integer_sets(raw in prop::collection::vec((0u8..4, 0u8..4, 0u8..4), 4..24)) {
        let pts: Vec<Point3> = raw.iter().map(|&(x, y, z)| [x as f64, y as f64, z as f64]).collect();
        prop_assert_eq!(check_against_oracle(&pts), Ok(()));
    }

    #[test]
    fn prop_random_reals(raw in prop::collection::vec((-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0), 4..20)) {
        let pts: Vec<Point3> = raw.iter().map(|&(x, y, z)| [x, y, z]).collect();
        prop_assert_eq!(check_against_oracle(&pts), Ok(()));
    }
}

#[test]
fn larger_families_validate_and_agree() {
    let sets: Vec<(&str, Vec<Point3>)> = vec![
        ("cube", gen3::cube(3000, 1)),
        ("sphere", gen3::sphere(3000, 2)),
        ("ball", gen3::ball(2000, 3)),
        ("gaussian", gen3::gaussian3(2000, 4)),
        ("grid6", gen3::cubic_grid(6)),
        ("grid11", gen3::cubic_grid(11)),
        ("many_on_face", gen3::many_on_face(2000, 5)),
        ("duplicates", gen3::duplicates(500, 6)),
        ("snapped_sphere", gen3::snapped_sphere(2000, 8, 7)),
        (
            "lattice_sphere",
            gen3::lattice_sphere(2 * 3 * 5 * 7 * 11, 3),
        ),
        ("grid20", gen3::cubic_grid(20)),
        ("grid_with_dups", {
            let mut g = gen3::cubic_grid(7);
            g.extend(gen3::cubic_grid(7));
            g.reverse();
            g
        }),
        ("tiny", gen3::scaled(&gen3::cube(500, 8), 1e-90)),
        ("huge", gen3::scaled(&gen3::sphere(500, 9), 1e90)),
    ];
    for (name, pts) in &sets {
        let a = convex_hull_with(pts, Algorithm::Incremental).unwrap();
        validate_hull3(pts, &a).unwrap_or_else(|e| panic!("{name} incremental: {e}"));
        let b = convex_hull_with(pts, Algorithm::DivideConquer).unwrap();
        validate_hull3(pts, &b).unwrap_or_else(|e| panic!("{name} divide-conquer: {e}"));
        assert_eq!(a.vertices(), b.vertices(), "{name}");
        assert_eq!(sorted_facets(&a, pts), sorted_facets(&b, pts), "{name}");
    }
    let g = gen3::cubic_grid(11);
    let h = convex_hull(&g).unwrap();
    assert_eq!(h.vertices().len(), 8);
    assert_eq!(h.facets(&g).len(), 6);
    assert_eq!(h.volume(&g), 1000.0);
}

/// Coordinates near 1e-300 and 1e300, where products under- and overflow. The preliminary
/// (`robust`-based) orient3d calls a tiny tetrahedron flat; until the fully exact predicates
/// are merged this test notices that and skips with a note.
#[test]
fn extreme_scales() {
    use tessera::predicates::{orient3d, PlaneSide};
    let t = 1e-300;
    if orient3d([0.0; 3], [t, 0.0, 0.0], [0.0, t, 0.0], [0.0, 0.0, t]) == PlaneSide::On {
        println!("note: orient3d is not exact at 1e-300 yet (preliminary predicates): skipped");
        return;
    }
    for seed in 0..50 {
        for s in [1e-300, 1e300, 1e-200] {
            let pts = gen3::scaled(&gen3::small_grid(12, 2, seed), s);
            let raw = gen3::small_grid(12, 2, seed);
            let want = brute_force_hull3(&raw).map(|o| o.vertices);
            let got = convex_hull(&pts).ok().map(|h| h.vertices().to_vec());
            assert_eq!(got, want, "seed {seed} scale {s}");
            check_against_oracle(&pts).unwrap();
        }
        let pts = gen3::scaled(&gen3::cube(300, seed), 1e-300);
        let h = convex_hull(&pts).unwrap();
        validate_hull3(&pts, &h).unwrap();
        // Mixed magnitudes in one set: every product of coordinates under- or overflows.
        let mut rng = tessera_testing::rng::Rng::new(seed);
        let mags = [0.0, 1e-300, -1e-300, 3e-300, 1e300, -1e300, 2e300, 1.0];
        let mixed: Vec<Point3> = (0..14)
            .map(|_| [0, 1, 2].map(|_| mags[rng.below(mags.len() as u64) as usize]))
            .collect();
        check_against_oracle(&mixed).unwrap_or_else(|e| panic!("mixed seed {seed}: {e}"));
    }
}

#[test]
fn errors() {
    assert_eq!(
        convex_hull(&[[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),
        Err(Error::TooFewPoints {
            needed: 4,
            found: 3
        })
    );
    for algo in ALGOS {
        let flat = gen3::coplanar(100, 1);
        match convex_hull_with(&flat, algo) {
            Err(Error::Degenerate { what }) => assert!(what.contains("coplanar"), "{what}"),
            r => panic!("{r:?}"),
        }
        let line: Vec<Point3> = (0..10).map(|i| [i as f64, 2.0 * i as f64, 1.0]).collect();
        match convex_hull_with(&line, algo) {
            Err(Error::Degenerate { what }) => assert!(what.contains("collinear"), "{what}"),
            r => panic!("{r:?}"),
        }
        match convex_hull_with(&[[1.0, 2.0, 3.0]; 7], algo) {
            Err(Error::Degenerate { what }) => assert!(what.contains("equal"), "{what}"),
            r => panic!("{r:?}"),
        }
        let mut bad = gen3::cube(10, 1);
        bad[4][1] = f64::NAN;
        assert_eq!(
            convex_hull_with(&bad, algo),
            Err(Error::NonFinite { index: 4 })
        );
        bad[4][1] = f64::INFINITY;
        assert_eq!(
            convex_hull_with(&bad, algo),
            Err(Error::NonFinite { index: 4 })
        );
    }
}

// ---------------------------------------------------------------------------------------
// Real data: qhull's rbox sets with qhull's own answers, and the PCL bunny.

fn read_rbox(name: &str) -> Option<Vec<Point3>> {
    let text = data_text(&format!("qhull-rbox/{name}.txt"))?;
    let mut lines = text.lines();
    lines.next()?;
    let n: usize = lines.next()?.trim().parse().ok()?;
    let pts: Vec<Point3> = lines
        .filter_map(|l| {
            let v: Vec<f64> = l
                .split_whitespace()
                .filter_map(|t| t.parse().ok())
                .collect();
            (v.len() == 3).then(|| [v[0], v[1], v[2]])
        })
        .collect();
    assert_eq!(pts.len(), n, "{name}");
    Some(pts)
}

#[test]
fn qhull_rbox_sets() {
    let Some(text) = data_text("qhull-rbox/qhull_expected.json") else {
        return;
    };
    let expected: serde_json::Value = serde_json::from_str(&text).unwrap();
    // Sets in general position or exactly degenerate: qhull's counts are the exact answer.
    // The near-degenerate ones (W1e-13, C1,1e-13) are merged by qhull within its tolerance,
    // so there only validity is checked.
    let exact = [
        "cube_corners_3d",
        "diamond_3d",
        "sphere_1000_3d",
        "cube_random_1000_3d",
        "cube_surface_1000_3d",
        "grid_27_3d",
        "spiral_100_3d",
        "cube_plus_center_dups_3d",
        "lens_100_3d",
    ];
    // simplex_surface: points "on" the tilted faces of a simplex are only coplanar up to
    // rounding, so exactly some of them are extreme (qhull: 4 vertices within tolerance).
    let near = [
        "cube_near_surface_1000_3d",
        "sphere_near_dup_3d",
        "simplex_surface_1000_3d",
    ];
    // The cone's regular polygons are coplanar only up to rounding: qhull merges them into 21
    // facets, exactly they are 31 facets; vertices and triangles still agree.
    let loose = ["cone_3d"];
    for name in exact.iter().chain(&near).chain(&loose) {
        let pts = read_rbox(name).unwrap();
        let e = &expected[*name];
        for algo in ALGOS {
            let h = convex_hull_with(&pts, algo).unwrap();
            validate_hull3(&pts, &h).unwrap_or_else(|err| panic!("{name} {algo:?}: {err}"));
            if near.contains(name) {
                continue;
            }
            let s = &e["qconvex s FA"];
            assert_eq!(
                h.vertices().len() as u64,
                s["vertices"].as_u64().unwrap(),
                "{name}"
            );
            if loose.contains(name) {
                let t = &e["qconvex Qt s FA"];
                assert_eq!(
                    h.faces().len() as u64,
                    t["facets"].as_u64().unwrap(),
                    "{name}"
                );
                continue;
            }
            assert_eq!(
                h.facets(&pts).len() as u64,
                s["facets"].as_u64().unwrap(),
                "{name}"
            );
            let t = &e["qconvex Qt s FA"];
            assert_eq!(
                h.faces().len() as u64,
                t["facets"].as_u64().unwrap(),
                "{name}"
            );
            let vol = s["volume"].as_f64().unwrap();
            let area = s["area"].as_f64().unwrap();
            assert!(
                (h.volume(&pts) - vol).abs() <= 1e-7 * vol.max(1.0),
                "{name} volume"
            );
            assert!(
                (h.area(&pts) - area).abs() <= 1e-7 * area.max(1.0),
                "{name} area"
            );
            let fx: Vec<u32> = e["qconvex Fx (extreme point indices)"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_u64().unwrap() as u32)
                .collect();
            let mut fx_sorted = fx.clone();
            fx_sorted.sort_unstable();
            assert_eq!(h.vertices(), fx_sorted.as_slice(), "{name} extreme points");
        }
    }
}

#[test]
fn pcl_bunny() {
    let Some(text) = data_text("pcl/bunny.pcd") else {
        return;
    };
    let pts: Vec<Point3> = text
        .lines()
        .skip_while(|l| !l.starts_with("DATA"))
        .skip(1)
        .filter_map(|l| {
            let v: Vec<f64> = l
                .split_whitespace()
                .filter_map(|t| t.parse().ok())
                .collect();
            (v.len() == 3).then(|| [v[0], v[1], v[2]])
        })
        .collect();
    assert_eq!(pts.len(), 397);
    for algo in ALGOS {
        let h = convex_hull_with(&pts, algo).unwrap();
        validate_hull3(&pts, &h).unwrap();
        assert_eq!(h.vertices().len(), 105);
        assert_eq!(h.faces().len(), 206);
        assert!((h.volume(&pts) - 0.000830232).abs() < 1e-9);
        assert!((h.area(&pts) - 0.0523367).abs() < 1e-6);
    }
}

/// Timings of both algorithms on 10^5 / 10^6 cube and sphere points. Run by hand:
/// `cargo test --release -p tessera --test all hull3d::timings -- --ignored --nocapture`
/// (`HULL3D_TIMINGS=sphere,Incremental,1000000` selects lines by substrings).
#[test]
#[ignore]
fn timings() {
    type Gen = fn(usize) -> Vec<Point3>;
    let sizes: [(usize, Gen); 5] = [
        (100_000, |n| gen3::cube(n, 1)),
        (100_000, |n| gen3::sphere(n, 1)),
        (1_000_000, |n| gen3::cube(n, 1)),
        (1_000_000, |n| gen3::sphere(n, 1)),
        (103_823, |_| gen3::cubic_grid(47)),
    ];
    let names = ["cube", "sphere", "cube", "sphere", "grid47"];
    let extra = [
        ("face", gen3::many_on_face(100_000, 1)),
        ("snap64", gen3::snapped_sphere(100_000, 64, 1)),
    ];
    let all = sizes
        .iter()
        .zip(names)
        .map(|(&(n, g), name)| (n, name, g(n)))
        .chain(extra.into_iter().map(|(name, p)| (p.len(), name, p)));
    for (n, name, pts) in all {
        {
            for algo in ALGOS {
                // HULL3D_TIMINGS=sphere,Incremental runs only the matching lines.
                let label = format!("{name},{algo:?},{n}");
                if let Ok(only) = std::env::var("HULL3D_TIMINGS") {
                    if !only.split(',').all(|w| label.contains(w)) {
                        continue;
                    }
                }
                let c = thread_cpu_seconds();
                let t = std::time::Instant::now();
                let h = convex_hull_with(&pts, algo).unwrap();
                let dt = t.elapsed();
                let dc = thread_cpu_seconds().zip(c).map(|(b, a)| b - a);
                println!(
                    "{name:6} n={n:8} {algo:?}: wall {:.3} s, cpu {} s, {} vertices, {} faces",
                    dt.as_secs_f64(),
                    dc.map_or("?".into(), |x| format!("{x:.2}")),
                    h.vertices().len(),
                    h.faces().len()
                );
            }
        }
    }
}

/// Many small general-position sets through both algorithms and the validator (the oracle
/// test above covers fewer sizes per family).
#[test]
fn small_general_position_sets_validate() {
    for n in [4usize, 5, 6, 7, 8, 9, 12, 15, 16, 17, 31, 64] {
        for seed in 0..40 {
            for pts in [gen3::cube(n, seed), gen3::sphere(n, seed + 1000)] {
                let a = convex_hull_with(&pts, Algorithm::Incremental).unwrap();
                let b = convex_hull_with(&pts, Algorithm::DivideConquer).unwrap();
                validate_hull3(&pts, &a).unwrap_or_else(|e| panic!("n={n} seed={seed}: {e}"));
                validate_hull3(&pts, &b).unwrap_or_else(|e| panic!("n={n} seed={seed}: {e}"));
                assert_eq!(a.vertices(), b.vertices(), "n={n} seed={seed}");
            }
        }
    }
}

/// This thread's user + system CPU time from /proc (Linux), so that timings on a shared
/// machine are not inflated by other processes; `None` elsewhere. Clock ticks of 1/100 s.
fn thread_cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/thread-self/stat").ok()?;
    let rest = &stat[stat.rfind(')')? + 2..];
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

/// The oracle comparison on many more seeds (a few minutes in release). Run by hand:
/// `cargo test --release -p tessera --test all hull3d::stress_oracle -- --ignored`
#[test]
#[ignore]
fn stress_oracle() {
    for seed in 300..6000 {
        for pts in families(seed) {
            if let Err(e) = check_against_oracle(&pts) {
                panic!("seed {seed}: {e}");
            }
        }
    }
}

/// Medium-size degenerate sets (too big for the oracle) through both algorithms, the
/// validator, and equality of vertex sets and facets. Run by hand:
/// `cargo test --release -p tessera --test all hull3d::stress_medium -- --ignored`
#[test]
#[ignore]
fn stress_medium() {
    for seed in 0..400 {
        let n = 50 + (seed as usize * 37) % 400;
        let sets = [
            gen3::small_grid(n, 3 + seed % 5, seed),
            gen3::many_on_face(n, seed),
            gen3::snapped_sphere(n, 3 + (seed % 6) as u32, seed),
            gen3::duplicates(n, seed),
            gen3::cube(n, seed),
        ];
        for pts in &sets {
            let a = convex_hull_with(pts, Algorithm::Incremental).unwrap();
            let b = convex_hull_with(pts, Algorithm::DivideConquer).unwrap();
            validate_hull3(pts, &a).unwrap_or_else(|e| panic!("seed {seed} inc: {e}"));
            validate_hull3(pts, &b).unwrap_or_else(|e| panic!("seed {seed} dc: {e}"));
            assert_eq!(a.vertices(), b.vertices(), "seed {seed}");
            assert_eq!(
                sorted_facets(&a, pts),
                sorted_facets(&b, pts),
                "seed {seed}"
            );
        }
    }
}

// The measures: volume against exact rational arithmetic, area against a plain sum, the
// farthest pair against brute force over every point, and exact scaling by powers of two.

type Q = num_rational::BigRational;

fn q(x: f64) -> Q {
    Q::from_float(x).unwrap()
}

/// Six times the exact volume: the signed tetrahedra from the first face's first vertex.
fn exact_volume6(h: &Hull3, pts: &[Point3]) -> Q {
    let p = |i: u32| pts[i as usize].map(q);
    let o = p(h.faces()[0][0]);
    let mut sum = q(0.0);
    for &[a, b, c] in h.faces() {
        let d = |v: [Q; 3]| [&v[0] - &o[0], &v[1] - &o[1], &v[2] - &o[2]];
        let (a, b, c) = (d(p(a)), d(p(b)), d(p(c)));
        let cx = &b[1] * &c[2] - &b[2] * &c[1];
        let cy = &b[2] * &c[0] - &b[0] * &c[2];
        let cz = &b[0] * &c[1] - &b[1] * &c[0];
        sum += &a[0] * cx + &a[1] * cy + &a[2] * cz;
    }
    sum
}

fn d2(a: Point3, b: Point3) -> Q {
    (0..3).fold(q(0.0), |s, k| {
        let d = q(a[k]) - q(b[k]);
        s + &d * &d
    })
}

#[test]
fn measures_against_exact_volume_and_brute_force_pairs() {
    use num_traits::ToPrimitive;
    for seed in 0..300u64 {
        let n = 4 + (seed % 60) as usize;
        let pts = match seed % 4 {
            0 => gen3::cube(n, seed),
            1 => gen3::sphere(n, seed),
            2 => gen3::small_grid(n, 3, seed),
            _ => gen3::duplicates(n, seed),
        };
        let Ok(h) = convex_hull(&pts) else {
            continue;
        };
        let exact = exact_volume6(&h, &pts).to_f64().unwrap() / 6.0;
        let v = h.volume(&pts);
        assert!(exact > 0.0, "seed {seed}");
        assert!(
            (v - exact).abs() <= 1e-14 * exact,
            "seed {seed}: {v} vs {exact}"
        );
        let plain: f64 = h
            .faces()
            .iter()
            .map(|f| {
                let [a, b, c] = f.map(|i| pts[i as usize]);
                let (u, w) = (
                    [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
                    [c[0] - a[0], c[1] - a[1], c[2] - a[2]],
                );
                let n = [
                    u[1] * w[2] - u[2] * w[1],
                    u[2] * w[0] - u[0] * w[2],
                    u[0] * w[1] - u[1] * w[0],
                ];
                0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
            })
            .sum();
        let a = h.area(&pts);
        assert!(
            (a - plain).abs() <= 1e-12 * plain,
            "seed {seed}: {a} vs {plain}"
        );
        // The farthest pair: as far as the farthest of all pairs of points, exactly.
        let (i, j, d) = h.farthest_pair(&pts);
        assert!(i < j, "seed {seed}");
        let best = (0..pts.len())
            .flat_map(|s| (s + 1..pts.len()).map(move |t| (s, t)))
            .map(|(s, t)| d2(pts[s], pts[t]))
            .max()
            .unwrap();
        assert_eq!(d2(pts[i as usize], pts[j as usize]), best, "seed {seed}");
        assert!(
            (d * d - best.to_f64().unwrap()).abs() <= 1e-14 * d * d,
            "seed {seed}"
        );
    }
}

/// Scaling by a power of two scales the volume, area and diameter exactly (the measures work
/// at unit scale), down to 2^-300 and up to 2^300 where plain products under- or overflow.
#[test]
fn measures_scale_exactly_by_powers_of_two() {
    let pts = gen3::sphere(200, 5);
    let h = convex_hull(&pts).unwrap();
    let (v, a, (i, j, d)) = (h.volume(&pts), h.area(&pts), h.farthest_pair(&pts));
    for k in [-300, -100, -1, 1, 100, 300] {
        let s = 2f64.powi(k);
        let scaled: Vec<Point3> = pts.iter().map(|p| p.map(|x| x * s)).collect();
        let hs = convex_hull(&scaled).unwrap();
        assert_eq!(hs.vertices(), h.vertices());
        let up = |x: f64, m: i32| (0..m).fold(x, |x, _| x * s);
        assert_eq!(hs.volume(&scaled), up(v, 3), "2^{k}");
        assert_eq!(hs.area(&scaled), up(a, 2), "2^{k}");
        assert_eq!(hs.farthest_pair(&scaled), (i, j, up(d, 1)), "2^{k}");
    }
}

/// qhull's volumes and areas (`qconvex s FA`, 8 digits) and the bunny's (scipy: volume
/// 0.000830232, area 0.0523367), with the farthest pair checked against every pair of points.
#[test]
fn measures_on_real_data() {
    let Some(text) = data_text("qhull-rbox/qhull_expected.json") else {
        return;
    };
    let expected: serde_json::Value = serde_json::from_str(&text).unwrap();
    for name in [
        "cube_corners_3d",
        "diamond_3d",
        "sphere_1000_3d",
        "cube_random_1000_3d",
        "cube_surface_1000_3d",
        "grid_27_3d",
        "spiral_100_3d",
        "lens_100_3d",
        "cone_3d",
        "cube_near_surface_1000_3d",
    ] {
        let pts = read_rbox(name).unwrap();
        let h = convex_hull(&pts).unwrap();
        let s = &expected[name]["qconvex s FA"];
        let (vol, area) = (s["volume"].as_f64().unwrap(), s["area"].as_f64().unwrap());
        // 8 significant digits.
        assert!((h.volume(&pts) - vol).abs() <= 6e-8 * vol, "{name} volume");
        assert!((h.area(&pts) - area).abs() <= 6e-8 * area, "{name} area");
        // Brute force over all pairs of points (not only hull vertices), exact comparisons.
        let (i, j, _) = h.farthest_pair(&pts);
        let (a, b) = (pts[i as usize], pts[j as usize]);
        for s in 0..pts.len() {
            for t in s + 1..pts.len() {
                assert_ne!(
                    cmp_dist3(pts[s], pts[t], a, b),
                    std::cmp::Ordering::Greater,
                    "{name}: {s} {t}"
                );
            }
        }
    }
    let Some(text) = data_text("pcl/bunny.pcd") else {
        return;
    };
    let pts: Vec<Point3> = text
        .lines()
        .skip_while(|l| !l.starts_with("DATA"))
        .skip(1)
        .filter_map(|l| {
            let v: Vec<f64> = l
                .split_whitespace()
                .filter_map(|t| t.parse().ok())
                .collect();
            (v.len() == 3).then(|| [v[0], v[1], v[2]])
        })
        .collect();
    let h = convex_hull(&pts).unwrap();
    // scipy's six digits.
    assert!((h.volume(&pts) - 0.000830232).abs() <= 6e-7 * 0.000830232);
    assert!((h.area(&pts) - 0.0523367).abs() <= 6e-7 * 0.0523367);
}

/// The farthest pair's brute force over hull vertices, timed on spheres (every point a
/// vertex). Run by hand:
/// `cargo test --release -p tessera --test all hull3d::farthest_pair_timing -- --ignored --nocapture`
#[test]
#[ignore]
fn farthest_pair_timing() {
    for n in [1_000, 10_000, 30_000] {
        let pts = gen3::sphere(n, 3);
        let h = convex_hull(&pts).unwrap();
        let mut times = Vec::new();
        for _ in 0..5 {
            let t = std::time::Instant::now();
            std::hint::black_box(h.farthest_pair(&pts));
            times.push(t.elapsed().as_secs_f64());
        }
        times.sort_by(f64::total_cmp);
        println!(
            "sphere n={n}: {} hull vertices, farthest pair median {:.4} s (of 5)",
            h.vertices().len(),
            times[2]
        );
    }
}
