//! Voronoi cells clipped to a region: [`Region`], [`Cells`], [`Cell`], [`lloyd`].
//!
//! # How the clipping stays exact
//!
//! A cell that reaches the region's boundary is clipped as a convex polygon whose vertices are
//! not coordinates but *labels*: a region corner, or the meeting point of two lines, each line
//! a region edge or the bisector of the cell's site and a Delaunay neighbour. Every
//! inside/outside decision is [`line_side`] or [`point_side`] on those labels, so it is exact,
//! and two cells that share an edge make the same decisions about it. Only at the end is each
//! vertex given coordinates, through a canonical key (a Voronoi vertex, a region corner, or
//! "bisector of sites a, b crossing region edge i–j", checked exactly against the first two so
//! that one point never gets two keys): both cells computing a shared vertex get the same key,
//! hence bit-identical coordinates and one index in [`Cells::vertices`].
//!
//! A convex region clips each cell directly (cells strictly inside keep their Delaunay vertex
//! cycle untouched). A general polygon (holes allowed) first sorts the bounded cells on a grid
//! of its bounding box whose cells the boundary may touch are marked (every rounding of the
//! marking bounded, so the marks cover the exact boundary; see `grid.rs`): a cell whose box
//! (its rounded vertices grown by their error bounds, so containing the exact cell) covers
//! only unmarked grid cells lies in one boundary-free connected set, wholly inside the region
//! or wholly outside, which one exact ray-crossing test per connected set decides. Inside, it
//! keeps its vertex cycle; outside, it is empty. Only the others — cells the boundary may
//! cross, and unbounded ones — are clipped exactly: the region is triangulated exactly, each
//! triangle clips the cells it meets (found by a walk over the Delaunay graph, which passes
//! through cells kept whole without clipping them), and the pieces of one cell are glued back
//! along the triangulation's diagonals by cancelling opposite edges; what remains is traced
//! into parts and holes. The sorting only ever says "inside" or "outside" when that is
//! certain, so the cells are those of clipping every cell, vertex for vertex (the tests
//! compare the two).

use super::diagram::{Neighbour, Voronoi};
use super::grid::{down, surely_apart, up, BoundaryGrid, Side};
use crate::predicates::{
    cmp_dist2, line_side, orient2d, point_side, surely_inside_convex, surely_inside_rect,
    unit_scale, Line, Orientation,
};
use crate::triangulation::NONE;
use crate::{Error, Point2};
use std::cmp::Ordering;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::sync::atomic::{AtomicBool, Ordering as AtomicOrdering};

/// Where Voronoi cells are clipped: a rectangle, a convex polygon, or any simple polygon with
/// holes.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::voronoi::Region;
/// let square = Region::rect([0.0, 0.0], [4.0, 4.0])?;
/// assert!(square.is_convex());
/// assert_eq!(square.area(), 16.0);
/// let frame = Region::polygon(&[
///     vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]],
///     vec![[1.0, 1.0], [1.0, 3.0], [3.0, 3.0], [3.0, 1.0]],
/// ])?;
/// assert!(!frame.is_convex());
/// assert_eq!(frame.area(), 12.0);
/// assert!(Region::rect([0.0, 0.0], [0.0, 1.0]).is_err());
/// # Ok(())
/// # }
/// ```
#[derive(Clone, Debug)]
pub struct Region {
    /// Convex: the strictly convex vertices, counter-clockwise. Otherwise: the rings flattened.
    points: Vec<Point2>,
    /// Empty for a convex region; otherwise the exact triangulation of the polygon.
    triangles: Vec<[u32; 3]>,
    /// The rings as given, for drawing.
    rings: Vec<Vec<Point2>>,
    area: f64,
}

impl Region {
    /// The axis-parallel rectangle with corners `min` and `max`.
    ///
    /// # Errors
    /// A non-finite coordinate, or `min` not strictly below and left of `max`.
    pub fn rect(min: Point2, max: Point2) -> Result<Region, Error> {
        if !(min.iter().chain(&max).all(|v| v.is_finite()) && min[0] < max[0] && min[1] < max[1]) {
            return Err(Error::InvalidArgument {
                what: format!(
                    "clip rectangle {min:?}..{max:?}: needs finite corners with x0 < x1 and y0 < y1"
                ),
            });
        }
        let ring = vec![min, [max[0], min[1]], max, [min[0], max[1]]];
        Ok(Region {
            area: (max[0] - min[0]) * (max[1] - min[1]),
            points: ring.clone(),
            triangles: Vec::new(),
            rings: vec![ring],
        })
    }

    /// A polygon: `rings[0]` the outer boundary, the others holes, in either orientation
    /// (the repeated closing vertex may be given or not). Checked exactly to be simple, with
    /// holes inside and apart, as [`crate::polygon::triangulate`] does. A single convex ring is
    /// recognised and clipped by the faster convex method.
    ///
    /// # Errors
    /// As [`crate::polygon::triangulate`]: crossing edges, holes outside, too few vertices,
    /// non-finite coordinates; a polygon of zero area.
    pub fn polygon(rings: &[Vec<Point2>]) -> Result<Region, Error> {
        let triangles = crate::polygon::triangulate(rings)?;
        let flat: Vec<Point2> = rings.iter().flatten().copied().collect();
        let area: f64 = triangles
            .iter()
            .map(|t| triangle_area(t.map(|i| flat[i as usize])))
            .sum();
        if triangles.is_empty() || area.is_nan() || area <= 0.0 {
            return Err(Error::Degenerate {
                what: "the clip polygon has no area",
            });
        }
        if rings.len() == 1 {
            if let Some(convex) = strictly_convex(&rings[0]) {
                return Ok(Region {
                    points: convex,
                    triangles: Vec::new(),
                    rings: rings.to_vec(),
                    area,
                });
            }
        }
        Ok(Region {
            points: flat,
            triangles,
            rings: rings.to_vec(),
            area,
        })
    }

    /// Is the region convex (clipped by the direct method)?
    pub fn is_convex(&self) -> bool {
        self.triangles.is_empty()
    }

    /// The area (rounded: the sum of the exact triangulation's triangle areas).
    pub fn area(&self) -> f64 {
        self.area
    }

    /// The rings as given (for drawing).
    pub fn rings(&self) -> &[Vec<Point2>] {
        &self.rings
    }

    /// The bounding box `[min, max]`.
    pub fn bbox(&self) -> [Point2; 2] {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in self.rings.iter().flatten() {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        [lo, hi]
    }

    /// Is `p` in the closed region (boundary included)? Exact. O(size of the region).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let r = tessera::voronoi::Region::rect([0.0, 0.0], [1.0, 1.0])?;
    /// assert!(r.contains([1.0, 0.5]) && !r.contains([1.0, 1.5]));
    /// # Ok(())
    /// # }
    /// ```
    pub fn contains(&self, p: Point2) -> bool {
        let ccw_or_on = |a: Point2, b: Point2| orient2d(a, b, p) != Orientation::Cw;
        if self.is_convex() {
            let k = &self.points;
            (0..k.len()).all(|i| ccw_or_on(k[i], k[(i + 1) % k.len()]))
        } else {
            self.triangles.iter().any(|t| {
                let [a, b, c] = t.map(|i| self.points[i as usize]);
                ccw_or_on(a, b) && ccw_or_on(b, c) && ccw_or_on(c, a)
            })
        }
    }
}

/// The vertices of a simple ring with collinear ones dropped, counter-clockwise, if they form a
/// strictly convex polygon.
fn strictly_convex(ring: &[Point2]) -> Option<Vec<Point2>> {
    let mut v: Vec<Point2> = Vec::with_capacity(ring.len());
    for &p in ring {
        if v.last() != Some(&p) {
            v.push(p);
        }
    }
    while v.len() > 1 && v.first() == v.last() {
        v.pop();
    }
    // Drop collinear vertices until every turn is a real one.
    loop {
        let n = v.len();
        if n < 3 {
            return None;
        }
        let drop = (0..n).find(|&i| {
            orient2d(v[(i + n - 1) % n], v[i], v[(i + 1) % n]) == Orientation::Collinear
        });
        match drop {
            Some(i) => {
                v.remove(i);
            }
            None => break,
        }
    }
    let n = v.len();
    let turn = |i: usize| orient2d(v[(i + n - 1) % n], v[i], v[(i + 1) % n]);
    let first = turn(0);
    if (1..n).any(|i| turn(i) != first) {
        return None;
    }
    // The ring is simple (checked by the caller), so turning one way throughout means convex.
    if first == Orientation::Cw {
        v.reverse();
    }
    Some(v)
}

fn triangle_area([a, b, c]: [Point2; 3]) -> f64 {
    0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
}

/// A line of a clipped cell: a region edge `i → j` (inside on the left) or the bisector of the
/// cell's site and neighbour `q` (inside: nearer the site).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum L {
    Clip(u32, u32),
    Bis(u32),
}

