//! The proximity suites: Euclidean minimum spanning trees and nearest-site queries.
//!
//! Neither peer crate has an EMST, so the EMST columns are a peer's Delaunay triangulation
//! followed by **Kruskal written here** ([`kruskal`]: the triangulation's edges sorted by
//! their f64 length, then union–find) — the usual way to get an EMST out of a Delaunay
//! crate. The nearest-site columns compare [`tessera::voronoi::Sites`] with kiddo's
//! `ImmutableKdTree`, build and queries timed apart.
//!
//! ```
//! use tessera_bench::proximity::{emst_columns, Emst};
//! let points = tessera_bench::Dist2::Uniform.points(1000, 1);
//! for col in emst_columns() {
//!     let tree: Emst = (col.run)(&points).expect("1000 uniform points");
//!     assert_eq!(tree.edges, 999);
//! }
//! ```

use crate::timing::{self, Policy, Sample};
use kiddo::immutable::float::kdtree::ImmutableKdTree;
use kiddo::SquaredEuclidean;
use std::num::NonZero;
use tessera::voronoi::Sites;

/// What an EMST column returns: its edge count and total length (summed in f64 in the edges'
/// order; compared between columns to a relative 1e-9).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Emst {
    /// Number of tree edges: n − 1 for n points (duplicates joined by zero-length edges).
    pub edges: usize,
    /// The sum of the edges' Euclidean lengths.
    pub length: f64,
}

/// One EMST implementation of the suite.
pub struct EmstColumn {
    /// Stable identifier (used by the goals).
    pub id: &'static str,
    /// The name shown in the report.
    pub name: &'static str,
    /// Points to tree; the peer's input conversion is timed (it is small next to the rest).
    pub run: fn(&[[f64; 2]]) -> Result<Emst, String>,
}

/// The EMST columns, tessera first.
pub fn emst_columns() -> Vec<EmstColumn> {
    vec![
        EmstColumn {
            id: "tessera-emst",
            name: "tessera emst",
            run: tessera_emst,
        },
        EmstColumn {
            id: "tessera-emst-parallel",
            name: "tessera emst_parallel (triangulate_parallel, every core)",
            run: tessera_emst_parallel,
        },
        EmstColumn {
            id: "delaunator-kruskal",
            name: "delaunator triangulate + Kruskal (bench crate)",
            run: delaunator_kruskal,
        },
        EmstColumn {
            id: "spade-kruskal",
            name: "spade bulk_load + Kruskal (bench crate)",
            run: spade_kruskal,
        },
    ]
}

fn length(points: &[[f64; 2]], a: usize, b: usize) -> f64 {
    let (p, q) = (points[a], points[b]);
    (p[0] - q[0]).hypot(p[1] - q[1])
}

fn tessera_emst(points: &[[f64; 2]]) -> Result<Emst, String> {
    let tree = tessera::emst(points).map_err(|e| e.to_string())?;
    Ok(tree_emst(points, &tree))
}

fn tessera_emst_parallel(points: &[[f64; 2]]) -> Result<Emst, String> {
    let tree = tessera::emst_parallel(points).map_err(|e| e.to_string())?;
    Ok(tree_emst(points, &tree))
}

fn tree_emst(points: &[[f64; 2]], tree: &[[u32; 2]]) -> Emst {
    Emst {
        edges: tree.len(),
        length: tree
            .iter()
            .map(|e| length(points, e[0] as usize, e[1] as usize))
            .sum(),
    }
}

/// Kruskal over candidate edges `(a, b)` of `n` points: sorted by f64 squared length
/// (unstable, no tie-break: ties do not change the total), then joined by union–find with
/// path halving and union by size; stops at `n − 1` edges. The peers' half-edge lists give
/// each interior edge twice; the duplicate is rejected by the union–find.
pub fn kruskal(points: &[[f64; 2]], mut edges: Vec<(f64, u32, u32)>) -> Emst {
    edges.sort_unstable_by(|x, y| x.0.total_cmp(&y.0));
    let n = points.len();
    let mut parent: Vec<u32> = (0..n as u32).collect();
    let mut size = vec![1u32; n];
    let find = |parent: &mut Vec<u32>, mut x: u32| {
        while parent[x as usize] != x {
            let g = parent[parent[x as usize] as usize];
            parent[x as usize] = g;
            x = g;
        }
        x
    };
    let mut out = Emst {
        edges: 0,
        length: 0.0,
    };
    for (_, a, b) in edges {
        if out.edges + 1 >= n {
            break;
        }
        let (mut ra, mut rb) = (find(&mut parent, a), find(&mut parent, b));
        if ra == rb {
            continue;
        }
        if size[ra as usize] < size[rb as usize] {
            std::mem::swap(&mut ra, &mut rb);
        }
        parent[rb as usize] = ra;
        size[ra as usize] += size[rb as usize];
        out.edges += 1;
        out.length += length(points, a as usize, b as usize);
    }
    out
}

