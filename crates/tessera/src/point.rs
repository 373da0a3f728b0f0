//! Point types and small vector constructions (inexact: used only for measures and pictures,
//! never for combinatorial decisions).

/// A 2D point `[x, y]`.
///
/// ```
/// let p: tessera::Point2 = [1.0, 2.0];
/// assert_eq!(p[1], 2.0);
/// ```
pub type Point2 = [f64; 2];
/// A 3D point `[x, y, z]`.
///
/// ```
/// let p: tessera::Point3 = [1.0, 2.0, 3.0];
/// assert_eq!(p[2], 3.0);
/// ```
pub type Point3 = [f64; 3];

/// Axis-aligned bounding box `[[xmin, ymin], [xmax, ymax]]` of 2D points, `None` when empty.
///
/// ```
/// let b = tessera::point::bbox2(&[[1.0, 5.0], [-2.0, 3.0]]).unwrap();
/// assert_eq!(b, [[-2.0, 3.0], [1.0, 5.0]]);
/// ```
pub fn bbox2(points: &[Point2]) -> Option<[Point2; 2]> {
    let first = *points.first()?;
    let mut lo = first;
    let mut hi = first;
    for p in points {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    Some([lo, hi])
}

/// Axis-aligned bounding box of 3D points, `None` when empty.
///
/// ```
/// let b = tessera::point::bbox3(&[[1.0, 5.0, 0.0], [-2.0, 3.0, 1.0]]).unwrap();
/// assert_eq!(b, [[-2.0, 3.0, 0.0], [1.0, 5.0, 1.0]]);
/// ```
pub fn bbox3(points: &[Point3]) -> Option<[Point3; 2]> {
    let first = *points.first()?;
    let mut lo = first;
    let mut hi = first;
    for p in points {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    Some([lo, hi])
}

/// Euclidean distance between two 2D points (a construction: rounded).
///
/// ```
/// assert_eq!(tessera::point::dist2([0.0, 0.0], [3.0, 4.0]), 5.0);
/// ```
pub fn dist2(a: Point2, b: Point2) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}
