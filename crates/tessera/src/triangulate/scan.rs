//! The canonical triangulation (the "scan"): sort around the lowest point, fan, repair.

use std::cmp::Ordering;

use super::{collinear_case, finish, prepare};
use crate::order::cmp_yx;
use crate::predicates::{cmp_dist2, orient2d, Orientation};
use crate::{Error, Triangulation};

/// The canonical triangulation of `points`.
///
/// The lowest point p1 (smallest y, then x) is found, the other distinct points are sorted
/// counter-clockwise around it exactly (orient2d; points on one ray from p1 nearest first,
/// cmp_dist2), and the points are added in that order: each new point is joined to every
/// point of the closing edge from the previous point back to p1 (the fan, split at the points
/// already on that ray), then the hull is repaired by popping the chain while the turn is
/// strictly right (a left-turn test per pop, each pop adding one triangle). Points on one ray
/// from p1 never form a triangle with p1: they become a chain of edges along the ray.
///
/// O(n log n) for the sort, Θ(n) for the building. Triangles counter-clockwise; hull
/// counter-clockwise from p1 with every collinear boundary point; duplicates merged into the
/// smallest index; all collinear: no triangles.
///
/// # Errors
/// [`Error::TooFewPoints`] for an empty input, [`Error::NonFinite`] for NaN or infinite
/// coordinates, [`Error::TooManyPoints`] past `u32`.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// // Three points on one ray from the lowest point 0, and one point off it.
/// let pts = [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [3.0, 3.0], [0.0, 3.0]];
/// let t = tessera::triangulate::scan::triangulate(&pts)?;
/// assert_eq!(t.triangles(), &[[0, 1, 4], [1, 2, 4], [2, 3, 4]]);
/// assert_eq!(t.hull(), &[0, 1, 2, 3, 4]);
/// # Ok(())
/// # }
/// ```
pub fn triangulate(points: &[[f64; 2]]) -> Result<Triangulation, Error> {
    let prep = prepare(points)?;
    if let Some(t) = collinear_case(points, &prep) {
        return Ok(t);
    }
    let p1 = prep
        .distinct
        .iter()
        .copied()
        .min_by(|&a, &b| cmp_yx(points[a as usize], points[b as usize]))
        .unwrap_or(0);
    let mut order: Vec<u32> = prep.distinct.iter().copied().filter(|&i| i != p1).collect();
    let o = points[p1 as usize];
    order.sort_unstable_by(|&a, &b| angular(o, points[a as usize], points[b as usize]));
    let mut triangles = Vec::with_capacity(2 * order.len());
    scan_core(points, p1, &order, &mut triangles);
    Ok(finish(points, prep, triangles))
}

/// Counter-clockwise order around `o` of points in the half-open upper half-plane of `o`
/// (angles in [0, π)), nearer first on one ray. A total order there, since no two such
/// directions are more than a half turn apart.
pub(crate) fn angular(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> Ordering {
    match orient2d(o, a, b) {
        Orientation::Ccw => Ordering::Less,
        Orientation::Cw => Ordering::Greater,
        Orientation::Collinear => cmp_dist2(o, a, o, b),
    }
}

/// The scan proper: `order` holds every other point sorted by [`angular`] around `p1`, and
/// not all of them are on one ray. Pushes the counter-clockwise triangles.
pub(crate) fn scan_core(points: &[[f64; 2]], p1: u32, order: &[u32], tris: &mut Vec<[u32; 3]>) {
    let p = |i: u32| points[i as usize];
    // The convex chain from p1 to the newest point (collinear points kept: they are vertices).
    let mut stack: Vec<u32> = Vec::with_capacity(order.len() + 1);
    stack.push(p1);
    // The points strictly inside the closing hull edge top → p1, from p1 outwards: they all
    // lie on the ray of the newest point.
    let mut ray: Vec<u32> = Vec::new();
    for &q in order {
        let top = stack[stack.len() - 1];
        if top == p1 || orient2d(p(p1), p(top), p(q)) == Orientation::Collinear {
            // Same ray as the previous point: the segment top-q extends the ray and the
            // closing edge is not visible (no degenerate triangle with p1).
            if top != p1 {
                ray.push(top);
            }
        } else {
            // q is strictly left of the ray: it sees the whole closing edge, split at the
            // points on it.
            let mut prev = p1;
            for &r in ray.iter().chain(std::iter::once(&top)) {
                tris.push([prev, r, q]);
                prev = r;
            }
            ray.clear();
        }
        // Hull repair: every chain edge strictly visible from q gets a triangle.
        while stack.len() >= 2 {
            let s1 = stack[stack.len() - 1];
            let s2 = stack[stack.len() - 2];
            if orient2d(p(s2), p(s1), p(q)) == Orientation::Cw {
                tris.push([s1, s2, q]);
                stack.pop();
            } else {
                break;
            }
        }
        stack.push(q);
    }
}
