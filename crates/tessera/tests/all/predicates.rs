//! Exactness of `tessera::predicates` against an independent num-bigint oracle on hundreds of
//! thousands of near-degenerate cases, Shewchuk's hard fixtures, symmetry properties, and the
//! underflow/overflow cases where plain adaptive predicates fail.
//!
//! Always on: 10⁵ cases per predicate (about 10 s in release on the 2-core machine). The
//! 10⁶-per-predicate run and the speed table are `#[ignore]`d; run them with
//! `cargo test --release -p tessera --test all predicates -- --ignored --nocapture`.

mod gen;
mod oracle;

use gen::{circle65, comb, sphere9, sub, Gen};
use std::cmp::Ordering;
use tessera::predicates::{self as pr, exact, CircleSide, Orientation, PlaneSide, SphereSide};

type P2 = [f64; 2];
type P3 = [f64; 3];

fn o2(o: Orientation) -> Ordering {
    match o {
        Orientation::Ccw => Ordering::Greater,
        Orientation::Cw => Ordering::Less,
        Orientation::Collinear => Ordering::Equal,
    }
}
fn oc(o: CircleSide) -> Ordering {
    match o {
        CircleSide::Inside => Ordering::Greater,
        CircleSide::Outside => Ordering::Less,
        CircleSide::On => Ordering::Equal,
    }
}
fn op(o: PlaneSide) -> Ordering {
    match o {
        PlaneSide::Below => Ordering::Greater,
        PlaneSide::Above => Ordering::Less,
        PlaneSide::On => Ordering::Equal,
    }
}
fn os(o: SphereSide) -> Ordering {
    match o {
        SphereSide::Inside => Ordering::Greater,
        SphereSide::Outside => Ordering::Less,
        SphereSide::On => Ordering::Equal,
    }
}

// ---------------------------------------------------------------------------------------------
// Case generators: one per predicate, each drawing from the families in `gen`.

fn case_orient2d(g: &mut Gen) -> [P2; 3] {
    match g.family() {
        0 => {
            let (a, b) = (g.point(), g.point());
            let c = comb(a, &[(2.0 * g.unit(), sub(b, a))]);
            let mut p = [a, b, c];
            g.finish(&mut p);
            p
        }
        1 => {
            let (a, u) = (g.int_point(50), g.int_point(20));
            let (i, j) = (g.int(30), g.int(30));
            let mut p = [a, comb(a, &[(i, u)]), comb(a, &[(j, u)])];
            g.finish_exact(&mut p);
            p
        }
        2 => [g.mixed_point(), g.mixed_point(), g.mixed_point()],
        3 => {
            // A line through points of very different magnitudes.
            let (a, b) = (g.mixed_point(), g.mixed_point());
            let t = g.unit() * g.pick(&[1e-200, 1e-20, 1.0, 1e20, 1e200]);
            let mut p = [a, b, comb(a, &[(t, sub(b, a))])];
            g.jitter(&mut p);
            p
        }
        4 => {
            let t = g.transform();
            [g.point(), g.point(), g.point()].map(|x| t.apply(x))
        }
        _ => {
            let mut p = [g.mixed_point(), g.point(), g.int_point(3)];
            g.duplicate(&mut p);
            p
        }
    }
}

