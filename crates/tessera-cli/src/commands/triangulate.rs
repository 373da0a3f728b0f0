//! `tessera triangulate`: a triangulation of a 2D point file, by any of the library's
//! constructions (Delaunay by default), with quality statistics.

use super::stats::stats_json;
use super::{count, note, report_duplicates};
use crate::cli::{IoArgs, OutputFormat};
use crate::config::{self, InputSpec, OutputSpec};
use crate::error::{CliError, Result};
use crate::io::{geojson, json, mesh, Coords, PointSet};
use crate::progress;
use crate::render::svg;
use clap::ValueEnum;
use serde_json::Value;
use std::io::Write;
use tessera::triangulate::Method;
use tessera::Triangulation;

/// The `--help` epilogue.
pub const AFTER_HELP: &str = "\
Examples:
  tessera triangulate points.txt                      Delaunay triangulation as json on stdout
  tessera triangulate points.csv -o mesh.svg          a picture: triangles, points, hull
  tessera triangulate points.txt -o mesh.svg --color-by-angle
                                                      triangles coloured by their smallest angle
  tessera triangulate points.txt --method greedy      another construction (scan, split,
                                                      incremental, greedy; lawson flips one to Delaunay)
  tessera triangulate points.txt --method lawson --from split --validate
  tessera triangulate big.txt --threads 1 -o mesh.json   on one thread (the same output)
  tessera triangulate terrain.xyz --lift -o terrain.off    a 3D surface mesh from x y z points
  cat points.txt | tessera triangulate --format geojson > mesh.geojson

Output: triangles are input indices (from 0), counter-clockwise. \"hull\" lists every boundary
point (collinear ones included), counter-clockwise from the lowest point. Exact duplicates
count once (the smallest index is used) and are listed as \"duplicates\": [[dropped, kept], ...].
All points on a line: \"triangles\": [] and the points along the line. With n distinct points
and h on the boundary there are 2n - 2 - h triangles. \"stats\" gives the counts, the smallest
and largest angle (degrees) and aspect ratios (circumradius / 2 inradius; 1 is equilateral).
Every method decides with exact predicates; greedy is limited to 5000 distinct points.

Exit codes: 0 success, 1 bad input, a failed --validate or a writing error, 2 usage error.";

/// The `--method` values.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum MethodArg {
    /// The Delaunay triangulation (no point inside any triangle's circumcircle).
    Delaunay,
    /// Fan around the lowest point plus hull repair, O(n log n).
    Scan,
    /// Triangulate the hull, then split the triangle containing each interior point.
    Split,
    /// Sweep by x, connecting each point to the visible hull vertices, O(n log n).
    Incremental,
    /// Shortest non-crossing edges first, O(n² log n); at most 5000 distinct points.
    Greedy,
    /// Lawson's flips from the --from triangulation to a Delaunay one (counts the flips).
    Lawson,
}

/// The `--from` values: the starting triangulation of `--method lawson`.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum FromArg {
    /// Scan triangulation.
    Scan,
    /// Split triangulation.
    Split,
    /// Incremental triangulation.
    Incremental,
    /// Greedy triangulation.
    Greedy,
}

impl FromArg {
    fn method(self) -> Method {
        match self {
            FromArg::Scan => Method::Scan,
            FromArg::Split => Method::Split,
            FromArg::Incremental => Method::Incremental,
            FromArg::Greedy => Method::Greedy,
        }
    }
}

fn value_name<T: ValueEnum>(v: &T) -> String {
    v.to_possible_value()
        .map(|p| p.get_name().to_string())
        .unwrap_or_default()
}

/// `tessera triangulate` arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    io: IoArgs,
    /// The construction; every one gives a valid triangulation, delaunay and lawson the
    /// Delaunay one.
    #[arg(short, long, value_enum, default_value_t = MethodArg::Delaunay)]
    method: MethodArg,
    /// With --method lawson: the triangulation the flips start from (default scan).
    #[arg(long, value_enum, value_name = "METHOD")]
    from: Option<FromArg>,
    /// In svg output, fill each triangle by its smallest angle (with a legend).
    #[arg(long)]
    color_by_angle: bool,
    /// In off/obj/ply output, give each vertex the input's z (the input needs x y z).
    #[arg(long)]
    lift: bool,
    /// Check the result exactly (a triangulation of the points; Delaunay for delaunay and
    /// lawson) and fail with the first violation.
    #[arg(long)]
    validate: bool,
    /// Threads for --method delaunay and for formatting geojson output (default: every core).
    /// The output is the same, byte for byte, for every count.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
}

