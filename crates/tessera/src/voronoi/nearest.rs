//! Nearest-site queries (the post-office problem): [`Sites`].

mod approx;
mod locate;

use crate::predicates::cmp_dist2;
use crate::triangulation::NONE;
use crate::{Error, Point2, Triangulation};
use approx::View;
use locate::{curve_order, Curve, Locator};
use std::cmp::{Ordering, Reverse};
use std::collections::BinaryHeap;

/// Sites prepared for nearest-site queries: their Delaunay triangulation as an adjacency
/// list, and a table that finds a site near any query in O(1).
///
/// A query starts at a site near it (the table's, or a previous answer) and walks the
/// Delaunay graph greedily: from any site that is not a nearest one, some neighbour is
/// strictly closer (the segment to the query leaves the site's Voronoi cell through an edge
/// shared with a neighbour), so the walk ends at a nearest site; equidistant sites share a
/// Voronoi vertex or edge, hence a Delaunay polygon, and the smallest index among them is
/// returned. The k nearest, and the sites within a radius, are found from there by a search
/// over the graph. Every distance comparison is exact: float squared distances decide only
/// where their error bounds are apart, [`cmp_dist2`] decides the rest; ties go to the
/// smaller index, and exact duplicates answer with their kept (smallest) copy. Where a walk
/// starts changes its length, never its answer.
///
/// The start table: the distinct sites are stored along a Hilbert curve over their bounding
/// square, and the curve runs through every aligned block of its grid in one stretch, so
/// the sites of each block, at the level with about one site per block, are one range of
/// the stored order; the ranges' starts (4 bytes per block, fewer than 4 blocks per site)
/// give a query's block in O(1). A crowded block (clusters) is narrowed by a binary search
/// on the curve position at the finest level (2¹⁶ × 2¹⁶ cells), an empty one gives the
/// sites just before and after it along the curve; a query outside the square starts from
/// the block on its edge. Every walk index in and out is the caller's.
///
/// Threads: every method without `parallel` in its name runs on the calling thread only,
/// with or without the `parallel` feature; the `_parallel` batches (feature `parallel`) run
/// on the current rayon pool and answer exactly as their sequential twins.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::voronoi::Sites;
/// let offices = [[0.0, 0.0], [10.0, 0.0], [0.0, 10.0], [10.0, 10.0], [5.0, 5.0]];
/// let sites = Sites::new(&offices)?;
/// assert_eq!(sites.nearest([9.0, 1.0]), 1);
/// assert_eq!(sites.nearest([5.0, 0.0]), 0); // equidistant from 0, 1 and 4: the smallest index
/// assert_eq!(sites.k_nearest([4.0, 4.0], 3), vec![4, 0, 1]);
/// // A closed disk: site 4 lies at distance exactly 4 from (5, 1), sites 0 and 1 at √26.
/// assert_eq!(sites.within([5.0, 1.0], 4.0), vec![4]);
/// assert_eq!(sites.within([5.0, 1.0], 5.1), vec![4, 0, 1]);
/// assert_eq!(sites.distance([5.0, 1.0], 4), 4.0);
/// # Ok(())
/// # }
/// ```
pub struct Sites {
    /// The distinct sites along a Hilbert curve (the kept copy of each duplicate group),
    /// one cache line each with the site's neighbours: a walk step reads one line per
    /// neighbour, all at once. Every site index below is into this order.
    records: Vec<Record>,
    /// The neighbours of sites with more than [`INLINE`] of them.
    extra: Vec<u32>,
    /// Their offsets, as [`Record::off`].
    extra_off: Vec<[i8; 2]>,
    /// The record of each of the caller's sites (a duplicate: its kept copy's).
    rank: Vec<u32>,
    /// Where a walk without a warm start begins.
    locator: Locator,
}

/// Neighbours stored in a site's record; a site with more keeps them all in `extra`.
const INLINE: usize = 7;

/// [`Record::degree`] of a site whose neighbours are in `extra`.
const IN_EXTRA: u8 = u8::MAX;

/// A site, its caller's index and its Delaunay neighbours with their rounded offsets, in
/// one 64-byte cache line.
#[derive(Clone, Copy)]
#[repr(C, align(64))]
struct Record {
    at: Point2,
    orig: u32,
    /// The neighbours when `degree ≤ INLINE`; otherwise `near[0]` is where they start in
    /// `extra` and `near[1]` how many there are.
    near: [u32; INLINE],
    /// Each neighbour's offset from the site in units of 2^`exp` ([`approx`]).
    off: [[i8; 2]; INLINE],
    /// The number of neighbours, or [`IN_EXTRA`].
    degree: u8,
    /// The offsets' exponent, or [`approx::NONE`].
    exp: i8,
}

impl Sites {
    /// Triangulates the sites (O(n log n)) and builds the adjacency and the start table
    /// (O(n)). Memory: 64 bytes per distinct site (its position, index, up to 7 neighbours
    /// and their offsets rounded to bytes, which let the walk skip reading neighbours
    /// certainly farther), 6 more per neighbour of a site with more than 7 (about one in
    /// ten), 4 per site, 4 per start block (fewer than 4 per distinct site); the
    /// triangulation is dropped.
    ///
    /// # Errors
    /// As [`crate::delaunay::triangulate`]: no sites, a NaN or infinite coordinate, too many.
    pub fn new(sites: &[Point2]) -> Result<Sites, Error> {
        let tri = crate::delaunay::triangulate(sites)?;
        Ok(Sites::from_triangulation(sites, &tri))
    }

    /// [`new`](Self::new) with the triangulation built on the current rayon pool
    /// ([`crate::delaunay::triangulate_parallel`]): the same sites, the same answers.
    ///
    /// # Errors
    /// As [`new`](Self::new).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts: Vec<[f64; 2]> = (0..400).map(|i| [f64::from(i % 20), f64::from(i / 20)]).collect();
    /// let sites = tessera::voronoi::Sites::new_parallel(&pts)?;
    /// assert_eq!(sites.nearest([3.2, 4.1]), 83);
    /// # Ok(())
    /// # }
    /// ```
    #[cfg(feature = "parallel")]
    pub fn new_parallel(sites: &[Point2]) -> Result<Sites, Error> {
        let tri = crate::delaunay::triangulate_parallel(sites)?;
        Ok(Sites::from_triangulation(sites, &tri))
    }

