//! Triangulation of polygons with holes: [`triangulate`] (simple rings) and
//! [`triangulate_with`] (any rings, by a fill rule, or by ear clipping).
//!
//! ## Algorithm
//!
//! 1. **Check** (always for [`triangulate`], with [`Options::strict`] or ear clipping): every
//!    ring has three distinct vertices and an area, no two edges cross or overlap (they may
//!    share end points: rings touching at vertices; an exact segment test on a grid of edge
//!    buckets), the passes through a shared point only touch there (its edges alternate
//!    outgoing and incoming around it, sorted exactly), every hole lies inside the outer ring
//!    and outside the others. The checks orient each ring exactly.
//! 2. **The rings' constrained Delaunay triangulation** ([`crate::cdt`]): the ring edges are
//!    the segments; crossings (without the checks) are split at rounded Steiner points.
//! 3. **Winding numbers** by one walk over the triangles: crossing an edge changes the
//!    number by the signed count of ring edges on it. The fill rule keeps the inside.
//!
//! Ear clipping ([`Method::EarClip`], earcut-compatible output): holes are joined to the outer
//! ring by bridges (the shortest segment from a hole's leftmost vertex to a vertex in whose
//! interior angle it lies, crossing no edge), then convex corners whose triangle holds no
//! other vertex are cut off; candidates are found in a grid of the vertices.
//!
//! Every decision is an exact [`orient2d`], [`cmp_dist2`] or coordinate comparison, so
//! collinear vertices, vertices a few ulps off an edge, and huge or tiny coordinates are
//! handled alike.

mod check;
mod earclip;
mod fill;

use crate::predicates::{cmp_dist2, orient2d, Orientation};
use crate::{Error, Point2};

/// Triangulates the polygon whose outer boundary is `rings[0]` and whose holes are the other
/// rings: the constrained Delaunay triangulation of the rings, inside only, as
/// counter-clockwise triangles of indices into the rings flattened in order (ring 0's vertices
/// first).
///
/// Rings may be given in either orientation. A vertex equal to the previous one (such as a
/// repeated closing vertex) makes no edge, and zero-width spikes (`a → b → a`, common in map
/// data) and holes with no area cover nothing. Rings may touch each other or themselves at
/// vertices (OGC-valid polygons whose holes touch the shell, pinched rings whose lobes turn
/// the same way), but edges must not cross or overlap, and the passes through a shared point
/// must not cross there (a bow tie whose crossing is a vertex): [`triangulate_with`] takes
/// such rings by a fill rule. Every ring vertex is a corner of a triangle (vertices where the
/// boundary goes straight on too), and so are a single-point ring inside (an isolated vertex)
/// and the tip of a spike inside; where points coincide (rings touching), triangles use the
/// first copy. Every unconstrained edge is locally Delaunay: of all triangulations of the
/// polygon, this one has the largest smallest angle.
///
/// Complexity: O(n log n) expected: the CDT tells simple rings apart in O(n) (each ring edge
/// an edge of its own, no crossing); the exact simplicity check, quadratic on stars, runs
/// only on rings that are not, to name the defect.
///
/// # Errors
/// [`Error::TooFewPoints`] for an outer ring of fewer than 3 distinct vertices or no ring,
/// [`Error::NonFinite`] naming the flattened index, and [`Error::InvalidPolygon`] with a
/// [`crate::PolygonDefect`] naming rings and vertices by their positions as given: two edges
/// that cross (with the crossing point, rounded), an edge ending on another, edges running
/// along each other (with the shared piece), passes crossing at a shared vertex, an outer ring
/// with no area (all vertices on one line), a hole outside the outer ring or inside another
/// hole.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::polygon::triangulate;
/// // A square with a square hole: 8 vertices, 1 hole, 8 + 2 − 2 = 8 triangles.
/// let outer = vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
/// let hole = vec![[1.0, 1.0], [1.0, 3.0], [3.0, 3.0], [3.0, 1.0]];
/// let tris = triangulate(&[outer, hole])?;
/// assert_eq!(tris.len(), 8);
/// // An L shape, clockwise, with a vertex in the middle of an edge.
/// let l = vec![[0.0, 0.0], [0.0, 2.0], [1.0, 2.0], [1.0, 1.0], [2.0, 1.0], [2.0, 0.0], [1.0, 0.0]];
/// assert_eq!(triangulate(&[l])?.len(), 5);
/// // A bow tie is not a simple polygon.
/// let bow = vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]];
/// assert!(triangulate(&[bow]).is_err());
/// # Ok(())
/// # }
/// ```
pub fn triangulate(rings: &[Vec<Point2>]) -> Result<Vec<[u32; 3]>, Error> {
    let options = Options {
        strict: true,
        ..Options::default()
    };
    let out = triangulate_with(rings, &options)?;
    // The checks passed, so no edges cross and there are no Steiner points to name.
    if !out.steiner.is_empty() {
        return Err(Error::Degenerate {
            what: "the polygon's rings cross after the checks passed",
        });
    }
    Ok(out.triangles)
}