fn len2(points: &[[f64; 2]], a: usize, b: usize) -> f64 {
    let (p, q) = (points[a], points[b]);
    let (dx, dy) = (p[0] - q[0], p[1] - q[1]);
    dx * dx + dy * dy
}

fn delaunator_kruskal(points: &[[f64; 2]]) -> Result<Emst, String> {
    let pts: Vec<delaunator::Point> = points
        .iter()
        .map(|&[x, y]| delaunator::Point { x, y })
        .collect();
    let t = crate::peers::guarded("delaunator", || delaunator::triangulate(&pts))?;
    let tri = &t.triangles;
    // One entry per half-edge whose twin is later (or missing): each edge once.
    let edges: Vec<(f64, u32, u32)> = (0..tri.len())
        .filter(|&e| t.halfedges[e] == delaunator::EMPTY || e < t.halfedges[e])
        .map(|e| {
            let (a, b) = (tri[e], tri[if e % 3 == 2 { e - 2 } else { e + 1 }]);
            (len2(points, a, b), a as u32, b as u32)
        })
        .collect();
    let mut tree = kruskal(points, edges);
    // delaunator leaves exact duplicates out of its triangles: a zero-length edge each.
    tree.edges += points.len().saturating_sub(1).saturating_sub(tree.edges);
    Ok(tree)
}

fn spade_kruskal(points: &[[f64; 2]]) -> Result<Emst, String> {
    use spade::{DelaunayTriangulation, Point2, Triangulation as _};
    let pts: Vec<Point2<f64>> = points.iter().map(|&[x, y]| Point2::new(x, y)).collect();
    let t = crate::peers::guarded("spade", || {
        DelaunayTriangulation::<Point2<f64>>::bulk_load(pts)
    })?
    .map_err(|e| format!("spade: {e:?}"))?;
    // spade renumbers its vertices: the edges' lengths come from its own positions.
    let verts: Vec<[f64; 2]> = t
        .vertices()
        .map(|v| [v.position().x, v.position().y])
        .collect();
    let edges: Vec<(f64, u32, u32)> = t
        .undirected_edges()
        .map(|e| {
            let [a, b] = e.vertices().map(|v| v.fix());
            let (a, b) = (a.index(), b.index());
            (len2(&verts, a, b), a as u32, b as u32)
        })
        .collect();
    let mut tree = kruskal(&verts, edges);
    // spade merges exact duplicates into one vertex: a zero-length edge each.
    tree.edges += points.len().saturating_sub(verts.len());
    Ok(tree)
}

/// Whether two totals agree to a relative 1e-9 (f64 sums in different orders differ in the
/// last bits; a different tree differs by far more at these sizes).
///
/// ```
/// assert!(tessera_bench::proximity::same_length(1.0, 1.0 + 1e-12));
/// assert!(!tessera_bench::proximity::same_length(1.0, 1.001));
/// ```
pub fn same_length(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

/// One EMST measurement: the median time and the tree it returned.
#[derive(Clone, Debug, PartialEq)]
pub struct EmstCell {
    /// The timing (its `size` is the edge count).
    pub sample: Sample,
    /// The tree of the first run.
    pub tree: Emst,
}

/// Times one EMST column on `points`.
///
/// # Errors
/// The column's error, or disagreeing results between runs.
pub fn measure_emst(
    policy: &Policy,
    col: &EmstColumn,
    points: &[[f64; 2]],
) -> Result<EmstCell, String> {
    let tree = (col.run)(points)?;
    let sample = timing::measure(policy, &mut || (col.run)(points).map(|t| t.edges))?;
    Ok(EmstCell { sample, tree })
}

/// A nearest-site index under test: built once, then queried in batches.
pub trait NearestIndex {
    /// The nearest site of each query (any one of equidistant sites).
    fn nearest(&self, queries: &[[f64; 2]]) -> Result<Vec<u32>, String>;
    /// The `k` nearest sites of each query, nearest first, flattened (`k` per query).
    fn k_nearest(&self, queries: &[[f64; 2]], k: usize) -> Result<Vec<u32>, String>;
    /// The `k` nearest of each query in the library's own output type (tessera's
    /// `Vec<Vec<u32>>`, kiddo's `Vec<NearestNeighbour>` per query, all kept until the end),
    /// then dropped; returns the number of queries answered.
    fn k_nearest_native(&self, queries: &[[f64; 2]], k: usize) -> Result<usize, String>;
    /// One query at a time in the order given, as a user's loop calls a single-query
    /// method: `nearest` (k = None) or the `k` nearest, appended to one flat list. None when
    /// the column has no single-query method of its own (a parallel batch).
    fn one_by_one(&self, queries: &[[f64; 2]], k: Option<usize>) -> Option<Vec<u32>>;
}

/// Builds a [`NearestIndex`] of the sites, or says why not.
pub type Build = fn(&[[f64; 2]]) -> Result<Box<dyn NearestIndex>, String>;

/// The answers of one column, for the agreement check.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Answers {
    /// The batch's nearest site of each query.
    pub one: Vec<u32>,
    /// The batch's [`K`] nearest of each query, flattened.
    pub k: Vec<u32>,
    /// One query at a time ([`SINGLE`] order), flattened; None without single queries.
    pub single: [Option<Vec<u32>>; 3],
}

