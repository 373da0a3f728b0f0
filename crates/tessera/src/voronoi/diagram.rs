//! The Voronoi diagram as the dual of the exact Delaunay triangulation: [`Voronoi`].

use super::clip::{self, Cells, Region};
use crate::order::cmp_xy;
use crate::predicates::{circumcentre_with_error, incircle, CircleSide};
use crate::triangulation::NONE;
use crate::union_find::UnionFind;
use crate::{Error, Point2, Triangulation};

/// The Voronoi diagram of a set of sites, taken from their exact Delaunay triangulation.
///
/// Its vertices are the circumcentres of the Delaunay triangles, one per group of cocircular
/// triangles (adjacent triangles whose circumcircles coincide exactly, decided by
/// [`incircle`]), so cocircular sites give one vertex and no zero-length edge. Vertex
/// coordinates are rounded constructions; everything combinatorial (which sites are
/// neighbours, which vertices coincide, what a clip region cuts) is exact.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::voronoi::{Region, Voronoi};
/// // Four cocircular sites: one Voronoi vertex at the centre, four rays.
/// let sites = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
/// let v = Voronoi::new(&sites)?;
/// assert_eq!(v.vertices(), &[[1.0, 1.0]]);
/// assert_eq!(v.edges().len(), 4);
/// // Clipped to a box, the cells are the four quadrants.
/// let cells = v.cells(&Region::rect([0.0, 0.0], [2.0, 2.0])?);
/// assert_eq!(cells.cell(0).area(), 1.0);
/// // Counter-clockwise from the lowest vertex.
/// assert_eq!(cells.cell(2).polygon(), Some(vec![[1.0, 1.0], [2.0, 1.0], [2.0, 2.0], [1.0, 2.0]]));
/// # Ok(())
/// # }
/// ```
#[derive(Clone, Debug)]
pub struct Voronoi {
    pub(super) points: Vec<Point2>,
    pub(super) tri: Triangulation,
    /// Voronoi vertex (cocircular group) of each Delaunay triangle; empty when every group
    /// is a single triangle (vertex i is triangle i).
    pub(super) vertex_of: Vec<u32>,
    /// A Delaunay triangle of each Voronoi vertex (its circumcentre is the vertex); empty as
    /// `vertex_of`.
    triangle_of: Vec<u32>,
    /// Some group was formed by rounding (distinct circumcentres rounding to one point).
    pub(super) rounded: bool,
    pub(super) vertices: Vec<Point2>,
    /// Every exact circumcentre of a vertex's group lies within this of it (per coordinate).
    pub(super) vertex_error: Vec<f64>,
    /// For collinear sites (no triangles): the sites in order along the line.
    pub(super) line_order: Vec<u32>,
}

/// A Voronoi edge: the points equidistant from two neighbouring sites and farther from all
/// others.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edge {
    /// The two sites it separates (`sites[0] < sites[1]`).
    pub sites: [u32; 2],
    /// Where it runs.
    pub kind: EdgeKind,
}

/// The shape of a Voronoi [`Edge`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EdgeKind {
    /// A segment between two Voronoi vertices (indices into [`Voronoi::vertices`]).
    Segment([u32; 2]),
    /// A ray from a Voronoi vertex, in `direction` (not normalised): dual to a hull edge.
    Ray {
        /// The vertex it starts at.
        from: u32,
        /// Its direction, pointing away from the sites.
        direction: Point2,
    },
    /// A whole line through `point` along `direction`: the bisector of two consecutive
    /// collinear sites.
    Line {
        /// A point on it (the midpoint of the two sites).
        point: Point2,
        /// Its direction.
        direction: Point2,
    },
}

impl Voronoi {
    /// The Voronoi diagram of `sites`: triangulates them (O(n log n)), then O(n). On one
    /// thread; [`new_parallel`](Self::new_parallel) gives the same diagram on a pool.
    ///
    /// # Errors
    /// Fewer than 2 distinct sites; a NaN or infinite coordinate; too many sites.
    pub fn new(sites: &[Point2]) -> Result<Voronoi, Error> {
        Voronoi::new_on(sites, Threads::One)
    }

