//! Triangulation structure, exact validator, flips, Lawson and quality measures.
//!
//! Triangulations are built here by an independent O(n²) sweep (points in lexicographic order,
//! each joined to the visible hull edges), optionally with the lecture's legalization after
//! each insertion, and by hand. Run with
//! `cargo test --release -p tessera --test all triangulation`.

use std::cmp::Ordering;
use std::collections::{HashMap, HashSet, VecDeque};

use tessera::flip::{flip, is_flippable, is_locally_delaunay, lawson, legalize};
use tessera::predicates::{incircle, orient2d, CircleSide, Orientation};
use tessera::quality::{
    angles, aspect_ratios, compare_angle_sequences, max_angle, min_angle, stats,
};
use tessera::triangulation::{next, prev, Triangulation, NONE};
use tessera::validate::{validate, validate_delaunay, Violation};
use tessera::Point2;
use tessera_testing::gen2;
use tessera_testing::oracle_tri::{canonical, delaunay_triangles, is_delaunay, is_triangulation};
use tessera_testing::rng::Rng;

/// Half-edges from a hash map of directed edges, the hull by walking the boundary from the
/// lowest boundary vertex; collinear (no triangles): the distinct points in (y, x) order.
fn assemble(points: &[Point2], tris: Vec<[u32; 3]>, dups: Vec<[u32; 2]>) -> Triangulation {
    let mut map = HashMap::new();
    for (t, tr) in tris.iter().enumerate() {
        for k in 0..3 {
            map.insert((tr[k], tr[(k + 1) % 3]), (3 * t + k) as u32);
        }
    }
    let mut he = vec![NONE; 3 * tris.len()];
    let mut bnext = HashMap::new();
    for (t, tr) in tris.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tr[k], tr[(k + 1) % 3]);
            match map.get(&(b, a)) {
                Some(&h) => he[3 * t + k] = h,
                None => {
                    bnext.insert(a, b);
                }
            }
        }
    }
    let low = |v: &u32| {
        let p = points[*v as usize];
        (p[1], p[0])
    };
    let hull = if tris.is_empty() {
        let dropped: HashSet<u32> = dups.iter().map(|d| d[0]).collect();
        let mut ids: Vec<u32> = (0..points.len() as u32)
            .filter(|i| !dropped.contains(i))
            .collect();
        ids.sort_by(|a, b| low(a).partial_cmp(&low(b)).unwrap());
        ids
    } else {
        let start = *bnext
            .keys()
            .min_by(|a, b| low(a).partial_cmp(&low(b)).unwrap())
            .unwrap();
        let mut hull = vec![start];
        let mut v = bnext[&start];
        while v != start {
            hull.push(v);
            v = bnext[&v];
        }
        hull
    };
    Triangulation::from_parts(points.len(), tris, he, hull, dups)
}

/// Half-edges and hull from any triangle list, even an invalid one (no panics): directed
/// edges that repeat keep the last copy, the boundary walk stops when it breaks.
fn assemble_loose(points: &[Point2], tris: Vec<[u32; 3]>, dups: Vec<[u32; 2]>) -> Triangulation {
    let mut map = HashMap::new();
    for (t, tr) in tris.iter().enumerate() {
        for k in 0..3 {
            map.insert((tr[k], tr[(k + 1) % 3]), (3 * t + k) as u32);
        }
    }
    let mut he = vec![NONE; 3 * tris.len()];
    let mut bnext = HashMap::new();
    for (t, tr) in tris.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tr[k], tr[(k + 1) % 3]);
            match map.get(&(b, a)) {
                Some(&h) => he[3 * t + k] = h,
                None => {
                    bnext.insert(a, b);
                }
            }
        }
    }
    let low = |v: &u32| {
        let p = points.get(*v as usize).copied().unwrap_or([f64::MAX; 2]);
        (p[1], p[0])
    };
    let mut hull = Vec::new();
    if let Some(&start) = bnext
        .keys()
        .min_by(|a, b| low(a).partial_cmp(&low(b)).unwrap())
    {
        let mut v = start;
        while hull.len() <= bnext.len() {
            hull.push(v);
            match bnext.get(&v) {
                Some(&w) if w != start => v = w,
                _ => break,
            }
        }
    }
    Triangulation::from_parts(points.len(), tris, he, hull, dups)
}

/// The O(n²) sweep triangulation; with `legal`, each insertion is followed by `legalize` of
/// the new triangles' edges opposite the new point (then the result is Delaunay).
fn sweep(points: &[Point2], legal: bool) -> Triangulation {
    let dups = tessera::input::duplicates(points);
    let dropped: HashSet<u32> = dups.iter().map(|d| d[0]).collect();
    let mut ids: Vec<u32> = (0..points.len() as u32)
        .filter(|i| !dropped.contains(i))
        .collect();
    let p = |i: u32| points[i as usize];
    ids.sort_by(|&a, &b| {
        let (a, b) = (p(a), p(b));
        a[0].partial_cmp(&b[0])
            .unwrap()
            .then(a[1].partial_cmp(&b[1]).unwrap())
    });
    let k = (2..ids.len())
        .find(|&k| orient2d(p(ids[0]), p(ids[1]), p(ids[k])) != Orientation::Collinear);
    let Some(k) = k else {
        return assemble(points, vec![], dups);
    };
    let q = ids[k];
    let mut tris = Vec::new();
    let mut hull: Vec<u32>;
    if orient2d(p(ids[0]), p(ids[1]), p(q)) == Orientation::Ccw {
        for i in 0..k - 1 {
            tris.push([ids[i], ids[i + 1], q]);
        }
        hull = ids[..k].to_vec();
        hull.push(q);
    } else {
        for i in 0..k - 1 {
            tris.push([ids[i + 1], ids[i], q]);
        }
        hull = ids[..k].iter().rev().copied().collect();
        hull.push(q);
    }
    let mut tri = assemble(points, tris.clone(), dups.clone());
    let mut work = tris;
    for &v in &ids[k + 1..] {
        let m = hull.len();
        let vis: Vec<bool> = (0..m)
            .map(|i| orient2d(p(hull[i]), p(hull[(i + 1) % m]), p(v)) == Orientation::Cw)
            .collect();
        let s = (0..m).find(|&i| vis[i] && !vis[(i + m - 1) % m]).unwrap();
        let cnt = vis.iter().filter(|&&x| x).count();
        let mut tris: Vec<[u32; 3]> = if legal {
            tri.triangles().to_vec()
        } else {
            std::mem::take(&mut work)
        };
        let first_new = tris.len();
        for j in 0..cnt {
            let (a, b) = (hull[(s + j) % m], hull[(s + j + 1) % m]);
            tris.push([b, a, v]);
        }
        let mut nh: Vec<u32> = (0..=m - cnt).map(|j| hull[(s + cnt + j) % m]).collect();
        nh.push(v);
        hull = nh;
        if legal {
            tri = assemble(points, tris, dups.clone());
            for t in first_new..tri.triangles().len() {
                legalize(&mut tri, points, 3 * t as u32);
            }
        } else {
            work = tris;
        }
    }
    if legal {
        tri
    } else {
        assemble(points, work, dups)
    }
}

