//! The only door to geometry: exact signs of the geometric determinants.
//!
//! Every function here returns the sign of a polynomial in the input coordinates **exactly**,
//! for every finite `f64` input: subnormals, values near `f64::MAX`, and mixtures such as
//! `1e-300` and `1e300` in one call. No other module of tessera computes the sign of a
//! determinant.
//!
//! # Sign conventions (Shewchuk's)
//!
//! * [`orient2d`]`(a, b, c)` is [`Orientation::Ccw`] when a, b, c turn left (counter-clockwise).
//! * [`incircle`]`(a, b, c, d)` is [`CircleSide::Inside`] when d is inside the circle through
//!   a, b, c given counter-clockwise (the roles swap when a, b, c are clockwise).
//! * [`orient3d`]`(a, b, c, d)` is [`PlaneSide::Below`] when d lies on the side of the plane
//!   through a, b, c from which a, b, c appear clockwise ("below" when a, b, c are
//!   counter-clockwise seen from above).
//! * [`insphere`]`(a, b, c, d, e)` is [`SphereSide::Inside`] when e is inside the sphere through
//!   a, b, c, d, provided `orient3d(a, b, c, d)` is `Below`.
//! * The derived signs ([`cross_sign`], [`dot_sign`], [`cmp_dist2`], [`cmp_dist3`],
//!   [`cmp_line_distance`], [`cmp_plane_distance`]) are exact in the same sense; each states
//!   its polynomial.
//! * [`line_side`] and [`point_side`]: on which side of a line (through two points, or the
//!   bisector of two points) a point lies — given by coordinates, or as the meeting point of
//!   two such lines (Voronoi vertices, clip crossings). [`cmp_lune_disk`], [`cmp_circle_disk`]
//!   and [`cmp_apex_angle`] decide β-skeleton regions.
//!
//! # The stages
//!
//! 1. **Filter** (inlined at the call site, about a dozen to sixty flops, no branches besides the
//!    final comparisons): the determinant in plain `f64` plus Shewchuk's permanent-based error
//!    bound, enlarged by a tiny absolute term that covers the rounding of products in the
//!    subnormal range. When the computed value clears the bound its sign is the exact sign.
//!    Overflow makes the value or the bound infinite or NaN, and every comparison with those is
//!    false, so overflowing calls fall through instead of answering.
//! 2. **Integers** (out of line; `orient2d` and `incircle`): when the call's coordinates span
//!    at most 61 binary orders of magnitude (from the lowest set bit of any to the top of the
//!    largest), they are integers on a common power-of-two grid, and the determinant is
//!    evaluated in `i64`/`i128` and a two-word 256-bit sum, where nothing rounds. This is the
//!    usual case of a near-degenerate test in a Delaunay build (neighbouring points on a
//!    circle, lattices), several times cheaper than the adaptive expansions. Otherwise:
//!
//!    **Window**: the exponent fields of all coordinates are scanned. If they fit in
//!    a window where no exact intermediate can overflow and no non-zero one can become subnormal,
//!    the coordinates are multiplied by one power of two (exact, and it scales the determinant by
//!    a positive factor) to move them into it. Inside the window, in order:
//!    * **checked `f64`**: the same circuit with error-free transformations (two-sum, Dekker's
//!      two-product) that verify every operation was exact; on integer grids and other exactly
//!      degenerate data (where the filter fails most) this settles the sign in a few dozen flops;
//!    * **expansions**: Shewchuk's adaptive expansion arithmetic — the
//!      [`robust`](https://docs.rs/robust) crate's adaptive stages for the four classic
//!      predicates, this module's own stack-allocated expansions for the derived ones.
//! 3. **Big numbers**: otherwise (the call spans more than about `1800 / degree` binary orders of
//!    magnitude, e.g. `1e-300` next to `1e300`) the determinant is evaluated in exact dyadic
//!    arithmetic (big-integer mantissa times a power of two, see [`exact`]), which cannot round,
//!    overflow or underflow.
//!
//! # Why the answer is exact for every finite input
//!
//! The filter's bound is Shewchuk's a-priori bound on the rounding error of the `f64`
//! evaluation, valid when no operation underflows; a product that does underflow adds an
//! absolute error of at most 2⁻¹⁰⁷⁵, later multiplied by at most the magnitude of its cofactor
//! in the circuit, and the added absolute term bounds the sum of those from above (the tests
//! fail if it is dropped or if its cofactor factor is dropped). The window guarantees the
//! hypotheses of error-free transformations and of Shewchuk's expansion arithmetic: all inputs
//! are integer multiples of 2^q, the smallest ulp among them, so every intermediate of degree
//! j is a multiple of 2^(jq); the window keeps degree·q far above the subnormal range (so no
//! non-zero intermediate, and not even the adaptive error bounds, can underflow) and the
//! largest magnitudes far below `f64::MAX` (no overflow, even after Dekker's splitting).
//! Outside the window the big-number stage is exact by construction. The tests compare every
//! predicate with an independent `num-bigint` evaluation on 10⁵ near-degenerate cases each
//! (10⁶ in the ignored long run) and with Shewchuk's 4 × 1000 hard fixtures.
//!
//! # Cost
//!
//! Measured on the shared 2-core development machine (fastest of ten batches; see the ignored
//! `predicates_speed` test): random inputs take 2 ns (orient2d), 7 ns (incircle, orient3d),
//! 2–6 ns (derived signs), about as fast as the `robust` crate's first stage. Exactly
//! degenerate integer data take 15 ns (collinear orient2d), 35 ns (cocircular incircle, where
//! `robust` takes 470 ns), 100 ns (coplanar orient3d) and 150 ns (cospherical insphere);
//! incircle on points rounded onto a circle, 130 ns against `robust`'s 1.4 µs. Calls mixing
//! 1e-300 with 1e300 take 1 µs (orient2d) to 30 µs (incircle).
//!
//! Non-finite inputs (NaN, infinities) give an unspecified answer but never panic;
//! [`crate::input::check_points`] rejects them at the library boundary.

