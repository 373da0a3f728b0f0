//! The Delaunay triangulation on the threads of rayon's pool: [`triangulate_parallel`].
//!
//! ## Algorithm: split recursively, keep what is final, re-triangulate each seam
//!
//! 1. Split the points at a vertical line `x = m` (m is the median x of a sample): `L` holds
//!    the points with `x < m`, `R` those with `x ≥ m`. Exact duplicates share their x, so they
//!    never straddle the line, and each piece keeps its indices in increasing order, so the
//!    kept copy of a duplicate is the smallest index of the whole set. Each piece is split
//!    again the same way, down to a fixed number of leaves (below).
//! 2. Triangulate the leaves at the same time ([`super::triangulate_into`]), then stitch the
//!    pieces back bottom up, the two halves of every split at once.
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
//! 5. Stitch in place: both pieces were built into one buffer (L at its front, R after L's
//!    room), which becomes the piece's output. R's twin ids are shifted, the seam triangles
//!    take the free slots from the front (dropped triangles, the room left after each piece),
//!    twins across the seam boundary are matched by their vertex pairs, and the triangles past
//!    the final count move down into the free slots left below it. The hull is `DT(S)`'s (the
//!    hull vertices of `L ∪ R` are hull vertices of a piece, so they are in `S`).
//!
//! ## The same output for every thread count
//!
//! The number of leaves is a function of the number of points only — the largest power of two
//! at most n / 2¹⁶, at most [`MAX_LEAVES`] (two: the measured best on the 2 cores here, see
//! its doc) — never of the pool's thread count: the threads
//! only decide which pieces run at the same time (rayon's work stealing over the fixed tree of
//! splits). Every other choice (the split lines, a split abandoned because the line left fewer
//! than a quarter of the points on a side, a piece was collinear, or the seam would be large,
//! as for points on one circle) is a function of the points too. So the triangles, their
//! order, the twins, the hull and the duplicates are identical for 1, 2, 3, 4, 8 threads (the
//! tests compare them), and a pool of one thread computes the same result as a pool of many.
//!
//! The triangle count is checked against the counting identity `t = 2n − 2 − h` at every
//! split, and whenever a split does not pay the piece is built sequentially instead, so the
//! triangle set is always the one of [`super::triangulate`].

use super::{capacity, move_into, triangulate_into, triangulate_subset, Piece};
use crate::hash::FastMap;
use crate::order::cmp_coord;
use crate::predicates::cmp_circle_max_x;
use crate::triangulation::{next, Triangulation, NONE};
use crate::{Error, Point2};
use std::cmp::Ordering;

/// Below this many points one thread is faster than splitting; each leaf of the split holds
/// at least this many.
const MIN_PARALLEL: usize = 1 << 16;

/// The most leaves the recursive split of [`triangulate_parallel`] makes. Two, because on the
/// 2 cores this was measured on each further level cost more than it gained: at 10⁷ uniform
/// points, against the sequential build, 2 leaves ran 1.74× faster, 4 leaves 1.55×, 16 leaves
/// 1.26× (the leaves gather their points from all over the input, and ordering those scattered
/// points along the curve took 4× the time). The recursion itself is general and tested with
/// up to [`TEST_MAX_LEAVES`]; more leaves would need pieces that copy their points first.
pub const MAX_LEAVES: usize = 2;

/// The leaves [`triangulate_parallel_from`] (the test hook) splits into at most: deep trees.
#[doc(hidden)]
pub const TEST_MAX_LEAVES: usize = 16;

