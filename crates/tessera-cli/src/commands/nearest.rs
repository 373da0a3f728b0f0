//! `tessera nearest`: the nearest site (or k nearest, or every site within a radius) of every
//! query point, with distances.

use super::{count, in_pool, note};
use crate::cli::{IoArgs, OutputFormat};
use crate::config::{self, InputSpec, OutputSpec};
use crate::error::{CliError, Result};
use crate::io::{geojson, json};
use crate::progress;
use crate::render::svg;
use std::path::PathBuf;
use tessera::voronoi::Sites;

/// The `--help` epilogue.
pub const AFTER_HELP: &str = "\
Examples:
  tessera nearest offices.txt homes.txt                   each home's nearest office, its distance
  tessera nearest offices.txt homes.txt -k 3              the 3 nearest offices, nearest first
  tessera nearest offices.txt homes.txt --radius 2        every office within distance 2
  tessera nearest offices.txt homes.txt -k 3 --radius 2   the 3 nearest, if within distance 2
  tessera nearest offices.txt homes.txt -o map.svg        each home joined to its nearest office
  cat homes.txt | tessera nearest offices.txt -           queries from standard input
  tessera nearest big.txt q.txt --threads 1               on one thread (the same output)

Output (json), one entry per query in input order, sites by their index (from 0):
  {\"type\": \"nearest\", \"k\": 1, \"nearest\": [3, 0, ...], \"distances\": [0.5, 1.25, ...]}
  with -k K (K > 1): \"nearest\": [[3, 7, 1], ...], \"distances\": [[0.5, 0.7, 0.9], ...]
  with --radius R: \"radius\": R, \"within\": [[3, 7], [], ...], \"distances\": [[0.5, 1.5], [], ...]
    (every site at distance <= R, nearest first; with -k K at most the K nearest of them)
Distances are compared exactly; among equidistant sites the smaller index comes first, and
exact duplicate sites answer with their first copy. \"Within R\" is decided exactly against R
(the squared distance against R squared, without rounding). The distances written are the
Euclidean ones rounded to double precision. GeoJSON output carries the same lists as
properties and joins each query to its answers; SVG draws those lines.

The sites are triangulated once (Delaunay); each query starts near itself (a table of the
sites along a space-filling curve) and walks the triangulation. --threads N: the
triangulation and the queries on N threads (default: every core); the output is the same
for every N.

Exit codes: 0 success, 1 bad input or a processing/writing error, 2 usage error.";

/// `tessera nearest` arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The sites (any point file format).
    #[arg(value_name = "SITES")]
    sites: PathBuf,
    /// The queries, output and shared options (QUERIES: `-` or nothing reads standard input).
    #[command(flatten)]
    io: IoArgs,
    /// How many nearest sites per query (default 1; with --radius: every site within it).
    #[arg(short, long, value_parser = clap::value_parser!(u32).range(1..=1000))]
    k: Option<u32>,
    /// Every site within this distance of each query (closed disk: distance <= R).
    #[arg(long, value_name = "R", allow_hyphen_values = true)]
    radius: Option<f64>,
    /// Threads for the triangulation and the queries (default: every core). The output is
    /// the same for every count.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
}

/// A validated `tessera nearest` configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// Where the sites come from.
    pub sites: InputSpec,
    /// Where the queries come from.
    pub queries: InputSpec,
    /// Where the answers go.
    pub output: OutputSpec,
    /// Sites per query (`None`: 1, or every site within the radius).
    pub k: Option<usize>,
    /// Only sites within this distance (finite, not negative).
    pub radius: Option<f64>,
    /// Threads (`None`: every core).
    pub threads: Option<usize>,
    /// No notes.
    pub quiet: bool,
    /// The command line, for the picture caption.
    pub command_line: String,
}

