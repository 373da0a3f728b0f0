//! Polygons through the CDT (`polygon::triangulate_with`): every earcut fixture, the fill
//! rules checked independently (the exact winding number at every triangle's centroid, over
//! the whole CDT: kept exactly when inside), areas against the polygon's, Steiner points.

use tessera::polygon::{triangulate, triangulate_with, Fill, Options};
use tessera::predicates::{orient2d, Orientation};
use tessera::validate::validate_cdt;

type P = [f64; 2];

fn read_rings(text: &str) -> Vec<Vec<P>> {
    serde_json::from_str::<Vec<Vec<Vec<f64>>>>(text)
        .expect("rings of points")
        .into_iter()
        .map(|ring| ring.into_iter().map(|p| [p[0], p[1]]).collect())
        .collect()
}

/// The winding number of `ring` around `p` (exact crossing rule), or `None` when `p` is on
/// the ring.
fn winding(ring: &[P], p: P) -> Option<i32> {
    let mut w = 0;
    let n = ring.len();
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        let o = orient2d(a, b, p);
        if o == Orientation::Collinear
            && a[0].min(b[0]) <= p[0]
            && p[0] <= a[0].max(b[0])
            && a[1].min(b[1]) <= p[1]
            && p[1] <= a[1].max(b[1])
        {
            return None;
        }
        if a[1] <= p[1] && b[1] > p[1] && o == Orientation::Ccw {
            w += 1;
        } else if a[1] > p[1] && b[1] <= p[1] && o == Orientation::Cw {
            w -= 1;
        }
    }
    Some(w)
}

