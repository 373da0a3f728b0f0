//! The polygon suite (issue 13): tessera's two polygon engines against earcutr on every
//! mapbox/earcut fixture, and against spade's and the `cdt` crate's CDT of one ring on
//! star-shaped polygons ([`star`]).
//!
//! ```
//! use tessera_bench::polygons::star;
//! let ring = star(1000, 1);
//! for peer in tessera_bench::polygon_star_peers() {
//!     let triangles = peer.prepare(&[ring.clone()])().expect("a simple polygon");
//!     // n − 2 inside; spade triangulates the whole hull.
//!     assert!(triangles >= 998, "{}: {triangles}", peer.name());
//! }
//! ```

use crate::markdown::{ms, size_label, Goal, Outcome, Row, RunInfo};
use crate::timing::{self, Policy};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Duration;
use tessera_testing::rng::Rng;

/// A polygon: ring 0 outer, the others holes.
pub type Rings = Vec<Vec<[f64; 2]>>;

/// A star-shaped polygon of `n` vertices around the origin, counter-clockwise: vertex i at
/// angle 2πi/n and a radius uniform in [0.3, 1). Every edge stays inside its own wedge of
/// angle 2π/n, so the ring is simple; about half its vertices are reflex.
///
/// ```
/// let ring = tessera_bench::polygons::star(10_000, 5);
/// assert_eq!(ring.len(), 10_000);
/// assert_eq!(ring, tessera_bench::polygons::star(10_000, 5));
/// assert_eq!(tessera::polygon::triangulate(&[ring]).unwrap().len(), 9_998);
/// ```
pub fn star(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            let rho = r.range(0.3, 1.0);
            [rho * a.cos(), rho * a.sin()]
        })
        .collect()
}

/// Parses an earcut fixture: a JSON array of rings, each an array of `[x, y]` (extra
/// coordinates ignored). Numbers go through `str::parse::<f64>`, which rounds correctly.
///
/// # Errors
/// Text that is not an array of arrays of number pairs, with the byte offset.
///
/// ```
/// use tessera_bench::polygons::parse_rings;
/// let rings = parse_rings("[[[0,0],[1, 0],[1,1e0]], [[0.5,0.25,3],[0.1,-2.5E-1]]]").unwrap();
/// assert_eq!(rings, vec![vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]], vec![[0.5, 0.25], [0.1, -0.25]]]);
/// assert!(parse_rings("[[[0,0],[1]]]").is_err());
/// assert!(parse_rings("[[[0,0]]").is_err());
/// ```
pub fn parse_rings(text: &str) -> Result<Rings, String> {
    let mut p = Parser { text, at: 0 };
    let rings = p.list(&mut |p| p.list(&mut Parser::point))?;
    p.skip();
    if p.at != text.len() {
        return Err(format!("text after the rings at byte {}", p.at));
    }
    Ok(rings)
}

/// The few JSON rules an earcut fixture needs: nested arrays of numbers.
struct Parser<'t> {
    text: &'t str,
    at: usize,
}

