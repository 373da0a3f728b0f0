//! Slow reference evaluation of every predicate in exact dyadic arithmetic.
//!
//! Each function here has the same signature and convention as its namesake in
//! [`crate::predicates`], but skips the floating-point filter and the expansion stage: it
//! converts every coordinate to an exact big-integer-times-power-of-two number and evaluates
//! the determinant without any rounding. It is the last stage of the fast predicates (used when
//! the inputs mix magnitudes such as `1e-300` and `1e300`) and an oracle for tests and fuzzing.
//! Cost: a few microseconds per call, growing with the spread of the exponents (up to about
//! 2100 bits per coordinate).

use super::dyadic::Dyadic;
use super::{CircleSide, Orientation, PlaneSide, SphereSide};
use crate::point::{Point2, Point3};
use std::cmp::Ordering;

fn d(x: f64) -> Dyadic {
    Dyadic::from_f64(x)
}

/// `a − b`, exactly.
pub(super) fn diff(a: f64, b: f64) -> Dyadic {
    &d(a) - &d(b)
}

fn det2(a: &Dyadic, b: &Dyadic, c: &Dyadic, e: &Dyadic) -> Dyadic {
    &(a * e) - &(b * c)
}

fn det3(m: &[[Dyadic; 3]; 3]) -> Dyadic {
    let c0 = det2(&m[1][1], &m[1][2], &m[2][1], &m[2][2]);
    let c1 = det2(&m[1][0], &m[1][2], &m[2][0], &m[2][2]);
    let c2 = det2(&m[1][0], &m[1][1], &m[2][0], &m[2][1]);
    &(&(&m[0][0] * &c0) - &(&m[0][1] * &c1)) + &(&m[0][2] * &c2)
}

fn det4(m: &[[Dyadic; 4]; 4]) -> Dyadic {
    let mut total = Dyadic::zero();
    for col in 0..4 {
        let minor: [[Dyadic; 3]; 3] = std::array::from_fn(|r| {
            std::array::from_fn(|c| m[r + 1][if c < col { c } else { c + 1 }].clone())
        });
        let term = &m[0][col] * &det3(&minor);
        total = if col % 2 == 0 {
            &total + &term
        } else {
            &total - &term
        };
    }
    total
}

fn square_sum(v: &[Dyadic]) -> Dyadic {
    v.iter().fold(Dyadic::zero(), |acc, x| &acc + &(x * x))
}

pub(super) fn to_orientation(o: Ordering) -> Orientation {
    match o {
        Ordering::Greater => Orientation::Ccw,
        Ordering::Less => Orientation::Cw,
        Ordering::Equal => Orientation::Collinear,
    }
}

pub(super) fn to_circle(o: Ordering) -> CircleSide {
    match o {
        Ordering::Greater => CircleSide::Inside,
        Ordering::Less => CircleSide::Outside,
        Ordering::Equal => CircleSide::On,
    }
}

pub(super) fn to_plane(o: Ordering) -> PlaneSide {
    match o {
        Ordering::Greater => PlaneSide::Below,
        Ordering::Less => PlaneSide::Above,
        Ordering::Equal => PlaneSide::On,
    }
}

pub(super) fn to_sphere(o: Ordering) -> SphereSide {
    match o {
        Ordering::Greater => SphereSide::Inside,
        Ordering::Less => SphereSide::Outside,
        Ordering::Equal => SphereSide::On,
    }
}

/// Exact [`crate::predicates::orient2d`], always in big-number arithmetic.
///
/// ```
/// use tessera::predicates::{exact, Orientation};
/// assert_eq!(exact::orient2d([1e-300, 0.0], [1e300, 0.0], [0.0, 1e-300]), Orientation::Ccw);
/// ```
pub fn orient2d(a: Point2, b: Point2, c: Point2) -> Orientation {
    let v = det2(
        &diff(a[0], c[0]),
        &diff(a[1], c[1]),
        &diff(b[0], c[0]),
        &diff(b[1], c[1]),
    );
    to_orientation(v.sign())
}