/// The Delaunay triangulation of `points`, built on the threads of the current rayon pool
/// (the global pool, one thread per core, unless the caller runs it inside
/// `ThreadPool::install` to choose the count): the same triangles (as vertex triples), hull and
/// duplicates as [`triangulate`](super::triangulate), with the triangles in another order —
/// one that depends on the points only, identical for every thread count.
///
/// The points are split recursively at vertical lines into up to [`MAX_LEAVES`] pieces (the
/// largest power of two at most n / 2¹⁶, at most two: from 2¹⁷ points on), which are
/// triangulated at the same time; at each split the triangles whose circumcircles stay clear
/// of the line are final, and the seam between them is re-triangulated from its few vertices
/// (see the module source for the argument). Every decision is exact, and the cocircular tie
/// rule is the sequential one, so the output is the same set of triangles for every input
/// order. Below 2¹⁷ points, and where a split would not pay (a seam holding many points, as
/// for points on one circle), pieces are built sequentially.
///
/// Cost: on well-spread input each split's seam holds a fraction of a percent of its points;
/// the work beyond the sequential build is a few percent, spread over the threads. Measured on
/// 2 cores: see BENCHMARKS.md. With two leaves it uses at most two threads: more cores do not
/// make it faster (untested here beyond 2 cores). Memory: all pieces
/// are built into one buffer, which becomes the output, so nothing is copied.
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
/// // One thread or two: the same arrays.
/// let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
/// let two = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
/// let (a, b) = (one.install(|| triangulate_parallel(&pts))?, two.install(|| triangulate_parallel(&pts))?);
/// assert_eq!(a.triangles(), b.triangles());
/// assert_eq!(a.halfedges(), b.halfedges());
/// # Ok(())
/// # }
/// ```
pub fn triangulate_parallel(points: &[[f64; 2]]) -> Result<Triangulation, Error> {
    checked(points)?;
    Ok(build(points, MIN_PARALLEL, MAX_LEAVES, 4).0)
}