    /// The adjacency of an existing Delaunay triangulation of `sites` (as returned by
    /// [`crate::delaunay::triangulate`]; another triangulation gives wrong answers), and
    /// the start table. O(n) besides a sort of the sites along the curve.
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
        let mut dropped = vec![false; n];
        for d in tri.duplicates() {
            dropped[d[0] as usize] = true;
        }
        let curve = Curve::around(sites);
        let keyed = curve.sorted_keys(sites, (0..n as u32).filter(|&i| !dropped[i as usize]));
        drop(dropped);
        let locator = Locator::new(curve, keyed.iter().map(|&k| (k >> 32) as u32));
        let mut records: Vec<Record> = keyed
            .iter()
            .map(|&k| Record {
                at: sites[k as u32 as usize],
                orig: k as u32,
                near: [0; INLINE],
                off: [[0; 2]; INLINE],
                degree: 0,
                exp: approx::NONE,
            })
            .collect();
        drop(keyed);
        let mut rank = vec![0u32; n];
        for (r, rec) in records.iter().enumerate() {
            rank[rec.orig as usize] = r as u32;
        }
        for d in tri.duplicates() {
            rank[d[0] as usize] = rank[d[1] as usize];
        }
        // Every edge in both directions: a half-edge gives one, its twin the other, and a
        // hull edge (no twin) both; collinear sites (no triangles) a path along the line.
        let each_edge = |f: &mut dyn FnMut(u32, u32)| {
            for (t, v) in tri.triangles().iter().enumerate() {
                for k in 0..3 {
                    let (a, b) = (rank[v[k] as usize], rank[v[(k + 1) % 3] as usize]);
                    f(a, b);
                    if tri.halfedges()[3 * t + k] == NONE {
                        f(b, a);
                    }
                }
            }
            if tri.triangles().is_empty() {
                for w in tri.hull().windows(2) {
                    let (a, b) = (rank[w[0] as usize], rank[w[1] as usize]);
                    f(a, b);
                    f(b, a);
                }
            }
        };
        let mut degree = vec![0u32; records.len()];
        each_edge(&mut |a, _| degree[a as usize] += 1);
        // Room in `extra` for every site with more than INLINE neighbours.
        let mut extra_len = 0u32;
        for (rec, &d) in records.iter_mut().zip(&degree) {
            if d as usize > INLINE {
                rec.degree = IN_EXTRA;
                rec.near[0] = extra_len;
                rec.near[1] = d;
                extra_len += d;
            } else {
                rec.degree = d as u8;
            }
        }
        let mut extra = vec![0u32; extra_len as usize];
        let mut filled = vec![0u32; records.len()];
        each_edge(&mut |a, b| {
            let rec = &mut records[a as usize];
            let slot = &mut filled[a as usize];
            if rec.degree == IN_EXTRA {
                extra[(rec.near[0] + *slot) as usize] = b;
            } else {
                rec.near[*slot as usize] = b;
            }
            *slot += 1;
        });
        drop(filled);
        drop(degree);
        // The rounded offsets of every site's neighbours.
        let mut extra_off = vec![[0i8; 2]; extra.len()];
        for v in 0..records.len() {
            let rec = records[v];
            let ids: &[u32] = if rec.degree == IN_EXTRA {
                let (from, len) = (rec.near[0] as usize, rec.near[1] as usize);
                &extra[from..from + len]
            } else {
                &rec.near[..rec.degree as usize]
            };
            let offset = |u: u32| {
                let p = records[u as usize].at;
                [p[0] - rec.at[0], p[1] - rec.at[1]]
            };
            let exp = approx::exponent(ids.iter().map(|&u| offset(u)));
            if rec.degree == IN_EXTRA {
                let from = rec.near[0] as usize;
                for (o, &u) in extra_off[from..from + ids.len()].iter_mut().zip(ids) {
                    *o = approx::quantize(offset(u), exp);
                }
            } else {
                let mut off = [[0i8; 2]; INLINE];
                for (o, &u) in off.iter_mut().zip(ids) {
                    *o = approx::quantize(offset(u), exp);
                }
                records[v].off = off;
            }
            records[v].exp = exp;
        }
        Sites {
            records,
            extra,
            extra_off,
            rank,
            locator,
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
        self.records.len()
    }

    /// The neighbours of site `v`.
    #[inline]
    fn neighbours(&self, v: u32) -> &[u32] {
        let rec = &self.records[v as usize];
        if rec.degree == IN_EXTRA {
            let (from, len) = (rec.near[0] as usize, rec.near[1] as usize);
            &self.extra[from..from + len]
        } else {
            &rec.near[..rec.degree as usize]
        }
    }

    /// The neighbours of site `v` with their rounded offsets, and the view of them from `q`.
    #[inline]
    fn neighbourhood(&self, v: u32, q: Point2) -> (&[u32], &[[i8; 2]], View) {
        let rec = &self.records[v as usize];
        let view = View::new(q, rec.at, rec.exp);
        if rec.degree == IN_EXTRA {
            let (from, len) = (rec.near[0] as usize, rec.near[1] as usize);
            (
                &self.extra[from..from + len],
                &self.extra_off[from..from + len],
                view,
            )
        } else {
            let d = rec.degree as usize;
            (&rec.near[..d], &rec.off[..d], view)
        }
    }

    /// The position of site `v`.
    #[inline]
    fn pos(&self, v: u32) -> Point2 {
        self.records[v as usize].at
    }

    /// The caller's index of site `v`.
    #[inline]
    fn orig(&self, v: u32) -> u32 {
        self.records[v as usize].orig
    }

    /// Is site `a` nearer to `q` than site `b` (ties: the smaller caller's index)?
    fn nearer(&self, q: Point2, a: u32, b: u32) -> bool {
        match cmp_dist2(q, self.pos(a), q, self.pos(b)) {
            Ordering::Less => true,
            Ordering::Equal => self.orig(a) < self.orig(b),
            Ordering::Greater => false,
        }
    }

