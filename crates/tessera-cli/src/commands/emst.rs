//! `tessera emst`: the Euclidean minimum spanning tree of a point file.

use super::{count, note, report_duplicates};
use crate::cli::{IoArgs, OutputFormat};
use crate::config::{self, InputSpec, OutputSpec};
use crate::error::Result;
use crate::io::{geojson, json};
use crate::progress;
use crate::render::svg;

/// The `--help` epilogue.
pub const AFTER_HELP: &str = "\
Examples:
  tessera emst points.txt                  json: {\"type\": \"emst\", \"edges\": [[0, 5], ...], \"length\": 12.5}
  tessera emst points.csv -o tree.svg      a picture of the points and the tree
  tessera emst cities.geojson -o tree.geojson   the tree as a MultiLineString (and the points)

Output: edges are pairs of input indices (from 0, smaller first) in order of increasing length;
exact duplicates are joined to their first copy by zero-length edges, so n points give n - 1
edges. \"length\" is the total Euclidean length (rounded; the tree itself is exact: it is
built from the exact Delaunay triangulation, comparing lengths exactly). A 3D file gives the
tree of x y.

Exit codes: 0 success, 1 bad input or a processing/writing error, 2 usage error.";

/// `tessera emst` arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    io: IoArgs,
    /// Threads for the triangulation under the tree (default: every core). The tree is the
    /// same for every count.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
}

/// A validated `tessera emst` configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// Where the points come from.
    pub input: InputSpec,
    /// Where the tree goes.
    pub output: OutputSpec,
    /// Threads (`None`: every core).
    pub threads: Option<usize>,
    /// No notes.
    pub quiet: bool,
    /// The command line, for the picture caption.
    pub command_line: String,
}

impl Config {
    /// Resolves input and output; mesh formats are refused (a tree is no surface).
    ///
    /// # Errors
    /// A usage error for a mesh output format.
    pub fn resolve(args: Args) -> Result<Config> {
        let (input, output) = config::resolve_io(&args.io)?;
        if matches!(
            output.format,
            OutputFormat::Off | OutputFormat::Obj | OutputFormat::Ply
        ) {
            return Err(config::no_faces("spanning trees"));
        }
        Ok(Config {
            input,
            output,
            threads: args.threads.map(usize::from),
            quiet: args.io.quiet,
            command_line: config::command_line(),
        })
    }
}

/// Runs `tessera emst`.
///
/// # Errors
/// Unreadable or bad input (too few points, NaN), write errors.
pub fn run(config: Config) -> Result<()> {
    let mut set = config::read_input(&config.input, config.quiet)?;
    for n in &set.notes {
        note(config.quiet, n);
    }
    let coords = set.take_coords();
    if coords_are_3d(&coords) {
        note(
            config.quiet,
            &format!("{}: the points have x y z; the tree uses x y", set.name),
        );
    }
    let points = coords.into_2d();
    let edges = progress::phase(
        config.quiet,
        &format!("computing the spanning tree of {} points", points.len()),
        || super::in_pool(config.threads, || tessera::emst_parallel(&points)),
    )
    .map_err(|e| set.lib_error(e))?;
    let dups = tessera::input::duplicates(&points);
    report_duplicates(config.quiet, config.output.format, &set, &dups);
    let length: f64 = edges
        .iter()
        .map(|e| {
            let (a, b) = (points[e[0] as usize], points[e[1] as usize]);
            // Halved first so that spans near f64::MAX stay finite.
            2.0 * (a[0] * 0.5 - b[0] * 0.5).hypot(a[1] * 0.5 - b[1] * 0.5)
        })
        .sum();
    let out = &config.output;
    let what = format!(
        "{} of {} points",
        count(edges.len(), "spanning-tree edge", "spanning-tree edges"),
        points.len()
    );
    match out.format {
        OutputFormat::Json => out.write(config.quiet, &what, |w| {
            let mut o = json::Object::begin(w)?;
            o.field("type", "emst")?;
            o.field("points", &points.len())?;
            o.field_with("edges", |w| json::index_rows(w, &edges))?;
            o.field("length", &length)?;
            o.end()
        }),
        OutputFormat::Geojson => out.write(config.quiet, &what, |w| {
            let mut fc = geojson::Collection::begin(w)?;
            fc.feature(
                |p| {
                    p.field("type", "emst")?;
                    p.field_with("edges", |w| json::index_rows(w, &edges))?;
                    p.field("length", &length)
                },
                Some("MultiLineString"),
                |w| {
                    json::seq(w, &edges, |w, e| {
                        json::points(w, e.map(|i| points[i as usize]), false)
                    })
                },
            )?;
            fc.multipoint(|p| p.field("count", &points.len()), &points)?;
            fc.end()
        }),
        OutputFormat::Svg => {
            let scene = svg::GraphScene {
                points: &points,
                edges: &edges,
                label: format!("minimum spanning tree, length {length:.6}"),
                caption: vec![config.command_line.clone()],
            };
            out.write(config.quiet, &what, |w| svg::write_graph(w, &scene))
        }
        OutputFormat::Off | OutputFormat::Obj | OutputFormat::Ply => {
            Err(config::no_faces("spanning trees"))
        }
    }
}

fn coords_are_3d(c: &crate::io::Coords) -> bool {
    matches!(c, crate::io::Coords::D3(_))
}
