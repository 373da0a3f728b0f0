//! The Akl–Toussaint throw-away heuristic: points strictly inside a polygon of known extreme
//! points cannot be on the hull; the few survivors go to monotone chain.
//!
//! The same filter, with a polygon taken from a sample of the input, is the single-pass fast
//! path of [`Algorithm::Auto`](super::Algorithm::Auto).

use super::common::{self, locate_by, Loc};
use crate::order::same2;
use crate::predicates::{orient2d, Orientation};
use crate::{input, Error, Point2};

/// The convex hull by the Akl–Toussaint filter followed by monotone chain, in the normal form
/// of [`convex_hull`](super::convex_hull).
///
/// One pass finds the points extreme in x, y, x + y and x − y (the last two rounded sums are
/// only a heuristic for choosing corners: any input points make a valid filter); a second
/// pass throws away every point strictly inside their octagon. Most points are decided by an
/// axis-aligned rectangle inscribed in the octagon (four comparisons); the rest by exact
/// `orient2d` against the octagon's edges. Points on the boundary are never discarded, so
/// `keep_collinear` is handled natively by the chain over the survivors.
///
/// O(n) for the filter plus O(s log s) for the s survivors (s is O(√n) for uniform points
/// in a square, and n in the worst case, points on a circle). Predicates: `orient2d`.
///
/// # Errors
/// [`Error::TooFewPoints`] when empty, [`Error::NonFinite`], [`Error::TooManyPoints`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// let pts = [[0.0, 0.0], [4.0, 0.0], [2.0, 1.0], [4.0, 4.0], [0.0, 4.0], [2.0, 4.0]];
/// assert_eq!(tessera::hull::akl_toussaint::hull(&pts, false)?, vec![0, 1, 3, 4]);
/// assert_eq!(tessera::hull::akl_toussaint::hull(&pts, true)?, vec![0, 1, 3, 5, 4]);
/// # Ok(())
/// # }
/// ```
pub fn hull(points: &[Point2], keep_collinear: bool) -> Result<Vec<u32>, Error> {
    common::check(points)?;
    let poly = octagon(points);
    Ok(filtered_hull(points, &poly, keep_collinear))
}

/// The hull used by `Auto`: below a size threshold plain monotone chain; above, the filter
/// with the hull of a strided sample as the inner polygon (unless that sample is mostly hull
/// vertices, as on a circle, where the filter would keep nearly everything). The finiteness check is fused
/// into the filter pass, so the input is read once.
pub(crate) fn auto(points: &[Point2], keep_collinear: bool) -> Result<Vec<u32>, Error> {
    let n = points.len();
    if n < SMALL || n > u32::MAX as usize {
        common::check(points)?;
        let mut idx: Vec<u32> = (0..n as u32).collect();
        common::sort_dedup_xy(points, &mut idx);
        return Ok(common::monotone_chain(points, &idx, keep_collinear));
    }
    // About n/16 sample points for mid sizes (the sample's sort must stay cheap next to the
    // filter pass), n/512 within [2^12, 2^15] for large ones.
    let size = if n < 1 << 16 {
        (n / 16).max(64)
    } else {
        (n / 512).clamp(1 << 12, 1 << 15)
    };
    let step = n / size;
    let sample: Vec<Point2> = (0..size).map(|k| points[k * step]).collect();
    if !sample.iter().all(|&p| finite(p)) {
        input::check_points(points)?;
    }
    let poly = compact_hull(&sample, &(0..size as u32).collect::<Vec<_>>(), false);
    if poly.len() * 8 > size {
        // Most sample points are on the sample's hull (points on a circle): nearly every point
        // would survive the filter, so sorting everything directly is faster.
        return super::monotone::hull(points, keep_collinear);
    }
    let pp: Vec<Point2> = poly.iter().map(|&i| sample[i as usize]).collect();
    match survivors(points, &pp) {
        Some(s) => Ok(compact_hull(points, &s, keep_collinear)),
        None => {
            // A NaN or infinity was seen: report the first one.
            input::check_points(points)?;
            Err(Error::NonFinite { index: 0 })
        }
    }
}

#[inline]
fn finite(p: Point2) -> bool {
    p[0].is_finite() & p[1].is_finite()
}

/// Inputs smaller than this are sorted whole.
const SMALL: usize = 1 << 10;

