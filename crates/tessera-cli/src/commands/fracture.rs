//! `tessera fracture`: a pre-fracture pattern of an outline, as 2D pieces or extruded solids.

use super::{count, note};
use crate::cli::{IoArgs, OutputFormat};
use crate::config::{self, InputSpec, OutputSpec};
use crate::error::{CliError, Result};
use crate::io::{geojson, json};
use crate::progress;
use crate::render::svg;
use std::io::Write;
use tessera::fracture::{fracture, Fracture, Impact};
use tessera::voronoi::Region;

/// The `--help` epilogue.
pub const AFTER_HELP: &str = "\
Examples:
  tessera fracture --box 0,0,40,20 --impact 12,8 --radius 5 -o glass.svg
  tessera fracture plate.geojson --impact 3,4 --radius 1.5 --dense 300 --sparse 60 -o pieces.obj
  tessera fracture plate.geojson --impact 3,4 --radius 1.5 --seed 7 -o pieces.geojson

The object is a GeoJSON polygon (outer ring and holes; simple) or --box X0,Y0,X1,Y1. Sites are
sampled --dense times in the disk of --radius around --impact (crowding towards the point) and
--sparse times uniformly over the object (--seed fixes the pattern); the pieces are their
Voronoi cells clipped exactly to the object, one piece per part of a cell, sharing their
vertices exactly so that they tile it. --radius must be more than 0; an impact point outside
the object shatters only the part of its dense zone inside (a note says so).

Output: json {\"type\": \"fracture\", \"sites\": [...], \"pieces\": [{\"site\": 3, \"polygon\": [[x, y], ...],
\"holes\": [...], \"area\": a}, ...]}; geojson polygons; svg (the pieces, the impact); obj: every
piece extruded from z = 0 to --height (default a tenth of the object's larger side) as a
closed solid, one `o piece_K` object each, faces counter-clockwise seen from outside.

Exit codes: 0 success, 1 bad input or a processing/writing error, 2 usage error.";

/// `tessera fracture` arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    io: IoArgs,
    /// The object as a rectangle instead of a polygon file.
    #[arg(long = "box", value_name = "X0,Y0,X1,Y1", allow_hyphen_values = true)]
    rect: Option<String>,
    /// The impact point.
    #[arg(long, value_name = "X,Y", allow_hyphen_values = true)]
    impact: String,
    /// The radius of the dense zone around the impact.
    #[arg(long, value_name = "R", allow_hyphen_values = true)]
    radius: f64,
    /// Sites in the dense zone.
    #[arg(long, default_value_t = 150, value_parser = clap::value_parser!(u32).range(0..=5_000_000))]
    dense: u32,
    /// Sites spread over the whole object.
    #[arg(long, default_value_t = 40, value_parser = clap::value_parser!(u32).range(0..=5_000_000))]
    sparse: u32,
    /// The seed of the pattern.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The thickness of the extruded pieces (obj output).
    #[arg(long, value_name = "H", allow_hyphen_values = true)]
    height: Option<f64>,
}

/// A validated `tessera fracture` configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// The outline file (unless `rect`).
    pub input: InputSpec,
    /// A rectangular object.
    pub rect: Option<([f64; 2], [f64; 2])>,
    /// Where the pieces go.
    pub output: OutputSpec,
    /// The impact.
    pub impact: Impact,
    /// Extrusion height.
    pub height: Option<f64>,
    /// No notes.
    pub quiet: bool,
    /// The command line, for the picture caption.
    pub command_line: String,
}

