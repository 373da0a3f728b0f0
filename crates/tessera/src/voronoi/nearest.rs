//! Nearest-site queries (the post-office problem): [`Sites`].

use crate::delaunay::hilbert;
use crate::predicates::cmp_dist2;
use crate::triangulation::NONE;
use crate::{Error, Point2, Triangulation};
use std::cmp::{Ordering, Reverse};
use std::collections::BinaryHeap;

/// Sites prepared for nearest-site queries: their Delaunay triangulation as an adjacency list.
///
/// A query walks the Delaunay graph greedily: from any site that is not a nearest one, some
/// neighbour is strictly closer (the segment to the query leaves the site's Voronoi cell
/// through an edge shared with a neighbour), so the walk ends at a nearest site; equidistant
/// sites share a Voronoi vertex or edge, hence a Delaunay polygon, and the smallest index
/// among them is returned. The k nearest are found best-first from there. Every distance
/// comparison is exact: float squared distances decide only where their error bounds are
/// apart, [`cmp_dist2`] decides the rest; ties go to the smaller index, and exact
/// duplicates answer with their kept (smallest) copy. Internally the sites are renumbered
/// along a Hilbert curve (walks touch nearby memory); every index in and out is the
/// caller's.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::voronoi::Sites;
/// let offices = [[0.0, 0.0], [10.0, 0.0], [0.0, 10.0], [10.0, 10.0], [5.0, 5.0]];
/// let sites = Sites::new(&offices)?;
/// assert_eq!(sites.nearest([9.0, 1.0]), 1);
/// assert_eq!(sites.nearest([5.0, 0.0]), 0); // equidistant from 0, 1 and 4: the smallest index
/// assert_eq!(sites.k_nearest([4.0, 4.0], 3), vec![4, 0, 1]);
/// # Ok(())
/// # }
/// ```
pub struct Sites {
    /// The sites renumbered along a Hilbert curve, so that a walk's neighbours sit close in
    /// memory; every index below is in this order unless it says otherwise.
    points: Vec<Point2>,
    /// The caller's index of each site.
    orig: Vec<u32>,
    /// The renumbered index of each of the caller's sites.
    rank: Vec<u32>,
    /// Neighbours of vertex v: `adj[start[v]..start[v + 1]]`.
    start: Vec<u32>,
    adj: Vec<u32>,
    /// A site to start walks from.
    first: u32,
    /// The number of distinct sites (copies of a point count once).
    distinct: usize,
}

impl Sites {
    /// Triangulates the sites (O(n log n)) and builds the adjacency (O(n)).
    ///
    /// # Errors
    /// As [`crate::delaunay::triangulate`]: no sites, a NaN or infinite coordinate, too many.
    pub fn new(sites: &[Point2]) -> Result<Sites, Error> {
        let tri = crate::delaunay::triangulate(sites)?;
        Ok(Sites::from_triangulation(sites, &tri))
    }