impl L {
    /// The same line whatever its direction.
    fn key(self) -> L {
        match self {
            L::Clip(i, j) if i > j => L::Clip(j, i),
            other => other,
        }
    }
}

/// A vertex label: a region point, or where two lines meet (incoming, outgoing when created).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum V {
    Corner(u32),
    Meet(L, L),
}

/// A point's canonical identity, which fixes its coordinates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Key {
    /// A Voronoi vertex.
    Vertex(u32),
    /// A region point.
    Corner(u32),
    /// The bisector of sites `a < b` crossing the region line through points `i < j`.
    Cross(u32, u32, u32, u32),
}

/// A convex polygon of labels: edge `e[k]` runs from `v[k]` to `v[k + 1]`.
#[derive(Clone, Debug, Default)]
struct Poly {
    v: Vec<V>,
    e: Vec<L>,
}

/// Clips the cell of one site.
struct Clipper<'a> {
    vor: &'a Voronoi,
    region: &'a [Point2],
    site: u32,
    star: Vec<Neighbour>,
    sides: Vec<Ordering>,
    scratch: Poly,
}

impl<'a> Clipper<'a> {
    fn new(vor: &'a Voronoi, region: &'a [Point2]) -> Clipper<'a> {
        Clipper {
            vor,
            region,
            site: 0,
            star: Vec::new(),
            sides: Vec::new(),
            scratch: Poly::default(),
        }
    }

    /// Clip the cell of `s` next; `from` is a half-edge leaving it (or [`NONE`]).
    fn set_site(&mut self, s: u32, from: u32) {
        self.site = s;
        let mut star = std::mem::take(&mut self.star);
        self.vor.star(s, from, &mut star);
        self.star = star;
    }

    fn line(&self, l: L) -> Line {
        match l {
            L::Clip(i, j) => Line::Through(self.region[i as usize], self.region[j as usize]),
            L::Bis(q) => Line::Bisector(
                self.vor.points[self.site as usize],
                self.vor.points[q as usize],
            ),
        }
    }

    fn side(&self, v: V, l: L) -> Ordering {
        match v {
            V::Corner(i) => point_side(self.region[i as usize], self.line(l)),
            V::Meet(a, b) => line_side(self.line(a), self.line(b), self.line(l)),
        }
    }

    /// Clips `poly` to the positive side of `l`. Returns false when nothing is left, not even
    /// a touching point.
    fn clip(&mut self, poly: &mut Poly, l: L) -> bool {
        self.sides.clear();
        for k in 0..poly.v.len() {
            let s = self.side(poly.v[k], l);
            self.sides.push(s);
        }
        if !self.sides.contains(&Ordering::Less) {
            return true;
        }
        if !self.sides.contains(&Ordering::Greater) {
            let touching = self.sides.contains(&Ordering::Equal);
            poly.v.clear();
            poly.e.clear();
            return touching;
        }
        let out = &mut self.scratch;
        out.v.clear();
        out.e.clear();
        let m = poly.v.len();
        for k in 0..m {
            let next = self.sides[(k + 1) % m];
            match self.sides[k] {
                Ordering::Greater => {
                    out.v.push(poly.v[k]);
                    out.e.push(poly.e[k]);
                    if next == Ordering::Less {
                        out.v.push(V::Meet(poly.e[k], l));
                        out.e.push(l);
                    }
                }
                Ordering::Equal => {
                    out.v.push(poly.v[k]);
                    out.e
                        .push(if next == Ordering::Less { l } else { poly.e[k] });
                }
                Ordering::Less => {
                    if next == Ordering::Greater {
                        out.v.push(V::Meet(l, poly.e[k]));
                        out.e.push(poly.e[k]);
                    }
                }
            }
        }
        std::mem::swap(poly, out);
        true
    }

    /// Clips `poly` by every bisector of the site; false when the cell misses it.
    fn clip_cell(&mut self, poly: &mut Poly) -> bool {
        for k in 0..self.star.len() {
            let q = self.star[k].site;
            if !self.clip(poly, L::Bis(q)) {
                return false;
            }
        }
        true
    }

    /// Is the circumcentre of Voronoi vertex `c` on line `l`?
    fn vertex_on(&self, c: u32, l: Line) -> bool {
        let t = self.vor.tri.triangles()[self.vor.triangle_of_vertex(c) as usize];
        let [a, b, d] = t.map(|i| self.vor.points[i as usize]);
        line_side(Line::Bisector(a, b), Line::Bisector(a, d), l) == Ordering::Equal
    }

    fn neighbour(&self, q: u32) -> Option<Neighbour> {
        self.star.iter().find(|n| n.site == q).copied()
    }

    /// The canonical key of the vertex between edges `inc` and `out` (label `v`).
    fn key(&self, v: V, inc: L, out: L) -> Key {
        let t = self.vor.tri.triangles();
        match (inc, out) {
            (L::Bis(q), L::Bis(_)) => {
                // Between the edges of neighbours q and r (counter-clockwise): the circumcentre
                // of the Delaunay triangle of s → q.
                if let Some(n) = self.neighbour(q).filter(|n| n.out != NONE) {
                    return Key::Vertex(self.vor.vertex_of_triangle(n.out / 3));
                }
                self.fallback(v)
            }
            (L::Clip(..), L::Clip(..)) => {
                let V::Corner(i) = v else {
                    return self.fallback(v);
                };
                let p = self.region[i as usize];
                let s = self.vor.points[self.site as usize];
                let on = |q: u32| {
                    point_side(p, Line::Bisector(s, self.vor.points[q as usize])) == Ordering::Equal
                };
                for n in self.star.iter().filter(|n| n.out != NONE) {
                    let third = t[n.out as usize / 3][(n.out as usize % 3 + 2) % 3];
                    if on(n.site) && on(third) {
                        return Key::Vertex(self.vor.vertex_of_triangle(n.out / 3));
                    }
                }
                Key::Corner(i)
            }
            (L::Bis(q), L::Clip(i, j)) | (L::Clip(i, j), L::Bis(q)) => {
                let line = Line::Through(self.region[i as usize], self.region[j as usize]);
                if let Some(n) = self.neighbour(q) {
                    for e in [n.out, n.back] {
                        if e != NONE {
                            let c = self.vor.vertex_of_triangle(e / 3);
                            if self.vertex_on(c, line) {
                                return Key::Vertex(c);
                            }
                        }
                    }
                }
                let bis = self.line(L::Bis(q));
                for k in [i, j] {
                    if point_side(self.region[k as usize], bis) == Ordering::Equal {
                        return Key::Corner(k);
                    }
                }
                let (a, b) = (self.site.min(q), self.site.max(q));
                Key::Cross(a, b, i.min(j), i.max(j))
            }
        }
    }

    /// Never reached for consistent input; a key that at least has the right coordinates.
    fn fallback(&self, v: V) -> Key {
        match v {
            V::Corner(i) => Key::Corner(i),
            V::Meet(L::Bis(q), L::Clip(i, j)) | V::Meet(L::Clip(i, j), L::Bis(q)) => {
                Key::Cross(self.site.min(q), self.site.max(q), i.min(j), i.max(j))
            }
            V::Meet(..) => Key::Corner(0),
        }
    }

    /// The keys of a clipped polygon's vertices with the line leaving each, consecutive
    /// repeats removed.
    fn keyed(&self, poly: &Poly) -> Vec<(Key, L)> {
        let m = poly.v.len();
        let mut out: Vec<(Key, L)> = Vec::with_capacity(m);
        for k in 0..m {
            let inc = poly.e[(k + m - 1) % m];
            let key = self.key(poly.v[k], inc, poly.e[k]);
            // A run of vertices with one key is one vertex, left along the run's last line.
            match out.last_mut() {
                Some(last) if last.0 == key => last.1 = poly.e[k],
                _ => out.push((key, poly.e[k])),
            }
        }
        while out.len() > 1 && out.first().map(|f| f.0) == out.last().map(|l| l.0) {
            out.pop();
        }
        out
    }
}