fn case_incircle(g: &mut Gen) -> [P2; 4] {
    match g.family() {
        0 => {
            let (c, r) = (g.point::<2>(), g.rng.range(0.1, 2.0));
            let mut p: [P2; 4] = std::array::from_fn(|_| {
                let t = g.rng.range(0.0, std::f64::consts::TAU);
                [c[0] + r * t.cos(), c[1] + r * t.sin()]
            });
            g.finish(&mut p);
            p
        }
        1 => {
            let ring = circle65();
            let o = g.int_point::<2>(40);
            let mut p: [P2; 4] = std::array::from_fn(|_| {
                let q = g.pick(&ring);
                [q[0] + o[0], q[1] + o[1]]
            });
            g.finish_exact(&mut p);
            p
        }
        2 => std::array::from_fn(|_| g.mixed_point()),
        3 => {
            // A huge circle through the origin and a tiny fourth point near the origin.
            let r = g.pick(&[1e-150, 1.0, 1e100, 1e150, 1e200]);
            let mut p = [[0.0, 0.0], [2.0 * r, 0.0], [r, r], g.mixed_point()];
            p[0] = [g.mixed() * 1e-100, g.mixed() * 1e-100];
            g.jitter(&mut p[..3]);
            p
        }
        4 => {
            let t = g.transform();
            [g.point(), g.point(), g.point(), g.point()].map(|x| t.apply(x))
        }
        _ => {
            // Collinear a, b, c (a degenerate circle) and duplicates.
            let (a, b) = (g.point(), g.point());
            let mut p = [a, b, comb(a, &[(g.unit(), sub(b, a))]), g.mixed_point()];
            g.duplicate(&mut p);
            p
        }
    }
}

fn case_orient3d(g: &mut Gen) -> [P3; 4] {
    match g.family() {
        0 => {
            let (a, b, c) = (g.point(), g.point(), g.point());
            let d = comb(a, &[(2.0 * g.unit(), sub(b, a)), (2.0 * g.unit(), sub(c, a))]);
            let mut p = [a, b, c, d];
            g.finish(&mut p);
            p
        }
        1 => {
            let (a, u, v) = (g.int_point(50), g.int_point(20), g.int_point(20));
            let terms = |g: &mut Gen| [(g.int(10), u), (g.int(10), v)];
            let mut p = [
                a,
                comb(a, &terms(g)),
                comb(a, &terms(g)),
                comb(a, &terms(g)),
            ];
            g.finish_exact(&mut p);
            p
        }
        2 => std::array::from_fn(|_| g.mixed_point()),
        3 => {
            let (a, b, c) = (g.mixed_point(), g.mixed_point(), g.mixed_point());
            let s = g.pick(&[1e-200, 1e-20, 1.0, 1e20, 1e200]);
            let d = comb(a, &[(s * g.unit(), sub(b, a)), (s * g.unit(), sub(c, a))]);
            let mut p = [a, b, c, d];
            g.jitter(&mut p);
            p
        }
        4 => {
            let t = g.transform();
            [g.point(), g.point(), g.point(), g.point()].map(|x| t.apply(x))
        }
        _ => {
            let (a, b) = (g.point(), g.point());
            let mut p = [a, b, comb(a, &[(g.unit(), sub(b, a))]), g.mixed_point()];
            g.duplicate(&mut p);
            p
        }
    }
}

fn unit_vector(g: &mut Gen) -> P3 {
    loop {
        let v: P3 = g.point();
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if n > 0.1 && n <= 1.0 {
            return v.map(|x| x / n);
        }
    }
}

fn case_insphere(g: &mut Gen) -> [P3; 5] {
    match g.family() {
        0 => {
            let (c, r) = (g.point::<3>(), g.rng.range(0.1, 2.0));
            let mut p: [P3; 5] = std::array::from_fn(|_| {
                let u = unit_vector(g);
                std::array::from_fn(|k| c[k] + r * u[k])
            });
            g.finish(&mut p);
            p
        }
        1 => {
            let ball = sphere9();
            let o = g.int_point::<3>(40);
            let mut p: [P3; 5] = std::array::from_fn(|_| {
                let q = g.pick(&ball);
                std::array::from_fn(|k| q[k] + o[k])
            });
            g.finish_exact(&mut p);
            p
        }
        2 => std::array::from_fn(|_| g.mixed_point()),
        3 => {
            let r = g.pick(&[1e-60, 1.0, 1e40, 1e60]);
            let mut p = [
                [0.0, 0.0, 0.0],
                [2.0 * r, 0.0, 0.0],
                [r, r, 0.0],
                [r, 0.0, r],
                g.mixed_point(),
            ];
            p[0] = [g.mixed() * 1e-100, g.mixed() * 1e-100, g.mixed() * 1e-100];
            g.jitter(&mut p[..4]);
            p
        }
        4 => {
            let t = g.transform();
            std::array::from_fn(|_| t.apply(g.point()))
        }
        _ => {
            // Coplanar a, b, c, d and duplicates.
            let (a, b, c) = (g.point(), g.point(), g.point());
            let d = comb(a, &[(g.unit(), sub(b, a)), (g.unit(), sub(c, a))]);
            let mut p = [a, b, c, d, g.mixed_point()];
            g.duplicate(&mut p);
            p
        }
    }
}

