//! The fuzz checks (`tessera_testing::fuzz`) without cargo-fuzz: every committed corpus file
//! of every target, then seeded random byte strings, so CI exercises the same contracts the
//! fuzzers assert. Crashes found by fuzzing become corpus files and named tests below.

use std::panic::{catch_unwind, resume_unwind};
use std::path::PathBuf;

use tessera_testing::fuzz::{bytes_literal, points2, points3, rings, CHECKS};
use tessera_testing::oracle_polygon::strictly_simple;
use tessera_testing::rng::Rng;

fn corpus_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/corpus")
}

/// Runs `check` on `data`, naming the input on failure (the check's own message has the points).
fn run(name: &str, what: &str, check: fn(&[u8]), data: &[u8]) {
    if let Err(e) = catch_unwind(|| check(data)) {
        eprintln!(
            "fuzz check {name} failed on {what}: {}",
            bytes_literal(data)
        );
        resume_unwind(e);
    }
}

#[test]
fn corpus_files() {
    for (name, check) in CHECKS {
        let dir = corpus_dir().join(name);
        let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
            .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
            .map(|entry| entry.map(|e| e.path()))
            .collect::<Result<_, _>>()
            .unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        files.sort();
        assert!(
            files.len() >= 10,
            "only {} corpus files for {name}",
            files.len()
        );
        for path in files {
            let data = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            run(name, &path.display().to_string(), check, &data);
        }
    }
}

/// `per_check` seeded random byte strings through every check: mostly short inputs (the
/// oracles run), every eighth long (the point caps apply).
fn random_bytes(seed: u64, per_check: usize) {
    for (k, (name, check)) in CHECKS.into_iter().enumerate() {
        let mut rng = Rng::new(seed + k as u64);
        for i in 0..per_check {
            let len = if i % 8 == 0 {
                rng.below(1024)
            } else {
                rng.below(96)
            } as usize;
            let data: Vec<u8> = (0..len).map(|_| rng.next_u64() as u8).collect();
            run(
                name,
                &format!("random input {i} of seed {seed}"),
                check,
                &data,
            );
        }
    }
}

#[test]
fn seeded_random_bytes() {
    random_bytes(0x7e55_e7a0, 500);
}

/// The same with many more inputs and a fresh seed, a poor man's fuzzer where cargo-fuzz is
/// unavailable: `TESSERA_FUZZ_SEED=7 TESSERA_FUZZ_ITERS=20000 cargo test --release -p tessera
/// --test all fuzz_replay::long -- --ignored`.
#[test]
#[ignore = "minutes; run on demand"]
fn long_random_bytes() {
    let var = |name: &str, default: u64| {
        std::env::var(name)
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(default)
    };
    random_bytes(
        var("TESSERA_FUZZ_SEED", 1),
        var("TESSERA_FUZZ_ITERS", 20_000) as usize,
    );
}

/// Bad input reaches every check's error contract: NaN and infinite coordinates (tag 13 with
/// a selector of 252 or more) and the empty input.
#[test]
fn bad_input_is_an_error_in_every_check() {
    let nan_second_point = [0, 0, 0, 5, 0, 6, 0xd0, 252, 0, 7, 0, 8, 0, 9];
    let inf_first = [0, 0, 0xd0, 253, 0, 5, 0, 6, 0, 7, 0, 8, 0, 1, 0, 2];
    for (name, check) in CHECKS {
        for data in [&[][..], &nan_second_point[..], &inf_first[..]] {
            run(name, "a bad input", check, data);
        }
    }
    let pts = points2(&nan_second_point, 8);
    assert!(pts[1][0].is_nan() && pts.len() == 3, "{pts:?}");
}

