//! Vertex indices for the keys of clipped cells, coordinates for new vertices, rings.

use super::cells::Cells;
use super::labels::{cross_point, Key};
use crate::hash::FastMap;
use crate::order::key2;
use crate::triangulation::NONE;
use crate::voronoi::diagram::Voronoi;
use crate::voronoi::grid::BoundaryGrid;
use crate::Point2;
/// The hash maps of the clipping, keyed by labels and coordinate bits. They are only looked
/// up, never iterated, so the hasher changes no result; input crafted to collide would cost
/// time, never correctness.
pub(super) type Map<K, V> = FastMap<K, V>;

/// Assigns vertex indices to keys and coordinates to new vertices.
pub(super) struct Builder<'a> {
    pub(super) vor: &'a Voronoi,
    pub(super) region: &'a [Point2],
    /// The cells, with only the clip points in `cells.vertices` (vertex `nv + j` is clip
    /// point `j`) until [`Cells::with_vertices`] puts the Voronoi vertices in front.
    pub(super) cells: Cells,
    pub(super) nv: u32,
    pub(super) of_corner: Vec<u32>,
    pub(super) of_cross: Map<Key, u32>,
    /// Vertices of clipped cells by coordinates (bit patterns).
    pub(super) at_point: Map<[u64; 2], u32>,
    /// With the fast polygon path: the cells kept unclipped.
    pub(super) inside: Option<Inside<'a>>,
}

/// The cells a polygon region keeps unclipped: their rings are the first `ring_vertices` of
/// the cells' ring vertices, and none of their vertices is in a marked cell of `grid`.
pub(super) struct Inside<'a> {
    pub(super) grid: BoundaryGrid<'a>,
    pub(super) ring_vertices: usize,
    /// Their vertices by coordinates, built when first needed.
    pub(super) at_point: Option<Map<[u64; 2], u32>>,
    /// How many cells are inside, outside, and to clip (hull sites included).
    pub(super) sides: [usize; 3],
}

impl<'a> Builder<'a> {
    pub(super) fn new(vor: &'a Voronoi, region: &'a [Point2]) -> Builder<'a> {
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
    pub(super) fn unclipped_vertex_at(&mut self, p: Point2) -> Option<u32> {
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
                map.entry(key2(q)).or_insert(c);
            }
            map
        });
        map.get(&key2(p)).copied()
    }

    /// Claims the coordinates of Voronoi vertices that clipped cells may use, before any
    /// clip point: a clip point rounding onto one of them then takes its index whichever
    /// cell comes first, so no edge has zero length and neighbours share the index.
    pub(super) fn register_vertices(&mut self, vertices: impl Iterator<Item = u32>) {
        for c in vertices {
            let p = self.vor.vertices[c as usize];
            self.at_point.entry(key2(p)).or_insert(c);
        }
    }

    /// The vertex index of key `k` (used by cells that need no clipping: Voronoi vertices).
    pub(super) fn index(&mut self, k: Key) -> u32 {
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
    pub(super) fn vertex_index(&mut self, c: u32) -> u32 {
        c
    }

    /// [`index`](Self::index) for clipped cells: distinct keys whose rounded coordinates
    /// coincide (points a rounding error apart) share one index, so no edge has zero length.
    pub(super) fn clipped_index(&mut self, k: Key) -> u32 {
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
        let bits = key2(p);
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

    pub(super) fn coordinates(&self, k: Key) -> Point2 {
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
    pub(super) fn push_clipped(&mut self, keys: &[Key], hole: bool) -> bool {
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
pub(super) fn simplify(ring: &mut Vec<u32>) -> bool {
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
