//! Exactness of `tessera::predicates` against an independent num-bigint oracle on hundreds of
//! thousands of near-degenerate cases, Shewchuk's hard fixtures, symmetry properties, and the
//! underflow/overflow cases where plain adaptive predicates fail.
//!
//! Always on: 10⁵ cases per predicate (about 12 s in release on the 2-core machine; 4·10³ in
//! debug builds). The
//! 10⁶-per-predicate run and the speed table are `#[ignore]`d; run them with
//! `cargo test --release -p tessera --test all predicates -- --ignored --nocapture`.

mod gen;
pub(crate) mod oracle;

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
            let d = comb(
                a,
                &[(2.0 * g.unit(), sub(b, a)), (2.0 * g.unit(), sub(c, a))],
            );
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
            let (a, c, u) = (
                g.int_point::<3>(50),
                g.int_point::<3>(50),
                g.int_point::<3>(20),
            );
            let mut v = u;
            v.rotate_left(g.rng.below(3) as usize);
            v[0] = -v[0];
            let mut p = [a, comb(a, &[(1.0, u)]), c, comb(c, &[(1.0, v)])];
            g.finish_exact(&mut p);
            p
        }
        2 => std::array::from_fn(|_| g.mixed_point()),
        3 => {
            let (a, b, c) = (
                g.mixed_point::<3>(),
                g.mixed_point::<3>(),
                g.mixed_point::<3>(),
            );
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
            let q = comb(
                p,
                &[(2.0 * g.unit(), sub(b, a)), (2.0 * g.unit(), sub(c, a))],
            );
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
            let mut x = [
                g.point(),
                g.point(),
                g.mixed_point(),
                g.point(),
                g.int_point(3),
            ];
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
    (name, n, seed): (&str, usize, u64),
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
    println!("{name}: {n} cases, signs [-, 0, +] = {counts:?}; baseline wrong on {baseline_wrong}");
    // The generators must really produce the hard cases: degenerate answers and both signs.
    assert!(
        counts[1] * 20 >= n,
        "{name}: too few degenerate cases {counts:?}"
    );
    assert!(
        counts[0] * 10 >= n && counts[2] * 10 >= n,
        "{name}: {counts:?}"
    );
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
        ("orient2d", n, seed),
        case_orient2d,
        |p| o2(pr::orient2d(p[0], p[1], p[2])),
        |p| o2(exact::orient2d(p[0], p[1], p[2])),
        |p| oracle::orient2d(p[0], p[1], p[2]),
        |p| robust::orient2d(rc(p[0]), rc(p[1]), rc(p[2])),
    );
}

fn incircle_all(n: usize, seed: u64) {
    run(
        ("incircle", n, seed),
        case_incircle,
        |p| oc(pr::incircle(p[0], p[1], p[2], p[3])),
        |p| oc(exact::incircle(p[0], p[1], p[2], p[3])),
        |p| oracle::incircle(p[0], p[1], p[2], p[3]),
        |p| robust::incircle(rc(p[0]), rc(p[1]), rc(p[2]), rc(p[3])),
    );
}

fn orient3d_all(n: usize, seed: u64) {
    run(
        ("orient3d", n, seed),
        case_orient3d,
        |p| op(pr::orient3d(p[0], p[1], p[2], p[3])),
        |p| op(exact::orient3d(p[0], p[1], p[2], p[3])),
        |p| oracle::orient3d(p[0], p[1], p[2], p[3]),
        |p| robust::orient3d(rc3(p[0]), rc3(p[1]), rc3(p[2]), rc3(p[3])),
    );
}

fn insphere_all(n: usize, seed: u64) {
    run(
        ("insphere", n, seed),
        case_insphere,
        |p| os(pr::insphere(p[0], p[1], p[2], p[3], p[4])),
        |p| os(exact::insphere(p[0], p[1], p[2], p[3], p[4])),
        |p| oracle::insphere(p[0], p[1], p[2], p[3], p[4]),
        |p| robust::insphere(rc3(p[0]), rc3(p[1]), rc3(p[2]), rc3(p[3]), rc3(p[4])),
    );
}

