//! Brute-force oracles for the distance graphs: the minimum spanning tree by Prim in O(n²),
//! nearest and k nearest sites by a full scan, and the proximity graphs (Gabriel, relative
//! neighbourhood, β-skeletons) straight from their definitions in O(n³). Every distance and
//! region test is exact big-integer arithmetic ([`crate::exact`]), independent of the
//! library's predicates. Ties are broken by index, as the library documents.
//!
//! ```
//! use tessera_testing::oracle_graph;
//! let pts = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0], [1.0, 1.0]];
//! assert_eq!(oracle_graph::emst(&pts).len(), 4);
//! assert_eq!(oracle_graph::nearest(&pts, [1.9, 0.2]), 1);
//! assert_eq!(oracle_graph::skeleton(&pts, 1.0, false), tessera::proximity::gabriel(&pts).unwrap());
//! ```

use crate::exact::{big, big2};
use num_bigint::BigInt;
use std::cmp::Ordering;
use tessera::Point2;

/// Squared distance of exact images (units of 2⁻²¹⁴⁸).
fn dist2(p: &[BigInt; 2], q: &[BigInt; 2]) -> BigInt {
    let (dx, dy) = (&p[0] - &q[0], &p[1] - &q[1]);
    &dx * &dx + &dy * &dy
}

/// The smallest index of each distinct point, in index order.
///
/// ```
/// let d = tessera_testing::oracle_graph::distinct(&[[0.0, 0.0], [1.0, 0.0], [-0.0, 0.0]]);
/// assert_eq!(d, vec![0, 1]);
/// ```
pub fn distinct(points: &[Point2]) -> Vec<u32> {
    let mut out: Vec<u32> = Vec::new();
    for (i, &p) in points.iter().enumerate() {
        if !out.iter().any(|&j| points[j as usize] == p) {
            out.push(i as u32);
        }
    }
    out
}

/// The minimum spanning tree of all `points` (duplicates included) under the total order
/// "exact length, then the index pair `[i, j]` (`i < j`)": the one tree Kruskal gives in
/// that order, and the one [`tessera::emst`] documents. Prim's algorithm, O(n²) exact
/// comparisons; the edges sorted by that order.
///
/// # Panics
/// On non-finite coordinates.
///
/// ```
/// let pts = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 0.0]];
/// assert_eq!(tessera_testing::oracle_graph::emst(&pts), vec![[1, 3], [0, 1], [0, 2]]);
/// ```
pub fn emst(points: &[Point2]) -> Vec<[u32; 2]> {
    let n = points.len();
    if n < 2 {
        return Vec::new();
    }
    let p: Vec<[BigInt; 2]> = points.iter().map(|&q| big2(q)).collect();
    let key = |i: usize, j: usize| {
        let (a, b) = (i.min(j), i.max(j));
        (dist2(&p[a], &p[b]), [a as u32, b as u32])
    };
    let mut in_tree = vec![false; n];
    in_tree[0] = true;
    let mut best: Vec<(BigInt, [u32; 2])> = (0..n).map(|v| key(0, v)).collect();
    let mut edges = Vec::with_capacity(n - 1);
    for _ in 1..n {
        let v = (0..n)
            .filter(|&v| !in_tree[v])
            .min_by(|&a, &b| best[a].cmp(&best[b]))
            .expect("a vertex outside the tree remains while fewer than n - 1 edges are chosen");
        in_tree[v] = true;
        edges.push(best[v].clone());
        for w in 0..n {
            if !in_tree[w] {
                let k = key(v, w);
                if k < best[w] {
                    best[w] = k;
                }
            }
        }
    }
    edges.sort();
    edges.into_iter().map(|(_, e)| e).collect()
}

/// The exact squared lengths of `edges`, sorted: equal for every minimum spanning tree.
///
/// ```
/// use tessera_testing::oracle_graph::edge_lengths;
/// let pts = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
/// assert_eq!(edge_lengths(&pts, &[[0, 1], [0, 2]]), edge_lengths(&pts, &[[0, 2], [0, 1]]));
/// ```
pub fn edge_lengths(points: &[Point2], edges: &[[u32; 2]]) -> Vec<BigInt> {
    let mut out: Vec<BigInt> = edges
        .iter()
        .map(|e| dist2(&big2(points[e[0] as usize]), &big2(points[e[1] as usize])))
        .collect();
    out.sort();
    out
}

/// The sites in order of (exact distance to `q`, index), duplicates included: the nearest
/// first, and the k nearest distinct sites the first k of [`distinct`] in this order.
///
/// ```
/// let sites = [[0.0, 0.0], [2.0, 0.0], [1.0, 0.0]];
/// assert_eq!(tessera_testing::oracle_graph::by_distance(&sites, [1.9, 0.0]), vec![1, 2, 0]);
/// ```
pub fn by_distance(sites: &[Point2], q: Point2) -> Vec<u32> {
    let q = big2(q);
    let d: Vec<BigInt> = sites.iter().map(|&s| dist2(&big2(s), &q)).collect();
    let mut order: Vec<u32> = (0..sites.len() as u32).collect();
    order.sort_by(|&a, &b| d[a as usize].cmp(&d[b as usize]).then(a.cmp(&b)));
    order
}

