//! Seeded 3D point generators: uniform and degenerate families for tests and benchmarks.
//!
//! Every generator is deterministic in its arguments. `cube` and `sphere` have the signature
//! `fn(usize, u64) -> Vec<[f64; 3]>` used by the benchmark crate.

use super::rng::Rng;
use tessera::Point3;

/// `n` points uniform in the cube `[-1, 1)^3`.
///
/// ```
/// let p = tessera_testing::gen3::cube(100, 1);
/// assert_eq!(p.len(), 100);
/// assert!(p.iter().flatten().all(|c| (-1.0..1.0).contains(c)));
/// ```
pub fn cube(n: usize, seed: u64) -> Vec<Point3> {
    let mut r = Rng::new(seed);
    (0..n)
        .map(|_| [r.range(-1.0, 1.0), r.range(-1.0, 1.0), r.range(-1.0, 1.0)])
        .collect()
}

/// `n` points on the unit sphere (normalised Gaussian vectors, so rounded: each lies within
/// an ulp or two of the sphere, and all of them are extreme points in practice).
///
/// ```
/// let p = tessera_testing::gen3::sphere(100, 1);
/// assert!(p.iter().all(|q| ((q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt() - 1.0).abs() < 1e-12));
/// ```
pub fn sphere(n: usize, seed: u64) -> Vec<Point3> {
    let mut r = Rng::new(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let v = [r.gaussian(), r.gaussian(), r.gaussian()];
        let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if len > 1e-3 {
            out.push(v.map(|c| c / len));
        }
    }
    out
}

/// `n` points uniform in the unit ball (rejection sampling from the cube).
///
/// ```
/// let p = tessera_testing::gen3::ball(50, 2);
/// assert!(p.iter().all(|q| q[0] * q[0] + q[1] * q[1] + q[2] * q[2] < 1.0));
/// ```
pub fn ball(n: usize, seed: u64) -> Vec<Point3> {
    let mut r = Rng::new(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let v = [r.range(-1.0, 1.0), r.range(-1.0, 1.0), r.range(-1.0, 1.0)];
        if v[0] * v[0] + v[1] * v[1] + v[2] * v[2] < 1.0 {
            out.push(v);
        }
    }
    out
}

/// `n` standard normal points.
///
/// ```
/// assert_eq!(tessera_testing::gen3::gaussian3(10, 3).len(), 10);
/// ```
pub fn gaussian3(n: usize, seed: u64) -> Vec<Point3> {
    let mut r = Rng::new(seed);
    (0..n)
        .map(|_| [r.gaussian(), r.gaussian(), r.gaussian()])
        .collect()
}

/// The `k × k × k` integer lattice `{0..k}^3` (massively coplanar and collinear).
///
/// ```
/// let g = tessera_testing::gen3::cubic_grid(3);
/// assert_eq!(g.len(), 27);
/// assert_eq!(g[26], [2.0, 2.0, 2.0]);
/// ```
pub fn cubic_grid(k: usize) -> Vec<Point3> {
    let mut out = Vec::with_capacity(k * k * k);
    for x in 0..k {
        for y in 0..k {
            for z in 0..k {
                out.push([x as f64, y as f64, z as f64]);
            }
        }
    }
    out
}

/// `n` random integer points in `{0..=m}^3`: small grids give every coplanar, collinear and
/// duplicate configuration with high probability.
///
/// ```
/// let p = tessera_testing::gen3::small_grid(20, 3, 9);
/// assert!(p.iter().flatten().all(|&c| c == c.round() && (0.0..=3.0).contains(&c)));
/// ```
pub fn small_grid(n: usize, m: u64, seed: u64) -> Vec<Point3> {
    let mut r = Rng::new(seed);
    (0..n)
        .map(|_| [0, 1, 2].map(|_| r.below(m + 1) as f64))
        .collect()
}

/// The 8 corners of `[0, 1]^3` plus `n` points on its faces, many of them on one face
/// (`z = 0`) and many on edges (collinear with corners), with coordinates in multiples of
/// 1/16 so that coplanarity is exact.
///
/// ```
/// let p = tessera_testing::gen3::many_on_face(40, 5);
/// assert_eq!(p.len(), 48);
/// ```
pub fn many_on_face(n: usize, seed: u64) -> Vec<Point3> {
    let mut r = Rng::new(seed);
    let mut out: Vec<Point3> = (0..8)
        .map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64])
        .collect();
    let g = |r: &mut Rng| r.below(17) as f64 / 16.0;
    for i in 0..n {
        let (u, v) = (g(&mut r), g(&mut r));
        let q = match i % 4 {
            0 | 1 => [u, v, 0.0],
            2 => [u, 0.0, 0.0],
            _ => match r.below(6) {
                0 => [0.0, u, v],
                1 => [1.0, u, v],
                2 => [u, 0.0, v],
                3 => [u, 1.0, v],
                4 => [u, v, 1.0],
                _ => [u, v, g(&mut r)],
            },
        };
        out.push(q);
    }
    out
}

