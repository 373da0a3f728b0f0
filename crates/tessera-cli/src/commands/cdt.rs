//! `tessera cdt`: the constrained Delaunay triangulation of points and segments — GeoJSON lines
//! and polygon rings, or Triangle's `.poly` with its holes and regions.

use super::{count, note, report_duplicates, report_shadowed};
use crate::cli::{InputFormatArg, IoArgs, OutputFormat, ReadArgs};
use crate::config::{self, Dest, InputSpec};
use crate::error::{CliError, Result};
use crate::io::{geojson, json, mesh, triangle, Coords, PointSet};
use crate::progress;
use crate::render::svg;
use clap::ValueEnum;
use std::path::{Path, PathBuf};
use tessera::cdt::{Cdt, Warning};
use tessera::order::{cmp_yx, same2};
use tessera::triangulation::NONE;

/// The `--help` epilogue.
pub const AFTER_HELP: &str = "\
Examples:
  tessera cdt roads.geojson                  json: {\"type\": \"cdt\", \"points\": [[x, y], ...], \"triangles\": [[0, 5, 2], ...], \"constrained\": [[0, 5], ...], \"steiner\": [12]}
  tessera cdt A.poly -o A.ele                Triangle's formats: the triangles in A.ele, the vertices in A.node beside it
  tessera cdt A.poly -o A.svg                a picture: triangles, constrained edges bold, Steiner points marked
  tessera cdt lines.geojson -o mesh.geojson  triangles, constrained edges and Steiner points as GeoJSON
  tessera cdt points.txt -o mesh.off         points only: the Delaunay triangulation

Input: GeoJSON LineString/MultiLineString give a segment between each two consecutive
vertices, Polygon/MultiPolygon rings a segment along each edge (the closing one included),
Point/MultiPoint points only; Triangle's .poly gives points, segments, holes and regions; a
.node or any other point file gives points only. Segments are numbered from 0: the file's
segments (.poly) or line edges in order, then the ring edges. Segments that cross are split at
a Steiner point (the crossing rounded to the nearest floats; every decision stays exact), a
segment through a point is split there, overlapping segments share edges. Exact duplicate
points count once (the first), zero-length segments are dropped; notes say so.

Holes and regions (.poly, numbered from 0): the triangles of each face (the triangles reachable
from one another without crossing a segment) that holds a hole point are removed, as Triangle
removes them; each region's attribute goes to the triangles of its point's face. The
triangles between the segments and the convex hull are kept (as `triangle -c` keeps them): a
hole point there removes them. Seeds must be enclosed by segments, or a gap in a ring would let
them spread: a region whose face reaches the convex hull through an edge that is no segment, a
hole whose face lies on both sides of a segment (or reaches the hull both along a segment and
past its end), a region in the face of a hole or of a region with another attribute is an
error. Seeds outside the convex hull are ignored (a note says so). Maximum areas are not used
(no refinement).

Output: \"points\" is every vertex: the input points in order (\"input_points\" of them), then
the Steiner points, whose indices \"steiner\" lists. Triangles are indices (from 0) into
\"points\", counter-clockwise. \"constrained\" lists every edge on a segment once, [a, b] with
a < b, and \"constrained_segments\" the segments each one lies on (parallel to it);
\"duplicates\" pairs [dropped, kept] input points; with regions, \"regions\" gives each
triangle's attribute (null outside every region).
GeoJSON: a Polygon per triangle (\"triangle\", \"vertices\", and \"region\" inside one), a
LineString per constrained edge (\"edge\", \"vertices\", \"segments\"; from GeoJSON features
also the \"feature\" of its first segment and a copy of that feature's properties), a Point
per Steiner point (\"steiner\", \"segments\"), then all points as one MultiPoint.
OFF/OBJ/PLY: the vertices the triangles use (their \"points\" indices in a comment, an index
property in PLY), z = 0. Triangle: -o A.ele writes the triangles to A.ele (with the region
attributes when the input has regions, 0 outside every region) and every vertex to A.node
beside it (the -o path with the extension .node); -o A.node writes the vertices alone; both
numbered from 0, as `triangle -z` writes them. SVG: the triangles, the constrained edges bold,
the Steiner points marked.

Exit codes: 0 success, 1 bad input or a processing/writing error, 2 usage error.";

/// The output formats of `tessera cdt`: the shared ones and Triangle's.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum CdtFormat {
    /// One line of json: points, triangles, constrained edges, Steiner points (the default).
    Json,
    /// A GeoJSON FeatureCollection: triangles, constrained edges, Steiner points.
    Geojson,
    /// A picture.
    Svg,
    /// OFF mesh.
    Off,
    /// Wavefront OBJ mesh.
    Obj,
    /// Ascii PLY mesh.
    Ply,
    /// Triangle's .ele (the triangles), with the vertices in a .node beside it.
    Ele,
    /// Triangle's .node (the vertices, Steiner points included).
    Node,
}

impl CdtFormat {
    /// The format of an output file's extension.
    fn from_extension(path: &Path) -> Option<CdtFormat> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        Some(match ext.as_str() {
            "ele" => CdtFormat::Ele,
            "node" => CdtFormat::Node,
            _ => match config::output_from_extension(path)? {
                OutputFormat::Json => CdtFormat::Json,
                OutputFormat::Geojson => CdtFormat::Geojson,
                OutputFormat::Svg => CdtFormat::Svg,
                OutputFormat::Off => CdtFormat::Off,
                OutputFormat::Obj => CdtFormat::Obj,
                OutputFormat::Ply => CdtFormat::Ply,
            },
        })
    }

    /// The shared format, for the notes that say what the output lists (only json and
    /// geojson list anything; Triangle's formats answer as a mesh format does).
    fn listing(self) -> OutputFormat {
        match self {
            CdtFormat::Json => OutputFormat::Json,
            CdtFormat::Geojson => OutputFormat::Geojson,
            CdtFormat::Svg => OutputFormat::Svg,
            CdtFormat::Obj => OutputFormat::Obj,
            CdtFormat::Ply => OutputFormat::Ply,
            CdtFormat::Off | CdtFormat::Ele | CdtFormat::Node => OutputFormat::Off,
        }
    }
}

/// `tessera cdt` arguments: the shared input options, and an output that may be Triangle's.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Input file: GeoJSON (lines and polygon rings give segments), Triangle's .poly (segments,
    /// holes, regions) or .node, or any point file (.txt .csv .ply .off ..., gzip-compressed
    /// too); `-` or nothing reads standard input (give --input-format when the content does not
    /// tell).
    pub input: Option<PathBuf>,
    /// Output file, written atomically; its extension gives the format: .json .geojson .svg
    /// .off .obj .ply, or Triangle's .ele (FILE.node with the vertices is written beside it) or
    /// .node. Without it the result goes to standard output as json.
    #[arg(short, long, value_name = "OUTPUT")]
    pub output: Option<PathBuf>,
    /// Output format, overriding the extension of -o (needed for other formats on stdout;
    /// ele needs -o, for the .node beside it).
    #[arg(short, long, value_enum, value_name = "FORMAT")]
    pub format: Option<CdtFormat>,
    /// Input format, overriding the extension of INPUT.
    #[arg(long, value_enum, value_name = "FORMAT")]
    pub input_format: Option<InputFormatArg>,
    /// How to read the input: columns, grids, LAS filters.
    #[command(flatten)]
    pub read: ReadArgs,
    /// No progress bar and no notes on standard error (errors are still printed).
    #[arg(short, long)]
    pub quiet: bool,
}

/// The `--help` epilogue of `tessera mesh`.
pub const MESH_AFTER_HELP: &str = "\
Examples:
  tessera mesh A.poly -o A.ele                       a quality mesh: every angle at least 20.7 degrees
  tessera mesh lake.geojson --min-angle 30 -o m.svg  30 degrees (up to about 33 works), drawn
  tessera mesh A.poly --max-area 0.01 -o A.json      also no triangle larger than 0.01
  tessera mesh A.poly --max-steiner 10000 -o A.off   at most 10000 Steiner points

Input and output as for `tessera cdt` (the json has \"type\": \"mesh\", \"min_angle\" and
\"max_angle\" in degrees, and a \"histogram\" of all angles in 10-degree bins). The domain is
what the segments enclose: triangles reachable from the convex hull without crossing a segment
are not meshed (--keep-convex-hull meshes them, the hull becoming a boundary), nor the faces of
.poly hole points; .poly region seeds give their faces an attribute and a maximum area.
Ruppert's refinement: encroached boundary pieces are split first (on power-of-two circles
around input vertices, for small input angles), then the worst triangle gets its off-centre.
Triangles whose small angle the input forces (between two segments) are left and counted; a
note gives the angles achieved, the Steiner count and the histogram.

Exit codes: 0 success, 1 bad input or a processing/writing error, 2 usage error.";

/// `tessera mesh` arguments: those of `tessera cdt` and the quality wanted.
#[derive(clap::Args, Debug)]
pub struct MeshArgs {
    /// Input, output and reading options, as for `tessera cdt`.
    #[command(flatten)]
    pub base: Args,
    /// The smallest angle allowed, in degrees (termination is proven to 20.7, about 33 works).
    #[arg(long, value_name = "DEG", default_value_t = 20.7)]
    pub min_angle: f64,
    /// The largest triangle area allowed.
    #[arg(long, value_name = "A")]
    pub max_area: Option<f64>,
    /// The most Steiner points to add.
    #[arg(long, value_name = "N")]
    pub max_steiner: Option<usize>,
    /// Mesh the whole convex hull, not only what the segments enclose.
    #[arg(long)]
    pub keep_convex_hull: bool,
}

/// The refinement asked for by `tessera mesh`.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshOptions {
    /// Degrees.
    pub min_angle: f64,
    /// Area bound.
    pub max_area: Option<f64>,
    /// Steiner budget.
    pub max_steiner: Option<usize>,
    /// Mesh the convex hull.
    pub keep_convex_hull: bool,
}