/// How the rings bound the polygon.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Fill {
    /// Ring 0 is the outer boundary and the others are holes, whatever their orientation: a
    /// point is inside when its winding number is positive with the outer ring turned
    /// counter-clockwise and the holes clockwise (so a hole outside the outer ring, or the
    /// overlap of two holes, covers nothing).
    #[default]
    Nesting,
    /// Inside where a ray crosses the rings an odd number of times.
    EvenOdd,
    /// Inside where the rings wind around the point a non-zero number of times.
    NonZero,
}

/// The algorithm of [`triangulate_with`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Method {
    /// The constrained Delaunay triangulation of the rings, keeping what the fill rule says
    /// is inside: any rings, crossings split at Steiner points.
    #[default]
    Cdt,
    /// Ear clipping (simple rings with holes only; earcut-compatible triangles, not Delaunay).
    EarClip,
}

/// Options of [`triangulate_with`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// The fill rule.
    pub fill: Fill,
    /// Refuse rings that are not simple (crossing, touching or overlapping edges, a hole
    /// outside the outer ring), naming the edges and the point, instead of triangulating them.
    pub strict: bool,
    /// The algorithm.
    pub method: Method,
}

/// A triangulated polygon: every vertex (the rings' points flattened in order, then the
/// Steiner points where edges cross) and the triangles inside.
#[derive(Debug)]
pub struct Triangulated {
    /// The rings' points in order, then the Steiner points.
    pub points: Vec<Point2>,
    /// The triangles inside, counter-clockwise, as indices into `points`.
    pub triangles: Vec<[u32; 3]>,
    /// The indices of the Steiner points.
    pub steiner: Vec<u32>,
    /// The whole constrained Delaunay triangulation, inside and outside (`None` for ear
    /// clipping).
    pub cdt: Option<crate::cdt::Cdt>,
}

/// Triangulates the polygon bounded by `rings` under `options`: [`triangulate`] with the fill
/// rule, strictness and algorithm chosen, and the Steiner points returned.
///
/// # Errors
/// As [`triangulate`]; with `strict` (and always for [`Method::EarClip`]), the
/// [`Error::InvalidPolygon`] defects of rings that are not simple; [`Error::InvalidArgument`]
/// for ear clipping with a fill rule other than nesting.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::polygon::{triangulate_with, Fill, Options};
/// // A bow tie: two triangles meeting at the crossing (2, 1), a Steiner point.
/// let bow = vec![[0.0, 0.0], [4.0, 2.0], [4.0, 0.0], [0.0, 2.0]];
/// let out = triangulate_with(&[bow.clone()], &Options { fill: Fill::EvenOdd, ..Options::default() })?;
/// assert_eq!(out.triangles.len(), 2);
/// assert_eq!(out.steiner, vec![4]);
/// assert_eq!(out.points[4], [2.0, 1.0]);
/// // Strict refuses it, naming the two edges and the crossing.
/// let strict = Options { strict: true, ..Options::default() };
/// assert!(triangulate_with(&[bow], &strict).is_err());
/// # Ok(())
/// # }
/// ```
pub fn triangulate_with(rings: &[Vec<Point2>], options: &Options) -> Result<Triangulated, Error> {
    if options.strict || options.method == Method::EarClip {
        if options.method == Method::EarClip && options.fill != Fill::Nesting {
            return Err(Error::InvalidArgument {
                what: "ear clipping takes simple rings only: use the CDT for the even-odd and non-zero rules".into(),
            });
        }
        let flat: Vec<Point2> = rings.iter().flatten().copied().collect();
        crate::input::check_points(&flat)?;
        if rings.is_empty() {
            return Err(Error::TooFewPoints {
                needed: 3,
                found: 0,
            });
        }
        let checked = check::rings(rings, &flat)?;
        if options.method == Method::EarClip {
            check::simple(&checked, &flat)?;
            check::passes(&checked, &flat)?;
            check::nesting(&checked, &flat)?;
            let triangles = earclip::triangulate(&checked, &flat)?;
            return Ok(Triangulated {
                points: flat,
                triangles,
                steiner: Vec::new(),
                cdt: None,
            });
        }
        let mut prepared = fill::segments(rings)?;
        // The checks oriented the simple rings exactly; the area sign of `fill::segments` is
        // rounded (a thin ring far from the origin can come out with the wrong sign).
        fill::orient_as(&mut prepared, &checked);
        let cdt = match crate::cdt::triangulate(&prepared.flat, &prepared.segments) {
            Ok(cdt) => cdt,
            Err(e) => {
                // Rings that defeat the CDT are not simple: name the defect where there is one.
                check::simple(&checked, &flat)?;
                return Err(e);
            }
        };
        // Simple rings leave every ring edge an edge of its own in the CDT: the exact
        // simplicity check (quadratic where many long edges share its buckets, as in a star)
        // runs only otherwise, to name the defect (or to pass spikes and flat holes).
        if !fill::clean(&cdt, &prepared) {
            check::simple(&checked, &flat)?;
        }
        check::passes(&checked, &flat)?;
        check::nesting(&checked, &flat)?;
        return Ok(fill::inside(cdt, &prepared, options.fill));
    }
    let prepared = fill::segments(rings)?;
    fill::triangulate(&prepared, options.fill)
}

