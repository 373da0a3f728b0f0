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

/// See: the CDT engine (default since `--method cdt`) triangulates a bow tie; `--strict` and
/// ear clipping still refuse it, with a hint that fits each.
#[test]
fn errors_name_the_problem() {
    let env = TestEnv::new();
    let bow = env.write(
        "bow.geojson",
        r#"{"type": "Polygon", "coordinates": [[[0, 0], [1, 1], [1, 0], [0, 1], [0, 0]]]}"#,
    );
    let bow = bow.to_str().expect("utf-8 path");
    let crossing = "bow.geojson: polygon 0: polygon not simple: ring 0 edge 0→1 crosses ring 0 \
                    edge 2→3 at about (0.5, 0.5) — fix the polygon where the edges cross, or ";
    env.run(&["polygon", bow, "--strict"]).fails(
        1,
        &format!("{crossing}drop --strict to split them there at a Steiner point"),
    );
    env.run(&["polygon", bow, "--method", "earclip"]).fails(
        1,
        &format!("{crossing}use --method cdt to split them there at a Steiner point"),
    );
    let pts = env.write("p.txt", "0 0\n1 0\n0 1\n");
    env.run(&["polygon", pts.to_str().expect("utf-8 path")])
        .fails(1, "no polygon in the input");
}

/// One refusal of each kind through the binary: the message names the polygon, rings,
/// vertex positions and points, and the hint fits the case. (With `--strict`: the default CDT
/// engine triangulates most of these.)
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
        env.run(&["polygon", path.to_str().expect("utf-8 path"), "--strict"])
            .fails(1, &format!("{name}: {what} — {hint}"));
    }
}

/// earcut's water2 is refused (with `--strict`) for what it has, two edges running along each
/// other at the tile border x = −128, not as a ring without area.
#[test]
fn water2_names_its_overlap() {
    let Some(path) = shared_data("earcut/fixtures/water2.json") else {
        return;
    };
    let env = TestEnv::new();
    env.run(&["polygon", path.to_str().expect("utf-8 path"), "--strict"])
        .fails(
            1,
            "polygon 0: polygon not simple: ring 0 edge 1004→0 runs along ring 0 edge 0→3 \
             from (-128, -128) to (-128, 1998)",
        );
}

/// Every earcut fixture and Natural Earth polygon: with `--strict`, triangulated or refused
/// with one line whose message is one of the known kinds and whose hint is that kind's; by
/// the default CDT, triangulated unless a ring has fewer than 3 distinct vertices.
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
        let path = p.to_str().expect("utf-8 path");
        let r = env.run(&["polygon", path, "-q", "-o", "t.json"]);
        assert!(
            r.code == 0 || r.stderr.contains("distinct vertices"),
            "the CDT takes any rings: {r:?}"
        );
        let r = env.run(&["polygon", path, "-q", "-o", "t.json", "--strict"]);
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

