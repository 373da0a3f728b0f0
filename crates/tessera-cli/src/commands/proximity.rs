//! `tessera proximity`: a proximity graph of a point file (Gabriel, relative neighbourhood,
//! β-skeletons, Delaunay edges, minimum spanning tree).

use super::{count, note, report_duplicates};
use crate::cli::{IoArgs, OutputFormat};
use crate::config::{self, InputSpec, OutputSpec};
use crate::error::{CliError, Result};
use crate::io::{geojson, json};
use crate::progress;
use crate::render::svg;
use clap::ValueEnum;
use tessera::proximity::{self, Skeleton};

/// The `--help` epilogue.
pub const AFTER_HELP: &str = "\
Examples:
  tessera proximity points.txt --graph rng         json: {\"type\": \"proximity\", \"graph\": \"rng\", \"beta\": 2.0, \"edges\": [[0, 5], ...], \"length\": 12.5}
  tessera proximity points.csv --graph gabriel -o gabriel.svg   a picture of the points and the graph
  tessera proximity points.txt --graph lune --beta 1.5          the lune-based beta-skeleton
  tessera proximity cities.geojson --graph circle --beta 3 -o g.geojson   a MultiLineString (and the points)

Graphs (each contains the next: delaunay, gabriel, lune 1 < beta < 2, rng = lune 2, emst
without its duplicate edges; larger beta gives fewer edges, and circle-based skeletons lie
inside the lune-based ones of the same beta):
  delaunay  the edges of the Delaunay triangulation
  gabriel   pairs whose closed diametral disk holds no other point (beta-skeleton, beta = 1)
  rng       relative neighbourhood graph: no point closer to both ends than they are to each
            other (the open lune; the lune-based beta-skeleton for beta = 2)
  lune      lune-based beta-skeleton: for beta > 1 the open intersection of the two disks of
            diameter beta*|pq| centred on the line pq with p, q on their boundaries
  circle    circle-based beta-skeleton: for beta > 1 the open union of the two disks of
            diameter beta*|pq| through p and q
  emst      Euclidean minimum spanning tree
For beta < 1 lune and circle coincide (the closed lens of the two disks of diameter |pq|/beta
through p and q) and may leave the triangulation; they are limited to 1000 distinct points.

Output: edges are pairs of input indices (from 0, smaller first), sorted (emst: by length).
Exact duplicates count once (their first copy is used; emst joins them by zero-length edges).
\"beta\" is null for delaunay and emst. \"length\" is the total Euclidean length (rounded; the
graph itself is exact). A 3D file gives the graph of x y.

Exit codes: 0 success, 1 bad input or a processing/writing error, 2 usage error.";

/// The `--graph` values.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum GraphArg {
    /// The Gabriel graph (β-skeleton, β = 1).
    Gabriel,
    /// The relative neighbourhood graph (lune-based β-skeleton, β = 2).
    Rng,
    /// The lune-based β-skeleton (needs --beta).
    Lune,
    /// The circle-based β-skeleton (needs --beta).
    Circle,
    /// The edges of the Delaunay triangulation.
    Delaunay,
    /// The Euclidean minimum spanning tree.
    Emst,
}

impl GraphArg {
    fn name(self) -> String {
        self.to_possible_value()
            .map(|v| v.get_name().to_string())
            .unwrap_or_default()
    }

    fn title(self) -> &'static str {
        match self {
            GraphArg::Gabriel => "Gabriel graph",
            GraphArg::Rng => "relative neighbourhood graph",
            GraphArg::Lune => "lune-based beta-skeleton",
            GraphArg::Circle => "circle-based beta-skeleton",
            GraphArg::Delaunay => "Delaunay edges",
            GraphArg::Emst => "minimum spanning tree",
        }
    }
}

/// `tessera proximity` arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    io: IoArgs,
    /// The graph: gabriel, rng, lune, circle (β-skeletons, with --beta), delaunay, emst.
    #[arg(short, long, value_enum)]
    graph: GraphArg,
    /// β for --graph lune or circle: a finite number >= 0 (1 is Gabriel, lune 2 is the RNG).
    #[arg(short, long, value_name = "B", allow_negative_numbers = true)]
    beta: Option<f64>,
}

/// A validated `tessera proximity` configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// Where the points come from.
    pub input: InputSpec,
    /// Where the graph goes.
    pub output: OutputSpec,
    /// Which graph.
    pub graph: GraphArg,
    /// β of the graph (1 for gabriel, 2 for rng), `None` for delaunay and emst.
    pub beta: Option<f64>,
    /// No notes.
    pub quiet: bool,
    /// The command line, for the picture caption.
    pub command_line: String,
}

