//! `voronoi::Voronoi` and its clipped cells against independent checks on every generator:
//! the cells tile the region (areas sum to its area, every interior edge is shared with
//! exactly one neighbour using the same two vertex indices in reverse, the unshared edges
//! add up to the region's perimeter), every sample point lies in the cell of its brute-force
//! nearest site, no edge has zero length (cocircular sites and grids), and the unclipped
//! diagram's vertices and edges are equidistant from their sites.

use crate::data_path;
use std::collections::HashMap;
use tessera::voronoi::{lloyd, Cells, EdgeKind, Region, Voronoi};
use tessera_testing::{gen2, rng::Rng};

type P = [f64; 2];

fn bbox(pts: &[P]) -> (P, P) {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in pts {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

fn len(a: P, b: P) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn perimeter(region: &Region) -> f64 {
    region
        .rings()
        .iter()
        .map(|r| {
            (0..r.len())
                .map(|i| len(r[i], r[(i + 1) % r.len()]))
                .sum::<f64>()
        })
        .sum()
}

/// Winding number of `q` around a ring (float arithmetic; callers keep `q` off the boundary).
fn winding(ring: &[P], q: P) -> i32 {
    let mut w = 0;
    for i in 0..ring.len() {
        let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
        let cross = (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]);
        if a[1] <= q[1] && b[1] > q[1] && cross > 0.0 {
            w += 1;
        } else if a[1] > q[1] && b[1] <= q[1] && cross < 0.0 {
            w -= 1;
        }
    }
    w
}

fn in_cell(cells: &Cells, s: u32, q: P) -> bool {
    let c = cells.cell(s);
    let w: i32 = c
        .parts()
        .iter()
        .chain(c.holes().iter())
        .map(|r| winding(r, q))
        .sum();
    w == 1
}

fn in_region(region: &Region, q: P) -> bool {
    // Outer ring plus holes in whatever orientation they were given: even-odd.
    region
        .rings()
        .iter()
        .map(|r| winding(r, q).abs())
        .sum::<i32>()
        % 2
        == 1
}

/// Every structural and geometric check of clipped cells.
fn check_cells(what: &str, sites: &[P], region: &Region, r: &mut Rng) {
    let vor = Voronoi::new(sites).unwrap_or_else(|e| panic!("{what}: {e}"));
    let cells = vor.cells(region);
    assert_eq!(cells.len(), sites.len(), "{what}");
    let v = cells.vertices();
    // Areas sum to the region's.
    let total: f64 = cells.iter().map(|c| c.area()).sum();
    let scale = region.area();
    // Points where bisectors cross a slanted region edge are rounded off it by up to an ulp
    // of the coordinates: far from the origin that, not 1e-9, bounds the error.
    let (lo, hi) = bbox(&region.rings()[0]);
    let ulp = lo.iter().chain(&hi).fold(0.0f64, |m, v| m.max(v.abs())) * f64::EPSILON;
    let tol = (1e-9 * scale).max(8.0 * perimeter(region) * ulp);
    assert!(
        (total - scale).abs() <= tol,
        "{what}: cell areas sum to {total}, region {scale}"
    );
    // Edges: shared exactly in reverse, or on the boundary; no zero-length ones.
    let mut directed: HashMap<(u32, u32), u32> = HashMap::new();
    for c in cells.iter() {
        for ring in c.part_indices().chain(c.hole_indices()) {
            assert!(ring.len() >= 3, "{what}: ring of {} vertices", ring.len());
            for i in 0..ring.len() {
                let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
                assert_ne!(v[a as usize], v[b as usize], "{what}: zero-length edge");
                let before = directed.insert((a, b), c.site());
                assert!(before.is_none(), "{what}: edge {a}->{b} twice");
            }
        }
        for part in c.parts() {
            let o = part[0];
            let area: f64 = (0..part.len())
                .map(|i| {
                    let (p, q) = (part[i], part[(i + 1) % part.len()]);
                    (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0])
                })
                .sum();
            assert!(
                area > 0.0,
                "{what}: part of cell {} not counter-clockwise",
                c.site()
            );
        }
    }
    let (mut boundary, mut unshared) = (0.0, 0.0);
    for (&(a, b), &s) in &directed {
        match directed.get(&(b, a)) {
            Some(&t) => assert_ne!(s, t, "{what}: an edge and its reverse in one cell"),
            None => {
                boundary += len(v[a as usize], v[b as usize]);
                unshared += 1.0;
            }
        }
    }
    let per = perimeter(region);
    assert!(
        (boundary - per).abs() <= (1e-9 * per).max(8.0 * unshared * ulp),
        "{what}: unshared edges {boundary}, perimeter {per}"
    );
    // Sample points lie in the cell of their nearest site (clear winners only).
    let dups = tessera::input::duplicates(sites);
    let dropped: std::collections::HashSet<u32> = dups.iter().map(|d| d[0]).collect();
    let diam = len(lo, hi);
    // Rounded vertices are off by an ulp of the coordinates: stay that far from any edge.
    let margin = (1e-7 * diam).max(64.0 * ulp);
    for _ in 0..200 {
        let q = [r.range(lo[0], hi[0]), r.range(lo[1], hi[1])];
        if !in_region(region, q) {
            continue;
        }
        let mut best: Vec<(f64, u32)> = (0..sites.len() as u32)
            .filter(|i| !dropped.contains(i))
            .map(|i| (len(q, sites[i as usize]), i))
            .collect();
        best.sort_by(|x, y| x.0.total_cmp(&y.0));
        let clear = best.len() < 2 || best[1].0 - best[0].0 > margin;
        // Away from the region's boundary too, so that float winding numbers are reliable.
        let near_boundary = region.rings().iter().any(|ring| {
            (0..ring.len()).any(|i| {
                let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
                seg_dist(q, a, b) < margin
            })
        });
        if clear && !near_boundary {
            assert!(
                in_cell(&cells, best[0].1, q),
                "{what}: {q:?} not in the cell of its nearest site {}",
                best[0].1
            );
        }
    }
    for &d in &dropped {
        assert!(
            cells.cell(d).is_empty(),
            "{what}: a dropped duplicate has a cell"
        );
    }
}