/// One row of a table: stable id, shown name, one cell per size.
pub type Line<C> = (&'static str, &'static str, Vec<C>);

/// One nearest-site implementation of the suite.
pub struct NearestColumn {
    /// Stable identifier (used by the goals).
    pub id: &'static str,
    /// The name shown in the report.
    pub name: &'static str,
    /// Builds the index of `sites` (timed as the build).
    pub build: Build,
}

/// The nearest-site columns: tessera on one thread, tessera on every core (`parallel`
/// feature), kiddo one query after another, kiddo with the queries spread over every core.
pub fn nearest_columns() -> Vec<NearestColumn> {
    vec![
        NearestColumn {
            id: "tessera-sites",
            name: "tessera Sites::new, sequential methods (1 thread)",
            build: |s| {
                Ok(Box::new(TesseraSites(
                    Sites::new(s).map_err(|e| e.to_string())?,
                )))
            },
        },
        NearestColumn {
            id: "tessera-sites-parallel",
            name: "tessera Sites::new_parallel, `_parallel` batches (every core)",
            build: |s| {
                Ok(Box::new(TesseraParallel(
                    Sites::new_parallel(s).map_err(|e| e.to_string())?,
                )))
            },
        },
        NearestColumn {
            id: "kiddo",
            name: "kiddo ImmutableKdTree (1 thread)",
            build: |s| Ok(Box::new(Kiddo(ImmutableKdTree::new_from_slice(s)))),
        },
        NearestColumn {
            id: "kiddo-parallel",
            name: "kiddo ImmutableKdTree (queries on every core, rayon)",
            build: |s| Ok(Box::new(KiddoParallel(ImmutableKdTree::new_from_slice(s)))),
        },
    ]
}

/// Runs `f` in a one-thread rayon pool: work that is parallel silently with the `parallel`
/// feature (the Voronoi cells) then runs on one thread.
pub(crate) fn one_thread<T: Send>(f: impl FnOnce() -> T + Send) -> Result<T, String> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .map_err(|e| format!("cannot make a one-thread pool: {e}"))?;
    Ok(pool.install(f))
}

/// A flat answer of `k` per query, or what it lacks.
fn full(flat: Vec<u32>, queries: usize, k: usize) -> Result<Vec<u32>, String> {
    if flat.len() == queries * k {
        Ok(flat)
    } else {
        Err(format!(
            "{} neighbours instead of {}",
            flat.len(),
            queries * k
        ))
    }
}

fn flatten(lists: Vec<Vec<u32>>, k: usize) -> Result<Vec<u32>, String> {
    let mut out = Vec::with_capacity(lists.len() * k);
    for l in lists {
        if l.len() != k {
            return Err(format!("{} neighbours instead of {k}", l.len()));
        }
        out.extend(l);
    }
    Ok(out)
}

struct TesseraSites(Sites);
struct TesseraParallel(Sites);

impl NearestIndex for TesseraSites {
    fn nearest(&self, queries: &[[f64; 2]]) -> Result<Vec<u32>, String> {
        self.0.nearest_all(queries).map_err(|e| e.to_string())
    }
    fn k_nearest_native(&self, queries: &[[f64; 2]], k: usize) -> Result<usize, String> {
        let lists = self.0.k_nearest_all(queries, k);
        lists.map(|l| l.len()).map_err(|e| e.to_string())
    }
    fn k_nearest(&self, queries: &[[f64; 2]], k: usize) -> Result<Vec<u32>, String> {
        let flat = self.0.k_nearest_flat(queries, k);
        full(flat.map_err(|e| e.to_string())?, queries.len(), k)
    }
    fn one_by_one(&self, queries: &[[f64; 2]], k: Option<usize>) -> Option<Vec<u32>> {
        Some(match k {
            None => queries.iter().map(|&q| self.0.nearest(q)).collect(),
            Some(k) => {
                let mut out = Vec::with_capacity(queries.len() * k);
                for &q in queries {
                    out.extend(self.0.k_nearest(q, k));
                }
                out
            }
        })
    }
}

impl NearestIndex for TesseraParallel {
    fn nearest(&self, queries: &[[f64; 2]]) -> Result<Vec<u32>, String> {
        self.0
            .nearest_all_parallel(queries)
            .map_err(|e| e.to_string())
    }
    fn k_nearest_native(&self, queries: &[[f64; 2]], k: usize) -> Result<usize, String> {
        let lists = self.0.k_nearest_all_parallel(queries, k);
        lists.map(|l| l.len()).map_err(|e| e.to_string())
    }
    fn k_nearest(&self, queries: &[[f64; 2]], k: usize) -> Result<Vec<u32>, String> {
        let flat = self.0.k_nearest_flat_parallel(queries, k);
        full(flat.map_err(|e| e.to_string())?, queries.len(), k)
    }
    fn one_by_one(&self, _: &[[f64; 2]], _: Option<usize>) -> Option<Vec<u32>> {
        None
    }
}

