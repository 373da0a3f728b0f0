//! 3D convex hulls, exact on every finite input.
//!
//! Two algorithms return the same vertex set (exactly the extreme points) and a triangulated,
//! outward-wound, closed surface:
//!
//! * [`Algorithm::Incremental`] (the production one, also [`Algorithm::Auto`]): randomized
//!   incremental construction with a conflict list per face, preceded by a throw-away filter
//!   (the hull of a few directional extreme points and an axis box inscribed in it, so that most
//!   points of a solid cloud are discarded by coordinate comparisons alone). Expected
//!   O(n log n).
//! * [`Algorithm::DivideConquer`]: the lecture's algorithm (Preparata–Hong): sort by x, build
//!   the hulls of both halves recursively and merge them by wrapping a band of supporting-plane
//!   triangles around them, starting from a bridge edge, then dropping the hidden faces.
//!
//! ## Conventions and degenerate input
//!
//! * Faces are triangles `[a, b, c]` of input indices, counter-clockwise seen from outside:
//!   `orient3d(a, b, c, q)` is `Below` or `On` for every input point `q`
//!   (see [`crate::predicates`]).
//! * Vertices are exactly the extreme points: a point in the interior of a hull face or of a
//!   hull edge is never a vertex, even when it was inserted before the points that cover it
//!   (a final exact check finds such vertices and the hull is rebuilt without them).
//! * Among exact duplicates the smallest index is reported.
//! * Coplanar points on a facet are triangulated arbitrarily but validly (no zero-area face);
//!   [`Hull3::facets`] merges coplanar triangles back into convex polygons.
//! * Flat input (fewer than 4 points, all equal, collinear or coplanar) is an error, never a
//!   2D answer: [`Error::TooFewPoints`] or [`Error::Degenerate`].
//! * Every decision is an exact [`crate::predicates`] call or a coordinate comparison;
//!   measures ([`Hull3::volume`], [`Hull3::area`], the length of [`Hull3::farthest_pair`])
//!   are rounded constructions.
//!
//! ```
//! # fn main() -> Result<(), tessera::Error> {
//! use tessera::hull3d::convex_hull;
//! // A unit cube with its centre and an extra point in the middle of an edge.
//! let mut pts = vec![];
//! for i in 0..8 {
//!     pts.push([(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]);
//! }
//! pts.push([0.5, 0.5, 0.5]);
//! pts.push([0.5, 0.0, 0.0]);
//! let hull = convex_hull(&pts)?;
//! assert_eq!(hull.vertices(), &[0, 1, 2, 3, 4, 5, 6, 7]);
//! assert_eq!(hull.faces().len(), 12);
//! assert_eq!(hull.facets(&pts).len(), 6);
//! assert!((hull.volume(&pts) - 1.0).abs() < 1e-12);
//! # Ok(())
//! # }
//! ```

mod divide_conquer;
mod incremental;
mod measures;

use crate::hash::FastMap;
use crate::order::{cmp_xyz, key3, same3};
use crate::predicates::{orient2d, orient3d, Orientation, PlaneSide};
use crate::{input, Error, Point3};

/// "No face / no point" in the compact index arrays.
pub(crate) const NONE: u32 = u32::MAX;

/// The largest input the 3D hulls accept (half-edge ids of 2n faces stay below `u32::MAX`);
/// larger inputs are [`Error::TooManyPoints`].
///
/// ```
/// assert!(tessera::hull3d::MAX_POINTS > 500_000_000);
/// ```
pub const MAX_POINTS: usize = (u32::MAX / 8) as usize;

/// A 3D convex hull: triangles wound counter-clockwise seen from outside, their adjacency and
/// the hull vertices.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// let pts = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// let hull = tessera::hull3d::convex_hull(&pts)?;
/// assert_eq!(hull.faces().len(), 4);
/// assert_eq!(hull.edges().len(), 6);
/// # Ok(())
/// # }
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Hull3 {
    pub(crate) faces: Vec<[u32; 3]>,
    /// `neighbors[f][k]`: the face across the edge `faces[f][k] -> faces[f][(k + 1) % 3]`.
    pub(crate) neighbors: Vec<[u32; 3]>,
    pub(crate) vertices: Vec<u32>,
}

