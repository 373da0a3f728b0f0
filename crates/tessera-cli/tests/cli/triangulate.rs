//! `tessera triangulate`: every method on real data, degenerate inputs, every output format read
//! back, --lift, --validate, and the error cases with their exit codes.

use crate::harness::{shared_data, TestEnv};
use serde_json::Value;
use std::collections::BTreeSet;
use tessera::predicates::{orient2d, Orientation};

const METHODS: [&str; 6] = [
    "delaunay",
    "scan",
    "split",
    "incremental",
    "greedy",
    "lawson",
];

fn index_rows(v: &Value, key: &str) -> Vec<Vec<u32>> {
    v[key]
        .as_array()
        .unwrap_or_else(|| panic!("no {key} in {v}"))
        .iter()
        .map(|r| {
            r.as_array()
                .expect("rows are arrays")
                .iter()
                .map(|x| x.as_u64().expect("indices") as u32)
                .collect()
        })
        .collect()
}

fn indices(v: &Value, key: &str) -> Vec<u32> {
    v[key]
        .as_array()
        .unwrap_or_else(|| panic!("no {key} in {v}"))
        .iter()
        .map(|x| x.as_u64().expect("indices") as u32)
        .collect()
}

/// A triangle as a rotation-independent key: smallest index first, cyclic order kept.
fn canonical(t: &[u32]) -> [u32; 3] {
    let k = (0..3).min_by_key(|&k| t[k]).unwrap_or(0);
    [t[k], t[(k + 1) % 3], t[(k + 2) % 3]]
}

/// Checks the json against the points: strictly counter-clockwise triangles, every distinct
/// point a vertex, the counting identities, and the stats consistent with the arrays.
fn check_output(v: &Value, points: &[[f64; 2]]) -> Vec<[u32; 3]> {
    assert_eq!(v["type"], "triangulation");
    assert_eq!(v["points"].as_u64(), Some(points.len() as u64));
    let tris = index_rows(v, "triangles");
    let hull = indices(v, "hull");
    let dups = index_rows(v, "duplicates");
    let dropped: BTreeSet<u32> = dups.iter().map(|d| d[0]).collect();
    let mut used = BTreeSet::new();
    for t in &tris {
        let [a, b, c] = [0, 1, 2].map(|k| points[t[k] as usize]);
        assert_eq!(orient2d(a, b, c), Orientation::Ccw, "triangle {t:?}");
        used.extend(t.iter().copied());
    }
    let n = points.len() - dropped.len();
    if !tris.is_empty() {
        assert_eq!(used.len(), n, "every distinct point is a vertex");
        assert!(
            used.is_disjoint(&dropped),
            "dropped duplicates are not used"
        );
        assert_eq!(tris.len(), 2 * n - 2 - hull.len());
    }
    let s = &v["stats"];
    assert_eq!(s["triangles"].as_u64(), Some(tris.len() as u64));
    assert_eq!(s["hull"].as_u64(), Some(hull.len() as u64));
    assert_eq!(s["duplicates"].as_u64(), Some(dups.len() as u64));
    if !tris.is_empty() {
        assert_eq!(s["edges"].as_u64(), Some((3 * n - 3 - hull.len()) as u64));
        let (lo, hi) = (
            s["min_angle_deg"].as_f64().expect("min angle"),
            s["max_angle_deg"].as_f64().expect("max angle"),
        );
        assert!(lo > 0.0 && lo <= 60.0 && (60.0..180.0).contains(&hi), "{s}");
    }
    tris.iter().map(|t| canonical(t)).collect()
}

fn read_text_points(path: &std::path::Path) -> Vec<[f64; 2]> {
    // rbox format: dimension line, count line, then `x y` rows.
    std::fs::read_to_string(path)
        .expect("readable data")
        .lines()
        .skip(2)
        .map(|l| {
            let mut it = l
                .split_whitespace()
                .map(|x| x.parse::<f64>().expect("number"));
            [it.next().expect("x"), it.next().expect("y")]
        })
        .collect()
}