    /// The renumbered site the start table gives for `q`.
    fn locate(&self, q: Point2) -> u32 {
        self.locator
            .start(q, self.records.len(), |i| self.pos(i as u32))
    }

    /// The renumbered site to start a walk from for the caller's `start` (out of range:
    /// the start table's site for `q`).
    fn start_at(&self, q: Point2, start: u32) -> u32 {
        match self.rank.get(start as usize) {
            Some(&v) => v,
            None => self.locate(q),
        }
    }

    /// The nearest site to `q` (smallest index among equidistant ones). Expected O(1) on
    /// spread-out sites: the walk starts at the start table's site for `q`, a few Delaunay
    /// edges from the answer. A non-finite `q` gets an unspecified site, never a panic.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts: Vec<[f64; 2]> = (0..100).map(|i| [f64::from(i % 10), f64::from(i / 10)]).collect();
    /// let sites = tessera::voronoi::Sites::new(&pts)?;
    /// assert_eq!(sites.nearest([3.2, 4.1]), 43);
    /// assert_eq!(sites.nearest([-50.0, 1e9]), 90); // far outside: the nearest corner
    /// # Ok(())
    /// # }
    /// ```
    pub fn nearest(&self, q: Point2) -> u32 {
        self.orig(self.nearest_internal(q, self.locate(q)))
    }

