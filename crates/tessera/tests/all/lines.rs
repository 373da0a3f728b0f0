//! `predicates::line_side` and `point_side` against exact rational arithmetic: random lines,
//! points exactly on them (circumcentres of lattice triangles, bisector crossings at lattice
//! points), near-parallel lines, and mixed magnitudes.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, Zero};
use std::cmp::Ordering;
use tessera::predicates::{line_side, point_side, Line};
use tessera_testing::rng::Rng;

type Q = BigRational;

fn q(x: f64) -> Q {
    Q::from_float(x).expect("finite")
}

/// `f(x) = n·x − c` of a line, exactly.
fn coeffs(l: Line) -> (Q, Q, Q) {
    match l {
        Line::Through(a, b) => {
            let (ax, ay, bx, by) = (q(a[0]), q(a[1]), q(b[0]), q(b[1]));
            (&ay - &by, &bx - &ax, &ay * &bx - &ax * &by)
        }
        Line::Bisector(a, b) => {
            let (ax, ay, bx, by) = (q(a[0]), q(a[1]), q(b[0]), q(b[1]));
            let two = Q::from_integer(BigInt::from(2));
            (
                &two * (&ax - &bx),
                &two * (&ay - &by),
                (&ax * &ax + &ay * &ay) - (&bx * &bx + &by * &by),
            )
        }
    }
}

fn sign(v: &Q) -> Ordering {
    if v.is_zero() {
        Ordering::Equal
    } else if v.is_positive() {
        Ordering::Greater
    } else {
        Ordering::Less
    }
}

fn oracle(l1: Line, l2: Line, l3: Line) -> Ordering {
    let (a1, b1, c1) = coeffs(l1);
    let (a2, b2, c2) = coeffs(l2);
    let d = &a1 * &b2 - &b1 * &a2;
    if d.is_zero() {
        return Ordering::Equal;
    }
    let x = (&c1 * &b2 - &c2 * &b1) / &d;
    let y = (&a1 * &c2 - &a2 * &c1) / &d;
    let (a3, b3, c3) = coeffs(l3);
    sign(&(a3 * x + b3 * y - c3))
}

fn point_oracle(p: [f64; 2], l: Line) -> Ordering {
    let (a, b, c) = coeffs(l);
    sign(&(a * q(p[0]) + b * q(p[1]) - c))
}

fn random_line(r: &mut Rng, scale: f64, lattice: bool) -> Line {
    let mut pt = || {
        if lattice {
            [
                f64::from(r.below(7) as u32) * scale,
                f64::from(r.below(7) as u32) * scale,
            ]
        } else {
            [r.range(-1.0, 1.0) * scale, r.range(-1.0, 1.0) * scale]
        }
    };
    let (a, mut b) = (pt(), pt());
    while b == a {
        b = pt();
    }
    if r.below(2) == 0 {
        Line::Through(a, b)
    } else {
        Line::Bisector(a, b)
    }
}

#[test]
fn line_side_matches_rationals() {
    let mut r = Rng::new(11);
    let mut counts = [0usize; 3];
    for i in 0..40_000 {
        let lattice = i % 2 == 0;
        let scale = match i % 5 {
            0 => 1.0,
            1 => 1e-150,
            2 => 1e150,
            3 => 3.0e7,
            _ => 1.0 / 3.0,
        };
        let (l1, l2) = (
            random_line(&mut r, scale, lattice),
            random_line(&mut r, scale, lattice),
        );
        // A third line mixing magnitudes now and then.
        let s3 = if i % 97 == 0 { 1e-300 } else { scale };
        let l3 = random_line(&mut r, s3, lattice);
        let want = oracle(l1, l2, l3);
        assert_eq!(line_side(l1, l2, l3), want, "{l1:?} {l2:?} {l3:?}");
        counts[(want as i8 + 1) as usize] += 1;
    }
    // Lattices make many exact degeneracies: the test must see all three answers often.
    assert!(counts.iter().all(|&c| c > 500), "{counts:?}");
}

#[test]
fn near_parallel_and_near_degenerate() {
    let mut r = Rng::new(12);
    for _ in 0..5_000 {
        let a = [r.range(-1.0, 1.0), r.range(-1.0, 1.0)];
        let d = [r.range(-1.0, 1.0), r.range(-1.0, 1.0)];
        let tiny = f64::EPSILON * r.range(-4.0, 4.0);
        let b = [a[0] + d[0], a[1] + d[1]];
        let c = [a[0] + d[0] * 0.5 + tiny, a[1] + d[1] * 0.5 - tiny];
        let l1 = Line::Through(a, b);
        let l2 = Line::Through(c, [c[0] + d[0] * (1.0 + tiny), c[1] + d[1]]);
        let l3 = Line::Bisector(a, c);
        assert_eq!(line_side(l1, l2, l3), oracle(l1, l2, l3));
        assert_eq!(line_side(l1, l3, l2), oracle(l1, l3, l2));
        let p = [a[0] * 0.5 + c[0] * 0.5, a[1] * 0.5 + c[1] * 0.5];
        assert_eq!(point_side(p, l3), point_oracle(p, l3));
        assert_eq!(point_side(p, l1), point_oracle(p, l1));
    }
}