impl Config {
    /// Resolves both inputs and the output; mesh formats are refused.
    ///
    /// # Errors
    /// Unreadable paths, a mesh output format, a negative or non-finite radius.
    pub fn resolve(args: Args) -> Result<Config> {
        let (queries, output) = config::resolve_io(&args.io)?;
        let site_args = IoArgs {
            input: Some(args.sites),
            output: None,
            format: None,
            input_format: args.io.input_format,
            read: args.io.read.clone(),
            quiet: args.io.quiet,
        };
        let (sites, _) = config::resolve_io(&site_args)?;
        if matches!(
            output.format,
            OutputFormat::Off | OutputFormat::Obj | OutputFormat::Ply
        ) {
            return Err(config::no_faces("nearest sites"));
        }
        if let Some(r) = args.radius {
            if !(r.is_finite() && r >= 0.0) {
                return Err(CliError::usage(
                    format!("--radius {r}: must be a finite number >= 0"),
                    "for example --radius 2.5",
                ));
            }
        }
        Ok(Config {
            sites,
            queries,
            output,
            k: args.k.map(|k| k as usize),
            radius: args.radius,
            threads: args.threads.map(usize::from),
            quiet: args.io.quiet,
            command_line: config::command_line(),
        })
    }
}

impl Config {
    /// The `k` of the output: the one given, else 1 without a radius (none with one: every
    /// site within it).
    fn k_field(&self) -> Option<usize> {
        match (self.k, self.radius) {
            (Some(k), _) => Some(k),
            (None, None) => Some(1),
            (None, Some(_)) => None,
        }
    }
}

/// What the queries asked for.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Ask {
    /// The k nearest.
    Nearest(usize),
    /// Every site within the radius, at most `k` of them.
    Within(f64, Option<usize>),
}

/// The answers of every query.
fn answer(
    index: &Sites,
    queries: &[[f64; 2]],
    ask: Ask,
    threads: Option<usize>,
) -> std::result::Result<Vec<Vec<u32>>, tessera::Error> {
    match ask {
        Ask::Nearest(1) => {
            let near = in_pool(threads, || index.nearest_all_parallel(queries))?;
            Ok(near.into_iter().map(|s| vec![s]).collect())
        }
        Ask::Nearest(k) => in_pool(threads, || index.k_nearest_all_parallel(queries, k)),
        Ask::Within(r, None) => in_pool(threads, || index.within_all_parallel(queries, r)),
        Ask::Within(r, Some(k)) => {
            // The k nearest, cut where they leave the disk: cheaper than every site within
            // a wide radius.
            let mut lists = in_pool(threads, || index.k_nearest_all_parallel(queries, k))?;
            for (list, &q) in lists.iter_mut().zip(queries) {
                let keep = list
                    .iter()
                    .take_while(|&&s| index.is_within(q, s, r))
                    .count();
                list.truncate(keep);
            }
            Ok(lists)
        }
    }
}

