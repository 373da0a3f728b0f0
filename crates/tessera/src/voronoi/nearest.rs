//! Nearest-site queries (the post-office problem): [`Sites`].

use crate::delaunay::hilbert;
use crate::predicates::cmp_dist2;
use crate::triangulation::NONE;
use crate::{Error, Point2, Triangulation};
use std::cmp::Ordering;

/// Sites prepared for nearest-site queries: their Delaunay triangulation as an adjacency list.
///
/// A query walks the Delaunay graph greedily: from any site that is not a nearest one, some
/// neighbour is strictly closer (the segment to the query leaves the site's Voronoi cell
/// through an edge shared with a neighbour), so the walk ends at a nearest site; equidistant
/// sites share a Voronoi vertex or edge, hence a Delaunay polygon, and the smallest index
/// among them is returned. The k nearest are found best-first from there. Every distance
/// comparison is exact ([`cmp_dist2`]); ties go to the smaller index, and exact duplicates
/// answer with their kept (smallest) copy.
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
    points: Vec<Point2>,
    /// Neighbours of vertex v: `adj[start[v]..start[v + 1]]`.
    start: Vec<u32>,
    adj: Vec<u32>,
    /// A site to start walks from.
    first: u32,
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
        let mut degree = vec![0u32; n + 1];
        let mut pairs: Vec<[u32; 2]> = Vec::with_capacity(tri.halfedges().len() + tri.hull().len());
        for (t, v) in tri.triangles().iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (v[k], v[(k + 1) % 3]);
                pairs.push([a, b]);
                if tri.halfedges()[3 * t + k] == NONE {
                    pairs.push([b, a]); // a hull edge has no twin to give the reverse
                }
            }
        }
        if tri.triangles().is_empty() {
            // Collinear sites: a path along the line.
            for w in tri.hull().windows(2) {
                pairs.push([w[0], w[1]]);
                pairs.push([w[1], w[0]]);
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
        let first = tri.hull().first().copied().unwrap_or(0);
        Sites {
            points: sites.to_vec(),
            start,
            adj,
            first,
        }
    }

    fn neighbours(&self, v: u32) -> &[u32] {
        &self.adj[self.start[v as usize] as usize..self.start[v as usize + 1] as usize]
    }

    /// Is site `a` nearer to `q` than site `b` (ties: the smaller index)?
    fn nearer(&self, q: Point2, a: u32, b: u32) -> bool {
        match cmp_dist2(q, self.points[a as usize], q, self.points[b as usize]) {
            Ordering::Less => true,
            Ordering::Equal => a < b,
            Ordering::Greater => false,
        }
    }

    /// The nearest site to `q` (smallest index among equidistant ones). O(walk length):
    /// about √n steps from an arbitrary start; see [`nearest_from`](Self::nearest_from).
    /// A non-finite `q` gets an unspecified site, never a panic.
    pub fn nearest(&self, q: Point2) -> u32 {
        self.nearest_from(q, self.first)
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
        let mut v = if (start as usize) < self.points.len() && !self.neighbours(start).is_empty() {
            start
        } else {
            self.first
        };
        if self.neighbours(v).is_empty() {
            return v; // a single distinct site
        }
        loop {
            let mut best = v;
            for &u in self.neighbours(v) {
                if self.nearer(q, u, best) {
                    best = u;
                }
            }
            if best == v {
                break;
            }
            v = best;
        }
        // Equidistant sites are linked through their common Delaunay polygon: the smallest.
        let mut best = v;
        let mut stack = vec![v];
        let mut seen = vec![v];
        while let Some(x) = stack.pop() {
            for &u in self.neighbours(x) {
                if !seen.contains(&u)
                    && cmp_dist2(q, self.points[u as usize], q, self.points[v as usize])
                        == Ordering::Equal
                {
                    seen.push(u);
                    stack.push(u);
                    best = best.min(u);
                }
            }
        }
        best
    }

    /// The `k` nearest sites to `q`, nearest first (ties: smaller index first); fewer when
    /// there are fewer distinct sites. Best-first search over the Delaunay graph from the
    /// nearest site: O(k · degree) comparisons after the walk.
    pub fn k_nearest(&self, q: Point2, k: usize) -> Vec<u32> {
        self.k_nearest_from(q, k, self.first)
    }

    /// [`k_nearest`](Self::k_nearest) with the walk starting at `start`.
    pub fn k_nearest_from(&self, q: Point2, k: usize, start: u32) -> Vec<u32> {
        let mut out = Vec::with_capacity(k);
        if k == 0 {
            return out;
        }
        let first = self.nearest_from(q, start);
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
                // A sorted list: a few dozen entries, found by binary search.
                if let Err(at) = seen.binary_search(&u) {
                    seen.insert(at, u);
                    frontier.push(u);
                }
            }
        }
        out.sort_by(|&a, &b| dist(a, b).then(a.cmp(&b)));
        out.truncate(k);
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
                    last = self.nearest_from(queries[i as usize], last);
                    last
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
    /// starts along a Hilbert curve.
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming the first bad query.
    pub fn k_nearest_all(&self, queries: &[Point2], k: usize) -> Result<Vec<Vec<u32>>, Error> {
        crate::input::check_points(queries)?;
        let order = curve_order(queries);
        // Sequential: measured slower on two threads (each query allocates its lists).
        let answers = sequential_chunks(&order, |chunk| {
            let mut last = self.first;
            chunk
                .iter()
                .map(|&i| {
                    let near = self.k_nearest_from(queries[i as usize], k, last);
                    if let Some(&f) = near.first() {
                        last = f;
                    }
                    near
                })
                .collect()
        });
        let mut out = vec![Vec::new(); queries.len()];
        for (&i, a) in order.iter().zip(answers) {
            out[i as usize] = a;
        }
        Ok(out)
    }
}

/// Runs `f` on consecutive pieces of `order` (each walk warm-starts within its piece) and
/// concatenates the answers in order: on every core with the `parallel` feature.
fn in_chunks<T: Send>(order: &[u32], f: impl Fn(&[u32]) -> Vec<T> + Sync + Send) -> Vec<T> {
    const PIECE: usize = 1 << 14;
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

/// [`in_chunks`] on one thread.
fn sequential_chunks<T>(order: &[u32], f: impl Fn(&[u32]) -> Vec<T>) -> Vec<T> {
    order.chunks(1 << 14).flat_map(f).collect()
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