type Tree = ImmutableKdTree<f64, u32, 2, 32>;
struct Kiddo(Tree);
struct KiddoParallel(Tree);

fn kiddo_k(tree: &Tree, q: &[f64; 2], k: NonZero<usize>, out: &mut Vec<u32>) {
    out.extend(
        tree.nearest_n::<SquaredEuclidean>(q, k)
            .into_iter()
            .map(|n| n.item),
    );
}

fn nonzero(k: usize) -> Result<NonZero<usize>, String> {
    NonZero::new(k).ok_or_else(|| "k = 0".to_string())
}

impl NearestIndex for Kiddo {
    fn one_by_one(&self, queries: &[[f64; 2]], k: Option<usize>) -> Option<Vec<u32>> {
        match k {
            None => self.nearest(queries).ok(),
            Some(k) => self.k_nearest(queries, k).ok(),
        }
    }
    fn nearest(&self, queries: &[[f64; 2]]) -> Result<Vec<u32>, String> {
        Ok(queries
            .iter()
            .map(|q| self.0.nearest_one::<SquaredEuclidean>(q).item)
            .collect())
    }
    fn k_nearest_native(&self, queries: &[[f64; 2]], k: usize) -> Result<usize, String> {
        let k = nonzero(k)?;
        let lists: Vec<_> = queries
            .iter()
            .map(|q| self.0.nearest_n::<SquaredEuclidean>(q, k))
            .collect();
        Ok(lists.len())
    }
    fn k_nearest(&self, queries: &[[f64; 2]], k: usize) -> Result<Vec<u32>, String> {
        let k = nonzero(k)?;
        let mut out = Vec::with_capacity(queries.len() * k.get());
        for q in queries {
            kiddo_k(&self.0, q, k, &mut out);
        }
        Ok(out)
    }
}

impl NearestIndex for KiddoParallel {
    fn one_by_one(&self, _: &[[f64; 2]], _: Option<usize>) -> Option<Vec<u32>> {
        None
    }
    fn nearest(&self, queries: &[[f64; 2]]) -> Result<Vec<u32>, String> {
        use rayon::prelude::*;
        Ok(queries
            .par_iter()
            .map(|q| self.0.nearest_one::<SquaredEuclidean>(q).item)
            .collect())
    }
    fn k_nearest_native(&self, queries: &[[f64; 2]], k: usize) -> Result<usize, String> {
        use rayon::prelude::*;
        let k = nonzero(k)?;
        let lists: Vec<_> = queries
            .par_iter()
            .map(|q| self.0.nearest_n::<SquaredEuclidean>(q, k))
            .collect();
        Ok(lists.len())
    }
    fn k_nearest(&self, queries: &[[f64; 2]], k: usize) -> Result<Vec<u32>, String> {
        use rayon::prelude::*;
        let k = nonzero(k)?;
        let lists: Vec<Vec<u32>> = queries
            .par_iter()
            .map(|q| {
                let mut out = Vec::with_capacity(k.get());
                kiddo_k(&self.0, q, k, &mut out);
                out
            })
            .collect();
        flatten(lists, k.get())
    }
}

/// The timings of one nearest-site column on one block (distribution and size).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NearestCell {
    /// Building the index.
    pub build: Option<Result<Sample, String>>,
    /// The batch `nearest` of every query.
    pub one: Option<Result<Sample, String>>,
    /// The batch `k_nearest` (k = [`K`]) of every query.
    pub k: Option<Result<Sample, String>>,
    /// One query at a time in the queries' (random) order, as a user's loop: [`SINGLE`]
    /// (None for the columns without single queries: the parallel batches).
    pub single: [Option<Result<Sample, String>>; 3],
    /// Queries whose batch answers' distances differ from the first column's (k = 1, then
    /// k = [`K`]).
    pub disagree: (usize, usize),
    /// Queries whose single answers' distances differ from the first column's batch
    /// answers, summed over [`SINGLE`].
    pub single_disagree: usize,
}

/// The k of the k-nearest measurement.
pub const K: usize = 10;

/// The single-query measurements: `nearest(q)` (None), then `k_nearest(q, 1)` and
/// `k_nearest(q, K)` (kiddo: `nearest_one`, `nearest_n(1)`, `nearest_n(K)`).
pub const SINGLE: [Option<usize>; 3] = [None, Some(1), Some(K)];

/// Squared distance from `q` to `site`, as a comparable f64.
fn d2(q: [f64; 2], site: [f64; 2]) -> f64 {
    let (dx, dy) = (q[0] - site[0], q[1] - site[1]);
    dx * dx + dy * dy
}

