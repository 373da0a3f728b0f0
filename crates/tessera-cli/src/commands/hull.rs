//! `tessera hull`: the convex hull of a point file, 2D or (with `--3d`) 3D.

use super::{note, report_duplicates};
use crate::cli::{IoArgs, OutputFormat};
use crate::config::{self, InputSpec, OutputSpec};
use crate::error::{CliError, Result};
use crate::io::{geojson, json, mesh, Coords, PointSet};
use crate::progress;
use crate::render::svg;
use clap::ValueEnum;
use serde_json::{json, Value};
use tessera::hull::{Algorithm, HullOptions};
use tessera::hull3d::Hull3;

/// The `--help` epilogue.
pub const AFTER_HELP: &str = "\
Examples:
  tessera hull points.txt                         json on stdout: {\"type\": \"hull\", \"dimension\": 2, \"vertices\": [...]}
  tessera hull points.csv -o hull.svg             a picture of the points and their hull
  tessera hull lakes.geojson -o hull.geojson      the hull polygon (and the points) as GeoJSON
  tessera hull points.txt --algorithm chan        any algorithm: every one gives the same hull
  tessera hull points.txt --measures              area, perimeter, diameter, width, rectangle, closest pair
  tessera hull scan.ply --3d --measures           volume, surface area, diameter (farthest pair)
  tessera hull scan.ply --3d -o hull.off          a 3D hull mesh (also .obj .ply .json .svg)
  tessera hull scan.ply --3d --facets -o hull.ply coplanar triangles merged into polygons
  cat points.txt | tessera hull --format svg > hull.svg

Output: 2D hull vertices are input indices (from 0), counter-clockwise, starting at the lowest
point (smallest y, then smallest x), without points inside hull edges unless --keep-collinear.
Exact duplicates count once (the smallest index is reported); they are listed as
\"duplicates\": [[dropped, kept], ...]. All points on a line: the two end points. A 3D file gives
the 2D hull of x y unless --3d. 3D faces are triangles, counter-clockwise seen from outside.

Exit codes: 0 success, 1 bad input or a processing/writing error, 2 usage error.";

/// The `--algorithm` values: the 2D algorithms, and with `--3d` incremental, divide-conquer,
/// auto.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum AlgorithmArg {
    /// Jarvis's gift wrapping, O(nh).
    GiftWrap,
    /// Graham scan, O(n log n).
    Graham,
    /// Andrew's monotone chain, O(n log n).
    Monotone,
    /// Divide and conquer (2D and 3D), O(n log n).
    DivideConquer,
    /// Quickhull.
    Quickhull,
    /// Chan's algorithm, O(n log h).
    Chan,
    /// Akl–Toussaint filter, then monotone chain.
    AklToussaint,
    /// Melkman's algorithm on the x-sorted points.
    Melkman,
    /// Randomized incremental (3D only).
    Incremental,
    /// The fastest for the input (2D and 3D).
    Auto,
}

impl AlgorithmArg {
    fn name(self) -> String {
        self.to_possible_value()
            .map(|v| v.get_name().to_string())
            .unwrap_or_default()
    }

    fn two_d(self) -> Option<Algorithm> {
        Some(match self {
            AlgorithmArg::GiftWrap => Algorithm::GiftWrap,
            AlgorithmArg::Graham => Algorithm::Graham,
            AlgorithmArg::Monotone => Algorithm::Monotone,
            AlgorithmArg::DivideConquer => Algorithm::DivideConquer,
            AlgorithmArg::Quickhull => Algorithm::Quickhull,
            AlgorithmArg::Chan => Algorithm::Chan,
            AlgorithmArg::AklToussaint => Algorithm::AklToussaint,
            AlgorithmArg::Melkman => Algorithm::Melkman,
            AlgorithmArg::Auto => Algorithm::Auto,
            AlgorithmArg::Incremental => return None,
        })
    }
}