fn cross_all(n: usize, seed: u64) {
    run(
        ("cross_sign", n, seed),
        |g| case_pair2(g, 0),
        |p| o2(pr::cross_sign(p[0], p[1], p[2], p[3])),
        |p| o2(exact::cross_sign(p[0], p[1], p[2], p[3])),
        |p| oracle::cross(p[0], p[1], p[2], p[3]),
        |p| (p[1][0] - p[0][0]) * (p[3][1] - p[2][1]) - (p[1][1] - p[0][1]) * (p[3][0] - p[2][0]),
    );
}

fn dot_all(n: usize, seed: u64) {
    run(
        ("dot_sign", n, seed),
        |g| case_pair2(g, 1),
        |p| pr::dot_sign(p[0], p[1], p[2], p[3]),
        |p| exact::dot_sign(p[0], p[1], p[2], p[3]),
        |p| oracle::dot(p[0], p[1], p[2], p[3]),
        |p| (p[1][0] - p[0][0]) * (p[3][0] - p[2][0]) + (p[1][1] - p[0][1]) * (p[3][1] - p[2][1]),
    );
}

fn dist2_all(n: usize, seed: u64) {
    run(
        ("cmp_dist2", n, seed),
        |g| case_pair2(g, 2),
        |p| pr::cmp_dist2(p[0], p[1], p[2], p[3]),
        |p| exact::cmp_dist2(p[0], p[1], p[2], p[3]),
        |p| oracle::dist(p[0], p[1], p[2], p[3]),
        |p| naive_dist(p[0], p[1]) - naive_dist(p[2], p[3]),
    );
}

fn dist3_all(n: usize, seed: u64) {
    run(
        ("cmp_dist3", n, seed),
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
        ("cmp_line_distance", n, seed),
        |g| case_pair2(g, 0),
        |p| pr::cmp_line_distance(p[0], p[1], p[2], p[3]),
        |p| exact::cmp_line_distance(p[0], p[1], p[2], p[3]),
        |p| oracle::line_distance(p[0], p[1], p[2], p[3]),
        |p| {
            robust::orient2d(rc(p[0]), rc(p[1]), rc(p[2]))
                - robust::orient2d(rc(p[0]), rc(p[1]), rc(p[3]))
        },
    );
}

fn plane_distance_all(n: usize, seed: u64) {
    run(
        ("cmp_plane_distance", n, seed),
        case_plane_distance,
        |p| pr::cmp_plane_distance(p[0], p[1], p[2], p[3], p[4]),
        |p| exact::cmp_plane_distance(p[0], p[1], p[2], p[3], p[4]),
        |p| oracle::plane_distance(p[0], p[1], p[2], p[3], p[4]),
        |p| {
            robust::orient3d(rc3(p[0]), rc3(p[1]), rc3(p[2]), rc3(p[3]))
                - robust::orient3d(rc3(p[0]), rc3(p[1]), rc3(p[2]), rc3(p[4]))
        },
    );
}

// Debug builds (plain `cargo test`) run a tenth of the cases: num-bigint is slow unoptimised.
const QUICK: usize = if cfg!(debug_assertions) {
    10_000
} else {
    100_000
};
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

// ---------------------------------------------------------------------------------------------
// Shewchuk's hard cases (mourner/robust-predicates fixtures; see shared/data/README.md).

/// Reads `robust-predicates/<name>.txt`: `index coords… sign` per line. `None` (with a note)
/// when the shared data is missing.
fn fixture(name: &str) -> Option<Vec<(usize, Vec<f64>, Ordering)>> {
    let text = crate::data_text(&format!("robust-predicates/{name}.txt"))?;
    let cases = text
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|line| {
            let fields: Vec<&str> = line.split_whitespace().collect();
            let index = fields[0].parse().expect("fixture index");
            let coords: Vec<f64> = fields[1..fields.len() - 1]
                .iter()
                .map(|f| f.parse().expect("fixture coordinate"))
                .collect();
            let sign = match fields[fields.len() - 1] {
                "1" => Ordering::Greater,
                "-1" => Ordering::Less,
                "0" => Ordering::Equal,
                s => panic!("{name}: bad sign {s} in line {line}"),
            };
            (index, coords, sign)
        })
        .collect::<Vec<_>>();
    assert_eq!(cases.len(), 1000, "{name}: expected 1000 cases");
    Some(cases)
}