/// Exact [`crate::predicates::incircle`], always in big-number arithmetic.
///
/// ```
/// use tessera::predicates::{exact, CircleSide};
/// let (a, b, c) = ([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]);
/// assert_eq!(exact::incircle(a, b, c, [1.0, 1.0]), CircleSide::On);
/// ```
pub fn incircle(a: Point2, b: Point2, c: Point2, p: Point2) -> CircleSide {
    let row = |q: Point2| {
        let x = diff(q[0], p[0]);
        let y = diff(q[1], p[1]);
        let l = square_sum(&[x.clone(), y.clone()]);
        [x, y, l]
    };
    to_circle(det3(&[row(a), row(b), row(c)]).sign())
}

/// Exact [`crate::predicates::orient3d`], always in big-number arithmetic.
///
/// ```
/// use tessera::predicates::{exact, PlaneSide};
/// let (a, b, c) = ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
/// assert_eq!(exact::orient3d(a, b, c, [0.0, 0.0, -1e-320]), PlaneSide::Below);
/// ```
pub fn orient3d(a: Point3, b: Point3, c: Point3, p: Point3) -> PlaneSide {
    let row = |q: Point3| std::array::from_fn(|k| diff(q[k], p[k]));
    to_plane(det3(&[row(a), row(b), row(c)]).sign())
}

/// Exact [`crate::predicates::insphere`], always in big-number arithmetic.
///
/// ```
/// use tessera::predicates::{exact, SphereSide};
/// let (a, b, c, d) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0]);
/// assert_eq!(exact::insphere(a, b, c, d, [0.0, -1.0, 0.0]), SphereSide::On);
/// ```
pub fn insphere(a: Point3, b: Point3, c: Point3, d: Point3, p: Point3) -> SphereSide {
    let row = |q: Point3| {
        let v: [Dyadic; 3] = std::array::from_fn(|k| diff(q[k], p[k]));
        let l = square_sum(&v);
        let [x, y, z] = v;
        [x, y, z, l]
    };
    to_sphere(det4(&[row(a), row(b), row(c), row(d)]).sign())
}

/// Exact [`crate::predicates::cross_sign`], always in big-number arithmetic.
///
/// ```
/// use tessera::predicates::{exact, Orientation};
/// assert_eq!(exact::cross_sign([0.0, 0.0], [1.0, 0.0], [5.0, 5.0], [5.0, 6.0]), Orientation::Ccw);
/// ```
pub fn cross_sign(a: Point2, b: Point2, c: Point2, d: Point2) -> Orientation {
    let v = det2(
        &diff(b[0], a[0]),
        &diff(b[1], a[1]),
        &diff(d[0], c[0]),
        &diff(d[1], c[1]),
    );
    to_orientation(v.sign())
}

/// Exact [`crate::predicates::dot_sign`], always in big-number arithmetic.
///
/// ```
/// use tessera::predicates::exact;
/// use std::cmp::Ordering;
/// assert_eq!(exact::dot_sign([0.0, 0.0], [1.0, 0.0], [5.0, 5.0], [5.0, 6.0]), Ordering::Equal);
/// ```
pub fn dot_sign(a: Point2, b: Point2, c: Point2, d: Point2) -> Ordering {
    let x = &diff(b[0], a[0]) * &diff(d[0], c[0]);
    let y = &diff(b[1], a[1]) * &diff(d[1], c[1]);
    (&x + &y).sign()
}

/// Exact [`crate::predicates::cmp_dist2`], always in big-number arithmetic.
///
/// ```
/// use tessera::predicates::exact;
/// use std::cmp::Ordering;
/// assert_eq!(exact::cmp_dist2([0.0, 0.0], [3.0, 4.0], [1.0, 1.0], [6.0, 1.0]), Ordering::Equal);
/// ```
pub fn cmp_dist2(a: Point2, b: Point2, c: Point2, d: Point2) -> Ordering {
    let l = square_sum(&[diff(a[0], b[0]), diff(a[1], b[1])]);
    let r = square_sum(&[diff(c[0], d[0]), diff(c[1], d[1])]);
    (&l - &r).sign()
}

