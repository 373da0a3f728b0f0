//! The greedy triangulation: the plane straight-line graph grown by adding the shortest edge
//! that crosses no edge already taken.

use std::cmp::Ordering;

use super::{collinear_case, finish, prepare};
use crate::hash::FastSet;
use crate::hull::{convex_hull_with, Algorithm, HullOptions};
use crate::predicates::{cmp_dist2, dot_sign, orient2d, Orientation};
use crate::{Error, Triangulation};

/// The largest number of distinct points [`triangulate`] accepts: all n(n − 1)/2 pairs are
/// sorted (16 bytes each while sorting, about 200 MB at the limit).
pub const MAX_POINTS: usize = 5000;

/// The greedy triangulation of `points`.
///
/// All pairs of distinct points are sorted by exact length (`cmp_dist2`), ties by the pair of
/// indices `(smaller, larger)` in increasing lexicographic order; each pair in turn is taken
/// when its segment meets no taken segment except at a shared endpoint (exact orient2d and
/// coordinate comparisons; a segment through another point, or overlapping a taken one,
/// conflicts). The result is the maximal plane straight-line graph, a triangulation, so the
/// scan stops once it holds 3n − 3 − h edges.
///
/// The sort is a floating-point key sort whose near-ties are re-sorted exactly. Candidate
/// pruning keeps it exact: at each endpoint the taken edges closest in angle on either side
/// are found; when they close a triangle whose far side the candidate crosses, the candidate
/// is rejected without scanning the edge list, and a vertex surrounded by taken triangles
/// rejects every later candidate at once. O(n² log n) time for the sort plus O(n) scans for
/// the few survivors, O(n²) memory; limited to [`MAX_POINTS`] distinct points (about 4 s at
/// the limit for uniform points).
/// Triangles counter-clockwise; hull counter-clockwise from the lowest point with every
/// collinear boundary point; duplicates merged into the smallest index; all collinear: no
/// triangles.
///
/// # Errors
/// [`Error::TooFewPoints`] for an empty input, [`Error::NonFinite`] for NaN or infinite
/// coordinates, [`Error::TooManyPoints`] past `u32`, [`Error::InvalidArgument`] for more than
/// [`MAX_POINTS`] distinct points.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// // A thin rhombus: the short diagonal 1-3 wins over the long one 0-2.
/// let pts = [[0.0, 0.0], [2.0, -0.5], [4.0, 0.0], [2.0, 0.5]];
/// let t = tessera::triangulate::greedy::triangulate(&pts)?;
/// assert_eq!(t.triangles().len(), 2);
/// assert!(t.triangles().iter().all(|tri| tri.contains(&1) && tri.contains(&3)));
/// # Ok(())
/// # }
/// ```
pub fn triangulate(points: &[[f64; 2]]) -> Result<Triangulation, Error> {
    let prep = prepare(points)?;
    if let Some(t) = collinear_case(points, &prep) {
        return Ok(t);
    }
    let m = prep.distinct.len();
    if m > MAX_POINTS {
        return Err(Error::InvalidArgument {
            what: format!(
                "the greedy triangulation supports at most {MAX_POINTS} distinct points, {m} given"
            ),
        });
    }
    let h = convex_hull_with(
        points,
        HullOptions {
            algorithm: Algorithm::Auto,
            keep_collinear: true,
        },
    )?
    .len();
    let target = 3 * m - 3 - h;
    let edges = greedy_edges(points, &prep.distinct, target);
    let triangles = faces(points, &edges);
    Ok(finish(points, prep, triangles))
}

/// The taken edges, as [`edge_key`]s.
type EdgeSet = FastSet<u64>;

/// The key of the undirected edge `a b`.
fn edge_key(a: u32, b: u32) -> u64 {
    (u64::from(a.min(b)) << 32) | u64::from(a.max(b))
}

