//! `tessera voronoi`: the Voronoi cells of a point file, clipped to a rectangle or a polygon.

use super::{count, note, report_duplicates, report_shadowed};
use crate::cli::{IoArgs, OutputFormat};
use crate::config::{self, InputSpec, OutputSpec};
use crate::error::{CliError, Result};
use crate::io::geojson::{self, Features};
use crate::io::json;
use crate::progress;
use crate::render::svg;
use std::io::Write;
use std::path::PathBuf;
use tessera::voronoi::{lloyd, Cell, Region, Voronoi};

/// The `--help` epilogue.
pub const AFTER_HELP: &str = "\
Examples:
  tessera voronoi sites.txt                        json: {\"type\": \"voronoi\", \"cells\": [{\"site\": 0, \"polygon\": [[x, y], ...]}, ...]}
  tessera voronoi sites.txt --clip 0,0,100,50 -o cells.svg   cells clipped to a rectangle, drawn
  tessera voronoi sites.txt --clip park.geojson -o cells.geojson   clipped to a polygon (holes allowed)
  tessera voronoi sites.txt --lloyd 30 -o relaxed.svg   30 Lloyd steps: evenly spread sites

The cells are the Voronoi diagram of the sites (the dual of their exact Delaunay
triangulation), clipped to the region: --clip X0,Y0,X1,Y1 (a rectangle) or --clip FILE (a
GeoJSON Polygon: outer ring and holes; it must be simple). Without --clip, the sites' bounding
box enlarged by 10% on each side. Adjacent cells share their vertices exactly, so the cells tile
the region; cocircular sites (grids) give no zero-length edges.

Output (json): one entry per site whose cell meets the region, in site order: \"polygon\" (counter-
clockwise, no repeated first vertex), or \"parts\" when a non-convex region cuts the cell in
several pieces, plus \"holes\" (clockwise) when a hole of the region lies inside it; \"area\" and
\"centroid\". Sites outside the region keep their cells' parts inside it; sites whose cell misses
the region, and repeated copies of a site, have no entry. With --lloyd N the sites are first
moved N times to their cells' centroids, and \"points\" lists where they end up.

Sites read from GeoJSON features (Point features, or the vertices of any geometry): each cell
also gives \"feature\", its site's feature (the index, from 0, of the Feature in the file),
and in geojson output each cell copies that feature's properties after \"site\", \"feature\"
and \"area\" (an input property of one of those names is left out, with a note). Large
pictures (over 100000 cells) draw the cells in a magnified window only.

Exit codes: 0 success, 1 bad input or a processing/writing error, 2 usage error.";

/// `tessera voronoi` arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    io: IoArgs,
    /// The clip region: X0,Y0,X1,Y1 (a rectangle) or a GeoJSON file with one polygon.
    #[arg(long, value_name = "X0,Y0,X1,Y1|FILE", allow_hyphen_values = true)]
    clip: Option<String>,
    /// Lloyd relaxation: move each site to its cell's centroid this many times first.
    #[arg(long, value_name = "N", default_value_t = 0, value_parser = clap::value_parser!(u32).range(0..=100_000))]
    lloyd: u32,
    /// Threads for the diagram and the cells (default: every core). The output is the same,
    /// byte for byte, for every count.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
}

/// Where the cells are clipped.
#[derive(Clone, Debug, PartialEq)]
pub enum Clip {
    /// The sites' bounding box, enlarged.
    Auto,
    /// A rectangle given on the command line.
    Rect([f64; 2], [f64; 2]),
    /// A polygon file.
    File(InputSpec),
}

/// A validated `tessera voronoi` configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// Where the sites come from.
    pub input: InputSpec,
    /// Where the cells go.
    pub output: OutputSpec,
    /// The clip region.
    pub clip: Clip,
    /// Lloyd steps.
    pub lloyd: usize,
    /// Threads (`None`: every core).
    pub threads: Option<usize>,
    /// No notes.
    pub quiet: bool,
    /// The command line, for the picture caption.
    pub command_line: String,
}