/// Exact [`crate::predicates::cmp_dist3`], always in big-number arithmetic.
///
/// ```
/// use tessera::predicates::exact;
/// use std::cmp::Ordering;
/// let o = [0.0, 0.0, 0.0];
/// assert_eq!(exact::cmp_dist3(o, [1.0, 2.0, 2.0], o, [3.0, 0.0, 0.0]), Ordering::Equal);
/// ```
pub fn cmp_dist3(a: Point3, b: Point3, c: Point3, d: Point3) -> Ordering {
    let l = square_sum(&std::array::from_fn::<_, 3, _>(|k| diff(a[k], b[k])));
    let r = square_sum(&std::array::from_fn::<_, 3, _>(|k| diff(c[k], d[k])));
    (&l - &r).sign()
}

/// Exact [`crate::predicates::cmp_line_distance`], always in big-number arithmetic.
///
/// ```
/// use tessera::predicates::exact;
/// use std::cmp::Ordering;
/// let (a, b) = ([0.0, 0.0], [1.0, 0.0]);
/// assert_eq!(exact::cmp_line_distance(a, b, [7.0, 2.0], [-3.0, 1.0]), Ordering::Greater);
/// ```
pub fn cmp_line_distance(a: Point2, b: Point2, p: Point2, q: Point2) -> Ordering {
    // det(a, b, p) - det(a, b, q) = (b - a) x (p - q): the determinant is affine in its last point.
    let v = det2(
        &diff(b[0], a[0]),
        &diff(b[1], a[1]),
        &diff(p[0], q[0]),
        &diff(p[1], q[1]),
    );
    v.sign()
}

/// Exact [`crate::predicates::cmp_plane_distance`], always in big-number arithmetic.
///
/// ```
/// use tessera::predicates::exact;
/// use std::cmp::Ordering;
/// let (a, b, c) = ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
/// assert_eq!(exact::cmp_plane_distance(a, b, c, [0.0, 0.0, -2.0], [9.0, 9.0, -1.0]), Ordering::Greater);
/// ```
pub fn cmp_plane_distance(a: Point3, b: Point3, c: Point3, p: Point3, q: Point3) -> Ordering {
    // orient3d(a, b, c, x) = -det[b - a; c - a; x - a], affine in x, so the difference of the two
    // values is det[b - a; c - a; q - p].
    let row = |u: Point3, v: Point3| std::array::from_fn(|k| diff(u[k], v[k]));
    det3(&[row(b, a), row(c, a), row(q, p)]).sign()
}

/// Exact [`crate::predicates::cmp_circle_max_x`], always in big-number arithmetic.
///
/// ```
/// use tessera::predicates::exact;
/// use std::cmp::Ordering;
/// assert_eq!(exact::cmp_circle_max_x([5.0, 0.0], [-5.0, 0.0], [3.0, 4.0], 5.0), Ordering::Equal);
/// ```
pub fn cmp_circle_max_x(a: Point2, b: Point2, c: Point2, m: f64) -> Ordering {
    let (bx, by) = (diff(b[0], a[0]), diff(b[1], a[1]));
    let (cx, cy) = (diff(c[0], a[0]), diff(c[1], a[1]));
    let mx = diff(m, a[0]);
    let b2 = square_sum(&[bx.clone(), by.clone()]);
    let c2 = square_sum(&[cx.clone(), cy.clone()]);
    let d = det2(&bx, &by, &cx, &cy);
    let ds = d.sign();
    if ds == Ordering::Equal {
        return Ordering::Greater;
    }
    let two = Dyadic::from_f64(2.0);
    let d = &two * &d;
    let nx = &(&cy * &b2) - &(&by * &c2);
    let ny = &(&bx * &c2) - &(&cx * &b2);
    let k = &(&mx * &d) - &nx;
    let ks = k.sign();
    if ks != ds {
        // K = 0 puts the centre on the line; opposite signs put it to the right.
        return Ordering::Greater;
    }
    let q = &(&k * &k) - &square_sum(&[nx, ny]);
    q.sign().reverse()
}

