//! Shared pieces of the 2D hull algorithms: exact coordinate orders, the normal form of a hull
//! (start at the lowest point, smallest index among duplicates), the monotone-chain core used
//! on filtered survivors, exact point location in a convex polygon, and the shared insertion
//! of collinear boundary points.

use crate::order::{cmp_xy, cmp_yx, same2, sort_key};
use crate::predicates::{orient2d, Orientation};
use crate::{input, Error, Point2};
use std::cmp::Ordering;

/// `q` lies in the closed box spanned by `a` and `b`; for `q` collinear with `a`, `b` this is
/// "q is on the closed segment".
#[inline]
pub(crate) fn in_box(a: Point2, b: Point2, q: Point2) -> bool {
    a[0].min(b[0]) <= q[0]
        && q[0] <= a[0].max(b[0])
        && a[1].min(b[1]) <= q[1]
        && q[1] <= a[1].max(b[1])
}

/// The boundary checks shared by every algorithm entry point.
pub(crate) fn check(points: &[Point2]) -> Result<(), Error> {
    input::check_points(points)?;
    if points.is_empty() {
        return Err(Error::TooFewPoints {
            needed: 1,
            found: 0,
        });
    }
    Ok(())
}

/// Sorts indices by `(x, y, index)` and drops later copies of equal points, so each distinct
/// point is represented by its smallest index.
///
/// The sort runs on packed integer keys (an order-preserving map of each coordinate to
/// `u64`), not through the indices, so it streams over a compact array instead of chasing
/// indices through the whole input.
pub(crate) fn sort_dedup_xy(points: &[Point2], idx: &mut Vec<u32>) {
    let mut keyed: Vec<(u64, u64, u32)> = idx
        .iter()
        .map(|&i| {
            let p = points[i as usize];
            (sort_key(p[0]), sort_key(p[1]), i)
        })
        .collect();
    keyed.sort_unstable();
    keyed.dedup_by(|a, b| a.0 == b.0 && a.1 == b.1);
    idx.clear();
    idx.extend(keyed.iter().map(|k| k.2));
}

/// Rotates a CCW hull so that it starts at its lowest vertex (smallest y, then smallest x).
pub(crate) fn rotate_to_lowest(points: &[Point2], hull: &mut [u32]) {
    let mut best = 0;
    for (k, &i) in hull.iter().enumerate() {
        if cmp_yx(points[i as usize], points[hull[best] as usize]) == Ordering::Less {
            best = k;
        }
    }
    hull.rotate_left(best);
}

/// Andrew's monotone chain over indices already sorted and deduplicated by [`sort_dedup_xy`].
/// Returns the hull CCW starting at the lexicographically smallest point; with
/// `keep_collinear`, points in the interior of hull edges are kept in order, and a collinear
/// set comes back as all its points in order from the lowest.
pub(crate) fn monotone_chain(points: &[Point2], sorted: &[u32], keep_collinear: bool) -> Vec<u32> {
    let m = sorted.len();
    if m <= 2 {
        let mut h = sorted.to_vec();
        rotate_to_lowest(points, &mut h);
        return h;
    }
    let pt = |i: u32| points[i as usize];
    // Pops while the last turn is not strictly convex (or, keeping collinear points, while it
    // is a right turn).
    let bad =
        |o: Orientation| o == Orientation::Cw || (!keep_collinear && o == Orientation::Collinear);
    let mut hull: Vec<u32> = Vec::with_capacity(64);
    for &i in sorted {
        while hull.len() >= 2
            && bad(orient2d(
                pt(hull[hull.len() - 2]),
                pt(hull[hull.len() - 1]),
                pt(i),
            ))
        {
            hull.pop();
        }
        hull.push(i);
    }
    let lower_len = hull.len();
    if keep_collinear && lower_len == m {
        // Every point is on the lower chain: either the set is collinear or the upper chain is
        // the single edge back. Collinear iff the last point is collinear with the first two.
        let collinear = sorted
            .windows(3)
            .all(|w| orient2d(pt(w[0]), pt(w[1]), pt(w[2])) == Orientation::Collinear);
        if collinear {
            if cmp_yx(pt(sorted[m - 1]), pt(sorted[0])) == Ordering::Less {
                hull.reverse();
            }
            return hull;
        }
    }
    for &i in sorted.iter().rev().skip(1) {
        while hull.len() > lower_len
            && bad(orient2d(
                pt(hull[hull.len() - 2]),
                pt(hull[hull.len() - 1]),
                pt(i),
            ))
        {
            hull.pop();
        }
        hull.push(i);
    }
    hull.pop(); // the first point again
    rotate_to_lowest(points, &mut hull);
    hull
}

/// Where a point lies relative to a strictly convex CCW polygon, with the vertex or edge.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Loc {
    Inside,
    Outside,
    /// On vertex `k` of the polygon (same coordinates).
    Vertex(usize),
    /// In the relative interior of edge `k` (from vertex `k` to vertex `k + 1`).
    Edge(usize),
}

/// Exact location of `q` in the strictly convex CCW polygon `hull` (any size, no repeated
/// vertices). O(log h): a binary search over the fan of triangles at `hull[0]`.
#[inline]
pub(crate) fn locate(points: &[Point2], hull: &[u32], q: Point2) -> Loc {
    locate_by(hull.len(), |k| Some(points[hull[k] as usize]), q).unwrap_or(Loc::Outside)
}