    /// The adjacency of an existing Delaunay triangulation of `sites` (as returned by
    /// [`crate::delaunay::triangulate`]; another triangulation gives wrong answers). O(n).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
    /// let tri = tessera::delaunay::triangulate(&pts)?;
    /// let sites = tessera::voronoi::Sites::from_triangulation(&pts, &tri);
    /// assert_eq!(sites.nearest([0.9, 0.2]), 1);
    /// # Ok(())
    /// # }
    /// ```
    pub fn from_triangulation(sites: &[Point2], tri: &Triangulation) -> Sites {
        let n = sites.len();
        let orig = curve_order(sites);
        let mut rank = vec![0u32; n];
        for (r, &i) in orig.iter().enumerate() {
            rank[i as usize] = r as u32;
        }
        let mut degree = vec![0u32; n + 1];
        let mut pairs: Vec<[u32; 2]> = Vec::with_capacity(tri.halfedges().len() + tri.hull().len());
        for (t, v) in tri.triangles().iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (rank[v[k] as usize], rank[v[(k + 1) % 3] as usize]);
                pairs.push([a, b]);
                if tri.halfedges()[3 * t + k] == NONE {
                    pairs.push([b, a]); // a hull edge has no twin to give the reverse
                }
            }
        }
        if tri.triangles().is_empty() {
            // Collinear sites: a path along the line.
            for w in tri.hull().windows(2) {
                let (a, b) = (rank[w[0] as usize], rank[w[1] as usize]);
                pairs.push([a, b]);
                pairs.push([b, a]);
            }
        }
        for p in &pairs {
            degree[p[0] as usize + 1] += 1;
        }
        for v in 0..n {
            degree[v + 1] += degree[v];
        }
        let start = degree;
        let mut fill = start.clone();
        let mut adj = vec![0u32; pairs.len()];
        for p in &pairs {
            let slot = &mut fill[p[0] as usize];
            adj[*slot as usize] = p[1];
            *slot += 1;
        }
        // The kept copy when every site is one point (no hull): the caller's site 0.
        let first_site = tri.hull().first().copied().unwrap_or(0);
        let first = rank.get(first_site as usize).copied().unwrap_or(0);
        Sites {
            points: orig.iter().map(|&i| sites[i as usize]).collect(),
            orig,
            rank,
            start,
            adj,
            first,
            distinct: n - tri.duplicates().len(),
        }
    }

    /// The number of distinct sites: copies of one point count once. Every k-nearest answer
    /// has `k.min(distinct_sites())` entries.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let sites = tessera::voronoi::Sites::new(&[[0.0, 0.0], [1.0, 0.0], [0.0, 0.0]])?;
    /// assert_eq!(sites.distinct_sites(), 2);
    /// assert_eq!(sites.k_nearest([0.2, 0.0], 5), vec![0, 1]);
    /// # Ok(())
    /// # }
    /// ```
    pub fn distinct_sites(&self) -> usize {
        self.distinct
    }

    fn neighbours(&self, v: u32) -> &[u32] {
        &self.adj[self.start[v as usize] as usize..self.start[v as usize + 1] as usize]
    }

    /// Is site `a` nearer to `q` than site `b` (ties: the smaller caller's index)?
    fn nearer(&self, q: Point2, a: u32, b: u32) -> bool {
        match cmp_dist2(q, self.points[a as usize], q, self.points[b as usize]) {
            Ordering::Less => true,
            Ordering::Equal => self.orig[a as usize] < self.orig[b as usize],
            Ordering::Greater => false,
        }
    }

    /// The renumbered site to start a walk from for the caller's `start`.
    fn start_at(&self, start: u32) -> u32 {
        self.rank.get(start as usize).copied().unwrap_or(self.first)
    }

    /// The nearest site to `q` (smallest index among equidistant ones). O(walk length):
    /// about √n steps from an arbitrary start; see [`nearest_from`](Self::nearest_from).
    /// A non-finite `q` gets an unspecified site, never a panic.
    pub fn nearest(&self, q: Point2) -> u32 {
        self.orig[self.nearest_internal(q, self.first) as usize]
    }

    /// [`nearest`](Self::nearest) starting the walk at site `start` (a previous answer for a
    /// nearby query makes the walk a few steps). A `start` that is not a vertex (an exact
    /// duplicate, or out of range) starts from the default site.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts: Vec<[f64; 2]> = (0..100).map(|i| [f64::from(i % 10), f64::from(i / 10)]).collect();
    /// let sites = tessera::voronoi::Sites::new(&pts)?;
    /// let a = sites.nearest([3.2, 4.1]);
    /// assert_eq!(a, 43);
    /// assert_eq!(sites.nearest_from([3.4, 4.2], a), 43);
    /// # Ok(())
    /// # }
    /// ```
    pub fn nearest_from(&self, q: Point2, start: u32) -> u32 {
        self.orig[self.nearest_internal(q, self.start_at(start)) as usize]
    }

    /// [`nearest_from`](Self::nearest_from) in the renumbered indices.
    fn nearest_internal(&self, q: Point2, start: u32) -> u32 {
        let v = self.walk(q, start);
        // Equidistant sites are linked through their common Delaunay polygon: the smallest.
        // Lists only when there is a tie (most queries have none and allocate nothing).
        let kv = self.key(q, v);
        let tied = |x: u32, u: u32| {
            let ku = self.key(q, u);
            // Keys certainly apart (NaN for overflowed keys never is): no tie.
            !(lower(ku) > upper(kv) || upper(ku) < lower(kv))
                && cmp_dist2(q, self.points[u as usize], q, self.points[x as usize])
                    == Ordering::Equal
        };
        if !self.neighbours(v).iter().any(|&u| tied(v, u)) {
            return v;
        }
        let mut best = v;
        let mut stack = vec![v];
        let mut seen = vec![v];
        while let Some(x) = stack.pop() {
            for &u in self.neighbours(x) {
                if !seen.contains(&u) && tied(v, u) {
                    seen.push(u);
                    stack.push(u);
                    if self.orig[u as usize] < self.orig[best as usize] {
                        best = u;
                    }
                }
            }
        }
        best
    }

    /// The greedy walk from `start` (or the default site) to a nearest site of `q`: one with
    /// no strictly nearer neighbour, hence no strictly nearer site at all.
    fn walk(&self, q: Point2, start: u32) -> u32 {
        let mut v = if !self.neighbours(start).is_empty() {
            start
        } else {
            self.first
        };
        let mut kv = self.key(q, v);
        loop {
            let (mut best, mut kb) = (v, kv);
            for &u in self.neighbours(v) {
                let ku = self.key(q, u);
                // The float keys decide when they are certainly apart; otherwise (near-ties,
                // and NaN bounds from overflowed keys) the exact comparison.
                let closer = if upper(ku) < lower(kb) {
                    true
                } else if lower(ku) > upper(kb) {
                    false
                } else {
                    self.nearer(q, u, best)
                };
                if closer {
                    (best, kb) = (u, ku);
                }
            }
            if best == v {
                return v;
            }
            (v, kv) = (best, kb);
        }
    }

    /// The float squared distance from `q` to site `v`: within [`lower`] and [`upper`] of
    /// the exact one when finite.
    fn key(&self, q: Point2, v: u32) -> f64 {
        let p = self.points[v as usize];
        let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
        dx * dx + dy * dy
    }

    /// The `k` nearest sites to `q`, nearest first (ties: smaller index first); fewer when
    /// there are fewer distinct sites. Best-first search over the Delaunay graph from the
    /// nearest site: O(k · degree) sites looked at after the walk, no allocation beyond the
    /// answer for k ≤ 32 in batches.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts: Vec<[f64; 2]> = (0..9).map(|i| [f64::from(i % 3), f64::from(i / 3)]).collect();
    /// let sites = tessera::voronoi::Sites::new(&pts)?;
    /// // Site 4 is the centre; 1, 3, 5 and 7 tie at distance 1: the smaller indices first.
    /// assert_eq!(sites.k_nearest([1.0, 1.0], 3), vec![4, 1, 3]);
    /// # Ok(())
    /// # }
    /// ```
    pub fn k_nearest(&self, q: Point2, k: usize) -> Vec<u32> {
        let mut out = Vec::with_capacity(k);
        self.k_nearest_into(q, k, self.first, &mut Scratch::default(), &mut out);
        out
    }

    /// [`k_nearest`](Self::k_nearest) with the walk starting at `start`.
    pub fn k_nearest_from(&self, q: Point2, k: usize, start: u32) -> Vec<u32> {
        let mut out = Vec::with_capacity(k);
        self.k_nearest_into(
            q,
            k,
            self.start_at(start),
            &mut Scratch::default(),
            &mut out,
        );
        out
    }

    /// The k nearest of `q` (the caller's indices) appended to `out`, the walk starting at the
    /// renumbered site `start`, with `scratch`'s lists reused across queries: no allocation
    /// per query once they have grown.
    fn k_nearest_into(
        &self,
        q: Point2,
        k: usize,
        start: u32,
        scratch: &mut Scratch,
        out: &mut Vec<u32>,
    ) {
        if k == 0 {
            return;
        }
        let first = self.walk(q, start);
        let key = |v: u32| self.key(q, v);
        let k0 = key(first);
        if !k0.is_finite() {
            // Past 1e154 the float keys overflow: the exact search.
            out.extend(self.k_nearest_exact(q, k, first));
            return;
        }
        let found = if k <= SMALL_K {
            self.k_candidates(first, k0, k, &key, scratch)
        } else {
            self.k_best_first(first, k0, k, &key, scratch)
        };
        let Some(found) = found else {
            out.extend(self.k_nearest_exact(q, k, first));
            return;
        };
        // The keys' order, made exact where the keys cannot tell (insertion sort: the list
        // is sorted by key already, so only near-ties move), then the smaller index.
        let before = |x: (f64, u32), y: (f64, u32)| -> bool {
            if upper(x.0) < lower(y.0) {
                true
            } else if lower(x.0) > upper(y.0) {
                false
            } else {
                cmp_dist2(q, self.points[x.1 as usize], q, self.points[y.1 as usize])
                    .then(self.orig[x.1 as usize].cmp(&self.orig[y.1 as usize]))
                    == Ordering::Less
            }
        };
        for i in 1..found.len() {
            let mut j = i;
            while j > 0 && before(found[j], found[j - 1]) {
                found.swap(j, j - 1);
                j -= 1;
            }
        }
        out.extend(found.iter().take(k).map(|&(_, v)| self.orig[v as usize]));
    }

    /// The sites that may be among the k nearest, sorted by key, for small k: a sorted list
    /// of candidates, each expanded (its neighbours added) in key order, where a site
    /// certainly farther than the k-th candidate is dropped on sight. None when a key
    /// overflows.
    ///
    /// Why dropping is safe: a site s at most as far as the k-th nearest is linked to the
    /// nearest site `first` by a path of strictly nearer sites (the greedy walk from s), all
    /// of them at most as far as the k-th nearest too, hence never dropped: expanding every
    /// kept candidate reaches s.
    fn k_candidates<'s>(
        &self,
        first: u32,
        k0: f64,
        k: usize,
        key: &impl Fn(u32) -> f64,
        scratch: &'s mut Scratch,
    ) -> Option<&'s mut [(f64, u32)]> {
        let Scratch {
            candidates: cand,
            popped: found,
            seen,
            ..
        } = scratch;
        cand.clear();
        seen.clear();
        cand.push(Candidate {
            key: k0,
            site: first,
            expanded: false,
        });
        seen.insert(first);
        // At least the k-th nearest exact squared distance once k candidates are known.
        let mut bound = f64::INFINITY;
        // Every candidate before `next` is expanded.
        let mut next = 0;
        loop {
            while next < cand.len() && cand[next].expanded {
                next += 1;
            }
            let Some(c) = cand.get_mut(next) else { break };
            c.expanded = true;
            let v = c.site;
            for &u in self.neighbours(v) {
                if !seen.insert(u) {
                    continue;
                }
                let ku = key(u);
                if !ku.is_finite() {
                    return None;
                }
                if lower(ku) > bound {
                    continue;
                }
                let at = cand.partition_point(|c| c.key <= ku);
                cand.insert(
                    at,
                    Candidate {
                        key: ku,
                        site: u,
                        expanded: false,
                    },
                );
                next = next.min(at);
                if cand.len() >= k {
                    bound = upper(cand[k - 1].key);
                    while cand.last().is_some_and(|c| lower(c.key) > bound) {
                        cand.pop();
                    }
                }
            }
        }
        found.clear();
        found.extend(cand.iter().map(|c| (c.key, c.site)));
        Some(found)
    }

    /// [`k_candidates`](Self::k_candidates) for large k: best-first from `first` with a heap,
    /// stopping when the nearest unexpanded site is certainly farther than the k-th popped.
    fn k_best_first<'s>(
        &self,
        first: u32,
        k0: f64,
        k: usize,
        key: &impl Fn(u32) -> f64,
        scratch: &'s mut Scratch,
    ) -> Option<&'s mut [(f64, u32)]> {
        let Scratch {
            frontier,
            popped,
            seen,
            ..
        } = scratch;
        frontier.clear();
        popped.clear();
        seen.clear();
        frontier.push(Reverse(Keyed(k0, first)));
        seen.insert(first);
        // Every popped site's exact squared distance is at most `upper(key)`; after k pops the
        // largest of these bounds the k-th nearest distance from above.
        let mut bound = f64::NEG_INFINITY;
        while let Some(Reverse(Keyed(kv, v))) = frontier.pop() {
            if popped.len() >= k && lower(kv) > bound {
                // Every site not popped is reached only through a frontier site at least as
                // far (the greedy-walk property), and those are all certainly farther than
                // the k-th popped distance: the k nearest, ties included, are all popped.
                break;
            }
            popped.push((kv, v));
            if popped.len() <= k {
                bound = bound.max(upper(kv));
            }
            for &u in self.neighbours(v) {
                if seen.insert(u) {
                    let ku = key(u);
                    if !ku.is_finite() {
                        return None;
                    }
                    frontier.push(Reverse(Keyed(ku, u)));
                }
            }
        }
        popped.sort_unstable_by(|x, y| x.0.total_cmp(&y.0));
        Some(popped)
    }

    /// The k nearest (the caller's indices) with every comparison exact (for coordinates
    /// whose squared distances overflow f64), from `first`, a nearest site.
    fn k_nearest_exact(&self, q: Point2, k: usize, first: u32) -> Vec<u32> {
        let mut out = Vec::with_capacity(k);
        let mut frontier = vec![first];
        let mut seen = vec![first];
        let dist =
            |a: u32, b: u32| cmp_dist2(q, self.points[a as usize], q, self.points[b as usize]);
        while let Some((i, _)) =
            frontier
                .iter()
                .enumerate()
                .reduce(|x, y| if self.nearer(q, *y.1, *x.1) { y } else { x })
        {
            // Past k, go on only through ties with the k-th: the smaller index may come later.
            if out.len() >= k && dist(frontier[i], out[k - 1]) == Ordering::Greater {
                break;
            }
            let v = frontier.swap_remove(i);
            out.push(v);
            for &u in self.neighbours(v) {
                if let Err(at) = seen.binary_search(&u) {
                    seen.insert(at, u);
                    frontier.push(u);
                }
            }
        }
        out.sort_by(|&a, &b| dist(a, b).then(self.orig[a as usize].cmp(&self.orig[b as usize])));
        out.truncate(k);
        out.iter_mut().for_each(|v| *v = self.orig[*v as usize]);
        out
    }

    /// The nearest site of every query, with warm starts: queries are visited along a Hilbert
    /// curve so that each walk starts at the previous answer and takes a few steps. O(m log m)
    /// for the order plus about O(1) per query on spread-out data; on every core with the
    /// `parallel` feature (pieces of the curve in parallel).
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming the first query with a NaN or infinite coordinate.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let sites = tessera::voronoi::Sites::new(&[[0.0, 0.0], [4.0, 0.0], [2.0, 3.0]])?;
    /// assert_eq!(sites.nearest_all(&[[3.9, 0.1], [2.0, 2.0], [0.1, 0.2]])?, vec![1, 2, 0]);
    /// # Ok(())
    /// # }
    /// ```
    pub fn nearest_all(&self, queries: &[Point2]) -> Result<Vec<u32>, Error> {
        crate::input::check_points(queries)?;
        let order = curve_order(queries);
        let answers = in_chunks(&order, |chunk| {
            let mut last = self.first;
            chunk
                .iter()
                .map(|&i| {
                    last = self.nearest_internal(queries[i as usize], last);
                    self.orig[last as usize]
                })
                .collect()
        });
        let mut out = vec![0u32; queries.len()];
        for (&i, a) in order.iter().zip(answers) {
            out[i as usize] = a;
        }
        Ok(out)
    }

    /// The `k` nearest sites of every query (as [`k_nearest`](Self::k_nearest)), with warm
    /// starts along a Hilbert curve and search lists reused from query to query; on every
    /// core with the `parallel` feature.
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming the first bad query.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let sites = tessera::voronoi::Sites::new(&[[0.0, 0.0], [4.0, 0.0], [2.0, 3.0], [9.0, 9.0]])?;
    /// let near = sites.k_nearest_all(&[[3.9, 0.1], [8.0, 8.0]], 2)?;
    /// assert_eq!(near, vec![vec![1, 2], vec![3, 2]]);
    /// # Ok(())
    /// # }
    /// ```
    pub fn k_nearest_all(&self, queries: &[Point2], k: usize) -> Result<Vec<Vec<u32>>, Error> {
        let m = k.min(self.distinct);
        let flat = self.k_nearest_flat(queries, k)?;
        Ok(if m == 0 {
            vec![Vec::new(); queries.len()]
        } else {
            flat.chunks(m).map(<[u32]>::to_vec).collect()
        })
    }

    /// [`k_nearest_all`](Self::k_nearest_all) in one flat array, as a k-d tree's batch
    /// interface gives it: query i's sites, nearest first, are `out[i·m..(i + 1)·m]` with
    /// m = `k.min(`[`distinct_sites`](Self::distinct_sites)`())`. One allocation instead of
    /// one per query: in the benchmark's 10 nearest of 10⁶ queries among 10⁶ sites, the
    /// per-query vectors and their flattening had taken about 40 % of the time.
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming the first bad query.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let sites = tessera::voronoi::Sites::new(&[[0.0, 0.0], [4.0, 0.0], [2.0, 3.0], [9.0, 9.0]])?;
    /// let near = sites.k_nearest_flat(&[[3.9, 0.1], [8.0, 8.0]], 2)?;
    /// assert_eq!(near, vec![1, 2, 3, 2]);
    /// # Ok(())
    /// # }
    /// ```
    pub fn k_nearest_flat(&self, queries: &[Point2], k: usize) -> Result<Vec<u32>, Error> {
        crate::input::check_points(queries)?;
        let m = k.min(self.distinct);
        if m == 0 {
            return Ok(Vec::new());
        }
        let order = curve_order(queries);
        let n = self.points.len();
        // A mark per site pays off over many queries; a few queries keep sorted lists.
        let marks = queries.len().saturating_mul(64) >= n;
        let pieces = in_pieces(
            &order,
            || {
                if marks {
                    Scratch::marking(n)
                } else {
                    Scratch::default()
                }
            },
            |scratch, piece| {
                let mut last = self.first;
                let mut flat = Vec::with_capacity(piece.len() * m);
                for &i in piece {
                    let from = flat.len();
                    self.k_nearest_into(queries[i as usize], k, last, scratch, &mut flat);
                    if let Some(&f) = flat.get(from) {
                        last = self.rank[f as usize];
                    }
                    // Every search finds m sites (the Delaunay graph of the distinct sites is
                    // connected); the resize keeps the layout even if one did not.
                    debug_assert_eq!(flat.len(), from + m);
                    flat.resize(from + m, NONE);
                }
                flat
            },
        );
        let mut out = vec![0u32; queries.len() * m];
        for (piece, answers) in order.chunks(PIECE).zip(&pieces) {
            for (&i, near) in piece.iter().zip(answers.chunks_exact(m)) {
                let at = i as usize * m;
                out[at..at + m].copy_from_slice(near);
            }
        }
        Ok(out)
    }
}