    /// [`new`](Self::new) on the threads of the current rayon pool (every core by default;
    /// `ThreadPool::install` chooses): the circumcentres and their grouping in pieces at once.
    /// The same diagram, vertex for vertex, for every thread count. (The triangulation itself
    /// is the sequential one, whose insertion order the vertex numbering follows.)
    ///
    /// # Errors
    /// As [`new`](Self::new).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// use tessera::voronoi::Voronoi;
    /// let sites: Vec<[f64; 2]> = (0..5000).map(|i| [f64::from(i % 71), f64::from(i / 71) + 0.5 * f64::from(i % 3)]).collect();
    /// let (a, b) = (Voronoi::new(&sites)?, Voronoi::new_parallel(&sites)?);
    /// assert_eq!(a.vertices(), b.vertices());
    /// # Ok(())
    /// # }
    /// ```
    #[cfg(feature = "parallel")]
    pub fn new_parallel(sites: &[Point2]) -> Result<Voronoi, Error> {
        Voronoi::new_on(sites, Threads::Pool)
    }

    fn new_on(sites: &[Point2], threads: Threads) -> Result<Voronoi, Error> {
        use crate::delaunay::local::{triangulate_local, Built};
        match triangulate_local(sites)? {
            Built::Local(local) => {
                // The circumcentres from the coordinates in insertion order, which follow the
                // triangles through space; the triangle order survives the renaming.
                let centres = centres(&local.pts, &local.tri, &local.twin, threads);
                let tri = local.into_triangulation(sites.len());
                Voronoi::assemble(sites, tri, centres)
            }
            Built::Collinear(tri) => Voronoi::from_triangulation(sites, tri),
        }
    }

    /// The diagram of an existing Delaunay triangulation of `sites` (as returned by
    /// [`crate::delaunay::triangulate`]). O(n).
    ///
    /// # Errors
    /// Fewer than 2 distinct sites.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts = [[0.0, 0.0], [4.0, 0.0], [0.0, 4.0]];
    /// let tri = tessera::delaunay::triangulate(&pts)?;
    /// let v = tessera::voronoi::Voronoi::from_triangulation(&pts, tri)?;
    /// assert_eq!(v.vertices(), &[[2.0, 2.0]]);
    /// # Ok(())
    /// # }
    /// ```
    pub fn from_triangulation(sites: &[Point2], tri: Triangulation) -> Result<Voronoi, Error> {
        let centres = centres(sites, tri.triangles(), tri.halfedges(), Threads::One);
        Voronoi::assemble(sites, tri, centres)
    }