/// Voronoi cells clipped to a [`Region`], one per site (empty for dropped duplicates and for
/// sites whose cell misses the region), sharing vertices.
///
/// Each cell is a list of rings of indices into [`vertices`](Cells::vertices): its parts,
/// counter-clockwise, then its holes, clockwise (only a polygon region with holes, or a
/// non-convex one, gives several parts or holes). No ring repeats its first vertex, and no two
/// consecutive vertices coincide. Adjacent cells use the same vertex indices along their
/// common edge, so the cells tile the region exactly: their areas sum to the region's area up
/// to rounding.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::voronoi::{Region, Voronoi};
/// let sites = [[1.0, 1.0], [3.0, 1.0], [2.0, 3.0]];
/// let cells = Voronoi::new(&sites)?.cells(&Region::rect([0.0, 0.0], [4.0, 4.0])?);
/// let total: f64 = cells.iter().map(|c| c.area()).sum();
/// assert!((total - 16.0).abs() < 1e-12);
/// assert_eq!(cells.cell(0).centroid().map(|c| c[0] < 2.0), Some(true));
/// # Ok(())
/// # }
/// ```
#[derive(Clone, Debug, Default)]
pub struct Cells {
    vertices: Vec<Point2>,
    ring_vertices: Vec<u32>,
    /// Ring r: `ring_vertices[ring_start[r]..ring_start[r + 1]]`.
    ring_start: Vec<u32>,
    ring_hole: Vec<bool>,
    /// Cell i: rings `cell_rings[i][0]..cell_rings[i][1]`.
    cell_rings: Vec<[u32; 2]>,
}

impl Cells {
    /// The number of cells (the number of sites).
    pub fn len(&self) -> usize {
        self.cell_rings.len()
    }

    /// No sites at all?
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The vertices the rings refer to (rounded coordinates, each point once): first every
    /// Voronoi vertex, numbered as in [`Voronoi::vertices`] (those outside the region are
    /// not used by any ring), then the points where cells meet the region's boundary.
    pub fn vertices(&self) -> &[Point2] {
        &self.vertices
    }

    /// The cell of site `site`.
    ///
    /// # Panics
    /// If `site` is not below [`len`](Self::len).
    pub fn cell(&self, site: u32) -> Cell<'_> {
        assert!((site as usize) < self.len(), "site {site} out of range");
        Cell { cells: self, site }
    }

    /// The cells in site order.
    pub fn iter(&self) -> impl Iterator<Item = Cell<'_>> + '_ {
        (0..self.len() as u32).map(move |site| Cell { cells: self, site })
    }

    fn ring(&self, r: usize) -> &[u32] {
        &self.ring_vertices[self.ring_start[r] as usize..self.ring_start[r + 1] as usize]
    }

    fn push_ring(&mut self, ring: &[u32], hole: bool) {
        self.ring_vertices.extend_from_slice(ring);
        self.ring_start.push(self.ring_vertices.len() as u32);
        self.ring_hole.push(hole);
    }

    /// Rings pushed since `first` are site `s`'s.
    fn end_cell(&mut self, s: u32, first: u32) {
        self.cell_rings[s as usize] = [first, self.ring_hole.len() as u32];
    }

    fn rings_so_far(&self) -> u32 {
        self.ring_hole.len() as u32
    }

    /// Puts the diagram's vertex array (moved or copied) in front of the clip points:
    /// Voronoi vertex c is vertex c of the cells (the unused ones stay: renumbering would
    /// cost a random-access pass over every ring).
    pub(super) fn with_vertices(mut self, mut vertices: Vec<Point2>) -> Cells {
        vertices.append(&mut self.vertices);
        self.vertices = vertices;
        self
    }
}

/// One clipped Voronoi cell: see [`Cells`].
#[derive(Clone, Copy, Debug)]
pub struct Cell<'a> {
    cells: &'a Cells,
    site: u32,
}

impl<'a> Cell<'a> {
    /// The site whose cell this is.
    pub fn site(&self) -> u32 {
        self.site
    }