/// [`locate`] over a vertex accessor that may fail (an index out of range): `None` then.
pub(crate) fn locate_by(h: usize, c: impl Fn(usize) -> Option<Point2>, q: Point2) -> Option<Loc> {
    match h {
        0 => return Some(Loc::Outside),
        1 => {
            return Some(if same2(c(0)?, q) {
                Loc::Vertex(0)
            } else {
                Loc::Outside
            })
        }
        2 => {
            let (c0, c1) = (c(0)?, c(1)?);
            return Some(
                if orient2d(c0, c1, q) != Orientation::Collinear || !in_box(c0, c1, q) {
                    Loc::Outside
                } else if same2(c0, q) {
                    Loc::Vertex(0)
                } else if same2(c1, q) {
                    Loc::Vertex(1)
                } else {
                    Loc::Edge(0)
                },
            );
        }
        _ => {}
    }
    let c0 = c(0)?;
    if same2(c0, q) {
        return Some(Loc::Vertex(0));
    }
    let c1 = c(1)?;
    let a = orient2d(c0, c1, q);
    if a == Orientation::Cw {
        return Some(Loc::Outside);
    }
    let cl = c(h - 1)?;
    let b = orient2d(c0, cl, q);
    if b == Orientation::Ccw {
        return Some(Loc::Outside);
    }
    let on_edge = |k: usize, ck: Point2, cn: Point2| {
        if !in_box(ck, cn, q) {
            Loc::Outside
        } else if same2(ck, q) {
            Loc::Vertex(k)
        } else if same2(cn, q) {
            Loc::Vertex((k + 1) % h)
        } else {
            Loc::Edge(k)
        }
    };
    if a == Orientation::Collinear {
        return Some(on_edge(0, c0, c1));
    }
    if b == Orientation::Collinear {
        return Some(on_edge(h - 1, cl, c0));
    }
    // q is strictly inside the cone at c0: find the fan triangle (c0, c_i, c_{i+1}) holding it,
    // with q left of or on ray c0→c_i and strictly right of ray c0→c_{i+1}.
    let (mut lo, mut hi) = (1, h - 1);
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if orient2d(c0, c(mid)?, q) == Orientation::Cw {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let (cl, cn) = (c(lo)?, c(lo + 1)?);
    Some(match orient2d(cl, cn, q) {
        Orientation::Ccw => Loc::Inside,
        Orientation::Cw => Loc::Outside,
        Orientation::Collinear => {
            if same2(cl, q) {
                Loc::Vertex(lo)
            } else {
                Loc::Edge(lo)
            }
        }
    })
}

/// Adds to a strict hull (CCW from the lowest point, as every algorithm returns it) the points
/// in the interior of its edges, in order along each edge, one index (the smallest) per
/// distinct point. A collinear set (strict hull of two points) becomes all its distinct points
/// in order from the lowest. O(n log h) plus a sort of the boundary points.
pub(crate) fn with_collinear(points: &[Point2], strict: Vec<u32>) -> Vec<u32> {
    let h = strict.len();
    if h <= 1 {
        return strict;
    }
    if h == 2 {
        let mut all: Vec<u32> = (0..points.len() as u32).collect();
        all.sort_unstable_by(|&i, &j| {
            cmp_yx(points[i as usize], points[j as usize]).then(i.cmp(&j))
        });
        all.dedup_by(|a, b| same2(points[*a as usize], points[*b as usize]));
        return all;
    }
    let mut on: Vec<(usize, u32)> = Vec::new();
    for (i, &p) in points.iter().enumerate() {
        if let Loc::Edge(e) = locate(points, &strict, p) {
            on.push((e, i as u32));
        }
    }
    let pt = |k: usize| points[strict[k] as usize];
    on.sort_unstable_by(|&(e, i), &(f, j)| {
        e.cmp(&f)
            .then_with(|| {
                let forward = cmp_xy(pt(e), pt((e + 1) % h)) == Ordering::Less;
                let o = cmp_xy(points[i as usize], points[j as usize]);
                if forward {
                    o
                } else {
                    o.reverse()
                }
            })
            .then(i.cmp(&j))
    });
    on.dedup_by(|a, b| a.0 == b.0 && same2(points[a.1 as usize], points[b.1 as usize]));
    let mut out = Vec::with_capacity(h + on.len());
    let mut k = 0;
    for (e, &v) in strict.iter().enumerate() {
        out.push(v);
        while k < on.len() && on[k].0 == e {
            out.push(on[k].1);
            k += 1;
        }
    }
    out
}

/// The common finish of the algorithms that compute the strict hull: start at the lowest
/// vertex, then add collinear boundary points when asked.
pub(crate) fn finish(points: &[Point2], mut strict: Vec<u32>, keep_collinear: bool) -> Vec<u32> {
    rotate_to_lowest(points, &mut strict);
    if keep_collinear {
        with_collinear(points, strict)
    } else {
        strict
    }
}

/// Index of the lowest point (smallest y, then x, then index). `points` is non-empty.
pub(crate) fn lowest(points: &[Point2]) -> u32 {
    let mut best = 0usize;
    for (i, &p) in points.iter().enumerate() {
        if cmp_yx(p, points[best]) == Ordering::Less {
            best = i;
        }
    }
    best as u32
}