/// Exact [`crate::predicates::cmp_lune_disk`], always in big-number arithmetic.
///
/// ```
/// use tessera::predicates::exact;
/// use std::cmp::Ordering;
/// assert_eq!(exact::cmp_lune_disk([0.0, 0.0], [1.0, 0.0], [3.0, 0.0], 3.0), Ordering::Equal);
/// ```
pub fn cmp_lune_disk(p: Point2, q: Point2, x: Point2, beta: f64) -> Ordering {
    let (wx, wy) = (diff(x[0], p[0]), diff(x[1], p[1]));
    let (ux, uy) = (diff(q[0], p[0]), diff(q[1], p[1]));
    let dot = &(&wx * &ux) + &(&wy * &uy);
    (&(&d(beta) * &dot) - &square_sum(&[wx, wy])).sign()
}

/// Exact [`crate::predicates::cmp_apex_angle`], always in big-number arithmetic.
///
/// ```
/// use tessera::predicates::exact;
/// use std::cmp::Ordering;
/// assert_eq!(exact::cmp_apex_angle([-1.0, 0.0], [1.0, 0.0], [0.0, 1.0], 1.0), Ordering::Equal);
/// ```
pub fn cmp_apex_angle(p: Point2, q: Point2, x: Point2, beta: f64) -> Ordering {
    let dot = apex_dot(p, q, x);
    if beta >= 1.0 {
        if dot == Ordering::Less {
            return Ordering::Greater;
        }
        return angle_form(p, q, x, beta, true);
    }
    if dot != Ordering::Less {
        return if p == x || q == x {
            Ordering::Equal
        } else {
            Ordering::Less
        };
    }
    angle_form(p, q, x, beta, false)
}

/// Exact [`crate::predicates::cmp_circle_disk`], always in big-number arithmetic.
///
/// ```
/// use tessera::predicates::exact;
/// use std::cmp::Ordering;
/// assert_eq!(exact::cmp_circle_disk([-3.0, 0.0], [3.0, 0.0], [0.0, 6.0], 1.25), Ordering::Equal);
/// ```
pub fn cmp_circle_disk(p: Point2, q: Point2, x: Point2, beta: f64) -> Ordering {
    let beta = if beta < 1.0 { 1.0 } else { beta };
    let dot = apex_dot(p, q, x);
    let side = det2(
        &diff(q[0], p[0]),
        &diff(q[1], p[1]),
        &diff(x[0], p[0]),
        &diff(x[1], p[1]),
    )
    .sign();
    match (side, dot) {
        (Ordering::Equal, _) => dot.reverse(),
        _ if beta == 1.0 => dot.reverse(),
        (Ordering::Greater, Ordering::Greater) => angle_form(p, q, x, beta, true),
        (Ordering::Greater, _) => Ordering::Greater,
        (Ordering::Less, Ordering::Less) => angle_form(p, q, x, beta, true).reverse(),
        (Ordering::Less, _) => Ordering::Less,
    }
}

/// The sign of `(p − x)·(q − x)`.
fn apex_dot(p: Point2, q: Point2, x: Point2) -> Ordering {
    let (ax, ay) = (diff(p[0], x[0]), diff(p[1], x[1]));
    let (bx, by) = (diff(q[0], x[0]), diff(q[1], x[1]));
    (&(&ax * &bx) + &(&ay * &by)).sign()
}

/// The sign of `β²C² − N` (`beta_on_cross`) or `β²N − C²`, with `C = a × b`,
/// `N = |a|²|b|²`, `a = p − x`, `b = q − x`: the core of the two predicates above.
pub(super) fn angle_form(
    p: Point2,
    q: Point2,
    x: Point2,
    beta: f64,
    beta_on_cross: bool,
) -> Ordering {
    let (ax, ay) = (diff(p[0], x[0]), diff(p[1], x[1]));
    let (bx, by) = (diff(q[0], x[0]), diff(q[1], x[1]));
    let c = det2(&ax, &ay, &bx, &by);
    let c2 = &c * &c;
    let n = &square_sum(&[ax, ay]) * &square_sum(&[bx, by]);
    let b2 = &d(beta) * &d(beta);
    if beta_on_cross {
        (&(&b2 * &c2) - &n).sign()
    } else {
        (&(&b2 * &n) - &c2).sign()
    }
}