    fn rings(&self) -> impl Iterator<Item = (&'a [u32], bool)> + 'a {
        let c = self.cells;
        let [a, b] = c.cell_rings[self.site as usize].map(|r| r as usize);
        (a..b).map(move |r| (c.ring(r), c.ring_hole[r]))
    }

    fn coords(&self, ring: &[u32]) -> Vec<Point2> {
        ring.iter()
            .map(|&i| self.cells.vertices[i as usize])
            .collect()
    }

    /// Does the cell miss the region (or is the site a dropped duplicate)?
    pub fn is_empty(&self) -> bool {
        self.rings().next().is_none()
    }

    /// The parts (counter-clockwise rings of vertex indices).
    pub fn part_indices(&self) -> impl Iterator<Item = &'a [u32]> + 'a {
        self.rings().filter(|r| !r.1).map(|r| r.0)
    }

    /// The holes (clockwise rings of vertex indices).
    pub fn hole_indices(&self) -> impl Iterator<Item = &'a [u32]> + 'a {
        self.rings().filter(|r| r.1).map(|r| r.0)
    }

    /// The parts' coordinates, counter-clockwise.
    pub fn parts(&self) -> Vec<Vec<Point2>> {
        self.part_indices().map(|r| self.coords(r)).collect()
    }

    /// The holes' coordinates, clockwise.
    pub fn holes(&self) -> Vec<Vec<Point2>> {
        self.hole_indices().map(|r| self.coords(r)).collect()
    }

    /// The cell as one counter-clockwise polygon, when it is one part without holes.
    pub fn polygon(&self) -> Option<Vec<Point2>> {
        let mut rings = self.rings();
        match (rings.next(), rings.next()) {
            (Some((r, false)), None) => Some(self.coords(r)),
            _ => None,
        }
    }

    /// The cell as polygons: each part (counter-clockwise) with the holes inside it
    /// (clockwise), decided exactly on a hole vertex — GeoJSON's Polygon/MultiPolygon shape.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// use tessera::voronoi::{Region, Voronoi};
    /// let frame = Region::polygon(&[
    ///     vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]],
    ///     vec![[1.0, 1.0], [1.0, 2.0], [2.0, 2.0], [2.0, 1.0]],
    /// ])?;
    /// let cells = Voronoi::new(&[[1.5, 1.5], [3.5, 3.5]])?.cells(&frame);
    /// let polys = cells.cell(0).polygons();
    /// assert_eq!((polys.len(), polys[0].1.len()), (1, 1)); // one part, the hole inside it
    /// # Ok(())
    /// # }
    /// ```
    pub fn polygons(&self) -> Vec<(Vec<Point2>, Vec<Vec<Point2>>)> {
        let mut out: Vec<(Vec<Point2>, Vec<Vec<Point2>>)> =
            self.parts().into_iter().map(|p| (p, Vec::new())).collect();
        for h in self.holes() {
            let k = (0..out.len())
                .find(|&k| h.first().is_some_and(|&q| ring_contains(&out[k].0, q)))
                .unwrap_or(0);
            if let Some(poly) = out.get_mut(k) {
                poly.1.push(h);
            }
        }
        out
    }

    /// The area (rounded), holes subtracted.
    pub fn area(&self) -> f64 {
        self.rings()
            .map(|(r, _)| ring_moments(&self.coords(r)).0)
            .sum()
    }

    /// The centroid (rounded); `None` for an empty cell.
    pub fn centroid(&self) -> Option<Point2> {
        let (mut a, mut x, mut y) = (0.0, 0.0, 0.0);
        for (r, _) in self.rings() {
            let (ar, c) = ring_moments(&self.coords(r));
            a += ar;
            x += ar * c[0];
            y += ar * c[1];
        }
        (a > 0.0).then(|| [x / a, y / a])
    }
}

/// Is `q` inside the ring or on it (exact even–odd crossing test)?
fn ring_contains(ring: &[Point2], q: Point2) -> bool {
    let mut inside = false;
    for i in 0..ring.len() {
        let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
        if (a[1] > q[1]) != (b[1] > q[1]) {
            // The horizontal ray to the right of q crosses the edge when q is on its inner
            // side: left of an upward edge, right of a downward one.
            let o = orient2d(a, b, q);
            if o == Orientation::Collinear {
                return true;
            }
            if (o == Orientation::Ccw) == (b[1] > a[1]) {
                inside = !inside;
            }
        }
    }
    inside
}

/// Signed area and centroid of a ring, computed relative to its first vertex.
pub(crate) fn ring_moments(ring: &[Point2]) -> (f64, Point2) {
    let Some(&o) = ring.first() else {
        return (0.0, [0.0, 0.0]);
    };
    let (mut a2, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for k in 1..ring.len().saturating_sub(1) {
        let (p, q) = (ring[k], ring[k + 1]);
        let (px, py, qx, qy) = (p[0] - o[0], p[1] - o[1], q[0] - o[0], q[1] - o[1]);
        let cross = px * qy - py * qx;
        a2 += cross;
        cx += cross * (px + qx);
        cy += cross * (py + qy);
    }
    if a2 == 0.0 {
        return (0.0, o);
    }
    (a2 * 0.5, [o[0] + cx / (3.0 * a2), o[1] + cy / (3.0 * a2)])
}

/// The hash maps of the clipping, keyed by labels and coordinate bits. They are only looked
/// up, never iterated, so the hasher changes no result; input crafted to collide would cost
/// time, never correctness.
type Map<K, V> = HashMap<K, V, BuildHasherDefault<Mix>>;

/// A multiply–rotate hasher (as rustc's Fx) for the small integer keys of [`Map`]: much
/// cheaper than the default SipHash on the label keys of every clipped vertex.
#[derive(Default)]
struct Mix(u64);

impl Mix {
    #[inline]
    fn add(&mut self, x: u64) {
        self.0 = (self.0.rotate_left(5) ^ x).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}

impl Hasher for Mix {
    #[inline]
    fn finish(&self) -> u64 {
        // Spread the high bits down: the table indexes with the low ones.
        self.0 ^ (self.0 >> 29)
    }

    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut word = [0u8; 8];
            word[..chunk.len()].copy_from_slice(chunk);
            self.add(u64::from_le_bytes(word));
        }
    }

    #[inline]
    fn write_u8(&mut self, x: u8) {
        self.add(u64::from(x));
    }

    #[inline]
    fn write_u32(&mut self, x: u32) {
        self.add(u64::from(x));
    }

    #[inline]
    fn write_u64(&mut self, x: u64) {
        self.add(x);
    }

    #[inline]
    fn write_usize(&mut self, x: usize) {
        self.add(x as u64);
    }

    #[inline]
    fn write_isize(&mut self, x: isize) {
        self.add(x as u64);
    }
}

/// Assigns vertex indices to keys and coordinates to new vertices.
struct Builder<'a> {
    vor: &'a Voronoi,
    region: &'a [Point2],
    /// The cells, with only the clip points in `cells.vertices` (vertex `nv + j` is clip
    /// point `j`) until [`Cells::with_vertices`] puts the Voronoi vertices in front.
    cells: Cells,
    nv: u32,
    of_corner: Vec<u32>,
    of_cross: Map<Key, u32>,
    /// Vertices of clipped cells by coordinates (bit patterns).
    at_point: Map<(u64, u64), u32>,
    /// With the fast polygon path: the cells kept unclipped.
    inside: Option<Inside<'a>>,
}

/// The cells a polygon region keeps unclipped: their rings are the first `ring_vertices` of
/// the cells' ring vertices, and none of their vertices is in a marked cell of `grid`.
struct Inside<'a> {
    grid: BoundaryGrid<'a>,
    ring_vertices: usize,
    /// Their vertices by coordinates, built when first needed.
    at_point: Option<Map<(u64, u64), u32>>,
    /// How many cells are inside, outside, and to clip (hull sites included).
    sides: [usize; 3],
}

impl<'a> Builder<'a> {
    fn new(vor: &'a Voronoi, region: &'a [Point2]) -> Builder<'a> {
        let mut cells = Cells::default();
        cells.ring_start.push(0);
        cells.cell_rings = vec![[0, 0]; vor.points.len()];
        Builder {
            vor,
            region,
            cells,
            nv: vor.vertices.len() as u32,
            of_corner: vec![NONE; region.len()],
            of_cross: Map::default(),
            at_point: Map::default(),
            inside: None,
        }
    }

    /// A Voronoi vertex of an unclipped cell at exactly `p`, if any. Clipping every cell
    /// would have registered them all ([`register_vertices`](Self::register_vertices)), so a
    /// clip point rounding onto one takes its index; registering them here instead, only
    /// when a clip point might, keeps the unclipped cells' cost at nothing. Their vertices
    /// all lie in unmarked grid cells (each in its cell's box, whose block is unmarked), so
    /// a point in a marked one (every clip point whose rounding error is below the marking's
    /// margin) is none of them.
    fn unclipped_vertex_at(&mut self, p: Point2) -> Option<u32> {
        let inside = self.inside.as_mut()?;
        if inside.grid.is_marked(p) {
            return None;
        }
        let ring = &self.cells.ring_vertices[..inside.ring_vertices];
        let vertices = &self.vor.vertices;
        let map = inside.at_point.get_or_insert_with(|| {
            let mut map = Map::default();
            for &c in ring {
                let q = vertices[c as usize];
                map.entry((q[0].to_bits(), q[1].to_bits())).or_insert(c);
            }
            map
        });
        map.get(&(p[0].to_bits(), p[1].to_bits())).copied()
    }

    /// Claims the coordinates of Voronoi vertices that clipped cells may use, before any
    /// clip point: a clip point rounding onto one of them then takes its index whichever
    /// cell comes first, so no edge has zero length and neighbours share the index.
    fn register_vertices(&mut self, vertices: impl Iterator<Item = u32>) {
        for c in vertices {
            let p = self.vor.vertices[c as usize];
            self.at_point
                .entry((p[0].to_bits(), p[1].to_bits()))
                .or_insert(c);
        }
    }

    /// The vertex index of key `k` (used by cells that need no clipping: Voronoi vertices).
    fn index(&mut self, k: Key) -> u32 {
        if let Key::Vertex(c) = k {
            return self.vertex_index(c);
        }
        let next = self.nv + self.cells.vertices.len() as u32;
        let slot = match k {
            Key::Corner(i) => self.of_corner[i as usize],
            _ => self.of_cross.get(&k).copied().unwrap_or(NONE),
        };
        if slot != NONE {
            return slot;
        }
        let p = self.coordinates(k);
        self.cells.vertices.push(p);
        match k {
            Key::Corner(i) => self.of_corner[i as usize] = next,
            _ => {
                self.of_cross.insert(k, next);
            }
        }
        next
    }

    /// The index of Voronoi vertex `c`: itself.
    #[inline]
    fn vertex_index(&mut self, c: u32) -> u32 {
        c
    }

    /// [`index`](Self::index) for clipped cells: distinct keys whose rounded coordinates
    /// coincide (points a rounding error apart) share one index, so no edge has zero length.
    fn clipped_index(&mut self, k: Key) -> u32 {
        let known = match k {
            Key::Vertex(c) => c,
            Key::Corner(i) => self.of_corner[i as usize],
            Key::Cross(..) => self.of_cross.get(&k).copied().unwrap_or(NONE),
        };
        let p = if known == NONE {
            self.coordinates(k)
        } else if known < self.nv {
            self.vor.vertices[known as usize]
        } else {
            self.cells.vertices[(known - self.nv) as usize]
        };
        let bits = (p[0].to_bits(), p[1].to_bits());
        let i = match self.at_point.get(&bits) {
            Some(&i) if known == NONE => i,
            None if known == NONE => match self.unclipped_vertex_at(p) {
                Some(c) => c,
                None => self.index(k),
            },
            _ => self.index(k),
        };
        match k {
            Key::Vertex(_) => {}
            Key::Corner(j) => self.of_corner[j as usize] = i,
            Key::Cross(..) => {
                self.of_cross.insert(k, i);
            }
        }
        self.at_point.entry(bits).or_insert(i);
        i
    }

    fn coordinates(&self, k: Key) -> Point2 {
        match k {
            Key::Vertex(c) => self.vor.vertices[c as usize],
            Key::Corner(i) => self.region[i as usize],
            Key::Cross(a, b, i, j) => cross_point(
                self.vor.points[a as usize],
                self.vor.points[b as usize],
                self.region[i as usize],
                self.region[j as usize],
            ),
        }
    }

    /// Appends a clipped ring (keys in order), without repeated vertices; false when fewer
    /// than 3 remain.
    fn push_clipped(&mut self, keys: &[Key], hole: bool) -> bool {
        let mut idx: Vec<u32> = keys.iter().map(|&k| self.clipped_index(k)).collect();
        if !simplify(&mut idx) {
            return false;
        }
        self.cells.push_ring(&idx, hole);
        true
    }
}