/// Four 2D points `a, b, c, d` where `d − c` is nearly `t·(b − a)` turned by `turn`
/// (0: parallel, 1: perpendicular, 2: rotated by a random angle, same length).
fn case_pair2(g: &mut Gen, turn: u8) -> [P2; 4] {
    let rotate = |g: &mut Gen, v: P2| -> P2 {
        match turn {
            0 => {
                let t = 2.0 * g.unit();
                [t * v[0], t * v[1]]
            }
            1 => {
                let t = 2.0 * g.unit();
                [-t * v[1], t * v[0]]
            }
            _ => {
                let th = g.rng.range(0.0, std::f64::consts::TAU);
                let (s, c) = th.sin_cos();
                [c * v[0] - s * v[1], s * v[0] + c * v[1]]
            }
        }
    };
    let exact_rotate = |g: &mut Gen, v: P2| -> P2 {
        match turn {
            0 => {
                let t = g.int(5);
                [t * v[0], t * v[1]]
            }
            1 => {
                let t = g.int(5);
                [-t * v[1], t * v[0]]
            }
            _ => [v[1], -v[0]],
        }
    };
    match g.family() {
        0 => {
            let (a, b, c) = (g.point(), g.point(), g.point());
            let v = rotate(g, sub(b, a));
            let mut p = [a, b, c, comb(c, &[(1.0, v)])];
            g.finish(&mut p);
            p
        }
        1 => {
            let (a, c) = (g.int_point::<2>(50), g.int_point::<2>(50));
            let u = if turn == 2 {
                let q = g.pick(&circle65());
                let r = g.pick(&circle65());
                let mut p = [a, comb(a, &[(1.0, q)]), c, comb(c, &[(1.0, r)])];
                g.finish_exact(&mut p);
                return p;
            } else {
                g.int_point::<2>(20)
            };
            let v = exact_rotate(g, u);
            let mut p = [a, comb(a, &[(1.0, u)]), c, comb(c, &[(1.0, v)])];
            g.finish_exact(&mut p);
            p
        }
        2 => std::array::from_fn(|_| g.mixed_point()),
        3 => {
            let (a, b, c) = (g.mixed_point(), g.mixed_point(), g.mixed_point());
            let v = rotate(g, sub(b, a));
            let mut p = [a, b, c, comb(c, &[(1.0, v)])];
            g.jitter(&mut p);
            p
        }
        4 => {
            let t = g.transform();
            std::array::from_fn(|_| t.apply(g.point()))
        }
        _ => {
            let mut p = [g.point(), g.mixed_point(), g.point(), g.int_point(3)];
            g.duplicate(&mut p);
            p
        }
    }
}

/// `a, b, c, d` in 3D with `|c − d|` nearly (or exactly) `|a − b|`.
fn case_dist3(g: &mut Gen) -> [P3; 4] {
    match g.family() {
        0 => {
            let (a, b, c) = (g.point::<3>(), g.point::<3>(), g.point::<3>());
            let n = sub(b, a);
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            let u = unit_vector(g);
            let mut p = [a, b, c, comb(c, &[(len, u)])];
            g.finish(&mut p);
            p
        }
        1 => {
            // Permuting and negating coordinates keeps the length exactly.
            let (a, c, u) = (g.int_point::<3>(50), g.int_point::<3>(50), g.int_point::<3>(20));
            let mut v = u;
            v.rotate_left(g.rng.below(3) as usize);
            v[0] = -v[0];
            let mut p = [a, comb(a, &[(1.0, u)]), c, comb(c, &[(1.0, v)])];
            g.finish_exact(&mut p);
            p
        }
        2 => std::array::from_fn(|_| g.mixed_point()),
        3 => {
            let (a, b, c) = (g.mixed_point::<3>(), g.mixed_point::<3>(), g.mixed_point::<3>());
            let mut v = sub(b, a);
            v.rotate_left(1);
            let mut p = [a, b, c, comb(c, &[(1.0, v)])];
            g.jitter(&mut p);
            p
        }
        4 => {
            let t = g.transform();
            std::array::from_fn(|_| t.apply(g.point()))
        }
        _ => {
            let mut p = [g.point(), g.mixed_point(), g.point(), g.int_point(3)];
            g.duplicate(&mut p);
            p
        }
    }
}