fn seg_dist(q: P, a: P, b: P) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = dx * dx + dy * dy;
    let t = if l2 > 0.0 {
        (((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    len(q, [a[0] + t * dx, a[1] + t * dy])
}

type Gen = fn(usize, u64) -> Vec<P>;

fn generators() -> Vec<(&'static str, Gen)> {
    vec![
        ("uniform", gen2::uniform),
        ("gaussian", gen2::gaussian),
        ("disk", gen2::disk),
        ("circle", gen2::circle),
        ("cocircular", gen2::cocircular),
        ("grid", gen2::grid),
        ("collinear", gen2::collinear),
        ("on_hull_edges", gen2::on_hull_edges),
        ("duplicates", gen2::duplicates),
        ("mixed", gen2::mixed),
        ("axes", gen2::axes),
        ("centred_grid", gen2::centred_grid),
        ("grid ±0", |n, s| gen2::signed_zeros(&gen2::grid(n, s), s)),
        ("collinear ±0", |n, s| {
            gen2::signed_zeros(&gen2::collinear(n, s), s)
        }),
        ("on_hull_edges ±0", |n, s| {
            gen2::signed_zeros(&gen2::on_hull_edges(n, s), s)
        }),
    ]
}

/// Regions around the sites: their box enlarged, a box cutting through them, a convex
/// polygon, a polygon with a hole, and a non-convex comb.
fn regions(sites: &[P]) -> Vec<(&'static str, Region)> {
    let (lo, hi) = bbox(sites);
    let w = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-300);
    let (cx, cy) = (lo[0] * 0.5 + hi[0] * 0.5, lo[1] * 0.5 + hi[1] * 0.5);
    let at = |x: f64, y: f64| [cx + x * w, cy + y * w];
    let mut out = vec![];
    if let Ok(r) = Region::rect(at(-0.75, -0.75), at(0.75, 0.75)) {
        out.push(("outer box", r));
    }
    if let Ok(r) = Region::rect(at(-0.2, -0.3), at(0.31, 0.17)) {
        out.push(("inner box", r));
    }
    let hexagon: Vec<P> = (0..6)
        .map(|k| {
            let a = std::f64::consts::PI / 3.0 * f64::from(k) + 0.1;
            at(0.6 * a.cos(), 0.6 * a.sin())
        })
        .collect();
    if let Ok(r) = Region::polygon(&[hexagon]) {
        out.push(("hexagon", r));
    }
    let outer = vec![at(-0.6, -0.6), at(0.6, -0.6), at(0.6, 0.6), at(-0.6, 0.6)];
    let hole = vec![at(-0.2, -0.1), at(-0.1, 0.25), at(0.3, 0.1), at(0.1, -0.25)];
    if let Ok(r) = Region::polygon(&[outer, hole]) {
        out.push(("square with hole", r));
    }
    let comb = vec![
        at(-0.6, -0.6),
        at(0.6, -0.6),
        at(0.6, 0.6),
        at(0.3, 0.6),
        at(0.3, -0.2),
        at(0.1, -0.2),
        at(0.1, 0.6),
        at(-0.1, 0.6),
        at(-0.1, -0.2),
        at(-0.3, -0.2),
        at(-0.3, 0.6),
        at(-0.6, 0.6),
    ];
    if let Ok(r) = Region::polygon(&[comb]) {
        out.push(("comb", r));
    }
    out
}

#[test]
fn cells_tile_every_region_on_every_generator() {
    let mut r = Rng::new(7);
    for (name, g) in generators() {
        for &n in &[2usize, 3, 5, 17, 100, 400] {
            for seed in 0..3 {
                let sites = g(n, seed);
                let distinct = sites.len() - tessera::input::duplicates(&sites).len();
                if distinct < 2 {
                    continue;
                }
                for (rname, region) in regions(&sites) {
                    check_cells(
                        &format!("{name} n={n} seed={seed} {rname}"),
                        &sites,
                        &region,
                        &mut r,
                    );
                }
            }
        }
    }
}

/// Large enough that the fast path splits the triangles into several pieces on several
/// threads (and into one piece on one thread): the assembly of the pieces, the sites two
/// threads meet at once and the moved vertex array give the same cells as one thread, ring
/// for ring, on pools of 1, 2, 3, 4 and 8 threads.
#[test]
fn cells_on_every_core_are_the_cells_of_one_thread() {
    let pool = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a thread pool")
    };
    let pools = [pool(1), pool(2), pool(3), pool(4), pool(8)];
    let mut r = Rng::new(9);
    for (name, g) in [
        ("uniform", gen2::uniform as Gen),
        ("grid", gen2::grid),
        ("duplicates", gen2::duplicates),
    ] {
        let sites = g(60_000, 5);
        let (lo, hi) = bbox(&sites);
        let regions = [
            Region::rect(lo, hi).expect("a box"),
            Region::rect(
                [lo[0] * 0.7 + hi[0] * 0.3, lo[1]],
                [hi[0], hi[1] * 0.6 + lo[1] * 0.4],
            )
            .expect("a box"),
        ];
        for (k, region) in regions.iter().enumerate() {
            let what = format!("{name} region {k}");
            let single = Voronoi::new(&sites).expect("sites").cells(region);
            // Every ring starts at its lowest vertex, wherever the walk that found it
            // started: the rings are the same point for point on any pool.
            let rings = |c: tessera::voronoi::Cell| -> Vec<Vec<P>> {
                let mut all = c.parts();
                all.extend(c.holes());
                all
            };
            for (k, pool) in pools.iter().enumerate() {
                let many = pool.install(|| {
                    Voronoi::new_parallel(&sites)
                        .expect("sites")
                        .into_cells_parallel(region)
                });
                let from_one_thread = pool.install(|| {
                    let tri = tessera::delaunay::triangulate(&sites).expect("sites");
                    Voronoi::from_triangulation(&sites, tri)
                        .expect("sites")
                        .cells_parallel(region)
                });
                assert_eq!(single.len(), many.len(), "{what}");
                for s in 0..sites.len() as u32 {
                    let (a, b, c) = (single.cell(s), many.cell(s), from_one_thread.cell(s));
                    assert_eq!(rings(a), rings(b), "{what}: pool {k}, site {s}");
                    assert_eq!(rings(a), rings(c), "{what}: pool {k}, site {s}");
                }
            }
            check_cells(&what, &sites, region, &mut r);
        }
    }
}

#[test]
fn cells_at_awkward_scales() {
    let mut r = Rng::new(8);
    for (name, g) in [("uniform", gen2::uniform as Gen), ("grid", gen2::grid)] {
        for &(scale, offset) in &[(1e-100, 0.0), (1e100, 0.0), (1.0, 1e9), (1e-6, 1e6)] {
            let sites = gen2::scaled(&g(60, 3), scale, offset);
            for (rname, region) in regions(&sites) {
                check_cells(
                    &format!("{name} x{scale}+{offset} {rname}"),
                    &sites,
                    &region,
                    &mut r,
                );
            }
        }
    }
}

#[test]
fn a_cell_cut_in_two_and_a_cell_with_a_hole() {
    // A U shape; the site in the notch (outside the region) owns both arms' tops.
    let u = vec![
        [0.0, 0.0],
        [3.0, 0.0],
        [3.0, 3.0],
        [2.0, 3.0],
        [2.0, 1.0],
        [1.0, 1.0],
        [1.0, 3.0],
        [0.0, 3.0],
    ];
    let region = Region::polygon(&[u]).unwrap();
    let sites = [[1.5, 2.5], [1.5, 0.2]];
    let cells = Voronoi::new(&sites).unwrap().cells(&region);
    let top = cells.cell(0);
    assert_eq!(top.parts().len(), 2);
    assert!(top.polygon().is_none());
    assert!((top.area() - 2.0 * 1.65).abs() < 1e-12, "{}", top.area());
    assert_eq!(cells.cell(1).parts().len(), 1);
    // A hole inside one cell.
    let square = vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
    let hole = vec![[0.75, 1.75], [1.25, 1.75], [1.25, 2.25], [0.75, 2.25]];
    let region = Region::polygon(&[square, hole]).unwrap();
    let cells = Voronoi::new(&[[1.0, 2.0], [3.0, 2.0]])
        .unwrap()
        .cells(&region);
    let left = cells.cell(0);
    assert_eq!((left.parts().len(), left.holes().len()), (1, 1));
    assert!((left.area() - 7.75).abs() < 1e-12);
    assert_eq!(cells.cell(1).polygon().map(|p| p.len()), Some(4));
}

/// See: issue 12, defect 1. Collinear sites (0, 0), (−0.0, 2), (0, 1) in the box
/// [−1, 1] × [−1, 3] once gave cells of area 3 + 4 + 5 = 12 in a box of area 8: the line
/// order of collinear sites told −0.0 from 0.0.
#[test]
fn signed_zero_sites_tile_the_box() {
    let sites = [[0.0, 0.0], [-0.0, 2.0], [0.0, 1.0]];
    let region = Region::rect([-1.0, -1.0], [1.0, 3.0]).unwrap();
    let cells = Voronoi::new(&sites).unwrap().cells(&region);
    let areas: Vec<f64> = cells.iter().map(|c| c.area()).collect();
    assert_eq!(areas, [3.0, 3.0, 2.0]);
    // Every sign pattern of the zeros gives the same cells.
    for mask in 0..8u32 {
        let flipped: Vec<P> = sites
            .iter()
            .enumerate()
            .map(|(i, p)| {
                if mask >> i & 1 == 1 {
                    [-p[0], p[1]]
                } else {
                    *p
                }
            })
            .collect();
        let c = Voronoi::new(&flipped).unwrap().cells(&region);
        let a: Vec<f64> = c.iter().map(|c| c.area()).collect();
        assert_eq!(a, areas, "mask {mask}");
        check_cells(&format!("mask {mask}"), &flipped, &region, &mut Rng::new(1));
    }
}

#[test]
fn cocircular_sites_share_one_vertex() {
    // A lattice: every unit square's corners are cocircular.
    let sites: Vec<P> = (0..100)
        .map(|i| [f64::from(i % 10), f64::from(i / 10)])
        .collect();
    let vor = Voronoi::new(&sites).unwrap();
    assert_eq!(vor.vertices().len(), 81);
    let cells = vor.cells(&Region::rect([-0.5, -0.5], [9.5, 9.5]).unwrap());
    for c in cells.iter() {
        assert_eq!(c.polygon().map(|p| p.len()), Some(4), "site {}", c.site());
        assert!((c.area() - 1.0).abs() < 1e-15);
    }
    assert_eq!(cells.vertices().len(), 121);
}

#[test]
fn unclipped_diagram_is_equidistant() {
    for (name, g) in generators() {
        for seed in 0..3 {
            let sites = g(200, seed);
            let Ok(vor) = Voronoi::new(&sites) else {
                continue;
            };
            let tri = vor.triangulation();
            for (t, tr) in tri.triangles().iter().enumerate() {
                let c = vor.vertices()[vor.vertex_of_triangle(t as u32) as usize];
                let d: Vec<f64> = tr.iter().map(|&i| len(c, sites[i as usize])).collect();
                // The vertex is a rounded construction: within a few ulps of its coordinates
                // (far from the origin, as after an offset of 1e15, that bounds the error).
                let ulp = c[0].abs().max(c[1].abs()) * f64::EPSILON;
                let tol = 1e-9 * d[0].max(1e-300) + 8.0 * ulp;
                assert!(
                    (d[0] - d[1]).abs() <= tol && (d[0] - d[2]).abs() <= tol,
                    "{name}"
                );
            }
            let edges = vor.edges();
            let dt_edges = tri.num_edges();
            let segments = edges
                .iter()
                .filter(|e| matches!(e.kind, EdgeKind::Segment(_)))
                .count();
            let rays = edges
                .iter()
                .filter(|e| matches!(e.kind, EdgeKind::Ray { .. }))
                .count();
            let lines = edges
                .iter()
                .filter(|e| matches!(e.kind, EdgeKind::Line { .. }))
                .count();
            if tri.triangles().is_empty() {
                assert_eq!((segments, rays), (0, 0), "{name}");
                let distinct = sites.len() - tri.duplicates().len();
                assert_eq!(lines, distinct - 1, "{name}");
            } else {
                assert_eq!(rays, tri.hull().len(), "{name}");
                // Every Delaunay edge is dual to an edge, except inside cocircular groups.
                assert!(segments + rays <= dt_edges, "{name}");
                assert_eq!(
                    vor.vertices().len() + (dt_edges - segments - rays),
                    tri.num_triangles(),
                    "{name}: each cocircular diagonal merges two vertices"
                );
            }
            for e in &edges {
                let [a, b] = e.sites.map(|i| sites[i as usize]);
                if let EdgeKind::Segment([u, w]) = e.kind {
                    for p in [vor.vertices()[u as usize], vor.vertices()[w as usize]] {
                        let (da, db) = (len(p, a), len(p, b));
                        let ulp = p[0].abs().max(p[1].abs()) * f64::EPSILON;
                        assert!(
                            (da - db).abs() <= 1e-9 * da.max(1e-300) + 8.0 * ulp,
                            "{name}"
                        );
                    }
                }
            }
        }
    }
}

/// The Lloyd energy: the sum over cells of the second moment about the site.
fn energy(sites: &[P], region: &Region) -> f64 {
    let cells = Voronoi::new(sites).unwrap().cells(region);
    let mut e = 0.0;
    for c in cells.iter() {
        let s = sites[c.site() as usize];
        for ring in c.parts().iter().chain(c.holes().iter()) {
            for i in 0..ring.len() {
                let (p, q) = (ring[i], ring[(i + 1) % ring.len()]);
                let (px, py, qx, qy) = (p[0] - s[0], p[1] - s[1], q[0] - s[0], q[1] - s[1]);
                let cross = px * qy - py * qx;
                e += cross * (px * px + px * qx + qx * qx + py * py + py * qy + qy * qy) / 12.0;
            }
        }
    }
    e
}

#[test]
fn lloyd_lowers_the_energy_and_spreads_the_sites() {
    let region = Region::polygon(&[
        vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]],
        vec![[1.0, 1.0], [1.0, 2.0], [2.0, 2.0], [2.0, 1.0]],
    ])
    .unwrap();
    let mut sites: Vec<P> = gen2::gaussian(60, 5)
        .iter()
        .map(|p| [2.5 + 0.3 * p[0], 3.0 + 0.3 * p[1]])
        .collect();
    let mut last = energy(&sites, &region);
    for _ in 0..15 {
        sites = lloyd(&sites, &region, 1).unwrap();
        let e = energy(&sites, &region);
        assert!(e <= last * (1.0 + 1e-12), "energy rose: {last} -> {e}");
        last = e;
    }
    // After relaxation every site sits close to its cell's centroid.
    sites = lloyd(&sites, &region, 200).unwrap();
    let cells = Voronoi::new(&sites).unwrap().cells(&region);
    for c in cells.iter() {
        let g = c.centroid().unwrap();
        assert!(
            len(g, sites[c.site() as usize]) < 0.05,
            "{:?} vs {g:?}",
            sites[c.site() as usize]
        );
    }
}

