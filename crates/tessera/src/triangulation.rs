//! The triangulation of a point set: compact half-edge storage shared by every construction
//! (Delaunay, scan, split, incremental, greedy, Lawson) and every consumer (flips, Voronoi,
//! terrains).
//!
//! ## Layout (delaunator's arithmetic)
//!
//! * `triangles[t] = [a, b, c]`: input point indices, counter-clockwise.
//! * Half-edge `e = 3t + k` runs from `triangles[t][k]` to `triangles[t][(k + 1) % 3]`;
//!   [`next`]`(e)` and [`prev`]`(e)` stay inside the triangle.
//! * `halfedges[e]` is the opposite half-edge (same edge, other direction, in the
//!   neighbouring triangle), or [`NONE`] when `e` is on the convex hull.
//! * `hull`: every point on the boundary of the triangulated region (collinear boundary points
//!   included, since they are vertices), counter-clockwise, starting at the lowest point
//!   (smallest y, then smallest x).
//! * `duplicates`: `[dropped, kept]` pairs of exact duplicate input points; only the `kept`
//!   index appears in triangles.
//!
//! When all distinct points are collinear there are no triangles and `hull` lists the distinct
//! points in order along the line from the lowest one.

/// "No half-edge": the opposite of a hull half-edge.
pub const NONE: u32 = u32::MAX;

/// The half-edge after `e` in its triangle (counter-clockwise).
///
/// ```
/// assert_eq!(tessera::triangulation::next(5), 3);
/// assert_eq!(tessera::triangulation::next(3), 4);
/// ```
#[inline]
pub fn next(e: u32) -> u32 {
    if e % 3 == 2 {
        e - 2
    } else {
        e + 1
    }
}

/// The half-edge before `e` in its triangle.
///
/// ```
/// assert_eq!(tessera::triangulation::prev(3), 5);
/// assert_eq!(tessera::triangulation::prev(4), 3);
/// ```
#[inline]
pub fn prev(e: u32) -> u32 {
    if e % 3 == 0 {
        e + 2
    } else {
        e - 1
    }
}

/// A triangulation of a 2D point set (see the module docs for the layout and invariants).
///
/// ```
/// use tessera::triangulation::{Triangulation, NONE};
/// // Two triangles sharing the diagonal 0-2 of the unit square 0,1,2,3.
/// let t = Triangulation::from_parts(
///     4,
///     vec![[0, 1, 2], [0, 2, 3]],
///     vec![NONE, NONE, 5, NONE, NONE, 2],
///     vec![0, 1, 2, 3],
///     vec![],
/// );
/// assert_eq!(t.triangles().len(), 2);
/// assert_eq!(t.hull(), &[0, 1, 2, 3]);
/// ```
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Triangulation {
    points: usize,
    triangles: Vec<[u32; 3]>,
    halfedges: Vec<u32>,
    hull: Vec<u32>,
    duplicates: Vec<[u32; 2]>,
}

impl Triangulation {
    /// Assembles a triangulation from its arrays (no checks beyond debug assertions on the
    /// lengths; see `validate` for the exact check).
    ///
    /// ```
    /// use tessera::triangulation::{Triangulation, NONE};
    /// let t = Triangulation::from_parts(3, vec![[0, 1, 2]], vec![NONE; 3], vec![0, 1, 2], vec![]);
    /// assert_eq!(t.halfedges(), &[NONE, NONE, NONE]);
    /// ```
    pub fn from_parts(
        points: usize,
        triangles: Vec<[u32; 3]>,
        halfedges: Vec<u32>,
        hull: Vec<u32>,
        duplicates: Vec<[u32; 2]>,
    ) -> Self {
        debug_assert_eq!(halfedges.len(), 3 * triangles.len());
        Triangulation {
            points,
            triangles,
            halfedges,
            hull,
            duplicates,
        }
    }

    /// Number of input points (duplicates included).
    ///
    /// ```
    /// # use tessera::triangulation::{Triangulation, NONE};
    /// let t = Triangulation::from_parts(3, vec![[0, 1, 2]], vec![NONE; 3], vec![0, 1, 2], vec![]);
    /// assert_eq!(t.num_points(), 3);
    /// ```
    pub fn num_points(&self) -> usize {
        self.points
    }

    /// The triangles, counter-clockwise, as input point indices.
    ///
    /// ```
    /// # use tessera::triangulation::{Triangulation, NONE};
    /// let t = Triangulation::from_parts(3, vec![[0, 1, 2]], vec![NONE; 3], vec![0, 1, 2], vec![]);
    /// assert_eq!(t.triangles(), &[[0, 1, 2]]);
    /// ```
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// The opposite of every half-edge (`NONE` on the hull); half-edge `3t + k` runs from
    /// `triangles[t][k]` to `triangles[t][(k + 1) % 3]`.
    ///
    /// ```
    /// # use tessera::triangulation::{Triangulation, NONE};
    /// let t = Triangulation::from_parts(
    ///     4, vec![[0, 1, 2], [0, 2, 3]], vec![NONE, NONE, 5, NONE, NONE, 2], vec![0, 1, 2, 3], vec![]);
    /// assert_eq!(t.halfedges()[2], 5); // edge 2→0 of triangle 0 is edge 0→2 of triangle 1
    /// ```
    pub fn halfedges(&self) -> &[u32] {
        &self.halfedges
    }

    /// The boundary vertices, counter-clockwise from the lowest point.
    ///
    /// ```
    /// # use tessera::triangulation::{Triangulation, NONE};
    /// let t = Triangulation::from_parts(3, vec![[0, 1, 2]], vec![NONE; 3], vec![0, 1, 2], vec![]);
    /// assert_eq!(t.hull(), &[0, 1, 2]);
    /// ```
    pub fn hull(&self) -> &[u32] {
        &self.hull
    }

    /// Exact duplicate input points as `[dropped, kept]` pairs.
    ///
    /// ```
    /// # use tessera::triangulation::{Triangulation, NONE};
    /// let t = Triangulation::from_parts(4, vec![[0, 1, 2]], vec![NONE; 3], vec![0, 1, 2], vec![[3, 0]]);
    /// assert_eq!(t.duplicates(), &[[3, 0]]);
    /// ```
    pub fn duplicates(&self) -> &[[u32; 2]] {
        &self.duplicates
    }
}
