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
        .fails(
            1,
            "bow.geojson: polygon 0: polygon not simple: ring 0 edge 0→1 crosses ring 0 edge \
             2→3 at about (0.5, 0.5) — fix the polygon where the edges cross, or (once the \
             constrained triangulation lands) use --fill even-odd|nonzero",
        );
    let pts = env.write("p.txt", "0 0\n1 0\n0 1\n");
    env.run(&["polygon", pts.to_str().expect("utf-8 path")])
        .fails(1, "no polygon in the input");
}

/// One refusal of each kind through the binary: the message names the polygon, rings,
/// vertex positions and points, and the hint fits the case.
#[test]
fn each_refusal_says_what_where_and_what_to_do() {
    let env = TestEnv::new();
    let sq = "[[0, 0], [4, 0], [4, 4], [0, 4]]";
    let cases = [
        (
            // The second polygon of the file is the bad one.
            format!("[{sq}], [[[0, 0], [2, 2], [2, 0], [0, 2]]]"),
            "polygon 1: polygon not simple: ring 0 edge 0→1 crosses ring 0 edge 2→3 at about (1, 1)",
            "fix the polygon where the edges cross",
        ),
        (
            format!("[{sq}, [[2, 0], [3, 1], [1, 1]]]"),
            "polygon 0: polygon not simple: ring 1 edge 2→0 ends on ring 0 edge 0→1, at (2, 0) inside it",
            "move that vertex off the edge, or split the edge there",
        ),
        (
            format!("[{sq}, [[1, 0], [3, 0], [2, 1]]]"),
            "polygon 0: polygon not simple: ring 0 edge 0→1 runs along ring 1 edge 0→1 from (1, 0) to (3, 0)",
            "remove one of the two runs along that piece",
        ),
        (
            "[[[0, 0], [2, -1], [2, 1], [0, 0], [-2, -1], [-2, 1]]]".to_string(),
            "polygon 0: polygon not simple: ring 0 crosses itself at (0, 0), which it passes through more than once (vertices 0 and 3)",
            "the passes through that point must only touch",
        ),
        (
            "[[[0, 0], [1, 1], [3, 3], [2, 2]]]".to_string(),
            "polygon 0: ring 0 has no area: it lies on one line (zero-width spikes aside)",
            "drop the polygon: it covers nothing",
        ),
        (
            "[[[0, 0], [1, 1], [0, 0]]]".to_string(),
            "polygon 0: the outer ring has 2 distinct vertices",
            "drop the polygon: it needs 3 distinct vertices",
        ),
        (
            format!("[{sq}, [[10, 10], [11, 10], [11, 11]]]"),
            "polygon 0: hole ring 1 lies outside the outer ring (its vertex 0 does)",
            "drop the hole, or make it a polygon of its own",
        ),
        (
            format!("[{sq}, [[0.5, 0.5], [3.5, 0.5], [3.5, 3.5], [0.5, 3.5]], [[1, 1], [2, 1], [2, 2]]]"),
            "polygon 0: hole ring 2 lies inside hole ring 1 (its vertex 0 does)",
            "drop the inner hole, or make it a polygon of its own",
        ),
    ];
    for (k, (rings, what, hint)) in cases.iter().enumerate() {
        // A GeoJSON MultiPolygon of each case's polygons (the first case has two).
        let doc = format!(r#"{{"type": "MultiPolygon", "coordinates": [{rings}]}}"#);
        let name = format!("case{k}.geojson");
        let path = env.write(&name, &doc);
        env.run(&["polygon", path.to_str().expect("utf-8 path")])
            .fails(1, &format!("{name}: {what} — {hint}"));
    }
}

/// earcut's water2 is refused for what it has, two edges running along each other at the
/// tile border x = −128, not as a ring without area.
#[test]
fn water2_names_its_overlap() {
    let Some(path) = shared_data("earcut/fixtures/water2.json") else {
        return;
    };
    let env = TestEnv::new();
    env.run(&["polygon", path.to_str().expect("utf-8 path")])
        .fails(
            1,
            "polygon 0: polygon not simple: ring 0 edge 1004→0 runs along ring 0 edge 0→3 \
             from (-128, -128) to (-128, 1998)",
        );
}

/// Every earcut fixture and Natural Earth polygon: triangulated, or refused with one line
/// whose message is one of the known kinds and whose hint is that kind's.
#[test]
fn every_fixture_is_triangulated_or_refused_with_a_fitting_hint() {
    let env = TestEnv::new();
    let kinds = [
        (" crosses ring ", "where the edges cross"),
        (" ends on ring ", "move that vertex off the edge"),
        (" runs along ring ", "remove one of the two runs"),
        (
            " crosses itself at ",
            "the passes through that point must only touch",
        ),
        (
            " cross at their common vertex ",
            "the passes through that point must only touch",
        ),
        (" has no area", "drop the polygon"),
        ("distinct vertices", "drop the polygon"),
        (" lies outside the outer ring", "drop the hole"),
        (" lies inside hole ring ", "drop the inner hole"),
    ];
    let mut paths = Vec::new();
    for dir in ["earcut/fixtures", "naturalearth/derived", "naturalearth"] {
        let Some(d) = shared_data(dir) else {
            return;
        };
        for e in std::fs::read_dir(d).expect("a readable folder").flatten() {
            let p = e.path();
            let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
            if (name.ends_with(".json") || name.ends_with(".geojson"))
                && name != "derived_stats.json"
            {
                paths.push(p);
            }
        }
    }
    paths.sort();
    let (mut ok, mut refused) = (0, 0);
    for p in &paths {
        let r = env.run(&[
            "polygon",
            p.to_str().expect("utf-8 path"),
            "-q",
            "-o",
            "t.json",
        ]);
        if r.code == 0 {
            ok += 1;
            continue;
        }
        refused += 1;
        assert_eq!(r.code, 1, "{r:?}");
        let line = r.stderr.trim_end();
        assert_eq!(line.lines().count(), 1, "{r:?}");
        let (_, hint) = kinds
            .iter()
            .find(|(what, _)| line.contains(what))
            .unwrap_or_else(|| panic!("{}: an unknown kind: {line}", p.display()));
        let after = line.split_once(" — ").map_or("", |(_, h)| h);
        assert!(after.contains(hint), "{line}");
    }
    assert!(
        ok >= 40 && refused >= 20,
        "{ok} triangulated, {refused} refused"
    );
}

/// The picture of a polygon names its boundary (outer rings and holes), not a convex hull.
#[test]
fn picture_draws_the_rings_not_a_hull() {
    let env = TestEnv::new();
    let doc = r#"{"type": "Polygon", "coordinates": [
        [[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]],
        [[1, 1], [1, 3], [3, 3], [3, 1], [1, 1]]]}"#;
    let p = env.write("sq.geojson", doc);
    let r = env.run(&[
        "polygon",
        p.to_str().expect("utf-8 path"),
        "-q",
        "-o",
        "sq.svg",
    ]);
    assert_eq!(r.code, 0, "{r:?}");
    let svg = env.read("sq.svg");
    assert!(svg.contains("8 triangles, 1 polygon, 1 hole"), "{svg}");
    assert!(svg.contains("polygon boundary"), "{svg}");
    assert!(
        !svg.contains("convex hull") && !svg.contains("hull vertices"),
        "{svg}"
    );
    let boundary = svg
        .lines()
        .find(|l| l.contains("class=\"boundary\""))
        .expect("the boundary path");
    assert_eq!(boundary.matches('Z').count(), 2, "{boundary}");
}