#[test]
fn bad_input_is_an_error() {
    assert!(Voronoi::new(&[[1.0, 1.0]]).is_err());
    assert!(Voronoi::new(&[[1.0, 1.0], [1.0, 1.0]]).is_err());
    assert!(Voronoi::new(&[[1.0, f64::NAN], [0.0, 0.0]]).is_err());
    assert!(Region::rect([0.0, 0.0], [-1.0, 1.0]).is_err());
    assert!(Region::rect([0.0, 0.0], [f64::INFINITY, 1.0]).is_err());
    let bow = vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]];
    assert!(Region::polygon(&[bow]).is_err());
    assert!(Region::polygon(&[vec![[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]]).is_err());
}

/// Rings of an array-of-rings JSON file (the earcut and derived Natural Earth format).
fn read_rings(path: &str) -> Vec<Vec<P>> {
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).expect("readable")).expect("json");
    v.as_array()
        .expect("rings")
        .iter()
        .map(|r| {
            r.as_array()
                .expect("a ring")
                .iter()
                .map(|p| [p[0].as_f64().expect("x"), p[1].as_f64().expect("y")])
                .collect()
        })
        .collect()
}

/// Real outlines: a country with a hole, a lake with islands, earcut's water polygons, a
/// drawn figure with holes, a Hilbert curve (every edge axis-parallel).
fn real_regions() -> Vec<(&'static str, Region)> {
    let mut out = Vec::new();
    for (name, rel) in [
        (
            "south africa",
            "naturalearth/derived/south_africa_with_lesotho_hole.json",
        ),
        (
            "lake superior",
            "naturalearth/derived/lake_superior_50m_9_holes.json",
        ),
        ("water-huge3", "earcut/fixtures/water-huge3.json"),
        ("touching-holes6", "earcut/fixtures/touching-holes6.json"),
        ("self-touching", "earcut/fixtures/self-touching.json"),
        ("dude", "earcut/fixtures/dude.json"),
        ("hilbert", "earcut/fixtures/hilbert.json"),
    ] {
        if let Some(path) = data_path(rel) {
            let region = Region::polygon(&read_rings(&path))
                .unwrap_or_else(|e| panic!("{name} should be a region: {e}"));
            out.push((name, region));
        }
    }
    out
}

