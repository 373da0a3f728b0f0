//! `tessera polygon`: GeoJSON polygons with holes and earcut's ring arrays, every output
//! format, and the error lines.

use crate::harness::{shared_data, TestEnv};
use serde_json::Value;

fn triangles(v: &Value) -> Vec<[u32; 3]> {
    serde_json::from_value(v["triangles"].clone()).expect("index triples")
}

#[test]
fn geojson_polygon_with_a_hole_and_a_multipolygon() {
    let env = TestEnv::new();
    let doc = r#"{"type": "FeatureCollection", "features": [
      {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [
        [[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]],
        [[1, 1], [1, 3], [3, 3], [3, 1], [1, 1]]]}},
      {"type": "Feature", "properties": {}, "geometry": {"type": "MultiPolygon", "coordinates": [
        [[[10, 0], [12, 0], [11, 2], [10, 0]]],
        [[[20, 0], [22, 0], [22, 2], [20, 2]]]]}}]}"#;
    let input = env.write("shapes.geojson", doc);
    let p = input.to_str().expect("utf-8 path");
    let v = env.run(&["polygon", p]).json();
    assert_eq!(v["type"], "polygon");
    assert_eq!(v["polygons"], 3);
    let t = triangles(&v);
    // 8 + 2 − 2 for the square with a hole, 1 triangle, 2 for the last square.
    assert_eq!(t.len(), 8 + 1 + 2);
    // Indices are the file's positions in reading order (closing repeats included).
    assert!(t.iter().flatten().all(|&i| i < 22), "{t:?}");
    assert!(t.contains(&[10, 11, 12]) || t.contains(&[11, 12, 10]) || t.contains(&[12, 10, 11]));
    for (name, marker) in [
        ("t.svg", "<svg"),
        ("t.geojson", "FeatureCollection"),
        ("t.off", "OFF"),
    ] {
        env.run(&["polygon", p, "-q", "-o", name]);
        assert!(env.read(name).contains(marker), "{name}");
    }
}

#[test]
fn earcut_fixture_by_ring_array() {
    let Some(path) = shared_data("earcut/fixtures/dude.json") else {
        return;
    };
    let env = TestEnv::new();
    let v = env
        .run(&["polygon", path.to_str().expect("utf-8 path")])
        .json();
    assert_eq!(v["polygons"], 1);
    // 104 vertices and 2 holes: 104 + 4 − 2, as earcut's expected count.
    assert_eq!(triangles(&v).len(), 106);
}

#[test]
fn errors_name_the_problem() {
    let env = TestEnv::new();
    let bow = env.write(
        "bow.geojson",
        r#"{"type": "Polygon", "coordinates": [[[0, 0], [1, 1], [1, 0], [0, 1], [0, 0]]]}"#,
    );
    env.run(&["polygon", bow.to_str().expect("utf-8 path")])
        .fails(1, "polygon 0: invalid argument: polygon not simple");
    let pts = env.write("p.txt", "0 0\n1 0\n0 1\n");
    env.run(&["polygon", pts.to_str().expect("utf-8 path")])
        .fails(1, "no polygon in the input");
}
