//! Chan's output-sensitive algorithm: hull groups of m points, then gift-wrap over the group
//! hulls with O(log m) tangent queries, squaring m until the wrap closes within m steps.

use super::common;
use crate::order::{cmp_xy, same2};
use crate::predicates::{cmp_dist2, cross_sign};
use crate::predicates::{orient2d, Orientation};
use crate::{Error, Point2};
use std::cmp::Ordering;

/// The convex hull by Chan's algorithm, in the normal form of
/// [`convex_hull`](super::convex_hull).
///
/// For m = 16, 256, 65536, … (m = 2^(2^t)) the points are cut into groups of m, each group
/// hulled by monotone chain, and a gift wrap of at most m steps is run from the lowest point,
/// each step asking every group hull for its tangent vertex by binary search. The tangent
/// search is exact: it first finds one edge visible from the query point and one that is not
/// (through the fan of the group hull at its first vertex), then bisects between them for the
/// last visible edge. Collinear boundary points (`keep_collinear`) come from the shared
/// O(n log h) boundary pass.
///
/// O(n log h) time for h hull vertices. Predicates: `orient2d`, `cross_sign`, `cmp_dist2`.
///
/// # Errors
/// [`Error::TooFewPoints`] when empty, [`Error::NonFinite`], [`Error::TooManyPoints`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// let pts = [[0.0, 0.0], [4.0, 0.0], [2.0, 1.0], [4.0, 4.0], [0.0, 4.0], [2.0, 4.0]];
/// assert_eq!(tessera::hull::chan::hull(&pts, false)?, vec![0, 1, 3, 4]);
/// # Ok(())
/// # }
/// ```
pub fn hull(points: &[Point2], keep_collinear: bool) -> Result<Vec<u32>, Error> {
    common::check(points)?;
    let n = points.len();
    let start = common::lowest(points);
    // Chan's schedule m = 2^(2^t), started at t = 2 (m = 16): smaller groups only cost.
    let mut t = 2u32;
    loop {
        let m = if t >= 6 {
            n
        } else {
            (1usize << (1u32 << t)).min(n)
        };
        if let Some(h) = attempt(points, start, m) {
            return Ok(common::finish(points, h, keep_collinear));
        }
        t += 1;
    }
}

/// One round with groups of `m`: the hull from `start`, or `None` if it has more than `m`
/// vertices. Always succeeds when `m >= n`.
fn attempt(points: &[Point2], start: u32, m: usize) -> Option<Vec<u32>> {
    let n = points.len();
    let pt = |i: u32| points[i as usize];
    let mut verts: Vec<u32> = Vec::with_capacity(n / 4 + 16);
    let mut offs: Vec<usize> = vec![0];
    let mut buf: Vec<u32> = Vec::with_capacity(m);
    for s in (0..n).step_by(m) {
        buf.clear();
        buf.extend(s as u32..(s + m).min(n) as u32);
        group_hull(points, &mut buf, &mut verts);
        offs.push(verts.len());
    }
    // Every wrap step visits every group hull: keep their coordinates together.
    let vpts: Vec<Point2> = verts.iter().map(|&i| pt(i)).collect();
    let mut hull = vec![start];
    let mut cur = start;
    for _ in 0..m {
        let p = pt(cur);
        // The best candidate so far, with its coordinates (read from the compact copy).
        let mut best: Option<(u32, Point2)> = None;
        for g in offs.windows(2) {
            let (gp, gi) = (&vpts[g[0]..g[1]], &verts[g[0]..g[1]]);
            let Some(k) = tangent(gp, p) else {
                continue;
            };
            let (q, qp) = (gi[k], gp[k]);
            best = Some(match best {
                None => (q, qp),
                Some((b, bp)) => {
                    let replace = match orient2d(p, bp, qp) {
                        Orientation::Cw => true,
                        Orientation::Ccw => false,
                        Orientation::Collinear => match cmp_dist2(p, qp, p, bp) {
                            Ordering::Greater => true,
                            Ordering::Less => false,
                            Ordering::Equal => q < b,
                        },
                    };
                    if replace {
                        (q, qp)
                    } else {
                        (b, bp)
                    }
                }
            });
        }
        match best {
            Some((next, np)) if !same2(np, pt(start)) => {
                hull.push(next);
                cur = next;
            }
            _ => return Some(hull),
        }
    }
    None
}