use crate::point::{Point2, Point3};
use std::cmp::Ordering;

mod dyadic;
pub mod exact;
mod expansion;
mod fixed;
mod lines;
mod skeleton;
mod window;

pub(crate) use lines::{
    circumcentre_with_error, cross_parameter, surely_inside_convex, surely_inside_rect, unit_scale,
};
pub use lines::{line_side, point_side, Line};
pub use skeleton::{cmp_apex_angle, cmp_circle_disk, cmp_lune_disk};

use exact::{to_circle, to_orientation, to_plane, to_sphere};
use window::Window;

/// Orientation of three 2D points.
///
/// ```
/// use tessera::predicates::{orient2d, Orientation};
/// assert_eq!(orient2d([0.0, 0.0], [0.0, 1.0], [1.0, 0.0]), Orientation::Cw);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Orientation {
    /// Counter-clockwise: a left turn (positive determinant).
    Ccw,
    /// Clockwise: a right turn (negative determinant).
    Cw,
    /// On one line (zero determinant).
    Collinear,
}

/// Where a point lies relative to a circle through three counter-clockwise points.
///
/// ```
/// use tessera::predicates::{incircle, CircleSide};
/// let (a, b, c) = ([0.0, 0.0], [2.0, 0.0], [0.0, 2.0]);
/// assert_eq!(incircle(a, b, c, [3.0, 3.0]), CircleSide::Outside);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CircleSide {
    /// Strictly inside (positive determinant).
    Inside,
    /// Strictly outside (negative determinant).
    Outside,
    /// On the circle (zero determinant).
    On,
}

/// Where a point lies relative to the oriented plane through three points.
///
/// ```
/// use tessera::predicates::{orient3d, PlaneSide};
/// let (a, b, c) = ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
/// assert_eq!(orient3d(a, b, c, [5.0, 5.0, 0.0]), PlaneSide::On);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PlaneSide {
    /// Positive determinant: a, b, c appear clockwise seen from d.
    Below,
    /// Negative determinant: a, b, c appear counter-clockwise seen from d.
    Above,
    /// Coplanar (zero determinant).
    On,
}

/// Where a point lies relative to a sphere through four positively oriented points.
///
/// ```
/// use tessera::predicates::{insphere, SphereSide};
/// let (a, b, c, d) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0]);
/// assert_eq!(insphere(a, b, c, d, [0.0, -1.0, 0.0]), SphereSide::On);
/// assert_eq!(insphere(a, b, c, d, [0.0, 0.0, 5.0]), SphereSide::Outside);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SphereSide {
    /// Strictly inside (positive determinant).
    Inside,
    /// Strictly outside (negative determinant).
    Outside,
    /// On the sphere (zero determinant).
    On,
}

/// 2⁻⁵³: half an ulp of 1, the unit roundoff.
const EPS: f64 = f64::EPSILON / 2.0;
/// Shewchuk's first-stage error bound factors.
const CCW_A: f64 = (3.0 + 16.0 * EPS) * EPS;
const ICC_A: f64 = (10.0 + 96.0 * EPS) * EPS;
/// ICC_A / 3, inflated: the in-circle permanent is at most a third of the squared lift sum.
const ICC_QUICK: f64 = ICC_A / 3.0 * (1.0 + 1.0 / (1u64 << 40) as f64);
const O3D_A: f64 = (7.0 + 56.0 * EPS) * EPS;
const ISP_A: f64 = (16.0 + 224.0 * EPS) * EPS;
/// Bounds for `a² + b² − (c² + d²)` and its 3D analogue (two and three rounding steps more
/// than a difference of products; see `cmp_dist2`).
const DIST2_A: f64 = (6.0 + 64.0 * EPS) * EPS;
const DIST3_A: f64 = (8.0 + 96.0 * EPS) * EPS;
/// A generous bound for [`cmp_circle_max_x`]'s degree-3 and degree-6 circuits (their error is
/// below 40 units in the last place of the permanent): only a filter, the exact stage decides
/// everything it does not clear.
const CIRCLE_A: f64 = 256.0 * EPS;
/// Absolute terms for products that underflow. One underflowing product errs by at most
/// 2⁻¹⁰⁷⁵ in absolute value, and that error is later multiplied by at most the cofactor
/// magnitude noted at each filter; the terms below exceed those sums by a wide margin while
/// staying normal numbers (subnormal operands cost a hundred cycles on common CPUs).
/// `ABS` covers circuits of a few products (orient2d and the derived 2D signs).
const ABS: f64 = f64::MIN_POSITIVE * 4.0; // 2⁻¹⁰²⁰
/// 2⁻⁹⁰⁰ and 2⁻¹²⁰: `(cofactor + 2⁻¹²⁰) · 2⁻⁹⁰⁰ ≥ cofactor · 2⁻⁹⁰⁰ + 2⁻¹⁰²⁰`, never subnormal.
const ABS_SCALE: f64 =
    1.0 / (TWO_100 * TWO_100 * TWO_100 * TWO_100 * TWO_100 * TWO_100 * TWO_100 * TWO_100 * TWO_100);
