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
//! [`incircle`]. The outside of the convex hull is covered by *ghost* triangles sharing a
//! virtual vertex at infinity, so a point outside the hull is just a point inside a ghost
//! triangle and hull repair is ordinary flipping. Storage is delaunator's compact layout
//! (`u32` vertices and twin half-edges), ghosts are stripped at the end. Exact duplicates need
//! no separate pass: the walk ends on the lines of two edges of a triangle exactly when the
//! point equals their common vertex, and the copy is recorded instead of inserted (the kept
//! index is made the smallest of its group at the end).
//!
//! ## Cocircular points: the tie rule
//!
//! When four points are exactly cocircular, [`incircle`] is `On` and the Delaunay triangulation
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

#[cfg(feature = "parallel")]
mod parallel;
#[cfg(feature = "parallel")]
pub use parallel::triangulate_parallel;
#[cfg(feature = "parallel")]
#[doc(hidden)]
pub use parallel::{triangulate_parallel_from, Path};

use crate::predicates::{incircle, orient2d, orient2d_det_bound, CircleSide, Orientation};
use crate::triangulation::{next, prev, Triangulation, NONE};
use crate::{Error, Point2};
use std::ops::DerefMut;

/// The virtual vertex at infinity shared by all ghost triangles.
const INF: u32 = u32::MAX - 1;
/// Position in its triangle of the half-edge after / before the one at position `k`.
const NEXT: [u32; 3] = [1, 2, 0];
const PREV: [u32; 3] = [2, 0, 1];
/// The side to cross for each set of outer sides (bit k: side k) and a random bit.
const CROSS: [[u32; 2]; 8] = [
    [0, 0],
    [0, 0],
    [1, 1],
    [0, 1],
    [2, 2],
    [0, 2],
    [1, 2],
    [0, 1],
];

/// The Delaunay triangulation of `points`.
///
/// Returns the shared [`Triangulation`]: counter-clockwise triangles indexing `points`,
/// half-edge twins (`NONE` on the hull), the hull with its collinear boundary points,
/// counter-clockwise from the lowest point (smallest y, then smallest x), and the exact
/// duplicates as `[dropped, kept]` pairs (only `kept`, the smallest index, is a vertex).
///
/// Every decision is exact ([`orient2d`], [`incircle`]), for every finite input: integer grids,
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

