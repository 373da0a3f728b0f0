//! Andrew's monotone chain: sort by `(x, y)`, then build the lower and the upper chain with a
//! stack, popping every non-left turn. O(n log n) for the sort, O(n) for the chains.

use super::common;
use crate::{Error, Point2};

/// The convex hull by Andrew's monotone chain, in the normal form of
/// [`convex_hull`](super::convex_hull) (CCW from the lowest point, smallest index among
/// duplicates). With `keep_collinear` the points inside hull edges are kept natively by
/// popping only right turns; a collinear set then comes back as all its distinct points in
/// order from the lowest one.
///
/// O(n log n) time, O(n) extra space. Predicates: `orient2d`.
///
/// # Errors
/// [`Error::TooFewPoints`] when empty, [`Error::NonFinite`], [`Error::TooManyPoints`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// let pts = [[0.0, 0.0], [2.0, 2.0], [1.0, 0.0], [2.0, 0.0], [1.0, 1.0], [0.0, 0.0]];
/// assert_eq!(tessera::hull::monotone::hull(&pts, false)?, vec![0, 3, 1]);
/// assert_eq!(tessera::hull::monotone::hull(&pts, true)?, vec![0, 2, 3, 1, 4]);
/// # Ok(())
/// # }
/// ```
pub fn hull(points: &[Point2], keep_collinear: bool) -> Result<Vec<u32>, Error> {
    common::check(points)?;
    let mut idx: Vec<u32> = (0..points.len() as u32).collect();
    common::sort_dedup_xy(points, &mut idx);
    // The chains run over the sorted points copied together (sequential memory access).
    let sorted: Vec<Point2> = idx.iter().map(|&i| points[i as usize]).collect();
    let order: Vec<u32> = (0..sorted.len() as u32).collect();
    let h = common::monotone_chain(&sorted, &order, keep_collinear);
    Ok(h.iter().map(|&k| idx[k as usize]).collect())
}