/// `pts` moved into the box of `region` grown by a tenth each side (so some sites are
/// outside), by a power-of-two scale and a shift to a multiple of it: exact, so grids stay
/// grids and cocircular sites cocircular.
fn into_box(pts: &[P], region: &Region) -> Vec<P> {
    let (lo, hi) = bbox(pts);
    let [rlo, rhi] = region.bbox();
    let side = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-300);
    let want = (rhi[0] - rlo[0]).max(rhi[1] - rlo[1]) * 1.2;
    let scale = 2f64.powi((want / side).log2().floor() as i32);
    let shift =
        |k: usize| ((rlo[k] - 0.1 * (rhi[k] - rlo[k])) / scale).floor() * scale - lo[k] * scale;
    let (sx, sy) = (shift(0), shift(1));
    pts.iter()
        .map(|p| [p[0] * scale + sx, p[1] * scale + sy])
        .collect()
}

/// The fast path's cells against every cell clipped: the same rings (vertex index cycles up
/// to their starting vertex) over the same vertex array.
fn check_same_as_all_clipped(what: &str, sites: &[P], region: &Region) {
    let Ok(vor) = Voronoi::new(sites) else {
        return;
    };
    let (fast, slow) = (vor.cells(region), vor.cells_all_clipped(region));
    assert_eq!(fast.vertices(), slow.vertices(), "{what}: vertices");
    assert_eq!(fast.len(), slow.len(), "{what}");
    let rotated = |ring: &[u32]| -> Vec<u32> {
        let low = (0..ring.len()).min_by_key(|&i| ring[i]).unwrap_or(0);
        let mut r = ring.to_vec();
        r.rotate_left(low);
        r
    };
    for s in 0..sites.len() as u32 {
        let (a, b) = (fast.cell(s), slow.cell(s));
        let parts = |c: tessera::voronoi::Cell| -> Vec<Vec<u32>> {
            let mut all: Vec<Vec<u32>> = c.part_indices().map(rotated).collect();
            all.sort();
            all
        };
        let holes = |c: tessera::voronoi::Cell| -> Vec<Vec<u32>> {
            let mut all: Vec<Vec<u32>> = c.hole_indices().map(rotated).collect();
            all.sort();
            all
        };
        assert_eq!(parts(a), parts(b), "{what}: parts of cell {s}");
        assert_eq!(holes(a), holes(b), "{what}: holes of cell {s}");
    }
}