fn check_fixture(name: &str, arity: usize, f: impl Fn(&[f64]) -> Ordering) {
    let Some(cases) = fixture(name) else { return };
    let mut wrong = Vec::new();
    for (index, coords, sign) in &cases {
        assert_eq!(coords.len(), arity, "{name} line {index}");
        if f(coords) != *sign {
            wrong.push(*index);
        }
    }
    assert!(wrong.is_empty(), "{name}: wrong sign on lines {wrong:?}");
}

#[test]
fn fixtures_orient2d() {
    check_fixture("orient2d", 6, |c| {
        o2(pr::orient2d([c[0], c[1]], [c[2], c[3]], [c[4], c[5]]))
    });
}

#[test]
fn fixtures_incircle() {
    check_fixture("incircle", 8, |c| {
        oc(pr::incircle(
            [c[0], c[1]],
            [c[2], c[3]],
            [c[4], c[5]],
            [c[6], c[7]],
        ))
    });
}

#[test]
fn fixtures_orient3d() {
    let p = |c: &[f64], i: usize| [c[3 * i], c[3 * i + 1], c[3 * i + 2]];
    check_fixture("orient3d", 12, |c| {
        op(pr::orient3d(p(c, 0), p(c, 1), p(c, 2), p(c, 3)))
    });
}

#[test]
fn fixtures_insphere() {
    let p = |c: &[f64], i: usize| [c[3 * i], c[3 * i + 1], c[3 * i + 2]];
    check_fixture("insphere", 15, |c| {
        os(pr::insphere(p(c, 0), p(c, 1), p(c, 2), p(c, 3), p(c, 4)))
    });
}

