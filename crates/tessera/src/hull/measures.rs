//! Measures of a point set through its convex hull: farthest pair (diameter) and width by
//! rotating calipers, the minimum-area enclosing rectangle, the closest pair by divide and
//! conquer, area and perimeter of a polygon, and exact O(log n) point location in a convex
//! polygon.
//!
//! Combinatorial choices (which pair, which caliper position) are exact predicates; the
//! returned lengths, areas and rectangle corners are floating-point constructions.
//!
//! The hull measures come in two forms: on a hull already computed
//! ([`farthest_pair_of_hull`], [`width_of_hull`], [`min_area_rect_of_hull`], and [`area`] and
//! [`perimeter`] of any polygon), which is what a caller wanting several measures uses, and on
//! the points ([`farthest_pair`], [`width`], [`min_area_rect`]), each computing the hull once
//! for itself.
//!
//! ```
//! # fn main() -> Result<(), tessera::Error> {
//! use tessera::hull::{convex_hull, Algorithm, measures as m};
//! let pts = [[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [0.0, 1.0], [2.0, 0.5]];
//! let hull = convex_hull(&pts, Algorithm::Auto)?; // once
//! assert_eq!(m::width_of_hull(&pts, &hull), 1.0);
//! assert_eq!(m::area(&pts, &hull), 4.0);
//! assert_eq!(m::farthest_pair_of_hull(&pts, &hull), Some((0, 2, 17f64.sqrt())));
//! assert_eq!(m::min_area_rect_of_hull(&pts, &hull).map(|r| r.area), Some(4.0));
//! # Ok(())
//! # }
//! ```

use super::common::{self, locate_by, Loc};
use super::{convex_hull, Algorithm};
use crate::order::{cmp_xy, cmp_yx, same2};
use crate::point::dist2;
use crate::predicates::{cmp_dist2, cmp_line_distance, dot_sign, orient2d, Orientation};
use crate::{Error, Point2};
use std::borrow::Cow;
use std::cmp::Ordering;

/// The hull's strictly convex vertices: those where the boundary turns (a hull computed with
/// `keep_collinear` also lists points inside its edges); a flat hull becomes its two extreme
/// points. O(h) exact `orient2d`; no copy when nothing is dropped.
///
/// The hull must be a convex polygon, counter-clockwise, as [`convex_hull`] returns it (checked
/// in debug builds only: the measures trust their caller, as they run after the hull).
fn strict<'a>(points: &[Point2], hull: &'a [u32]) -> Cow<'a, [u32]> {
    debug_assert!(
        is_convex_ccw(points, hull),
        "the measures need the convex hull as convex_hull returns it"
    );
    let k = hull.len();
    if k < 3 {
        return Cow::Borrowed(hull);
    }
    let c = |i: usize| points[hull[i % k] as usize];
    let turns = |i: usize| orient2d(c(i + k - 1), c(i), c(i + 1)) != Orientation::Collinear;
    if (0..k).all(turns) {
        return Cow::Borrowed(hull);
    }
    let kept: Vec<u32> = (0..k).filter(|&i| turns(i)).map(|i| hull[i]).collect();
    if kept.len() >= 3 {
        return Cow::Owned(kept);
    }
    // All on one line: its two extreme points, the lowest first (as `convex_hull` gives).
    let by = |i: &&u32, j: &&u32| cmp_yx(points[**i as usize], points[**j as usize]);
    match (hull.iter().min_by(by), hull.iter().max_by(by)) {
        (Some(&a), Some(&b)) => Cow::Owned(vec![a, b]),
        _ => Cow::Borrowed(hull),
    }
}

