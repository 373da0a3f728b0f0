//! Exact side tests for points defined as intersections of lines: [`Line`], [`line_side`],
//! [`point_side`].
//!
//! Clipping Voronoi cells needs to know on which side of a clip edge or of a bisector a
//! *constructed* point lies (a Voronoi vertex, or where a bisector crosses a clip edge). Its
//! rounded coordinates cannot answer that exactly, but the lines that define it can: with every
//! line written as `f(x) = n·x − c`, the sign of `f3` at the intersection of `l1` and `l2` is the
//! sign of a 3 × 3 determinant of the coefficients (times the sign of `n1 × n2`), a polynomial of
//! degree 4 in the input coordinates.

use super::dyadic::Dyadic;
use super::{cmp_dist2, orient2d, Orientation};
use crate::point::Point2;
use std::cmp::Ordering;

/// An oriented line given by input points, for [`line_side`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Line {
    /// The line through `a` and `b` (distinct); positive to the left of `a → b`.
    Through(Point2, Point2),
    /// The perpendicular bisector of `a` and `b` (distinct); positive on `a`'s side, where
    /// points are strictly closer to `a` than to `b`.
    Bisector(Point2, Point2),
}

impl Line {
    fn points(self) -> [Point2; 2] {
        match self {
            Line::Through(a, b) | Line::Bisector(a, b) => [a, b],
        }
    }
}

/// On which side of `l3` the intersection point of `l1` and `l2` lies, exactly.
///
/// `Greater` on the positive side of `l3` (see [`Line`]), `Equal` on it, `Less` on the negative
/// side. `l1` and `l2` must cross in one point; parallel (or identical) `l1`, `l2` give
/// `Equal`. O(1): an `f64` filter, then exact big-number arithmetic when the filter cannot
/// decide.
///
/// ```
/// use tessera::predicates::{line_side, Line};
/// use std::cmp::Ordering;
/// // The circumcentre of (0,0), (2,0), (0,2) is (1,1): the intersection of two bisectors.
/// let (a, b, c) = ([0.0, 0.0], [2.0, 0.0], [0.0, 2.0]);
/// let (l1, l2) = (Line::Bisector(a, b), Line::Bisector(a, c));
/// assert_eq!(line_side(l1, l2, Line::Through([0.0, 0.0], [3.0, 3.0])), Ordering::Equal);
/// assert_eq!(line_side(l1, l2, Line::Through([0.0, 0.0], [1.0, 0.0])), Ordering::Greater);
/// assert_eq!(line_side(l1, l2, Line::Bisector([1.0, 0.0], [1.0, 5.0])), Ordering::Greater);
/// ```
#[inline]
pub fn line_side(l1: Line, l2: Line, l3: Line) -> Ordering {
    // Translate to a local origin: differences of nearby coordinates are small and often exact,
    // which keeps the filter's bound tight for clustered input far from the origin.
    let o = l1.points()[0];
    let (r1, r2, r3) = (coeffs(l1, o), coeffs(l2, o), coeffs(l3, o));
    if let (Some(r1), Some(r2), Some(r3)) = (r1, r2, r3) {
        // D = n1 × n2 and N = −det[n1 c1; n2 c2; n3 c3]: the side is sign(N)·sign(D).
        let d = r1.n[0] * r2.n[1] - r1.n[1] * r2.n[0];
        let pd = r1.m[0] * r2.m[1] + r1.m[1] * r2.m[0];
        let m12 = r1.n[0] * r2.n[1] - r1.n[1] * r2.n[0];
        let m13 = r1.n[0] * r3.n[1] - r1.n[1] * r3.n[0];
        let m23 = r2.n[0] * r3.n[1] - r2.n[1] * r3.n[0];
        let det = r1.c * m23 - r2.c * m13 + r3.c * m12;
        let p12 = r1.m[0] * r2.m[1] + r1.m[1] * r2.m[0];
        let p13 = r1.m[0] * r3.m[1] + r1.m[1] * r3.m[0];
        let p23 = r2.m[0] * r3.m[1] + r2.m[1] * r3.m[0];
        let pdet = r1.mc * p23 + r2.mc * p13 + r3.mc * p12;
        if d.abs() > LINE_D * pd && det.abs() > LINE_N * pdet {
            return if (det < 0.0) == (d > 0.0) {
                Ordering::Greater
            } else {
                Ordering::Less
            };
        }
    }
    exact_line_side(l1, l2, l3)
}

