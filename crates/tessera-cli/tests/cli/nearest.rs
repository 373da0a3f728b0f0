//! `tessera nearest`: answers equal the library's brute-force-checked `Sites`, k lists with
//! distances, sites within a radius (alone and with -k), stdin queries, pictures, the same
//! bytes for every thread count, and one-line errors naming the file and line.

use crate::harness::TestEnv;
use serde_json::json;

#[test]
fn nearest_and_k_nearest() {
    let env = TestEnv::new();
    let sites = env.write("s.txt", "0 0\n10 0\n0 10\n10 10\n5 5\n10 0\n");
    let queries = env.write("q.txt", "9 1\n5 0\n4 4\n100 100\n");
    let (s, q) = (
        sites.to_str().expect("utf-8"),
        queries.to_str().expect("utf-8"),
    );
    let v = env.run(&["nearest", s, q]).json();
    assert_eq!(v["type"], "nearest");
    assert_eq!(v["k"], 1);
    // (5, 0) is equidistant from 0, 1 and 4: the smallest index; site 5 repeats site 1.
    assert_eq!(v["nearest"], json!([1, 0, 4, 3]));
    // k = 1 keeps its flat layout: one distance per query.
    assert_eq!(
        v["distances"],
        json!([2f64.sqrt(), 5.0, 2f64.sqrt(), 90f64.hypot(90.0)])
    );
    let v = env.run(&["nearest", s, q, "-k", "3"]).json();
    assert_eq!(v["k"], 3);
    assert_eq!(v["nearest"][2], json!([4, 0, 1]));
    assert_eq!(v["nearest"][1], json!([0, 1, 4]));
    assert_eq!(v["distances"][1], json!([5.0, 5.0, 5.0]));
    assert_eq!(
        v["distances"][2],
        json!([2f64.sqrt(), 32f64.sqrt(), 52f64.sqrt()])
    );
    // More than there are distinct sites: the five distinct ones.
    let v = env.run(&["nearest", s, q, "-k", "9"]).json();
    assert_eq!(v["nearest"][0].as_array().map(Vec::len), Some(5));
    let piped = env.run_stdin(&["nearest", s, "-"], Some(b"9 1\n")).json();
    assert_eq!(piped["nearest"], json!([1]));
    env.run(&["nearest", s, q, "-q", "-o", "map.svg"]);
    assert!(env.read("map.svg").contains("nearest site"));
    env.run(&["nearest", s, q, "-q", "-o", "map.geojson"]);
    let g: serde_json::Value =
        serde_json::from_str(&env.read("map.geojson")).expect("valid geojson");
    assert_eq!(g["features"][0]["geometry"]["type"], "MultiLineString");
    assert_eq!(
        g["features"][0]["properties"]["nearest"],
        json!([[1], [0], [4], [3]])
    );
    assert_eq!(g["features"][0]["properties"]["distances"][1], json!([5.0]));
}

