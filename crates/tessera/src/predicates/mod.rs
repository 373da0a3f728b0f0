//! The only door to geometry: exact signs of the geometric determinants.
//!
//! Every function here is exact for every finite `f64` input (PRELIMINARY: the extreme-range
//! fallback is being written; see issue 2).
//!
//! Sign conventions (Shewchuk's):
//! * [`orient2d`]`(a, b, c)` is [`Orientation::Ccw`] when a, b, c turn left (counter-clockwise).
//! * [`incircle`]`(a, b, c, d)` is [`CircleSide::Inside`] when d is inside the circle through
//!   a, b, c given counter-clockwise (the roles swap when a, b, c are clockwise).
//! * [`orient3d`]`(a, b, c, d)` is [`PlaneSide::Below`] when d lies on the side of the plane
//!   through a, b, c from which a, b, c appear clockwise ("below" when a, b, c are
//!   counter-clockwise seen from above).
//! * [`insphere`]`(a, b, c, d, e)` is [`SphereSide::Inside`] when e is inside the sphere through
//!   a, b, c, d, provided `orient3d(a, b, c, d)` is `Below`.

use crate::point::{Point2, Point3};

/// Orientation of three 2D points.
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
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SphereSide {
    /// Strictly inside (positive determinant).
    Inside,
    /// Strictly outside (negative determinant).
    Outside,
    /// On the sphere (zero determinant).
    On,
}

/// The exact orientation of `a, b, c`: the sign of `(b − a) × (c − a)`.
///
/// ```
/// use tessera::predicates::{orient2d, Orientation};
/// assert_eq!(orient2d([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]), Orientation::Ccw);
/// assert_eq!(orient2d([0.0, 0.0], [1.0, 1.0], [3.0, 3.0]), Orientation::Collinear);
/// ```
#[inline]
pub fn orient2d(a: Point2, b: Point2, c: Point2) -> Orientation {
    let d = robust::orient2d(
        robust::Coord { x: a[0], y: a[1] },
        robust::Coord { x: b[0], y: b[1] },
        robust::Coord { x: c[0], y: c[1] },
    );
    if d > 0.0 {
        Orientation::Ccw
    } else if d < 0.0 {
        Orientation::Cw
    } else {
        Orientation::Collinear
    }
}

/// The exact position of `d` relative to the circle through `a, b, c`.
///
/// ```
/// use tessera::predicates::{incircle, CircleSide};
/// let (a, b, c) = ([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]);
/// assert_eq!(incircle(a, b, c, [0.5, 0.5]), CircleSide::Inside);
/// assert_eq!(incircle(a, b, c, [1.0, 1.0]), CircleSide::On);
/// ```
#[inline]
pub fn incircle(a: Point2, b: Point2, c: Point2, d: Point2) -> CircleSide {
    let v = robust::incircle(
        robust::Coord { x: a[0], y: a[1] },
        robust::Coord { x: b[0], y: b[1] },
        robust::Coord { x: c[0], y: c[1] },
        robust::Coord { x: d[0], y: d[1] },
    );
    if v > 0.0 {
        CircleSide::Inside
    } else if v < 0.0 {
        CircleSide::Outside
    } else {
        CircleSide::On
    }
}

/// The exact side of `d` relative to the oriented plane through `a, b, c`.
///
/// ```
/// use tessera::predicates::{orient3d, PlaneSide};
/// let (a, b, c) = ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
/// assert_eq!(orient3d(a, b, c, [0.0, 0.0, -1.0]), PlaneSide::Below);
/// assert_eq!(orient3d(a, b, c, [0.0, 0.0, 1.0]), PlaneSide::Above);
/// ```
#[inline]
pub fn orient3d(a: Point3, b: Point3, c: Point3, d: Point3) -> PlaneSide {
    let c3 = |p: Point3| robust::Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    };
    let v = robust::orient3d(c3(a), c3(b), c3(c), c3(d));
    if v > 0.0 {
        PlaneSide::Below
    } else if v < 0.0 {
        PlaneSide::Above
    } else {
        PlaneSide::On
    }
}

/// The exact position of `e` relative to the sphere through `a, b, c, d`.
///
/// ```
/// use tessera::predicates::{insphere, SphereSide};
/// let (a, b, c, d) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0]);
/// assert_eq!(insphere(a, b, c, d, [0.0, 0.0, 0.0]), SphereSide::Inside);
/// ```
#[inline]
pub fn insphere(a: Point3, b: Point3, c: Point3, d: Point3, e: Point3) -> SphereSide {
    let c3 = |p: Point3| robust::Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    };
    let v = robust::insphere(c3(a), c3(b), c3(c), c3(d), c3(e));
    if v > 0.0 {
        SphereSide::Inside
    } else if v < 0.0 {
        SphereSide::Outside
    } else {
        SphereSide::On
    }
}