impl Parser<'_> {
    fn skip(&mut self) {
        let b = self.text.as_bytes();
        while self.at < b.len() && b[self.at].is_ascii_whitespace() {
            self.at += 1;
        }
    }

    fn peek(&mut self) -> Option<u8> {
        self.skip();
        self.text.as_bytes().get(self.at).copied()
    }

    /// `[` item (`,` item)* `]`, or `[]`.
    fn list<T>(
        &mut self,
        item: &mut dyn FnMut(&mut Self) -> Result<T, String>,
    ) -> Result<Vec<T>, String> {
        if self.peek() != Some(b'[') {
            return Err(format!("expected '[' at byte {}", self.at));
        }
        self.at += 1;
        let mut out = Vec::new();
        if self.peek() == Some(b']') {
            self.at += 1;
            return Ok(out);
        }
        loop {
            out.push(item(self)?);
            match self.peek() {
                Some(b',') => self.at += 1,
                Some(b']') => {
                    self.at += 1;
                    return Ok(out);
                }
                _ => return Err(format!("expected ',' or ']' at byte {}", self.at)),
            }
        }
    }

    fn number(&mut self) -> Result<f64, String> {
        self.skip();
        let b = self.text.as_bytes();
        let start = self.at;
        while self.at < b.len()
            && matches!(b[self.at], b'0'..=b'9' | b'-' | b'+' | b'.' | b'e' | b'E')
        {
            self.at += 1;
        }
        self.text[start..self.at]
            .parse()
            .map_err(|_| format!("not a number at byte {start}"))
    }

    fn point(&mut self) -> Result<[f64; 2], String> {
        let start = self.at;
        match self.list(&mut Self::number)?[..] {
            [x, y, ..] => Ok([x, y]),
            _ => Err(format!(
                "a point with fewer than 2 coordinates at byte {start}"
            )),
        }
    }
}

/// `../shared/data/earcut/fixtures` beside the repository.
pub fn fixtures_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/earcut/fixtures")
}

/// Every `*.json` in `dir`, sorted by name, parsed.
///
/// # Errors
/// An unreadable folder or file, or a file that does not parse (named).
pub fn load_fixtures(dir: &Path) -> Result<Vec<(String, Rings)>, String> {
    let entries = std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut paths: Vec<PathBuf> = entries
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    paths.sort();
    paths
        .iter()
        .map(|p| {
            let text = std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))?;
            let rings = parse_rings(&text).map_err(|e| format!("{}: {e}", p.display()))?;
            let name = p.file_stem().and_then(|s| s.to_str()).unwrap_or("?");
            Ok((name.to_string(), rings))
        })
        .collect()
}

/// The triangle counts of earcut 3.2.4 (JavaScript) per fixture: the `"triangles"` object of
/// `expected.json` beside the fixtures' folder (empty when it cannot be read).
///
/// ```
/// use tessera_bench::polygons::expected_counts;
/// let text = r#"{ "triangles": { "earcut": 548, "water": 2482 }, "errors": { "water": 0.001 } }"#;
/// assert_eq!(expected_counts(text), vec![("earcut".to_string(), 548), ("water".to_string(), 2482)]);
/// assert!(expected_counts("[]").is_empty());
/// ```
pub fn expected_counts(text: &str) -> Vec<(String, usize)> {
    let Some(start) = text.find("\"triangles\"") else {
        return Vec::new();
    };
    let rest = &text[start + "\"triangles\"".len()..];
    let (Some(open), Some(close)) = (rest.find('{'), rest.find('}')) else {
        return Vec::new();
    };
    rest[open + 1..close.max(open + 1)]
        .split(',')
        .filter_map(|pair| {
            let (name, count) = pair.split_once(':')?;
            let name = name.trim().strip_prefix('"')?.strip_suffix('"')?;
            Some((name.to_string(), count.trim().parse().ok()?))
        })
        .collect()
}

/// One fixture's row: its name, size and one outcome per fixture column.
#[derive(Clone, Debug, PartialEq)]
pub struct FixtureRow {
    /// The file name without `.json`.
    pub name: String,
    /// Vertices over all rings, as given (closing repeats included).
    pub vertices: usize,
    /// Rings after the first.
    pub holes: usize,
    /// earcut 3.2.4's triangle count (`expected.json`), when listed.
    pub expected: Option<usize>,
    /// One outcome per entry of [`Suite::columns`].
    pub cells: Vec<Outcome>,
}

/// The suite's measurements.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Suite {
    /// The fixture table's columns: (id, name).
    pub columns: Vec<(&'static str, &'static str)>,
    /// One row per fixture, by name.
    pub fixtures: Vec<FixtureRow>,
    /// Why there are no fixture rows, when the fixtures could not be read.
    pub missing: Option<String>,
    /// The star polygons' vertex counts.
    pub star_sizes: Vec<usize>,
    /// One row per star column, one cell per size.
    pub star: Vec<Row>,
}