const TWO_100: f64 = (1u128 << 100) as f64;
const ABS_FLOOR: f64 = 1.0 / (1u128 << 120) as f64;

/// The exact orientation of `a, b, c`: the sign of `(b − a) × (c − a)`.
///
/// Positive ([`Orientation::Ccw`]) for a left turn. O(1); the filter answers almost every call
/// with about a dozen flops, exactly collinear and nearly collinear triples take the slower
/// exact stages.
///
/// ```
/// use tessera::predicates::{orient2d, Orientation};
/// assert_eq!(orient2d([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]), Orientation::Ccw);
/// assert_eq!(orient2d([0.0, 0.0], [1.0, 1.0], [3.0, 3.0]), Orientation::Collinear);
/// // Exact at extreme scales too.
/// assert_eq!(orient2d([1e-300, 1e-300], [3e-300, 3e-300], [2e-300, 2e-300]), Orientation::Collinear);
/// // Both products are near 1e-320 and round to the same subnormal in plain floating point
/// // (plain adaptive predicates report "collinear" here); the exact answer is a left turn.
/// let (x, up) = (1e-160, f64::from_bits(1e-160f64.to_bits() + 1));
/// assert_eq!(orient2d([0.0, 0.0], [x, x], [x, up]), Orientation::Ccw);
/// ```
#[inline]
pub fn orient2d(a: Point2, b: Point2, c: Point2) -> Orientation {
    let acx = a[0] - c[0];
    let bcx = b[0] - c[0];
    let acy = a[1] - c[1];
    let bcy = b[1] - c[1];
    let l = acx * bcy;
    let r = acy * bcx;
    let det = l - r;
    let bound = CCW_A * (l.abs() + r.abs()) + ABS;
    if det > bound {
        Orientation::Ccw
    } else if det < -bound {
        Orientation::Cw
    } else {
        orient2d_slow(a, b, c)
    }
}

/// The determinant of [`orient2d`] as rounded and its filter's error bound: the sign of `det`
/// is the exact orientation wherever `|det| > bound`, elsewhere only [`orient2d`] decides. For
/// callers that compare several orientations before branching.
#[inline]
pub(crate) fn orient2d_det_bound(a: Point2, b: Point2, c: Point2) -> (f64, f64) {
    let l = (a[0] - c[0]) * (b[1] - c[1]);
    let r = (a[1] - c[1]) * (b[0] - c[0]);
    (l - r, CCW_A * (l.abs() + r.abs()) + ABS)
}

#[inline(never)]
fn orient2d_slow(a: Point2, b: Point2, c: Point2) -> Orientation {
    if let Some(o) = fixed::orient2d(a, b, c) {
        return to_orientation(o);
    }
    match Window::find(&[a, b, c], 2) {
        Window::AllZero => Orientation::Collinear,
        Window::Shift(s) => {
            let [a, b, c] = [a, b, c].map(|p| window::scale2(p, s));
            let o = expansion::orient2d_checked(a, b, c)
                .unwrap_or_else(|| sign(robust::orient2d(coord(a), coord(b), coord(c))));
            to_orientation(o)
        }
        Window::Outside => exact::orient2d(a, b, c),
    }
}