/// `n` points on the plane `x + 2y - z = 3` (flat input: every 3D hull must refuse it).
///
/// ```
/// let p = tessera_testing::gen3::coplanar(10, 1);
/// assert!(p.iter().all(|q| q[0] + 2.0 * q[1] - q[2] == 3.0));
/// ```
pub fn coplanar(n: usize, seed: u64) -> Vec<Point3> {
    let mut r = Rng::new(seed);
    (0..n)
        .map(|_| {
            let x = r.below(100) as f64;
            let y = r.below(100) as f64;
            [x, y, x + 2.0 * y - 3.0]
        })
        .collect()
}

/// `n` points drawn (with repetition) from the 8 corners of a cube and 4 points on a cube
/// edge: exact duplicates everywhere, and duplicates of non-extreme points.
///
/// ```
/// let p = tessera_testing::gen3::duplicates(30, 4);
/// assert_eq!(p.len(), 30);
/// ```
pub fn duplicates(n: usize, seed: u64) -> Vec<Point3> {
    let mut r = Rng::new(seed);
    let mut base: Vec<Point3> = (0..8)
        .map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64])
        .collect();
    base.extend([
        [0.25, 0.0, 0.0],
        [0.5, 0.0, 0.0],
        [0.5, 0.5, 0.5],
        [0.5, 0.5, 0.0],
    ]);
    (0..n)
        .map(|_| base[r.below(base.len() as u64) as usize])
        .collect()
}

/// `n` points uniform on the sphere surface, then snapped to a coarse grid of step `1/q`: many
/// cospherical-ish, coplanar and duplicate quadruples.
///
/// ```
/// assert_eq!(tessera_testing::gen3::snapped_sphere(30, 4, 1).len(), 30);
/// ```
pub fn snapped_sphere(n: usize, q: u32, seed: u64) -> Vec<Point3> {
    let q = q as f64;
    sphere(n, seed)
        .into_iter()
        .map(|p| p.map(|c| (c * q).round() / q))
        .collect()
}

/// Every integer point on the sphere `x² + y² + z² = r2`: exactly cospherical (all are
/// extreme) with many exactly coplanar quadruples, in a shuffled order.
///
/// ```
/// let p = tessera_testing::gen3::lattice_sphere(25, 1);
/// assert!(p.iter().all(|q| q[0] * q[0] + q[1] * q[1] + q[2] * q[2] == 25.0));
/// assert_eq!(p.len(), 30);
/// ```
pub fn lattice_sphere(r2: i64, seed: u64) -> Vec<Point3> {
    let r = (r2 as f64).sqrt() as i64 + 1;
    let mut out = Vec::new();
    for x in -r..=r {
        for y in -r..=r {
            for z in -r..=r {
                if x * x + y * y + z * z == r2 {
                    out.push([x as f64, y as f64, z as f64]);
                }
            }
        }
    }
    let mut rng = Rng::new(seed);
    for i in (1..out.len()).rev() {
        out.swap(i, rng.below(i as u64 + 1) as usize);
    }
    out
}

/// Multiplies every coordinate by `s` (a power of two keeps the combinatorics exactly).
///
/// ```
/// let p = tessera_testing::gen3::scaled(&[[1.0, 2.0, 3.0]], 0.5);
/// assert_eq!(p, vec![[0.5, 1.0, 1.5]]);
/// ```
pub fn scaled(points: &[Point3], s: f64) -> Vec<Point3> {
    points.iter().map(|p| p.map(|c| c * s)).collect()
}

/// `points` with every zero coordinate given a random sign (`0.0` or `-0.0`).
///
/// ```
/// let p = tessera_testing::gen3::signed_zeros(&[[0.0, 0.0, 1.0]; 64], 2);
/// assert!(p.iter().any(|q| q[0].is_sign_negative()));
/// assert!(p.iter().all(|q| q[0] == 0.0 && q[2] == 1.0));
/// ```
pub fn signed_zeros(points: &[Point3], seed: u64) -> Vec<Point3> {
    let mut r = Rng::new(seed ^ 0x5157_2e50);
    points
        .iter()
        .map(|p| p.map(|c| if c == 0.0 && r.below(2) == 0 { -c } else { c }))
        .collect()
}

/// Small integers on the three coordinate planes through the origin (on one plane only, hence
/// coplanar, for some seeds), every zero with a random sign: the 3D `-0.0 == 0.0` family.
///
/// ```
/// let p = tessera_testing::gen3::axis_planes(40, 1);
/// assert!(p.iter().all(|q| q.iter().any(|&c| c == 0.0)));
/// ```
pub fn axis_planes(n: usize, seed: u64) -> Vec<Point3> {
    let mut r = Rng::new(seed);
    let k = 3u64;
    let planes = 1 + r.below(3);
    let pts: Vec<Point3> = (0..n)
        .map(|_| {
            let mut p = [0.0; 3];
            for c in p.iter_mut() {
                *c = r.below(2 * k + 1) as f64 - k as f64;
            }
            p[r.below(planes) as usize] = 0.0;
            p
        })
        .collect();
    signed_zeros(&pts, seed)
}