    /// [`nearest`](Self::nearest) starting the walk at site `start` (a previous answer for a
    /// nearby query makes the walk a few steps). A duplicate `start` starts at its kept copy,
    /// one out of range at the start table's site.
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
        self.orig(self.nearest_internal(q, self.start_at(q, start)))
    }

    /// [`nearest_from`](Self::nearest_from) in the renumbered indices.
    fn nearest_internal(&self, q: Point2, start: u32) -> u32 {
        let (v, tie) = self.walk(q, start, false);
        if !tie {
            return v;
        }
        // Equidistant sites are linked through their common Delaunay polygon: the smallest.
        // Lists only when there is a tie (most queries have none and allocate nothing).
        let kv = self.key(q, v);
        let tied = |u: u32| {
            let ku = self.key(q, u);
            // Keys certainly apart (NaN for overflowed keys never is): no tie.
            !(lower(ku) > upper(kv) || upper(ku) < lower(kv))
                && cmp_dist2(q, self.pos(u), q, self.pos(v)) == Ordering::Equal
        };
        let mut best = v;
        let mut stack = vec![v];
        let mut seen = vec![v];
        while let Some(x) = stack.pop() {
            for &u in self.neighbours(x) {
                if !seen.contains(&u) && tied(u) {
                    seen.push(u);
                    stack.push(u);
                    if self.orig(u) < self.orig(best) {
                        best = u;
                    }
                }
            }
        }
        best
    }

    /// The greedy walk from `start` to a nearest site of `q`: one with no strictly nearer
    /// neighbour, hence no strictly nearer site at all; among equidistant neighbours it
    /// moves to smaller indices. Also says whether the site has a neighbour exactly as near
    /// (then a smaller index may lie further along their common polygon).
    /// `read_all`: read every neighbour's record, not only those its offset does not rule out.
    fn walk(&self, q: Point2, start: u32, read_all: bool) -> (u32, bool) {
        let mut v = start;
        let mut kv = self.key(q, v);
        loop {
            // The neighbours that may be nearer than v, by their offsets alone: only those
            // are read (a bit each, for up to 64 neighbours; more are all read).
            let (near, off, view) = self.neighbourhood(v, q);
            let limit = upper(kv);
            let mut maybe = u64::MAX;
            if near.len() <= 64 && !read_all {
                maybe = 0;
                for (i, &o) in off.iter().enumerate() {
                    maybe |= u64::from(view.bounds(o).0 <= limit) << i;
                }
            }
            let (mut best, mut kb) = (v, kv);
            let mut tie = false;
            for (i, &u) in near.iter().enumerate() {
                if i < 64 && maybe >> i & 1 == 0 {
                    continue;
                }
                let ku = self.key(q, u);
                // The float keys decide when they are certainly apart; otherwise (near-ties,
                // and NaN bounds from overflowed keys) the exact comparison.
                let closer = if upper(ku) < lower(kb) {
                    true
                } else if lower(ku) > upper(kb) {
                    false
                } else {
                    match cmp_dist2(q, self.pos(u), q, self.pos(best)) {
                        Ordering::Less => true,
                        Ordering::Equal => {
                            tie = true;
                            self.orig(u) < self.orig(best)
                        }
                        Ordering::Greater => false,
                    }
                };
                if closer {
                    (best, kb) = (u, ku);
                }
            }
            if best == v {
                return (v, tie);
            }
            (v, kv) = (best, kb);
        }
    }

    /// The float squared distance from `q` to site `v`: within [`lower`] and [`upper`] of
    /// the exact one when finite.
    fn key(&self, q: Point2, v: u32) -> f64 {
        let p = self.pos(v);
        let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
        dx * dx + dy * dy
    }

    /// The `k` nearest sites to `q`, nearest first (ties: smaller index first); fewer when
    /// there are fewer distinct sites. The walk from the start table's site, then a
    /// best-first search over the Delaunay graph: O(k · degree) sites looked at after the
    /// walk. With distances (rounded): [`distance`](Self::distance) of each.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts: Vec<[f64; 2]> = (0..9).map(|i| [f64::from(i % 3), f64::from(i / 3)]).collect();
    /// let sites = tessera::voronoi::Sites::new(&pts)?;
    /// // Site 4 is the centre; 1, 3, 5 and 7 tie at distance 1: the smaller indices first.
    /// let q = [1.0, 1.0];
    /// assert_eq!(sites.k_nearest(q, 3), vec![4, 1, 3]);
    /// let with: Vec<(u32, f64)> = sites.k_nearest(q, 3).into_iter().map(|s| (s, sites.distance(q, s))).collect();
    /// assert_eq!(with, vec![(4, 0.0), (1, 1.0), (3, 1.0)]);
    /// # Ok(())
    /// # }
    /// ```
    pub fn k_nearest(&self, q: Point2, k: usize) -> Vec<u32> {
        if k == 1 {
            // The nearest, smallest index among equidistant ones: no search lists.
            return vec![self.nearest(q)];
        }
        let mut out = Vec::with_capacity(k.min(self.records.len()));
        let start = self.locate(q);
        with_scratch(|s| self.k_nearest_into(q, k, start, s, &mut out));
        out
    }

    /// [`k_nearest`](Self::k_nearest) with the walk starting at `start` (as in
    /// [`nearest_from`](Self::nearest_from)).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts: Vec<[f64; 2]> = (0..100).map(|i| [f64::from(i % 10), f64::from(i / 10)]).collect();
    /// let sites = tessera::voronoi::Sites::new(&pts)?;
    /// let a = sites.nearest([3.2, 4.1]);
    /// assert_eq!(sites.k_nearest_from([3.4, 4.2], 2, a), vec![43, 44]);
    /// # Ok(())
    /// # }
    /// ```
    pub fn k_nearest_from(&self, q: Point2, k: usize, start: u32) -> Vec<u32> {
        let mut out = Vec::with_capacity(k.min(self.records.len()));
        let start = self.start_at(q, start);
        with_scratch(|s| self.k_nearest_into(q, k, start, s, &mut out));
        out
    }

    /// Lists for the searches of a batch: with `marking`, one mark per site (many queries).
    fn scratch(&self, marking: bool) -> Scratch {
        Scratch {
            seen: Seen::new(if marking { self.records.len() } else { 0 }),
            ..Scratch::default()
        }
    }

    /// The k nearest of `q` (the caller's indices) appended to `out`, the search starting at
    /// the renumbered site `start`, with `scratch`'s lists reused across queries: no
    /// allocation per query once they have grown. Returns the nearest site (renumbered), a
    /// warm start for the next query, or None for k = 0.
    fn k_nearest_into(
        &self,
        q: Point2,
        k: usize,
        start: u32,
        scratch: &mut Scratch,
        out: &mut Vec<u32>,
    ) -> Option<u32> {
        if k == 0 {
            return None;
        }
        // Every neighbour read on the way: the search around the answer reads them next,
        // and reading them now overlaps those reads with the walk's.
        let (first, _) = self.walk(q, start, k > 1);
        let key = |v: u32| self.key(q, v);
        let k0 = key(first);
        let found = if !k0.is_finite() {
            None
        } else if k <= SMALL_K {
            self.k_candidates(first, k0, k, &key, scratch)
        } else {
            self.k_best_first(first, k0, k, &key, scratch)
        };
        let Some(found) = found else {
            // Past 1e154 the float keys overflow: the exact search.
            out.extend(self.k_nearest_exact(q, k, first));
            return Some(first);
        };
        // The keys' order, made exact where the keys cannot tell (insertion sort: the list
        // is sorted by key already, so only near-ties move), then the smaller index.
        for i in 1..found.len() {
            let mut j = i;
            while j > 0 && self.before(q, found[j], found[j - 1]) {
                found.swap(j, j - 1);
                j -= 1;
            }
        }
        out.extend(found.iter().take(k).map(|&(_, v)| self.orig(v)));
        Some(first)
    }

    /// Whether keyed site `x` comes before keyed site `y` for `q`: nearer, or as near with a
    /// smaller caller's index. The keys decide where they are certainly apart.
    fn before(&self, q: Point2, x: (f64, u32), y: (f64, u32)) -> bool {
        self.order(q, x, y) == Ordering::Less
    }

    /// The exact order of keyed sites `x` and `y` from `q` (distance, then caller's index).
    fn order(&self, q: Point2, x: (f64, u32), y: (f64, u32)) -> Ordering {
        if upper(x.0) < lower(y.0) {
            Ordering::Less
        } else if lower(x.0) > upper(y.0) {
            Ordering::Greater
        } else {
            cmp_dist2(q, self.pos(x.1), q, self.pos(y.1)).then(self.orig(x.1).cmp(&self.orig(y.1)))
        }
    }

    /// The sites that may be among the k nearest, sorted by key, for small k, searched from
    /// a nearest site `first` (key `k0`). Candidates are expanded (their neighbours added)
    /// in rounds: every candidate not yet expanded whose key may be within the k-th
    /// smallest key seen, all at once, so that the memory reads of a round overlap instead
    /// of waiting one expansion after another; a site certainly farther than the k-th
    /// smallest key seen is dropped on sight. None when a key overflows.
    ///
    /// Why dropping is safe: a site s at most as far as the k-th nearest is linked to the
    /// nearest site `first` by a path of strictly nearer sites (the greedy walk from s), all
    /// of them at most as far as the k-th nearest too, hence never dropped: expanding every
    /// kept candidate reaches s. (Starting from a nearest site keeps the search local: from
    /// a far site the first bound would take in a wide disk.)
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
            pending,
            top,
            seen,
            ..
        } = scratch;
        cand.clear();
        top.clear();
        seen.clear(first);
        cand.push(Candidate {
            key: k0,
            lo: lower(k0),
            site: first,
            expanded: false,
        });
        top.push(k0.to_bits());
        seen.insert(first);
        // At least the k-th nearest exact squared distance once k candidates are known:
        // `upper` of the k-th smallest key (`top` holds the k smallest keys, sorted; keys
        // are finite and not negative, so their bits order them).
        let mut bound = if k == 1 { upper(k0) } else { f64::INFINITY };
        loop {
            // First the sites this round reaches, then their keys: a tight loop of
            // independent reads, which the processor overlaps.
            pending.clear();
            for c in cand.iter_mut() {
                if !c.expanded && c.lo <= bound {
                    c.expanded = true;
                    for &u in self.neighbours(c.site) {
                        if seen.insert(u) {
                            pending.push(u);
                        }
                    }
                }
            }
            if pending.is_empty() {
                // Nothing new: the bound stays, every candidate within it is expanded.
                break;
            }
            for &u in pending.iter() {
                let ku = key(u);
                if !ku.is_finite() {
                    return None;
                }
                let lo = lower(ku);
                if lo > bound {
                    continue;
                }
                cand.push(Candidate {
                    key: ku,
                    lo,
                    site: u,
                    expanded: false,
                });
                let bits = ku.to_bits();
                if top.len() < k || bits < top[k - 1] {
                    let at = top.partition_point(|&t| t <= bits);
                    top.insert(at, bits);
                    top.truncate(k);
                    if top.len() == k {
                        bound = upper(f64::from_bits(top[k - 1]));
                    }
                }
            }
        }
        found.clear();
        found.extend(
            cand.iter()
                .filter(|c| c.lo <= bound)
                .map(|c| (c.key, c.site)),
        );
        found.sort_unstable_by_key(|x| x.0.to_bits());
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
        seen.clear(first);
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
        let dist = |a: u32, b: u32| cmp_dist2(q, self.pos(a), q, self.pos(b));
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
        out.sort_by(|&a, &b| dist(a, b).then(self.orig(a).cmp(&self.orig(b))));
        out.truncate(k);
        out.iter_mut().for_each(|v| *v = self.orig(*v));
        out
    }

    /// Every distinct site within distance `r` of `q` (the closed disk: distance ≤ r, as
    /// scipy's `query_ball_point`), nearest first, ties by index; a duplicate site answers
    /// with its kept (smallest) copy. "Within" is decided exactly against `r` itself, not
    /// against a rounded `r²`: `|q − s|² ≤ r²` evaluated without rounding. A negative or NaN
    /// `r`, or a non-finite `q`, has no sites within; an infinite `r` has them all.
    ///
    /// The walk to the nearest site, then a search over the Delaunay graph through the
    /// sites within `r` only: they are linked to the nearest one by walks of sites that are
    /// nearer still. O(walk + answer · degree). The k nearest within r are the first k of
    /// this list, or [`k_nearest`](Self::k_nearest) cut where [`is_within`](Self::is_within)
    /// fails (cheaper when the disk holds many sites).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts: Vec<[f64; 2]> = (0..25).map(|i| [f64::from(i % 5), f64::from(i / 5)]).collect();
    /// let sites = tessera::voronoi::Sites::new(&pts)?;
    /// // Around site 12 = (2, 2): its four neighbours at distance exactly 1 are in.
    /// assert_eq!(sites.within([2.0, 2.0], 1.0), vec![12, 7, 11, 13, 17]);
    /// assert_eq!(sites.within([2.0, 2.0], 0.999), vec![12]);
    /// assert!(sites.within([10.0, 10.0], 1.0).is_empty());
    /// # Ok(())
    /// # }
    /// ```
    pub fn within(&self, q: Point2, r: f64) -> Vec<u32> {
        let mut out = Vec::new();
        if q[0].is_finite() && q[1].is_finite() {
            let start = self.locate(q);
            with_scratch(|s| self.within_into(q, &Ball::new(r), start, s, &mut out));
        }
        out
    }

    /// The sites within `ball` of `q` (the caller's indices, in order) appended to `out`,
    /// from the renumbered site `start`; returns the nearest site (a warm start).
    fn within_into(
        &self,
        q: Point2,
        ball: &Ball,
        start: u32,
        scratch: &mut Scratch,
        out: &mut Vec<u32>,
    ) -> u32 {
        let (first, _) = self.walk(q, start, false);
        if ball.empty {
            return first;
        }
        let k0 = self.key(q, first);
        if !self.inside(q, first, k0, ball) {
            return first;
        }
        let Scratch { popped, seen, .. } = scratch;
        popped.clear();
        seen.clear(first);
        seen.insert(first);
        popped.push((k0, first));
        let mut next = 0;
        while let Some(&(_, v)) = popped.get(next) {
            next += 1;
            let (near, off, view) = self.neighbourhood(v, q);
            for (&u, &o) in near.iter().zip(off) {
                // Certainly outside by its offset: not read.
                if seen.insert(u) && view.bounds(o).0 <= ball.hi {
                    let ku = self.key(q, u);
                    if self.inside(q, u, ku, ball) {
                        popped.push((ku, u));
                    }
                }
            }
        }
        popped.sort_unstable_by(|&x, &y| self.order(q, x, y));
        out.extend(popped.iter().map(|&(_, v)| self.orig(v)));
        first
    }

    /// Whether site `v` (renumbered, float key `kv` from `q`) lies in the closed `ball`.
    fn inside(&self, q: Point2, v: u32, kv: f64, ball: &Ball) -> bool {
        if upper(kv) <= ball.lo {
            true
        } else if lower(kv) > ball.hi {
            false
        } else if ball.r == f64::INFINITY {
            true
        } else {
            // |q − v|² against |(0, 0) − (r, 0)|² = r², both exact.
            cmp_dist2(q, self.pos(v), [0.0, 0.0], [ball.r, 0.0]) != Ordering::Greater
        }
    }

    /// Whether the caller's site `site` lies within distance `r` of `q` (closed: distance ≤
    /// r), decided exactly as in [`within`](Self::within). False for an index out of range,
    /// a negative or NaN `r`, a non-finite `q`.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let sites = tessera::voronoi::Sites::new(&[[0.0, 0.0], [3.0, 4.0], [9.0, 9.0]])?;
    /// let q = [0.0, 0.0];
    /// // The k nearest within a radius (scipy's distance_upper_bound):
    /// let near: Vec<u32> = sites.k_nearest(q, 2).into_iter().take_while(|&s| sites.is_within(q, s, 5.0)).collect();
    /// assert_eq!(near, vec![0, 1]);
    /// assert!(!sites.is_within(q, 1, 4.999));
    /// # Ok(())
    /// # }
    /// ```
    pub fn is_within(&self, q: Point2, site: u32, r: f64) -> bool {
        let Some(&v) = self.rank.get(site as usize) else {
            return false;
        };
        let ball = Ball::new(r);
        !ball.empty
            && q[0].is_finite()
            && q[1].is_finite()
            && self.inside(q, v, self.key(q, v), &ball)
    }

    /// The Euclidean distance from `q` to the caller's site `site`, a construction: rounded
    /// (`hypot` of the rounded coordinate differences, within a few units in the last place;
    /// infinite when it exceeds `f64::MAX`). The answers' order is decided exactly, so in a
    /// near tie two consecutive rounded distances may be out of order by that much. NaN for
    /// an index out of range.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let sites = tessera::voronoi::Sites::new(&[[0.0, 0.0], [3.0, 4.0]])?;
    /// assert_eq!(sites.distance([0.0, 0.0], 1), 5.0);
    /// assert!(sites.distance([0.0, 0.0], 7).is_nan());
    /// # Ok(())
    /// # }
    /// ```
    pub fn distance(&self, q: Point2, site: u32) -> f64 {
        match self.rank.get(site as usize) {
            Some(&v) => {
                let p = self.pos(v);
                (q[0] - p[0]).hypot(q[1] - p[1])
            }
            None => f64::NAN,
        }
    }

    /// The nearest site of every query, on the calling thread: queries are visited along a
    /// Hilbert curve so that each walk starts at the previous answer and takes a few steps.
    /// O(m log m) for the order plus about O(1) per query on spread-out data.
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
        let answers = self.nearest_piece(queries, &order);
        Ok(scatter(&order, [answers]))
    }

    /// [`nearest_all`](Self::nearest_all) on the current rayon pool (a few pieces of the
    /// curve per thread; `ThreadPool::install` chooses the count): the same answers.
    ///
    /// # Errors
    /// As [`nearest_all`](Self::nearest_all).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let sites = tessera::voronoi::Sites::new(&[[0.0, 0.0], [4.0, 0.0], [2.0, 3.0]])?;
    /// let queries = [[3.9, 0.1], [2.0, 2.0], [0.1, 0.2]];
    /// let pool = rayon::ThreadPoolBuilder::new().num_threads(3).build().expect("a pool");
    /// let near = pool.install(|| sites.nearest_all_parallel(&queries))?;
    /// assert_eq!(near, sites.nearest_all(&queries)?);
    /// # Ok(())
    /// # }
    /// ```
    #[cfg(feature = "parallel")]
    pub fn nearest_all_parallel(&self, queries: &[Point2]) -> Result<Vec<u32>, Error> {
        crate::input::check_points(queries)?;
        let order = curve_order(queries);
        let pieces = in_parallel(&order, |piece| self.nearest_piece(queries, piece));
        Ok(scatter(&order, pieces))
    }

    /// The nearest site of each query of `piece` (indices into `queries`, along the curve),
    /// each walk starting at the previous answer, the first at the start table's site.
    fn nearest_piece(&self, queries: &[Point2], piece: &[u32]) -> Vec<u32> {
        let mut last = None;
        piece
            .iter()
            .map(|&i| {
                let q = queries[i as usize];
                let v = self.nearest_internal(q, last.unwrap_or_else(|| self.locate(q)));
                last = Some(v);
                self.orig(v)
            })
            .collect()
    }

    /// The `k` nearest sites of every query (as [`k_nearest`](Self::k_nearest)), on the
    /// calling thread, with warm starts along a Hilbert curve and search lists reused from
    /// query to query.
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
        let flat = self.k_nearest_flat(queries, k)?;
        Ok(self.unflatten(flat, queries.len(), k))
    }

    /// [`k_nearest_all`](Self::k_nearest_all) on the current rayon pool: the same answers.
    ///
    /// # Errors
    /// As [`k_nearest_all`](Self::k_nearest_all).
    #[cfg(feature = "parallel")]
    pub fn k_nearest_all_parallel(
        &self,
        queries: &[Point2],
        k: usize,
    ) -> Result<Vec<Vec<u32>>, Error> {
        let flat = self.k_nearest_flat_parallel(queries, k)?;
        Ok(self.unflatten(flat, queries.len(), k))
    }

    /// A flat batch answer (m = `k.min(distinct_sites())` per query) as one list per query.
    fn unflatten(&self, flat: Vec<u32>, queries: usize, k: usize) -> Vec<Vec<u32>> {
        let m = k.min(self.records.len());
        if m == 0 {
            vec![Vec::new(); queries]
        } else {
            flat.chunks(m).map(<[u32]>::to_vec).collect()
        }
    }

    /// [`k_nearest_all`](Self::k_nearest_all) in one flat array, as a k-d tree's batch
    /// interface gives it: query i's sites, nearest first, are `out[i·m..(i + 1)·m]` with
    /// m = `k.min(`[`distinct_sites`](Self::distinct_sites)`())`. One allocation instead of
    /// one per query: in the benchmark's 10 nearest of 10⁶ queries among 10⁶ sites, the
    /// per-query vectors and their flattening had taken about 40 % of the time. On the
    /// calling thread.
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
        let m = k.min(self.records.len());
        if m == 0 {
            return Ok(Vec::new());
        }
        let order = curve_order(queries);
        let answers = self.k_piece(queries, k, &order);
        Ok(scatter_flat(&order, [answers], m))
    }

    /// [`k_nearest_flat`](Self::k_nearest_flat) on the current rayon pool: the same answers.
    ///
    /// # Errors
    /// As [`k_nearest_flat`](Self::k_nearest_flat).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts: Vec<[f64; 2]> = (0..900).map(|i| [f64::from(i % 30), f64::from(i / 30)]).collect();
    /// let sites = tessera::voronoi::Sites::new(&pts)?;
    /// let queries: Vec<[f64; 2]> = (0..500).map(|i| [f64::from(i) * 0.061, f64::from(i % 29)]).collect();
    /// let pool = rayon::ThreadPoolBuilder::new().num_threads(4).build().expect("a pool");
    /// let par = pool.install(|| sites.k_nearest_flat_parallel(&queries, 5))?;
    /// assert_eq!(par, sites.k_nearest_flat(&queries, 5)?);
    /// # Ok(())
    /// # }
    /// ```
    #[cfg(feature = "parallel")]
    pub fn k_nearest_flat_parallel(&self, queries: &[Point2], k: usize) -> Result<Vec<u32>, Error> {
        crate::input::check_points(queries)?;
        let m = k.min(self.records.len());
        if m == 0 {
            return Ok(Vec::new());
        }
        let order = curve_order(queries);
        let pieces = in_parallel(&order, |piece| self.k_piece(queries, k, piece));
        Ok(scatter_flat(&order, pieces, m))
    }

    /// The k nearest of each query of `piece` (along the curve), m = `k.min(distinct)` per
    /// query in one flat list, each walk starting at the previous answer.
    fn k_piece(&self, queries: &[Point2], k: usize, piece: &[u32]) -> Vec<u32> {
        let m = k.min(self.records.len());
        // A mark per site pays off over many queries; a few queries keep a small set.
        let mut scratch = self.scratch(piece.len().saturating_mul(64) >= self.records.len());
        let mut last = None;
        let mut flat = Vec::with_capacity(piece.len() * m);
        for &i in piece {
            let q = queries[i as usize];
            let from = flat.len();
            let start = last.unwrap_or_else(|| self.locate(q));
            last = self.k_nearest_into(q, k, start, &mut scratch, &mut flat);
            // Every search finds m sites (the Delaunay graph of the distinct sites is
            // connected); the resize keeps the layout even if one did not.
            debug_assert_eq!(flat.len(), from + m);
            flat.resize(from + m, NONE);
        }
        flat
    }

    /// The sites within `r` of every query (as [`within`](Self::within)), on the calling
    /// thread, with warm starts along a Hilbert curve.
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming the first bad query; [`Error::InvalidArgument`] for a NaN
    /// radius (a negative one has no sites within).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let sites = tessera::voronoi::Sites::new(&[[0.0, 0.0], [4.0, 0.0], [2.0, 3.0], [9.0, 9.0]])?;
    /// let near = sites.within_all(&[[3.0, 0.0], [8.0, 8.0]], 3.0)?;
    /// assert_eq!(near, vec![vec![1, 0], vec![3]]);
    /// # Ok(())
    /// # }
    /// ```
    pub fn within_all(&self, queries: &[Point2], r: f64) -> Result<Vec<Vec<u32>>, Error> {
        let ball = Ball::checked(r)?;
        crate::input::check_points(queries)?;
        let order = curve_order(queries);
        let answers = self.within_piece(queries, &ball, &order);
        Ok(scatter(&order, [answers]))
    }

    /// [`within_all`](Self::within_all) on the current rayon pool: the same answers.
    ///
    /// # Errors
    /// As [`within_all`](Self::within_all).
    #[cfg(feature = "parallel")]
    pub fn within_all_parallel(&self, queries: &[Point2], r: f64) -> Result<Vec<Vec<u32>>, Error> {
        let ball = Ball::checked(r)?;
        crate::input::check_points(queries)?;
        let order = curve_order(queries);
        let pieces = in_parallel(&order, |piece| self.within_piece(queries, &ball, piece));
        Ok(scatter(&order, pieces))
    }

    /// The sites within `ball` of each query of `piece` (along the curve).
    fn within_piece(&self, queries: &[Point2], ball: &Ball, piece: &[u32]) -> Vec<Vec<u32>> {
        let mut scratch = self.scratch(piece.len().saturating_mul(64) >= self.records.len());
        let mut last = None;
        piece
            .iter()
            .map(|&i| {
                let q = queries[i as usize];
                let mut out = Vec::new();
                let start = last.unwrap_or_else(|| self.locate(q));
                last = Some(self.within_into(q, ball, start, &mut scratch, &mut out));
                out
            })
            .collect()
    }
}

