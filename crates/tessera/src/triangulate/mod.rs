//! The lecture's triangulation constructions: the canonical scan, triangle splitting,
//! x-sorted incremental insertion and the greedy triangulation.
//!
//! Every construction returns the shared [`Triangulation`] (counter-clockwise triangles, exact
//! half-edge adjacency, boundary with every collinear hull point counter-clockwise from the
//! lowest point, exact duplicates merged into their smallest index and reported). Every
//! distinct input point is a vertex. Each construction makes all geometric decisions with
//! [`crate::predicates`]; they differ only in *which* triangulation they produce.
//!
//! Degenerate input is normal: with n distinct points of which h lie on the hull boundary
//! the output has exactly 2n − 2 − h triangles and 3n − 3 − h edges. When every distinct point
//! lies on one line there are no triangles and `hull` lists the distinct points along the line
//! from the lowest (smallest y, then x).
//!
//! ```
//! # fn main() -> Result<(), tessera::Error> {
//! use tessera::triangulate::{triangulate, Method};
//! let pts = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0], [1.0, 1.0], [1.0, 0.0]];
//! for m in [Method::Scan, Method::Split, Method::Incremental, Method::Greedy] {
//!     let t = triangulate(&pts, m)?;
//!     // n = 6 distinct points, h = 5 on the boundary (the midpoint 5 included).
//!     assert_eq!(t.triangles().len(), 2 * 6 - 2 - 5);
//!     assert_eq!(t.hull(), &[0, 5, 1, 2, 3]);
//! }
//! # Ok(())
//! # }
//! ```

pub mod greedy;
pub mod incremental;
pub mod scan;
pub mod split;

use crate::hash::FastMap;
use crate::input;
use crate::order::cmp_yx;
use crate::predicates::{orient2d, Orientation};
use crate::triangulation::{Triangulation, NONE};
use crate::Error;

/// Which construction [`triangulate`] runs.
///
/// ```
/// use tessera::triangulate::Method;
/// assert_ne!(Method::Scan, Method::Greedy);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Method {
    /// The canonical triangulation: fan around the lowest point plus hull repair
    /// ([`scan::triangulate`]), O(n log n).
    Scan,
    /// Triangulate the hull polygon, then split the triangle (or the two triangles of the
    /// edge) containing each interior point ([`split::triangulate`]).
    Split,
    /// Sort by x, connect each new point to every visible hull vertex
    /// ([`incremental::triangulate`]), O(n log n).
    Incremental,
    /// The greedy triangulation: shortest non-crossing edges first
    /// ([`greedy::triangulate`]), O(n² log n) time and O(n²) memory.
    Greedy,
    /// The scan triangulation, then Lawson's flips until every edge is legal; [`lawson`]
    /// starts from any construction and reports the number of flips.
    Lawson,
    /// The production Delaunay triangulation ([`crate::delaunay::triangulate`]).
    Delaunay,
}

/// Triangulates `points` with the chosen construction.
///
/// Output, orientation and degenerate behaviour as described in the [module docs](self).
///
/// # Errors
/// [`Error::TooFewPoints`] for an empty input, [`Error::NonFinite`] for NaN or infinite
/// coordinates, [`Error::TooManyPoints`] past `u32`; [`Method::Greedy`] also refuses more than
/// [`greedy::MAX_POINTS`] distinct points with [`Error::InvalidArgument`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::triangulate::{triangulate, Method};
/// let t = triangulate(&[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [0.0, 0.0]], Method::Scan)?;
/// assert_eq!(t.triangles(), &[[0, 1, 2]]);
/// assert_eq!(t.duplicates(), &[[3, 0]]);
/// # Ok(())
/// # }
/// ```
pub fn triangulate(points: &[[f64; 2]], method: Method) -> Result<Triangulation, Error> {
    match method {
        Method::Scan => scan::triangulate(points),
        Method::Split => split::triangulate(points),
        Method::Incremental => incremental::triangulate(points),
        Method::Greedy => greedy::triangulate(points),
        Method::Lawson => lawson(points, Method::Scan).map(|(t, _)| t),
        Method::Delaunay => crate::delaunay::triangulate(points),
    }
}

/// Lawson's algorithm: triangulates with `from`, then flips illegal edges until every edge is
/// locally Delaunay ([`crate::flip::lawson`]); returns the triangulation and the number
/// of flips. With cocircular points the result is *a* Delaunay triangulation (which one depends
/// on the start); `from` = `Lawson` starts from the scan, `Delaunay` needs no flips.
///
/// # Errors
/// As [`triangulate`] with `from`.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::triangulate::{lawson, Method};
/// // A thin rhombus: the scan fans from the lowest point along the long diagonal 0-2.
/// let pts = [[0.0, 0.0], [1.0, 3.0], [0.0, 6.0], [-1.0, 3.0]];
/// let (t, flips) = lawson(&pts, Method::Scan)?;
/// assert_eq!(flips, 1);
/// assert!(tessera::validate::validate_delaunay(&pts, &t).is_ok());
/// # Ok(())
/// # }
/// ```
pub fn lawson(points: &[[f64; 2]], from: Method) -> Result<(Triangulation, usize), Error> {
    let start = match from {
        Method::Lawson => Method::Scan,
        other => other,
    };
    let mut tri = triangulate(points, start)?;
    let flips = crate::flip::lawson(&mut tri, points);
    Ok((tri, flips))
}

