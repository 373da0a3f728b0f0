//! Brute-force polygon oracles: strict simplicity of rings with holes (O(E²) segment tests),
//! and whether a list of triangles tiles a polygon exactly (inside, no overlaps, exact area).
//! Independent of the library's polygon code: orientation through
//! [`tessera::predicates::orient2d`], areas and point-in-polygon in exact big integers
//! ([`crate::exact`]).
//!
//! ```
//! use tessera_testing::oracle_polygon::{strictly_simple, tiles};
//! let square = vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
//! assert!(strictly_simple(&[square.clone()]).is_ok());
//! assert!(tiles(&[square.clone()], &[[0, 1, 2], [0, 2, 3]]).is_ok());
//! assert!(tiles(&[square], &[[0, 1, 2]]).is_err()); // half of it
//! let bow = vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]];
//! assert!(strictly_simple(&[bow]).is_err());
//! ```

use crate::exact::{big2, cross_big, ring_area2};
use num_bigint::BigInt;
use num_traits::{Signed, Zero};
use tessera::predicates::{orient2d, Orientation};
use tessera::Point2;

fn on_segment(a: Point2, b: Point2, p: Point2) -> bool {
    crate::oracle2::on_segment(a, b, p)
}

/// Do the closed segments `ab` and `cd` share a point?
fn segments_meet(a: Point2, b: Point2, c: Point2, d: Point2) -> bool {
    let (o1, o2) = (orient2d(a, b, c), orient2d(a, b, d));
    let (o3, o4) = (orient2d(c, d, a), orient2d(c, d, b));
    use Orientation::Collinear as Z;
    if o1 != Z && o2 != Z && o3 != Z && o4 != Z {
        return o1 != o2 && o3 != o4;
    }
    (o1 == Z && on_segment(a, b, c))
        || (o2 == Z && on_segment(a, b, d))
        || (o3 == Z && on_segment(c, d, a))
        || (o4 == Z && on_segment(c, d, b))
}

/// Even–odd point-in-polygon over all rings for a point on no edge (exact: `orient2d`).
fn inside_rings(rings: &[Vec<Point2>], p: Point2) -> bool {
    let mut odd = false;
    for r in rings {
        for i in 0..r.len() {
            let (a, b) = (r[i], r[(i + 1) % r.len()]);
            if (a[1] > p[1]) != (b[1] > p[1]) {
                let (lo, hi) = if a[1] < b[1] { (a, b) } else { (b, a) };
                if orient2d(lo, hi, p) == Orientation::Ccw {
                    odd = !odd;
                }
            }
        }
    }
    odd
}

/// Removes vertices equal to the previous one (cyclically: a repeated closing vertex too),
/// as [`tessera::polygon::triangulate`] documents it does.
///
/// ```
/// let r = tessera_testing::oracle_polygon::without_repeats(&[[0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [0.0, 1.0], [0.0, 0.0]]);
/// assert_eq!(r, vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]);
/// ```
pub fn without_repeats(ring: &[Point2]) -> Vec<Point2> {
    let mut out: Vec<Point2> = Vec::with_capacity(ring.len());
    for &p in ring {
        if out.last() != Some(&p) {
            out.push(p);
        }
    }
    while out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    out
}