/// The closed disk of radius `r` around a query, with bounds on `r²`: `lo ≤ r² ≤ hi`.
struct Ball {
    r: f64,
    lo: f64,
    hi: f64,
    /// No site is within: `r` is negative or NaN.
    empty: bool,
}

impl Ball {
    fn new(r: f64) -> Ball {
        let r2 = r * r;
        Ball {
            r,
            // A square that overflows is above f64::MAX; one that underflows is within
            // KEY_ABS of the rounded value, as the keys' squares.
            lo: if r2.is_finite() { lower(r2) } else { f64::MAX },
            hi: upper(r2),
            empty: r.is_nan() || r < 0.0,
        }
    }

    /// The ball of a batch: a NaN radius is an error.
    fn checked(r: f64) -> Result<Ball, Error> {
        if r.is_nan() {
            return Err(Error::InvalidArgument {
                what: "the radius is NaN".into(),
            });
        }
        Ok(Ball::new(r))
    }
}

/// Puts the answers of consecutive pieces of `order` back in query order.
fn scatter<T: Default + Clone>(order: &[u32], pieces: impl IntoIterator<Item = Vec<T>>) -> Vec<T> {
    let mut out = vec![T::default(); order.len()];
    let mut at = 0;
    for piece in pieces {
        for a in piece {
            out[order[at] as usize] = a;
            at += 1;
        }
    }
    out
}

