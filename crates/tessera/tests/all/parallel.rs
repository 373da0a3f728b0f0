//! The parallel Delaunay build (`delaunay::triangulate_parallel`) and its seam predicate
//! (`predicates::cmp_circle_max_x`).
//!
//! * The predicate against an independent exact oracle (rational circumcentre and radius) on
//!   random, near-tangent, exactly tangent and badly scaled circles.
//! * The split build against the sequential one: the same triangles (as index triples), hull
//!   and duplicates on every generator, with the split forced down to leaves of 4 points so the seam
//!   code runs on thousands of small and degenerate sets, plus the exact validator.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, Zero};
use std::cmp::Ordering;
use tessera::delaunay::{triangulate, triangulate_parallel, triangulate_parallel_from, Path};
use tessera::predicates::{cmp_circle_max_x, exact};
use tessera::validate::{validate, validate_delaunay};
use tessera::Triangulation;
use tessera_testing::{gen2, rng::Rng};

type P = [f64; 2];

fn q(x: f64) -> BigRational {
    BigRational::from_float(x).expect("finite")
}

/// Rightmost x of the circle through a, b, c against m, from the exact rational centre.
fn oracle(a: P, b: P, c: P, m: f64) -> Ordering {
    let (ax, ay, bx, by, cx, cy) = (q(a[0]), q(a[1]), q(b[0]), q(b[1]), q(c[0]), q(c[1]));
    // The centre (x, y) solves 2(b − a)·(x, y) = |b|² − |a|², 2(c − a)·(x, y) = |c|² − |a|².
    let two = BigRational::from_integer(BigInt::from(2));
    let (a11, a12) = (&two * (&bx - &ax), &two * (&by - &ay));
    let (a21, a22) = (&two * (&cx - &ax), &two * (&cy - &ay));
    let n2 = |x: &BigRational, y: &BigRational| x * x + y * y;
    let r1 = n2(&bx, &by) - n2(&ax, &ay);
    let r2 = n2(&cx, &cy) - n2(&ax, &ay);
    let det = &a11 * &a22 - &a12 * &a21;
    if det.is_zero() {
        return Ordering::Greater;
    }
    let x = (&r1 * &a22 - &a12 * &r2) / &det;
    let y = (&a11 * &r2 - &r1 * &a21) / &det;
    let r2 = n2(&(&ax - &x), &(&ay - &y));
    let gap = q(m) - &x; // m − centre: the disk is left of the line when gap > 0 and gap² > r²
    if !gap.is_positive() {
        return Ordering::Greater;
    }
    r2.cmp(&(&gap * &gap))
}

#[test]
fn circle_max_x_matches_the_rational_oracle() {
    let mut r = Rng::new(41);
    let mut seen = [0usize; 3];
    let cases = if cfg!(debug_assertions) {
        3_000
    } else {
        60_000
    };
    for i in 0..cases {
        let (a, b, c, m) = match i % 4 {
            // Random triangles, m near the rightmost x as computed in floating point.
            0 | 1 => {
                let a = [r.f64(), r.f64()];
                let b = [r.f64(), r.f64()];
                let c = [r.f64(), r.f64()];
                let (x, y) = approx_centre(a, b, c);
                let rad = ((a[0] - x).powi(2) + (a[1] - y).powi(2)).sqrt();
                let mut m = x + rad;
                for _ in 0..r.below(8) {
                    m = if r.below(2) == 0 {
                        m.next_up()
                    } else {
                        m.next_down()
                    };
                }
                if i % 4 == 1 {
                    m += r.range(-1e-9, 1e-9);
                }
                (a, b, c, m)
            }
            // Exactly tangent integer circles (Pythagorean points), and one ulp either side.
            2 => {
                let (px, py) = (r.below(200) as f64 - 100.0, r.below(200) as f64 - 100.0);
                let pts = [
                    [5.0, 0.0],
                    [-3.0, 4.0],
                    [0.0, -5.0],
                    [4.0, 3.0],
                    [-5.0, 0.0],
                    [3.0, -4.0],
                ];
                let pick = |k: u64| pts[k as usize];
                let (u, v, w) = (pick(r.below(6)), pick(r.below(6)), pick(r.below(6)));
                let sh = |p: P| [p[0] + px, p[1] + py];
                let m = match r.below(3) {
                    0 => px + 5.0,
                    1 => (px + 5.0).next_up(),
                    _ => (px + 5.0).next_down(),
                };
                (sh(u), sh(v), sh(w), m)
            }
            // Random triangles at awkward scales and offsets, m anywhere near.
            _ => {
                let s: f64 = [1e-300, 1e-150, 1.0, 1e150, 1e300][r.below(5) as usize];
                let off = [0.0, 1e15, -3.5e7][r.below(3) as usize] * s.min(1.0);
                let p = |r: &mut Rng| [r.f64() * s + off, r.f64() * s + off];
                let (a, b, c) = (p(&mut r), p(&mut r), p(&mut r));
                let m = r.range(-1.0, 2.0) * s + off;
                (a, b, c, m)
            }
        };
        let want = oracle(a, b, c, m);
        assert_eq!(cmp_circle_max_x(a, b, c, m), want, "{a:?} {b:?} {c:?} {m}");
        assert_eq!(
            exact::cmp_circle_max_x(a, b, c, m),
            want,
            "exact {a:?} {b:?} {c:?} {m}"
        );
        // Orientation does not matter.
        assert_eq!(cmp_circle_max_x(b, a, c, m), want);
        seen[match want {
            Ordering::Less => 0,
            Ordering::Equal => 1,
            Ordering::Greater => 2,
        }] += 1;
    }
    assert!(
        seen.iter().all(|&k| k > 100),
        "every outcome is exercised: {seen:?}"
    );
    // Collinear: no circle, never left of anything.
    assert_eq!(
        cmp_circle_max_x([0.0, 0.0], [1.0, 1.0], [2.0, 2.0], 1e300),
        Ordering::Greater
    );
}

