//! `tessera medial-axis`: polygons from GeoJSON and earcut ring arrays, a closed polyline from
//! a point file, the pruning flags, every output format, and the error lines.

use crate::harness::{shared_data, TestEnv};
use serde_json::Value;

fn polylines(v: &Value) -> Vec<Vec<[f64; 2]>> {
    serde_json::from_value(v["polylines"].clone()).expect("polylines of [x, y]")
}

fn radii(v: &Value) -> Vec<Vec<f64>> {
    serde_json::from_value(v["radii"].clone()).expect("radii lists")
}

/// The outline of the 6 × 2 rectangle sampled every 0.1, one bottom sample (x = 3) pushed
/// inwards by 0.04: a dense digitised outline with one noisy point.
fn noisy_outline() -> String {
    let mut text = String::from("# x y\n");
    let corners = [[0.0, 0.0], [6.0, 0.0], [6.0, 2.0], [0.0, 2.0]];
    for k in 0..4 {
        let (a, b): ([f64; 2], [f64; 2]) = (corners[k], corners[(k + 1) % 4]);
        let n = ((b[0] - a[0]).abs() + (b[1] - a[1]).abs()) as usize * 10;
        for j in 0..n {
            let t = j as f64 / n as f64;
            let (x, mut y) = (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]));
            if k == 0 && j == 30 {
                y = 0.04;
            }
            text.push_str(&format!("{x} {y}\n"));
        }
    }
    text
}

#[test]
fn rectangle_polyline_and_formats() {
    let env = TestEnv::new();
    let input = env.write("rect.txt", "0 0\n6 0\n6 2\n0 2\n");
    let p = input.to_str().expect("utf-8 path");
    let v = env.run(&["medial-axis", p, "--spacing", "0.1"]).json();
    assert_eq!(v["type"], "medial-axis");
    assert_eq!(v["polygons"], 1);
    assert_eq!(v["spacing"], 0.1);
    assert_eq!(v["samples"], 160);
    let lines = polylines(&v);
    let r = radii(&v);
    // The middle segment from (1, 1) to (5, 1) and four corner branches.
    assert_eq!(lines.len(), 5);
    assert_eq!(r.len(), 5);
    for (l, rs) in lines.iter().zip(&r) {
        assert_eq!(l.len(), rs.len());
        for (q, &rad) in l.iter().zip(rs) {
            // Every vertex of the rectangle's axis is at distance rad from the nearest side
            // (exactly: y or x distance), up to the sampling.
            let side = q[1].min(2.0 - q[1]).min(q[0]).min(6.0 - q[0]);
            assert!((side - rad).abs() <= 0.1, "{q:?} {rad} {side}");
        }
    }
    let all: Vec<[f64; 2]> = lines.iter().flatten().copied().collect();
    assert!(
        all.contains(&[1.0, 1.0]) && all.contains(&[5.0, 1.0]),
        "{all:?}"
    );
    let length = v["length"].as_f64().expect("length");
    // 4 + 4 √2 less the corner ends the sampling cannot reach (s/√2 each).
    assert!((length - (4.0 + 4.0 * 2f64.sqrt())).abs() < 0.4, "{length}");
    env.run(&["medial-axis", p, "--spacing", "0.1", "-q", "-o", "a.svg"]);
    let svg = env.read("a.svg");
    assert!(
        svg.starts_with("<svg")
            && svg.contains("class=\"axis\"")
            && svg.contains("class=\"shape\"")
    );
    assert!(
        svg.contains("largest inscribed circle, radius 1.00"),
        "{svg}"
    );
    env.run(&[
        "medial-axis",
        p,
        "--spacing",
        "0.1",
        "-q",
        "-o",
        "a.geojson",
    ]);
    let g: Value = serde_json::from_str(&env.read("a.geojson")).expect("geojson");
    assert_eq!(g["type"], "FeatureCollection");
    assert_eq!(g["features"][0]["geometry"]["type"], "MultiLineString");
    assert_eq!(g["features"][0]["properties"]["radii"], v["radii"]);
    assert_eq!(g["features"][1]["geometry"]["type"], "MultiPoint");
    // stdout in another format.
    let out = env.run(&["medial-axis", p, "--format", "geojson"]);
    assert!(out.stdout.contains("MultiLineString"));
}

#[test]
fn pruning_removes_the_branch_of_a_noisy_vertex() {
    let env = TestEnv::new();
    let input = env.write("noisy.txt", noisy_outline());
    let p = input.to_str().expect("utf-8 path");
    // The lowest point of the axis near x = 3: the spur reaches down towards (3, 0.04).
    let lowest_mid = |v: &Value| {
        polylines(v)
            .iter()
            .flatten()
            .filter(|q| (q[0] - 3.0).abs() < 0.5)
            .map(|q| q[1])
            .fold(f64::INFINITY, f64::min)
    };
    let raw = env.run(&["medial-axis", p, "--vertices"]).json();
    assert!(lowest_mid(&raw) < 0.3, "no spur: {}", lowest_mid(&raw));
    assert!(polylines(&raw).len() > 5);
    for flags in [
        &["--lambda", "0.5"][..],
        &["--angle", "60"][..],
        &["--min-branch", "1"][..],
    ] {
        let mut args = vec!["medial-axis", p, "--vertices"];
        args.extend_from_slice(flags);
        let v = env.run(&args).json();
        assert!(lowest_mid(&v) > 0.9, "{flags:?}: {}", lowest_mid(&v));
        assert_eq!(polylines(&v).len(), 5, "{flags:?}");
    }
    // The picture says what was pruned.
    env.run(&[
        "medial-axis",
        p,
        "--vertices",
        "--lambda",
        "0.5",
        "-o",
        "n.svg",
    ]);
    assert!(env.read("n.svg").contains("pruned: lambda 0.5"));
}