    /// The diagram from the triangulation and its triangles' circumcentres.
    fn assemble(sites: &[Point2], tri: Triangulation, centres: Centres) -> Result<Voronoi, Error> {
        let distinct = sites.len() - tri.duplicates().len();
        if distinct < 2 {
            return Err(Error::TooFewPoints {
                needed: 2,
                found: distinct,
            });
        }
        let t = tri.triangles();
        let he = tri.halfedges();
        // Group exactly cocircular neighbours: their circumcentres are one point. Neighbours
        // whose rounded circumcentres coincide are grouped too, so no edge has zero length.
        let nt = t.len();
        let Centres {
            centre,
            error,
            close,
        } = centres;
        // Union–find over triangles, built only when some group has two or more.
        let mut groups: Option<UnionFind> = None;
        let mut rounded = false;
        for e in close {
            let twin = he[e as usize];
            let (t1, t2) = (e as usize / 3, twin as usize / 3);
            let (p, q) = (centre[t1], centre[t2]);
            let [a, b, c] = t[t1].map(|i| sites[i as usize]);
            let d = sites[t[t2][(twin as usize % 3 + 2) % 3] as usize];
            let cocircular = incircle(a, b, c, d) == CircleSide::On;
            if cocircular || p == q {
                rounded |= !cocircular;
                groups
                    .get_or_insert_with(|| UnionFind::new(nt))
                    .union(t1 as u32, t2 as u32);
            }
        }
        let (vertex_of, triangle_of, vertices, vertex_error) = if let Some(mut groups) = groups {
            let mut vertex_of = vec![NONE; nt];
            let mut triangle_of = Vec::new();
            let mut vertices = Vec::new();
            let mut vertex_error: Vec<f64> = Vec::new();
            // Each group is represented by its smallest triangle (vertices numbered in the
            // order of their smallest triangles, centred on its rounded centre).
            let smallest = groups.smallest_members();
            for i in 0..nt {
                let root = smallest[i] as usize;
                if vertex_of[root] == NONE {
                    vertex_of[root] = vertices.len() as u32;
                    triangle_of.push(root as u32);
                    vertices.push(centre[root]);
                    vertex_error.push(0.0);
                }
                let v = vertex_of[root];
                vertex_of[i] = v;
                // Every exact centre of the group lies within this of the vertex.
                let gap = (centre[i][0] - centre[root][0])
                    .abs()
                    .max((centre[i][1] - centre[root][1]).abs());
                let e = &mut vertex_error[v as usize];
                *e = e.max(error[i] + gap);
            }
            (vertex_of, triangle_of, vertices, vertex_error)
        } else {
            // One vertex per triangle, numbered alike: no maps needed.
            (Vec::new(), Vec::new(), centre, error)
        };
        let line_order = if t.is_empty() {
            tri.hull().to_vec()
        } else {
            Vec::new()
        };
        let line_order = if line_order.len() > 1 {
            // The collinear hull is [lowest, ..., highest, ..., back]: keep one pass.
            collinear_order(sites, &tri)
        } else {
            line_order
        };
        Ok(Voronoi {
            points: sites.to_vec(),
            tri,
            vertex_of,
            triangle_of,
            vertices,
            vertex_error,
            rounded,
            line_order,
        })
    }

    /// The sites, as given.
    pub fn sites(&self) -> &[Point2] {
        &self.points
    }

    /// The Delaunay triangulation the diagram is the dual of.
    pub fn triangulation(&self) -> &Triangulation {
        &self.tri
    }

    /// The Voronoi vertices (rounded circumcentres, within a few ulps at every scale), one per
    /// group of cocircular Delaunay triangles. The centre of a nearly flat triangle can lie
    /// beyond the range of `f64`: its coordinates are then infinite or NaN, and no clipped
    /// cell uses it (a finite region never contains it).
    pub fn vertices(&self) -> &[Point2] {
        &self.vertices
    }

    /// The Voronoi vertex of Delaunay triangle `t` (index into [`vertices`](Self::vertices)).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let v = tessera::voronoi::Voronoi::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])?;
    /// assert_eq!(v.vertex_of_triangle(0), v.vertex_of_triangle(1)); // cocircular
    /// # Ok(())
    /// # }
    /// ```
    #[inline]
    pub fn vertex_of_triangle(&self, t: u32) -> u32 {
        if self.vertex_of.is_empty() {
            t
        } else {
            self.vertex_of[t as usize]
        }
    }

    /// A Delaunay triangle whose circumcentre is Voronoi vertex `v`.
    #[inline]
    pub(super) fn triangle_of_vertex(&self, v: u32) -> u32 {
        if self.triangle_of.is_empty() {
            v
        } else {
            self.triangle_of[v as usize]
        }
    }