/// All pairs of `ids` (increasing indices) in the exact greedy order: by `cmp_dist2`, ties
/// by `(smaller, larger)` index.
///
/// The pairs are sorted by their floating-point squared length first (a plain integer sort
/// of the non-negative keys' bits), then every maximal run of keys that could be out of order
/// (consecutive keys within the rounding bound of each other) is re-sorted with the exact
/// comparison. Keys further apart than the bound are ordered correctly by the approximation,
/// so the result equals the exact sort.
fn sorted_pairs(points: &[[f64; 2]], ids: &[u32]) -> Vec<[u32; 2]> {
    let p = |i: u32| points[i as usize];
    // Keys are computed for the set scaled by a power of two that brings its extent near 1:
    // the scaling is exact (barring underflow, covered by the bound below), so the keys keep
    // their relative accuracy at the 1e-300 and 1e300 scales instead of underflowing or
    // overflowing into one huge exact re-sort.
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for &i in ids {
        for c in 0..2 {
            lo[c] = lo[c].min(p(i)[c]);
            hi[c] = hi[c].max(p(i)[c]);
        }
    }
    let extent = (hi[0] - lo[0]).max(hi[1] - lo[1]);
    let scale = if extent > 0.0 && extent.is_finite() {
        let k = (-extent.log2().floor()).clamp(-1000.0, 1000.0) as i64;
        f64::from_bits(((1023 + k) as u64) << 52)
    } else {
        1.0
    };
    let key = |a: u32, b: u32| {
        let dx = (p(a)[0] - p(b)[0]) * scale;
        let dy = (p(a)[1] - p(b)[1]) * scale;
        dx * dx + dy * dy
    };
    let mut keyed: Vec<(u64, [u32; 2])> = Vec::with_capacity(ids.len() * (ids.len() - 1) / 2);
    for (k, &a) in ids.iter().enumerate() {
        for &b in &ids[k + 1..] {
            // Non-negative (or +infinity on overflow): the bit patterns sort like the values.
            keyed.push((key(a, b).to_bits(), [a, b]));
        }
    }
    keyed.sort_unstable();
    // |key − exact·scale²| ≤ 4u·exact·scale² plus underflow (far below MIN_POSITIVE); 1e-14
    // leaves room.
    // Overflowed keys (+inf) all chain together and get the exact sort.
    let close = |lo: f64, hi: f64| hi <= lo * (1.0 + 1e-14) + f64::MIN_POSITIVE || lo.is_infinite();
    let exact = |x: &(u64, [u32; 2]), y: &(u64, [u32; 2])| {
        let (x, y) = (x.1, y.1);
        cmp_dist2(p(x[0]), p(x[1]), p(y[0]), p(y[1])).then_with(|| x.cmp(&y))
    };
    let mut start = 0;
    for i in 1..=keyed.len() {
        let end =
            i == keyed.len() || !close(f64::from_bits(keyed[i - 1].0), f64::from_bits(keyed[i].0));
        if end {
            if i - start > 1 {
                keyed[start..i].sort_unstable_by(exact);
            }
            start = i;
        }
    }
    keyed.into_iter().map(|(_, pair)| pair).collect()
}

/// The greedy edge set over `ids` (increasing indices), stopping at `target` edges.
fn greedy_edges(points: &[[f64; 2]], ids: &[u32], target: usize) -> Vec<[u32; 2]> {
    let p = |i: u32| points[i as usize];
    let pairs = sorted_pairs(points, ids);
    let mut adj: Vec<Vec<u32>> = vec![Vec::new(); points.len()];
    let mut set = EdgeSet::default();
    let mut edges: Vec<[u32; 2]> = Vec::with_capacity(target);
    // A vertex enclosed by its taken triangles (consecutive neighbours joined, angles below
    // π): every later segment from it crosses or touches the link cycle. It cannot end inside
    // a star triangle v x y instead, since such a point is nearer to v than x or y is, while
    // candidates come in non-decreasing length. `dirty`: it gained an edge since the last
    // closure check.
    let mut closed = vec![false; points.len()];
    let mut dirty = vec![false; points.len()];
    for [a, b] in pairs {
        if edges.len() >= target {
            break;
        }
        if closed[a as usize] || closed[b as usize] {
            continue;
        }
        let mut blocked = false;
        for (u, v) in [(a, b), (b, a)] {
            if wedge_blocks(points, &adj, &set, u, v) {
                blocked = true;
                if dirty[u as usize] {
                    dirty[u as usize] = false;
                    closed[u as usize] = enclosed(points, &adj[u as usize], &set, u);
                }
                break;
            }
        }
        if blocked {
            continue;
        }
        if edges
            .iter()
            .any(|&[c, d]| conflicts(p(a), p(b), p(c), p(d), [a, b], [c, d]))
        {
            continue;
        }
        adj[a as usize].push(b);
        adj[b as usize].push(a);
        dirty[a as usize] = true;
        dirty[b as usize] = true;
        set.insert(edge_key(a, b));
        edges.push([a, b]);
    }
    edges
}