/// The degenerate and random families, each at a few sizes and seeds.
fn families(max_n: usize, seeds: u64) -> Vec<(String, Vec<Point2>)> {
    let mut out = Vec::new();
    for seed in 0..seeds {
        for n in [1, 2, 3, 4, 5, 6, 7, 8, 10, 13, 17, 25, 40, 60] {
            if n > max_n {
                continue;
            }
            let fams: Vec<(&str, Vec<Point2>)> = vec![
                ("uniform", gen2::uniform(n, seed)),
                ("gaussian", gen2::gaussian(n, seed)),
                ("disk", gen2::disk(n, seed)),
                ("circle", gen2::circle(n, seed)),
                ("cocircular", gen2::cocircular(n, seed)),
                ("grid", gen2::grid(n, seed)),
                ("collinear", gen2::collinear(n, seed)),
                ("all_equal", gen2::all_equal(n, seed)),
                ("on_hull_edges", gen2::on_hull_edges(n, seed)),
                ("duplicates", gen2::duplicates(n, seed)),
                ("mixed", gen2::mixed(n, seed)),
                ("axes", gen2::axes(n, seed)),
                ("centred_grid", gen2::centred_grid(n, seed)),
                (
                    "on_hull_edges ±0",
                    gen2::signed_zeros(&gen2::on_hull_edges(n, seed), seed),
                ),
                ("tiny", gen2::scaled(&gen2::grid(n, seed), 1e-300, 0.0)),
                ("huge", gen2::scaled(&gen2::uniform(n, seed), 1e300, 0.0)),
                (
                    "huge_cocircular",
                    gen2::scaled(&gen2::cocircular(n, seed), 1e290, 0.0),
                ),
            ];
            for (name, pts) in fams {
                out.push((format!("{name} n={n} seed={seed}"), pts));
            }
        }
    }
    for r in [1, 2, 3, 5] {
        out.push((format!("lattice_circle r={r}"), gen2::lattice_circle(r)));
    }
    out
}

/// Structural checks beyond `validate`: counting identities, edge iteration, neighbours,
/// vertex stars.
fn check_structure(name: &str, points: &[Point2], tri: &Triangulation) {
    let n = points.len() - tri.duplicates().len();
    let h = tri.hull().len();
    let t = tri.triangles().len();
    let edges: Vec<[u32; 2]> = tri.edges().collect();
    assert_eq!(edges.len(), tri.num_edges(), "{name}");
    let set: HashSet<[u32; 2]> = edges.iter().map(|&[a, b]| [a.min(b), a.max(b)]).collect();
    assert_eq!(set.len(), edges.len(), "{name}: an edge twice");
    if t == 0 {
        assert_eq!(edges.len(), n.saturating_sub(1), "{name}");
        return;
    }
    assert_eq!(t, 2 * n - 2 - h, "{name}: t = 2n - 2 - h");
    assert_eq!(edges.len(), 3 * n - 3 - h, "{name}: e = 3n - 3 - h");
    for ti in 0..t as u32 {
        for (k, &nb) in tri.neighbors(ti).iter().enumerate() {
            let e = 3 * ti + k as u32;
            let o = tri.halfedges()[e as usize];
            assert_eq!(nb, if o == NONE { NONE } else { o / 3 }, "{name}");
        }
    }
    let index = tri.vertex_index();
    let mut degree = vec![0usize; points.len()];
    for &[a, b] in &edges {
        degree[a as usize] += 1;
        degree[b as usize] += 1;
    }
    let on_hull: HashSet<u32> = tri.hull().iter().copied().collect();
    for v in 0..points.len() as u32 {
        let star: Vec<u32> = tri.vertex_star(&index, v).collect();
        let nbrs = tri.vertex_neighbors(&index, v);
        assert_eq!(nbrs.len(), degree[v as usize], "{name}: star of {v}");
        let extra = usize::from(on_hull.contains(&v));
        assert_eq!(star.len() + extra, nbrs.len(), "{name}: star of {v}");
        for w in nbrs.windows(2) {
            // Consecutive neighbours turn counter-clockwise around v.
            let o = orient2d(
                points[v as usize],
                points[w[0] as usize],
                points[w[1] as usize],
            );
            assert_eq!(o, Orientation::Ccw, "{name}: star of {v} not ccw");
        }
        for &e in &star {
            assert_eq!(tri.origin(e), Some(v));
        }
    }
}

#[test]
fn sweep_outputs_validate_on_all_families() {
    let mut count = 0;
    for (name, pts) in families(60, 6) {
        let tri = sweep(&pts, false);
        assert_eq!(validate(&pts, &tri), Ok(()), "{name}");
        assert_eq!(tri.validate(&pts), Ok(()), "{name}");
        check_structure(&name, &pts, &tri);
        let built = Triangulation::from_triangles(&pts, tri.triangles().to_vec()).unwrap();
        assert_eq!(built, tri, "{name}: from_triangles");
        count += 1;
    }
    assert!(count > 1000);
}

