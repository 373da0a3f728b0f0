//! `tessera polygon`: triangulate the polygons (with holes) of a GeoJSON file.

use super::{count, note, report_shadowed};
use crate::cli::{IoArgs, OutputFormat};
use crate::config::{self, InputSpec, OutputSpec};
use crate::error::{CliError, Result};
use crate::io::{geojson, json, mesh, PointSet};
use crate::progress;
use crate::render::svg;
use std::io::Write;

/// The `--help` epilogue.
pub const AFTER_HELP: &str = "\
Examples:
  tessera polygon lake.geojson                 json: {\"type\": \"polygon\", \"triangles\": [[0, 5, 2], ...], ...}
  tessera polygon lake.geojson -o lake.svg     a picture of the triangles
  tessera polygon shape.json -o shape.geojson  the triangles as GeoJSON polygons

Input: GeoJSON Polygon or MultiPolygon features (the first ring of each polygon is its outer
boundary, the others its holes; either orientation), or a bare JSON array of rings (earcut's
fixture format). Rings may touch at vertices; crossing or overlapping edges are an error that
names them. Repeated vertices and zero-width spikes are skipped.

Output: triangles are indices (from 0) into the file's positions in reading order,
counter-clockwise; a polygon with n vertices and k holes gets n + 2k - 2 of them. When the
polygons come from GeoJSON features, json gives \"feature\": the index (from 0, in file order)
of each triangle's feature, parallel to \"triangles\" (null for a polygon outside a Feature);
geojson gives each triangle its \"triangle\" index, \"vertices\", \"polygon\" and \"feature\"
indices and a copy of its feature's properties (an input property named like one of these
four is left out, with a note).

Exit codes: 0 success, 1 bad input or a processing/writing error, 2 usage error.";

/// `tessera polygon` arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    io: IoArgs,
}

/// A validated `tessera polygon` configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// Where the polygons come from.
    pub input: InputSpec,
    /// Where the triangles go.
    pub output: OutputSpec,
    /// No notes.
    pub quiet: bool,
    /// The command line, for the picture caption.
    pub command_line: String,
}

impl Config {
    /// Resolves input and output.
    ///
    /// # Errors
    /// Usage errors of the shared input/output options.
    pub fn resolve(args: Args) -> Result<Config> {
        let (input, output) = config::resolve_io(&args.io)?;
        Ok(Config {
            input,
            output,
            quiet: args.io.quiet,
            command_line: config::command_line(),
        })
    }
}

/// What to do about a polygon the library refuses, fitted to the defect.
pub fn defect_hint(e: &tessera::Error) -> &'static str {
    use tessera::PolygonDefect as D;
    match e {
        tessera::Error::InvalidPolygon(d) => match d {
            D::Crossing { .. } => {
                "fix the polygon where the edges cross, or (once the constrained triangulation \
                 lands) use --fill even-odd|nonzero"
            }
            D::Touching { .. } => {
                "move that vertex off the edge, or split the edge there: rings may share \
                 vertices, but a vertex must not sit inside an edge"
            }
            D::Overlap { .. } => {
                "remove one of the two runs along that piece: rings may meet at vertices, not \
                 along edges"
            }
            D::CrossingAtVertex { .. } => {
                "the passes through that point must only touch: split the ring there into \
                 two rings, or reorder its vertices"
            }
            D::Collinear { .. } => "drop the polygon: it covers nothing",
            D::HoleOutside { .. } => {
                "drop the hole, or make it a polygon of its own (another MultiPolygon part)"
            }
            D::HoleInHole { .. } => {
                "drop the inner hole, or make it a polygon of its own (an island in the hole)"
            }
            _ => "fix the polygon",
        },
        tessera::Error::TooFewPoints { .. } => "drop the polygon: it needs 3 distinct vertices",
        tessera::Error::NonFinite { .. } => "fix or remove that point",
        _ => "fix the polygon (a ring must not cross itself or another ring)",
    }
}

/// The one-line error for a polygon (`what`, such as "polygon 3") the library refuses; `ids`
/// maps the library's flattened vertex numbers to the file's points, to name a bad point's
/// line.
pub fn polygon_error(set: &PointSet, what: &str, ids: &[u32], e: tessera::Error) -> CliError {
    let hint = defect_hint(&e);
    match e {
        tessera::Error::NonFinite { index } => {
            let id = ids.get(index).map_or(index, |&i| i as usize);
            CliError::input(
                set.place_of(id),
                format!(
                    "{what}: {} has a NaN or infinite coordinate",
                    set.describe(id)
                ),
                hint,
            )
        }
        tessera::Error::TooFewPoints { found, .. } => CliError::input(
            set.name.clone(),
            format!("{what}: the outer ring has {found} distinct vertices"),
            hint,
        ),
        other => CliError::input(set.name.clone(), format!("{what}: {other}"), hint),
    }
}

