//! Brute-force 2D oracles: the convex hull by definition in O(n³) and farthest/closest pairs
//! in O(n²). Slow on purpose and written without the hull code's tricks, so the tests compare
//! every algorithm against something independent.
//!
//! ```
//! use tessera_testing::oracle2;
//! let pts = [[0.0, 0.0], [2.0, 0.0], [1.0, 0.0], [1.0, 1.0], [1.0, 0.5]];
//! assert_eq!(oracle2::hull(&pts, false), vec![0, 1, 3]);
//! assert_eq!(oracle2::hull(&pts, true), vec![0, 2, 1, 3]);
//! ```

use std::cmp::Ordering;
use tessera::predicates::cmp_dist2;
use tessera::predicates::{orient2d, Orientation};

fn cmp_yx(p: [f64; 2], q: [f64; 2]) -> Ordering {
    p[1].partial_cmp(&q[1])
        .unwrap_or(Ordering::Equal)
        .then(p[0].partial_cmp(&q[0]).unwrap_or(Ordering::Equal))
}

fn same(p: [f64; 2], q: [f64; 2]) -> bool {
    p[0] == q[0] && p[1] == q[1]
}

fn in_box(pts: &[[f64; 2]], q: [f64; 2]) -> bool {
    let (mut lo, mut hi) = (pts[0], pts[0]);
    for p in pts {
        lo = [lo[0].min(p[0]), lo[1].min(p[1])];
        hi = [hi[0].max(p[0]), hi[1].max(p[1])];
    }
    lo[0] <= q[0] && q[0] <= hi[0] && lo[1] <= q[1] && q[1] <= hi[1]
}

/// `q` in the closed triangle (possibly degenerate) `a, b, c`.
fn in_triangle(a: [f64; 2], b: [f64; 2], c: [f64; 2], q: [f64; 2]) -> bool {
    let o = orient2d(a, b, c);
    if o == Orientation::Collinear {
        return orient2d(a, b, q) == Orientation::Collinear
            && orient2d(a, c, q) == Orientation::Collinear
            && orient2d(b, c, q) == Orientation::Collinear
            && in_box(&[a, b, c], q);
    }
    let bad = if o == Orientation::Ccw {
        Orientation::Cw
    } else {
        Orientation::Ccw
    };
    orient2d(a, b, q) != bad && orient2d(b, c, q) != bad && orient2d(c, a, q) != bad
}

/// Is `p` on the closed segment `ab`? Exactly: collinear by [`orient2d`], then inside the
/// segment's box by coordinate comparisons.
///
/// ```
/// use tessera_testing::oracle2::on_segment;
/// assert!(on_segment([0.0, 0.0], [2.0, 2.0], [1.0, 1.0]));
/// assert!(on_segment([0.0, 0.0], [2.0, 2.0], [2.0, 2.0]));
/// assert!(!on_segment([0.0, 0.0], [2.0, 2.0], [3.0, 3.0]));
/// assert!(!on_segment([0.0, 0.0], [2.0, 2.0], [1.0, 1.0000000000000002]));
/// ```
pub fn on_segment(a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> bool {
    orient2d(a, b, p) == Orientation::Collinear && in_box(&[a, b], p)
}

/// The smallest index of each distinct point.
fn distinct(points: &[[f64; 2]]) -> Vec<u32> {
    let mut out: Vec<u32> = Vec::new();
    for (i, &p) in points.iter().enumerate() {
        if !out.iter().any(|&j| same(points[j as usize], p)) {
            out.push(i as u32);
        }
    }
    out
}

/// The convex hull in the library's normal form (see [`tessera::hull`]), by definition: a
/// distinct point is a strict vertex iff it lies in no closed triangle of the other distinct
/// points (a fan from one of them covers their hull: O(n²) per point, O(n³) in all); the
/// vertices are then sorted around the lowest one. With `keep_collinear`, the points on hull
/// edges are added in order along each edge. Empty input gives an empty vector.
///
/// ```
/// use tessera_testing::oracle2;
/// assert_eq!(oracle2::hull(&[[0.0, 0.0], [1.0, 0.0], [0.0, 0.0]], false), vec![0, 1]);
/// ```
pub fn hull(points: &[[f64; 2]], keep_collinear: bool) -> Vec<u32> {
    let d = distinct(points);
    let pt = |i: u32| points[i as usize];
    if d.len() <= 1 {
        return d;
    }
    let mut verts: Vec<u32> = Vec::new();
    for &p in &d {
        let others: Vec<u32> = d.iter().copied().filter(|&q| q != p).collect();
        let o = others[0];
        let covered = others.iter().any(|&a| {
            others
                .iter()
                .any(|&b| in_triangle(pt(o), pt(a), pt(b), pt(p)))
        });
        if !covered {
            verts.push(p);
        }
    }
    verts.sort_by(|&a, &b| cmp_yx(pt(a), pt(b)));
    let low = verts[0];
    let rest = &mut verts[1..];
    rest.sort_by(|&a, &b| match orient2d(pt(low), pt(a), pt(b)) {
        Orientation::Ccw => Ordering::Less,
        Orientation::Cw => Ordering::Greater,
        Orientation::Collinear => cmp_yx(pt(a), pt(b)),
    });
    if !keep_collinear {
        return verts;
    }
    if verts.len() == 2 {
        let mut all = d.clone();
        all.sort_by(|&a, &b| cmp_yx(pt(a), pt(b)));
        return all;
    }
    let h = verts.len();
    let mut out = Vec::new();
    for k in 0..h {
        let (a, b) = (pt(verts[k]), pt(verts[(k + 1) % h]));
        out.push(verts[k]);
        let mut on: Vec<u32> = d
            .iter()
            .copied()
            .filter(|&q| {
                let p = pt(q);
                !same(p, a)
                    && !same(p, b)
                    && orient2d(a, b, p) == Orientation::Collinear
                    && in_box(&[a, b], p)
            })
            .collect();
        on.sort_by(|&x, &y| cmp_dist2(a, pt(x), a, pt(y)));
        out.extend(on);
    }
    out
}

/// A farthest pair `(i, j)`, `i < j`, by trying all pairs (exact comparisons). `None` for
/// fewer than two points.
///
/// ```
/// use tessera_testing::oracle2;
/// assert_eq!(oracle2::farthest_pair(&[[0.0, 0.0], [1.0, 0.0], [5.0, 0.0]]), Some((0, 2)));
/// ```
pub fn farthest_pair(points: &[[f64; 2]]) -> Option<(u32, u32)> {
    best_pair(points, Ordering::Greater)
}

/// A closest pair `(i, j)`, `i < j`, by trying all pairs (exact comparisons). `None` for
/// fewer than two points.
///
/// ```
/// use tessera_testing::oracle2;
/// assert_eq!(oracle2::closest_pair(&[[0.0, 0.0], [4.0, 0.0], [5.0, 0.0]]), Some((1, 2)));
/// ```
pub fn closest_pair(points: &[[f64; 2]]) -> Option<(u32, u32)> {
    best_pair(points, Ordering::Less)
}

fn best_pair(points: &[[f64; 2]], want: Ordering) -> Option<(u32, u32)> {
    let n = points.len();
    if n < 2 {
        return None;
    }
    let mut best = (0, 1);
    for i in 0..n {
        for j in i + 1..n {
            let (b0, b1) = (points[best.0], points[best.1]);
            if cmp_dist2(points[i], points[j], b0, b1) == want {
                best = (i, j);
            }
        }
    }
    Some((best.0 as u32, best.1 as u32))
}