/// The extreme points in the eight directions, in counter-clockwise order, without
/// consecutive repeats.
fn octagon(points: &[Point2]) -> Vec<u32> {
    let mut best = [0u32; 8];
    let mut val = [f64::NEG_INFINITY; 8];
    for (i, p) in points.iter().enumerate() {
        // Directions counter-clockwise from "down": maximise these eight values.
        let keys = [
            -p[1],
            p[0] - p[1],
            p[0],
            p[0] + p[1],
            p[1],
            p[1] - p[0],
            -p[0],
            -p[0] - p[1],
        ];
        for k in 0..8 {
            if keys[k] > val[k] {
                val[k] = keys[k];
                best[k] = i as u32;
            }
        }
    }
    let mut poly: Vec<u32> = Vec::with_capacity(8);
    for &b in &best {
        if poly
            .last()
            .map_or(true, |&l| !same2(points[l as usize], points[b as usize]))
        {
            poly.push(b);
        }
    }
    while poly.len() > 1
        && same2(
            points[poly[0] as usize],
            points[poly[poly.len() - 1] as usize],
        )
    {
        poly.pop();
    }
    poly
}

/// Discards the points strictly inside the closed polygon `poly` (input points in cyclic
/// CCW order; it need not be convex) and hulls the rest.
///
/// Why discarding is safe: a point strictly left of every directed edge of a closed polygon
/// has winding number at least one, so it lies in the interior of the convex hull of the
/// polygon's vertices, hence in the interior of the hull of all points.
fn filtered_hull(points: &[Point2], poly: &[u32], keep_collinear: bool) -> Vec<u32> {
    let pp: Vec<Point2> = poly.iter().map(|&i| points[i as usize]).collect();
    // The entry point has checked finiteness, so the filter sees no NaN.
    let s = survivors(points, &pp).unwrap_or_else(|| (0..points.len() as u32).collect());
    compact_hull(points, &s, keep_collinear)
}

/// Monotone chain over the points `ids` (increasing indices) of a large input: they are
/// first copied together, so the sort does not chase them through the whole input.
fn compact_hull(points: &[Point2], ids: &[u32], keep_collinear: bool) -> Vec<u32> {
    let local: Vec<Point2> = ids.iter().map(|&i| points[i as usize]).collect();
    let mut idx: Vec<u32> = (0..local.len() as u32).collect();
    // Local order equals global order, so "smallest index among duplicates" carries over.
    common::sort_dedup_xy(&local, &mut idx);
    let h = common::monotone_chain(&local, &idx, keep_collinear);
    h.iter().map(|&k| ids[k as usize]).collect()
}

/// The indices of the points not strictly inside `poly`, in increasing order; `None` if a
/// point has a NaN or infinite coordinate. Most points are decided by two axis-aligned
/// rectangles inside the polygon (a staircase of up to four: sixteen comparisons), the rest
/// exactly.
fn survivors(points: &[Point2], pp: &[Point2]) -> Option<Vec<u32>> {
    if pp.len() < 3 {
        return points
            .iter()
            .all(|&p| finite(p))
            .then(|| (0..points.len() as u32).collect());
    }
    let convex = is_strictly_convex(pp);
    let inside = |q: Point2| {
        if convex && pp.len() > 8 {
            locate_by(pp.len(), |k| Some(pp[k]), q) == Some(Loc::Inside)
        } else {
            (0..pp.len()).all(|k| orient2d(pp[k], pp[(k + 1) % pp.len()], q) == Orientation::Ccw)
        }
    };
    // An empty rectangle (lower bound above upper bound) contains nothing.
    // Padded with empty rectangles (lower bound above upper bound: contain nothing).
    let mut rs = [[1.0, 1.0, 0.0, 0.0]; RECTS];
    for (slot, r) in rs.iter_mut().zip(inscribed_rects(pp)) {
        *slot = r;
    }
    let inr =
        |r: &[f64; 4], q: Point2| (q[0] > r[0]) & (q[0] < r[2]) & (q[1] > r[1]) & (q[1] < r[3]);
    let mut out = Vec::with_capacity(1024);
    let mut all_finite = true;
    for (i, &q) in points.iter().enumerate() {
        // Strictly inside a rectangle: certainly strictly inside the polygon. NaN fails
        // every comparison, so it always reaches the explicit check.
        // The first rectangle is the largest: most points stop there.
        if inr(&rs[0], q) || (inr(&rs[1], q) | inr(&rs[2], q) | inr(&rs[3], q)) {
            continue;
        }
        if !finite(q) {
            all_finite = false;
            continue;
        }
        if !inside(q) {
            out.push(i as u32);
        }
    }
    all_finite.then_some(out)
}