/// Runs `tessera polygon`.
///
/// # Errors
/// No polygon in the input, a polygon that is not simple (the library's message), write errors.
pub fn run(config: Config) -> Result<()> {
    let mut set = config::read_input(&config.input, config.quiet)?;
    for n in &set.notes {
        note(config.quiet, n);
    }
    if set.rings.is_empty() {
        return Err(CliError::input(
            set.name.clone(),
            "no polygon in the input (it has no Polygon or MultiPolygon rings)",
            "give a GeoJSON file with Polygon features, or an array of rings",
        ));
    }
    let points = set.take_coords().into_2d();
    let mut starts = set.polygons.clone();
    starts.push(set.rings.len());
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    // Triangles of polygon p: `triangles[first[p]..first[p + 1]]`.
    let mut first = vec![0usize];
    progress::phase(
        config.quiet,
        &format!(
            "triangulating {}",
            count(set.polygons.len(), "polygon", "polygons")
        ),
        || -> Result<()> {
            for (p, w) in starts.windows(2).enumerate() {
                let rings = &set.rings[w[0]..w[1]];
                let coords: Vec<Vec<[f64; 2]>> = rings
                    .iter()
                    .map(|r| r.iter().map(|&i| points[i as usize]).collect())
                    .collect();
                // The library numbers the rings' vertices in order: map them back to the file's.
                let ids: Vec<u32> = rings.iter().flatten().copied().collect();
                let tris = tessera::polygon::triangulate(&coords)
                    .map_err(|e| polygon_error(&set, &format!("polygon {p}"), &ids, e))?;
                triangles.extend(tris.iter().map(|t| t.map(|i| ids[i as usize])));
                first.push(triangles.len());
            }
            Ok(())
        },
    )?;
    let features = &set.features;
    // The polygon of each triangle, in triangle order, as runs: (polygon, its triangles).
    let runs = || first.windows(2).enumerate().map(|(p, w)| (p, w[0]..w[1]));
    let mut copied = geojson::Copied::new(features, TRIANGLE_KEYS);
    report_shadowed(
        config.quiet,
        config.output.format,
        &set.name,
        &copied.shadowed(),
    );
    let out = &config.output;
    let what = format!(
        "{} of {}",
        count(triangles.len(), "triangle", "triangles"),
        count(set.polygons.len(), "polygon", "polygons")
    );
    match out.format {
        OutputFormat::Json => out.write(config.quiet, &what, |w| {
            let mut o = json::Object::begin(w)?;
            o.field("type", "polygon")?;
            o.field("points", &points.len())?;
            o.field("polygons", &set.polygons.len())?;
            o.field("rings", &set.rings.len())?;
            o.field_with("triangles", |w| json::index_rows(w, &triangles))?;
            if !features.is_empty() {
                // The feature of each triangle (null for a polygon outside any Feature).
                let each = runs().flat_map(|(p, t)| t.map(move |_| features.of_polygon(p)));
                o.field_with("feature", |w| {
                    json::seq(w, each, |w, f| match f {
                        Some(f) => json::uint(w, u64::from(f)),
                        None => w.write_all(b"null"),
                    })
                })?;
            }
            o.end()
        }),
        OutputFormat::Geojson => out.write(config.quiet, &what, |w| {
            let mut fc = geojson::Collection::begin(w)?;
            for (p, range) in runs() {
                let feature = features.of_polygon(p);
                for k in range {
                    let t = &triangles[k];
                    fc.feature(
                        |o| {
                            o.field("triangle", &k)?;
                            o.field_with("vertices", |w| json::indices(w, t))?;
                            o.field("polygon", &p)?;
                            if let Some(f) = feature {
                                o.field("feature", &f)?;
                            }
                            o.raw_fields(copied.text(feature))
                        },
                        Some("Polygon"),
                        |w| {
                            json::seq(w, [t], |w, t| {
                                json::points(w, t.map(|i| points[i as usize]), true)
                            })
                        },
                    )?;
                }
            }
            fc.end()
        }),
        OutputFormat::Svg => {
            let scene = svg::PolygonScene {
                points: &points,
                triangles: &triangles,
                rings: &set.rings,
                polygons: set.polygons.len(),
                caption: vec![config.command_line.clone()],
            };
            out.write(config.quiet, &what, |w| svg::write_polygon(w, &scene))
        }
        OutputFormat::Off | OutputFormat::Obj | OutputFormat::Ply => {
            // Only the vertices the triangles use, renumbered; their file indices go along.
            let mut id_of = vec![u32::MAX; points.len()];
            let mut ids = Vec::new();
            let faces: Vec<[u32; 3]> = triangles
                .iter()
                .map(|t| {
                    t.map(|i| {
                        if id_of[i as usize] == u32::MAX {
                            id_of[i as usize] = ids.len() as u32;
                            ids.push(i);
                        }
                        id_of[i as usize]
                    })
                })
                .collect();
            let vertices: Vec<[f64; 3]> = ids
                .iter()
                .map(|&i| [points[i as usize][0], points[i as usize][1], 0.0])
                .collect();
            let m = mesh::Mesh {
                vertices: &vertices,
                ids: &ids,
                faces: &faces,
                comment:
                    "tessera polygon triangulation: triangles counter-clockwise seen from +z, z = 0",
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

/// The keys each GeoJSON triangle has: input properties of these names are left out.
const TRIANGLE_KEYS: &[&str] = &["triangle", "vertices", "polygon", "feature"];