impl Suite {
    fn column(&self, id: &str) -> Option<usize> {
        self.columns.iter().position(|c| c.0 == id)
    }

    /// The median of fixture column `id` on fixture `name`.
    pub fn fixture_median(&self, name: &str, id: &str) -> Option<Duration> {
        let k = self.column(id)?;
        let row = self.fixtures.iter().find(|r| r.name == name)?;
        Some(row.cells[k].sample()?.median)
    }

    /// The median of star column `id` at `n` vertices.
    pub fn star_median(&self, id: &str, n: usize) -> Option<Duration> {
        let k = self.star_sizes.iter().position(|&m| m == n)?;
        Some(
            self.star.iter().find(|r| r.id == id)?.cells[k]
                .sample()?
                .median,
        )
    }
}

/// The seed of the star polygon of `n` vertices.
pub fn star_seed(n: usize) -> u64 {
    crate::seed_for("star", n)
}

fn timed(policy: &Policy, min_sample: Duration, run: &mut crate::Run<'_>) -> Outcome {
    match timing::measure_batched(policy, min_sample, run) {
        Ok(s) => Outcome::Done(s),
        Err(e) => Outcome::Failed(e),
    }
}

/// The shortest sample of [`timing::measure_batched`] in this suite.
pub const MIN_SAMPLE: Duration = Duration::from_millis(1);

/// Measures peer `id` on the fixture `input` of `dir` or, when `input` is `"star"`, on the star
/// polygon of `n` vertices: what a child process of the report runs for a peer that
/// [`may_hang`](crate::PolygonPeer::may_hang).
///
/// # Errors
/// An unknown peer or fixture, or the peer's error.
pub fn measure_one(
    policy: &Policy,
    dir: &Path,
    id: &str,
    input: &str,
    n: usize,
) -> Result<timing::Sample, String> {
    let peer = crate::polygon_star_peers()
        .into_iter()
        .find(|p| p.id() == id)
        .ok_or_else(|| format!("no polygon peer {id:?}"))?;
    let rings = if input == "star" {
        vec![star(n, star_seed(n))]
    } else {
        let path = dir.join(format!("{input}.json"));
        let text =
            std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        parse_rings(&text).map_err(|e| format!("{}: {e}", path.display()))?
    };
    let mut run = peer.prepare(&rings);
    let sample = timing::measure_batched(policy, MIN_SAMPLE, &mut run);
    drop(run);
    sample
}