/// `Ok` when the rings (after [`without_repeats`]) form a strictly simple polygon with holes:
/// at least one ring; each ring has at least 3 vertices, all distinct, and a non-zero area;
/// no two edges of any rings meet except consecutive edges of one ring at their shared
/// vertex (and those do not overlap); every hole lies inside `rings[0]` and outside every
/// other hole. Otherwise the first reason, as a phrase.
///
/// # Panics
/// On non-finite coordinates.
///
/// ```
/// use tessera_testing::oracle_polygon::strictly_simple;
/// let outer = vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
/// let hole = vec![[1.0, 1.0], [1.0, 2.0], [2.0, 2.0]];
/// assert!(strictly_simple(&[outer.clone(), hole]).is_ok());
/// let touching = vec![[0.0, 0.0], [1.0, 2.0], [2.0, 2.0]]; // a vertex on the outer ring
/// assert!(strictly_simple(&[outer, touching]).is_err());
/// ```
pub fn strictly_simple(rings: &[Vec<Point2>]) -> Result<(), String> {
    if rings.is_empty() {
        return Err("no ring".into());
    }
    let rings: Vec<Vec<Point2>> = rings.iter().map(|r| without_repeats(r)).collect();
    for (k, r) in rings.iter().enumerate() {
        if r.len() < 3 {
            return Err(format!("ring {k} has {} vertices", r.len()));
        }
        for i in 0..r.len() {
            if r[i + 1..].contains(&r[i]) {
                return Err(format!("ring {k} visits {:?} twice", r[i]));
            }
        }
        if ring_area2(r).is_zero() {
            return Err(format!("ring {k} has no area"));
        }
    }
    // Every edge as (ring, position).
    let edges: Vec<(usize, usize)> = rings
        .iter()
        .enumerate()
        .flat_map(|(k, r)| (0..r.len()).map(move |i| (k, i)))
        .collect();
    let seg = |(k, i): (usize, usize)| {
        let r = &rings[k];
        (r[i], r[(i + 1) % r.len()])
    };
    for (x, &e) in edges.iter().enumerate() {
        for &f in &edges[x + 1..] {
            let ((a, b), (c, d)) = (seg(e), seg(f));
            let len = rings[e.0].len();
            let adjacent = e.0 == f.0 && ((e.1 + 1) % len == f.1 || (f.1 + 1) % len == e.1);
            if adjacent {
                // Consecutive edges share one vertex; they overlap when the far end of one
                // lies on the other (a spike, or a triangle folded flat).
                let (shared, p, q) = if b == c { (b, a, d) } else { (a, c, b) };
                if orient2d(p, shared, q) == Orientation::Collinear
                    && (on_segment(shared, p, q) || on_segment(shared, q, p))
                {
                    return Err(format!("ring {} folds back at {shared:?}", e.0));
                }
            } else if segments_meet(a, b, c, d) {
                return Err(format!(
                    "edge {a:?}-{b:?} of ring {} meets edge {c:?}-{d:?} of ring {}",
                    e.0, f.0
                ));
            }
        }
    }
    // No edges meet, so each ring is wholly inside or outside each other one.
    for (k, hole) in rings.iter().enumerate().skip(1) {
        if !inside_rings(&rings[..1], hole[0]) {
            return Err(format!("hole {k} is outside the outer ring"));
        }
        for (j, other) in rings.iter().enumerate().skip(1) {
            if j != k && inside_rings(std::slice::from_ref(other), hole[0]) {
                return Err(format!("hole {k} is inside hole {j}"));
            }
        }
    }
    Ok(())
}

/// Does the closed segment `pq` meet the open triangle `abc` (counter-clockwise)? Two convex
/// sets are apart exactly when a line along an edge of one of them separates them.
fn meets_open_triangle(p: Point2, q: Point2, [a, b, c]: [Point2; 3]) -> bool {
    for (u, v) in [(a, b), (b, c), (c, a)] {
        let right = |x| orient2d(u, v, x) != Orientation::Ccw;
        if right(p) && right(q) {
            return false;
        }
    }
    if p == q {
        return true; // the point is strictly left of every edge
    }
    let sides = [a, b, c].map(|x| orient2d(p, q, x));
    !(sides.iter().all(|&s| s != Orientation::Ccw) || sides.iter().all(|&s| s != Orientation::Cw))
}

/// Do two counter-clockwise triangles share an interior point?
fn interiors_meet(s: [Point2; 3], t: [Point2; 3]) -> bool {
    let apart = |s: [Point2; 3], t: [Point2; 3]| {
        (0..3).any(|k| {
            let (u, v) = (s[k], s[(k + 1) % 3]);
            t.iter().all(|&x| orient2d(u, v, x) != Orientation::Ccw)
        })
    };
    !(apart(s, t) || apart(t, s))
}

