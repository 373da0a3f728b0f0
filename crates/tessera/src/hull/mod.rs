//! 2D convex hulls: every classic algorithm, all returning the same answer.
//!
//! PRELIMINARY API SKELETON (issue 2): the algorithms are being written one file each.

use crate::predicates::{orient2d, Orientation};
use crate::{input, Error, Point2};

/// Which 2D convex hull algorithm to run. Every algorithm returns exactly the same hull.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Algorithm {
    /// Jarvis's gift wrapping, O(nh).
    GiftWrap,
    /// Graham scan around the lowest point, O(n log n).
    Graham,
    /// Andrew's monotone chain, O(n log n).
    Monotone,
    /// Divide and conquer with tangent merging, O(n log n).
    DivideConquer,
    /// Quickhull, O(n log n) expected.
    Quickhull,
    /// Chan's output-sensitive algorithm, O(n log h).
    Chan,
    /// Akl–Toussaint throw-away filter followed by monotone chain.
    AklToussaint,
    /// Melkman's O(n) hull of a simple polyline (here: of the x-sorted points).
    Melkman,
    /// The fastest for the input.
    #[default]
    Auto,
}

/// Options for [`convex_hull_with`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct HullOptions {
    /// The algorithm.
    pub algorithm: Algorithm,
    /// Keep points that lie in the interior of hull edges.
    pub keep_collinear: bool,
}

/// The convex hull of `points`: indices counter-clockwise, starting at the lowest point
/// (smallest y, then smallest x), without points in the interior of hull edges. Among exact
/// duplicates the smallest index is reported. All collinear: the two extreme points, lowest
/// first; one distinct point: that point.
///
/// # Errors
/// [`Error::TooFewPoints`] for an empty input, [`Error::NonFinite`] for NaN or infinite
/// coordinates, [`Error::TooManyPoints`] past `u32`.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::hull::{convex_hull, Algorithm};
/// let pts = [[1.0, 1.0], [0.0, 0.0], [2.0, 0.0], [1.0, 0.0], [1.0, 2.0]];
/// assert_eq!(convex_hull(&pts, Algorithm::Graham)?, vec![1, 2, 4]);
/// # Ok(())
/// # }
/// ```
pub fn convex_hull(points: &[Point2], algorithm: Algorithm) -> Result<Vec<u32>, Error> {
    convex_hull_with(
        points,
        HullOptions {
            algorithm,
            keep_collinear: false,
        },
    )
}

/// [`convex_hull`] with options (keeping collinear boundary points).
///
/// # Errors
/// As [`convex_hull`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::hull::{convex_hull_with, Algorithm, HullOptions};
/// let pts = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [1.0, 1.0]];
/// let opts = HullOptions { algorithm: Algorithm::Auto, keep_collinear: true };
/// assert_eq!(convex_hull_with(&pts, opts)?, vec![0, 1, 2, 3]);
/// # Ok(())
/// # }
/// ```
pub fn convex_hull_with(points: &[Point2], options: HullOptions) -> Result<Vec<u32>, Error> {
    input::check_points(points)?;
    if points.is_empty() {
        return Err(Error::TooFewPoints {
            needed: 1,
            found: 0,
        });
    }
    Ok(monotone(points, options.keep_collinear))
}

fn monotone(points: &[Point2], keep_collinear: bool) -> Vec<u32> {
    let mut idx: Vec<u32> = (0..points.len() as u32).collect();
    // Sort by (y, x, index) so that the chain starts at the lowest point.
    idx.sort_unstable_by(|&i, &j| {
        let (p, q) = (points[i as usize], points[j as usize]);
        p[1].total_cmp(&q[1])
            .then(p[0].total_cmp(&q[0]))
            .then(i.cmp(&j))
    });
    idx.dedup_by(|a, b| points[*a as usize] == points[*b as usize]);
    if idx.len() < 3 {
        return idx;
    }
    let turn_ok =
        |o: Orientation| o == Orientation::Ccw || (keep_collinear && o == Orientation::Collinear);
    let mut lower: Vec<u32> = Vec::new();
    for &i in &idx {
        while lower.len() >= 2
            && !turn_ok(orient2d(
                points[lower[lower.len() - 2] as usize],
                points[lower[lower.len() - 1] as usize],
                points[i as usize],
            ))
        {
            lower.pop();
        }
        lower.push(i);
    }
    let mut upper: Vec<u32> = Vec::new();
    for &i in idx.iter().rev() {
        while upper.len() >= 2
            && !turn_ok(orient2d(
                points[upper[upper.len() - 2] as usize],
                points[upper[upper.len() - 1] as usize],
                points[i as usize],
            ))
        {
            upper.pop();
        }
        upper.push(i);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}