/// The corpus generator (`fuzz/gen_corpus.py`) and the decoder agree on the encoding.
#[test]
fn corpus_seeds_decode_as_generated() {
    let read = |target: &str, name: &str| {
        let path = corpus_dir().join(target).join(name);
        std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
    };
    let circle = points2(&read("delaunay", "seed_circle_r5"), 64);
    assert_eq!(circle.len(), 12);
    assert!(
        circle.iter().all(|p| p[0] * p[0] + p[1] * p[1] == 25.0),
        "{circle:?}"
    );
    let tiny = points2(&read("hull", "seed_tiny_scale"), 64);
    assert_eq!(tiny[4], [5e-324, 5e-324]);
    let cube = points3(&read("hull3d", "seed_cube"), 64);
    assert_eq!(cube.len(), 8);
    assert_eq!(cube[7], [1.0, 1.0, 1.0]);
    let huge = points3(&read("hull3d", "seed_huge_scale"), 64);
    assert_eq!(huge[7], [2f64.powi(960); 3]);
    let family = points2(&read("delaunay", "seed_family_3"), 300);
    assert_eq!(family, tessera_testing::gen2::mixed(100, 3));
    let nan = points2(&read("triangulate", "seed_nan"), 64);
    assert!(nan[2][0].is_nan() && nan[2][1] == 1.0, "{nan:?}");
}

/// Every library target's corpus directory is named in `CHECKS`, and every check has one
/// (the `read_*` corpora are the command line's readers', replayed by tessera-cli's tests).
#[test]
fn every_check_has_a_corpus() {
    let mut dirs: Vec<String> = std::fs::read_dir(corpus_dir())
        .unwrap_or_else(|e| panic!("{}: {e}", corpus_dir().display()))
        .map(|e| e.map(|e| e.file_name().to_string_lossy().into_owned()))
        .collect::<Result<Vec<_>, _>>()
        .unwrap_or_else(|e| panic!("{e}"))
        .into_iter()
        .filter(|d| !d.starts_with("read_"))
        .collect();
    dirs.sort();
    let mut names: Vec<String> = CHECKS.iter().map(|c| c.0.to_string()).collect();
    names.sort();
    assert_eq!(dirs, names);
}

/// The ring decoder's star mode (no edits) gives strictly simple polygons with the number of
/// holes its mode byte says, from every vertex byte.
#[test]
fn star_rings_are_simple_with_their_holes() {
    let mut rng = Rng::new(12);
    for i in 0..500u64 {
        let holes = (i % 5) as u8;
        // Header, mode, factor, 19 outer vertices and 5 per hole (at most 59 vertices, below
        // the cap of 64): no byte left for edits.
        let mut data = vec![(i % 8) as u8, (i / 8 % 8) as u8, 64 + holes, i as u8, 19];
        data.extend((0..38).map(|_| rng.next_u64() as u8));
        for _ in 0..holes {
            data.push(5);
            data.extend((0..10).map(|_| rng.next_u64() as u8));
        }
        let r = rings(&data, 64);
        assert_eq!(r.len(), 1 + usize::from(holes), "{}", bytes_literal(&data));
        assert!(
            strictly_simple(&r).is_ok(),
            "{:?}: {}",
            strictly_simple(&r),
            bytes_literal(&data)
        );
    }
}

// See: fuzz check `flip` (quality part), seeded random input 0 of seed 5 of the
// `replay` example (Scan triangulation of 60 decoded points): a valid counter-clockwise
// needle whose coordinates mix subnormals and 3.6e101. `quality::angles` normalises the edge
// vectors by their largest component, the subnormal differences are lost, and the three
// angles come out 0, 0, 0 instead of summing to pi. quality.rs is not this branch's file:
// ignored until it is fixed (run with `--ignored`).
#[test]
#[ignore = "quality::angles loses mixed-magnitude differences; reported to the lead"]
fn quality_angles_of_a_mixed_magnitude_needle() {
    use tessera::triangulation::{Triangulation, NONE};
    let pts = [
        [-2.9e-322, -3.5911562291235554e101],
        [5e-323, -1.93e-322],
        [-1e-323, -1.53e-322],
    ];
    assert_eq!(
        tessera::predicates::orient2d(pts[0], pts[1], pts[2]),
        tessera::predicates::Orientation::Ccw
    );
    let t = Triangulation::from_parts(3, vec![[0, 1, 2]], vec![NONE; 3], vec![0, 1, 2], vec![]);
    assert!(t.validate(&pts).is_ok());
    let sum: f64 = tessera::quality::angles(&pts, &t).iter().sum();
    assert!(
        (sum - std::f64::consts::PI).abs() < 1e-9,
        "the angles of a triangle sum to {sum}"
    );
}