/// [`triangulate`] before the renaming to input indices (see [`Local`]), with its checks.
pub(crate) fn triangulate_local(points: &[Point2]) -> Result<Built, Error> {
    check(points)?;
    Ok(build(points, None))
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

/// The Delaunay triangulation over the points in insertion order (Hilbert order within the
/// rounds), before its vertices are renamed to input indices: consumers that read the
/// coordinates of every triangle or edge (Voronoi vertices, the EMST's edge lengths) read
/// them here from memory in spatial order instead of at random through the input indices.
pub(crate) struct Local {
    /// The coordinates of local vertex `v`: `points[order[v]]`.
    pub(crate) pts: Vec<Point2>,
    /// Local vertex → input index (for duplicates, the kept copy: the smallest index).
    pub(crate) order: Vec<u32>,
    /// Counter-clockwise triangles over local vertices, no ghosts.
    pub(crate) tri: Vec<[u32; 3]>,
    /// Half-edge twins as in [`Triangulation::halfedges`].
    pub(crate) twin: Vec<u32>,
    /// The hull in input indices, from the lowest point, as in [`Triangulation::hull`].
    pub(crate) hull: Vec<u32>,
    /// As [`Triangulation::duplicates`] (input indices).
    pub(crate) duplicates: Vec<[u32; 2]>,
}

/// What [`build`] gives: triangles over local vertices, or the all-collinear case, which has
/// no triangles and is built in input indices directly.
pub(crate) enum Built {
    Local(Local),
    Collinear(Triangulation),
}

impl Local {
    /// The shared [`Triangulation`] in input indices (the triangle order is kept).
    pub(crate) fn into_triangulation(self, num_points: usize) -> Triangulation {
        let Local {
            pts,
            order,
            mut tri,
            twin,
            hull,
            duplicates,
        } = self;
        drop(pts);
        for t in tri.iter_mut() {
            *t = t.map(|i| order[i as usize]);
        }
        Triangulation::from_parts(num_points, tri, twin, hull, duplicates)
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
    let same = |p: Point2, q: Point2| p[0] == q[0] && p[1] == q[1];
    let second = (1..pts.len()).find(|&k| !same(pts[0], pts[k]));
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
    let Builder {
        mut tri,
        mut twin,
        dups,
        ..
    } = b;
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

/// The hull, counter-clockwise from any vertex, in insertion ids, and the ghost triangles:
/// the finite edges of the ghosts, walked around their ring.
fn ghost_ring(tri: &[[u32; 3]], twin: &[u32]) -> (Vec<u32>, Vec<u32>) {
    let Some(first) = tri.iter().position(|t| t.contains(&INF)) else {
        return (Vec::new(), Vec::new());
    };
    let (mut hull, mut ghosts) = (Vec::new(), Vec::new());
    let mut g = first;
    loop {
        ghosts.push(g as u32);
        let v = tri[g];
        let k = v.iter().position(|&x| x == INF).unwrap_or(0);
        // Ghost (∞, x, y) holds hull edge y → x; its edge ∞ → x leads to the ghost of the
        // next hull edge, x → z.
        hull.push(v[(k + 2) % 3]);
        g = (twin[3 * g + k] / 3) as usize;
        if g == first || hull.len() > tri.len() {
            break;
        }
    }
    (hull, ghosts)
}

/// Removes the ghost triangles in place. Work and memory O(h) for h ghosts: the hull edges
/// facing a ghost get `NONE`, then each ghost below the final count is overwritten by a real
/// triangle from past it, whose neighbours are told its new place. The triangle order changes,
/// the triangle set does not.
fn strip_ghosts(tri: &mut [[u32; 3]], twin: &mut [u32], mut ghosts: Vec<u32>) -> usize {
    let count = tri.len() - ghosts.len();
    for &g in &ghosts {
        for k in 0..3 {
            let e = 3 * g as usize + k;
            let f = twin[e] as usize;
            if !tri[f / 3].contains(&INF) {
                twin[f] = NONE;
            }
        }
    }
    ghosts.sort_unstable();
    let holes = ghosts.iter().map(|&g| g as usize).filter(|&g| g < count);
    let movers: Vec<usize> = (count..tri.len())
        .filter(|&j| !tri[j].contains(&INF))
        .collect();
    move_into(tri, twin, holes, movers);
    count
}

/// Moves triangle `movers[i]` into slot `holes[i]` (as far as both go), with its twins, and
/// tells its neighbours its new place. A neighbour that moves later carries the news along.
pub(crate) fn move_into(
    tri: &mut [[u32; 3]],
    twin: &mut [u32],
    holes: impl Iterator<Item = usize>,
    movers: Vec<usize>,
) {
    for (g, j) in holes.zip(movers) {
        tri[g] = tri[j];
        for k in 0..3 {
            let f = twin[3 * j + k];
            twin[3 * g + k] = f;
            if f != NONE {
                twin[f as usize] = (3 * g + k) as u32;
            }
        }
    }
}

/// Insertion order of `points[subset[..]]` (all points when `subset` is `None`), as input
/// indices: a biased randomized insertion order (BRIO: rounds growing geometrically by a
/// factor 8, the last one seven eighths of the points, as CGAL's multiscale sort, drawn by a
/// hash of the index) with each round sorted along a Hilbert curve over the bounding box on a
/// 2¹⁶ × 2¹⁶ grid, fine enough that even dense clusters spread over many cells (on a grid of
/// about n cells a cluster shares a few cells, which leaves its points in random order and
/// makes the walks long). The rounds keep the expected number of flips per insertion
/// constant, the curve keeps the walks short and the memory accesses local. The order
/// affects speed only, never the result.
fn hilbert_order(points: &[Point2], subset: Option<&[u32]>) -> Vec<u32> {
    const BITS: u32 = 16;
    let len = subset.map_or(points.len(), <[u32]>::len);
    let id = |i: usize| subset.map_or(i as u32, |s| s[i]);
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for i in 0..len {
        let p = points[id(i) as usize];
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    // About log₈ len rounds.
    let rounds = (usize::BITS - len.leading_zeros()) as usize / 3 + 1;
    let round_of = |i: u32| {
        let level = (mix(u64::from(i)).trailing_zeros() / 3) as usize;
        rounds - 1 - level.min(rounds - 1)
    };
    // Halved so that spans near f64::MAX do not overflow; the order only affects speed.
    let span = [0, 1].map(|k| hi[k] * 0.5 - lo[k] * 0.5);
    let side = f64::from((1u32 << BITS) - 1);
    let quant = |c: f64, k: usize| -> u32 {
        if span[k] > 0.0 {
            let s = (c * 0.5 - lo[k] * 0.5) / span[k] * side;
            s.clamp(0.0, side) as u32
        } else {
            0
        }
    };
    // Rounds by a counting sort (index order inside each), then each round by its keys.
    let mut start = vec![0usize; rounds + 1];
    for i in 0..len {
        start[round_of(id(i)) + 1] += 1;
    }
    for r in 0..rounds {
        start[r + 1] += start[r];
    }
    let mut fill = start.clone();
    let mut keyed = vec![0u64; len];
    for i in 0..len {
        let i = id(i);
        let p = points[i as usize];
        let r = round_of(i);
        let h = hilbert(BITS, quant(p[0], 0), quant(p[1], 1));
        keyed[fill[r]] = (u64::from(h) << 32) | u64::from(i);
        fill[r] += 1;
    }
    drop(fill);
    let mut buf = vec![0u64; len];
    for r in start.windows(2) {
        radix_sort_high(&mut keyed[r[0]..r[1]], &mut buf[r[0]..r[1]]);
    }
    drop(buf);
    keyed.into_iter().map(|k| k as u32).collect()
}

/// Stable LSD radix sort of `keys` on their high 32 bits, in three passes of 11 bits (the
/// counters stay in L1), all histograms from one read; equal keys keep their order, so ties
/// stay in index order. `buf` is scratch of the same length.
fn radix_sort_high(keys: &mut [u64], buf: &mut [u64]) {
    const DIGIT: u32 = 11;
    const RADIX: usize = 1 << DIGIT;
    const PASSES: usize = 3;
    let mask = (RADIX - 1) as u64;
    let mut count = vec![0u32; PASSES * RADIX];
    for &k in keys.iter() {
        for p in 0..PASSES {
            let d = ((k >> (32 + p as u32 * DIGIT)) & mask) as usize;
            count[p * RADIX + d] += 1;
        }
    }
    let mut in_buf = false;
    for (p, count) in count.chunks_mut(RADIX).enumerate() {
        if count.iter().any(|&c| c as usize == keys.len()) {
            // Every key has the same digit: the pass would be the identity.
            continue;
        }
        let mut start = 0;
        for c in count.iter_mut() {
            let here = *c;
            *c = start;
            start += here;
        }
        let shift = 32 + p as u32 * DIGIT;
        let (src, dst): (&[u64], &mut [u64]) = if in_buf { (buf, keys) } else { (keys, buf) };
        for &k in src {
            let d = ((k >> shift) & mask) as usize;
            dst[count[d] as usize] = k;
            count[d] += 1;
        }
        in_buf = !in_buf;
    }
    if in_buf {
        keys.copy_from_slice(buf);
    }
}

/// A 64-bit mixing hash (splitmix64's finalizer).
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// Position of cell (x, y) of the 2^bits × 2^bits grid along the Hilbert curve (`bits` ≤ 16),
/// branch-free: the state machine of the classic loop run as a parallel prefix scan over the
/// bits (Fabian Giesen's formulation, public domain).
pub(crate) fn hilbert(bits: u32, x: u32, y: u32) -> u32 {
    const FULL: u32 = 0xffff;
    let (x, y) = (x << (16 - bits), y << (16 - bits));
    let (mut a, mut b, mut c, mut d);
    {
        let a0 = x ^ y;
        let b0 = FULL ^ a0;
        let c0 = FULL ^ (x | y);
        let d0 = x & (y ^ FULL);
        a = a0 | (b0 >> 1);
        b = (a0 >> 1) ^ a0;
        c = ((c0 >> 1) ^ (b0 & (d0 >> 1))) ^ c0;
        d = ((a0 & (c0 >> 1)) ^ (d0 >> 1)) ^ d0;
    }
    for s in [2, 4] {
        let (a0, b0, c0, d0) = (a, b, c, d);
        a = (a0 & (a0 >> s)) ^ (b0 & (b0 >> s));
        b = (a0 & (b0 >> s)) ^ (b0 & ((a0 ^ b0) >> s));
        c ^= (a0 & (c0 >> s)) ^ (b0 & (d0 >> s));
        d ^= (b0 & (c0 >> s)) ^ ((a0 ^ b0) & (d0 >> s));
    }
    let (c0, d0) = (c, d);
    c ^= (a & (c0 >> 8)) ^ (b & (d0 >> 8));
    d ^= (b & (c0 >> 8)) ^ ((a ^ b) & (d0 >> 8));
    let a = c ^ (c >> 1);
    let b = d ^ (d >> 1);
    let i0 = x ^ y;
    let i1 = b | (FULL ^ (i0 | a));
    ((interleave(i1) << 1) | interleave(i0)) >> (32 - 2 * bits)
}

/// Spreads the low 16 bits of `x` to the even bit positions.
fn interleave(mut x: u32) -> u32 {
    x = (x | (x << 8)) & 0x00ff_00ff;
    x = (x | (x << 4)) & 0x0f0f_0f0f;
    x = (x | (x << 2)) & 0x3333_3333;
    x = (x | (x << 1)) & 0x5555_5555;
    x
}

/// Exact in-circle test with the symbolic perturbation of the module docs: is `d` inside the
/// circle through the counter-clockwise triangle `a, b, c` after perturbation? Never a tie.
/// Inlined into the flip loop (which the compiler does not always choose on its own: a
/// separate call cost 10 % of the build); the tie-break is out of line.
#[inline(always)]
fn inside_perturbed(a: Point2, b: Point2, c: Point2, d: Point2) -> bool {
    match incircle(a, b, c, d) {
        CircleSide::Inside => true,
        CircleSide::Outside => false,
        CircleSide::On => inside_after_perturbation(a, b, c, d),
    }
}

/// [`inside_perturbed`] for four cocircular points (common on lattices: not cold).
#[inline(never)]
fn inside_after_perturbation(a: Point2, b: Point2, c: Point2, d: Point2) -> bool {
    let mut ranked = [(a, 0u8), (b, 1), (c, 2), (d, 3)];
    ranked.sort_unstable_by(|p, q| cmp_xy(p.0, q.0));
    // The coefficient of the largest perturbation is a 3×3 orientation of the other three
    // points; when it vanishes (they are collinear) the next one decides.
    for &(_, who) in ranked[2..].iter().rev() {
        let o = match who {
            3 => return false,
            2 => orient2d(a, b, d),
            1 => orient2d(a, d, c),
            _ => orient2d(d, b, c),
        };
        if o != Orientation::Collinear {
            return o == Orientation::Ccw;
        }
    }
    // Four distinct cocircular points never have two collinear triples among the two
    // largest; kept for totality.
    false
}

/// Exact lexicographic order by x, then y, with −0 equal to +0 (as the predicates see them).
fn cmp_xy(p: Point2, q: Point2) -> std::cmp::Ordering {
    (p[0] + 0.0)
        .total_cmp(&(q[0] + 0.0))
        .then((p[1] + 0.0).total_cmp(&(q[1] + 0.0)))
}

/// Exact order by y, then x: the lowest point is the smallest.
fn cmp_yx(p: Point2, q: Point2) -> std::cmp::Ordering {
    cmp_xy([p[1], p[0]], [q[1], q[0]])
}

/// Where the walk found a point.
enum Location {
    /// Strictly inside this triangle (real or ghost).
    Face(u32),
    /// On the interior of this half-edge of a real triangle.
    Edge(u32),
    /// On this existing vertex (insertion id): the point is a copy of it.
    Vertex(u32),
}

/// Where a build writes its triangles and twins: vectors that grow (one build), or the front
/// of a slice of a buffer that the two pieces of the parallel build share, so that its output
/// needs no copy. Reads and writes go through the filled part.
trait Grow<T>: DerefMut<Target = [T]> {
    fn push(&mut self, x: T);
    fn extend_from_slice(&mut self, xs: &[T]);
}

impl<T: Copy> Grow<T> for Vec<T> {
    #[inline]
    fn push(&mut self, x: T) {
        Vec::push(self, x);
    }
    #[inline]
    fn extend_from_slice(&mut self, xs: &[T]) {
        Vec::extend_from_slice(self, xs);
    }
}

/// A slice filled from the front; the build's bound on its size ([`capacity`]) is the
/// slice's length.
#[cfg(feature = "parallel")]
struct Slab<'s, T> {
    buf: &'s mut [T],
    len: usize,
}

#[cfg(feature = "parallel")]
impl<'s, T> Slab<'s, T> {
    fn new(buf: &'s mut [T]) -> Self {
        Slab { buf, len: 0 }
    }
}

#[cfg(feature = "parallel")]
impl<T> std::ops::Deref for Slab<'_, T> {
    type Target = [T];
    #[inline]
    fn deref(&self) -> &[T] {
        &self.buf[..self.len]
    }
}

#[cfg(feature = "parallel")]
impl<T> DerefMut for Slab<'_, T> {
    #[inline]
    fn deref_mut(&mut self) -> &mut [T] {
        &mut self.buf[..self.len]
    }
}

#[cfg(feature = "parallel")]
impl<T: Copy> Grow<T> for Slab<'_, T> {
    #[inline]
    fn push(&mut self, x: T) {
        self.buf[self.len] = x;
        self.len += 1;
    }
    #[inline]
    fn extend_from_slice(&mut self, xs: &[T]) {
        self.buf[self.len..self.len + xs.len()].copy_from_slice(xs);
        self.len += xs.len();
    }
}