#[test]
fn polygon_fast_path_matches_clipping_every_cell() {
    for (name, g) in generators() {
        for &n in &[5usize, 60, 700, 4000] {
            for seed in 0..2 {
                let sites = g(n, seed);
                for (rname, region) in regions(&sites) {
                    let what = format!("{name} n={n} seed={seed} {rname}");
                    check_same_as_all_clipped(&what, &sites, &region);
                }
            }
        }
    }
}

#[test]
fn polygon_fast_path_matches_clipping_every_cell_on_real_outlines() {
    for (rname, region) in real_regions() {
        for (name, g) in [
            ("uniform", gen2::uniform as Gen),
            ("gaussian", gen2::gaussian),
            ("grid", gen2::grid),
            ("duplicates", gen2::duplicates),
            ("cocircular", gen2::cocircular),
        ] {
            for &n in &[300usize, 20_000] {
                let sites = into_box(&g(n, 3), &region);
                check_same_as_all_clipped(&format!("{name} n={n} {rname}"), &sites, &region);
            }
        }
    }
}

#[test]
fn polygon_fast_path_cells_tile_real_outlines() {
    let mut r = Rng::new(11);
    for (rname, region) in real_regions() {
        for (name, g) in [("uniform", gen2::uniform as Gen), ("grid", gen2::grid)] {
            let sites = into_box(&g(3000, 4), &region);
            check_cells(&format!("{name} {rname}"), &sites, &region, &mut r);
        }
    }
}