impl Config {
    /// Resolves `tessera mesh`: as `tessera cdt`, with the quality checked.
    ///
    /// # Errors
    /// As [`Config::resolve`]; an angle outside (0, 35] or a non-positive area (usage).
    pub fn resolve_mesh(args: MeshArgs) -> Result<Config> {
        if !(args.min_angle > 0.0 && args.min_angle <= 35.0) {
            return Err(CliError::usage(
                format!("--min-angle {} is outside (0, 35]", args.min_angle),
                "give at most 33 or so (20.7 is the proven bound)",
            ));
        }
        if let Some(a) = args.max_area {
            if !(a.is_finite() && a > 0.0) {
                return Err(CliError::usage(
                    format!("--max-area {a} is not a positive number"),
                    "give the largest triangle area allowed, e.g. --max-area 0.5",
                ));
            }
        }
        let mut config = Config::resolve(args.base)?;
        config.mesh = Some(MeshOptions {
            min_angle: args.min_angle,
            max_area: args.max_area,
            max_steiner: args.max_steiner,
            keep_convex_hull: args.keep_convex_hull,
        });
        Ok(config)
    }
}

/// A validated `tessera cdt` configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// Where the points and segments come from.
    pub input: InputSpec,
    /// Where the result goes.
    pub dest: Dest,
    /// In which format.
    pub format: CdtFormat,
    /// With `-o A.ele`: the `.node` written beside it (`A.node`).
    pub node_beside: Option<PathBuf>,
    /// No notes, no progress.
    pub quiet: bool,
    /// The command line, for the picture caption.
    pub command_line: String,
    /// `tessera mesh`: the refinement.
    pub mesh: Option<MeshOptions>,
}

