//! The output side of every command: one `note: wrote <path>: <what>` line after a file is
//! written (nothing for standard output), `--quiet` silencing every note but never an error,
//! nothing half-written when writing fails midway, GeoJSON properties travelling with the
//! geometry they belong to, the Voronoi picture at scale, and progress only on a terminal.

use crate::harness::{shared_data, Run, TestEnv};
use serde_json::Value;
use std::process::{Command, Stdio};

/// Uniform-ish points (a fixed sequence), with one exact duplicate so that commands have a
/// note to print besides the `wrote` line.
fn points(n: usize) -> String {
    let mut x: u64 = 0x2545_f491_4f6c_dd1d;
    let mut next = move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut text = String::new();
    for _ in 0..n {
        text.push_str(&format!("{} {}\n", next(), next()));
    }
    let first = text.lines().next().unwrap_or("0 0").to_string();
    text + &first + "\n"
}

const SQUARE_WITH_HOLE: &str = r#"{"type": "FeatureCollection", "features": [
  {"type": "Feature", "properties": {"name": "frame"}, "geometry": {"type": "Polygon", "coordinates": [
    [[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]], [[1, 1], [1, 3], [3, 3], [3, 1], [1, 1]]]}}]}"#;

/// Every command, writing a file named `out` (a format each command can write).
fn every_command(env: &TestEnv) -> Vec<(Vec<String>, &'static str)> {
    let pts = env.write("pts.txt", points(300));
    let pts = pts.to_str().expect("utf-8 path").to_string();
    let poly = env.write("poly.geojson", SQUARE_WITH_HOLE);
    let poly = poly.to_str().expect("utf-8 path").to_string();
    let cube = env.write(
        "cube.txt",
        "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n0.5 0.5 0.5\n",
    );
    let cube = cube.to_str().expect("utf-8 path").to_string();
    let mesh = env.write(
        "mesh.off",
        "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n",
    );
    let mesh = mesh.to_str().expect("utf-8 path").to_string();
    let s = |v: &[&str]| v.iter().map(|a| a.to_string()).collect::<Vec<_>>();
    vec![
        (
            s(&["hull", &pts, "-o", "out.json"]),
            "hull vertices of 301 points",
        ),
        (
            s(&["hull", &cube, "--3d", "-o", "out.off"]),
            "faces, of 9 points",
        ),
        (
            s(&["triangulate", &pts, "-o", "out.geojson"]),
            "triangles of 301 points (delaunay)",
        ),
        (
            s(&["voronoi", &pts, "-o", "out.svg"]),
            "300 voronoi cells of 301 sites",
        ),
        (
            s(&["emst", &pts, "-o", "out.geojson"]),
            "300 spanning-tree edges of 301 points",
        ),
        (
            s(&["proximity", &pts, "--graph", "rng", "-o", "out.json"]),
            "edges of 301 points (rng)",
        ),
        (
            s(&["polygon", &poly, "-o", "out.ply"]),
            "8 triangles of 1 polygon",
        ),
        (
            s(&["nearest", &pts, &pts, "-o", "out.json"]),
            "the nearest site of 301 queries",
        ),
        (
            s(&["medial-axis", &poly, "-o", "out.json"]),
            "medial-axis polyline",
        ),
        (
            s(&[
                "fracture",
                "--box",
                "0,0,10,10",
                "--impact",
                "5,5",
                "--radius",
                "2",
                "-o",
                "out.obj",
            ]),
            "pieces",
        ),
        (s(&["stats", &mesh, "-o", "out.json"]), "the statistics of"),
    ]
}

fn run_owned(env: &TestEnv, args: &[String]) -> Run {
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    env.run(&args)
}

/// The `note: wrote` lines of a run.
fn wrote_lines(r: &Run) -> Vec<&str> {
    r.stderr
        .lines()
        .filter(|l| l.starts_with("note: wrote "))
        .collect()
}

#[test]
fn every_command_says_what_it_wrote_in_one_line() {
    let env = TestEnv::new();
    for (args, what) in every_command(&env) {
        let out = &args[args.len() - 1];
        let r = run_owned(&env, &args);
        assert_eq!(r.code, 0, "{args:?}: {r:?}");
        assert!(r.stdout.is_empty(), "{args:?}: {r:?}");
        let lines = wrote_lines(&r);
        assert_eq!(lines.len(), 1, "{args:?}: {r:?}");
        let prefix = format!("note: wrote {out}: ");
        assert!(
            lines[0].starts_with(&prefix) && lines[0].contains(what),
            "{args:?}: {:?} should start with {prefix:?} and say {what:?}",
            lines[0]
        );
        // The note comes last: after it, nothing more is said.
        assert_eq!(r.stderr.lines().last(), Some(lines[0]), "{args:?}");
        assert!(env.path(out).exists());
        std::fs::remove_file(env.path(out)).expect("the output can be removed");
    }
    // To standard output: the result itself, and no `wrote` note.
    let pts = env.write("p.txt", points(20));
    let r = env.run(&["triangulate", pts.to_str().expect("utf-8 path")]);
    assert_eq!(r.json()["type"], "triangulation");
    assert!(wrote_lines(&r).is_empty(), "{r:?}");
}

