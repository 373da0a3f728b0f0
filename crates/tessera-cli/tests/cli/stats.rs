//! `tessera stats`: meshes and tessera json, exact validation with the first violation as the
//! error, the txt table, and agreement with the statistics of `triangulate`.

use crate::harness::TestEnv;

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
    assert!(
        run.stdout.contains("triangles        4\n"),
        "{}",
        run.stdout
    );
    assert!(
        run.stdout.contains("min angle (deg)  45.000000"),
        "{}",
        run.stdout
    );
    assert!(
        run.stdout.contains("delaunay         yes"),
        "{}",
        run.stdout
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

#[test]
fn violations_are_one_line_errors() {
    let env = TestEnv::new();
    // Clockwise triangle.
    env.write("cw.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 2 1\n");
    env.run(&["stats", "cw.off"]).fails(
        1,
        "cw.off: not a valid triangulation: triangle 0 is clockwise",
    );
    // A vertex used by no triangle.
    env.write(
        "miss.off",
        "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n5 5 0\n3 0 1 2\n",
    );
    env.run(&["stats", "miss.off"])
        .fails(1, "not a valid triangulation");
    // Overlapping triangles (the square's two diagonals' triangles together).
    env.write(
        "over.off",
        "OFF\n4 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n3 0 1 3\n",
    );
    env.run(&["stats", "over.off"])
        .fails(1, "not a valid triangulation");
    // Only half of the convex hull covered.
    env.write(
        "half.off",
        "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0.5 0.2 0\n3 0 1 2\n",
    );
    env.run(&["stats", "half.off"])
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
    env.run(&["stats", "hull.json", "--points", "p.txt"])
        .fails(1, "hull differs from the exact convex hull");
    // Unparsable mesh line.
    env.write("bad.off", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n");
    let run = env.run(&["stats", "bad.off"]);
    assert_eq!(run.code, 1, "{run:?}");
    assert!(run.stderr.starts_with("error: bad.off:4"), "{run:?}");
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