/// The number of queries where `got` and `want` (`per` answers per query) name sites at
/// different distances: equidistant sites may be named differently (kiddo breaks ties its own
/// way), so distances are compared, not indices.
///
/// ```
/// use tessera_bench::proximity::distance_mismatches;
/// let sites = [[0.0, 0.0], [2.0, 0.0], [5.0, 0.0]];
/// let q = [[1.0, 0.0]];
/// assert_eq!(distance_mismatches(&sites, &q, &[0], &[1], 1), 0); // a tie
/// assert_eq!(distance_mismatches(&sites, &q, &[0], &[2], 1), 1);
/// ```
pub fn distance_mismatches(
    sites: &[[f64; 2]],
    queries: &[[f64; 2]],
    want: &[u32],
    got: &[u32],
    per: usize,
) -> usize {
    if want.len() != got.len() {
        return queries.len();
    }
    queries
        .iter()
        .zip(want.chunks(per).zip(got.chunks(per)))
        .filter(|(q, (w, g))| {
            w.iter()
                .zip(g.iter())
                .any(|(&a, &b)| d2(**q, sites[a as usize]) != d2(**q, sites[b as usize]))
        })
        .count()
}

/// Builds and queries one column: build, the batches and the single queries timed apart;
/// the answers of the first runs are returned for the agreement check.
pub fn measure_nearest(
    policy: &Policy,
    col: &NearestColumn,
    sites: &[[f64; 2]],
    queries: &[[f64; 2]],
) -> (NearestCell, Option<Answers>) {
    let mut cell = NearestCell::default();
    let built = (col.build)(sites);
    let index = match built {
        Ok(i) => i,
        Err(e) => {
            cell.build = Some(Err(e));
            return (cell, None);
        }
    };
    cell.build = Some(timing::measure(policy, &mut || {
        (col.build)(sites).map(|_| sites.len())
    }));
    let batch = index
        .nearest(queries)
        .and_then(|one| Ok((one, index.k_nearest(queries, K)?)));
    let (one, k) = match batch {
        Ok(a) => a,
        Err(e) => {
            cell.one = Some(Err(e));
            return (cell, None);
        }
    };
    cell.one = Some(timing::measure(policy, &mut || {
        index.nearest(queries).map(|a| a.len())
    }));
    cell.k = Some(timing::measure(policy, &mut || {
        index.k_nearest(queries, K).map(|a| a.len() / K)
    }));
    let mut answers = Answers {
        one,
        k,
        single: Default::default(),
    };
    for (i, kk) in SINGLE.into_iter().enumerate() {
        let Some(first) = index.one_by_one(queries, kk) else {
            continue;
        };
        let per = kk.unwrap_or(1);
        cell.single[i] = Some(timing::measure(
            policy,
            &mut || match index.one_by_one(queries, kk) {
                Some(a) if a.len() == queries.len() * per => Ok(queries.len()),
                Some(a) => Err(format!(
                    "{} answers instead of {}",
                    a.len(),
                    queries.len() * per
                )),
                None => Err("no single queries".into()),
            },
        ));
        answers.single[i] = Some(first);
    }
    (cell, Some(answers))
}

/// The disagreements of `got` with the first column's `want` (batch k = 1 and k = [`K`];
/// single queries against the batch answers of the same k).
pub fn disagreements(
    sites: &[[f64; 2]],
    queries: &[[f64; 2]],
    want: &Answers,
    got: &Answers,
) -> ((usize, usize), usize) {
    let batch = (
        distance_mismatches(sites, queries, &want.one, &got.one, 1),
        distance_mismatches(sites, queries, &want.k, &got.k, K),
    );
    let single = SINGLE
        .iter()
        .zip(&got.single)
        .filter_map(|(kk, a)| {
            let a = a.as_ref()?;
            Some(match kk {
                Some(k) if *k == K => distance_mismatches(sites, queries, &want.k, a, K),
                _ => distance_mismatches(sites, queries, &want.one, a, 1),
            })
        })
        .sum();
    (batch, single)
}

/// The sites and queries of a block: `n` uniform sites and `n` uniform queries (another
/// seed); for the other distributions 2n points of one draw split in two, so that the
/// queries fall where the sites are (the same clusters).
pub fn nearest_block(dist: crate::Dist2, n: usize) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    use crate::{seed_for, Dist2};
    if dist == Dist2::Uniform {
        (
            dist.points(n, seed_for("uniform", n)),
            dist.points(n, seed_for("nearest-queries", n)),
        )
    } else {
        let mut sites = dist.points(2 * n, seed_for(dist.name(), n));
        let queries = sites.split_off(n);
        (sites, queries)
    }
}