/// `tessera hull` arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    io: IoArgs,
    /// The algorithm (all return the same hull). 2D: gift-wrap, graham, monotone,
    /// divide-conquer, quickhull, chan, akl-toussaint, melkman, auto; with --3d: incremental,
    /// divide-conquer, auto.
    #[arg(short, long, value_enum, default_value_t = AlgorithmArg::Auto, hide_possible_values = true)]
    algorithm: AlgorithmArg,
    /// Keep points that lie inside hull edges (2D).
    #[arg(long)]
    keep_collinear: bool,
    /// The 3D hull of x y z points.
    #[arg(long = "3d")]
    three_d: bool,
    /// With --3d: merge coplanar triangles into polygonal facets (json "facets"; the faces of
    /// off/obj/ply output).
    #[arg(long)]
    facets: bool,
    /// Add "measures" to json and geojson output: 2D area, perimeter, diameter, width,
    /// min_area_rect, closest_pair (svg draws the diameter and rectangle); with --3d volume,
    /// surface area and diameter (in the caption of svg and the comment of off/obj/ply).
    #[arg(long)]
    measures: bool,
}

/// What to compute.
#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    /// A 2D hull.
    Plane {
        /// Algorithm and collinear handling.
        options: HullOptions,
        /// Compute the measures.
        measures: bool,
    },
    /// A 3D hull.
    Space {
        /// The algorithm (`Incremental`, `DivideConquer` or `Auto`).
        algorithm: AlgorithmArg,
        /// Merge coplanar faces.
        facets: bool,
        /// Compute volume, surface area and diameter.
        measures: bool,
    },
}

/// A validated `tessera hull` configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// The input.
    pub input: InputSpec,
    /// The output.
    pub output: OutputSpec,
    /// What to compute.
    pub kind: Kind,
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
        let kind = if args.three_d {
            if !matches!(
                args.algorithm,
                AlgorithmArg::Incremental | AlgorithmArg::DivideConquer | AlgorithmArg::Auto
            ) {
                return Err(CliError::usage(
                    format!("--algorithm {} is a 2D algorithm", args.algorithm.name()),
                    "with --3d use incremental, divide-conquer or auto",
                ));
            }
            if args.keep_collinear {
                return Err(CliError::usage(
                    "--keep-collinear is for 2D hulls",
                    "drop it, or drop --3d",
                ));
            }
            if output.format == OutputFormat::Geojson {
                return Err(CliError::usage(
                    "geojson output is 2D only",
                    "for a 3D hull use json, svg, off, obj or ply",
                ));
            }
            Kind::Space {
                algorithm: args.algorithm,
                facets: args.facets,
                measures: args.measures,
            }
        } else {
            let Some(algorithm) = args.algorithm.two_d() else {
                return Err(CliError::usage(
                    "--algorithm incremental is a 3D algorithm",
                    "add --3d, or choose a 2D algorithm",
                ));
            };
            if args.facets {
                return Err(CliError::usage(
                    "--facets needs --3d",
                    "add --3d or drop --facets",
                ));
            }
            Kind::Plane {
                options: HullOptions {
                    algorithm,
                    keep_collinear: args.keep_collinear,
                },
                measures: args.measures,
            }
        };
        Ok(Config {
            input,
            output,
            kind,
            quiet: args.io.quiet,
            command_line: config::command_line(),
        })
    }
}

/// Runs `tessera hull`.
///
/// # Errors
/// Input errors (with file and line), library errors mapped to the input, write errors.
pub fn run(config: Config) -> Result<()> {
    let set = config::read_input(&config.input, config.quiet)?;
    for n in &set.notes {
        note(config.quiet, n);
    }
    if !set.faces.is_empty() || !set.rings.is_empty() {
        note(
            config.quiet,
            &format!(
                "{}: the hull uses the {} points; the file's {} are not needed",
                set.name,
                set.coords.len(),
                if set.faces.is_empty() {
                    format!("{} rings", set.rings.len())
                } else {
                    format!("{} faces", set.faces.len())
                }
            ),
        );
    }
    match &config.kind {
        Kind::Plane { options, measures } => run_2d(&config, set, *options, *measures),
        Kind::Space {
            algorithm,
            facets,
            measures,
        } => run_3d(&config, set, *algorithm, *facets, *measures),
    }
}

