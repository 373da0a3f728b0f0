//! The EMST columns of the report alternated a few times at one size and distribution, for
//! quick side-by-side ratios on a noisy machine (the report's `--only emst` is the record).
//!
//! ```text
//! cargo run --release --manifest-path crates/tessera-bench/Cargo.toml --bin emst -- [N] [ROUNDS] [DIST]
//! ```
//! `COLUMNS_ONLY=tessera-emst,spade-kruskal` keeps only those columns (e.g. under callgrind).

use std::time::Instant;
use tessera_bench::proximity::emst_columns;
use tessera_bench::{seed_for, Args};

fn main() -> Result<(), String> {
    let args = Args::from_env();
    let n = args.count(0, 1_000_000)?;
    let rounds = args.count(1, 3)?;
    let dist = args.dist2(2)?;
    let points = dist.points(n, seed_for(dist.name(), n));
    let only = std::env::var("COLUMNS_ONLY").unwrap_or_default();
    let columns: Vec<_> = emst_columns()
        .into_iter()
        .filter(|c| only.is_empty() || only.split(',').any(|o| o == c.id))
        .collect();
    for round in 0..rounds {
        for c in &columns {
            let t = Instant::now();
            let tree = (c.run)(&points)?;
            println!(
                "round {round} {} n={n} {:<48} {:8.1} ms ({} edges, length {:.12e})",
                dist.name(),
                c.name,
                t.elapsed().as_secs_f64() * 1e3,
                tree.edges,
                tree.length
            );
        }
    }
    Ok(())
}
