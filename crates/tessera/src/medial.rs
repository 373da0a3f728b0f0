//! Medial axis approximation from boundary samples: [`medial_axis`].
//!
//! The medial axis of a shape is the set of centres of its maximal inscribed disks. Sampled
//! densely on its boundary, it is approximated by the part of the samples' Voronoi diagram
//! that lies inside the shape: the Voronoi vertices are the circumcentres of the Delaunay
//! triangles, and the Voronoi edge between two of them is dual to the Delaunay edge the two
//! triangles share.
//!
//! ## Algorithm
//!
//! 1. **Check** the rings with [`crate::polygon::triangulate`]'s exact checks (simple rings,
//!    holes inside the outer ring), orient them exactly (outer counter-clockwise, holes
//!    clockwise: the interior on the left of every edge).
//! 2. **Sample** the boundary: with [`Sampling::Spacing`] each edge is cut into equal pieces at
//!    most `spacing` long (the vertices are kept); with [`Sampling::Vertices`] the ring
//!    vertices are the samples. New samples are rounded constructions, within an ulp or so of
//!    their edge.
//! 3. **Recover the boundary**: the Delaunay triangulation of the samples must contain every
//!    boundary piece (consecutive samples) as an edge, with no sample strictly inside the
//!    piece's diametral circle (exact: [`dot_sign`] of the apex angles). Pieces that fail are
//!    split — at the midpoint, or, next to a ring vertex, at a power-of-two distance from it
//!    (Ruppert's concentric shells, so that the pieces on both sides of a sharp corner end up
//!    equally long and stop encroaching each other) — and the samples are triangulated again.
//!    A rectangle needs no split; earcut's `dude` outline sampled at 1/200 of its diagonal
//!    needs 4 (952 samples become 956); with `Sampling::Vertices` a few rounds add the points
//!    a coarse polygon needs (random star polygons of up to 42 vertices: about 50 each).
//! 4. **Inside, exactly**: the boundary pieces are now Delaunay edges, so they cut the
//!    triangulation into regions; the triangle on the left of a piece is inside, the one on
//!    its right outside, and the labels spread across every other edge. The decision is purely
//!    combinatorial (no coordinates are compared), hence exact for the sampled boundary, the
//!    polygon through the samples. Since no piece is encroached, every inside triangle's
//!    circumcentre lies in the closed sampled shape (Ruppert's lemma) — up to the rounding of
//!    the circumcentre itself, which is a construction ([`crate::point::circumcenter`]).
//! 5. **The axis**: the Voronoi edges between adjacent inside triangles, minus those removed by
//!    the filters below. Two triangles whose four points are exactly cocircular
//!    ([`incircle`] is `On`) share their circumcentre, so they become one vertex (no
//!    zero-length edges: a square's axis has a proper degree-4 centre). The edges are then
//!    assembled into polylines between branch points and end points.
//!
//! ## Pruning
//!
//! One noisy sample adds a spurious branch reaching out towards it: a Voronoi edge between two
//! *neighbouring* samples is part of the axis as soon as the boundary bends between them. The
//! filters of [`Options`] remove such edges; an edge is kept when it passes all of them.
//!
//! * **λ-medial axis** ([`Options::lambda`], a length in input units): the Voronoi edge dual to
//!   the Delaunay edge `pq` is kept iff `|pq| ≥ λ`, i.e. the two nearest boundary samples are
//!   at least λ apart (Chazal and Lieutier's λ-medial axis uses the radius of the smallest
//!   disk enclosing the nearest points, here `|pq| / 2`, so this λ is their 2λ). Exact: the
//!   comparison is [`cmp_dist2`]. Neighbouring samples are at most `spacing` apart, so a λ of
//!   a few spacings removes every edge between neighbours, while a branch of the true axis
//!   loses only its end, where the shape's width drops below λ (about λ/2 from a right corner).
//! * **Angle filter** ([`Options::angle`], degrees in `[0, 180]`): kept iff the angle `∠pxq`
//!   subtended by `pq` at some point `x` of the Voronoi edge is at least θ (the θ-medial axis
//!   of Foskey, Lin and Manocha). On the bisector of `pq` the angle grows towards `pq`, so the
//!   largest is 180° when the edge crosses `pq` and otherwise the one at the nearer end. Which
//!   side of `pq` each end lies on is exact (the circumcentre of `pqa` is on `a`'s side iff the
//!   angle at `a` is acute: [`dot_sign`]); the angle value itself (twice the inscribed angle)
//!   is rounded. On a continuous boundary a right-angled corner's branch sees its two nearest
//!   points at exactly 90°; between samples the angle at the branch's Voronoi vertices swings
//!   around that (about 50° to 130° at spacing h/20 on a rectangle of height h), and the
//!   triangle of a corner sample and its two neighbours is right-angled, so its circumcentre,
//!   on their segment, sees them at 180°. A θ of 120° or more therefore keeps only that one
//!   edge at the tip of each such branch (the short-piece filter removes it), while the
//!   centre line of a band, seen at nearly 180° all along, stays.
//! * **Short branches** ([`Options::min_branch`], a length in input units): after the two
//!   filters, pieces with two free ends (cut off by the filters) shorter than this are removed
//!   (all but the longest when nothing else would remain); then a chain from an end point to a
//!   branch point shorter than this (polyline length, rounded) is removed, repeatedly, but a
//!   branch point never loses all its branches, so the remaining axis stays connected.
//!
//! Which one to use (measured in the tests): on a 6 × 2 rectangle sampled every 0.1 with one
//! sample pushed in by 0.04, or every sample moved by up to 0.02, λ = 5 spacings, θ = 60° (one
//! noisy sample) and a branch length of 1 each give back the five-piece axis within 0.05 of
//! the exact one. On a disk with radial noise the spurious branches are long spokes, which a
//! λ of a few spacings and the branch length leave, while θ = 60° collapses the axis to within
//! 1e-5 of the centre. λ also opens loops where a hole comes within λ of the outline.
//!
//! ## Output
//!
//! [`MedialAxis`]: the vertices (circumcentres) with their radii (the distance to the nearest
//! samples: the circumradius, since Delaunay circles are empty), the kept edges, the polylines,
//! and the samples used.

