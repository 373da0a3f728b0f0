//! The fuzz checks (`tessera_testing::fuzz`) without cargo-fuzz: every committed corpus file
//! of every target, then seeded random byte strings, so CI exercises the same contracts the
//! fuzzers assert. Crashes found by fuzzing become corpus files and named tests below.

use std::panic::{catch_unwind, resume_unwind};
use std::path::PathBuf;

use tessera_testing::fuzz::{bytes_literal, points2, points3, CHECKS};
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