/// On which side of `line` the point `p` lies, exactly: `Greater` on the positive side (see
/// [`Line`]), `Equal` on it. O(1).
///
/// ```
/// use tessera::predicates::{point_side, Line};
/// use std::cmp::Ordering;
/// let bisector = Line::Bisector([0.0, 0.0], [2.0, 0.0]);
/// assert_eq!(point_side([0.5, 7.0], bisector), Ordering::Greater); // nearer (0, 0)
/// assert_eq!(point_side([1.0, -3.0], bisector), Ordering::Equal);
/// ```
#[inline]
pub fn point_side(p: Point2, line: Line) -> Ordering {
    match line {
        Line::Through(a, b) => match orient2d(a, b, p) {
            Orientation::Ccw => Ordering::Greater,
            Orientation::Cw => Ordering::Less,
            Orientation::Collinear => Ordering::Equal,
        },
        Line::Bisector(a, b) => cmp_dist2(p, b, p, a),
    }
}

/// Bound factors of the filter (error analysis in `line_side`'s comments: every coefficient is
/// within 5 ε of its magnitude, products of three within 17 ε, and the sums add 5 ε; D within
/// 6 ε), with room to spare.
const LINE_N: f64 = 32.0 * f64::EPSILON;
const LINE_D: f64 = 16.0 * f64::EPSILON;

/// Coordinates whose products of up to four stay normal and finite.
const LO: f64 = 1.0 / (1u128 << 100) as f64 / (1u64 << 50) as f64;
const HI: f64 = (1u128 << 100) as f64 * (1u64 << 50) as f64;

/// Coefficients of `f(x) = n·x − c` in the frame translated by `o`, with magnitude bounds:
/// `|n[i]|` error ≤ 5 ε `m[i]`, `|c|` error ≤ 5 ε `mc`.
struct Coeffs {
    n: [f64; 2],
    c: f64,
    m: [f64; 2],
    mc: f64,
}

#[inline]
fn coeffs(l: Line, o: Point2) -> Option<Coeffs> {
    let [a, b] = l.points();
    let (ax, ay, bx, by) = (a[0] - o[0], a[1] - o[1], b[0] - o[0], b[1] - o[1]);
    let ok = |v: f64| v == 0.0 || (LO..=HI).contains(&v.abs());
    if !(ok(ax) && ok(ay) && ok(bx) && ok(by)) {
        return None;
    }
    Some(match l {
        Line::Through(..) => Coeffs {
            n: [ay - by, bx - ax],
            c: ay * bx - ax * by,
            m: [ay.abs() + by.abs(), ax.abs() + bx.abs()],
            mc: (ay * bx).abs() + (ax * by).abs(),
        },
        Line::Bisector(..) => Coeffs {
            n: [2.0 * (ax - bx), 2.0 * (ay - by)],
            c: (ax * ax + ay * ay) - (bx * bx + by * by),
            m: [2.0 * (ax.abs() + bx.abs()), 2.0 * (ay.abs() + by.abs())],
            mc: (ax * ax + ay * ay) + (bx * bx + by * by),
        },
    })
}

