//! Every input format gives the same hull; every output format parses back.

use crate::harness::{binary_ply, shared_data, vertices, TestEnv};
use serde_json::Value;

/// A square with an interior point and a point inside the bottom edge.
const SQUARE: [[f64; 3]; 6] = [
    [0.0, 0.0, 1.0],
    [4.0, 0.0, 2.0],
    [4.0, 4.0, 3.0],
    [0.0, 4.0, 4.0],
    [1.0, 1.0, 5.0],
    [2.0, 0.0, 6.0],
];
const SQUARE_HULL: [u64; 4] = [0, 1, 2, 3];

fn xy_lines(sep: &str) -> String {
    SQUARE
        .iter()
        .map(|p| format!("{}{sep}{}\n", p[0], p[1]))
        .collect()
}

#[test]
fn text_variants() {
    let env = TestEnv::new();
    env.write("a.txt", format!("# square\n{}", xy_lines(" ")));
    env.write("b.csv", format!("x,y\n{}", xy_lines(",")));
    env.write("c.tsv", format!("x\ty\n{}", xy_lines("\t")));
    env.write("d.txt", xy_lines(";"));
    let xyz: String = SQUARE
        .iter()
        .map(|p| format!("{} {} {}\n", p[0], p[1], p[2]))
        .collect();
    env.write("e.xyz", &xyz);
    for f in ["a.txt", "b.csv", "c.tsv", "d.txt", "e.xyz"] {
        let r = env.run(&["hull", f]);
        let v = r.json();
        assert_eq!(vertices(&v), SQUARE_HULL, "{f}");
        assert_eq!(v["type"], "hull");
        assert_eq!(v["dimension"], 2);
        assert_eq!(v["duplicates"], serde_json::json!([]));
    }
    let r = env.run(&["hull", "e.xyz"]);
    assert!(r.stderr.contains("the 2D hull uses x y"), "{r:?}");
    let r = env.run(&["hull", "a.txt", "--keep-collinear"]);
    assert_eq!(vertices(&r.json()), [0, 5, 1, 2, 3]);
}

#[test]
fn geojson_and_json_arrays() {
    let env = TestEnv::new();
    let pts: Vec<[f64; 2]> = SQUARE.iter().map(|p| [p[0], p[1]]).collect();
    let fc = serde_json::json!({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "MultiPoint", "coordinates": pts}},
        {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon",
            "coordinates": [[[1, 1], [2, 1], [2, 2], [1, 1]]]}}
    ]});
    env.write("a.geojson", fc.to_string());
    env.write("b.json", serde_json::to_string(&pts).unwrap());
    let v = env.run(&["hull", "a.geojson"]).json();
    assert_eq!(vertices(&v), SQUARE_HULL);
    // The polygon's closing vertex [1, 1] repeats point 4 (and point 6).
    assert_eq!(v["duplicates"], serde_json::json!([[6, 4], [9, 4]]));
    let v = env.run(&["hull", "b.json"]).json();
    assert_eq!(vertices(&v), SQUARE_HULL);
}

#[test]
fn ply_obj_off() {
    let env = TestEnv::new();
    let f32s: Vec<[f32; 3]> = SQUARE.iter().map(|p| p.map(|c| c as f32)).collect();
    env.write("le.ply", binary_ply(&f32s, &[[0, 1, 2]], false));
    env.write("be.ply", binary_ply(&f32s, &[[0, 1, 2]], true));
    let mut ascii = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty double x\nproperty double y\nproperty double z\nproperty float nx\nproperty float ny\nproperty float nz\nend_header\n",
        SQUARE.len()
    );
    let mut obj = String::from("# square\n");
    let mut off = format!("OFF\n{} 1 0\n", SQUARE.len());
    for p in SQUARE {
        ascii += &format!("{} {} {} 0 0 1\n", p[0], p[1], p[2]);
        obj += &format!("v {} {} {}\nvn 0 0 1\n", p[0], p[1], p[2]);
        off += &format!("{} {} {}\n", p[0], p[1], p[2]);
    }
    obj += "f 1//1 2//2 -4//3\n";
    off += "3 0 1 2\n";
    env.write("a.ply", ascii);
    env.write("a.obj", obj);
    env.write("a.off", off);
    for f in ["le.ply", "be.ply", "a.ply", "a.obj", "a.off"] {
        let r = env.run(&["hull", f]);
        assert_eq!(vertices(&r.json()), SQUARE_HULL, "{f}");
    }
}

#[test]
fn stdin_sniffing_and_input_format() {
    let env = TestEnv::new();
    let text = xy_lines(" ");
    let r = env.run_stdin(&["hull"], Some(text.as_bytes()));
    assert_eq!(vertices(&r.json()), SQUARE_HULL);
    let r = env.run_stdin(&["hull", "-"], Some(b"[[0,0],[1,0],[0,1],[0.2,0.2]]"));
    assert_eq!(vertices(&r.json()), [0, 1, 2]);
    let f32s: Vec<[f32; 3]> = SQUARE.iter().map(|p| p.map(|c| c as f32)).collect();
    let r = env.run_stdin(
        &["hull", "--input-format", "ply"],
        Some(&binary_ply(&f32s, &[], false)),
    );
    assert_eq!(vertices(&r.json()), SQUARE_HULL);
    env.write("points.dat", &text);
    let r = env.run(&["hull", "points.dat"]);
    assert_eq!(
        vertices(&r.json()),
        SQUARE_HULL,
        "unknown extension: recognised from content"
    );
}