/// Which 3D convex hull algorithm to run. Both return the same vertex set; their faces differ
/// at most in how coplanar facets are triangulated, so compare [`Hull3::facets`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::hull3d::{convex_hull_with, Algorithm};
/// assert_eq!(Algorithm::default(), Algorithm::Auto);
/// let mut pts = vec![];
/// for i in 0..27 {
///     pts.push([(i % 3) as f64, ((i / 3) % 3) as f64, (i / 9) as f64]);
/// }
/// let a = convex_hull_with(&pts, Algorithm::Incremental)?;
/// let b = convex_hull_with(&pts, Algorithm::DivideConquer)?;
/// assert_eq!(a.vertices(), &[0, 2, 6, 8, 18, 20, 24, 26]);
/// assert_eq!(a.vertices(), b.vertices());
/// # Ok(())
/// # }
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Algorithm {
    /// Randomized incremental construction with conflict lists and a throw-away filter,
    /// O(n log n) expected.
    Incremental,
    /// Divide and conquer (Preparata–Hong), merging by gift-wrapping a band of supporting
    /// triangles; exact on degenerate input through symbolic perturbation. O(n log n) on
    /// typical inputs (a merge step scans the neighbours of the bridge ends, so high-degree
    /// vertices make it slower; quadratic in the worst case).
    DivideConquer,
    /// The fastest for the input (currently [`Algorithm::Incremental`]).
    #[default]
    Auto,
}

impl Hull3 {
    /// The triangular faces, counter-clockwise seen from outside. Every face has positive area
    /// and uses only hull vertices. O(1).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// use tessera::predicates::{orient3d, PlaneSide};
    /// let pts = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    /// let hull = tessera::hull3d::convex_hull(&pts)?;
    /// for &[a, b, c] in hull.faces() {
    ///     for q in &pts {
    ///         let side = orient3d(pts[a as usize], pts[b as usize], pts[c as usize], *q);
    ///         assert_ne!(side, PlaneSide::Above);
    ///     }
    /// }
    /// # Ok(())
    /// # }
    /// ```
    pub fn faces(&self) -> &[[u32; 3]] {
        &self.faces
    }

    /// The hull vertices (the extreme points; the smallest index among duplicates), ascending.
    /// O(1).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts = [[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.1, 0.1, 0.1]];
    /// assert_eq!(tessera::hull3d::convex_hull(&pts)?.vertices(), &[0, 1, 2, 3]);
    /// # Ok(())
    /// # }
    /// ```
    pub fn vertices(&self) -> &[u32] {
        &self.vertices
    }

    /// Face adjacency: `neighbors()[f][k]` is the face across the edge from `faces()[f][k]` to
    /// `faces()[f][(k + 1) % 3]`. O(1).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    /// let hull = tessera::hull3d::convex_hull(&pts)?;
    /// for (f, nb) in hull.neighbors().iter().enumerate() {
    ///     for &g in nb {
    ///         assert!(hull.neighbors()[g as usize].contains(&(f as u32)));
    ///     }
    /// }
    /// # Ok(())
    /// # }
    /// ```
    pub fn neighbors(&self) -> &[[u32; 3]] {
        &self.neighbors
    }

    /// The hull edges as `[a, b]` with `a < b`, sorted. O(F log F).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    /// let e = tessera::hull3d::convex_hull(&pts)?.edges();
    /// assert_eq!(e, vec![[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]]);
    /// # Ok(())
    /// # }
    /// ```
    pub fn edges(&self) -> Vec<[u32; 2]> {
        let mut out: Vec<[u32; 2]> = self
            .faces
            .iter()
            .flat_map(|f| (0..3).map(move |k| [f[k], f[(k + 1) % 3]]))
            .filter(|e| e[0] < e[1])
            .collect();
        out.sort_unstable();
        out
    }

