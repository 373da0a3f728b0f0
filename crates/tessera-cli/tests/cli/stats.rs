//! `tessera stats`: any triangle mesh (3D surfaces, planar meshes, polygon triangulations with
//! holes, messy real data) and tessera json; the topology counts, the exact planar validation
//! (reported, or with --strict the first violation as the error), the txt table, and agreement
//! with the statistics of `triangulate`.

use crate::harness::{shared_data, TestEnv};
use serde_json::{json, Value};

const SQUARE: &str =
    "OFF\n5 4 0\n0 0 0\n2 0 0\n2 2 0\n0 2 0\n1 1 0\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n";

#[test]
fn mesh_statistics() {
    let env = TestEnv::new();
    env.write("sq.off", SQUARE);
    let s = env.run(&["stats", "sq.off"]).json();
    assert_eq!(s["type"], "stats");
    assert_eq!(s["triangles"], 4);
    assert_eq!(s["edges"], 8);
    assert_eq!(s["hull"], 4);
    assert_eq!(s["delaunay"], true);
    let lo = s["min_angle_deg"].as_f64().expect("min angle");
    let hi = s["max_angle_deg"].as_f64().expect("max angle");
    assert!((lo - 45.0).abs() < 1e-9 && (hi - 90.0).abs() < 1e-9, "{s}");
    // The same mesh from standard input (format recognised from the content).
    let run = env.run_stdin(&["stats", "-q"], Some(SQUARE.as_bytes()));
    assert_eq!(run.json()["triangles"], 4);
    // The readable table.
    let run = env.run(&["stats", "sq.off", "--format", "txt"]);
    assert_eq!(run.code, 0, "{run:?}");
    for row in [
        "triangles              4\n",
        "min angle (deg)        45.000000\n",
        "euler (V-E+F)          1\n",
        "boundary loops         4\n",
        "triangulation          yes\n",
        "delaunay               yes\n",
    ] {
        assert!(run.stdout.contains(row), "{row:?} in {}", run.stdout);
    }
    // --points with a mesh is not used, and a note says so.
    env.write("p.txt", "0 0\n1 0\n0 1\n");
    let run = env.run(&["stats", "sq.off", "--points", "p.txt"]);
    assert_eq!(run.json()["triangles"], 4);
    assert!(
        run.stderr
            .contains("note: sq.off is a mesh with its own vertices: --points p.txt is not used"),
        "{run:?}"
    );
    // Written to a file.
    let run = env.run(&["stats", "sq.off", "-o", "s.json"]);
    assert_eq!(run.code, 0, "{run:?}");
    let v: serde_json::Value = serde_json::from_str(&env.read("s.json")).expect("json");
    assert_eq!(v["triangles"], 4);
}

#[test]
fn agrees_with_triangulate_stats() {
    let env = TestEnv::new();
    let mut text = String::new();
    let mut seed = 12345u64;
    for _ in 0..300 {
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 33) % 1000
        };
        text += &format!("{} {}\n", next(), next());
    }
    env.write("p.txt", &text);
    for m in ["delaunay", "greedy", "scan"] {
        let v = env.run(&["triangulate", "p.txt", "-q", "-m", m]).json();
        env.write("t.json", v.to_string());
        let s = env
            .run(&["stats", "t.json", "--points", "p.txt", "-q"])
            .json();
        for key in [
            "triangles",
            "edges",
            "hull",
            "duplicates",
            "min_angle_deg",
            "max_aspect",
        ] {
            assert_eq!(s[key], v["stats"][key], "{m}: {key}");
        }
        assert_eq!(s["delaunay"], m == "delaunay", "{m}");
        // Through a pipe too.
        let run = env.run_stdin(
            &["stats", "--points", "p.txt", "-q"],
            Some(v.to_string().as_bytes()),
        );
        assert_eq!(run.json()["triangles"], v["stats"]["triangles"]);
    }
}