/// The validated input: distinct point indices (the smallest index of each duplicate class,
/// increasing) and the duplicate pairs.
pub(crate) struct Prepared {
    pub(crate) distinct: Vec<u32>,
    pub(crate) duplicates: Vec<[u32; 2]>,
}

/// Checks the input and merges exact duplicates.
pub(crate) fn prepare(points: &[[f64; 2]]) -> Result<Prepared, Error> {
    input::check_points(points)?;
    if points.is_empty() {
        return Err(Error::TooFewPoints {
            needed: 1,
            found: 0,
        });
    }
    let duplicates = input::duplicates(points);
    let mut dropped = vec![false; points.len()];
    for &[d, _] in &duplicates {
        dropped[d as usize] = true;
    }
    let distinct = (0..points.len() as u32)
        .filter(|&i| !dropped[i as usize])
        .collect();
    Ok(Prepared {
        distinct,
        duplicates,
    })
}

/// The output for fewer than three distinct points or all distinct points on one line: no
/// triangles, the points in order along the line from the lowest. `None` when the distinct
/// points span the plane.
pub(crate) fn collinear_case(points: &[[f64; 2]], prep: &Prepared) -> Option<Triangulation> {
    let d = &prep.distinct;
    if d.len() >= 3 {
        let (a, b) = (points[d[0] as usize], points[d[1] as usize]);
        if d[2..]
            .iter()
            .any(|&i| orient2d(a, b, points[i as usize]) != Orientation::Collinear)
        {
            return None;
        }
    }
    // On a line (not horizontal) y is strictly monotone along it; on a horizontal line x is:
    // either way (y, x) order is the order along the line.
    let mut hull = d.clone();
    hull.sort_unstable_by(|&i, &j| cmp_yx(points[i as usize], points[j as usize]));
    Some(Triangulation::from_parts(
        points.len(),
        Vec::new(),
        Vec::new(),
        hull,
        prep.duplicates.clone(),
    ))
}

/// The opposite of every half-edge of `triangles` (half-edge `3t + k` runs from
/// `triangles[t][k]` to `triangles[t][(k + 1) % 3]`), [`NONE`] where no triangle has the
/// reversed edge. O(t) expected: one hash map of the directed edges still waiting for their
/// opposite (vertex degrees do not matter, which the scan's fan vertex needs).
pub(crate) fn build_halfedges(triangles: &[[u32; 3]]) -> Vec<u32> {
    let mut map: FastMap<u64, u32> =
        FastMap::with_capacity_and_hasher(triangles.len() * 2, Default::default());
    let key = |a: u32, b: u32| (u64::from(a) << 32) | u64::from(b);
    let mut halfedges = vec![NONE; triangles.len() * 3];
    for (t, tri) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            let e = (3 * t + k) as u32;
            if let Some(o) = map.remove(&key(b, a)) {
                halfedges[e as usize] = o;
                halfedges[o as usize] = e;
            } else {
                map.insert(key(a, b), e);
            }
        }
    }
    halfedges
}

/// The boundary cycle of a triangulated convex region: follows the hull half-edges (opposite
/// [`NONE`]) from the lowest vertex. O(t).
pub(crate) fn boundary_hull(
    points: &[[f64; 2]],
    triangles: &[[u32; 3]],
    halfedges: &[u32],
) -> Vec<u32> {
    let mut succ = vec![NONE; points.len()];
    let mut lowest = NONE;
    for (e, &o) in halfedges.iter().enumerate() {
        if o != NONE {
            continue;
        }
        let tri = triangles[e / 3];
        let (a, b) = (tri[e % 3], tri[(e % 3 + 1) % 3]);
        succ[a as usize] = b;
        if lowest == NONE || cmp_yx(points[a as usize], points[lowest as usize]).is_lt() {
            lowest = a;
        }
    }
    let mut hull = Vec::new();
    let mut v = lowest;
    // The boundary of a triangulated convex region is one simple cycle, so the walk returns to
    // `lowest`; the length bound only guards the loop.
    while v != NONE && hull.len() < points.len() {
        hull.push(v);
        v = succ[v as usize];
        if v == lowest {
            break;
        }
    }
    hull
}

/// Assembles the output from the triangles: exact adjacency and boundary.
pub(crate) fn finish(
    points: &[[f64; 2]],
    prep: Prepared,
    triangles: Vec<[u32; 3]>,
) -> Triangulation {
    let halfedges = build_halfedges(&triangles);
    let hull = boundary_hull(points, &triangles, &halfedges);
    Triangulation::from_parts(points.len(), triangles, halfedges, hull, prep.duplicates)
}