/// Exact [`line_side`], always in big-number arithmetic (the last stage, and a test oracle).
pub(crate) fn exact_line_side(l1: Line, l2: Line, l3: Line) -> Ordering {
    let big = |l: Line| -> [Dyadic; 3] {
        let [a, b] = l.points();
        let (ax, ay) = (Dyadic::from_f64(a[0]), Dyadic::from_f64(a[1]));
        let (bx, by) = (Dyadic::from_f64(b[0]), Dyadic::from_f64(b[1]));
        match l {
            Line::Through(..) => [&ay - &by, &bx - &ax, &(&ay * &bx) - &(&ax * &by)],
            Line::Bisector(..) => {
                let two = Dyadic::from_f64(2.0);
                let sq = |x: &Dyadic, y: &Dyadic| &(x * x) + &(y * y);
                [
                    &two * &(&ax - &bx),
                    &two * &(&ay - &by),
                    &sq(&ax, &ay) - &sq(&bx, &by),
                ]
            }
        }
    };
    let ([n1x, n1y, c1], [n2x, n2y, c2], [n3x, n3y, c3]) = (big(l1), big(l2), big(l3));
    let cross = |ax: &Dyadic, ay: &Dyadic, bx: &Dyadic, by: &Dyadic| &(ax * by) - &(ay * bx);
    let d = cross(&n1x, &n1y, &n2x, &n2y).sign();
    if d == Ordering::Equal {
        return Ordering::Equal;
    }
    let m12 = cross(&n1x, &n1y, &n2x, &n2y);
    let m13 = cross(&n1x, &n1y, &n3x, &n3y);
    let m23 = cross(&n2x, &n2y, &n3x, &n3y);
    let det = &(&(&c1 * &m23) - &(&c2 * &m13)) + &(&c3 * &m12);
    let n = det.sign().reverse();
    if d == Ordering::Greater {
        n
    } else {
        n.reverse()
    }
}

/// The circumcentre of `a, b, c` (rounded, computed relative to `a`) and a bound `e` on its
/// error: the exact circumcentre lies within `e` of it in each coordinate. `e` is infinite for
/// (nearly) collinear points and where the centre is beyond the range of `f64`. A filter for
/// exact tests on circumcentres, never a decision by itself. Differences far from 1 (where
/// squares and cubes of them would underflow or overflow, as at 1e±150) are scaled by a power
/// of two first, which is exact, so the bound holds at every scale.
pub(crate) fn circumcentre_with_error(a: Point2, b: Point2, c: Point2) -> (Point2, f64) {
    let (bx, by) = (b[0] - a[0], b[1] - a[1]);
    let (cx, cy) = (c[0] - a[0], c[1] - a[1]);
    let diffs = [bx, by, cx, cy];
    let mx = diffs.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let mn = diffs
        .iter()
        .filter(|x| **x != 0.0)
        .fold(f64::INFINITY, |m, x| m.min(x.abs()));
    if mx.is_infinite() {
        // Differences beyond f64::MAX (points near both ends of the range): the centre of
        // the halved points (exact) is half the centre.
        let h = |p: Point2| [p[0] * 0.5, p[1] * 0.5];
        let (c, e) = circumcentre_with_error(h(a), h(b), h(c));
        return finite_or_unbounded([c[0] * 2.0, c[1] * 2.0], e * 2.0);
    }
    // Products of up to three differences in [2^-300, 2^300] stay normal: the plain formula's
    // bound holds. A power-of-two scaling (exact) brings them there when their spread allows.
    const LO: f64 = 1.0 / (1u64 << 50) as f64 / (1u64 << 50) as f64 / (1u64 << 50) as f64;
    const HI: f64 = 1.0 / LO;
    let spread_ok = mn >= mx * (LO * LO * 4.0);
    // The translation's rounding, and an absolute 2^-1072 for results in the subnormal range.
    let far = |u: f64, v: f64| {
        4.0 * f64::EPSILON * (a[0].abs().max(a[1].abs()) + u.abs().max(v.abs()))
            + 4.0 * f64::from_bits(1)
    };
    let (ux, uy, e) = if mn >= LO && mx <= HI {
        let (ux, uy, e) = relative(bx, by, cx, cy);
        (ux, uy, e + far(ux, uy))
    } else if mx > 0.0 && spread_ok {
        // Each factor in two halves, so that none overflows at the ends of the range.
        let k = exponent(mx);
        let [s1, s2] = unit_scale(mx);
        let (b1, b2) = (pow2(k / 2), pow2(k - k / 2));
        let scale = |x: f64| x * s1 * s2;
        let (ux, uy, e) = relative(scale(bx), scale(by), scale(cx), scale(cy));
        let (ux, uy) = (ux * b1 * b2, uy * b1 * b2);
        (ux, uy, e * b1 * b2 + far(ux, uy))
    } else {
        (f64::NAN, f64::NAN, f64::INFINITY)
    };
    let (centre, e) = finite_or_unbounded([a[0] + ux, a[1] + uy], e);
    if e.is_finite() {
        (centre, e)
    } else {
        // A sliver (the float denominator cancels), differences too far apart in magnitude
        // for floats, or an overflow on the way: the exact numerators and denominator, each
        // rounded once.
        exact_circumcentre(a, b, c)
    }
}