use std::cmp::Ordering;

use crate::point::{circumcenter, dist2};
use crate::predicates::{cmp_dist2, dot_sign, incircle, orient2d, CircleSide, Orientation};
use crate::triangulation::NONE;
use crate::union_find::UnionFind;
use crate::{Error, Point2};

/// How the boundary is sampled.
///
/// ```
/// use tessera::medial::Sampling;
/// let s = Sampling::Spacing(0.25);
/// assert_ne!(s, Sampling::Vertices);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Sampling {
    /// The ring vertices are the samples (plus the few split points the boundary recovery
    /// needs). For input that is already a dense sample, such as a digitised outline.
    Vertices,
    /// Each edge is cut into equal pieces at most this long (input units, finite, > 0); the
    /// vertices are kept.
    Spacing(f64),
}

/// The parameters of [`medial_axis`]. The filters are off at 0 (the default).
///
/// ```
/// use tessera::medial::{Options, Sampling};
/// let o = Options { lambda: 0.5, ..Options::spacing(0.1) };
/// assert_eq!(o.sampling, Sampling::Spacing(0.1));
/// assert_eq!(o.angle, 0.0);
/// assert_eq!(Options::default().sampling, Sampling::Vertices);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// How the boundary is sampled.
    pub sampling: Sampling,
    /// λ (input units, ≥ 0): keep the Voronoi edge of the Delaunay edge `pq` iff `|pq| ≥ λ`.
    pub lambda: f64,
    /// θ (degrees, in `[0, 180]`): keep a Voronoi edge iff `pq` is seen from some point of it at
    /// an angle of at least θ.
    pub angle: f64,
    /// Remove end branches and cut-off pieces shorter than this (input units, ≥ 0).
    pub min_branch: f64,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            sampling: Sampling::Vertices,
            lambda: 0.0,
            angle: 0.0,
            min_branch: 0.0,
        }
    }
}

impl Options {
    /// Sampling at most `spacing` apart, no filters.
    ///
    /// ```
    /// let o = tessera::medial::Options::spacing(2.0);
    /// assert_eq!(o.sampling, tessera::medial::Sampling::Spacing(2.0));
    /// ```
    pub fn spacing(spacing: f64) -> Options {
        Options {
            sampling: Sampling::Spacing(spacing),
            ..Options::default()
        }
    }
}

/// The approximate medial axis: a graph of Voronoi vertices, assembled into polylines.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::medial::{medial_axis, Options};
/// let square = vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
/// let axis = medial_axis(&[square], &Options::spacing(0.5))?;
/// // The two diagonals, meeting at the centre: four polylines from the corners to (1, 1).
/// assert_eq!(axis.polylines().len(), 4);
/// let centre = axis.vertices().iter().position(|&v| v == [1.0, 1.0]).unwrap();
/// assert_eq!(axis.radii()[centre], 1.0);
/// # Ok(())
/// # }
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct MedialAxis {
    samples: Vec<Point2>,
    sample_rings: Vec<Vec<u32>>,
    vertices: Vec<Point2>,
    radii: Vec<f64>,
    edges: Vec<[u32; 2]>,
    polylines: Vec<Vec<u32>>,
}

impl MedialAxis {
    /// The boundary samples the axis was built from (ring vertices, spacing points and split
    /// points), ring by ring.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let tri = vec![[0.0, 0.0], [4.0, 0.0], [0.0, 3.0]];
    /// let axis = tessera::medial::medial_axis(&[tri], &tessera::medial::Options::spacing(1.0))?;
    /// assert_eq!(axis.samples().len(), 4 + 5 + 3); // edges 4, 5 and 3 long
    /// # Ok(())
    /// # }
    /// ```
    pub fn samples(&self) -> &[Point2] {
        &self.samples
    }

