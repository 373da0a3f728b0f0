//! The production Delaunay triangulation: [`triangulate`].
//!
//! ## Algorithm
//!
//! Incremental insertion in a biased randomized insertion order whose rounds are sorted along
//! a Hilbert curve (radix-sorted keys; consecutive points are close, so the walk from the
//! previous insertion is short and touches memory that is already cached, while the random
//! rounds keep the expected number of flips per insertion constant),
//! point location by a remembering stochastic visibility walk with exact [`orient2d`], then
//! insertion by splitting the located triangle (or edge) and Lawson flips with exact
//! [`incircle`](crate::predicates::incircle). The outside of the convex hull is covered by *ghost* triangles sharing a
//! virtual vertex at infinity, so a point outside the hull is just a point inside a ghost
//! triangle and hull repair is ordinary flipping. Storage is delaunator's compact layout
//! (`u32` vertices and twin half-edges), ghosts are stripped at the end. Exact duplicates need
//! no separate pass: the walk ends on the lines of two edges of a triangle exactly when the
//! point equals their common vertex, and the copy is recorded instead of inserted (the kept
//! index is made the smallest of its group at the end).
//!
//! ## Cocircular points: the tie rule
//!
//! When four points are exactly cocircular, [`incircle`](crate::predicates::incircle) is `On` and the Delaunay triangulation
//! is not unique. Ties are broken by *symbolic perturbation* of the lifting (Devillers and
//! Teillaud; the rule CGAL uses): each point `p` is lifted to `|p|² + ε^rank(p)` where `rank`
//! is its position in the lexicographic (x, then y) order of the coordinates, with ε
//! infinitesimal, and the larger the rank, the larger the perturbation. The perturbed lifted
//! points are in general position for the in-circle test, so the result is the unique
//! triangulation that is Delaunay for the perturbed points; it is a Delaunay triangulation of
//! the real points (every circumcircle is empty of points strictly inside), and because the
//! rule depends only on coordinates the triangle set is the same for every input order.
//! Orientation tests are never perturbed: collinear points stay collinear, and collinear
//! points on the hull boundary are vertices of the triangulation and of [`Triangulation::hull`].

mod builder;
mod insertion;
pub(crate) mod local;
#[cfg(feature = "parallel")]
mod parallel;
mod storage;
mod tie;

pub(crate) use insertion::hilbert;
#[cfg(feature = "parallel")]
pub use parallel::{triangulate_parallel, MAX_LEAVES};
#[cfg(feature = "parallel")]
#[doc(hidden)]
pub use parallel::{triangulate_parallel_from, Path, TEST_MAX_LEAVES};

use builder::Builder;
use insertion::hilbert_order;
use local::{Built, Local};
#[cfg(feature = "parallel")]
pub(crate) use storage::move_into;
#[cfg(feature = "parallel")]
use storage::Slab;
use storage::{ghost_ring, strip_ghosts, Grow};

use crate::order::{cmp_yx, same2};
use crate::predicates::{orient2d, Orientation};
use crate::{Error, Point2, Triangulation};