/// `(centre, e)`, with `e` infinite unless both are finite.
fn finite_or_unbounded(centre: Point2, e: f64) -> (Point2, f64) {
    if e.is_finite() && centre[0].is_finite() && centre[1].is_finite() {
        (centre, e)
    } else {
        (centre, f64::INFINITY)
    }
}

/// Where the bisector of `a` and `b` crosses the line `u v`, as the parameter `t` of
/// `u + t (v − u)`: `((a − u)·d + (b − u)·d) / (2 (v − u)·d)` with `d = b − a`, from exact big
/// numbers, rounded once at the end (NaN when the bisector is parallel to the line).
pub(crate) fn cross_parameter(a: Point2, b: Point2, u: Point2, v: Point2) -> f64 {
    use super::dyadic::Dyadic;
    let d = super::exact::diff;
    let dir = [d(b[0], a[0]), d(b[1], a[1])];
    let dot = |p: [Dyadic; 2]| &(&p[0] * &dir[0]) + &(&p[1] * &dir[1]);
    let num = &dot([d(a[0], u[0]), d(a[1], u[1])]) + &dot([d(b[0], u[0]), d(b[1], u[1])]);
    let den = dot([d(v[0], u[0]), d(v[1], u[1])]);
    if den.sign() == std::cmp::Ordering::Equal {
        return f64::NAN;
    }
    ratio(&num, &den, -1)
}

/// The circumcentre from exact numerators and denominator (big numbers), each approximated
/// to 2⁻⁵² relative before one division: a few ulps, at any scale; the error bound covers
/// that and the translation. Unbounded for collinear points and centres beyond `f64`.
fn exact_circumcentre(a: Point2, b: Point2, c: Point2) -> (Point2, f64) {
    let d = super::exact::diff;
    let (bx, by, cx, cy) = (d(b[0], a[0]), d(b[1], a[1]), d(c[0], a[0]), d(c[1], a[1]));
    let b2 = &(&bx * &bx) + &(&by * &by);
    let c2 = &(&cx * &cx) + &(&cy * &cy);
    let den = &(&bx * &cy) - &(&by * &cx);
    if den.sign() == std::cmp::Ordering::Equal {
        return ([f64::NAN; 2], f64::INFINITY);
    }
    let nx = &(&cy * &b2) - &(&by * &c2);
    let ny = &(&bx * &c2) - &(&cx * &b2);
    let (ux, uy) = (ratio(&nx, &den, -1), ratio(&ny, &den, -1));
    let e = 8.0 * f64::EPSILON * ux.abs().max(uy.abs())
        + 4.0 * f64::EPSILON * (a[0].abs().max(a[1].abs()) + ux.abs().max(uy.abs()))
        + 4.0 * f64::from_bits(1);
    finite_or_unbounded([a[0] + ux, a[1] + uy], e)
}

/// `n / d · 2^shift` for exact big numbers (`d` non-zero), to within 3 · 2⁻⁵³ relative (or
/// rounded to infinity or zero beyond the range of `f64`).
fn ratio(n: &super::dyadic::Dyadic, d: &super::dyadic::Dyadic, shift: i64) -> f64 {
    let (fn_, kn) = n.approx();
    let (fd, kd) = d.approx();
    ldexp(fn_ / fd, kn - kd + shift)
}

/// `x · 2^k` for any `k`, rounded once (to infinity or zero beyond the range; in the
/// subnormal range a step may round too, by at most 2⁻¹⁰⁷⁴ each).
fn ldexp(x: f64, k: i64) -> f64 {
    let k = k.clamp(-2200, 2200) as i32;
    // Three steps of at most 734 keep every factor a normal power of two, and the values move
    // one way, so only the last step rounds unless the result is subnormal.
    let step = |x: f64, k: i32| x * pow2(k);
    let (k1, k2) = (k / 3, k / 3);
    step(step(step(x, k1), k2), k - k1 - k2)
}