#[test]
fn geojson_polygon_with_a_hole_gives_a_loop() {
    let env = TestEnv::new();
    let doc = r#"{"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [
        [[0, 0], [10, 0], [10, 10], [0, 10], [0, 0]],
        [[3, 3], [3, 7], [7, 7], [7, 3], [3, 3]]]}}"#;
    let input = env.write("ring.geojson", doc);
    let p = input.to_str().expect("utf-8 path");
    let v = env
        .run(&["medial-axis", p, "--spacing", "0.25", "--lambda", "1"])
        .json();
    let lines = polylines(&v);
    // Euler: a connected graph with as many edges as vertices has one cycle.
    assert_eq!(v["edges"], v["vertices"]);
    assert!(lines.iter().flatten().all(|q| {
        let d = (q[0] - 5.0).abs().max((q[1] - 5.0).abs());
        (2.0 - 1e-9..5.0).contains(&d)
    }));
}

#[test]
fn earcut_fixture_with_default_spacing() {
    let Some(path) = shared_data("earcut/fixtures/dude.json") else {
        return;
    };
    let env = TestEnv::new();
    let p = path.to_str().expect("utf-8 path");
    let v = env.run(&["medial-axis", p]).json();
    assert_eq!(v["polygons"], 1);
    // Default spacing: the bounding box diagonal / 200.
    let s = v["spacing"].as_f64().expect("spacing");
    assert!(s > 1.0 && s < 3.0, "{s}");
    // Two holes: the unpruned axis has two independent cycles (E − V + 1 for one component).
    let (e, n) = (
        v["edges"].as_u64().expect("e"),
        v["vertices"].as_u64().expect("v"),
    );
    assert_eq!(e + 1 - n, 2);
    let pruned = env.run(&["medial-axis", p, "--lambda", "8"]).json();
    assert!(polylines(&pruned).len() < polylines(&v).len());
    env.run(&["medial-axis", p, "-q", "-o", "dude.svg"]);
    assert!(env.read("dude.svg").contains("class=\"samples\""));
}

#[test]
fn vertices_as_samples() {
    let env = TestEnv::new();
    // A 64-gon inscribed in the unit circle: the axis collapses to near the centre.
    let mut text = String::new();
    for i in 0..64 {
        let t = i as f64 * std::f64::consts::TAU / 64.0;
        text.push_str(&format!("{} {}\n", t.cos(), t.sin()));
    }
    let input = env.write("circle.txt", text);
    let v = env
        .run(&[
            "medial-axis",
            input.to_str().expect("utf-8 path"),
            "--vertices",
        ])
        .json();
    assert_eq!(v["samples"], 64);
    assert_eq!(v["spacing"], Value::Null);
    let lines = polylines(&v);
    assert!(!lines.is_empty());
    assert!(
        lines.iter().flatten().all(|q| q[0].hypot(q[1]) < 1e-9),
        "{lines:?}"
    );
    assert!(radii(&v).iter().flatten().all(|r| (r - 1.0).abs() < 1e-9));
}

#[test]
fn errors_name_the_problem() {
    let env = TestEnv::new();
    let ok = env.write("ok.txt", "0 0\n1 0\n0 1\n");
    let p = ok.to_str().expect("utf-8 path");
    env.run(&["medial-axis", p, "--spacing", "0"])
        .fails(2, "--spacing 0 must be a positive number");
    env.run(&["medial-axis", p, "--spacing=-1"])
        .fails(2, "--spacing -1 must be a positive number");
    env.run(&["medial-axis", p, "--spacing", "nan"])
        .fails(2, "--spacing NaN must be a positive number");
    env.run(&["medial-axis", p, "--lambda=-2"])
        .fails(2, "--lambda -2 must be 0 or more");
    env.run(&["medial-axis", p, "--min-branch", "inf"])
        .fails(2, "--min-branch inf must be 0 or more");
    env.run(&["medial-axis", p, "--angle", "200"])
        .fails(2, "--angle 200 must be between 0 and 180");
    env.run(&["medial-axis", p, "--spacing", "1", "--vertices"])
        .fails(2, "cannot be used with");
    env.run(&["medial-axis", p, "-o", "m.off"])
        .fails(2, "medial axes have no faces");
    env.run(&["medial-axis", p, "--spacing", "1e-12"])
        .fails(1, "boundary samples, more than");
    let bow = env.write("bow.txt", "0 0\n1 1\n1 0\n0 1\n");
    env.run(&["medial-axis", bow.to_str().expect("utf-8 path")])
        .fails(1, "the closed polyline: polygon not simple");
    let two = env.write("two.txt", "0 0\n1 1\n");
    env.run(&["medial-axis", two.to_str().expect("utf-8 path")])
        .fails(1, "too few distinct points");
    let nan = env.write("nan.txt", "0 0\n1 0\nnan 1\n");
    env.run(&["medial-axis", nan.to_str().expect("utf-8 path")])
        .fails(1, "nan.txt:3");
    let holes = env.write(
        "out.geojson",
        r#"{"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [0, 1]], [[5, 5], [6, 5], [5, 6]]]}"#,
    );
    env.run(&["medial-axis", holes.to_str().expect("utf-8 path")])
        .fails(1, "polygon 0: hole ring 1 lies outside the outer ring");
    // Nothing half-written.
    assert!(!env.listing().iter().any(|f| f.starts_with("m.")));
}