#[test]
fn polygon_counting_identities() {
    // Convex position: every point on the hull, so t = n - 2 and e = 2n - 3.
    for n in 3..40 {
        for seed in 0..5 {
            let pts = gen2::circle(n, seed);
            let tri = sweep(&pts, seed % 2 == 0);
            assert_eq!(validate(&pts, &tri), Ok(()));
            let n = pts.len() - tri.duplicates().len();
            if tri.hull().len() == n {
                assert_eq!(tri.triangles().len(), n - 2);
                assert_eq!(tri.num_edges(), 2 * n - 3);
            }
        }
    }
}

#[test]
fn lawson_reaches_delaunay_and_matches_brute_force() {
    let mut unique = 0;
    for (name, pts) in families(40, 6) {
        let mut tri = sweep(&pts, false);
        let before = tri.clone();
        let flips = lawson(&mut tri, &pts);
        assert_eq!(validate_delaunay(&pts, &tri), Ok(()), "{name}");
        assert!(is_delaunay(&pts, &tri), "{name}");
        assert_eq!(tri.hull(), before.hull(), "{name}");
        assert_eq!(lawson(&mut tri, &pts), 0, "{name}: lawson is idempotent");
        if flips == 0 {
            assert_eq!(tri, before);
        }
        // Strictly legal everywhere: the Delaunay triangulation is unique, compare.
        let strict = (0..tri.halfedges().len() as u32).all(|e| {
            let o = tri.halfedges()[e as usize];
            if o == NONE {
                return true;
            }
            let p = |x: u32| pts[tri.origin(x).unwrap() as usize];
            incircle(p(e), p(next(e)), p(prev(e)), p(prev(o))) == CircleSide::Outside
        });
        if strict && pts.len() <= 25 {
            assert_eq!(
                canonical(tri.triangles()),
                delaunay_triangles(&pts),
                "{name}"
            );
            unique += 1;
        }
        // Sweep + legalize after every insertion is Delaunay too.
        let leg = sweep(&pts, true);
        assert_eq!(validate_delaunay(&pts, &leg), Ok(()), "{name}");
        if strict {
            assert_eq!(
                canonical(leg.triangles()),
                canonical(tri.triangles()),
                "{name}"
            );
        }
    }
    assert!(unique > 100);
}

#[test]
fn random_flips_preserve_validity() {
    let mut rng = Rng::new(42);
    for (name, pts) in families(25, 3) {
        let mut tri = sweep(&pts, false);
        let len = tri.halfedges().len() as u64;
        if len == 0 {
            continue;
        }
        for _ in 0..30 {
            let e = rng.below(len) as u32;
            let ok = is_flippable(&tri, &pts, e);
            let copy = tri.clone();
            match flip(&mut tri, &pts, e) {
                Ok(()) => {
                    assert!(ok);
                    assert_eq!(validate(&pts, &tri), Ok(()), "{name}: after flip {e}");
                    // Flipping back restores the quadrilateral's original diagonal.
                    let mut back = tri.clone();
                    assert!(flip(&mut back, &pts, e).is_ok());
                    assert_eq!(canonical(back.triangles()), canonical(copy.triangles()));
                }
                Err(_) => {
                    assert!(!ok);
                    assert_eq!(tri, copy, "{name}: failed flip changed it");
                }
            }
        }
    }
    assert!(flip(&mut Triangulation::default(), &[], 0).is_err());
}

/// Every triangulation of a small point set, by breadth-first search over flips (the flip
/// graph is connected).
fn all_triangulations(pts: &[Point2], start: Triangulation) -> Vec<Triangulation> {
    let mut seen = HashSet::new();
    seen.insert(canonical(start.triangles()));
    let mut queue = VecDeque::from([start]);
    let mut out = Vec::new();
    while let Some(t) = queue.pop_front() {
        for e in 0..t.halfedges().len() as u32 {
            if is_flippable(&t, pts, e) {
                let mut u = t.clone();
                u.flip_edge(e);
                if seen.insert(canonical(u.triangles())) {
                    queue.push_back(u);
                }
            }
        }
        out.push(t);
    }
    out
}

#[test]
fn delaunay_maximises_the_angle_sequence() {
    let mut checked = 0;
    for seed in 0..300 {
        let n = 4 + (seed % 4) as usize;
        let pts = gen2::uniform(n, seed);
        let start = sweep(&pts, false);
        let all = all_triangulations(&pts, start.clone());
        let mut del = start.clone();
        lawson(&mut del, &pts);
        let best = all
            .iter()
            .max_by(|a, b| compare_angle_sequences(&angles(&pts, a), &angles(&pts, b)))
            .unwrap();
        assert_eq!(
            canonical(best.triangles()),
            canonical(del.triangles()),
            "seed {seed}"
        );
        for t in &all {
            assert_eq!(validate(&pts, t), Ok(()));
            let c = compare_angle_sequences(&angles(&pts, &del), &angles(&pts, t));
            assert!(c != Ordering::Less);
        }
        checked += all.len();
    }
    assert!(checked > 1000);
    // Convex n-gon: Catalan(n - 2) triangulations.
    let hex: Vec<Point2> = (0..7)
        .map(|i| {
            let a = i as f64 * 0.9;
            [a.cos() * (1.0 + 0.1 * i as f64), a.sin()]
        })
        .collect();
    let t = sweep(&hex, false);
    if t.hull().len() == 7 {
        assert_eq!(all_triangulations(&hex, t).len(), 42);
    }
}

/// The arrays of a triangulation, for corrupting them.
type Parts = (Vec<[u32; 3]>, Vec<u32>, Vec<u32>, Vec<[u32; 2]>);