/// Times every fixture column on every fixture in `dir` (each sample a batch of calls lasting
/// at least [`MIN_SAMPLE`]), then every star column on [`star`] at `star_sizes`, logging a line
/// per cell. A peer that [`may_hang`](crate::PolygonPeer::may_hang) is measured by
/// `in_child(id, input, n)` instead (`input` a fixture name or `"star"`, as [`measure_one`]).
pub fn run(
    policy: &Policy,
    dir: &Path,
    star_sizes: &[usize],
    mut in_child: impl FnMut(&str, &str, usize) -> Outcome,
) -> Suite {
    let min_sample = MIN_SAMPLE;
    let peers = crate::polygon_fixture_peers();
    let mut suite = Suite {
        columns: peers.iter().map(|p| (p.id(), p.name())).collect(),
        star_sizes: star_sizes.to_vec(),
        ..Suite::default()
    };
    let expected = std::fs::read_to_string(dir.join("../expected.json"))
        .map(|t| expected_counts(&t))
        .unwrap_or_default();
    match load_fixtures(dir) {
        Ok(fixtures) => {
            for (name, rings) in fixtures {
                let cells: Vec<Outcome> = peers
                    .iter()
                    .map(|p| {
                        if p.may_hang(&name) {
                            in_child(p.id(), &name, 0)
                        } else {
                            timed(policy, min_sample, &mut p.prepare(&rings))
                        }
                    })
                    .collect();
                let line: Vec<String> = cells
                    .iter()
                    .map(|c| match c {
                        Outcome::Done(s) => format!("{} ms ({})", ms(s.median), s.size),
                        Outcome::Failed(e) => format!("error: {e}"),
                        Outcome::Skipped(e) => e.clone(),
                    })
                    .collect();
                eprintln!("polygon {name:<22} {}", line.join(" | "));
                suite.fixtures.push(FixtureRow {
                    expected: expected.iter().find(|e| e.0 == name).map(|e| e.1),
                    vertices: rings.iter().map(Vec::len).sum(),
                    holes: rings.len().saturating_sub(1),
                    name,
                    cells,
                });
            }
        }
        Err(e) => {
            eprintln!("polygon fixtures not read: {e}");
            suite.missing = Some(e);
        }
    }
    let peers = crate::polygon_star_peers();
    suite.star = peers
        .iter()
        .map(|p| Row {
            id: p.id(),
            name: p.name(),
            kind: p.kind(),
            cells: Vec::new(),
        })
        .collect();
    for &n in star_sizes {
        let rings = vec![star(n, star_seed(n))];
        for (k, p) in peers.iter().enumerate() {
            let timed_out = suite.star[k]
                .cells
                .iter()
                .any(|c| matches!(c, Outcome::Skipped(_)));
            let cell = if timed_out {
                Outcome::Skipped("skipped (timeout at a smaller n)".into())
            } else if p.may_hang("star") {
                in_child(p.id(), "star", n)
            } else {
                timed(policy, min_sample, &mut p.prepare(&rings))
            };
            match &cell {
                Outcome::Done(s) => eprintln!(
                    "polygon star n={n:<7} {:<62} {} ms ({} triangles)",
                    p.name(),
                    ms(s.median),
                    s.size
                ),
                Outcome::Failed(e) => {
                    eprintln!("polygon star n={n:<7} {:<62} error: {e}", p.name())
                }
                Outcome::Skipped(e) => eprintln!("polygon star n={n:<7} {:<62} {e}", p.name()),
            }
            suite.star[k].cells.push(cell);
        }
    }
    suite
}

/// `ours / theirs` as `×r`, or `—`.
fn ratio(ours: Option<Duration>, theirs: Option<Duration>) -> String {
    match (ours, theirs) {
        (Some(o), Some(t)) => format!("×{:.2}", o.as_secs_f64() / t.as_secs_f64().max(1e-12)),
        _ => "—".into(),
    }
}

fn note(notes: &mut Vec<String>, e: &str) -> usize {
    notes.iter().position(|m| m == e).unwrap_or_else(|| {
        notes.push(e.to_string());
        notes.len() - 1
    }) + 1
}

fn flush_notes(out: &mut String, notes: &[String]) {
    for (k, n) in notes.iter().enumerate() {
        let _ = writeln!(out, "[{}] {}  ", k + 1, n.replace('|', "\\|"));
    }
    if !notes.is_empty() {
        out.push('\n');
    }
}