/// [`scatter`] for answers of `m` sites each, flat.
fn scatter_flat(order: &[u32], pieces: impl IntoIterator<Item = Vec<u32>>, m: usize) -> Vec<u32> {
    let mut out = vec![0u32; order.len() * m];
    let mut at = 0;
    for piece in pieces {
        for near in piece.chunks_exact(m) {
            let i = order[at] as usize * m;
            out[i..i + m].copy_from_slice(near);
            at += 1;
        }
    }
    out
}

/// Runs `f` on consecutive pieces of `order` on the current rayon pool, a few pieces per
/// thread (one with one thread), the answers in piece order. Each piece starts its walks
/// from the start table, so the answers do not depend on the cut.
#[cfg(feature = "parallel")]
fn in_parallel<T: Send>(order: &[u32], f: impl Fn(&[u32]) -> Vec<T> + Sync + Send) -> Vec<Vec<T>> {
    use rayon::prelude::*;
    let threads = rayon::current_num_threads();
    let piece = if threads > 1 {
        order.len().div_ceil(4 * threads).max(MIN_PIECE)
    } else {
        order.len()
    };
    order.par_chunks(piece.max(1)).map(f).collect()
}

/// The smallest piece of a parallel batch (smaller ones cost more in scheduling and
/// scratch than they save).
#[cfg(feature = "parallel")]
const MIN_PIECE: usize = 1 << 12;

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
    /// `lower(key)`.
    lo: f64,
    site: u32,
    /// Whether its neighbours were added.
    expanded: bool,
}