/// Whether the taken edges at `v`, in angular order, close a triangle in every consecutive
/// pair with an angle below π: then `v` is interior to the union of those triangles.
fn enclosed(points: &[[f64; 2]], nbrs: &[u32], set: &EdgeSet, v: u32) -> bool {
    if nbrs.len() < 3 {
        return false;
    }
    let mut list = nbrs.to_vec();
    sort_around(points, v, &mut list);
    let o = points[v as usize];
    (0..list.len()).all(|k| {
        let (x, y) = (list[k], list[(k + 1) % list.len()]);
        orient2d(o, points[x as usize], points[y as usize]) == Orientation::Ccw
            && set.contains(&edge_key(x, y))
    })
}

/// Sorts `list` counter-clockwise around `v` from the direction +x (exact; the directions
/// are pairwise distinct in a plane graph).
fn sort_around(points: &[[f64; 2]], v: u32, list: &mut [u32]) {
    let o = points[v as usize];
    let p = |i: u32| points[i as usize];
    // Upper half-plane (angle [0, π)) first.
    let half = |w: [f64; 2]| !(w[1] > o[1] || (w[1] == o[1] && w[0] > o[0]));
    list.sort_unstable_by(|&i, &j| {
        let (pi, pj) = (p(i), p(j));
        half(pi)
            .cmp(&half(pj))
            .then_with(|| match orient2d(o, pi, pj) {
                Orientation::Ccw => Ordering::Less,
                Orientation::Cw => Ordering::Greater,
                Orientation::Collinear => Ordering::Equal,
            })
    });
}

/// Angle class of `w` seen from `a`, measured counter-clockwise from the direction `a → b`:
/// 0 for (0, π), 1 for exactly π, 2 for (π, 2π); `None` on the ray `a → b` itself.
fn class(a: [f64; 2], b: [f64; 2], w: [f64; 2]) -> Option<u8> {
    match orient2d(a, b, w) {
        Orientation::Ccw => Some(0),
        Orientation::Cw => Some(2),
        Orientation::Collinear => {
            if dot_sign(a, b, a, w) == Ordering::Greater {
                None
            } else {
                Some(1)
            }
        }
    }
}

/// A sufficient (not necessary) exact test that segment `a b` meets a taken edge: a taken edge
/// along the ray `a → b`, or the two taken edges at `a` angularly closest around `a → b`
/// close a triangle `a x y` (taken edge `x y`, angle below π) whose side `x y` separates `a`
/// from `b`.
fn wedge_blocks(points: &[[f64; 2]], adj: &[Vec<u32>], set: &EdgeSet, a: u32, b: u32) -> bool {
    let p = |i: u32| points[i as usize];
    let (pa, pb) = (p(a), p(b));
    // (class, vertex) of the first neighbour counter-clockwise and clockwise from a → b.
    let mut ccw: Option<(u8, u32)> = None;
    let mut cw: Option<(u8, u32)> = None;
    for &w in &adj[a as usize] {
        let Some(cl) = class(pa, pb, p(w)) else {
            // A taken edge along the ray: the candidate overlaps it or passes through w.
            return true;
        };
        let before = |other: Option<(u8, u32)>, first: bool| match other {
            None => true,
            Some((oc, ov)) => {
                if oc != cl {
                    (cl < oc) == first
                } else {
                    // Same open half-plane (class 1 holds one direction at most).
                    let turn = orient2d(pa, p(w), p(ov)) == Orientation::Ccw;
                    turn == first
                }
            }
        };
        if before(ccw, true) {
            ccw = Some((cl, w));
        }
        if before(cw, false) {
            cw = Some((cl, w));
        }
    }
    let (Some((_, x)), Some((_, y))) = (ccw, cw) else {
        return false;
    };
    if x == y || orient2d(pa, p(y), p(x)) != Orientation::Ccw {
        return false;
    }
    set.contains(&edge_key(x, y)) && orient2d(p(y), p(x), pb) == Orientation::Cw
}