/// Triangles (with ghosts) under construction, over the points in insertion order.
struct Builder<'a, A, B> {
    pts: &'a [Point2],
    tri: A,
    twin: B,
    stack: Vec<u32>,
    /// Copies met by the walk: `[copy, vertex]` in insertion ids.
    dups: Vec<[u32; 2]>,
    last: u32,
    seed: u32,
}

impl<'a, A: Grow<[u32; 3]>, B: Grow<u32>> Builder<'a, A, B> {
    /// The first triangle (points 0, `second` and `third`, made counter-clockwise) and its 3
    /// ghosts, written into the empty `tri` and `twin`.
    fn new(pts: &'a [Point2], second: u32, third: u32, tri: A, twin: B) -> Self {
        let mut b = Builder {
            pts,
            tri,
            twin,
            stack: Vec::with_capacity(64),
            dups: Vec::new(),
            last: 0,
            seed: 0x9e37_79b9,
        };
        let (p, q) =
            if orient2d(pts[0], pts[second as usize], pts[third as usize]) == Orientation::Ccw {
                (second, third)
            } else {
                (third, second)
            };
        let v = [0, p, q];
        b.tri.push(v);
        for k in 0..3 {
            b.tri.push([v[(k + 1) % 3], v[k], INF]);
        }
        b.twin.extend_from_slice(&[NONE; 12]);
        for e in 0..12 {
            for f in 0..12 {
                let (e32, f32) = (e as u32, f as u32);
                if b.v(e32) == b.v(next(f32)) && b.v(next(e32)) == b.v(f32) {
                    b.twin[e] = f as u32;
                }
            }
        }
        b
    }

