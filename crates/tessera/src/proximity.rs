//! Proximity graphs from the Delaunay triangulation: [`gabriel`].

use crate::predicates::dot_sign;
use crate::triangulation::NONE;
use crate::{Error, Point2};
use std::cmp::Ordering;

/// The Gabriel graph of `points`: the edges `[i, j]` (`i < j`, distinct points, kept copies
/// of duplicates) whose closed diametral disk holds no other point, sorted.
///
/// Taken from the Delaunay triangulation, which contains it: a Delaunay edge is a Gabriel edge
/// exactly when each triangle beside it sees it under a strictly acute angle at its third
/// vertex (an apex on the diametral circle, at a right angle, excludes the edge). Exact
/// ([`dot_sign`]). All points collinear: consecutive points along the line. O(n log n).
///
/// # Errors
/// As [`crate::delaunay::triangulate`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// // A square: the four sides, not the diagonals (the other corners are on their circles).
/// let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
/// assert_eq!(tessera::proximity::gabriel(&sq)?, vec![[0, 1], [0, 3], [1, 2], [2, 3]]);
/// # Ok(())
/// # }
/// ```
pub fn gabriel(points: &[Point2]) -> Result<Vec<[u32; 2]>, Error> {
    let tri = crate::delaunay::triangulate(points)?;
    let p = |i: u32| points[i as usize];
    let mut out: Vec<[u32; 2]> = if tri.triangles().is_empty() {
        tri.hull().windows(2).map(|w| [w[0], w[1]]).collect()
    } else {
        let (t, he) = (tri.triangles(), tri.halfedges());
        let apex = |e: usize| t[e / 3][(e % 3 + 2) % 3];
        (0..he.len())
            .filter(|&e| he[e] == NONE || e < he[e] as usize)
            .filter_map(|e| {
                let (a, b) = (t[e / 3][e % 3], t[e / 3][(e % 3 + 1) % 3]);
                let acute = |r: u32| dot_sign(p(r), p(a), p(r), p(b)) == Ordering::Greater;
                let ok = acute(apex(e)) && (he[e] == NONE || acute(apex(he[e] as usize)));
                ok.then_some([a, b])
            })
            .collect()
    };
    for e in &mut out {
        if e[0] > e[1] {
            e.swap(0, 1);
        }
    }
    out.sort_unstable();
    Ok(out)
}
