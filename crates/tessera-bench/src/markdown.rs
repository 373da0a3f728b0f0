//! The results of a report run and their rendering as `BENCHMARKS.md`.
//!
//! Kept apart from the binary so the rendering and the goal checks are unit-tested on
//! hand-made results.

use crate::timing::Sample;
use crate::Kind;
use std::fmt::Write as _;
use std::time::Duration;

/// What happened when one peer met one point set.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// Timed.
    Done(Sample),
    /// The peer returned an error or panicked (the message).
    Failed(String),
    /// Not run, or stopped at the time limit (the reason).
    Skipped(String),
}

impl Outcome {
    /// The sample, if the peer finished.
    pub fn sample(&self) -> Option<&Sample> {
        match self {
            Outcome::Done(s) => Some(s),
            _ => None,
        }
    }
}

/// One peer's outcomes over the sizes of its [`Suite`].
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// The peer's id.
    pub id: &'static str,
    /// The peer's display name.
    pub name: &'static str,
    /// The peer's kind.
    pub kind: Kind,
    /// One outcome per entry of [`Suite::sizes`].
    pub cells: Vec<Outcome>,
}

/// Every peer on one (problem, distribution) over a range of sizes.
///
/// ```
/// use std::time::Duration;
/// use tessera_bench::markdown::{Outcome, Row, Suite};
/// use tessera_bench::{timing::Sample, Kind};
/// let done = |ms, size| Outcome::Done(Sample {
///     median: Duration::from_millis(ms), min: Duration::from_millis(ms), runs: 5, size,
/// });
/// let suite = Suite {
///     problem: "hull2",
///     dist: "uniform",
///     sizes: vec![1000],
///     baseline: "tessera-auto",
///     rows: vec![
///         Row { id: "tessera-auto", name: "tessera Auto", kind: Kind::Tessera, cells: vec![done(2, 21)] },
///         Row { id: "f32", name: "some f32 crate", kind: Kind::Peer, cells: vec![done(1, 20)] },
///     ],
/// };
/// assert_eq!(suite.column(1000), Some(0));
/// assert_eq!(suite.reference_size(0), Some((21, true)));
/// assert_eq!(suite.median("f32", 1000), Some(Duration::from_millis(1)));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Suite {
    /// `"hull2"`, `"hull3"`, `"delaunay"` (side by side) or `"seeds"` (tessera's
    /// constructions).
    pub problem: &'static str,
    /// The distribution's name.
    pub dist: &'static str,
    /// The point counts, ascending.
    pub sizes: Vec<usize>,
    /// The id of the row that ratios are computed against (`tessera-auto`, `tessera`).
    pub baseline: &'static str,
    /// One row per peer.
    pub rows: Vec<Row>,
}

impl Suite {
    /// The row of peer `id`.
    pub fn row(&self, id: &str) -> Option<&Row> {
        self.rows.iter().find(|r| r.id == id)
    }

    /// The column of size `n`.
    pub fn column(&self, n: usize) -> Option<usize> {
        self.sizes.iter().position(|&m| m == n)
    }

    /// The exact count (hull size, number of triangles) at column `col`: the baseline's if it
    /// finished, else that of any other tessera row, else the count most peers agree on
    /// (marked `false`: not known to be exact); `None` when nothing finished or the peers are
    /// split evenly.
    pub fn reference_size(&self, col: usize) -> Option<(usize, bool)> {
        let sizes = |kind: Kind| {
            self.rows
                .iter()
                .filter(move |r| r.kind == kind)
                .filter_map(move |r| r.cells[col].sample().map(|s| s.size))
        };
        if let Some(s) = self.row(self.baseline).and_then(|r| r.cells[col].sample()) {
            return Some((s.size, true));
        }
        if let Some(s) = sizes(Kind::Tessera).next() {
            return Some((s, true));
        }
        let mut all: Vec<usize> = sizes(Kind::Peer).collect();
        all.sort_unstable();
        let mut counts: Vec<(usize, usize)> = all
            .chunk_by(|a, b| a == b)
            .map(|chunk| (chunk.len(), chunk[0]))
            .collect();
        counts.sort_unstable_by(|a, b| b.cmp(a));
        match counts[..] {
            [] => None,
            [(c1, _), (c2, _), ..] if c1 == c2 => None,
            [(_, s), ..] => Some((s, false)),
        }
    }

    /// The median of peer `id` at `n` points, if it finished.
    pub fn median(&self, id: &str, n: usize) -> Option<Duration> {
        let col = self.column(n)?;
        Some(self.row(id)?.cells[col].sample()?.median)
    }
}

/// The machine and the run that produced a report.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RunInfo {
    /// Processor model from /proc/cpuinfo.
    pub cpu: String,
    /// Logical cores available to the process.
    pub cores: usize,
    /// Installed memory.
    pub memory: String,
    /// `rustc -V`.
    pub rustc: String,
    /// Date and time (UTC) at the start.
    pub date: String,
    /// The command that reproduces the report.
    pub command: String,
    /// Load average at the start and at the end (from /proc/loadavg).
    pub load: (String, String),
    /// Wall time of the whole run.
    pub wall: Duration,
    /// The per-call time limit.
    pub limit: Duration,
    /// Whether this was a `--quick` smoke run.
    pub quick: bool,
    /// The options of this run that every per-table command repeats (`--quick`,
    /// `--max-n`, `--limit`), each with a leading space; empty for a default run.
    pub options: String,
    /// How often each call was repeated, as a phrase ("5–11 times or about 2 s").
    pub repetition: String,
}

/// The peak heap of one triangulation call, measured in a child process with
/// [`crate::alloc::Counting`].
#[derive(Clone, Debug, PartialEq)]
pub struct Memory {
    /// The peer's id.
    pub id: &'static str,
    /// The peer's display name.
    pub name: &'static str,
    /// The distribution.
    pub dist: &'static str,
    /// The number of input points.
    pub n: usize,
    /// The peak heap the call added on top of its input (bytes) and the number of
    /// triangles; or why it was not measured.
    pub outcome: Result<(usize, usize), String>,
}

/// The Delaunay output's own size in bytes per input point: about 2n triangles of three
/// `u32` (24 B/pt) plus their 6n `u32` half-edge twins (24 B/pt).
pub const OUTPUT_BYTES_PER_POINT: f64 = 48.0;

impl Memory {
    /// Bytes per input point beyond the input, and beyond input and
    /// [`OUTPUT_BYTES_PER_POINT`].
    ///
    /// ```
    /// use tessera_bench::markdown::Memory;
    /// let m = Memory { id: "t", name: "t", dist: "uniform", n: 1000, outcome: Ok((80_000, 1990)) };
    /// assert_eq!(m.per_point(), Some((80.0, 32.0)));
    /// ```
    pub fn per_point(&self) -> Option<(f64, f64)> {
        let (bytes, _) = self.outcome.as_ref().ok()?;
        let b = *bytes as f64 / self.n.max(1) as f64;
        Some((b, b - OUTPUT_BYTES_PER_POINT))
    }
}

/// A whole report.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Report {
    /// Machine and run.
    pub info: RunInfo,
    /// Every (problem, distribution).
    pub suites: Vec<Suite>,
    /// Peak heap of the Delaunay columns (empty when not measured).
    pub memory: Vec<Memory>,
    /// The EMST tables, one per distribution (empty when not measured).
    pub emst: Vec<crate::proximity::EmstSuite>,
    /// The nearest-site table (no sizes when not measured).
    pub nearest: crate::proximity::NearestSuite,
    /// The Voronoi cells table (no sizes when not measured).
    pub voronoi: crate::voronoi::Suite,
    /// The command-line table (no cells when not measured).
    pub cli: crate::cli::Suite,
    /// The constrained Delaunay tables (no sizes when not measured).
    pub cdt: crate::constrained::Suite,
    /// The polygon tables (empty when not measured).
    pub polygon: crate::polygons::Suite,
    /// The quality-meshing table against Triangle (not measured when not run).
    pub quality: crate::quality::Suite,
}