// See: fuzz check `medial`, fuzz/corpus/medial/seed_star_tiny (a star polygon at scale
// 2^-1074), minimised by hand to a square of subnormals: the axis vertex (the square's
// centre, 2e-323 each way) and its radius came out NaN. Fixed: a polygon far from unit size
// is built scaled by a power of two and scaled back.
#[test]
fn medial_axis_of_a_subnormal_square_is_finite() {
    use tessera::medial::{medial_axis, Options};
    let square = vec![[0.0, 0.0], [4e-323, 0.0], [4e-323, 4e-323], [0.0, 4e-323]];
    let axis = medial_axis(std::slice::from_ref(&square), &Options::default())
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        axis.vertices().iter().flatten().all(|c| c.is_finite())
            && axis.radii().iter().all(|r| r.is_finite()),
        "vertices {:?}, radii {:?}",
        axis.vertices(),
        axis.radii()
    );
    // The centre and its radius, rounded to the subnormal grid (units of 2^-1074 ≈ 4.9e-324).
    assert!(
        axis.vertices().contains(&[2e-323, 2e-323]),
        "{:?}",
        axis.vertices()
    );
    assert!(
        axis.radii().iter().all(|&r| r > 0.0 && r <= 3e-323),
        "{:?}",
        axis.radii()
    );
    // The same square at unit size has the same axis, scaled.
    let unit: Vec<[f64; 2]> = square.iter().map(|p| p.map(|c| c / 4e-323)).collect();
    let big = medial_axis(&[unit], &Options::default()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(big.vertices().len(), axis.vertices().len());
    // And at 2^900, where squared lengths would overflow.
    let huge: Vec<[f64; 2]> = square
        .iter()
        .map(|p| p.map(|c| c / 4e-323 * 2f64.powi(900)))
        .collect();
    let far = medial_axis(&[huge], &Options::default()).unwrap_or_else(|e| panic!("{e}"));
    assert!(far.vertices().iter().flatten().all(|c| c.is_finite()));
    assert_eq!(far.vertices().len(), axis.vertices().len());
}

// See: fuzz check `fracture`, seeded random input 45 of fuzz_replay::seeded_random_bytes
// (b"\x88\x7d\x45\xb0\x8c\x6a\xef\x65\x1d": a diamond with four holes at offset 2^50, where
// the ulp is 0.25). The piece of the impact's site has an outer edge along a Voronoi edge
// that passes within an ulp of a hole's corner; its rounded end points make the edge cross
// the hole, so `Piece::extrude` (polygon::triangulate) refuses a piece documented as
// simple. fracture.rs / voronoi clipping are not this branch's files: ignored until fixed.
#[test]
#[ignore = "a fracture piece is not simple after rounding at offset 2^50; reported to the lead"]
fn fracture_piece_rounded_across_a_hole() {
    use tessera::fracture::{fracture, Impact};
    use tessera::voronoi::Region;
    let o = 1125899906842624.0; // 2^50
    let ring =
        |pts: &[[f64; 2]]| -> Vec<[f64; 2]> { pts.iter().map(|p| [p[0] + o, p[1] + o]).collect() };
    let outline = Region::polygon(&[
        ring(&[[64.0, 0.0], [0.0, 64.0], [-64.0, 0.0], [0.0, -64.0]]),
        ring(&[
            [14.0, 8.0],
            [8.0, 14.0],
            [7.0, 12.0],
            [2.0, 8.0],
            [5.0, 2.0],
            [8.0, 2.0],
        ]),
        ring(&[[-2.0, 8.0], [-8.0, 14.0], [-14.0, 8.0], [-8.0, 2.0]]),
        ring(&[[-2.0, -8.0], [-8.0, -2.0], [-14.0, -8.0], [-8.0, -14.0]]),
        ring(&[[14.0, -8.0], [8.0, -2.0], [2.0, -8.0], [8.0, -14.0]]),
    ])
    .unwrap_or_else(|e| panic!("{e}"));
    let impact = Impact {
        point: [o, o],
        radius: 0.0,
        dense: 19,
        sparse: 8,
        seed: 120,
    };
    let f = fracture(&outline, &impact).unwrap_or_else(|e| panic!("{e}"));
    for piece in &f.pieces {
        if let Err(e) = piece.extrude(0.0, 1.0) {
            panic!("piece of site {}: {e}", piece.site);
        }
    }
}

