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
}

/// Builds a [`NearestIndex`] of the sites, or says why not.
pub type Build = fn(&[[f64; 2]]) -> Result<Box<dyn NearestIndex>, String>;

/// The answers of one column: nearest site, then the k nearest flattened.
pub type Answers = (Vec<u32>, Vec<u32>);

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
            name: "tessera Sites (1 thread)",
            build: |s| {
                Ok(Box::new(TesseraSites(
                    Sites::new(s).map_err(|e| e.to_string())?,
                )))
            },
        },
        NearestColumn {
            id: "tessera-sites-parallel",
            name: "tessera Sites (parallel feature, every core)",
            build: |s| {
                let tri = tessera::delaunay::triangulate_parallel(s).map_err(|e| e.to_string())?;
                Ok(Box::new(TesseraParallel(Sites::from_triangulation(
                    s, &tri,
                ))))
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

/// Runs `f` in a one-thread rayon pool: tessera's batches built with the `parallel` feature
/// then run sequentially.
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
        Err(format!("{} neighbours instead of {}", flat.len(), queries * k))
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
        one_thread(|| self.0.nearest_all(queries))?.map_err(|e| e.to_string())
    }
    fn k_nearest_native(&self, queries: &[[f64; 2]], k: usize) -> Result<usize, String> {
        let lists = one_thread(|| self.0.k_nearest_all(queries, k))?;
        lists.map(|l| l.len()).map_err(|e| e.to_string())
    }
    fn k_nearest(&self, queries: &[[f64; 2]], k: usize) -> Result<Vec<u32>, String> {
        let flat = one_thread(|| self.0.k_nearest_flat(queries, k))?;
        full(flat.map_err(|e| e.to_string())?, queries.len(), k)
    }
}

impl NearestIndex for TesseraParallel {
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

/// The timings of one nearest-site column at one size.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NearestCell {
    /// Building the index.
    pub build: Option<Result<Sample, String>>,
    /// `nearest` of every query.
    pub one: Option<Result<Sample, String>>,
    /// `k_nearest` (k = [`K`]) of every query.
    pub k: Option<Result<Sample, String>>,
    /// Queries whose answers' distances differ from the first column's (k = 1, then k).
    pub disagree: (usize, usize),
}

/// The k of the k-nearest measurement.
pub const K: usize = 10;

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

/// Builds and queries one column: build, `nearest` and `k_nearest` timed apart; the answers
/// of the first run are returned for the agreement check.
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
    let answers = index
        .nearest(queries)
        .and_then(|one| Ok((one, index.k_nearest(queries, K)?)));
    let answers = match answers {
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
    (cell, Some(answers))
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

/// The nearest-site table: every column at every size (as many queries as sites).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NearestSuite {
    /// Site counts (= query counts), one block of columns each.
    pub sizes: Vec<usize>,
    /// `(id, name, one cell per size)`, in [`nearest_columns`] order.
    pub rows: Vec<Line<NearestCell>>,
}

impl NearestSuite {
    /// The median k-nearest query time of column `id` at `n`.
    pub fn k_median(&self, id: &str, n: usize) -> Option<std::time::Duration> {
        let col = self.sizes.iter().position(|&m| m == n)?;
        let row = self.rows.iter().find(|r| r.0 == id)?;
        match row.2.get(col)?.k.as_ref()? {
            Ok(s) => Some(s.median),
            Err(_) => None,
        }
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

/// Renders the nearest-site table under `## Nearest sites`.
pub fn render_nearest(out: &mut String, info: &crate::markdown::RunInfo, suite: &NearestSuite) {
    use std::fmt::Write as _;
    if suite.sizes.is_empty() {
        return;
    }
    let _ = writeln!(out, "## Nearest sites\n");
    let _ = writeln!(
        out,
        "`voronoi::Sites` (Delaunay graph walks, exact distance order, ties to the smaller \
         index) against kiddo's `ImmutableKdTree<f64, u32, 2, 32>` (`nearest_one`, \
         `nearest_n` with `SquaredEuclidean`). n uniform sites and n uniform queries (another \
         seed); build and query batches timed apart (median ms); every k = {K} batch ends in \
         the same product, one flat `Vec<u32>` of site indices (tessera's `k_nearest_flat`, \
         kiddo's results copied out query by query; `--bin nearest` also times \
         each library's own output type). tessera's one-thread column \
         runs its batches in a one-thread rayon pool. *differ*: queries whose answers lie at \
         another distance than tessera's (k = 1 / k = {K}; kiddo names equidistant sites its \
         own way, so distances are compared, not indices).\n"
    );
    let _ = writeln!(
        out,
        "`{}`\n",
        crate::markdown::reproduce(info, "--only nearest")
    );
    let _ = writeln!(
        out,
        "| implementation | n | build | nearest (k = 1) | k = {K} | differ |\n|---|---:|---:|---:|---:|---|"
    );
    for (c, &n) in suite.sizes.iter().enumerate() {
        for (_, name, cells) in &suite.rows {
            let Some(cell) = cells.get(c) else { continue };
            let _ = writeln!(
                out,
                "| {name} | {} | {} | {} | {} | {} / {} |",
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
            assert_eq!(answers.1.len(), queries.len() * K);
            if let Some(want) = &reference {
                assert_eq!(
                    distance_mismatches(&sites, &queries, &want.0, &answers.0, 1),
                    0
                );
                assert_eq!(
                    distance_mismatches(&sites, &queries, &want.1, &answers.1, K),
                    0
                );
            } else {
                reference = Some(answers);
            }
        }
    }
}
