//! The Delaunay triangulation on two cores: [`triangulate_parallel`].
//!
//! ## Algorithm: split, keep what is final, re-triangulate the seam
//!
//! 1. Split the points at a vertical line `x = m` (m is the median x of a sample): `L` holds
//!    the points with `x < m`, `R` those with `x ≥ m`. Exact duplicates share their x, so they
//!    never straddle the line, and each piece keeps its indices in increasing order, so the
//!    kept copy of a duplicate is the smallest index of the whole set.
//! 2. Triangulate `L` and `R` at the same time ([`super::triangulate_subset`]).
//! 3. A triangle of `DT(L)` whose closed circumdisk lies strictly left of the line contains no
//!    point of `R` inside or on its circle, so it is a triangle of `DT(L ∪ R)` — also under the
//!    tie rule, which is a function of the four points' coordinates only and so answers alike
//!    in `L` and in `L ∪ R`. Symmetrically for `R` (its points are right of the line or on it,
//!    `L`'s strictly left). The test is the exact predicate
//!    [`cmp_circle_max_x`](crate::predicates::cmp_circle_max_x). These *kept* triangles are
//!    final.
//! 4. Every other triangle of `DT(L ∪ R)` lies in the *seam*: the hull minus the kept
//!    triangles. Its vertices are vertices of dropped triangles or hull vertices of a piece (a
//!    vertex whose whole star was kept is surrounded by final triangles). So with `S` = those
//!    vertices, the seam triangles are triangles of `DT(S)` (a triangle whose circle is empty
//!    in a set is empty in every subset containing it), and exactly the ones inside the seam:
//!    found by a flood fill in `DT(S)` from the seam's boundary edges (edges of kept triangles,
//!    themselves edges of `DT(S)`), never crossing them. `S` is small for spread-out data:
//!    the points near the line and the two pieces' hulls.
//! 5. Stitch: kept triangles of both pieces, then the seam triangles, twins across the seam
//!    boundary matched by their vertex pairs; the hull is `DT(S)`'s (the hull vertices of
//!    `L ∪ R` are hull vertices of a piece, so they are in `S`).
//!
//! The triangle count is checked against the counting identity `t = 2n − 2 − h`, and whenever
//! the split does not pay (too few points, a lopsided split, a collinear piece, a seam larger
//! than a quarter of the points, as for points on one circle) the sequential algorithm runs
//! instead, so the result is always the one of [`super::triangulate`].

use super::triangulate_subset;
use crate::predicates::cmp_circle_max_x;
use crate::triangulation::{Triangulation, NONE};
use crate::{Error, Point2};
use std::cmp::Ordering;
use std::collections::HashMap;

/// Below this many points one thread is faster than splitting.
const MIN_PARALLEL: usize = 1 << 16;

/// The Delaunay triangulation of `points`, built on two threads of rayon's pool: the same
/// triangles (as vertex triples), hull and duplicates as [`triangulate`](super::triangulate),
/// with the triangles in another order.
///
/// The points are split at a vertical line; the two halves are triangulated at the same time;
/// the triangles whose circumcircles stay clear of the line are final, and the seam between
/// them is re-triangulated from its few vertices (see the module source for the argument).
/// Every decision is exact, and the cocircular tie rule is the sequential one, so the output is
/// the same set of triangles for every input order and thread count. Falls back to the
/// sequential algorithm below 2¹⁶ points and when the seam would be large (points on one
/// circle, most points on the hull).
///
/// Cost: about half the sequential time plus a few linear passes on well-spread input; memory
/// about twice the sequential peak (both halves' triangulations and the output coexist for a
/// moment).
///
/// # Errors
/// As [`triangulate`](super::triangulate): [`Error::TooFewPoints`] for an empty input,
/// [`Error::NonFinite`], [`Error::TooManyPoints`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::delaunay::{triangulate, triangulate_parallel};
/// use std::collections::BTreeSet;
/// // A jittered 400 × 400 grid: enough points for the split to run.
/// let pts: Vec<[f64; 2]> = (0..160_000u32)
///     .map(|i| [f64::from(i % 400) + f64::from(i % 7) * 0.1, f64::from(i / 400) + f64::from(i % 5) * 0.1])
///     .collect();
/// let canon = |t: &tessera::Triangulation| -> BTreeSet<[u32; 3]> {
///     t.triangles().iter().map(|&[a, b, c]| {
///         // Rotate the smallest vertex first (orientation stays counter-clockwise).
///         if a < b && a < c { [a, b, c] } else if b < c { [b, c, a] } else { [c, a, b] }
///     }).collect()
/// };
/// let (par, seq) = (triangulate_parallel(&pts)?, triangulate(&pts)?);
/// assert_eq!(canon(&par), canon(&seq));
/// assert_eq!(par.hull(), seq.hull());
/// # Ok(())
/// # }
/// ```
pub fn triangulate_parallel(points: &[[f64; 2]]) -> Result<Triangulation, Error> {
    checked(points)?;
    Ok(build(points, MIN_PARALLEL, 4).0)
}

