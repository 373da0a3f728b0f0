//! `tessera cdt`: Triangle's .poly with a hole and a region, GeoJSON lines that cross, every
//! output format read back, and the error lines.

use crate::harness::TestEnv;
use crate::triangle::SQUARE_WITH_HOLE;
use serde_json::Value;

fn rows<T: serde::de::DeserializeOwned>(v: &Value, key: &str) -> Vec<T> {
    serde_json::from_value(v[key].clone()).unwrap_or_else(|e| panic!("{key}: {e} in {v}"))
}

fn points(v: &Value) -> Vec<[f64; 2]> {
    serde_json::from_value(v["points"].clone()).expect("[x, y] points")
}

/// Two lines crossing at (2, 2), and a third crossing the first at (1, 1): two Steiner points.
const CROSSING_LINES: &str = r#"{"type": "FeatureCollection", "features": [
  {"type": "Feature", "properties": {"name": "a"},
   "geometry": {"type": "LineString", "coordinates": [[0, 0], [4, 4]]}},
  {"type": "Feature", "properties": {"name": "b"},
   "geometry": {"type": "MultiLineString", "coordinates": [[[0, 4], [4, 0]], [[0, 2], [2, 0]]]}}]}"#;

/// A `.ele` file as written: its triangles and, when it has them, their attributes.
fn read_ele(text: &str) -> (Vec<[u32; 3]>, Vec<f64>) {
    let mut lines = text
        .lines()
        .map(|l| l.split('#').next().unwrap_or("").trim())
        .filter(|l| !l.is_empty());
    let head: Vec<usize> = lines
        .next()
        .expect("a count line")
        .split_whitespace()
        .map(|w| w.parse().expect("counts"))
        .collect();
    assert_eq!(head[1], 3, "three corners per triangle");
    let (mut tris, mut attrs) = (Vec::new(), Vec::new());
    for (k, line) in lines.enumerate() {
        let w: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(
            w[0].parse::<usize>().expect("a number"),
            k,
            "numbered from 0"
        );
        tris.push([1, 2, 3].map(|i| w[i].parse().expect("a corner")));
        if head[2] == 1 {
            attrs.push(w[4].parse().expect("an attribute"));
        }
    }
    assert_eq!(tris.len(), head[0]);
    (tris, attrs)
}

#[test]
fn a_poly_with_a_hole_loses_the_holes_triangles() {
    let env = TestEnv::new();
    env.write("A.poly", SQUARE_WITH_HOLE);
    let r = env.run(&["cdt", "A.poly"]);
    let v = r.json();
    assert_eq!(v["type"], "cdt");
    assert_eq!(v["input_points"], 8);
    assert_eq!(points(&v).len(), 8);
    // 8 points, 4 on the hull: 2·8 − 2 − 4 = 10 triangles, 2 of them in the hole.
    let t = rows::<[u32; 3]>(&v, "triangles");
    assert_eq!(t.len(), 8, "{v}");
    // No triangle is inside the hole (3, 3)–(7, 7): each uses an outer corner.
    assert!(t.iter().all(|t| t.iter().any(|&i| i < 4)), "{t:?}");
    let constrained = rows::<[u32; 2]>(&v, "constrained");
    assert_eq!(constrained.len(), 8);
    assert!(constrained.contains(&[0, 1]) && constrained.contains(&[4, 7]));
    assert_eq!(v["steiner"], serde_json::json!([]));
    // The region (attribute 10) is the ring between the squares: every triangle kept.
    assert_eq!(v["regions"], serde_json::json!(vec![10.0; 8]));
    assert!(
        r.stderr.contains("the regions' maximum areas are not used"),
        "{r:?}"
    );
    // Without the hole: all 10 triangles, the hole's two in no region (null).
    let no_hole = SQUARE_WITH_HOLE.replace("1\n1 5 5\n1\n1 1 1 10 0.5\n", "0\n1\n1 1 1 10\n");
    env.write("B.poly", no_hole);
    let v = env.run(&["cdt", "B.poly", "-q"]).json();
    assert_eq!(rows::<[u32; 3]>(&v, "triangles").len(), 10);
    let regions = v["regions"].as_array().expect("regions");
    assert_eq!(regions.iter().filter(|a| a.is_null()).count(), 2);
    assert_eq!(regions.iter().filter(|a| *a == 10.0).count(), 8);
}