/// The lists of one search, kept between queries.
#[derive(Default)]
struct Scratch {
    frontier: BinaryHeap<Reverse<Keyed>>,
    /// The candidates (or popped sites, or sites within a radius) with their keys.
    popped: Vec<(f64, u32)>,
    /// The candidate list of [`Sites::k_candidates`].
    candidates: Vec<Candidate>,
    /// The sites a round of [`Sites::k_candidates`] reached, before their keys.
    pending: Vec<u32>,
    /// The k smallest keys of [`Sites::k_candidates`] (their bits), sorted.
    top: Vec<u64>,
    seen: Seen,
}

impl Scratch {
    /// Whether the lists grew past what is worth keeping for the next query of a thread.
    fn is_large(&self) -> bool {
        const KEEP: usize = 1 << 14;
        self.popped.capacity() > KEEP
            || self.candidates.capacity() > KEEP
            || self.frontier.capacity() > KEEP
            || self.seen.table.len() > 4 * KEEP
    }
}

thread_local! {
    /// The lists of single queries on this thread: no allocation per query once grown.
    static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::new(Scratch::default());
}

/// Runs `f` with this thread's single-query lists (fresh ones if they are in use, which no
/// search does: none calls back into caller code).
fn with_scratch<T>(f: impl FnOnce(&mut Scratch) -> T) -> T {
    SCRATCH.with(|cell| match cell.try_borrow_mut() {
        Ok(mut s) => {
            let out = f(&mut s);
            if s.is_large() {
                // A search that reached very many sites: do not hold on to its lists.
                *s = Scratch::default();
            }
            out
        }
        Err(_) => f(&mut Scratch::default()),
    })
}