#[test]
fn quiet_silences_every_note_but_never_an_error() {
    let env = TestEnv::new();
    for (mut args, _) in every_command(&env) {
        args.push("--quiet".into());
        let r = run_owned(&env, &args);
        assert_eq!(r.code, 0, "{args:?}: {r:?}");
        assert!(r.stderr.is_empty(), "{args:?} --quiet said: {:?}", r.stderr);
    }
    // Errors still print, as one line: bad input (1) and a usage error (2).
    let bad = env.write("bad.txt", "0 0\n1 nan\n2 2\n");
    let bad = bad.to_str().expect("utf-8 path");
    for args in [
        vec!["hull", bad, "-q", "-o", "h.json"],
        vec!["triangulate", bad, "--quiet"],
        vec!["voronoi", bad, "-q", "-o", "v.geojson"],
    ] {
        let r = env.run(&args);
        assert_eq!(r.code, 1, "{args:?}: {r:?}");
        assert_eq!(r.stderr.lines().count(), 1, "{args:?}: {r:?}");
        assert!(
            r.stderr.starts_with("error: ") && r.stderr.contains("bad.txt:2: point 1"),
            "{r:?}"
        );
    }
    let r = env.run(&["emst", bad, "-q", "-o", "tree.off"]);
    assert_eq!((r.code, r.stderr.lines().count()), (2, 1), "{r:?}");
    assert!(!env.path("h.json").exists() && !env.path("v.geojson").exists());
}