/// Removes repeated vertices and spikes (`x, y, x`: two edges that cancel) from a ring of
/// vertex indices; false when fewer than 3 vertices remain. Both come from distinct exact
/// points that round to one: near-cocircular sites put many Voronoi vertices within a
/// rounding error of each other.
fn simplify(ring: &mut Vec<u32>) -> bool {
    // In place: `w` is the length of the kept prefix.
    let mut w = 0;
    for r in 0..ring.len() {
        let i = ring[r];
        if w >= 1 && ring[w - 1] == i {
            continue;
        }
        if w >= 2 && ring[w - 2] == i {
            w -= 1;
            continue;
        }
        ring[w] = i;
        w += 1;
    }
    ring.truncate(w);
    // The same at the seam, where the ring closes.
    loop {
        let n = ring.len();
        if n >= 2 && ring[0] == ring[n - 1] {
            ring.pop();
        } else if n >= 3 && ring[n - 2] == ring[0] {
            ring.truncate(n - 2);
        } else if n >= 3 && ring[1] == ring[n - 1] {
            ring.remove(0);
            ring.pop();
        } else {
            break;
        }
    }
    ring.len() >= 3
}

/// Where the bisector of `a` and `b` crosses the line `u v` (rounded; symmetric in `a`, `b`).
/// The point is `u + t (v − u)` with `t = ((a − u)·d + (b − u)·d) / (2 (v − u)·d)`, `d = b − a`.
/// Differences of subnormal numbers are exact, and power-of-two scalings (exact) keep every
/// product in range; near the ends of the range the differences are halved first (uniformly,
/// so `t` is unchanged); components too far apart for floats take the exact quotient. The
/// same `t` comes out at 1e±300 as at 1.
fn cross_point(a: Point2, b: Point2, u: Point2, v: Point2) -> Point2 {
    let big = |p: Point2| p[0].abs().max(p[1].abs());
    // Halved (uniformly within each group: `t` is a ratio in both) only where a difference
    // could overflow, as halving would round subnormal coordinates.
    let halve = |ps: &[Point2]| {
        if ps.iter().any(|&p| big(p) > f64::MAX / 4.0) {
            0.5
        } else {
            1.0
        }
    };
    let (kd, k) = (halve(&[a, b]), halve(&[a, b, u, v]));
    let sub = |p: Point2, q: Point2, k: f64| [p[0] * k - q[0] * k, p[1] * k - q[1] * k];
    let (p, q, d, e) = (sub(a, u, k), sub(b, u, k), sub(b, a, kd), sub(v, u, k));
    let [d1, d2] = unit_scale(big(d));
    let [w1, w2] = unit_scale(big(p).max(big(q)).max(big(e)));
    let d = d.map(|x| x * d1 * d2);
    let (ps, qs, es) = (
        p.map(|x| x * w1 * w2),
        q.map(|x| x * w1 * w2),
        e.map(|x| x * w1 * w2),
    );
    // Every non-zero scaled component at least 2^-300 of its vector's largest: no product
    // underflows. Otherwise (components over 300 binary orders apart) the exact quotient.
    let fine = |x: Point2| x.iter().all(|&c| c == 0.0 || c.abs() >= 1e-90);
    let t = if fine(d) && fine(ps) && fine(qs) && fine(es) {
        let dot = |x: Point2| x[0] * d[0] + x[1] * d[1];
        (dot(ps) + dot(qs)) * 0.5 / dot(es)
    } else {
        crate::predicates::cross_parameter(a, b, u, v)
    };
    let back = 1.0 / k;
    [u[0] + back * (t * e[0]), u[1] + back * (t * e[1])]
}

/// The cells clipped to `region`, with only the clip points as vertices: see
/// [`Cells::with_vertices`].
pub(super) fn cells(vor: &Voronoi, region: &Region) -> Cells {
    cells_with(vor, region, true)
}

/// [`cells`] with every cell of a polygon region clipped (no fast path): the tests' oracle.
pub(super) fn cells_all_clipped(vor: &Voronoi, region: &Region) -> Cells {
    cells_with(vor, region, false)
}

/// [`cells`], with or without the polygon fast path (`fast`).
fn cells_with(vor: &Voronoi, region: &Region, fast: bool) -> Cells {
    if region.is_convex() {
        convex_cells(vor, &region.points).cells
    } else {
        polygon_cells(vor, region, fast).cells
    }
}

/// How many cells a polygon region's fast path finds inside, outside, and to clip.
pub(super) fn polygon_sides(vor: &Voronoi, region: &Region) -> [usize; 3] {
    if region.is_convex() {
        return [0; 3];
    }
    match polygon_cells(vor, region, true).inside {
        Some(inside) => inside.sides,
        None => [0, 0, vor.points.len()],
    }
}