/// A validated `tessera triangulate` configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// The input.
    pub input: InputSpec,
    /// The output.
    pub output: OutputSpec,
    /// The construction.
    pub method: MethodArg,
    /// The start of Lawson's flips.
    pub from: FromArg,
    /// Colour triangles by their smallest angle (svg).
    pub color_by_angle: bool,
    /// Use the input z in mesh output.
    pub lift: bool,
    /// Validate the result.
    pub validate: bool,
    /// Threads for the Delaunay build (`None`: every core).
    pub threads: Option<usize>,
    /// No notes, no progress.
    pub quiet: bool,
    /// The command line, for the picture caption.
    pub command_line: String,
}

impl Config {
    /// Checks the flags against each other and resolves input and output.
    ///
    /// # Errors
    /// Usage errors for flag combinations that cannot work.
    pub fn resolve(args: Args) -> Result<Config> {
        let (input, output) = config::resolve_io(&args.io)?;
        if args.from.is_some() && args.method != MethodArg::Lawson {
            return Err(CliError::usage(
                "--from is the start of --method lawson",
                "add --method lawson or drop --from",
            ));
        }
        if args.color_by_angle && output.format != OutputFormat::Svg {
            return Err(CliError::usage(
                "--color-by-angle is for svg pictures",
                "write an .svg (or --format svg), or drop --color-by-angle",
            ));
        }
        if args.lift
            && !matches!(
                output.format,
                OutputFormat::Off | OutputFormat::Obj | OutputFormat::Ply
            )
        {
            return Err(CliError::usage(
                "--lift is for mesh output",
                "write an .off .obj or .ply (or --format off), or drop --lift",
            ));
        }
        Ok(Config {
            input,
            output,
            method: args.method,
            from: args.from.unwrap_or(FromArg::Scan),
            color_by_angle: args.color_by_angle,
            lift: args.lift,
            validate: args.validate,
            threads: args.threads.map(usize::from),
            quiet: args.io.quiet,
            command_line: config::command_line(),
        })
    }

    /// The method as written in the output ("delaunay", "lawson", ...).
    fn method_name(&self) -> String {
        value_name(&self.method)
    }
}

/// The library's greedy size limit as a clear message (the library refuses big inputs after
/// the cheap checks, so collinear sets of any size still work).
fn greedy_error(config: &Config, set: &PointSet, err: tessera::Error) -> CliError {
    let greedy = config.method == MethodArg::Greedy
        || (config.method == MethodArg::Lawson && config.from == FromArg::Greedy);
    match err {
        tessera::Error::InvalidArgument { what } if greedy => CliError::input(
            set.name.clone(),
            format!("{what} (its time and memory grow quadratically)"),
            "use --method delaunay (or scan, split, incremental) for big inputs",
        ),
        other => set.lib_error(other),
    }
}

