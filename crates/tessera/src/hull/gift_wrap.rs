//! Jarvis's gift wrapping: from the lowest point, repeatedly take the point that makes every
//! other point lie to the left. O(nh).

use super::common;
use crate::order::same2;
use crate::predicates::cmp_dist2;
use crate::predicates::{orient2d, Orientation};
use crate::{Error, Point2};
use std::cmp::Ordering;

/// The convex hull by gift wrapping (Jarvis march), in the normal form of
/// [`convex_hull`](super::convex_hull).
///
/// Each step scans all points for the most clockwise one seen from the current vertex; ties
/// on a line are broken towards the farthest point (exact `cmp_dist2`), and among exact
/// duplicates towards the smallest index, so only strict vertices are visited. Collinear
/// boundary points (`keep_collinear`) come from the shared O(n log h) boundary pass.
///
/// O(nh) time for h hull vertices: quick for few hull vertices, quadratic on points on a
/// circle. Predicates: `orient2d`, `cmp_dist2`.
///
/// # Errors
/// [`Error::TooFewPoints`] when empty, [`Error::NonFinite`], [`Error::TooManyPoints`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// let pts = [[1.0, 1.0], [0.0, 0.0], [2.0, 0.0], [1.0, 0.0], [1.0, 2.0], [0.0, 0.0]];
/// assert_eq!(tessera::hull::gift_wrap::hull(&pts, false)?, vec![1, 2, 4]);
/// assert_eq!(tessera::hull::gift_wrap::hull(&pts, true)?, vec![1, 3, 2, 4]);
/// # Ok(())
/// # }
/// ```
pub fn hull(points: &[Point2], keep_collinear: bool) -> Result<Vec<u32>, Error> {
    common::check(points)?;
    let start = common::lowest(points);
    let pt = |i: u32| points[i as usize];
    let mut hull = vec![start];
    let mut cur = start;
    // A strict hull has at most n vertices: the bound only guards the loop.
    while hull.len() <= points.len() {
        let c = pt(cur);
        let mut best: Option<u32> = None;
        for (i, &p) in points.iter().enumerate() {
            if same2(p, c) {
                continue;
            }
            let i = i as u32;
            let Some(b) = best else {
                best = Some(i);
                continue;
            };
            let q = pt(b);
            let replace = match orient2d(c, q, p) {
                Orientation::Cw => true,
                Orientation::Ccw => false,
                // Same ray (the current vertex is strict, so never opposite rays).
                Orientation::Collinear => match cmp_dist2(c, p, c, q) {
                    Ordering::Greater => true,
                    Ordering::Less => false,
                    Ordering::Equal => i < b,
                },
            };
            if replace {
                best = Some(i);
            }
        }
        match best {
            Some(next) if !same2(pt(next), pt(start)) => {
                hull.push(next);
                cur = next;
            }
            _ => break,
        }
    }
    Ok(common::finish(points, hull, keep_collinear))
}