impl Config {
    /// Resolves input and output: the format from --format or the extension, the .node beside
    /// an .ele, folders present, no output over the input.
    ///
    /// # Errors
    /// Usage errors: an output format that cannot be determined, .ele on standard output, an
    /// output folder that does not exist, an output (or the .node beside it) that is the input.
    pub fn resolve(args: Args) -> Result<Config> {
        let io = IoArgs {
            input: args.input,
            output: None,
            format: None,
            input_format: args.input_format,
            read: args.read,
            quiet: args.quiet,
        };
        let (input, _) = config::resolve_io(&io)?;
        let output = args.output.filter(|p| p.as_os_str() != "-");
        let format = match (args.format, &output) {
            (Some(f), _) => f,
            (None, None) => CdtFormat::Json,
            (None, Some(p)) => CdtFormat::from_extension(p).ok_or_else(|| {
                CliError::usage(
                    format!("cannot tell the output format from \"{}\"", p.display()),
                    "use an extension .json .geojson .svg .off .obj .ply .ele .node or give --format",
                )
            })?,
        };
        let (dest, node_beside) = match output {
            None if format == CdtFormat::Ele => return Err(CliError::usage(
                "--format ele on standard output would leave the triangles without their vertices",
                "give -o FILE.ele (FILE.node is written beside it), or --format node or json",
            )),
            None => (Dest::Stdout, None),
            Some(p) => {
                config::check_output_path(&p, &input)?;
                let node = (format == CdtFormat::Ele).then(|| p.with_extension("node"));
                if let Some(n) = &node {
                    if *n == p {
                        return Err(CliError::usage(
                            format!(
                                "-o {} --format ele: the vertices go to the .node beside the \
                                 .ele, which would be this file",
                                p.display()
                            ),
                            "name the output FILE.ele",
                        ));
                    }
                    config::check_output_path(n, &input)?;
                }
                (Dest::File(p), node)
            }
        };
        Ok(Config {
            input,
            dest,
            format,
            node_beside,
            quiet: io.quiet,
            command_line: config::command_line(),
            mesh: None,
        })
    }
}