/// Extras computed from the measures: a json object, GeoJSON features and picture overlays.
#[derive(Default)]
struct Extras {
    json: Option<Value>,
    features: Vec<Value>,
    overlays: Vec<svg::Overlay>,
}

fn measures_extras(points: &[[f64; 2]], hull: &[u32]) -> Extras {
    let m = super::measures::compute(points, hull);
    Extras {
        json: Some(m.to_json()),
        features: m.features(points),
        overlays: m.overlays(points),
    }
}

fn run_2d(
    config: &Config,
    mut set: PointSet,
    options: HullOptions,
    with_measures: bool,
) -> Result<()> {
    if set.coords.dimension() == 3 {
        note(
            config.quiet,
            &format!(
                "{}: the points have x y z; the 2D hull uses x y (add --3d for the 3D hull)",
                set.name
            ),
        );
    }
    let points = set.take_coords().into_2d();
    // `set` keeps the name and origin for error messages.
    let located = &set;
    let dups = tessera::input::duplicates(&points);
    report_duplicates(config.quiet, config.output.format, located, &dups);
    let hull = progress::phase(
        config.quiet,
        &format!("computing the hull of {} points", points.len()),
        || tessera::hull::convex_hull_with(&points, options),
    )
    .map_err(|e| located.lib_error(e))?;
    let extras = if with_measures {
        measures_extras(&points, &hull)
    } else {
        Extras::default()
    };
    let out = &config.output;
    let what = format!("{} hull vertices of {} points", hull.len(), points.len());
    match out.format {
        OutputFormat::Json => out.write(config.quiet, &what, |w| {
            let mut o = json::Object::begin(w)?;
            o.field("type", "hull")?;
            o.field("dimension", &2)?;
            o.field("points", &points.len())?;
            o.field("vertices", &hull)?;
            o.field("duplicates", &dups)?;
            if let Some(m) = &extras.json {
                o.field("measures", m)?;
            }
            o.end()
        })?,
        OutputFormat::Geojson => {
            let mut props = json!({"type": "hull", "points": points.len(), "vertices": hull, "duplicates": dups});
            if let Some(m) = &extras.json {
                props["measures"] = m.clone();
            }
            out.write(config.quiet, &what, |w| {
                geojson::write_hull(w, &points, &hull, &props, &extras.features)
            })?
        }
        OutputFormat::Svg => {
            let scene = svg::Scene {
                points: &points,
                hull: &hull,
                overlays: extras.overlays,
                caption: vec![config.command_line.clone()],
            };
            out.write(config.quiet, &what, |w| svg::write(w, &scene))?
        }
        OutputFormat::Off | OutputFormat::Obj | OutputFormat::Ply => {
            let vertices: Vec<[f64; 3]> = hull
                .iter()
                .map(|&i| {
                    let [x, y] = points[i as usize];
                    [x, y, 0.0]
                })
                .collect();
            let faces: Vec<Vec<u32>> = if hull.len() >= 3 {
                vec![(0..hull.len() as u32).collect()]
            } else {
                Vec::new()
            };
            let m = mesh::Mesh {
                vertices: &vertices,
                ids: &hull,
                faces: &faces,
                comment: "tessera 2D convex hull: one counter-clockwise polygon at z = 0",
            };
            out.write(config.quiet, &what, |w| {
                mesh::write(w, mesh_format(out.format), &m)
            })?
        }
    }
    Ok(())
}

fn mesh_format(f: OutputFormat) -> mesh::MeshFormat {
    match f {
        OutputFormat::Obj => mesh::MeshFormat::Obj,
        OutputFormat::Ply => mesh::MeshFormat::Ply,
        _ => mesh::MeshFormat::Off,
    }
}