#[test]
fn validate_agrees_with_the_brute_force_oracle_on_corruptions() {
    let mut rng = Rng::new(7);
    let (mut accepted, mut rejected) = (0, 0);
    for round in 0..1500u64 {
        let n = 3 + (round % 10) as usize;
        // Small integer coordinates: duplicates, collinear and cocircular points everywhere.
        let pts: Vec<Point2> = if round % 3 == 0 {
            gen2::uniform(n, round)
        } else {
            (0..n)
                .map(|_| [rng.below(5) as f64, rng.below(4) as f64])
                .collect()
        };
        let good = sweep(&pts, false);
        if good.triangles().is_empty() {
            continue;
        }
        let mut tris = good.triangles().to_vec();
        let t = rng.below(tris.len() as u64) as usize;
        match round % 6 {
            0 => tris[t][rng.below(3) as usize] = rng.below(n as u64) as u32,
            1 => {
                tris.remove(t);
            }
            2 => tris.push(tris[t]),
            3 => tris[t].swap(0, 1),
            4 => {
                tris[t] = [0, 1, 2].map(|_| rng.below(n as u64) as u32);
            }
            _ => {
                // Valid variants: a few random flips.
                let mut f = good.clone();
                for _ in 0..5 {
                    let e = rng.below(f.halfedges().len() as u64) as u32;
                    let _ = flip(&mut f, &pts, e);
                }
                tris = f.triangles().to_vec();
            }
        }
        let oracle = is_triangulation(&pts, &tris);
        let tri = assemble_loose(&pts, tris, good.duplicates().to_vec());
        let verdict = validate(&pts, &tri);
        assert_eq!(
            verdict.is_ok(),
            oracle,
            "round {round}: {verdict:?} {pts:?} {:?}",
            tri.triangles()
        );
        if oracle {
            accepted += 1;
        } else {
            rejected += 1;
        }
    }
    println!("oracle agreement: {accepted} valid, {rejected} invalid");
    assert!(accepted > 100 && rejected > 500, "{accepted} {rejected}");
}

#[test]
fn single_corruptions_are_always_rejected() {
    let mut rng = Rng::new(11);
    for (name, pts) in families(25, 2) {
        let good = sweep(&pts, false);
        let t = good.triangles().len();
        if t == 0 {
            continue;
        }
        for _ in 0..10 {
            // A different vertex in one corner.
            let mut tris = good.triangles().to_vec();
            let (ti, k) = (rng.below(t as u64) as usize, rng.below(3) as usize);
            let w = rng.below(pts.len() as u64) as u32;
            if w == tris[ti][k] {
                continue;
            }
            tris[ti][k] = w;
            let bad = Triangulation::from_parts(
                pts.len(),
                tris,
                good.halfedges().to_vec(),
                good.hull().to_vec(),
                good.duplicates().to_vec(),
            );
            assert!(validate(&pts, &bad).is_err(), "{name}");
            // A different opposite for one half-edge.
            let mut he = good.halfedges().to_vec();
            let e = rng.below(he.len() as u64) as usize;
            let o = rng.below(he.len() as u64 + 1) as u32;
            let o = if o as usize == he.len() { NONE } else { o };
            if he[e] == o {
                continue;
            }
            he[e] = o;
            let bad = Triangulation::from_parts(
                pts.len(),
                good.triangles().to_vec(),
                he,
                good.hull().to_vec(),
                good.duplicates().to_vec(),
            );
            assert!(validate(&pts, &bad).is_err(), "{name}");
        }
    }
}

#[test]
fn flippable_means_the_diagonals_cross_properly() {
    // The CG:SHOP verifier's definition, independent of the one in the library: the edge a-b
    // and its flip partner c-d cross in a single point interior to both.
    let opposite = |x: Orientation, y: Orientation| {
        matches!(
            (x, y),
            (Orientation::Ccw, Orientation::Cw) | (Orientation::Cw, Orientation::Ccw)
        )
    };
    let mut interior = 0;
    for (name, pts) in families(40, 3) {
        let tri = sweep(&pts, false);
        for e in 0..tri.halfedges().len() as u32 {
            let o = tri.halfedges()[e as usize];
            if o == NONE {
                assert!(!is_flippable(&tri, &pts, e));
                assert!(is_locally_delaunay(&tri, &pts, e));
                continue;
            }
            interior += 1;
            let p = |x: u32| pts[tri.origin(x).unwrap() as usize];
            let (a, b, c, d) = (p(e), p(next(e)), p(prev(e)), p(prev(o)));
            let cross = opposite(orient2d(a, b, c), orient2d(a, b, d))
                && opposite(orient2d(c, d, a), orient2d(c, d, b));
            assert_eq!(is_flippable(&tri, &pts, e), cross, "{name} half-edge {e}");
            assert_eq!(is_flippable(&tri, &pts, o), cross, "{name} half-edge {o}");
            let legal = incircle(a, b, c, d) != CircleSide::Inside;
            assert_eq!(is_locally_delaunay(&tri, &pts, e), legal, "{name}");
            assert_eq!(
                is_locally_delaunay(&tri, &pts, o),
                legal,
                "{name}: symmetric"
            );
        }
    }
    assert!(interior > 10_000);
}

/// The exact flip distance by level-synchronous bidirectional breadth-first search, `None`
/// beyond `max` flips.
fn flip_distance(
    pts: &[Point2],
    a: &Triangulation,
    b: &Triangulation,
    max: usize,
) -> Option<usize> {
    type Side = (HashMap<Vec<[u32; 3]>, usize>, Vec<Triangulation>);
    let start = |t: &Triangulation| -> Side {
        (
            HashMap::from([(canonical(t.triangles()), 0)]),
            vec![t.clone()],
        )
    };
    let (mut sa, mut sb) = (start(a), start(b));
    if sb.0.contains_key(&canonical(a.triangles())) {
        return Some(0);
    }
    let (mut da, mut db) = (0, 0);
    while da + db < max {
        let grow_a = sa.1.len() <= sb.1.len();
        let ((seen, frontier), other, depth) = if grow_a {
            da += 1;
            (&mut sa, &sb, da)
        } else {
            db += 1;
            (&mut sb, &sa, db)
        };
        let mut best = None::<usize>;
        let mut next_level = Vec::new();
        for t in frontier.iter() {
            for e in 0..t.halfedges().len() as u32 {
                if !is_flippable(t, pts, e) {
                    continue;
                }
                let mut u = t.clone();
                u.flip_edge(e);
                let key = canonical(u.triangles());
                if seen.contains_key(&key) {
                    continue;
                }
                if let Some(&j) = other.0.get(&key) {
                    best = Some(best.map_or(depth + j, |b: usize| b.min(depth + j)));
                }
                seen.insert(key, depth);
                next_level.push(u);
            }
        }
        if best.is_some() {
            return best;
        }
        *frontier = next_level;
        if frontier.is_empty() {
            return None;
        }
    }
    None
}