/// Runs `tessera triangulate`.
///
/// # Errors
/// Input errors (with file and line), library errors mapped to the input, a failed
/// `--validate`, write errors.
pub fn run(config: Config) -> Result<()> {
    let mut set = config::read_input(&config.input, config.quiet)?;
    for n in &set.notes {
        note(config.quiet, n);
    }
    let coords = set.take_coords();
    let heights: Option<Vec<f64>> = match (&coords, config.lift) {
        (Coords::D3(p), true) => Some(p.iter().map(|q| q[2]).collect()),
        (Coords::D2(_), true) => {
            return Err(CliError::input(
                set.name.clone(),
                "--lift needs x y z points, but the file has 2 coordinates per point",
                "give a file with a z column, or drop --lift for a flat mesh at z = 0",
            ))
        }
        (Coords::D3(_), false) => {
            note(
                config.quiet,
                &format!(
                    "{}: the points have x y z; the triangulation uses x y{}",
                    set.name,
                    if matches!(
                        config.output.format,
                        OutputFormat::Off | OutputFormat::Obj | OutputFormat::Ply
                    ) {
                        " (add --lift to keep z in the mesh)"
                    } else {
                        ""
                    }
                ),
            );
            None
        }
        (Coords::D2(_), false) => None,
    };
    let points = coords.into_2d();
    let located = &set;
    let (tri, flips) = progress::phase(
        config.quiet,
        &format!("triangulating {} points", points.len()),
        || compute(&config, &points),
    )
    .map_err(|e| greedy_error(&config, located, e))?;
    report_duplicates(
        config.quiet,
        config.output.format,
        located,
        tri.duplicates(),
    );
    if tri.triangles().is_empty() {
        note(
            config.quiet,
            &format!(
                "{}: all distinct points are on one line: no triangles (the hull lists them along the line)",
                located.name
            ),
        );
    }
    if config.validate {
        validate(&config, located, &points, &tri)?;
    }
    let stats = tessera::quality::stats(&points, &tri);
    let stats_value = stats_json(&stats, flips);
    write_output(&config, &points, heights.as_deref(), &tri, &stats_value)
}

fn compute(
    config: &Config,
    points: &[[f64; 2]],
) -> std::result::Result<(Triangulation, Option<usize>), tessera::Error> {
    use tessera::triangulate::triangulate;
    Ok(match config.method {
        MethodArg::Delaunay => (delaunay(points, config.threads)?, None),
        MethodArg::Scan => (triangulate(points, Method::Scan)?, None),
        MethodArg::Split => (triangulate(points, Method::Split)?, None),
        MethodArg::Incremental => (triangulate(points, Method::Incremental)?, None),
        MethodArg::Greedy => (triangulate(points, Method::Greedy)?, None),
        MethodArg::Lawson => {
            let (tri, flips) = tessera::triangulate::lawson(points, config.from.method())?;
            (tri, Some(flips))
        }
    })
}

/// The Delaunay triangulation on `threads` threads (every core by default): always the
/// parallel build, whose triangles (in order), twins and hull are the same for every thread
/// count, one included — so `--threads 1` writes the same bytes as the default.
fn delaunay(
    points: &[[f64; 2]],
    threads: Option<usize>,
) -> std::result::Result<Triangulation, tessera::Error> {
    super::in_pool(threads, || tessera::delaunay::triangulate_parallel(points))
}

fn validate(
    config: &Config,
    set: &PointSet,
    points: &[[f64; 2]],
    tri: &Triangulation,
) -> Result<()> {
    let delaunay = matches!(config.method, MethodArg::Delaunay | MethodArg::Lawson);
    let checked = if delaunay {
        tessera::validate::validate_delaunay(points, tri)
    } else {
        tessera::validate::validate(points, tri)
    };
    checked.map_err(|v| {
        CliError::input(
            set.name.clone(),
            format!(
                "--validate: the {} triangulation is not valid: {v}",
                config.method_name()
            ),
            "this is a bug in tessera: please report it with the input file",
        )
    })
}

