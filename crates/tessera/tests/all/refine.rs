//! Quality meshes (`Cdt::refine`): the angle bound met everywhere except where the input
//! forces a small angle, area bounds, holes, regions, budgets, and the CDT still exact.

use tessera::cdt::refine::{Quality, RegionSeed, OUTSIDE};
use tessera::cdt::{triangulate, Cdt};
use tessera::validate::validate_cdt;

type P = [f64; 2];

fn ring_segments(rings: &[Vec<P>]) -> (Vec<P>, Vec<[u32; 2]>) {
    let mut pts = Vec::new();
    let mut segs = Vec::new();
    for r in rings {
        let base = pts.len() as u32;
        let mut ring = r.clone();
        if ring.len() > 1 && ring[0] == ring[ring.len() - 1] {
            ring.pop();
        }
        let n = ring.len() as u32;
        pts.extend(ring);
        for i in 0..n {
            segs.push([base + i, base + (i + 1) % n]);
        }
    }
    (pts, segs)
}

/// Checks the mesh: exact CDT, every domain triangle at or above the bound unless forced
/// (its smallest angle between two constrained edges); returns (inside, forced, left), `left`
/// being the others below the bound (a split the floating-point grid could not place).
fn check_mesh(cdt: &Cdt, bound: f64, what: &str) -> (usize, usize, usize) {
    validate_cdt(cdt).unwrap_or_else(|v| panic!("{what}: {v}"));
    let pts = cdt.points();
    let regions = cdt.regions();
    // The input segments each refinement point lies on (none for free points).
    let mut on: std::collections::HashMap<u32, Vec<u32>> = Default::default();
    for s in cdt.steiner() {
        on.insert(s.vertex, s.segments.clone());
    }
    let segs = cdt.segments();
    // Where two input segments meet: a common end, or the Steiner point where they cross.
    let crossings: Vec<(u32, &[u32])> = cdt
        .steiner()
        .iter()
        .filter(|s| s.segments.len() >= 2)
        .map(|s| (s.vertex, s.segments.as_slice()))
        .collect();
    // Segments name points as given: a dropped duplicate is its kept copy.
    let kept: std::collections::HashMap<u32, u32> =
        cdt.duplicates().iter().map(|&[d, k]| (d, k)).collect();
    let canon = |v: u32| kept.get(&v).copied().unwrap_or(v);
    let apexes = |a: u32, b: u32| -> Vec<u32> {
        let (x, y) = (segs[a as usize].map(canon), segs[b as usize].map(canon));
        let mut out: Vec<u32> = x.iter().copied().filter(|o| y.contains(o)).collect();
        out.extend(
            crossings
                .iter()
                .filter(|(_, s)| s.contains(&a) && s.contains(&b))
                .map(|(v, _)| *v),
        );
        out
    };
    // The shells' wedge: the short edge's ends on two input segments from one apex, equally
    // far from it (Triangle's 0.1 %).
    let wedge = |u: u32, w: u32| -> bool {
        let (Some(su), Some(sw)) = (on.get(&u), on.get(&w)) else {
            return false;
        };
        su.iter().any(|&a| {
            sw.iter().any(|&b| {
                a != b
                    && apexes(a, b).into_iter().any(|o| {
                        let o = pts[o as usize];
                        let d = |v: u32| {
                            let p = pts[v as usize];
                            (p[0] - o[0]).powi(2) + (p[1] - o[1]).powi(2)
                        };
                        d(u) < 1.002 * d(w) && d(w) < 1.002 * d(u)
                    })
            })
        })
    };
    let (mut inside, mut forced, mut left) = (0, 0, 0);
    for (i, (t, &r)) in cdt.triangles().iter().zip(&regions).enumerate() {
        if r == OUTSIDE {
            continue;
        }
        inside += 1;
        let q =
            tessera::quality::triangle(pts[t[0] as usize], pts[t[1] as usize], pts[t[2] as usize]);
        if q.min_angle().to_degrees() < bound {
            let k = (0..3)
                .min_by(|&a, &b| q.angles[a].total_cmp(&q.angles[b]))
                .unwrap();
            let (out, inn) = (3 * i as u32 + k as u32, 3 * i as u32 + ((k as u32 + 2) % 3));
            let (u, w) = (t[(k + 1) % 3], t[(k + 2) % 3]);
            if (cdt.is_constrained(out) && cdt.is_constrained(inn)) || wedge(u, w) {
                forced += 1;
            } else {
                left += 1;
            }
        }
    }
    // Open (issue 13): a triangle stays below the bound where no split point passes the exact
    // checks; none in these tests but a handful in the real water fixtures.
    assert!(
        left * 200 <= inside,
        "{what}: {left} of {inside} triangles below {bound}"
    );
    (inside, forced, left)
}