/// Runs `tessera cdt`.
///
/// # Errors
/// Input errors (with file and line), a ring of fewer than three distinct points, a hole or
/// region not enclosed by segments, library errors mapped to the input, write errors.
pub fn run(config: Config) -> Result<()> {
    let quiet = config.quiet;
    let mut set = config::read_input(&config.input, quiet)?;
    for n in &set.notes {
        note(quiet, n);
    }
    let coords = set.take_coords();
    if let Coords::D3(_) = coords {
        note(
            quiet,
            &format!(
                "{}: the points have x y z; the triangulation uses x y",
                set.name
            ),
        );
    }
    if !set.faces.is_empty() {
        note(
            quiet,
            &format!(
                "{}: the file's faces are not used: the triangulation takes its points (and \
                 segments, which this format has none of)",
                set.name
            ),
        );
    }
    let points = coords.into_2d();
    let input = segments(&set, &points)?;
    let cdt = progress::phase(
        quiet,
        &format!(
            "triangulating {} and {}",
            count(points.len(), "point", "points"),
            count(input.segments.len(), "segment", "segments")
        ),
        || tessera::cdt::triangulate(&points, &input.segments),
    )
    .map_err(|e| cdt_error(&set, e))?;
    report(&config, &set, &input, &cdt);
    let mut cdt = cdt;
    let (carved, quality) = match &config.mesh {
        None => (carve(&set, &cdt, quiet)?, None),
        Some(m) => {
            // GeoJSON polygon holes: a point inside each piece of each hole ring.
            let mut holes = set.holes.clone();
            for (r, ring) in set.rings.iter().enumerate() {
                if set.polygons.contains(&r) {
                    continue;
                }
                let seeds = hole_seeds(ring.iter().map(|&v| points[v as usize]).collect());
                if seeds.is_empty() {
                    note(
                        quiet,
                        &format!(
                            "{}: hole ring {r} encloses no area, so nothing is cut out for it",
                            set.name
                        ),
                    );
                }
                holes.extend(seeds);
            }
            let q = tessera::cdt::refine::Quality {
                min_angle: m.min_angle,
                max_area: m.max_area,
                max_steiner: m.max_steiner,
                holes,
                regions: set
                    .regions
                    .iter()
                    .map(|r| tessera::cdt::refine::RegionSeed {
                        point: r.point,
                        attribute: r.attribute,
                        max_area: r.max_area,
                    })
                    .collect(),
                keep_convex_hull: m.keep_convex_hull,
            };
            let rep = progress::phase(quiet, "refining", || cdt.refine(&q))
                .map_err(|e| cdt_error(&set, e))?;
            note(
                quiet,
                &format!(
                    "mesh: {} triangles, angles {:.2}° to {:.2}°, {} Steiner points{}{}",
                    rep.triangles,
                    rep.min_angle,
                    rep.max_angle,
                    rep.steiner,
                    match rep.below_bound {
                        0 => String::new(),
                        k => format!(
                            ", {k} below {}° (forced by small input angles or unsplittable)",
                            m.min_angle
                        ),
                    },
                    if rep.budget_exhausted {
                        ", Steiner budget used up"
                    } else {
                        ""
                    },
                ),
            );
            note(
                quiet,
                &format!("angle histogram (10° bins): {:?}", rep.histogram),
            );
            let regions = cdt.regions();
            let attrs = cdt.region_attributes().to_vec();
            let mut triangles = Vec::new();
            let mut per = Vec::new();
            for (t, &r) in cdt.triangles().iter().zip(&regions) {
                if r != tessera::cdt::refine::OUTSIDE {
                    triangles.push(*t);
                    per.push(attrs.get(r as usize).copied());
                }
            }
            let regions = (!set.regions.is_empty()).then_some(per);
            (Carved { triangles, regions }, Some(rep))
        }
    };
    let cdt = cdt;
    if let Some(n) = &config.node_beside {
        refuse_overwriting_the_vertices(&set, n)?;
    }
    write_output(&config, &set, &input, &cdt, &carved, quality.as_ref())
}

/// The segments handed to the library, and the GeoJSON feature each came from.
struct Input {
    /// The file's segments (a .poly's, GeoJSON line edges), then the polygon rings' edges.
    segments: Vec<[u32; 2]>,
    /// The feature of each segment (GeoJSON features only).
    feature: Vec<Option<u32>>,
}

