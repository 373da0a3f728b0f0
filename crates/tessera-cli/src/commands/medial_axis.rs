//! `tessera medial-axis`: the approximate medial axis of polygons (GeoJSON) or of one closed
//! polyline (a point file), from boundary samples, with pruning.

use super::{count, note};
use crate::cli::{IoArgs, OutputFormat};
use crate::config::{self, InputSpec, OutputSpec};
use crate::error::{CliError, Result};
use crate::io::{geojson, json};
use crate::progress;
use crate::render::svg;
use tessera::medial::{medial_axis, Options, Sampling};

/// The `--help` epilogue.
pub const AFTER_HELP: &str = "\
Examples:
  tessera medial-axis lake.geojson                    json: {\"type\": \"medial-axis\", \"polylines\": [[[x, y], ...], ...], ...}
  tessera medial-axis lake.geojson -o axis.svg        the shape, its boundary samples and the axis
  tessera medial-axis shape.geojson --spacing 0.5 --lambda 2 -o axis.geojson
  tessera medial-axis outline.txt --vertices --angle 60   a digitised outline, its points as the samples

Input: GeoJSON Polygon or MultiPolygon features (first ring outer, others holes; either
orientation), a bare JSON array of rings, or a point file (.txt .csv ...) read as one closed
polyline in file order (a repeated closing point is dropped).

Method: the boundary is sampled (each edge cut into equal pieces at most --spacing long, the
vertices kept; default spacing: the bounding box diagonal / 200; --vertices uses the vertices
as they are). The Voronoi vertices inside the shape (circumcentres of the Delaunay triangles
of the samples that lie inside, decided exactly) and the Voronoi edges between them are the
axis. One noisy sample grows a spurious branch; prune with
  --lambda L      keep an edge only if its two nearest samples are at least L apart (input
                  units; a few spacings removes branches caused by noise, and shortens the
                  branches into corners by about L)
  --angle DEG     keep an edge only if its two nearest samples are seen from it at DEG
                  degrees or more (0..180; 60-90 removes most noise, corners sharper than
                  180 - DEG lose their branch)
  --min-branch B  then remove end branches shorter than B (input units), repeatedly.

Output (json): {\"type\": \"medial-axis\", \"polygons\": k, \"samples\": n, \"spacing\": s or null,
\"lambda\": L, \"angle\": DEG, \"min_branch\": B, \"vertices\": v, \"edges\": e,
\"polylines\": [[[x, y], ...], ...], \"radii\": [[r, ...], ...], \"length\": total}: polylines run
between end points and branch points (a closed loop repeats its first point; an axis that is a
single point is a one-point polyline); radii[i][j] is the distance from polylines[i][j] to the
nearest boundary sample (the radius of the inscribed disk there). geojson: a MultiLineString
feature (with the radii) and a MultiPoint of the samples. Coordinates are rounded constructions.

Exit codes: 0 success, 1 bad input or a processing/writing error, 2 usage error.";

/// `tessera medial-axis` arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    io: IoArgs,
    /// Largest distance between consecutive boundary samples (input units; default: the
    /// bounding box diagonal / 200).
    #[arg(short, long, value_name = "S", conflicts_with = "vertices")]
    spacing: Option<f64>,
    /// Use the input vertices as the boundary samples (for outlines that are dense already).
    #[arg(long)]
    vertices: bool,
    /// λ-medial axis: keep a Voronoi edge only if its two nearest samples are at least L apart.
    #[arg(short, long, value_name = "L", default_value_t = 0.0)]
    lambda: f64,
    /// Angle filter: keep a Voronoi edge only if its nearest samples subtend at least DEG.
    #[arg(short, long, value_name = "DEG", default_value_t = 0.0)]
    angle: f64,
    /// Remove end branches shorter than B after the filters.
    #[arg(long, value_name = "B", default_value_t = 0.0)]
    min_branch: f64,
}

/// A validated `tessera medial-axis` configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// Where the shape comes from.
    pub input: InputSpec,
    /// Where the axis goes.
    pub output: OutputSpec,
    /// The spacing (`None`: automatic), unless `vertices`.
    pub spacing: Option<f64>,
    /// The vertices are the samples.
    pub vertices: bool,
    /// λ, angle and branch length, checked.
    pub lambda: f64,
    /// Degrees.
    pub angle: f64,
    /// Input units.
    pub min_branch: f64,
    /// No notes.
    pub quiet: bool,
    /// The command line, for the picture caption.
    pub command_line: String,
}

