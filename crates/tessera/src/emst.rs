//! The Euclidean minimum spanning tree: [`emst`].

use crate::delaunay::local::{triangulate_local, Built, Local};
use crate::predicates::cmp_dist2;
use crate::radix::{sort_by_bits, Scratch};
use crate::triangulation::{Triangulation, NONE};
use crate::union_find::UnionFind;
use crate::{Error, Point2};
use std::cmp::Ordering;

/// The Euclidean minimum spanning tree of `points`, as edges `[i, j]` (`i < j`, input
/// indices) in order of increasing length; exact duplicates are joined to their kept copy by
/// zero-length edges first, so the tree spans every input point: n − 1 edges for n points.
///
/// Kruskal's algorithm on the edges of the Delaunay triangulation, which contain every
/// minimum spanning tree (the lecture's theorem: an MST edge has an empty diametral circle),
/// less the longest side of each triangle (the greatest edge of a cycle is in no minimum
/// spanning tree), which leaves about 1.3n of the 3n edges of random points. Lengths are
/// compared exactly ([`cmp_dist2`]); among equal lengths the smaller index pair goes first,
/// so the tree is deterministic. When all points are collinear it is the path along the
/// line.
///
/// Complexity: O(n log n): the triangulation, a radix sort of the edges left by rounded
/// length with an exact pass over the near ties, and near-linear union–find.
///
/// # Errors
/// As [`crate::delaunay::triangulate`]: [`Error::TooFewPoints`] for no points,
/// [`Error::NonFinite`], [`Error::TooManyPoints`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// // A unit square with its centre: the centre connects to every corner.
/// let pts = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0], [1.0, 1.0], [2.0, 0.0]];
/// let tree = tessera::emst(&pts)?;
/// assert_eq!(tree.len(), 5); // n − 1, the duplicate of point 1 included
/// assert_eq!(tree[0], [1, 5]); // the zero-length edge comes first
/// assert!(tree[1..].iter().all(|e| e.contains(&4)));
/// # Ok(())
/// # }
/// ```
pub fn emst(points: &[Point2]) -> Result<Vec<[u32; 2]>, Error> {
    Ok(match triangulate_local(points)? {
        Built::Local(local) => from_local(local),
        Built::Collinear(tri) => collinear(points, &tri),
    })
}

/// [`emst`] with the triangulation built on every core: the same tree (edges and order), from
/// [`crate::delaunay::triangulate_parallel`] (feature `parallel`). The rest runs on one thread,
/// over the vertices renumbered in the order the triangles meet them (one pass), so that the
/// coordinates are read in spatial order as in [`emst`].
///
/// # Errors
/// As [`emst`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// let pts = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0], [1.0, 1.0], [2.0, 0.0]];
/// assert_eq!(tessera::emst_parallel(&pts)?, tessera::emst(&pts)?);
/// # Ok(())
/// # }
/// ```
#[cfg(feature = "parallel")]
pub fn emst_parallel(points: &[Point2]) -> Result<Vec<[u32; 2]>, Error> {
    let tri = crate::delaunay::triangulate_parallel(points)?;
    if tri.triangles().is_empty() {
        return Ok(collinear(points, &tri));
    }
    let (n, mut tri, twin, hull, duplicates) = tri.into_parts();
    // Vertices renumbered in the order the triangles (built piece by piece along a curve) meet
    // them, so the lengths are read from coordinates in spatial order; the dropped copies of
    // duplicates, in no triangle, go last.
    let mut local = vec![NONE; n];
    let mut order: Vec<u32> = Vec::with_capacity(n);
    for t in tri.iter_mut() {
        for v in t.iter_mut() {
            let slot = &mut local[*v as usize];
            if *slot == NONE {
                *slot = order.len() as u32;
                order.push(*v);
            }
            *v = *slot;
        }
    }
    order.extend((0..n as u32).filter(|&v| local[v as usize] == NONE));
    let pts = order.iter().map(|&v| points[v as usize]).collect();
    Ok(from_local(Local {
        pts,
        order,
        tri,
        twin,
        hull,
        duplicates,
    }))
}