/// [`triangulate_parallel`] splitting from `min_points` points on (instead of 2¹⁶), so tests
/// can exercise the seam on small inputs, and with no limit on the seam's size; also says
/// whether the split was used (`false`: the sequential algorithm ran because a piece was
/// collinear or the split lopsided).
///
/// # Errors
/// As [`triangulate_parallel`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// let pts = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0], [1.0, 2.0], [3.0, 2.0], [2.0, 1.0]];
/// let (t, _split) = tessera::delaunay::triangulate_parallel_from(&pts, 4)?;
/// assert_eq!(t.triangles().len(), 8); // 2n − 2 − h = 14 − 2 − 4
/// # Ok(())
/// # }
/// ```
#[cfg(feature = "testing")]
pub fn triangulate_parallel_from(
    points: &[[f64; 2]],
    min_points: usize,
) -> Result<(Triangulation, bool), Error> {
    checked(points)?;
    Ok(build(points, min_points, 1))
}

fn checked(points: &[Point2]) -> Result<(), Error> {
    crate::input::check_points(points)?;
    if points.is_empty() {
        return Err(Error::TooFewPoints {
            needed: 1,
            found: 0,
        });
    }
    Ok(())
}

/// The split from `min_points` on, unless the seam holds more than `1 / seam_share` of the
/// points.
fn build(points: &[Point2], min_points: usize, seam_share: usize) -> (Triangulation, bool) {
    if points.len() >= min_points.max(8) {
        if let Some(t) = split_and_stitch(points, seam_share) {
            return (t, true);
        }
    }
    (triangulate_subset(points, None), false)
}

/// A kept triangle's edge on the seam boundary: the twin is found in `DT(S)`.
struct Border {
    /// The half-edge in the output (kept side).
    out: u32,
    /// Its start and end vertices.
    from: u32,
    to: u32,
}

fn split_and_stitch(points: &[Point2], seam_share: usize) -> Option<Triangulation> {
    let n = points.len();
    let m = sample_median_x(points);
    let (left, right): (Vec<u32>, Vec<u32>) = {
        let mut l = Vec::with_capacity(n / 2 + n / 16);
        let mut r = Vec::with_capacity(n / 2 + n / 16);
        for (i, p) in points.iter().enumerate() {
            if p[0] < m {
                l.push(i as u32);
            } else {
                r.push(i as u32);
            }
        }
        (l, r)
    };
    if left.len() < n / 4 || right.len() < n / 4 {
        return None;
    }
    let (tl, tr) = rayon::join(
        || triangulate_subset(points, Some(&left)),
        || triangulate_subset(points, Some(&right)),
    );
    drop((left, right));
    if tl.triangles().is_empty() || tr.triangles().is_empty() {
        return None;
    }
    // Kept: the closed circumdisk is strictly left of the line (L) or right of it or touching
    // it (R), so no point of the other piece is inside or on the circle.
    let (keep_l, keep_r) = rayon::join(
        || {
            keep_flags(points, &tl, |a, b, c| {
                cmp_circle_max_x(a, b, c, m) == Ordering::Less
            })
        },
        || {
            keep_flags(points, &tr, |a, b, c| {
                let mirror = |p: Point2| [-p[0], p[1]];
                cmp_circle_max_x(mirror(a), mirror(b), mirror(c), -m) != Ordering::Greater
            })
        },
    );

    // The seam's vertices, in increasing index order.
    let mut in_seam = vec![false; n];
    for (t, keep) in [(&tl, &keep_l), (&tr, &keep_r)] {
        for (tri, &k) in t.triangles().iter().zip(keep.iter()) {
            if !k {
                for &v in tri {
                    in_seam[v as usize] = true;
                }
            }
        }
        for &v in t.hull() {
            in_seam[v as usize] = true;
        }
    }
    let seam: Vec<u32> = (0..n as u32).filter(|&i| in_seam[i as usize]).collect();
    drop(in_seam);
    if seam.len() > n / seam_share {
        return None;
    }
    let ts = triangulate_subset(points, Some(&seam));
    drop(seam);

    // Output numbering: kept triangles of L, then of R, then the seam's.
    let kept_l = keep_l.iter().filter(|&&k| k).count();
    let kept_r = keep_r.iter().filter(|&&k| k).count();
    let (pl, pr, ps) = (tl.into_parts(), tr.into_parts(), ts.into_parts());
    let (mut borders_l, mut borders_r) = (Vec::new(), Vec::new());
    let ((tri_l, he_l), (tri_r, he_r)) = rayon::join(
        || compact(&pl.1, &pl.2, &keep_l, 0, &mut borders_l),
        || compact(&pr.1, &pr.2, &keep_r, kept_l as u32, &mut borders_r),
    );
    drop((pl.1, pl.2, pr.1, pr.2, keep_l, keep_r));

    // The seam triangles of DT(S): flood fill from the far side of every border edge.
    let (s_tri, s_he) = (&ps.1, &ps.2);
    let mut edge_of: HashMap<(u32, u32), u32> = HashMap::with_capacity(s_he.len());
    for (t, tri) in s_tri.iter().enumerate() {
        for k in 0..3 {
            edge_of.insert((tri[k], tri[(k + 1) % 3]), (3 * t + k) as u32);
        }
    }
    // For each half-edge of DT(S) on the seam side of a border: the border's output half-edge.
    let mut across: HashMap<u32, u32> = HashMap::new();
    let mut in_fill = vec![false; s_tri.len()];
    let mut stack = Vec::new();
    for b in borders_l.iter().chain(&borders_r) {
        if let Some(&g) = edge_of.get(&(b.to, b.from)) {
            across.insert(g, b.out);
            stack.push(g / 3);
        }
        // Otherwise the border is on the hull of L ∪ R: nothing lies beyond it.
    }
    drop(edge_of);
    if kept_l + kept_r == 0 {
        // No border at all: the seam is the whole hull (a region bounded by hull edges only).
        stack.extend(0..s_tri.len() as u32);
    }
    while let Some(t) = stack.pop() {
        if std::mem::replace(&mut in_fill[t as usize], true) {
            continue;
        }
        for e in 3 * t..3 * t + 3 {
            let f = s_he[e as usize];
            if f != NONE && !across.contains_key(&e) && !in_fill[(f / 3) as usize] {
                stack.push(f / 3);
            }
        }
    }
    let filled = in_fill.iter().filter(|&&k| k).count();

    // The counting identity catches any inconsistency before it reaches the caller.
    let distinct = n - pl.4.len() - pr.4.len();
    let total = kept_l + kept_r + filled;
    if total != 2 * distinct - 2 - ps.3.len() {
        return None;
    }

    let mut triangles = tri_l;
    triangles.reserve_exact(total - triangles.len());
    triangles.extend_from_slice(&tri_r);
    drop(tri_r);
    let mut halfedges = he_l;
    halfedges.reserve_exact(3 * total - halfedges.len());
    halfedges.extend_from_slice(&he_r);
    drop(he_r);
    let base = (kept_l + kept_r) as u32;
    let mut new_id = vec![NONE; s_tri.len()];
    let mut count = base;
    for (t, id) in new_id.iter_mut().enumerate() {
        if in_fill[t] {
            *id = count;
            count += 1;
        }
    }
    for (t, tri) in s_tri.iter().enumerate() {
        if !in_fill[t] {
            continue;
        }
        triangles.push(*tri);
        for e in 3 * t as u32..3 * t as u32 + 3 {
            let f = s_he[e as usize];
            let twin = if let Some(&out) = across.get(&e) {
                let here = 3 * new_id[t] + e % 3;
                halfedges[out as usize] = here;
                out
            } else if f == NONE {
                NONE
            } else if in_fill[(f / 3) as usize] {
                3 * new_id[(f / 3) as usize] + f % 3
            } else {
                return None;
            };
            halfedges.push(twin);
        }
    }
    let mut duplicates = pl.4;
    duplicates.extend_from_slice(&pr.4);
    duplicates.sort_unstable();
    let hull = ps.3;
    Some(Triangulation::from_parts(
        n, triangles, halfedges, hull, duplicates,
    ))
}