// See: fuzz/corpus/polygon/crash_spike_hole_dropped (cargo-fuzz, target `polygon`, the first
// seconds of the recorded run in FUZZING.md; the four crash_fold_* files beside it are the
// same defect: a ring with a partial fold-back). The hole folds back on itself along the line
// y = x - 6 ((8, 2) -> (2, -4) -> (14, 8) passes (8, 2) again) and is self-crossing; its
// exact area is 151/2. Ear clipping returned the 3 triangles of the outer pentagon alone,
// which cover the hole; the CDT (polygon::triangulate since issue 13) cuts it out or refuses it.
#[test]
fn polygon_folded_hole_is_dropped() {
    let rings: &[Vec<[f64; 2]>] = &[
        vec![
            [64.0, 0.0],
            [62.0, 62.0],
            [0.0, 64.0],
            [-64.0, 0.0],
            [0.0, -64.0],
        ],
        vec![
            [2.0, -4.0],
            [14.0, 8.0],
            [14.0, 8.0],
            [10.0, 10.0],
            [-4.0, -2.0],
            [10.0, 11.0],
            [8.0, 14.0],
            [5.0, 10.0],
            [5.0, 10.0],
            [3.0, 9.0],
            [2.0, 8.0],
            [2.0, 2.0],
            [8.0, 2.0],
        ],
    ];
    // Minimised by hand: a square hole whose ring overshoots its start along the closing
    // edge ((2, 6) -> (2, 1) -> back to (2, 2)) is dropped the same way (2 triangles).
    let square: &[Vec<[f64; 2]>] = &[
        vec![[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]],
        vec![[2.0, 2.0], [6.0, 2.0], [6.0, 6.0], [2.0, 6.0], [2.0, 1.0]],
    ];
    for rings in [rings, square] {
        if let Ok(triangles) = tessera::polygon::triangulate(rings) {
            let tiling = tessera_testing::oracle_polygon::tiles(rings, &triangles);
            assert!(tiling.is_ok(), "{tiling:?}: {triangles:?}");
        }
    }
}

// See: long_random_bytes (TESSERA_FUZZ_SEED=1), random input 718: the square with a hole of
// the voronoi check, clipped by the Voronoi cells of nine near-integer sites; cell 0 comes
// out with an edge and its reverse (`an edge and its reverse in cell 0`). It fails the same
// with the region ear-clipped (as before issue 13) as over its CDT, so it is the clip's glue,
// not the region's triangles: likely a Voronoi vertex exactly on a region diagonal, keyed
// apart in the two triangles' pieces. voronoi/clip is issue 4's: ignored until fixed.
#[test]
#[ignore = "Voronoi clip to a holed square leaves an edge and its reverse; reported in the issue-13 note"]
fn voronoi_clip_region_diagonal_through_a_vertex() {
    let data = b"\x48\xe3\x35\x96\x4d\x80\x49\xf3\xcc\xa6\xb7\x40\x22\x7c\x0f\x74\xa3\x12\x70\x2f\x15\xf1\x23\xe9\x7d\xf0\x68\xfb\x37\xbd\x01\xfd\x43\xd9\x33";
    tessera_testing::fuzz::check_voronoi(data);
}

