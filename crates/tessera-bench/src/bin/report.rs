//! Runs every benchmark suite in one process and writes `BENCHMARKS.md`.
//!
//! ```text
//! cargo run --release --manifest-path crates/tessera-bench/Cargo.toml --bin report -- [--quick]
//!     [--only hull2,hull3,delaunay,memory,seeds,emst,nearest,voronoi,cdt,polygon,quality,cli]
//!     [--dist LIST]
//!     [--max-n N] [--limit SECONDS]
//!     [--tessera PATH] [--out FILE]
//! ```
//!
//! Peers that may take very long on a distribution (gift wrapping on circles, the 3D crates
//! on spheres, spade and delaunator on circles, the slow triangulation constructions) run in
//! a child process of this same binary (`--child ...`) that is killed at the time limit. Peak
//! heap is measured in a child process too (`--child-mem ...`), with the counting allocator
//! installed below.

use std::io::Read as _;
use std::process::{Command, ExitCode, Stdio};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};
use tessera_bench::alloc;
use tessera_bench::markdown::{self, Memory, Outcome, Report, Row, RunInfo, Suite};
use tessera_bench::proximity::{self, EmstSuite, NearestSuite};
use tessera_bench::timing::{self, Policy, Sample};
use tessera_bench::{seed_for, Dist2, Dist3, Peer};

// Counts only inside `alloc::peak_during` (the `--child-mem` processes); elsewhere one
// relaxed load per allocation.
#[global_allocator]
static ALLOC: alloc::Counting = alloc::Counting;