#[test]
fn crossing_lines_get_steiner_points() {
    let env = TestEnv::new();
    env.write("lines.geojson", CROSSING_LINES);
    let r = env.run(&["cdt", "lines.geojson"]);
    let v = r.json();
    assert!(
        r.stderr.contains(
            "lines.geojson: segments cross: 2 Steiner points made where they are split (first: \
             point 6 at (2, 2), on segments 0 and 1); listed as \"steiner\" in the output"
        ),
        "{r:?}"
    );
    assert_eq!(v["input_points"], 6);
    assert_eq!(v["steiner"], serde_json::json!([6, 7]));
    let p = points(&v);
    assert_eq!(p.len(), 8);
    assert_eq!(p[6], [2.0, 2.0]);
    assert_eq!(p[7], [1.0, 1.0]);
    // Segment 0 in three pieces, 1 in two, 2 in two.
    let constrained = rows::<[u32; 2]>(&v, "constrained");
    assert_eq!(constrained.len(), 7);
    for e in [[0, 7], [6, 7], [1, 6], [2, 6], [3, 6], [4, 7], [5, 7]] {
        assert!(constrained.contains(&e), "{e:?} in {constrained:?}");
    }
    let segs: Vec<Vec<u32>> =
        serde_json::from_value(v["constrained_segments"].clone()).expect("segment lists");
    assert_eq!(segs.len(), 7);
    assert_eq!(
        segs[constrained.iter().position(|e| *e == [6, 7]).unwrap()],
        [0]
    );
    // Every triangle is counter-clockwise: the 8 vertices, 6 on the hull ((0, 2) and (2, 0)
    // on its sides), give 2·8 − 2 − 6 = 8 triangles.
    let t = rows::<[u32; 3]>(&v, "triangles");
    assert_eq!(t.len(), 8);
    for [a, b, c] in &t {
        let [a, b, c] = [a, b, c].map(|&i| p[i as usize]);
        assert!((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) > 0.0);
    }
}

