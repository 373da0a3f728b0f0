//! Seeded point distributions with the same shape as `tessera::testing::gen2`/`gen3`
//! (`fn(n, seed) -> Vec<[f64; N]>`). They are private so that the library's own generators
//! can replace them at merge time without touching the public API of this crate.

use tessera::testing::rng::Rng;

/// Uniform in the unit square `[0, 1)^2`: expected hull size O(log n).
pub(crate) fn uniform(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut rng = Rng::new(seed);
    (0..n).map(|_| [rng.f64(), rng.f64()]).collect()
}

/// Standard normal in both coordinates: expected hull size O(sqrt(log n)).
pub(crate) fn gaussian(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut rng = Rng::new(seed);
    (0..n).map(|_| [rng.gaussian(), rng.gaussian()]).collect()
}

/// Uniform in the unit disk: expected hull size O(n^(1/3)).
pub(crate) fn disk(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut rng = Rng::new(seed);
    let mut out = Vec::with_capacity(n);
    // Rejection from the square keeps the density exactly uniform without trigonometry.
    while out.len() < n {
        let (x, y) = (rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
        if x * x + y * y < 1.0 {
            out.push([x, y]);
        }
    }
    out
}

/// On the unit circle at random angles: (almost) every point is a hull vertex, the worst
/// case of output-sensitive algorithms such as gift wrapping.
pub(crate) fn circle(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut rng = Rng::new(seed);
    (0..n)
        .map(|_| {
            let t = std::f64::consts::TAU * rng.f64();
            [t.cos(), t.sin()]
        })
        .collect()
}

/// The first `n` points of a square integer grid, shuffled: massively collinear input whose
/// exact hull has 4 to 6 vertices.
pub(crate) fn grid(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let side = (n as f64).sqrt().ceil().max(1.0) as usize;
    let mut out: Vec<[f64; 2]> = (0..n)
        .map(|i| [(i % side) as f64, (i / side) as f64])
        .collect();
    // Shuffled so that no algorithm profits from the row-major input order.
    let mut rng = Rng::new(seed);
    for i in (1..out.len()).rev() {
        let j = rng.below(i as u64 + 1) as usize;
        out.swap(i, j);
    }
    out
}

/// Uniform in the cube `[-1, 1)^3`: expected hull size O(log^2 n).
pub(crate) fn cube(n: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut rng = Rng::new(seed);
    (0..n)
        .map(|_| {
            [
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
            ]
        })
        .collect()
}

/// On the unit sphere (normalised Gaussian vectors): every point is a hull vertex.
pub(crate) fn sphere(n: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut rng = Rng::new(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let v = [rng.gaussian(), rng.gaussian(), rng.gaussian()];
        let norm = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        // A vector this short would be normalised with a large relative error.
        if norm > 1e-3 {
            out.push(v.map(|c| c / norm));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generators_are_seeded_and_sized() {
        for n in [0, 1, 7, 1000] {
            assert_eq!(uniform(n, 3), uniform(n, 3));
            assert_eq!(uniform(n, 3).len(), n);
            assert_eq!(gaussian(n, 3).len(), n);
            assert_eq!(disk(n, 3).len(), n);
            assert_eq!(circle(n, 3).len(), n);
            assert_eq!(grid(n, 3).len(), n);
            assert_eq!(cube(n, 3).len(), n);
            assert_eq!(sphere(n, 3).len(), n);
        }
        assert_ne!(uniform(10, 1), uniform(10, 2));
    }

    #[test]
    fn generators_stay_in_their_regions() {
        assert!(uniform(1000, 1)
            .iter()
            .all(|p| p.iter().all(|c| (0.0..1.0).contains(c))));
        assert!(disk(1000, 1)
            .iter()
            .all(|p| p[0] * p[0] + p[1] * p[1] < 1.0));
        assert!(circle(1000, 1)
            .iter()
            .all(|p| (p[0].hypot(p[1]) - 1.0).abs() < 1e-12));
        assert!(cube(1000, 1)
            .iter()
            .all(|p| p.iter().all(|c| (-1.0..1.0).contains(c))));
        assert!(sphere(1000, 1)
            .iter()
            .all(|p| ((p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt() - 1.0).abs() < 1e-12));
    }

    #[test]
    fn grid_is_a_permutation_of_the_grid() {
        let mut g = grid(10, 5);
        g.sort_by(|a, b| a[1].total_cmp(&b[1]).then(a[0].total_cmp(&b[0])));
        let side = 4;
        let expect: Vec<[f64; 2]> = (0..10)
            .map(|i| [(i % side) as f64, (i / side) as f64])
            .collect();
        assert_eq!(g, expect);
    }
}