    /// Each sampled ring as indices into [`MedialAxis::samples`], interior on the left (outer
    /// ring counter-clockwise, holes clockwise), without a repeated closing index.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let tri = vec![[0.0, 0.0], [0.0, 3.0], [4.0, 0.0]]; // clockwise
    /// let axis = tessera::medial::medial_axis(&[tri], &Default::default())?;
    /// let ring: Vec<_> = axis.sample_rings()[0].iter().map(|&i| axis.samples()[i as usize]).collect();
    /// assert_eq!(ring, [[4.0, 0.0], [0.0, 3.0], [0.0, 0.0]]); // reversed: counter-clockwise
    /// # Ok(())
    /// # }
    /// ```
    pub fn sample_rings(&self) -> &[Vec<u32>] {
        &self.sample_rings
    }

    /// The axis vertices: circumcentres of inside Delaunay triangles (rounded constructions).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let sq = vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
    /// let axis = tessera::medial::medial_axis(&[sq], &Default::default())?;
    /// assert_eq!(axis.vertices(), &[[1.0, 1.0]]); // two cocircular triangles, one centre
    /// # Ok(())
    /// # }
    /// ```
    pub fn vertices(&self) -> &[Point2] {
        &self.vertices
    }

    /// The radius at each vertex: its distance to the nearest samples (rounded).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let sq = vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
    /// let axis = tessera::medial::medial_axis(&[sq], &Default::default())?;
    /// assert_eq!(axis.radii(), &[2f64.sqrt()]);
    /// # Ok(())
    /// # }
    /// ```
    pub fn radii(&self) -> &[f64] {
        &self.radii
    }

    /// The kept Voronoi edges as pairs of vertex indices (smaller first).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let sq = vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
    /// let axis = tessera::medial::medial_axis(&[sq], &tessera::medial::Options::spacing(1.0))?;
    /// assert_eq!(axis.edges().len(), 4);
    /// # Ok(())
    /// # }
    /// ```
    pub fn edges(&self) -> &[[u32; 2]] {
        &self.edges
    }

    /// The edges assembled into polylines of vertex indices, each running between two vertices
    /// that are not of degree 2 (end points, branch points); a closed loop of degree-2 vertices
    /// repeats its first index at the end. When the whole axis is one point (a polygon whose
    /// samples are exactly cocircular, such as a bare square) it is a polyline of one vertex.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let sq = vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
    /// let axis = tessera::medial::medial_axis(&[sq], &tessera::medial::Options::spacing(1.0))?;
    /// assert!(axis.polylines().iter().all(|p| p.len() >= 2));
    /// # Ok(())
    /// # }
    /// ```
    pub fn polylines(&self) -> &[Vec<u32>] {
        &self.polylines
    }

    /// The polylines as coordinates.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let sq = vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
    /// let axis = tessera::medial::medial_axis(&[sq], &tessera::medial::Options::spacing(1.0))?;
    /// let lines = axis.polyline_points();
    /// assert!(lines.iter().all(|l| l.contains(&[1.0, 1.0])));
    /// # Ok(())
    /// # }
    /// ```
    pub fn polyline_points(&self) -> Vec<Vec<Point2>> {
        self.polylines
            .iter()
            .map(|l| l.iter().map(|&v| self.vertices[v as usize]).collect())
            .collect()
    }

    /// The radii along each polyline (same shape as [`MedialAxis::polylines`]).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let sq = vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
    /// let axis = tessera::medial::medial_axis(&[sq], &tessera::medial::Options::spacing(1.0))?;
    /// assert_eq!(axis.polyline_radii().len(), axis.polylines().len());
    /// # Ok(())
    /// # }
    /// ```
    pub fn polyline_radii(&self) -> Vec<Vec<f64>> {
        self.polylines
            .iter()
            .map(|l| l.iter().map(|&v| self.radii[v as usize]).collect())
            .collect()
    }
}

/// At most this many boundary samples (after spacing and recovery splits).
pub const MAX_SAMPLES: usize = 20_000_000;

/// Rounds of boundary recovery before giving up.
const MAX_ROUNDS: usize = 200;

/// The approximate medial axis of a closed polyline: [`medial_axis`] of one ring (a repeated
/// closing vertex is skipped).
///
/// # Errors
/// As [`medial_axis`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// let line = [[0.0, 0.0], [6.0, 0.0], [6.0, 2.0], [0.0, 2.0], [0.0, 0.0]];
/// let axis = tessera::medial::medial_axis_polyline(&line, &tessera::medial::Options::spacing(0.5))?;
/// // The centre line y = 1 from x = 1 to x = 5 and four branches into the corners.
/// assert!(axis.vertices().contains(&[1.0, 1.0]) && axis.vertices().contains(&[5.0, 1.0]));
/// # Ok(())
/// # }
/// ```
pub fn medial_axis_polyline(polyline: &[Point2], options: &Options) -> Result<MedialAxis, Error> {
    medial_axis(&[polyline.to_vec()], options)
}

