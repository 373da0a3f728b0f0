//! `quality`: the per-triangle entry (angles, aspect ratio) in 2D and 3D against the sums and
//! extremes of `quality::stats`, exact shapes, degenerate triangles and extreme scales.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
use tessera::quality::{self, triangle, triangle3};
use tessera::testing::gen2;

/// Per triangle, the angles sum to π and the aspect ratio is at least 1; the smallest and
/// largest angles and the aspect statistics of `stats` are those of the per-triangle entries.
#[test]
fn per_triangle_entries_make_the_statistics() {
    for seed in 0..20u64 {
        let pts = gen2::uniform(300, seed);
        let tri = tessera::delaunay::triangulate(&pts).unwrap();
        let s = quality::stats(&pts, &tri);
        let (mut lo, mut hi, mut sum, mut worst) = (f64::MAX, 0f64, 0.0, 0f64);
        for t in tri.triangles() {
            let [a, b, c] = t.map(|i| pts[i as usize]);
            let q = triangle(a, b, c);
            let total: f64 = q.angles.iter().sum();
            assert!((total - PI).abs() < 1e-12, "{q:?}");
            assert!(q.aspect >= 1.0 - 1e-12, "{q:?}");
            lo = lo.min(q.min_angle());
            hi = hi.max(q.max_angle());
            sum += q.aspect;
            worst = worst.max(q.aspect);
            // The same triangle lifted to a tilted plane in 3D keeps its angles (rotation
            // about the x axis by a right angle is exact).
            let q3 = triangle3([a[0], 0.0, a[1]], [b[0], 0.0, b[1]], [c[0], 0.0, c[1]]);
            for k in 0..3 {
                assert!((q3.angles[k] - q.angles[k]).abs() < 1e-12, "{q:?} {q3:?}");
            }
            assert!(
                (q3.aspect - q.aspect).abs() <= 1e-9 * q.aspect,
                "{q:?} {q3:?}"
            );
        }
        assert_eq!(s.min_angle_deg, lo.to_degrees());
        assert_eq!(s.max_angle_deg, hi.to_degrees());
        assert_eq!(s.max_aspect, worst);
        assert!((s.mean_aspect - sum / tri.triangles().len() as f64).abs() < 1e-12);
        // The angle sequence is the per-triangle angles, sorted.
        let mut all: Vec<f64> = tri
            .triangles()
            .iter()
            .flat_map(|t| {
                let [a, b, c] = t.map(|i| pts[i as usize]);
                triangle(a, b, c).angles
            })
            .collect();
        all.sort_by(f64::total_cmp);
        assert_eq!(all, quality::angles(&pts, &tri));
    }
}

#[test]
fn known_shapes_degenerate_triangles_and_scales() {
    // A right isosceles triangle, at every scale and either orientation.
    for s in [1e-300, 1e-9, 1.0, 1e9, 1e300] {
        for q in [
            triangle([0.0, 0.0], [s, 0.0], [0.0, s]),
            triangle([0.0, 0.0], [0.0, s], [s, 0.0]),
        ] {
            assert!((q.angles[0] - FRAC_PI_2).abs() < 1e-15, "{s}: {q:?}");
            assert!((q.angles[1] - FRAC_PI_4).abs() < 1e-15, "{s}: {q:?}");
            // R / 2r = (√2/2) / (2 (1 − √2/2)) = (1 + √2) / 2.
            assert!(
                (q.aspect - (1.0 + 2f64.sqrt()) / 2.0).abs() < 1e-12,
                "{s}: {q:?}"
            );
        }
        let q = triangle3([s, s, s], [2.0 * s, s, s], [s, 2.0 * s, s]);
        assert!((q.angles[0] - FRAC_PI_2).abs() < 1e-15, "{s}: {q:?}");
    }
    // Collinear and repeated vertices: infinite aspect, angles 0 and π.
    let flat = triangle([0.0, 0.0], [2.0, 0.0], [1.0, 0.0]);
    assert_eq!(flat.aspect, f64::INFINITY);
    assert_eq!(flat.max_angle(), PI);
    assert_eq!(flat.min_angle(), 0.0);
    let twice = triangle3([1.0, 2.0, 3.0], [1.0, 2.0, 3.0], [4.0, 5.0, 6.0]);
    assert_eq!(twice.aspect, f64::INFINITY);
    assert!(twice.angles.iter().all(|a| a.is_finite()));
    let point = triangle([1.0, 1.0], [1.0, 1.0], [1.0, 1.0]);
    assert_eq!(point.angles, [0.0; 3]);
}