#[test]
fn every_output_format_reads_back() {
    let env = TestEnv::new();
    env.write("lines.geojson", CROSSING_LINES);
    let v = env.run(&["cdt", "lines.geojson", "-q"]).json();
    let (p, t) = (points(&v), rows::<[u32; 3]>(&v, "triangles"));
    // GeoJSON: a Polygon per triangle, a LineString per constrained edge carrying its
    // feature's properties, a Point per Steiner point, the points.
    let r = env.run(&["cdt", "lines.geojson", "-o", "m.geojson"]);
    assert!(
        r.stderr.contains("note: wrote m.geojson: 8 triangles and 7 constrained edges of 6 points and 2 Steiner points"),
        "{r:?}"
    );
    let g: Value = serde_json::from_str(&env.read("m.geojson")).expect("geojson");
    let features = g["features"].as_array().expect("features");
    let of = |kind: &str| {
        features
            .iter()
            .filter(|f| f["geometry"]["type"] == kind)
            .collect::<Vec<_>>()
    };
    assert_eq!(of("Polygon").len(), 8);
    assert_eq!(of("Point").len(), 2);
    assert_eq!(of("MultiPoint").len(), 1);
    let lines = of("LineString");
    assert_eq!(lines.len(), 7);
    let middle = lines
        .iter()
        .find(|f| f["properties"]["vertices"] == serde_json::json!([6, 7]))
        .expect("the piece of segment 0 between the crossings");
    assert_eq!(middle["properties"]["segments"], serde_json::json!([0]));
    assert_eq!(middle["properties"]["feature"], 0);
    assert_eq!(middle["properties"]["name"], "a");
    assert_eq!(
        middle["geometry"]["coordinates"],
        serde_json::json!([[2.0, 2.0], [1.0, 1.0]])
    );
    let st = of("Point");
    assert_eq!(st[0]["properties"]["steiner"], 6);
    assert_eq!(st[0]["properties"]["segments"], serde_json::json!([0, 1]));
    // OFF, OBJ, PLY: the same triangles over the vertices they use, named by index.
    for name in ["m.off", "m.obj", "m.ply"] {
        env.run(&["cdt", "lines.geojson", "-q", "-o", name]);
        let bytes = env.read(name);
        let set = match name {
            "m.off" => tessera_cli::io::obj_off::read_off(bytes.as_bytes(), name),
            "m.obj" => tessera_cli::io::obj_off::read_obj(bytes.as_bytes(), name),
            _ => tessera_cli::io::ply::read(bytes.as_bytes(), name),
        }
        .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(set.faces.len(), t.len(), "{name}");
        let tessera_cli::io::Coords::D3(vs) = &set.coords else {
            panic!("{name}: x y z vertices")
        };
        // Every vertex is used here, in order of first use: map back by position.
        for (f, tri) in set.faces.iter().zip(&t) {
            for (&k, &i) in f.iter().zip(tri) {
                let [x, y, z] = vs[k as usize];
                assert_eq!([x, y], p[i as usize], "{name}");
                assert_eq!(z, 0.0);
            }
        }
    }
    // Triangle's .ele, with the .node beside it.
    let r = env.run(&["cdt", "lines.geojson", "-o", "m.ele"]);
    assert!(
        r.stderr
            .contains("note: wrote m.node: 8 vertices (2 Steiner points)"),
        "{r:?}"
    );
    assert!(r.stderr.contains("note: wrote m.ele: 8 triangles"), "{r:?}");
    let node = tessera_cli::io::triangle::read_node(env.read("m.node").as_bytes(), "m.node")
        .expect("the .node reads back");
    assert_eq!(node.coords, tessera_cli::io::Coords::D2(p.clone()));
    let (ele, attrs) = read_ele(&env.read("m.ele"));
    assert_eq!(ele, t);
    assert!(attrs.is_empty());
    // .node alone, also on standard output.
    env.run(&["cdt", "lines.geojson", "-q", "-o", "only.node"]);
    assert_eq!(env.read("only.node"), env.read("m.node"));
    let r = env.run(&["cdt", "lines.geojson", "-q", "--format", "node"]);
    assert_eq!(r.stdout, env.read("m.node"));
    // A region's attribute per triangle in the .ele.
    env.write("A.poly", SQUARE_WITH_HOLE);
    env.run(&["cdt", "A.poly", "-q", "-o", "A.ele"]);
    let (ele, attrs) = read_ele(&env.read("A.ele"));
    assert_eq!((ele.len(), attrs), (8, vec![10.0; 8]));
    // SVG: constrained edges bold, Steiner points marked.
    env.run(&["cdt", "lines.geojson", "-q", "-o", "m.svg"]);
    let svg = env.read("m.svg");
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert!(svg.contains("class=\"constrained\""), "{svg}");
    assert!(
        svg.contains("8 triangles, 7 constrained edges, 2 Steiner points"),
        "{svg}"
    );
    let marks = svg.split("<g class=\"steiner\"").nth(1).expect("the marks");
    assert_eq!(
        marks
            .split("</g>")
            .next()
            .unwrap_or("")
            .matches("<circle")
            .count(),
        2
    );
}