    /// The facets: maximal groups of edge-adjacent coplanar triangles merged into convex
    /// polygons, each counter-clockwise seen from outside and starting at its smallest index.
    /// No vertex is repeated, and since the vertices are exactly the extreme points, no facet
    /// has a vertex in the interior of one of its sides (no collinear boundary vertices).
    /// Facets are ordered by their first face. O(F) exact coplanarity tests.
    ///
    /// `points` must be the slice the hull was computed from.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// // A square pyramid: one square facet and four triangles.
    /// let pts = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.5, 0.5, 1.0]];
    /// let hull = tessera::hull3d::convex_hull(&pts)?;
    /// let facets = hull.facets(&pts);
    /// assert_eq!(facets.len(), 5);
    /// assert!(facets.contains(&vec![0, 3, 2, 1]));
    /// # Ok(())
    /// # }
    /// ```
    pub fn facets(&self, points: &[Point3]) -> Vec<Vec<u32>> {
        let nf = self.faces.len();
        let mut group = vec![NONE; nf];
        let mut out = Vec::new();
        let mut stack = Vec::new();
        let mut members = Vec::new();
        let mut next_of = FastMap::default();
        for start in 0..nf {
            if group[start] != NONE {
                continue;
            }
            let gid = start as u32;
            group[start] = gid;
            stack.push(start as u32);
            members.clear();
            while let Some(f) = stack.pop() {
                members.push(f);
                let [a, b, c] = self.faces[f as usize];
                for &g in &self.neighbors[f as usize] {
                    if group[g as usize] != NONE {
                        continue;
                    }
                    let far = third_vertex(self.faces[g as usize], &self.faces[f as usize]);
                    let side = orient3d(
                        points[a as usize],
                        points[b as usize],
                        points[c as usize],
                        points[far as usize],
                    );
                    if side == PlaneSide::On {
                        group[g as usize] = gid;
                        stack.push(g);
                    }
                }
            }
            // The boundary of a convex facet is one cycle visiting each vertex once, so the
            // outward half-edges chain by their start vertex.
            next_of.clear();
            for &f in &members {
                let fv = self.faces[f as usize];
                for k in 0..3 {
                    let g = self.neighbors[f as usize][k];
                    if group[g as usize] != gid {
                        next_of.insert(fv[k], fv[(k + 1) % 3]);
                    }
                }
            }
            let first = next_of.keys().copied().min().unwrap_or(NONE);
            let mut poly = Vec::with_capacity(next_of.len());
            let mut v = first;
            while poly.len() < next_of.len() {
                poly.push(v);
                match next_of.get(&v) {
                    Some(&w) if w != first => v = w,
                    _ => break,
                }
            }
            out.push(poly);
        }
        out
    }
}

/// The vertex of `g` that is not in `f` (g and f share an edge).
fn third_vertex(g: [u32; 3], f: &[u32; 3]) -> u32 {
    g.into_iter().find(|v| !f.contains(v)).unwrap_or(g[0])
}

/// The convex hull of 3D points with [`Algorithm::Auto`].
///
/// Expected O(n log n). See the [module docs](self) for orientation and degenerate behaviour.
///
/// # Errors
/// [`Error::NonFinite`] from [`input::check_points`]; [`Error::TooManyPoints`] past
/// [`MAX_POINTS`];
/// [`Error::TooFewPoints`] for fewer than 4 points; [`Error::Degenerate`] when all points are
/// equal, collinear or coplanar (the hull is flat).
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::hull3d::convex_hull;
/// let flat = [[0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [0.0, 1.0, 1.0], [1.0, 1.0, 1.0]];
/// assert!(matches!(convex_hull(&flat), Err(tessera::Error::Degenerate { .. })));
/// let tet = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// assert_eq!(convex_hull(&tet)?.vertices(), &[0, 1, 2, 3]);
/// # Ok(())
/// # }
/// ```
pub fn convex_hull(points: &[Point3]) -> Result<Hull3, Error> {
    convex_hull_with(points, Algorithm::Auto)
}