/// [`triangulate_parallel`] with leaves of at least `min_points` points (instead of 2¹⁶), up
/// to [`TEST_MAX_LEAVES`] of them, so tests can exercise deep splits and seams on small
/// inputs, and with no limit on the seam's size; also says which way the top split went. A test hook: not part of the stable API.
///
/// # Errors
/// As [`triangulate_parallel`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// let pts = [
///     [0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0], [1.0, 2.0], [3.0, 2.5],
///     [2.5, 1.0], [1.5, 3.0], [0.5, 1.0], [3.5, 3.5],
/// ];
/// let (t, path) = tessera::delaunay::triangulate_parallel_from(&pts, 5)?;
/// assert_eq!(path, tessera::delaunay::Path::Split);
/// assert_eq!(t.triangles().len(), 14); // 2n − 2 − h = 20 − 2 − 4
/// # Ok(())
/// # }
/// ```
#[doc(hidden)]
pub fn triangulate_parallel_from(
    points: &[[f64; 2]],
    min_points: usize,
) -> Result<(Triangulation, Path), Error> {
    checked(points)?;
    Ok(build(points, min_points.max(4), TEST_MAX_LEAVES, 1))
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

/// The number of leaves for `len` points, leaves of at least `min_points`: the largest power
/// of two at most `len / min_points`, at most `max_leaves`. A function of `len` only.
fn leaves(len: usize, min_points: usize, max_leaves: usize) -> usize {
    let most = (len / min_points.max(1)).clamp(1, max_leaves.max(1));
    1 << (usize::BITS - 1 - most.leading_zeros())
}

/// The room a piece of `len` points split into `leaves` needs, in triangles: each leaf's
/// [`capacity`], 2 more per leaf than a single build of the piece.
fn room(len: usize, leaves: usize) -> usize {
    capacity(len) + 2 * (leaves - 1)
}

/// The recursive split into at most `max_leaves` leaves of at least `min_points`, unless a
/// seam holds more than `1 / seam_share` of its piece's points.
fn build(
    points: &[Point2],
    min_points: usize,
    max_leaves: usize,
    seam_share: usize,
) -> (Triangulation, Path) {
    let n = points.len();
    let leaves = leaves(n, min_points, max_leaves);
    if leaves < 2 {
        return (triangulate_subset(points, None), Path::Small);
    }
    let cap = room(n, leaves);
    // Zeroed, a large buffer's pages come from the kernel untouched: each is first written by
    // the thread that builds there.
    let mut triangles = vec![[0u32; 3]; cap];
    let mut halfedges = vec![0u32; 3 * cap];
    let ids: Vec<u32> = (0..n as u32).collect();
    let (piece, path) = piece(
        points,
        ids,
        &mut triangles,
        &mut halfedges,
        leaves,
        seam_share,
    );
    let Ok(Piece {
        count,
        hull,
        duplicates,
    }) = piece
    else {
        // All points collinear: no triangles.
        return (triangulate_subset(points, None), Path::Collinear);
    };
    triangles.truncate(count);
    halfedges.truncate(3 * count);
    // Inputs with most points on the hull (a circle) leave much of the buffer unused.
    if triangles.capacity() - count > count / 8 {
        triangles.shrink_to_fit();
        halfedges.shrink_to_fit();
    }
    (
        Triangulation::from_parts(n, triangles, halfedges, hull, duplicates),
        path,
    )
}

/// How [`triangulate_parallel_from`] built its result (the top split).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[doc(hidden)]
pub enum Path {
    /// Split, two pieces, seam: the parallel algorithm.
    Split,
    /// Sequentially, because there were fewer points than two leaves need.
    Small,
    /// Sequentially, because the split line left fewer than a quarter of the points on a side.
    Lopsided,
    /// Sequentially, because a piece was collinear (it has no triangles to keep).
    Collinear,
    /// Sequentially, because the seam held (or a sample's hull predicted it would hold) too
    /// many points: points on a circle.
    LargeSeam,
    /// Sequentially, because the stitched pieces failed the counting identity or a seam
    /// triangle bordered a dropped one. Never expected: the tests fail on it.
    Inconsistent,
}

/// The Delaunay triangulation of `points[ids[..]]` (`ids` strictly increasing) written into
/// the front of `tri` and `he` (room for [`room`]`(ids.len(), leaves)` triangles), split into
/// `leaves` pieces when that pays, built sequentially otherwise; for collinear points (no
/// triangles) `Err` with the ids back. Takes `ids` so that a split can free them once they
/// are partitioned: the index lists alive at any time add up to about one per point.
fn piece(
    points: &[Point2],
    ids: Vec<u32>,
    tri: &mut [[u32; 3]],
    he: &mut [u32],
    leaves: usize,
    seam_share: usize,
) -> (Result<Piece, Vec<u32>>, Path) {
    let (ids, path) = if leaves > 1 {
        match split_and_stitch(points, ids, tri, he, leaves, seam_share) {
            Ok(p) => return (Ok(p), Path::Split),
            Err((ids, why)) => (ids, why),
        }
    } else {
        (ids, Path::Small)
    };
    match triangulate_into(points, &ids, tri, he) {
        Some(p) => (Ok(p), path),
        None => (Err(ids), Path::Collinear),
    }
}

/// One split of [`piece`]: both halves (each split further into half the leaves), then the
/// seam, stitched in place at the front of `tri` and `he`. On failure, why, with the ids
/// back (rebuilt from the halves when they were already partitioned) for the sequential build.
fn split_and_stitch(
    points: &[Point2],
    ids: Vec<u32>,
    tri: &mut [[u32; 3]],
    he: &mut [u32],
    leaves: usize,
    seam_share: usize,
) -> Result<Piece, (Vec<u32>, Path)> {
    let n = ids.len();
    let step = (n / 1021).max(1);
    let p = |i: u32| points[i as usize];
    if seam_share > 1 {
        // Most of a sample on its hull (points on a circle): the seam would hold most points,
        // and the split would only add work. Decided before any.
        let sample: Vec<Point2> = ids.iter().step_by(step).map(|&i| p(i)).collect();
        let on_hull =
            crate::hull::convex_hull(&sample, crate::hull::Algorithm::Auto).map_or(0, |h| h.len());
        if on_hull * 4 > sample.len() {
            return Err((ids, Path::LargeSeam));
        }
    }
    let m = sample_median_x(points, &ids, step);
    // Each thread splits half of the indices; the parts are joined in increasing order.
    let part = |ids: &[u32]| -> (Vec<u32>, Vec<u32>) {
        let (mut l, mut r) = (Vec::with_capacity(ids.len() / 2 + n / 32), Vec::new());
        r.reserve(l.capacity());
        for &i in ids {
            if p(i)[0] < m {
                l.push(i);
            } else {
                r.push(i);
            }
        }
        (l, r)
    };
    let (first, second) = ids.split_at(n / 2);
    let ((la, ra), (lb, rb)) = rayon::join(|| part(first), || part(second));
    let (left, right) = rayon::join(|| [la, lb].concat(), || [ra, rb].concat());
    if left.len() < n / 4 || right.len() < n / 4 {
        return Err((ids, Path::Lopsided));
    }
    drop(ids);
    // One buffer for both pieces and then the output: piece L builds at its front, piece R
    // from `base` on, and the output needs no copy.
    let (half_l, half_r) = (leaves / 2, leaves - leaves / 2);
    let (cap_l, cap_r) = (room(left.len(), half_l), room(right.len(), half_r));
    if cap_l + cap_r > tri.len() || 3 * (cap_l + cap_r) > he.len() {
        // Never: room(n, leaves) is exactly the halves' rooms; but never a panic either.
        let mut ids = [left, right].concat();
        ids.sort_unstable();
        return Err((ids, Path::Inconsistent));
    }
    let (triangles, halfedges) = (&mut tri[..cap_l + cap_r], &mut he[..3 * (cap_l + cap_r)]);
    let base = cap_l as u32;
    let pieces = {
        let (tri_l, tri_r) = triangles.split_at_mut(cap_l);
        let (he_l, he_r) = halfedges.split_at_mut(3 * cap_l);
        rayon::join(
            || piece(points, left, tri_l, he_l, half_l, seam_share).0,
            || piece(points, right, tri_r, he_r, half_r, seam_share).0,
        )
    };
    let (pl, pr) = match pieces {
        (Ok(pl), Ok(pr)) => (pl, pr),
        // A collinear half: its ids came back; the other half's are its vertices.
        (l, r) => {
            let mut ids = Vec::new();
            for (side, from) in [(l, 0), (r, cap_l)] {
                match side {
                    Err(back) => ids.extend_from_slice(&back),
                    Ok(p) => ids.extend(piece_ids(&triangles[from..from + p.count], &p)),
                }
            }
            ids.sort_unstable();
            return Err((ids, Path::Collinear));
        }
    };
    // A piece's triangles and twins (R's twins are still ids within R's part).
    let view = |piece: usize| {
        let (from, count) = if piece == 0 {
            (0, pl.count)
        } else {
            (cap_l, pr.count)
        };
        (
            &triangles[from..from + count],
            &halfedges[3 * from..3 * (from + count)],
        )
    };
    let (vl, vr) = (view(0), view(1));
    // Kept: the closed circumdisk is strictly left of the line (L), or right of it or touching
    // it (R), so no point of the other piece is inside or on the circle.
    let (cl, cr) = rayon::join(
        || {
            classify(points, vl, |a, b, c| {
                cmp_circle_max_x(a, b, c, m) == Ordering::Less
            })
        },
        || {
            classify(points, vr, |a, b, c| {
                let mirror = |p: Point2| [-p[0], p[1]];
                cmp_circle_max_x(mirror(a), mirror(b), mirror(c), -m) != Ordering::Greater
            })
        },
    );

    // The seam's vertices, in increasing index order (a sort of the few, not a flag per
    // point: the pieces deep in the split are small next to the whole input).
    let mut seam: Vec<u32> = Vec::new();
    for ((tri, _), c, hull) in [(vl, &cl, &pl.hull), (vr, &cr, &pr.hull)] {
        for &d in &c.dropped {
            seam.extend_from_slice(&tri[d as usize]);
        }
        seam.extend_from_slice(hull);
    }
    seam.sort_unstable();
    seam.dedup();
    // The ids of L ∪ R for the sequential fallback, rebuilt at a failure: the vertices of the
    // kept triangles (left in their slots until the very end), of the seam, and the dropped
    // copies (every distinct point is a vertex of its piece).
    let ids_back = |triangles: &[[u32; 3]]| -> Vec<u32> {
        let mut ids = seam.clone();
        for (from, count, dropped) in [(0, pl.count, &cl.dropped), (cap_l, pr.count, &cr.dropped)] {
            let mut dropped = dropped.iter().peekable();
            for t in 0..count as u32 {
                if dropped.next_if_eq(&&t).is_none() {
                    ids.extend_from_slice(&triangles[from + t as usize]);
                }
            }
        }
        ids.extend(pl.duplicates.iter().chain(&pr.duplicates).map(|d| d[0]));
        ids.sort_unstable();
        ids.dedup();
        ids
    };
    if seam.len() > n / seam_share {
        return Err((ids_back(triangles), Path::LargeSeam));
    }
    let ts = triangulate_subset(points, Some(&seam));

    // The seam triangles of DT(S): a flood fill from the far side of every border edge, never
    // crossing one. `across` maps each seam-side half-edge of a border to the border (piece,
    // half-edge in the piece).
    let (s_tri, s_he) = (ts.triangles(), ts.halfedges());
    let mut edge_of: FastMap<(u32, u32), u32> =
        FastMap::with_capacity_and_hasher(s_he.len(), Default::default());
    for (t, tri) in s_tri.iter().enumerate() {
        for k in 0..3 {
            edge_of.insert((tri[k], tri[(k + 1) % 3]), (3 * t + k) as u32);
        }
    }
    let mut across: FastMap<u32, (usize, u32)> = FastMap::default();
    let mut in_fill = vec![false; s_tri.len()];
    let mut stack = Vec::new();
    for (piece, ((tri, _), c)) in [(vl, &cl), (vr, &cr)].into_iter().enumerate() {
        for &e in &c.borders {
            let tri = tri[(e / 3) as usize];
            let (from, to) = (tri[(e % 3) as usize], tri[((e + 1) % 3) as usize]);
            if let Some(&g) = edge_of.get(&(to, from)) {
                across.insert(g, (piece, e));
                stack.push(g / 3);
            }
            // Otherwise the border is on the hull of L ∪ R: nothing lies beyond it.
        }
    }
    drop(edge_of);
    let kept = [pl.count - cl.dropped.len(), pr.count - cr.dropped.len()];
    if kept == [0, 0] {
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
    let distinct = n - pl.duplicates.len() - pr.duplicates.len();
    let total = kept[0] + kept[1] + filled;
    if total != 2 * distinct - 2 - ts.hull().len() {
        return Err((ids_back(triangles), Path::Inconsistent));
    }

    // In place: R's twins become ids in the whole buffer, the seam triangles take the free
    // slots from the front (L's dropped triangles, the room left after L, R's dropped ones,
    // the room after R), then the triangles past `total` move down into the free slots left
    // below it. Nothing else is renumbered.
    let shift = 3 * base;
    let r_he = &mut halfedges[3 * cap_l..3 * (cap_l + pr.count)];
    let (r_a, r_b) = r_he.split_at_mut(r_he.len() / 2);
    let add = |part: &mut [u32]| {
        for f in part.iter_mut().filter(|f| **f != NONE) {
            *f += shift;
        }
    };
    rayon::join(|| add(r_a), || add(r_b));
    let end_r = (cap_l + pr.count) as u32;
    let mut slots = (cl.dropped.iter().copied())
        .chain(pl.count as u32..base)
        .chain(cr.dropped.iter().map(|&t| t + base))
        .chain(end_r..(cap_l + cap_r) as u32);
    let mut new_id = vec![NONE; s_tri.len()];
    let mut end = end_r;
    for (t, id) in new_id.iter_mut().enumerate() {
        if in_fill[t] {
            // Never short: the buffer holds 2n + 4 triangles, the output at most 2n − 2.
            let Some(slot) = slots.next() else {
                return Err((ids_back(triangles), Path::Inconsistent));
            };
            *id = slot;
            end = end.max(slot + 1);
        }
    }
    // What the seam left free below `end` is dead: marked so that it is not moved.
    let free: Vec<usize> = slots
        .take_while(|&slot| slot < end)
        .map(|slot| slot as usize)
        .collect();
    for &slot in &free {
        triangles[slot] = [NONE; 3];
    }
    for (t, tri) in s_tri.iter().enumerate() {
        if !in_fill[t] {
            continue;
        }
        let id = new_id[t];
        triangles[id as usize] = *tri;
        for e in 3 * t as u32..3 * t as u32 + 3 {
            let f = s_he[e as usize];
            let here = 3 * id + e % 3;
            halfedges[here as usize] = if let Some(&(piece, g)) = across.get(&e) {
                let there = g + if piece == 0 { 0 } else { shift };
                halfedges[there as usize] = here;
                there
            } else if f == NONE {
                NONE
            } else if in_fill[(f / 3) as usize] {
                3 * new_id[(f / 3) as usize] + f % 3
            } else {
                // A seam triangle next to a dropped one: impossible, but never wrong output.
                return Err((ids_back(triangles), Path::Inconsistent));
            };
        }
    }
    // Borders whose dropped twin found no seam triangle would point at stale slots.
    for (piece, c) in [&cl, &cr].into_iter().enumerate() {
        for &e in &c.borders {
            let e = e + if piece == 0 { 0 } else { shift };
            let f = halfedges[e as usize];
            if f != NONE && halfedges[f as usize] != e {
                return Err((ids_back(triangles), Path::Inconsistent));
            }
        }
    }
    let end = end as usize;
    let movers: Vec<usize> = (total..end).filter(|&j| triangles[j][0] != NONE).collect();
    let holes = free.iter().copied().take_while(|&slot| slot < total);
    if movers.len() != holes.clone().count() {
        return Err((ids_back(triangles), Path::Inconsistent));
    }
    move_into(
        &mut triangles[..end],
        &mut halfedges[..3 * end],
        holes,
        movers,
    );
    let mut duplicates = pl.duplicates;
    duplicates.extend_from_slice(&pr.duplicates);
    duplicates.sort_unstable();
    Ok(Piece {
        count: total,
        hull: ts.hull().to_vec(),
        duplicates,
    })
}

/// The points of a piece: its triangles' vertices and its dropped copies, in increasing order.
fn piece_ids(tri: &[[u32; 3]], p: &Piece) -> Vec<u32> {
    let mut ids: Vec<u32> = tri.as_flattened().to_vec();
    ids.extend(p.duplicates.iter().map(|d| d[0]));
    ids.sort_unstable();
    ids.dedup();
    ids
}

/// A piece's triangles sorted into kept and dropped.
struct Classified {
    /// The dropped triangles (their circles reach the other piece's side).
    dropped: Vec<u32>,
    /// The half-edges of kept triangles whose twin is dropped or on the piece's hull.
    borders: Vec<u32>,
}

/// Finds the dropped triangles by a flood fill from the piece's hull triangles through dropped
/// ones, testing only the triangles it reaches. Complete: a triangle whose closed circumdisk
/// holds a point q of the other side is linked to the hull by the triangles the segment from
/// q to it crosses, and every one of them holds q in its closed circumdisk too (on the far
/// side of a Delaunay edge, the cap of one circle lies inside the other's).
fn classify(
    points: &[Point2],
    (tri, he): (&[[u32; 3]], &[u32]),
    keep: impl Fn(Point2, Point2, Point2) -> bool,
) -> Classified {
    const UNSEEN: u8 = 0;
    const KEPT: u8 = 1;
    const DROPPED: u8 = 2;
    let p = |i: u32| points[i as usize];
    let mut state = vec![UNSEEN; tri.len()];
    let mut stack = hull_triangles(he);
    let mut seen_kept = Vec::new();
    let mut dropped = Vec::new();
    while let Some(t) = stack.pop() {
        if state[t as usize] != UNSEEN {
            continue;
        }
        let [a, b, c] = tri[t as usize];
        if keep(p(a), p(b), p(c)) {
            state[t as usize] = KEPT;
            seen_kept.push(t);
            continue;
        }
        state[t as usize] = DROPPED;
        dropped.push(t);
        for e in 3 * t..3 * t + 3 {
            let f = he[e as usize];
            if f != NONE && state[(f / 3) as usize] == UNSEEN {
                stack.push(f / 3);
            }
        }
    }
    // Every kept triangle on a border was reached: it is on the hull or next to a dropped one.
    let mut borders = Vec::new();
    for t in seen_kept {
        for e in 3 * t..3 * t + 3 {
            let f = he[e as usize];
            if f == NONE || state[(f / 3) as usize] == DROPPED {
                borders.push(e);
            }
        }
    }
    dropped.sort_unstable();
    Classified { dropped, borders }
}

/// The triangles along the hull: one hull half-edge found by a scan (hull triangles are common
/// enough that it ends early), then the others by turning around each hull vertex, so the
/// cost is the hull vertices' degrees, not a pass over the arrays.
fn hull_triangles(he: &[u32]) -> Vec<u32> {
    let Some(first) = he.iter().position(|&f| f == NONE) else {
        return Vec::new();
    };
    let first = first as u32;
    let mut out = Vec::new();
    let mut e = first;
    // At most one step per half-edge: a guard against any broken structure.
    let mut budget = he.len();
    loop {
        out.push(e / 3);
        // The next hull half-edge starts where e ends: turn around that vertex through the
        // triangles until the boundary.
        let mut f = next(e);
        while he[f as usize] != NONE && budget > 0 {
            f = next(he[f as usize]);
            budget -= 1;
        }
        e = f;
        if e == first || budget == 0 {
            break;
        }
    }
    out
}

/// The median x of every `step`-th point of `ids`, about a thousand (the split need not be
/// exact).
fn sample_median_x(points: &[Point2], ids: &[u32], step: usize) -> f64 {
    let mut xs: Vec<f64> = ids
        .iter()
        .step_by(step)
        .map(|&i| points[i as usize][0] + 0.0)
        .collect();
    let mid = xs.len() / 2;
    let (_, &mut m, _) = xs.select_nth_unstable_by(mid, |a, b| cmp_coord(*a, *b));
    m
}