#[test]
fn polygon_rings_and_points_give_segments_and_points() {
    let env = TestEnv::new();
    // A square ring (closing vertex repeated) and a point inside: 4 ring edges.
    let doc = r#"{"type": "GeometryCollection", "geometries": [
      {"type": "Polygon", "coordinates": [[[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]]]},
      {"type": "Point", "coordinates": [1, 2]}]}"#;
    env.write("sq.geojson", doc);
    let v = env.run(&["cdt", "sq.geojson", "-q"]).json();
    assert_eq!(
        rows::<[u32; 2]>(&v, "constrained"),
        [[0, 1], [0, 3], [1, 2], [2, 3]]
    );
    // Five positions, the closing copy of point 0 merged: 4 triangles around the point.
    assert_eq!(rows::<[u32; 3]>(&v, "triangles").len(), 4);
    assert_eq!(v["duplicates"], serde_json::json!([[4, 0]]));
    // A point file: no segments, the Delaunay triangulation, said in a note.
    env.write("p.txt", "0 0\n1 0\n0 1\n1 1\n");
    let r = env.run(&["cdt", "p.txt"]);
    assert_eq!(rows::<[u32; 3]>(&r.json(), "triangles").len(), 2);
    assert!(r.stderr.contains("no segments"), "{r:?}");
}

#[test]
fn bad_input_is_one_line_and_nothing_is_written() {
    let env = TestEnv::new();
    let three = "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n";
    // An outer square with a gap (no segment 4-1), a region inside it; a closed square
    // with a hole whose ring has a gap.
    let open_outer =
        "4 2 0 0\n1 0 0\n2 10 0\n3 10 10\n4 0 10\n3 0\n1 1 2\n2 2 3\n3 3 4\n0\n1\n1 5 5 7\n";
    let square = "8 2 0 0\n1 0 0\n2 10 0\n3 10 10\n4 0 10\n5 3 3\n6 7 3\n7 7 7\n8 3 7\n";
    let open_hole =
        format!("{square}7 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 7 8\n1\n1 5 5\n");
    let gap = format!("{square}7 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 7 8\n0\n");
    let cases: [(&str, String, &str); 7] = [
        (
            "range.poly",
            format!("{three}2 0\n1 1 2\n2 3 4\n0\n"),
            "range.poly:7: the segment's second endpoint is vertex 4, but the vertices are \
             numbered 1 to 3 — name the endpoints by their numbers in the vertex list",
        ),
        (
            "nan.poly",
            "3 2 0 0\n1 0 0\n2 1 0\n3 NaN 1\n0 0\n0\n".to_string(),
            "nan.poly:4: point 2 at line 4 has a NaN coordinate — fix or remove that point",
        ),
        (
            "nan.txt",
            "0 0\n1 0\nnan 1\n".to_string(),
            "nan.txt:3: point 2 at line 3 has a NaN coordinate",
        ),
        (
            "thin.geojson",
            r#"{"type": "MultiPolygon", "coordinates": [[[[0, 0], [1, 0], [0, 1]]],
                [[[0, 0], [4, 0], [4, 4]], [[1, 1], [2, 2], [1, 1]]]]}"#
                .to_string(),
            "thin.geojson: polygon 1: ring 1 has 2 distinct vertices; a ring needs 3 — drop \
             the ring or give it 3 distinct vertices",
        ),
        (
            "open.poly",
            open_outer.to_string(),
            "open.poly: region 0 at (5, 5) is not enclosed by segments: its face reaches the \
             convex hull through an edge that is no segment — close the segments around \
             region 0",
        ),
        (
            "hole.poly",
            open_hole,
            "hole.poly: hole 0 at (5, 5) is not enclosed by segments: its face lies on both \
             sides of segment 4: the ring around it has a gap — close the segments around \
             hole 0, or remove it",
        ),
        (
            "regions.poly",
            format!("{gap}2\n1 1 1 1\n2 5 5 2\n"),
            "regions.poly: region 1 at (5, 5) and region 0 at (1, 1) are in one face: the \
             segments between them have a gap — close the segments between them, or remove one",
        ),
    ];
    for (file, text, want) in cases {
        env.write(file, text);
        env.run(&["cdt", file, "-o", "out.ele"]).fails(1, want);
        env.run(&["cdt", file, "-o", "out.json"]).fails(1, want);
        assert!(
            !env.listing().iter().any(|f| f.starts_with("out.")),
            "{file}: nothing written: {:?}",
            env.listing()
        );
    }
    // Usage errors (exit 2): .ele on standard output, an unknown extension, an .ele whose
    // .node would be the input's vertices.
    env.write("p.txt", "0 0\n1 0\n0 1\n");
    env.run(&["cdt", "p.txt", "--format", "ele"])
        .fails(2, "--format ele on standard output would leave the triangles without their vertices — give -o FILE.ele");
    env.run(&["cdt", "p.txt", "-o", "m.xyz"])
        .fails(2, "cannot tell the output format from \"m.xyz\"");
    env.write("B.poly", "0 2 0 0\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n");
    env.write("B.node", three);
    env.run(&["cdt", "B.poly", "-o", "B.ele"]).fails(
        2,
        "the .node beside the output, \"B.node\", is the file B.poly takes its vertices from",
    );
    env.run(&["cdt", "p.txt", "-o", "p.ele", "--format", "ele"]);
    assert!(env.listing().contains(&"p.ele".to_string()));
    env.run(&["cdt", "p.txt", "-o", "x.node", "--format", "ele"])
        .fails(
            2,
            "the vertices go to the .node beside the .ele, which would be this file",
        );
}