impl Report {
    /// The suite of `problem` on `dist`.
    pub fn suite(&self, problem: &str, dist: &str) -> Option<&Suite> {
        self.suites
            .iter()
            .find(|s| s.problem == problem && s.dist == dist)
    }
}

/// `n` as a power of ten (`10³`) when it is one, else with thousands separators.
///
/// ```
/// use tessera_bench::markdown::size_label;
/// assert_eq!(size_label(1_000_000), "10⁶");
/// assert_eq!(size_label(25_000), "25 000");
/// ```
pub fn size_label(n: usize) -> String {
    const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut m = n;
    let mut e = 0;
    while m >= 10 && m.is_multiple_of(10) {
        m /= 10;
        e += 1;
    }
    if m == 1 && e > 1 {
        let exp: String = e
            .to_string()
            .bytes()
            .map(|b| SUP[(b - b'0') as usize])
            .collect();
        return format!("10{exp}");
    }
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

/// Milliseconds with three significant digits.
///
/// ```
/// use std::time::Duration;
/// use tessera_bench::markdown::ms;
/// assert_eq!(ms(Duration::from_micros(1234)), "1.23");
/// assert_eq!(ms(Duration::from_millis(512)), "512");
/// assert_eq!(ms(Duration::from_micros(42)), "0.042");
/// assert_eq!(ms(Duration::from_nanos(312)), "0.00031");
/// ```
pub fn ms(d: Duration) -> String {
    let v = d.as_secs_f64() * 1e3;
    if v >= 100.0 {
        format!("{v:.0}")
    } else if v >= 10.0 {
        format!("{v:.1}")
    } else if v >= 1.0 {
        format!("{v:.2}")
    } else if v > 0.0 {
        // Two significant digits, at least three decimals: 0.042, 0.00031.
        let decimals = ((-v.log10()).ceil() as usize + 1).clamp(3, 9);
        format!("{v:.decimals$}")
    } else {
        "0".to_string()
    }
}

/// Three significant digits (at least one decimal below 100).
fn significant(v: f64) -> String {
    if v >= 100.0 {
        format!("{v:.0}")
    } else if v >= 10.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.2}")
    }
}

/// What a problem's count is: hull vertices or triangles.
fn count_label(problem: &str) -> &'static str {
    match problem {
        "delaunay" | "seeds" => "triangles",
        _ => "hull size",
    }
}

/// The `report` command (run from the repository root) before its options.
pub const COMMAND: &str =
    "cargo run --release --manifest-path crates/tessera-bench/Cargo.toml --bin report --";

/// The command that reproduces one table: this run's common options, then `selection`.
///
/// ```
/// use tessera_bench::markdown::{reproduce, RunInfo};
/// let info = RunInfo { options: " --quick".into(), ..Default::default() };
/// assert!(reproduce(&info, "--only seeds").ends_with("--bin report -- --quick --only seeds"));
/// ```
pub fn reproduce(info: &RunInfo, selection: &str) -> String {
    format!("{COMMAND}{} {selection}", info.options)
}

fn ratio(peer: Duration, base: Duration) -> String {
    let r = peer.as_secs_f64() / base.as_secs_f64().max(1e-12);
    if r >= 10.0 {
        format!("×{r:.0}")
    } else {
        format!("×{r:.2}")
    }
}

fn problem_title(problem: &str) -> &'static str {
    match problem {
        "hull2" => "2D convex hull",
        "hull3" => "3D convex hull",
        "delaunay" => "Delaunay triangulation",
        "seeds" => "Seed constructions (`triangulate::triangulate`)",
        _ => "other",
    }
}

/// Renders the whole `BENCHMARKS.md`: machine, command, goals, peers, one table per
/// (problem, distribution) and the scaling tables.
///
/// ```
/// let md = tessera_bench::markdown::render(&Default::default());
/// assert!(md.starts_with("# Benchmarks"));
/// assert!(md.contains("## Goals"));
/// ```
pub fn render(report: &Report) -> String {
    let mut out = String::new();
    let info = &report.info;
    let _ = writeln!(out, "# Benchmarks\n");
    let _ = writeln!(
        out,
        "Generated by `crates/tessera-bench` (`src/bin/report.rs`): tessera and its peers run \
         side by side in one process on the same seeded point sets. Do not edit by hand — \
         rerun the command below.\n"
    );
    if info.quick {
        let _ = writeln!(
            out,
            "> **Smoke run (`--quick`)**: few runs and small sizes only; the numbers show that \
             the harness works, not how fast anything is.\n"
        );
    }
    if let Some(load) = busy(info) {
        let _ = writeln!(
            out,
            "> **Busy machine**: the load average was {load} on {} cores during this run \
             (other processes were computing), so the timings are noisy; rerun on a quiet \
             machine before quoting them.\n",
            info.cores
        );
    }
    let _ = writeln!(out, "## Reproduce\n\n```sh\n{}\n```\n", info.command);
    let _ = writeln!(out, "## Machine\n");
    let _ = writeln!(out, "| | |\n|---|---|");
    let _ = writeln!(out, "| CPU | {} |", info.cpu);
    let _ = writeln!(out, "| cores (nproc) | {} |", info.cores);
    let _ = writeln!(out, "| memory | {} |", info.memory);
    let _ = writeln!(out, "| compiler | {} |", info.rustc);
    let _ = writeln!(
        out,
        "| profile | release (the bench crate's own profile: codegen-units = 1, no target-cpu flags) |"
    );
    let _ = writeln!(out, "| date (UTC) | {} |", info.date);
    let _ = writeln!(
        out,
        "| load average (1, 5, 15 min) at start / end | {} / {} |",
        info.load.0, info.load.1
    );
    let _ = writeln!(
        out,
        "| wall time of the run | {:.0} s |",
        info.wall.as_secs_f64()
    );
    let _ = writeln!(
        out,
        "| per-call time limit | {:.0} s |\n",
        info.limit.as_secs_f64()
    );
    let _ = writeln!(out, "## How to read the tables\n");
    let _ = writeln!(
        out,
        "* Cells are the **median wall time in ms** of one call, then the ratio to tessera's \
         default (`Auto` in 2D, `hull3d::convex_hull` in 3D): ×4 means four times slower \
         than tessera, ×0.5 twice as fast.\n\
         * Each call runs {} (fewer for calls longer than half that time, one for calls \
         longer than twice that time); the point set is generated once per (distribution, n), \
         and conversion into a peer's own point type is not timed.\n\
         * *hull size* is the number of hull vertices of tessera's exact hull (no points in \
         the interior of hull edges). The last column lists every size where a peer \
         disagrees with it — f32 peers and epsilon-based peers drop or add vertices.\n\
         * *skipped (est …)*: the growth seen at smaller sizes predicts a call over twice the \
         time limit; *timeout*: the call ran in a child process and was stopped at the limit \
         (plus the repetition budget and 10 s for generating the points); \
         peers that may take very long run in a child process.\n\
         * The *floor* row is one pass over the points (bounding box): the memory-bandwidth \
         limit any hull algorithm must pay.\n\
         * Delaunay tables: the ratio is to `delaunay::triangulate` (single-threaded), in the \
         seed table to `Method::Delaunay`. *triangles* is tessera's count, 2n − 2 − h for n \
         distinct points of which h lie on the hull boundary — the same for every \
         triangulation of the points — so the last column flags a peer whose output is not a \
         triangulation of all the points, and a tessera row that disagrees is a bug.\n\
         * Each table's own command is under its title (the whole report: above).\n",
        info.repetition
    );
    render_goals(&mut out, report);
    render_peers(&mut out);
    for problem in ["hull2", "hull3", "delaunay", "seeds"] {
        let suites: Vec<&Suite> = report
            .suites
            .iter()
            .filter(|s| s.problem == problem)
            .collect();
        let memory_here = problem == "delaunay" && !report.memory.is_empty();
        if suites.is_empty() && !memory_here {
            continue;
        }
        let _ = writeln!(out, "## {}\n", problem_title(problem));
        for suite in &suites {
            render_suite(&mut out, info, suite);
        }
        if problem == "delaunay" {
            render_memory(&mut out, info, &report.memory);
        }
        // The seed table has one distribution: its rows already are the scaling.
        if problem != "seeds" {
            render_scaling(&mut out, info, &suites);
        }
    }
    crate::proximity::render_emst(&mut out, info, &report.emst);
    crate::proximity::render_nearest(&mut out, info, &report.nearest);
    crate::voronoi::render(&mut out, info, &report.voronoi);
    crate::constrained::render(&mut out, info, &report.cdt);
    crate::polygons::render(&mut out, info, &report.polygon);
    crate::quality::render(&mut out, info, &report.quality);
    crate::cli::render(&mut out, info, &report.cli);
    out
}