/// The convex hull of 3D points with the chosen algorithm; all algorithms return the same
/// vertex set.
///
/// # Errors
/// As [`convex_hull`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::hull3d::{convex_hull_with, Algorithm};
/// let pts = [[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0], [1.0, 0.0, 0.0]];
/// let a = convex_hull_with(&pts, Algorithm::Incremental)?;
/// let b = convex_hull_with(&pts, Algorithm::DivideConquer)?;
/// assert_eq!(a.vertices(), &[0, 1, 2, 3]);
/// assert_eq!(a.vertices(), b.vertices());
/// # Ok(())
/// # }
/// ```
pub fn convex_hull_with(points: &[Point3], algorithm: Algorithm) -> Result<Hull3, Error> {
    input::check_points(points)?;
    // Half-edge ids 3f + k of up to 2n faces must fit in u32 below the NONE sentinel.
    if points.len() > MAX_POINTS {
        return Err(Error::TooManyPoints {
            count: points.len(),
        });
    }
    if points.len() < 4 {
        return Err(Error::TooFewPoints {
            needed: 4,
            found: points.len(),
        });
    }
    match algorithm {
        Algorithm::Incremental | Algorithm::Auto => incremental::hull(points),
        Algorithm::DivideConquer => divide_conquer::hull(points),
    }
}

/// Exact collinearity of three 3D points: all three coordinate projections are collinear.
pub(crate) fn collinear3(a: Point3, b: Point3, c: Point3) -> bool {
    let xy = |p: Point3| [p[0], p[1]];
    let yz = |p: Point3| [p[1], p[2]];
    let zx = |p: Point3| [p[2], p[0]];
    orient2d(xy(a), xy(b), xy(c)) == Orientation::Collinear
        && orient2d(yz(a), yz(b), yz(c)) == Orientation::Collinear
        && orient2d(zx(a), zx(b), zx(c)) == Orientation::Collinear
}

/// Why the input has no 3D hull, for the error.
pub(crate) fn flat_error(points: &[Point3], ids: &[u32]) -> Error {
    let p = |i: u32| points[i as usize];
    let Some(&a) = ids.first() else {
        return Error::TooFewPoints {
            needed: 4,
            found: 0,
        };
    };
    let Some(&b) = ids.iter().find(|&&i| !same3(p(i), p(a))) else {
        return Error::Degenerate {
            what: "all points are equal: the 3d hull is a single point",
        };
    };
    if ids.iter().all(|&i| collinear3(p(a), p(b), p(i))) {
        return Error::Degenerate {
            what: "all points are collinear: the 3d hull is a segment",
        };
    }
    Error::Degenerate {
        what: "all points are coplanar: the 3d hull is flat",
    }
}

/// Four affinely independent points among `ids` (lexicographic extremes first), ordered so
/// that `orient3d(t[0], t[1], t[2], t[3])` is `Below`; `None` when the set is flat.
pub(crate) fn initial_simplex(points: &[Point3], ids: &[u32], hint: &[u32]) -> Option<[u32; 4]> {
    let p = |i: u32| points[i as usize];
    let lex = |i: &u32, j: &u32| cmp_xyz(p(*i), p(*j));
    let a = *ids.iter().min_by(|i, j| lex(i, j))?;
    let b = *ids.iter().max_by(|i, j| lex(i, j))?;
    if same3(p(a), p(b)) {
        return None;
    }
    let c = hint
        .iter()
        .chain(ids)
        .copied()
        .find(|&i| !collinear3(p(a), p(b), p(i)))?;
    let mut d = NONE;
    let mut side = PlaneSide::On;
    for &i in hint.iter().chain(ids) {
        side = orient3d(p(a), p(b), p(c), p(i));
        if side != PlaneSide::On {
            d = i;
            break;
        }
    }
    match side {
        PlaneSide::Below => Some([a, b, c, d]),
        PlaneSide::Above => Some([a, c, b, d]),
        PlaneSide::On => None,
    }
}

