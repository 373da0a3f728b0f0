//! `quality`: the per-triangle entry (angles, aspect ratio) in 2D and 3D against the sums and
//! extremes of `quality::stats`, exact shapes, degenerate triangles and extreme scales.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
use tessera::quality::{self, triangle, triangle3};
use tessera_testing::gen2;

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

// `quality::surface`: the topology of meshes as given.

use tessera::quality::surface;

/// A unit cube as 12 outward triangles.
fn cube() -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let pts = (0..8)
        .map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64])
        .collect();
    let quads = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    let faces = quads
        .iter()
        .flat_map(|&[a, b, c, d]| [[a, b, c], [a, c, d]])
        .collect();
    (pts, faces)
}

/// An m × n grid of quads wrapped into a torus, two triangles each, consistently oriented.
fn torus(m: u32, n: u32) -> Vec<[u32; 3]> {
    let id = |i: u32, j: u32| (i % m) * n + (j % n);
    (0..m)
        .flat_map(|i| {
            (0..n).flat_map(move |j| {
                let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
                [[a, b, c], [a, c, d]]
            })
        })
        .collect()
}

#[test]
fn closed_surfaces_have_their_euler_characteristic_and_genus() {
    let (pts, faces) = cube();
    let s = surface(&faces, 8);
    assert_eq!((s.vertices, s.faces, s.edges, s.euler), (8, 12, 18, 2));
    assert!(s.closed() && s.manifold() && s.oriented && s.orientable);
    assert_eq!((s.components, s.genus()), (1, Some(0)));
    assert!(s.boundary_loops.is_empty());
    // The cube's angles: 45° and 90°, nothing flat.
    let q = quality::mesh3(&pts, &faces);
    assert_eq!((q.faces, q.flat), (12, 0));
    assert!((q.min_angle_deg - 45.0).abs() < 1e-12 && (q.max_angle_deg - 90.0).abs() < 1e-12);
    // A torus: χ = 0, genus 1; two of them: χ = 0, two components, genus 2.
    let t = surface(&torus(5, 4), 20);
    assert_eq!((t.edges, t.euler, t.genus()), (60, 0, Some(1)));
    let mut two = torus(5, 4);
    two.extend(torus(3, 3).iter().map(|f| f.map(|v| v + 20)));
    let t2 = surface(&two, 29);
    assert_eq!((t2.euler, t2.components, t2.genus()), (0, 2, Some(2)));
    // A cube and a torus: χ = 2, genus 1 in all.
    let mut both = faces.clone();
    both.extend(torus(4, 4).iter().map(|f| f.map(|v| v + 8)));
    let b = surface(&both, 24);
    assert_eq!((b.euler, b.components, b.genus()), (2, 2, Some(1)));
}

