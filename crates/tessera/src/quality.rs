//! Angles and mesh quality of triangulations.
//!
//! [`surface`] gives the topology of any triangle mesh (Euler characteristic, boundary,
//! manifoldness, orientation, genus): exact counts, no coordinates. The rest measures shapes.
//!
//! Everything measured here is a *construction* (ordinary floating point, not exact): angles come
//! from `atan2(|cross|, dot)` of the edge vectors, which is accurate to a few ulps even for
//! needle triangles, and each triangle is first translated to its first vertex and scaled by
//! a power of two to unit size, so 1e-300 and 1e300 coordinates give the same values as
//! unit-scale ones. Triangles naming points outside the slice are skipped.

use std::cmp::Ordering;

use crate::predicates::{orient2d, Orientation};
use crate::triangulation::Triangulation;
use crate::{Point2, Point3};

mod surface;
pub use surface::{surface, Surface};

/// The triangle's vertices translated to the first and scaled by a power of two (exact) so
/// the largest coordinate difference is in [1, 2): no overflow or underflow in the products.
fn normalized(points: &[Point2], t: [u32; 3]) -> Option<[Point2; 3]> {
    Some(normalize([
        *points.get(t[0] as usize)?,
        *points.get(t[1] as usize)?,
        *points.get(t[2] as usize)?,
    ]))
}

/// The power-of-two factor (as two steps, so neither overflows) that brings `m`, the largest
/// coordinate difference, into [1, 2); `None` for 0 or a non-finite `m`.
fn unit_factor(m: f64) -> Option<(f64, f64)> {
    if !(m > 0.0 && m.is_finite()) {
        return None;
    }
    let e = m.log2().floor() as i32;
    Some((2f64.powi(-(e / 2)), 2f64.powi(-(e - e / 2))))
}

fn normalize([a, b, c]: [Point2; 3]) -> [Point2; 3] {
    let d = [[b[0] - a[0], b[1] - a[1]], [c[0] - a[0], c[1] - a[1]]];
    let m = d.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    let Some((half, rest)) = unit_factor(m) else {
        return [[0.0; 2], d[0], d[1]];
    };
    let s = |v: Point2| [v[0] * half * rest, v[1] * half * rest];
    [[0.0; 2], s(d[0]), s(d[1])]
}

fn normalize3([a, b, c]: [Point3; 3]) -> [Point3; 3] {
    let sub = |p: Point3| [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
    let d = [sub(b), sub(c)];
    let m = d.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    let Some((half, rest)) = unit_factor(m) else {
        return [[0.0; 3], d[0], d[1]];
    };
    let s = |v: Point3| v.map(|x| x * half * rest);
    [[0.0; 3], s(d[0]), s(d[1])]
}

/// The quality of one triangle: its interior angles and its aspect ratio (constructions, as
/// everything here). [`triangle`] gives it for 2D points, [`triangle3`] for 3D ones.
///
/// ```
/// let q = tessera::quality::triangle([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]);
/// assert!((q.max_angle().to_degrees() - 90.0).abs() < 1e-12);
/// assert!((q.min_angle().to_degrees() - 45.0).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleQuality {
    /// The interior angles (radians) at the three vertices, in the order given; they sum to π
    /// (up to rounding). A repeated vertex has angle 0 at both copies.
    pub angles: [f64; 3],
    /// Circumradius / (2 × inradius): 1 for an equilateral triangle, larger for worse shapes,
    /// infinite for a degenerate one.
    pub aspect: f64,
}

impl TriangleQuality {
    /// The smallest angle (radians).
    pub fn min_angle(&self) -> f64 {
        self.angles.iter().copied().fold(f64::INFINITY, f64::min)
    }