/// Renders the section `## Polygon triangulation`.
pub fn render(out: &mut String, info: &RunInfo, suite: &Suite) {
    if suite.fixtures.is_empty() && suite.star_sizes.is_empty() && suite.missing.is_none() {
        return;
    }
    let _ = writeln!(out, "## Polygon triangulation\n");
    let _ = writeln!(
        out,
        "`{}`\n",
        crate::markdown::reproduce(info, "--only polygon")
    );
    let _ = writeln!(
        out,
        "### The mapbox/earcut fixtures (median µs per call)\n\n\
         Every `../shared/data/earcut/fixtures/*.json` as given (rings of `[x, y]`, ring 0 \
         outer; some rings repeat their first vertex, some cross themselves), the same rings \
         to every column; earcutr gets them flattened with the holes' start indices (not \
         timed). Each sample is a batch of calls lasting at least 1 ms, so the cells are per \
         call. `triangulate_with` is the CDT engine with the default options (nesting rule, \
         not strict: crossings become Steiner points); `triangulate` checks that the rings are \
         simple and refuses them otherwise (*refused* with its error below), then clips ears. \
         Ratios below 1 are faster than earcutr. *triangles*: CDT / ear clipping / earcutr \
         (earcut 3.2.4's count from `expected.json`) — earcut drops collinear and duplicate \
         vertices, tessera keeps them as corners; an earcutr count far below earcut's is an \
         incomplete triangulation. Cells of earcutr run in a child process stopped at the \
         time limit (it loops forever on issue107).\n"
    );
    if let Some(why) = &suite.missing {
        let _ = writeln!(out, "Fixtures not read: {}\n", why.replace('|', "\\|"));
    }
    let (cdt, ear, earcut) = (
        suite.column("tessera-polygon-cdt"),
        suite.column("tessera-polygon-earclip"),
        suite.column("earcutr"),
    );
    let mut notes: Vec<String> = Vec::new();
    if !suite.fixtures.is_empty() {
        let _ = writeln!(
            out,
            "| fixture | vertices | holes | CDT µs | ear clipping µs | earcutr µs | CDT ÷ earcutr | ear clipping ÷ earcutr | triangles |\n\
             |---|---:|---:|---:|---:|---:|---:|---:|---|"
        );
        for row in &suite.fixtures {
            let cell = |k: Option<usize>, notes: &mut Vec<String>| -> (String, String) {
                match k.map(|k| &row.cells[k]) {
                    Some(Outcome::Done(s)) => (us(s.median), s.size.to_string()),
                    Some(Outcome::Failed(e)) => {
                        // tessera's errors name what is wrong with the rings: refusals.
                        let tessera = k.is_some_and(|k| suite.columns[k].0.starts_with("tessera"));
                        let word = if e.contains("panicked") {
                            "panic"
                        } else if tessera {
                            "refused"
                        } else {
                            "error"
                        };
                        (format!("{word} [{}]", note(notes, e)), "—".into())
                    }
                    Some(Outcome::Skipped(why)) => (why.replace('|', "\\|"), "—".into()),
                    None => ("—".into(), "—".into()),
                }
            };
            let (c, ct) = cell(cdt, &mut notes);
            let (e, et) = cell(ear, &mut notes);
            let (p, pt) = cell(earcut, &mut notes);
            let m = |id| suite.fixture_median(&row.name, id);
            let _ = writeln!(
                out,
                "| {} | {} | {} | {c} | {e} | {p} | {} | {} | {ct} / {et} / {pt} ({}) |",
                row.name,
                row.vertices,
                row.holes,
                ratio(m("tessera-polygon-cdt"), m("earcutr")),
                ratio(m("tessera-polygon-earclip"), m("earcutr")),
                row.expected.map_or("—".into(), |e| e.to_string()),
            );
        }
        out.push('\n');
        flush_notes(out, &notes);
    }
    if suite.star_sizes.is_empty() {
        return;
    }
    let _ = writeln!(
        out,
        "### Star-shaped polygons (median ms, ratio to `triangulate_with`)\n\n\
         One counter-clockwise ring around the origin (`polygons::star`: vertex i at angle \
         2πi/n, radius uniform in [0.3, 1)), simple, about half its vertices reflex, the same \
         ring to every column. spade gets the ring's vertices and its n edges as constraints in \
         `bulk_load_cdt` and triangulates the whole convex hull without telling inside from \
         outside (its count includes the pockets); the `cdt` crate's `triangulate_contours` \
         gets the ring closed and keeps the inside.\n"
    );
    let mut header = String::from("| implementation |");
    let mut rule = String::from("|---|");
    for &n in &suite.star_sizes {
        let _ = write!(header, " n = {} |", size_label(n));
        rule.push_str("---:|");
    }
    let _ = writeln!(out, "{header} triangles |\n{rule}---|");
    let mut notes: Vec<String> = Vec::new();
    for row in &suite.star {
        let mut line = format!("| {} |", row.name.replace('|', "\\|"));
        let mut counts = Vec::new();
        for (k, &n) in suite.star_sizes.iter().enumerate() {
            let base = suite.star_median("tessera-polygon-cdt", n);
            let text = match &row.cells[k] {
                Outcome::Done(s) => {
                    counts.push(s.size.to_string());
                    match base {
                        Some(b) if row.id != "tessera-polygon-cdt" => format!(
                            "{} (×{:.2})",
                            ms(s.median),
                            s.median.as_secs_f64() / b.as_secs_f64().max(1e-12)
                        ),
                        _ => ms(s.median),
                    }
                }
                Outcome::Failed(e) => {
                    counts.push("—".into());
                    format!("error [{}]", note(&mut notes, e))
                }
                Outcome::Skipped(why) => {
                    counts.push("—".into());
                    why.replace('|', "\\|")
                }
            };
            let _ = write!(line, " {text} |");
        }
        let _ = writeln!(line, " {} |", counts.join(" / "));
        out.push_str(&line);
    }
    out.push('\n');
    flush_notes(out, &notes);
}