#[test]
fn every_method_on_rbox_square() {
    let Some(path) = shared_data("qhull-rbox/square_random_1000_2d.txt") else {
        return;
    };
    let points = read_text_points(&path);
    assert_eq!(points.len(), 1000);
    let env = TestEnv::new();
    let p = path.to_str().expect("utf-8 path");
    let mut delaunay = None;
    for m in METHODS {
        let v = env
            .run(&["triangulate", p, "-q", "--method", m, "--validate"])
            .json();
        assert_eq!(v["method"], m);
        let tris: BTreeSet<[u32; 3]> = check_output(&v, &points).into_iter().collect();
        assert_eq!(tris.len(), 1986, "{m}: 2·1000 − 2 − 12");
        assert_eq!(indices(&v, "hull").len(), 12, "{m}");
        if m == "delaunay" {
            delaunay = Some(tris.clone());
        }
        if m == "lawson" {
            assert!(v["stats"]["flips"].as_u64().is_some(), "{v}");
            // Random points are in general position: the Delaunay triangulation is unique.
            assert_eq!(Some(&tris), delaunay.as_ref());
        }
        // Written as OFF, the mesh passes the exact validation of `stats`.
        let out = format!("{m}.off");
        let run = env.run(&["triangulate", p, "-q", "--method", m, "-o", &out]);
        assert_eq!(run.code, 0, "{run:?}");
        let s = env.run(&["stats", &out, "-q"]).json();
        assert_eq!(s["triangles"], 1986, "{m}");
        if m == "delaunay" || m == "lawson" {
            assert_eq!(s["delaunay"], true, "{m}");
        }
    }
    // Lawson from every start reaches the same (unique) Delaunay triangulation.
    for from in ["scan", "split", "incremental", "greedy"] {
        let v = env
            .run(&["triangulate", p, "-q", "-m", "lawson", "--from", from])
            .json();
        assert_eq!(v["from"], from);
        let tris: BTreeSet<[u32; 3]> = check_output(&v, &points).into_iter().collect();
        assert_eq!(Some(&tris), delaunay.as_ref(), "lawson from {from}");
    }
}

#[test]
fn ukraine_fixture_reports_duplicates() {
    let Some(path) = shared_data("delaunator/fixtures/ukraine.json") else {
        return;
    };
    let text = std::fs::read_to_string(&path).expect("readable fixture");
    let raw: Vec<[f64; 2]> = serde_json::from_str(&text).expect("array of pairs");
    let env = TestEnv::new();
    let p = path.to_str().expect("utf-8 path");
    let run = env.run(&["triangulate", p, "--validate"]);
    let v = run.json();
    assert!(run.stderr.contains("7 duplicate points"), "{run:?}");
    check_output(&v, &raw);
    assert_eq!(index_rows(&v, "triangles").len(), 1711);
    assert_eq!(indices(&v, "hull").len(), 21);
    let dups = index_rows(&v, "duplicates");
    assert_eq!(dups.len(), 874 - 867);
    for d in &dups {
        assert_eq!(raw[d[0] as usize], raw[d[1] as usize]);
        assert!(d[1] < d[0], "kept is the smallest index");
    }
}

#[test]
fn collinear_and_tiny_inputs() {
    let env = TestEnv::new();
    env.write("line.txt", "3 3\n1 1\n2 2\n0 0\n2 2\n");
    for m in METHODS {
        let run = env.run(&["triangulate", "line.txt", "-m", m, "--validate"]);
        let v = run.json();
        assert_eq!(v["triangles"], serde_json::json!([]), "{m}");
        assert_eq!(
            indices(&v, "hull"),
            [3, 1, 2, 0],
            "{m}: along the line from the lowest"
        );
        assert_eq!(v["duplicates"], serde_json::json!([[4, 2]]));
        assert!(run.stderr.contains("on one line: no triangles"), "{run:?}");
        assert_eq!(v["stats"]["min_angle_deg"], Value::Null);
    }
    env.write("one.txt", "5 5\n5 5\n");
    let v = env.run(&["triangulate", "one.txt", "-q"]).json();
    assert_eq!(indices(&v, "hull"), [0]);
    // Extreme scales: the same combinatorics as the unit square with its centre.
    for s in ["1e-300", "1e300"] {
        let scale: f64 = s.parse().expect("number");
        let pts: Vec<[f64; 2]> = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.5, 0.5]]
            .iter()
            .map(|p| [p[0] * scale, p[1] * scale])
            .collect();
        let text: String = pts
            .iter()
            .map(|p| format!("{:e} {:e}\n", p[0], p[1]))
            .collect();
        env.write("s.txt", &text);
        for m in METHODS {
            let v = env
                .run(&["triangulate", "s.txt", "-q", "-m", m, "--validate"])
                .json();
            assert_eq!(check_output(&v, &pts).len(), 4, "{m} at {s}");
        }
    }
}