/// An edge: the bits of its sort key (its rounded squared length, or while ties are ordered
/// another key), high word first, then its two vertices. Plain words, so that the radix sort
/// can use the triangulation's twin array as its buffer (no fresh pages to fault in).
type Item = [u32; 4];

fn item(key: u64, pair: [u32; 2]) -> Item {
    [(key >> 32) as u32, key as u32, pair[0], pair[1]]
}

fn key(e: &Item) -> u64 {
    (u64::from(e[0]) << 32) | u64::from(e[1])
}

/// The rounded squared length of `ab`, the way [`cmp_dist2`]'s filter rounds it: within
/// 4 ulps of the true value unless it underflows or overflows. Non-negative, never NaN (the
/// coordinates are finite), so its bits order like the values.
#[inline]
fn len2(a: Point2, b: Point2) -> u64 {
    let (dx, dy) = (a[0] - b[0], a[1] - b[1]);
    (dx * dx + dy * dy).to_bits()
}

/// Whether two rounded squared lengths ([`len2`]) are too close for their order to be the
/// order of the true lengths. Each is within 4 ulps of the true value unless it underflowed or
/// overflowed. For non-negative floats the difference of the bit patterns counts the ulps
/// between them, so normal keys more than 16 steps apart are in the true order (in one binade
/// they are more than 16 ulps apart; across a binade boundary the steps above it are ulps of
/// the larger key, twice those below). Closer ones and all keys in the subnormal or infinite
/// range are compared exactly. A grouping for the exact comparisons, never a decision.
#[inline]
fn close(a: u64, b: u64) -> bool {
    // Exponent field in 1..=0x7fe: a normal number (the sign bit is clear).
    let normal = |x: u64| (x >> 52).wrapping_sub(1) < 0x7fe;
    !(normal(a) & normal(b)) || a.abs_diff(b) <= 16
}

/// The zero-length edges of the duplicates, sorted: they come first in the tree.
fn zero_length(duplicates: &[[u32; 2]], capacity: usize) -> Vec<[u32; 2]> {
    let mut out = Vec::with_capacity(capacity);
    out.extend(duplicates.iter().map(|&[d, k]| [d.min(k), d.max(k)]));
    out.sort_unstable();
    out
}

/// All points on a line: the path through them, in length order.
fn collinear(points: &[Point2], tri: &Triangulation) -> Vec<[u32; 2]> {
    let mut out = zero_length(tri.duplicates(), points.len().saturating_sub(1));
    let mut edges: Vec<Item> = tri
        .hull()
        .windows(2)
        .map(|w| {
            item(
                len2(points[w[0] as usize], points[w[1] as usize]),
                [w[0], w[1]],
            )
        })
        .collect();
    let sets = UnionFind::new(points.len());
    let distinct = points.len() - tri.duplicates().len();
    let tree = Tree::new(sets, distinct, &mut out);
    let differ = differing(&edges);
    sort_and_take(points, &|v| v, &mut edges, differ, Vec::new(), tree);
    out
}

/// The tree from the triangulation over local vertex ids: lengths read from the coordinates
/// in insertion (spatial) order, union–find over local ids (the same tree), input ids only
/// for the tie order and the output.
fn from_local(local: Local) -> Vec<[u32; 2]> {
    let Local {
        pts,
        order,
        tri,
        twin,
        hull,
        duplicates,
    } = local;
    let n = pts.len();
    let mut out = zero_length(&duplicates, n.saturating_sub(1));
    let input = |v: u32| order[v as usize];
    let (mut edges, differ) = candidate_edges(&pts, &tri, &twin, hull.len(), &input);
    // The arrays of the triangulation, no longer needed, become the sort's buffer and the
    // union–find's parents.
    let sets = UnionFind::in_storage(tri.into_flattened(), n);
    let tree = Tree::new(sets, n - duplicates.len(), &mut out);
    sort_and_take(&pts, &input, &mut edges, differ, twin, tree);
    out
}