#[test]
fn every_output_format_parses_back() {
    let env = TestEnv::new();
    env.write("sq.txt", xy_lines(" "));
    // json to a file
    let r = env.run(&["hull", "sq.txt", "-o", "h.json"]);
    assert_eq!(r.code, 0, "{r:?}");
    assert!(r.stdout.is_empty());
    let v: Value = serde_json::from_str(&env.read("h.json")).unwrap();
    assert_eq!(vertices(&v), SQUARE_HULL);
    // geojson: a closed CCW polygon ring plus the points
    assert_eq!(env.run(&["hull", "sq.txt", "-o", "h.geojson"]).code, 0);
    let g: Value = serde_json::from_str(&env.read("h.geojson")).unwrap();
    assert_eq!(g["type"], "FeatureCollection");
    let ring = &g["features"][0]["geometry"]["coordinates"][0];
    assert_eq!(
        ring,
        &serde_json::json!([[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0], [0.0, 0.0]])
    );
    assert_eq!(
        g["features"][0]["properties"]["vertices"],
        serde_json::json!(SQUARE_HULL)
    );
    let last = g["features"].as_array().unwrap().last().unwrap().clone();
    assert_eq!(last["geometry"]["type"], "MultiPoint");
    assert_eq!(
        last["geometry"]["coordinates"].as_array().unwrap().len(),
        SQUARE.len()
    );
    // and the geojson reads back as input
    let v = env.run(&["hull", "h.geojson"]).json();
    assert_eq!(vertices(&v).len(), 4);
    // svg
    assert_eq!(env.run(&["hull", "sq.txt", "-o", "h.svg"]).code, 0);
    let svg = env.read("h.svg");
    assert!(svg.starts_with("<svg"), "{svg}");
    assert!(svg.contains("class=\"hull\"") && svg.trim_end().ends_with("</svg>"));
    assert!(svg.contains("6 points, 4 hull vertices"));
    // meshes: the hull polygon at z = 0, reading back to the hull's corners
    for ext in ["off", "obj", "ply"] {
        let name = format!("h.{ext}");
        assert_eq!(env.run(&["hull", "sq.txt", "-o", &name]).code, 0, "{ext}");
        let v = env.run(&["hull", &name, "-q"]).json();
        assert_eq!(vertices(&v), [0, 1, 2, 3], "{ext}");
        assert_eq!(
            v["points"], 4,
            "{ext}: only the hull vertices are in the mesh"
        );
    }
    let ply = env.read("h.ply");
    assert!(ply.contains("property uint index") && ply.contains("element face 1"));
    // --format overrides the extension and works on stdout
    let r = env.run(&["hull", "sq.txt", "--format", "svg"]);
    assert!(r.stdout.starts_with("<svg"), "{r:?}");
    let r = env.run(&["hull", "sq.txt", "-o", "-", "--format", "off"]);
    assert!(r.stdout.starts_with("OFF"), "{r:?}");
    let r = env.run(&["hull", "sq.txt", "-o", "x.txt", "--format", "geojson"]);
    assert_eq!(r.code, 0);
    assert!(env
        .read("x.txt")
        .starts_with("{\"type\": \"FeatureCollection\""));
    // no temporary files left behind
    assert!(
        env.listing().iter().all(|f| !f.ends_with(".tmp")),
        "{:?}",
        env.listing()
    );
}

#[test]
fn qhull_rbox_square_matches_qhull() {
    let Some(path) = shared_data("qhull-rbox/square_random_1000_2d.txt") else {
        return;
    };
    let env = TestEnv::new();
    let r = env.run(&["hull", path.to_str().unwrap()]);
    let v = r.json();
    let mut got = vertices(&v);
    assert_eq!(got.len(), 12);
    // qhull's `qconvex Fx` answer (qhull_expected.json), CCW from another start.
    let qhull = [0u64, 125, 646, 483, 922, 123, 655, 773, 794, 820, 375, 508];
    let start = got.iter().position(|&i| i == 0).unwrap();
    got.rotate_left(start);
    assert_eq!(got, qhull);
    assert!(
        r.stderr.is_empty(),
        "the rbox header and count line are understood: {r:?}"
    );
}

#[test]
fn naturalearth_geojson() {
    let Some(path) = shared_data("naturalearth/ne_110m_lakes.geojson") else {
        return;
    };
    let env = TestEnv::new();
    let r = env.run(&["hull", path.to_str().unwrap()]);
    let v = r.json();
    let hull = vertices(&v);
    let n = v["points"].as_u64().unwrap();
    assert!(hull.len() >= 3 && hull.iter().all(|&i| i < n), "{v}");
    // The lake rings are closed: each closing vertex is reported as a duplicate.
    assert!(v["duplicates"].as_array().unwrap().len() >= 24);
    assert!(r.stderr.contains("duplicate points"), "{r:?}");
    let r = env.run(&["hull", path.to_str().unwrap(), "-o", "lakes.svg", "-q"]);
    assert_eq!(r.code, 0);
    assert!(r.stderr.is_empty());
    assert!(env.read("lakes.svg").contains("class=\"hull\""));
}