/// The segments of the input: the file's own, then one along each edge of every polygon ring
/// (none between two exact copies of a point, as for lines).
///
/// # Errors
/// A ring of fewer than three distinct points.
fn segments(set: &PointSet, points: &[[f64; 2]]) -> Result<Input> {
    let mut segments = set.segments.clone();
    let mut feature: Vec<Option<u32>> = (0..segments.len())
        .map(|i| set.features.of_segment(i))
        .collect();
    let mut polygon = 0;
    for (r, ring) in set.rings.iter().enumerate() {
        while set.polygons.get(polygon + 1).is_some_and(|&s| s <= r) {
            polygon += 1;
        }
        let mut distinct: Vec<[f64; 2]> = ring.iter().map(|&i| points[i as usize]).collect();
        distinct.sort_unstable_by(|a, b| cmp_yx(*a, *b));
        distinct.dedup_by(|a, b| same2(*a, *b));
        if distinct.len() < 3 {
            let first = set.polygons.get(polygon).copied().unwrap_or(0);
            return Err(CliError::input(
                set.name.clone(),
                format!(
                    "polygon {polygon}: ring {} has {} distinct vertices; a ring needs 3",
                    r - first,
                    distinct.len()
                ),
                "drop the ring or give it 3 distinct vertices (a path of segments is a LineString)",
            ));
        }
        let f = set.features.of_polygon(polygon);
        for (k, &a) in ring.iter().enumerate() {
            let b = ring[(k + 1) % ring.len()];
            if !same2(points[a as usize], points[b as usize]) {
                segments.push([a, b]);
                feature.push(f);
            }
        }
    }
    Ok(Input { segments, feature })
}

/// A library error as a CLI error naming the file (and the point's line).
fn cdt_error(set: &PointSet, e: tessera::Error) -> CliError {
    match e {
        tessera::Error::InvalidSegment {
            segment,
            point,
            points,
        } => CliError::input(
            set.name.clone(),
            format!("segment {segment} names point {point}, but there are {points} points (numbered from 0)"),
            "name each segment's endpoints by points that exist",
        ),
        other => set.lib_error(other),
    }
}

/// One note each: duplicates merged, segments dropped, unresolved crossings, Steiner points
/// made, crossings rounded onto points, no segments, no triangles.
fn report(config: &Config, set: &PointSet, input: &Input, cdt: &Cdt) {
    let quiet = config.quiet;
    let format = config.format.listing();
    report_duplicates(quiet, format, set, cdt.duplicates());
    let zero: Vec<&Warning> = cdt
        .warnings()
        .iter()
        .filter(|w| matches!(w, Warning::ZeroLengthSegment { .. }))
        .collect();
    let other: Vec<&Warning> = cdt
        .warnings()
        .iter()
        .filter(|w| !matches!(w, Warning::ZeroLengthSegment { .. }))
        .collect();
    for list in [zero, other] {
        let Some(first) = list.first() else { continue };
        let more = match list.len() - 1 {
            0 => String::new(),
            k => format!(" (and {k} more like it)"),
        };
        note(quiet, &format!("{}: {first}{more}", set.name));
    }
    if let Some(s) = cdt.steiner().first() {
        let p = cdt.points()[s.vertex as usize];
        let on = s
            .segments
            .iter()
            .map(u32::to_string)
            .collect::<Vec<_>>()
            .join(" and ");
        let listed = match config.format {
            CdtFormat::Json | CdtFormat::Geojson => "; listed as \"steiner\" in the output",
            CdtFormat::Svg => "; marked in the picture",
            _ => "",
        };
        note(
            quiet,
            &format!(
                "{}: segments cross: {} made where they are split (first: point {} at ({}, {}), \
                 on segments {on}){listed}",
                set.name,
                count(cdt.steiner().len(), "Steiner point", "Steiner points"),
                s.vertex,
                p[0],
                p[1]
            ),
        );
    }
    if let Some(&v) = cdt.snapped().first() {
        note(
            quiet,
            &format!(
                "{}: {} of segments fell on an existing point when rounded (first: {}); the \
                 segments bend through it",
                set.name,
                count(cdt.snapped().len(), "crossing", "crossings"),
                set.describe(v as usize)
            ),
        );
    }
    if input.segments.is_empty() {
        note(
            quiet,
            &format!(
                "{}: no segments (no lines, rings or .poly segments): this is the Delaunay \
                 triangulation of the points",
                set.name
            ),
        );
    }
    if cdt.triangles().is_empty() {
        note(
            quiet,
            &format!(
                "{}: all distinct points are on one line: no triangles (the constrained edges \
                 run along it)",
                set.name
            ),
        );
    }
}

/// Which triangles stay once Triangle's holes are removed, and each one's region attribute.
struct Carved {
    /// The kept triangles, in the library's order.
    triangles: Vec<[u32; 3]>,
    /// With regions: the attribute of each kept triangle (`None` outside every region).
    regions: Option<Vec<Option<f64>>>,
}