fn numbers(flag: &str, text: &str, n: usize, example: &str) -> Result<Vec<f64>> {
    let v: Option<Vec<f64>> = text
        .split(',')
        .map(|p| p.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect();
    match v {
        Some(v) if v.len() == n => Ok(v),
        _ => Err(CliError::usage(
            format!("{flag} {text}: expected {n} finite numbers separated by commas"),
            format!("for example {flag} {example}"),
        )),
    }
}

impl Config {
    /// Resolves the object, the impact and the output.
    ///
    /// # Errors
    /// Malformed numbers, a negative radius or height, ply/off output.
    pub fn resolve(args: Args) -> Result<Config> {
        let (input, output) = config::resolve_io(&args.io)?;
        if matches!(output.format, OutputFormat::Off | OutputFormat::Ply) {
            return Err(CliError::usage(
                "fracture pieces are written as separate objects: off and ply hold one mesh",
                "write .obj (one object per piece), .json, .geojson or .svg",
            ));
        }
        let rect = match &args.rect {
            Some(t) => {
                let v = numbers("--box", t, 4, "0,0,40,20")?;
                if !(v[0] < v[2] && v[1] < v[3]) {
                    return Err(CliError::usage(
                        format!("--box {t}: needs X0 < X1 and Y0 < Y1"),
                        "for example --box 0,0,40,20",
                    ));
                }
                Some(([v[0], v[1]], [v[2], v[3]]))
            }
            None => None,
        };
        let c = numbers("--impact", &args.impact, 2, "12,8")?;
        // Zero would put every dense site on the impact point itself: one site, no pattern.
        if !(args.radius.is_finite() && args.radius > 0.0) {
            return Err(CliError::usage(
                format!(
                    "--radius {}: the dense zone around the impact needs a radius > 0 (finite)",
                    args.radius
                ),
                "give the size of the shattered zone in the outline's units, for example \
                 --radius 5",
            ));
        }
        if let Some(h) = args.height {
            if !(h.is_finite() && h > 0.0) {
                return Err(CliError::usage(
                    format!("--height {h}: must be a finite number > 0"),
                    "for example --height 2",
                ));
            }
        }
        Ok(Config {
            input,
            rect,
            output,
            impact: Impact {
                point: [c[0], c[1]],
                radius: args.radius,
                dense: args.dense as usize,
                sparse: args.sparse as usize,
                seed: args.seed,
            },
            height: args.height,
            quiet: args.io.quiet,
            command_line: config::command_line(),
        })
    }
}

/// Runs `tessera fracture`.
///
/// # Errors
/// A bad outline (no polygon, not simple), too few sites inside it, write errors.
pub fn run(config: Config) -> Result<()> {
    let (region, name) = match config.rect {
        Some((lo, hi)) => (
            Region::rect(lo, hi).map_err(|e| CliError::usage(e.to_string(), ""))?,
            "--box".to_string(),
        ),
        None => {
            let mut set = config::read_input(&config.input, config.quiet)?;
            for n in &set.notes {
                note(config.quiet, n);
            }
            let points = set.take_coords().into_2d();
            let hint = "give a GeoJSON file with one Polygon (outer ring, then holes), or --box";
            if set.rings.is_empty() || set.polygons.len() > 1 {
                return Err(CliError::input(
                    set.name.clone(),
                    format!(
                        "the object must be one polygon; the file has {}",
                        set.polygons.len()
                    ),
                    hint,
                ));
            }
            let rings: Vec<Vec<[f64; 2]>> = set
                .rings
                .iter()
                .map(|r| r.iter().map(|&i| points[i as usize]).collect())
                .collect();
            let ids: Vec<u32> = set.rings.iter().flatten().copied().collect();
            let region = Region::polygon(&rings)
                .map_err(|e| super::polygon::polygon_error(&set, "outline", &ids, e))?;
            (region, set.name.clone())
        }
    };
    let i = config.impact;
    let outside = !region.contains(i.point);
    if outside {
        note(
            config.quiet,
            &format!(
                "the impact point ({}, {}) is outside the {}: only the part of its dense zone \
                 (radius {}) inside is shattered",
                i.point[0],
                i.point[1],
                if config.rect.is_some() {
                    "box"
                } else {
                    "outline"
                },
                i.radius
            ),
        );
    }
    let f = progress::phase(config.quiet, "breaking the object", || {
        fracture(&region, &config.impact)
    })
    .map_err(|e| {
        CliError::input(
            name.clone(),
            format!("cannot break the object: {e}"),
            "give more --dense/--sparse sites, or an impact near the object",
        )
    })?;
    let out = &config.output;
    let what = count(f.pieces.len(), "piece", "pieces");
    match out.format {
        OutputFormat::Json => out.write(config.quiet, &what, |w| {
            let mut o = json::Object::begin(w)?;
            o.field("type", "fracture")?;
            o.field("impact", &config.impact.point)?;
            o.field("radius", &config.impact.radius)?;
            o.field("seed", &config.impact.seed)?;
            o.field_with("sites", |w| json::points(w, f.sites.iter().copied(), false))?;
            o.field_with("pieces", |w| {
                json::seq(w, &f.pieces, |w, p| {
                    let mut v = json::Object::begin(w)?;
                    v.field("site", &p.site)?;
                    v.field_with("polygon", |w| {
                        json::points(w, p.outer.iter().copied(), false)
                    })?;
                    v.field("area", &p.area())?;
                    if !p.holes.is_empty() {
                        v.field_with("holes", |w| {
                            json::seq(w, &p.holes, |w, h| {
                                json::points(w, h.iter().copied(), false)
                            })
                        })?;
                    }
                    v.close()
                })
            })?;
            o.end()
        }),
        OutputFormat::Geojson => out.write(config.quiet, &what, |w| {
            let mut fc = geojson::Collection::begin(w)?;
            for (k, p) in f.pieces.iter().enumerate() {
                fc.feature(
                    |o| {
                        o.field("piece", &k)?;
                        o.field("site", &p.site)?;
                        o.field("area", &p.area())
                    },
                    Some("Polygon"),
                    |w| {
                        json::seq(w, std::iter::once(&p.outer).chain(&p.holes), |w, r| {
                            json::points(w, r.iter().copied(), true)
                        })
                    },
                )?;
            }
            fc.end()
        }),
        OutputFormat::Svg => {
            let each: svg::EachCell<'_> = &|sink| {
                for (k, p) in f.pieces.iter().enumerate() {
                    let rings: Vec<Vec<[f64; 2]>> = std::iter::once(p.outer.clone())
                        .chain(p.holes.iter().cloned())
                        .collect();
                    sink(k as u32, &rings);
                }
            };
            let i = config.impact;
            let scene = svg::CellScene {
                sites: &f.sites,
                count: f.pieces.len(),
                cells: each,
                outline: region.rings(),
                label: format!(
                    "{} pieces; impact ({}, {}), radius {}",
                    f.pieces.len(),
                    i.point[0],
                    i.point[1],
                    i.radius
                ),
                caption: vec![config.command_line.clone()],
            };
            out.write(config.quiet, &what, |w| svg::write_cells(w, &scene))
        }
        OutputFormat::Obj => {
            let [lo, hi] = region.bbox();
            let h = config
                .height
                .unwrap_or(0.1 * (hi[0] - lo[0]).max(hi[1] - lo[1]));
            let failed = std::cell::Cell::new(None);
            let written = out.write(config.quiet, &what, |w| obj(w, &f, h, &failed));
            match failed.take() {
                Some(e) => Err(CliError::input(
                    name.clone(),
                    format!("cannot extrude a piece: {e}"),
                    "",
                )),
                None => written,
            }
        }
        OutputFormat::Off | OutputFormat::Ply => Err(CliError::usage(
            "fracture pieces are written as separate objects: off and ply hold one mesh",
            "write .obj",
        )),
    }
}

