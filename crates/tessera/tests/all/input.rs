//! Boundary checks: finiteness and exact duplicates against brute force.

use tessera::input::{check_points, duplicates};
use tessera::Error;
use tessera_testing::rng::Rng;

/// O(n²) reference: every later copy paired with the first one.
fn brute_duplicates<const D: usize>(points: &[[f64; D]]) -> Vec<[u32; 2]> {
    let mut out = Vec::new();
    for i in 0..points.len() {
        if let Some(j) = (0..i).find(|&j| points[j] == points[i]) {
            out.push([i as u32, j as u32]);
        }
    }
    out
}

#[test]
fn duplicates_match_brute_force() {
    let mut rng = Rng::new(11);
    for round in 0..2000 {
        let n = 1 + rng.below(60) as usize;
        // Few distinct values: many duplicates, signed zeros among them.
        let k = 1 + (round % 5) as u64;
        let v = |rng: &mut Rng| {
            let x = rng.below(k) as f64 - (k / 2) as f64;
            if x == 0.0 && rng.below(2) == 0 {
                -0.0
            } else {
                x
            }
        };
        let p2: Vec<[f64; 2]> = (0..n).map(|_| [v(&mut rng), v(&mut rng)]).collect();
        assert_eq!(duplicates(&p2), brute_duplicates(&p2), "{p2:?}");
        let p3: Vec<[f64; 3]> = (0..n)
            .map(|_| [v(&mut rng), v(&mut rng), v(&mut rng)])
            .collect();
        assert_eq!(duplicates(&p3), brute_duplicates(&p3), "{p3:?}");
    }
}

#[test]
fn duplicates_on_large_grid() {
    // Every point of a 300 x 300 grid twice: the second copy names the first.
    let mut pts = Vec::new();
    for i in 0..300 {
        for j in 0..300 {
            pts.push([i as f64 * 1e-3, j as f64 * 1e300]);
        }
    }
    let n = pts.len();
    pts.extend_from_within(..);
    let d = duplicates(&pts);
    assert_eq!(d.len(), n);
    assert!(d
        .iter()
        .enumerate()
        .all(|(k, &[a, b])| a as usize == n + k && b as usize == k));
}

#[test]
fn non_finite_points_are_named() {
    assert_eq!(
        check_points(&[[0.0, 0.0], [1.0, f64::INFINITY]]),
        Err(Error::NonFinite { index: 1 })
    );
    assert_eq!(
        check_points(&[[0.0, 0.0, 0.0], [1.0, 2.0, 3.0], [f64::NAN, 0.0, 0.0]]),
        Err(Error::NonFinite { index: 2 })
    );
    assert!(check_points::<2>(&[]).is_ok());
}