#[test]
fn boundaries_orientation_and_non_manifold_pieces() {
    // A polygon with a hole, triangulated: one component, χ = 1 − 1 = 0, two boundary loops
    // (the outline and the hole's rim), not closed, so no genus.
    let outer = vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
    let hole = vec![[1.0, 1.0], [1.0, 3.0], [3.0, 3.0], [3.0, 1.0]];
    let tris = tessera::polygon::triangulate(&[outer.clone(), hole.clone()]).unwrap();
    let s = surface(&tris, 8);
    assert_eq!((s.euler, s.components, s.boundary_edges), (0, 1, 8));
    assert_eq!(s.boundary_loops, vec![4, 4]);
    assert!(s.oriented && s.manifold() && !s.closed() && s.genus().is_none());
    let flat: Vec<[f64; 2]> = outer.iter().chain(&hole).copied().collect();
    assert_eq!(quality::mesh(&flat, &tris).clockwise, Some(0));
    // One face flipped: its three interior edges are used twice one way.
    let (_, mut faces) = cube();
    faces[3] = [faces[3][0], faces[3][2], faces[3][1]];
    let s = surface(&faces, 8);
    assert!(!s.oriented && s.orientable && s.closed());
    assert_eq!(s.inconsistent_edges, 3);
    assert!(s.first_inconsistent_edge.is_some());
    // A strip of 4 quads glued into a ring: plainly a cylinder, with a half twist a Möbius
    // band.
    let (top, bottom) = ([0u32, 1, 2, 3], [4u32, 5, 6, 7]);
    let strip = |twist: bool| {
        let mut band = Vec::new();
        for k in 0..4 {
            let (a, b) = (top[k], bottom[k]);
            let (c, d) = match (k == 3, twist) {
                // The twist: the bottom side runs on into the top.
                (true, true) => (top[0], bottom[0]),
                (true, false) => (bottom[0], top[0]),
                _ => (bottom[k + 1], top[k + 1]),
            };
            band.push([a, b, c]);
            band.push([a, c, d]);
        }
        surface(&band, 8)
    };
    let c = strip(false);
    assert!(c.orientable && c.oriented && c.manifold());
    assert_eq!((c.euler, c.boundary_loops.as_slice()), (0, &[4, 4][..]));
    let m = strip(true);
    assert!(!m.orientable && !m.oriented && m.manifold());
    assert_eq!((m.euler, m.boundary_loops.as_slice()), (0, &[8][..]));
    // Two tetrahedra sharing one vertex: a non-manifold vertex, no non-manifold edge.
    let tet = |o: u32| {
        [
            [o, o + 2, o + 1],
            [o, o + 1, o + 3],
            [o + 1, o + 2, o + 3],
            [o, o + 3, o + 2],
        ]
    };
    let mut two: Vec<[u32; 3]> = tet(0).to_vec();
    two.extend(tet(3)); // vertex 3 is shared
    let s = surface(&two, 7);
    assert_eq!((s.non_manifold_vertices, s.non_manifold_edges), (1, 0));
    assert_eq!(s.first_non_manifold_vertex, Some(3));
    assert_eq!(s.components, 2);
    assert!(s.genus().is_none());
    // Three triangles on one edge; a duplicated face; a degenerate one; an unused vertex.
    let fin = [[0, 1, 2], [1, 0, 3], [0, 1, 4], [0, 1, 2], [2, 2, 3]];
    let s = surface(&fin, 6);
    assert_eq!(
        (s.non_manifold_edges, s.first_non_manifold_edge),
        (1, Some([0, 1]))
    );
    assert_eq!(
        (s.duplicate_faces, s.duplicated_sets, s.degenerate_faces),
        (1, 1, 1)
    );
    assert_eq!(s.unused_vertices, 1);
}

/// The Stanford bunny at resolution 4, messy on purpose; the data README counts 31 vertex
/// sets given more than once (40 extra faces), 26 boundary edges and 70 edges with more than
/// two faces, all faces as given.
#[test]
fn the_messy_bunny() {
    let Some(path) = crate::data_path("stanford-bunny/bun_zipper_res4.ply") else {
        return;
    };
    let text = std::fs::read_to_string(path).unwrap();
    let body: Vec<&str> = text
        .lines()
        .skip_while(|l| *l != "end_header")
        .skip(1)
        .collect();
    let pts: Vec<[f64; 3]> = body[..453]
        .iter()
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|t| t.parse().unwrap()).collect();
            [v[0], v[1], v[2]]
        })
        .collect();
    let faces: Vec<[u32; 3]> = body[453..453 + 948]
        .iter()
        .map(|l| {
            let v: Vec<u32> = l.split_whitespace().map(|t| t.parse().unwrap()).collect();
            [v[1], v[2], v[3]]
        })
        .collect();
    let s = surface(&faces, 453);
    assert_eq!((s.faces, s.edges, s.degenerate_faces), (948, 1363, 0));
    assert_eq!((s.duplicated_sets, s.duplicate_faces), (31, 40));
    assert_eq!((s.boundary_edges, s.non_manifold_edges), (26, 70));
    assert_eq!(s.euler, 453 - 1363 + 948);
    assert!(!s.manifold() && s.genus().is_none());
    assert_eq!(s.boundary_loops.iter().sum::<usize>(), 26);
    let q = quality::mesh3(&pts, &faces);
    assert_eq!(q.faces, 948);
    assert!(q.min_angle_deg > 0.0 && q.max_angle_deg < 180.0, "{q:?}");
}
