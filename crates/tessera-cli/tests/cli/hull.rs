//! `tessera hull` results: degenerate inputs, duplicates, algorithms, notes, big-input pictures.

use crate::harness::{vertices, TestEnv};

const ALGORITHMS: [&str; 9] = [
    "gift-wrap",
    "graham",
    "monotone",
    "divide-conquer",
    "quickhull",
    "chan",
    "akl-toussaint",
    "melkman",
    "auto",
];

#[test]
fn every_algorithm_is_accepted_and_agrees() {
    let env = TestEnv::new();
    // A small grid with duplicates: degenerate on purpose.
    let mut text = String::new();
    for i in 0..5 {
        for j in 0..5 {
            text += &format!("{i} {j}\n");
        }
    }
    text += "4 4\n0 0\n";
    env.write("grid.txt", &text);
    for alg in ALGORITHMS {
        let v = env
            .run(&["hull", "grid.txt", "-q", "--algorithm", alg])
            .json();
        assert_eq!(vertices(&v), [0, 20, 24, 4], "{alg}");
        assert_eq!(
            v["duplicates"],
            serde_json::json!([[25, 24], [26, 0]]),
            "{alg}"
        );
        let v = env
            .run(&["hull", "grid.txt", "-q", "-a", alg, "--keep-collinear"])
            .json();
        assert_eq!(vertices(&v).len(), 16, "{alg}: every boundary grid point");
    }
}

#[test]
fn degenerate_inputs() {
    let env = TestEnv::new();
    env.write("line.txt", "3 3\n1 1\n2 2\n0 0\n");
    assert_eq!(vertices(&env.run(&["hull", "line.txt"]).json()), [3, 0]);
    env.write("same.txt", "1 1\n1 1\n1 1\n");
    let v = env.run(&["hull", "same.txt", "-q"]).json();
    assert_eq!(vertices(&v), [0]);
    assert_eq!(v["duplicates"], serde_json::json!([[1, 0], [2, 0]]));
    env.write("tiny.txt", "1e-100 1e-100\n2e-100 1e-100\n1e-100 2e-100\n");
    assert_eq!(vertices(&env.run(&["hull", "tiny.txt"]).json()), [0, 1, 2]);
    env.write("huge.txt", "-1e150 -1e150\n1e150 -1e150\n0 1e150\n0 0\n");
    assert_eq!(vertices(&env.run(&["hull", "huge.txt"]).json()), [0, 1, 2]);
    // Pictures of degenerate sets are still well-formed.
    for f in ["line.txt", "same.txt", "tiny.txt", "huge.txt"] {
        let r = env.run(&["hull", f, "--format", "svg", "-q"]);
        assert!(
            r.stdout.starts_with("<svg") && !r.stdout.contains("NaN"),
            "{f}"
        );
    }
}

#[test]
fn duplicates_are_reported_once_on_stderr() {
    let env = TestEnv::new();
    env.write("d.txt", "x y\n0 0\n1 0\n0 1\n0 0\n-0 0\n");
    let r = env.run(&["hull", "d.txt"]);
    let v = r.json();
    assert_eq!(v["duplicates"], serde_json::json!([[3, 0], [4, 0]]));
    let notes: Vec<&str> = r.stderr.lines().collect();
    assert_eq!(notes.len(), 1, "{r:?}");
    assert!(
        notes[0].contains(
            "d.txt: 2 duplicate points (first: point 3 at line 5 repeats point 0 at line 2)"
        ),
        "{r:?}"
    );
    let r = env.run(&["hull", "d.txt", "--quiet"]);
    assert!(r.stderr.is_empty(), "{r:?}");
}

#[test]
fn count_line_mismatch_is_a_note() {
    let env = TestEnv::new();
    env.write("r.txt", "2 rbox 4 D2\n4\n0 0\n1 0\n0 1\n");
    let r = env.run(&["hull", "r.txt"]);
    assert_eq!(vertices(&r.json()), [0, 1, 2]);
    assert!(
        r.stderr
            .contains("r.txt:2: the count line says 4 points but 3 were read"),
        "{r:?}"
    );
}

#[test]
fn big_input_gives_a_usable_picture() {
    let env = TestEnv::new();
    // 100 000 points on a spiral-ish deterministic pattern.
    let mut text = String::with_capacity(2_000_000);
    let mut s: u64 = 12345;
    for _ in 0..100_000 {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let x = (s >> 11) as f64 / (1u64 << 53) as f64;
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let y = (s >> 11) as f64 / (1u64 << 53) as f64;
        text += &format!("{x} {y}\n");
    }
    env.write("big.txt", &text);
    let r = env.run(&["hull", "big.txt", "-o", "big.svg"]);
    assert_eq!(r.code, 0, "{r:?}");
    assert!(r.stderr.contains("wrote big.svg"), "{r:?}");
    let svg = env.read("big.svg");
    assert!(svg.contains("100000 points (20000 drawn: a seeded sample)"));
    assert!(svg.len() < 2_000_000, "{} bytes", svg.len());
}

#[test]
fn measures_in_json_geojson_and_svg() {
    let env = TestEnv::new();
    env.write("sq.txt", "0 0\n4 0\n4 3\n0 3\n1 1\n1 1.5\n");
    let v = env.run(&["hull", "sq.txt", "--measures", "-q"]).json();
    let m = &v["measures"];
    assert_eq!(m["area"], 12.0);
    assert_eq!(m["perimeter"], 14.0);
    assert_eq!(m["diameter"]["length"], 5.0);
    assert_eq!(m["width"], 3.0);
    assert_eq!(m["min_area_rect"]["area"], 12.0);
    assert_eq!(m["min_area_rect"]["corners"].as_array().unwrap().len(), 4);
    assert_eq!(m["closest_pair"]["pair"], serde_json::json!([4, 5]));
    assert_eq!(m["closest_pair"]["distance"], 0.5);
    let r = env.run(&["hull", "sq.txt", "--measures", "--format", "geojson"]);
    let g: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(g["features"][1]["properties"]["type"], "diameter");
    let r = env.run(&["hull", "sq.txt", "--measures", "--format", "svg"]);
    assert!(r.stdout.contains("diameter 5") && r.stdout.contains("min-area rectangle"));
}

/// Plain adaptive predicates under/overflow near 1e-300 and 1e300; ours stay exact.
#[test]
fn extreme_scales() {
    let env = TestEnv::new();
    env.write("tiny.txt", "1e-300 1e-300\n2e-300 1e-300\n1e-300 2e-300\n");
    assert_eq!(vertices(&env.run(&["hull", "tiny.txt"]).json()), [0, 1, 2]);
    env.write("huge.txt", "-1e300 -1e300\n1e300 -1e300\n0 1e300\n0 0\n");
    assert_eq!(vertices(&env.run(&["hull", "huge.txt"]).json()), [0, 1, 2]);
}