    /// The largest angle (radians).
    pub fn max_angle(&self) -> f64 {
        self.angles
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

/// The angles and aspect ratio of the triangle `a b c` (2D, either orientation). O(1); the
/// triangle is translated and scaled by a power of two first, so any finite scale gives the
/// values of the unit-scale triangle.
///
/// ```
/// let h = 3f64.sqrt() / 2.0;
/// let q = tessera::quality::triangle([0.0, 0.0], [1e300, 0.0], [0.5e300, h * 1e300]);
/// assert!((q.aspect - 1.0).abs() < 1e-12);
/// assert!(q.angles.iter().all(|a| (a.to_degrees() - 60.0).abs() < 1e-9));
/// ```
pub fn triangle(a: Point2, b: Point2, c: Point2) -> TriangleQuality {
    let t = normalize([a, b, c]);
    TriangleQuality {
        angles: triangle_angles(t),
        aspect: aspect(t),
    }
}

/// The angles and aspect ratio of the 3D triangle `a b c` (in its own plane). O(1);
/// translated and scaled by a power of two first, as [`triangle`].
///
/// ```
/// let q = tessera::quality::triangle3([0.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]);
/// assert!((q.angles[0].to_degrees() - 90.0).abs() < 1e-12);
/// assert!((q.angles[1].to_degrees() - 45.0).abs() < 1e-12);
/// ```
pub fn triangle3(a: Point3, b: Point3, c: Point3) -> TriangleQuality {
    let [p, q, r] = normalize3([a, b, c]);
    let sub = |u: Point3, v: Point3| [u[0] - v[0], u[1] - v[1], u[2] - v[2]];
    let cross = |u: Point3, v: Point3| {
        [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ]
    };
    let norm = |u: Point3| (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
    let ang = |o: Point3, x: Point3, y: Point3| {
        let (u, v) = (sub(x, o), sub(y, o));
        let dot = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
        norm(cross(u, v)).atan2(dot)
    };
    let (la, lb, lc) = (norm(sub(q, r)), norm(sub(r, p)), norm(sub(p, q)));
    let k = 0.5 * norm(cross(sub(q, p), sub(r, p)));
    TriangleQuality {
        angles: [ang(p, q, r), ang(q, r, p), ang(r, p, q)],
        aspect: aspect_of(la, lb, lc, k),
    }
}

/// The three interior angles (radians) at the vertices `[a, b, c]` of a normalized triangle.
fn triangle_angles([a, b, c]: [Point2; 3]) -> [f64; 3] {
    let ang = |o: Point2, p: Point2, q: Point2| {
        let (u, v) = ([p[0] - o[0], p[1] - o[1]], [q[0] - o[0], q[1] - o[1]]);
        let cross = u[0] * v[1] - u[1] * v[0];
        let dot = u[0] * v[0] + u[1] * v[1];
        cross.abs().atan2(dot)
    };
    [ang(a, b, c), ang(b, c, a), ang(c, a, b)]
}

/// The angle sequence of `tri`: all 3t interior angles in radians, sorted ascending (the
/// lecture's A(T)). O(t log t).
///
/// ```
/// use tessera::triangulation::{Triangulation, NONE};
/// use tessera::quality::angles;
/// let pts = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
/// let t = Triangulation::from_parts(3, vec![[0, 1, 2]], vec![NONE; 3], vec![0, 1, 2], vec![]);
/// let a = angles(&pts, &t);
/// assert!((a[0] - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
/// assert!((a[2] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// ```
pub fn angles(points: &[Point2], tri: &Triangulation) -> Vec<f64> {
    let mut out: Vec<f64> = tri
        .triangles()
        .iter()
        .filter_map(|&t| normalized(points, t))
        .flat_map(triangle_angles)
        .collect();
    out.sort_unstable_by(f64::total_cmp);
    out
}

/// Compares two angle sequences lexicographically (smallest angles first): `Greater` means
/// `a` is *fatter* than `b`. Among all triangulations of a point set the Delaunay
/// triangulation has the lexicographically largest sequence (for points in general position).
/// Floating point, so sequences equal in exact arithmetic may compare unequal in the last
/// bits. A proper prefix is smaller. O(min(|a|, |b|)).
///
/// ```
/// use tessera::quality::compare_angle_sequences;
/// use std::cmp::Ordering;
/// assert_eq!(compare_angle_sequences(&[0.5, 1.0, 1.6], &[0.4, 1.2, 1.5]), Ordering::Greater);
/// assert_eq!(compare_angle_sequences(&[0.5, 1.0], &[0.5, 1.0]), Ordering::Equal);
/// ```
pub fn compare_angle_sequences(a: &[f64], b: &[f64]) -> Ordering {
    for (x, y) in a.iter().zip(b) {
        match x.total_cmp(y) {
            Ordering::Equal => {}
            o => return o,
        }
    }
    a.len().cmp(&b.len())
}

/// The smallest interior angle (radians), `None` without triangles. O(t).
///
/// ```
/// use tessera::triangulation::{Triangulation, NONE};
/// let pts = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
/// let t = Triangulation::from_parts(3, vec![[0, 1, 2]], vec![NONE; 3], vec![0, 1, 2], vec![]);
/// let m = tessera::quality::min_angle(&pts, &t).unwrap_or(0.0);
/// assert!((m.to_degrees() - 45.0).abs() < 1e-12);
/// ```
pub fn min_angle(points: &[Point2], tri: &Triangulation) -> Option<f64> {
    tri.triangles()
        .iter()
        .filter_map(|&t| normalized(points, t))
        .flat_map(triangle_angles)
        .min_by(f64::total_cmp)
}

/// The largest interior angle (radians), `None` without triangles. O(t).
///
/// ```
/// use tessera::triangulation::{Triangulation, NONE};
/// let pts = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
/// let t = Triangulation::from_parts(3, vec![[0, 1, 2]], vec![NONE; 3], vec![0, 1, 2], vec![]);
/// let m = tessera::quality::max_angle(&pts, &t).unwrap_or(0.0);
/// assert!((m.to_degrees() - 90.0).abs() < 1e-12);
/// ```
pub fn max_angle(points: &[Point2], tri: &Triangulation) -> Option<f64> {
    tri.triangles()
        .iter()
        .filter_map(|&t| normalized(points, t))
        .flat_map(triangle_angles)
        .max_by(f64::total_cmp)
}

/// Aspect ratio of one normalized triangle: circumradius / (2 × inradius)
/// = abc·s / (8K²) with side lengths a, b, c, semi-perimeter s and area K. 1 for an
/// equilateral triangle, larger for worse shapes, infinite for a degenerate one.
fn aspect([p, q, r]: [Point2; 3]) -> f64 {
    let len = |u: Point2, v: Point2| (u[0] - v[0]).hypot(u[1] - v[1]);
    let cross = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
    aspect_of(len(q, r), len(r, p), len(p, q), 0.5 * cross.abs())
}

/// abc·s / (8K²) from the side lengths and the area; infinite for zero area.
fn aspect_of(a: f64, b: f64, c: f64, k: f64) -> f64 {
    if k == 0.0 {
        return f64::INFINITY;
    }
    let s = 0.5 * (a + b + c);
    a * b * c * s / (8.0 * k * k)
}

/// The aspect ratio of every triangle, in triangle order: circumradius / (2 × inradius), 1 for
/// an equilateral triangle, growing without bound for slivers. O(t).
///
/// ```
/// use tessera::triangulation::{Triangulation, NONE};
/// let h = 3f64.sqrt() / 2.0;
/// let pts = [[0.0, 0.0], [1.0, 0.0], [0.5, h]];
/// let t = Triangulation::from_parts(3, vec![[0, 1, 2]], vec![NONE; 3], vec![0, 1, 2], vec![]);
/// let r = tessera::quality::aspect_ratios(&pts, &t);
/// assert!((r[0] - 1.0).abs() < 1e-12);
/// ```
pub fn aspect_ratios(points: &[Point2], tri: &Triangulation) -> Vec<f64> {
    tri.triangles()
        .iter()
        .filter_map(|&t| normalized(points, t))
        .map(aspect)
        .collect()
}

/// Summary statistics of a triangulation (see [`stats`]). Angles in degrees; the angle and
/// aspect fields are `NaN` when there are no triangles.
///
/// ```
/// use tessera::triangulation::{Triangulation, NONE};
/// let pts = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
/// let t = Triangulation::from_parts(3, vec![[0, 1, 2]], vec![NONE; 3], vec![0, 1, 2], vec![]);
/// let s = tessera::quality::stats(&pts, &t);
/// assert_eq!((s.triangles, s.edges, s.hull), (1, 3, 3));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct Stats {
    /// Number of input points (duplicates included).
    pub points: usize,
    /// Number of distinct points (input points minus dropped duplicates).
    pub vertices: usize,
    /// Number of dropped duplicates.
    pub duplicates: usize,
    /// Number of triangles.
    pub triangles: usize,
    /// Number of undirected edges.
    pub edges: usize,
    /// Number of hull (boundary) vertices, collinear ones included.
    pub hull: usize,
    /// Smallest interior angle, degrees.
    pub min_angle_deg: f64,
    /// Largest interior angle, degrees.
    pub max_angle_deg: f64,
    /// Mean aspect ratio (circumradius / (2 × inradius)).
    pub mean_aspect: f64,
    /// Largest aspect ratio.
    pub max_aspect: f64,
}

/// Counts, extreme angles and aspect ratios of `tri` in one pass. O(t).
///
/// ```
/// use tessera::triangulation::{Triangulation, NONE};
/// let h = 3f64.sqrt() / 2.0;
/// let pts = [[0.0, 0.0], [1.0, 0.0], [0.5, h]];
/// let t = Triangulation::from_parts(3, vec![[0, 1, 2]], vec![NONE; 3], vec![0, 1, 2], vec![]);
/// let s = tessera::quality::stats(&pts, &t);
/// assert!((s.min_angle_deg - 60.0).abs() < 1e-9 && (s.max_aspect - 1.0).abs() < 1e-12);
/// ```
pub fn stats(points: &[Point2], tri: &Triangulation) -> Stats {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut sum, mut worst, mut count) = (0.0, f64::NEG_INFINITY, 0usize);
    for &[a, b, c] in tri.triangles() {
        let (Some(&a), Some(&b), Some(&c)) = (
            points.get(a as usize),
            points.get(b as usize),
            points.get(c as usize),
        ) else {
            continue;
        };
        let q = triangle(a, b, c);
        lo = lo.min(q.min_angle());
        hi = hi.max(q.max_angle());
        sum += q.aspect;
        worst = worst.max(q.aspect);
        count += 1;
    }
    let none = count == 0;
    let pick = |v: f64| if none { f64::NAN } else { v };
    Stats {
        points: tri.num_points(),
        vertices: tri.num_points().saturating_sub(tri.duplicates().len()),
        duplicates: tri.duplicates().len(),
        triangles: tri.num_triangles(),
        edges: tri.num_edges(),
        hull: tri.hull().len(),
        min_angle_deg: pick(lo.to_degrees()),
        max_angle_deg: pick(hi.to_degrees()),
        mean_aspect: pick(sum / count.max(1) as f64),
        max_aspect: pick(worst),
    }
}

/// Angle and aspect statistics of the faces of any triangle mesh (see [`mesh`], [`mesh3`]),
/// with the exact count of flat faces. Angles in degrees; the angle and aspect fields are
/// `NaN` when no face is measured.
///
/// ```
/// let pts = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [2.0, 0.0]];
/// let q = tessera::quality::mesh(&pts, &[[0, 1, 2], [0, 3, 1]]);
/// assert_eq!((q.faces, q.flat, q.clockwise), (2, 1, Some(0)));
/// assert!((q.max_angle_deg - 180.0).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct MeshQuality {
    /// Faces measured (those naming points past the slice are skipped).
    pub faces: usize,
    /// Faces whose corners are collinear or repeated (zero area), decided exactly.
    pub flat: usize,
    /// 2D only: faces that are strictly clockwise (exact); `None` for 3D meshes.
    pub clockwise: Option<usize>,
    /// Smallest interior angle, degrees.
    pub min_angle_deg: f64,
    /// Largest interior angle, degrees.
    pub max_angle_deg: f64,
    /// Mean aspect ratio (circumradius / (2 × inradius)) over the faces that are not flat.
    pub mean_aspect: f64,
    /// Largest aspect ratio (infinite when a face is flat).
    pub max_aspect: f64,
}