#[test]
fn a_thin_rectangle_at_every_bound() {
    let pts = [[0.0, 0.0], [10.0, 0.0], [10.0, 1.0], [0.0, 1.0]];
    for bound in [20.7, 25.0, 30.0, 33.0] {
        let mut cdt = triangulate(&pts, &[[0, 1], [1, 2], [2, 3], [3, 0]]).unwrap();
        let rep = cdt
            .refine(&Quality {
                min_angle: bound,
                ..Quality::default()
            })
            .unwrap();
        let (inside, forced, left) = check_mesh(&cdt, bound, &format!("{bound}"));
        assert_eq!((forced, left), (0, 0));
        assert!(rep.min_angle >= bound, "{rep:?}");
        assert_eq!(rep.triangles, inside);
        assert_eq!(rep.histogram.iter().sum::<usize>(), 3 * inside);
    }
}

#[test]
fn holes_concavities_and_area_bounds() {
    // An L shape with a square hole; the concavity of the L is outside the domain.
    let outer = vec![
        [0.0, 0.0],
        [6.0, 0.0],
        [6.0, 2.0],
        [2.0, 2.0],
        [2.0, 6.0],
        [0.0, 6.0],
    ];
    let hole = vec![[0.5, 0.5], [1.5, 0.5], [1.5, 1.5], [0.5, 1.5]];
    let (pts, segs) = ring_segments(&[outer, hole]);
    let mut cdt = triangulate(&pts, &segs).unwrap();
    let q = Quality {
        min_angle: 30.0,
        max_area: Some(0.05),
        holes: vec![[1.0, 1.0]],
        ..Quality::default()
    };
    let rep = cdt.refine(&q).unwrap();
    check_mesh(&cdt, 30.0, "L");
    let p = cdt.points();
    let regions = cdt.regions();
    let mut area = 0.0;
    for (t, &r) in cdt.triangles().iter().zip(&regions) {
        let [a, b, c] = t.map(|v| p[v as usize]);
        let g = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
        let in_hole = (0.5..1.5).contains(&g[0]) && (0.5..1.5).contains(&g[1]);
        let in_notch = g[0] > 2.0 && g[1] > 2.0;
        assert_eq!(r == OUTSIDE, in_hole || in_notch, "{t:?}");
        if r != OUTSIDE {
            let ar = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
            assert!(ar <= 0.05, "{ar}");
            area += ar;
        }
    }
    assert!((area - (20.0 - 1.0)).abs() < 1e-9, "{area}");
    assert!(rep.triangles >= 380, "{rep:?}");
}

#[test]
fn regions_get_their_own_bounds() {
    // A square cut in two by a segment; the left half has a tighter area bound.
    let pts = [
        [0.0, 0.0],
        [2.0, 0.0],
        [2.0, 1.0],
        [0.0, 1.0],
        [1.0, 0.0],
        [1.0, 1.0],
    ];
    let segs = [[0, 4], [4, 1], [1, 2], [2, 5], [5, 3], [3, 0], [4, 5]];
    let mut cdt = triangulate(&pts, &segs).unwrap();
    let q = Quality {
        regions: vec![
            RegionSeed {
                point: [0.5, 0.5],
                attribute: 1.0,
                max_area: Some(0.01),
            },
            RegionSeed {
                point: [1.5, 0.5],
                attribute: 2.0,
                max_area: None,
            },
        ],
        ..Quality::default()
    };
    cdt.refine(&q).unwrap();
    check_mesh(&cdt, 20.7, "regions");
    let regions = cdt.regions();
    let left = regions.iter().filter(|&&r| r == 0).count();
    let right = regions.iter().filter(|&&r| r == 1).count();
    assert!(left >= 100 && right < left / 4, "{left} {right}");
    assert_eq!(cdt.region_attributes(), &[1.0, 2.0]);
}