/// Debug check of the measures' precondition: indices in range, and either all points on one
/// line (a flat hull: its points in order along it) or every turn left or straight (never
/// back) and one turn around (the edge directions cross from the lower to the upper
/// half-plane at most once). O(h).
fn is_convex_ccw(points: &[Point2], hull: &[u32]) -> bool {
    let k = hull.len();
    if hull.iter().any(|&i| i as usize >= points.len()) {
        return false;
    }
    if k < 3 {
        return true;
    }
    let c = |i: usize| points[hull[i % k] as usize];
    let up = |i: usize| {
        let (a, b) = (c(i), c(i + 1));
        b[1] > a[1] || (b[1] == a[1] && b[0] > a[0])
    };
    let turn = |i: usize| orient2d(c(i + k - 1), c(i), c(i + 1));
    if (0..k).all(|i| turn(i) == Orientation::Collinear) {
        return true;
    }
    let left = (0..k).all(|i| {
        let (a, b, d) = (c(i + k - 1), c(i), c(i + 1));
        match orient2d(a, b, d) {
            Orientation::Ccw => true,
            Orientation::Cw => false,
            // Straight on, not back.
            Orientation::Collinear => common::in_box(a, d, b),
        }
    });
    let rises = (0..k).filter(|&i| !up(i) && up(i + 1)).count();
    left && rises <= 1
}

fn need_two(points: &[Point2]) -> Result<(), Error> {
    common::check(points)?;
    if points.len() < 2 {
        return Err(Error::TooFewPoints {
            needed: 2,
            found: points.len(),
        });
    }
    Ok(())
}

/// The farthest pair of points `(i, j, distance)` with `i < j`, by rotating calipers over the
/// hull's antipodal pairs.
///
/// The pair is chosen exactly (`cmp_dist2`); the distance is a rounded construction. When
/// several pairs are equally far, one of them. All points equal: indices 0 and 1, distance 0.
///
/// O(n) after the hull (O(n) expected for `Auto` on large inputs, O(n log n) worst case). With
/// the hull at hand, [`farthest_pair_of_hull`] skips computing it again.
///
/// # Errors
/// [`Error::TooFewPoints`] for fewer than two points, [`Error::NonFinite`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::hull::measures::farthest_pair;
/// let pts = [[0.0, 0.0], [1.0, 3.0], [3.0, 0.0], [1.0, 1.0]];
/// assert_eq!(farthest_pair(&pts)?, (1, 2, 13f64.sqrt()));
/// # Ok(())
/// # }
/// ```
pub fn farthest_pair(points: &[Point2]) -> Result<(u32, u32, f64), Error> {
    need_two(points)?;
    let h = convex_hull(points, Algorithm::Auto)?;
    Ok(farthest_pair_of_hull(points, &h).unwrap_or((0, 1, 0.0)))
}

/// The farthest pair `(i, j, distance)`, `i < j`, of the points whose convex hull is `hull`
/// (indices into `points`, counter-clockwise, as [`convex_hull`] returns it, with or without
/// `keep_collinear`), by rotating calipers: `None` for a hull of fewer than two vertices.
///
/// The pair is chosen exactly (`cmp_dist2`); the distance is a rounded construction. O(h).
/// The hull is trusted (checked in debug builds only).
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::hull::{convex_hull, Algorithm, measures::farthest_pair_of_hull};
/// let pts = [[0.0, 0.0], [1.0, 3.0], [3.0, 0.0], [1.0, 1.0]];
/// let hull = convex_hull(&pts, Algorithm::Auto)?;
/// assert_eq!(farthest_pair_of_hull(&pts, &hull), Some((1, 2, 13f64.sqrt())));
/// assert_eq!(farthest_pair_of_hull(&pts, &hull[..1]), None);
/// # Ok(())
/// # }
/// ```
pub fn farthest_pair_of_hull(points: &[Point2], hull: &[u32]) -> Option<(u32, u32, f64)> {
    let h = strict(points, hull);
    let pt = |i: u32| points[i as usize];
    let k = h.len();
    if k < 2 {
        return None;
    }
    let c = |i: usize| pt(h[i % k]);
    let mut best = (h[0], h[1]);
    let consider = |a: u32, b: u32, best: &mut (u32, u32)| {
        if cmp_dist2(pt(a), pt(b), pt(best.0), pt(best.1)) == Ordering::Greater {
            *best = (a, b);
        }
    };
    if k > 2 {
        let mut j = 1;
        for i in 0..k {
            // The vertex farthest from edge (i, i+1); the total advance is below 2k.
            let mut steps = 0;
            while steps < 2 * k
                && cmp_line_distance(c(i), c(i + 1), c(j + 1), c(j)) == Ordering::Greater
            {
                j += 1;
                steps += 1;
            }
            consider(h[i % k], h[j % k], &mut best);
            consider(h[(i + 1) % k], h[j % k], &mut best);
            if cmp_line_distance(c(i), c(i + 1), c(j + 1), c(j)) == Ordering::Equal {
                // An edge parallel to this one: its far end is antipodal too.
                consider(h[i % k], h[(j + 1) % k], &mut best);
                consider(h[(i + 1) % k], h[(j + 1) % k], &mut best);
            }
        }
    }
    let (a, b) = (best.0.min(best.1), best.0.max(best.1));
    Some((a, b, dist2(pt(a), pt(b))))
}