    /// The Voronoi edges: one per Delaunay edge whose two triangles have different
    /// circumcentres (segments), per hull edge (rays), or per pair of consecutive collinear
    /// sites (lines). O(n).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// use tessera::voronoi::{EdgeKind, Voronoi};
    /// let v = Voronoi::new(&[[0.0, 0.0], [2.0, 0.0]])?;
    /// assert_eq!(v.edges()[0].kind, EdgeKind::Line { point: [1.0, 0.0], direction: [0.0, 2.0] });
    /// # Ok(())
    /// # }
    /// ```
    pub fn edges(&self) -> Vec<Edge> {
        let t = self.tri.triangles();
        let he = self.tri.halfedges();
        let p = |i: u32| self.points[i as usize];
        let sorted = |a: u32, b: u32| if a < b { [a, b] } else { [b, a] };
        let mut out = Vec::new();
        for w in self.line_order.windows(2) {
            let (a, b) = (p(w[0]), p(w[1]));
            out.push(Edge {
                sites: sorted(w[0], w[1]),
                kind: EdgeKind::Line {
                    point: [a[0] * 0.5 + b[0] * 0.5, a[1] * 0.5 + b[1] * 0.5],
                    direction: [a[1] - b[1], b[0] - a[0]],
                },
            });
        }
        for e in 0..he.len() {
            let (a, b) = (t[e / 3][e % 3], t[e / 3][(e % 3 + 1) % 3]);
            let from = self.vertex_of_triangle((e / 3) as u32);
            if he[e] == NONE {
                let (pa, pb) = (p(a), p(b));
                out.push(Edge {
                    sites: sorted(a, b),
                    kind: EdgeKind::Ray {
                        from,
                        direction: [pb[1] - pa[1], pa[0] - pb[0]],
                    },
                });
            } else if e < he[e] as usize {
                let to = self.vertex_of_triangle(he[e] / 3);
                if from != to {
                    out.push(Edge {
                        sites: sorted(a, b),
                        kind: EdgeKind::Segment([from, to]),
                    });
                }
            }
        }
        out
    }

    /// The cells clipped to `region`: see [`Cells`]. O(n) for a convex region (plus the
    /// region's size times the number of cells it cuts). For a general polygon, O(n) for the
    /// cells certainly inside or outside it (decided on a grid of about n cells), plus work
    /// proportional to the pieces its triangles cut from the cells its boundary may cross.
    ///
    /// On one thread; [`cells_parallel`](Self::cells_parallel) gives the same cells on a pool.
    pub fn cells(&self, region: &Region) -> Cells {
        clip::cells(self, region, Threads::One).with_vertices(self.vertices.clone())
    }

    /// [`cells`](Self::cells) on the threads of the current rayon pool (every core by
    /// default; `ThreadPool::install` chooses): the cells kept whole are found in pieces of
    /// the triangle list at once. The same cells, vertex for vertex, for every thread count.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// use tessera::voronoi::{Region, Voronoi};
    /// let sites: Vec<[f64; 2]> = (0..5000).map(|i| [f64::from(i % 71), f64::from(i / 71)]).collect();
    /// let v = Voronoi::new(&sites)?;
    /// let region = Region::rect([-1.0, -1.0], [71.0, 71.0])?;
    /// let (one, all) = (v.cells(&region), v.cells_parallel(&region));
    /// assert_eq!(one.vertices(), all.vertices());
    /// assert_eq!(one.cell(4999).polygon(), all.cell(4999).polygon());
    /// # Ok(())
    /// # }
    /// ```
    #[cfg(feature = "parallel")]
    pub fn cells_parallel(&self, region: &Region) -> Cells {
        clip::cells(self, region, Threads::Pool).with_vertices(self.vertices.clone())
    }

    /// [`cells`](Self::cells), consuming the diagram: its vertex array becomes the cells'
    /// instead of being copied (16 bytes per triangle), for callers who need only the cells.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// use tessera::voronoi::{Region, Voronoi};
    /// let sites = [[1.0, 1.0], [3.0, 1.0], [2.0, 3.0]];
    /// let region = Region::rect([0.0, 0.0], [4.0, 4.0])?;
    /// let v = Voronoi::new(&sites)?;
    /// let copied = v.cells(&region);
    /// let moved = v.into_cells(&region);
    /// assert_eq!(moved.vertices(), copied.vertices());
    /// assert_eq!(moved.cell(2).polygon(), copied.cell(2).polygon());
    /// # Ok(())
    /// # }
    /// ```
    pub fn into_cells(self, region: &Region) -> Cells {
        let cells = clip::cells(&self, region, Threads::One);
        cells.with_vertices(self.vertices)
    }

    /// [`into_cells`](Self::into_cells) on the threads of the current rayon pool: see
    /// [`cells_parallel`](Self::cells_parallel).
    #[cfg(feature = "parallel")]
    pub fn into_cells_parallel(self, region: &Region) -> Cells {
        let cells = clip::cells(&self, region, Threads::Pool);
        cells.with_vertices(self.vertices)
    }

