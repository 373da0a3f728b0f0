//! Measures of a 3D hull: enclosed volume, surface area and farthest pair of points.
//!
//! The hull's faces are wound counter-clockwise seen from outside (decided exactly), so the
//! signed tetrahedra from a point inside are all positive and their sum is the volume with no
//! cancellation between faces. Volume, area and distances are rounded constructions: each
//! term is computed in floating point on coordinates translated to a point inside and scaled
//! by a power of two (exact, so 1e-300 and 1e300 hulls give their values unless the value
//! itself is out of range), and the terms are added with compensated (Neumaier) summation,
//! so the sum's error does not grow with the number of faces. The farthest pair is chosen
//! exactly.

use super::Hull3;
use crate::predicates::cmp_dist3;
use crate::Point3;
use std::cmp::Ordering;

/// A compensated running sum (Neumaier's variant of Kahan's): the rounding error of each
/// addition is kept apart and added back at the end.
#[derive(Default)]
struct Sum {
    sum: f64,
    carry: f64,
}

impl Sum {
    fn add(&mut self, x: f64) {
        let t = self.sum + x;
        self.carry += if self.sum.abs() >= x.abs() {
            (self.sum - t) + x
        } else {
            (x - t) + self.sum
        };
        self.sum = t;
    }

    fn total(&self) -> f64 {
        self.sum + self.carry
    }
}

fn sub(a: Point3, b: Point3) -> Point3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: Point3, b: Point3) -> Point3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: Point3, b: Point3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `x · 2^k` for any `k` (a few exact steps; rounds only at the ends of the range).
fn times_pow2(x: f64, k: i32) -> f64 {
    let mut x = x;
    let mut k = k;
    while k != 0 {
        let step = k.clamp(-1000, 1000);
        x *= 2f64.powi(step);
        k -= step;
    }
    x
}

/// Where the hull's measures are computed: coordinates translated to `o` (the mean of the
/// vertices, a point inside) and scaled by `2^-e`, so that every vertex lands in the box
/// `(-2, 2)³`. The translation is taken on halves so that spans near `f64::MAX` do not
/// overflow.
struct Frame {
    o: Point3,
    e: i32,
}

impl Frame {
    fn new(hull: &Hull3, points: &[Point3]) -> Frame {
        let n = hull.vertices.len().max(1) as f64;
        let mut o = [0.0; 3];
        for &v in &hull.vertices {
            let p = points[v as usize];
            for k in 0..3 {
                o[k] += p[k] / n;
            }
        }
        let m = hull.vertices.iter().fold(0.0f64, |m, &v| {
            let p = points[v as usize];
            (0..3).fold(m, |m, k| m.max((p[k] * 0.5 - o[k] * 0.5).abs()))
        });
        // |2 · half| / 2^e < 2 with e = ⌊log2 m⌋ + 1.
        let e = if m > 0.0 && m.is_finite() {
            m.log2().floor() as i32 + 1
        } else {
            0
        };
        Frame { o, e }
    }

    /// `p` in the frame: `(p − o) / 2^e`, from halves (exact scaling).
    fn local(&self, p: Point3) -> Point3 {
        [0, 1, 2].map(|k| times_pow2(p[k] * 0.5 - self.o[k] * 0.5, 1 - self.e))
    }
}

impl Hull3 {
    /// The enclosed volume: the sum of the tetrahedra from a point inside (the mean of the
    /// vertices) to every face, all positive since the faces are wound outward, added with
    /// compensated summation. A rounded construction, accurate to a few ulps of the volume
    /// for well-shaped hulls at any scale (infinite only when the volume exceeds `f64`).
    /// O(F).
    ///
    /// `points` must be the slice the hull was computed from.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    /// let v = tessera::hull3d::convex_hull(&pts)?.volume(&pts);
    /// assert!((v - 1.0 / 6.0).abs() < 1e-15);
    /// // The same tetrahedron at 1e100: its volume scales by 1e300, without overflow.
    /// let big: Vec<[f64; 3]> = pts.iter().map(|p| p.map(|x| x * 1e100)).collect();
    /// let w = tessera::hull3d::convex_hull(&big)?.volume(&big);
    /// assert!((w / 1e300 - 1.0 / 6.0).abs() < 1e-15);
    /// # Ok(())
    /// # }
    /// ```
    pub fn volume(&self, points: &[Point3]) -> f64 {
        if self.vertices.is_empty() {
            return 0.0;
        }
        let f = Frame::new(self, points);
        let p = |v: u32| f.local(points[v as usize]);
        let mut sum = Sum::default();
        for &[a, b, c] in &self.faces {
            sum.add(dot(p(a), cross(p(b), p(c))));
        }
        times_pow2(sum.total() / 6.0, 3 * f.e)
    }