/// Unit vector along `b − a` and the rounded length; safe from overflow of the squared length.
fn unit(a: Point2, b: Point2) -> ([f64; 2], f64) {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len = dx.hypot(dy);
    ([dx / len, dy / len], len)
}

/// The width: the smallest distance between two parallel lines enclosing all points, the
/// minimum over hull edges of the distance to the farthest vertex (rotating calipers).
///
/// A rounded construction; the caliper positions are exact. Collinear or equal points: 0.
/// O(h) after the hull; with the hull at hand, [`width_of_hull`].
///
/// # Errors
/// [`Error::TooFewPoints`] when empty, [`Error::NonFinite`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// let pts = [[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [0.0, 1.0], [2.0, 0.5]];
/// assert_eq!(tessera::hull::measures::width(&pts)?, 1.0);
/// # Ok(())
/// # }
/// ```
pub fn width(points: &[Point2]) -> Result<f64, Error> {
    let h = convex_hull(points, Algorithm::Auto)?;
    Ok(width_of_hull(points, &h))
}

/// The width of the points whose convex hull is `hull` (as [`convex_hull`] returns it, with or
/// without `keep_collinear`): 0 for a hull of fewer than three vertices. A rounded
/// construction with exact caliper positions; O(h). The hull is trusted (checked in debug
/// builds only).
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::hull::{convex_hull, Algorithm, measures::width_of_hull};
/// let pts = [[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [0.0, 1.0]];
/// assert_eq!(width_of_hull(&pts, &convex_hull(&pts, Algorithm::Auto)?), 1.0);
/// # Ok(())
/// # }
/// ```
pub fn width_of_hull(points: &[Point2], hull: &[u32]) -> f64 {
    let h = strict(points, hull);
    let k = h.len();
    if k <= 2 {
        return 0.0;
    }
    let c = |i: usize| points[h[i % k] as usize];
    let mut best = f64::INFINITY;
    let mut j = 1;
    for i in 0..k {
        let mut steps = 0;
        while steps < 2 * k
            && cmp_line_distance(c(i), c(i + 1), c(j + 1), c(j)) == Ordering::Greater
        {
            j += 1;
            steps += 1;
        }
        let (u, _) = unit(c(i), c(i + 1));
        let p = c(j);
        let d = u[0] * (p[1] - c(i)[1]) - u[1] * (p[0] - c(i)[0]);
        best = best.min(d);
    }
    best
}

/// A rectangle given by its corners, counter-clockwise, and its area (constructions).
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// let r = tessera::hull::measures::min_area_rect(&[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]])?;
/// assert_eq!(r.area, 2.0);
/// assert_eq!(r.corners, [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]);
/// # Ok(())
/// # }
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    /// The four corners, counter-clockwise.
    pub corners: [Point2; 4],
    /// The area.
    pub area: f64,
}