/// Runs every nearest-site column on every block (distribution, n), each column's answers
/// checked against the first column's; `log` gets one line per column and block.
pub fn run_nearest(
    policy: &Policy,
    blocks: &[(crate::Dist2, usize)],
    mut log: impl FnMut(&str),
) -> NearestSuite {
    let columns = nearest_columns();
    let mut suite = NearestSuite {
        blocks: blocks.iter().map(|&(d, n)| (d.name(), n)).collect(),
        rows: columns.iter().map(|c| (c.id, c.name, Vec::new())).collect(),
    };
    for &(dist, n) in blocks {
        let (sites, queries) = nearest_block(dist, n);
        let mut reference: Option<Answers> = None;
        for (r, col) in columns.iter().enumerate() {
            let (mut cell, answers) = measure_nearest(policy, col, &sites, &queries);
            if let (Some(want), Some(got)) = (&reference, &answers) {
                (cell.disagree, cell.single_disagree) = disagreements(&sites, &queries, want, got);
            }
            let show = |s: &Option<Result<Sample, String>>| match s {
                Some(Ok(s)) => format!("{} ms", crate::markdown::ms(s.median)),
                Some(Err(e)) => format!("error: {e}"),
                None => "-".into(),
            };
            log(&format!(
                "nearest {} n={n:<9} {:<60} build {}, batch k=1 {}, k={K} {}, one by one {} / {} / {}, differ {}/{}/{}",
                dist.name(),
                col.name,
                show(&cell.build),
                show(&cell.one),
                show(&cell.k),
                show(&cell.single[0]),
                show(&cell.single[1]),
                show(&cell.single[2]),
                cell.disagree.0,
                cell.disagree.1,
                cell.single_disagree
            ));
            if reference.is_none() {
                reference = answers;
            }
            suite.rows[r].2.push(cell);
        }
    }
    suite
}

/// One EMST table: every column on every size of one distribution.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EmstSuite {
    /// The distribution's name.
    pub dist: &'static str,
    /// Point counts, one per table column.
    pub sizes: Vec<usize>,
    /// `(id, name, one cell per size)`, in [`emst_columns`] order.
    pub rows: Vec<Line<Result<EmstCell, String>>>,
}

impl EmstSuite {
    /// The median time of column `id` at `n`.
    pub fn median(&self, id: &str, n: usize) -> Option<std::time::Duration> {
        let col = self.sizes.iter().position(|&m| m == n)?;
        let row = self.rows.iter().find(|r| r.0 == id)?;
        row.2.get(col)?.as_ref().ok().map(|c| c.sample.median)
    }
}

/// The nearest-site tables: every column on every block (as many queries as sites).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NearestSuite {
    /// The distribution and site count (= query count) of each block of rows.
    pub blocks: Vec<(&'static str, usize)>,
    /// `(id, name, one cell per block)`, in [`nearest_columns`] order.
    pub rows: Vec<Line<NearestCell>>,
}

impl NearestSuite {
    /// The cell of column `id` on the block `dist` at `n`.
    pub fn cell(&self, id: &str, dist: &str, n: usize) -> Option<&NearestCell> {
        let col = self.blocks.iter().position(|&b| b == (dist, n))?;
        self.rows.iter().find(|r| r.0 == id)?.2.get(col)
    }

    /// Whether the block `dist` at `n` was measured.
    pub fn has(&self, dist: &str, n: usize) -> bool {
        self.blocks.contains(&(dist, n))
    }

    /// The median batch k-nearest time of column `id` on uniform points at `n`.
    pub fn k_median(&self, id: &str, n: usize) -> Option<std::time::Duration> {
        median_of(&self.cell(id, "uniform", n)?.k)
    }

    /// The median single-query time of column `id` on uniform points at `n`, measurement
    /// `which` of [`SINGLE`].
    pub fn single_median(&self, id: &str, n: usize, which: usize) -> Option<std::time::Duration> {
        median_of(self.cell(id, "uniform", n)?.single.get(which)?)
    }
}

fn median_of(s: &Option<Result<Sample, String>>) -> Option<std::time::Duration> {
    match s.as_ref()? {
        Ok(s) => Some(s.median),
        Err(_) => None,
    }
}

fn cell_ms(s: &Option<Result<Sample, String>>) -> String {
    match s {
        Some(Ok(s)) => crate::markdown::ms(s.median),
        Some(Err(e)) => format!("error: {}", e.replace('|', "/")),
        None => "—".into(),
    }
}