/// The fill rules on a bow tie: even-odd and nonzero keep both lobes, split at the crossing
/// (2, 1), a Steiner point after the 4 input points; --strict refuses it naming both edges.
#[test]
fn fill_rules_strictness_and_methods() {
    let env = TestEnv::new();
    env.write("bow.json", "[[[0, 0], [4, 2], [4, 0], [0, 2]]]");
    for fill in ["even-odd", "nonzero"] {
        let r = env.run(&["polygon", "bow.json", "--fill", fill]);
        let v = r.json();
        assert_eq!(
            (v["method"].as_str(), v["fill"].as_str()),
            (Some("cdt"), Some(fill))
        );
        assert_eq!(triangles(&v).len(), 2, "{fill}: {v}");
        assert_eq!(v["steiner"], serde_json::json!([4]));
        assert_eq!(v["input_points"], 4);
        let pts: Vec<[f64; 2]> = serde_json::from_value(v["points"].clone()).expect("points");
        assert_eq!(
            pts,
            [[0.0, 0.0], [4.0, 2.0], [4.0, 0.0], [0.0, 2.0], [2.0, 1.0]]
        );
        assert!(triangles(&v).iter().all(|t| t.contains(&4)));
        assert!(
            r.stderr.contains(
                "bow.json: edges cross: 1 Steiner point where they are split (first: polygon 0, \
                 ring 0 edge 0→1 crosses ring 0 edge 2→3 at about (2, 1)); listed as \"steiner\" \
                 in the output; --strict refuses such rings"
            ),
            "{r:?}"
        );
    }
    env.run(&["polygon", "bow.json", "--fill", "even-odd", "--strict"])
        .fails(
            1,
            "bow.json: polygon 0: polygon not simple: ring 0 edge 0→1 crosses ring 0 edge 2→3 at \
             about (2, 1) — fix the polygon where the edges cross, or drop --strict",
        );
    env.run(&[
        "polygon", "bow.json", "--method", "earclip", "--fill", "even-odd",
    ])
    .fails(
        2,
        "--method earclip takes simple rings with holes only, not --fill even-odd",
    );
    // The Steiner point is drawn, and is a vertex of the mesh outputs.
    env.run(&[
        "polygon", "bow.json", "--fill", "even-odd", "-q", "-o", "bow.svg",
    ]);
    assert!(env.read("bow.svg").contains("class=\"steiner\""));
    env.run(&[
        "polygon", "bow.json", "--fill", "even-odd", "-q", "-o", "bow.off",
    ]);
    assert!(
        env.read("bow.off").contains("\n2.0 1.0 0.0\n"),
        "{}",
        env.read("bow.off")
    );
}

/// `--method earclip` gives what `tessera polygon` gave before the CDT engine: the library's
/// ear clipping (`triangulate_with`, `Method::EarClip`) polygon by polygon, in the file's indices,
/// and no Steiner points.
#[test]
fn earclip_reproduces_the_ear_clipping_output() {
    let env = TestEnv::new();
    let shapes = r#"{"type": "FeatureCollection", "features": [
      {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [
        [[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]],
        [[1, 1], [1, 3], [3, 3], [3, 1], [1, 1]]]}},
      {"type": "Feature", "properties": {}, "geometry": {"type": "MultiPolygon", "coordinates": [
        [[[10, 0], [12, 0], [11, 2], [10, 0]]],
        [[[20, 0], [22, 0], [22, 2], [20, 2]]]]}}]}"#;
    let mut files = vec![env.write("shapes.geojson", shapes)];
    files.extend(shared_data("earcut/fixtures/dude.json"));
    files.extend(shared_data("naturalearth/naturalearth_lowres.geojson"));
    for path in &files {
        let p = path.to_str().expect("utf-8 path");
        let v = env.run(&["polygon", p, "-q", "--method", "earclip"]).json();
        let set =
            tessera_cli::io::geojson::read(std::fs::read(path).expect("readable").as_slice(), "f")
                .expect("the fixture reads");
        let points = set.coords.clone().into_2d();
        let mut want: Vec<[u32; 3]> = Vec::new();
        let mut starts = set.polygons.clone();
        starts.push(set.rings.len());
        for w in starts.windows(2) {
            let rings = &set.rings[w[0]..w[1]];
            let coords: Vec<Vec<[f64; 2]>> = rings
                .iter()
                .map(|r| r.iter().map(|&i| points[i as usize]).collect())
                .collect();
            let ids: Vec<u32> = rings.iter().flatten().copied().collect();
            let earclip = tessera::polygon::Options {
                method: tessera::polygon::Method::EarClip,
                ..Default::default()
            };
            let tris = tessera::polygon::triangulate_with(&coords, &earclip)
                .expect("simple polygons")
                .triangles;
            want.extend(tris.iter().map(|t| t.map(|i| ids[i as usize])));
        }
        assert_eq!(triangles(&v), want, "{p}");
        assert_eq!(v["input_points"], points.len(), "{p}");
        assert_eq!(
            v["points"].as_array().map(Vec::len),
            Some(points.len()),
            "{p}"
        );
        assert_eq!(v["steiner"], serde_json::json!([]), "{p}");
        assert_eq!(v["method"], "earclip");
    }
}