/// The minimum-area rectangle enclosing all points, by rotating calipers (one side of an
/// optimal rectangle contains a hull edge).
///
/// Caliper positions are exact (`dot_sign`, `cmp_line_distance`); corners and area are
/// rounded constructions, and the minimum is taken over the rounded areas. Collinear points
/// give the degenerate rectangle `[a, b, b, a]` of area 0, a single point `[p; 4]`.
/// O(h) after the hull; with the hull at hand, [`min_area_rect_of_hull`].
///
/// # Errors
/// [`Error::TooFewPoints`] when empty, [`Error::NonFinite`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// // A diamond: the best rectangle is the tilted square, area 2, not the 2 × 2 box.
/// let pts = [[1.0, 0.0], [2.0, 1.0], [1.0, 2.0], [0.0, 1.0]];
/// let r = tessera::hull::measures::min_area_rect(&pts)?;
/// assert!((r.area - 2.0).abs() < 1e-12);
/// # Ok(())
/// # }
/// ```
pub fn min_area_rect(points: &[Point2]) -> Result<Rect, Error> {
    let h = convex_hull(points, Algorithm::Auto)?;
    min_area_rect_of_hull(points, &h).ok_or(Error::TooFewPoints {
        needed: 1,
        found: 0,
    })
}

/// The minimum-area rectangle enclosing the points whose convex hull is `hull` (as
/// [`convex_hull`] returns it, with or without `keep_collinear`): `None` for an empty hull.
/// Exact caliper positions, rounded corners and area, as [`min_area_rect`]; O(h). The hull is
/// trusted (checked in debug builds only).
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::hull::{convex_hull, Algorithm, measures::min_area_rect_of_hull};
/// let pts = [[1.0, 0.0], [2.0, 1.0], [1.0, 2.0], [0.0, 1.0], [1.0, 1.0]];
/// let r = min_area_rect_of_hull(&pts, &convex_hull(&pts, Algorithm::Auto)?);
/// assert!(r.is_some_and(|r| (r.area - 2.0).abs() < 1e-12));
/// # Ok(())
/// # }
/// ```
pub fn min_area_rect_of_hull(points: &[Point2], hull: &[u32]) -> Option<Rect> {
    let h = strict(points, hull);
    let k = h.len();
    let c = |i: usize| points[h[i % k] as usize];
    if k == 0 {
        return None;
    }
    if k == 1 {
        return Some(Rect {
            corners: [c(0); 4],
            area: 0.0,
        });
    }
    if k == 2 {
        return Some(Rect {
            corners: [c(0), c(1), c(1), c(0)],
            area: 0.0,
        });
    }
    let (mut r, mut t, mut l) = (1usize, 1usize, 1usize);
    let mut best: Option<Rect> = None;
    for i in 0..k {
        let (a, b) = (c(i), c(i + 1));
        let mut steps = 0;
        while steps < 2 * k && dot_sign(a, b, c(r), c(r + 1)) == Ordering::Greater {
            r += 1;
            steps += 1;
        }
        if i == 0 {
            t = r;
        }
        steps = 0;
        while steps < 2 * k && cmp_line_distance(a, b, c(t + 1), c(t)) == Ordering::Greater {
            t += 1;
            steps += 1;
        }
        if i == 0 {
            l = t;
        }
        steps = 0;
        while steps < 2 * k && dot_sign(a, b, c(l), c(l + 1)) == Ordering::Less {
            l += 1;
            steps += 1;
        }
        let (u, _) = unit(a, b);
        let nrm = [-u[1], u[0]];
        let along = |p: Point2| u[0] * (p[0] - a[0]) + u[1] * (p[1] - a[1]);
        let (hi, lo) = (along(c(r)), along(c(l)).min(0.0));
        let pt = c(t);
        let height = nrm[0] * (pt[0] - a[0]) + nrm[1] * (pt[1] - a[1]);
        let area = (hi - lo) * height;
        if best.is_none_or_worse(area) {
            let at = |s: f64, v: f64| [a[0] + u[0] * s + nrm[0] * v, a[1] + u[1] * s + nrm[1] * v];
            best = Some(Rect {
                corners: [at(lo, 0.0), at(hi, 0.0), at(hi, height), at(lo, height)],
                area,
            });
        }
    }
    Some(best.unwrap_or(Rect {
        corners: [c(0); 4],
        area: 0.0,
    }))
}

trait BestRect {
    fn is_none_or_worse(&self, area: f64) -> bool;
}