/// Whether the closed segments `a b` and `c d` meet anywhere except at a shared endpoint.
fn conflicts(
    a: [f64; 2],
    b: [f64; 2],
    c: [f64; 2],
    d: [f64; 2],
    ab: [u32; 2],
    cd: [u32; 2],
) -> bool {
    // A shared endpoint s: the segments conflict only when they leave s in the same direction.
    let shared = if ab[0] == cd[0] {
        Some((a, b, d))
    } else if ab[0] == cd[1] {
        Some((a, b, c))
    } else if ab[1] == cd[0] {
        Some((b, a, d))
    } else if ab[1] == cd[1] {
        Some((b, a, c))
    } else {
        None
    };
    if let Some((s, x, y)) = shared {
        return orient2d(s, x, y) == Orientation::Collinear
            && dot_sign(s, x, s, y) == Ordering::Greater;
    }
    let o1 = orient2d(a, b, c);
    let o2 = orient2d(a, b, d);
    let o3 = orient2d(c, d, a);
    let o4 = orient2d(c, d, b);
    let opposite = |u: Orientation, v: Orientation| {
        matches!(
            (u, v),
            (Orientation::Ccw, Orientation::Cw) | (Orientation::Cw, Orientation::Ccw)
        )
    };
    if opposite(o1, o2) && opposite(o3, o4) {
        return true;
    }
    (o1 == Orientation::Collinear && within(a, b, c))
        || (o2 == Orientation::Collinear && within(a, b, d))
        || (o3 == Orientation::Collinear && within(c, d, a))
        || (o4 == Orientation::Collinear && within(c, d, b))
}

/// For `q` on the line `a b`: whether it lies on the closed segment (exact comparisons).
fn within(a: [f64; 2], b: [f64; 2], q: [f64; 2]) -> bool {
    a[0].min(b[0]) <= q[0]
        && q[0] <= a[0].max(b[0])
        && a[1].min(b[1]) <= q[1]
        && q[1] <= a[1].max(b[1])
}

/// The bounded (counter-clockwise triangular) faces of the plane graph `edges`.
fn faces(points: &[[f64; 2]], edges: &[[u32; 2]]) -> Vec<[u32; 3]> {
    let p = |i: u32| points[i as usize];
    let mut adj: Vec<Vec<u32>> = vec![Vec::new(); points.len()];
    for &[a, b] in edges {
        adj[a as usize].push(b);
        adj[b as usize].push(a);
    }
    for (v, list) in adj.iter_mut().enumerate() {
        let o = points[v];
        // Counter-clockwise from the direction +x: upper half-plane (angle [0, π)) first.
        let half = |w: [f64; 2]| !(w[1] > o[1] || (w[1] == o[1] && w[0] > o[0]));
        list.sort_unstable_by(|&i, &j| {
            let (pi, pj) = (p(i), p(j));
            half(pi)
                .cmp(&half(pj))
                .then_with(|| match orient2d(o, pi, pj) {
                    Orientation::Ccw => Ordering::Less,
                    Orientation::Cw => Ordering::Greater,
                    Orientation::Collinear => Ordering::Equal,
                })
        });
    }
    // The face left of a → b continues with b → c, c the neighbour of b just clockwise of a.
    let turn = |a: u32, b: u32| -> Option<u32> {
        let list = &adj[b as usize];
        let k = list.iter().position(|&w| w == a)?;
        Some(list[(k + list.len() - 1) % list.len()])
    };
    let mut tris = Vec::with_capacity(2 * edges.len() / 3 + 1);
    for &[u, v] in edges {
        for (a, b) in [(u, v), (v, u)] {
            let Some(c) = turn(a, b) else { continue };
            if a < b
                && a < c
                && turn(b, c) == Some(a)
                && orient2d(p(a), p(b), p(c)) == Orientation::Ccw
            {
                tris.push([a, b, c]);
            }
        }
    }
    tris
}
