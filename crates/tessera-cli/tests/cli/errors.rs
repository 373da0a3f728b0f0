//! Every error is one line naming the place and what to do, with the documented exit code.

use crate::harness::{binary_ply, TestEnv};

#[test]
fn bad_numbers_and_columns_name_the_line() {
    let env = TestEnv::new();
    env.write("p.txt", "0 0\n1 0\n# c\n1.2.3 4\n");
    env.run(&["hull", "p.txt"]).fails(
        1,
        "error: p.txt:4: cannot parse \"1.2.3\" as a number — fix the line or remove it",
    );
    env.write("nan.txt", "x y\n0 0\n1 0\n0 NaN\n");
    env.run(&["hull", "nan.txt"]).fails(
        1,
        "nan.txt:4: point 2 at line 4 has a NaN coordinate — fix or remove that point",
    );
    env.write("inf.csv", "0,0\n1,inf\n");
    env.run(&["hull", "inf.csv"])
        .fails(1, "inf.csv:2: point 1 at line 2 has an infinite coordinate");
    env.write("cols.txt", "0 0\n1 1 1\n");
    env.run(&["hull", "cols.txt"]).fails(
        1,
        "cols.txt:2: found 3 values, but the first point (line 1) has 2",
    );
    env.write("one.txt", "0 0\n5\n");
    env.run(&["hull", "one.txt"])
        .fails(1, "one.txt:2: found 1 value,");
}

#[test]
fn empty_and_missing_files() {
    let env = TestEnv::new();
    env.write("empty.txt", "");
    env.run(&["hull", "empty.txt"])
        .fails(1, "empty.txt: no points found");
    env.write("comments.txt", "# only\n\n");
    env.run(&["hull", "comments.txt"])
        .fails(1, "comments.txt: no points found");
    env.write("empty.geojson", "");
    env.run(&["hull", "empty.geojson"])
        .fails(1, "the file is empty");
    env.write("empty.ply", "");
    env.run(&["hull", "empty.ply"])
        .fails(1, "empty.ply: the file is empty");
    env.run(&["hull", "nope.txt"]).fails(
        1,
        "nope.txt: cannot open the input: no such file or directory",
    );
    env.run_stdin(&["hull"], Some(b""))
        .fails(1, "<stdin>: no points found");
}

#[test]
fn truncated_binary_ply_names_the_byte() {
    let env = TestEnv::new();
    let pts = [
        [0.0f32, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
    ];
    let bytes = binary_ply(&pts, &[[0, 1, 2]], false);
    let header = bytes.len() - 4 * 20 - 13;
    env.write("cut.ply", &bytes[..header + 30]);
    env.run(&["hull", "cut.ply"]).fails(
        1,
        &format!(
            "cut.ply: byte {}: truncated binary PLY: vertex 1 of 4 is cut off — the file is incomplete",
            header + 28
        ),
    );
    let mut nan = binary_ply(&pts, &[], true);
    let at = nan.len() - 20 + 4; // vertex 3, y
    nan[at..at + 4].copy_from_slice(&f32::NAN.to_be_bytes());
    env.write("nan.ply", &nan);
    env.run(&["hull", "nan.ply"]).fails(1, "point 3 at byte");
}

#[test]
fn unwritable_output_leaves_nothing() {
    let env = TestEnv::new();
    env.write("p.txt", "0 0\n1 0\n0 1\n");
    // The destination is a directory: the final rename fails after the data was written.
    std::fs::create_dir(env.path("out.json")).unwrap();
    std::fs::write(env.path("out.json/keep"), "x").unwrap();
    let before = env.listing();
    env.run(&["hull", "p.txt", "-o", "out.json"])
        .fails(1, "out.json: cannot write the output file");
    assert_eq!(
        env.listing(),
        before,
        "no temporary or partial file remains"
    );
    // A missing folder is refused before any work.
    env.run(&["hull", "p.txt", "-o", "no/such/dir/h.json"])
        .fails(2, "the output folder \"no/such/dir\" does not exist");
    // A failed input leaves an existing output untouched.
    env.write("h.json", "old");
    env.write("bad.txt", "0 0\nx\n");
    assert_eq!(env.run(&["hull", "bad.txt", "-o", "h.json"]).code, 1);
    assert_eq!(env.read("h.json"), "old");
}

#[test]
fn usage_errors_exit_2() {
    let env = TestEnv::new();
    env.write("p.txt", "0 0\n1 0\n0 1\n");
    env.run(&["hull", "p.txt", "-o", "h.dat"])
        .fails(2, "cannot tell the output format from \"h.dat\"");
    env.run(&["hull", "p.txt", "--facets"])
        .fails(2, "--facets needs --3d");
    env.run(&["hull", "p.txt", "--algorithm", "incremental"])
        .fails(2, "--algorithm incremental is a 3D algorithm");
    env.run(&["hull", "p.txt", "--3d", "--algorithm", "graham"])
        .fails(2, "--algorithm graham is a 2D algorithm");
    env.run(&["hull", "p.txt", "--3d", "--format", "geojson"])
        .fails(2, "geojson output is 2D only");
    env.run(&["hull", "p.txt", "-o", "p.txt", "--format", "json"])
        .fails(2, "is the input file");
    let r = env.run(&["hull", "p.txt", "--no-such-flag"]);
    assert_eq!(r.code, 2, "{r:?}");
    let r = env.run(&["hull", "p.txt", "--algorithm", "bogo"]);
    assert_eq!(r.code, 2, "{r:?}");
}

#[test]
fn three_d_hull_of_2d_points_is_an_input_error() {
    let env = TestEnv::new();
    env.write("p.txt", "0 0\n1 0\n0 1\n");
    env.run(&["hull", "p.txt", "--3d"]).fails(
        1,
        "--3d needs x y z points, but the file has 2 coordinates per point",
    );
}

#[test]
fn help_has_examples_and_exit_codes() {
    let env = TestEnv::new();
    for args in [&["--help"][..], &["hull", "--help"], &["demo", "--help"]] {
        let r = env.run(args);
        assert_eq!(r.code, 0, "{r:?}");
        assert!(r.stdout.contains("Examples:"), "{args:?}: {}", r.stdout);
        assert!(r.stdout.contains("Exit codes: 0"), "{args:?}");
    }
    let r = env.run(&["hull", "--help"]);
    for alg in [
        "gift-wrap",
        "akl-toussaint",
        "melkman",
        "incremental",
        "--keep-collinear",
        "--3d",
    ] {
        assert!(r.stdout.contains(alg), "{alg}");
    }
    let r = env.run(&[]);
    assert_eq!(r.code, 2, "no command is a usage error: {r:?}");
}