/// The circumcentre of `0, (bx, by), (cx, cy)` and a bound on its error from the rounding
/// of these formulas (the caller adds the rounding of the translation).
#[inline]
fn relative(bx: f64, by: f64, cx: f64, cy: f64) -> (f64, f64, f64) {
    let (b2, c2) = (bx * bx + by * by, cx * cx + cy * cy);
    let d = 2.0 * (bx * cy - by * cx);
    let (nx, ny) = (cy * b2 - by * c2, bx * c2 - cx * b2);
    let (ux, uy) = (nx / d, ny / d);
    // Rounded differences (relative error u each) perturb numerators by a few u of their
    // magnitudes and the denominator by a few u of its own; 16 u covers both with room.
    let dm = 2.0 * ((bx * cy).abs() + (by * cx).abs());
    let nm = (cy.abs() * b2 + by.abs() * c2).max(bx.abs() * c2 + cx.abs() * b2);
    let um = ux.abs().max(uy.abs());
    (ux, uy, U16 * (nm + 2.0 * um * dm) / d.abs())
}

/// Two powers of two whose product times `m` (positive, finite) is in [1, 2): scaling by
/// them one after the other is exact and never overflows on the way. `[1, 1]` for 0 and
/// non-finite `m`.
pub(crate) fn unit_scale(m: f64) -> [f64; 2] {
    if m > 0.0 && m.is_finite() {
        let k = exponent(m);
        [pow2(-k / 2), pow2(-k - (-k / 2))]
    } else {
        [1.0, 1.0]
    }
}

/// The binary exponent of a positive finite `x`: `x` is in [2^k, 2^(k+1)).
fn exponent(x: f64) -> i32 {
    let bits = x.to_bits();
    let e = ((bits >> 52) & 0x7ff) as i32;
    if e == 0 {
        // Subnormal: the position of the leading bit of the fraction.
        -1074 + (63 - (bits & ((1 << 52) - 1)).leading_zeros() as i32)
    } else {
        e - 1023
    }
}

/// 2^k for k in −1074..=1023 (exactly; subnormal below −1022). Halves of exponents of
/// positive finite numbers are in range.
fn pow2(k: i32) -> f64 {
    if k >= -1022 {
        f64::from_bits(((k + 1023) as u64) << 52)
    } else {
        f64::from_bits(1u64 << (k + 1074))
    }
}

/// 16 units in the last place of 1 (u = ε/2).
const U16: f64 = 8.0 * f64::EPSILON;

/// Is every point within `r` (per coordinate) of `p` certainly strictly inside the convex
/// counter-clockwise polygon `k`? `false` means "not certain": ask the exact predicates.
pub(crate) fn surely_inside_convex(p: Point2, r: f64, k: &[Point2]) -> bool {
    if !r.is_finite() {
        return false;
    }
    let n = k.len();
    (0..n).all(|i| {
        let (u, v) = (k[i], k[(i + 1) % n]);
        let (ex, ey) = (v[0] - u[0], v[1] - u[1]);
        let (px, py) = (p[0] - u[0], p[1] - u[1]);
        let (l, m) = (ex * py, ey * px);
        let f = l - m;
        let slack = r * (ex.abs() + ey.abs()) * (1.0 + 4.0 * f64::EPSILON)
            + 4.0 * f64::EPSILON * (l.abs() + m.abs());
        f > slack
    })
}

/// [`surely_inside_convex`] for the rectangle `lo..hi`.
#[inline]
pub(crate) fn surely_inside_rect(p: Point2, r: f64, lo: Point2, hi: Point2) -> bool {
    // A computed difference is within a relative u of the exact one, so shrinking it by
    // 2u keeps it below the exact distance to the side.
    const SHRINK: f64 = 1.0 - f64::EPSILON;
    (p[0] - lo[0]) * SHRINK > r
        && (hi[0] - p[0]) * SHRINK > r
        && (p[1] - lo[1]) * SHRINK > r
        && (hi[1] - p[1]) * SHRINK > r
}