/// Lattice sites whose cells' edges lie exactly on the region's edges (half-integer
/// coordinates) or whose sites lie on them (integer ones), at awkward scales and offsets.
#[test]
fn polygon_fast_path_on_lattices_that_straddle_the_boundary() {
    let mut r = Rng::new(12);
    let sites: Vec<P> = (0..1600)
        .map(|i| [f64::from(i % 40), f64::from(i / 40)])
        .collect();
    for offset in [0.5, 0.0] {
        let at = |x: f64, y: f64| [x + offset, y + offset];
        let outer = vec![
            at(-3.0, -3.0),
            at(30.0, -3.0),
            at(30.0, 12.0),
            at(20.0, 12.0),
            at(20.0, 30.0),
            at(-3.0, 30.0),
        ];
        let hole = vec![at(4.0, 4.0), at(4.0, 9.0), at(12.0, 9.0), at(12.0, 4.0)];
        for &(scale, shift) in &[
            (1.0, 0.0),
            (1e-100, 0.0),
            (1e100, 0.0),
            (1.0, 1e9),
            (1e-6, 1e6),
        ] {
            let move_all = |ps: &[P]| gen2::scaled(ps, scale, shift);
            let region = Region::polygon(&[move_all(&outer), move_all(&hole)]).expect("a region");
            let moved = move_all(&sites);
            let what = format!("lattice offset {offset} x{scale}+{shift}");
            check_same_as_all_clipped(&what, &moved, &region);
            check_cells(&what, &moved, &region, &mut r);
        }
    }
}

#[test]
fn polygon_fast_path_keeps_most_cells_whole() {
    let sites = gen2::uniform(10_000, 21);
    let region = Region::polygon(&[
        vec![[-0.1, -0.1], [1.1, -0.1], [1.1, 1.1], [-0.1, 1.1]],
        vec![[0.4, 0.4], [0.4, 0.45], [0.45, 0.45], [0.45, 0.4]],
    ])
    .expect("a region");
    let vor = Voronoi::new(&sites).expect("sites");
    let [inside, outside, clipped] = vor.polygon_sides(&region);
    assert_eq!(inside + outside + clipped, sites.len());
    assert!(
        inside > 9_500,
        "only {inside} of 10000 cells kept whole ({clipped} clipped)"
    );
    check_same_as_all_clipped("square with a small hole", &sites, &region);
}
