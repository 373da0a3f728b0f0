//! `tessera fracture`: the pieces tile the object (json areas), the OBJ has one closed object
//! per piece whose volumes add up to the extruded object, real polygon outlines work, and bad
//! parameters give one line.

use crate::harness::{shared_data, TestEnv};

#[test]
fn pieces_tile_the_box_and_extrude_to_obj() {
    let env = TestEnv::new();
    let args = [
        "fracture",
        "--box",
        "0,0,40,20",
        "--impact",
        "12,8",
        "--radius",
        "5",
    ];
    let v = env.run(&args).json();
    assert_eq!(v["type"], "fracture");
    assert_eq!(v["sites"].as_array().map(|s| s.len()), Some(190));
    let pieces = v["pieces"].as_array().expect("pieces");
    let area: f64 = pieces
        .iter()
        .map(|p| p["area"].as_f64().expect("area"))
        .sum();
    assert!((area - 800.0).abs() < 1e-9, "{area}");
    let mut with_obj = args.to_vec();
    with_obj.extend(["--height", "2", "-o", "glass.obj"]);
    env.run(&with_obj);
    let obj = env.read("glass.obj");
    let objects = obj.lines().filter(|l| l.starts_with("o piece_")).count();
    assert_eq!(objects, pieces.len());
    // The signed volume of all faces: the extruded box.
    let verts: Vec<[f64; 3]> = obj
        .lines()
        .filter_map(|l| l.strip_prefix("v "))
        .map(|l| {
            let c: Vec<f64> = l.split(' ').map(|x| x.parse().expect("number")).collect();
            [c[0], c[1], c[2]]
        })
        .collect();
    let vol: f64 = obj
        .lines()
        .filter_map(|l| l.strip_prefix("f "))
        .map(|l| {
            let i: Vec<usize> = l
                .split(' ')
                .map(|x| x.parse::<usize>().expect("index") - 1)
                .collect();
            let [a, b, c] = [verts[i[0]], verts[i[1]], verts[i[2]]];
            (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0]))
                / 6.0
        })
        .sum();
    assert!((vol - 1600.0).abs() < 1e-6, "{vol}");
    let mut svg_args = args.to_vec();
    svg_args.extend(["-o", "glass.svg"]);
    env.run(&svg_args);
    assert!(env.read("glass.svg").contains("class=\"cells\""));
}

#[test]
fn a_real_outline_with_a_hole() {
    let Some(za) = shared_data("naturalearth/derived/south_africa_with_lesotho_hole.json") else {
        return;
    };
    let env = TestEnv::new();
    let z = za.to_str().expect("utf-8 path");
    let v = env
        .run(&[
            "fracture",
            z,
            "--impact",
            "28,-26",
            "--radius",
            "2",
            "-q",
            "-o",
            "za.geojson",
        ])
        .stdout
        .clone();
    assert!(v.is_empty());
    let g: serde_json::Value = serde_json::from_str(&env.read("za.geojson")).expect("geojson");
    assert!(g["features"].as_array().map(|f| f.len()).unwrap_or(0) >= 150);
}

#[test]
fn errors_are_one_line() {
    let env = TestEnv::new();
    env.run(&[
        "fracture", "--box", "0,0,1", "--impact", "0,0", "--radius", "1",
    ])
    .fails(2, "--box");
    env.run(&[
        "fracture", "--box", "0,0,1,1", "--impact", "0", "--radius", "1",
    ])
    .fails(2, "--impact");
    env.run(&[
        "fracture", "--box", "0,0,1,1", "--impact", "0,0", "--radius", "-1",
    ])
    .fails(2, "--radius");
    env.run(&[
        "fracture", "--box", "0,0,1,1", "--impact", "0,0", "--radius", "1", "-o", "p.ply",
    ])
    .fails(2, "obj");
    env.run(&[
        "fracture", "--box", "0,0,1,1", "--impact", "0,0", "--radius", "1", "--dense", "0",
        "--sparse", "1",
    ])
    .fails(1, "too few");
    let pts = env.write("pts.txt", "0 0\n1 1\n");
    env.run(&[
        "fracture",
        pts.to_str().expect("utf-8 path"),
        "--impact",
        "0,0",
        "--radius",
        "1",
    ])
    .fails(1, "one polygon");
}

/// Surprising parameters: a zero or negative radius is refused (every dense site would be
/// the impact point), an impact outside the object is a warning and a result for the part
/// inside, and a bad outline is named.
#[test]
fn radius_zero_is_refused_and_an_impact_outside_is_a_warning() {
    let env = TestEnv::new();
    for r in ["0", "-0", "-2", "inf"] {
        env.run(&[
            "fracture", "--box", "0,0,4,4", "--impact", "1,1", "--radius", r,
        ])
        .fails(
            2,
            &format!(
                "--radius {}: the dense zone around the impact needs a radius > 0",
                r.parse::<f64>().unwrap_or(f64::NAN)
            ),
        );
    }
    // Outside, near the box: pieces anyway, and a note saying why they are few and large.
    let r = env.run(&[
        "fracture", "--box", "0,0,4,4", "--impact", "5,2", "--radius", "2", "--dense", "50",
        "--sparse", "10",
    ]);
    assert_eq!(r.code, 0, "{r:?}");
    assert!(
        r.stderr.contains(
            "note: the impact point (5, 2) is outside the box: only the part of its dense zone \
             (radius 2) inside is shattered"
        ),
        "{r:?}"
    );
    let v: serde_json::Value = serde_json::from_str(&r.stdout).expect("json");
    let sites = v["sites"].as_array().expect("sites");
    assert!(sites.len() > 10, "{v}");
    assert!(sites
        .iter()
        .all(|p| p[0].as_f64().is_some_and(|x| (0.0..=4.0).contains(&x))));
    // Inside: no note; --quiet silences the one outside.
    let r = env.run(&[
        "fracture", "--box", "0,0,4,4", "--impact", "1,1", "--radius", "1",
    ]);
    assert_eq!(r.code, 0, "{r:?}");
    assert!(!r.stderr.contains("outside"), "{r:?}");
    let r = env.run(&[
        "fracture", "--box", "0,0,4,4", "--impact", "5,2", "--radius", "2", "-q",
    ]);
    assert!(r.code == 0 && r.stderr.is_empty(), "{r:?}");
    // A bow-tie outline: the polygon refusal names the crossing, with its hint.
    let bow = env.write(
        "bow.geojson",
        r#"{"type": "Polygon", "coordinates": [[[0, 0], [2, 2], [2, 0], [0, 2], [0, 0]]]}"#,
    );
    env.run(&[
        "fracture",
        bow.to_str().expect("utf-8 path"),
        "--impact",
        "1,1",
        "--radius",
        "1",
    ])
    .fails(
        1,
        "outline: polygon not simple: ring 0 edge 0→1 crosses ring 0 edge 2→3 at about (1, 1) — fix the polygon where the edges cross",
    );
}
