//! Runs one fuzz check without cargo-fuzz, on files of bytes (a crash, a corpus entry) or on
//! seeded random byte strings, and says how long it took:
//! `cargo run --release -p tessera-testing --example replay -- <target> <file>...` or
//! `... -- <target> --random <count> [seed]` (the targets of `tessera_testing::fuzz::CHECKS`).

use std::process::ExitCode;
use std::time::Instant;
use tessera_testing::rng::Rng;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let names: Vec<&str> = tessera_testing::fuzz::CHECKS.iter().map(|c| c.0).collect();
    let Some((target, rest)) = args.split_first() else {
        eprintln!(
            "usage: replay <target> (<file>... | --random <count> [seed]); targets: {}",
            names.join(", ")
        );
        return ExitCode::from(2);
    };
    let Some(&(_, check)) = tessera_testing::fuzz::CHECKS.iter().find(|c| c.0 == target) else {
        eprintln!("unknown target {target}; targets: {}", names.join(", "));
        return ExitCode::from(2);
    };
    let start = Instant::now();
    if rest.first().map(String::as_str) == Some("--random") {
        let count: usize = rest.get(1).and_then(|c| c.parse().ok()).unwrap_or(1000);
        let seed: u64 = rest.get(2).and_then(|c| c.parse().ok()).unwrap_or(1);
        let mut rng = Rng::new(seed);
        for i in 0..count {
            // As fuzz_replay: mostly short inputs, every eighth long.
            let len = if i % 8 == 0 {
                rng.below(1024)
            } else {
                rng.below(96)
            } as usize;
            let data: Vec<u8> = (0..len).map(|_| rng.next_u64() as u8).collect();
            eprintln!("{}", tessera_testing::fuzz::bytes_literal(&data));
            check(&data);
        }
        println!(
            "{target}: {count} random inputs of seed {seed} in {:.1} s",
            start.elapsed().as_secs_f64()
        );
        return ExitCode::SUCCESS;
    }
    for file in rest {
        match std::fs::read(file) {
            Ok(data) => check(&data),
            Err(e) => {
                eprintln!("{file}: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    println!(
        "{target}: {} files in {:.1} s",
        rest.len(),
        start.elapsed().as_secs_f64()
    );
    ExitCode::SUCCESS
}