/// The exact position of `d` relative to the circle through `a, b, c`.
///
/// The sign of the determinant with rows `[p − d, |p − d|²]` for p = a, b, c: positive
/// ([`CircleSide::Inside`]) when `a, b, c` are counter-clockwise and `d` is inside; the roles
/// of inside and outside swap when `a, b, c` are clockwise. For collinear `a, b, c` the circle
/// degenerates to their line and the result is still the exact sign of the determinant
/// ([`CircleSide::On`] when `d` is on that line too). O(1).
///
/// ```
/// use tessera::predicates::{incircle, CircleSide};
/// let (a, b, c) = ([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]);
/// assert_eq!(incircle(a, b, c, [0.5, 0.5]), CircleSide::Inside);
/// assert_eq!(incircle(a, b, c, [1.0, 1.0]), CircleSide::On);
/// ```
#[inline]
pub fn incircle(a: Point2, b: Point2, c: Point2, d: Point2) -> CircleSide {
    let adx = a[0] - d[0];
    let bdx = b[0] - d[0];
    let cdx = c[0] - d[0];
    let ady = a[1] - d[1];
    let bdy = b[1] - d[1];
    let cdy = c[1] - d[1];
    let alift = adx * adx + ady * ady;
    let blift = bdx * bdx + bdy * bdy;
    let clift = cdx * cdx + cdy * cdy;
    let det = alift * (bdx * cdy - cdx * bdy)
        + blift * (cdx * ady - adx * cdy)
        + clift * (adx * bdy - bdx * ady);
    // A cheaper bound than the full filter's, never below it: each |x·y| of the permanent is
    // at most (x² + y²)/2, so the permanent is at most alift·blift + blift·clift +
    // clift·alift ≤ (alift + blift + clift)²/3, up to fewer than 20 roundings (covered by the
    // 2⁻⁴⁰ in ICC_QUICK) and underflows (covered by the same absolute term). Where it
    // decides, the full filter would decide the same; it saves the permanent on almost every
    // call, and keeps this inlined part small.
    let lifts = alift + blift + clift;
    let quick = ICC_QUICK * (lifts * lifts) + (lifts + ABS_FLOOR) * ABS_SCALE;
    if det > quick {
        CircleSide::Inside
    } else if det < -quick {
        CircleSide::Outside
    } else {
        incircle_filtered(a, b, c, d)
    }
}

/// [`incircle`] past its quick bound: the first-stage filter with the permanent, then the
/// exact stages.
#[inline(never)]
fn incircle_filtered(a: Point2, b: Point2, c: Point2, d: Point2) -> CircleSide {
    let adx = a[0] - d[0];
    let bdx = b[0] - d[0];
    let cdx = c[0] - d[0];
    let ady = a[1] - d[1];
    let bdy = b[1] - d[1];
    let cdy = c[1] - d[1];

    let bdxcdy = bdx * cdy;
    let cdxbdy = cdx * bdy;
    let alift = adx * adx + ady * ady;
    let cdxady = cdx * ady;
    let adxcdy = adx * cdy;
    let blift = bdx * bdx + bdy * bdy;
    let adxbdy = adx * bdy;
    let bdxady = bdx * ady;
    let clift = cdx * cdx + cdy * cdy;

    let det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
    let permanent = (bdxcdy.abs() + cdxbdy.abs()) * alift
        + (cdxady.abs() + adxcdy.abs()) * blift
        + (adxbdy.abs() + bdxady.abs()) * clift;
    // An underflowed product is later multiplied by at most a lift (or a 2x2 minor, which is
    // bounded by a sum of lifts), hence the absolute term proportional to the lift sum.
    let bound = ICC_A * permanent + (alift + blift + clift + ABS_FLOOR) * ABS_SCALE;
    if det > bound {
        CircleSide::Inside
    } else if det < -bound {
        CircleSide::Outside
    } else {
        incircle_slow(a, b, c, d)
    }
}

#[inline(never)]
fn incircle_slow(a: Point2, b: Point2, c: Point2, d: Point2) -> CircleSide {
    if let Some(o) = fixed::incircle(a, b, c, d) {
        return to_circle(o);
    }
    match Window::find(&[a, b, c, d], 4) {
        Window::AllZero => CircleSide::On,
        Window::Shift(s) => {
            let [a, b, c, d] = [a, b, c, d].map(|p| window::scale2(p, s));
            let o = expansion::incircle_checked(a, b, c, d)
                .unwrap_or_else(|| sign(robust::incircle(coord(a), coord(b), coord(c), coord(d))));
            to_circle(o)
        }
        Window::Outside => exact::incircle(a, b, c, d),
    }
}

/// The exact side of `d` relative to the oriented plane through `a, b, c`.
///
/// The sign of `det[a − d; b − d; c − d]`: positive ([`PlaneSide::Below`]) when `a, b, c` appear
/// clockwise seen from `d`. Collinear or coincident `a, b, c` give [`PlaneSide::On`]. O(1).
///
/// ```
/// use tessera::predicates::{orient3d, PlaneSide};
/// let (a, b, c) = ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
/// assert_eq!(orient3d(a, b, c, [0.0, 0.0, -1.0]), PlaneSide::Below);
/// assert_eq!(orient3d(a, b, c, [0.0, 0.0, 1.0]), PlaneSide::Above);
/// assert_eq!(orient3d(a, b, c, [7.0, -3.0, 0.0]), PlaneSide::On);
/// ```
#[inline]
pub fn orient3d(a: Point3, b: Point3, c: Point3, d: Point3) -> PlaneSide {
    let adx = a[0] - d[0];
    let bdx = b[0] - d[0];
    let cdx = c[0] - d[0];
    let ady = a[1] - d[1];
    let bdy = b[1] - d[1];
    let cdy = c[1] - d[1];
    let adz = a[2] - d[2];
    let bdz = b[2] - d[2];
    let cdz = c[2] - d[2];

    let bdxcdy = bdx * cdy;
    let cdxbdy = cdx * bdy;
    let cdxady = cdx * ady;
    let adxcdy = adx * cdy;
    let adxbdy = adx * bdy;
    let bdxady = bdx * ady;

    let det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
    let (az, bz, cz) = (adz.abs(), bdz.abs(), cdz.abs());
    let permanent = (bdxcdy.abs() + cdxbdy.abs()) * az
        + (cdxady.abs() + adxcdy.abs()) * bz
        + (adxbdy.abs() + bdxady.abs()) * cz;
    // An underflowed 2x2 product is later multiplied by one |z| difference.
    let bound = O3D_A * permanent + (az + bz + cz + ABS_FLOOR) * ABS_SCALE;
    if det > bound {
        PlaneSide::Below
    } else if det < -bound {
        PlaneSide::Above
    } else {
        orient3d_slow(a, b, c, d)
    }
}