impl BestRect for Option<Rect> {
    fn is_none_or_worse(&self, area: f64) -> bool {
        self.map_or(true, |r| area < r.area)
    }
}

/// The closest pair of points `(i, j, distance)` with `i < j`, by divide and conquer.
///
/// The pair is chosen exactly: the strip tests `(x − x_mid)² < d²` and `(Δy)² < d²` are
/// themselves exact `cmp_dist2` comparisons, so no candidate is lost to rounding. Exact
/// duplicates give distance 0 (the two smallest indices of a duplicated point that comes
/// first in `(x, y)` order). The distance is a rounded construction.
///
/// O(n log n) time, O(n) space.
///
/// # Errors
/// [`Error::TooFewPoints`] for fewer than two points, [`Error::NonFinite`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::hull::measures::closest_pair;
/// let pts = [[0.0, 0.0], [5.0, 5.0], [3.0, 4.0], [9.0, 0.0], [3.5, 4.0]];
/// assert_eq!(closest_pair(&pts)?, (2, 4, 0.5));
/// # Ok(())
/// # }
/// ```
pub fn closest_pair(points: &[Point2]) -> Result<(u32, u32, f64), Error> {
    need_two(points)?;
    let pt = |i: u32| points[i as usize];
    let mut idx: Vec<u32> = (0..points.len() as u32).collect();
    idx.sort_unstable_by(|&i, &j| cmp_xy(pt(i), pt(j)).then(i.cmp(&j)));
    if let Some(w) = idx.windows(2).find(|w| same2(pt(w[0]), pt(w[1]))) {
        return Ok((w[0], w[1], 0.0));
    }
    let mut aux = vec![0u32; idx.len()];
    let (a, b) = closest_rec(points, &mut idx, &mut aux);
    let (a, b) = (a.min(b), a.max(b));
    Ok((a, b, dist2(pt(a), pt(b))))
}

/// Closest pair of `block` (sorted by x on entry, by y on exit).
fn closest_rec(points: &[Point2], block: &mut [u32], aux: &mut [u32]) -> (u32, u32) {
    let pt = |i: u32| points[i as usize];
    let n = block.len();
    let closer = |p: (u32, u32), q: (u32, u32)| {
        cmp_dist2(pt(p.0), pt(p.1), pt(q.0), pt(q.1)) == Ordering::Less
    };
    let by_y = |i: &u32, j: &u32| pt(*i)[1].total_cmp(&pt(*j)[1]);
    if n <= 3 {
        let mut best = (block[0], block[1]);
        for s in 0..n {
            for t in s + 1..n {
                if closer((block[s], block[t]), best) {
                    best = (block[s], block[t]);
                }
            }
        }
        block.sort_unstable_by(by_y);
        return best;
    }
    let mid = n / 2;
    let xmid = pt(block[mid])[0];
    let (left, right) = block.split_at_mut(mid);
    let bl = closest_rec(points, left, &mut aux[..mid]);
    let br = closest_rec(points, right, &mut aux[mid..]);
    let mut best = if closer(br, bl) { br } else { bl };
    // Merge the halves by y.
    let (mut i, mut j, mut k) = (0, mid, 0);
    while i < mid || j < n {
        let take_left = j == n || (i < mid && pt(block[i])[1] <= pt(block[j])[1]);
        aux[k] = if take_left { block[i] } else { block[j] };
        if take_left {
            i += 1;
        } else {
            j += 1;
        }
        k += 1;
    }
    block.copy_from_slice(&aux[..n]);
    // The strip: points whose squared horizontal distance to the split is below the best.
    let mut strip = Vec::new();
    for &p in block.iter() {
        let q = pt(p);
        let (ba, bb) = (pt(best.0), pt(best.1));
        if cmp_dist2([q[0], 0.0], [xmid, 0.0], ba, bb) == Ordering::Less {
            strip.push(p);
        }
    }
    for s in 0..strip.len() {
        for t in s + 1..strip.len() {
            let (p, q) = (pt(strip[s]), pt(strip[t]));
            if cmp_dist2([0.0, p[1]], [0.0, q[1]], pt(best.0), pt(best.1)) != Ordering::Less {
                break;
            }
            if closer((strip[s], strip[t]), best) {
                best = (strip[s], strip[t]);
            }
        }
    }
    best
}