/// The Delaunay triangulation of `points`.
///
/// Returns the shared [`Triangulation`]: counter-clockwise triangles indexing `points`,
/// half-edge twins (`NONE` on the hull), the hull with its collinear boundary points,
/// counter-clockwise from the lowest point (smallest y, then smallest x), and the exact
/// duplicates as `[dropped, kept]` pairs (only `kept`, the smallest index, is a vertex).
///
/// Every decision is exact ([`orient2d`], [`incircle`](crate::predicates::incircle)), for every finite input: integer grids,
/// cocircular sets, points a few ulps off lines or circles, 1e-300 or 1e300 scales, large
/// offsets. Cocircular ties follow the coordinate-only rule in the module docs, so the set of
/// triangles (as coordinate triples) does not depend on the input order. With n distinct
/// points of which h are on the hull boundary there are 2n − 2 − h triangles. When all
/// distinct points are collinear there are no triangles and the hull lists them in order along
/// the line from the lowest.
///
/// Complexity: O(n) for the (radix) sort, O(n log n) expected for the insertions, O(n) for
/// well-spread inputs in practice (on 10⁶ uniform points: 3.3 triangles visited by the walk,
/// 9.3 in-circle tests and 3.2 flips per point).
///
/// Memory: the triangle and twin arrays are built in place (with the ghosts, 2n triangles)
/// and become the output, 48 bytes per point; the working storage besides them is the
/// coordinates copied in insertion order (16 bytes per point, freed before the vertices are
/// renamed; stripping the ghosts needs only O(hull) more) and the insertion order (4). The
/// sort before them uses 16 bytes per point of keys and scratch, freed before the triangles exist.
/// Exact duplicates are found by the point location itself, so there is no hash table or
/// per-point flag array. Measured with a counting allocator (`delaunay_mem` in the bench
/// crate) on 10⁶ points, uniform, gaussian or clustered: peak heap beyond the input 68.0 bytes
/// per point, of which 48.0 is the output and 20.0 working storage; on 10⁶ points on a circle
/// (almost all on the hull) the output shrinks to 28 bytes per point (24 plus the hull).
///
/// # Errors
/// [`Error::TooFewPoints`] for an empty input, [`Error::NonFinite`] for a NaN or infinite
/// coordinate, [`Error::TooManyPoints`] past `u32` indices.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::delaunay::triangulate;
/// // A unit square with its centre and a duplicate corner.
/// let pts = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.5, 0.5], [1.0, 0.0]];
/// let t = triangulate(&pts)?;
/// assert_eq!(t.triangles().len(), 4); // 2n − 2 − h = 2·5 − 2 − 4
/// assert_eq!(t.hull(), &[0, 1, 2, 3]);
/// assert_eq!(t.duplicates(), &[[5, 1]]);
/// // Collinear input: no triangles, the hull runs along the line from the lowest point.
/// let line = triangulate(&[[2.0, 2.0], [0.0, 0.0], [1.0, 1.0]])?;
/// assert!(line.triangles().is_empty());
/// assert_eq!(line.hull(), &[1, 2, 0]);
/// # Ok(())
/// # }
/// ```
pub fn triangulate(points: &[[f64; 2]]) -> Result<Triangulation, Error> {
    check(points)?;
    Ok(triangulate_subset(points, None))
}

/// The input checks of [`triangulate`].
fn check(points: &[Point2]) -> Result<(), Error> {
    crate::input::check_points(points)?;
    if points.is_empty() {
        return Err(Error::TooFewPoints {
            needed: 1,
            found: 0,
        });
    }
    Ok(())
}

/// The Delaunay triangulation of `points[subset[..]]` (all of `points` when `subset` is
/// `None`), with vertices, hull and duplicates as indices into `points`; `num_points` is
/// `points.len()`. The building block of [`triangulate`] and of the parallel version, which
/// triangulates pieces of one point set without copying or renumbering them.
///
/// Preconditions (checked by the callers): coordinates finite, `points.len()` fits `u32`,
/// `subset` non-empty and strictly increasing, so that among duplicates the kept copy is the
/// smallest index of the whole set.
pub(crate) fn triangulate_subset(points: &[Point2], subset: Option<&[u32]>) -> Triangulation {
    match build(points, subset) {
        Built::Local(local) => local.into_triangulation(points.len()),
        Built::Collinear(t) => t,
    }
}

/// [`triangulate_subset`] up to the renaming to input indices.
pub(crate) fn build(points: &[Point2], subset: Option<&[u32]>) -> Built {
    let cap = capacity(subset.map_or(points.len(), <[u32]>::len));
    match build_in(
        points,
        subset,
        Vec::with_capacity(cap),
        Vec::with_capacity(3 * cap),
    ) {
        Err(line) => Built::Collinear(line),
        Ok(Raw {
            pts,
            order,
            mut tri,
            mut twin,
            count,
            hull,
            duplicates,
        }) => {
            tri.truncate(count);
            twin.truncate(3 * count);
            // Inputs with most points on the hull (a circle) leave half the arrays unused.
            if tri.capacity() - count > count / 8 {
                tri.shrink_to_fit();
                twin.shrink_to_fit();
            }
            Built::Local(Local {
                pts,
                order,
                tri,
                twin,
                hull,
                duplicates,
            })
        }
    }
}

