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
//!    piece's diametral circle (exact: [`dot_sign`](crate::predicates::dot_sign) of the apex angles). Pieces that fail are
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
//!    ([`incircle`](crate::predicates::incircle) is `On`) share their circumcentre, so they become one vertex (no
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
//!   comparison is [`cmp_dist2`](crate::predicates::cmp_dist2). Neighbouring samples are at most `spacing` apart, so a λ of
//!   a few spacings removes every edge between neighbours, while a branch of the true axis
//!   loses only its end, where the shape's width drops below λ (about λ/2 from a right corner).
//! * **Angle filter** ([`Options::angle`], degrees in `[0, 180]`): kept iff the angle `∠pxq`
//!   subtended by `pq` at some point `x` of the Voronoi edge is at least θ (the θ-medial axis
//!   of Foskey, Lin and Manocha). On the bisector of `pq` the angle grows towards `pq`, so the
//!   largest is 180° when the edge crosses `pq` and otherwise the one at the nearer end. Which
//!   side of `pq` each end lies on is exact (the circumcentre of `pqa` is on `a`'s side iff the
//!   angle at `a` is acute: [`dot_sign`](crate::predicates::dot_sign)); the angle value itself (twice the inscribed angle)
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

mod graph;
mod inside;
mod recovery;
mod sampling;

use crate::predicates::{orient2d, Orientation};
use crate::{Error, Point2};
use graph::voronoi_graph;
use inside::label;
use recovery::recover;
use sampling::sample;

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
/// A polygon whose largest coordinate is below 2⁻²⁰⁰ or above 2²⁰⁰ (subnormal sizes, sizes
/// whose squares overflow) is built scaled by a power of two and scaled back, so its axis is
/// the unit-size one rounded once.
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
    // The predicates answer alike at every scale, the constructions (sample points, centres,
    // radii) do not: on subnormal or near-overflow coordinates they lose their digits or
    // overflow. Such a polygon is scaled by a power of two (exact both ways up to the
    // result's own rounding), built near unit size and scaled back.
    let e = scale_exponent(rings);
    if e == 0 {
        return medial_axis_at_scale(rings, options);
    }
    let up = |x: f64| scale2(x, e);
    let scaled: Vec<Vec<Point2>> = rings
        .iter()
        .map(|r| r.iter().map(|p| p.map(up)).collect())
        .collect();
    let length = |x: f64| up(x).min(f64::MAX);
    let opts = Options {
        sampling: match options.sampling {
            Sampling::Spacing(d) => Sampling::Spacing(length(d)),
            Sampling::Vertices => Sampling::Vertices,
        },
        lambda: length(options.lambda),
        min_branch: length(options.min_branch),
        ..*options
    };
    let mut axis = medial_axis_at_scale(&scaled, &opts)?;
    let down = |x: f64| scale2(x, -e);
    for p in axis.samples.iter_mut().chain(axis.vertices.iter_mut()) {
        *p = p.map(down);
    }
    for r in &mut axis.radii {
        *r = down(*r);
    }
    Ok(axis)
}

/// The power of two that brings a polygon whose largest coordinate is below 2⁻²⁰⁰ or above
/// 2²⁰⁰ to about 1; 0 for every other polygon (the constructions are accurate there) and
/// where scaling down would round a small coordinate (a polygon mixing 1e268 with
/// subnormals): the scaled polygon must be the same polygon.
fn scale_exponent(rings: &[Vec<Point2>]) -> i32 {
    let coords = || rings.iter().flatten().flatten().map(|c| c.abs());
    let m = coords().fold(0.0f64, f64::max);
    if m == 0.0 || (2f64.powi(-200)..=2f64.powi(200)).contains(&m) {
        return 0;
    }
    // m = f · 2^b with f in [1, 2) (subnormals: from their leading bit).
    let b = if m >= f64::MIN_POSITIVE {
        ((m.to_bits() >> 52) & 0x7ff) as i32 - 1023
    } else {
        -1023 - (m.to_bits().leading_zeros() as i32 - 12)
    };
    let e = -b;
    if e < 0 {
        // Down: exact while every nonzero coordinate stays normal.
        let small = coords().filter(|&c| c > 0.0).fold(f64::INFINITY, f64::min);
        if scale2(small, e) < f64::MIN_POSITIVE {
            return 0;
        }
    }
    e
}

/// `x · 2^e` for |e| ≤ 2100, in two exact steps and at most one rounding (where the result
/// is subnormal): 2^e itself may not be a double.
fn scale2(x: f64, e: i32) -> f64 {
    let half = |k: i32| f64::from_bits(((k + 1023) as u64) << 52);
    let (a, b) = (e / 2, e - e / 2);
    // The step towards 1 first keeps the intermediate normal.
    let (first, second) = if e > 0 { (b, a) } else { (a, b) };
    x * half(first) * half(second)
}

/// [`medial_axis`] on rings already checked, at a scale where the constructions are accurate.
fn medial_axis_at_scale(rings: &[Vec<Point2>], options: &Options) -> Result<MedialAxis, Error> {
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