/// A site and its float squared distance from the query, ordered by the distance (only the
/// search order depends on it; answers are sorted exactly).
#[derive(Clone, Copy)]
struct Keyed(f64, u32);

impl PartialEq for Keyed {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Keyed {}
impl PartialOrd for Keyed {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Keyed {
    fn cmp(&self, other: &Self) -> Ordering {
        self.0.total_cmp(&other.0).then(self.1.cmp(&other.1))
    }
}

/// Queries per piece of a batch: each piece's walks warm-start from one another, and the
/// pieces run in parallel.
const PIECE: usize = 1 << 14;

/// Up to this k the candidate list ([`Sites::k_candidates`]); beyond, a heap (sorted
/// insertion would cost O(k) per site).
const SMALL_K: usize = 32;

/// The float key `fl(fl(dx)² + fl(dy)²)` of a finite squared distance is within four
/// roundings (relative 4 · 2⁻⁵³, plus second-order terms) of the exact value, plus a few
/// units of 2⁻¹⁰⁷⁴ where squares underflow (differences of doubles are exact when
/// subnormal). The bounds below leave a factor four of room, and their own rounding stays
/// inside it.
const KEY_REL: f64 = 1.0 / (1u64 << 49) as f64;
const KEY_ABS: f64 = f64::MIN_POSITIVE * 4.0;

/// At most the exact squared distance whose float key is `k`.
fn lower(k: f64) -> f64 {
    k - k * KEY_REL - KEY_ABS
}

/// At least the exact squared distance whose float key is `k`.
fn upper(k: f64) -> f64 {
    k + k * KEY_REL + KEY_ABS
}

/// A site that may be among the k nearest.
#[derive(Clone, Copy)]
struct Candidate {
    key: f64,
    site: u32,
    /// Whether its neighbours were added.
    expanded: bool,
}

/// The lists of one k-nearest search, kept between queries.
#[derive(Default)]
struct Scratch {
    frontier: BinaryHeap<Reverse<Keyed>>,
    /// The candidates (or popped sites) with their keys, sorted by key.
    popped: Vec<(f64, u32)>,
    /// The candidate list of [`Sites::k_candidates`], sorted by key.
    candidates: Vec<Candidate>,
    seen: Seen,
}

impl Scratch {
    /// Scratch for many queries among `n` sites: the visited set as one mark per site.
    fn marking(n: usize) -> Scratch {
        Scratch {
            seen: Seen {
                marks: vec![0; n],
                epoch: 0,
                list: Vec::new(),
            },
            ..Scratch::default()
        }
    }
}

/// The sites a search has reached: a mark per site stamped with the query's epoch (batches:
/// clearing is O(1)), or without marks a sorted list (one query: a few dozen entries).
#[derive(Default)]
struct Seen {
    marks: Vec<u32>,
    epoch: u32,
    list: Vec<u32>,
}

impl Seen {
    fn clear(&mut self) {
        if self.marks.is_empty() {
            self.list.clear();
        } else {
            self.epoch = self.epoch.wrapping_add(1);
            if self.epoch == 0 {
                self.marks.fill(0);
                self.epoch = 1;
            }
        }
    }