/// Runs `tessera nearest`.
///
/// # Errors
/// Bad sites or queries (no sites, NaN: named by file and line), write errors.
pub fn run(config: Config) -> Result<()> {
    let mut site_set = config::read_input(&config.sites, config.quiet)?;
    let mut query_set = config::read_input(&config.queries, config.quiet)?;
    for n in site_set.notes.iter().chain(&query_set.notes) {
        note(config.quiet, n);
    }
    let sites = site_set.take_coords().into_2d();
    let queries = query_set.take_coords().into_2d();
    let index = progress::phase(config.quiet, "triangulating the sites", || {
        in_pool(config.threads, || Sites::new_parallel(&sites))
    })
    .map_err(|e| site_set.lib_error(e))?;
    let ask = match config.radius {
        Some(r) => Ask::Within(r, config.k),
        None => Ask::Nearest(config.k.unwrap_or(1)),
    };
    let answers = progress::phase(config.quiet, "answering the queries", || {
        answer(&index, &queries, ask, config.threads)
    })
    .map_err(|e| query_set.lib_error(e))?;
    let distances: Vec<Vec<f64>> = answers
        .iter()
        .zip(&queries)
        .map(|(a, &q)| a.iter().map(|&s| index.distance(q, s)).collect())
        .collect();
    let out = &config.output;
    let asked = match ask {
        Ask::Nearest(1) => "the nearest site".to_string(),
        Ask::Nearest(k) => format!("the {k} nearest sites"),
        Ask::Within(r, None) => format!("every site within {r}"),
        Ask::Within(r, Some(k)) => format!("the {k} nearest sites within {r}"),
    };
    let what = format!("{asked} of {}", count(queries.len(), "query", "queries"));
    match out.format {
        OutputFormat::Json => out.write(config.quiet, &what, |w| {
            let mut o = json::Object::begin(w)?;
            o.field("type", "nearest")?;
            if let Some(k) = config.k_field() {
                o.field("k", &k)?;
            }
            if let Some(r) = config.radius {
                o.field("radius", &r)?;
            }
            o.field("sites", &sites.len())?;
            o.field("queries", &queries.len())?;
            match ask {
                Ask::Nearest(1) => {
                    // The k = 1 layout: one index and one distance per query.
                    let flat: Vec<u32> = answers.iter().map(|a| a[0]).collect();
                    let d: Vec<f64> = distances.iter().map(|d| d[0]).collect();
                    o.field("nearest", &flat)?;
                    o.field("distances", &d)?;
                }
                Ask::Nearest(_) => {
                    o.field("nearest", &answers)?;
                    o.field("distances", &distances)?;
                }
                Ask::Within(..) => {
                    o.field("within", &answers)?;
                    o.field("distances", &distances)?;
                }
            }
            o.end()
        }),
        OutputFormat::Geojson => out.write(config.quiet, &what, |w| {
            // Streamed: the query-to-site segments with the answers, then the sites.
            let key = if matches!(ask, Ask::Within(..)) {
                "within"
            } else {
                "nearest"
            };
            let mut fc = geojson::Collection::begin(w)?;
            fc.feature(
                |p| {
                    p.field("type", "nearest")?;
                    if let Some(k) = config.k_field() {
                        p.field("k", &k)?;
                    }
                    if let Some(r) = config.radius {
                        p.field("radius", &r)?;
                    }
                    p.field_with(key, |w| json::seq(w, &answers, |w, a| json::indices(w, a)))?;
                    p.field_with("distances", |w| {
                        json::seq(w, &distances, |w, d| {
                            json::seq(w, d, |w, &x| json::float(w, x))
                        })
                    })
                },
                Some("MultiLineString"),
                |w| {
                    let sites = &sites;
                    let lines = queries
                        .iter()
                        .zip(&answers)
                        .flat_map(|(q, a)| a.iter().map(move |&s| [*q, sites[s as usize]]));
                    json::seq(w, lines, |w, l| json::points(w, l, false))
                },
            )?;
            fc.multipoint(|p| p.field("role", "sites"), &sites)?;
            fc.end()
        }),
        OutputFormat::Svg => {
            // Sites first, then the queries, each joined to its answers.
            let mut points = sites.clone();
            points.extend_from_slice(&queries);
            let base = sites.len() as u32;
            let edges: Vec<[u32; 2]> = answers
                .iter()
                .enumerate()
                .flat_map(|(i, a)| a.iter().map(move |&s| [s, base + i as u32]))
                .collect();
            let scene = svg::GraphScene {
                points: &points,
                edges: &edges,
                label: format!(
                    "query → {asked} ({} sites, {} queries)",
                    sites.len(),
                    queries.len()
                ),
                caption: vec![config.command_line.clone()],
            };
            out.write(config.quiet, &what, |w| svg::write_graph(w, &scene))
        }
        OutputFormat::Off | OutputFormat::Obj | OutputFormat::Ply => {
            Err(config::no_faces("nearest sites"))
        }
    }
}