// See: fuzz/crashes/cdt/crash_pencil_budget (the seeded fuzzer of the new `cdt` check, seed
// 99, random input 5928): 40 points scaled to 1e-299 whose decimal rounding leaves most of them
// a hair off two lines, with 22 segments among them. The segments form pencils of nearly
// parallel lines; each rounded crossing lies off both segments and makes new crossings with
// their neighbours, and `cdt::triangulate` stops at its split budget with
// `Error::Degenerate("segment crossings keep splitting each other")` (an error, not a
// panic). The same points rounded to integers (exactly on the lines) triangulate with no
// Steiner point. cargo-fuzz then found seven more of this class in ten minutes (the other
// `fuzz/crashes/cdt/crash-*`: ulp-wide clusters joined to far points, and once a bent piece
// crossing its own segment, a Steiner point of one segment). A fix is snap rounding of the
// crossings (hot pixels) instead of re-routing one pair at a time: issue 13, left open.
#[test]
#[ignore = "near-parallel pencils of segments exhaust the CDT's crossing budget; issue 13"]
fn cdt_pencil_of_near_parallel_segments() {
    let data = std::fs::read(corpus_dir().join("../crashes/cdt/crash_pencil_budget")).unwrap();
    tessera_testing::fuzz::check_cdt(&data);
}

/// The crashes found by fuzzing whose fixes belong to other files: `fuzz/crashes/<target>/`,
/// replayed on demand; once a fix lands, move the file to `fuzz/corpus/<target>/` (then
/// `corpus_files` keeps it) and drop the `#[ignore]` of its named test above.
#[test]
#[ignore = "known crashes, failing until the reported defects are fixed"]
fn known_crashes() {
    let dir = corpus_dir().join("../crashes");
    let mut failed = Vec::new();
    for (name, check) in CHECKS {
        let Ok(entries) = std::fs::read_dir(dir.join(name)) else {
            continue;
        };
        for entry in entries.flatten() {
            let data = std::fs::read(entry.path()).unwrap_or_else(|e| panic!("{e}"));
            if catch_unwind(|| check(&data)).is_err() {
                failed.push(entry.path().display().to_string());
            }
        }
    }
    assert!(failed.is_empty(), "still failing: {failed:?}");
}

// See: fuzz/corpus/fracture/crash_sliver_outline (cargo-fuzz, target `fracture`, 74 s into
// the recorded run). The outline is a triangle 6.9e303 long and 5e-324 wide; one piece's
// rounded outer ring came out clockwise, and the pieces do not tile it: their areas sum to
// 1.36e-20 against the outline's 1.70e-20 (no piece reaches past x = -5.9e303; the piece of
// site 2 has area 0). The check keeps only the area sum for slivers, with a tolerance that
// overflows at this size, so it passes there; this test holds the tiling. fracture.rs /
// voronoi clipping are not this branch's files: ignored until fixed (run with `--ignored`).
#[test]
#[ignore = "fracture pieces of a one-ulp sliver miss a fifth of its area; reported to the lead"]
fn fracture_sliver_outline_keeps_its_area() {
    use tessera::fracture::{fracture, Impact};
    use tessera::voronoi::Region;
    let outline = Region::polygon(&[vec![
        [-5e-324, -1.5e-323],
        [-6.863012746065677e303, -2e-323],
        [-3.16e-322, -2e-323],
    ]])
    .unwrap_or_else(|e| panic!("{e}"));
    let impact = Impact {
        point: [-3.4315063730328386e303, -2e-323],
        radius: 1.9608607845901936e303,
        dense: 0,
        sparse: 4,
        seed: 135,
    };
    let f = fracture(&outline, &impact).unwrap_or_else(|e| panic!("{e}"));
    let total: f64 = f.pieces.iter().map(|p| p.area()).sum();
    let want = outline.area();
    assert!((total - want).abs() <= 1e-9 * want, "{total} vs {want}");
}