    #[inline]
    fn is_ghost(&self, t: u32) -> bool {
        self.tri[t as usize].contains(&INF)
    }

    /// The start vertex of half-edge `e` (through the flat view: no division by 3).
    #[inline]
    fn v(&self, e: u32) -> u32 {
        self.tri.as_flattened()[e as usize]
    }

    #[inline]
    fn set(&mut self, e: u32, x: u32) {
        self.tri.as_flattened_mut()[e as usize] = x;
    }

    #[inline]
    fn link(&mut self, e: u32, f: u32) {
        self.twin[e as usize] = f;
        self.twin[f as usize] = e;
    }

    /// A random bit (xorshift).
    #[inline]
    fn rand_bit(&mut self) -> usize {
        self.seed ^= self.seed << 13;
        self.seed ^= self.seed >> 17;
        self.seed ^= self.seed << 5;
        (self.seed >> 31) as usize
    }

    /// Remembering stochastic walk from the last insertion: cross any edge that has `p`
    /// strictly on its outer side, entering a ghost only through a hull edge.
    fn locate(&mut self, p: Point2) -> Location {
        let mut t = self.last;
        if self.is_ghost(t) {
            // Step through the ghost's one finite edge into the real triangle behind it.
            for k in 0..3 {
                let e = 3 * t + k;
                if self.v(e) != INF && self.v(next(e)) != INF {
                    t = self.twin[e as usize] / 3;
                    break;
                }
            }
        }
        let mut from = NONE;
        loop {
            let corners = self.tri[t as usize];
            let q = corners.map(|v| self.pts[v as usize]);
            // All three sides at once, then one branch: which sides have `p` strictly on
            // their outer side (the entry side never has). Cheaper than a branch per test,
            // whose outcome the predictor cannot guess.
            let mut outer = 0usize;
            let mut unsure = 0usize;
            for k in 0..3 {
                let (det, bound) = orient2d_det_bound(q[k], q[NEXT[k] as usize], p);
                let entry = 3 * t + k as u32 == from;
                outer |= usize::from((det < -bound) & !entry) << k;
                // Not `<=`: an overflow makes `det` NaN, which only the exact stages settle.
                let sure = det.abs() > bound;
                unsure |= usize::from(!sure & !entry) << k;
            }
            let mut on = [false; 3];
            if unsure != 0 {
                for k in 0..3 {
                    if unsure & (1 << k) != 0 {
                        match orient2d(q[k], q[NEXT[k] as usize], p) {
                            Orientation::Cw => outer |= 1 << k,
                            Orientation::Collinear => on[k] = true,
                            Orientation::Ccw => {}
                        }
                    }
                }
            }
            if outer != 0 {
                // Of two outer sides, a random one: the stochastic walk, which always ends.
                let k = CROSS[outer][self.rand_bit()];
                let f = self.twin[(3 * t + k) as usize];
                let u = f / 3;
                if self.is_ghost(u) {
                    return Location::Face(u);
                }
                from = f;
                t = u;
                continue;
            }
            // On the lines of two edges means on their common vertex.
            return match on {
                [false, false, false] => Location::Face(t),
                [true, false, false] => Location::Edge(3 * t),
                [false, true, false] => Location::Edge(3 * t + 1),
                [false, false, true] => Location::Edge(3 * t + 2),
                [true, true, _] => Location::Vertex(self.v(3 * t + 1)),
                [false, true, true] => Location::Vertex(self.v(3 * t + 2)),
                [true, false, true] => Location::Vertex(self.v(3 * t)),
            };
        }
    }

