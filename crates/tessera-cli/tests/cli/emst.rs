//! `tessera emst`: the tree in json matches the library's, the pictures and GeoJSON are
//! written, and the error cases give one line.

use crate::harness::{shared_data, TestEnv};

#[test]
fn json_tree_matches_the_library() {
    let env = TestEnv::new();
    let text = "0 0\n2 0\n2 2\n0 2\n1 1\n2 0\n";
    let input = env.write("sq.txt", text);
    let run = env.run(&["emst", input.to_str().expect("utf-8 path")]);
    let v = run.json();
    assert_eq!(v["type"], "emst");
    assert_eq!(v["points"], 6);
    let edges: Vec<[u32; 2]> = serde_json::from_value(v["edges"].clone()).expect("edge pairs");
    let pts = [
        [0.0, 0.0],
        [2.0, 0.0],
        [2.0, 2.0],
        [0.0, 2.0],
        [1.0, 1.0],
        [2.0, 0.0],
    ];
    assert_eq!(edges, tessera::emst(&pts).expect("valid points"));
    let length = v["length"].as_f64().expect("a number");
    assert!((length - 4.0 * 2f64.sqrt()).abs() < 1e-12, "{length}");
    assert!(run.stderr.contains("1 duplicate point"), "{run:?}");
}

#[test]
fn pictures_and_geojson() {
    let Some(path) = shared_data("delaunator/fixtures/ukraine.json") else {
        return;
    };
    let env = TestEnv::new();
    let p = path.to_str().expect("utf-8 path");
    env.run(&["emst", p, "-q", "-o", "tree.svg"]);
    let svg = env.read("tree.svg");
    assert!(
        svg.starts_with("<svg") || svg.starts_with("<?xml"),
        "an svg"
    );
    assert!(svg.contains("class=\"edges\"") && svg.contains("minimum spanning tree"));
    env.run(&["emst", p, "-q", "-o", "tree.geojson"]);
    let g: serde_json::Value = serde_json::from_str(&env.read("tree.geojson")).expect("geojson");
    let lines = g["features"][0]["geometry"]["coordinates"]
        .as_array()
        .expect("lines")
        .len();
    assert_eq!(lines, 873, "874 points, n − 1 edges (duplicates joined)");
}

#[test]
fn errors_are_one_line() {
    let env = TestEnv::new();
    let input = env.write("p.txt", "0 0\n1 1\n");
    let p = input.to_str().expect("utf-8 path");
    env.run(&["emst", p, "-o", "tree.off"]).fails(2, "no faces");
    let empty = env.write("e.txt", "");
    env.run(&["emst", empty.to_str().expect("utf-8 path")])
        .fails(1, "");
    let nan = env.write("n.txt", "0 0\nnan 1\n");
    env.run(&["emst", nan.to_str().expect("utf-8 path")])
        .fails(1, "n.txt:2");
    assert!(
        env.listing().iter().all(|f| !f.starts_with("tree")),
        "nothing written"
    );
}
