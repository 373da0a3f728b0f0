//! Constrained Delaunay triangulations: the exact validator on every result, the brute-force
//! oracle (greedy maximal plane graph + Lawson) where the CDT is unique, degenerate families,
//! crossings, and the dynamic operations.

use tessera::cdt::{triangulate, Cdt, Warning};
use tessera::validate::validate_cdt;
use tessera_testing::oracle_cdt::{any_segments, canonical, cdt as oracle, planar_segments};
use tessera_testing::{gen2, rng::Rng};

fn check(cdt: &Cdt, what: &str) {
    if let Err(v) = validate_cdt(cdt) {
        panic!("{what}: {v}");
    }
}

#[test]
fn matches_the_oracle_on_random_planar_graphs() {
    for seed in 0..300 {
        let n = 4 + (seed as usize % 20);
        let pts = gen2::uniform(n, seed);
        let segs = planar_segments(&pts, n / 2 + 1, seed);
        let cdt = triangulate(&pts, &segs).unwrap();
        check(&cdt, &format!("seed {seed}"));
        assert!(cdt.steiner().is_empty(), "seed {seed}");
        assert_eq!(
            canonical(cdt.triangles()),
            oracle(&pts, &segs),
            "seed {seed}"
        );
        // Every segment is a constrained edge (no point lies on one).
        let mut want: Vec<[u32; 2]> = segs.iter().map(|&[a, b]| [a.min(b), a.max(b)]).collect();
        want.sort_unstable();
        want.dedup();
        assert_eq!(cdt.constrained_edges(), want, "seed {seed}");
    }
}

#[test]
fn crossing_segments_on_every_family_validate() {
    let mut families: Vec<(&str, gen2::Family)> = vec![
        ("uniform", gen2::uniform),
        ("grid", gen2::grid),
        ("collinear", gen2::collinear),
        ("cocircular", gen2::cocircular),
        ("duplicates", gen2::duplicates),
        ("on hull edges", gen2::on_hull_edges),
        ("mixed", gen2::mixed),
        ("all equal", gen2::all_equal),
    ];
    families.extend(gen2::signed_zero_families());
    for (name, g) in families {
        for seed in 0..60 {
            let n = 3 + (seed as usize % 40);
            let pts = g(n, seed);
            let segs = any_segments(n, n / 2 + 2, seed);
            let cdt = triangulate(&pts, &segs).unwrap();
            check(&cdt, &format!("{name} seed {seed}"));
            for st in cdt.steiner() {
                assert!(st.segments.len() >= 2, "{name} seed {seed}");
            }
        }
    }
}

#[test]
fn huge_tiny_and_offset_coordinates() {
    for seed in 0..40 {
        let base = gen2::uniform(30, seed);
        let segs = any_segments(30, 20, seed);
        for (scale, offset) in [(1e-300, 0.0), (1e300, 0.0), (1.0, 1e15), (1e-5, 1.0)] {
            let pts = gen2::scaled(&base, scale, offset);
            let cdt = triangulate(&pts, &segs).unwrap();
            check(&cdt, &format!("seed {seed} scale {scale} offset {offset}"));
        }
    }
}

#[test]
fn a_grid_of_long_crossing_lines() {
    // 20 horizontal and 20 vertical segments: 400 crossings, each an exact Steiner point.
    let mut pts = Vec::new();
    let mut segs = Vec::new();
    for i in 0..20 {
        let c = 0.5 + i as f64;
        pts.push([0.0, c]);
        pts.push([20.0, c]);
        segs.push([4 * i, 4 * i + 1]);
        pts.push([c, 0.0]);
        pts.push([c, 20.0]);
        segs.push([4 * i + 2, 4 * i + 3]);
    }
    let cdt = triangulate(&pts, &segs).unwrap();
    check(&cdt, "grid of lines");
    assert_eq!(cdt.steiner().len(), 400);
    assert_eq!(cdt.constrained_edges().len(), 40 * 21);
    for st in cdt.steiner() {
        let p = cdt.points()[st.vertex as usize];
        assert_eq!(p[0].fract(), 0.5);
        assert_eq!(p[1].fract(), 0.5);
    }
}