impl Config {
    /// Resolves input and output and checks the parameters; mesh formats are refused.
    ///
    /// # Errors
    /// Usage errors: a mesh output format, a spacing that is not positive, a negative λ or
    /// branch length, an angle outside 0..180.
    pub fn resolve(args: Args) -> Result<Config> {
        let (input, output) = config::resolve_io(&args.io)?;
        if matches!(
            output.format,
            OutputFormat::Off | OutputFormat::Obj | OutputFormat::Ply
        ) {
            return Err(config::no_faces("medial axes"));
        }
        if let Some(s) = args.spacing {
            if !(s.is_finite() && s > 0.0) {
                return Err(CliError::usage(
                    format!("--spacing {s} must be a positive number"),
                    "give the largest distance between boundary samples, in input units",
                ));
            }
        }
        for (name, v) in [("--lambda", args.lambda), ("--min-branch", args.min_branch)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(CliError::usage(
                    format!("{name} {v} must be 0 or more"),
                    "give a length in input units (0 turns the filter off)",
                ));
            }
        }
        if !(0.0..=180.0).contains(&args.angle) {
            return Err(CliError::usage(
                format!("--angle {} must be between 0 and 180", args.angle),
                "give an angle in degrees (0 turns the filter off)",
            ));
        }
        Ok(Config {
            input,
            output,
            spacing: args.spacing,
            vertices: args.vertices,
            lambda: args.lambda,
            angle: args.angle,
            min_branch: args.min_branch,
            quiet: args.io.quiet,
            command_line: config::command_line(),
        })
    }
}