/// The cells clipped to a strictly convex counter-clockwise polygon.
fn convex_cells<'a>(vor: &'a Voronoi, k: &'a [Point2]) -> Builder<'a> {
    let m = k.len() as u32;
    let kline = |j: u32| Line::Through(k[j as usize], k[((j + 1) % m) as usize]);
    // Voronoi vertices strictly inside the region: cells made of them need no clipping.
    let tris = vor.tri.triangles();
    // (every triangle of a vertex's group: a group can hold circumcentres a rounding apart).
    // A float filter settles almost all; the rest go through the exact predicates.
    let rect = is_rect(k);
    let sure: Vec<bool> = vor
        .vertices
        .iter()
        .zip(&vor.vertex_error)
        .map(|(&c, &e)| match rect {
            Some((lo, hi)) => surely_inside_rect(c, e, lo, hi),
            None => surely_inside_convex(c, e, k),
        })
        .collect();
    let mut inside = vec![true; sure.len()];
    for (t, tr) in tris.iter().enumerate() {
        let c = vor.vertex_of_triangle(t as u32) as usize;
        if !sure[c] {
            let [a, b, d] = tr.map(|i| vor.points[i as usize]);
            let (l1, l2) = (Line::Bisector(a, b), Line::Bisector(a, d));
            inside[c] =
                inside[c] && (0..m).all(|j| line_side(l1, l2, kline(j)) == Ordering::Greater);
        }
    }
    let start = Poly {
        v: (0..m).map(V::Corner).collect(),
        e: (0..m).map(|j| L::Clip(j, (j + 1) % m)).collect(),
    };
    // Claims: each site is handled by the first piece of the triangle list that meets it.
    let claimed: Vec<AtomicBool> = kept_sites(vor)
        .iter()
        .map(|&kept| AtomicBool::new(!kept))
        .collect();
    let pieces = star_rings(vor, &inside, &claimed, false);
    let mut b = Builder::new(vor, k);
    // Vertices the float filter could not place surely inside: those near the boundary.
    b.register_vertices((0..sure.len() as u32).filter(|&c| !sure[c as usize]));
    let mut clipper = Clipper::new(vor, k);
    let mut clip = |b: &mut Builder, s: u32, from: u32| {
        let first_ring = b.cells.rings_so_far();
        clipper.set_site(s, from);
        let mut poly = start.clone();
        if clipper.clip_cell(&mut poly) && poly.v.len() >= 3 {
            let keys: Vec<Key> = clipper.keyed(&poly).iter().map(|k| k.0).collect();
            b.push_clipped(&keys, false);
        }
        b.cells.end_cell(s, first_ring);
    };
    // A site met by two threads at once may be in two pieces: the first one listed keeps
    // it (the other's ring stays unused).
    let mut done = vec![0u64; vor.points.len().div_ceil(64)];
    let mut first_time = |s: u32| {
        let (word, bit) = (s as usize / 64, 1u64 << (s % 64));
        let fresh = done[word] & bit == 0;
        done[word] |= bit;
        fresh
    };
    let clipped: usize = pieces.iter().map(|p| p.slow.len()).sum();
    let mut pieces = pieces.into_iter();
    if let Some(piece) = pieces.next() {
        // The first piece's rings become the cells' (one piece with one thread: no copy).
        let cells = &mut b.cells;
        cells.ring_vertices = piece.ring;
        cells.ring_start = piece.starts;
        cells.ring_hole = vec![false; piece.sites.len()];
        let r = cells.ring_hole.len();
        cells.ring_hole.reserve(r / 2 + 8 * clipped + 8);
        cells.ring_start.reserve(r / 2 + 8 * clipped + 8);
        cells.ring_vertices.reserve(r + 8 * clipped + 8);
        for (i, &s) in piece.sites.iter().enumerate() {
            if first_time(s) {
                cells.cell_rings[s as usize] = [i as u32, i as u32 + 1];
            }
        }
        let rest: Vec<StarRings> = std::iter::once(StarRings {
            sites: Vec::new(),
            starts: vec![0],
            ring: Vec::new(),
            empty: piece.empty,
            slow: piece.slow,
            ..StarRings::default()
        })
        .chain(pieces)
        .collect();
        for piece in &rest {
            // The other pieces' rings go in whole: one copy, offsets shifted.
            let (base, first) = (b.cells.ring_vertices.len() as u32, b.cells.rings_so_far());
            b.cells.ring_vertices.extend_from_slice(&piece.ring);
            b.cells
                .ring_start
                .extend(piece.starts[1..].iter().map(|&x| x + base));
            b.cells
                .ring_hole
                .resize((first as usize) + piece.sites.len(), false);
            for (i, &s) in piece.sites.iter().enumerate() {
                if first_time(s) {
                    let r = first + i as u32;
                    b.cells.cell_rings[s as usize] = [r, r + 1];
                }
            }
            for &s in &piece.empty {
                first_time(s);
            }
            for &(s, from) in &piece.slow {
                if first_time(s) {
                    clip(&mut b, s, from);
                }
            }
        }
    }
    // Sites in no triangle (collinear input): clipped from their line neighbours.
    for s in 0..vor.points.len() as u32 {
        if !claimed[s as usize].load(AtomicOrdering::Relaxed) {
            clip(&mut b, s, NONE);
        }
    }
    b
}

/// The cells of interior sites whose Voronoi vertices are all inside (their rings of vertex
/// indices, with boxes containing the exact cells if `boxes`), and the other sites met, for
/// clipping; over pieces of the triangle list, on every core with the `parallel` feature.
fn star_rings(
    vor: &Voronoi,
    inside: &[bool],
    claimed: &[AtomicBool],
    boxes: bool,
) -> Vec<StarRings> {
    let nt = vor.tri.triangles().len();
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        // A few pieces per thread, for balance; one with one thread, so nothing is copied.
        let threads = rayon::current_num_threads();
        let piece = if threads > 1 {
            nt.div_ceil(4 * threads).max(1 << 15)
        } else {
            nt.max(1)
        };
        let count = nt.div_ceil(piece).max(1);
        (0..count)
            .into_par_iter()
            .map(|i| {
                let triangles = i * piece..((i + 1) * piece).min(nt);
                star_rings_of(vor, inside, claimed, triangles, boxes)
            })
            .collect()
    }
    #[cfg(not(feature = "parallel"))]
    {
        vec![star_rings_of(vor, inside, claimed, 0..nt, boxes)]
    }
}

/// What [`star_rings`] gives for one piece of the triangle list.
#[derive(Default)]
struct StarRings {
    sites: Vec<u32>,
    /// Ring of `sites[i]`: `ring[starts[i]..starts[i + 1]]`.
    starts: Vec<u32>,
    ring: Vec<u32>,
    /// Sites whose ring collapsed (all their vertices rounded to fewer than 3 points).
    empty: Vec<u32>,
    /// Sites to clip, each with a half-edge leaving it.
    slow: Vec<(u32, u32)>,
    /// When asked for: a box `[lo, hi]` containing the exact cell of each of `sites`, and of
    /// each of `empty`.
    boxes: Vec<[Point2; 2]>,
    empty_boxes: Vec<[Point2; 2]>,
}

fn star_rings_of(
    vor: &Voronoi,
    inside: &[bool],
    claimed: &[AtomicBool],
    triangles: std::ops::Range<usize>,
    boxes: bool,
) -> StarRings {
    let tris = vor.tri.triangles();
    let he = vor.tri.halfedges();
    let prev = |e: u32| if e % 3 == 0 { e + 2 } else { e - 1 };
    // About one new site per two triangles, six vertices each.
    let mut out = StarRings {
        sites: Vec::with_capacity(triangles.len() / 2 + 8),
        starts: Vec::with_capacity(triangles.len() / 2 + 9),
        ring: Vec::with_capacity(3 * triangles.len() + 64),
        empty: Vec::new(),
        slow: Vec::new(),
        boxes: Vec::with_capacity(if boxes { triangles.len() / 2 + 8 } else { 0 }),
        empty_boxes: Vec::new(),
    };
    out.starts.push(0);
    // Sites in the order the triangles meet them: the triangles follow the Delaunay build's
    // space-filling order, so the walks stay in cache (input order would not).
    let mut pending =
        triangles.flat_map(|t| (0..3).map(move |c| (tris[t][c], 3 * t as u32 + c as u32)));
    // The star walks are chains of dependent loads: run LANES of them side by side so the
    // memory system serves several at once (which is also why the claims are a plain load
    // and store, not a read-modify-write: that would be a fence between the lanes' loads;
    // two threads racing for one site both handle it, and the assembly keeps one).
    const LANES: usize = 8;
    let mut lanes: Vec<Lane> = (0..LANES).map(|_| Lane::default()).collect();
    let mut exhausted = false;
    while !exhausted {
        let mut used = 0;
        while used < LANES {
            let Some((s, from)) = pending.next() else {
                exhausted = true;
                break;
            };
            let flag = &claimed[s as usize];
            if flag.load(AtomicOrdering::Relaxed) {
                continue;
            }
            flag.store(true, AtomicOrdering::Relaxed);
            let lane = &mut lanes[used];
            lane.site = s;
            lane.from = from;
            lane.e = from;
            lane.ring.clear();
            lane.fast = true;
            lane.walking = true;
            used += 1;
        }
        let mut steps = 0;
        loop {
            let mut any = false;
            for lane in &mut lanes[..used] {
                if !lane.walking {
                    continue;
                }
                let c = vor.vertex_of_triangle(lane.e / 3);
                lane.fast &= inside[c as usize];
                if lane.ring.last() != Some(&c) {
                    lane.ring.push(c);
                }
                let e = he[prev(lane.e) as usize];
                // Reaching the hull: the cell is unbounded and needs clipping.
                lane.fast &= e != NONE;
                lane.walking = e != lane.from && e != NONE;
                lane.e = e;
                any |= lane.walking;
            }
            steps += 1;
            if !any || steps > he.len() {
                break;
            }
        }
        for lane in &mut lanes[..used] {
            if !lane.fast {
                out.slow.push((lane.site, lane.from));
                continue;
            }
            let ring = &mut lane.ring;
            // Before `simplify`, which may drop a spike's tip: the exact cell reaches it.
            let cell_box = boxes.then(|| ring_box(vor, ring));
            // Only groups formed by rounding can make spikes; exact groups are contiguous.
            if vor.rounded {
                simplify(ring);
            } else if ring.len() > 1 && ring.first() == ring.last() {
                ring.pop();
            }
            if ring.len() < 3 {
                out.empty.push(lane.site);
                out.empty_boxes.extend(cell_box);
                continue;
            }
            out.sites.push(lane.site);
            out.boxes.extend(cell_box);
            out.ring.extend_from_slice(ring);
            out.starts.push(out.ring.len() as u32);
        }
    }
    out
}

