//! The nearest-site columns of the report alternated a few times at one size, for quick
//! side-by-side ratios on a noisy machine (the report's `--only nearest` is the record):
//! the build, one query at a time in the queries' (random) order — `nearest`,
//! `k_nearest(q, 1)`, `k_nearest(q, K)` against kiddo's `nearest_one` / `nearest_n` loop —
//! and the batches (k nearest into one flat `Vec<u32>` as the report, then into each
//! library's own output). Sites and queries are drawn from the distribution DIST (uniform,
//! gaussian, clustered, ...; another seed for the queries). Each line gives the wall time
//! and the thread's time on a CPU (Linux `schedstat`: less disturbed by other processes);
//! the end gives the medians over the rounds.
//! `COLUMNS_ONLY=tessera-sites,kiddo` keeps only those columns (e.g. under callgrind),
//! `MODES=nearest,k=1,k=K,batch` only those measurements, `QUERIES=M` the first M queries.
//!
//! ```text
//! cargo run --release --manifest-path crates/tessera-bench/Cargo.toml --bin nearest -- [N] [ROUNDS] [K] [DIST]
//! ```

use std::collections::BTreeMap;
use std::time::Instant;
use tessera_bench::proximity::nearest_columns;
use tessera_bench::{seed_for, Args};

/// The calling thread's time on a CPU so far, in ms (NaN where Linux's schedstat is not).
fn cpu_ms() -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .map_or(f64::NAN, |ns| ns * 1e-6)
}

/// Runs `f`, returning its result with the wall and CPU milliseconds it took.
fn timed<T>(f: impl FnOnce() -> T) -> (T, f64, f64) {
    let (t, c) = (Instant::now(), cpu_ms());
    let out = f();
    (out, t.elapsed().as_secs_f64() * 1e3, cpu_ms() - c)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

fn main() -> Result<(), String> {
    let args = Args::from_env();
    let n = args.count(0, 1_000_000)?;
    let rounds = args.count(1, 3)?;
    let k = args.count(2, 10)?;
    let dist = args.dist2(3)?;
    let sites = dist.points(n, seed_for(dist.name(), n));
    let mut queries = dist.points(n, seed_for("nearest-queries", n));
    if let Some(m) = std::env::var("QUERIES").ok().and_then(|m| m.parse().ok()) {
        queries.truncate(m);
    }
    let only = std::env::var("COLUMNS_ONLY").unwrap_or_default();
    let modes = std::env::var("MODES").unwrap_or_default();
    let wanted = |m: &str| modes.is_empty() || modes.split(',').any(|o| o == m);
    // (measurement, column) -> (wall, cpu) of every round.
    let mut samples: BTreeMap<(String, &str), Vec<(f64, f64)>> = BTreeMap::new();
    let mut indexes = Vec::new();
    for c in nearest_columns() {
        if only.is_empty() || only.split(',').any(|o| o == c.id) {
            let (index, wall, cpu) = timed(|| (c.build)(&sites));
            println!(
                "{} n={n} {:<62} build {wall:8.1} ms (cpu {cpu:8.1})",
                dist.name(),
                c.name
            );
            samples
                .entry(("build".into(), c.id))
                .or_default()
                .push((wall, cpu));
            indexes.push((c.id, c.name, index?));
        }
    }
    let single = [
        ("nearest".to_string(), None),
        ("k=1".to_string(), Some(1)),
        (format!("k={k}"), Some(k)),
    ];
    for round in 0..rounds {
        for (id, name, index) in &indexes {
            let mut line = format!("round {round} {name:<62}");
            let mut note = |what: String, wall: f64, cpu: f64, line: &mut String| {
                line.push_str(&format!(" | {what} {wall:7.1} ms (cpu {cpu:7.1})"));
                samples.entry((what, id)).or_default().push((wall, cpu));
            };
            // One query at a time, as a user's loop.
            for (what, kk) in &single {
                let mode = if kk.is_some_and(|x| x != 1) {
                    "k=K"
                } else {
                    what
                };
                if !wanted(mode) {
                    continue;
                }
                let (answer, wall, cpu) = timed(|| index.one_by_one(&queries, *kk));
                if answer.is_some() {
                    note(format!("one by one {what}"), wall, cpu, &mut line);
                }
            }
            if wanted("batch") {
                // As the report: one flat Vec<u32> of indices.
                let (one, wall, cpu) = timed(|| index.nearest(&queries));
                one?;
                note("batch nearest".into(), wall, cpu, &mut line);
                let (flat, wall, cpu) = timed(|| index.k_nearest(&queries, k));
                flat?;
                note(format!("batch k={k} flat"), wall, cpu, &mut line);
                // Each library's own output type, all kept until the end.
                let (native, wall, cpu) = timed(|| index.k_nearest_native(&queries, k));
                native?;
                note(format!("batch k={k} own output"), wall, cpu, &mut line);
            }
            println!("{line}");
        }
    }
    println!(
        "medians over {rounds} rounds, {} n={n} (wall ms / cpu ms):",
        dist.name()
    );
    for ((what, id), v) in &samples {
        let wall = median(v.iter().map(|s| s.0).collect());
        let cpu = median(v.iter().map(|s| s.1).collect());
        println!("  {what:<26} {id:<24} {wall:9.1} / {cpu:9.1}");
    }
    // Paired by round (the two columns ran back to back): a drifting load cancels out.
    println!("tessera-sites / kiddo, median of the rounds' ratios (wall / cpu):");
    for ((what, id), v) in &samples {
        if *id != "tessera-sites" {
            continue;
        }
        if let Some(w) = samples.get(&(what.clone(), "kiddo")) {
            let wall = median(v.iter().zip(w).map(|(a, b)| a.0 / b.0).collect());
            let cpu = median(v.iter().zip(w).map(|(a, b)| a.1 / b.1).collect());
            println!("  {what:<26} ×{wall:.3} / ×{cpu:.3}");
        }
    }
    Ok(())
}