/// The first crossing of the rings' edges in `out` (a result of [`triangulate_with`]), as the
/// defect [`triangulate`] would report, or `None` when no two edges cross.
pub fn first_crossing(rings: &[Vec<Point2>], out: &Triangulated) -> Option<Error> {
    let prepared = fill::segments(rings).ok()?;
    fill::crossing(&prepared, out.cdt.as_ref()?)
}

/// A ring after the checks: its vertices (flattened indices, consecutive duplicates skipped),
/// counter-clockwise for the outer ring and clockwise for holes.
#[derive(Debug, Clone)]
pub(crate) struct Ring {
    /// The ring's position in the caller's list (skipped degenerate holes leave gaps).
    pub(crate) index: usize,
    /// The flattened index of the ring's position 0: `vertex - base` is the caller's position
    /// in the ring, for messages.
    pub(crate) base: u32,
    /// Reversed from the caller's order (to orient it): messages name edges the caller's way.
    pub(crate) reversed: bool,
    pub(crate) vertices: Vec<u32>,
}

/// Does `h` lie strictly inside the interior angle at `v`, between the edges `prev → v` and
/// `v → next` of a ring whose interior is on the left?
pub(crate) fn in_corner(prev: Point2, v: Point2, next: Point2, h: Point2) -> bool {
    let left_of_out = orient2d(v, next, h) == Orientation::Ccw;
    let left_of_in = orient2d(prev, v, h) == Orientation::Ccw;
    if orient2d(prev, v, next) == Orientation::Ccw {
        left_of_out && left_of_in
    } else {
        left_of_out || left_of_in
    }
}

/// Do the closed segments `ab` and `cd` share a point?
pub(crate) fn segments_meet(a: Point2, b: Point2, c: Point2, d: Point2) -> bool {
    let o1 = orient2d(a, b, c);
    let o2 = orient2d(a, b, d);
    let o3 = orient2d(c, d, a);
    let o4 = orient2d(c, d, b);
    use Orientation::Collinear as Z;
    if o1 != o2 && o3 != o4 && o1 != Z && o2 != Z && o3 != Z && o4 != Z {
        return true;
    }
    (o1 == Z && on_segment(a, b, c))
        || (o2 == Z && on_segment(a, b, d))
        || (o3 == Z && on_segment(c, d, a))
        || (o4 == Z && on_segment(c, d, b))
}

/// For `p` collinear with `a` and `b`: is it on the closed segment `ab`? (Coordinates only.)
pub(crate) fn on_segment(a: Point2, b: Point2, p: Point2) -> bool {
    let within = |k: usize| a[k].min(b[k]) <= p[k] && p[k] <= a[k].max(b[k]);
    within(0) && within(1)
}

/// Is `p` on the closed segment `ab` (exactly)?
pub(crate) fn point_on_segment(a: Point2, b: Point2, p: Point2) -> bool {
    orient2d(a, b, p) == Orientation::Collinear && on_segment(a, b, p)
}

/// Orders candidates by their distance from `h`, exactly.
pub(crate) fn closer(h: Point2, p: Point2, q: Point2) -> std::cmp::Ordering {
    cmp_dist2(h, p, h, q)
}