#[inline(never)]
fn orient3d_slow(a: Point3, b: Point3, c: Point3, d: Point3) -> PlaneSide {
    match Window::find(&[a, b, c, d], 3) {
        Window::AllZero => PlaneSide::On,
        Window::Shift(s) => {
            let [a, b, c, d] = [a, b, c, d].map(|p| window::scale3(p, s));
            let o = expansion::orient3d_checked(a, b, c, d).unwrap_or_else(|| {
                sign(robust::orient3d(coord3(a), coord3(b), coord3(c), coord3(d)))
            });
            to_plane(o)
        }
        Window::Outside => exact::orient3d(a, b, c, d),
    }
}

/// The exact position of `e` relative to the sphere through `a, b, c, d`.
///
/// The sign of the determinant with rows `[p − e, |p − e|²]` for p = a, b, c, d: positive
/// ([`SphereSide::Inside`]) when `orient3d(a, b, c, d)` is [`PlaneSide::Below`] and `e` is
/// inside; the roles swap for the opposite orientation. For coplanar `a, b, c, d` the sphere
/// degenerates to their plane and the result is still the exact sign of the determinant. O(1).
///
/// ```
/// use tessera::predicates::{insphere, SphereSide};
/// let (a, b, c, d) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0]);
/// assert_eq!(insphere(a, b, c, d, [0.0, 0.0, 0.0]), SphereSide::Inside);
/// assert_eq!(insphere(a, b, c, d, [0.0, 0.0, -1.0]), SphereSide::On);
/// ```
#[inline]
pub fn insphere(a: Point3, b: Point3, c: Point3, d: Point3, e: Point3) -> SphereSide {
    let aex = a[0] - e[0];
    let bex = b[0] - e[0];
    let cex = c[0] - e[0];
    let dex = d[0] - e[0];
    let aey = a[1] - e[1];
    let bey = b[1] - e[1];
    let cey = c[1] - e[1];
    let dey = d[1] - e[1];
    let aez = a[2] - e[2];
    let bez = b[2] - e[2];
    let cez = c[2] - e[2];
    let dez = d[2] - e[2];

    let aexbey = aex * bey;
    let bexaey = bex * aey;
    let ab = aexbey - bexaey;
    let bexcey = bex * cey;
    let cexbey = cex * bey;
    let bc = bexcey - cexbey;
    let cexdey = cex * dey;
    let dexcey = dex * cey;
    let cd = cexdey - dexcey;
    let dexaey = dex * aey;
    let aexdey = aex * dey;
    let da = dexaey - aexdey;
    let aexcey = aex * cey;
    let cexaey = cex * aey;
    let ac = aexcey - cexaey;
    let bexdey = bex * dey;
    let dexbey = dex * bey;
    let bd = bexdey - dexbey;

    let abc = aez * bc - bez * ac + cez * ab;
    let bcd = bez * cd - cez * bd + dez * bc;
    let cda = cez * da + dez * ac + aez * cd;
    let dab = dez * ab + aez * bd + bez * da;

    let alift = aex * aex + aey * aey + aez * aez;
    let blift = bex * bex + bey * bey + bez * bez;
    let clift = cex * cex + cey * cey + cez * cez;
    let dlift = dex * dex + dey * dey + dez * dez;

    let det = (dlift * abc - clift * dab) + (blift * cda - alift * bcd);

    let (az, bz, cz, dz) = (aez.abs(), bez.abs(), cez.abs(), dez.abs());
    let (p_ab, p_ba) = (aexbey.abs(), bexaey.abs());
    let (p_bc, p_cb) = (bexcey.abs(), cexbey.abs());
    let (p_cd, p_dc) = (cexdey.abs(), dexcey.abs());
    let (p_da, p_ad) = (dexaey.abs(), aexdey.abs());
    let (p_ac, p_ca) = (aexcey.abs(), cexaey.abs());
    let (p_bd, p_db) = (bexdey.abs(), dexbey.abs());
    let permanent = ((p_cd + p_dc) * bz + (p_db + p_bd) * cz + (p_bc + p_cb) * dz) * alift
        + ((p_da + p_ad) * cz + (p_ac + p_ca) * dz + (p_cd + p_dc) * az) * blift
        + ((p_ab + p_ba) * dz + (p_bd + p_db) * az + (p_da + p_ad) * bz) * clift
        + ((p_bc + p_cb) * az + (p_ca + p_ac) * bz + (p_ab + p_ba) * cz) * dlift;
    // Underflowed products are later multiplied by at most (sum |z|) * (sum of lifts).
    let lifts = alift + blift + clift + dlift;
    let bound = ISP_A * permanent + ((az + bz + cz + dz + 1.0) * lifts + ABS_FLOOR) * ABS_SCALE;
    if det > bound {
        SphereSide::Inside
    } else if det < -bound {
        SphereSide::Outside
    } else {
        insphere_slow(a, b, c, d, e)
    }
}