/// The room a build of `len` points needs, in triangles (ghosts included): 2·len − 2 for
/// len distinct points in general position, fewer with duplicates or collinear ones.
pub(crate) fn capacity(len: usize) -> usize {
    2 * len + 2
}

/// A piece of the parallel build, written in place by [`triangulate_into`].
#[cfg(feature = "parallel")]
pub(crate) struct Piece {
    /// Its triangles are the first `count` of the slice it was given.
    pub(crate) count: usize,
    /// As [`Triangulation::hull`].
    pub(crate) hull: Vec<u32>,
    /// As [`Triangulation::duplicates`].
    pub(crate) duplicates: Vec<[u32; 2]>,
}

/// [`triangulate_subset`] of a non-empty `subset` written into the front of `tri` and `twin`
/// (room for [`capacity`]`(subset.len())` triangles), vertices in input indices and twins as
/// half-edge ids within `tri`; `None` when the points are collinear (no triangles). Two of
/// these on disjoint parts of one buffer make the parallel build's output without a copy.
#[cfg(feature = "parallel")]
pub(crate) fn triangulate_into(
    points: &[Point2],
    subset: &[u32],
    tri: &mut [[u32; 3]],
    twin: &mut [u32],
) -> Option<Piece> {
    let raw = build_in(points, Some(subset), Slab::new(tri), Slab::new(twin)).ok()?;
    let Raw {
        order,
        mut tri,
        count,
        hull,
        duplicates,
        ..
    } = raw;
    for t in &mut tri[..count] {
        *t = t.map(|i| order[i as usize]);
    }
    Some(Piece {
        count,
        hull,
        duplicates,
    })
}

/// A build's arrays with the ghosts removed: the first `count` triangles, over local vertices.
struct Raw<A, B> {
    pts: Vec<Point2>,
    order: Vec<u32>,
    tri: A,
    twin: B,
    count: usize,
    hull: Vec<u32>,
    duplicates: Vec<[u32; 2]>,
}

/// The build itself, into `tri` and `twin` (empty, with room for [`capacity`] triangles);
/// `Err` with the answer for collinear points, which have no triangles.
fn build_in<A: Grow<[u32; 3]>, B: Grow<u32>>(
    points: &[Point2],
    subset: Option<&[u32]>,
    tri: A,
    twin: B,
) -> Result<Raw<A, B>, Triangulation> {
    let mut order = hilbert_order(points, subset);
    let pts: Vec<Point2> = order.iter().map(|&i| points[i as usize]).collect();

    // The first triangle: the first point, the first point different from it and the first
    // point off their line. Copies of the first point are found by the walk like any other.
    let second = (1..pts.len()).find(|&k| !same2(pts[0], pts[k]));
    let third = second.and_then(|j| {
        (j + 1..pts.len()).find(|&k| orient2d(pts[0], pts[j], pts[k]) != Orientation::Collinear)
    });
    let (Some(second), Some(third)) = (second, third) else {
        drop(pts);
        return Err(collinear(points, subset));
    };
    let mut b = Builder::new(&pts, second as u32, third as u32, tri, twin);
    // Points skipped while looking for the first triangle are copies of the first point or
    // collinear with the first two.
    for v in (1..second)
        .chain(second + 1..third)
        .chain(third + 1..pts.len())
    {
        b.insert(v as u32);
    }
    let (mut tri, mut twin, dups) = b.finish();
    let (hull, ghosts) = ghost_ring(&tri, &twin);
    let duplicates = resolve_duplicates(dups, &mut order);
    let mut hull: Vec<u32> = hull.into_iter().map(|v| order[v as usize]).collect();
    // Start at the lowest point (smallest y, then x); it is always a hull vertex. On a long
    // hull (points on a circle) a pass over the points in index order finds it faster than
    // the hull's order, which reads the coordinates at random.
    let len = subset.map_or(points.len(), <[u32]>::len);
    let lowest = if hull.len() > 4096 && 8 * hull.len() > len {
        let lowest = lowest_kept(points, subset);
        hull.iter().position(|&v| v == lowest)
    } else {
        None
    };
    let lowest = lowest.unwrap_or_else(|| {
        (0..hull.len())
            .min_by(|&i, &j| cmp_yx(points[hull[i] as usize], points[hull[j] as usize]))
            .unwrap_or(0)
    });
    hull.rotate_left(lowest);
    let count = strip_ghosts(&mut tri, &mut twin, ghosts);
    Ok(Raw {
        pts,
        order,
        tri,
        twin,
        count,
        hull,
        duplicates,
    })
}