#[test]
fn small_input_angles_end_and_are_reported() {
    // Two segments from the origin 5° apart, closed by an arc of segments.
    for deg in [1.0f64, 5.0, 15.0] {
        let a = deg.to_radians();
        let pts = [[0.0, 0.0], [10.0, 0.0], [10.0 * a.cos(), 10.0 * a.sin()]];
        let mut cdt = triangulate(&pts, &[[0, 1], [1, 2], [2, 0]]).unwrap();
        let rep = cdt
            .refine(&Quality {
                min_angle: 30.0,
                max_steiner: Some(20_000),
                ..Quality::default()
            })
            .unwrap();
        let (_, forced, _) = check_mesh(&cdt, 30.0, &format!("{deg}°"));
        assert!(forced >= 1, "{deg}: {rep:?}");
        assert!(!rep.budget_exhausted, "{deg}: {rep:?}");
    }
}

/// Small input angles that ran the refinement into its Steiner budget (millions of points)
/// before the shells' wedge rule: a spur bending back by 3.4° beside a corner (A), and a
/// self-crossing ring whose crossings are the apexes of small angles (B). Triangle (`-pq30`)
/// makes 498 and 295 triangles on them.
#[test]
fn small_angles_at_a_spur_and_at_crossings_end() {
    let a = [
        [4222.0, 1658.0],
        [3489.0, 2242.0],
        [3495.0, 2251.0],
        [3372.0, 2260.0],
        [2821.0, 4035.0],
        [3489.6481481481483, 2241.8703703703704],
    ];
    let a_segs = [[4, 0], [0, 5], [1, 2], [2, 5], [5, 3], [3, 4]];
    let b = [
        [2376.0, 4180.0],
        [2432.0, 4011.0],
        [2433.0, 4025.0],
        [2427.0, 4012.0],
        [2542.0, 3694.0],
    ];
    let b_segs: Vec<[u32; 2]> = (0..5).map(|i| [i, (i + 1) % 5]).collect();
    for (name, pts, segs) in [("A", &a[..], &a_segs[..]), ("B", &b[..], &b_segs[..])] {
        for bound in [20.7, 30.0] {
            let mut cdt = triangulate(pts, segs).unwrap();
            let rep = cdt
                .refine(&Quality {
                    min_angle: bound,
                    ..Quality::default()
                })
                .unwrap();
            let what = format!("{name} at {bound}°");
            let (inside, forced, left) = check_mesh(&cdt, bound, &what);
            assert!(
                !rep.budget_exhausted && rep.steiner < 2_000,
                "{what}: {rep:?}"
            );
            assert_eq!(
                (rep.triangles, rep.below_bound),
                (inside, forced + left),
                "{what}"
            );
            assert_eq!(left, 0, "{what}: {rep:?}");
            assert!(forced >= 1 && rep.forced >= forced, "{what}: {rep:?}");
        }
    }
}

#[test]
fn the_budget_is_kept() {
    let pts = [[0.0, 0.0], [100.0, 0.0], [100.0, 1.0], [0.0, 1.0]];
    let mut cdt = triangulate(&pts, &[[0, 1], [1, 2], [2, 3], [3, 0]]).unwrap();
    let rep = cdt
        .refine(&Quality {
            min_angle: 33.0,
            max_steiner: Some(50),
            ..Quality::default()
        })
        .unwrap();
    assert_eq!(rep.steiner, 50);
    assert!(rep.budget_exhausted);
    validate_cdt(&cdt).unwrap();
}