/// A triangle list from the data files, made counter-clockwise.
fn ccw_triangles(pts: &[Point2], tris: &serde_json::Value) -> Vec<[u32; 3]> {
    tris.as_array()
        .unwrap()
        .iter()
        .map(|t| {
            let v: Vec<u32> = t
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_u64().unwrap() as u32)
                .collect();
            let [a, b, c] = [v[0], v[1], v[2]];
            if orient2d(pts[a as usize], pts[b as usize], pts[c as usize]) == Orientation::Cw {
                [a, c, b]
            } else {
                [a, b, c]
            }
        })
        .collect()
}

#[test]
fn mayer_mutzel_triangulations_validate_and_flip_distances_match() {
    let Some(dir) = crate::data_path("flips/mayer-mutzel-sea2024") else {
        return;
    };
    let csv = std::fs::read_to_string(format!("{dir}/distances.csv")).expect("distances.csv");
    let mut sets: HashMap<String, (Vec<Point2>, HashMap<String, Triangulation>)> = HashMap::new();
    let mut count = 0;
    for entry in std::fs::read_dir(format!("{dir}/packed")).unwrap() {
        let text = std::fs::read_to_string(entry.unwrap().path()).unwrap();
        let json: serde_json::Value = serde_json::from_str(&text).unwrap();
        for (set_dir, set) in json["sets"].as_object().unwrap() {
            let pts: Vec<Point2> = set["points"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
                .collect();
            let mut tris = HashMap::new();
            let mut delaunay = HashSet::new();
            for (name, t) in set["triangulations"].as_object().unwrap() {
                let tri = assemble(
                    &pts,
                    ccw_triangles(&pts, t),
                    tessera::input::duplicates(&pts),
                );
                assert_eq!(validate(&pts, &tri), Ok(()), "{set_dir} {name}");
                let built = Triangulation::from_triangles(&pts, tri.triangles().to_vec());
                assert_eq!(built.as_ref(), Ok(&tri), "{set_dir} {name}");
                let n = pts.len() - tri.duplicates().len();
                assert_eq!(tri.triangles().len(), 2 * n - 2 - tri.hull().len());
                let mut del = tri.clone();
                lawson(&mut del, &pts);
                assert_eq!(validate_delaunay(&pts, &del), Ok(()), "{set_dir} {name}");
                delaunay.insert(canonical(del.triangles()));
                tris.insert(name.clone(), tri);
                count += 1;
            }
            // The data are in general position: one Delaunay triangulation per set.
            assert_eq!(delaunay.len(), 1, "{set_dir}");
            sets.insert(set_dir.clone(), (pts, tris));
        }
    }
    assert!(count > 1000, "{count}");
    let mut pairs = 0;
    for line in csv.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let Ok(d) = f[3].parse::<usize>() else {
            continue;
        };
        if d > 4 && !(d == 5 && pairs % 4 == 0) {
            continue;
        }
        let Some((pts, tris)) = sets.get(f[0]) else {
            continue;
        };
        let (a, b) = (&tris[f[1]], &tris[f[2]]);
        assert_eq!(flip_distance(pts, a, b, d), Some(d), "{line}");
        if d > 0 {
            assert_eq!(flip_distance(pts, a, b, d - 1), None, "{line}");
        }
        pairs += 1;
    }
    println!("{count} triangulations validated, {pairs} flip distances reproduced");
    assert!(pairs > 50, "{pairs}");
}

#[test]
fn from_triangles_rejects_broken_lists() {
    let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [2.0, 2.0]];
    let bad = |t: Vec<[u32; 3]>| Triangulation::from_triangles(&sq, t).is_err();
    assert!(bad(vec![[0, 1, 9]]));
    assert!(bad(vec![[0, 1, 1]]));
    assert!(bad(vec![[0, 1, 2], [0, 1, 3]]));
    // Two triangles sharing only vertex 2: two boundary edges leave it.
    assert!(bad(vec![[0, 1, 2], [2, 4, 3]]));
    // Two separate boundary cycles.
    let far = [
        [0.0, 0.0],
        [1.0, 0.0],
        [0.0, 1.0],
        [5.0, 5.0],
        [6.0, 5.0],
        [5.0, 6.0],
    ];
    assert!(Triangulation::from_triangles(&far, vec![[0, 1, 2], [3, 4, 5]]).is_err());
    assert!(Triangulation::from_triangles(&[[f64::NAN, 0.0]], vec![]).is_err());
    // No triangles: the collinear convention.
    let line = [[2.0, 0.0], [0.0, 0.0], [1.0, 0.0]];
    let t = Triangulation::from_triangles(&line, vec![]).unwrap();
    assert_eq!(t.hull(), &[1, 2, 0]);
    assert_eq!(validate(&line, &t), Ok(()));
}

fn square() -> (Vec<Point2>, Triangulation) {
    let pts = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.5, 0.25]];
    let tri = sweep(&pts, false);
    (pts, tri)
}