    /// The surface area: the sum of the triangle areas, added with compensated summation. A
    /// rounded construction (each triangle's area from the cross product of two edges, at
    /// unit scale), accurate to a few ulps at any scale. O(F).
    ///
    /// `points` must be the slice the hull was computed from.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    /// let a = tessera::hull3d::convex_hull(&pts)?.area(&pts);
    /// assert!((a - (1.5 + 3f64.sqrt() / 2.0)).abs() < 1e-12);
    /// # Ok(())
    /// # }
    /// ```
    pub fn area(&self, points: &[Point3]) -> f64 {
        if self.vertices.is_empty() {
            return 0.0;
        }
        let f = Frame::new(self, points);
        let p = |v: u32| f.local(points[v as usize]);
        let mut sum = Sum::default();
        for &[a, b, c] in &self.faces {
            let n = cross(sub(p(b), p(a)), sub(p(c), p(a)));
            sum.add(dot(n, n).sqrt());
        }
        times_pow2(sum.total() / 2.0, 2 * f.e)
    }

    /// The farthest pair of input points `(i, j, distance)` with `i < j`: two hull vertices
    /// (the farthest pair of a set is always a pair of its extreme points). The pair is chosen
    /// exactly ([`cmp_dist3`]); among equally far pairs, the first in vertex order. The
    /// distance is a rounded construction.
    ///
    /// O(h²) for h hull vertices, in two stages: squared distances in floating point at unit
    /// scale (a tight loop over coordinate arrays) find every pair within a margin of the
    /// largest — a million times wider than their rounding, so no candidate can be missed —
    /// and exact comparisons choose among those few. Measured 0.1 to 0.25 s for h = 10⁴
    /// (every point of a sphere a vertex; a busy 2-core machine), 0.8 s for h = 3 · 10⁴: fine
    /// up to some 10⁴ hull vertices; hulls of real clouds have far fewer vertices than points.
    ///
    /// `points` must be the slice the hull was computed from.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let pts = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 3.0], [0.1, 0.1, 0.1]];
    /// let hull = tessera::hull3d::convex_hull(&pts)?;
    /// assert_eq!(hull.farthest_pair(&pts), (1, 3, 10f64.sqrt()));
    /// # Ok(())
    /// # }
    /// ```
    pub fn farthest_pair(&self, points: &[Point3]) -> (u32, u32, f64) {
        let v = &self.vertices;
        let p = |i: u32| points[i as usize];
        let (mut a, mut b) = match v.as_slice() {
            [x, y, ..] => (*x, *y),
            [x] => (*x, *x),
            [] => return (0, 0, 0.0),
        };
        // At unit scale nothing over- or underflows that matters, and each squared distance
        // is computed to within about ten ulps of itself (the translation, the differences
        // and the sums each round relative to their own result).
        let f = Frame::new(self, points);
        let local: Vec<Point3> = v.iter().map(|&i| f.local(p(i))).collect();
        let [xs, ys, zs] = [0, 1, 2].map(|k| local.iter().map(|q| q[k]).collect::<Vec<f64>>());
        let row = |i: usize| {
            let (x, y, z) = (xs[i], ys[i], zs[i]);
            xs[i + 1..]
                .iter()
                .zip(&ys[i + 1..])
                .zip(&zs[i + 1..])
                .map(move |((&u, &w), &t)| {
                    (u - x) * (u - x) + (w - y) * (w - y) + (t - z) * (t - z)
                })
        };
        let row_max: Vec<f64> = (0..v.len())
            .map(|i| row(i).fold(0.0f64, f64::max))
            .collect();
        let top = row_max.iter().copied().fold(0.0f64, f64::max);
        // Every pair whose computed square is within 1e-9 of the largest: the true farthest
        // pair is among them, as rounding moves a square by about 1e-15 of itself.
        let floor = top * (1.0 - 1e-9);
        for i in (0..v.len()).filter(|&i| row_max[i] >= floor) {
            for (k, d) in row(i).enumerate() {
                let j = v[i + 1 + k];
                if d >= floor && cmp_dist3(p(v[i]), p(j), p(a), p(b)) == Ordering::Greater {
                    (a, b) = (v[i], j);
                }
            }
        }
        let (a, b) = (a.min(b), a.max(b));
        (a, b, distance(p(a), p(b)))
    }
}

/// The distance between two points, rounded, without overflow or underflow of the squares.
fn distance(a: Point3, b: Point3) -> f64 {
    let d = [0, 1, 2].map(|k| a[k] * 0.5 - b[k] * 0.5);
    let m = d.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(m > 0.0 && m.is_finite()) {
        return 2.0 * m;
    }
    let e = m.log2().floor() as i32;
    let u = d.map(|x| times_pow2(x, -e));
    times_pow2(dot(u, u).sqrt(), e + 1)
}
