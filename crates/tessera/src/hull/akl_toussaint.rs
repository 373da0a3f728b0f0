//! The Akl–Toussaint throw-away heuristic: points strictly inside a polygon of known extreme
//! points cannot be on the hull; the few survivors go to monotone chain.
//!
//! The same filter, with a polygon taken from a sample of the input, is the single-pass fast
//! path of [`Algorithm::Auto`](super::Algorithm::Auto).

use super::common::{self, locate, Loc};
use crate::predicates::{orient2d, Orientation};
use crate::{Error, Point2};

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
/// with the hull of a strided sample as the inner polygon, so the input is read once.
pub(crate) fn auto(points: &[Point2], keep_collinear: bool) -> Result<Vec<u32>, Error> {
    common::check(points)?;
    let n = points.len();
    if n < SMALL {
        let mut idx: Vec<u32> = (0..n as u32).collect();
        common::sort_dedup_xy(points, &mut idx);
        return Ok(common::monotone_chain(points, &idx, keep_collinear));
    }
    let step = n / SAMPLE;
    let mut sample: Vec<u32> = (0..SAMPLE).map(|k| (k * step) as u32).collect();
    common::sort_dedup_xy(points, &mut sample);
    let poly = common::monotone_chain(points, &sample, false);
    Ok(filtered_hull(points, &poly, keep_collinear))
}

/// Inputs smaller than this are sorted whole.
const SMALL: usize = 1 << 15;
/// Sample size for the inner polygon of the fast path.
const SAMPLE: usize = 1 << 13;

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
        if poly.last().map_or(true, |&l| {
            !common::same(points[l as usize], points[b as usize])
        }) {
            poly.push(b);
        }
    }
    while poly.len() > 1
        && common::same(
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
    let mut survivors: Vec<u32> = if poly.len() < 3 {
        (0..points.len() as u32).collect()
    } else {
        let pp: Vec<Point2> = poly.iter().map(|&i| points[i as usize]).collect();
        let convex = is_strictly_convex(&pp);
        let inside = |q: Point2| {
            if convex && pp.len() > 8 {
                locate(points, poly, q) == Loc::Inside
            } else {
                (0..pp.len())
                    .all(|k| orient2d(pp[k], pp[(k + 1) % pp.len()], q) == Orientation::Ccw)
            }
        };
        let rect = inscribed_rect(&pp);
        let mut out = Vec::with_capacity(1024);
        match rect {
            Some([x0, y0, x1, y1]) => {
                for (i, &q) in points.iter().enumerate() {
                    // Strictly inside the rectangle: certainly strictly inside the polygon.
                    let in_rect = (q[0] > x0) & (q[0] < x1) & (q[1] > y0) & (q[1] < y1);
                    if !in_rect && !inside(q) {
                        out.push(i as u32);
                    }
                }
            }
            None => {
                for (i, &q) in points.iter().enumerate() {
                    if !inside(q) {
                        out.push(i as u32);
                    }
                }
            }
        }
        out
    };
    common::sort_dedup_xy(points, &mut survivors);
    common::monotone_chain(points, &survivors, keep_collinear)
}

fn is_strictly_convex(pp: &[Point2]) -> bool {
    let n = pp.len();
    (0..n).all(|k| orient2d(pp[k], pp[(k + 1) % n], pp[(k + 2) % n]) == Orientation::Ccw)
}

/// A large axis-aligned rectangle `[x0, y0, x1, y1]` whose corners are left of or on every
/// edge of `pp` (checked exactly), so its open interior is strictly inside: the bounding box
/// of `pp` shrunk about the vertex centroid by the largest factor found by bisection.
fn inscribed_rect(pp: &[Point2]) -> Option<[f64; 4]> {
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
    let rect = |s: f64| {
        [
            c[0] - s * (c[0] - lo[0]),
            c[1] - s * (c[1] - lo[1]),
            c[0] + s * (hi[0] - c[0]),
            c[1] + s * (hi[1] - c[1]),
        ]
    };
    let fits = |r: [f64; 4]| {
        r.iter().all(|v| v.is_finite())
            && [[r[0], r[1]], [r[2], r[1]], [r[2], r[3]], [r[0], r[3]]]
                .iter()
                .all(|&q| (0..n).all(|k| orient2d(pp[k], pp[(k + 1) % n], q) != Orientation::Cw))
    };
    let (mut good, mut bad) = (0.0f64, 1.0f64);
    if fits(rect(1.0)) {
        good = 1.0;
    } else {
        for _ in 0..24 {
            let mid = 0.5 * (good + bad);
            if fits(rect(mid)) {
                good = mid;
            } else {
                bad = mid;
            }
        }
    }
    (good > 0.0 && fits(rect(good))).then(|| rect(good))
}