#[test]
fn validate_rejects_each_corruption() {
    let (pts, tri) = square();
    assert_eq!(validate(&pts, &tri), Ok(()));
    let parts = |t: &Triangulation| {
        (
            t.triangles().to_vec(),
            t.halfedges().to_vec(),
            t.hull().to_vec(),
            t.duplicates().to_vec(),
        )
    };
    let rebuild = |n: usize, p: Parts| Triangulation::from_parts(n, p.0, p.1, p.2, p.3);
    let err = |t: &Triangulation, p: &[Point2]| validate(p, t).unwrap_err();

    // Shape.
    let t = rebuild(4, parts(&tri));
    assert!(matches!(err(&t, &pts), Violation::Shape { .. }));
    // Non-finite.
    let mut bad = pts.clone();
    bad[2][0] = f64::NAN;
    assert_eq!(err(&tri, &bad), Violation::NonFinite { point: 2 });
    // Vertex out of range.
    let mut p = parts(&tri);
    p.0[1][1] = 99;
    assert_eq!(
        err(&rebuild(5, p), &pts),
        Violation::VertexOutOfRange { triangle: 1 }
    );
    // Clockwise.
    let mut p = parts(&tri);
    p.0[0].swap(0, 1);
    assert_eq!(err(&rebuild(5, p), &pts), Violation::NotCcw { triangle: 0 });
    // Degenerate: repeated vertex, and collinear vertices.
    let mut p = parts(&tri);
    p.0[0][1] = p.0[0][0];
    assert_eq!(
        err(&rebuild(5, p), &pts),
        Violation::Degenerate { triangle: 0 }
    );
    let line = vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [1.0, 1.0]];
    let t = Triangulation::from_parts(4, vec![[0, 1, 2]], vec![NONE; 3], vec![0, 1, 2], vec![]);
    assert_eq!(err(&t, &line), Violation::Degenerate { triangle: 0 });
    // Half-edge out of range, asymmetric, mismatched.
    let e = tri.halfedges().iter().position(|&h| h != NONE).unwrap();
    let mut p = parts(&tri);
    p.1[e] = 1000;
    assert_eq!(
        err(&rebuild(5, p), &pts),
        Violation::HalfedgeOutOfRange { halfedge: e }
    );
    let mut p = parts(&tri);
    let other = (0..p.1.len())
        .find(|&x| x != e && x != p.1[e] as usize && p.1[x] != NONE)
        .unwrap();
    p.1[e] = other as u32;
    assert!(matches!(
        err(&rebuild(5, p), &pts),
        Violation::Asymmetric { .. }
    ));
    // Rotating a triangle's vertex list keeps it ccw but moves its half-edges.
    let mut p = parts(&tri);
    let t0 = e / 3;
    p.0[t0].rotate_left(1);
    assert!(matches!(
        err(&rebuild(5, p), &pts),
        Violation::Mismatched { .. }
    ));
    // Missing point: drop the interior point's triangles' contents (use a fan of the square).
    let t = assemble(&pts[..4], vec![[0, 1, 2], [0, 2, 3]], vec![]);
    let t = Triangulation::from_parts(
        5,
        t.triangles().to_vec(),
        t.halfedges().to_vec(),
        t.hull().to_vec(),
        vec![],
    );
    assert_eq!(err(&t, &pts), Violation::MissingPoint { point: 4 });
    // Missing triangles: non-collinear points without triangles.
    let t = Triangulation::from_parts(3, vec![], vec![], vec![0, 1, 2], vec![]);
    assert_eq!(err(&t, &pts[..3]), Violation::MissingTriangles { point: 1 });
    // Hull: wrong start, missing a collinear point.
    let mut p = parts(&tri);
    p.2.rotate_left(1);
    assert_eq!(err(&rebuild(5, p), &pts), Violation::Hull { position: 0 });
    let col = vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [1.0, 1.0]];
    let good = sweep(&col, false);
    assert_eq!(validate(&col, &good), Ok(()));
    assert_eq!(good.hull(), &[0, 1, 2, 3]);
    let t = Triangulation::from_parts(
        4,
        good.triangles().to_vec(),
        good.halfedges().to_vec(),
        vec![0, 2, 3],
        vec![],
    );
    assert_eq!(err(&t, &col), Violation::Hull { position: 1 });
    // Collinear input: hull out of order.
    let line = vec![[0.0, 0.0], [2.0, 0.0], [1.0, 0.0]];
    let t = Triangulation::from_parts(3, vec![], vec![], vec![0, 1, 2], vec![]);
    assert_eq!(err(&t, &line), Violation::Hull { position: 1 });
    let t = Triangulation::from_parts(3, vec![], vec![], vec![0, 2, 1], vec![]);
    assert_eq!(validate(&line, &t), Ok(()));
    // Not a hull edge: unlink an interior pair.
    let mut p = parts(&tri);
    let o = p.1[e] as usize;
    p.1[e] = NONE;
    p.1[o] = NONE;
    assert!(matches!(
        err(&rebuild(5, p), &pts),
        Violation::NotHullEdge { .. }
    ));
    // Boundary half-edges that are not hull edges: a triangle only partly covering the square
    // (hull 0 1 2 3 but boundary 0→1, 1→3, 3→0), and a duplicated triangle (its boundary
    // half-edges repeat hull edges, so they cover the region twice).
    let sq = &pts[..4];
    let partial = Triangulation::from_parts(
        4,
        vec![[0, 1, 2], [1, 3, 0]],
        vec![NONE; 6],
        vec![0, 1, 2, 3],
        vec![],
    );
    assert!(matches!(err(&partial, sq), Violation::NotHullEdge { .. }));
    let twice = Triangulation::from_parts(
        4,
        vec![[0, 1, 2], [0, 2, 3], [0, 1, 2]],
        vec![NONE, NONE, 3, 2, NONE, NONE, NONE, NONE, NONE],
        vec![0, 1, 2, 3],
        vec![],
    );
    assert!(matches!(err(&twice, sq), Violation::NotHullEdge { .. }));
    // The diagonal unlinked on both sides: two boundary half-edges inside the square.
    let fan = assemble(sq, vec![[0, 1, 2], [0, 2, 3]], vec![]);
    let mut he = fan.halfedges().to_vec();
    let e02 = he.iter().position(|&h| h != NONE).unwrap();
    let o02 = he[e02] as usize;
    he[e02] = NONE;
    he[o02] = NONE;
    let cut = Triangulation::from_parts(4, fan.triangles().to_vec(), he, vec![0, 1, 2, 3], vec![]);
    assert!(matches!(err(&cut, sq), Violation::NotHullEdge { .. }));
    // Duplicates: list wrong, or a dropped copy used.
    let dp = vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 0.0]];
    let ok = sweep(&dp, false);
    assert_eq!(ok.duplicates(), &[[3, 1]]);
    assert_eq!(validate(&dp, &ok), Ok(()));
    let t = Triangulation::from_parts(
        4,
        ok.triangles().to_vec(),
        ok.halfedges().to_vec(),
        ok.hull().to_vec(),
        vec![],
    );
    assert_eq!(err(&t, &dp), Violation::Duplicates { point: 3 });
    let t = Triangulation::from_parts(
        4,
        vec![[0, 3, 2]],
        vec![NONE; 3],
        vec![0, 3, 2],
        vec![[3, 1]],
    );
    assert_eq!(
        err(&t, &dp),
        Violation::DroppedVertex {
            triangle: 0,
            point: 3
        }
    );
    // Counting identities are implied by the other checks; the variant still formats.
    let c = Violation::Counting {
        triangles: 3,
        expected: 2,
    };
    assert!(c.to_string().contains("counting"));
    // Not Delaunay.
    let rh = [[0.0, 0.0], [2.0, -0.5], [4.0, 0.0], [2.0, 0.5]];
    let long = Triangulation::from_parts(
        4,
        vec![[0, 1, 2], [0, 2, 3]],
        vec![NONE, NONE, 3, 2, NONE, NONE],
        vec![1, 2, 3, 0],
        vec![],
    );
    assert_eq!(validate(&rh, &long), Ok(()));
    assert!(matches!(
        validate_delaunay(&rh, &long),
        Err(Violation::NotDelaunay { .. })
    ));
    // Every violation displays as one line.
    for v in [err(&t, &dp), Violation::Hull { position: 3 }, c] {
        assert!(!v.to_string().contains('\n'));
    }
}