/// A 3D hull and, when asked for, its merged coplanar facets.
type Hull3Result = std::result::Result<(Hull3, Option<Vec<Vec<u32>>>), tessera::Error>;

fn hull_3d(points: &[[f64; 3]], algorithm: AlgorithmArg, facets: bool) -> Hull3Result {
    use tessera::hull3d::Algorithm as A3;
    let a = match algorithm {
        AlgorithmArg::Incremental => A3::Incremental,
        AlgorithmArg::DivideConquer => A3::DivideConquer,
        _ => A3::Auto,
    };
    let hull = tessera::hull3d::convex_hull_with(points, a)?;
    let f = facets.then(|| hull.facets(points));
    Ok((hull, f))
}

fn run_3d(
    config: &Config,
    mut set: PointSet,
    algorithm: AlgorithmArg,
    facets: bool,
    with_measures: bool,
) -> Result<()> {
    let points = match set.take_coords() {
        Coords::D3(p) => p,
        Coords::D2(_) => {
            return Err(CliError::input(
                set.name.clone(),
                "--3d needs x y z points, but the file has 2 coordinates per point",
                "drop --3d for the 2D hull",
            ))
        }
    };
    let located = &set;
    let dups = tessera::input::duplicates(&points);
    report_duplicates(config.quiet, config.output.format, located, &dups);
    let (hull, merged) = progress::phase(
        config.quiet,
        &format!("computing the 3D hull of {} points", points.len()),
        || hull_3d(&points, algorithm, facets),
    )
    .map_err(|e| located.lib_error(e))?;
    let measures = with_measures.then(|| super::measures::compute_3d(&points, &hull));
    let out = &config.output;
    let what = format!(
        "{} hull vertices, {} faces, of {} points",
        hull.vertices().len(),
        merged.as_ref().map_or(hull.faces().len(), Vec::len),
        points.len()
    );
    match out.format {
        OutputFormat::Json | OutputFormat::Geojson => out.write(config.quiet, &what, |w| {
            let mut o = json::Object::begin(w)?;
            o.field("type", "hull")?;
            o.field("dimension", &3)?;
            o.field("points", &points.len())?;
            o.field("vertices", hull.vertices())?;
            o.field("faces", hull.faces())?;
            if let Some(f) = &merged {
                o.field("facets", f)?;
            }
            o.field("duplicates", &dups)?;
            if let Some(m) = &measures {
                o.field("measures", &m.to_json())?;
            }
            o.end()
        })?,
        OutputFormat::Svg => {
            let mut caption = vec![config.command_line.clone()];
            caption.extend(measures.as_ref().map(|m| m.summary()));
            out.write(config.quiet, &what, |w| {
                svg::write3(w, &points, hull.faces(), hull.vertices(), caption)
            })?
        }
        OutputFormat::Off | OutputFormat::Obj | OutputFormat::Ply => {
            let ids = hull.vertices();
            let mut slot = vec![u32::MAX; points.len()];
            for (k, &i) in ids.iter().enumerate() {
                slot[i as usize] = k as u32;
            }
            let vertices: Vec<[f64; 3]> = ids.iter().map(|&i| points[i as usize]).collect();
            let remap = |f: &[u32]| -> Vec<u32> { f.iter().map(|&i| slot[i as usize]).collect() };
            let faces: Vec<Vec<u32>> = match &merged {
                Some(f) => f.iter().map(|f| remap(f)).collect(),
                None => hull.faces().iter().map(|f| remap(f)).collect(),
            };
            let mut comment =
                "tessera 3D convex hull: faces counter-clockwise seen from outside".to_string();
            if let Some(m) = &measures {
                comment += &format!("; {}", m.summary());
            }
            let m = mesh::Mesh {
                vertices: &vertices,
                ids,
                faces: &faces,
                comment: &comment,
            };
            out.write(config.quiet, &what, |w| {
                mesh::write(w, mesh_format(out.format), &m)
            })?
        }
    }
    Ok(())
}