#[test]
fn grid_with_cocircular_points_validates() {
    let env = TestEnv::new();
    let mut text = String::new();
    let mut pts = Vec::new();
    for i in 0..12 {
        for j in 0..12 {
            text += &format!("{i} {j}\n");
            pts.push([f64::from(i), f64::from(j)]);
        }
    }
    env.write("grid.txt", &text);
    for m in METHODS {
        let v = env
            .run(&["triangulate", "grid.txt", "-q", "-m", m, "--validate"])
            .json();
        // 144 points, 44 on the boundary: 2·144 − 2 − 44.
        assert_eq!(check_output(&v, &pts).len(), 242, "{m}");
    }
}

#[test]
fn every_output_format_reads_back() {
    let env = TestEnv::new();
    let pts = [
        [0.0, 0.0],
        [4.0, 0.0],
        [4.0, 3.0],
        [0.0, 3.0],
        [1.0, 1.0],
        [3.0, 2.0],
        [1.0, 1.0],
    ];
    let text: String = pts.iter().map(|p| format!("{} {}\n", p[0], p[1])).collect();
    env.write("p.txt", &text);
    let v = env.run(&["triangulate", "p.txt", "-q"]).json();
    let tris = index_rows(&v, "triangles");
    assert_eq!(tris.len(), 2 * 6 - 2 - 4);

    // GeoJSON: one polygon per triangle with its indices, then the points.
    env.run(&["triangulate", "p.txt", "-q", "-o", "t.geojson"]);
    let g: Value = serde_json::from_str(&env.read("t.geojson")).expect("geojson parses");
    let features = g["features"].as_array().expect("features");
    assert_eq!(features.len(), tris.len() + 1);
    for (k, f) in features[..tris.len()].iter().enumerate() {
        assert_eq!(f["properties"]["triangle"], k);
        let t = &tris[k];
        assert_eq!(f["properties"]["vertices"], serde_json::json!(t));
        let ring = f["geometry"]["coordinates"][0].as_array().expect("ring");
        assert_eq!(ring.len(), 4);
        assert_eq!(ring[0], ring[3]);
        assert_eq!(ring[1], serde_json::json!(pts[t[1] as usize]));
    }
    assert_eq!(features[tris.len()]["geometry"]["type"], "MultiPoint");
    assert_eq!(features[tris.len()]["properties"]["type"], "triangulation");
    // The geojson also reads back as tessera input: its hull is the rectangle.
    let h = env.run(&["hull", "t.geojson", "-q"]).json();
    assert_eq!(h["vertices"].as_array().map(Vec::len), Some(4));

    // SVG: triangles, hull, points and a caption with method, n, t and the min angle.
    env.run(&["triangulate", "p.txt", "-q", "-o", "t.svg"]);
    let svg = env.read("t.svg");
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert!(svg.contains("class=\"triangles\"") && svg.contains("class=\"hull\""));
    assert!(svg.contains("delaunay: n = 7, t = 6, min angle"), "{svg}");
    env.run(&[
        "triangulate",
        "p.txt",
        "-q",
        "-o",
        "c.svg",
        "--color-by-angle",
    ]);
    let svg = env.read("c.svg");
    assert!(svg.contains("angle-ramp") && svg.contains("smallest angle of the triangle"));
    assert_eq!(svg.matches("<path d=").count(), tris.len());

    // Meshes: the distinct points as vertices (their input indices recorded), the triangles
    // as faces; `stats` validates them exactly.
    for ext in ["off", "obj", "ply"] {
        let name = format!("t.{ext}");
        env.run(&["triangulate", "p.txt", "-q", "-o", &name]);
        let s = env.run(&["stats", &name, "-q"]).json();
        assert_eq!(s["triangles"], 6, "{ext}");
        assert_eq!(
            s["points"], 6,
            "{ext}: the dropped duplicate is not a vertex"
        );
        assert_eq!(s["delaunay"], true, "{ext}");
        let h = env.run(&["hull", &name, "-q"]).json();
        assert_eq!(h["points"], 6, "{ext}");
    }
    let off = env.read("t.off");
    assert!(off.contains("# input indices of the vertices: 0 1 2 3 4 5\n6 6 0\n"));
    // Standard output with --format.
    let run = env.run(&["triangulate", "p.txt", "-q", "--format", "off"]);
    assert_eq!(run.code, 0);
    assert_eq!(run.stdout, off);
}