/// The Delaunay edges that are the longest side of neither of their triangles, with their
/// rounded squared lengths, in local ids (`hull`: the number of hull edges), and the bits in
/// which those keys differ (for [`radix_sort`]: any bit set in some key and clear in another
/// is set at or below the highest bit of least ⊕ greatest).
///
/// The others are never in the tree: the longest side of a triangle, in the order of exact
/// length then input index pair, is the greatest edge of a cycle (the triangle), and the
/// tree under a total order has no cycle's greatest edge. Each triangle drops one side, so
/// that less than half of the 3n Delaunay edges are left for the sort.
fn candidate_edges(
    pts: &[Point2],
    tri: &[[u32; 3]],
    twin: &[u32],
    hull: usize,
    input: &impl Fn(u32) -> u32,
) -> (Vec<Item>, u64) {
    let p = |v: u32| pts[v as usize];
    // The longest side of each triangle (of those seen so far): side k joins corners k and
    // k + 1.
    let mut longest = vec![0u8; tri.len()];
    // The least and greatest key kept.
    let (mut least, mut most) = (u64::MAX, 0);
    // Room for every Delaunay edge, (3 triangles' sides + hull sides) / 2, zeroed lazily:
    // each side is written at `len` and kept by advancing `len`, without a branch.
    let mut edges = vec![[0; 4]; (3 * tri.len() + hull) / 2 + 1];
    let mut len = 0;
    for (t, v) in tri.iter().enumerate() {
        let corner = [p(v[0]), p(v[1]), p(v[2])];
        let side = |k: usize| (corner[k], corner[(k + 1) % 3]);
        let l = [
            len2(corner[0], corner[1]),
            len2(corner[1], corner[2]),
            len2(corner[2], corner[0]),
        ];
        // Start from the longest rounded side: the others are then mostly shorter by more than
        // the rounding, and the exact comparisons left are decided by their filters (a grid's
        // right triangles have two equal legs).
        let mut m = if l[0] >= l[1] && l[0] >= l[2] {
            0
        } else if l[1] >= l[2] {
            1
        } else {
            2
        };
        for x in [(m + 1) % 3, (m + 2) % 3] {
            let longer = if close(l[x], l[m]) {
                let ((a, b), (c, d)) = (side(x), side(m));
                cmp_dist2(a, b, c, d).then_with(|| {
                    let e = |k: usize| input_pair([v[k], v[(k + 1) % 3]], input);
                    e(x).cmp(&e(m))
                })
            } else {
                // Apart by more than the rounding: the rounded order is the true one.
                l[x].cmp(&l[m])
            };
            if longer == Ordering::Greater {
                m = x;
            }
        }
        longest[t] = m as u8;
        // Each side is taken from the later of its two triangles, when the earlier one's
        // longest side is known, or from its only one on the hull. Without branches: which
        // triangle comes first is a coin toss.
        for k in 0..3 {
            let o = twin[3 * t + k];
            let (u, j) = (o as usize / 3, o % 3);
            let earlier = (u < t) & (u32::from(longest[u.min(t)]) != j);
            let keep = (k != m) & ((o == NONE) | earlier);
            let e = item(l[k], [v[k], v[(k + 1) % 3]]);
            match edges.get_mut(len) {
                Some(slot) => *slot = e,
                None => edges.push(e), // past the count above: never, but no panic
            }
            len += usize::from(keep);
            least = least.min(if keep { l[k] } else { u64::MAX });
            most = most.max(if keep { l[k] } else { 0 });
        }
    }
    edges.truncate(len);
    (edges, least ^ most)
}