#[test]
fn duplicates_only_through_their_kept_index() {
    let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 0.0]];
    // Point 3 duplicates point 0: one triangle, hull 0 1 2.
    let t = Triangulation::from_parts(
        4,
        vec![[0, 1, 2]],
        vec![NONE; 3],
        vec![0, 1, 2],
        vec![[3, 0]],
    );
    assert_eq!(validate(&sq, &t), Ok(()));
    assert_eq!(stats(&sq, &t).vertices, 3);
    // The dropped copy may not appear in the hull either.
    let t = Triangulation::from_parts(
        4,
        vec![[0, 1, 2]],
        vec![NONE; 3],
        vec![0, 1, 2, 3],
        vec![[3, 0]],
    );
    assert!(matches!(
        validate(&sq, &t),
        Err(Violation::Hull { position: 3 })
    ));
    // -0.0 equals 0.0.
    let z = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [-0.0, 0.0]];
    let t = sweep(&z, false);
    assert_eq!(t.duplicates(), &[[3, 0]]);
    assert_eq!(validate(&z, &t), Ok(()));
    // -0.0 sorts with 0.0 along a collinear set.
    let line = [[3.0, -0.0], [1.0, 0.0], [2.0, 0.0]];
    let t = Triangulation::from_triangles(&line, vec![]).unwrap();
    assert_eq!(t.hull(), &[1, 2, 0]);
    assert_eq!(validate(&line, &t), Ok(()));
    // All equal: one distinct point, no triangles, hull = that point.
    let e = gen2::all_equal(5, 3);
    let t = sweep(&e, false);
    assert_eq!(t.hull(), &[0]);
    assert_eq!(validate(&e, &t), Ok(()));
    assert_eq!(t.num_edges(), 0);
    // Nothing at all.
    assert_eq!(validate(&[], &Triangulation::default()), Ok(()));
}

#[test]
fn legalize_and_local_delaunay_on_a_rhombus() {
    let rh = [[0.0, 0.0], [2.0, -0.5], [4.0, 0.0], [2.0, 0.5]];
    let mut t = Triangulation::from_parts(
        4,
        vec![[0, 1, 2], [0, 2, 3]],
        vec![NONE, NONE, 3, 2, NONE, NONE],
        vec![1, 2, 3, 0],
        vec![],
    );
    assert!(!is_locally_delaunay(&t, &rh, 2));
    assert!(!is_locally_delaunay(&t, &rh, 3));
    assert!(is_flippable(&t, &rh, 2));
    assert_eq!(legalize(&mut t, &rh, 2), 1);
    assert!(is_locally_delaunay(&t, &rh, 2));
    assert_eq!(legalize(&mut t, &rh, 2), 0);
    assert_eq!(validate_delaunay(&rh, &t), Ok(()));
    // Out-of-range ids are harmless.
    assert!(!is_flippable(&t, &rh, 99));
    assert!(is_locally_delaunay(&t, &rh, 99));
    assert_eq!(legalize(&mut t, &rh, 99), 0);
    // A cocircular square: both diagonals legal, both flippable.
    let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    let mut s = Triangulation::from_parts(
        4,
        vec![[0, 1, 2], [0, 2, 3]],
        vec![NONE, NONE, 3, 2, NONE, NONE],
        vec![0, 1, 2, 3],
        vec![],
    );
    assert!(is_locally_delaunay(&s, &sq, 2));
    assert_eq!(lawson(&mut s, &sq), 0);
    // A non-convex quadrilateral (a dart) is not flippable.
    let dart = [[0.0, 0.0], [2.0, 0.0], [1.0, 0.2], [1.0, 2.0]];
    let t = sweep(&dart, false);
    assert_eq!(validate(&dart, &t), Ok(()));
    for e in 0..t.halfedges().len() as u32 {
        if t.halfedges()[e as usize] != NONE {
            let o = |x: u32| dart[t.origin(x).unwrap() as usize];
            let (a, b) = (o(e), o(next(e)));
            let (c, d) = (o(prev(e)), o(prev(t.halfedges()[e as usize])));
            let convex =
                orient2d(c, d, b) == Orientation::Ccw && orient2d(d, c, a) == Orientation::Ccw;
            assert_eq!(is_flippable(&t, &dart, e), convex);
        }
    }
}

