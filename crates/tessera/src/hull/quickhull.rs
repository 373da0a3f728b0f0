//! Quickhull: split by the chord between the leftmost and rightmost points, then recursively
//! take the point farthest outside each chord and discard what falls inside the triangle.

use super::common;
use crate::order::{cmp_xy, same2};
use crate::predicates::{cmp_line_distance, dot_sign};
use crate::predicates::{orient2d, Orientation};
use crate::{Error, Point2};
use std::cmp::Ordering;

/// The convex hull by quickhull, in the normal form of [`convex_hull`](super::convex_hull).
///
/// The farthest point from a chord is chosen exactly (`cmp_line_distance`); among points
/// equally far it takes the one farthest along the chord (`dot_sign`), an end of the tied
/// segment and so a strict vertex; among duplicates, the smallest index. Recursion is an
/// explicit stack over one index buffer partitioned in place, so deep recursions (points on
/// a convex curve) cannot overflow the call stack. Collinear boundary points
/// (`keep_collinear`) come from the shared O(n log h) boundary pass.
///
/// O(n log n) expected, O(nh) worst case. Predicates: `orient2d`, `cmp_line_distance`,
/// `dot_sign`.
///
/// # Errors
/// [`Error::TooFewPoints`] when empty, [`Error::NonFinite`], [`Error::TooManyPoints`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// let pts = [[0.0, 0.0], [4.0, 0.0], [2.0, 1.0], [4.0, 4.0], [0.0, 4.0], [2.0, 4.0]];
/// assert_eq!(tessera::hull::quickhull::hull(&pts, false)?, vec![0, 1, 3, 4]);
/// # Ok(())
/// # }
/// ```
pub fn hull(points: &[Point2], keep_collinear: bool) -> Result<Vec<u32>, Error> {
    common::check(points)?;
    let pt = |i: u32| points[i as usize];
    let (mut a, mut b) = (0u32, 0u32);
    for (i, &p) in points.iter().enumerate() {
        if cmp_xy(p, pt(a)) == Ordering::Less {
            a = i as u32;
        }
        if cmp_xy(p, pt(b)) == Ordering::Greater {
            b = i as u32;
        }
    }
    if same2(pt(a), pt(b)) {
        return Ok(vec![a]);
    }
    let (pa, pb) = (pt(a), pt(b));
    // The working sets carry their coordinates, so every later pass streams through memory.
    let mut below: Vec<(Point2, u32)> = Vec::new();
    let mut above: Vec<(Point2, u32)> = Vec::new();
    for (i, &p) in points.iter().enumerate() {
        match orient2d(pa, pb, p) {
            Orientation::Cw => below.push((p, i as u32)),
            Orientation::Ccw => above.push((p, i as u32)),
            Orientation::Collinear => {}
        }
    }
    let mut out = vec![a];
    chain((pa, a), (pb, b), below, &mut out);
    out.push(b);
    chain((pb, b), (pa, a), above, &mut out);
    Ok(common::finish(points, out, keep_collinear))
}

type Item = (Point2, u32);

enum Task {
    /// Hull vertices strictly right of `u → v` from `buf[lo..hi]`, in order from `u` to `v`.
    Solve(Item, Item, usize, usize),
    Emit(u32),
}

/// Appends to `out` the hull vertices strictly between `u` and `v` (walking CCW), given all
/// points strictly right of `u → v`.
fn chain(u: Item, v: Item, mut buf: Vec<Item>, out: &mut Vec<u32>) {
    let mut stack = vec![Task::Solve(u, v, 0, buf.len())];
    while let Some(task) = stack.pop() {
        let (u, v, lo, hi) = match task {
            Task::Emit(c) => {
                out.push(c);
                continue;
            }
            Task::Solve(u, v, lo, hi) => (u, v, lo, hi),
        };
        if lo == hi {
            continue;
        }
        let (pu, pv) = (u.0, v.0);
        let mut c = buf[lo];
        for &r in &buf[lo + 1..hi] {
            let better = match cmp_line_distance(pu, pv, r.0, c.0) {
                Ordering::Less => true, // farther to the right
                Ordering::Greater => false,
                Ordering::Equal => match dot_sign(pu, pv, c.0, r.0) {
                    Ordering::Greater => true,
                    Ordering::Less => false,
                    Ordering::Equal => r.1 < c.1,
                },
            };
            if better {
                c = r;
            }
        }
        let pc = c.0;
        // Three-way partition: right of u→c to the front, right of c→v to the back; points
        // in the triangle (u, c, v) or on its sides are dropped. No point is right of both,
        // as c is the farthest.
        let (mut l, mut i, mut h) = (lo, lo, hi);
        while i < h {
            let p = buf[i].0;
            if orient2d(pu, pc, p) == Orientation::Cw {
                buf.swap(l, i);
                l += 1;
                i += 1;
            } else if orient2d(pc, pv, p) == Orientation::Cw {
                h -= 1;
                buf.swap(i, h);
            } else {
                i += 1;
            }
        }
        stack.push(Task::Solve(c, v, h, hi));
        stack.push(Task::Emit(c.1));
        stack.push(Task::Solve(u, c, lo, l));
    }
}