/// The approximate medial axis of the polygon whose outer ring is `rings[0]` and whose holes
/// are the other rings (either orientation; repeated vertices and zero-width spikes are
/// skipped, holes without area ignored, as in [`crate::polygon::triangulate`]).
///
/// See the [module docs](self) for the algorithm, what is exact and what is rounded, and the
/// filters. Complexity: O(n log n) for n samples when no boundary piece needs a split (dense
/// spacing, right or obtuse corners); each recovery round triangulates the samples again.
///
/// # Errors
/// [`Error::InvalidArgument`] for a spacing that is not finite and positive, a negative or
/// non-finite λ or branch length, an angle outside `[0, 180]`, or more than [`MAX_SAMPLES`]
/// samples; the errors of [`crate::polygon::triangulate`] for bad rings (fewer than 3 distinct
/// vertices, NaN or infinite coordinates, crossing edges, holes outside); [`Error::Degenerate`]
/// when the sampled boundary cannot be recovered (samples a few ulps apart, or corners so sharp
/// that splitting does not converge), or when the rings do not bound one consistent interior
/// (the exact labelling reaches a triangle from both sides: for instance a ring through one
/// point twice whose two visits cross there, which the polygon checks let through).
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::medial::{medial_axis, Options};
/// // A 10 × 10 square with a 4 × 4 square hole: the axis is a closed loop around the hole.
/// let outer = vec![[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]];
/// let hole = vec![[3.0, 3.0], [7.0, 3.0], [7.0, 7.0], [3.0, 7.0]];
/// let axis = medial_axis(&[outer, hole], &Options { lambda: 1.0, ..Options::spacing(0.25) })?;
/// // Connected with one independent cycle: as many edges as vertices.
/// assert_eq!(axis.edges().len(), axis.vertices().len());
/// // Branches run into the four outer corners, none into the hole's (reflex) corners.
/// let ends = axis.polylines().iter().filter(|l| l.first() != l.last()).count();
/// assert!(ends >= 4);
/// // Bad input is an error.
/// assert!(medial_axis(&[vec![[0.0, 0.0], [1.0, 1.0]]], &Options::default()).is_err());
/// assert!(medial_axis(&[vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]], &Options::spacing(0.0)).is_err());
/// # Ok(())
/// # }
/// ```
pub fn medial_axis(rings: &[Vec<Point2>], options: &Options) -> Result<MedialAxis, Error> {
    check_options(options)?;
    // The polygon checks (finite, distinct vertices, simple, nested) are the triangulator's.
    crate::polygon::triangulate(rings)?;
    let rings = oriented_rings(rings);
    let mut rings = sample(&rings, options.sampling)?;
    let recovered = recover(&mut rings)?;
    let sample_rings: Vec<Vec<u32>> = {
        let mut k = 0u32;
        rings
            .iter()
            .map(|r| {
                let ids = (k..k + r.len() as u32).collect();
                k += r.len() as u32;
                ids
            })
            .collect()
    };
    let inside = label(&recovered, &sample_rings)?;
    let mut graph = voronoi_graph(&recovered.samples, &recovered.tri, &inside, options);
    if options.min_branch > 0.0 {
        graph.prune_branches(options.min_branch);
    }
    Ok(graph.finish(recovered.samples, sample_rings))
}

fn check_options(o: &Options) -> Result<(), Error> {
    let bad = |what: String| Err(Error::InvalidArgument { what });
    if let Sampling::Spacing(s) = o.sampling {
        if !(s.is_finite() && s > 0.0) {
            return bad(format!("spacing {s} must be finite and positive"));
        }
    }
    if !(o.lambda.is_finite() && o.lambda >= 0.0) {
        return bad(format!("lambda {} must be finite and at least 0", o.lambda));
    }
    if !(0.0..=180.0).contains(&o.angle) {
        return bad(format!(
            "angle {} must be between 0 and 180 degrees",
            o.angle
        ));
    }
    if !(o.min_branch.is_finite() && o.min_branch >= 0.0) {
        return bad(format!(
            "branch length {} must be finite and at least 0",
            o.min_branch
        ));
    }
    Ok(())
}

/// The rings without repeated vertices or spikes, interior on the left; rings without area
/// (holes the polygon checks let through) dropped.
fn oriented_rings(rings: &[Vec<Point2>]) -> Vec<Vec<Point2>> {
    let mut out = Vec::new();
    for (k, ring) in rings.iter().enumerate() {
        let mut r: Vec<Point2> = Vec::with_capacity(ring.len());
        for &p in ring {
            // A spike a → b → a collapses to a; a repeat of the last vertex is skipped.
            if r.last() == Some(&p) {
                continue;
            }
            if r.len() >= 2 && r[r.len() - 2] == p {
                r.pop();
                continue;
            }
            r.push(p);
        }
        // The same across the closing edge.
        loop {
            let n = r.len();
            if n >= 2 && r[0] == r[n - 1] {
                r.pop();
            } else if n >= 3 && r[n - 2] == r[0] {
                r.truncate(n - 1);
                r.remove(0);
            } else if n >= 3 && r[1] == r[n - 1] {
                r.remove(0);
                r.pop();
            } else {
                break;
            }
        }
        if r.len() < 3 {
            continue;
        }
        // The lowest (then leftmost) vertex is a strictly convex corner of a simple ring, so
        // its turn gives the orientation exactly.
        let (mut low, mut best) = (0, r[0]);
        for (i, &p) in r.iter().enumerate() {
            if (p[1], p[0]) < (best[1], best[0]) {
                low = i;
                best = p;
            }
        }
        let n = r.len();
        let turn = orient2d(r[(low + n - 1) % n], r[low], r[(low + 1) % n]);
        let want = if k == 0 {
            Orientation::Ccw
        } else {
            Orientation::Cw
        };
        match turn {
            Orientation::Collinear => continue,
            t if t != want => r.reverse(),
            _ => {}
        }
        out.push(r);
    }
    out
}