/// `Ok` when the counter-clockwise `triangles` (indices into the rings flattened in order)
/// tile the polygon of `rings` (ring 0 outer, the others holes, either orientation):
/// every triangle strictly counter-clockwise, inside the polygon (no boundary edge meets its
/// interior, and its centroid is inside by an exact even–odd count), no two overlapping, and
/// the areas summing to the polygon's area exactly (|area of ring 0| minus the holes').
/// Edges of rings without area are not boundary, and an edge and a copy of it in the other
/// direction (a zero-width spike) cancel. Otherwise the first violation, as a phrase.
///
/// O(t·(t + E)) predicate calls plus O(t·E) big-integer products: for small inputs.
///
/// # Panics
/// On non-finite coordinates.
///
/// ```
/// use tessera_testing::oracle_polygon::tiles;
/// let outer = vec![[0.0, 0.0], [3.0, 0.0], [3.0, 3.0], [0.0, 3.0]];
/// let hole = vec![[1.0, 1.0], [1.0, 2.0], [2.0, 2.0], [2.0, 1.0]];
/// let tris = tessera::polygon::triangulate(&[outer.clone(), hole.clone()]).unwrap();
/// assert!(tiles(&[outer.clone(), hole], &tris).is_ok());
/// assert!(tiles(&[outer], &tris).is_err()); // without the hole, the area is short by 1
/// ```
pub fn tiles(rings: &[Vec<Point2>], triangles: &[[u32; 3]]) -> Result<(), String> {
    let flat: Vec<Point2> = rings.iter().flatten().copied().collect();
    let mut tris: Vec<[Point2; 3]> = Vec::with_capacity(triangles.len());
    for (t, tr) in triangles.iter().enumerate() {
        if tr.iter().any(|&v| v as usize >= flat.len()) {
            return Err(format!("triangle {t} {tr:?} names a missing vertex"));
        }
        let p = tr.map(|v| flat[v as usize]);
        if orient2d(p[0], p[1], p[2]) != Orientation::Ccw {
            return Err(format!("triangle {t} {tr:?} is not counter-clockwise"));
        }
        tris.push(p);
    }
    // The boundary: edges of rings with area, less edges traversed both ways.
    let rings: Vec<Vec<Point2>> = rings.iter().map(|r| without_repeats(r)).collect();
    let mut boundary: Vec<(Point2, Point2)> = Vec::new();
    let mut polygon_area = BigInt::zero();
    for (k, r) in rings.iter().enumerate() {
        let area = ring_area2(r);
        if area.is_zero() {
            continue;
        }
        if k == 0 {
            polygon_area += area.abs();
        } else {
            polygon_area -= area.abs();
        }
        boundary.extend((0..r.len()).map(|i| (r[i], r[(i + 1) % r.len()])));
    }
    // An edge and a reverse copy cancel, one for one (a spike a → b → a leaves nothing; a
    // segment run forward, back and forward again leaves one forward edge).
    let mut cancelled = vec![false; boundary.len()];
    for i in 0..boundary.len() {
        if cancelled[i] {
            continue;
        }
        let (a, b) = boundary[i];
        if let Some(j) =
            (0..boundary.len()).find(|&j| !cancelled[j] && j != i && boundary[j] == (b, a))
        {
            cancelled[i] = true;
            cancelled[j] = true;
        }
    }
    let boundary: Vec<(Point2, Point2)> = boundary
        .into_iter()
        .zip(cancelled)
        .filter(|&(_, gone)| !gone)
        .map(|(e, _)| e)
        .collect();
    let mut total = BigInt::zero();
    for (t, &p) in tris.iter().enumerate() {
        let corners = p.map(big2);
        total += cross_big(&corners[0], &corners[1], &corners[2]);
        if let Some(&(a, b)) = boundary
            .iter()
            .find(|&&(a, b)| meets_open_triangle(a, b, p))
        {
            return Err(format!(
                "boundary edge {a:?}-{b:?} crosses triangle {t} {:?}",
                triangles[t]
            ));
        }
        if !centroid_inside(&boundary, &corners) {
            return Err(format!(
                "triangle {t} {:?} is outside the polygon",
                triangles[t]
            ));
        }
        for (s, &q) in tris.iter().enumerate().skip(t + 1) {
            if interiors_meet(p, q) {
                return Err(format!(
                    "triangles {t} {:?} and {s} {:?} overlap",
                    triangles[t], triangles[s]
                ));
            }
        }
    }
    if total != polygon_area {
        return Err(format!(
            "the triangles' area is {} of the polygon's (2^-2148 units)",
            if total < polygon_area {
                "short"
            } else {
                "in excess"
            }
        ));
    }
    Ok(())
}