/// What a reader must know to read one table.
fn suite_note(suite: &Suite) -> Option<String> {
    match (suite.problem, suite.dist) {
        ("delaunay", "circle") => Some(
            "Points on the unit circle rounded to f64: nearly all on the hull and all nearly \
             cocircular, the worst case for algorithms that sweep or walk the hull. spade and \
             delaunator run in a child process stopped at the time limit; a larger size is \
             skipped after a timeout or when the growth so far predicts one (their growth \
             exponents are in the scaling table)."
                .into(),
        ),
        ("delaunay", "grid") => Some(
            "Integer lattice, shuffled: every unit square's four corners are cocircular, so \
             the Delaunay triangulation is not unique; counts still agree (2n − 2 − h)."
                .into(),
        ),
        ("delaunay", "clustered") => Some(format!(
            "{} gaussian clusters (σ = 0.01) with centres uniform in the unit square \
             (`tessera_bench::clustered`).",
            crate::CLUSTERS
        )),
        ("seeds", _) => Some(format!(
            "Uniform points. `Method::Greedy` refuses more than `greedy::MAX_POINTS` = {} \
             points (it sorts all n(n − 1)/2 pairs); `Method::Lawson` is the scan followed by Lawson's flips, and the flips \
             row times `triangulate::lawson(points, Method::Scan)` and shows how many flips it \
             made. The slow constructions run in a child process stopped at the time limit.",
            tessera::triangulate::greedy::MAX_POINTS
        )),
        _ => None,
    }
}

fn render_memory(out: &mut String, info: &RunInfo, memory: &[Memory]) {
    let Some(first) = memory.first() else {
        return;
    };
    let _ = writeln!(
        out,
        "### Delaunay triangulation — peak heap, n = {} {} points\n",
        size_label(first.n),
        first.dist
    );
    let _ = writeln!(out, "`{}`\n", reproduce(info, "--only memory"));
    let _ = writeln!(
        out,
        "Measured in a child process with a counting global allocator: the largest net heap \
         growth during one call, over every thread, on top of the input already in memory \
         ({} B/pt as `[f64; 2]` or the peer's own point type; spade's by-value input is built \
         before the call). *Beyond input + output* subtracts tessera's output size, {} B/pt \
         (2n triangles of three `u32` and 6n `u32` half-edge twins), from every row; the \
         peers' own outputs differ (spade keeps a full DCEL; delaunator's `usize` triangles and \
         half-edges alone are 96 B/pt).\n",
        16, OUTPUT_BYTES_PER_POINT
    );
    let _ = writeln!(
        out,
        "| implementation | peak heap added | B/pt beyond input | B/pt beyond input + output (48 B/pt) | triangles |\n|---|---:|---:|---:|---:|"
    );
    for m in memory {
        let (b, bo) = m.per_point().unwrap_or((f64::NAN, f64::NAN));
        let _ = match &m.outcome {
            Ok((bytes, tris)) => writeln!(
                out,
                "| {} | {:.1} MiB | {b:.1} | {bo:.1} | {tris} |",
                escape(m.name),
                *bytes as f64 / (1024.0 * 1024.0)
            ),
            Err(e) => writeln!(out, "| {} | {} | — | — | — |", escape(m.name), escape(e)),
        };
    }
    out.push('\n');
}

/// The highest one-minute load average seen at the start or end of the run, when it is above
/// half the core count.
fn busy(info: &RunInfo) -> Option<f64> {
    let first = |s: &str| s.split_whitespace().next()?.parse::<f64>().ok();
    let load = [first(&info.load.0), first(&info.load.1)]
        .into_iter()
        .flatten()
        .fold(f64::NAN, f64::max);
    (load > info.cores.max(1) as f64 / 2.0).then_some(load)
}

fn render_suite(out: &mut String, info: &RunInfo, suite: &Suite) {
    // Error messages become numbered notes under the table so that cells stay short.
    let mut notes: Vec<String> = Vec::new();
    let _ = writeln!(
        out,
        "### {} — {} (median ms, ratio to tessera)\n",
        problem_title(suite.problem),
        suite.dist
    );
    let selection = match suite.problem {
        "seeds" => "--only seeds".to_string(),
        p => format!("--only {p} --dist {}", suite.dist),
    };
    let _ = writeln!(out, "`{}`\n", reproduce(info, &selection));
    if let Some(note) = suite_note(suite) {
        let _ = writeln!(out, "{note}\n");
    }
    let label = count_label(suite.problem);
    let mut header = String::from("| implementation |");
    let mut rule = String::from("|---|");
    for &n in &suite.sizes {
        let _ = write!(header, " n = {} |", size_label(n));
        rule.push_str("---:|");
    }
    let _ = write!(header, " {label} differ |");
    rule.push_str("---|");
    let _ = writeln!(out, "{header}\n{rule}");
    for row in &suite.rows {
        let mut line = format!("| {} |", escape(row.name));
        let mut differs = Vec::new();
        for (col, cell) in row.cells.iter().enumerate() {
            let n = suite.sizes[col];
            let text = match cell {
                Outcome::Done(s) => {
                    let base = suite.median(suite.baseline, n);
                    let time = match base {
                        Some(b) if row.id != suite.baseline => {
                            format!("{} ({})", ms(s.median), ratio(s.median, b))
                        }
                        _ => ms(s.median),
                    };
                    if row.kind == Kind::Flips {
                        format!("{time}, {} flips", s.size)
                    } else {
                        time
                    }
                }
                Outcome::Failed(e) => {
                    let k = notes.iter().position(|m| m == e).unwrap_or_else(|| {
                        notes.push(e.clone());
                        notes.len() - 1
                    });
                    format!("error [{}]", k + 1)
                }
                Outcome::Skipped(why) => escape(why),
            };
            let _ = write!(line, " {text} |");
            if let (Outcome::Done(s), Some((exact, _)), false) = (
                cell,
                suite.reference_size(col),
                matches!(row.kind, Kind::Floor | Kind::Flips),
            ) {
                if s.size != exact {
                    differs.push(format!("{}: {} (exact {})", size_label(n), s.size, exact));
                }
            }
        }
        let diff = match (row.kind, differs.is_empty()) {
            (Kind::Floor | Kind::Flips, _) => "—".to_string(),
            (_, true) => "no".to_string(),
            (Kind::Tessera, false) => format!("**BUG** {}", differs.join("; ")),
            (Kind::Peer, false) => differs.join("; "),
        };
        let _ = writeln!(line, " {diff} |");
        out.push_str(&line);
    }
    let mut sizes_line = format!("| *{label}* |");
    for col in 0..suite.sizes.len() {
        let text = match suite.reference_size(col) {
            Some((s, true)) => s.to_string(),
            Some((s, false)) => format!("{s} (peers' majority)"),
            None if suite
                .rows
                .iter()
                .any(|r| r.kind == Kind::Peer && r.cells[col].sample().is_some()) =>
            {
                "peers disagree".to_string()
            }
            None => "—".to_string(),
        };
        let _ = write!(sizes_line, " {text} |");
    }
    let _ = writeln!(out, "{sizes_line} |\n");
    for (k, note) in notes.iter().enumerate() {
        let _ = writeln!(out, "[{}] {}  ", k + 1, escape(note));
    }
    if !notes.is_empty() {
        out.push('\n');
    }
}