    /// Marks `v`; false when it already was.
    fn insert(&mut self, v: u32) -> bool {
        if let Some(m) = self.marks.get_mut(v as usize) {
            let fresh = *m != self.epoch;
            *m = self.epoch;
            fresh
        } else {
            match self.list.binary_search(&v) {
                Ok(_) => false,
                Err(at) => {
                    self.list.insert(at, v);
                    true
                }
            }
        }
    }
}

/// Runs `f` on consecutive pieces of `order` with per-thread state made by `init` and reused
/// across pieces, one answer list per piece: on every core with the `parallel` feature.
fn in_pieces<S, T: Send>(
    order: &[u32],
    init: impl Fn() -> S + Sync + Send,
    f: impl Fn(&mut S, &[u32]) -> Vec<T> + Sync + Send,
) -> Vec<Vec<T>> {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        order
            .par_chunks(PIECE)
            .map_init(init, |s, c| f(s, c))
            .collect()
    }
    #[cfg(not(feature = "parallel"))]
    {
        let mut s = init();
        order.chunks(PIECE).map(|c| f(&mut s, c)).collect()
    }
}

/// Runs `f` on consecutive pieces of `order` (each walk warm-starts within its piece) and
/// concatenates the answers in order: on every core with the `parallel` feature.
fn in_chunks<T: Send>(order: &[u32], f: impl Fn(&[u32]) -> Vec<T> + Sync + Send) -> Vec<T> {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        order.par_chunks(PIECE).flat_map_iter(f).collect()
    }
    #[cfg(not(feature = "parallel"))]
    {
        order.chunks(PIECE).flat_map(f).collect()
    }
}

/// Indices of `points` along a Hilbert curve over their bounding box (a 2¹⁶ × 2¹⁶ grid):
/// consecutive points are close. Only speed depends on it.
fn curve_order(points: &[Point2]) -> Vec<u32> {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in points {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    // Halved so that spans near f64::MAX stay finite.
    let span = [0, 1].map(|k| hi[k] * 0.5 - lo[k] * 0.5);
    let side = f64::from(u16::MAX);
    let cell = |c: f64, k: usize| -> u32 {
        if span[k] > 0.0 {
            ((c * 0.5 - lo[k] * 0.5) / span[k] * side).clamp(0.0, side) as u32
        } else {
            0
        }
    };
    let mut keyed: Vec<(u32, u32)> = points
        .iter()
        .enumerate()
        .map(|(i, p)| (hilbert(16, cell(p[0], 0), cell(p[1], 1)), i as u32))
        .collect();
    keyed.sort_unstable();
    keyed.into_iter().map(|(_, i)| i).collect()
}