/// Is the centroid of the triangle with exact corners `c` inside the polygon bounded by
/// `boundary`? Even–odd count of the edges crossing the ray to +x, in coordinates scaled
/// by 3 so the centroid is an integer point; the half-open rule on y counts each vertex once.
fn centroid_inside(boundary: &[(Point2, Point2)], c: &[[BigInt; 2]; 3]) -> bool {
    let g = [
        &c[0][0] + &c[1][0] + &c[2][0],
        &c[0][1] + &c[1][1] + &c[2][1],
    ];
    let three = BigInt::from(3);
    let mut odd = false;
    for &(u, v) in boundary {
        let (u, v) = (big2(u), big2(v));
        let (u, v) = (
            [&u[0] * &three, &u[1] * &three],
            [&v[0] * &three, &v[1] * &three],
        );
        if (u[1] > g[1]) == (v[1] > g[1]) {
            continue;
        }
        // The crossing's x minus g's x, times (v.y − u.y): positive when the crossing is to
        // the right of g.
        let dy = &v[1] - &u[1];
        let right = (&u[0] - &g[0]) * &dy + (&g[1] - &u[1]) * (&v[0] - &u[0]);
        if right.sign() == dy.sign() {
            odd = !odd;
        }
    }
    odd
}

/// Is `p` in the closed polygon of `rings` (even–odd over all rings, or on an edge)? Exact.
///
/// ```
/// use tessera_testing::oracle_polygon::contains;
/// let sq = vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
/// assert!(contains(&[sq.clone()], [1.0, 1.0]) && contains(&[sq.clone()], [2.0, 1.0]));
/// assert!(!contains(&[sq], [2.5, 1.0]));
/// ```
pub fn contains(rings: &[Vec<Point2>], p: Point2) -> bool {
    let on_edge = rings
        .iter()
        .any(|r| (0..r.len()).any(|i| on_segment(r[i], r[(i + 1) % r.len()], p)));
    on_edge || inside_rings(rings, p)
}

/// The distance from `p` to the nearest edge of `rings` (rounded; `f64::INFINITY` for no
/// edge): a tolerance for points that are constructions.
///
/// ```
/// let sq = vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
/// assert_eq!(tessera_testing::oracle_polygon::boundary_distance(&[sq], [1.0, 3.0]), 1.0);
/// ```
pub fn boundary_distance(rings: &[Vec<Point2>], p: Point2) -> f64 {
    // Scaled by a power of two so that the products below neither overflow nor underflow.
    let size = rings
        .iter()
        .flatten()
        .chain([&p])
        .fold(0.0f64, |m, q| m.max(q[0].abs()).max(q[1].abs()));
    if !(size > 0.0 && size.is_finite()) {
        return f64::INFINITY;
    }
    let k = size.log2().floor() as i32;
    let (down, up) = (2f64.powi(-k / 2), 2f64.powi(-(k - k / 2)));
    let s = |q: Point2| [q[0] * down * up, q[1] * down * up];
    let p = s(p);
    let seg = |a: Point2, b: Point2| {
        let (a, b) = (s(a), s(b));
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len2 = dx * dx + dy * dy;
        let t = if len2 > 0.0 {
            (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (p[0] - (a[0] + t * dx)).hypot(p[1] - (a[1] + t * dy))
    };
    let d = rings
        .iter()
        .flat_map(|r| (0..r.len()).map(move |i| seg(r[i], r[(i + 1) % r.len()])))
        .fold(f64::INFINITY, f64::min);
    d / down / up
}