fn render_scaling(out: &mut String, info: &RunInfo, suites: &[&Suite]) {
    let Some(first) = suites.first() else {
        return;
    };
    let _ = writeln!(
        out,
        "### {} — scaling per algorithm (ns per input point; constant = linear, growing \
         like log n = n log n, growing tenfold per decade = quadratic)\n",
        problem_title(first.problem)
    );
    let _ = writeln!(
        out,
        "`{}`\n",
        reproduce(info, &format!("--only {}", first.problem))
    );
    let mut sizes: Vec<usize> = suites
        .iter()
        .flat_map(|s| s.sizes.iter().copied())
        .collect();
    sizes.sort_unstable();
    sizes.dedup();
    // Every algorithm that appears in any suite, in first-seen order.
    let mut algorithms: Vec<(&'static str, &'static str)> = Vec::new();
    for suite in suites {
        for row in &suite.rows {
            if !algorithms.iter().any(|(id, _)| *id == row.id) {
                algorithms.push((row.id, row.name));
            }
        }
    }
    for (id, name) in algorithms {
        let _ = writeln!(out, "**{}**\n", escape(name));
        let mut header = String::from("| distribution |");
        let mut rule = String::from("|---|");
        for &n in &sizes {
            let _ = write!(header, " {} |", size_label(n));
            rule.push_str("---:|");
        }
        let _ = writeln!(out, "{header} growth exponent |\n{rule}---:|");
        for suite in suites {
            let mut line = format!("| {} |", suite.dist);
            let mut measured = Vec::new();
            for &n in &sizes {
                let text = match suite.median(id, n) {
                    Some(t) => {
                        measured.push((n, t));
                        significant(t.as_secs_f64() * 1e9 / n as f64)
                    }
                    None => match suite
                        .column(n)
                        .and_then(|c| suite.row(id).map(|r| &r.cells[c]))
                    {
                        Some(Outcome::Skipped(_)) => "skipped".to_string(),
                        Some(Outcome::Failed(_)) => "error".to_string(),
                        _ => "—".to_string(),
                    },
                };
                let _ = write!(line, " {text} |");
            }
            let _ = writeln!(line, " {} |", growth_exponent(&measured));
            out.push_str(&line);
        }
        out.push('\n');
    }
}

/// The fitted exponent `e` of `t ~ n^e` between the two largest measured sizes with at least
/// 0.5 ms of work (smaller timings are dominated by noise), as text.
///
/// ```
/// use std::time::Duration;
/// use tessera_bench::markdown::growth_exponent;
/// let pts = [(10_000, Duration::from_millis(1)), (100_000, Duration::from_millis(100))];
/// assert_eq!(growth_exponent(&pts), "2.00");
/// assert_eq!(growth_exponent(&pts[..1]), "—");
/// ```
pub fn growth_exponent(measured: &[(usize, Duration)]) -> String {
    let usable: Vec<&(usize, Duration)> = measured
        .iter()
        .filter(|(_, t)| *t >= Duration::from_micros(500))
        .collect();
    let pair = match usable.len() {
        0 | 1 if measured.len() >= 2 => {
            (&measured[measured.len() - 2], &measured[measured.len() - 1])
        }
        0 | 1 => return "—".to_string(),
        len => (usable[len - 2], usable[len - 1]),
    };
    let ((n1, t1), (n2, t2)) = pair;
    let e = (t2.as_secs_f64() / t1.as_secs_f64().max(1e-12)).ln() / (*n2 as f64 / *n1 as f64).ln();
    format!("{e:.2}")
}

fn escape(s: &str) -> String {
    s.replace('|', "\\|")
}

fn seconds(d: Duration) -> String {
    format!("{:.3} s", d.as_secs_f64())
}

/// One goal of the issue: what it asks, what was measured, whether it is met.
#[derive(Clone, Debug, PartialEq)]
pub struct Goal {
    /// The goal as stated.
    pub goal: String,
    /// The measured numbers.
    pub measured: String,
    /// `Some(true)` met, `Some(false)` not met, `None` not measured in this run.
    pub met: Option<bool>,
}

/// The goals of the benchmark issues (hulls, Delaunay, Voronoi, proximity, the CLI, the
/// constrained Delaunay triangulation, polygons and quality meshes), checked against `report`.
///
/// ```
/// // An empty report measured nothing.
/// let goals = tessera_bench::markdown::goals(&Default::default());
/// assert_eq!(goals.len(), 23);
/// assert!(goals.iter().all(|g| g.met.is_none()));
/// ```
pub fn goals(report: &Report) -> Vec<Goal> {
    let mut out = Vec::new();

    // Goal 1: 2D uniform 10^7, at least 4x faster than geo.
    let n = 10_000_000;
    let s = report.suite("hull2", "uniform");
    let t = s.and_then(|s| s.median("tessera-auto", n));
    let g = s.and_then(|s| s.median("geo-quickhull", n));
    let f = s.and_then(|s| s.median("floor", n));
    out.push(match (t, g) {
        (Some(t), Some(g)) => Goal {
            goal: "2D hull of 10⁷ uniform points ≥ 4× faster than geo's ConvexHull".into(),
            measured: format!(
                "tessera Auto {}, geo {}: {}{}",
                seconds(t),
                seconds(g),
                faster(t, g),
                f.map(|f| format!(
                    "; one pass over the points {} (tessera = {:.1} passes)",
                    seconds(f),
                    t.as_secs_f64() / f.as_secs_f64().max(1e-12)
                ))
                .unwrap_or_default()
            ),
            met: Some(g.as_secs_f64() >= 4.0 * t.as_secs_f64()),
        },
        _ => not_measured(
            "2D hull of 10⁷ uniform points ≥ 4× faster than geo's ConvexHull",
            s,
            "tessera-auto",
            n,
        ),
    });

    // Goal 2: 3D cube 10^6, at least as fast as the fastest peer with the exact hull size.
    let n = 1_000_000;
    let text = "3D hull of 10⁶ points in a cube at least as fast as the fastest crate";
    let s = report.suite("hull3", "cube");
    match (s, s.and_then(|s| s.median("tessera", n))) {
        (Some(s), Some(t)) => {
            let col = s.column(n).unwrap_or(0);
            let exact = s.reference_size(col).map(|(v, _)| v);
            let mut best: Option<(&str, Duration)> = None;
            let mut lossy = Vec::new();
            for row in s.rows.iter().filter(|r| r.kind == Kind::Peer) {
                if let Some(smp) = row.cells[col].sample() {
                    if Some(smp.size) == exact {
                        if best.is_none_or(|(_, b)| smp.median < b) {
                            best = Some((row.name, smp.median));
                        }
                    } else {
                        lossy.push(format!(
                            "{} {} with {} vertices",
                            row.name,
                            seconds(smp.median),
                            smp.size
                        ));
                    }
                }
            }
            out.push(Goal {
                goal: text.into(),
                measured: format!(
                    "tessera {}{}{}",
                    seconds(t),
                    match best {
                        Some((name, b)) =>
                            format!("; fastest exact-size crate: {name} {}", seconds(b)),
                        None => "; no crate finished with the exact hull size".into(),
                    },
                    if lossy.is_empty() {
                        String::new()
                    } else {
                        format!(
                            "; wrong hull size (exact {}): {}",
                            exact.unwrap_or(0),
                            lossy.join(", ")
                        )
                    }
                ),
                met: Some(best.is_none_or(|(_, b)| t <= b)),
            });
        }
        _ => out.push(not_measured(text, s, "tessera", n)),
    }

    // Goal 3: 3D sphere 10^6 under 5 s.
    let text = "3D hull of 10⁶ points on a sphere (every point on the hull) in under 5 s";
    let s = report.suite("hull3", "sphere");
    match s.and_then(|s| s.median("tessera", n)) {
        Some(t) => {
            let others: Vec<String> = s
                .map(|s| {
                    s.rows
                        .iter()
                        .filter(|r| r.kind == Kind::Peer)
                        .filter_map(|r| {
                            let c = s.column(n)?;
                            Some(match &r.cells[c] {
                                Outcome::Done(x) => format!("{} {}", r.name, seconds(x.median)),
                                Outcome::Failed(e) => format!("{}: error ({e})", r.name),
                                Outcome::Skipped(w) => format!("{}: {w}", r.name),
                            })
                        })
                        .collect()
                })
                .unwrap_or_default();
            out.push(Goal {
                goal: text.into(),
                measured: format!("tessera {}; {}", seconds(t), others.join("; ")),
                met: Some(t < Duration::from_secs(5)),
            });
        }
        None => out.push(not_measured(text, s, "tessera", n)),
    }

    // Goal 4: scaling visible, gift wrapping's O(nh) on circles included.
    let text = "each algorithm's scaling visible, gift wrapping's O(nh) on circles included";
    let s = report.suite("hull2", "circle");
    let gw: Vec<(usize, Duration)> = s
        .map(|s| {
            s.sizes
                .iter()
                .filter_map(|&n| s.median("tessera-gift-wrap", n).map(|t| (n, t)))
                .collect()
        })
        .unwrap_or_default();
    out.push(Goal {
        goal: text.into(),
        measured: if s.is_none() {
            "not measured: this run did not include the 2D circle suite".into()
        } else if gw.len() >= 2 {
            format!(
                "scaling tables below; gift wrap on circles measured at n = {}, growth exponent {} (2 = quadratic)",
                gw.iter().map(|(n, _)| size_label(*n)).collect::<Vec<_>>().join(", "),
                growth_exponent(&gw)
            )
        } else {
            "gift wrap on circles was measured at fewer than two sizes".into()
        },
        met: s.map(|_| gw.len() >= 2),
    });
    delaunay_goals(report, &mut out);
    voronoi_goal(report, &mut out);
    proximity_goals(report, &mut out);
    crate::cli::goals(&report.cli, &mut out);
    crate::constrained::goals(&report.cdt, &mut out);
    crate::polygons::goals(&report.polygon, &mut out);
    crate::quality::goals(&report.quality, &mut out);
    out
}