/// Renders the EMST tables under `## Euclidean minimum spanning tree`.
pub fn render_emst(out: &mut String, info: &crate::markdown::RunInfo, suites: &[EmstSuite]) {
    use std::fmt::Write as _;
    if suites.is_empty() {
        return;
    }
    let _ = writeln!(out, "## Euclidean minimum spanning tree\n");
    let _ = writeln!(
        out,
        "`tessera::emst` (Delaunay, exact length order, union–find) against each Delaunay peer \
         followed by Kruskal **written in the bench crate** (`proximity::kruskal`: f64 length \
         sort, union–find) — neither peer has an EMST. Cells: median ms, ratio to tessera. \
         *check*: every column's total length equals tessera's to a relative 1e-9 and it has \
         n − 1 edges.\n"
    );
    for suite in suites {
        let _ = writeln!(
            out,
            "### EMST — {} (median ms, ratio to tessera)\n",
            suite.dist
        );
        let _ = writeln!(
            out,
            "`{}`\n",
            crate::markdown::reproduce(info, &format!("--only emst --dist {}", suite.dist))
        );
        let mut header = String::from("| implementation |");
        let mut rule = String::from("|---|");
        for &n in &suite.sizes {
            let _ = write!(header, " n = {} |", crate::markdown::size_label(n));
            rule.push_str("---:|");
        }
        let _ = writeln!(out, "{header} check |\n{rule}---|");
        let base = suite.rows.first();
        for (_, name, cells) in &suite.rows {
            let mut line = format!("| {name} |");
            let mut bad = Vec::new();
            for (c, cell) in cells.iter().enumerate() {
                let reference = base.and_then(|b| b.2.get(c)).and_then(|r| r.as_ref().ok());
                match cell {
                    Ok(cell) => {
                        let ratio = reference
                            .map(|r| {
                                cell.sample.median.as_secs_f64()
                                    / r.sample.median.as_secs_f64().max(1e-12)
                            })
                            .map_or(String::new(), |r| format!(" ×{r:.2}"));
                        let _ = write!(
                            line,
                            " {}{ratio} |",
                            crate::markdown::ms(cell.sample.median)
                        );
                        let n = suite.sizes[c];
                        let agrees =
                            reference.is_some_and(|r| same_length(r.tree.length, cell.tree.length));
                        if cell.tree.edges + 1 != n || !agrees {
                            bad.push(format!(
                                "n = {}: {} edges, length {:.12e}",
                                crate::markdown::size_label(n),
                                cell.tree.edges,
                                cell.tree.length
                            ));
                        }
                    }
                    Err(e) => {
                        let _ = write!(line, " error: {} |", e.replace('|', "/"));
                    }
                }
            }
            let check = if bad.is_empty() {
                "ok".to_string()
            } else {
                bad.join("; ")
            };
            let _ = writeln!(out, "{line} {check} |");
        }
        out.push('\n');
    }
}

