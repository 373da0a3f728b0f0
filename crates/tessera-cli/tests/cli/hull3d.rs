//! `tessera hull --3d`.

use crate::harness::{binary_ply, shared_data, vertices, TestEnv};

const CUBE_PLUS_CENTRE: [[f32; 3]; 9] = [
    [0.0, 0.0, 0.0],
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [1.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [1.0, 0.0, 1.0],
    [0.0, 1.0, 1.0],
    [1.0, 1.0, 1.0],
    [0.5, 0.5, 0.5],
];

#[test]
fn cube_every_format() {
    let env = TestEnv::new();
    env.write("cube.ply", binary_ply(&CUBE_PLUS_CENTRE, &[], false));
    for alg in ["auto", "incremental", "divide-conquer"] {
        let v = env.run(&["hull", "cube.ply", "--3d", "-a", alg]).json();
        assert_eq!(v["dimension"], 3);
        assert_eq!(vertices(&v), [0, 1, 2, 3, 4, 5, 6, 7], "{alg}");
        assert_eq!(v["faces"].as_array().unwrap().len(), 12, "{alg}");
    }
    let v = env.run(&["hull", "cube.ply", "--3d", "--facets"]).json();
    assert_eq!(v["facets"].as_array().unwrap().len(), 6);
    for ext in ["off", "obj", "ply"] {
        let name = format!("h.{ext}");
        assert_eq!(
            env.run(&["hull", "cube.ply", "--3d", "--facets", "-o", &name])
                .code,
            0
        );
        let v = env.run(&["hull", &name, "--3d"]).json();
        assert_eq!(vertices(&v).len(), 8, "{ext}");
    }
    let r = env.run(&["hull", "cube.ply", "--3d", "--format", "svg"]);
    assert!(
        r.stdout.starts_with("<svg") && r.stdout.contains("front-faces"),
        "{r:?}"
    );
}

#[test]
fn qhull_sphere_1000() {
    let Some(path) = shared_data("qhull-rbox/sphere_1000_3d.txt") else {
        return;
    };
    let env = TestEnv::new();
    let v = env.run(&["hull", path.to_str().unwrap(), "--3d"]).json();
    assert_eq!(vertices(&v).len(), 1000);
    assert_eq!(v["faces"].as_array().unwrap().len(), 1996);
}

#[test]
fn flat_input_is_a_clear_error() {
    // Holds before and after the merge: a flat set has no 3D hull.
    let env = TestEnv::new();
    env.write("flat.xyz", "0 0 0\n1 0 0\n0 1 0\n1 1 0\n");
    let r = env.run(&["hull", "flat.xyz", "--3d"]);
    r.fails(1, "flat.xyz: degenerate input");
}

#[test]
fn measures_volume_area_diameter() {
    let env = TestEnv::new();
    env.write("cube.ply", binary_ply(&CUBE_PLUS_CENTRE, &[], false));
    let v = env
        .run(&["hull", "cube.ply", "--3d", "--measures", "-q"])
        .json();
    let m = &v["measures"];
    let num = |k: &str| m[k].as_f64().unwrap_or(f64::NAN);
    assert!((num("volume") - 1.0).abs() < 1e-15, "{m}");
    assert!((num("area") - 6.0).abs() < 1e-14, "{m}");
    // The first of the four equally long space diagonals in vertex order.
    assert_eq!(m["diameter"]["pair"], serde_json::json!([0, 7]), "{m}");
    let l = m["diameter"]["length"].as_f64().unwrap_or(f64::NAN);
    assert!((l - 3f64.sqrt()).abs() < 1e-15, "{m}");
    // Without --measures there are none.
    let v = env.run(&["hull", "cube.ply", "--3d", "-q"]).json();
    assert!(v.get("measures").is_none());
    // The picture's caption and the mesh's comment carry them.
    let r = env.run(&["hull", "cube.ply", "--3d", "--measures", "--format", "svg"]);
    assert!(
        r.stdout
            .contains("volume 1, surface area 6, diameter 1.732051 (points 0-7)"),
        "{r:?}"
    );
    assert_eq!(
        env.run(&[
            "hull",
            "cube.ply",
            "--3d",
            "--measures",
            "-q",
            "-o",
            "h.off"
        ])
        .code,
        0
    );
    assert!(env.read("h.off").contains("volume 1, surface area 6"));
}

/// qhull's `qconvex s FA` volume and area of the random cube (8 digits).
#[test]
fn measures_match_qhull() {
    let Some(path) = shared_data("qhull-rbox/cube_random_1000_3d.txt") else {
        return;
    };
    let env = TestEnv::new();
    let v = env
        .run(&["hull", path.to_str().unwrap(), "--3d", "--measures", "-q"])
        .json();
    let m = &v["measures"];
    let volume = m["volume"].as_f64().unwrap_or(f64::NAN);
    let area = m["area"].as_f64().unwrap_or(f64::NAN);
    assert!((volume - 0.93680004).abs() < 1e-7, "{m}");
    assert!((area - 5.3339507).abs() < 1e-6, "{m}");
    assert_eq!(vertices(&v).len(), 73);
}