/// Sorts edges (vertex ids into `pts`; `input` maps them to input indices) by exact length,
/// then input index pair, and gives them in that order to `tree` until it is complete;
/// `buf` is spare memory for the radix sort.
///
/// First a radix sort on the leading bits of the rounded keys, then each run of equal leading
/// bits sorted by the whole key; runs of keys too [`close`] for the rounding to decide are
/// then ordered exactly ([`order_close_run`]). One pass: each run goes to the tree as soon as
/// it is in order, while its edges are still in the cache.
fn sort_and_take(
    pts: &[Point2],
    input: &impl Fn(u32) -> u32,
    edges: &mut [Item],
    differ: u64,
    mut buf: Vec<u32>,
    mut tree: Tree,
) {
    // Leading bits sorted by the radix passes: 2 passes (11 and 8 bits), and the runs of equal
    // leading bits they leave sorted in the cache. At 10⁶ uniform points the keys span 6
    // binary exponent bits, so 13 mantissa bits are sorted: runs of 16 edges on average, 75
    // at most. Measured there: 16 to 22 bits within 3 ms of each other, 19 the best; 33 bits
    // (a third pass, runs of one) 15 ms slower.
    const LEADING: u32 = 19;
    let lo = radix_sort(edges, differ, &mut buf, LEADING);
    let mut run = 0; // start of the current close run
    let mut i = 0;
    while i < edges.len() && !tree.done() {
        let lead = key(&edges[i]) >> lo;
        let mut j = i + 1;
        while j < edges.len() && key(&edges[j]) >> lo == lead {
            j += 1;
        }
        if j - i > 1 {
            sort_by_key(&mut edges[i..j]);
        }
        for k in i.max(1)..j {
            if !close(key(&edges[k - 1]), key(&edges[k])) {
                if k - run > 1 {
                    order_close_run(&mut edges[run..k], pts, input, &mut buf);
                }
                tree.take(&edges[run..k]);
                run = k;
            }
        }
        i = j;
    }
    if !tree.done() {
        order_close_run(&mut edges[run..], pts, input, &mut buf);
        tree.take(&edges[run..]);
    }
    tree.finish(input);
}

/// The tree under construction.
struct Tree<'a> {
    sets: UnionFind,
    /// Edges still missing.
    left: usize,
    /// The zero-length edges, then the tree's edges (in vertex ids until [`Tree::finish`]).
    out: &'a mut Vec<[u32; 2]>,
    /// Where the tree's edges start in `out`.
    first: usize,
}

impl<'a> Tree<'a> {
    /// The tree over `distinct` points, appended to `out`.
    fn new(sets: UnionFind, distinct: usize, out: &'a mut Vec<[u32; 2]>) -> Self {
        Tree {
            sets,
            left: distinct.saturating_sub(1),
            first: out.len(),
            out,
        }
    }

    fn done(&self) -> bool {
        self.left == 0
    }

    /// Kruskal: takes the edges in order while the tree is not complete.
    fn take(&mut self, edges: &[Item]) {
        for e in edges {
            if self.left == 0 {
                return;
            }
            if self.sets.union(e[2], e[3]) {
                self.out.push([e[2], e[3]]);
                self.left -= 1;
            }
        }
    }

    /// Renames the tree's edges to input indices, smaller first. Done once at the end, not
    /// edge by edge in [`Tree::take`], so that the lookups stay out of the union–find's chain
    /// of dependent loads.
    fn finish(self, input: &impl Fn(u32) -> u32) {
        for e in &mut self.out[self.first..] {
            let (i, j) = (input(e[0]), input(e[1]));
            *e = [i.min(j), i.max(j)];
        }
    }
}

/// The input index pair of an edge, `i < j`, as one number ordered like the pair.
fn input_pair(pair: [u32; 2], input: &impl Fn(u32) -> u32) -> u64 {
    let (i, j) = (input(pair[0]), input(pair[1]));
    (u64::from(i.min(j)) << 32) | u64::from(i.max(j))
}

/// Orders a run of edges sorted by rounded key exactly: by length ([`cmp_dist2`]), then input
/// index pair. Equal keys are first ordered by pair, which is already the exact order
/// wherever the rounding was exact (a grid's runs of equal lengths), so that the exact pass
/// mostly confirms. `buf`: spare memory for the radix sort.
fn order_close_run(
    run: &mut [Item],
    pts: &[Point2],
    input: &impl Fn(u32) -> u32,
    buf: &mut Vec<u32>,
) {
    if run.len() < 2 {
        return;
    }
    let mut i = 0;
    while i < run.len() {
        let mut j = i + 1;
        while j < run.len() && key(&run[j]) == key(&run[i]) {
            j += 1;
        }
        if j - i > 1 {
            sort_by_input_pair(&mut run[i..j], pts.len(), input, buf);
        }
        i = j;
    }
    let p = |v: u32| pts[v as usize];
    let exact = |x: &Item, y: &Item| -> Ordering {
        cmp_dist2(p(x[2]), p(x[3]), p(y[2]), p(y[3]))
            .then_with(|| input_pair([x[2], x[3]], input).cmp(&input_pair([y[2], y[3]], input)))
    };
    // Each neighbour pair in order; of equal keys, ordered by pair already (pairs are
    // distinct), so only the lengths are left to check.
    let in_order = |x: &Item, y: &Item| {
        if key(x) == key(y) {
            cmp_dist2(p(x[2]), p(x[3]), p(y[2]), p(y[3])) != Ordering::Greater
        } else {
            exact(x, y) == Ordering::Less
        }
    };
    if !run.windows(2).all(|w| in_order(&w[0], &w[1])) {
        run.sort_unstable_by(exact);
    }
}