#[inline(never)]
fn insphere_slow(a: Point3, b: Point3, c: Point3, d: Point3, e: Point3) -> SphereSide {
    match Window::find(&[a, b, c, d, e], 5) {
        Window::AllZero => SphereSide::On,
        Window::Shift(s) => {
            let [a, b, c, d, e] = [a, b, c, d, e].map(|p| window::scale3(p, s));
            let o = expansion::insphere_checked(a, b, c, d, e).unwrap_or_else(|| {
                sign(robust::insphere(
                    coord3(a),
                    coord3(b),
                    coord3(c),
                    coord3(d),
                    coord3(e),
                ))
            });
            to_sphere(o)
        }
        Window::Outside => exact::insphere(a, b, c, d, e),
    }
}

/// The exact sign of the cross product `(b − a) × (d − c)`.
///
/// [`Orientation::Ccw`] when the direction `d − c` is counter-clockwise from `b − a` (less than
/// a half turn), [`Orientation::Collinear`] when the directions are parallel or one is zero.
/// O(1).
///
/// ```
/// use tessera::predicates::{cross_sign, Orientation};
/// let (a, b) = ([0.0, 0.0], [1.0, 0.0]);
/// assert_eq!(cross_sign(a, b, [5.0, 5.0], [5.0, 6.0]), Orientation::Ccw);
/// assert_eq!(cross_sign(a, b, [5.0, 5.0], [3.0, 5.0]), Orientation::Collinear);
/// ```
#[inline]
pub fn cross_sign(a: Point2, b: Point2, c: Point2, d: Point2) -> Orientation {
    let ux = b[0] - a[0];
    let uy = b[1] - a[1];
    let vx = d[0] - c[0];
    let vy = d[1] - c[1];
    let l = ux * vy;
    let r = uy * vx;
    let det = l - r;
    // Same circuit as orient2d's filter (two rounded differences per product), same bound.
    let bound = CCW_A * (l.abs() + r.abs()) + ABS;
    if det > bound {
        Orientation::Ccw
    } else if det < -bound {
        Orientation::Cw
    } else {
        to_orientation(expansion::cross_slow(a, b, c, d))
    }
}

/// The exact sign of the dot product `(b − a) · (d − c)`.
///
/// [`Ordering::Greater`] when the directions make an acute angle, `Equal` when they are
/// perpendicular or one is zero. O(1).
///
/// ```
/// use tessera::predicates::dot_sign;
/// use std::cmp::Ordering;
/// let (a, b) = ([0.0, 0.0], [1.0, 0.0]);
/// assert_eq!(dot_sign(a, b, [5.0, 5.0], [7.0, 6.0]), Ordering::Greater);
/// assert_eq!(dot_sign(a, b, [5.0, 5.0], [5.0, 6.0]), Ordering::Equal);
/// ```
#[inline]
pub fn dot_sign(a: Point2, b: Point2, c: Point2, d: Point2) -> Ordering {
    let ux = b[0] - a[0];
    let uy = b[1] - a[1];
    let vx = d[0] - c[0];
    let vy = d[1] - c[1];
    let l = ux * vx;
    let r = uy * vy;
    let det = l + r;
    let bound = CCW_A * (l.abs() + r.abs()) + ABS;
    if det > bound {
        Ordering::Greater
    } else if det < -bound {
        Ordering::Less
    } else {
        expansion::dot_slow(a, b, c, d)
    }
}

/// Compares the squared distances `|a − b|²` and `|c − d|²` exactly.
///
/// `Greater` when `a, b` are farther apart than `c, d`. O(1).
///
/// ```
/// use tessera::predicates::cmp_dist2;
/// use std::cmp::Ordering;
/// assert_eq!(cmp_dist2([0.0, 0.0], [3.0, 4.0], [1.0, 1.0], [6.0, 1.0]), Ordering::Equal);
/// assert_eq!(cmp_dist2([0.0, 0.0], [3.0, 4.0], [0.0, 0.0], [0.0, 1e-300]), Ordering::Greater);
/// ```
#[inline]
pub fn cmp_dist2(a: Point2, b: Point2, c: Point2, d: Point2) -> Ordering {
    let x1 = a[0] - b[0];
    let y1 = a[1] - b[1];
    let x2 = c[0] - d[0];
    let y2 = c[1] - d[1];
    let l = x1 * x1 + y1 * y1;
    let r = x2 * x2 + y2 * y2;
    let det = l - r;
    // Each side has relative error below 4u (difference, square, sum), the final difference
    // adds u: below 5u of the permanent l + r, and DIST2_A leaves room for second-order terms.
    let bound = DIST2_A * (l + r) + ABS;
    if det > bound {
        Ordering::Greater
    } else if det < -bound {
        Ordering::Less
    } else {
        expansion::dist2_slow(a, b, c, d)
    }
}