    /// [`cells`](Self::cells) with every cell of a polygon region clipped triangle by
    /// triangle (no cell kept whole): the oracle the tests compare the fast path with.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// use tessera::voronoi::{Region, Voronoi};
    /// let frame = Region::polygon(&[
    ///     vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]],
    ///     vec![[1.0, 1.0], [1.0, 2.0], [2.0, 2.0], [2.0, 1.0]],
    /// ])?;
    /// let v = Voronoi::new(&[[0.5, 0.5], [3.5, 3.5], [3.0, 0.5]])?;
    /// let (fast, slow) = (v.cells(&frame), v.cells_all_clipped(&frame));
    /// assert_eq!(fast.cell(1).area(), slow.cell(1).area());
    /// # Ok(())
    /// # }
    /// ```
    #[doc(hidden)]
    pub fn cells_all_clipped(&self, region: &Region) -> Cells {
        clip::cells_all_clipped(self, region).with_vertices(self.vertices.clone())
    }

    /// How many cells [`cells`](Self::cells) keeps whole inside a polygon region, leaves
    /// empty outside it, and clips (hull sites and dropped duplicates included); all zero for
    /// a convex region.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// use tessera::voronoi::{Region, Voronoi};
    /// let frame = Region::polygon(&[
    ///     vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]],
    ///     vec![[1.0, 1.0], [1.0, 2.0], [2.0, 2.0], [2.0, 1.0]],
    /// ])?;
    /// let v = Voronoi::new(&[[0.5, 0.5], [3.5, 3.5], [3.0, 0.5]])?;
    /// assert_eq!(v.polygon_sides(&frame).iter().sum::<usize>(), 3);
    /// # Ok(())
    /// # }
    /// ```
    #[doc(hidden)]
    pub fn polygon_sides(&self, region: &Region) -> [usize; 3] {
        clip::polygon_sides(self, region)
    }

    /// The neighbours `q` of site `s` in counter-clockwise order, each with the Delaunay
    /// half-edges `s → q` and `q → s` ([`NONE`] where there is none: beyond the hull, and for
    /// collinear sites). `from` is any half-edge leaving `s` ([`NONE`] when `s` is in no
    /// triangle).
    pub(super) fn star(&self, s: u32, from: u32, out: &mut Vec<Neighbour>) {
        out.clear();
        if !self.line_order.is_empty() {
            // The line order is lexicographic, so a binary search by coordinates finds `s`.
            let key = self.points[s as usize];
            let found = self.line_order.binary_search_by(|&v| {
                let p = self.points[v as usize];
                cmp_xy(p, key)
            });
            if let Some(i) = found.ok().filter(|&i| self.line_order[i] == s) {
                let alone = |q: u32| Neighbour {
                    site: q,
                    out: NONE,
                    back: NONE,
                };
                if i > 0 {
                    out.push(alone(self.line_order[i - 1]));
                }
                if i + 1 < self.line_order.len() {
                    out.push(alone(self.line_order[i + 1]));
                }
            }
            return;
        }
        if from == NONE {
            return;
        }
        let t = self.tri.triangles();
        let he = self.tri.halfedges();
        let next = |e: u32| if e % 3 == 2 { e - 2 } else { e + 1 };
        let prev = |e: u32| if e % 3 == 0 { e + 2 } else { e - 1 };
        // Turn clockwise to the outgoing hull edge, if there is one.
        let mut first = from;
        for _ in 0..he.len() {
            let twin = he[first as usize];
            if twin == NONE {
                break;
            }
            first = next(twin);
            if first == from {
                break;
            }
        }
        let mut e = first;
        let mut last = NONE;
        for _ in 0..he.len() {
            out.push(Neighbour {
                site: t[e as usize / 3][(e as usize % 3 + 1) % 3],
                out: e,
                back: he[e as usize],
            });
            last = e;
            let n = he[prev(e) as usize];
            if n == NONE || n == first {
                break;
            }
            e = n;
        }
        let incoming = prev(last);
        if he[incoming as usize] == NONE {
            out.push(Neighbour {
                site: t[incoming as usize / 3][incoming as usize % 3],
                out: NONE,
                back: incoming,
            });
        }
    }
}

