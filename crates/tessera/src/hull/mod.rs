//! 2D convex hulls: every classic algorithm, all returning exactly the same answer, plus
//! hull-based [`measures`].
//!
//! ## The normal form every algorithm returns
//!
//! * Indices into the input, counter-clockwise, starting at the lowest point (smallest y,
//!   then smallest x).
//! * Only strict vertices: no point in the interior of a hull edge, unless
//!   [`HullOptions::keep_collinear`]; then those points appear in order along their edge.
//! * Exact duplicates (`-0.0 == 0.0`) are reported once, by their smallest index.
//! * All points collinear: the two extreme points, lowest first; with `keep_collinear`, all
//!   distinct points of the segment in order from the lowest one outwards.
//! * One distinct point: that point (smallest index). Empty input: [`Error::TooFewPoints`].
//!
//! Every decision is an exact predicate ([`crate::predicates`]), so the answers agree on
//! every input: grids, duplicates, collinear and cocircular sets, 1e-300 or 1e300 scales.
//!
//! ## The algorithms, one file each
//!
//! | [`Algorithm`] | function | time |
//! |---|---|---|
//! | `GiftWrap` | [`gift_wrap::hull`] | O(nh) |
//! | `Graham` | [`graham::hull`] | O(n log n) |
//! | `Monotone` | [`monotone::hull`] | O(n log n) |
//! | `DivideConquer` | [`divide_conquer::hull`] | O(n log n) |
//! | `Quickhull` | [`quickhull::hull`] | O(n log n) expected |
//! | `Chan` | [`chan::hull`] | O(n log h) |
//! | `AklToussaint` | [`akl_toussaint::hull`] | O(n) filter + survivors |
//! | `Melkman` | [`melkman::hull`], [`melkman::polyline_hull`] | O(n) on a simple polyline |
//! | `Auto` | [`convex_hull`] | one pass + survivors for large inputs |
//!
//! `Auto` sorts small inputs (monotone chain); for 2^15 points or more it takes the hull of a
//! strided sample as an Akl–Toussaint inner polygon, discards everything strictly inside it
//! in a single pass (most points by a few comparisons against inscribed rectangles, the
//! rest by exact `orient2d`), and runs monotone chain on the survivors. When most of the
//! sample is on its own hull (points on a circle) it sorts everything directly instead.
//!
//! ## Sorting by hull
//!
//! The classic reduction showing that a hull costs Ω(n log n) comparisons: lift each number x
//! to the parabola (x, x²). Every lifted point is a hull vertex, and for positive numbers the
//! lowest one is the smallest, so the counter-clockwise hull order is the sorted order:
//!
//! ```
//! # fn main() -> Result<(), tessera::Error> {
//! use tessera::hull::{convex_hull, Algorithm};
//! let xs = [5.0, 1.0, 4.0, 2.0, 3.0];
//! let lifted: Vec<[f64; 2]> = xs.iter().map(|&x| [x, x * x]).collect();
//! let order = convex_hull(&lifted, Algorithm::Graham)?;
//! let sorted: Vec<f64> = order.iter().map(|&i| xs[i as usize]).collect();
//! assert_eq!(sorted, [1.0, 2.0, 3.0, 4.0, 5.0]);
//! # Ok(())
//! # }
//! ```

use crate::{Error, Point2};

pub mod akl_toussaint;
pub mod chan;
pub(crate) mod common;
pub mod divide_conquer;
pub mod gift_wrap;
pub mod graham;
pub mod measures;
pub mod melkman;
pub mod monotone;
pub mod quickhull;

/// Which 2D convex hull algorithm to run. Every algorithm returns exactly the same hull.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::hull::{convex_hull, Algorithm};
/// let pts = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [0.2, 0.2], [0.0, 0.0]];
/// for alg in [Algorithm::GiftWrap, Algorithm::Chan, Algorithm::Melkman, Algorithm::Auto] {
///     assert_eq!(convex_hull(&pts, alg)?, vec![0, 1, 2]);
/// }
/// # Ok(())
/// # }
/// ```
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

/// Options for [`convex_hull_with`]. The default is `Auto` without collinear points.
///
/// ```
/// use tessera::hull::{Algorithm, HullOptions};
/// let o = HullOptions { keep_collinear: true, ..HullOptions::default() };
/// assert_eq!(o.algorithm, Algorithm::Auto);
/// ```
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
    let kc = options.keep_collinear;
    match options.algorithm {
        Algorithm::GiftWrap => gift_wrap::hull(points, kc),
        Algorithm::Graham => graham::hull(points, kc),
        Algorithm::Monotone => monotone::hull(points, kc),
        Algorithm::DivideConquer => divide_conquer::hull(points, kc),
        Algorithm::Quickhull => quickhull::hull(points, kc),
        Algorithm::Chan => chan::hull(points, kc),
        Algorithm::AklToussaint => akl_toussaint::hull(points, kc),
        Algorithm::Melkman => melkman::hull(points, kc),
        Algorithm::Auto => akl_toussaint::auto(points, kc),
    }
}