/// Folds per-face qualities into a [`MeshQuality`].
#[derive(Default)]
struct Fold {
    faces: usize,
    flat: usize,
    lo: Option<f64>,
    hi: Option<f64>,
    sum: f64,
    finite: usize,
    worst: Option<f64>,
}

impl Fold {
    fn add(&mut self, q: TriangleQuality, flat: bool) {
        self.faces += 1;
        self.flat += usize::from(flat);
        self.lo = Some(self.lo.map_or(q.min_angle(), |m| m.min(q.min_angle())));
        self.hi = Some(self.hi.map_or(q.max_angle(), |m| m.max(q.max_angle())));
        if !flat {
            self.sum += q.aspect;
            self.finite += 1;
        }
        let worst = if flat { f64::INFINITY } else { q.aspect };
        self.worst = Some(self.worst.map_or(worst, |m| m.max(worst)));
    }

    fn finish(self, clockwise: Option<usize>) -> MeshQuality {
        MeshQuality {
            faces: self.faces,
            flat: self.flat,
            clockwise,
            min_angle_deg: self.lo.map_or(f64::NAN, f64::to_degrees),
            max_angle_deg: self.hi.map_or(f64::NAN, f64::to_degrees),
            mean_aspect: if self.finite > 0 {
                self.sum / self.finite as f64
            } else {
                f64::NAN
            },
            max_aspect: self.worst.unwrap_or(f64::NAN),
        }
    }
}