#[test]
fn sites_within_a_radius() {
    let env = TestEnv::new();
    let sites = env.write("s.txt", "0 0\n10 0\n0 10\n10 10\n5 5\n10 0\n-0.3 -0.4\n");
    let queries = env.write("q.txt", "9 1\n5 0\n4 4\n100 100\n0 0\n");
    let (s, q) = (
        sites.to_str().expect("utf-8"),
        queries.to_str().expect("utf-8"),
    );
    let v = env.run(&["nearest", s, q, "--radius", "5"]).json();
    assert_eq!(v["type"], "nearest");
    assert_eq!(v["radius"], 5.0);
    assert!(v.get("k").is_none(), "{v}");
    // (5, 0) has three sites at distance exactly 5: the closed disk holds them all, by index.
    assert_eq!(v["within"], json!([[1], [0, 1, 4], [4], [], [0, 6]]));
    assert_eq!(v["distances"][1], json!([5.0, 5.0, 5.0]));
    assert_eq!(v["distances"][3], json!([]));
    // 0.3² + 0.4² of the doubles is a little above 0.25: (-0.3, -0.4) is not within 0.5 of
    // the origin, decided exactly (a rounded square would say it is).
    let v = env.run(&["nearest", s, q, "--radius", "0.5"]).json();
    assert_eq!(v["within"][4], json!([0]));
    // With -k: at most the k nearest of those within the radius.
    let v = env
        .run(&["nearest", s, q, "--radius", "5", "-k", "2"])
        .json();
    assert_eq!(v["k"], 2);
    assert_eq!(v["within"], json!([[1], [0, 1], [4], [], [0, 6]]));
    env.run(&["nearest", s, q, "--radius", "6", "-q", "-o", "r.geojson"]);
    let g: serde_json::Value = serde_json::from_str(&env.read("r.geojson")).expect("geojson");
    assert_eq!(g["features"][0]["properties"]["within"][3], json!([]));
    assert_eq!(g["features"][0]["properties"]["radius"], 6.0);
    env.run(&["nearest", s, q, "--radius", "6", "-q", "-o", "r.svg"]);
    assert!(env.read("r.svg").contains("every site within 6"));
    for bad in ["-1", "nan", "inf", "x"] {
        env.run(&["nearest", s, q, "--radius", bad])
            .fails(2, "--radius");
    }
}

#[test]
fn every_thread_count_writes_the_same_bytes() {
    // Enough sites for the parallel triangulation to split (> 2^16) and enough queries for
    // many pieces of the parallel batches.
    let env = TestEnv::new();
    let mut x = 88172645463325252u64;
    let mut next = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut sites = String::new();
    for i in 0..70_000 {
        // A few exact duplicates and grid points among uniform ones.
        if i % 1000 == 0 {
            sites.push_str("0.5 0.5\n");
        } else {
            sites.push_str(&format!("{} {}\n", next(), next()));
        }
    }
    let mut queries = String::new();
    for _ in 0..30_000 {
        queries.push_str(&format!("{} {}\n", next() * 1.2 - 0.1, next() * 1.2 - 0.1));
    }
    let s = env.write("s.txt", sites);
    let q = env.write("q.txt", queries);
    let (s, q) = (s.to_str().expect("utf-8"), q.to_str().expect("utf-8"));
    for extra in [
        &[][..],
        &["-k", "6"],
        &["--radius", "0.004"],
        &["-k", "3", "--radius", "0.003"],
    ] {
        let mut outputs = Vec::new();
        for threads in [None, Some("1"), Some("2"), Some("3"), Some("4")] {
            let mut args = vec!["nearest", s, q, "-q"];
            args.extend_from_slice(extra);
            if let Some(t) = threads {
                args.extend(["--threads", t]);
            }
            let run = env.run(&args);
            assert_eq!(run.code, 0, "{run:?}");
            outputs.push(run.stdout);
        }
        assert!(
            outputs.windows(2).all(|w| w[0] == w[1]),
            "{extra:?}: the same output for every thread count"
        );
    }
}

#[test]
fn errors_are_one_line() {
    let env = TestEnv::new();
    let sites = env.write("s.txt", "0 0\n1 0\n");
    let bad = env.write("q.txt", "0 0\nnan 2\n");
    let (s, b) = (sites.to_str().expect("utf-8"), bad.to_str().expect("utf-8"));
    env.run(&["nearest", s, b]).fails(1, "q.txt:2");
    env.run(&["nearest", s, b, "--radius", "1"])
        .fails(1, "q.txt:2");
    env.run(&["nearest", s, b, "-k", "0"]).fails(2, "");
    env.run(&["nearest", s, b, "--threads", "0"])
        .fails(2, "--threads");
    env.run(&["nearest", "missing.txt", b])
        .fails(1, "missing.txt");
    let empty = env.write("e.txt", "");
    env.run(&["nearest", empty.to_str().expect("utf-8"), s])
        .fails(1, "e.txt");
    env.run(&["nearest", s, s, "-o", "x.off"]).fails(2, "");
}