/// A boundary sample; `corner` marks ring vertices (split next to them on shells).
#[derive(Clone, Copy, Debug)]
struct Sample {
    p: Point2,
    corner: bool,
}

/// Linear interpolation that cannot overflow for finite end points.
fn lerp(a: Point2, b: Point2, t: f64) -> Point2 {
    [a[0] * (1.0 - t) + b[0] * t, a[1] * (1.0 - t) + b[1] * t]
}

/// Length without overflow for spans up to 2·f64::MAX.
fn length(a: Point2, b: Point2) -> f64 {
    2.0 * (a[0] * 0.5 - b[0] * 0.5).hypot(a[1] * 0.5 - b[1] * 0.5)
}

fn sample(rings: &[Vec<Point2>], sampling: Sampling) -> Result<Vec<Vec<Sample>>, Error> {
    let too_many = |n: f64| {
        Error::InvalidArgument {
        what: format!(
            "the spacing gives about {n:.3e} boundary samples, more than {MAX_SAMPLES}; use a larger spacing"
        ),
    }
    };
    let spacing = match sampling {
        Sampling::Vertices => None,
        Sampling::Spacing(s) => Some(s),
    };
    let mut total = 0.0;
    let mut pieces: Vec<Vec<usize>> = Vec::with_capacity(rings.len());
    for r in rings {
        let mut per = Vec::with_capacity(r.len());
        for (i, &a) in r.iter().enumerate() {
            let b = r[(i + 1) % r.len()];
            let k = spacing.map_or(1.0, |s| (length(a, b) / s).ceil().max(1.0));
            total += k;
            if total > MAX_SAMPLES as f64 {
                return Err(too_many(total));
            }
            per.push(k as usize);
        }
        pieces.push(per);
    }
    Ok(rings
        .iter()
        .zip(&pieces)
        .map(|(r, per)| {
            let mut out = Vec::new();
            for (i, &a) in r.iter().enumerate() {
                let b = r[(i + 1) % r.len()];
                out.push(Sample { p: a, corner: true });
                let k = per[i];
                for j in 1..k {
                    out.push(Sample {
                        p: lerp(a, b, j as f64 / k as f64),
                        corner: false,
                    });
                }
            }
            out
        })
        .collect())
}

/// The point that splits the boundary piece `a → b`, or `None` when no float lies strictly
/// between them.
fn split_point(a: Sample, b: Sample) -> Option<Point2> {
    let m = if a.corner != b.corner {
        // Concentric shells: the power of two in (L/3, 2L/3] as the distance from the corner.
        let (c, o) = if a.corner { (a.p, b.p) } else { (b.p, a.p) };
        let l = length(c, o);
        let d = (2.0 * l / 3.0).log2().floor().exp2();
        let t = d / l;
        if t.is_finite() && t > 0.0 && t < 1.0 {
            lerp(c, o, t)
        } else {
            lerp(a.p, b.p, 0.5)
        }
    } else {
        lerp(a.p, b.p, 0.5)
    };
    (m != a.p && m != b.p && m[0].is_finite() && m[1].is_finite()).then_some(m)
}

/// The samples (flattened), their triangulation, each sample's kept copy among exact
/// duplicates, and the half-edge lookup.
struct Recovered {
    samples: Vec<Point2>,
    tri: crate::Triangulation,
    rep: Vec<u32>,
    out_edges: Outgoing,
}

/// Triangulates the samples, splitting boundary pieces until each is an unencroached Delaunay
/// edge. Returns the flattened samples, their triangulation and each sample's kept copy.
fn recover(rings: &mut [Vec<Sample>]) -> Result<Recovered, Error> {
    // Recovery of a simple boundary converges after a few rounds and far fewer splits than
    // this budget; a boundary that is not simple (a vertex exactly on another piece) never
    // does, and must not run into MAX_SAMPLES doubling every round.
    let initial: usize = rings.iter().map(Vec::len).sum();
    let budget = MAX_SAMPLES.min(64 * initial + 10_000);
    for _ in 0..MAX_ROUNDS {
        let samples: Vec<Point2> = rings.iter().flatten().map(|s| s.p).collect();
        if samples.len() > budget {
            break;
        }
        let tri = crate::delaunay::triangulate(&samples)?;
        let mut rep: Vec<u32> = (0..samples.len() as u32).collect();
        for &[dropped, kept] in tri.duplicates() {
            rep[dropped as usize] = kept;
        }
        let out_edges = Outgoing::new(&tri, samples.len());
        let mut any = false;
        let mut base = 0usize;
        let mut next_rings = Vec::with_capacity(rings.len());
        for ring in rings.iter() {
            let n = ring.len();
            let mut out = Vec::with_capacity(n);
            for i in 0..n {
                let j = (i + 1) % n;
                out.push(ring[i]);
                let (u, v) = (rep[base + i], rep[base + j]);
                if u == v || piece_ok(&samples, &tri, &out_edges, u, v) {
                    continue;
                }
                let m = split_point(ring[i], ring[j]).ok_or(Error::Degenerate {
                    what: "boundary samples too close together to recover the boundary",
                })?;
                out.push(Sample {
                    p: m,
                    corner: false,
                });
                any = true;
            }
            base += n;
            next_rings.push(out);
        }
        if !any {
            return Ok(Recovered {
                samples,
                tri,
                rep,
                out_edges,
            });
        }
        for (r, n) in rings.iter_mut().zip(next_rings) {
            *r = n;
        }
    }
    Err(Error::Degenerate {
        what: "the boundary could not be recovered in the Delaunay triangulation (a vertex on another edge, or corners too sharp for the sampling)",
    })
}

