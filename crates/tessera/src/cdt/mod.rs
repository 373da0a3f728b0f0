//! Constrained Delaunay triangulations of planar straight-line graphs: [`triangulate`] and
//! [`Cdt`].
//!
//! A constrained Delaunay triangulation (CDT) of points and segments is a triangulation of the
//! points' convex hull in which every segment is a union of edges, and every other edge is
//! locally Delaunay: the far corner across it is not strictly inside the circle of the
//! triangle on either side. (Equivalently, no triangle's circle strictly contains a vertex
//! that its interior can see past the segments.)
//!
//! ## Algorithm
//!
//! 1. The Delaunay triangulation of the points ([`crate::delaunay::triangulate`]); exact
//!    duplicates are merged into the first copy and segments follow them.
//! 2. Each segment is inserted from one end: an edge along it is labelled; a vertex exactly on
//!    it splits it there; otherwise the triangles it crosses are replaced by the CDTs of the two
//!    pseudo-polygons on its sides (Anglada 1997; linear in the cavity for well-shaped input).
//! 3. A segment that crosses a constrained edge in the interiors of both is split there: the
//!    crossing is a constructed point, rounded to the nearest floats (clamped into both
//!    segments' boxes), inserted as a **Steiner vertex**. Both segments' pieces are then
//!    inserted again through that vertex with the same exact machinery, so the rounding can
//!    create no crossing and no inverted triangle: a piece that passes a vertex or crosses
//!    another segment because of the rounding is split there too.
//! 4. Overlapping and duplicate segments share edges; each edge remembers every input segment
//!    it lies on. A segment whose ends coincide is dropped with a [`Warning`].
//!
//! Every decision is an exact [`crate::predicates`] sign. Points, segments and Steiner points
//! can be added later ([`Cdt::insert_point`], [`Cdt::insert_segment`]) and points removed
//! ([`Cdt::remove_point`]) without a rebuild; [`crate::validate::validate_cdt`] checks the
//! result exactly.

mod mesh;
pub mod refine;
mod remove;
mod segments;

use crate::hash::FastMap;
use crate::predicates::{orient2d, Orientation};
use crate::triangulation::{next, Triangulation, NONE};
use crate::{Error, Point2};
use mesh::{Location, Mesh, INF};
use std::sync::OnceLock;

pub(crate) use mesh::DEAD;

/// The high bit marks a label that names a list of segments (overlapping input segments).
const MERGED: u32 = 1 << 31;

/// A vertex that is not an input point.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Steiner {
    /// Its index in [`Cdt::points`].
    pub vertex: u32,
    /// The input segments it splits (two or more where segments cross), by index.
    pub segments: Vec<u32>,
}

/// Something in the input that was accepted but changed.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Warning {
    /// The segment's two ends are the same point (or exact copies): it was dropped.
    ZeroLengthSegment {
        /// The segment's index.
        segment: u32,
    },
    /// Segments so nearly parallel that their rounded crossing points kept crossing again: a
    /// piece of the first (between two of its vertices) was left out, and the segments are
    /// listed in [`Cdt::cut_segments`].
    Unresolved {
        /// The segments involved (the first one lost the piece).
        segments: Vec<u32>,
    },
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Warning::ZeroLengthSegment { segment } => {
                write!(f, "segment {segment} has zero length and was dropped")
            }
            Warning::Unresolved { segments } => write!(
                f,
                "segments {segments:?} cross at too shallow an angle to split exactly; a piece of segment {} was left out",
                segments.first().copied().unwrap_or(0)
            ),
        }
    }
}

/// The triangles in compact order, built from the mesh on demand.
#[derive(Debug, Default)]
struct View {
    triangles: Vec<[u32; 3]>,
    halfedges: Vec<u32>,
    /// Per half-edge: the label, or [`NONE`].
    labels: Vec<u32>,
}