/// One point inside each piece of the region a hole ring encloses (by the even-odd rule, so
/// that a ring crossing or touching itself, a bow tie, has a point in each lobe): the
/// centroid of the first inside triangle of each face of the ring's CDT. Empty for a ring
/// that encloses no area.
fn hole_seeds(ring: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    let even_odd = tessera::polygon::Options {
        fill: tessera::polygon::Fill::EvenOdd,
        ..Default::default()
    };
    let Ok(out) = tessera::polygon::triangulate_with(&[ring], &even_odd) else {
        return Vec::new();
    };
    let Some(cdt) = out.cdt.as_ref() else {
        return Vec::new();
    };
    // Faces are bounded by the ring's edges: each is inside or outside as a whole.
    let kept: std::collections::HashSet<[u32; 3]> = out.triangles.iter().copied().collect();
    let mut seeded = std::collections::HashSet::new();
    cdt.triangles()
        .iter()
        .zip(cdt.faces())
        .filter(|(t, face)| kept.contains(*t) && seeded.insert(*face))
        .map(|(t, _)| {
            let [a, b, c] = t.map(|v| out.points[v as usize]);
            [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0]
        })
        .collect()
}

/// Removes the faces of the hole points and gives the faces of the region points their
/// attributes, as Triangle does. A seed outside the triangulation is ignored with a note.
///
/// # Errors
/// A seed that is not enclosed by segments (a ring with a gap): a region's face reaches the
/// convex hull through an edge that is no segment; a hole's face lies on both sides of a
/// segment, or reaches the hull both along a segment and through an edge that is none; a
/// region shares its face with a hole or with a region of another attribute.
fn carve(set: &PointSet, cdt: &Cdt, quiet: bool) -> Result<Carved> {
    let all = cdt.triangles();
    if set.holes.is_empty() && set.regions.is_empty() {
        return Ok(Carved {
            triangles: all.to_vec(),
            regions: None,
        });
    }
    let faces = cdt.faces();
    let face_count = faces.iter().max().map_or(0, |&f| f as usize + 1);
    let face_of = |e: usize| faces[e / 3] as usize;
    // A face is open when a hull edge of it is no segment: it reaches the outside. A segment
    // with one face on both sides runs into that face, and an open face with a segment on the
    // hull has segments along the hull that do not close: the marks of a ring with a gap.
    let mut open = vec![false; face_count];
    let mut on_hull: Vec<Option<u32>> = vec![None; face_count];
    let mut inner: Vec<Option<u32>> = vec![None; face_count];
    for (e, &twin) in cdt.halfedges().iter().enumerate() {
        let f = face_of(e);
        if !cdt.is_constrained(e as u32) {
            open[f] |= twin == NONE;
            continue;
        }
        let slot = if twin == NONE {
            &mut on_hull[f]
        } else if face_of(twin as usize) == f {
            &mut inner[f]
        } else {
            continue;
        };
        // The smallest segment, to name one that does not depend on the triangles' order.
        if let Some(&seg) = cdt.edge_segments(e as u32).iter().min() {
            *slot = Some(slot.map_or(seg, |s| s.min(seg)));
        }
    }
    let at = |p: [f64; 2]| format!("({}, {})", p[0], p[1]);
    let not_enclosed = |what: &str, i: usize, p: [f64; 2], why: String| {
        CliError::input(
            set.name.clone(),
            format!("{what} {i} at {} is not enclosed by segments: {why}", at(p)),
            format!("close the segments around {what} {i}, or remove it"),
        )
    };
    let seed_face = |what: &str, i: usize, p: [f64; 2]| -> Option<usize> {
        let Some(t) = cdt.triangle_at(p) else {
            note(
                quiet,
                &format!(
                    "{}: {what} {i} at {} is outside the triangulation: ignored",
                    set.name,
                    at(p)
                ),
            );
            return None;
        };
        Some(faces[t as usize] as usize)
    };
    /// What claimed a face first.
    #[derive(Clone, Copy)]
    enum Seed {
        Hole(usize),
        Region(usize, f64),
    }
    let mut seed: Vec<Option<Seed>> = vec![None; face_count];
    for (i, &p) in set.holes.iter().enumerate() {
        let Some(f) = seed_face("hole", i, p) else {
            continue;
        };
        if let Some(s) = inner[f] {
            let why =
                format!("its face lies on both sides of segment {s}: the ring around it has a gap");
            return Err(not_enclosed("hole", i, p, why));
        }
        if let (true, Some(s)) = (open[f], on_hull[f]) {
            let why = format!(
                "its face reaches the convex hull both along segment {s} and through an edge \
                 that is no segment: the segments along the hull have a gap"
            );
            return Err(not_enclosed("hole", i, p, why));
        }
        seed[f].get_or_insert(Seed::Hole(i));
    }
    for (i, r) in set.regions.iter().enumerate() {
        let Some(f) = seed_face("region", i, r.point) else {
            continue;
        };
        if open[f] {
            let why = "its face reaches the convex hull through an edge that is no segment";
            return Err(not_enclosed("region", i, r.point, why.into()));
        }
        let other = match seed[f] {
            None => {
                seed[f] = Some(Seed::Region(i, r.attribute));
                continue;
            }
            Some(Seed::Region(_, a)) if a.total_cmp(&r.attribute).is_eq() => continue,
            Some(Seed::Region(j, _)) => format!("region {j} at {}", at(set.regions[j].point)),
            Some(Seed::Hole(j)) => format!("hole {j} at {}", at(set.holes[j])),
        };
        return Err(CliError::input(
            set.name.clone(),
            format!(
                "region {i} at {} and {other} are in one face: the segments between them have a gap",
                at(r.point)
            ),
            "close the segments between them, or remove one",
        ));
    }
    if set.regions.iter().any(|r| r.max_area.is_some()) {
        note(
            quiet,
            &format!(
                "{}: the regions' maximum areas are not used: tessera cdt adds no points to \
                 meet them",
                set.name
            ),
        );
    }
    let kept: Vec<usize> = (0..all.len())
        .filter(|&t| !matches!(seed[faces[t] as usize], Some(Seed::Hole(_))))
        .collect();
    let attribute = |t: usize| match seed[faces[t] as usize] {
        Some(Seed::Region(_, a)) => Some(a),
        _ => None,
    };
    Ok(Carved {
        triangles: kept.iter().map(|&t| all[t]).collect(),
        regions: (!set.regions.is_empty()).then(|| kept.iter().map(|&t| attribute(t)).collect()),
    })
}