impl Config {
    /// Resolves input, output and the clip region; mesh formats are refused.
    ///
    /// # Errors
    /// A malformed `--clip`, a mesh output format.
    pub fn resolve(args: Args) -> Result<Config> {
        let (input, output) = config::resolve_io(&args.io)?;
        if matches!(
            output.format,
            OutputFormat::Off | OutputFormat::Obj | OutputFormat::Ply
        ) {
            return Err(config::no_faces("Voronoi cells (polygons)"));
        }
        let clip = match &args.clip {
            None => Clip::Auto,
            Some(text) => parse_clip(text, &args.io)?,
        };
        Ok(Config {
            input,
            output,
            clip,
            lloyd: args.lloyd as usize,
            threads: args.threads.map(usize::from),
            quiet: args.io.quiet,
            command_line: config::command_line(),
        })
    }
}

fn parse_clip(text: &str, io: &IoArgs) -> Result<Clip> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() == 4 {
        let nums: Option<Vec<f64>> = parts.iter().map(|p| p.parse::<f64>().ok()).collect();
        return match nums {
            Some(v) if v.iter().all(|x| x.is_finite()) && v[0] < v[2] && v[1] < v[3] => {
                Ok(Clip::Rect([v[0], v[1]], [v[2], v[3]]))
            }
            _ => Err(CliError::usage(
                format!("--clip {text}: not a rectangle X0,Y0,X1,Y1 with X0 < X1 and Y0 < Y1"),
                "give four finite numbers, e.g. --clip 0,0,100,50, or a GeoJSON polygon file",
            )),
        };
    }
    let clip_args = IoArgs {
        input: Some(PathBuf::from(text)),
        output: None,
        format: None,
        input_format: None,
        read: Default::default(),
        quiet: io.quiet,
    };
    let (spec, _) = config::resolve_io(&clip_args)?;
    Ok(Clip::File(spec))
}