/// The ring's orientation for the nesting rule: the sign of its area (shoelace about its first
/// vertex; the lowest vertex's turn when that is zero).
fn turn(ring: &[P]) -> i32 {
    let n = ring.len();
    if n < 3 {
        return 0;
    }
    let o = ring[0];
    let mut area = 0.0;
    for k in 1..n {
        let (a, b) = (ring[k], ring[(k + 1) % n]);
        area += (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    }
    if area != 0.0 {
        return if area > 0.0 { 1 } else { -1 };
    }
    let low = (0..n)
        .min_by(|&i, &j| {
            (ring[i][1], ring[i][0])
                .partial_cmp(&(ring[j][1], ring[j][0]))
                .unwrap()
        })
        .unwrap();
    let Some(prev) = (1..n)
        .map(|k| ring[(low + n - k) % n])
        .find(|&q| q != ring[low])
    else {
        return 0;
    };
    for k in 1..n {
        match orient2d(prev, ring[low], ring[(low + k) % n]) {
            Orientation::Ccw => return 1,
            Orientation::Cw => return -1,
            Orientation::Collinear => {}
        }
    }
    0
}

/// Is `p` inside by the rule? `None` on a ring.
fn inside(rings: &[Vec<P>], fill: Fill, p: P) -> Option<bool> {
    let mut total = 0;
    for (r, ring) in rings.iter().enumerate() {
        let w = winding(ring, p)?;
        let sign = match fill {
            Fill::Nesting => {
                let t = turn(ring);
                let want = if r == 0 { 1 } else { -1 };
                if t == 0 {
                    1
                } else {
                    t * want
                }
            }
            _ => 1,
        };
        total += w * sign;
    }
    Some(match fill {
        Fill::Nesting => total > 0,
        Fill::EvenOdd => total % 2 != 0,
        Fill::NonZero => total != 0,
    })
}

fn area2(a: P, b: P, c: P) -> f64 {
    ((a[0] - c[0]) * (b[1] - a[1]) - (a[0] - b[0]) * (c[1] - a[1])).abs()
}

fn ring_area2(r: &[P]) -> f64 {
    let n = r.len();
    let mut s = 0.0;
    let mut j = n.wrapping_sub(1);
    for i in 0..n {
        s += (r[j][0] - r[i][0]) * (r[i][1] + r[j][1]);
        j = i;
    }
    s.abs()
}

/// Triangulates and checks the fill rule at every triangle of the CDT; returns the result.
fn check(rings: &[Vec<P>], fill: Fill, what: &str) -> tessera::polygon::Triangulated {
    let out = triangulate_with(
        rings,
        &Options {
            fill,
            ..Options::default()
        },
    )
    .unwrap_or_else(|e| panic!("{what}: {e}"));
    let cdt = out.cdt.as_ref().expect("the CDT");
    validate_cdt(cdt).unwrap_or_else(|v| panic!("{what}: {v}"));
    let kept: std::collections::HashSet<[u32; 3]> = out.triangles.iter().copied().collect();
    let pts = &out.points;
    // Slivers between a rounded crossing and the exact edges it stands for may fall either
    // way: the rounding moved the edge by less than they are wide.
    let bends: std::collections::HashSet<u32> = cdt
        .steiner()
        .iter()
        .map(|s| s.vertex)
        .chain(cdt.snapped().iter().copied())
        .collect();
    let bbox = tessera::point::bbox2(pts).unwrap();
    let span = (bbox[1][0] - bbox[0][0]).max(bbox[1][1] - bbox[0][1]);
    for t in cdt.triangles() {
        let [a, b, c] = t.map(|v| pts[v as usize]);
        if t.iter().any(|v| bends.contains(v)) && area2(a, b, c) < 1e-9 * span * span {
            continue;
        }
        let g = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
        if let Some(want) = inside(rings, fill, g) {
            assert_eq!(kept.contains(t), want, "{what}: triangle {t:?} at {g:?}");
        }
    }
    out
}

#[test]
fn every_earcut_fixture_triangulates_by_every_rule() {
    let Some(dir) = crate::data_path("earcut/fixtures") else {
        return;
    };
    let expected: serde_json::Value =
        serde_json::from_str(&crate::data_text("earcut/expected.json").unwrap()).unwrap();
    let mut names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .collect();
    names.sort();
    assert_eq!(names.len(), 59);
    let mut simple = 0;
    for path in names {
        let name = path.file_stem().unwrap().to_str().unwrap().to_string();
        let rings = read_rings(&std::fs::read_to_string(&path).unwrap());
        if name == "issue107" {
            // Its outer ring has two distinct points (earcut: no triangles): bad input.
            let e = triangulate_with(&rings, &Options::default()).unwrap_err();
            assert!(e.to_string().contains("too few distinct points"), "{e}");
            continue;
        }
        for fill in [Fill::Nesting, Fill::EvenOdd, Fill::NonZero] {
            check(&rings, fill, &format!("{name} {fill:?}"));
        }
        // The nesting rule covers about what the even-odd rule does on map data (water's outer
        // ring crosses itself in a few small places).
        if name.starts_with("water") {
            let area = |f: Fill| {
                let out = triangulate_with(
                    &rings,
                    &Options {
                        fill: f,
                        ..Options::default()
                    },
                )
                .unwrap();
                let p = &out.points;
                out.triangles
                    .iter()
                    .map(|t| area2(p[t[0] as usize], p[t[1] as usize], p[t[2] as usize]))
                    .sum::<f64>()
            };
            let (nest, even) = (area(Fill::Nesting), area(Fill::EvenOdd));
            assert!(
                (nest - even).abs() <= 0.01 * even,
                "{name}: nesting {nest}, even-odd {even}"
            );
        }
        // Where the rings are simple (the strict checks pass), no Steiner point is needed and
        // the triangles' area is the polygon's, within earcut's allowed deviation.
        if triangulate(&rings).is_ok() {
            simple += 1;
            let out = triangulate_with(&rings, &Options::default()).unwrap();
            assert!(out.steiner.is_empty(), "{name}");
            let p = &out.points;
            let tri: f64 = out
                .triangles
                .iter()
                .map(|t| area2(p[t[0] as usize], p[t[1] as usize], p[t[2] as usize]))
                .sum();
            let poly =
                ring_area2(&rings[0]) - rings[1..].iter().map(|r| ring_area2(r)).sum::<f64>();
            let dev = if poly == 0.0 && tri == 0.0 {
                0.0
            } else {
                ((tri - poly) / poly).abs()
            };
            let bound = expected["errors"][&name].as_f64().unwrap_or(0.0);
            assert!(dev <= bound.max(1e-15), "{name}: deviation {dev} > {bound}");
        }
    }
    assert!(simple >= 30, "{simple}");
}

#[test]
fn earcut_steiner_points_become_vertices() {
    let Some(text) = crate::data_text("earcut/fixtures/steiner.json") else {
        return;
    };
    let rings = read_rings(&text);
    let out = check(&rings, Fill::Nesting, "steiner");
    // 4 corners and 4 isolated points: 2·8 − 2 − 4 = 10 triangles, every point a vertex.
    assert_eq!(out.triangles.len(), 10);
    for v in 4..8u32 {
        assert!(out.triangles.iter().any(|t| t.contains(&v)), "point {v}");
    }
}

#[test]
fn self_crossing_rings_by_each_rule() {
    // A pentagram: the centre is wound twice.
    let star: Vec<P> = (0..5)
        .map(|k| {
            let a = std::f64::consts::FRAC_PI_2 + 4.0 * std::f64::consts::PI * k as f64 / 5.0;
            [(10.0 * a.cos()).round(), (10.0 * a.sin()).round()]
        })
        .collect();
    let even = check(
        std::slice::from_ref(&star),
        Fill::EvenOdd,
        "pentagram even-odd",
    );
    let nonzero = check(
        std::slice::from_ref(&star),
        Fill::NonZero,
        "pentagram nonzero",
    );
    assert_eq!(even.steiner.len(), 5);
    assert!(nonzero.triangles.len() > even.triangles.len());
    // Strict refuses it, naming the crossing.
    let strict = triangulate_with(
        &[star],
        &Options {
            strict: true,
            ..Options::default()
        },
    );
    assert!(strict.unwrap_err().to_string().contains("cross"));
}

#[test]
fn random_self_crossing_rings_by_each_rule() {
    let mut r = tessera_testing::rng::Rng::new(13);
    let mut snapped = 0;
    for run in 0..1000 {
        let rings = random_rings(&mut r);
        let distinct: std::collections::HashSet<[u64; 2]> =
            rings[0].iter().map(|p| p.map(f64::to_bits)).collect();
        if distinct.len() < 3 {
            continue;
        }
        snapped += usize::from(snaps(&rings));
        // (Nesting asks for a ring's orientation, which a self-crossing ring lacks.)
        for fill in [Fill::EvenOdd, Fill::NonZero] {
            check(&rings, fill, &format!("run {run} {fill:?}"));
        }
    }
    // Counted, not asserted: how often the re-crossing rule was taken.
    eprintln!("{snapped} of the random rings routed a re-crossing through an earlier crossing");
}

/// One to three rings of the same 3 to 27 random grid points (crossing, touching, repeating).
fn random_rings(r: &mut tessera_testing::rng::Rng) -> Vec<Vec<P>> {
    let n = 3 + r.below(25) as usize;
    let k = 1 + r.below(3) as usize;
    (0..k)
        .map(|_| {
            (0..n)
                .map(|_| [r.below(40) as f64 - 20.0, r.below(40) as f64 - 20.0])
                .collect()
        })
        .collect()
}

/// Does the CDT of the rings route a crossing through an existing vertex?
fn snaps(rings: &[Vec<P>]) -> bool {
    let out = triangulate_with(rings, &Options::default()).unwrap();
    !out.cdt.unwrap().snapped().is_empty()
}

/// Run 69 of the random rings above: once, routing a re-crossing through the earlier crossing
/// vertex put a large triangle at (-10.3, 13.3) on the wrong side (non-zero rule). Kept as a
/// regression test: since segments are cut at the vertices on them before insertion (repeated
/// pieces merged), this input needs no re-crossing route and the test passes.
#[test]
fn crossings_snapped_far_from_their_place() {
    let mut r = tessera_testing::rng::Rng::new(13);
    for run in 0..70 {
        let rings = random_rings(&mut r);
        if run == 69 {
            check(&rings, Fill::NonZero, "run 69");
        }
    }
}