/// A constrained Delaunay triangulation (see the [module docs](self)).
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// // A square with a diagonal 1-3 that Delaunay would not choose, and a segment 0-2 across it.
/// let pts = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]];
/// let cdt = tessera::cdt::triangulate(&pts, &[[1, 3]])?;
/// assert_eq!(cdt.triangles().len(), 2);
/// assert_eq!(cdt.constrained_edges(), vec![[1, 3]]);
/// // Two crossing segments: split at a Steiner vertex in the middle.
/// let cdt = tessera::cdt::triangulate(&pts, &[[0, 2], [1, 3]])?;
/// assert_eq!(cdt.points().len(), 5);
/// assert_eq!(cdt.points()[4], [1.0, 0.5]);
/// assert_eq!(cdt.steiner()[0].segments, vec![0, 1]);
/// assert_eq!(cdt.constrained_edges().len(), 4);
/// tessera::validate::validate_cdt(&cdt).unwrap();
/// # Ok(())
/// # }
/// ```
#[derive(Debug)]
pub struct Cdt {
    /// The editable mesh: `None` while the points are all on one line, and while a CDT without
    /// segments has not been edited (its triangles are then the view's, built once).
    mesh: Option<Mesh>,
    /// The points when there is no mesh, in input order.
    flat: Vec<Point2>,
    /// The hull while there is no mesh but triangles.
    lazy_hull: Vec<u32>,
    /// How many points were given (input vertices: refinement centres its shells on them).
    input_points: usize,
    /// The attributes of the regions of the last refinement.
    region_attributes: Vec<f64>,
    /// Every segment as given (indices into the points), including dropped ones.
    segments: Vec<[u32; 2]>,
    merged: Vec<Vec<u32>>,
    merge_cache: FastMap<(u32, u32), u32>,
    steiner: Vec<Steiner>,
    duplicates: Vec<[u32; 2]>,
    /// Per point: the kept copy of its exact duplicates (itself when it is a vertex).
    rep: Vec<u32>,
    removed: Vec<u32>,
    /// Existing vertices that a crossing rounded onto (segments bend through them).
    snapped: Vec<u32>,
    /// Each Steiner vertex's position in `steiner`.
    steiner_at: FastMap<u32, u32>,
    /// Segments that lost pieces with a removed endpoint or vertex on them.
    cut: Vec<u32>,
    warnings: Vec<Warning>,
    view: OnceLock<View>,
}

/// The constrained Delaunay triangulation of `points` and the `segments` between them (pairs
/// of indices into `points`).
///
/// The result's [`Cdt::points`] are the input points in order, then the Steiner points where
/// segments cross. A segment through an input point is split there; overlapping segments
/// share edges. With all points on one line there are no triangles, and the constrained edges
/// are the segments' pieces between consecutive points.
///
/// Expected time O(n log n) for the Delaunay triangulation plus, per segment, the size of the
/// region it crosses (O(1) for a segment that is already an edge).
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinite coordinate, [`Error::TooFewPoints`] for no
/// points, [`Error::InvalidSegment`] for a segment naming a missing point,
/// [`Error::TooManyPoints`] when the Steiner points outgrow `u32` indices, and
/// [`Error::Degenerate`] if crossings keep splitting each other far beyond the number of
/// segment pairs (not expected).
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// let pts = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0], [2.0, 0.0]];
/// // The segment 0-1 passes through point 4: two constrained edges.
/// let cdt = tessera::cdt::triangulate(&pts, &[[0, 1]])?;
/// assert_eq!(cdt.constrained_edges(), vec![[0, 4], [1, 4]]);
/// # Ok(())
/// # }
/// ```
pub fn triangulate(points: &[Point2], segments: &[[u32; 2]]) -> Result<Cdt, Error> {
    crate::input::check_points(points)?;
    if points.is_empty() {
        return Err(Error::TooFewPoints {
            needed: 1,
            found: 0,
        });
    }
    check_segments(segments, points.len())?;
    let dt = crate::delaunay::triangulate(points)?;
    let mut rep: Vec<u32> = (0..points.len() as u32).collect();
    for &[dropped, kept] in dt.duplicates() {
        rep[dropped as usize] = kept;
    }
    let mut cdt = Cdt {
        mesh: None,
        flat: Vec::new(),
        segments: segments.to_vec(),
        merged: Vec::new(),
        merge_cache: FastMap::default(),
        steiner: Vec::new(),
        duplicates: dt.duplicates().to_vec(),
        rep,
        removed: Vec::new(),
        lazy_hull: Vec::new(),
        input_points: points.len(),
        region_attributes: Vec::new(),
        cut: Vec::new(),
        snapped: Vec::new(),
        steiner_at: FastMap::default(),
        warnings: Vec::new(),
        view: OnceLock::new(),
    };
    if dt.triangles().is_empty() {
        cdt.flat = points.to_vec();
        cdt.note_zero_length(0);
        return Ok(cdt);
    }
    if segments.is_empty() {
        // The Delaunay triangulation is the answer: its arrays become the view, and a mesh is
        // built only if the CDT is edited.
        cdt.flat = points.to_vec();
        let (_, triangles, halfedges, hull, _) = dt.into_parts();
        cdt.lazy_hull = hull;
        let labels = vec![NONE; halfedges.len()];
        cdt.view = OnceLock::from(View {
            triangles,
            halfedges,
            labels,
        });
        return Ok(cdt);
    }
    cdt.mesh = Some(Mesh::from_triangulation(points.to_vec(), &dt));
    cdt.insert_segments(0)?;
    Ok(cdt)
}