const USAGE: &str =
    "usage: report [--quick] [--only LIST] [--dist LIST] [--max-n N] [--limit SECONDS] [--tessera PATH] [--out FILE]

  --quick        sizes up to 10^5, 3-5 runs per measurement: a smoke test of the harness
  --only LIST    only these suites, comma-separated: hull2 (2D hulls), hull3 (3D hulls),
                 delaunay (tessera, triangulate_parallel, spade, delaunator side by side),
                 memory (peak heap of the Delaunay columns), seeds (triangulate::Method),
                 emst (tessera emst vs delaunator / spade + Kruskal), nearest (voronoi::Sites
                 vs kiddo ImmutableKdTree: build, one query at a time and batches of nearest,
                 1 and 10 nearest; uniform, gaussian, clustered), voronoi (cells
                 clipped to the box vs delaunator + circumcentres and spade's Voronoi edges),
                 cdt (cdt::triangulate vs spade bulk_load_cdt and the cdt crate on a planar
                 graph of n points and n segments, 10^4-10^6, and on its points alone vs
                 delaunay::triangulate; peak heap at the largest size), polygon (both polygon
                 engines vs earcutr on every earcut fixture in ../shared/data; star-shaped
                 polygons of 10^4, 3*10^4, 10^5 vertices vs spade and the cdt crate),
                 quality (cdt::triangulate + Cdt::refine at 30 degrees vs Shewchuk's Triangle
                 `-pq30` on the Natural Earth land and lake polygons and the earcut water
                 fixtures; Triangle through Python: $TESSERA_BENCH_PYTHON or
                 crates/tessera-bench/.venv, made with `python3 -m venv
                 crates/tessera-bench/.venv && crates/tessera-bench/.venv/bin/pip install -r
                 crates/tessera-bench/python/requirements.txt`; without it the Triangle
                 columns say so),
                 cli (the tessera binary: wall time and peak memory per command and output
                 format, 10^6 points, 3 runs each; needs the binary built, see --tessera)
  --dist LIST    only these distributions, comma-separated (uniform,gaussian,disk,circle,grid
                 for hull2; cube,sphere for hull3; uniform,gaussian,clustered,grid,circle for
                 delaunay; uniform,gaussian,grid for emst; memory and seeds use uniform, nearest
                 uniform, gaussian and clustered)
  --max-n N      largest point count (default 10^7 for hull2 and uniform delaunay, 10^6 for
                 hull3, the other delaunay distributions, seeds, memory, emst, nearest and
                 cdt, 10^5 for the polygon suite's stars; 10^5 with --quick)
  --limit S      per-call time limit in seconds (default 20; 5 with --quick)
  --tessera PATH the binary of the cli suite (default target/release/tessera at the workspace
                 root: build it first with `cargo build --release -p tessera-cli`)
  --out FILE     where to write the report (default BENCHMARKS.md at the workspace root)

example: cargo run --release --manifest-path crates/tessera-bench/Cargo.toml --bin report -- \\
           --quick --only delaunay --out /tmp/bench.md";

/// The suites of `--only`, in report order.
const SUITES: [&str; 12] = [
    "hull2", "hull3", "delaunay", "memory", "seeds", "emst", "nearest", "voronoi", "cdt",
    "polygon", "quality", "cli",
];

/// The resolved command line.
struct Config {
    quick: bool,
    /// The selected entries of [`SUITES`].
    suites: Vec<&'static str>,
    max_n: Option<usize>,
    dists: Option<Vec<String>>,
    limit: Duration,
    /// The binary of the cli suite.
    tessera: String,
    out: String,
    args: Vec<String>,
}

/// The workspace root (two levels above this crate).
fn workspace_root() -> &'static std::path::Path {
    let crate_dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    crate_dir
        .parent()
        .and_then(|p| p.parent())
        .unwrap_or(crate_dir)
}

/// BENCHMARKS.md at the workspace root.
fn default_out() -> String {
    workspace_root().join("BENCHMARKS.md").display().to_string()
}

impl Config {
    fn runs(&self, suite: &str) -> bool {
        self.suites.contains(&suite)
    }

    fn wants(&self, dist: &str) -> bool {
        self.dists
            .as_ref()
            .is_none_or(|list| list.iter().any(|d| d == dist))
    }
}

fn parse(args: &[String]) -> Result<Config, String> {
    let mut cfg = Config {
        quick: false,
        suites: SUITES.to_vec(),
        max_n: None,
        dists: None,
        limit: Duration::ZERO,
        tessera: workspace_root()
            .join("target/release/tessera")
            .display()
            .to_string(),
        out: default_out(),
        args: args.to_vec(),
    };
    let mut limit = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = |name: &str| {
            it.next()
                .cloned()
                .ok_or_else(|| format!("{name} needs a value"))
        };
        match a.as_str() {
            "--quick" => cfg.quick = true,
            "--only" => {
                let list = value("--only")?;
                let mut chosen = Vec::new();
                for name in list.split(',') {
                    let known = SUITES.iter().find(|s| **s == name).ok_or_else(|| {
                        format!(
                            "--only: unknown suite {name:?} (one of {})",
                            SUITES.join(", ")
                        )
                    })?;
                    chosen.push(*known);
                }
                cfg.suites = SUITES.into_iter().filter(|s| chosen.contains(s)).collect();
            }
            "--max-n" => {
                let v = value("--max-n")?;
                let n = parse_count(&v).ok_or_else(|| format!("--max-n: {v:?} is not a count"))?;
                cfg.max_n = Some(n);
            }
            "--limit" => {
                let v = value("--limit")?;
                let s: f64 = v
                    .parse()
                    .ok()
                    .filter(|s: &f64| s.is_finite() && *s > 0.0)
                    .ok_or_else(|| format!("--limit: {v:?} is not a positive number of seconds"))?;
                limit = Some(Duration::from_secs_f64(s));
            }
            "--dist" => {
                let list: Vec<String> = value("--dist")?.split(',').map(str::to_string).collect();
                if let Some(bad) = list
                    .iter()
                    .find(|d| Dist2::from_name(d).is_none() && Dist3::from_name(d).is_none())
                {
                    return Err(format!("--dist: unknown distribution {bad:?}"));
                }
                cfg.dists = Some(list);
            }
            "--out" => cfg.out = value("--out")?,
            "--tessera" => cfg.tessera = value("--tessera")?,
            "-h" | "--help" => return Err(String::new()),
            other => return Err(format!("unknown argument {other:?}")),
        }
    }
    cfg.limit = limit.unwrap_or(Duration::from_secs(if cfg.quick { 5 } else { 20 }));
    Ok(cfg)
}

/// `1000000`, `1_000_000` or `1e6`.
fn parse_count(s: &str) -> Option<usize> {
    let s = s.replace('_', "");
    if let Ok(n) = s.parse::<usize>() {
        return Some(n);
    }
    let v: f64 = s.parse().ok()?;
    (v.is_finite() && v >= 1.0 && v.fract() == 0.0 && v <= 1e10).then_some(v as usize)
}