/// The half-edges leaving each vertex (compressed rows), to find the half-edge `u → v`.
struct Outgoing {
    start: Vec<u32>,
    edges: Vec<u32>,
}

impl Outgoing {
    fn new(tri: &crate::Triangulation, n: usize) -> Outgoing {
        let tris = tri.triangles();
        let mut start = vec![0u32; n + 1];
        for t in tris {
            for &v in t {
                start[v as usize + 1] += 1;
            }
        }
        for i in 0..n {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut edges = vec![0u32; 3 * tris.len()];
        for (t, tr) in tris.iter().enumerate() {
            for (k, &v) in tr.iter().enumerate() {
                edges[fill[v as usize] as usize] = 3 * t as u32 + k as u32;
                fill[v as usize] += 1;
            }
        }
        Outgoing { start, edges }
    }

    /// The half-edge `u → v` (its triangle is on the left), if the triangulation has one.
    fn find(&self, tri: &crate::Triangulation, u: u32, v: u32) -> Option<u32> {
        let row = &self.edges[self.start[u as usize] as usize..self.start[u as usize + 1] as usize];
        let tris = tri.triangles();
        row.iter()
            .copied()
            .find(|&e| tris[(e / 3) as usize][((e % 3 + 1) % 3) as usize] == v)
    }
}

fn apex(tri: &crate::Triangulation, e: u32) -> u32 {
    tri.triangles()[(e / 3) as usize][((e % 3 + 2) % 3) as usize]
}

/// Is `u → v` an edge with no apex strictly inside its diametral circle?
fn piece_ok(
    pts: &[Point2],
    tri: &crate::Triangulation,
    out_edges: &Outgoing,
    u: u32,
    v: u32,
) -> bool {
    let Some(e) = out_edges
        .find(tri, u, v)
        .or_else(|| out_edges.find(tri, v, u))
    else {
        return false;
    };
    let (p, q) = (pts[u as usize], pts[v as usize]);
    let encroached = |e: u32| {
        let a = pts[apex(tri, e) as usize];
        dot_sign(a, p, a, q) == Ordering::Less
    };
    let twin = tri.halfedges()[e as usize];
    !(encroached(e) || (twin != NONE && encroached(twin)))
}

/// Barrier half-edges (both directions of each boundary piece) and the inside flag of every
/// triangle, by flood fill from the pieces' sides.
fn label(r: &Recovered, rings: &[Vec<u32>]) -> Result<Inside, Error> {
    let (tri, rep) = (&r.tri, &r.rep);
    let half = tri.halfedges();
    let mut barrier = vec![false; half.len()];
    let mut fill = Fill {
        state: vec![0; tri.triangles().len()],
        stack: Vec::new(),
    };
    for ring in rings {
        let n = ring.len();
        for i in 0..n {
            let (u, v) = (rep[ring[i] as usize], rep[ring[(i + 1) % n] as usize]);
            if u == v {
                continue;
            }
            // A recovered piece with no triangle on its left has the unbounded face there.
            let e = r.out_edges.find(tri, u, v).ok_or_else(inconsistent)?;
            barrier[e as usize] = true;
            fill.set(e / 3, INSIDE)?;
            let twin = half[e as usize];
            if twin != NONE {
                barrier[twin as usize] = true;
                fill.set(twin / 3, OUTSIDE)?;
            }
        }
    }
    // The unbounded face is outside.
    for e in 0..half.len() {
        if half[e] == NONE && !barrier[e] {
            fill.set(e as u32 / 3, OUTSIDE)?;
        }
    }
    while let Some(t) = fill.stack.pop() {
        let s = fill.state[t as usize];
        for k in 0..3 {
            let e = 3 * t as usize + k;
            if !barrier[e] && half[e] != NONE {
                fill.set(half[e] / 3, s)?;
            }
        }
    }
    Ok(Inside {
        inside: fill.state.iter().map(|&s| s == INSIDE).collect(),
        barrier,
    })
}

const INSIDE: u8 = 1;
const OUTSIDE: u8 = 2;

fn inconsistent() -> Error {
    Error::Degenerate {
        what: "the sampled rings do not bound a consistent interior",
    }
}

/// Triangle labels (0 = not yet reached) and the triangles whose neighbours are still to visit.
struct Fill {
    state: Vec<u8>,
    stack: Vec<u32>,
}

impl Fill {
    fn set(&mut self, t: u32, s: u8) -> Result<(), Error> {
        match self.state[t as usize] {
            0 => {
                self.state[t as usize] = s;
                self.stack.push(t);
                Ok(())
            }
            x if x == s => Ok(()),
            _ => Err(inconsistent()),
        }
    }
}

struct Inside {
    inside: Vec<bool>,
    barrier: Vec<bool>,
}

/// Angle at `a` in the triangle `p a q`, radians (rounded).
fn apex_angle(p: Point2, a: Point2, q: Point2) -> f64 {
    let (ux, uy) = (p[0] - a[0], p[1] - a[1]);
    let (vx, vy) = (q[0] - a[0], q[1] - a[1]);
    let (up, _) = crate::point::pow2_scale(ux.abs().max(uy.abs()).max(vx.abs()).max(vy.abs()));
    let (ux, uy, vx, vy) = (ux * up, uy * up, vx * up, vy * up);
    (ux * vy - uy * vx).abs().atan2(ux * vx + uy * vy)
}

/// The largest angle at which `pq` is seen from the Voronoi edge between the circumcentres of
/// `p q a` (`a` left of `p → q`) and `q p b`, degrees.
fn max_subtended(p: Point2, q: Point2, a: Point2, b: Point2) -> f64 {
    let acute_a = dot_sign(a, p, a, q);
    let acute_b = dot_sign(b, p, b, q);
    // The centre of p q a is on a's side iff the angle at a is acute (on pq when right).
    if acute_a != Ordering::Less && acute_b != Ordering::Less {
        return 180.0;
    }
    let central = |x: f64| 2.0 * x.min(std::f64::consts::PI - x);
    central(apex_angle(p, a, q))
        .max(central(apex_angle(p, b, q)))
        .to_degrees()
}

/// The axis graph on triangle ids (merged cocircular triangles share a representative).
struct Graph {
    centre: Vec<Point2>,
    radius: Vec<f64>,
    edges: Vec<[u32; 2]>,
    /// Inside clusters with no Voronoi edge at all (a cocircular polygon): the axis is a point.
    lonely: Vec<u32>,
}

fn voronoi_graph(
    pts: &[Point2],
    tri: &crate::Triangulation,
    inside: &Inside,
    o: &Options,
) -> Graph {
    let tris = tri.triangles();
    let half = tri.halfedges();
    let mut groups = UnionFind::new(tris.len());
    let interior = |e: usize| {
        half[e] != NONE
            && (half[e] as usize) > e
            && !inside.barrier[e]
            && inside.inside[e / 3]
            && inside.inside[half[e] as usize / 3]
    };
    for e in 0..half.len() {
        if !interior(e) {
            continue;
        }
        let t = tris[e / 3].map(|i| pts[i as usize]);
        let d = pts[apex(tri, half[e]) as usize];
        if incircle(t[0], t[1], t[2], d) == CircleSide::On {
            groups.union(e as u32 / 3, half[e] / 3);
        }
    }
    // Each cocircular group is one axis vertex, named by its smallest triangle.
    let root = groups.smallest_members();
    let mut centre = vec![[f64::NAN; 2]; tris.len()];
    let mut radius = vec![f64::NAN; tris.len()];
    for t in 0..tris.len() {
        if inside.inside[t] && root[t] == t as u32 {
            let [a, b, c] = tris[t].map(|i| pts[i as usize]);
            centre[t] = circumcenter(a, b, c);
            radius[t] = dist2(centre[t], a);
        }
    }
    let lambda = [o.lambda, 0.0];
    let mut edges = Vec::new();
    let mut touched = vec![false; tris.len()];
    for e in 0..half.len() {
        if !interior(e) {
            continue;
        }
        let (a, b) = (root[e / 3], root[half[e] as usize / 3]);
        if a == b {
            continue;
        }
        touched[a as usize] = true;
        touched[b as usize] = true;
        let tr = tris[e / 3];
        let p = pts[tr[e % 3] as usize];
        let q = pts[tr[(e % 3 + 1) % 3] as usize];
        if o.lambda > 0.0 && cmp_dist2(p, q, [0.0, 0.0], lambda) == Ordering::Less {
            continue;
        }
        if o.angle > 0.0 {
            let x = pts[apex(tri, e as u32) as usize];
            let y = pts[apex(tri, half[e]) as usize];
            if max_subtended(p, q, x, y) < o.angle {
                continue;
            }
        }
        edges.push([a.min(b), a.max(b)]);
    }
    edges.sort_unstable();
    edges.dedup();
    let lonely = (0..tris.len() as u32)
        .filter(|&t| inside.inside[t as usize] && root[t as usize] == t && !touched[t as usize])
        .collect();
    Graph {
        centre,
        radius,
        edges,
        lonely,
    }
}

impl Graph {
    fn adjacency(&self) -> Vec<Vec<(u32, usize)>> {
        let mut adj = vec![Vec::new(); self.centre.len()];
        for (k, &[a, b]) in self.edges.iter().enumerate() {
            adj[a as usize].push((b, k));
            adj[b as usize].push((a, k));
        }
        adj
    }