impl Config {
    /// Resolves input, output, the graph and β; mesh formats are refused.
    ///
    /// # Errors
    /// A usage error for a mesh output format, a missing, needless or invalid `--beta`.
    pub fn resolve(args: Args) -> Result<Config> {
        let (input, output) = config::resolve_io(&args.io)?;
        if matches!(
            output.format,
            OutputFormat::Off | OutputFormat::Obj | OutputFormat::Ply
        ) {
            return Err(config::no_faces("proximity graphs"));
        }
        let graph = args.graph;
        let beta = match (graph, args.beta) {
            (GraphArg::Lune | GraphArg::Circle, None) => {
                return Err(CliError::usage(
                    format!("--graph {} needs --beta", graph.name()),
                    "give --beta B, a number >= 0 (for example --beta 1.5)",
                ))
            }
            (GraphArg::Lune | GraphArg::Circle, Some(b)) if !(b.is_finite() && b >= 0.0) => {
                return Err(CliError::usage(
                    format!("--beta must be a finite number >= 0, got {b}"),
                    "give --beta B with 0 <= B, for example --beta 1.5",
                ))
            }
            (GraphArg::Lune | GraphArg::Circle, Some(b)) => Some(b),
            (_, Some(_)) => {
                return Err(CliError::usage(
                    format!(
                        "--beta applies to --graph lune or circle, not {}",
                        graph.name()
                    ),
                    "drop --beta, or use --graph lune --beta B",
                ))
            }
            (GraphArg::Gabriel, None) => Some(1.0),
            (GraphArg::Rng, None) => Some(2.0),
            (GraphArg::Delaunay | GraphArg::Emst, None) => None,
        };
        Ok(Config {
            input,
            output,
            graph,
            beta,
            quiet: args.io.quiet,
            command_line: config::command_line(),
        })
    }
}

/// Runs `tessera proximity`.
///
/// # Errors
/// Unreadable or bad input (too few points, NaN, too many points for β < 1), write errors.
pub fn run(config: Config) -> Result<()> {
    let mut set = config::read_input(&config.input, config.quiet)?;
    for n in &set.notes {
        note(config.quiet, n);
    }
    let coords = set.take_coords();
    if matches!(coords, crate::io::Coords::D3(_)) {
        note(
            config.quiet,
            &format!("{}: the points have x y z; the graph uses x y", set.name),
        );
    }
    let points = coords.into_2d();
    let beta = config.beta.unwrap_or(1.0);
    let title = config.graph.title();
    let edges = progress::phase(
        config.quiet,
        &format!("computing the {title} of {} points", points.len()),
        || match config.graph {
            GraphArg::Gabriel => proximity::gabriel(&points),
            GraphArg::Rng => proximity::relative_neighbourhood(&points),
            GraphArg::Lune => proximity::beta_skeleton(&points, beta, Skeleton::Lune),
            GraphArg::Circle => proximity::beta_skeleton(&points, beta, Skeleton::Circle),
            GraphArg::Delaunay => tessera::delaunay::triangulate(&points).map(|t| {
                let mut e: Vec<[u32; 2]> = t.edges().map(|[a, b]| [a.min(b), a.max(b)]).collect();
                e.sort_unstable();
                e
            }),
            GraphArg::Emst => tessera::emst(&points),
        },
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
    let name = config.graph.name();
    let out = &config.output;
    let what = format!(
        "{} of {} points ({name})",
        count(edges.len(), "edge", "edges"),
        points.len()
    );
    match out.format {
        OutputFormat::Json => out.write(config.quiet, &what, |w| {
            let mut o = json::Object::begin(w)?;
            o.field("type", "proximity")?;
            o.field("graph", &name)?;
            o.field("beta", &config.beta)?;
            o.field("points", &points.len())?;
            o.field_with("edges", |w| json::index_rows(w, &edges))?;
            o.field("length", &length)?;
            o.field_with("duplicates", |w| json::index_rows(w, &dups))?;
            o.end()
        }),
        OutputFormat::Geojson => out.write(config.quiet, &what, |w| {
            let mut fc = geojson::Collection::begin(w)?;
            fc.feature(
                |p| {
                    p.field("type", "proximity")?;
                    p.field("graph", &name)?;
                    p.field("beta", &config.beta)?;
                    p.field_with("edges", |w| json::index_rows(w, &edges))?;
                    p.field("length", &length)?;
                    p.field_with("duplicates", |w| json::index_rows(w, &dups))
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
            let beta = match config.graph {
                GraphArg::Lune | GraphArg::Circle => format!(" (beta {beta})"),
                _ => String::new(),
            };
            let scene = svg::GraphScene {
                points: &points,
                edges: &edges,
                label: format!("{title}{beta}, {} edges, length {length:.6}", edges.len()),
                caption: vec![config.command_line.clone()],
            };
            out.write(config.quiet, &what, |w| svg::write_graph(w, &scene))
        }
        OutputFormat::Off | OutputFormat::Obj | OutputFormat::Ply => {
            Err(config::no_faces("proximity graphs"))
        }
    }
}