#[test]
fn lift_keeps_z() {
    let env = TestEnv::new();
    env.write("z.txt", "0 0 1\n2 0 2\n2 2 3\n0 2 4\n1 1 9\n");
    let run = env.run(&["triangulate", "z.txt", "--lift", "-o", "z.off"]);
    assert_eq!(run.code, 0, "{run:?}");
    let off = env.read("z.off");
    let rows: Vec<&str> = off.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(rows[1], "5 4 0");
    assert_eq!(
        &rows[2..7],
        [
            "0.0 0.0 1.0",
            "2.0 0.0 2.0",
            "2.0 2.0 3.0",
            "0.0 2.0 4.0",
            "1.0 1.0 9.0"
        ]
    );
    // Without --lift the mesh is flat, with a note saying how to keep z.
    let run = env.run(&["triangulate", "z.txt", "-o", "flat.obj"]);
    assert!(run.stderr.contains("add --lift"), "{run:?}");
    assert!(env.read("flat.obj").contains("v 1.0 1.0 0.0\n"));
    env.run(&["triangulate", "z.txt", "--lift", "-o", "z.ply"]);
    assert!(env.read("z.ply").contains("\n1.0 1.0 9.0 4\n"));
}

#[test]
fn errors_have_exit_codes() {
    let env = TestEnv::new();
    env.write("p.txt", "0 0\n1 0\n0 1\n");
    env.run(&["triangulate", "p.txt", "--method", "bogus"])
        .fails(2, "invalid value 'bogus'");
    env.run(&["triangulate", "p.txt", "--lift", "-o", "x.off"])
        .fails(1, "p.txt: --lift needs x y z points");
    env.run(&["triangulate", "p.txt", "--lift"])
        .fails(2, "--lift is for mesh output");
    env.run(&["triangulate", "p.txt", "--color-by-angle"])
        .fails(2, "--color-by-angle is for svg");
    env.run(&["triangulate", "p.txt", "--from", "split"])
        .fails(2, "--from is the start of --method lawson");
    env.write("bad.txt", "0 0\n1 0\n1 zz\n");
    env.run(&["triangulate", "bad.txt"])
        .fails(1, "bad.txt:3: cannot parse \"zz\" as a number");
    env.write("nan.txt", "0 0\n1 0\nnan 1\n");
    env.run(&["triangulate", "nan.txt"])
        .fails(1, "nan.txt:3: point 2 at line 3 has a NaN coordinate");
    env.write("empty.txt", "# nothing\n");
    env.run(&["triangulate", "empty.txt"])
        .fails(1, "no points found");
    env.run(&["triangulate", "missing.txt"])
        .fails(1, "missing.txt");
    // Nothing is written on failure.
    assert!(!env.listing().contains(&"x.off".to_string()));
}