    /// Chains of edge ids between vertices of degree ≠ 2 (and closed loops), with their end
    /// vertices, in a deterministic order.
    fn chains(&self, adj: &[Vec<(u32, usize)>]) -> Vec<(Vec<u32>, Vec<usize>)> {
        let mut used = vec![false; self.edges.len()];
        let mut out = Vec::new();
        let walk = |start: u32, first: (u32, usize), used: &mut [bool]| {
            let mut verts = vec![start];
            let mut ids = Vec::new();
            let (mut at, mut via) = first;
            loop {
                used[via] = true;
                ids.push(via);
                verts.push(at);
                if adj[at as usize].len() != 2 || at == start {
                    break;
                }
                let Some(&nx) = adj[at as usize].iter().find(|&&(_, k)| !used[k]) else {
                    break;
                };
                (at, via) = nx;
            }
            (verts, ids)
        };
        for (v, around) in adj.iter().enumerate() {
            if around.is_empty() || around.len() == 2 {
                continue;
            }
            for &n in around {
                if !used[n.1] {
                    out.push(walk(v as u32, n, &mut used));
                }
            }
        }
        for (v, around) in adj.iter().enumerate() {
            for &n in around {
                if !used[n.1] {
                    out.push(walk(v as u32, n, &mut used));
                }
            }
        }
        out
    }