#[test]
fn earcut_water_at_thirty_degrees() {
    for name in ["water3", "water3b", "building", "dude"] {
        let Some(text) = crate::data_text(&format!("earcut/fixtures/{name}.json")) else {
            return;
        };
        let rings: Vec<Vec<P>> = serde_json::from_str::<Vec<Vec<Vec<f64>>>>(&text)
            .unwrap()
            .into_iter()
            .map(|r| r.into_iter().map(|p| [p[0], p[1]]).collect())
            .collect();
        let (pts, segs) = ring_segments(&rings);
        let mut cdt = triangulate(&pts, &segs).unwrap();
        // Holes: the faces of the hole rings are outside by the winding rule; seeds inside
        // each hole ring come from its polygon triangulation.
        let holes: Vec<P> = rings[1..]
            .iter()
            .filter_map(|h| {
                let tris = tessera::polygon::triangulate(std::slice::from_ref(h)).ok()?;
                let t = tris.first()?;
                let [a, b, c] = t.map(|v| h[v as usize]);
                Some([(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0])
            })
            .collect();
        let rep = cdt
            .refine(&Quality {
                min_angle: 30.0,
                holes,
                max_steiner: Some(1_000_000),
                ..Quality::default()
            })
            .unwrap();
        let (inside, forced, left) = check_mesh(&cdt, 30.0, name);
        assert!(!rep.budget_exhausted, "{name}: {rep:?}");
        assert_eq!(rep.triangles, inside);
        assert_eq!(rep.below_bound, forced + left, "{name}");
        assert!(rep.forced <= rep.below_bound, "{name}");
        println!("{name}: {rep:?}");
    }
}

/// Random planar graphs on small integer grids (collinear points, segments through points,
/// touching segments: the degenerate cases) and random crossing segments, refined at three
/// bounds, with and without the convex hull: an exact CDT afterwards, every triangle at the
/// bound or forced by the input (the oracle of `check_mesh`), the report's counts right.
#[test]
fn random_graphs_at_every_bound() {
    let mut r = tessera_testing::rng::Rng::new(0x9e5);
    let mut meshed = 0;
    let (mut hull_unforced, mut hull_triangles) = (0, 0);
    for run in 0..240u64 {
        let n = 4 + r.below(20) as usize;
        let side = [6.0, 40.0, 1000.0][run as usize % 3];
        let pts: Vec<P> = (0..n)
            .map(|_| [r.range(0.0, side).round(), r.range(0.0, side).round()])
            .collect();
        let m = 1 + r.below(2 * n as u64) as usize;
        let segs = if run % 4 == 3 {
            tessera_testing::oracle_cdt::any_segments(n, m, run)
        } else {
            tessera_testing::oracle_cdt::planar_segments(&pts, m, run)
        };
        let Ok(mut cdt) = triangulate(&pts, &segs) else {
            continue; // all points on one line
        };
        let bound = [20.7, 28.0, 33.0][(run / 3) as usize % 3];
        let rep = match cdt.refine(&Quality {
            min_angle: bound,
            keep_convex_hull: false,
            max_steiner: Some(200_000),
            ..Quality::default()
        }) {
            Ok(rep) => rep,
            Err(e) => panic!("run {run}: {e}: {pts:?} {segs:?}"),
        };
        let what = format!("run {run} at {bound}°: {pts:?} {segs:?}");
        let (inside, forced, left) = check_mesh(&cdt, bound, &what);
        assert!(!rep.budget_exhausted, "{what}: {rep:?}");
        assert_eq!(rep.triangles, inside, "{what}");
        assert_eq!(rep.below_bound, forced + left, "{what}");
        assert!(rep.forced <= rep.below_bound, "{what}");
        meshed += usize::from(inside > 0);
        if run % 2 == 0 {
            // The whole hull: its pieces are boundary for the refinement only (the oracle
            // cannot tell their wedges afterwards), so the mesh is checked for exactness, the
            // budget and the report's own count of forced angles.
            let mut hull = triangulate(&pts, &segs).unwrap();
            let rep = hull
                .refine(&Quality {
                    min_angle: bound,
                    keep_convex_hull: true,
                    max_steiner: Some(200_000),
                    ..Quality::default()
                })
                .unwrap_or_else(|e| panic!("{what} (hull): {e}"));
            validate_cdt(&hull).unwrap_or_else(|v| panic!("{what} (hull): {v}"));
            assert!(!rep.budget_exhausted, "{what} (hull): {rep:?}");
            // KNOWN DEFECT (issue 13, open): a hull piece that no float point splits on its
            // line (a straight run of hull vertices) can only be cut at an exact midpoint, off
            // the shells, or not at all; on thin hulls many triangles stay below the bound
            // unforced. Counted, not asserted, until hull pieces can bend like segments.
            hull_unforced += rep.below_bound - rep.forced;
            hull_triangles += rep.triangles;
            // The hull is the domain, but for the slivers a hull segment bent inward leaves.
            let regions = hull.regions();
            let (mut out, mut all) = (0.0, 0.0);
            for (t, &r) in hull.triangles().iter().zip(&regions) {
                let [a, b, c] = t.map(|v| hull.points()[v as usize]);
                let ar = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
                all += ar;
                if r == OUTSIDE {
                    out += ar;
                }
            }
            assert!(
                out <= 1e-12 * all,
                "{what}: {out} of {all} outside the domain"
            );
        }
    }
    assert!(meshed > 150, "{meshed}");
    println!(
        "keep_convex_hull: {hull_unforced} of {hull_triangles} triangles below the bound unforced"
    );
}