/// Sorts edges of one key by input index pair (input indices below `n`); `buf`: spare memory
/// for the radix sort.
fn sort_by_input_pair(run: &mut [Item], n: usize, input: &impl Fn(u32) -> u32, buf: &mut Vec<u32>) {
    let by_pair = |e: &Item| input_pair([e[2], e[3]], input);
    if run.len() < 256 {
        run.sort_unstable_by_key(by_pair);
        return;
    }
    // Long runs (a grid's equal lengths): radix on the pair as the number i·n + j (ordered
    // like the pair, below n² ≤ 2⁶⁴: fewer digits than i·2³² + j), the key put back afterwards.
    let k = key(&run[0]);
    for e in run.iter_mut() {
        let (i, j) = (input(e[2]), input(e[3]));
        let rank = u64::from(i.min(j)) * n as u64 + u64::from(i.max(j));
        *e = item(rank, [e[2], e[3]]);
    }
    let differ = differing(run);
    radix_sort(run, differ, buf, 64);
    for e in run.iter_mut() {
        *e = item(k, [e[2], e[3]]);
    }
}

/// Sorts a run by key: insertion sort up to 16 edges, the library sort beyond.
fn sort_by_key(run: &mut [Item]) {
    if run.len() > 16 {
        run.sort_unstable_by_key(key);
        return;
    }
    for i in 1..run.len() {
        let x = run[i];
        let mut j = i;
        while j > 0 && key(&run[j - 1]) > key(&x) {
            run[j] = run[j - 1];
            j -= 1;
        }
        run[j] = x;
    }
}

/// The bits in which the keys of `items` differ from the first one's.
fn differing(items: &[Item]) -> u64 {
    let first = items.first().map_or(0, key);
    items.iter().fold(0, |acc, e| acc | (key(e) ^ first))
}

/// Sorts `items` by the `leading` most significant bits of their keys that are not shared by
/// all keys, and returns the shift `lo` such that the items are sorted by `key >> lo`.
/// `differ`: a number whose highest set bit is the highest bit in which two keys differ;
/// `buf`: spare memory, grown to the items' size if needed (four words an item). Short
/// inputs are sorted by the whole key (`lo` = 0).
fn radix_sort(items: &mut [Item], differ: u64, buf: &mut Vec<u32>, leading: u32) -> u32 {
    if items.len() < 256 {
        items.sort_unstable_by_key(key);
        return 0;
    }
    let top = 64 - differ.leading_zeros(); // bits from `top` up are shared
    let lo = top.saturating_sub(leading);
    if buf.len() < 4 * items.len() {
        buf.resize(4 * items.len(), 0);
    }
    sort_by_bits(items, &mut Words(buf), key, lo, top);
    lo
}

/// A buffer of four words an item: the triangulation's arrays reused as radix scratch.
struct Words<'a>(&'a mut [u32]);

impl Scratch<Item> for Words<'_> {
    #[inline]
    fn room(&self) -> usize {
        self.0.len() / 4
    }

    #[inline]
    fn get(&self, i: usize) -> Item {
        let w = &self.0[4 * i..4 * i + 4];
        [w[0], w[1], w[2], w[3]]
    }

    #[inline]
    fn put(&mut self, i: usize, v: Item) {
        self.0[4 * i..4 * i + 4].copy_from_slice(&v);
    }
}