/// Issue 4 item 7: Voronoi cells of 10^6 uniform sites clipped to a box at least 1.5x faster
/// than the faster of delaunator + circumcentres and spade's Voronoi edges.
fn voronoi_goal(report: &Report, out: &mut Vec<Goal>) {
    let n = 1_000_000;
    let goal = "Voronoi cells of 10⁶ uniform sites clipped to a box ≥ 1.5× faster than delaunator + circumcentres and spade's Voronoi edges";
    let s = &report.voronoi;
    let t = s.median("tessera-cells", n);
    let par = s.median("tessera-cells-parallel", n);
    let peer = ["delaunator-circumcentres", "spade-voronoi-edges"]
        .into_iter()
        .filter_map(|id| Some((id, s.median(id, n)?)))
        .min_by_key(|p| p.1);
    out.push(match (t, peer) {
        (Some(t), Some((id, p))) => Goal {
            goal: goal.into(),
            measured: format!(
                "tessera one thread {}: {}{}; vs {id} {}",
                seconds(t),
                faster(t, p),
                par.map_or(String::new(), |q| format!(
                    "; on every core {}: {}",
                    seconds(q),
                    faster(q, p)
                )),
                seconds(p)
            ),
            met: Some(p.as_secs_f64() >= 1.5 * t.as_secs_f64()),
        },
        _ => Goal {
            goal: goal.into(),
            measured: "not measured: this run did not include the voronoi suite at n = 10⁶".into(),
            met: s.sizes.contains(&n).then_some(false),
        },
    });
}

/// Issue 4 item 7: EMST at 10^6 at least twice as fast as the faster Delaunay + Kruskal peer;
/// 10 nearest sites for 10^6 queries among 10^6 sites at least as fast as kiddo. Issue 12
/// item 5: one query at a time (nearest, k = 1, k = 10) at least as fast as kiddo's loop.
fn proximity_goals(report: &Report, out: &mut Vec<Goal>) {
    let n = 1_000_000;
    let goal =
        "EMST of 10⁶ uniform points ≥ 2× faster than the faster of delaunator / spade + Kruskal";
    let s = report.emst.iter().find(|s| s.dist == "uniform");
    let t = s.and_then(|s| s.median("tessera-emst", n));
    let par = s.and_then(|s| s.median("tessera-emst-parallel", n));
    let peer = s.and_then(|s| {
        ["delaunator-kruskal", "spade-kruskal"]
            .into_iter()
            .filter_map(|id| Some((id, s.median(id, n)?)))
            .min_by_key(|p| p.1)
    });
    out.push(match (t, peer) {
        (Some(t), Some((id, p))) => Goal {
            goal: goal.into(),
            measured: format!(
                "tessera {}, {id} {}: {}{}",
                seconds(t),
                seconds(p),
                faster(t, p),
                par.map_or(String::new(), |q| format!(
                    "; emst_parallel on every core {}: {}",
                    seconds(q),
                    faster(q, p)
                ))
            ),
            met: Some(p.as_secs_f64() >= 2.0 * t.as_secs_f64()),
        },
        _ => Goal {
            goal: goal.into(),
            measured: "not measured: this run did not include uniform EMST at n = 10⁶".into(),
            met: s.filter(|s| s.sizes.contains(&n)).map(|_| false),
        },
    });
    let goal = "10 nearest sites of 10⁶ queries among 10⁶ sites at least as fast as kiddo ImmutableKdTree (one thread each)";
    let s = &report.nearest;
    let t = s.k_median("tessera-sites", n);
    let k = s.k_median("kiddo", n);
    let par = s.k_median("tessera-sites-parallel", n);
    out.push(match (t, k) {
        (Some(t), Some(k)) => Goal {
            goal: goal.into(),
            measured: format!(
                "tessera {}, kiddo {}: {}{}",
                seconds(t),
                seconds(k),
                faster(t, k),
                par.map_or(String::new(), |p| format!(
                    "; tessera on every core {}",
                    seconds(p)
                ))
            ),
            met: Some(t <= k),
        },
        _ => Goal {
            goal: goal.into(),
            measured: "not measured: this run did not include the nearest suite at n = 10⁶".into(),
            met: s.has("uniform", n).then_some(false),
        },
    });
    // Issue 12 item 5: one query at a time, in random order, as a user's loop.
    let goal = "One query at a time (10⁶ uniform queries in random order among 10⁶ sites): `nearest`, `k_nearest(q, 1)` and `k_nearest(q, 10)` each at least as fast as kiddo's `nearest_one` / `nearest_n` loop (one thread each)";
    let names = ["nearest", "k = 1", "k = 10"];
    let pairs: Vec<Option<(Duration, Duration)>> = (0..3)
        .map(|i| {
            Some((
                s.single_median("tessera-sites", n, i)?,
                s.single_median("kiddo", n, i)?,
            ))
        })
        .collect();
    out.push(if pairs.iter().all(Option::is_some) {
        let pairs: Vec<(Duration, Duration)> = pairs.into_iter().flatten().collect();
        Goal {
            goal: goal.into(),
            measured: names
                .iter()
                .zip(&pairs)
                .map(|(name, &(t, k))| {
                    format!(
                        "{name}: tessera {}, kiddo {}: {}",
                        seconds(t),
                        seconds(k),
                        faster(t, k)
                    )
                })
                .collect::<Vec<_>>()
                .join("; "),
            met: Some(pairs.iter().all(|&(t, k)| t <= k)),
        }
    } else {
        Goal {
            goal: goal.into(),
            measured: "not measured: this run did not include the nearest suite at n = 10⁶".into(),
            met: s.has("uniform", n).then_some(false),
        }
    });
}

