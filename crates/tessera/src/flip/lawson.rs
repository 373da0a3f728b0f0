//! Lawson's flip algorithm.

use super::{is_flippable, is_locally_delaunay};
use crate::triangulation::{next, prev, Triangulation, NONE};
use crate::Point2;

/// Lawson's algorithm: flips illegal edges until every edge is locally Delaunay, turning any
/// valid triangulation of `points` into a Delaunay triangulation (the hull and vertex set are
/// unchanged). Returns the number of flips.
///
/// A stack holds the suspect edges (initially all interior edges); after each flip the four
/// outer edges of the quadrilateral become suspect again. Each flip strictly lowers the
/// lifted surface on the paraboloid, so it terminates after at most O(n²) flips (the bound
/// is tight for bad starting triangulations; typical inputs need far fewer). Only strictly
/// illegal edges (exact [`incircle`](crate::predicates::incircle) `Inside`) are flipped, so with
/// cocircular points the result is one of the Delaunay triangulations, whichever the flip
/// order reaches. An illegal edge always bounds a strictly convex quadrilateral; the
/// flippability check is still made so a corrupt input cannot be corrupted further. A
/// triangulation whose indices do not fit `points` is left unchanged (0 flips).
///
/// ```
/// use tessera::triangulation::{Triangulation, NONE};
/// use tessera::flip::lawson;
/// let pts = [[0.0, 0.0], [2.0, -0.5], [4.0, 0.0], [2.0, 0.5]];
/// let mut t = Triangulation::from_parts(
///     4, vec![[0, 1, 2], [0, 2, 3]], vec![NONE, NONE, 3, 2, NONE, NONE], vec![1, 2, 3, 0], vec![]);
/// assert_eq!(lawson(&mut t, &pts), 1);
/// assert!(tessera::validate::validate_delaunay(&pts, &t).is_ok());
/// assert_eq!(lawson(&mut t, &pts), 0);
/// ```
pub fn lawson(tri: &mut Triangulation, points: &[Point2]) -> usize {
    let n = points.len();
    let len = tri.halfedges().len();
    if len != 3 * tri.triangles().len()
        || tri
            .triangles()
            .iter()
            .any(|t| t.iter().any(|&v| v as usize >= n))
        || tri
            .halfedges()
            .iter()
            .any(|&h| h != NONE && h as usize >= len)
    {
        return 0;
    }
    let mut queued = vec![false; len];
    let mut stack: Vec<u32> = Vec::with_capacity(len / 2);
    for (e, &h) in tri.halfedges().iter().enumerate() {
        if h != NONE && (e as u32) < h {
            stack.push(e as u32);
            queued[e] = true;
        }
    }
    let mut flips = 0;
    while let Some(e) = stack.pop() {
        queued[e as usize] = false;
        if is_locally_delaunay(tri, points, e) || !is_flippable(tri, points, e) {
            continue;
        }
        tri.flip_edge(e);
        flips += 1;
        let h = tri.halfedges()[e as usize];
        for x in [next(e), prev(e), next(h), prev(h)] {
            let opp = tri.halfedges()[x as usize];
            if opp == NONE || queued[x as usize] || queued[opp as usize] {
                continue;
            }
            queued[x as usize] = true;
            stack.push(x);
        }
    }
    flips
}
