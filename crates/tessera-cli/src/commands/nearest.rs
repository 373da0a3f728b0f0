//! `tessera nearest`: the nearest site (or k nearest) of every query point.

use super::{count, note};
use crate::cli::{IoArgs, OutputFormat};
use crate::config::{self, InputSpec, OutputSpec};
use crate::error::Result;
use crate::io::{geojson, json};
use crate::render::svg;
use std::path::PathBuf;

/// The `--help` epilogue.
pub const AFTER_HELP: &str = "\
Examples:
  tessera nearest offices.txt homes.txt            json: {\"type\": \"nearest\", \"k\": 1, \"nearest\": [3, 0, ...]}
  tessera nearest offices.txt homes.txt -k 3       the 3 nearest sites of each query, nearest first
  tessera nearest offices.txt homes.txt -o map.svg each query joined to its nearest site
  cat homes.txt | tessera nearest offices.txt -     queries from standard input

Output: for each query (in input order) the index (from 0) of its nearest site; with -k K a
list of K indices, nearest first. Distances are compared exactly; among equidistant sites the
smallest index wins, and exact duplicate sites answer with their first copy. The sites are
triangulated once (Delaunay) and each query walks the triangulation from the previous
answer, the queries taken along a space-filling curve.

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
    /// How many nearest sites per query.
    #[arg(short, long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=1000))]
    k: u32,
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
    /// Sites per query.
    pub k: usize,
    /// No notes.
    pub quiet: bool,
    /// The command line, for the picture caption.
    pub command_line: String,
}

impl Config {
    /// Resolves both inputs and the output; mesh formats are refused.
    ///
    /// # Errors
    /// Unreadable paths, a mesh output format.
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
        Ok(Config {
            sites,
            queries,
            output,
            k: args.k as usize,
            quiet: args.io.quiet,
            command_line: config::command_line(),
        })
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
    let index = tessera::voronoi::Sites::new(&sites).map_err(|e| site_set.lib_error(e))?;
    let answers: Vec<Vec<u32>> = if config.k == 1 {
        index
            .nearest_all(&queries)
            .map_err(|e| query_set.lib_error(e))?
            .into_iter()
            .map(|s| vec![s])
            .collect()
    } else {
        index
            .k_nearest_all(&queries, config.k)
            .map_err(|e| query_set.lib_error(e))?
    };
    let out = &config.output;
    let what = format!(
        "the {} of {}",
        if config.k == 1 {
            "nearest site".to_string()
        } else {
            format!("{} nearest sites", config.k)
        },
        count(queries.len(), "query", "queries")
    );
    match out.format {
        OutputFormat::Json => out.write(config.quiet, &what, |w| {
            let mut o = json::Object::begin(w)?;
            o.field("type", "nearest")?;
            o.field("k", &config.k)?;
            o.field("sites", &sites.len())?;
            o.field("queries", &queries.len())?;
            if config.k == 1 {
                let flat: Vec<u32> = answers.iter().map(|a| a[0]).collect();
                o.field("nearest", &flat)?;
            } else {
                o.field("nearest", &answers)?;
            }
            o.end()
        }),
        OutputFormat::Geojson => out.write(config.quiet, &what, |w| {
            // Streamed: the query-to-site segments, then the sites.
            let mut fc = geojson::Collection::begin(w)?;
            fc.feature(
                |p| {
                    p.field("type", "nearest")?;
                    p.field("k", &config.k)?;
                    p.field_with("nearest", |w| {
                        json::seq(w, &answers, |w, a| json::indices(w, a))
                    })
                },
                Some("MultiLineString"),
                |w| {
                    let lines = queries
                        .iter()
                        .zip(&answers)
                        .filter_map(|(q, a)| a.first().map(|&s| [*q, sites[s as usize]]));
                    json::seq(w, lines, |w, l| json::points(w, l, false))
                },
            )?;
            fc.multipoint(|p| p.field("role", "sites"), &sites)?;
            fc.end()
        }),
        OutputFormat::Svg => {
            // Sites first, then the queries, each joined to its nearest site.
            let mut points = sites.clone();
            points.extend_from_slice(&queries);
            let base = sites.len() as u32;
            let edges: Vec<[u32; 2]> = answers
                .iter()
                .enumerate()
                .filter_map(|(i, a)| a.first().map(|&s| [s, base + i as u32]))
                .collect();
            let scene = svg::GraphScene {
                points: &points,
                edges: &edges,
                label: format!(
                    "query → nearest site ({} sites, {} queries)",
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