/// The median x of a sample of about a thousand points (the split need not be exact).
fn sample_median_x(points: &[Point2]) -> f64 {
    let step = (points.len() / 1021).max(1);
    let mut xs: Vec<f64> = points.iter().step_by(step).map(|p| p[0] + 0.0).collect();
    let mid = xs.len() / 2;
    let (_, &mut m, _) = xs.select_nth_unstable_by(mid, f64::total_cmp);
    m
}

fn keep_flags(
    points: &[Point2],
    t: &Triangulation,
    keep: impl Fn(Point2, Point2, Point2) -> bool,
) -> Vec<bool> {
    let p = |i: u32| points[i as usize];
    t.triangles()
        .iter()
        .map(|&[a, b, c]| keep(p(a), p(b), p(c)))
        .collect()
}

/// The kept triangles and their twins renumbered from `offset`; half-edges whose twin is not
/// kept (or on the piece's hull) become `NONE` and are listed in `borders`.
fn compact(
    tri: &[[u32; 3]],
    he: &[u32],
    keep: &[bool],
    offset: u32,
    borders: &mut Vec<Border>,
) -> (Vec<[u32; 3]>, Vec<u32>) {
    let mut new_id = vec![NONE; tri.len()];
    let mut count = offset;
    for (id, &k) in new_id.iter_mut().zip(keep) {
        if k {
            *id = count;
            count += 1;
        }
    }
    let kept = (count - offset) as usize;
    let mut out_tri = Vec::with_capacity(kept);
    let mut out_he = Vec::with_capacity(3 * kept);
    for (t, v) in tri.iter().enumerate() {
        if !keep[t] {
            continue;
        }
        out_tri.push(*v);
        for k in 0..3 {
            let f = he[3 * t + k];
            let twin = if f != NONE && keep[(f / 3) as usize] {
                3 * new_id[(f / 3) as usize] + f % 3
            } else {
                borders.push(Border {
                    out: 3 * new_id[t] + k as u32,
                    from: v[k],
                    to: v[(k + 1) % 3],
                });
                NONE
            };
            out_he.push(twin);
        }
    }
    (out_tri, out_he)
}