/// The index of the lowest of `points[subset[..]]` (all points when `subset` is `None`),
/// smallest y then x, and of its copies the smallest index: the kept one, as on the hull.
fn lowest_kept(points: &[Point2], subset: Option<&[u32]>) -> u32 {
    let mut best: Option<u32> = None;
    let mut consider = |i: u32| {
        // Indices come in increasing order: a copy never replaces the first of its group.
        let lower = best.map_or(true, |b| {
            cmp_yx(points[i as usize], points[b as usize]) == std::cmp::Ordering::Less
        });
        if lower {
            best = Some(i);
        }
    };
    match subset {
        Some(ids) => ids.iter().for_each(|&i| consider(i)),
        None => (0..points.len() as u32).for_each(&mut consider),
    }
    best.unwrap_or(0)
}

/// The all-collinear (or all-equal) case: no triangles, the distinct points along the line
/// from the lowest. Rare, so it takes the simple route of the hash-table duplicate search.
fn collinear(points: &[Point2], subset: Option<&[u32]>) -> Triangulation {
    let ids: Vec<u32> = subset.map_or_else(|| (0..points.len() as u32).collect(), <[u32]>::to_vec);
    let gathered: Vec<Point2> = ids.iter().map(|&i| points[i as usize]).collect();
    let duplicates: Vec<[u32; 2]> = crate::input::duplicates(&gathered)
        .into_iter()
        .map(|[d, k]| [ids[d as usize], ids[k as usize]])
        .collect();
    let mut dropped = duplicates.iter().map(|d| d[0]).peekable();
    let mut hull: Vec<u32> = ids
        .iter()
        .copied()
        .filter(|&i| {
            let skip = dropped.peek() == Some(&i);
            if skip {
                dropped.next();
            }
            !skip
        })
        .collect();
    hull.sort_unstable_by(|&a, &b| cmp_yx(points[a as usize], points[b as usize]));
    Triangulation::from_parts(points.len(), Vec::new(), Vec::new(), hull, duplicates)
}

