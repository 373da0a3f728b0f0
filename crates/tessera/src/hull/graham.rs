//! Graham scan: sort the points counter-clockwise around the lowest point with exact
//! orientation tests (no angles are computed), then one stack pass.

use super::common;
use crate::order::{cmp_yx, same2};
use crate::predicates::{orient2d, Orientation};
use crate::{Error, Point2};
use std::cmp::Ordering;

/// The convex hull by Graham's scan, in the normal form of
/// [`convex_hull`](super::convex_hull).
///
/// Every other point lies in the half-open upper half-plane of the lowest point `o`, so
/// "`a` before `b`" is exactly `orient2d(o, a, b) == Ccw`, and on a common ray from `o` the
/// nearer point is the one smaller in `(y, x)`: the sort key is exact and total. Collinear
/// boundary points (`keep_collinear`) are added by the shared O(n log h) boundary pass.
///
/// O(n log n) time. Predicates: `orient2d`.
///
/// # Errors
/// [`Error::TooFewPoints`] when empty, [`Error::NonFinite`], [`Error::TooManyPoints`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// let pts = [[1.0, 1.0], [0.0, 0.0], [2.0, 0.0], [1.0, 0.0], [1.0, 2.0]];
/// assert_eq!(tessera::hull::graham::hull(&pts, false)?, vec![1, 2, 4]);
/// # Ok(())
/// # }
/// ```
pub fn hull(points: &[Point2], keep_collinear: bool) -> Result<Vec<u32>, Error> {
    common::check(points)?;
    let p0 = common::lowest(points);
    let o = points[p0 as usize];
    let pt = |i: u32| points[i as usize];
    let mut idx: Vec<u32> = (0..points.len() as u32)
        .filter(|&i| !same2(pt(i), o))
        .collect();
    idx.sort_unstable_by(|&i, &j| {
        let (a, b) = (pt(i), pt(j));
        match orient2d(o, a, b) {
            Orientation::Ccw => Ordering::Less,
            Orientation::Cw => Ordering::Greater,
            Orientation::Collinear => cmp_yx(a, b),
        }
        .then(i.cmp(&j))
    });
    idx.dedup_by(|a, b| same2(pt(*a), pt(*b)));
    let mut stack: Vec<u32> = Vec::with_capacity(64);
    stack.push(p0);
    for &i in &idx {
        while stack.len() >= 2
            && orient2d(
                pt(stack[stack.len() - 2]),
                pt(stack[stack.len() - 1]),
                pt(i),
            ) != Orientation::Ccw
        {
            stack.pop();
        }
        stack.push(i);
    }
    Ok(common::finish(points, stack, keep_collinear))
}