#[test]
fn greedy_refuses_big_inputs_clearly() {
    let env = TestEnv::new();
    let n = tessera::triangulate::greedy::MAX_POINTS + 1;
    let text: String = (0..n)
        .map(|i| format!("{} {}\n", i % 100, i / 100))
        .collect();
    env.write("big.txt", &text);
    env.run(&["triangulate", "big.txt", "-m", "greedy"]).fails(
        1,
        "the greedy triangulation supports at most 5000 distinct points",
    );
    env.run(&["triangulate", "big.txt", "-m", "lawson", "--from", "greedy"])
        .fails(1, "use --method delaunay");
    // Collinear input has no triangles to search for: any size works.
    let text: String = (0..n).map(|i| format!("{i} {}\n", 2 * i)).collect();
    env.write("line.txt", &text);
    let v = env
        .run(&["triangulate", "line.txt", "-q", "-m", "greedy"])
        .json();
    assert_eq!(v["triangles"], serde_json::json!([]));
    assert_eq!(v["hull"].as_array().map(Vec::len), Some(n));
}

#[test]
fn help_has_examples() {
    let env = TestEnv::new();
    let run = env.run(&["triangulate", "--help"]);
    assert_eq!(run.code, 0);
    assert!(run.stdout.contains("Examples:") && run.stdout.contains("--color-by-angle"));
    assert!(run.stdout.contains("delaunay") && run.stdout.contains("lawson"));
}

/// Small random sets on a 4×4 integer grid: duplicates, collinear and cocircular points almost
/// everywhere. Every method must give a validated triangulation through the binary.
#[test]
fn random_degenerate_small_sets_validate() {
    let env = TestEnv::new();
    let mut seed = 0x5eed_u64;
    let mut next = move |m: u64| {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 33) % m
    };
    for case in 0..60 {
        let n = 1 + next(12) as usize;
        let pts: Vec<[f64; 2]> = (0..n).map(|_| [next(4) as f64, next(4) as f64]).collect();
        let text: String = pts.iter().map(|p| format!("{} {}\n", p[0], p[1])).collect();
        env.write("r.txt", &text);
        for m in METHODS {
            let run = env.run(&["triangulate", "r.txt", "-q", "-m", m, "--validate"]);
            let v = run.json();
            check_output(&v, &pts);
            let dups = index_rows(&v, "duplicates");
            for d in &dups {
                assert_eq!(pts[d[0] as usize], pts[d[1] as usize], "case {case}");
            }
            assert_eq!(
                v["stats"]["vertices"].as_u64(),
                Some((n - dups.len()) as u64)
            );
        }
    }
}

#[test]
fn standard_input_and_output() {
    let env = TestEnv::new();
    let run = env.run_stdin(
        &["triangulate", "--format", "svg", "-q"],
        Some(b"0 0\n1 0\n0 1\n1 1\n"),
    );
    assert_eq!(run.code, 0, "{run:?}");
    assert!(run.stdout.starts_with("<svg") && run.stdout.contains("t = 2"));
    let run = env.run_stdin(&["triangulate", "-q"], Some(b"0 0\n1 0\n0 1\n1 1\n"));
    assert_eq!(run.json()["triangles"].as_array().map(Vec::len), Some(2));
}

#[test]
fn threads_give_the_same_triangulation() {
    // Big enough (> 2^16 points) for the parallel build to split the set.
    let env = TestEnv::new();
    let mut text = String::new();
    let (mut x, mut points) = (12345u64, Vec::new());
    for _ in 0..70_000 {
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64
        };
        let p = [next(), next()];
        text.push_str(&format!("{} {}\n", p[0], p[1]));
        points.push(p);
    }
    let input = env.write("big.txt", text);
    let p = input.to_str().expect("utf-8 path");
    let mut seen = Vec::new();
    for threads in [None, Some("1"), Some("2"), Some("3")] {
        let mut args = vec!["triangulate", p, "-q"];
        if let Some(t) = threads {
            args.extend(["--threads", t]);
        }
        let v = env.run(&args).json();
        let tris: BTreeSet<[u32; 3]> = check_output(&v, &points)
            .into_iter()
            .map(|t| canonical(&t))
            .collect();
        seen.push((tris, indices(&v, "hull")));
    }
    assert!(
        seen.windows(2).all(|w| w[0] == w[1]),
        "same for every thread count"
    );
    env.run(&["triangulate", p, "--threads", "0"])
        .fails(2, "--threads");
}