/// The nearest site to `q`, the smallest index among equidistant ones.
///
/// # Panics
/// When `sites` is empty or a coordinate is not finite.
///
/// ```
/// let sites = [[0.0, 0.0], [2.0, 0.0]];
/// assert_eq!(tessera_testing::oracle_graph::nearest(&sites, [1.0, 5.0]), 0);
/// ```
pub fn nearest(sites: &[Point2], q: Point2) -> u32 {
    by_distance(sites, q)[0]
}

/// The `k` nearest distinct sites to `q` (the smallest index of each point), nearest first,
/// ties by index: `min(k, distinct)` of them.
///
/// # Panics
/// On non-finite coordinates.
///
/// ```
/// let sites = [[0.0, 0.0], [2.0, 0.0], [0.0, 0.0], [5.0, 0.0]];
/// assert_eq!(tessera_testing::oracle_graph::k_nearest(&sites, [1.0, 0.0], 5), vec![0, 1, 3]);
/// ```
pub fn k_nearest(sites: &[Point2], q: Point2, k: usize) -> Vec<u32> {
    let kept = distinct(sites);
    by_distance(sites, q)
        .into_iter()
        .filter(|i| kept.binary_search(i).is_ok())
        .take(k)
        .collect()
}

/// Is `r` in the region of the pair `p, q` for the β-skeleton (the regions of
/// [`tessera::proximity::beta_skeleton`]): β < 1 the closed lens (angle prq ≥ π − arcsin β),
/// β = 1 the closed diametral disk, β > 1 the open lune (`lune`) or the open union of the two
/// disks of diameter β·|pq| through p and q (angle prq > arcsin(1/β)). All exact: polynomial
/// inequalities in the coordinates' and β's images, each side scaled to the same degree.
fn in_region(p: &[BigInt; 2], q: &[BigInt; 2], r: &[BigInt; 2], beta: &BigInt, lune: bool) -> bool {
    let one = BigInt::from(1) << crate::exact::SHIFT;
    let (u, v) = (
        [&p[0] - &r[0], &p[1] - &r[1]],
        [&q[0] - &r[0], &q[1] - &r[1]],
    );
    let dot = &u[0] * &v[0] + &u[1] * &v[1];
    let zero = BigInt::from(0);
    match beta.cmp(&one) {
        Ordering::Equal => dot <= zero,
        Ordering::Less => {
            // Obtuse (or straight) at r, and sin(prq) ≤ β: cross² ≤ β² |u|² |v|².
            let cr = &u[0] * &v[1] - &u[1] * &v[0];
            let (uu, vv) = (&u[0] * &u[0] + &u[1] * &u[1], &v[0] * &v[0] + &v[1] * &v[1]);
            dot <= zero && &cr * &cr * &one * &one <= beta * beta * uu * vv
        }
        Ordering::Greater if lune => {
            // |2(r − p) − β(q − p)|² < β² |q − p|², and the same with p and q swapped.
            let d2 = dist2(p, q);
            let in_disk = |a: &[BigInt; 2], b: &[BigInt; 2]| {
                let w = [
                    ((&r[0] - &a[0]) * 2 * &one) - beta * (&b[0] - &a[0]),
                    ((&r[1] - &a[1]) * 2 * &one) - beta * (&b[1] - &a[1]),
                ];
                &w[0] * &w[0] + &w[1] * &w[1] < beta * beta * &d2
            };
            in_disk(p, q) && in_disk(q, p)
        }
        Ordering::Greater => {
            // Angle prq > arcsin(1/β): right or obtuse, or sin² > 1/β².
            let cr = &u[0] * &v[1] - &u[1] * &v[0];
            let (uu, vv) = (&u[0] * &u[0] + &u[1] * &u[1], &v[0] * &v[0] + &v[1] * &v[1]);
            dot <= zero || beta * beta * &cr * &cr > uu * vv * &one * &one
        }
    }
}

/// The β-skeleton by definition: the pairs `[i, j]` (`i < j`, distinct points, smallest
/// indices) whose region (see [`tessera::proximity::beta_skeleton`]; `lune` chooses the
/// lune-based family for β > 1) holds no other distinct point; sorted. β = 1 is the Gabriel
/// graph, β = 2 with the lune the relative neighbourhood graph. O(n³).
///
/// # Panics
/// On non-finite coordinates, or β negative or not finite.
///
/// ```
/// use tessera_testing::oracle_graph::skeleton;
/// let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
/// assert_eq!(skeleton(&sq, 1.0, true), vec![[0, 1], [0, 3], [1, 2], [2, 3]]);
/// ```
pub fn skeleton(points: &[Point2], beta: f64, lune: bool) -> Vec<[u32; 2]> {
    assert!(beta.is_finite() && beta >= 0.0, "skeleton: beta {beta}");
    let ids = distinct(points);
    let p: Vec<[BigInt; 2]> = ids.iter().map(|&i| big2(points[i as usize])).collect();
    let b = big(beta);
    let mut out = Vec::new();
    for x in 0..ids.len() {
        for y in x + 1..ids.len() {
            let empty = (0..ids.len())
                .filter(|&z| z != x && z != y)
                .all(|z| !in_region(&p[x], &p[y], &p[z], &b, lune));
            if empty {
                out.push([ids[x], ids[y]]);
            }
        }
    }
    out.sort_unstable();
    out
}