/// The sites a search has reached. Either a mark per site stamped with the search's epoch
/// (batches of many queries: one store per site, clearing is O(1)), or a bitmap of the
/// [`WINDOW`] sites around the search's first (the sites are stored along a curve, so a
/// search's sites are mostly close in the order: a test and a store in a 512-byte map)
/// with an open-addressing set of epoch stamps for the others (grown when needed, cleared
/// in O(1)). Every search clears before its first insert.
#[derive(Default)]
struct Seen {
    marks: Vec<u32>,
    /// The window's first site.
    base: u32,
    bits: Window,
    /// `(epoch << 32) | site`, probed linearly from a multiplicative hash of the site;
    /// entries of earlier epochs are free. Empty or a power of two long.
    table: Vec<u64>,
    /// Entries of the current epoch in `table`.
    len: usize,
    epoch: u32,
}

/// Sites in the bitmap of [`Seen`].
const WINDOW: usize = 4096;

/// The bitmap of [`Seen`].
struct Window([u64; WINDOW / 64]);

impl Default for Window {
    fn default() -> Window {
        Window([0; WINDOW / 64])
    }
}

impl Seen {
    /// With marks for `n` sites (0: the bitmap and the set).
    fn new(n: usize) -> Seen {
        Seen {
            marks: vec![0; n],
            ..Seen::default()
        }
    }

    /// Empties the set for a search starting at site `first`.
    fn clear(&mut self, first: u32) {
        self.epoch = self.epoch.wrapping_add(1);
        self.len = 0;
        if self.epoch == 0 {
            self.marks.fill(0);
            self.table.fill(0);
            self.epoch = 1;
        }
        if self.marks.is_empty() {
            self.base = first.saturating_sub(WINDOW as u32 / 2);
            self.bits.0.fill(0);
        }
    }

    /// Marks `v`; false when it already was.
    #[inline]
    fn insert(&mut self, v: u32) -> bool {
        if let Some(m) = self.marks.get_mut(v as usize) {
            let fresh = *m != self.epoch;
            *m = self.epoch;
            return fresh;
        }
        let d = v.wrapping_sub(self.base) as usize;
        if let Some(word) = self.bits.0.get_mut(d / 64) {
            let bit = 1u64 << (d % 64);
            let fresh = *word & bit == 0;
            *word |= bit;
            return fresh;
        }
        self.hash_insert(v)
    }

    /// [`insert`](Self::insert) for a site outside the window.
    fn hash_insert(&mut self, v: u32) -> bool {
        if 2 * (self.len + 1) > self.table.len() {
            self.grow();
        }
        let stamp = (u64::from(self.epoch) << 32) | u64::from(v);
        let mask = self.table.len() - 1;
        let mut i = Seen::slot(v, mask);
        loop {
            let e = self.table[i];
            if e == stamp {
                return false;
            }
            if (e >> 32) as u32 != self.epoch {
                self.table[i] = stamp;
                self.len += 1;
                return true;
            }
            i = (i + 1) & mask;
        }
    }

    /// The first slot probed for `v` (Fibonacci hashing: nearby sites spread out).
    fn slot(v: u32, mask: usize) -> usize {
        (u64::from(v).wrapping_mul(0x9e37_79b9_7f4a_7c15) >> 32) as usize & mask
    }

    /// Doubles the table (at least 64 slots), keeping the current epoch's entries.
    #[cold]
    #[inline(never)]
    fn grow(&mut self) {
        let size = (2 * self.table.len()).max(64);
        let old = std::mem::replace(&mut self.table, vec![0; size]);
        let mask = size - 1;
        for e in old {
            if (e >> 32) as u32 == self.epoch {
                let mut i = Seen::slot(e as u32, mask);
                while (self.table[i] >> 32) as u32 == self.epoch {
                    i = (i + 1) & mask;
                }
                self.table[i] = e;
            }
        }
    }
}