/// Runs the binary under `sh` with a file-size limit of `blocks` × 512 bytes, SIGXFSZ
/// ignored, so that writing past it fails with EFBIG (as a full disk would) instead of
/// killing the process.
fn run_limited(env: &TestEnv, blocks: u32, args: &[&str]) -> Run {
    let out = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "trap '' XFSZ; ulimit -f {blocks}; exec \"$0\" \"$@\""
        ))
        .arg(env!("CARGO_BIN_EXE_tessera"))
        .args(args)
        .current_dir(&env.dir)
        .stdin(Stdio::null())
        .output()
        .expect("sh runs");
    Run {
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

#[test]
fn an_error_mid_write_leaves_no_file_and_no_temporary_file() {
    let env = TestEnv::new();
    let pts = env.write("pts.txt", points(20_000));
    let p = pts.to_str().expect("utf-8 path");
    let old = env.write("old.json", "{\"kept\": true}\n");
    // Every format of one command, each far past 10 KiB.
    for out in ["t.json", "t.geojson", "t.svg", "t.off", "old.json"] {
        let r = run_limited(&env, 20, &["triangulate", p, "-o", out]);
        assert_eq!(r.code, 1, "{out}: {r:?}");
        let errors: Vec<&str> = r
            .stderr
            .lines()
            .filter(|l| l.starts_with("error:"))
            .collect();
        assert_eq!(errors.len(), 1, "{r:?}");
        assert!(
            errors[0].starts_with(&format!("error: {out}: cannot write the output file")),
            "{r:?}"
        );
        assert!(wrote_lines(&r).is_empty(), "{r:?}");
    }
    assert_eq!(
        env.listing(),
        ["old.json", "pts.txt"],
        "no file, no temporary file"
    );
    assert_eq!(std::fs::read(&old).expect("kept"), b"{\"kept\": true}\n");
    // The same command without the limit writes them.
    let r = env.run(&["triangulate", p, "-o", "t.json", "-q"]);
    assert_eq!(r.code, 0, "{r:?}");
}

/// Countries as label points: a Point feature per country of naturalearth_lowres (the mean
/// of its first ring's vertices) with the country's properties.
fn label_points(countries: &Value) -> Value {
    let features: Vec<Value> = countries["features"]
        .as_array()
        .expect("features")
        .iter()
        .map(|f| {
            let g = &f["geometry"];
            let ring = if g["type"] == "Polygon" {
                &g["coordinates"][0]
            } else {
                &g["coordinates"][0][0]
            };
            let ring: Vec<[f64; 2]> = serde_json::from_value(ring.clone()).expect("a ring");
            let n = ring.len() as f64;
            let c = [
                ring.iter().map(|p| p[0]).sum::<f64>() / n,
                ring.iter().map(|p| p[1]).sum::<f64>() / n,
            ];
            serde_json::json!({"type": "Feature", "properties": f["properties"].clone(),
                               "geometry": {"type": "Point", "coordinates": c}})
        })
        .collect();
    serde_json::json!({"type": "FeatureCollection", "features": features})
}

#[test]
fn voronoi_cells_carry_their_sites_properties() {
    let Some(path) = shared_data("naturalearth/naturalearth_lowres.geojson") else {
        return;
    };
    let countries: Value =
        serde_json::from_str(&std::fs::read_to_string(path).expect("readable")).expect("json");
    let env = TestEnv::new();
    let labels = label_points(&countries);
    let input = env.write("labels.geojson", labels.to_string());
    let p = input.to_str().expect("utf-8 path");
    let r = env.run(&["voronoi", p, "-o", "cells.geojson"]);
    assert_eq!(r.code, 0, "{r:?}");
    let cells: Value = serde_json::from_str(&env.read("cells.geojson")).expect("geojson");
    let features = cells["features"].as_array().expect("features");
    let n = labels["features"].as_array().expect("features").len();
    assert_eq!(n, 177);
    // Every site has a cell (the region is the enlarged box), then the sites' MultiPoint.
    assert_eq!(features.len(), n + 1);
    for f in &features[..n] {
        let props = &f["properties"];
        let site = props["site"].as_u64().expect("site") as usize;
        // One point per feature: site k is feature k, with feature k's properties.
        assert_eq!(props["feature"].as_u64(), Some(site as u64));
        let want = &labels["features"][site]["properties"];
        for key in ["name", "iso_a3", "continent", "pop_est", "gdp_md_est"] {
            assert_eq!(props[key], want[key], "cell of site {site}: {key}");
        }
    }
    let za = features
        .iter()
        .find(|f| f["properties"]["name"] == "South Africa")
        .expect("a cell for South Africa");
    assert_eq!(za["properties"]["iso_a3"], "ZAF");
    // The json cells name their features too.
    let v = env.run(&["voronoi", p]).json();
    let cells = v["cells"].as_array().expect("cells");
    assert!(cells
        .iter()
        .all(|c| c["feature"].as_u64() == c["site"].as_u64()));
}

#[test]
fn polygon_triangles_keep_their_feature_and_properties() {
    let Some(path) = shared_data("naturalearth/naturalearth_lowres.geojson") else {
        return;
    };
    let countries: Value =
        serde_json::from_str(&std::fs::read_to_string(&path).expect("readable")).expect("json");
    let za = countries["features"]
        .as_array()
        .expect("features")
        .iter()
        .position(|f| f["properties"]["name"] == "South Africa")
        .expect("South Africa") as u64;
    let env = TestEnv::new();
    let p = path.to_str().expect("utf-8 path");
    let v = env.run(&["polygon", p, "-q"]).json();
    let triangles = v["triangles"].as_array().expect("triangles");
    let feature = v["feature"].as_array().expect("a feature per triangle");
    assert_eq!(feature.len(), triangles.len());
    // South Africa: outer ring 82 vertices, the Lesotho hole 12: 82 + 12 + 2 − 2 triangles.
    assert_eq!(
        feature.iter().filter(|f| f.as_u64() == Some(za)).count(),
        92
    );
    // Features appear in file order, each polygon's triangles together.
    let ids: Vec<u64> = feature.iter().map(|f| f.as_u64().expect("index")).collect();
    assert!(ids.windows(2).all(|w| w[0] <= w[1]));
    let r = env.run(&["polygon", p, "-o", "tri.geojson"]);
    assert_eq!(r.code, 0, "{r:?}");
    let g: Value = serde_json::from_str(&env.read("tri.geojson")).expect("geojson");
    let tris: Vec<&Value> = g["features"]
        .as_array()
        .expect("features")
        .iter()
        .filter(|f| f["properties"]["name"] == "South Africa")
        .collect();
    assert_eq!(tris.len(), 92);
    for t in &tris {
        let props = &t["properties"];
        assert_eq!(props["feature"].as_u64(), Some(za));
        assert_eq!(props["iso_a3"], "ZAF");
        assert_eq!(props["continent"], "Africa");
        assert_eq!(t["geometry"]["type"], "Polygon");
        assert_eq!(
            t["geometry"]["coordinates"][0].as_array().map(Vec::len),
            Some(4)
        );
    }
    // An input property named like one of tessera's keys is left out, and said so.
    let doc = r#"{"type": "FeatureCollection", "features": [{"type": "Feature",
      "properties": {"triangle": "mine", "name": "t"}, "geometry": {"type": "Polygon",
      "coordinates": [[[0, 0], [1, 0], [0, 1], [0, 0]]]}}]}"#;
    let input = env.write("t.geojson", doc);
    let r = env.run(&[
        "polygon",
        input.to_str().expect("utf-8 path"),
        "-o",
        "t.out.geojson",
    ]);
    assert!(
        r.stderr
            .contains("the feature property \"triangle\" is left out"),
        "{r:?}"
    );
    let g: Value = serde_json::from_str(&env.read("t.out.geojson")).expect("geojson");
    let props = &g["features"][0]["properties"];
    assert_eq!(
        (props["triangle"].as_u64(), &props["name"]),
        (Some(0), &Value::from("t"))
    );
}