#[test]
fn near_parallel_crossings_keep_the_graph_planar() {
    // Fans of almost parallel segments: the rounded crossings lie off both segments.
    for seed in 0..40 {
        let mut r = Rng::new(seed);
        let mut pts = Vec::new();
        let mut segs = Vec::new();
        for i in 0..12u32 {
            let y0 = r.range(0.0, 1e-9);
            let y1 = 1.0 + r.range(0.0, 1e-9);
            pts.push([0.0 + r.range(0.0, 1e-12), y0]);
            pts.push([1.0, y1 - r.range(0.0, 1e-9)]);
            segs.push([2 * i, 2 * i + 1]);
        }
        let cdt = triangulate(&pts, &segs).unwrap();
        check(&cdt, &format!("seed {seed}"));
    }
}

#[test]
fn points_on_segments_split_them_and_overlaps_merge() {
    let pts = [
        [0.0, 0.0],
        [4.0, 0.0],
        [2.0, 0.0],
        [1.0, 0.0],
        [2.0, 2.0],
        [3.0, 0.0],
    ];
    // 0-1 passes through 3, 2, 5; 3-5 overlaps it; 2-2 has no length.
    let cdt = triangulate(&pts, &[[0, 1], [3, 5], [2, 2], [1, 0]]).unwrap();
    check(&cdt, "overlaps");
    assert_eq!(
        cdt.constraints(),
        vec![
            ([0, 3], vec![0, 3]),
            ([1, 5], vec![0, 3]),
            ([2, 3], vec![0, 1, 3]),
            ([2, 5], vec![0, 1, 3]),
        ]
    );
    assert_eq!(cdt.warnings(), &[Warning::ZeroLengthSegment { segment: 2 }]);
}

#[test]
fn collinear_points_have_pieces_but_no_triangles() {
    let pts = [[0.0, 0.0], [2.0, 2.0], [1.0, 1.0], [3.0, 3.0], [1.0, 1.0]];
    let cdt = triangulate(&pts, &[[0, 3], [4, 1]]).unwrap();
    assert!(cdt.triangles().is_empty());
    assert_eq!(cdt.constrained_edges(), vec![[0, 2], [1, 2], [1, 3]]);
    check(&cdt, "collinear");
    // A point off the line makes triangles, and the segments come back.
    let mut cdt = cdt;
    assert_eq!(cdt.insert_point([0.0, 3.0]).unwrap(), 5);
    check(&cdt, "collinear + 1");
    assert_eq!(cdt.triangles().len(), 3);
    assert_eq!(cdt.constrained_edges(), vec![[0, 2], [1, 2], [1, 3]]);
}

#[test]
fn bad_input_is_an_error() {
    let pts = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
    let e = triangulate(&pts, &[[0, 3]]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "segment 0 names point 3, but there are 3 points (indices from 0)"
    );
    assert!(triangulate(&[[0.0, f64::NAN]], &[]).is_err());
    assert!(triangulate(&[], &[]).is_err());
}

#[test]
fn dynamic_insertion_equals_the_batch() {
    for seed in 0..120 {
        let n = 5 + (seed as usize % 25);
        let pts = gen2::uniform(n, seed);
        let segs = planar_segments(&pts, n / 2, seed);
        let half = n / 2;
        let mut cdt = triangulate(&pts[..half.max(3)], &[]).unwrap();
        for &p in &pts[half.max(3)..] {
            cdt.insert_point(p).unwrap();
            check(&cdt, &format!("seed {seed} points"));
        }
        for &[a, b] in &segs {
            cdt.insert_segment(a, b).unwrap();
            check(&cdt, &format!("seed {seed} segments"));
        }
        // Points outside the first hull came in through the ghosts; the result is unique.
        assert_eq!(
            canonical(cdt.triangles()),
            oracle(&pts, &segs),
            "seed {seed}"
        );
    }
}