/// Compares the squared distances `|a − b|²` and `|c − d|²` of 3D points exactly.
///
/// `Greater` when `a, b` are farther apart than `c, d`. O(1).
///
/// ```
/// use tessera::predicates::cmp_dist3;
/// use std::cmp::Ordering;
/// let o = [0.0, 0.0, 0.0];
/// assert_eq!(cmp_dist3(o, [1.0, 2.0, 2.0], o, [3.0, 0.0, 0.0]), Ordering::Equal);
/// assert_eq!(cmp_dist3(o, [1.0, 2.0, 2.0], o, [0.0, 3.0, 1e-160]), Ordering::Less);
/// ```
#[inline]
pub fn cmp_dist3(a: Point3, b: Point3, c: Point3, d: Point3) -> Ordering {
    let x1 = a[0] - b[0];
    let y1 = a[1] - b[1];
    let z1 = a[2] - b[2];
    let x2 = c[0] - d[0];
    let y2 = c[1] - d[1];
    let z2 = c[2] - d[2];
    let l = x1 * x1 + y1 * y1 + z1 * z1;
    let r = x2 * x2 + y2 * y2 + z2 * z2;
    let det = l - r;
    let bound = DIST3_A * (l + r) + ABS;
    if det > bound {
        Ordering::Greater
    } else if det < -bound {
        Ordering::Less
    } else {
        expansion::dist3_slow(a, b, c, d)
    }
}

/// Compares the signed distances of `p` and `q` from the oriented line `a → b`.
///
/// Compares the orient2d determinants `det(a, b, p)` and `det(a, b, q)` (twice the signed
/// areas; positive to the left of `a → b`): `Greater` when `p` is farther to the left than `q`
/// (or less far to the right). Equal when `p − q` is parallel to `b − a`; when `a == b` every
/// pair compares `Equal`. O(1).
///
/// ```
/// use tessera::predicates::cmp_line_distance;
/// use std::cmp::Ordering;
/// let (a, b) = ([0.0, 0.0], [1.0, 0.0]);
/// assert_eq!(cmp_line_distance(a, b, [7.0, 2.0], [-3.0, 1.0]), Ordering::Greater);
/// assert_eq!(cmp_line_distance(a, b, [7.0, 2.0], [-3.0, 2.0]), Ordering::Equal);
/// assert_eq!(cmp_line_distance(a, b, [0.0, -5.0], [0.0, -1.0]), Ordering::Less);
/// ```
#[inline]
pub fn cmp_line_distance(a: Point2, b: Point2, p: Point2, q: Point2) -> Ordering {
    // det(a, b, p) − det(a, b, q) = (b − a) × (p − q): the determinant is affine in its last
    // argument, so the comparison is one cross product.
    match cross_sign(a, b, q, p) {
        Orientation::Ccw => Ordering::Greater,
        Orientation::Cw => Ordering::Less,
        Orientation::Collinear => Ordering::Equal,
    }
}

/// Compares the signed distances of `p` and `q` from the oriented plane through `a, b, c`.
///
/// Compares the orient3d determinants `orient3d-det(a, b, c, p)` and `orient3d-det(a, b, c, q)`
/// (positive on the [`PlaneSide::Below`] side): `Greater` when `p` is farther on the `Below`
/// side than `q`. Equal when `p − q` is parallel to the plane; degenerate `a, b, c` (collinear)
/// make every pair `Equal`. O(1).
///
/// ```
/// use tessera::predicates::cmp_plane_distance;
/// use std::cmp::Ordering;
/// let (a, b, c) = ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
/// // Below the counter-clockwise triangle a, b, c means negative z.
/// assert_eq!(cmp_plane_distance(a, b, c, [0.0, 0.0, -2.0], [9.0, 9.0, -1.0]), Ordering::Greater);
/// assert_eq!(cmp_plane_distance(a, b, c, [0.0, 0.0, 3.0], [9.0, -9.0, 3.0]), Ordering::Equal);
/// ```
#[inline]
pub fn cmp_plane_distance(a: Point3, b: Point3, c: Point3, p: Point3, q: Point3) -> Ordering {
    // orient3d-det(a, b, c, x) = −det[b − a; c − a; x − a] is affine in x, so the difference of
    // the two values is det[b − a; c − a; q − p]: an orient3d-shaped circuit with the same bound.
    let ux = b[0] - a[0];
    let uy = b[1] - a[1];
    let uz = b[2] - a[2];
    let vx = c[0] - a[0];
    let vy = c[1] - a[1];
    let vz = c[2] - a[2];
    let wx = q[0] - p[0];
    let wy = q[1] - p[1];
    let wz = q[2] - p[2];

    let uxvy = ux * vy;
    let vxuy = vx * uy;
    let vxwy = vx * wy;
    let wxvy = wx * vy;
    let wxuy = wx * uy;
    let uxwy = ux * wy;
    let det = wz * (uxvy - vxuy) + uz * (vxwy - wxvy) + vz * (wxuy - uxwy);
    let (uza, vza, wza) = (uz.abs(), vz.abs(), wz.abs());
    let permanent = (uxvy.abs() + vxuy.abs()) * wza
        + (vxwy.abs() + wxvy.abs()) * uza
        + (wxuy.abs() + uxwy.abs()) * vza;
    let bound = O3D_A * permanent + (uza + vza + wza + ABS_FLOOR) * ABS_SCALE;
    if det > bound {
        Ordering::Greater
    } else if det < -bound {
        Ordering::Less
    } else {
        expansion::plane_distance_slow(a, b, c, p, q)
    }
}

