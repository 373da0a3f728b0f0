//! Brute-force triangulation oracles for small inputs (no speed, obviously correct).

use tessera::predicates::{incircle, orient2d, CircleSide, Orientation};
use tessera::triangulation::Triangulation;
use tessera::Point2;

/// Whether every triangle of `tri` has an empty circumcircle: no input point strictly inside
/// (exact [`incircle`]). Points on the circle are allowed (cocircular sets). O(n·t).
///
/// ```
/// use tessera::triangulation::{Triangulation, NONE};
/// use tessera_testing::oracle_tri::is_delaunay;
/// let pts = [[0.0, 0.0], [2.0, -0.5], [4.0, 0.0], [2.0, 0.5]];
/// let long = Triangulation::from_parts(
///     4, vec![[0, 1, 2], [0, 2, 3]], vec![NONE, NONE, 3, 2, NONE, NONE], vec![1, 2, 3, 0], vec![]);
/// assert!(!is_delaunay(&pts, &long));
/// ```
pub fn is_delaunay(points: &[Point2], tri: &Triangulation) -> bool {
    tri.triangles().iter().all(|&[a, b, c]| {
        let (a, b, c) = (points[a as usize], points[b as usize], points[c as usize]);
        points
            .iter()
            .all(|&p| incircle(a, b, c, p) != CircleSide::Inside)
    })
}

/// The Delaunay triangles of `points` in general position (no four distinct points
/// cocircular, duplicates allowed: the smallest index of each copy is used), by brute
/// force: every counter-clockwise triple of distinct points whose circle has no point
/// strictly inside or on it. Returned canonical (see [`canonical`]). With cocircular
/// points some Delaunay triangles are missing (those with a fourth point on the circle).
/// O(n⁴).
///
/// ```
/// use tessera_testing::oracle_tri::delaunay_triangles;
/// let pts = [[0.0, 0.0], [2.0, -0.5], [4.0, 0.0], [2.0, 0.5]];
/// assert_eq!(delaunay_triangles(&pts), vec![[0, 1, 3], [1, 2, 3]]);
/// ```
pub fn delaunay_triangles(points: &[Point2]) -> Vec<[u32; 3]> {
    let dups = tessera::input::duplicates(points);
    let mut dropped = vec![false; points.len()];
    for &[d, _] in &dups {
        dropped[d as usize] = true;
    }
    let ids: Vec<usize> = (0..points.len()).filter(|&i| !dropped[i]).collect();
    let mut out = Vec::new();
    for (x, &i) in ids.iter().enumerate() {
        for (y, &j) in ids.iter().enumerate().skip(x + 1) {
            for &k in ids.iter().skip(y + 1) {
                let (a, b, c) = match orient2d(points[i], points[j], points[k]) {
                    Orientation::Ccw => (i, j, k),
                    Orientation::Cw => (i, k, j),
                    Orientation::Collinear => continue,
                };
                let empty = ids.iter().all(|&m| {
                    m == a
                        || m == b
                        || m == c
                        || incircle(points[a], points[b], points[c], points[m])
                            == CircleSide::Outside
                });
                if empty {
                    out.push([a as u32, b as u32, c as u32]);
                }
            }
        }
    }
    canonical(&out)
}

/// Triangles in a canonical form for comparison: each rotated so its smallest index comes
/// first (orientation kept), then sorted.
///
/// ```
/// use tessera_testing::oracle_tri::canonical;
/// assert_eq!(canonical(&[[5, 1, 2], [3, 0, 4]]), vec![[0, 4, 3], [1, 2, 5]]);
/// ```
pub fn canonical(triangles: &[[u32; 3]]) -> Vec<[u32; 3]> {
    let mut out: Vec<[u32; 3]> = triangles
        .iter()
        .map(|&[a, b, c]| {
            if a <= b && a <= c {
                [a, b, c]
            } else if b <= a && b <= c {
                [b, c, a]
            } else {
                [c, a, b]
            }
        })
        .collect();
    out.sort_unstable();
    out
}

/// Whether `triangles` is a triangulation of `points` by brute force, independently of
/// the half-edge structure and of [`tessera::validate`]: every triangle strictly
/// counter-clockwise on kept (smallest-index) copies of distinct points, every distinct point
/// a vertex, no distinct point in a closed triangle it is not a vertex of, interiors
/// pairwise disjoint (a separating edge line for every pair), and t = 2n − 2 − h with h from
/// [`oracle2::hull`](super::oracle2::hull) with collinear points. (Interior-disjoint empty
/// triangles on all points extend to a triangulation, which has exactly 2n − 2 − h
/// triangles, so the count forces them to cover the hull.) With no triangles: the distinct
/// points are collinear. O(t² + n·t + n³).
///
/// ```
/// use tessera_testing::oracle_tri::is_triangulation;
/// let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
/// assert!(is_triangulation(&sq, &[[0, 1, 2], [0, 2, 3]]));
/// assert!(!is_triangulation(&sq, &[[0, 1, 2], [0, 1, 3]]));
/// assert!(!is_triangulation(&sq, &[[0, 1, 2]]));
/// ```
pub fn is_triangulation(points: &[Point2], triangles: &[[u32; 3]]) -> bool {
    let n = points.len();
    let dups = tessera::input::duplicates(points);
    let mut dropped = vec![false; n];
    for &[d, _] in &dups {
        dropped[d as usize] = true;
    }
    let ids: Vec<usize> = (0..n).filter(|&i| !dropped[i]).collect();
    if triangles.is_empty() {
        return match ids.as_slice() {
            [] | [_] | [_, _] => true,
            [a, b, rest @ ..] => rest
                .iter()
                .all(|&c| orient2d(points[*a], points[*b], points[c]) == Orientation::Collinear),
        };
    }
    let mut used = vec![false; n];
    for t in triangles {
        if t.iter().any(|&v| v as usize >= n || dropped[v as usize]) {
            return false;
        }
        let [a, b, c] = t.map(|v| points[v as usize]);
        if orient2d(a, b, c) != Orientation::Ccw {
            return false;
        }
        for &v in t {
            used[v as usize] = true;
        }
    }
    if ids.iter().any(|&i| !used[i]) {
        return false;
    }
    let closed_contains = |t: &[u32; 3], p: Point2| {
        let [a, b, c] = t.map(|v| points[v as usize]);
        [(a, b), (b, c), (c, a)]
            .iter()
            .all(|&(u, v)| orient2d(u, v, p) != Orientation::Cw)
    };
    for t in triangles {
        for &i in &ids {
            if !t.contains(&(i as u32)) && closed_contains(t, points[i]) {
                return false;
            }
        }
    }
    // An edge line of one triangle with the other weakly on its outer side.
    let separates = |t: &[u32; 3], u: &[u32; 3]| {
        (0..3).any(|k| {
            let (a, b) = (points[t[k] as usize], points[t[(k + 1) % 3] as usize]);
            u.iter()
                .all(|&v| orient2d(a, b, points[v as usize]) != Orientation::Ccw)
        })
    };
    for (x, t) in triangles.iter().enumerate() {
        for u in &triangles[x + 1..] {
            if !separates(t, u) && !separates(u, t) {
                return false;
            }
        }
    }
    let h = super::oracle2::hull(points, true).len();
    triangles.len() + 2 + h == 2 * ids.len()
}