/// Microseconds with three significant digits.
fn us(d: Duration) -> String {
    let v = d.as_secs_f64() * 1e6;
    if v >= 100.0 {
        format!("{v:.0}")
    } else if v >= 10.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.2}")
    }
}

/// One fixture goal: column `id` at least as fast as earcutr on every fixture where both
/// finished; tessera's errors are named (for the CDT engine they miss the goal; the ear
/// clipper's refusals of non-simple rings are counted apart).
fn fixture_goal(suite: &Suite, id: &str, goal: &str, refusals_count: bool) -> Goal {
    if suite.fixtures.is_empty() {
        return Goal {
            goal: goal.into(),
            measured: suite.missing.as_ref().map_or_else(
                || "not measured: this run did not include the polygon suite".into(),
                |m| format!("not measured: {m}"),
            ),
            met: suite.missing.as_ref().map(|_| false),
        };
    }
    let (Some(k), Some(e)) = (suite.column(id), suite.column("earcutr")) else {
        return Goal {
            goal: goal.into(),
            measured: "a column is missing".into(),
            met: Some(false),
        };
    };
    let mut ratios: Vec<(f64, &str)> = Vec::new();
    let mut failed = Vec::new();
    let mut peer_failed = Vec::new();
    for row in &suite.fixtures {
        match (&row.cells[k], &row.cells[e]) {
            (Outcome::Done(t), Outcome::Done(p)) => ratios.push((
                t.median.as_secs_f64() / p.median.as_secs_f64().max(1e-12),
                &row.name,
            )),
            (Outcome::Failed(m) | Outcome::Skipped(m), _) => {
                failed.push(if refusals_count {
                    format!("{} ({m})", row.name)
                } else {
                    row.name.clone()
                });
            }
            (_, Outcome::Failed(m) | Outcome::Skipped(m)) => {
                peer_failed.push(format!("{} ({m})", row.name));
            }
        }
    }
    let faster: Vec<&str> = ratios.iter().filter(|r| r.0 <= 1.0).map(|r| r.1).collect();
    let slower = ratios.len() - faster.len();
    let mut measured = format!(
        "at least as fast on {} of {} fixtures",
        faster.len(),
        ratios.len()
    );
    if !faster.is_empty() && faster.len() <= 12 {
        let _ = write!(measured, " ({})", faster.join(", "));
    }
    ratios.sort_by(|a, b| b.0.total_cmp(&a.0));
    if slower > 0 {
        let worst: Vec<String> = ratios
            .iter()
            .take(3.min(slower))
            .map(|(r, n)| format!("{n} ×{r:.2}"))
            .collect();
        let median = ratios[ratios.len() / 2].0;
        let _ = write!(
            measured,
            "; slower on {slower}, most {}; median ratio ×{median:.2}",
            worst.join(", ")
        );
    }
    if !failed.is_empty() {
        let what = if refusals_count {
            "failed"
        } else {
            "refused (not simple)"
        };
        let _ = write!(measured, "; {what} {}: {}", failed.len(), failed.join(", "));
    }
    if !peer_failed.is_empty() {
        let _ = write!(measured, "; earcutr failed on {}", peer_failed.join(", "));
    }
    Goal {
        goal: goal.into(),
        measured,
        met: Some(slower == 0 && (failed.is_empty() || !refusals_count)),
    }
}