    fn insert(&mut self, v: u32) {
        let p = self.pts[v as usize];
        match self.locate(p) {
            Location::Face(t) => self.split_face(t, v),
            Location::Edge(e) => self.split_edge(e, v),
            Location::Vertex(w) => self.dups.push([v, w]),
        }
    }

    /// Splits triangle `t` (real or ghost) into three around `v`, then legalizes.
    fn split_face(&mut self, t: u32, v: u32) {
        let i = 3 * t as usize;
        let [v0, v1, v2] = self.tri[t as usize];
        let [h1, h2] = [self.twin[i + 1], self.twin[i + 2]];
        let u = self.tri.len() as u32;
        let w = u + 1;
        self.tri[t as usize][2] = v;
        self.tri.push([v1, v2, v]);
        self.tri.push([v2, v0, v]);
        self.twin.extend_from_slice(&[NONE; 6]);
        let (t3, u3, w3) = (3 * t, 3 * u, 3 * w);
        self.link(u3, h1);
        self.link(w3, h2);
        self.link(t3 + 1, u3 + 2);
        self.link(u3 + 1, w3 + 2);
        self.link(w3 + 1, t3 + 2);
        self.legalize(t3);
        self.legalize(u3);
        self.legalize(w3);
        self.set_last(t);
    }