/// A box containing the exact cell whose Voronoi vertices (each one at least once) are
/// `ring`: the cell is the convex hull of its vertices' exact circumcentres, each within
/// `vertex_error` (per coordinate) of the rounded vertex, so the box of the rounded vertices
/// grown by the largest error contains it. The growth is rounded outwards by one float step
/// ([`down`], [`up`]). Infinite or NaN when a vertex is (the caller then clips the cell).
fn ring_box(vor: &Voronoi, ring: &[u32]) -> [Point2; 2] {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    let mut error = 0.0f64;
    for &c in ring {
        let p = vor.vertices[c as usize];
        for k in 0..2 {
            // NaN sticks (`min`/`max` would drop it).
            lo[k] = if p[k] < lo[k] || p[k].is_nan() {
                p[k]
            } else {
                lo[k]
            };
            hi[k] = if p[k] > hi[k] || p[k].is_nan() {
                p[k]
            } else {
                hi[k]
            };
        }
        let e = vor.vertex_error[c as usize];
        error = if e > error || e.is_nan() { e } else { error };
    }
    [
        [down(lo[0] - error), down(lo[1] - error)],
        [up(hi[0] + error), up(hi[1] + error)],
    ]
}

/// One star walk of [`convex_cells`].
#[derive(Default)]
struct Lane {
    site: u32,
    from: u32,
    e: u32,
    ring: Vec<u32>,
    /// All vertices so far inside, and no hull edge met.
    fast: bool,
    walking: bool,
}

/// The corners of an axis-parallel rectangle given counter-clockwise from its lowest-left.
fn is_rect(k: &[Point2]) -> Option<(Point2, Point2)> {
    match k {
        [a, b, c, d] if a[1] == b[1] && b[0] == c[0] && c[1] == d[1] && d[0] == a[0] => {
            (a[0] < c[0] && a[1] < c[1]).then_some((*a, *c))
        }
        _ => None,
    }
}

/// Which sites have a cell: all but the dropped copies of duplicates.
fn kept_sites(vor: &Voronoi) -> Vec<bool> {
    let mut kept = vec![true; vor.points.len()];
    for d in vor.tri.duplicates() {
        kept[d[0] as usize] = false;
    }
    kept
}

/// The cells clipped to a polygon (holes allowed). With `fast`, every bounded cell whose
/// box is certainly inside the region keeps its Voronoi vertex ring as is, and every cell
/// certainly outside is empty ([`BoundaryGrid`]); the others are clipped triangle by triangle
/// of the region's triangulation, then glued.
fn polygon_cells<'a>(vor: &'a Voronoi, region: &'a Region, fast: bool) -> Builder<'a> {
    let r = &region.points;
    let n = vor.points.len();
    let mut b = Builder::new(vor, r);
    // Where each cell lies, and a box containing it (the whole plane for cells to clip).
    let whole = [[f64::NEG_INFINITY; 2], [f64::INFINITY; 2]];
    let mut at = vec![
        SiteState {
            bbox: whole,
            walk: u32::MAX,
            side: Side::Near,
        };
        n
    ];
    // A box with a NaN (from a vertex beyond f64) would fail every overlap test.
    let usable = |b: [Point2; 2]| {
        if b.iter().flatten().any(|v| v.is_nan()) {
            whole
        } else {
            b
        }
    };
    let lengths: Vec<usize> = region.rings.iter().map(Vec::len).collect();
    let grid = fast.then(|| BoundaryGrid::new(r, &lengths, n)).flatten();
    if let Some(mut grid) = grid {
        let claimed: Vec<AtomicBool> = kept_sites(vor)
            .iter()
            .map(|&kept| AtomicBool::new(!kept))
            .collect();
        let all = vec![true; vor.vertices.len()];
        // As in `convex_cells`: the first piece listed that meets a site decides it.
        let mut done = vec![0u64; n.div_ceil(64)];
        let mut first_time = |s: u32| {
            let (word, bit) = (s as usize / 64, 1u64 << (s % 64));
            let fresh = done[word] & bit == 0;
            done[word] |= bit;
            fresh
        };
        for piece in star_rings(vor, &all, &claimed, true) {
            for (i, &s) in piece.sites.iter().enumerate() {
                if !first_time(s) {
                    continue;
                }
                let [lo, hi] = piece.boxes[i];
                let state = &mut at[s as usize];
                state.side = grid.classify(vor.points[s as usize], lo, hi);
                state.bbox = usable([lo, hi]);
                if state.side == Side::Inside {
                    let ring = &piece.ring[piece.starts[i] as usize..piece.starts[i + 1] as usize];
                    let first = b.cells.rings_so_far();
                    b.cells.push_ring(ring, false);
                    b.cells.end_cell(s, first);
                }
            }
            for (i, &s) in piece.empty.iter().enumerate() {
                if first_time(s) {
                    let [lo, hi] = piece.empty_boxes[i];
                    // Inside or outside, a collapsed ring is an empty cell; near the
                    // boundary, clipping may leave a sliver.
                    let state = &mut at[s as usize];
                    state.side = grid.classify(vor.points[s as usize], lo, hi);
                    state.bbox = usable([lo, hi]);
                }
            }
        }
        let mut sides = [0; 3];
        for state in &at {
            sides[state.side as usize] += 1;
        }
        b.inside = Some(Inside {
            grid,
            ring_vertices: b.cells.ring_vertices.len(),
            at_point: None,
            sides,
        });
    }
    // Walks start from a kept site (a dropped duplicate has no neighbours).
    let kept = kept_sites(vor);
    let mut prev_first = kept.iter().position(|&k| k).unwrap_or(0) as u32;
    let mut clipper = Clipper::new(vor, r);
    // (site, piece) for every triangle and every cell meeting it with positive area.
    let mut pieces: Vec<(u32, Vec<(Key, L)>)> = Vec::new();
    let mut queue: Vec<u32> = Vec::new();
    let mut star: Vec<Neighbour> = Vec::new();
    let incident = vor.tri.incident_halfedges();
    let from = |s: u32| incident.get(s as usize).copied().unwrap_or(NONE);
    // Region points given twice (rings touching, holes bridged at a shared vertex) are one
    // label: the two triangles along a diagonal then name it alike, so the glue cancels it.
    let mut first_at: Map<(u64, u64), u32> = Map::default();
    let canon: Vec<u32> = (0..r.len() as u32)
        .map(|i| {
            // + 0.0 makes -0.0 into 0.0: the same point.
            let p = r[i as usize];
            *first_at
                .entry(((p[0] + 0.0).to_bits(), (p[1] + 0.0).to_bits()))
                .or_insert(i)
        })
        .collect();
    // Per triangle, a walk over the Delaunay graph from the cell of a corner through the
    // cells that meet the triangle (they form a connected set: they tile it). The walk
    // without the fast path expands exactly the cells whose clip is not empty. With it,
    // it expands every cell not outside whose box meets the triangle's box: a superset,
    // as a cell meeting the triangle has its box meet the triangle's, and an outside cell
    // meets no point of the region. So it still reaches every cell to clip that meets the
    // triangle, and clips it exactly as before: the same pieces, in the same order.
    for (ti, t) in region.triangles.iter().enumerate() {
        let t = t.map(|i| canon[i as usize]);
        let corners = t.map(|i| r[i as usize]);
        let (mut tlo, mut thi) = (corners[0], corners[0]);
        for p in &corners[1..] {
            for k in 0..2 {
                tlo[k] = tlo[k].min(p[k]);
                thi[k] = thi[k].max(p[k]);
            }
        }
        let start = Poly {
            v: t.iter().map(|&i| V::Corner(i)).collect(),
            e: (0..3).map(|k| L::Clip(t[k], t[(k + 1) % 3])).collect(),
        };
        let first = nearest_site(vor, corners[0], prev_first, from, &mut star);
        prev_first = first;
        queue.clear();
        queue.push(first);
        at[first as usize].walk = ti as u32;
        while let Some(s) = queue.pop() {
            let [lo, hi] = at[s as usize].bbox;
            let meets = lo[0] <= thi[0]
                && tlo[0] <= hi[0]
                && lo[1] <= thi[1]
                && tlo[1] <= hi[1]
                && !surely_apart(lo, hi, corners);
            match at[s as usize].side {
                Side::Outside => continue,
                Side::Inside if !meets => continue,
                Side::Inside => {}
                Side::Near => {
                    if !meets {
                        continue;
                    }
                    clipper.set_site(s, from(s));
                    let mut poly = start.clone();
                    if !clipper.clip_cell(&mut poly) {
                        continue;
                    }
                    if poly.v.len() >= 3 {
                        let keyed = clipper.keyed(&poly);
                        if keyed.len() >= 3 {
                            pieces.push((s, keyed));
                        }
                    }
                }
            }
            vor.star(s, from(s), &mut star);
            for n in &star {
                let state = &mut at[n.site as usize];
                if state.walk != ti as u32 {
                    state.walk = ti as u32;
                    queue.push(n.site);
                }
            }
        }
    }
    pieces.sort_by_key(|p| p.0);
    b.register_vertices(pieces.iter().flat_map(|p| {
        p.1.iter().filter_map(|&(k, _)| match k {
            Key::Vertex(c) => Some(c),
            _ => None,
        })
    }));
    for cell in pieces.chunk_by(|p, q| p.0 == q.0) {
        let first_ring = b.cells.rings_so_far();
        glue(&mut b, cell);
        b.cells.end_cell(cell[0].0, first_ring);
    }
    b
}