/// Powers of ten from 10^3 up to `max` (and `max` itself when it is not one).
fn sizes(max: usize) -> Vec<usize> {
    let mut out = Vec::new();
    let mut n = 1000;
    while n <= max {
        out.push(n);
        n *= 10;
    }
    if out.last() != Some(&max) {
        out.push(max);
    }
    out
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("--child") => return child(&args[1..]),
        Some("--child-mem") => return child_mem(&args[1..]),
        Some("--child-mem-cdt") => return child_mem_cdt(&args[1..]),
        Some(tessera_bench::cli::CHILD_RSS) => return tessera_bench::cli::child_rss(&args[1..]),
        _ => {}
    }
    let cfg = match parse(&args) {
        Ok(c) => c,
        Err(e) if e.is_empty() => {
            println!("{USAGE}");
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("report: {e}\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    // The cli suite runs last: a missing binary is better said before the other suites run.
    if cfg.runs("cli") && !std::path::Path::new(&cfg.tessera).is_file() {
        eprintln!(
            "report: the cli suite needs the release tessera binary, and there is none at {} — \
             run `cargo build --release -p tessera-cli` at the workspace root first, give \
             --tessera PATH, or leave cli out of --only",
            cfg.tessera
        );
        return ExitCode::from(2);
    }
    let policy = if cfg.quick {
        Policy::QUICK
    } else {
        Policy::FULL
    };
    let started = Instant::now();
    let mut info = machine_info(&cfg, &policy);
    let mut report = Report::default();
    let default_max = |full: usize| {
        let quick = if cfg.quick { 100_000 } else { full };
        cfg.max_n.unwrap_or(quick.min(full))
    };
    if cfg.runs("hull2") {
        let max = default_max(10_000_000);
        for dist in Dist2::ALL.into_iter().filter(|d| cfg.wants(d.name())) {
            let suite = run_suite(
                "hull2",
                dist.name(),
                &sizes(max),
                "tessera-auto",
                &tessera_bench::peers2(),
                |n| dist.points(n, seed_for(dist.name(), n)),
                &cfg,
                &policy,
            );
            report.suites.push(suite);
        }
    }
    if cfg.runs("hull3") {
        let max = default_max(1_000_000);
        for dist in Dist3::ALL.into_iter().filter(|d| cfg.wants(d.name())) {
            let suite = run_suite(
                "hull3",
                dist.name(),
                &sizes(max),
                "tessera",
                &tessera_bench::peers3(),
                |n| dist.points(n, seed_for(dist.name(), n)),
                &cfg,
                &policy,
            );
            report.suites.push(suite);
        }
    }
    if cfg.runs("delaunay") {
        for dist in Dist2::DELAUNAY.into_iter().filter(|d| cfg.wants(d.name())) {
            // The scaling to 10^7 on uniform points; 10^6 is enough to compare the rest.
            let full = if dist == Dist2::Uniform {
                10_000_000
            } else {
                1_000_000
            };
            let suite = run_suite(
                "delaunay",
                dist.name(),
                &sizes(default_max(full)),
                "tessera-delaunay",
                &tessera_bench::delaunay_peers(),
                |n| dist.points(n, seed_for(dist.name(), n)),
                &cfg,
                &policy,
            );
            report.suites.push(suite);
        }
    }
    if cfg.runs("memory") {
        let n = default_max(1_000_000);
        for peer in tessera_bench::delaunay_peers() {
            let outcome = memory_in_child(peer.id(), "uniform", n, &cfg);
            match &outcome {
                Ok((bytes, tris)) => eprintln!(
                    "memory  uniform n={n:<9} {:<36} {:.1} B/pt, {tris} triangles",
                    peer.name(),
                    *bytes as f64 / n as f64
                ),
                Err(e) => eprintln!("memory  uniform n={n:<9} {:<36} {e}", peer.name()),
            }
            report.memory.push(Memory {
                id: peer.id(),
                name: peer.name(),
                dist: "uniform",
                n,
                outcome,
            });
        }
    }
    if cfg.runs("seeds") {
        let dist = Dist2::Uniform;
        let suite = run_suite(
            "seeds",
            dist.name(),
            &sizes(default_max(1_000_000)),
            "seed-delaunay",
            &tessera_bench::seed_peers(),
            |n| dist.points(n, seed_for(dist.name(), n)),
            &cfg,
            &policy,
        );
        report.suites.push(suite);
    }
    if cfg.runs("emst") {
        report.emst = emst_suites(&cfg, &policy, default_max(1_000_000));
    }
    if cfg.runs("voronoi") {
        let max = default_max(1_000_000);
        let sizes: Vec<usize> = sizes(max).into_iter().filter(|&n| n >= 10_000).collect();
        report.voronoi = tessera_bench::voronoi::run(&policy, &sizes, |n| {
            Dist2::Uniform.points(n, seed_for("voronoi", n))
        });
    }
    if cfg.runs("nearest") {
        report.nearest = nearest_suite(&policy, default_max(1_000_000));
    }
    if cfg.runs("cdt") {
        let max = default_max(1_000_000);
        let sizes: Vec<usize> = sizes(max).into_iter().filter(|&n| n >= 10_000).collect();
        report.cdt = tessera_bench::constrained::run(&policy, &sizes, |id, n| {
            memory_in_child_cdt(id, n, &cfg)
        });
    }
    if cfg.runs("polygon") {
        let max = default_max(100_000);
        let stars: Vec<usize> = [10_000, 30_000, 100_000]
            .into_iter()
            .filter(|&n| n <= max)
            .collect();
        let dir = tessera_bench::polygons::fixtures_dir();
        report.polygon = tessera_bench::polygons::run(&policy, &dir, &stars, |id, input, n| {
            timed_in_child("polygon", id, input, n, &cfg, &policy)
        });
    }
    if cfg.runs("quality") {
        let python = tessera_bench::quality::python();
        report.quality = tessera_bench::quality::run(&policy, cfg.limit, Some(&python));
    }
    if cfg.runs("cli") {
        let n = default_max(1_000_000);
        let runs = if cfg.quick { 1 } else { 3 };
        match tessera_bench::cli::run(std::path::Path::new(&cfg.tessera), n, runs) {
            Ok(suite) => report.cli = suite,
            Err(e) => {
                eprintln!("report: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    info.wall = started.elapsed();
    info.load.1 = loadavg();
    report.info = info;
    let md = markdown::render(&report);
    // Written to a temporary file first so an interrupted run never leaves half a report.
    let tmp = format!("{}.tmp", cfg.out);
    if let Err(e) = std::fs::write(&tmp, &md).and_then(|()| std::fs::rename(&tmp, &cfg.out)) {
        eprintln!("report: cannot write {}: {e}", cfg.out);
        return ExitCode::FAILURE;
    }
    eprintln!(
        "report: wrote {} in {:.0} s",
        cfg.out,
        report.info.wall.as_secs_f64()
    );
    ExitCode::SUCCESS
}

/// Runs every peer on every size of one distribution. Points are generated once per size and
/// dropped before the next size, so at most one set of 10^7 points is alive at a time.
#[allow(clippy::too_many_arguments)]
fn run_suite<const D: usize>(
    problem: &'static str,
    dist: &'static str,
    sizes: &[usize],
    baseline: &'static str,
    peers: &[Box<dyn Peer<D>>],
    generate: impl Fn(usize) -> Vec<[f64; D]>,
    cfg: &Config,
    policy: &Policy,
) -> Suite {
    let mut rows: Vec<Row> = peers
        .iter()
        .map(|p| Row {
            id: p.id(),
            name: p.name(),
            kind: p.kind(),
            cells: Vec::new(),
        })
        .collect();
    let mut history: Vec<Vec<(usize, Duration)>> = vec![Vec::new(); peers.len()];
    let mut given_up: Vec<Option<String>> = vec![None; peers.len()];
    for &n in sizes {
        let points = generate(n);
        for (k, peer) in peers.iter().enumerate() {
            let outcome = if let Some(why) = &given_up[k] {
                Outcome::Skipped(why.clone())
            } else if let Some(why) = peer.refuses(n) {
                Outcome::Skipped(why)
            } else if let Some(est) =
                // Predictions from small, noisy timings are rough: skip only clear cases and
                // leave the rest to the child-process timeout or to one long in-process run.
                timing::predict(&history[k], n).filter(|&t| t > cfg.limit * 2)
            {
                Outcome::Skipped(format!(
                    "skipped (est {:.0} s > 2 × {:.0} s limit)",
                    est.as_secs_f64(),
                    cfg.limit.as_secs_f64()
                ))
            } else if peer.may_hang(dist) {
                timed_in_child(problem, peer.id(), dist, n, cfg, policy)
            } else {
                match timing::measure(policy, &mut peer.prepare(&points)) {
                    Ok(s) => Outcome::Done(s),
                    Err(e) => Outcome::Failed(e),
                }
            };
            match &outcome {
                Outcome::Done(s) => history[k].push((n, s.median)),
                Outcome::Skipped(why) if why.starts_with("timeout") => {
                    given_up[k] = Some(format!(
                        "skipped (timeout at n = {})",
                        markdown::size_label(n)
                    ));
                }
                _ => {}
            }
            eprintln!(
                "{problem} {dist:>8} n={:<9} {:<36} {}",
                n,
                peer.name(),
                describe(&outcome)
            );
            rows[k].cells.push(outcome);
        }
    }
    Suite {
        problem,
        dist,
        sizes: sizes.to_vec(),
        baseline,
        rows,
    }
}

fn describe(o: &Outcome) -> String {
    match o {
        Outcome::Done(s) => format!(
            "{} ms (min {} ms, {} runs), count {}",
            markdown::ms(s.median),
            markdown::ms(s.min),
            s.runs,
            s.size
        ),
        Outcome::Failed(e) => format!("error: {e}"),
        Outcome::Skipped(w) => w.clone(),
    }
}

/// The EMST tables: uniform points from 10^4 to `max`, gaussian and grid at `max` only (the
/// scaling is the uniform table's).
fn emst_suites(cfg: &Config, policy: &Policy, max: usize) -> Vec<EmstSuite> {
    let columns = proximity::emst_columns();
    let mut out = Vec::new();
    for dist in [Dist2::Uniform, Dist2::Gaussian, Dist2::Grid] {
        if !cfg.wants(dist.name()) {
            continue;
        }
        let sizes: Vec<usize> = if dist == Dist2::Uniform {
            sizes(max)
                .into_iter()
                .filter(|&n| n >= 10_000 || n == max)
                .collect()
        } else {
            vec![max]
        };
        let mut suite = EmstSuite {
            dist: dist.name(),
            sizes: sizes.clone(),
            rows: columns.iter().map(|c| (c.id, c.name, Vec::new())).collect(),
        };
        for &n in &sizes {
            let points = dist.points(n, seed_for(dist.name(), n));
            for (k, col) in columns.iter().enumerate() {
                let cell = proximity::measure_emst(policy, col, &points);
                match &cell {
                    Ok(c) => eprintln!(
                        "emst {:>8} n={n:<9} {:<48} {} ms, {} edges, length {:.12e}",
                        dist.name(),
                        col.name,
                        markdown::ms(c.sample.median),
                        c.tree.edges,
                        c.tree.length
                    ),
                    Err(e) => eprintln!(
                        "emst {:>8} n={n:<9} {:<48} error: {e}",
                        dist.name(),
                        col.name
                    ),
                }
                suite.rows[k].2.push(cell);
            }
        }
        out.push(suite);
    }
    out
}

/// The nearest-site tables: uniform sites and queries at n = 10^4, 10^5 and `max` (a
/// hundredth, a tenth and `max` with `--quick`), gaussian and clustered ones at `max`.
fn nearest_suite(policy: &Policy, max: usize) -> NearestSuite {
    let mut blocks: Vec<(Dist2, usize)> = if max > 100_000 {
        vec![(Dist2::Uniform, 10_000), (Dist2::Uniform, 100_000)]
    } else {
        vec![
            (Dist2::Uniform, (max / 100).max(1)),
            (Dist2::Uniform, (max / 10).max(1)),
        ]
    };
    blocks.extend([Dist2::Uniform, Dist2::Gaussian, Dist2::Clustered].map(|d| (d, max)));
    proximity::run_nearest(policy, &blocks, |line| eprintln!("{line}"))
}

/// Runs one timing in a child process of this binary, killing it at the time limit (plus the
/// repetition budget and time to generate the points).
fn timed_in_child(
    problem: &str,
    id: &str,
    dist: &str,
    n: usize,
    cfg: &Config,
    policy: &Policy,
) -> Outcome {
    let mut args = vec!["--child", problem, id, dist];
    let n = n.to_string();
    args.push(&n);
    if cfg.quick {
        args.push("--quick");
    }
    let patience = cfg.limit + policy.budget + Duration::from_secs(10);
    match in_child(&args, patience) {
        Ok((status, text)) => parse_child_line(text.trim()).unwrap_or_else(|| {
            Outcome::Failed(format!("child process ended with {status} and no result"))
        }),
        Err(ChildError::Timeout) => {
            Outcome::Skipped(format!("timeout (> {:.0} s)", cfg.limit.as_secs_f64()))
        }
        Err(ChildError::Other(e)) => Outcome::Failed(e),
    }
}

/// Measures the peak heap of one call in a child process (so the parent's heap, its peers'
/// caches and other threads do not count), stopped at the time limit plus 10 s for
/// generating the points.
fn memory_in_child(id: &str, dist: &str, n: usize, cfg: &Config) -> Result<(usize, usize), String> {
    let n = n.to_string();
    let patience = cfg.limit + Duration::from_secs(10);
    match in_child(&["--child-mem", id, dist, &n], patience) {
        Ok((status, text)) => parse_mem_line(text.trim())
            .unwrap_or_else(|| Err(format!("child process ended with {status} and no result"))),
        Err(ChildError::Timeout) => Err(format!("timeout (> {:.0} s)", cfg.limit.as_secs_f64())),
        Err(ChildError::Other(e)) => Err(e),
    }
}

/// The peak heap of CDT peer `id` on the cdt suite's input at nominal size `n`, in a child
/// process (`--child-mem-cdt`), as [`memory_in_child`].
fn memory_in_child_cdt(id: &str, n: usize, cfg: &Config) -> Result<(usize, usize), String> {
    let n = n.to_string();
    let patience = cfg.limit + Duration::from_secs(10);
    match in_child(&["--child-mem-cdt", id, &n], patience) {
        Ok((status, text)) => parse_mem_line(text.trim())
            .unwrap_or_else(|| Err(format!("child process ended with {status} and no result"))),
        Err(ChildError::Timeout) => Err(format!("timeout (> {:.0} s)", cfg.limit.as_secs_f64())),
        Err(ChildError::Other(e)) => Err(e),
    }
}

enum ChildError {
    Timeout,
    Other(String),
}

/// Runs this binary with `args`, killing it after `patience`; returns its exit status and
/// standard output.
fn in_child(
    args: &[&str],
    patience: Duration,
) -> Result<(std::process::ExitStatus, String), ChildError> {
    let exe = std::env::current_exe()
        .map_err(|e| ChildError::Other(format!("cannot find own executable: {e}")))?;
    let mut child = Command::new(exe)
        .args(args)
        .stdout(Stdio::piped())
        .stdin(Stdio::null())
        .spawn()
        .map_err(|e| ChildError::Other(format!("cannot start child process: {e}")))?;
    let deadline = Instant::now() + patience;
    let status = loop {
        match child.try_wait() {
            Ok(Some(status)) => break status,
            Ok(None) if Instant::now() >= deadline => {
                // The child is ours; kill it by its handle and reap it.
                let _ = child.kill();
                let _ = child.wait();
                return Err(ChildError::Timeout);
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(20)),
            Err(e) => return Err(ChildError::Other(format!("waiting for child: {e}"))),
        }
    };
    let mut text = String::new();
    if let Some(mut out) = child.stdout.take() {
        let _ = out.read_to_string(&mut text);
    }
    Ok((status, text))
}

/// Memory child protocol: one line, `mem PEAK_BYTES COUNT` or `err MESSAGE`.
fn parse_mem_line(line: &str) -> Option<Result<(usize, usize), String>> {
    if let Some(msg) = line.strip_prefix("err ") {
        return Some(Err(msg.to_string()));
    }
    let mut it = line.strip_prefix("mem ")?.split_whitespace();
    let bytes = it.next()?.parse().ok()?;
    let count = it.next()?.parse().ok()?;
    it.next().is_none().then_some(Ok((bytes, count)))
}

/// `--child-mem PEER DIST N`: regenerates the point set and measures one call's peak heap.
fn child_mem(args: &[String]) -> ExitCode {
    match run_child_mem(args) {
        Ok((bytes, count)) => println!("mem {bytes} {count}"),
        Err(e) => println!("err {}", e.replace('\n', " ")),
    }
    ExitCode::SUCCESS
}

/// `--child-mem-cdt PEER N`: regenerates the cdt suite's input and measures one call's peak
/// heap.
fn child_mem_cdt(args: &[String]) -> ExitCode {
    let result = match args {
        [id, n] => parse_count(n)
            .ok_or_else(|| "bad N".to_string())
            .and_then(|n| tessera_bench::constrained::peak_heap(id, n)),
        _ => Err("--child-mem-cdt needs PEER N".into()),
    };
    match result {
        Ok((bytes, count)) => println!("mem {bytes} {count}"),
        Err(e) => println!("err {}", e.replace('\n', " ")),
    }
    ExitCode::SUCCESS
}

fn run_child_mem(args: &[String]) -> Result<(usize, usize), String> {
    let [id, dist, n] = args else {
        return Err("--child-mem needs PEER DIST N".into());
    };
    let n = parse_count(n).ok_or("bad N")?;
    let d = Dist2::from_name(dist).ok_or("unknown 2D distribution")?;
    let peer = tessera_bench::tri_peer(id).ok_or("unknown triangulation peer")?;
    let points = d.points(n, seed_for(dist, n));
    let once = peer.prepare_once(&points);
    let (count, peak) = alloc::peak_during(once);
    Ok((peak, count?))
}

/// Child protocol: one line, `ok MEDIAN_NS MIN_NS RUNS SIZE` or `err MESSAGE`.
fn parse_child_line(line: &str) -> Option<Outcome> {
    if let Some(msg) = line.strip_prefix("err ") {
        return Some(Outcome::Failed(msg.to_string()));
    }
    let rest = line.strip_prefix("ok ")?;
    let v: Vec<u64> = rest
        .split_whitespace()
        .map(str::parse)
        .collect::<Result<_, _>>()
        .ok()?;
    let [median, min, runs, size] = v[..] else {
        return None;
    };
    Some(Outcome::Done(Sample {
        median: Duration::from_nanos(median),
        min: Duration::from_nanos(min),
        runs: runs as usize,
        size: size as usize,
    }))
}

/// `--child PROBLEM PEER DIST N [--quick]`: regenerates the point set (for `polygon`, reads
/// the fixture DIST or builds the star of N vertices) and measures one peer.
fn child(args: &[String]) -> ExitCode {
    let result = run_child(args);
    match result {
        Ok(s) => println!(
            "ok {} {} {} {}",
            s.median.as_nanos(),
            s.min.as_nanos(),
            s.runs,
            s.size
        ),
        Err(e) => println!("err {}", e.replace('\n', " ")),
    }
    ExitCode::SUCCESS
}

fn run_child(args: &[String]) -> Result<Sample, String> {
    let [problem, id, dist, n, rest @ ..] = args else {
        return Err("--child needs PROBLEM PEER DIST N".into());
    };
    let n = parse_count(n).ok_or("bad N")?;
    let policy = if rest.iter().any(|a| a == "--quick") {
        Policy::QUICK
    } else {
        Policy::FULL
    };
    let seed = seed_for(dist, n);
    match problem.as_str() {
        "hull2" => {
            let d = Dist2::from_name(dist).ok_or("unknown 2D distribution")?;
            let peer = tessera_bench::peer2(id).ok_or("unknown 2D peer")?;
            measure_owned(peer.as_ref(), &d.points(n, seed), &policy)
        }
        "hull3" => {
            let d = Dist3::from_name(dist).ok_or("unknown 3D distribution")?;
            let peer = tessera_bench::peer3(id).ok_or("unknown 3D peer")?;
            measure_owned(peer.as_ref(), &d.points(n, seed), &policy)
        }
        "delaunay" | "seeds" => {
            let d = Dist2::from_name(dist).ok_or("unknown 2D distribution")?;
            let peer = tessera_bench::tri_peer(id).ok_or("unknown triangulation peer")?;
            measure_owned(peer.as_ref(), &d.points(n, seed), &policy)
        }
        // DIST is a fixture's name or "star" (then N is its vertex count).
        "polygon" => tessera_bench::polygons::measure_one(
            &policy,
            &tessera_bench::polygons::fixtures_dir(),
            id,
            dist,
            n,
        ),
        other => Err(format!("unknown problem {other}")),
    }
}

fn measure_owned<const D: usize>(
    peer: &dyn Peer<D>,
    points: &[[f64; D]],
    policy: &Policy,
) -> Result<Sample, String> {
    timing::measure(policy, &mut peer.prepare(points))
}

fn machine_info(cfg: &Config, policy: &Policy) -> RunInfo {
    let cpuinfo = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let cpu = cpuinfo
        .lines()
        .find(|l| l.starts_with("model name"))
        .and_then(|l| l.split(':').nth(1))
        .map(|s| s.trim().to_string())
        .unwrap_or_else(|| "unknown".into());
    let meminfo = std::fs::read_to_string("/proc/meminfo").unwrap_or_default();
    let memory = meminfo
        .lines()
        .find(|l| l.starts_with("MemTotal"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|kb| kb.parse::<f64>().ok())
        .map(|kb| format!("{:.1} GiB", kb / (1024.0 * 1024.0)))
        .unwrap_or_else(|| "unknown".into());
    let rustc = Command::new(std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into()))
        .arg("-V")
        .output()
        .ok()
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "unknown".into());
    let mut command = String::from(markdown::COMMAND);
    for a in &cfg.args {
        command.push(' ');
        command.push_str(a);
    }
    RunInfo {
        cpu,
        cores: std::thread::available_parallelism().map_or(1, |n| n.get()),
        memory,
        rustc,
        date: utc_now(),
        command,
        load: (loadavg(), String::new()),
        wall: Duration::ZERO,
        limit: cfg.limit,
        quick: cfg.quick,
        options: common_options(&cfg.args),
        repetition: format!(
            "{}–{} times or until about {:.1} s are spent",
            policy.min_runs,
            policy.max_runs,
            policy.budget.as_secs_f64()
        ),
    }
}

/// The options every per-table command repeats: all but the suite, distribution and output
/// selections.
fn common_options(args: &[String]) -> String {
    let mut out = String::new();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if matches!(a.as_str(), "--only" | "--dist" | "--out") {
            it.next();
            continue;
        }
        out.push(' ');
        out.push_str(a);
    }
    out
}

fn loadavg() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|| "unknown".into())
}

/// The current UTC time as `YYYY-MM-DD HH:MM`, without a date crate.
fn utc_now() -> String {
    let secs = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_secs()) as i64;
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    // Howard Hinnant's days-to-civil conversion.
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}-{m:02}-{d:02} {:02}:{:02}",
        rem / 3600,
        (rem % 3600) / 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn strings(a: &[&str]) -> Vec<String> {
        a.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn counts_and_sizes() {
        assert_eq!(parse_count("1e6"), Some(1_000_000));
        assert_eq!(parse_count("10_000"), Some(10_000));
        assert_eq!(parse_count("2.5"), None);
        assert_eq!(parse_count("-1"), None);
        assert_eq!(sizes(100_000), vec![1000, 10_000, 100_000]);
        assert_eq!(sizes(3_000), vec![1000, 3000]);
        assert_eq!(sizes(500), vec![500]);
    }

    #[test]
    fn command_line() {
        let cfg = parse(&strings(&[
            "--quick", "--only", "hull3", "--dist", "sphere",
        ]))
        .unwrap();
        assert!(cfg.quick && cfg.runs("hull3") && !cfg.runs("hull2"));
        assert!(cfg.wants("sphere") && !cfg.wants("cube"));
        assert_eq!(cfg.limit, Duration::from_secs(5));
        assert!(parse(&strings(&["--only", "hull4"])).is_err());
        assert!(parse(&strings(&["--only", "delaunay,"])).is_err());
        let cfg = parse(&strings(&[
            "--only",
            "seeds,delaunay",
            "--dist",
            "clustered",
        ]))
        .unwrap();
        assert_eq!(cfg.suites, vec!["delaunay", "seeds"]);
        assert!(cfg.wants("clustered") && !cfg.wants("uniform"));
        assert_eq!(parse(&[]).unwrap().suites, SUITES.to_vec());
        let cfg = parse(&strings(&["--only", "cli", "--tessera", "/x/tessera"])).unwrap();
        assert_eq!(
            (cfg.suites, cfg.tessera.as_str()),
            (vec!["cli"], "/x/tessera")
        );
        assert_eq!(
            common_options(&strings(&[
                "--quick", "--only", "memory", "--limit", "3", "--out", "x"
            ])),
            " --quick --limit 3"
        );
        assert!(parse(&strings(&["--limit", "-3"])).is_err());
        assert!(parse(&strings(&["--max-n"])).is_err());
        assert!(parse(&strings(&["--dist", "cube,torus"])).is_err());
        assert_eq!(parse(&strings(&["--help"])).err(), Some(String::new()));
    }

    #[test]
    fn child_protocol_round_trips() {
        let s = run_child(&strings(&["hull2", "tessera-auto", "circle", "1000"])).unwrap();
        assert!(s.size > 3 && s.runs >= 1);
        let line = format!(
            "ok {} {} {} {}",
            s.median.as_nanos(),
            s.min.as_nanos(),
            s.runs,
            s.size
        );
        assert_eq!(parse_child_line(&line), Some(Outcome::Done(s)));
        assert_eq!(
            parse_child_line("err no"),
            Some(Outcome::Failed("no".into()))
        );
        assert_eq!(parse_child_line("garbage"), None);
        assert!(run_child(&strings(&["hull3", "nope", "cube", "10"])).is_err());
        assert!(run_child(&strings(&["hull2"])).is_err());
        let t = run_child(&strings(&[
            "delaunay",
            "spade",
            "clustered",
            "1000",
            "--quick",
        ]))
        .unwrap();
        assert!(t.size > 1900 && t.size < 2000, "{t:?}");
        // Any two triangulations of one point set have the same number of triangles.
        let g = run_child(&strings(&["seeds", "greedy", "uniform", "1000", "--quick"])).unwrap();
        let d = run_child(&strings(&[
            "delaunay",
            "tessera-parallel",
            "uniform",
            "1000",
        ]))
        .unwrap();
        assert_eq!(g.size, d.size);
        // The polygon suite's children: a fixture by name, a star by its vertex count.
        if tessera_bench::polygons::fixtures_dir().is_dir() {
            let b = run_child(&strings(&[
                "polygon", "earcutr", "building", "0", "--quick",
            ]));
            assert_eq!(b.map(|s| s.size), Ok(13));
        }
        let s = run_child(&strings(&["polygon", "earcutr", "star", "1000", "--quick"])).unwrap();
        assert_eq!(s.size, 998);
        assert!(run_child(&strings(&["polygon", "earcutr", "no-such-fixture", "0"])).is_err());
    }

    #[test]
    fn memory_protocol() {
        assert_eq!(parse_mem_line("mem 4800 1990"), Some(Ok((4800, 1990))));
        assert_eq!(parse_mem_line("err boom"), Some(Err("boom".into())));
        assert_eq!(parse_mem_line("mem 1"), None);
        assert_eq!(parse_mem_line("mem 1 2 3"), None);
        // The test binary has the counting allocator too: a real triangulation allocates.
        // Other tests run on other threads meanwhile, so the bounds leave room for their
        // few kilobytes.
        let (peak, count) =
            run_child_mem(&strings(&["tessera-delaunay", "uniform", "100000"])).unwrap();
        assert!((199_900..200_000).contains(&count), "{count}");
        // At least most of the output's 48 B/pt, and far less than a kilobyte per point.
        assert!((40 * 100_000..1000 * 100_000).contains(&peak), "{peak}");
        assert!(run_child_mem(&strings(&["nope", "uniform", "10"])).is_err());
    }

    #[test]
    fn utc_date_has_the_right_shape() {
        let d = utc_now();
        assert_eq!(d.len(), 16, "{d}");
        assert!(d.starts_with("20"));
    }
}