/// Vertices of a closed outward triangulated surface (all points on or below every face)
/// that are not extreme points: those in the interior of a facet or of a hull edge. Around an
/// extreme vertex the incident triangles lie in at least three distinct planes; around a
/// vertex inside a facet they lie in one, and inside an edge in two. Consecutive incident
/// triangles share an edge, so counting the "creases" between them (exact orient3d of the far
/// vertex) counts the planes. O(F) predicate calls.
pub(crate) fn non_extreme_vertices(
    points: &[Point3],
    faces: &[[u32; 3]],
    neighbors: &[[u32; 3]],
    n_points: usize,
) -> Vec<u32> {
    // One outgoing corner per vertex, then rotate around it through the adjacency.
    let mut corner = vec![NONE; n_points];
    for (f, fv) in faces.iter().enumerate() {
        for (k, &v) in fv.iter().enumerate() {
            if corner[v as usize] == NONE {
                corner[v as usize] = 3 * f as u32 + k as u32;
            }
        }
    }
    let p = |i: u32| points[i as usize];
    let mut out = Vec::new();
    for (v, &c0) in corner.iter().enumerate() {
        if c0 == NONE {
            continue;
        }
        let v = v as u32;
        let mut creases = 0;
        let mut c = c0;
        // The rotation visits each incident face once; the bound guards a broken input.
        for _ in 0..faces.len() {
            let (f, k) = ((c / 3) as usize, (c % 3) as usize);
            let fv = faces[f];
            // The face across the edge (prev -> v) is the next one around v.
            let g = neighbors[f][(k + 2) % 3] as usize;
            let gv = faces[g];
            let far = third_vertex(gv, &fv);
            if orient3d(p(fv[0]), p(fv[1]), p(fv[2]), p(far)) != PlaneSide::On {
                creases += 1;
                if creases >= 3 {
                    break;
                }
            }
            let j = gv.iter().position(|&w| w == v).unwrap_or(0);
            c = 3 * g as u32 + j as u32;
            if c == c0 {
                break;
            }
        }
        if creases < 3 {
            out.push(v);
        }
    }
    out
}

/// Replaces every vertex by the smallest index with the same coordinates among `candidates`
/// (the non-vertex points that could equal a hull vertex), then sorts the vertex list. The
/// hash map is built over the smaller of the two sets.
pub(crate) fn smallest_duplicates(
    points: &[Point3],
    faces: &mut [[u32; 3]],
    vertices: &mut [u32],
    candidates: impl Iterator<Item = u32>,
) {
    let candidates: Vec<u32> = candidates.collect();
    let mut replace: FastMap<u32, u32> = FastMap::default();
    if candidates.len() < vertices.len() {
        let mut smallest: FastMap<[u64; 3], u32> = FastMap::default();
        for &q in &candidates {
            let e = smallest.entry(key3(points[q as usize])).or_insert(q);
            *e = (*e).min(q);
        }
        if !smallest.is_empty() {
            for &v in vertices.iter() {
                if let Some(&q) = smallest.get(&key3(points[v as usize])) {
                    if q < v {
                        replace.insert(v, q);
                    }
                }
            }
        }
    } else {
        let mut best: FastMap<[u64; 3], (u32, u32)> = vertices
            .iter()
            .map(|&v| (key3(points[v as usize]), (v, v)))
            .collect();
        for &q in &candidates {
            if let Some(b) = best.get_mut(&key3(points[q as usize])) {
                b.1 = b.1.min(q);
            }
        }
        replace.extend(best.into_values().filter(|&(v, q)| q < v));
    }
    if !replace.is_empty() {
        let remap = |v: u32| replace.get(&v).copied().unwrap_or(v);
        for f in faces.iter_mut() {
            *f = f.map(remap);
        }
        for v in vertices.iter_mut() {
            *v = remap(*v);
        }
    }
    vertices.sort_unstable();
}

/// Face adjacency of a closed oriented triangulated surface, by matching each directed edge
/// with its reverse. O(F log F).
pub(crate) fn adjacency(faces: &[[u32; 3]]) -> Vec<[u32; 3]> {
    let mut half: Vec<(u32, u32, u32)> = Vec::with_capacity(3 * faces.len());
    for (f, fv) in faces.iter().enumerate() {
        for k in 0..3 {
            half.push((fv[k], fv[(k + 1) % 3], 3 * f as u32 + k as u32));
        }
    }
    half.sort_unstable();
    let mut nb = vec![[NONE; 3]; faces.len()];
    for &(a, b, h) in &half {
        if let Ok(i) = half.binary_search_by(|e| (e.0, e.1).cmp(&(b, a))) {
            nb[(h / 3) as usize][(h % 3) as usize] = half[i].2 / 3;
        }
    }
    nb
}