/// The triangles between the segments and the convex hull stay (as `triangle -c` keeps
/// them), and a hole point there removes them.
#[test]
fn a_hole_in_a_notch_removes_the_triangles_outside_the_segments() {
    let env = TestEnv::new();
    let l = "6 2 0 0\n0 0 0\n1 4 0\n2 4 2\n3 2 2\n4 2 4\n5 0 4\n\
             6 0\n0 0 1\n1 1 2\n2 2 3\n3 3 4\n4 4 5\n5 5 0\n";
    env.write("L.poly", format!("{l}0\n"));
    let v = env.run(&["cdt", "L.poly", "-q"]).json();
    // 6 points, 5 on the hull: 5 triangles, one of them in the notch (2, 4, 3).
    assert_eq!(rows::<[u32; 3]>(&v, "triangles").len(), 5);
    env.write("notch.poly", format!("{l}1\n0 2.8 2.8\n"));
    let v = env.run(&["cdt", "notch.poly", "-q"]).json();
    let t = rows::<[u32; 3]>(&v, "triangles");
    assert_eq!(t.len(), 4);
    assert!(
        !t.iter().any(|t| [2, 3, 4].iter().all(|i| t.contains(i))),
        "{t:?}"
    );
}

#[test]
fn notes_say_what_was_merged_dropped_and_ignored() {
    let env = TestEnv::new();
    // Point 3 repeats point 0; segment 1 has zero length; the hole is outside the hull.
    env.write(
        "d.poly",
        "4 2 0 0\n0 0 0\n1 4 0\n2 0 4\n3 0 0\n2 0\n0 0 1\n1 1 1\n1\n0 9 9\n",
    );
    let r = env.run(&["cdt", "d.poly", "-o", "d.json"]);
    assert_eq!(r.code, 0, "{r:?}");
    for want in [
        "note: d.poly: 1 duplicate point (first: point 3 at line 5 repeats point 0 at line 2); each counts once; listed as \"duplicates\" in the output",
        "note: d.poly: segment 1 has zero length and was dropped",
        "note: d.poly: hole 0 at (9, 9) is outside the triangulation: ignored",
        "note: wrote d.json: 1 triangle and 1 constrained edge of 4 points",
    ] {
        assert!(r.stderr.contains(want), "{want}: {r:?}");
    }
    assert_eq!(r.stderr.lines().count(), 4, "{r:?}");
    let r = env.run(&["cdt", "d.poly", "-q", "-o", "e.json"]);
    assert_eq!((r.code, r.stderr.as_str()), (0, ""));
}