/// See: issue 12, defect 4 — the Voronoi SVG of 10^6 sites said "0 cells".
#[test]
fn voronoi_picture_of_many_cells_counts_them_and_shows_a_window() {
    let env = TestEnv::new();
    let n = 120_000;
    let input = env.write("many.txt", points(n - 1));
    let r = env.run(&[
        "voronoi",
        input.to_str().expect("utf-8 path"),
        "-o",
        "cells.svg",
    ]);
    assert_eq!(r.code, 0, "{r:?}");
    assert!(
        r.stderr
            .contains("note: wrote cells.svg: 119999 voronoi cells of 120000 sites"),
        "{r:?}"
    );
    let svg = env.read("cells.svg");
    assert!(svg.contains("120000 sites (20000 drawn: a seeded sample), 119999 cells"));
    assert!(svg.contains("magnified") && svg.contains("class=\"window\""));
    let drawn = svg.matches("<title>site ").count();
    assert!(
        (1000..5000).contains(&drawn),
        "{drawn} cells drawn in the window"
    );
}

#[test]
fn progress_never_shows_in_pipes() {
    let env = TestEnv::new();
    let input = env.write("p.txt", points(200_000));
    let p = input.to_str().expect("utf-8 path");
    // No delay before the bars, yet standard error is a pipe: nothing but the note.
    let out = Command::new(env!("CARGO_BIN_EXE_tessera"))
        .args(["triangulate", p, "-o", "t.json"])
        .env("TESSERA_PROGRESS_AFTER_MS", "0")
        .current_dir(&env.dir)
        .stdin(Stdio::null())
        .output()
        .expect("the binary runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert_eq!(stderr.lines().count(), 2, "{stderr}"); // the duplicate, the file
    assert!(stderr.lines().all(|l| l.starts_with("note: ")), "{stderr}");
}

/// On a terminal (a pseudo-terminal from util-linux `script`, when it is installed) the
/// phases show their bars: reading, computing, writing; `--quiet` shows none.
#[test]
fn progress_on_a_terminal() {
    let has_script = Command::new("script")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !has_script {
        eprintln!("note: `script` is not installed; skipping the terminal progress check");
        return;
    }
    let env = TestEnv::new();
    env.write("p.txt", points(200_000));
    let bin = env!("CARGO_BIN_EXE_tessera");
    let transcript = |extra: &str| {
        let out = Command::new("script")
            .args([
                "-qefc",
                &format!("{bin} triangulate p.txt -o t.json{extra}"),
                "/dev/null",
            ])
            .env("TESSERA_PROGRESS_AFTER_MS", "0")
            .current_dir(&env.dir)
            .stdin(Stdio::null())
            .output()
            .expect("script runs");
        assert!(out.status.success(), "{out:?}");
        String::from_utf8_lossy(&out.stdout).into_owned()
    };
    let shown = transcript("");
    for phase in [
        "reading p.txt",
        "triangulating 200001 points",
        "writing t.json",
    ] {
        assert!(shown.contains(phase), "{phase:?} not in {shown:?}");
    }
    assert!(shown.contains("note: wrote t.json"), "{shown:?}");
    let quiet = transcript(" --quiet");
    assert!(quiet.trim().is_empty(), "{quiet:?}");
}

/// The GeoJSON of a triangulation is formatted on `--threads` threads: the same bytes for
/// every count.
#[test]
fn triangulation_geojson_is_the_same_for_every_thread_count() {
    let env = TestEnv::new();
    let input = env.write("p.txt", points(30_000));
    let p = input.to_str().expect("utf-8 path");
    let mut outputs = Vec::new();
    for threads in ["1", "2", "3", "8"] {
        let name = format!("t{threads}.geojson");
        let r = env.run(&["triangulate", p, "--threads", threads, "-q", "-o", &name]);
        assert_eq!(r.code, 0, "{r:?}");
        outputs.push(env.read(&name));
    }
    assert!(outputs.windows(2).all(|w| w[0] == w[1]));
    let g: Value = serde_json::from_str(&outputs[0]).expect("geojson");
    let features = g["features"].as_array().expect("features");
    // 2n − 2 − h triangles of the 30000 distinct points, then the points.
    assert!(
        features.len() > 59_900 && features.len() < 60_000,
        "{}",
        features.len()
    );
    let ks: Vec<u64> = features[..features.len() - 1]
        .iter()
        .map(|f| f["properties"]["triangle"].as_u64().expect("index"))
        .collect();
    assert!(ks.iter().enumerate().all(|(i, &k)| k == i as u64));
}