fn check_segments(segments: &[[u32; 2]], n: usize) -> Result<(), Error> {
    for (i, s) in segments.iter().enumerate() {
        if let Some(&point) = s.iter().find(|&&v| v as usize >= n) {
            return Err(Error::InvalidSegment {
                segment: i,
                point,
                points: n,
            });
        }
    }
    Ok(())
}

impl Cdt {
    /// Every point: the input points in order, then the Steiner points (and points added by
    /// [`Cdt::insert_point`], in the order added).
    pub fn points(&self) -> &[Point2] {
        match &self.mesh {
            Some(m) => &m.pts,
            None => &self.flat,
        }
    }

    /// The triangles, counter-clockwise, as indices into [`Cdt::points`].
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.view().triangles
    }

    /// The opposite of each half-edge `3t + k` (from corner `k` of triangle `t` to the next),
    /// or [`NONE`] on the hull: the layout of [`Triangulation`].
    pub fn halfedges(&self) -> &[u32] {
        &self.view().halfedges
    }

    /// Does half-edge `e` (of [`Cdt::triangles`]) lie on an input segment?
    pub fn is_constrained(&self, e: u32) -> bool {
        self.view().labels[e as usize] != NONE
    }

    /// The input segments that half-edge `e` lies on (empty when unconstrained), by index.
    pub fn edge_segments(&self, e: u32) -> Vec<u32> {
        self.segments_of(self.view().labels[e as usize])
    }

    /// Every edge that lies on an input segment, once, as `[smaller, larger]` index pairs in
    /// increasing order.
    pub fn constrained_edges(&self) -> Vec<[u32; 2]> {
        let mut out: Vec<[u32; 2]> = self.constraints().into_iter().map(|(e, _)| e).collect();
        out.dedup();
        out
    }

    /// Every constrained edge (as in [`Cdt::constrained_edges`]) with the input segments it
    /// lies on.
    pub fn constraints(&self) -> Vec<([u32; 2], Vec<u32>)> {
        if self.mesh.is_none() {
            if !self.view().triangles.is_empty() {
                return Vec::new();
            }
            return self.line_constraints();
        }
        let view = self.view();
        let mut out = Vec::new();
        for (e, &lab) in view.labels.iter().enumerate() {
            let h = view.halfedges[e];
            if lab == NONE || (h != NONE && (h as usize) < e) {
                continue;
            }
            let t = view.triangles[e / 3];
            let (u, v) = (t[e % 3], t[(e + 1) % 3]);
            out.push(([u.min(v), u.max(v)], self.segments_of(lab)));
        }
        out.sort_unstable();
        out
    }

    /// The Steiner vertices, in the order they were made.
    pub fn steiner(&self) -> &[Steiner] {
        &self.steiner
    }

    /// `[dropped, kept]` pairs of exact duplicate input points; only `kept` is a vertex.
    pub fn duplicates(&self) -> &[[u32; 2]] {
        &self.duplicates
    }

    /// The points removed by [`Cdt::remove_point`] (still in [`Cdt::points`], in no triangle).
    pub fn removed(&self) -> &[u32] {
        &self.removed
    }

    /// Existing vertices where segments bend off their line without a Steiner point of
    /// their own: the rounded crossing of two segments fell on them (rare: the crossing is
    /// within rounding of a point), or [`Cdt::remove_point`] removed a bend and joined the
    /// pieces on both sides, which then bend at the pieces' far ends.
    pub fn snapped(&self) -> &[u32] {
        &self.snapped
    }

    /// The segments that lost a piece: [`Cdt::remove_point`] removed an end of theirs or a
    /// point where several met, or a crossing could not be resolved ([`Warning::Unresolved`]);
    /// their remaining pieces stay constrained.
    pub fn cut_segments(&self) -> &[u32] {
        &self.cut
    }

    /// The segments, as given (and as added by [`Cdt::insert_segment`]).
    pub fn segments(&self) -> &[[u32; 2]] {
        &self.segments
    }

    /// What was accepted but changed (dropped zero-length segments).
    pub fn warnings(&self) -> &[Warning] {
        &self.warnings
    }

    /// The triangles as a [`Triangulation`] (triangles, half-edges, hull, duplicates) over
    /// [`Cdt::points`]. Removed points are listed nowhere.
    pub fn triangulation(&self) -> Triangulation {
        let view = self.view();
        let hull = self.hull();
        Triangulation::from_parts(
            self.points().len(),
            view.triangles.clone(),
            view.halfedges.clone(),
            hull,
            self.duplicates.clone(),
        )
    }

    /// The boundary of the triangulated region (every vertex on it), counter-clockwise from the
    /// lowest point (smallest y, then x); with no triangles, the distinct points along their
    /// line from the lowest.
    pub fn hull(&self) -> Vec<u32> {
        let Some(m) = &self.mesh else {
            if !self.view().triangles.is_empty() {
                return self.lazy_hull.clone();
            }
            return self.line_order();
        };
        let Some(g) = (0..m.tri.len() as u32).find(|&t| m.is_live(t) && m.is_ghost(t)) else {
            return Vec::new();
        };
        // Ghost (x, y, INF) holds hull edge y → x; its slot 2 leads to the next ghost.
        let mut hull = Vec::new();
        let mut t = g;
        loop {
            hull.push(m.tri[t as usize][1]);
            t = m.twin[3 * t as usize + 2] / 3;
            if t == g {
                break;
            }
        }
        let low = (0..hull.len())
            .min_by(|&i, &j| crate::order::cmp_yx(m.p(hull[i]), m.p(hull[j])))
            .unwrap_or(0);
        hull.rotate_left(low);
        hull
    }

    /// For each triangle of [`Cdt::triangles`], its face: triangles joined across
    /// unconstrained edges share a face; faces are numbered from 0 in the order of their first
    /// triangle.
    pub fn faces(&self) -> Vec<u32> {
        let view = self.view();
        let n = view.triangles.len();
        let mut face = vec![NONE; n];
        let mut next_face = 0;
        let mut stack = Vec::new();
        for s in 0..n {
            if face[s] != NONE {
                continue;
            }
            face[s] = next_face;
            stack.push(s);
            while let Some(t) = stack.pop() {
                for k in 0..3 {
                    let e = 3 * t + k;
                    let h = view.halfedges[e];
                    if h == NONE || view.labels[e] != NONE {
                        continue;
                    }
                    let u = h as usize / 3;
                    if face[u] == NONE {
                        face[u] = next_face;
                        stack.push(u);
                    }
                }
            }
            next_face += 1;
        }
        face
    }

    /// The triangle of [`Cdt::triangles`] that contains `p` (one of them when `p` is on an
    /// edge or a vertex), or `None` outside the hull. Exact.
    pub fn triangle_at(&self, p: Point2) -> Option<u32> {
        let view = self.view();
        let pts = self.points();
        // A plain scan: callers ask for a few seeds (holes, regions).
        view.triangles
            .iter()
            .position(|t| {
                (0..3).all(|k| {
                    orient2d(pts[t[k] as usize], pts[t[(k + 1) % 3] as usize], p) != Orientation::Cw
                })
            })
            .map(|t| t as u32)
    }

    /// Adds a point and returns its vertex: a new index at the end of [`Cdt::points`], or the
    /// existing vertex at that place. A point on a constrained edge splits it (it becomes a
    /// Steiner vertex of that edge's segments).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite coordinate, [`Error::TooManyPoints`] past
    /// `u32` indices.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts = [[0.0, 0.0], [2.0, 0.0], [0.0, 2.0]];
    /// let mut cdt = tessera::cdt::triangulate(&pts, &[[0, 1]])?;
    /// assert_eq!(cdt.insert_point([0.5, 0.5])?, 3);
    /// assert_eq!(cdt.insert_point([1.0, 0.0])?, 4); // on the segment 0-1
    /// assert_eq!(cdt.triangles().len(), 4);
    /// assert_eq!(cdt.constrained_edges(), vec![[0, 4], [1, 4]]);
    /// # Ok(())
    /// # }
    /// ```
    pub fn insert_point(&mut self, p: Point2) -> Result<u32, Error> {
        crate::input::check_points(&[p]).map_err(|_| Error::NonFinite {
            index: self.points().len(),
        })?;
        if self.points().len() >= (u32::MAX - 2) as usize {
            return Err(Error::TooManyPoints {
                count: self.points().len() + 1,
            });
        }
        self.materialize();
        self.view = OnceLock::new();
        let Some(m) = self.mesh.as_mut() else {
            return self.rebuild_with(p);
        };
        let loc = m.locate(p, None);
        if let Location::Vertex(w) = loc {
            return Ok(w);
        }
        let label = match loc {
            Location::Edge(e) => m.cons[e as usize],
            _ => NONE,
        };
        let v = m.push_point(p);
        self.rep.push(v);
        m.insert_at(v, loc);
        if label != NONE {
            let segments = self.segments_of(label);
            self.steiner_at.insert(v, self.steiner.len() as u32);
            self.steiner.push(Steiner {
                vertex: v,
                segments,
            });
        }
        Ok(v)
    }

    /// Adds the segment between points `a` and `b` (indices into [`Cdt::points`]) and returns
    /// its index in [`Cdt::segments`].
    ///
    /// # Errors
    /// [`Error::InvalidSegment`] when `a` or `b` is not a point, or a removed one.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]];
    /// let mut cdt = tessera::cdt::triangulate(&pts, &[])?;
    /// assert_eq!(cdt.insert_segment(1, 3)?, 0);
    /// assert_eq!(cdt.constrained_edges(), vec![[1, 3]]);
    /// # Ok(())
    /// # }
    /// ```
    pub fn insert_segment(&mut self, a: u32, b: u32) -> Result<u32, Error> {
        let n = self.points().len();
        let index = self.segments.len();
        for v in [a, b] {
            if v as usize >= n || self.removed.contains(&self.rep[v as usize]) {
                return Err(Error::InvalidSegment {
                    segment: index,
                    point: v,
                    points: n,
                });
            }
        }
        self.materialize();
        self.view = OnceLock::new();
        self.segments.push([a, b]);
        if self.mesh.is_none() {
            self.note_zero_length(index);
            return Ok(index as u32);
        }
        self.insert_segments(index)?;
        Ok(index as u32)
    }

    /// Removes vertex `v` and re-triangulates the hole. Segments ending at `v` lose their
    /// pieces (their edges become unconstrained; they stay in [`Cdt::segments`]); where `v`
    /// only splits segments that go straight through it (a Steiner point, or an input point on
    /// a segment), the pieces on both sides are joined again. The point keeps its index and
    /// is listed in [`Cdt::removed`].
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] when `v` is not a vertex (out of range, a dropped
    /// duplicate, or removed already).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0], [1.0, 1.0]];
    /// let mut cdt = tessera::cdt::triangulate(&pts, &[])?;
    /// assert_eq!(cdt.triangles().len(), 4);
    /// cdt.remove_point(4)?;
    /// assert_eq!(cdt.triangles().len(), 2);
    /// tessera::validate::validate_cdt(&cdt).unwrap();
    /// # Ok(())
    /// # }
    /// ```
    pub fn remove_point(&mut self, v: u32) -> Result<(), Error> {
        let ok = (v as usize) < self.points().len()
            && self.rep[v as usize] == v
            && !self.removed.contains(&v);
        if !ok {
            return Err(Error::InvalidArgument {
                what: format!("point {v} is not a vertex of the triangulation"),
            });
        }
        self.materialize();
        self.view = OnceLock::new();
        self.removed.push(v);
        self.note_removal(v);
        let hull_vertex = match &self.mesh {
            None => true,
            Some(m) => m.star(v).any(|e| m.v(next(e)) == INF),
        };
        if hull_vertex {
            // The hull changes shape: rebuild from the remaining vertices and the constrained
            // edges (those at `v` joined again where a segment passes through it).
            let pieces = self.pieces_without(v);
            return self.rebuild(Some(pieces));
        }
        let rejoin = remove::remove(self, v);
        self.run_tasks(rejoin)
    }

    /// Builds the editable mesh from the view when the CDT has triangles but no mesh yet.
    fn materialize(&mut self) {
        if self.mesh.is_some() {
            return;
        }
        if let Some(view) = self.view.take() {
            if view.triangles.is_empty() {
                return;
            }
            let pts = std::mem::take(&mut self.flat);
            self.mesh = Some(Mesh::from_arrays(pts, view.triangles, view.halfedges));
            self.lazy_hull.clear();
        }
    }

    /// Records the segments whose pieces at `v` will not be joined again and, where `v` is a
    /// bend of the segments through it (a crossing or a snapped vertex), the far ends of the
    /// pieces joined over it: the segments bend there instead.
    fn note_removal(&mut self, v: u32) {
        let Some(m) = &self.mesh else {
            // All points on one line: the segments ending at `v` are cut (those through it
            // still join their ends along the line).
            for s in 0..self.segments.len() as u32 {
                let [a, b] = self.segments[s as usize];
                let ends = [self.rep[a as usize], self.rep[b as usize]];
                if ends[0] != ends[1] && ends.contains(&v) && !self.cut.contains(&s) {
                    self.cut.push(s);
                }
            }
            return;
        };
        let rejoin = remove::rejoin_pieces(m, v);
        let labels: Vec<u32> = m
            .star(v)
            .map(|e| m.cons[e as usize])
            .filter(|&l| l != NONE && !rejoin.iter().any(|p| p.2 == l))
            .collect();
        for l in labels {
            for s in self.segments_of(l) {
                if !self.cut.contains(&s) {
                    self.cut.push(s);
                }
            }
        }
        if self.snapped.contains(&v) || self.crossing_of(v).is_some() {
            for w in rejoin.iter().flat_map(|p| [p.0, p.1]) {
                if !self.snapped.contains(&w) {
                    self.snapped.push(w);
                }
            }
        }
    }

    /// The segments crossing at `v`, when it is a Steiner vertex made by a crossing.
    fn crossing_of(&self, v: u32) -> Option<&[u32]> {
        let i = *self.steiner_at.get(&v)?;
        let segs = &self.steiner[i as usize].segments;
        (segs.len() > 1).then_some(segs.as_slice())
    }

    /// The input segments of a label.
    fn segments_of(&self, label: u32) -> Vec<u32> {
        if label == NONE {
            Vec::new()
        } else if label & MERGED != 0 {
            self.merged[(label & !MERGED) as usize].clone()
        } else {
            vec![label]
        }
    }

    /// The label of an edge on the segments of both labels.
    fn merge(&mut self, a: u32, b: u32) -> u32 {
        if let Some(&m) = self.merge_cache.get(&(a, b)) {
            return m;
        }
        let mut list = self.segments_of(a);
        for s in self.segments_of(b) {
            if !list.contains(&s) {
                list.push(s);
            }
        }
        list.sort_unstable();
        let m = if list.len() == 1 {
            list[0]
        } else {
            self.merged.push(list);
            MERGED | (self.merged.len() - 1) as u32
        };
        self.merge_cache.insert((a, b), m);
        m
    }

    fn note_zero_length(&mut self, from: usize) {
        for i in from..self.segments.len() {
            let [a, b] = self.segments[i];
            if self.rep[a as usize] == self.rep[b as usize] {
                self.warnings
                    .push(Warning::ZeroLengthSegment { segment: i as u32 });
            }
        }
    }

    /// Inserts the segments from index `from` on.
    fn insert_segments(&mut self, from: usize) -> Result<(), Error> {
        let Some(mesh) = self.mesh.take() else {
            return Err(Error::Degenerate {
                what: "no triangles to insert segments into",
            });
        };
        // Each segment is cut at the vertices on it first, and pieces given more than once
        // (copies of a segment in either direction: rings sharing an edge; collinear segments
        // that overlap) are one piece with a merged label from the start. Inserted apart, a
        // crossing would bend the first copy through its rounded crossing point, and the
        // second, straight, would cross it again and again.
        let mut pieces: Vec<(u32, u32, u32)> = Vec::new();
        let mut first: crate::hash::FastMap<[u32; 2], usize> =
            crate::hash::FastMap::with_capacity_and_hasher(
                self.segments.len() - from,
                Default::default(),
            );
        let mut scratch = segments::Scratch::default();
        let mut chain = Vec::new();
        for i in from..self.segments.len() {
            let [a, b] = self.segments[i];
            let (a, b) = (self.rep[a as usize], self.rep[b as usize]);
            if a == b {
                self.warnings
                    .push(Warning::ZeroLengthSegment { segment: i as u32 });
                continue;
            }
            mesh.chain(a, b, &mut scratch, &mut chain);
            for w in chain.windows(2) {
                let (u, v) = (w[0], w[1]);
                match first.entry([u.min(v), u.max(v)]) {
                    std::collections::hash_map::Entry::Occupied(k) => {
                        let t = *k.get();
                        pieces[t].2 = self.merge(pieces[t].2, i as u32);
                    }
                    std::collections::hash_map::Entry::Vacant(k) => {
                        k.insert(pieces.len());
                        pieces.push((u, v, i as u32));
                    }
                }
            }
        }
        self.mesh = Some(mesh);
        // Popped from the back: the first segment's pieces first.
        pieces.reverse();
        self.run_tasks(pieces)
    }

    /// Inserts segment pieces `(a, b, label)` from the back of `tasks`, splitting at vertices
    /// on them and at crossings.
    fn run_tasks(&mut self, mut tasks: Vec<(u32, u32, u32)>) -> Result<(), Error> {
        let m_count = self.segments.len() as u64;
        let budget = m_count * m_count / 2 + 16 * m_count + 4096;
        let mut splits = 0u64;
        let mut seen: crate::hash::FastSet<[u32; 4]> = Default::default();
        let mut scratch = segments::Scratch::default();
        let mut mesh = self.mesh.take().ok_or(Error::Degenerate {
            what: "no triangles to insert segments into",
        })?;
        let result = loop {
            let Some((a, b, label)) = tasks.pop() else {
                break Ok(());
            };
            if a == b {
                continue;
            }
            let mut merge = |x: u32, y: u32| self.merge(x, y);
            match mesh.insert_piece(a, b, label, &mut merge, &mut scratch) {
                Ok(c) => {
                    if c != b {
                        tasks.push((c, b, label));
                    }
                }
                Err(crossing) if crossing.edge == NONE => {
                    break Err(Error::Degenerate {
                        what: "a segment could not be followed through the triangulation",
                    });
                }
                Err(crossing) => {
                    splits += 1;
                    if splits > budget {
                        break Err(Error::Degenerate {
                            what: "segment crossings keep splitting each other",
                        });
                    }
                    if mesh.pts.len() >= (u32::MAX - 2) as usize {
                        break Err(Error::TooManyPoints {
                            count: mesh.pts.len() + 1,
                        });
                    }
                    let e = crossing.edge;
                    let (p, q) = (mesh.v(e), mesh.v(next(e)));
                    let other = mesh.cons[e as usize];
                    if !seen.insert([a, b, p, q]) {
                        // The same crossing again: segments so nearly parallel that their
                        // rounded crossings keep re-crossing. This piece is left out.
                        let mut both = self.segments_of(label);
                        both.extend(self.segments_of(other));
                        for &s in &both {
                            if !self.cut.contains(&s) {
                                self.cut.push(s);
                            }
                        }
                        self.warnings.push(Warning::Unresolved { segments: both });
                        continue;
                    }
                    // Straight segments cross once: pieces of the same two that cross again
                    // do so only because the first crossing was rounded; they meet at that
                    // vertex instead (which also ends the splitting).
                    let again = [a, b, p, q].into_iter().find(|&w| {
                        self.crossing_of(w).is_some_and(|segs| {
                            self.segments_of(label).iter().any(|s| segs.contains(s))
                                && self.segments_of(other).iter().any(|s| segs.contains(s))
                        })
                    });
                    let x = match again {
                        Some(w) => mesh.p(w),
                        None => {
                            crate::point::crossing_point(mesh.p(a), mesh.p(b), mesh.p(p), mesh.p(q))
                        }
                    };
                    mesh.unconstrain(e);
                    let before = mesh.pts.len();
                    let hint = mesh.near(p);
                    let v = mesh.insert_point(x, hint);
                    if (v as usize) < before {
                        // One of the two segments bends through `v` (even when it is an end
                        // of the other).
                        if !self.snapped.contains(&v) {
                            self.snapped.push(v);
                        }
                    } else {
                        self.rep.push(v);
                        let mut segments = self.segments_of(other);
                        for s in self.segments_of(label) {
                            if !segments.contains(&s) {
                                segments.push(s);
                            }
                        }
                        self.steiner_at.insert(v, self.steiner.len() as u32);
                        self.steiner.push(Steiner {
                            vertex: v,
                            segments,
                        });
                    }
                    tasks.push((v, b, label));
                    tasks.push((a, v, label));
                    tasks.push((v, q, other));
                    tasks.push((p, v, other));
                }
            }
        };
        self.mesh = Some(mesh);
        result
    }

    /// Rebuilds from the points that are still vertices (or all on one line), then `extra`.
    fn rebuild_with(&mut self, extra: Point2) -> Result<u32, Error> {
        let v = self.points().len() as u32;
        let mut pts = self.points().to_vec();
        pts.push(extra);
        if let Some(w) = (0..v).find(|&w| {
            self.rep[w as usize] == w
                && !self.removed.contains(&w)
                && crate::order::same2(pts[w as usize], extra)
        }) {
            return Ok(w);
        }
        self.flat = pts;
        self.mesh = None;
        self.rep.push(v);
        self.rebuild(None)?;
        Ok(v)
    }

    /// Every constrained edge as a piece `(a, b, label)`, less those at `v`, plus the pieces
    /// that join `v`'s neighbours where a segment passes through `v`.
    fn pieces_without(&self, v: u32) -> Vec<(u32, u32, u32)> {
        let Some(m) = &self.mesh else {
            return Vec::new();
        };
        let mut pieces = remove::rejoin_pieces(m, v);
        for (e, &lab) in m.cons.iter().enumerate() {
            let h = m.twin[e] as usize;
            if lab == NONE || h < e || !m.is_live(e as u32 / 3) {
                continue;
            }
            let (a, b) = (m.v(e as u32), m.v(next(e as u32)));
            if a != v && b != v {
                pieces.push((a, b, lab));
            }
        }
        pieces.reverse();
        pieces
    }

    /// Builds the mesh again from the current points (less removed ones and duplicates), then
    /// inserts `pieces`, or every segment when there are none (the first mesh of points that
    /// were all on one line).
    fn rebuild(&mut self, pieces: Option<Vec<(u32, u32, u32)>>) -> Result<(), Error> {
        let pts = self.points().to_vec();
        let removed: crate::hash::FastSet<u32> = self.removed.iter().copied().collect();
        let live: Vec<u32> = (0..pts.len() as u32)
            .filter(|&i| self.rep[i as usize] == i && !removed.contains(&i))
            .collect();
        let sub: Vec<Point2> = live.iter().map(|&i| pts[i as usize]).collect();
        self.view = OnceLock::new();
        if sub.is_empty() {
            self.mesh = None;
            self.flat = pts;
            return Ok(());
        }
        let dt = crate::delaunay::triangulate(&sub)?;
        if dt.triangles().is_empty() {
            self.mesh = None;
            self.flat = pts;
            return Ok(());
        }
        let map = |t: &[u32; 3]| t.map(|v| live[v as usize]);
        let tris: Vec<[u32; 3]> = dt.triangles().iter().map(map).collect();
        let hull: Vec<u32> = dt.hull().iter().map(|&v| live[v as usize]).collect();
        let full =
            Triangulation::from_parts(pts.len(), tris, dt.halfedges().to_vec(), hull, Vec::new());
        self.mesh = Some(Mesh::from_triangulation(pts, &full));
        let tasks = match pieces {
            Some(p) => p,
            None => {
                let mut tasks = Vec::new();
                for i in (0..self.segments.len()).rev() {
                    let [a, b] = self.segments[i];
                    let (a, b) = (self.rep[a as usize], self.rep[b as usize]);
                    if a != b && !removed.contains(&a) && !removed.contains(&b) {
                        tasks.push((a, b, i as u32));
                    }
                }
                tasks
            }
        };
        self.run_tasks(tasks)
    }

    /// The distinct, present points along their line from the lowest (no mesh).
    fn line_order(&self) -> Vec<u32> {
        let pts = self.points();
        let mut order: Vec<u32> = (0..pts.len() as u32)
            .filter(|&i| self.rep[i as usize] == i && !self.removed.contains(&i))
            .collect();
        order.sort_unstable_by(|&i, &j| crate::order::cmp_yx(pts[i as usize], pts[j as usize]));
        order
    }

    /// The constrained edges with no mesh: each segment's pieces between consecutive points
    /// of the line.
    fn line_constraints(&self) -> Vec<([u32; 2], Vec<u32>)> {
        let order = self.line_order();
        let mut pos = vec![NONE; self.points().len()];
        for (i, &v) in order.iter().enumerate() {
            pos[v as usize] = i as u32;
        }
        let mut map: std::collections::BTreeMap<[u32; 2], Vec<u32>> = Default::default();
        for (s, &[a, b]) in self.segments.iter().enumerate() {
            let (a, b) = (self.rep[a as usize], self.rep[b as usize]);
            let (i, j) = (pos[a as usize], pos[b as usize]);
            if a == b || i == NONE || j == NONE {
                continue;
            }
            for k in i.min(j)..i.max(j) {
                let (u, v) = (order[k as usize], order[k as usize + 1]);
                map.entry([u.min(v), u.max(v)]).or_default().push(s as u32);
            }
        }
        map.into_iter().collect()
    }

    fn view(&self) -> &View {
        self.view.get_or_init(|| match &self.mesh {
            None => View::default(),
            Some(m) => {
                let mut index = vec![NONE; m.tri.len()];
                let mut triangles = Vec::with_capacity(m.tri.len());
                for (t, tri) in m.tri.iter().enumerate() {
                    if tri[0] != DEAD[0] && !tri.contains(&INF) {
                        index[t] = triangles.len() as u32;
                        triangles.push(*tri);
                    }
                }
                let mut halfedges = Vec::with_capacity(3 * triangles.len());
                let mut labels = Vec::with_capacity(3 * triangles.len());
                for (t, &i) in index.iter().enumerate() {
                    if i == NONE {
                        continue;
                    }
                    for k in 0..3 {
                        let e = 3 * t + k;
                        let h = m.twin[e];
                        let u = index[h as usize / 3];
                        halfedges.push(if u == NONE { NONE } else { 3 * u + h % 3 });
                        labels.push(m.cons[e]);
                    }
                }
                View {
                    triangles,
                    halfedges,
                    labels,
                }
            }
        })
    }

    /// The kept copy of point `v` among its exact duplicates.
    pub(crate) fn rep(&self, v: u32) -> u32 {
        self.rep[v as usize]
    }
}