#[test]
fn fixtures_agree_with_oracle_and_reference() {
    // The fixtures' signs are themselves checked against the independent oracle, and the
    // big-number reference answers them too.
    let p3 = |c: &[f64], i: usize| [c[3 * i], c[3 * i + 1], c[3 * i + 2]];
    for (name, arity) in [
        ("orient2d", 6),
        ("incircle", 8),
        ("orient3d", 12),
        ("insphere", 15),
    ] {
        let Some(cases) = fixture(name) else { return };
        for (index, c, sign) in &cases {
            assert_eq!(c.len(), arity);
            let (o, r) = match name {
                "orient2d" => {
                    let (a, b, d) = ([c[0], c[1]], [c[2], c[3]], [c[4], c[5]]);
                    (oracle::orient2d(a, b, d), o2(exact::orient2d(a, b, d)))
                }
                "incircle" => {
                    let (a, b, d, e) = ([c[0], c[1]], [c[2], c[3]], [c[4], c[5]], [c[6], c[7]]);
                    (
                        oracle::incircle(a, b, d, e),
                        oc(exact::incircle(a, b, d, e)),
                    )
                }
                "orient3d" => {
                    let q = [p3(c, 0), p3(c, 1), p3(c, 2), p3(c, 3)];
                    (
                        oracle::orient3d(q[0], q[1], q[2], q[3]),
                        op(exact::orient3d(q[0], q[1], q[2], q[3])),
                    )
                }
                _ => {
                    let q = [p3(c, 0), p3(c, 1), p3(c, 2), p3(c, 3), p3(c, 4)];
                    (
                        oracle::insphere(q[0], q[1], q[2], q[3], q[4]),
                        os(exact::insphere(q[0], q[1], q[2], q[3], q[4])),
                    )
                }
            };
            assert_eq!(o, *sign, "{name} line {index}: oracle");
            assert_eq!(r, *sign, "{name} line {index}: exact::");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Symmetries: swapping two arguments flips the sign; power-of-two scaling keeps it.

fn rev(o: Ordering) -> Ordering {
    o.reverse()
}

/// 2^k · x when that is exact both ways (no overflow, no lost subnormal bits).
fn scaled_exactly<const D: usize, const N: usize>(
    pts: &[[f64; D]; N],
    k: i32,
) -> Option<[[f64; D]; N]> {
    let s = 2f64.powi(k);
    let out = pts.map(|p| p.map(|x| x * s));
    let back = out.map(|p| p.map(|x| x / s));
    (finite(&out) && back == *pts).then_some(out)
}

#[test]
fn antisymmetry_and_scaling() {
    let mut g = Gen::new(77);
    let rounds = if cfg!(debug_assertions) {
        3_000
    } else {
        20_000
    };
    for _ in 0..rounds {
        let [a, b, c] = case_orient2d(&mut g);
        if finite(&[a, b, c]) {
            let o = o2(pr::orient2d(a, b, c));
            assert_eq!(o2(pr::orient2d(b, c, a)), o);
            assert_eq!(o2(pr::orient2d(b, a, c)), rev(o));
            assert_eq!(o2(pr::orient2d(a, c, b)), rev(o));
            for k in [-700, -60, 60, 700] {
                if let Some([a, b, c]) = scaled_exactly(&[a, b, c], k) {
                    assert_eq!(o2(pr::orient2d(a, b, c)), o, "2^{k}");
                }
            }
        }
        let [a, b, c, d] = case_incircle(&mut g);
        if finite(&[a, b, c, d]) {
            let o = oc(pr::incircle(a, b, c, d));
            assert_eq!(oc(pr::incircle(b, c, a, d)), o);
            assert_eq!(oc(pr::incircle(b, a, c, d)), rev(o));
            assert_eq!(oc(pr::incircle(d, b, c, a)), rev(o));
            assert_eq!(oc(pr::incircle(a, b, d, c)), rev(o));
            for k in [-300, 300] {
                if let Some([a, b, c, d]) = scaled_exactly(&[a, b, c, d], k) {
                    assert_eq!(oc(pr::incircle(a, b, c, d)), o, "2^{k}");
                }
            }
        }
        let [a, b, c, d] = case_orient3d(&mut g);
        if finite(&[a, b, c, d]) {
            let o = op(pr::orient3d(a, b, c, d));
            assert_eq!(op(pr::orient3d(b, c, a, d)), o);
            assert_eq!(op(pr::orient3d(b, a, c, d)), rev(o));
            assert_eq!(op(pr::orient3d(a, b, d, c)), rev(o));
            assert_eq!(op(pr::orient3d(d, b, c, a)), rev(o));
            for k in [-400, 400] {
                if let Some([a, b, c, d]) = scaled_exactly(&[a, b, c, d], k) {
                    assert_eq!(op(pr::orient3d(a, b, c, d)), o, "2^{k}");
                }
            }
        }
        let [a, b, c, d, e] = case_insphere(&mut g);
        if finite(&[a, b, c, d, e]) {
            let o = os(pr::insphere(a, b, c, d, e));
            assert_eq!(os(pr::insphere(b, c, a, d, e)), o);
            assert_eq!(os(pr::insphere(b, a, c, d, e)), rev(o));
            assert_eq!(os(pr::insphere(a, b, c, e, d)), rev(o));
            assert_eq!(os(pr::insphere(e, b, c, d, a)), rev(o));
            for k in [-200, 200] {
                if let Some([a, b, c, d, e]) = scaled_exactly(&[a, b, c, d, e], k) {
                    assert_eq!(os(pr::insphere(a, b, c, d, e)), o, "2^{k}");
                }
            }
        }
        let [a, b, c, d] = case_pair2(&mut g, 0);
        if finite(&[a, b, c, d]) {
            let o = o2(pr::cross_sign(a, b, c, d));
            assert_eq!(o2(pr::cross_sign(c, d, a, b)), rev(o));
            assert_eq!(o2(pr::cross_sign(b, a, c, d)), rev(o));
            let l = pr::cmp_line_distance(a, b, c, d);
            assert_eq!(pr::cmp_line_distance(a, b, d, c), rev(l));
            assert_eq!(pr::cmp_line_distance(b, a, c, d), rev(l));
            // det(a, b, c) vs det(a, b, d), each decided by orient2d: consistent when they differ.
            let (oc_, od) = (o2(pr::orient2d(a, b, c)), o2(pr::orient2d(a, b, d)));
            if oc_ != od {
                assert_eq!(l, oc_.cmp(&od));
            }
        }
        let [a, b, c, d] = case_pair2(&mut g, 1);
        if finite(&[a, b, c, d]) {
            let o = pr::dot_sign(a, b, c, d);
            assert_eq!(pr::dot_sign(c, d, a, b), o);
            assert_eq!(pr::dot_sign(b, a, c, d), rev(o));
        }
        let [a, b, c, d] = case_pair2(&mut g, 2);
        if finite(&[a, b, c, d]) {
            let o = pr::cmp_dist2(a, b, c, d);
            assert_eq!(pr::cmp_dist2(b, a, d, c), o);
            assert_eq!(pr::cmp_dist2(c, d, a, b), rev(o));
        }
        let [a, b, c, d] = case_dist3(&mut g);
        if finite(&[a, b, c, d]) {
            let o = pr::cmp_dist3(a, b, c, d);
            assert_eq!(pr::cmp_dist3(b, a, d, c), o);
            assert_eq!(pr::cmp_dist3(c, d, a, b), rev(o));
        }
        let [a, b, c, p, q] = case_plane_distance(&mut g);
        if finite(&[a, b, c, p, q]) {
            let o = pr::cmp_plane_distance(a, b, c, p, q);
            assert_eq!(pr::cmp_plane_distance(a, b, c, q, p), rev(o));
            assert_eq!(pr::cmp_plane_distance(b, a, c, p, q), rev(o));
            assert_eq!(pr::cmp_plane_distance(b, c, a, p, q), o);
            let (op_, oq) = (op(pr::orient3d(a, b, c, p)), op(pr::orient3d(a, b, c, q)));
            if op_ != oq {
                assert_eq!(o, op_.cmp(&oq));
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Where plain adaptive predicates (the `robust` crate) give the wrong sign, and we do not.

#[test]
fn underflow_defeats_plain_adaptive_orient2d() {
    // Both products are about 1e-320, subnormal: they round to the same value and robust's
    // error bound underflows to zero, so it reports "collinear". The exact determinant is
    // x·(x + ulp) − x·x = x·ulp(x) > 0.
    let x = 1e-160;
    let (a, b, c) = ([0.0, 0.0], [x, x], [x, ulp_up(x)]);
    let plain = robust::orient2d(rc(a), rc(b), rc(c));
    assert_eq!(plain, 0.0, "robust is expected to miss this sign");
    assert_eq!(oracle::orient2d(a, b, c), Ordering::Greater);
    assert_eq!(pr::orient2d(a, b, c), Orientation::Ccw);
}

#[test]
fn overflow_defeats_plain_adaptive_orient2d() {
    // The products overflow to infinity; robust returns inf − inf = NaN, which has no sign.
    let x = 1e300;
    let (a, b, c) = ([x, x], [x, ulp_up(x)], [0.0, 0.0]);
    let plain = robust::orient2d(rc(a), rc(b), rc(c));
    assert!(
        plain.is_nan(),
        "robust is expected to overflow here, got {plain}"
    );
    assert_eq!(oracle::orient2d(a, b, c), Ordering::Greater);
    assert_eq!(pr::orient2d(a, b, c), Orientation::Ccw);
}

#[test]
fn underflow_defeats_plain_adaptive_incircle() {
    // A tiny unit-circle configuration at 1e-90: degree-4 terms are far below the subnormals.
    // d sits one ulp outside the circle through a, b, c.
    let s = 1e-90;
    let (a, b, c) = ([s, 0.0], [0.0, s], [-s, 0.0]);
    let d = [0.0, -ulp_up(s)];
    let plain = robust::incircle(rc(a), rc(b), rc(c), rc(d));
    assert_eq!(oracle::incircle(a, b, c, d), Ordering::Less);
    assert_ne!(
        plain.partial_cmp(&0.0),
        Some(Ordering::Less),
        "robust: {plain}"
    );
    assert_eq!(pr::incircle(a, b, c, d), CircleSide::Outside);
}

#[test]
fn mixed_magnitudes_defeat_plain_adaptive_orient3d() {
    // A plane through points near 1e200 and a query point 1e-200 off it.
    let h = 1e200;
    let (a, b, c) = ([h, 0.0, 0.0], [0.0, h, 0.0], [0.0, 0.0, 0.0]);
    let d = [0.0, 0.0, 1e-200];
    let plain = robust::orient3d(rc3(a), rc3(b), rc3(c), rc3(d));
    assert_eq!(oracle::orient3d(a, b, c, d), Ordering::Less);
    assert_ne!(
        plain.partial_cmp(&0.0),
        Some(Ordering::Less),
        "robust: {plain}"
    );
    assert_eq!(pr::orient3d(a, b, c, d), PlaneSide::Above);
}

fn ulp_up(x: f64) -> f64 {
    gen::ulps(x, 1)
}

#[test]
fn extreme_values_never_panic() {
    // Subnormals, f64::MAX, signed zeros, and non-finite inputs (unspecified answer, no panic).
    let vals = [
        0.0,
        -0.0,
        5e-324,
        -5e-324,
        f64::MIN_POSITIVE,
        f64::MAX,
        -f64::MAX,
        1.0,
        f64::INFINITY,
        f64::NAN,
    ];
    let mut g = Gen::new(5);
    for _ in 0..3000 {
        let mut v = || g.pick(&vals);
        let p2: [P2; 4] = std::array::from_fn(|_| [v(), v()]);
        let p3: [P3; 5] = std::array::from_fn(|_| [v(), v(), v()]);
        let r2 = pr::orient2d(p2[0], p2[1], p2[2]);
        let r3 = pr::incircle(p2[0], p2[1], p2[2], p2[3]);
        let r4 = pr::orient3d(p3[0], p3[1], p3[2], p3[3]);
        let r5 = pr::insphere(p3[0], p3[1], p3[2], p3[3], p3[4]);
        let d = [
            pr::cross_sign(p2[0], p2[1], p2[2], p2[3]) as i32,
            pr::dot_sign(p2[0], p2[1], p2[2], p2[3]) as i32,
            pr::cmp_dist2(p2[0], p2[1], p2[2], p2[3]) as i32,
            pr::cmp_dist3(p3[0], p3[1], p3[2], p3[3]) as i32,
            pr::cmp_line_distance(p2[0], p2[1], p2[2], p2[3]) as i32,
            pr::cmp_plane_distance(p3[0], p3[1], p3[2], p3[3], p3[4]) as i32,
        ];
        if finite(&p2) && finite(&p3) {
            assert_eq!(o2(r2), oracle::orient2d(p2[0], p2[1], p2[2]));
            assert_eq!(oc(r3), oracle::incircle(p2[0], p2[1], p2[2], p2[3]));
            assert_eq!(op(r4), oracle::orient3d(p3[0], p3[1], p3[2], p3[3]));
            assert_eq!(os(r5), oracle::insphere(p3[0], p3[1], p3[2], p3[3], p3[4]));
            let want = [
                oracle::cross(p2[0], p2[1], p2[2], p2[3]),
                oracle::dot(p2[0], p2[1], p2[2], p2[3]),
                oracle::dist(p2[0], p2[1], p2[2], p2[3]),
                oracle::dist(p3[0], p3[1], p3[2], p3[3]),
                oracle::line_distance(p2[0], p2[1], p2[2], p2[3]),
                oracle::plane_distance(p3[0], p3[1], p3[2], p3[3], p3[4]),
            ];
            let got = d.map(|x| x.cmp(&0));
            let want_signs = want.map(|o| (o as i32).cmp(&0));
            // Orientation casts to 0/1/2, so compare the derived Ordering results only.
            assert_eq!(&got[1..4], &want_signs[1..4]);
            assert_eq!(&got[4..], &want_signs[4..]);
            assert_eq!(o2(pr::cross_sign(p2[0], p2[1], p2[2], p2[3])), want[0]);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// A hand-run speed table (no timing assertions):
// `cargo test --release -p tessera --test all predicates_speed -- --ignored --nocapture`

fn time_per_call<T, R>(inputs: &[T], mut f: impl FnMut(&T) -> R) -> f64 {
    time_calls(inputs, 2_000_000, &mut f)
}

fn time_calls<T, R>(inputs: &[T], calls: usize, mut f: impl FnMut(&T) -> R) -> f64 {
    // The machine is shared: report the fastest of ten batches, not the mean.
    let rounds = (calls / 10 / inputs.len()).max(1);
    for x in inputs {
        std::hint::black_box(f(std::hint::black_box(x)));
    }
    let mut best = f64::INFINITY;
    for _ in 0..10 {
        let start = std::time::Instant::now();
        for _ in 0..rounds {
            for x in inputs {
                std::hint::black_box(f(std::hint::black_box(x)));
            }
        }
        let ns = start.elapsed().as_secs_f64() * 1e9 / (rounds * inputs.len()) as f64;
        best = best.min(ns);
    }
    best
}

#[test]
#[ignore]
fn predicates_speed() {
    let mut g = Gen::new(99);
    let n = 4096;
    let r2: Vec<[P2; 4]> = (0..n).map(|_| std::array::from_fn(|_| g.point())).collect();
    let r3: Vec<[P3; 5]> = (0..n).map(|_| std::array::from_fn(|_| g.point())).collect();
    // Exactly degenerate integer configurations: the filter always fails.
    let d2: Vec<[P2; 4]> = (0..n)
        .map(|_| {
            let (a, u) = (g.int_point::<2>(50), g.int_point::<2>(20));
            [
                a,
                comb(a, &[(g.int(9), u)]),
                comb(a, &[(g.int(9), u)]),
                g.int_point(50),
            ]
        })
        .collect();
    let d3: Vec<[P3; 5]> = (0..n)
        .map(|_| {
            let (a, u, v) = (
                g.int_point::<3>(50),
                g.int_point::<3>(20),
                g.int_point::<3>(20),
            );
            let mut t = || [(g.int(9), u), (g.int(9), v)];
            [
                a,
                comb(a, &t()),
                comb(a, &t()),
                comb(a, &t()),
                g.int_point(50),
            ]
        })
        .collect();
    let c2: Vec<[P2; 4]> = (0..n)
        .map(|_| {
            let q = circle65();
            let o = g.int_point::<2>(10);
            std::array::from_fn(|_| {
                let p = g.pick(&q);
                [p[0] + o[0], p[1] + o[1]]
            })
        })
        .collect();
    let s3: Vec<[P3; 5]> = (0..n)
        .map(|_| {
            let q = sphere9();
            std::array::from_fn(|_| g.pick(&q))
        })
        .collect();
    // Points on the unit circle, rounded: the filter fails on them (the determinant is of the
    // order of the rounding), as in a Delaunay build of points on a circle.
    let n2: Vec<[P2; 4]> = (0..n)
        .map(|_| {
            std::array::from_fn(|_| {
                let t = g.rng.range(0.0, std::f64::consts::TAU);
                [t.cos(), t.sin()]
            })
        })
        .collect();
    // Mixed magnitudes (1e-300 with 1e300): the big-number stage.
    let m2: Vec<[P2; 4]> = (0..256)
        .map(|_| {
            [
                [1e-300, 2e-300],
                [1e300, 1e300],
                [2e300, 2e300],
                [3e-300, 1e-300],
            ]
        })
        .collect();

    println!("ns per call            tessera   robust   plain-f64");
    let row = |name: &str, ours: f64, theirs: f64, plain: f64| {
        println!("{name:<22} {ours:>7.2} {theirs:>8.2} {plain:>10.2}");
    };
    row(
        "orient2d random",
        time_per_call(&r2, |p| pr::orient2d(p[0], p[1], p[2])),
        time_per_call(&r2, |p| robust::orient2d(rc(p[0]), rc(p[1]), rc(p[2]))),
        time_per_call(&r2, |p| {
            (p[0][0] - p[2][0]) * (p[1][1] - p[2][1]) - (p[0][1] - p[2][1]) * (p[1][0] - p[2][0])
        }),
    );
    row(
        "orient2d collinear",
        time_per_call(&d2, |p| pr::orient2d(p[0], p[1], p[2])),
        time_per_call(&d2, |p| robust::orient2d(rc(p[0]), rc(p[1]), rc(p[2]))),
        f64::NAN,
    );
    row(
        "incircle random",
        time_per_call(&r2, |p| pr::incircle(p[0], p[1], p[2], p[3])),
        time_per_call(&r2, |p| {
            robust::incircle(rc(p[0]), rc(p[1]), rc(p[2]), rc(p[3]))
        }),
        f64::NAN,
    );
    row(
        "incircle cocircular",
        time_per_call(&c2, |p| pr::incircle(p[0], p[1], p[2], p[3])),
        time_per_call(&c2, |p| {
            robust::incircle(rc(p[0]), rc(p[1]), rc(p[2]), rc(p[3]))
        }),
        f64::NAN,
    );
    row(
        "incircle on a circle",
        time_per_call(&n2, |p| pr::incircle(p[0], p[1], p[2], p[3])),
        time_per_call(&n2, |p| {
            robust::incircle(rc(p[0]), rc(p[1]), rc(p[2]), rc(p[3]))
        }),
        f64::NAN,
    );
    row(
        "orient3d random",
        time_per_call(&r3, |p| pr::orient3d(p[0], p[1], p[2], p[3])),
        time_per_call(&r3, |p| {
            robust::orient3d(rc3(p[0]), rc3(p[1]), rc3(p[2]), rc3(p[3]))
        }),
        f64::NAN,
    );
    row(
        "orient3d coplanar",
        time_per_call(&d3, |p| pr::orient3d(p[0], p[1], p[2], p[3])),
        time_per_call(&d3, |p| {
            robust::orient3d(rc3(p[0]), rc3(p[1]), rc3(p[2]), rc3(p[3]))
        }),
        f64::NAN,
    );
    row(
        "insphere random",
        time_per_call(&r3, |p| pr::insphere(p[0], p[1], p[2], p[3], p[4])),
        time_per_call(&r3, |p| {
            robust::insphere(rc3(p[0]), rc3(p[1]), rc3(p[2]), rc3(p[3]), rc3(p[4]))
        }),
        f64::NAN,
    );
    row(
        "insphere cospherical",
        time_per_call(&s3, |p| pr::insphere(p[0], p[1], p[2], p[3], p[4])),
        time_per_call(&s3, |p| {
            robust::insphere(rc3(p[0]), rc3(p[1]), rc3(p[2]), rc3(p[3]), rc3(p[4]))
        }),
        f64::NAN,
    );
    row(
        "cross_sign random",
        time_per_call(&r2, |p| pr::cross_sign(p[0], p[1], p[2], p[3])),
        f64::NAN,
        f64::NAN,
    );
    row(
        "cross_sign parallel",
        time_per_call(&d2, |p| pr::cross_sign(p[0], p[1], p[1], p[2])),
        f64::NAN,
        f64::NAN,
    );
    row(
        "cmp_dist2 random",
        time_per_call(&r2, |p| pr::cmp_dist2(p[0], p[1], p[2], p[3])),
        f64::NAN,
        f64::NAN,
    );
    row(
        "cmp_line_dist random",
        time_per_call(&r2, |p| pr::cmp_line_distance(p[0], p[1], p[2], p[3])),
        f64::NAN,
        f64::NAN,
    );
    row(
        "cmp_plane_dist random",
        time_per_call(&r3, |p| {
            pr::cmp_plane_distance(p[0], p[1], p[2], p[3], p[4])
        }),
        f64::NAN,
        f64::NAN,
    );
    row(
        "cmp_plane_dist equal",
        time_per_call(&d3, |p| {
            pr::cmp_plane_distance(p[0], p[1], p[2], p[3], p[3])
        }),
        f64::NAN,
        f64::NAN,
    );
    row(
        "orient2d 1e-300/1e300",
        time_calls(&m2, 100_000, |p| pr::orient2d(p[0], p[1], p[2])),
        time_calls(&m2, 100_000, |p| {
            robust::orient2d(rc(p[0]), rc(p[1]), rc(p[2]))
        }),
        f64::NAN,
    );
    row(
        "incircle 1e-300/1e300",
        time_calls(&m2, 5000, |p| pr::incircle(p[0], p[1], p[2], p[3])),
        time_calls(&m2, 5000, |p| {
            robust::incircle(rc(p[0]), rc(p[1]), rc(p[2]), rc(p[3]))
        }),
        f64::NAN,
    );
}