    /// Splits the edge `e` of a real triangle (and its twin, real or ghost) at `v`.
    fn split_edge(&mut self, e: u32, v: u32) {
        let f = self.twin[e as usize];
        let (ne, pe, nf, pf) = (next(e), prev(e), next(f), prev(f));
        let a = self.v(e);
        let b = self.v(ne);
        let c = self.v(pe);
        let d = self.v(pf);
        let (hc, hd) = (self.twin[pe as usize], self.twin[pf as usize]);
        let t2 = self.tri.len() as u32;
        let u2 = t2 + 1;
        self.set(e, v);
        self.set(f, v);
        self.tri.push([a, v, c]);
        self.tri.push([b, v, d]);
        self.twin.extend_from_slice(&[NONE; 6]);
        let (t3, u3) = (3 * t2, 3 * u2);
        self.link(e, u3);
        self.link(pe, t3 + 1);
        self.link(t3, f);
        self.link(pf, u3 + 1);
        self.link(t3 + 2, hc);
        self.link(u3 + 2, hd);
        self.legalize(ne);
        self.legalize(t3 + 2);
        self.legalize(nf);
        self.legalize(u3 + 2);
        self.set_last(e / 3);
    }

    fn set_last(&mut self, t: u32) {
        self.last = t;
    }