fn write_output(
    config: &Config,
    points: &[[f64; 2]],
    heights: Option<&[f64]>,
    tri: &Triangulation,
    stats: &Value,
) -> Result<()> {
    let out = &config.output;
    let method = config.method_name();
    let what = format!(
        "{} of {} points ({method})",
        count(tri.triangles().len(), "triangle", "triangles"),
        points.len()
    );
    match out.format {
        OutputFormat::Json => out.write(config.quiet, &what, |w| {
            let mut o = json::Object::begin(w)?;
            o.field("type", "triangulation")?;
            o.field("method", &method)?;
            if config.method == MethodArg::Lawson {
                o.field("from", &value_name(&config.from))?;
            }
            o.field("points", &points.len())?;
            o.field_with("triangles", |w| json::index_rows(w, tri.triangles()))?;
            o.field_with("hull", |w| json::indices(w, tri.hull()))?;
            o.field_with("duplicates", |w| json::index_rows(w, tri.duplicates()))?;
            o.field("stats", stats)?;
            o.end()
        }),
        OutputFormat::Geojson => {
            let threads = config.threads.unwrap_or_else(|| {
                std::thread::available_parallelism().map_or(1, std::num::NonZero::get)
            });
            out.write(config.quiet, &what, |w| {
                write_geojson(w, points, tri, &method, stats, threads)
            })
        }
        OutputFormat::Svg => {
            let min_angles = config
                .color_by_angle
                .then(|| svg::min_angles(points, tri.triangles()));
            let s = &stats["min_angle_deg"];
            let min_text = s
                .as_f64()
                .map_or("no triangles".to_string(), |a| format!("min angle {a:.2}°"));
            let scene = svg::TriangleScene {
                points,
                triangles: tri.triangles(),
                hull: tri.hull(),
                min_angles: min_angles.as_deref(),
                caption: vec![
                    config.command_line.clone(),
                    format!(
                        "{method}: n = {}, t = {}, {min_text}",
                        points.len(),
                        tri.triangles().len()
                    ),
                ],
            };
            out.write(config.quiet, &what, |w| svg::write_triangulation(w, &scene))
        }
        OutputFormat::Off | OutputFormat::Obj | OutputFormat::Ply => {
            let mut dropped = vec![false; points.len()];
            for &[d, _] in tri.duplicates() {
                dropped[d as usize] = true;
            }
            let ids: Vec<u32> = (0..points.len() as u32)
                .filter(|&i| !dropped[i as usize])
                .collect();
            let mut slot = vec![u32::MAX; points.len()];
            for (k, &i) in ids.iter().enumerate() {
                slot[i as usize] = k as u32;
            }
            let vertices: Vec<[f64; 3]> = ids
                .iter()
                .map(|&i| {
                    let [x, y] = points[i as usize];
                    [x, y, heights.map_or(0.0, |h| h[i as usize])]
                })
                .collect();
            let faces: Vec<[u32; 3]> = tri
                .triangles()
                .iter()
                .map(|t| t.map(|i| slot[i as usize]))
                .collect();
            let comment = format!(
                "tessera {method} triangulation: triangles counter-clockwise seen from +z, {}",
                if heights.is_some() {
                    "z from the input"
                } else {
                    "z = 0"
                }
            );
            let m = mesh::Mesh {
                vertices: &vertices,
                ids: &ids,
                faces: &faces,
                comment: &comment,
            };
            let format = match out.format {
                OutputFormat::Obj => mesh::MeshFormat::Obj,
                OutputFormat::Ply => mesh::MeshFormat::Ply,
                _ => mesh::MeshFormat::Off,
            };
            out.write(config.quiet, &what, |w| mesh::write(w, format, &m))
        }
    }
}

/// A FeatureCollection: one Polygon feature per triangle (its index and vertex indices as
/// properties), then the points as one MultiPoint feature carrying the summary. Streamed.
fn write_geojson<W: Write + ?Sized>(
    w: &mut W,
    points: &[[f64; 2]],
    tri: &Triangulation,
    method: &str,
    stats: &Value,
    threads: usize,
) -> std::io::Result<()> {
    // Each point is a corner of about six triangles: format its coordinates once. A feature
    // per triangle is 15 times the bytes of the json output: formatted on every thread.
    let text = json::Formatted::new(points);
    let mut fc = geojson::Collection::begin(w)?;
    let triangles = tri.triangles();
    fc.par_features(triangles.len(), threads, |fc, k| {
        let t = &triangles[k];
        fc.feature(
            |p| {
                p.field("triangle", &k)?;
                p.field_with("vertices", |w| json::indices(w, t))
            },
            Some("Polygon"),
            |w| json::seq(w, [t], |w, t| text.ring(w, t, true)),
        )
    })?;
    fc.multipoint(
        |p| {
            p.field("type", "triangulation")?;
            p.field("method", method)?;
            p.field("points", &points.len())?;
            p.field_with("hull", |w| json::indices(w, tri.hull()))?;
            p.field_with("duplicates", |w| json::index_rows(w, tri.duplicates()))?;
            p.field("stats", stats)?;
            p.field("count", &points.len())
        },
        points,
    )?;
    fc.end()
}