/// The faster of the Delaunay peers at `n` among those whose triangle count is tessera's
/// (a proper triangulation of all the points), and a note for each peer that is not.
fn fastest_delaunay_peer(
    suite: &Suite,
    n: usize,
) -> (Option<(&'static str, Duration)>, Vec<String>) {
    let Some(col) = suite.column(n) else {
        return (None, Vec::new());
    };
    let exact = suite.reference_size(col).map(|(v, _)| v);
    let mut best: Option<(&'static str, Duration)> = None;
    let mut notes = Vec::new();
    for row in suite.rows.iter().filter(|r| r.kind == Kind::Peer) {
        match &row.cells[col] {
            Outcome::Done(smp) if Some(smp.size) == exact => {
                if best.is_none_or(|(_, b)| smp.median < b) {
                    best = Some((row.name, smp.median));
                }
            }
            Outcome::Done(smp) => notes.push(format!(
                "{} {} with {} triangles (exact {})",
                row.name,
                seconds(smp.median),
                smp.size,
                exact.unwrap_or(0)
            )),
            Outcome::Failed(e) => notes.push(format!("{}: error ({e})", row.name)),
            Outcome::Skipped(w) => notes.push(format!("{}: {w}", row.name)),
        }
    }
    (best, notes)
}

fn with_notes(text: String, notes: &[String]) -> String {
    if notes.is_empty() {
        text
    } else {
        format!("{text}; {}", notes.join("; "))
    }
}

/// The Delaunay goals of issue 3.
fn delaunay_goals(report: &Report, out: &mut Vec<Goal>) {
    const SEQ: &str = "tessera-delaunay";
    const PAR: &str = "tessera-parallel";
    let n = 1_000_000;

    // Speed on uniform points against the faster peer.
    let text = "Delaunay of 10⁶ uniform points (single-threaded) ≥ 2× faster than the faster of spade and delaunator";
    let s = report.suite("delaunay", "uniform");
    out.push(match (s, s.and_then(|s| s.median(SEQ, n))) {
        (Some(s), Some(t)) => {
            let (best, notes) = fastest_delaunay_peer(s, n);
            match best {
                Some((name, b)) => Goal {
                    goal: text.into(),
                    measured: with_notes(
                        format!(
                            "tessera {}, {name} {}: {}",
                            seconds(t),
                            seconds(b),
                            faster(t, b)
                        ),
                        &notes,
                    ),
                    met: Some(b.as_secs_f64() >= 2.0 * t.as_secs_f64()),
                },
                None => Goal {
                    goal: text.into(),
                    measured: with_notes(
                        format!(
                            "tessera {}; no peer finished with the exact count",
                            seconds(t)
                        ),
                        &notes,
                    ),
                    met: None,
                },
            }
        }
        _ => not_measured(text, s, SEQ, n),
    });

    // No slower than the faster peer on the harder distributions.
    let text = "Delaunay of 10⁶ gaussian, clustered and grid points no slower than the faster of spade and delaunator";
    let mut parts = Vec::new();
    let mut met: Option<bool> = None;
    for dist in ["gaussian", "clustered", "grid"] {
        let s = report.suite("delaunay", dist);
        match (s, s.and_then(|s| s.median(SEQ, n))) {
            (Some(s), Some(t)) => {
                let (best, notes) = fastest_delaunay_peer(s, n);
                let ok = best.is_none_or(|(_, b)| t <= b);
                met = Some(met.unwrap_or(true) && ok);
                parts.push(with_notes(
                    match best {
                        Some((name, b)) => format!(
                            "{dist}: tessera {}, {name} {} ({})",
                            seconds(t),
                            seconds(b),
                            faster(t, b)
                        ),
                        None => format!("{dist}: tessera {}, no peer finished", seconds(t)),
                    },
                    &notes,
                ));
            }
            _ => {
                let g = not_measured(text, s, SEQ, n);
                if g.met == Some(false) {
                    met = Some(false);
                }
                parts.push(format!("{dist}: {}", g.measured));
            }
        }
    }
    out.push(Goal {
        goal: text.into(),
        measured: parts.join("; "),
        met,
    });

    // Points on a circle against tessera's own uniform time.
    let text = "Delaunay of 10⁶ points on a circle within 2× of tessera's uniform time";
    let c = report.suite("delaunay", "circle");
    let u = report.suite("delaunay", "uniform");
    out.push(
        match (
            c.and_then(|s| s.median(SEQ, n)),
            u.and_then(|s| s.median(SEQ, n)),
        ) {
            (Some(tc), Some(tu)) => Goal {
                goal: text.into(),
                measured: format!(
                    "circle {}, uniform {}: ×{:.2}",
                    seconds(tc),
                    seconds(tu),
                    tc.as_secs_f64() / tu.as_secs_f64().max(1e-12)
                ),
                met: Some(tc.as_secs_f64() <= 2.0 * tu.as_secs_f64()),
            },
            (None, _) => not_measured(text, c, SEQ, n),
            (_, None) => not_measured(text, u, SEQ, n),
        },
    );

    // The parallel build against the sequential one.
    let n7 = 10_000_000;
    let text =
        "triangulate_parallel on 10⁷ uniform points ≥ 1.7× faster than triangulate (2 cores)";
    out.push(
        match (
            u.and_then(|s| s.median(SEQ, n7)),
            u.and_then(|s| s.median(PAR, n7)),
        ) {
            (Some(ts), Some(tp)) => Goal {
                goal: text.into(),
                measured: format!(
                    "triangulate {}, triangulate_parallel {}: ×{:.2} on {} cores",
                    seconds(ts),
                    seconds(tp),
                    ts.as_secs_f64() / tp.as_secs_f64().max(1e-12),
                    report.info.cores
                ),
                met: Some(ts.as_secs_f64() >= 1.7 * tp.as_secs_f64()),
            },
            (None, _) => not_measured(text, u, SEQ, n7),
            (_, None) => not_measured(text, u, PAR, n7),
        },
    );

    // Peak heap.
    let text =
        "Delaunay peak heap ≤ 40 B/point beyond the input (16 B/pt) and the output (48 B/pt)";
    let tessera = report.memory.iter().find(|m| m.id == SEQ);
    let all: Vec<String> = report
        .memory
        .iter()
        .map(|m| match m.per_point() {
            Some((b, bo)) => format!(
                "{} {b:.1} B/pt beyond input, {bo:.1} beyond input + output",
                m.name
            ),
            None => format!(
                "{}: {}",
                m.name,
                m.outcome.as_ref().err().map_or("—", |e| e.as_str())
            ),
        })
        .collect();
    out.push(Goal {
        goal: text.into(),
        measured: if all.is_empty() {
            "not measured: this run did not include the memory measurement".into()
        } else {
            format!(
                "n = {} {}: {}",
                size_label(report.memory[0].n),
                report.memory[0].dist,
                all.join("; ")
            )
        },
        met: tessera.map(|m| m.per_point().is_some_and(|(_, bo)| bo <= 40.0)),
    });
}

/// "2.50× faster" or "2.50× slower": `ours` against `theirs`.
fn faster(ours: Duration, theirs: Duration) -> String {
    let r = theirs.as_secs_f64() / ours.as_secs_f64().max(1e-12);
    if r >= 1.0 {
        format!("{r:.2}× faster")
    } else {
        format!("{:.2}× slower", 1.0 / r.max(1e-12))
    }
}

fn not_measured(goal: &str, suite: Option<&Suite>, id: &str, n: usize) -> Goal {
    let why = match suite.and_then(|s| Some((s, s.column(n)?))) {
        None => format!(
            "not measured: this run did not include {} at n = {}",
            suite.map_or("this distribution", |s| s.dist),
            size_label(n)
        ),
        Some((s, col)) => match s.row(id).map(|r| &r.cells[col]) {
            Some(Outcome::Failed(e)) => format!("tessera failed: {e}"),
            Some(Outcome::Skipped(w)) => format!("tessera {w}"),
            _ => "a peer needed for the comparison did not finish".into(),
        },
    };
    let met = suite.and_then(|s| s.column(n)).map(|_| false);
    Goal {
        goal: goal.into(),
        measured: why,
        met,
    }
}

fn render_peers(out: &mut String) {
    let _ = writeln!(out, "## Peers\n");
    let _ = writeln!(
        out,
        "| crate | version | called | note |\n|---|---|---|---|"
    );
    for (krate, called, note) in crate::peers::PEER_CRATES {
        let version = crate::peers::locked_version(krate).unwrap_or("?");
        let _ = writeln!(out, "| {krate} | {version} | {called} | {note} |");
    }
    let _ = writeln!(
        out,
        "\nNot included: `qhull` (bindings to the C library) needs libclang for bindgen at \
         build time. `spade` and `delaunator` are peers of the Delaunay and EMST suites (spade of the constrained and polygon suites too); `kiddo` of the nearest-site suite only; `cdt` of the constrained and polygon suites, `earcutr` of the polygon suite. The quality suite's peer is Jonathan Shewchuk's Triangle (`triangle -pq30`) through PyPI's `triangle` package in a Python child process, not a crate; its version is in that section.\n"
    );
}

fn render_goals(out: &mut String, report: &Report) {
    let _ = writeln!(out, "## Goals\n");
    let _ = writeln!(out, "| goal | measured | met |\n|---|---|---|");
    for g in goals(report) {
        let met = match g.met {
            Some(true) => "**yes**",
            Some(false) => "**no**",
            None => "not measured",
        };
        let _ = writeln!(out, "| {} | {} | {met} |", g.goal, escape(&g.measured));
    }
    out.push('\n');
}

#[cfg(test)]
mod tests {
    use super::*;

    fn done(ms_: u64, size: usize) -> Outcome {
        Outcome::Done(Sample {
            median: Duration::from_millis(ms_),
            min: Duration::from_millis(ms_),
            runs: 5,
            size,
        })
    }

    fn report() -> Report {
        let sizes = vec![1_000_000, 10_000_000];
        let hull2 = Suite {
            problem: "hull2",
            dist: "uniform",
            sizes: sizes.clone(),
            baseline: "tessera-auto",
            rows: vec![
                Row {
                    id: "tessera-auto",
                    name: "tessera Auto",
                    kind: Kind::Tessera,
                    cells: vec![done(10, 30), done(100, 40)],
                },
                Row {
                    id: "geo-quickhull",
                    name: "geo",
                    kind: Kind::Peer,
                    cells: vec![done(50, 30), done(500, 40)],
                },
                Row {
                    id: "quickhull2d",
                    name: "quickhull | f32",
                    kind: Kind::Peer,
                    cells: vec![done(5, 29), Outcome::Failed("boom".into())],
                },
                Row {
                    id: "floor",
                    name: "floor",
                    kind: Kind::Floor,
                    cells: vec![done(2, 1_000_000), done(20, 10_000_000)],
                },
            ],
        };
        let circle = Suite {
            dist: "circle",
            rows: vec![Row {
                id: "tessera-gift-wrap",
                name: "tessera GiftWrap",
                kind: Kind::Tessera,
                cells: vec![done(1, 1000), Outcome::Skipped("skipped (est 90 s)".into())],
            }],
            sizes: vec![1000, 1_000_000],
            ..hull2.clone()
        };
        let cube = Suite {
            problem: "hull3",
            dist: "cube",
            sizes: vec![1_000_000],
            baseline: "tessera",
            rows: vec![
                Row {
                    id: "tessera",
                    name: "tessera hull3d",
                    kind: Kind::Tessera,
                    cells: vec![Outcome::Failed("not yet".into())],
                },
                Row {
                    id: "parry3d",
                    name: "parry3d",
                    kind: Kind::Peer,
                    cells: vec![done(180, 300)],
                },
            ],
        };
        Report {
            info: RunInfo {
                command: "cargo run --release -p tessera-bench --bin report".into(),
                cores: 2,
                load: ("3.5 2.0 1.0".into(), "0.5 0.4 0.3".into()),
                ..RunInfo::default()
            },
            suites: vec![hull2, circle, cube],
            memory: Vec::new(),
            ..Report::default()
        }
    }

    fn tri_row(id: &'static str, kind: Kind, cells: Vec<Outcome>) -> Row {
        Row {
            id,
            name: id,
            kind,
            cells,
        }
    }

    /// The Delaunay suites at 10^6 (and 10^7 for uniform) with the peak heap.
    fn delaunay_report() -> Report {
        let suite = |dist, sizes: Vec<usize>, rows| Suite {
            problem: "delaunay",
            dist,
            sizes,
            baseline: "tessera-delaunay",
            rows,
        };
        let uniform = suite(
            "uniform",
            vec![1_000_000, 10_000_000],
            vec![
                tri_row(
                    "tessera-delaunay",
                    Kind::Tessera,
                    vec![done(200, 1999), done(2400, 19999)],
                ),
                tri_row(
                    "tessera-parallel",
                    Kind::Tessera,
                    vec![done(150, 1999), done(1200, 19999)],
                ),
                tri_row(
                    "spade",
                    Kind::Peer,
                    vec![done(500, 1999), done(6000, 19999)],
                ),
                tri_row(
                    "delaunator",
                    Kind::Peer,
                    vec![done(450, 1999), done(5000, 19999)],
                ),
            ],
        );
        let grid = suite(
            "grid",
            vec![1_000_000],
            vec![
                tri_row("tessera-delaunay", Kind::Tessera, vec![done(300, 1980)]),
                tri_row("spade", Kind::Peer, vec![done(500, 1980)]),
                // A faster peer with the wrong count does not count as the faster peer.
                tri_row("delaunator", Kind::Peer, vec![done(100, 1970)]),
            ],
        );
        let gaussian = suite(
            "gaussian",
            vec![1_000_000],
            vec![
                tri_row("tessera-delaunay", Kind::Tessera, vec![done(300, 1990)]),
                tri_row("spade", Kind::Peer, vec![done(250, 1990)]),
            ],
        );
        let circle = suite(
            "circle",
            vec![1_000_000],
            vec![
                tri_row("tessera-delaunay", Kind::Tessera, vec![done(500, 998)]),
                tri_row(
                    "delaunator",
                    Kind::Peer,
                    vec![Outcome::Skipped("timeout (> 20 s)".into())],
                ),
            ],
        );
        let seeds = Suite {
            problem: "seeds",
            dist: "uniform",
            sizes: vec![1000],
            baseline: "seed-delaunay",
            rows: vec![
                tri_row("seed-delaunay", Kind::Tessera, vec![done(1, 1977)]),
                tri_row("scan", Kind::Tessera, vec![done(1, 1976)]),
                tri_row("lawson-flips", Kind::Flips, vec![done(2, 5636)]),
                tri_row(
                    "greedy",
                    Kind::Tessera,
                    vec![Outcome::Skipped("refused: n > 5000".into())],
                ),
            ],
        };
        let mem = |id, bytes: usize| Memory {
            id,
            name: id,
            dist: "uniform",
            n: 1_000_000,
            outcome: Ok((bytes, 1999)),
        };
        Report {
            info: RunInfo {
                cores: 2,
                options: " --limit 30".into(),
                ..RunInfo::default()
            },
            suites: vec![uniform, gaussian, grid, circle, seeds],
            memory: vec![
                mem("tessera-delaunay", 80_000_000),
                mem("spade", 136_000_000),
                Memory {
                    outcome: Err("timeout (> 20 s)".into()),
                    ..mem("delaunator", 0)
                },
            ],
            ..Report::default()
        }
    }

    #[test]
    fn delaunay_goals_are_checked_against_the_numbers() {
        let g = goals(&delaunay_report());
        // 4 hull goals, 5 Delaunay goals, 3 of issue 4 (Voronoi, EMST, nearest sites), 3 of
        // issue 12 (one nearest-site query at a time, the CLI writers), 5 of issue 13 (CDT
        // with and without segments, earcut fixtures by either engine, star polygons), 3 of
        // its quality meshing (triangle count, speed and angles against Triangle).
        assert_eq!(g.len(), 23);
        // 200 ms against delaunator's 450 ms: 2.25×.
        assert_eq!(g[4].met, Some(true), "{}", g[4].measured);
        assert!(
            g[4].measured.contains("delaunator 0.450 s: 2.25× faster"),
            "{}",
            g[4].measured
        );
        // gaussian: spade is faster; grid: delaunator's wrong count is named, spade compared.
        assert_eq!(g[5].met, Some(false));
        assert!(
            g[5].measured
                .contains("gaussian: tessera 0.300 s, spade 0.250 s"),
            "{}",
            g[5].measured
        );
        assert!(g[5]
            .measured
            .contains("delaunator 0.100 s with 1970 triangles (exact 1980)"));
        assert!(
            g[5].measured.contains("clustered: not measured"),
            "{}",
            g[5].measured
        );
        // Circle 500 ms against uniform 200 ms: ×2.5.
        assert_eq!(g[6].met, Some(false));
        assert!(g[6].measured.contains("×2.50"), "{}", g[6].measured);
        // 2400 / 1200 = ×2.
        assert_eq!(g[7].met, Some(true));
        assert!(
            g[7].measured.contains("×2.00 on 2 cores"),
            "{}",
            g[7].measured
        );
        // 80 B/pt − 48 = 32 ≤ 40.
        assert_eq!(g[8].met, Some(true));
        assert!(
            g[8].measured
                .contains("tessera-delaunay 80.0 B/pt beyond input, 32.0"),
            "{}",
            g[8].measured
        );
        assert!(
            g[8].measured.contains("delaunator: timeout"),
            "{}",
            g[8].measured
        );
    }

    #[test]
    fn delaunay_tables_show_counts_flips_memory_and_commands() {
        let md = render(&delaunay_report());
        assert!(md.contains("## Delaunay triangulation"), "{md}");
        assert!(md.contains("| *triangles* | 1999 | 19999 |"), "{md}");
        assert!(md.contains("triangles differ |"));
        assert!(
            md.contains("| delaunator | 100 (×0.33) | 10⁶: 1970 (exact 1980) |"),
            "{md}"
        );
        assert!(
            md.contains("--bin report -- --limit 30 --only delaunay --dist grid`"),
            "{md}"
        );
        assert!(md.contains("--bin report -- --limit 30 --only seeds`"));
        assert!(md.contains("--bin report -- --limit 30 --only memory`"));
        // The scan's wrong count in the seed table is a bug; the flips row is not compared.
        assert!(
            md.contains("| scan | 1.00 (×1.00) | **BUG** 10³: 1976 (exact 1977) |"),
            "{md}"
        );
        assert!(
            md.contains("| lawson-flips | 2.00 (×2.00), 5636 flips | — |"),
            "{md}"
        );
        assert!(md.contains("refused: n > 5000"));
        assert!(
            md.contains("| tessera-delaunay | 76.3 MiB | 80.0 | 32.0 | 1999 |"),
            "{md}"
        );
        assert!(
            md.contains("| delaunator | timeout (> 20 s) | — | — | — |"),
            "{md}"
        );
        assert!(md.contains("peak heap, n = 10⁶ uniform points"));
        // Scaling for the Delaunay suite, none for the seed table.
        assert!(md.contains("### Delaunay triangulation — scaling per algorithm"));
        assert!(
            md.contains("--bin report -- --limit 30 --only delaunay`"),
            "{md}"
        );
        assert!(!md.contains("Seed constructions (`triangulate::triangulate`) — scaling"));
        assert!(md.contains("greedy::MAX_POINTS"));
    }

    #[test]
    fn goals_are_checked_against_the_numbers() {
        let g = goals(&report());
        assert_eq!(g.len(), 23);
        // No Delaunay suite in this report: nothing measured.
        assert!(g[4..].iter().all(|g| g.met.is_none()), "{g:?}");
        // 500 ms vs 100 ms: five times faster.
        assert_eq!(g[0].met, Some(true));
        assert!(g[0].measured.contains("5.00×"), "{}", g[0].measured);
        // tessera's 3D hull failed: the goal is measured and not met.
        assert_eq!(g[1].met, Some(false));
        assert!(g[1].measured.contains("not yet"));
        // No sphere suite at all.
        assert_eq!(g[2].met, None);
        // Gift wrap ran at one size only.
        assert_eq!(g[3].met, Some(false));
    }

    #[test]
    fn tables_show_ratios_errors_and_disagreements() {
        let md = render(&report());
        assert!(
            md.contains("| geo | 50.0 (×5.00) | 500 (×5.00) | no |"),
            "{md}"
        );
        assert!(md.contains("quickhull \\| f32"));
        assert!(md.contains("error [1]"));
        assert!(md.contains("[1] boom"));
        assert!(md.contains("10⁶: 29 (exact 30)"));
        assert!(md.contains("| *hull size* | 30 | 40 |"));
        assert!(md.contains("(peers' majority)"), "{md}");
        assert!(md.contains("skipped (est 90 s)"));
        assert!(md.contains("cargo run --release -p tessera-bench --bin report"));
        assert!(md.contains("load average was 3.5 on 2 cores"), "{md}");
        // Scaling: 10 ms for 10^6 points = 10 ns per point.
        assert!(md.contains("| uniform | — | 10.0 | 10.0 | 1.00 |"), "{md}");
        assert!(md.contains("| circle | 1000 | skipped | — | — |"), "{md}");
        assert!(md.contains("**tessera GiftWrap**"));
    }

    #[test]
    fn reference_size_prefers_tessera() {
        let r = report();
        let s = r.suite("hull2", "uniform").unwrap();
        assert_eq!(s.reference_size(0), Some((30, true)));
        let c = r.suite("hull3", "cube").unwrap();
        assert_eq!(c.reference_size(0), Some((300, false)));
        let mut split = c.clone();
        split.rows.push(Row {
            id: "other",
            name: "other",
            kind: Kind::Peer,
            cells: vec![done(1, 299)],
        });
        assert_eq!(split.reference_size(0), None);
        split.rows.push(Row {
            id: "third",
            name: "third",
            kind: Kind::Peer,
            cells: vec![done(1, 299)],
        });
        assert_eq!(split.reference_size(0), Some((299, false)));
    }

    #[test]
    fn labels() {
        assert_eq!(size_label(1000), "10³");
        assert_eq!(size_label(10_000_000), "10⁷");
        assert_eq!(size_label(10), "10");
        assert_eq!(size_label(1_234_567), "1 234 567");
        assert_eq!(size_label(2000), "2 000");
    }
}