#[test]
fn dynamic_insertion_on_degenerate_families() {
    for (name, g) in [
        ("grid", gen2::grid as gen2::Family),
        ("cocircular", gen2::cocircular),
        ("mixed", gen2::mixed),
        ("duplicates", gen2::duplicates),
    ] {
        for seed in 0..40 {
            let n = 6 + (seed as usize % 30);
            let pts = g(n, seed);
            let segs = any_segments(n, n / 3 + 1, seed);
            let mut cdt = triangulate(&pts[..3], &[]).unwrap();
            for &p in &pts[3..] {
                cdt.insert_point(p).unwrap();
            }
            check(&cdt, &format!("{name} seed {seed} points"));
            for &[a, b] in &segs {
                // Vertex indices: the point's index or, for a copy, the vertex it landed on.
                let (a, b) = (
                    cdt.insert_point(pts[a as usize]).unwrap(),
                    cdt.insert_point(pts[b as usize]).unwrap(),
                );
                cdt.insert_segment(a, b).unwrap();
                check(&cdt, &format!("{name} seed {seed} segments"));
            }
        }
    }
}

#[test]
fn removal_keeps_a_cdt() {
    for seed in 0..150 {
        let n = 6 + (seed as usize % 30);
        let pts = if seed % 3 == 0 {
            gen2::grid(n, seed)
        } else {
            gen2::uniform(n, seed)
        };
        let segs = any_segments(n, n / 3, seed);
        let mut cdt = triangulate(&pts, &segs).unwrap();
        let mut r = Rng::new(seed);
        for _ in 0..n / 2 {
            let v = r.below(cdt.points().len() as u64) as u32;
            let live = cdt.triangles().iter().any(|t| t.contains(&v));
            if !live {
                assert!(cdt.remove_point(v).is_err() || cdt.triangles().is_empty());
                continue;
            }
            cdt.remove_point(v).unwrap();
            check(&cdt, &format!("seed {seed} remove {v}"));
            assert!(!cdt.triangles().iter().any(|t| t.contains(&v)));
        }
        if seed % 3 != 0 && cdt.steiner().is_empty() && cdt.cut_segments().is_empty() {
            // Without Steiner points or cut segments the result is the CDT of what is left.
            let keep: Vec<u32> = (0..n as u32)
                .filter(|v| !cdt.removed().contains(v))
                .collect();
            let sub: Vec<[f64; 2]> = keep.iter().map(|&v| pts[v as usize]).collect();
            let pos = |v: u32| keep.iter().position(|&k| k == v).unwrap() as u32;
            let sub_segs: Vec<[u32; 2]> = segs
                .iter()
                .filter(|s| s[0] != s[1])
                .map(|&[a, b]| [pos(a), pos(b)])
                .collect();
            let want: Vec<[u32; 3]> = oracle(&sub, &sub_segs)
                .iter()
                .map(|t| t.map(|v| keep[v as usize]))
                .collect();
            assert_eq!(canonical(cdt.triangles()), canonical(&want), "seed {seed}");
        }
    }
}

#[test]
fn faces_are_split_by_closed_rings() {
    // A square with a square ring inside: two faces.
    let pts = [
        [0.0, 0.0],
        [4.0, 0.0],
        [4.0, 4.0],
        [0.0, 4.0],
        [1.0, 1.0],
        [3.0, 1.0],
        [3.0, 3.0],
        [1.0, 3.0],
    ];
    let cdt = triangulate(&pts, &[[4, 5], [5, 6], [6, 7], [7, 4]]).unwrap();
    let faces = cdt.faces();
    let inner = faces[cdt.triangle_at([2.0, 2.0]).unwrap() as usize];
    let outer = faces[cdt.triangle_at([0.5, 2.0]).unwrap() as usize];
    assert_ne!(inner, outer);
    assert_eq!(faces.iter().filter(|&&f| f == inner).count(), 2);
    assert_eq!(faces.iter().filter(|&&f| f == outer).count(), 8);
}