fn approx_centre(a: P, b: P, c: P) -> (f64, f64) {
    let (bx, by, cx, cy) = (b[0] - a[0], b[1] - a[1], c[0] - a[0], c[1] - a[1]);
    let d = 2.0 * (bx * cy - by * cx);
    let (b2, c2) = (bx * bx + by * by, cx * cx + cy * cy);
    (
        a[0] + (cy * b2 - by * c2) / d,
        a[1] + (bx * c2 - cx * b2) / d,
    )
}

/// Index triples rotated to start at their smallest vertex, sorted.
fn canonical(t: &Triangulation) -> Vec<[u32; 3]> {
    let mut v: Vec<[u32; 3]> = t
        .triangles()
        .iter()
        .map(|&[a, b, c]| {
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
}

/// The split build equals the sequential one and is a valid triangulation; returns whether
/// the split ran (and fails if it had to fall back for an inconsistency).
fn same_as_sequential(points: &[P], min: usize) -> bool {
    let (par, path) = triangulate_parallel_from(points, min).expect("valid input");
    assert_ne!(path, Path::Inconsistent, "n = {}: {points:?}", points.len());
    let seq = triangulate(points).expect("valid input");
    assert_eq!(
        canonical(&par),
        canonical(&seq),
        "triangles, n = {}",
        points.len()
    );
    assert_eq!(par.hull(), seq.hull(), "hull");
    assert_eq!(par.duplicates(), seq.duplicates(), "duplicates");
    assert_eq!(par.num_points(), seq.num_points());
    if let Err(v) = validate(points, &par) {
        panic!(
            "invalid split triangulation of {} points: {v:?}",
            points.len()
        );
    }
    path == Path::Split
}

type Gen = fn(usize, u64) -> Vec<P>;

#[test]
fn split_equals_sequential_on_every_generator() {
    let gens: [(&str, Gen); 14] = [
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
        ("tiny", |n, s| {
            gen2::scaled(&gen2::uniform(n, s), 1e-300, 0.0)
        }),
        ("axes", gen2::axes),
        ("centred_grid", gen2::centred_grid),
    ];
    let seeds = if cfg!(debug_assertions) { 2 } else { 12 };
    for (name, gen) in gens {
        let mut splits = 0;
        let mut runs = 0;
        for n in [8, 13, 40, 150, 600, 2500] {
            for seed in 0..seeds {
                let pts = gen(n, seed);
                runs += 1;
                splits += usize::from(same_as_sequential(&pts, 4));
                // The same set with huge coordinates and a large offset.
                if n <= 150 {
                    for v in [
                        gen2::scaled(&pts, 1e290, 0.0),
                        gen2::scaled(&pts, 1.0, 1e15),
                    ] {
                        // `mixed` already holds huge values: scaling may overflow them.
                        if v.iter().flatten().all(|c| c.is_finite()) {
                            same_as_sequential(&v, 4);
                        }
                    }
                }
            }
        }
        println!("{name}: split used in {splits} of {runs} runs");
        // Falling back is right when a piece is collinear: small grids or sets of a few repeated
        // points split into one column.
        let share = if matches!(name, "grid" | "duplicates") {
            0.6
        } else {
            0.9
        };
        if matches!(
            name,
            "uniform" | "gaussian" | "disk" | "grid" | "duplicates" | "circle"
        ) {
            assert!(
                splits as f64 > share * runs as f64,
                "{name}: the split should run on spread-out sets"
            );
        }
    }
}

#[test]
fn split_on_large_sets_is_delaunay() {
    for (pts, name) in [
        (gen2::uniform(200_000, 3), "uniform"),
        (gen2::grid(150_000, 4), "grid"),
        (gen2::gaussian(120_000, 5), "gaussian"),
    ] {
        let (par, path) = triangulate_parallel_from(&pts, 1 << 15).expect("valid input");
        assert_eq!(path, Path::Split, "{name}");
        let seq = triangulate(&pts).expect("valid input");
        assert_eq!(canonical(&par), canonical(&seq), "{name}");
        assert_eq!(par.hull(), seq.hull(), "{name}");
        validate_delaunay(&pts, &par).unwrap_or_else(|v| panic!("{name}: {v:?}"));
    }
    // The public entry point takes the same path.
    let pts = gen2::uniform(70_000, 9);
    let a = triangulate_parallel(&pts).expect("valid input");
    let b = triangulate(&pts).expect("valid input");
    assert_eq!(canonical(&a), canonical(&b));
}

#[test]
fn bad_input_is_an_error() {
    assert!(triangulate_parallel(&[]).is_err());
    assert!(triangulate_parallel(&[[0.0, f64::NAN]]).is_err());
    let mut pts = gen2::uniform(100_000, 1);
    pts[77_777] = [f64::INFINITY, 0.0];
    assert_eq!(
        triangulate_parallel(&pts).err(),
        Some(tessera::Error::NonFinite { index: 77_777 })
    );
}

/// Thousands of small integer sets on a 6 × 6 lattice: duplicates, collinear and cocircular
/// points everywhere, split lines through columns of points.
#[test]
fn split_equals_sequential_on_small_lattice_sets() {
    let mut r = Rng::new(2026);
    let runs = if cfg!(debug_assertions) { 300 } else { 4000 };
    let mut splits = 0;
    for _ in 0..runs {
        let n = 8 + r.below(56) as usize;
        let pts: Vec<P> = (0..n)
            .map(|_| [r.below(6) as f64, r.below(6) as f64])
            .collect();
        splits += usize::from(same_as_sequential(&pts, 4));
    }
    assert!(splits * 2 > runs, "split used in {splits} of {runs}");
}

/// Points on a circle: the public entry point sees from a sample's hull that the seam would
/// hold most points and runs the sequential algorithm at once (same result).
#[test]
fn circle_goes_sequential_at_once() {
    let pts = gen2::circle(100_000, 2);
    let a = triangulate_parallel(&pts).expect("valid input");
    let b = triangulate(&pts).expect("valid input");
    assert_eq!(canonical(&a), canonical(&b));
    assert_eq!(a.hull(), b.hull());
}

/// See: issue 12, defect 3 (`triangulate --threads 1` and the default gave the same triangles
/// in another order). The whole output — triangles in order, twins, hull, duplicates — is
/// the same for every thread count: the tree of splits depends on the points only.
#[test]
fn output_is_identical_for_every_thread_count() {
    let pools: Vec<rayon::ThreadPool> = [1, 2, 3, 4, 8]
        .iter()
        .map(|&k| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(k)
                .build()
                .expect("a thread pool")
        })
        .collect();
    let same = |name: &str, runs: &[Triangulation]| {
        for (k, r) in runs.iter().enumerate().skip(1) {
            assert_eq!(r.triangles(), runs[0].triangles(), "{name}: pool {k}");
            assert_eq!(r.halfedges(), runs[0].halfedges(), "{name}: pool {k}");
            assert_eq!(r.hull(), runs[0].hull(), "{name}: pool {k}");
            assert_eq!(r.duplicates(), runs[0].duplicates(), "{name}: pool {k}");
        }
    };
    // Large enough for the real split (2, 4 and 8 leaves).
    for (name, pts) in [
        ("uniform", gen2::uniform(600_000, 1)),
        ("gaussian", gen2::gaussian(300_000, 2)),
        ("grid", gen2::grid(150_000, 3)),
        ("duplicates", gen2::duplicates(140_000, 4)),
        ("centred_grid", gen2::centred_grid(140_000, 5)),
    ] {
        let runs: Vec<Triangulation> = pools
            .iter()
            .map(|p| {
                p.install(|| triangulate_parallel(&pts))
                    .expect("valid input")
            })
            .collect();
        same(name, &runs);
        assert_eq!(canonical(&runs[0]), canonical(&triangulate(&pts).unwrap()));
    }
    // Small sets split down to leaves of 8 points: deep trees, fallbacks in sub-pieces.
    for seed in 0..40 {
        let pts = gen2::mixed(300 + 37 * seed as usize, seed);
        let runs: Vec<Triangulation> = pools
            .iter()
            .map(|p| {
                p.install(|| triangulate_parallel_from(&pts, 8))
                    .expect("valid input")
                    .0
            })
            .collect();
        same(&format!("mixed seed {seed}"), &runs);
    }
}

/// The number of leaves grows with the input and is capped: TEST_MAX_LEAVES (16) leaves of at least 8 points
/// from 128 points on (forced small leaves), each split stitched and checked.
#[test]
fn deep_splits_equal_the_sequential_build() {
    let mut r = Rng::new(12);
    for n in [64usize, 128, 1000, 5000] {
        for seed in 0..6 {
            let mut pts = gen2::uniform(n, seed);
            // Some copies and some points on a split line's likely x.
            for _ in 0..n / 20 {
                let i = r.below(n as u64) as usize;
                pts.push(pts[i]);
            }
            assert!(same_as_sequential(&pts, 4), "n = {n}, seed {seed}");
        }
    }
}