#[test]
fn quality_measures() {
    let h = 3f64.sqrt() / 2.0;
    let eq = [[0.0, 0.0], [1.0, 0.0], [0.5, h]];
    let t = Triangulation::from_parts(3, vec![[0, 1, 2]], vec![NONE; 3], vec![0, 1, 2], vec![]);
    for a in angles(&eq, &t) {
        assert!((a - std::f64::consts::FRAC_PI_3).abs() < 1e-12);
    }
    assert!((aspect_ratios(&eq, &t)[0] - 1.0).abs() < 1e-12);
    // Scale invariance at the extremes.
    for s in [1e-300, 1e300, 3.0] {
        let p: Vec<Point2> = eq.iter().map(|q| [q[0] * s, q[1] * s]).collect();
        assert!((aspect_ratios(&p, &t)[0] - 1.0).abs() < 1e-9, "{s}");
        assert!(
            (min_angle(&p, &t).unwrap().to_degrees() - 60.0).abs() < 1e-9,
            "{s}"
        );
    }
    // Angles of every triangle sum to pi; sequence has 3t values, ascending.
    for (name, pts) in families(40, 2) {
        let tri = sweep(&pts, false);
        let a = angles(&pts, &tri);
        assert_eq!(a.len(), 3 * tri.triangles().len(), "{name}");
        assert!(a.windows(2).all(|w| w[0] <= w[1]));
        let s = stats(&pts, &tri);
        assert_eq!(s.triangles, tri.triangles().len());
        assert_eq!(s.edges, tri.num_edges());
        assert_eq!(s.hull, tri.hull().len());
        if let (Some(lo), Some(hi)) = (min_angle(&pts, &tri), max_angle(&pts, &tri)) {
            assert_eq!(lo, a[0]);
            assert_eq!(hi, a[a.len() - 1]);
            assert!((s.min_angle_deg - lo.to_degrees()).abs() < 1e-12);
            assert!(s.max_aspect >= 1.0 - 1e-9 && s.mean_aspect <= s.max_aspect);
        } else {
            assert!(s.min_angle_deg.is_nan());
        }
        for &[x, y, z] in tri.triangles() {
            let one = Triangulation::from_parts(
                pts.len(),
                vec![[x, y, z]],
                vec![NONE; 3],
                vec![],
                vec![],
            );
            let sum: f64 = angles(&pts, &one).iter().sum();
            assert!((sum - std::f64::consts::PI).abs() < 1e-9, "{name}");
        }
    }
    assert_eq!(
        compare_angle_sequences(&[0.1, 0.2], &[0.1, 0.3]),
        Ordering::Less
    );
    assert_eq!(compare_angle_sequences(&[0.1], &[0.1, 0.3]), Ordering::Less);
}

#[test]
fn flip_graph_sizes_match_the_double_circle_fixtures() {
    let Some(text) = crate::data_text("flips/counts/double_circles_constructed.json") else {
        return;
    };
    let json: serde_json::Value = serde_json::from_str(&text).unwrap();
    let mut checked = 0;
    for set in json["sets"].as_array().unwrap() {
        let expected = set["triangulations_counted_here"].as_u64().unwrap() as usize;
        let pts: Vec<Point2> = set["points"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
            .collect();
        let start = sweep(&pts, false);
        assert_eq!(validate(&pts, &start), Ok(()));
        assert_eq!(
            start.hull().len() as u64,
            set["hull_vertices"].as_u64().unwrap()
        );
        let all = all_triangulations(&pts, start);
        assert_eq!(all.len(), expected, "{}", set["name"]);
        // The Delaunay triangulation is the fattest of them all.
        let mut del = all[0].clone();
        lawson(&mut del, &pts);
        let a = angles(&pts, &del);
        assert!(all
            .iter()
            .all(|t| compare_angle_sequences(&a, &angles(&pts, t)) != Ordering::Less));
        checked += 1;
    }
    assert!(checked >= 4);
}

/// Times `from_triangles`, `validate`, `lawson` and `stats` on 10⁶ points (no assertions on
/// the times). Run with
/// `cargo test --release -p tessera --test all triangulation::timing -- --ignored --nocapture`.
#[test]
#[ignore]
fn timing_uniform_one_million() {
    timing("uniform", &gen2::uniform(1_000_000, 1));
}

/// As [`timing_uniform_one_million`] on a grid: about 2 minutes, most of it the O(n²)-ish
/// sweep and Lawson undoing its long fans (~5·10⁸ flips).
#[test]
#[ignore]
fn timing_grid_one_million() {
    timing("grid", &gen2::grid(1_000_000, 1));
}

fn timing(name: &str, pts: &[Point2]) {
    let pts = pts.to_vec();
    {
        let t0 = std::time::Instant::now();
        let mut tri = sweep(&pts, false);
        let build = t0.elapsed();
        let t5 = std::time::Instant::now();
        let built = Triangulation::from_triangles(&pts, tri.triangles().to_vec()).unwrap();
        let ft = t5.elapsed();
        assert_eq!(built, tri);
        println!("{name} n=1e6: from_triangles {ft:?}");
        let t1 = std::time::Instant::now();
        assert_eq!(validate(&pts, &tri), Ok(()));
        let val = t1.elapsed();
        let t2 = std::time::Instant::now();
        let flips = lawson(&mut tri, &pts);
        let law = t2.elapsed();
        let t3 = std::time::Instant::now();
        assert_eq!(validate_delaunay(&pts, &tri), Ok(()));
        let vd = t3.elapsed();
        let t4 = std::time::Instant::now();
        let s = stats(&pts, &tri);
        let st = t4.elapsed();
        println!(
            "{name} n=1e6: sweep {build:?}, validate {val:?}, lawson {law:?} ({flips} flips), \
             validate_delaunay {vd:?}, stats {st:?} (min angle {:.3} deg)",
            s.min_angle_deg
        );
    }
}

#[test]
fn large_random_validates() {
    let pts = gen2::uniform(20_000, 9);
    let mut tri = sweep(&pts, false);
    assert_eq!(validate(&pts, &tri), Ok(()));
    let flips = lawson(&mut tri, &pts);
    assert!(flips > 0);
    assert_eq!(validate_delaunay(&pts, &tri), Ok(()));
}