/// Renders the nearest-site tables under `## Nearest sites`.
pub fn render_nearest(out: &mut String, info: &crate::markdown::RunInfo, suite: &NearestSuite) {
    use std::fmt::Write as _;
    if suite.blocks.is_empty() {
        return;
    }
    let _ = writeln!(out, "## Nearest sites\n");
    let _ = writeln!(
        out,
        "`voronoi::Sites` (Delaunay graph walks from a start table along a Hilbert curve, \
         exact distance order, ties to the smaller index) against kiddo's \
         `ImmutableKdTree<f64, u32, 2, 32>` (`nearest_one`, `nearest_n` with \
         `SquaredEuclidean`). n sites and n queries: uniform ones of another seed; for the \
         other distributions one draw of 2n points split in two, so the queries fall in the \
         sites' clusters. Build and queries timed apart (median ms). *differ*: queries whose \
         answers lie at another distance than tessera's (kiddo names equidistant sites its own \
         way, so distances are compared, not indices).\n"
    );
    let _ = writeln!(
        out,
        "`{}`\n",
        crate::markdown::reproduce(info, "--only nearest")
    );
    let _ = writeln!(
        out,
        "### One query at a time (queries in random order, one thread)\n\n\
         A user's loop over the queries in their given (random) order, one call each: \
         tessera's `nearest(q)`, `k_nearest(q, 1)`, `k_nearest(q, {K})` (each answer a new \
         `Vec<u32>`, appended to one list), kiddo's `nearest_one`, `nearest_n(q, 1)`, \
         `nearest_n(q, {K})` (each a new `Vec<NearestNeighbour>`, its items appended). The \
         build beside them: `Sites::new` (Delaunay triangulation, adjacency, start table) \
         against `ImmutableKdTree::new_from_slice`. *differ* sums the three calls, against \
         tessera's batch answers.\n"
    );
    let _ = writeln!(
        out,
        "| implementation | points | n | build | nearest | k = 1 | k = {K} | differ |\n|---|---|---:|---:|---:|---:|---:|---|"
    );
    for (c, &(dist, n)) in suite.blocks.iter().enumerate() {
        for (_, name, cells) in &suite.rows {
            let Some(cell) = cells.get(c) else { continue };
            if cell.single.iter().all(Option::is_none) {
                continue;
            }
            let _ = writeln!(
                out,
                "| {name} | {dist} | {} | {} | {} | {} | {} | {} |",
                crate::markdown::size_label(n),
                cell_ms(&cell.build),
                cell_ms(&cell.single[0]),
                cell_ms(&cell.single[1]),
                cell_ms(&cell.single[2]),
                cell.single_disagree
            );
        }
    }
    let _ = writeln!(
        out,
        "\n### Batches\n\n\
         Every query at once: tessera's `nearest_all` and `k_nearest_flat` (queries sorted \
         along a Hilbert curve, each walk starting at the previous answer; one thread) and \
         their `_parallel` twins on the global rayon pool (every core, with \
         `Sites::new_parallel`); kiddo's loop of `nearest_one` / `nearest_n` (one thread, as \
         above) and the same spread over every core with rayon. Every k = {K} batch ends in \
         the same product, one flat `Vec<u32>` of site indices (kiddo's results copied out \
         query by query; `--bin nearest` also times each library's own output type).\n"
    );
    let _ = writeln!(
        out,
        "| implementation | points | n | build | nearest (k = 1) | k = {K} | differ |\n|---|---|---:|---:|---:|---:|---|"
    );
    for (c, &(dist, n)) in suite.blocks.iter().enumerate() {
        for (_, name, cells) in &suite.rows {
            let Some(cell) = cells.get(c) else { continue };
            let _ = writeln!(
                out,
                "| {name} | {dist} | {} | {} | {} | {} | {} / {} |",
                crate::markdown::size_label(n),
                cell_ms(&cell.build),
                cell_ms(&cell.one),
                cell_ms(&cell.k),
                cell.disagree.0,
                cell.disagree.1
            );
        }
    }
    out.push('\n');
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Dist2;

    #[test]
    fn emst_columns_agree_on_awkward_sets() {
        let mut dup = Dist2::Uniform.points(500, 3);
        dup.extend_from_within(..100);
        for (what, points) in [
            ("grid", Dist2::Grid.points(2000, 1)),
            ("gaussian", Dist2::Gaussian.points(2000, 2)),
            ("duplicates", dup),
        ] {
            let trees: Vec<Emst> = emst_columns()
                .iter()
                .map(|c| (c.run)(&points).expect("valid points"))
                .collect();
            for t in &trees {
                assert_eq!(t.edges, points.len() - 1, "{what}");
                assert!(same_length(t.length, trees[0].length), "{what}: {trees:?}");
            }
        }
    }

    #[test]
    fn kruskal_takes_the_short_edges() {
        let points = [[0.0, 0.0], [1.0, 0.0], [3.0, 0.0]];
        let edges = vec![(9.0, 0, 2), (1.0, 0, 1), (4.0, 1, 2)];
        assert_eq!(
            kruskal(&points, edges),
            Emst {
                edges: 2,
                length: 3.0
            }
        );
    }

    #[test]
    fn nearest_columns_agree_distance_wise() {
        let sites = Dist2::Uniform.points(3000, 5);
        let queries = Dist2::Gaussian.points(500, 6);
        let policy = Policy {
            min_runs: 1,
            max_runs: 1,
            budget: std::time::Duration::ZERO,
        };
        let mut reference: Option<Answers> = None;
        for col in nearest_columns() {
            let (cell, answers) = measure_nearest(&policy, &col, &sites, &queries);
            assert!(matches!(cell.k, Some(Ok(_))), "{}: {cell:?}", col.name);
            let answers = answers.expect("answers");
            assert_eq!(answers.k.len(), queries.len() * K);
            // Single queries for the one-thread columns only.
            let single = !col.id.ends_with("parallel");
            assert_eq!(
                cell.single.iter().all(Option::is_some),
                single,
                "{}",
                col.id
            );
            if let Some(want) = &reference {
                assert_eq!(disagreements(&sites, &queries, want, &answers), ((0, 0), 0));
            } else {
                assert_eq!(
                    disagreements(&sites, &queries, &answers, &answers),
                    ((0, 0), 0)
                );
                reference = Some(answers);
            }
        }
    }

    #[test]
    fn nearest_suite_runs_every_block_and_renders_both_tables() {
        let policy = Policy {
            min_runs: 1,
            max_runs: 1,
            budget: std::time::Duration::ZERO,
        };
        let blocks = [(Dist2::Uniform, 500), (Dist2::Clustered, 400)];
        let suite = run_nearest(&policy, &blocks, |_| {});
        assert!(suite.has("clustered", 400) && !suite.has("gaussian", 400));
        assert!(suite.single_median("tessera-sites", 500, 2).is_some());
        assert!(suite
            .single_median("tessera-sites-parallel", 500, 2)
            .is_none());
        assert!(suite.k_median("kiddo", 500).is_some());
        let c = suite.cell("kiddo", "clustered", 400).expect("a cell");
        assert_eq!((c.disagree, c.single_disagree), ((0, 0), 0));
        let mut out = String::new();
        render_nearest(&mut out, &crate::markdown::RunInfo::default(), &suite);
        assert!(out.contains("### One query at a time"), "{out}");
        assert!(
            out.contains("| kiddo ImmutableKdTree (1 thread) | clustered |"),
            "{out}"
        );
        assert!(out.contains("### Batches"), "{out}");
    }
}