/// Appends the strict hull of the group `buf` (CCW, any start) to `out`: monotone chain over
/// a scratch buffer, without allocating per group.
fn group_hull(points: &[Point2], buf: &mut Vec<u32>, out: &mut Vec<u32>) {
    let pt = |i: u32| points[i as usize];
    buf.sort_unstable_by(|&i, &j| cmp_xy(pt(i), pt(j)).then(i.cmp(&j)));
    buf.dedup_by(|a, b| same2(pt(*a), pt(*b)));
    let base = out.len();
    if buf.len() <= 2 {
        out.extend_from_slice(buf);
        return;
    }
    let turn_ok = |out: &Vec<u32>, i: u32, floor: usize| {
        out.len() < floor + 2
            || orient2d(pt(out[out.len() - 2]), pt(out[out.len() - 1]), pt(i)) == Orientation::Ccw
    };
    for &i in buf.iter() {
        while !turn_ok(out, i, base) {
            out.pop();
        }
        out.push(i);
    }
    let lower_end = out.len() - 1;
    for &i in buf.iter().rev().skip(1) {
        while !turn_ok(out, i, lower_end) {
            out.pop();
        }
        out.push(i);
    }
    out.pop(); // the first point again
}

/// The position in `gp` (a strictly convex CCW polygon) of the vertex `q` with every vertex
/// left of or on `p → q`, the farthest from `p` among those on that line. `p` is a strict
/// vertex of the whole hull, so it is outside `gp` or equal to one of its vertices (then the
/// answer is the next vertex). `None` when `gp` is the single point `p`.
fn tangent(gp: &[Point2], p: Point2) -> Option<usize> {
    let k = gp.len();
    // Positions passed here are below 2k: a subtraction instead of a division.
    let wrap = |i: usize| {
        if i < k {
            i
        } else if i < 2 * k {
            i - k
        } else {
            i % k
        }
    };
    let c = |i: usize| gp[wrap(i)];
    match k {
        0 => return None,
        1 => return if same2(c(0), p) { None } else { Some(0) },
        2 => {
            if same2(c(0), p) {
                return Some(1);
            }
            if same2(c(1), p) {
                return Some(0);
            }
            return Some(match orient2d(p, c(0), c(1)) {
                Orientation::Ccw => 0,
                Orientation::Cw => 1,
                Orientation::Collinear => match cmp_dist2(p, c(0), p, c(1)) {
                    Ordering::Less => 1,
                    _ => 0,
                },
            });
        }
        _ => {}
    }
    let visible = |e: usize| orient2d(c(e), c(e + 1), p) == Orientation::Cw;
    // The head t of the last visible edge, moved past a following edge collinear with p.
    let adjust = |t: usize| {
        if orient2d(c(t), c(t + 1), p) == Orientation::Collinear {
            wrap(wrap(t) + 1)
        } else {
            wrap(t)
        }
    };
    let c0 = c(0);
    if same2(c0, p) {
        return Some(1);
    }
    let a = orient2d(c0, c(1), p);
    let b = orient2d(c0, c(k - 1), p);
    // (v, f): an edge visible from p and one that is not.
    let (v, f) = match (a, b) {
        (Orientation::Cw, Orientation::Ccw) => {
            // p sees both edges at c0. The ray from p through c0 leaves the polygon through a
            // far edge, which p cannot see: find it in the fan at c0 (direction c0 − p).
            let (mut lo, mut hi) = (1, k - 1);
            while hi - lo > 1 {
                let mid = (lo + hi) / 2;
                if cross_sign(c0, c(mid), p, c0) == Orientation::Cw {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            (0, lo)
        }
        // e0 visible, the edge into c0 not: e0 starts the visible arc.
        (Orientation::Cw, _) => (0, k - 1),
        // The edge into c0 ends the visible arc.
        (_, Orientation::Ccw) => return Some(adjust(0)),
        _ => {
            if a == Orientation::Collinear {
                // On the line of e0 beyond c1 (p is never inside an edge).
                if same2(c(1), p) {
                    return Some(2 % k);
                }
                (1, 0)
            } else if b == Orientation::Collinear {
                if same2(c(k - 1), p) {
                    return Some(0);
                }
                (k - 2, k - 1)
            } else {
                // Strictly inside the cone at c0: the fan triangle holding p has its far edge
                // visible; e0 is not.
                let (mut lo, mut hi) = (1, k - 1);
                while hi - lo > 1 {
                    let mid = (lo + hi) / 2;
                    if orient2d(c0, c(mid), p) == Orientation::Cw {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                if same2(c(lo), p) {
                    return Some((lo + 1) % k);
                }
                (lo, 0)
            }
        }
    };
    // From v forward to f the edges are visible, then not: bisect for the last visible one.
    let span = (f + k - v) % k;
    let (mut lo, mut hi) = (0, span);
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if visible(v + mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(adjust(v + lo + 1))
}