/// A Delaunay neighbour `site` of a site `s`, with the half-edges `s → site` (`out`) and
/// `site → s` (`back`), [`NONE`] where missing.
#[derive(Clone, Copy, Debug)]
pub(super) struct Neighbour {
    pub(super) site: u32,
    pub(super) out: u32,
    pub(super) back: u32,
}

/// The collinear sites in order along their line (from the lowest), kept copies only.
fn collinear_order(sites: &[Point2], tri: &Triangulation) -> Vec<u32> {
    let hull = tri.hull();
    // The hull of collinear points walks the line there and back; the far end is the point
    // farthest (in the lexicographic order) from the first.
    let mut order: Vec<u32> = hull.to_vec();
    order.sort_unstable_by(|&a, &b| {
        let (p, q) = (sites[a as usize], sites[b as usize]);
        cmp_xy(p, q)
    });
    order.dedup();
    order
}

/// Every triangle's circumcentre with its error bound, and the interior half-edges whose two
/// triangles' centres are within their error bounds of each other (the candidates for one
/// Voronoi vertex: exactly equal centres always are).
struct Centres {
    centre: Vec<Point2>,
    error: Vec<f64>,
    close: Vec<u32>,
}

/// Where work runs: on the calling thread, or on the current rayon pool (the `_parallel`
/// entry points; the results are the same).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Threads {
    One,
    #[cfg(feature = "parallel")]
    Pool,
}

/// [`Centres`] of the triangles `t` (with twins `he`) over `pts`: on one thread in one pass
/// (each edge checked from its later triangle, whose neighbour's centre is known by then), on
/// a pool in two (pieces written in place, then the checks).
fn centres(pts: &[Point2], t: &[[u32; 3]], he: &[u32], threads: Threads) -> Centres {
    let centre_of = |tr: &[u32; 3]| {
        circumcentre_with_error(
            pts[tr[0] as usize],
            pts[tr[1] as usize],
            pts[tr[2] as usize],
        )
    };
    let is_close = |centre: &[Point2], error: &[f64], t1: usize, t2: usize| {
        let (p, q) = (centre[t1], centre[t2]);
        (p[0] - q[0]).abs().max((p[1] - q[1]).abs()) <= error[t1] + error[t2]
    };
    let mut centre = vec![[0.0; 2]; t.len()];
    let mut error = vec![0.0; t.len()];
    let mut close = Vec::new();
    #[cfg(feature = "parallel")]
    if threads == Threads::Pool && rayon::current_num_threads() > 1 {
        use rayon::prelude::*;
        const PIECE: usize = 1 << 15;
        t.par_chunks(PIECE)
            .zip(centre.par_chunks_mut(PIECE))
            .zip(error.par_chunks_mut(PIECE))
            .for_each(|((tris, c), e)| {
                for ((tr, c), e) in tris.iter().zip(c.iter_mut()).zip(e.iter_mut()) {
                    (*c, *e) = centre_of(tr);
                }
            });
        let pieces: Vec<Vec<u32>> = he
            .par_chunks(3 * PIECE)
            .enumerate()
            .map(|(k, twins)| {
                let first = 3 * PIECE * k;
                (first..first + twins.len())
                    .filter(|&e| {
                        let f = he[e];
                        f != NONE
                            && (f as usize) < e
                            && is_close(&centre, &error, e / 3, f as usize / 3)
                    })
                    .map(|e| e as u32)
                    .collect()
            })
            .collect();
        close = pieces.concat();
        return Centres {
            centre,
            error,
            close,
        };
    }
    let _ = threads; // one thread from here on
    for (i, tr) in t.iter().enumerate() {
        (centre[i], error[i]) = centre_of(tr);
        for (e, &f) in (3 * i..).zip(&he[3 * i..3 * i + 3]) {
            if f != NONE && (f as usize) < 3 * i && is_close(&centre, &error, i, f as usize / 3) {
                close.push(e as u32);
            }
        }
    }
    Centres {
        centre,
        error,
        close,
    }
}