fn is_strictly_convex(pp: &[Point2]) -> bool {
    let n = pp.len();
    (0..n).all(|k| orient2d(pp[k], pp[(k + 1) % n], pp[(k + 2) % n]) == Orientation::Ccw)
}

/// Up to [`RECTS`] axis-aligned rectangles `[x0, y0, x1, y1]` whose corners are left of or
/// on every edge of `pp`, checked exactly, so their open interiors are strictly inside. Each
/// is the bounding box of `pp` shrunk about the vertex centroid by fractions `(a, b)` of the
/// extents in x and y: for a ladder of `a` the largest `b` is found by bisection (and vice
/// versa), and rectangles are picked greedily to cover the largest union (a staircase:
/// one rectangle for a square, several for a disk). Empty if none fits.
fn inscribed_rects(pp: &[Point2]) -> Vec<[f64; 4]> {
    let n = pp.len();
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    let mut c = [0.0f64; 2];
    for p in pp {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
            c[k] += p[k] / n as f64;
        }
    }
    let rect = |a: f64, b: f64| {
        [
            c[0] - a * (c[0] - lo[0]),
            c[1] - b * (c[1] - lo[1]),
            c[0] + a * (hi[0] - c[0]),
            c[1] + b * (hi[1] - c[1]),
        ]
    };
    let fits = |r: [f64; 4]| {
        r.iter().all(|v| v.is_finite())
            && [[r[0], r[1]], [r[2], r[1]], [r[2], r[3]], [r[0], r[3]]]
                .iter()
                .all(|&q| (0..n).all(|k| orient2d(pp[k], pp[(k + 1) % n], q) != Orientation::Cw))
    };
    // Largest free fraction for a fixed one, by bisection (fitting is monotone: the
    // rectangles are nested, and convex sets containing the corners contain the rectangle).
    let widest = |fixed: f64, free_is_b: bool| {
        let make = |v: f64| {
            if free_is_b {
                rect(fixed, v)
            } else {
                rect(v, fixed)
            }
        };
        let (mut good, mut bad) = (0.0f64, 1.0f64);
        if fits(make(1.0)) {
            return 1.0;
        }
        for _ in 0..20 {
            let mid = 0.5 * (good + bad);
            if fits(make(mid)) {
                good = mid;
            } else {
                bad = mid;
            }
        }
        good
    };
    let mut cands: Vec<(f64, f64)> = Vec::new();
    for k in 1..=12 {
        let f = 1.0 - 0.5f64.powi(k);
        cands.push((f, widest(f, true)));
        cands.push((widest(f, false), f));
    }
    cands.retain(|&(a, b)| a > 0.0 && b > 0.0 && fits(rect(a, b)));
    // Greedy cover: add the candidate that most enlarges the union, in bounding-box units.
    let union = |set: &[(f64, f64)]| {
        let mut v = set.to_vec();
        v.sort_by(|p, q| q.0.total_cmp(&p.0));
        let (mut area, mut top) = (0.0, 0.0f64);
        for (a, b) in v {
            if b > top {
                area += a * (b - top);
                top = b;
            }
        }
        area
    };
    let mut chosen: Vec<(f64, f64)> = Vec::new();
    for _ in 0..RECTS {
        let base = union(&chosen);
        let mut best: Option<((f64, f64), f64)> = None;
        for &c in &cands {
            chosen.push(c);
            let gain = union(&chosen) - base;
            chosen.pop();
            if gain > 1e-4 && best.map_or(true, |b| gain > b.1) {
                best = Some((c, gain));
            }
        }
        match best {
            Some((c, _)) => chosen.push(c),
            None => break,
        }
    }
    chosen.iter().map(|&(a, b)| rect(a, b)).collect()
}

/// At most this many rectangles in the fast inside test.
const RECTS: usize = 4;