/// Angle, aspect and orientation statistics of the faces of a planar triangle mesh (any
/// mesh, not only a triangulation of its points): per face [`triangle`], flat and clockwise
/// faces by exact `orient2d`. O(F).
///
/// ```
/// let h = 3f64.sqrt() / 2.0;
/// let q = tessera::quality::mesh(&[[0.0, 0.0], [1.0, 0.0], [0.5, h]], &[[0, 2, 1]]);
/// assert_eq!(q.clockwise, Some(1));
/// assert!((q.min_angle_deg - 60.0).abs() < 1e-9 && (q.max_aspect - 1.0).abs() < 1e-12);
/// ```
pub fn mesh(points: &[Point2], faces: &[[u32; 3]]) -> MeshQuality {
    let mut fold = Fold::default();
    let mut clockwise = 0;
    for f in faces {
        let Some([a, b, c]) = corners(points, f) else {
            continue;
        };
        let turn = orient2d(a, b, c);
        clockwise += usize::from(turn == Orientation::Cw);
        fold.add(triangle(a, b, c), turn == Orientation::Collinear);
    }
    fold.finish(Some(clockwise))
}

/// Angle and aspect statistics of the faces of a 3D triangle mesh: per face [`triangle3`]
/// (a construction), flat faces exactly (corners collinear in every coordinate projection).
/// O(F).
///
/// ```
/// let pts = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// let q = tessera::quality::mesh3(&pts, &[[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]]);
/// assert_eq!((q.faces, q.flat, q.clockwise), (4, 0, None));
/// assert!((q.max_angle_deg - 90.0).abs() < 1e-12 && (q.min_angle_deg - 45.0).abs() < 1e-12);
/// ```
pub fn mesh3(points: &[Point3], faces: &[[u32; 3]]) -> MeshQuality {
    let mut fold = Fold::default();
    for f in faces {
        let Some([a, b, c]) = corners(points, f) else {
            continue;
        };
        fold.add(triangle3(a, b, c), crate::hull3d::collinear3(a, b, c));
    }
    fold.finish(None)
}

fn corners<P: Copy>(points: &[P], f: &[u32; 3]) -> Option<[P; 3]> {
    Some([
        *points.get(f[0] as usize)?,
        *points.get(f[1] as usize)?,
        *points.get(f[2] as usize)?,
    ])
}
