//! Edge flips, the local Delaunay test, legalization and Lawson's algorithm.
//!
//! An interior edge `a–b` with triangles `a b c` and `b a d` is *flippable* when the
//! quadrilateral `a d b c` is strictly convex; flipping replaces `a–b` by `c–d`
//! ([`Triangulation::flip_edge`] has the picture). The edge is *locally Delaunay* (legal) when
//! `d` is not strictly inside the circumcircle of `a b c`; hull edges are always legal. All
//! decisions are exact ([`orient2d`], [`incircle`]).
//!
//! Every function takes the half-edge id `e` of the edge (either of its two half-edges).
//! Ids out of range, or a triangulation whose vertex indices do not fit `points`, are
//! treated as "nothing to do" (not flippable, legal) rather than a panic.

mod lawson;

pub use lawson::lawson;

use crate::predicates::{incircle, orient2d, CircleSide, Orientation};
use crate::triangulation::{next, prev, Triangulation, NONE};
use crate::{Error, Point2};

/// The quadrilateral of interior edge `e`: `[a, b, c, d]` as points, where `e` runs `a→b`
/// in triangle `a b c` and its opposite runs `b→a` in triangle `b a d`.
fn quad(tri: &Triangulation, points: &[Point2], e: u32) -> Option<[Point2; 4]> {
    let h = *tri.halfedges().get(e as usize)?;
    if h == NONE {
        return None;
    }
    let p = |x: u32| -> Option<Point2> { points.get(tri.origin(x)? as usize).copied() };
    Some([p(e)?, p(next(e))?, p(prev(e))?, p(prev(h))?])
}

/// Whether the interior edge of half-edge `e` can be flipped: the quadrilateral formed by its
/// two triangles is strictly convex (the new diagonal gives two counter-clockwise,
/// non-degenerate triangles). `false` for hull edges, ids out of range, and quadrilaterals
/// with a reflex or straight (180°) corner. Exact, O(1).
///
/// ```
/// use tessera::triangulation::{Triangulation, NONE};
/// use tessera::flip::is_flippable;
/// let pts = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
/// let t = Triangulation::from_parts(
///     4, vec![[0, 1, 2], [0, 2, 3]], vec![NONE, NONE, 3, 2, NONE, NONE], vec![0, 1, 2, 3], vec![]);
/// assert!(is_flippable(&t, &pts, 2)); // the diagonal of a square
/// assert!(!is_flippable(&t, &pts, 0)); // a hull edge
/// ```
pub fn is_flippable(tri: &Triangulation, points: &[Point2], e: u32) -> bool {
    match quad(tri, points, e) {
        Some([a, b, c, d]) => {
            orient2d(c, d, b) == Orientation::Ccw && orient2d(d, c, a) == Orientation::Ccw
        }
        None => false,
    }
}

/// Flips the edge of half-edge `e` after checking it is flippable ([`is_flippable`]).
/// Afterwards `e` is the new diagonal (see [`Triangulation::flip_edge`]); a valid
/// triangulation stays valid. O(1).
///
/// # Errors
/// [`Error::InvalidArgument`] when `e` is out of range, a hull edge, or its quadrilateral is
/// not strictly convex; the triangulation is then unchanged.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::triangulation::{Triangulation, NONE};
/// use tessera::flip::flip;
/// let pts = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
/// let mut t = Triangulation::from_parts(
///     4, vec![[0, 1, 2], [0, 2, 3]], vec![NONE, NONE, 3, 2, NONE, NONE], vec![0, 1, 2, 3], vec![]);
/// flip(&mut t, &pts, 2)?;
/// assert!(t.validate(&pts).is_ok());
/// assert!(flip(&mut t, &pts, 0).is_err());
/// # Ok(())
/// # }
/// ```
pub fn flip(tri: &mut Triangulation, points: &[Point2], e: u32) -> Result<(), Error> {
    if (e as usize) >= tri.halfedges().len() {
        return Err(Error::InvalidArgument {
            what: format!("half-edge {e} does not exist"),
        });
    }
    if tri.halfedges()[e as usize] == NONE {
        return Err(Error::InvalidArgument {
            what: format!("half-edge {e} is a hull edge and cannot be flipped"),
        });
    }
    if !is_flippable(tri, points, e) {
        return Err(Error::InvalidArgument {
            what: format!("the quadrilateral of half-edge {e} is not strictly convex"),
        });
    }
    tri.flip_edge(e);
    Ok(())
}

/// Whether the edge of half-edge `e` is locally Delaunay: hull edges always are; an interior
/// edge `a–b` with triangles `a b c` and `b a d` is when `d` is not strictly inside the
/// circle through `a, b, c` (cocircular counts as legal). Exact, O(1).
///
/// ```
/// use tessera::triangulation::{Triangulation, NONE};
/// use tessera::flip::is_locally_delaunay;
/// // A flat rhombus with the long diagonal: illegal.
/// let pts = [[0.0, 0.0], [2.0, -0.5], [4.0, 0.0], [2.0, 0.5]];
/// let t = Triangulation::from_parts(
///     4, vec![[0, 1, 2], [0, 2, 3]], vec![NONE, NONE, 3, 2, NONE, NONE], vec![1, 2, 3, 0], vec![]);
/// assert!(!is_locally_delaunay(&t, &pts, 2));
/// assert!(is_locally_delaunay(&t, &pts, 0));
/// ```
pub fn is_locally_delaunay(tri: &Triangulation, points: &[Point2], e: u32) -> bool {
    match quad(tri, points, e) {
        Some([a, b, c, d]) => incircle(a, b, c, d) != CircleSide::Inside,
        None => true,
    }
}

/// Recursive legalization after inserting a point, as in the lecture's `LegalizeEdge`:
/// `e` is a half-edge whose triangle's third vertex `p` (the one not on `e`) is the new
/// point. If the edge is illegal it is flipped, and the two edges of the new triangles that
/// are opposite `p` are legalized in turn (an explicit stack, so no recursion depth limit).
/// Returns the number of flips. An illegal edge always has a strictly convex quadrilateral,
/// so every flip is valid; the check is repeated anyway so misuse cannot corrupt the
/// triangulation. Expected O(1) flips per insertion in a randomized incremental
/// construction, O(n) worst case.
///
/// ```
/// use tessera::triangulation::{Triangulation, NONE};
/// use tessera::flip::legalize;
/// // Point 3 was just inserted beside edge 0→2 of triangle 0 2 3 (third vertex 3).
/// let pts = [[0.0, 0.0], [2.0, -0.5], [4.0, 0.0], [2.0, 0.5]];
/// let mut t = Triangulation::from_parts(
///     4, vec![[0, 1, 2], [0, 2, 3]], vec![NONE, NONE, 3, 2, NONE, NONE], vec![1, 2, 3, 0], vec![]);
/// assert_eq!(legalize(&mut t, &pts, 3), 1);
/// assert!(tessera::validate::validate_delaunay(&pts, &t).is_ok());
/// ```
pub fn legalize(tri: &mut Triangulation, points: &[Point2], e: u32) -> usize {
    let mut flips = 0;
    let mut stack = vec![e];
    while let Some(e) = stack.pop() {
        if is_locally_delaunay(tri, points, e) || !is_flippable(tri, points, e) {
            continue;
        }
        tri.flip_edge(e);
        flips += 1;
        // After the flip, with p = the old third vertex of e: next(e) (d→b) and prev of the
        // opposite (a→d) are the edges opposite p.
        let h = tri.halfedges()[e as usize];
        stack.push(next(e));
        stack.push(prev(h));
    }
    flips
}