/// Found by the random refinement test (issue 13): a segment that passes around a vertex
/// crosses every triangle of its star but one constrained edge of it (a slit in the cavity);
/// the edge lost its label when the cavity was filled again. And copies of a segment, or
/// collinear segments that overlap, next to crossings: inserted apart, the first was bent
/// through a rounded crossing and the second kept crossing it (a million Steiner points).
#[test]
fn a_slit_in_the_cavity_and_overlapping_copies_beside_crossings() {
    let slit: Vec<[f64; 2]> = [
        [27, 35],
        [16, 37],
        [36, 3],
        [12, 1],
        [11, 9],
        [8, 38],
        [38, 35],
        [33, 3],
        [16, 38],
        [24, 37],
        [34, 27],
        [23, 34],
        [23, 19],
        [35, 25],
        [34, 15],
        [2, 11],
        [23, 39],
        [14, 8],
        [37, 8],
        [1, 20],
        [9, 38],
        [22, 32],
        [1, 9],
    ]
    .iter()
    .map(|p| [f64::from(p[0]), f64::from(p[1])])
    .collect();
    let slit_segs = [
        [16, 9],
        [18, 20],
        [10, 21],
        [20, 3],
        [20, 1],
        [20, 16],
        [6, 1],
        [8, 20],
        [10, 14],
        [6, 14],
        [20, 17],
        [20, 22],
        [20, 5],
        [9, 1],
        [11, 21],
        [5, 20],
        [15, 20],
        [16, 9],
        [20, 4],
        [18, 3],
        [10, 0],
        [20, 17],
    ];
    let overlap: Vec<[f64; 2]> = [
        [0, 2],
        [3, 4],
        [0, 4],
        [5, 1],
        [4, 5],
        [2, 4],
        [3, 3],
        [6, 1],
        [3, 5],
        [4, 2],
        [1, 5],
        [6, 3],
        [6, 5],
        [5, 0],
        [4, 4],
        [5, 5],
        [2, 4],
        [0, 2],
        [1, 3],
    ]
    .iter()
    .map(|p| [f64::from(p[0]), f64::from(p[1])])
    .collect();
    // 17 → 12 runs through 14 and contains 0 → 14 (0 and 17 are one point).
    let overlap_segs = [
        [13, 2],
        [6, 9],
        [16, 17],
        [1, 15],
        [0, 13],
        [4, 0],
        [6, 2],
        [3, 9],
        [14, 10],
        [7, 18],
        [15, 8],
        [17, 7],
        [17, 12],
        [17, 1],
        [13, 3],
        [8, 1],
        [2, 17],
        [3, 1],
        [6, 5],
        [18, 0],
        [0, 14],
        [16, 2],
        [0, 16],
        [4, 16],
    ];
    for (pts, segs) in [(&slit, &slit_segs[..]), (&overlap, &overlap_segs[..])] {
        let mut cdt = triangulate(pts, segs).unwrap();
        validate_cdt(&cdt).unwrap_or_else(|v| panic!("{v}"));
        // Every copy is on the edges of its first copy: 16 → 9 twice, 0 → 14 inside 17 → 12.
        let on = |s: u32| {
            cdt.constraints()
                .iter()
                .filter(|(_, l)| l.contains(&s))
                .count()
        };
        for s in 0..segs.len() as u32 {
            assert!(on(s) >= 1, "segment {s} is on no edge");
        }
        let rep = cdt
            .refine(&tessera::cdt::refine::Quality::default())
            .unwrap();
        assert!(!rep.budget_exhausted && rep.steiner < 1000, "{rep:?}");
        validate_cdt(&cdt).unwrap_or_else(|v| panic!("{v}"));
    }
}