/// `a, b, c, p, q` with `q − p` nearly (or exactly) parallel to the plane of `a, b, c`.
fn case_plane_distance(g: &mut Gen) -> [P3; 5] {
    match g.family() {
        0 => {
            let (a, b, c, p) = (g.point(), g.point(), g.point(), g.point());
            let q = comb(p, &[(2.0 * g.unit(), sub(b, a)), (2.0 * g.unit(), sub(c, a))]);
            let mut x = [a, b, c, p, q];
            g.finish(&mut x);
            x
        }
        1 => {
            let (a, u, v, p) = (
                g.int_point(50),
                g.int_point(20),
                g.int_point(20),
                g.int_point(50),
            );
            let (i, j) = (g.int(10), g.int(10));
            let mut x = [
                a,
                comb(a, &[(1.0, u)]),
                comb(a, &[(1.0, v)]),
                p,
                comb(p, &[(i, u), (j, v)]),
            ];
            g.finish_exact(&mut x);
            x
        }
        2 => std::array::from_fn(|_| g.mixed_point()),
        3 => {
            let (a, b, c, p) = (
                g.mixed_point(),
                g.mixed_point(),
                g.mixed_point(),
                g.mixed_point(),
            );
            let s = g.pick(&[1e-200, 1e-20, 1.0, 1e20, 1e200]);
            let q = comb(p, &[(s * g.unit(), sub(b, a)), (s * g.unit(), sub(c, a))]);
            let mut x = [a, b, c, p, q];
            g.jitter(&mut x);
            x
        }
        4 => {
            let t = g.transform();
            std::array::from_fn(|_| t.apply(g.point()))
        }
        _ => {
            let mut x = [g.point(), g.point(), g.mixed_point(), g.point(), g.int_point(3)];
            g.duplicate(&mut x);
            x
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The driver: fast predicate, big-number reference and num-bigint oracle must agree.

fn finite<const D: usize>(pts: &[[f64; D]]) -> bool {
    pts.iter().flatten().all(|x| x.is_finite())
}

/// Runs `n` cases; returns how many were [negative, zero, positive].
fn run<const D: usize, const N: usize>(
    name: &str,
    n: usize,
    seed: u64,
    case: impl Fn(&mut Gen) -> [[f64; D]; N],
    fast: impl Fn(&[[f64; D]; N]) -> Ordering,
    reference: impl Fn(&[[f64; D]; N]) -> Ordering,
    oracle: impl Fn(&[[f64; D]; N]) -> Ordering,
    baseline: impl Fn(&[[f64; D]; N]) -> f64,
) -> [usize; 3] {
    let mut g = Gen::new(seed);
    let mut counts = [0usize; 3];
    let mut baseline_wrong = 0;
    let mut done = 0;
    while done < n {
        let pts = case(&mut g);
        if !finite(&pts) {
            continue;
        }
        let want = oracle(&pts);
        let got = fast(&pts);
        assert_eq!(got, want, "{name} case {done} (seed {seed}): {pts:?}");
        assert_eq!(reference(&pts), want, "{name} exact:: case {done}: {pts:?}");
        counts[(want as i8 + 1) as usize] += 1;
        let b = baseline(&pts);
        if b.partial_cmp(&0.0) != Some(want) {
            baseline_wrong += 1;
        }
        done += 1;
    }
    println!(
        "{name}: {n} cases, signs [-, 0, +] = {counts:?}; baseline wrong on {baseline_wrong}"
    );
    // The generators must really produce the hard cases: degenerate answers and both signs.
    assert!(counts[1] * 20 >= n, "{name}: too few degenerate cases {counts:?}");
    assert!(counts[0] * 10 >= n && counts[2] * 10 >= n, "{name}: {counts:?}");
    counts
}

fn rc(p: P2) -> robust::Coord<f64> {
    robust::Coord { x: p[0], y: p[1] }
}

fn rc3(p: P3) -> robust::Coord3D<f64> {
    robust::Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    }
}

fn naive_dist<const D: usize>(a: [f64; D], b: [f64; D]) -> f64 {
    (0..D).map(|k| (a[k] - b[k]) * (a[k] - b[k])).sum()
}

fn orient2d_all(n: usize, seed: u64) {
    run(
        "orient2d",
        n,
        seed,
        case_orient2d,
        |p| o2(pr::orient2d(p[0], p[1], p[2])),
        |p| o2(exact::orient2d(p[0], p[1], p[2])),
        |p| oracle::orient2d(p[0], p[1], p[2]),
        |p| robust::orient2d(rc(p[0]), rc(p[1]), rc(p[2])),
    );
}

fn incircle_all(n: usize, seed: u64) {
    run(
        "incircle",
        n,
        seed,
        case_incircle,
        |p| oc(pr::incircle(p[0], p[1], p[2], p[3])),
        |p| oc(exact::incircle(p[0], p[1], p[2], p[3])),
        |p| oracle::incircle(p[0], p[1], p[2], p[3]),
        |p| robust::incircle(rc(p[0]), rc(p[1]), rc(p[2]), rc(p[3])),
    );
}

fn orient3d_all(n: usize, seed: u64) {
    run(
        "orient3d",
        n,
        seed,
        case_orient3d,
        |p| op(pr::orient3d(p[0], p[1], p[2], p[3])),
        |p| op(exact::orient3d(p[0], p[1], p[2], p[3])),
        |p| oracle::orient3d(p[0], p[1], p[2], p[3]),
        |p| robust::orient3d(rc3(p[0]), rc3(p[1]), rc3(p[2]), rc3(p[3])),
    );
}

fn insphere_all(n: usize, seed: u64) {
    run(
        "insphere",
        n,
        seed,
        case_insphere,
        |p| os(pr::insphere(p[0], p[1], p[2], p[3], p[4])),
        |p| os(exact::insphere(p[0], p[1], p[2], p[3], p[4])),
        |p| oracle::insphere(p[0], p[1], p[2], p[3], p[4]),
        |p| robust::insphere(rc3(p[0]), rc3(p[1]), rc3(p[2]), rc3(p[3]), rc3(p[4])),
    );
}

fn cross_all(n: usize, seed: u64) {
    run(
        "cross_sign",
        n,
        seed,
        |g| case_pair2(g, 0),
        |p| o2(pr::cross_sign(p[0], p[1], p[2], p[3])),
        |p| o2(exact::cross_sign(p[0], p[1], p[2], p[3])),
        |p| oracle::cross(p[0], p[1], p[2], p[3]),
        |p| (p[1][0] - p[0][0]) * (p[3][1] - p[2][1]) - (p[1][1] - p[0][1]) * (p[3][0] - p[2][0]),
    );
}

fn dot_all(n: usize, seed: u64) {
    run(
        "dot_sign",
        n,
        seed,
        |g| case_pair2(g, 1),
        |p| pr::dot_sign(p[0], p[1], p[2], p[3]),
        |p| exact::dot_sign(p[0], p[1], p[2], p[3]),
        |p| oracle::dot(p[0], p[1], p[2], p[3]),
        |p| (p[1][0] - p[0][0]) * (p[3][0] - p[2][0]) + (p[1][1] - p[0][1]) * (p[3][1] - p[2][1]),
    );
}

fn dist2_all(n: usize, seed: u64) {
    run(
        "cmp_dist2",
        n,
        seed,
        |g| case_pair2(g, 2),
        |p| pr::cmp_dist2(p[0], p[1], p[2], p[3]),
        |p| exact::cmp_dist2(p[0], p[1], p[2], p[3]),
        |p| oracle::dist(p[0], p[1], p[2], p[3]),
        |p| naive_dist(p[0], p[1]) - naive_dist(p[2], p[3]),
    );
}

fn dist3_all(n: usize, seed: u64) {
    run(
        "cmp_dist3",
        n,
        seed,
        case_dist3,
        |p| pr::cmp_dist3(p[0], p[1], p[2], p[3]),
        |p| exact::cmp_dist3(p[0], p[1], p[2], p[3]),
        |p| oracle::dist(p[0], p[1], p[2], p[3]),
        |p| naive_dist(p[0], p[1]) - naive_dist(p[2], p[3]),
    );
}

fn line_distance_all(n: usize, seed: u64) {
    // p, q with q − p nearly parallel to b − a: reuse the parallel-pair generator (c, d = p, q).
    run(
        "cmp_line_distance",
        n,
        seed,
        |g| case_pair2(g, 0),
        |p| pr::cmp_line_distance(p[0], p[1], p[2], p[3]),
        |p| exact::cmp_line_distance(p[0], p[1], p[2], p[3]),
        |p| oracle::line_distance(p[0], p[1], p[2], p[3]),
        |p| robust::orient2d(rc(p[0]), rc(p[1]), rc(p[2])) - robust::orient2d(rc(p[0]), rc(p[1]), rc(p[3])),
    );
}

fn plane_distance_all(n: usize, seed: u64) {
    run(
        "cmp_plane_distance",
        n,
        seed,
        case_plane_distance,
        |p| pr::cmp_plane_distance(p[0], p[1], p[2], p[3], p[4]),
        |p| exact::cmp_plane_distance(p[0], p[1], p[2], p[3], p[4]),
        |p| oracle::plane_distance(p[0], p[1], p[2], p[3], p[4]),
        |p| robust::orient3d(rc3(p[0]), rc3(p[1]), rc3(p[2]), rc3(p[3])) - robust::orient3d(rc3(p[0]), rc3(p[1]), rc3(p[2]), rc3(p[4])),
    );
}

const QUICK: usize = 100_000;
const FULL: usize = 1_000_000;

#[test]
fn oracle_orient2d() {
    orient2d_all(QUICK, 1);
}
#[test]
fn oracle_incircle() {
    incircle_all(QUICK, 2);
}
#[test]
fn oracle_orient3d() {
    orient3d_all(QUICK, 3);
}
#[test]
fn oracle_insphere() {
    insphere_all(QUICK, 4);
}
#[test]
fn oracle_cross_sign() {
    cross_all(QUICK, 5);
}
#[test]
fn oracle_dot_sign() {
    dot_all(QUICK, 6);
}
#[test]
fn oracle_cmp_dist2() {
    dist2_all(QUICK, 7);
}
#[test]
fn oracle_cmp_dist3() {
    dist3_all(QUICK, 8);
}
#[test]
fn oracle_cmp_line_distance() {
    line_distance_all(QUICK, 9);
}
#[test]
fn oracle_cmp_plane_distance() {
    plane_distance_all(QUICK, 10);
}

/// 10⁶ fresh cases per predicate (different seeds from the always-on tests). Takes about two
/// minutes in release: `cargo test --release -p tessera --test all oracle_full -- --ignored`.
#[test]
#[ignore]
fn oracle_full_1m_each() {
    orient2d_all(FULL, 101);
    incircle_all(FULL, 102);
    orient3d_all(FULL, 103);
    insphere_all(FULL, 104);
    cross_all(FULL, 105);
    dot_all(FULL, 106);
    dist2_all(FULL, 107);
    dist3_all(FULL, 108);
    line_distance_all(FULL, 109);
    plane_distance_all(FULL, 110);
}
