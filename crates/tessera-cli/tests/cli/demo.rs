//! `tessera demo` writes its pictures (hull and measures, Delaunay coloured by angle, Voronoi
//! cells clipped to the hull, the spanning tree) into one folder and says where.

use crate::harness::TestEnv;

const FILES: [&str; 5] = [
    "delaunay.svg",
    "emst.svg",
    "hull.json",
    "hull.svg",
    "voronoi.svg",
];

/// A whole SVG document: one root element, opened once and closed at the end.
fn assert_svg(name: &str, svg: &str) {
    assert!(
        svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""),
        "{name}"
    );
    assert_eq!(svg.matches("<svg").count(), 1, "{name}");
    assert!(svg.trim_end().ends_with("</svg>"), "{name}");
    assert!(!svg.contains("NaN") && !svg.contains("inf"), "{name}");
}

#[test]
fn demo_writes_every_picture_into_one_folder() {
    let env = TestEnv::new();
    let r = env.run(&["demo"]);
    assert_eq!(r.code, 0, "{r:?}");
    assert!(r.stdout.is_empty(), "{r:?}");
    // One note per file written, then the summary and the folder.
    for f in FILES {
        assert!(
            r.stderr
                .contains(&format!("note: wrote tessera-demo/{f}: ")),
            "{f}: {r:?}"
        );
    }
    assert!(
        r.stderr
            .contains("note: ukraine.json: 874 points (867 distinct), 17 hull vertices"),
        "{r:?}"
    );
    assert!(
        r.stderr.contains("note: the pictures are in tessera-demo"),
        "{r:?}"
    );
    assert_eq!(r.stderr.lines().count(), FILES.len() + 2, "{r:?}");
    assert_eq!(env.listing(), ["tessera-demo"]);
    let mut listed: Vec<String> = std::fs::read_dir(env.path("tessera-demo"))
        .expect("the folder")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    listed.sort();
    assert_eq!(listed, FILES);
    let read = |f: &str| env.read(&format!("tessera-demo/{f}"));

    let hull = read("hull.svg");
    assert_svg("hull.svg", &hull);
    assert!(hull.contains("class=\"hull\"") && hull.contains("class=\"hull-vertices\""));
    assert_eq!(
        hull.matches("class=\"overlay\"").count(),
        2,
        "diameter and rectangle"
    );
    assert!(hull.contains(">diameter 319.412<"));
    let v: serde_json::Value = serde_json::from_str(&read("hull.json")).expect("json");
    assert_eq!(v["points"], 874);
    assert_eq!(v["vertices"].as_array().map(Vec::len), Some(17));
    assert_eq!(v["duplicates"].as_array().map(Vec::len), Some(7));
    assert!(v["measures"]["area"].as_f64().is_some_and(|a| a > 0.0));

    let del = read("delaunay.svg");
    assert_svg("delaunay.svg", &del);
    // Every triangle filled on the angle ramp, with its legend.
    assert!(del.contains("class=\"triangles\"") && del.contains("angle-ramp"));
    assert!(del.contains("874 points, 1711 triangles, 21 hull vertices"));
    assert_eq!(del.matches("<path d=").count(), 1711);

    let vor = read("voronoi.svg");
    assert_svg("voronoi.svg", &vor);
    assert!(vor.contains("class=\"cells\"") && vor.contains("class=\"outline\""));
    // One cell per distinct site.
    assert_eq!(vor.matches("<title>site ").count(), 867);
    assert!(vor.contains("867 Voronoi cells clipped to the convex hull"));

    let tree = read("emst.svg");
    assert_svg("emst.svg", &tree);
    assert!(tree.contains("class=\"edges\""));
    // The data README's EMST length for the 867 distinct points.
    assert!(tree.contains("minimum spanning tree, length 3934.125711"));
    assert!(tree.contains("874 points, 873 edges"));
}

#[test]
fn demo_folder_choice_and_errors() {
    let env = TestEnv::new();
    // -o names the folder (created, parents too); --dir is the old spelling.
    let r = env.run(&["demo", "-o", "pics/today", "-q"]);
    assert_eq!(r.code, 0, "{r:?}");
    assert!(r.stderr.is_empty(), "--quiet: {r:?}");
    assert!(env.path("pics/today/voronoi.svg").exists());
    std::fs::create_dir(env.path("old")).expect("a folder");
    assert_eq!(env.run(&["demo", "--dir", "old", "-q"]).code, 0);
    assert!(env.path("old/hull.svg").exists());
    // Run twice into one folder: the files are replaced.
    assert_eq!(env.run(&["demo", "--dir", "old", "-q"]).code, 0);
    // A file where the folder should be.
    env.write("taken", "x");
    env.run(&["demo", "-o", "taken"])
        .fails(2, "\"taken\" exists and is not a folder");
}
