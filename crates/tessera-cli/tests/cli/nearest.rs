//! `tessera nearest`: answers equal the library's brute-force-checked `Sites`, k lists,
//! stdin queries, pictures, and one-line errors naming the file and line.

use crate::harness::TestEnv;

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
    assert_eq!(v["nearest"], serde_json::json!([1, 0, 4, 3]));
    let v = env.run(&["nearest", s, q, "-k", "3"]).json();
    assert_eq!(v["nearest"][2], serde_json::json!([4, 0, 1]));
    let piped = env.run_stdin(&["nearest", s, "-"], Some(b"9 1\n")).json();
    assert_eq!(piped["nearest"], serde_json::json!([1]));
    env.run(&["nearest", s, q, "-q", "-o", "map.svg"]);
    assert!(env.read("map.svg").contains("nearest site"));
    env.run(&["nearest", s, q, "-q", "-o", "map.geojson"]);
    assert!(env.read("map.geojson").contains("MultiLineString"));
}

#[test]
fn errors_are_one_line() {
    let env = TestEnv::new();
    let sites = env.write("s.txt", "0 0\n1 0\n");
    let bad = env.write("q.txt", "0 0\nnan 2\n");
    let (s, b) = (sites.to_str().expect("utf-8"), bad.to_str().expect("utf-8"));
    env.run(&["nearest", s, b]).fails(1, "q.txt:2");
    env.run(&["nearest", s, b, "-k", "0"]).fails(2, "");
    env.run(&["nearest", "missing.txt", b])
        .fails(1, "missing.txt");
    let empty = env.write("e.txt", "");
    env.run(&["nearest", empty.to_str().expect("utf-8"), s])
        .fails(1, "e.txt");
}