/// The signed area of the polygon `points[polygon[0]], points[polygon[1]], …` by the shoelace
/// formula: positive when counter-clockwise. A rounded construction; O(n). Indices out of
/// range are skipped.
///
/// ```
/// let pts = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]];
/// assert_eq!(tessera::hull::measures::area(&pts, &[0, 1, 2, 3]), 2.0);
/// assert_eq!(tessera::hull::measures::area(&pts, &[3, 2, 1, 0]), -2.0);
/// ```
pub fn area(points: &[Point2], polygon: &[u32]) -> f64 {
    let vs: Vec<Point2> = polygon
        .iter()
        .filter_map(|&i| points.get(i as usize).copied())
        .collect();
    let n = vs.len();
    if n < 3 {
        return 0.0;
    }
    // Relative to the first vertex: smaller products, less cancellation.
    let o = vs[0];
    let mut s = 0.0;
    for k in 1..n - 1 {
        let (p, q) = (vs[k], vs[k + 1]);
        s += (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0]);
    }
    0.5 * s
}

/// The perimeter of the closed polygon `points[polygon[0]], …` (a rounded construction; O(n)).
/// Indices out of range are skipped.
///
/// ```
/// let pts = [[0.0, 0.0], [3.0, 0.0], [3.0, 4.0]];
/// assert_eq!(tessera::hull::measures::perimeter(&pts, &[0, 1, 2]), 12.0);
/// ```
pub fn perimeter(points: &[Point2], polygon: &[u32]) -> f64 {
    let vs: Vec<Point2> = polygon
        .iter()
        .filter_map(|&i| points.get(i as usize).copied())
        .collect();
    let n = vs.len();
    if n < 2 {
        return 0.0;
    }
    (0..n).map(|k| dist2(vs[k], vs[(k + 1) % n])).sum()
}

/// Where a point lies relative to a convex polygon, as [`locate_in_convex`] reports it.
///
/// ```
/// use tessera::hull::measures::{locate_in_convex, Containment};
/// let tri = [[0.0, 0.0], [2.0, 0.0], [0.0, 2.0]];
/// assert_eq!(locate_in_convex(&tri, &[0, 1, 2], [1.0, 1.0]), Containment::Boundary);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Containment {
    /// Strictly inside.
    Inside,
    /// On an edge or a vertex.
    Boundary,
    /// Strictly outside.
    Outside,
}

/// Exact location of `q` in the convex polygon `hull` (indices into `points`, strictly convex
/// and counter-clockwise, as [`convex_hull`] returns without `keep_collinear`; a hull of one
/// or two points is a point or a segment).
///
/// O(log h): a binary search over the fan of triangles at the first vertex, all tests exact
/// `orient2d`. An index out of range makes the answer `Outside` when the search touches it.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::hull::{convex_hull, Algorithm, measures::{locate_in_convex, Containment}};
/// let pts = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
/// let h = convex_hull(&pts, Algorithm::Auto)?;
/// assert_eq!(locate_in_convex(&pts, &h, [1.0, 1.0]), Containment::Inside);
/// assert_eq!(locate_in_convex(&pts, &h, [4.0, 2.0]), Containment::Boundary);
/// assert_eq!(locate_in_convex(&pts, &h, [5.0, 2.0]), Containment::Outside);
/// # Ok(())
/// # }
/// ```
pub fn locate_in_convex(points: &[Point2], hull: &[u32], q: Point2) -> Containment {
    let c = |k: usize| points.get(hull[k] as usize).copied();
    match locate_by(hull.len(), c, q) {
        Some(Loc::Inside) => Containment::Inside,
        Some(Loc::Vertex(_)) | Some(Loc::Edge(_)) => Containment::Boundary,
        Some(Loc::Outside) | None => Containment::Outside,
    }
}