    /// Lawson flips around the new point: `a0` is opposite it in its triangle. One of the two
    /// edges a flip exposes is tested next directly, the other waits on the stack.
    fn legalize(&mut self, a0: u32) {
        let mut a = a0;
        loop {
            let b = self.twin[a as usize];
            let (ka, kb) = ((a % 3) as usize, (b % 3) as usize);
            let (ta, tb) = (a - ka as u32, b - kb as u32);
            let (na, pa, pb) = (ta + NEXT[ka], ta + PREV[ka], tb + PREV[kb]);
            let pr = self.v(a);
            let pl = self.v(na);
            let p0 = self.v(pa);
            let p1 = self.v(pb);
            let pt = |i: u32| self.pts[i as usize];
            let flip = if p1 == INF {
                false
            } else if pl == INF {
                // Ghost (pr, ∞, p0): flipping makes (p0, pr, p1) real, valid when convex.
                orient2d(pt(p0), pt(pr), pt(p1)) == Orientation::Ccw
            } else if pr == INF {
                orient2d(pt(p1), pt(pl), pt(p0)) == Orientation::Ccw
            } else {
                inside_perturbed(pt(pr), pt(pl), pt(p0), pt(p1))
            };
            if !flip {
                match self.stack.pop() {
                    Some(x) => a = x,
                    None => return,
                }
                continue;
            }
            self.set(a, p1);
            self.set(b, p0);
            let (hpb, hpa) = (self.twin[pb as usize], self.twin[pa as usize]);
            self.link(a, hpb);
            self.link(b, hpa);
            self.link(pa, pb);
            self.stack.push(a);
            a = tb + NEXT[kb];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
    fn radix_sort_is_a_stable_sort_on_the_high_half() {
        let mut state = 1u64;
        let mut keys: Vec<u64> = (0..5000u64)
            .map(|i| {
                state = mix(state);
                // Few distinct high halves (many ties), spread over all three digits.
                ((state % 7) * 0x0040_0801) << 32 | i
            })
            .collect();
        let mut expected = keys.clone();
        expected.sort_by_key(|k| k >> 32);
        let mut buf = vec![0; keys.len()];
        radix_sort_high(&mut keys, &mut buf);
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
                state = mix(state);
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