/// The pieces extruded from 0 to `h`, one OBJ object each (vertices numbered globally),
/// streamed piece by piece. A piece that cannot be extruded stops the writing (the file is
/// then not written) with its error left in `failed`.
fn obj<W: Write + ?Sized>(
    w: &mut W,
    f: &Fracture,
    h: f64,
    failed: &std::cell::Cell<Option<tessera::Error>>,
) -> std::io::Result<()> {
    writeln!(
        w,
        "# tessera fracture: {} pieces extruded from z = 0 to z = {h}; faces counter-clockwise seen from outside",
        f.pieces.len()
    )?;
    let mut base = 1u64;
    for (k, p) in f.pieces.iter().enumerate() {
        let (v, faces) = p.extrude(0.0, h).map_err(|e| {
            let text = e.to_string();
            failed.set(Some(e));
            std::io::Error::other(text)
        })?;
        writeln!(w, "o piece_{k}")?;
        for q in &v {
            w.write_all(b"v ")?;
            json::float(w, q[0])?;
            w.write_all(b" ")?;
            json::float(w, q[1])?;
            w.write_all(b" ")?;
            json::float(w, q[2])?;
            w.write_all(b"\n")?;
        }
        for t in &faces {
            w.write_all(b"f")?;
            for &i in t {
                w.write_all(b" ")?;
                json::uint(w, u64::from(i) + base)?;
            }
            w.write_all(b"\n")?;
        }
        base += v.len() as u64;
    }
    Ok(())
}