/// Reads the clip polygon file: exactly one polygon (outer ring and holes).
fn read_region(spec: &InputSpec, quiet: bool) -> Result<Region> {
    let mut set = config::read_input(spec, quiet)?;
    let points = set.take_coords().into_2d();
    let hint = "give a GeoJSON file with one Polygon (outer ring, then holes)";
    if set.rings.is_empty() {
        return Err(CliError::input(
            set.name.clone(),
            "the clip file has no polygon",
            hint,
        ));
    }
    if set.polygons.len() > 1 {
        return Err(CliError::input(
            set.name.clone(),
            format!(
                "the clip file has {} polygons, one is needed",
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
    Region::polygon(&rings).map_err(|e| {
        CliError::input(
            set.name.clone(),
            format!("clip polygon: {e}"),
            "the clip polygon must be simple: no ring may cross itself or another ring",
        )
    })
}

/// The sites' bounding box enlarged by 10% of its larger side on every side.
fn auto_region(points: &[[f64; 2]]) -> Option<Region> {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in points {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let pad = 0.1 * (hi[0] * 0.5 - lo[0] * 0.5).max(hi[1] * 0.5 - lo[1] * 0.5) * 2.0;
    Region::rect([lo[0] - pad, lo[1] - pad], [hi[0] + pad, hi[1] + pad]).ok()
}

/// Runs `tessera voronoi`.
///
/// # Errors
/// Bad input (fewer than 2 distinct sites, NaN), a bad clip polygon, write errors.
pub fn run(config: Config) -> Result<()> {
    let mut set = config::read_input(&config.input, config.quiet)?;
    for n in &set.notes {
        note(config.quiet, n);
    }
    let points = set.take_coords().into_2d();
    tessera::input::check_points(&points).map_err(|e| set.lib_error(e))?;
    let distinct = points.len() - tessera::input::duplicates(&points).len();
    if distinct < 2 {
        return Err(set.lib_error(tessera::Error::TooFewPoints {
            needed: 2,
            found: distinct,
        }));
    }
    let region = match &config.clip {
        Clip::Rect(lo, hi) => {
            Region::rect(*lo, *hi).map_err(|e| CliError::usage(e.to_string(), ""))?
        }
        Clip::File(spec) => read_region(spec, config.quiet)?,
        Clip::Auto => auto_region(&points).ok_or_else(|| {
            CliError::input(
                set.name.clone(),
                "the sites span no area and no line to clip to",
                "give at least 2 distinct sites, or a --clip region",
            )
        })?,
    };
    let n = points.len();
    let (points, vor) = progress::phase(
        config.quiet,
        &format!("computing the Voronoi cells of {n} sites"),
        || -> Result<_> {
            let mut points = points;
            if config.lloyd > 0 {
                points = lloyd(&points, &region, config.lloyd).map_err(|e| set.lib_error(e))?;
            }
            let vor = super::in_pool(config.threads, || Voronoi::new_parallel(&points))
                .map_err(|e| set.lib_error(e))?;
            Ok((points, vor))
        },
    )?;
    let dups = tessera::input::duplicates(&points);
    report_duplicates(config.quiet, config.output.format, &set, &dups);
    // The diagram (its own copy of the points, the triangulation) is not needed past the
    // cells: `into_cells` moves its vertices into them and frees the rest before writing.
    let cells = progress::phase(config.quiet, "clipping the cells", || {
        super::in_pool(config.threads, || vor.into_cells_parallel(&region))
    });
    let shown = cells.iter().filter(|c| !c.is_empty()).count();
    let empty = cells.len() - shown - dups.len();
    if empty > 0 {
        note(
            config.quiet,
            &format!(
                "{}: {empty} site{} ha{} no cell inside the clip region (left out)",
                set.name,
                if empty == 1 { "" } else { "s" },
                if empty == 1 { "s" } else { "ve" }
            ),
        );
    }
    let features = &set.features;
    let mut copied = geojson::Copied::new(features, CELL_KEYS);
    report_shadowed(
        config.quiet,
        config.output.format,
        &set.name,
        &copied.shadowed(),
    );
    let out = &config.output;
    let what = format!(
        "{} of {n} sites{}",
        count(shown, "voronoi cell", "voronoi cells"),
        if config.lloyd > 0 {
            format!(" after {} Lloyd steps", config.lloyd)
        } else {
            String::new()
        }
    );
    let non_empty = || cells.iter().filter(|c| !c.is_empty());
    match out.format {
        OutputFormat::Json => out.write(config.quiet, &what, |w| {
            let mut o = json::Object::begin(w)?;
            o.field("type", "voronoi")?;
            o.field("sites", &n)?;
            o.field("clip", &region.rings())?;
            o.field("area", &region.area())?;
            if config.lloyd > 0 {
                o.field("lloyd", &config.lloyd)?;
                o.field_with("points", |w| json::points(w, points.iter().copied(), false))?;
            }
            o.field("duplicates", &dups)?;
            // A Voronoi vertex is a corner of three cells: format its coordinates once.
            let text = json::Formatted::new(cells.vertices());
            o.field_with("cells", |w| {
                json::seq(w, non_empty(), |w, c| cell_json(w, &text, c, features))
            })?;
            o.end()
        }),
        OutputFormat::Geojson => out.write(config.quiet, &what, |w| {
            // A Voronoi vertex is a corner of three cells: format its coordinates once.
            let text = json::Formatted::new(cells.vertices());
            let mut fc = geojson::Collection::begin(w)?;
            for c in non_empty() {
                let feature = features.of_point(c.site() as usize);
                let mut parts = c.part_indices();
                // Nearly every cell is one ring: written from its vertex indices. Cells cut
                // into parts, or with holes, go through `polygons` (which holes lie in which
                // part, decided exactly).
                let single = match (parts.next(), parts.next(), c.hole_indices().next()) {
                    (Some(only), None, None) => Some(only),
                    _ => None,
                };
                let polys = if single.is_some() {
                    Vec::new()
                } else {
                    c.polygons()
                };
                let kind = if single.is_some() || polys.len() == 1 {
                    "Polygon"
                } else {
                    "MultiPolygon"
                };
                fc.feature(
                    |p| {
                        p.field("site", &c.site())?;
                        if let Some(f) = feature {
                            p.field("feature", &f)?;
                        }
                        p.field("area", &c.area())?;
                        p.raw_fields(copied.text(feature))
                    },
                    Some(kind),
                    |w| match (single, polys.as_slice()) {
                        (Some(ring), _) => json::seq(w, [ring], |w, r| text.ring(w, r, true)),
                        (None, [one]) => geojson_polygon(w, one),
                        (None, many) => json::seq(w, many, geojson_polygon),
                    },
                )?;
            }
            fc.multipoint(|p| p.field("sites", &n), &points)?;
            fc.end()
        }),
        OutputFormat::Svg => {
            let each: svg::EachCell<'_> = &|sink| {
                for c in non_empty() {
                    let rings: Vec<Vec<[f64; 2]>> =
                        c.parts().into_iter().chain(c.holes()).collect();
                    sink(c.site(), &rings);
                }
            };
            let scene = svg::CellScene {
                sites: &points,
                count: shown,
                cells: each,
                outline: region.rings(),
                label: format!(
                    "{shown} Voronoi cells{}",
                    if config.lloyd > 0 {
                        format!(" after {} Lloyd steps", config.lloyd)
                    } else {
                        String::new()
                    }
                ),
                caption: vec![config.command_line.clone()],
            };
            out.write(config.quiet, &what, |w| svg::write_cells(w, &scene))
        }
        OutputFormat::Off | OutputFormat::Obj | OutputFormat::Ply => {
            Err(config::no_faces("Voronoi cells (polygons)"))
        }
    }
}

/// A GeoJSON Polygon's coordinates: the outer ring, then the holes, each closed.
fn geojson_polygon<W: Write + ?Sized>(
    w: &mut W,
    (outer, holes): &(Vec<[f64; 2]>, Vec<Vec<[f64; 2]>>),
) -> std::io::Result<()> {
    json::seq(w, std::iter::once(outer).chain(holes), |w, r| {
        json::points(w, r.iter().copied(), true)
    })
}

/// The keys each GeoJSON cell has: input properties of these names are left out.
const CELL_KEYS: &[&str] = &["site", "feature", "area"];

/// One entry of the json `cells`, streamed from the cell's vertex indices: `site`, `feature`
/// (when the sites came from GeoJSON features), `polygon` or `parts` (and `holes`), `area`,
/// `centroid`.
fn cell_json<W: Write + ?Sized>(
    w: &mut W,
    text: &json::Formatted,
    c: Cell<'_>,
    features: &Features,
) -> std::io::Result<()> {
    let ring = |w: &mut W, r: &[u32]| text.ring(w, r, false);
    let mut o = json::Object::begin(w)?;
    o.field("site", &c.site())?;
    if let Some(f) = features.of_point(c.site() as usize) {
        o.field("feature", &f)?;
    }
    let mut parts = c.part_indices();
    match (parts.next(), parts.next(), c.hole_indices().next()) {
        (Some(only), None, None) => o.field_with("polygon", |w| ring(w, only))?,
        _ => {
            o.field_with("parts", |w| json::seq(w, c.part_indices(), ring))?;
            if c.hole_indices().next().is_some() {
                o.field_with("holes", |w| json::seq(w, c.hole_indices(), ring))?;
            }
        }
    }
    o.field("area", &c.area())?;
    if let Some(g) = c.centroid() {
        o.field_with("centroid", |w| json::point(w, g))?;
    }
    o.close()
}
