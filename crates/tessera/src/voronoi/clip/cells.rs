//! The clipped cells: [`Cells`], [`Cell`], and the ring measures.

use crate::order::cmp_yx;
use crate::predicates::{orient2d, Orientation};
use crate::Point2;
/// Voronoi cells clipped to a [`Region`](super::Region), one per site (empty for dropped duplicates and for
/// sites whose cell misses the region), sharing vertices.
///
/// Each cell is a list of rings of indices into [`vertices`](Cells::vertices): its parts,
/// counter-clockwise, then its holes, clockwise (only a polygon region with holes, or a
/// non-convex one, gives several parts or holes). Every ring starts at its lowest vertex
/// (smallest y, then smallest x); no ring repeats its first vertex, and no two consecutive
/// vertices coincide. Adjacent cells use the same vertex indices along their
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
    pub(super) vertices: Vec<Point2>,
    pub(super) ring_vertices: Vec<u32>,
    /// Ring r: `ring_vertices[ring_start[r]..ring_start[r + 1]]`.
    pub(super) ring_start: Vec<u32>,
    pub(super) ring_hole: Vec<bool>,
    /// Cell i: rings `cell_rings[i][0]..cell_rings[i][1]`.
    pub(super) cell_rings: Vec<[u32; 2]>,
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
    /// Voronoi vertex, numbered as in [`Voronoi::vertices`](crate::voronoi::Voronoi::vertices) (those outside the region are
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

    pub(super) fn ring(&self, r: usize) -> &[u32] {
        &self.ring_vertices[self.ring_start[r] as usize..self.ring_start[r + 1] as usize]
    }

    pub(super) fn push_ring(&mut self, ring: &[u32], hole: bool) {
        self.ring_vertices.extend_from_slice(ring);
        self.ring_start.push(self.ring_vertices.len() as u32);
        self.ring_hole.push(hole);
    }

    /// Rings pushed since `first` are site `s`'s.
    pub(super) fn end_cell(&mut self, s: u32, first: u32) {
        self.cell_rings[s as usize] = [first, self.ring_hole.len() as u32];
    }

    pub(super) fn rings_so_far(&self) -> u32 {
        self.ring_hole.len() as u32
    }

    /// Puts the diagram's vertex array (moved or copied) in front of the clip points:
    /// Voronoi vertex c is vertex c of the cells (the unused ones stay: renumbering would
    /// cost a random-access pass over every ring). Then starts every ring at its lowest
    /// vertex, so that a ring does not depend on where the walk that found it started (on a
    /// pool: which thread met the site first).
    pub(in crate::voronoi) fn with_vertices(mut self, mut vertices: Vec<Point2>) -> Cells {
        vertices.append(&mut self.vertices);
        self.vertices = vertices;
        let Cells {
            vertices,
            ring_vertices,
            ring_start,
            ..
        } = &mut self;
        for w in ring_start.windows(2) {
            let ring = &mut ring_vertices[w[0] as usize..w[1] as usize];
            let at = |k: usize| vertices[ring[k] as usize];
            let low = (1..ring.len()).fold(0, |low, k| {
                if cmp_yx(at(k), at(low)).is_lt() {
                    k
                } else {
                    low
                }
            });
            ring.rotate_left(low);
        }
        self
    }
}

/// One clipped Voronoi cell: see [`Cells`].
#[derive(Clone, Copy, Debug)]
pub struct Cell<'a> {
    pub(super) cells: &'a Cells,
    pub(super) site: u32,
}

impl<'a> Cell<'a> {
    /// The site whose cell this is.
    pub fn site(&self) -> u32 {
        self.site
    }

    pub(super) fn rings(&self) -> impl Iterator<Item = (&'a [u32], bool)> + 'a {
        let c = self.cells;
        let [a, b] = c.cell_rings[self.site as usize].map(|r| r as usize);
        (a..b).map(move |r| (c.ring(r), c.ring_hole[r]))
    }

    pub(super) fn coords(&self, ring: &[u32]) -> Vec<Point2> {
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
pub(super) fn ring_contains(ring: &[Point2], q: Point2) -> bool {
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