#[test]
fn mesh_meets_the_angle_and_area_bounds_of_its_region() {
    let env = TestEnv::new();
    env.write("A.poly", SQUARE_WITH_HOLE);
    let r = env.run(&["mesh", "A.poly", "--min-angle", "30", "--max-area", "0.5"]);
    let v = r.json();
    assert_eq!(v["type"], "mesh");
    assert!(v["min_angle"].as_f64().unwrap() >= 30.0, "{v}");
    let p = points(&v);
    let t = rows::<[u32; 3]>(&v, "triangles");
    let mut area = 0.0;
    for tri in &t {
        let [a, b, c] = tri.map(|i| p[i as usize]);
        let ar = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
        assert!(ar > 0.0 && ar <= 0.5, "{ar}");
        // Nothing in the hole (3, 3)–(7, 7).
        let g = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
        assert!(
            !(g[0] > 3.0 && g[0] < 7.0 && g[1] > 3.0 && g[1] < 7.0),
            "{g:?}"
        );
        area += ar;
    }
    // The region's own bound (0.5) applies; the ring between the squares has area 100 − 16.
    assert!((area - 84.0).abs() < 1e-9, "{area}");
    assert!(r.stderr.contains("angle histogram"), "{r:?}");
    env.run(&["mesh", "A.poly", "--min-angle", "40"])
        .fails(2, "--min-angle 40 is outside");
}

#[test]
fn mesh_cuts_out_both_lobes_of_a_bow_tie_hole() {
    let env = TestEnv::new();
    // A square with a hole whose ring crosses itself at (5, 5): two triangular lobes of area 9.
    env.write(
        "b.geojson",
        r#"{"type": "Polygon", "coordinates": [
            [[0, 0], [10, 0], [10, 10], [0, 10], [0, 0]],
            [[2, 2], [8, 8], [8, 2], [2, 8], [2, 2]]]}"#,
    );
    let v = env.run(&["mesh", "b.geojson", "--min-angle", "25"]).json();
    let p = points(&v);
    let mut area = 0.0;
    for t in rows::<[u32; 3]>(&v, "triangles") {
        let [a, b, c] = t.map(|i| p[i as usize]);
        area += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
        let g = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
        let left = g[0] > 2.0 && g[1] > g[0] && g[1] < 10.0 - g[0];
        let right = g[0] < 8.0 && g[1] < g[0] && g[1] > 10.0 - g[0];
        assert!(!left && !right, "a triangle in the hole at {g:?}");
    }
    assert!((area - 82.0).abs() < 1e-9, "{area}");
}

#[test]
fn mesh_picture_colours_triangles_by_their_smallest_angle() {
    let env = TestEnv::new();
    env.write("A.poly", SQUARE_WITH_HOLE);
    let v = env
        .run(&["mesh", "A.poly", "--min-angle", "30", "--max-area", "0.5"])
        .json();
    let p = points(&v);
    // The fill each triangle should have: its smallest angle on the ramp.
    let mut want: Vec<String> = rows::<[u32; 3]>(&v, "triangles")
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| p[i as usize]);
            let deg = tessera::quality::triangle(a, b, c).min_angle().to_degrees();
            assert!(deg >= 30.0, "{deg}");
            tessera_cli::render::svg::angle_color(deg)
        })
        .collect();
    env.run(&[
        "mesh",
        "A.poly",
        "--min-angle",
        "30",
        "--max-area",
        "0.5",
        "-q",
        "-o",
        "m.svg",
    ]);
    let svg = env.read("m.svg");
    assert!(
        svg.contains("smallest angle of the triangle"),
        "the ramp's legend"
    );
    let mut fills: Vec<String> = svg
        .split("<g class=\"triangles\"")
        .nth(1)
        .and_then(|g| g.split("</g>").next())
        .unwrap_or("")
        .split("fill=\"")
        .skip(1)
        .filter_map(|f| f.split('"').next().map(String::from))
        .collect();
    want.sort();
    fills.sort();
    assert_eq!(fills, want, "one fill per triangle, by its smallest angle");
    // The plain CDT picture has no ramp.
    env.run(&["cdt", "A.poly", "-q", "-o", "c.svg"]);
    assert!(!env.read("c.svg").contains("smallest angle"));
}
