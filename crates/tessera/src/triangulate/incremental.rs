//! Incremental construction in x order: each new point is joined to every visible hull vertex.

use super::{collinear_case, finish, prepare};
use crate::order::cmp_xy;
use crate::predicates::{orient2d, Orientation};
use crate::{Error, Triangulation};

/// The incremental (x-sorted) triangulation of `points`.
///
/// The distinct points are sorted by (x, y); each new point is outside the hull of the
/// previous ones (it is lexicographically largest), and the hull edges it sees strictly
/// (orient2d clockwise) form one chain through the previous point: one triangle per visible
/// edge, found by walking the hull both ways from the previous point. Edges the new point
/// only grazes (collinear) stay on the hull, so collinear hull points remain boundary
/// vertices. The first points on one line form a chain that the first point off the line
/// sees completely.
///
/// O(n log n) for the sort, amortised O(n) for the building (each visible edge leaves the
/// hull). Triangles counter-clockwise; hull counter-clockwise from the lowest point with every
/// collinear boundary point; duplicates merged into the smallest index; all collinear: no
/// triangles.
///
/// # Errors
/// [`Error::TooFewPoints`] for an empty input, [`Error::NonFinite`] for NaN or infinite
/// coordinates, [`Error::TooManyPoints`] past `u32`.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// // Point 2 lies on the hull edge from 3 to 1: it stays a boundary vertex.
/// let pts = [[0.0, 0.0], [0.0, 2.0], [1.0, 1.0], [2.0, 0.0]];
/// let t = tessera::triangulate::incremental::triangulate(&pts)?;
/// assert_eq!(t.triangles().len(), 2);
/// assert_eq!(t.hull(), &[0, 3, 2, 1]);
/// # Ok(())
/// # }
/// ```
pub fn triangulate(points: &[[f64; 2]]) -> Result<Triangulation, Error> {
    let prep = prepare(points)?;
    if let Some(t) = collinear_case(points, &prep) {
        return Ok(t);
    }
    let p = |i: u32| points[i as usize];
    let mut s = prep.distinct.clone();
    s.sort_unstable_by(|&a, &b| cmp_xy(p(a), p(b)));
    // The first point off the line of s[0], s[1] (exists: the points are not all collinear).
    let Some(j) =
        (2..s.len()).find(|&j| orient2d(p(s[0]), p(s[1]), p(s[j])) != Orientation::Collinear)
    else {
        return Ok(finish(points, prep, Vec::new()));
    };
    let n = points.len();
    let mut hnext = vec![0u32; n];
    let mut hprev = vec![0u32; n];
    let mut tris: Vec<[u32; 3]> = Vec::with_capacity(2 * s.len());
    let q = s[j];
    // The chain s[0..j] is sorted along its line; q sees every segment of it.
    let left = orient2d(p(s[0]), p(s[j - 1]), p(q)) == Orientation::Ccw;
    for w in s[..j].windows(2) {
        let (a, b) = (w[0], w[1]);
        if left {
            tris.push([a, b, q]);
            hnext[a as usize] = b;
            hprev[b as usize] = a;
        } else {
            tris.push([b, a, q]);
            hnext[b as usize] = a;
            hprev[a as usize] = b;
        }
    }
    let (first, last) = (s[0], s[j - 1]);
    let link = |hnext: &mut Vec<u32>, hprev: &mut Vec<u32>, a: u32, b: u32| {
        hnext[a as usize] = b;
        hprev[b as usize] = a;
    };
    if left {
        link(&mut hnext, &mut hprev, last, q);
        link(&mut hnext, &mut hprev, q, first);
    } else {
        link(&mut hnext, &mut hprev, first, q);
        link(&mut hnext, &mut hprev, q, last);
    }
    let mut prev = q;
    for &r in &s[j + 1..] {
        // `prev` is the lexicographically largest point so far, hence a hull vertex, and at
        // least one of its two hull edges is strictly visible from r.
        let mut v = prev;
        loop {
            let nv = hnext[v as usize];
            if orient2d(p(v), p(nv), p(r)) != Orientation::Cw {
                break;
            }
            tris.push([nv, v, r]);
            v = nv;
        }
        let mut u = prev;
        loop {
            let pu = hprev[u as usize];
            if pu == v || orient2d(p(pu), p(u), p(r)) != Orientation::Cw {
                break;
            }
            tris.push([u, pu, r]);
            u = pu;
        }
        link(&mut hnext, &mut hprev, u, r);
        link(&mut hnext, &mut hprev, r, v);
        prev = r;
    }
    Ok(finish(points, prep, tris))
}