/// A planar mesh that is not a triangulation of its points is reported with its first
/// violation; with --strict that violation is the error.
#[test]
fn violations_are_reported_and_strict_makes_them_errors() {
    let env = TestEnv::new();
    // Clockwise triangle.
    env.write("cw.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 2 1\n");
    let s = env.run(&["stats", "cw.off"]).json();
    assert_eq!(s["triangulation"], false);
    assert_eq!(s["violation"], "triangle 0 is clockwise");
    assert_eq!(s["clockwise_triangles"], 1);
    assert_eq!(s["delaunay"], Value::Null);
    env.run(&["stats", "cw.off", "--strict"]).fails(
        1,
        "cw.off: not a valid triangulation: triangle 0 is clockwise",
    );
    // A vertex used by no triangle.
    env.write(
        "miss.off",
        "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n5 5 0\n3 0 1 2\n",
    );
    let s = env.run(&["stats", "miss.off", "-q"]).json();
    assert_eq!(
        (s["triangulation"].clone(), s["unused_vertices"].clone()),
        (json!(false), json!(1))
    );
    env.run(&["stats", "miss.off", "--strict"])
        .fails(1, "not a valid triangulation");
    // Overlapping triangles (the square's two diagonals' triangles together).
    env.write(
        "over.off",
        "OFF\n4 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n3 0 1 3\n",
    );
    env.run(&["stats", "over.off", "--strict"])
        .fails(1, "not a valid triangulation");
    // Only half of the convex hull covered.
    env.write(
        "half.off",
        "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0.5 0.2 0\n3 0 1 2\n",
    );
    env.run(&["stats", "half.off", "--strict"])
        .fails(1, "not a valid triangulation");
    // A quadrilateral face.
    env.write(
        "quad.off",
        "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n",
    );
    env.run(&["stats", "quad.off"])
        .fails(1, "face 0 has 4 corners");
    // A point file is not a triangulation.
    env.write("p.txt", "0 0\n1 0\n0 1\n");
    env.run(&["stats", "p.txt"])
        .fails(1, "a point file has no triangles");
    // Tessera json without its points, and with the wrong points.
    env.write(
        "t.json",
        r#"{"type": "triangulation", "method": "delaunay", "points": 3, "triangles": [[0, 1, 2]], "hull": [0, 1, 2], "duplicates": []}"#,
    );
    env.run(&["stats", "t.json"])
        .fails(2, "give the point file it was computed from with --points");
    env.write("four.txt", "0 0\n1 0\n0 1\n5 5\n");
    env.run(&["stats", "t.json", "--points", "four.txt"])
        .fails(1, "the triangulation is of 3 points, but four.txt has 4");
    let ok = env.run(&["stats", "t.json", "--points", "p.txt"]).json();
    assert_eq!(ok["triangles"], 1);
    // Indices past the points, and a wrong hull.
    env.write(
        "far.json",
        r#"{"type": "triangulation", "triangles": [[0, 1, 7]], "hull": [0, 1, 2]}"#,
    );
    env.run(&["stats", "far.json", "--points", "p.txt"])
        .fails(1, "triangle 0 names a point past the 3 points");
    env.write(
        "hull.json",
        r#"{"type": "triangulation", "triangles": [[0, 1, 2]], "hull": [1, 2, 0]}"#,
    );
    env.run(&["stats", "hull.json", "--points", "p.txt", "--strict"])
        .fails(1, "hull differs from the exact convex hull");
    // Unparsable mesh line.
    env.write("bad.off", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n");
    let run = env.run(&["stats", "bad.off"]);
    assert_eq!(run.code, 1, "{run:?}");
    assert!(run.stderr.starts_with("error: bad.off:4"), "{run:?}");
}

/// An OFF file of a unit cube (12 triangles), optionally with face `flip` reversed.
fn cube_off(flip: Option<usize>) -> String {
    let quads = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    let mut faces: Vec<[u32; 3]> = quads
        .iter()
        .flat_map(|&[a, b, c, d]| [[a, b, c], [a, c, d]])
        .collect();
    if let Some(k) = flip {
        faces[k].swap(1, 2);
    }
    let mut s = String::from("OFF\n8 12 0\n");
    for i in 0..8 {
        s += &format!("{} {} {}\n", i & 1, (i >> 1) & 1, (i >> 2) & 1);
    }
    for f in faces {
        s += &format!("3 {} {} {}\n", f[0], f[1], f[2]);
    }
    s
}

#[test]
fn closed_surfaces_cube_and_torus() {
    let env = TestEnv::new();
    env.write("cube.off", cube_off(None));
    let s = env.run(&["stats", "cube.off"]).json();
    assert_eq!(s["dimension"], 3);
    assert_eq!(s["planar"], false);
    assert_eq!(
        (s["triangles"].clone(), s["edges"].clone()),
        (json!(12), json!(18))
    );
    assert_eq!(s["euler"], 2);
    assert_eq!(s["genus"], 0);
    assert_eq!(s["closed"], true);
    assert_eq!(s["manifold"], true);
    assert_eq!(s["oriented"], true);
    assert_eq!(s["boundary_loops"], json!([]));
    assert!(
        (s["max_angle_deg"].as_f64().unwrap_or(0.0) - 90.0).abs() < 1e-9,
        "{s}"
    );
    assert!(s.get("triangulation").is_none(), "{s}");
    assert_eq!(env.run(&["stats", "cube.off", "--strict"]).code, 0);
    // A torus of 6 × 4 quads as OBJ: χ = 0, genus 1.
    let (m, n) = (6u32, 4u32);
    let mut obj = String::new();
    for i in 0..m {
        for j in 0..n {
            let (u, v) = (
                std::f64::consts::TAU * f64::from(i) / f64::from(m),
                std::f64::consts::TAU * f64::from(j) / f64::from(n),
            );
            let r = 3.0 + v.cos();
            obj += &format!("v {} {} {}\n", r * u.cos(), r * u.sin(), v.sin());
        }
    }
    let id = |i: u32, j: u32| (i % m) * n + (j % n) + 1;
    for i in 0..m {
        for j in 0..n {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            obj += &format!("f {a} {b} {c}\nf {a} {c} {d}\n");
        }
    }
    env.write("torus.obj", obj);
    let s = env.run(&["stats", "torus.obj"]).json();
    assert_eq!(
        (s["euler"].clone(), s["genus"].clone()),
        (json!(0), json!(1))
    );
    assert_eq!(s["components"], 1);
}

#[test]
fn inconsistent_orientation() {
    let env = TestEnv::new();
    env.write("flip.off", cube_off(Some(3)));
    let s = env.run(&["stats", "flip.off"]).json();
    assert_eq!(s["oriented"], false);
    assert_eq!(s["orientable"], true);
    assert_eq!(s["inconsistent_edges"], 3);
    assert_eq!(s["genus"], 0);
    env.run(&["stats", "flip.off", "--strict"]).fails(
        1,
        "flip.off: not consistently oriented: 3 edges used twice in the same direction (first: ",
    );
}

/// A polygon with a hole, triangulated by `tessera polygon`: planar, two boundary loops (the
/// outline and the hole's rim), χ = 0, every triangle counter-clockwise; not a triangulation
/// of its points' convex hull, which the report says.
#[test]
fn polygon_triangulation_with_a_hole() {
    let env = TestEnv::new();
    env.write(
        "sq.geojson",
        r#"{"type": "Polygon", "coordinates": [
            [[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]],
            [[1, 1], [1, 3], [3, 3], [3, 1], [1, 1]]]}"#,
    );
    assert_eq!(
        env.run(&["polygon", "sq.geojson", "-q", "-o", "sq.off"])
            .code,
        0
    );
    let s = env.run(&["stats", "sq.off"]).json();
    assert_eq!(s["planar"], true);
    assert_eq!(s["triangles"], 8);
    assert_eq!(s["euler"], 0);
    assert_eq!(s["boundary_loops"], json!([4, 4]));
    assert_eq!(s["clockwise_triangles"], 0);
    assert_eq!(s["flat_triangles"], 0);
    assert_eq!(s["oriented"], true);
    assert_eq!(s["triangulation"], false);
    assert!(
        s["violation"].as_str().is_some_and(|v| !v.is_empty()),
        "{s}"
    );
}