/// Refuses a `.node` beside the `.ele` that is the file the input's vertices came from (a
/// `.poly` listing 0 vertices reads them from the `.node` beside it).
fn refuse_overwriting_the_vertices(set: &PointSet, node: &Path) -> Result<()> {
    let Some(source) = &set.points_name else {
        return Ok(());
    };
    if let (Ok(a), Ok(b)) = (Path::new(source).canonicalize(), node.canonicalize()) {
        if a == b {
            return Err(CliError::usage(
                format!(
                    "the .node beside the output, \"{}\", is the file {} takes its vertices from",
                    node.display(),
                    set.name
                ),
                "write the result under another name (-o OTHER.ele)",
            ));
        }
    }
    Ok(())
}

/// The keys each GeoJSON constrained edge has: input properties of these names are left out.
const EDGE_KEYS: &[&str] = &["edge", "vertices", "segments", "feature"];

fn write_output(
    config: &Config,
    set: &PointSet,
    input: &Input,
    cdt: &Cdt,
    carved: &Carved,
    quality: Option<&tessera::cdt::refine::Report>,
) -> Result<()> {
    let quiet = config.quiet;
    let points = cdt.points();
    let input_points = points.len().saturating_sub(cdt.steiner().len());
    let triangles = &carved.triangles;
    let constraints = cdt.constraints();
    let steiner: Vec<u32> = cdt.steiner().iter().map(|s| s.vertex).collect();
    let added = match steiner.len() {
        0 => String::new(),
        k => format!(" and {}", count(k, "Steiner point", "Steiner points")),
    };
    let what = format!(
        "{} and {} of {}{added}",
        count(triangles.len(), "triangle", "triangles"),
        count(constraints.len(), "constrained edge", "constrained edges"),
        count(input_points, "point", "points"),
    );
    let dest = &config.dest;
    match config.format {
        CdtFormat::Json => dest.write(quiet, &what, |w| {
            let mut o = json::Object::begin(w)?;
            o.field("type", if quality.is_some() { "mesh" } else { "cdt" })?;
            o.field_with("points", |w| json::points(w, points.iter().copied(), false))?;
            o.field("input_points", &input_points)?;
            o.field_with("triangles", |w| json::index_rows(w, triangles))?;
            o.field_with("constrained", |w| {
                json::seq(w, &constraints, |w, (e, _)| json::indices(w, e))
            })?;
            o.field_with("constrained_segments", |w| {
                json::seq(w, &constraints, |w, (_, s)| json::indices(w, s))
            })?;
            o.field_with("steiner", |w| json::indices(w, &steiner))?;
            o.field_with("duplicates", |w| json::index_rows(w, cdt.duplicates()))?;
            if let Some(regions) = &carved.regions {
                o.field("regions", regions)?;
            }
            if let Some(q) = quality {
                o.field("min_angle", &q.min_angle)?;
                o.field("max_angle", &q.max_angle)?;
                o.field("below_bound", &q.below_bound)?;
                o.field("histogram", &q.histogram.to_vec())?;
            }
            o.end()
        }),
        CdtFormat::Geojson => {
            let mut copied = geojson::Copied::new(&set.features, EDGE_KEYS);
            report_shadowed(quiet, OutputFormat::Geojson, &set.name, &copied.shadowed());
            dest.write(quiet, &what, |w| {
                let text = json::Formatted::new(points);
                let mut fc = geojson::Collection::begin(w)?;
                for (k, t) in triangles.iter().enumerate() {
                    let region = carved.regions.as_ref().and_then(|r| r[k]);
                    fc.feature(
                        |p| {
                            p.field("triangle", &k)?;
                            p.field_with("vertices", |w| json::indices(w, t))?;
                            match region {
                                Some(a) => p.field("region", &a),
                                None => Ok(()),
                            }
                        },
                        Some("Polygon"),
                        |w| json::seq(w, [t], |w, t| text.ring(w, t, true)),
                    )?;
                }
                for (k, (e, segs)) in constraints.iter().enumerate() {
                    let feature = segs
                        .first()
                        .and_then(|&s| input.feature.get(s as usize).copied().flatten());
                    fc.feature(
                        |p| {
                            p.field("edge", &k)?;
                            p.field_with("vertices", |w| json::indices(w, e))?;
                            p.field_with("segments", |w| json::indices(w, segs))?;
                            if let Some(f) = feature {
                                p.field("feature", &f)?;
                            }
                            p.raw_fields(copied.text(feature))
                        },
                        Some("LineString"),
                        |w| text.ring(w, e, false),
                    )?;
                }
                for s in cdt.steiner() {
                    fc.feature(
                        |p| {
                            p.field("steiner", &s.vertex)?;
                            p.field_with("segments", |w| json::indices(w, &s.segments))
                        },
                        Some("Point"),
                        |w| json::point(w, points[s.vertex as usize]),
                    )?;
                }
                fc.multipoint(
                    |p| {
                        p.field("type", "cdt")?;
                        p.field("input_points", &input_points)?;
                        p.field_with("steiner", |w| json::indices(w, &steiner))?;
                        p.field_with("duplicates", |w| json::index_rows(w, cdt.duplicates()))?;
                        p.field("count", &points.len())
                    },
                    points,
                )?;
                fc.end()
            })
        }
        CdtFormat::Svg => {
            let constrained: Vec<[u32; 2]> = constraints.iter().map(|(e, _)| *e).collect();
            // A quality mesh is judged by its angles: each triangle on the angle ramp.
            let min_angles = quality.map(|_| svg::min_angles(points, triangles));
            let scene = svg::CdtScene {
                points,
                triangles,
                constrained: &constrained,
                steiner: &steiner,
                min_angles: min_angles.as_deref(),
                caption: vec![config.command_line.clone()],
            };
            dest.write(quiet, &what, |w| svg::write_cdt(w, &scene))
        }
        CdtFormat::Off | CdtFormat::Obj | CdtFormat::Ply => {
            // Only the vertices the triangles use, renumbered; their "points" indices go along.
            let (vertices, ids, faces) = mesh::used_vertices(points, triangles);
            let m = mesh::Mesh {
                vertices: &vertices,
                ids: &ids,
                faces: &faces,
                comment: "tessera constrained Delaunay triangulation: triangles counter-clockwise seen from +z, z = 0; indices into the json \"points\" (input points, then Steiner points)",
            };
            let format = match config.format {
                CdtFormat::Obj => mesh::MeshFormat::Obj,
                CdtFormat::Ply => mesh::MeshFormat::Ply,
                _ => mesh::MeshFormat::Off,
            };
            dest.write(quiet, &what, |w| mesh::write(w, format, &m))
        }
        CdtFormat::Node => {
            let what = vertices_what(points.len(), steiner.len());
            dest.write(quiet, &what, |w| triangle::write_node(w, points, None))
        }
        CdtFormat::Ele => {
            if let Some(node) = &config.node_beside {
                let what = vertices_what(points.len(), steiner.len());
                Dest::File(node.clone())
                    .write(quiet, &what, |w| triangle::write_node(w, points, None))?;
            }
            let attributes: Option<Vec<f64>> = carved
                .regions
                .as_ref()
                .map(|r| r.iter().map(|a| a.unwrap_or(0.0)).collect());
            let mut what = count(triangles.len(), "triangle", "triangles");
            if attributes.is_some() {
                what.push_str(" with their region attributes");
            }
            dest.write(quiet, &what, |w| {
                triangle::write_ele(w, triangles, attributes.as_deref())
            })
        }
    }
}

/// `9 vertices (1 Steiner point)`: what a `.node` holds.
fn vertices_what(n: usize, steiner: usize) -> String {
    let mut what = count(n, "vertex", "vertices");
    if steiner > 0 {
        what.push_str(&format!(
            " ({})",
            count(steiner, "Steiner point", "Steiner points")
        ));
    }
    what
}