/// Issue 13's polygon goals: on every earcut fixture at least as fast as earcutr (the CDT
/// engine; ear clipping on the fixtures it accepts), and the star polygons faster than spade's
/// CDT of the ring.
pub fn goals(suite: &Suite, out: &mut Vec<Goal>) {
    out.push(fixture_goal(
        suite,
        "tessera-polygon-cdt",
        "Every earcut fixture: polygon::triangulate_with (CDT, default options) at least as fast as earcutr",
        true,
    ));
    out.push(fixture_goal(
        suite,
        "tessera-polygon-earclip",
        "Every earcut fixture that ear clipping accepts (simple rings): at least as fast as earcutr",
        false,
    ));
    let goal = "Star-shaped polygon of 10⁴, 3·10⁴ and 10⁵ vertices: triangulate_with (CDT) faster than spade's bulk_load_cdt of the ring";
    let wanted = [10_000, 30_000, 100_000];
    let mut parts = Vec::new();
    let mut met = true;
    for n in wanted {
        let t = suite.star_median("tessera-polygon-cdt", n);
        let s = suite.star_median("spade-cdt-ring", n);
        let e = suite.star_median("tessera-polygon-earclip", n);
        match (t, s) {
            (Some(t), Some(s)) => {
                met &= t < s;
                parts.push(format!(
                    "{}: tessera {} ms, spade {} ms ({}){}",
                    size_label(n),
                    ms(t),
                    ms(s),
                    crate::constrained::faster(t, s),
                    e.map_or(String::new(), |e| format!("; ear clipping {} ms", ms(e)))
                ));
            }
            _ => {
                met = false;
                parts.push(format!("{}: not measured", size_label(n)));
            }
        }
    }
    let any = wanted.iter().any(|n| suite.star_sizes.contains(n));
    out.push(Goal {
        goal: goal.into(),
        measured: if any {
            parts.join("; ")
        } else {
            "not measured: this run did not include the polygon suite's star polygons".into()
        },
        met: any.then_some(met),
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::timing::Sample;
    use crate::Kind;

    #[test]
    fn fixtures_parse_and_every_column_runs() {
        let dir = fixtures_dir();
        let Ok(fixtures) = load_fixtures(&dir) else {
            assert!(
                std::env::var_os("CI").is_none(),
                "{} is missing",
                dir.display()
            );
            return;
        };
        assert_eq!(fixtures.len(), 59);
        let text = std::fs::read_to_string(dir.join("../expected.json")).expect("expected.json");
        let expected = expected_counts(&text);
        assert_eq!(expected.len(), 59);
        assert!(expected.contains(&("building".to_string(), 13)));
        let (_, building) = fixtures
            .iter()
            .find(|f| f.0 == "building")
            .expect("building");
        for p in crate::polygon_fixture_peers() {
            // earcut's expected count for building.json is 13; tessera keeps every vertex.
            let t = p.prepare(building)().expect("building is simple");
            assert!((13..=16).contains(&t), "{}: {t}", p.name());
        }
    }

    #[test]
    fn star_is_simple_and_every_peer_counts_it() {
        let ring = star(500, 2);
        let rings = vec![ring];
        for p in crate::polygon_star_peers() {
            let t = p.prepare(&rings)().expect("a simple polygon");
            if p.id() == "spade-cdt-ring" {
                assert!(t > 498, "{t}");
            } else {
                assert_eq!(t, 498, "{}", p.name());
            }
        }
    }

    fn done(us: u64, size: usize) -> Outcome {
        Outcome::Done(Sample {
            median: Duration::from_micros(us),
            min: Duration::from_micros(us),
            runs: 5,
            size,
        })
    }

    #[test]
    fn goals_and_tables() {
        let suite = Suite {
            columns: vec![
                ("tessera-polygon-cdt", "cdt"),
                ("tessera-polygon-earclip", "ear"),
                ("earcutr", "earcutr"),
            ],
            fixtures: vec![
                FixtureRow {
                    name: "a".into(),
                    vertices: 10,
                    holes: 0,
                    expected: Some(8),
                    cells: vec![done(5, 8), done(3, 8), done(4, 8)],
                },
                FixtureRow {
                    name: "c".into(),
                    vertices: 5,
                    holes: 0,
                    expected: None,
                    cells: vec![
                        done(1, 0),
                        done(1, 0),
                        Outcome::Skipped("timeout (> 5 s)".into()),
                    ],
                },
                FixtureRow {
                    name: "b".into(),
                    vertices: 20,
                    holes: 1,
                    expected: Some(19),
                    cells: vec![
                        done(10, 20),
                        Outcome::Failed("invalid polygon: edges cross".into()),
                        done(20, 19),
                    ],
                },
            ],
            missing: None,
            star_sizes: vec![10_000],
            star: vec![
                Row {
                    id: "tessera-polygon-cdt",
                    name: "cdt",
                    kind: Kind::Tessera,
                    cells: vec![done(2000, 9998)],
                },
                Row {
                    id: "spade-cdt-ring",
                    name: "spade",
                    kind: Kind::Peer,
                    cells: vec![done(5000, 12000)],
                },
            ],
        };
        let mut g = Vec::new();
        goals(&suite, &mut g);
        assert_eq!(g.len(), 3);
        // CDT: 5 µs against 4 µs on "a".
        assert_eq!(g[0].met, Some(false));
        assert!(
            g[0].measured.contains(
                "at least as fast on 1 of 2 fixtures (b); slower on 1, most a ×1.25; median ratio ×0.50"
            ),
            "{}",
            g[0].measured
        );
        // Ear clipping: faster where it ran; the refusal is named, not held against it.
        assert_eq!(g[1].met, Some(true), "{}", g[1].measured);
        assert!(
            g[1].measured.contains("refused (not simple) 1: b;"),
            "{}",
            g[1].measured
        );
        assert!(
            g[1].measured.contains("earcutr failed on c (timeout"),
            "{}",
            g[1].measured
        );
        // Star: only 10^4 measured.
        assert_eq!(g[2].met, Some(false));
        assert!(g[2]
            .measured
            .contains("10⁴: tessera 2.00 ms, spade 5.00 ms (2.50× faster)"));
        let mut md = String::new();
        render(&mut md, &RunInfo::default(), &suite);
        assert!(
            md.contains(
                "| b | 20 | 1 | 10.0 | refused [1] | 20.0 | ×0.50 | — | 20 / — / 19 (19) |"
            ),
            "{md}"
        );
        assert!(md.contains("| spade | 5.00 (×2.50) | 12000 |"), "{md}");
        assert!(
            md.contains("| c | 5 | 0 | 1.00 | 1.00 | timeout (> 5 s) | — |"),
            "{md}"
        );
        let mut empty = Vec::new();
        goals(&Suite::default(), &mut empty);
        assert!(empty.iter().all(|g| g.met.is_none()), "{empty:?}");
    }
}