/// The Stanford bunny at resolution 4 (the data README's counts: 31 vertex sets given more
/// than once, 26 boundary edges, 70 edges with more than two faces).
#[test]
fn messy_bunny() {
    let Some(path) = shared_data("stanford-bunny/bun_zipper_res4.ply") else {
        return;
    };
    let env = TestEnv::new();
    let s = env
        .run(&["stats", path.to_str().expect("utf-8 path"), "-q"])
        .json();
    assert_eq!(
        (s["points"].clone(), s["triangles"].clone()),
        (json!(453), json!(948))
    );
    assert_eq!(s["duplicated_triangle_sets"], 31);
    assert_eq!(s["duplicate_triangles"], 40);
    assert_eq!(s["boundary_edges"], 26);
    assert_eq!(s["non_manifold_edges"], 70);
    assert_eq!(s["manifold"], false);
    assert_eq!(s["genus"], Value::Null);
    assert_eq!(s["planar"], false);
    let loops: usize = serde_json::from_value::<Vec<usize>>(s["boundary_loops"].clone())
        .expect("lengths")
        .iter()
        .sum();
    assert_eq!(loops, 26);
    env.run(&["stats", path.to_str().expect("utf-8 path"), "--strict"])
        .fails(
            1,
            "not a manifold: 70 edges with more than 2 triangles (first: ",
        );
}

#[test]
fn collinear_mesh_without_faces() {
    let env = TestEnv::new();
    env.write("line.txt", "0 0\n2 2\n1 1\n");
    let run = env.run(&["triangulate", "line.txt", "-q", "-o", "line.ply"]);
    assert_eq!(run.code, 0, "{run:?}");
    let s = env.run(&["stats", "line.ply", "-q"]).json();
    assert_eq!(s["triangles"], 0);
    assert_eq!(s["hull"], 3);
    assert_eq!(s["min_angle_deg"], serde_json::Value::Null);
}

#[test]
fn help_has_examples() {
    let env = TestEnv::new();
    let run = env.run(&["stats", "--help"]);
    assert_eq!(run.code, 0);
    assert!(run.stdout.contains("Examples:") && run.stdout.contains("--points"));
}