/// What [`polygon_cells`] knows of one site, in one place: the walks read all of it for each
/// site they meet, in no spatial order (sites are in input order), so one cache line each.
#[derive(Clone, Copy)]
struct SiteState {
    /// Contains the exact cell.
    bbox: [Point2; 2],
    /// The last triangle whose walk met the site.
    walk: u32,
    side: Side,
}

/// A site nearest to `q` (its closed cell contains `q`): the greedy walk over the Delaunay
/// graph from site `start`, moving while a neighbour is strictly nearer (exact distance
/// comparisons). On a Delaunay graph a site no neighbour beats is a nearest one. Each step
/// brings the walk strictly nearer, so it ends.
fn nearest_site(
    vor: &Voronoi,
    q: Point2,
    start: u32,
    from: impl Fn(u32) -> u32,
    star: &mut Vec<Neighbour>,
) -> u32 {
    let mut s = start;
    loop {
        vor.star(s, from(s), star);
        let here = vor.points[s as usize];
        let nearer = star
            .iter()
            .map(|n| n.site)
            .find(|&u| cmp_dist2(q, vor.points[u as usize], q, here) == Ordering::Less);
        match nearer {
            Some(u) => s = u,
            None => return s,
        }
    }
}

/// Glues the pieces of one cell along the diagonals they share and appends its rings.
fn glue(b: &mut Builder, pieces: &[(u32, Vec<(Key, L)>)]) {
    // Directed edges: (piece, position); edge (p, k) runs from pieces[p][k] to the next vertex.
    let edge = |p: usize, k: usize| -> (Key, Key, L) {
        let ring = &pieces[p].1;
        (ring[k].0, ring[(k + 1) % ring.len()].0, ring[k].1.key())
    };
    let total: usize = pieces.iter().map(|p| p.1.len()).sum();
    // The region edges of the pieces by their ends: a table for many, a list searched from
    // its end for few (most cells: one piece, or two), where hashing would cost more. For
    // ends listed twice the last one counts, in both.
    type Ends = (Key, Key, L);
    let mut by_ends: Map<Ends, (usize, usize)> = Map::default();
    let mut listed: Vec<(Ends, (usize, usize))> = Vec::new();
    let few = total <= 32;
    for (p, piece) in pieces.iter().enumerate() {
        for k in 0..piece.1.len() {
            if matches!(piece.1[k].1, L::Clip(..)) {
                if few {
                    listed.push((edge(p, k), (p, k)));
                } else {
                    by_ends.insert(edge(p, k), (p, k));
                }
            }
        }
    }
    let twin = |p: usize, k: usize| -> Option<(usize, usize)> {
        let (a, z, l) = edge(p, k);
        if !matches!(l, L::Clip(..)) {
            None
        } else if few {
            let want = (z, a, l);
            listed.iter().rev().find(|e| e.0 == want).map(|e| e.1)
        } else {
            by_ends.get(&(z, a, l)).copied()
        }
    };
    let succ = |(p, k): (usize, usize)| (p, (k + 1) % pieces[p].1.len());
    // The edge that follows (p, k) on the glued boundary: the next one of its piece, or, where
    // that one is glued away, the one after its twin, and so on around the vertex.
    let next = |e: (usize, usize)| -> (usize, usize) {
        let mut f = succ(e);
        for _ in 0..total {
            match twin(f.0, f.1) {
                Some(t) => f = succ(t),
                None => break,
            }
        }
        f
    };
    let mut seen: Vec<Vec<bool>> = pieces.iter().map(|p| vec![false; p.1.len()]).collect();
    let mut rings: Vec<(Vec<(Key, L)>, f64)> = Vec::new();
    for p in 0..pieces.len() {
        for k in 0..pieces[p].1.len() {
            if seen[p][k] || twin(p, k).is_some() {
                continue;
            }
            let mut ring: Vec<(Key, L)> = Vec::new();
            let mut e = (p, k);
            for _ in 0..=total {
                if seen[e.0][e.1] {
                    break;
                }
                seen[e.0][e.1] = true;
                ring.push(pieces[e.0].1[e.1]);
                e = next(e);
            }
            // Where the boundary goes straight on along one line, a glued diagonal crossed it:
            // not a vertex of the cell. Region corners stay even there, as the neighbour
            // across has them too (the region's boundary touches the edge there).
            let m = ring.len();
            let keep: Vec<(Key, L)> = (0..m)
                .filter(|&i| {
                    matches!(ring[i].0, Key::Corner(_))
                        || ring[(i + m - 1) % m].1.key() != ring[i].1.key()
                })
                .map(|i| ring[i])
                .collect();
            if keep.len() >= 3 {
                let pts: Vec<Point2> = keep.iter().map(|&(key, _)| b.coordinates(key)).collect();
                let area = ring_moments(&pts).0;
                rings.push((keep, area));
            }
        }
    }
    // Parts first, then holes.
    for hole in [false, true] {
        for (ring, area) in &rings {
            if (*area < 0.0) == hole && *area != 0.0 {
                let keys: Vec<Key> = ring.iter().map(|k| k.0).collect();
                b.push_clipped(&keys, hole);
            }
        }
    }
}

/// Lloyd's relaxation: `iterations` times, move every site to the centroid of its cell clipped
/// to `region` (sites whose cell is empty stay). Converges towards a centroidal Voronoi
/// tessellation: evenly spread sites.
///
/// # Errors
/// As [`Voronoi::new`]; a merge of sites into fewer than 2 distinct ones.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::voronoi::{lloyd, Region};
/// let region = Region::rect([0.0, 0.0], [1.0, 1.0])?;
/// let start = [[0.1, 0.1], [0.2, 0.15], [0.15, 0.3], [0.9, 0.9]];
/// let relaxed = lloyd(&start, &region, 20)?;
/// assert!(relaxed.iter().all(|p| (0.0..=1.0).contains(&p[0]) && (0.0..=1.0).contains(&p[1])));
/// # Ok(())
/// # }
/// ```
pub fn lloyd(sites: &[Point2], region: &Region, iterations: usize) -> Result<Vec<Point2>, Error> {
    let mut current = sites.to_vec();
    for _ in 0..iterations {
        let cells = Voronoi::new(&current)?.cells(region);
        for (s, cell) in cells.iter().enumerate() {
            if let Some(c) = cell.centroid() {
                current[s] = c;
            }
        }
    }
    Ok(current)
}