/// Turns the copies the walk met, `[copy, vertex]` in insertion ids, into the documented
/// `[dropped, kept]` pairs of input indices sorted by `dropped`, where `kept` is the smallest
/// index of its group: when a later index was inserted first, the vertex is renamed in
/// `order` (insertion id → input index) so that the triangles use the smallest index too.
fn resolve_duplicates(mut dups: Vec<[u32; 2]>, order: &mut [u32]) -> Vec<[u32; 2]> {
    for d in dups.iter_mut() {
        d[0] = order[d[0] as usize];
    }
    dups.sort_unstable_by_key(|&[copy, vertex]| (vertex, copy));
    let mut out = Vec::with_capacity(dups.len());
    for group in dups.chunk_by(|a, b| a[1] == b[1]) {
        let w = group[0][1] as usize;
        // Sorted by copy: the first is the group's smallest index besides the vertex's own.
        let kept = order[w].min(group[0][0]);
        if kept != order[w] {
            out.push([order[w], kept]);
            order[w] = kept;
        }
        out.extend(group.iter().filter(|p| p[0] != kept).map(|p| [p[0], kept]));
    }
    out.sort_unstable();
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::radix::sort_by_bits;

    #[test]
    fn hilbert_visits_every_cell_once_through_neighbours() {
        for bits in 1..=7 {
            let side = 1u32 << bits;
            let mut cell = vec![None; (side * side) as usize];
            for x in 0..side {
                for y in 0..side {
                    let d = hilbert(bits, x, y) as usize;
                    assert!(cell[d].is_none(), "bits {bits}: index {d} twice");
                    cell[d] = Some((i64::from(x), i64::from(y)));
                }
            }
            let cells: Vec<(i64, i64)> = cell.into_iter().flatten().collect();
            assert_eq!(cells.len(), (side * side) as usize);
            for w in cells.windows(2) {
                let step = (w[0].0 - w[1].0).abs() + (w[0].1 - w[1].1).abs();
                assert_eq!(step, 1, "bits {bits}: {:?} to {:?}", w[0], w[1]);
            }
        }
    }

    #[test]
    fn hilbert_keys_sort_stably_on_the_high_half() {
        let mut state = 1u64;
        let mut keys: Vec<u64> = (0..5000u64)
            .map(|i| {
                state = crate::splitmix::mix(state);
                // Few distinct high halves (many ties), spread over all three digits.
                ((state % 7) * 0x0040_0801) << 32 | i
            })
            .collect();
        let mut expected = keys.clone();
        expected.sort_by_key(|k| k >> 32);
        let mut buf = vec![0; keys.len()];
        sort_by_bits(&mut keys, &mut buf[..], |&k| k, 32, 64);
        assert_eq!(keys, expected);
    }

    /// Triangles as sorted vertex triples, sorted.
    fn triangle_set(t: &Triangulation, map: impl Fn(u32) -> u32) -> Vec<[u32; 3]> {
        let mut set: Vec<[u32; 3]> = t
            .triangles()
            .iter()
            .map(|tr| {
                let mut tr = tr.map(&map);
                tr.sort_unstable();
                tr
            })
            .collect();
        set.sort_unstable();
        set
    }

    #[test]
    fn long_hulls_start_at_the_lowest_kept_point() {
        // Every point on the hull (a parabola through integer points), the lowest one given
        // three times: the hull starts at its smallest index, with or without a subset.
        let mut points: Vec<Point2> = (-6000..=6000)
            .map(|x| [f64::from(x), f64::from(x * x)])
            .collect();
        points.rotate_left(3000); // the lowest point, (0, 0), at index 3000
        points.insert(1000, [0.0, 0.0]);
        points.push([0.0, 0.0]);
        let t = triangulate_subset(&points, None);
        assert_eq!(t.hull().len(), 12_001);
        assert_eq!(t.hull()[0], 1000);
        assert_eq!(t.duplicates(), &[[3001, 1000], [12_002, 1000]]);
        let subset: Vec<u32> = (0..points.len() as u32).filter(|&i| i != 1000).collect();
        let part = triangulate_subset(&points, Some(&subset));
        assert_eq!(part.hull()[0], 3001);
        // The other hull vertices follow counter-clockwise: x increasing from the lowest.
        assert!(part.hull()[1..]
            .windows(2)
            .take(5000)
            .all(|w| points[w[0] as usize][0] < points[w[1] as usize][0]));
    }

    #[test]
    fn subset_matches_the_gathered_points_in_global_indices() {
        // Integer points with many copies, where a copy with a larger index is often inserted
        // before the smallest one, plus collinear runs and cocircular quadruples.
        let mut state = 7u64;
        let points: Vec<Point2> = (0..3000)
            .map(|_| {
                state = crate::splitmix::mix(state);
                [(state % 23) as f64, ((state >> 20) % 19) as f64]
            })
            .collect();
        let subset: Vec<u32> = (0..points.len() as u32).filter(|i| i % 3 != 1).collect();
        let gathered: Vec<Point2> = subset.iter().map(|&i| points[i as usize]).collect();
        let whole = triangulate_subset(&gathered, None);
        let part = triangulate_subset(&points, Some(&subset));
        let g = |i: u32| subset[i as usize];
        assert_eq!(part.num_points(), points.len());
        assert_eq!(triangle_set(&part, |i| i), triangle_set(&whole, g));
        assert_eq!(
            part.hull(),
            whole.hull().iter().map(|&i| g(i)).collect::<Vec<_>>()
        );
        let dups: Vec<[u32; 2]> = whole.duplicates().iter().map(|d| d.map(g)).collect();
        assert_eq!(part.duplicates(), dups.as_slice());
        assert_eq!(
            whole.duplicates(),
            crate::input::duplicates(&gathered).as_slice()
        );
        assert!(!whole.duplicates().is_empty());
    }
}