/// Compares the rightmost x-coordinate of the circle through `a, b, c` with `m`, exactly.
///
/// `Less` when the whole closed disk lies strictly left of the vertical line `x = m`, `Equal`
/// when the circle touches the line from the left, `Greater` otherwise (it reaches past it).
/// The orientation of `a, b, c` does not matter. Collinear `a, b, c` (no circle: the limit is
/// a half-plane) compare `Greater`. For the leftmost x, mirror: `cmp_circle_max_x` of the
/// points with negated x against `-m`, reversed. O(1).
///
/// The polynomial: with `B = b − a`, `C = c − a`, `M = m − a.x`, `D = 2 (B × C)`,
/// `Nx = C.y |B|² − B.y |C|²`, `Ny = B.x |C|² − C.x |B|²` (the centre is `a + (Nx, Ny) / D`,
/// the squared radius `(Nx² + Ny²) / D²`) and `K = M·D − Nx`, the disk is left of the line
/// when `K` has the sign of `D` and `K² − Nx² − Ny² > 0`.
///
/// ```
/// use tessera::predicates::cmp_circle_max_x;
/// use std::cmp::Ordering;
/// // The circle through (5, 0), (−5, 0), (3, 4) is centred at the origin with radius 5.
/// let (a, b, c) = ([5.0, 0.0], [-5.0, 0.0], [3.0, 4.0]);
/// assert_eq!(cmp_circle_max_x(a, b, c, 5.0), Ordering::Equal);
/// assert_eq!(cmp_circle_max_x(a, b, c, 5.000000000000001), Ordering::Less);
/// assert_eq!(cmp_circle_max_x(c, b, a, 4.999999999999999), Ordering::Greater);
/// ```
#[inline]
pub fn cmp_circle_max_x(a: Point2, b: Point2, c: Point2, m: f64) -> Ordering {
    // Bounds far from overflow and underflow: every product of up to six of these is a normal
    // number, so the plain f64 evaluation has relative error below ~30 units in the last place
    // of its permanent, far under CIRCLE_A.
    const LO: f64 = 1.0 / TWO_100;
    const HI: f64 = TWO_100;
    let bx = b[0] - a[0];
    let by = b[1] - a[1];
    let cx = c[0] - a[0];
    let cy = c[1] - a[1];
    let mx = m - a[0];
    let in_range = |v: f64| v == 0.0 || (LO..=HI).contains(&v.abs());
    if in_range(bx) && in_range(by) && in_range(cx) && in_range(cy) && in_range(mx) {
        let b2 = bx * bx + by * by;
        let c2 = cx * cx + cy * cy;
        let d = 2.0 * (bx * cy - by * cx);
        let nx = cy * b2 - by * c2;
        let ny = bx * c2 - cx * b2;
        let k = mx * d - nx;
        let q = k * k - nx * nx - ny * ny;
        let pd = 2.0 * ((bx * cy).abs() + (by * cx).abs());
        let pnx = cy.abs() * b2 + by.abs() * c2;
        let pny = bx.abs() * c2 + cx.abs() * b2;
        let pk = mx.abs() * pd + pnx;
        let pq = pk * pk + pnx * pnx + pny * pny;
        let (d_sure, k_sure, q_sure) = (
            d.abs() > CCW_A * pd,
            k.abs() > CIRCLE_A * pk,
            q.abs() > CIRCLE_A * pq,
        );
        if d_sure && k_sure && (k > 0.0) != (d > 0.0) {
            // The centre is right of the line.
            return Ordering::Greater;
        }
        if d_sure && k_sure && q_sure {
            return if q > 0.0 {
                Ordering::Less
            } else {
                Ordering::Greater
            };
        }
    }
    exact::cmp_circle_max_x(a, b, c, m)
}

fn sign(v: f64) -> Ordering {
    if v > 0.0 {
        Ordering::Greater
    } else if v < 0.0 {
        Ordering::Less
    } else {
        Ordering::Equal
    }
}

fn coord(p: Point2) -> robust::Coord<f64> {
    robust::Coord { x: p[0], y: p[1] }
}

fn coord3(p: Point3) -> robust::Coord3D<f64> {
    robust::Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    }
}