    fn prune_branches(&mut self, min: f64) {
        // Short pieces the filters cut off (an end-to-end path), except the longest one when
        // nothing else would remain.
        let adj = self.adjacency();
        let centre = self.centre.clone();
        let length = |verts: &[u32]| -> f64 {
            verts
                .windows(2)
                .map(|w| dist2(centre[w[0] as usize], centre[w[1] as usize]))
                .sum()
        };
        let mut removed = vec![false; self.edges.len()];
        let mut pieces: Vec<(f64, Vec<usize>)> = Vec::new();
        for (verts, ids) in self.chains(&adj) {
            let (s, t) = (verts[0], verts[verts.len() - 1]);
            if s != t && adj[s as usize].len() == 1 && adj[t as usize].len() == 1 {
                let len = length(&verts);
                if len < min {
                    pieces.push((len, ids));
                }
            }
        }
        let short: usize = pieces.iter().map(|p| p.1.len()).sum();
        if short == self.edges.len() {
            // Everything is short: keep the longest piece.
            if let Some(k) = (0..pieces.len()).max_by(|&a, &b| pieces[a].0.total_cmp(&pieces[b].0))
            {
                pieces.swap_remove(k);
            }
        }
        for (_, ids) in pieces {
            for k in ids {
                removed[k] = true;
            }
        }
        self.drop_edges(&removed);
        loop {
            let adj = self.adjacency();
            let mut chains: Vec<(f64, u32, Vec<usize>)> = Vec::new();
            for (verts, ids) in self.chains(&adj) {
                let (s, t) = (verts[0], verts[verts.len() - 1]);
                let (ds, dt) = (adj[s as usize].len(), adj[t as usize].len());
                let branch = match (ds, dt) {
                    (1, d) if d >= 3 => t,
                    (d, 1) if d >= 3 => s,
                    _ => continue,
                };
                let len = length(&verts);
                if len < min {
                    chains.push((len, branch, ids));
                }
            }
            if chains.is_empty() {
                return;
            }
            chains.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut degree: Vec<usize> = adj.iter().map(Vec::len).collect();
            let mut removed = vec![false; self.edges.len()];
            let mut any = false;
            for (_, branch, ids) in chains {
                // A branch point keeps at least two branches, so pruning never disconnects.
                if degree[branch as usize] <= 2 {
                    continue;
                }
                degree[branch as usize] -= 1;
                for k in ids {
                    removed[k] = true;
                }
                any = true;
            }
            if !any {
                return;
            }
            self.drop_edges(&removed);
        }
    }

    fn drop_edges(&mut self, removed: &[bool]) {
        let mut k = 0;
        self.edges.retain(|_| {
            k += 1;
            !removed[k - 1]
        });
    }

    fn finish(self, samples: Vec<Point2>, sample_rings: Vec<Vec<u32>>) -> MedialAxis {
        let adj = self.adjacency();
        let mut id = vec![u32::MAX; self.centre.len()];
        let mut vertices = Vec::new();
        let mut radii = Vec::new();
        for (t, a) in adj.iter().enumerate() {
            if !a.is_empty() || self.lonely.binary_search(&(t as u32)).is_ok() {
                id[t] = vertices.len() as u32;
                vertices.push(self.centre[t]);
                radii.push(self.radius[t]);
            }
        }
        let mut polylines: Vec<Vec<u32>> = self
            .chains(&adj)
            .into_iter()
            .map(|(verts, _)| verts.iter().map(|&v| id[v as usize]).collect())
            .collect();
        polylines.extend(self.lonely.iter().map(|&t| vec![id[t as usize]]));
        let mut edges: Vec<[u32; 2]> = self
            .edges
            .iter()
            .map(|e| {
                let (a, b) = (id[e[0] as usize], id[e[1] as usize]);
                [a.min(b), a.max(b)]
            })
            .collect();
        edges.sort_unstable();
        MedialAxis {
            samples,
            sample_rings,
            vertices,
            radii,
            edges,
            polylines,
        }
    }
}
