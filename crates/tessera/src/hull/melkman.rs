//! Melkman's algorithm: the hull of a simple polyline (or simple polygon) in O(n) with a
//! deque whose two ends are always the last vertex added.

use super::common::{self, in_box};
use crate::order::{cmp_xy, same2};
use crate::predicates::{orient2d, Orientation};
use crate::{input, Error, Point2};
use std::cmp::Ordering;
use std::collections::VecDeque;

/// The convex hull of a point set by Melkman's algorithm, in the normal form of
/// [`convex_hull`](super::convex_hull): the points sorted by `(x, y)` form a simple
/// (x-monotone) polyline, whose hull Melkman's deque finds in one pass. Collinear boundary
/// points (`keep_collinear`) come from the shared O(n log h) boundary pass.
///
/// O(n log n) for the sort, O(n) for the deque pass. Predicates: `orient2d`.
///
/// # Errors
/// [`Error::TooFewPoints`] when empty, [`Error::NonFinite`], [`Error::TooManyPoints`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// let pts = [[0.0, 0.0], [4.0, 0.0], [2.0, 1.0], [4.0, 4.0], [0.0, 4.0], [2.0, 4.0]];
/// assert_eq!(tessera::hull::melkman::hull(&pts, false)?, vec![0, 1, 3, 4]);
/// # Ok(())
/// # }
/// ```
pub fn hull(points: &[Point2], keep_collinear: bool) -> Result<Vec<u32>, Error> {
    common::check(points)?;
    let mut idx: Vec<u32> = (0..points.len() as u32).collect();
    common::sort_dedup_xy(points, &mut idx);
    // The deque pass runs over the sorted points copied together (sequential access).
    let sorted: Vec<Point2> = idx.iter().map(|&i| points[i as usize]).collect();
    let order: Vec<u32> = (0..sorted.len() as u32).collect();
    let h = deque_hull(&sorted, &order);
    let h = h.iter().map(|&k| idx[k as usize]).collect();
    Ok(common::finish(points, h, keep_collinear))
}

/// The convex hull of the simple polyline (or simple polygon, closed or not) that visits
/// `points[order[0]], points[order[1]], …`, by Melkman's algorithm.
///
/// Output in the normal form of [`convex_hull`](super::convex_hull): strict vertices CCW from
/// the lowest one, for every exact duplicate among the visited points the smallest index,
/// a collinear polyline gives its two extreme points, lowest first. Consecutive repeated
/// points are fine. If the polyline is not simple the result is some convex chain of its
/// points, not necessarily the hull (simplicity is not checked: that would cost more than
/// the hull).
///
/// O(n) time (plus O(n log h) to pick the smallest index among duplicates).
/// Predicates: `orient2d`.
///
/// # Errors
/// [`Error::TooFewPoints`] for an empty `order`, [`Error::InvalidArgument`] for an index out
/// of range, [`Error::NonFinite`] for a visited point with a NaN or infinite coordinate.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::hull::melkman::polyline_hull;
/// // An L-shaped polygon: the reflex corner 3 is not on the hull.
/// let pts = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]];
/// assert_eq!(polyline_hull(&pts, &[0, 1, 2, 3, 4, 5])?, vec![0, 1, 2, 4, 5]);
/// # Ok(())
/// # }
/// ```
pub fn polyline_hull(points: &[Point2], order: &[u32]) -> Result<Vec<u32>, Error> {
    input::check_points(points)?;
    if order.is_empty() {
        return Err(Error::TooFewPoints {
            needed: 1,
            found: 0,
        });
    }
    if let Some(&bad) = order.iter().find(|&&i| i as usize >= points.len()) {
        return Err(Error::InvalidArgument {
            what: format!(
                "polyline vertex index {bad} is out of range for {} points",
                points.len()
            ),
        });
    }
    let mut h = deque_hull(points, order);
    // Among duplicates report the smallest index: look every visited point up among the few
    // hull vertices, sorted by coordinates.
    let mut by_xy: Vec<(usize, u32)> = h.iter().copied().enumerate().collect();
    by_xy.sort_unstable_by(|a, b| cmp_xy(points[a.1 as usize], points[b.1 as usize]));
    for &i in order {
        let p = points[i as usize];
        if let Ok(k) = by_xy.binary_search_by(|e| cmp_xy(points[e.1 as usize], p)) {
            let slot = by_xy[k].0;
            if i < h[slot] {
                h[slot] = i;
            }
        }
    }
    common::rotate_to_lowest(points, &mut h);
    Ok(h)
}

/// Melkman's deque over a polyline given by indices; returns the strict hull CCW (any start).
fn deque_hull(points: &[Point2], order: &[u32]) -> Vec<u32> {
    let pt = |i: u32| points[i as usize];
    let mut s: Vec<u32> = Vec::with_capacity(order.len());
    for &i in order {
        if s.last().map_or(true, |&l| !same2(pt(l), pt(i))) {
            s.push(i);
        }
    }
    if s.len() > 1 && same2(pt(s[0]), pt(s[s.len() - 1])) {
        s.pop(); // a closed polygon's repeated first vertex
    }
    if s.len() <= 2 {
        return s;
    }
    // The collinear prefix is represented by its two extreme points.
    let first_turn =
        (2..s.len()).find(|&k| orient2d(pt(s[0]), pt(s[1]), pt(s[k])) != Orientation::Collinear);
    let ext = |part: &[u32]| {
        let mut lo = part[0];
        let mut hi = part[0];
        for &i in part {
            if cmp_xy(pt(i), pt(lo)) == Ordering::Less {
                lo = i;
            }
            if cmp_xy(pt(i), pt(hi)) == Ordering::Greater {
                hi = i;
            }
        }
        (lo, hi)
    };
    let Some(k) = first_turn else {
        let (lo, hi) = ext(&s);
        return vec![lo, hi];
    };
    let (a, b) = ext(&s[..k]);
    let v = s[k];
    let mut dq: VecDeque<u32> = if orient2d(pt(a), pt(b), pt(v)) == Orientation::Ccw {
        VecDeque::from([v, a, b, v])
    } else {
        VecDeque::from([v, b, a, v])
    };
    // Inside or on the closed edge u→w.
    let left_or_on = |u: u32, w: u32, p: Point2| match orient2d(pt(u), pt(w), p) {
        Orientation::Ccw => true,
        Orientation::Collinear => in_box(pt(u), pt(w), p),
        Orientation::Cw => false,
    };
    for &x in &s[k + 1..] {
        let p = pt(x);
        let len = dq.len();
        if left_or_on(dq[len - 2], dq[len - 1], p) && left_or_on(dq[0], dq[1], p) {
            continue;
        }
        while dq.len() > 2
            && orient2d(pt(dq[dq.len() - 2]), pt(dq[dq.len() - 1]), p) != Orientation::Ccw
        {
            dq.pop_back();
        }
        dq.push_back(x);
        while dq.len() > 2 && orient2d(p, pt(dq[0]), pt(dq[1])) != Orientation::Ccw {
            dq.pop_front();
        }
        dq.push_front(x);
    }
    dq.pop_back();
    dq.into_iter().collect()
}