/// Runs `tessera medial-axis`.
///
/// # Errors
/// No shape in the input, a polygon that is not simple (the library's message), a spacing too
/// small for the shape, write errors.
pub fn run(config: Config) -> Result<()> {
    let mut set = config::read_input(&config.input, config.quiet)?;
    for n in &set.notes {
        note(config.quiet, n);
    }
    let coords = set.take_coords();
    if matches!(coords, crate::io::Coords::D3(_)) {
        note(
            config.quiet,
            &format!("{}: the points have x y z; the axis uses x y", set.name),
        );
    }
    let points = coords.into_2d();
    // Polygons as coordinate rings; without rings, the points are one closed polyline.
    let polygons: Vec<Vec<Vec<[f64; 2]>>> = if set.rings.is_empty() {
        vec![vec![points.clone()]]
    } else {
        let mut starts = set.polygons.clone();
        starts.push(set.rings.len());
        starts
            .windows(2)
            .map(|w| {
                set.rings[w[0]..w[1]]
                    .iter()
                    .map(|r| r.iter().map(|&i| points[i as usize]).collect())
                    .collect()
            })
            .collect()
    };
    let spacing = if config.vertices {
        None
    } else {
        Some(config.spacing.unwrap_or_else(|| {
            let [lo, hi] = tessera::point::bbox2(&points).unwrap_or([[0.0, 0.0], [1.0, 1.0]]);
            let d = 2.0 * (hi[0] * 0.5 - lo[0] * 0.5).hypot(hi[1] * 0.5 - lo[1] * 0.5) / 200.0;
            if d > 0.0 && d.is_finite() {
                d
            } else {
                1.0
            }
        }))
    };
    let options = Options {
        sampling: spacing.map_or(Sampling::Vertices, Sampling::Spacing),
        lambda: config.lambda,
        angle: config.angle,
        min_branch: config.min_branch,
    };
    let mut lines: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut radii: Vec<Vec<f64>> = Vec::new();
    let mut samples: Vec<[f64; 2]> = Vec::new();
    let (mut vertices, mut edges) = (0usize, 0usize);
    let many = polygons.len() > 1;
    for (p, rings) in polygons.iter().enumerate() {
        let axis = progress::phase(
            config.quiet,
            &format!("computing the medial axis of polygon {p}"),
            || medial_axis(rings, &options),
        )
        .map_err(|e| {
            let what = if many || !set.rings.is_empty() {
                format!("polygon {p}: {e}")
            } else {
                format!("the closed polyline: {e}")
            };
            CliError::input(
                set.name.clone(),
                what,
                // The library's message already says to use a larger spacing.
                if e.to_string().contains("spacing") {
                    ""
                } else {
                    "fix the shape (a ring must not cross itself or another ring)"
                },
            )
        })?;
        lines.extend(axis.polyline_points());
        radii.extend(axis.polyline_radii());
        samples.extend_from_slice(axis.samples());
        vertices += axis.vertices().len();
        edges += axis.edges().len();
    }
    let length: f64 = lines
        .iter()
        .flat_map(|l| l.windows(2))
        .map(|w| 2.0 * (w[0][0] * 0.5 - w[1][0] * 0.5).hypot(w[0][1] * 0.5 - w[1][1] * 0.5))
        .sum();
    let out = &config.output;
    let what = format!(
        "{} of {}",
        count(lines.len(), "medial-axis polyline", "medial-axis polylines"),
        if set.rings.is_empty() {
            "a closed polyline".to_string()
        } else {
            count(polygons.len(), "polygon", "polygons")
        }
    );
    match out.format {
        OutputFormat::Json => out.write(config.quiet, &what, |w| {
            let mut o = json::Object::begin(w)?;
            o.field("type", "medial-axis")?;
            o.field("polygons", &polygons.len())?;
            o.field("samples", &samples.len())?;
            o.field("spacing", &spacing)?;
            o.field("lambda", &config.lambda)?;
            o.field("angle", &config.angle)?;
            o.field("min_branch", &config.min_branch)?;
            o.field("vertices", &vertices)?;
            o.field("edges", &edges)?;
            o.field("length", &length)?;
            o.field_with("polylines", |w| json::seq(w, &lines, |w, l| polyline(w, l)))?;
            o.field_with("radii", |w| json::seq(w, &radii, |w, r| radius_list(w, r)))?;
            o.end()
        }),
        OutputFormat::Geojson => out.write(config.quiet, &what, |w| {
            let mut fc = geojson::Collection::begin(w)?;
            fc.feature(
                |p| {
                    p.field("type", "medial-axis")?;
                    p.field_with("radii", |w| json::seq(w, &radii, |w, r| radius_list(w, r)))?;
                    p.field("length", &length)?;
                    p.field("spacing", &spacing)?;
                    p.field("lambda", &config.lambda)?;
                    p.field("angle", &config.angle)?;
                    p.field("min_branch", &config.min_branch)
                },
                Some("MultiLineString"),
                // A LineString needs two positions: a one-point axis is a zero-length one.
                |w| {
                    json::seq(w, &lines, |w, l| match l.as_slice() {
                        [p] => json::points(w, [*p, *p], false),
                        _ => polyline(w, l),
                    })
                },
            )?;
            fc.multipoint(
                |p| {
                    p.field("type", "boundary-samples")?;
                    p.field("count", &samples.len())
                },
                &samples,
            )?;
            fc.end()
        }),
        OutputFormat::Svg => {
            let outline: Vec<Vec<[f64; 2]>> = polygons.into_iter().flatten().collect();
            let mut filters = Vec::new();
            if config.lambda > 0.0 {
                filters.push(format!("lambda {}", config.lambda));
            }
            if config.angle > 0.0 {
                filters.push(format!("angle {} deg", config.angle));
            }
            if config.min_branch > 0.0 {
                filters.push(format!("branches >= {}", config.min_branch));
            }
            let pruning = if filters.is_empty() {
                "no pruning".to_string()
            } else {
                format!("pruned: {}", filters.join(", "))
            };
            let sampling = match spacing {
                Some(s) => format!("spacing {s:.6}"),
                None => "the vertices as samples".to_string(),
            };
            let scene = svg::MedialScene {
                rings: &outline,
                samples: &samples,
                polylines: &lines,
                radii: &radii,
                caption: vec![
                    config.command_line.clone(),
                    format!("{} boundary samples, {sampling}", samples.len()),
                    format!(
                        "axis: {} polylines, length {length:.6}; {pruning}",
                        lines.len()
                    ),
                ],
            };
            out.write(config.quiet, &what, |w| svg::write_medial(w, &scene))
        }
        OutputFormat::Off | OutputFormat::Obj | OutputFormat::Ply => {
            Err(config::no_faces("medial axes"))
        }
    }
}

fn polyline<W: std::io::Write + ?Sized>(w: &mut W, l: &[[f64; 2]]) -> std::io::Result<()> {
    json::points(w, l.iter().copied(), false)
}

fn radius_list<W: std::io::Write + ?Sized>(w: &mut W, r: &[f64]) -> std::io::Result<()> {
    json::seq(w, r, |w, &x| json::float(w, x))
}
