//! `tessera stats`: the topology and quality of any triangle mesh (a 3D surface, a planar
//! mesh, a polygon triangulation, the json of `tessera triangulate` with its points), and for
//! planar meshes the exact validation as a triangulation of their points.

use crate::cli::{InputFormatArg, IoArgs};
use crate::config::{self, Source};
use crate::error::{CliError, Result};
use crate::io::{self, detect, InputFormat};
use crate::progress::Progress;
use clap::ValueEnum;
use serde_json::{json, Value};
use std::io::{Read, Write};
use std::path::PathBuf;
use tessera::quality::Stats;
use tessera::Triangulation;

/// The `--help` epilogue.
pub const AFTER_HELP: &str = "\
Examples:
  tessera stats bunny.ply                              json: topology and quality of any triangle mesh
  tessera stats mesh.off --format txt                  a readable table
  tessera stats tri.off --strict                       exit 1 unless it is an exact triangulation of its points
  tessera triangulate points.txt -o tri.json && tessera stats tri.json --points points.txt
  tessera triangulate points.txt --method greedy | tessera stats --points points.txt

Input: a triangle mesh (.off .obj .ply) in 2D or 3D, or the json output of `tessera
triangulate` (it holds indices only, so --points gives the point file it was computed from).

Output: counts (points, distinct points, triangles, edges), the Euler characteristic V - E + F,
components, boundary edges and loops (their lengths), non-manifold edges (more than 2 faces)
and vertices (faces forming more than one fan), whether the faces are consistently oriented
(every edge with 2 faces used once each way) or could be, the genus of a closed orientable
manifold, duplicate, degenerate (a repeated vertex) and flat (zero-area, exact) triangles,
unused vertices, and angle and aspect statistics (constructions). Meshes in the plane (2D, or
z = 0 everywhere) also get the exact checks: clockwise triangles, whether the mesh is a
triangulation of its points (triangles covering the convex hull exactly once, every point a
vertex: \"triangulation\", else the first \"violation\"), its hull and whether it is Delaunay.
--strict makes a failed check an error: for planar meshes the violation, for 3D ones a
boundary, non-manifold or inconsistently oriented edge or vertex.

Exit codes: 0 success, 1 bad input (or with --strict a failed check), 2 usage error.";

/// The `--format` values of `tessera stats`.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatsFormat {
    /// One line of json.
    Json,
    /// A readable table.
    Txt,
}

/// `tessera stats` arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The triangulation: .off .obj .ply mesh, or tessera triangulation json; `-` or nothing
    /// reads standard input.
    input: Option<PathBuf>,
    /// Output file (written atomically); without it, standard output.
    #[arg(short, long, value_name = "OUTPUT")]
    output: Option<PathBuf>,
    /// Output format (default json; txt for a table).
    #[arg(short, long, value_enum, default_value_t = StatsFormat::Json)]
    format: StatsFormat,
    /// Input format of a mesh, overriding the extension of INPUT.
    #[arg(long, value_enum, value_name = "FORMAT")]
    input_format: Option<InputFormatArg>,
    /// The point file a tessera json triangulation indexes into.
    #[arg(long, value_name = "FILE")]
    points: Option<PathBuf>,
    /// Fail (exit 1) with the first violation: a planar mesh that is not an exact
    /// triangulation of its points, a 3D mesh that is not a closed, manifold, consistently
    /// oriented surface.
    #[arg(long)]
    strict: bool,
    /// No notes on standard error (errors are still printed).
    #[arg(short, long)]
    quiet: bool,
}

/// A validated `tessera stats` configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    input: config::InputSpec,
    output: config::OutputSpec,
    format: StatsFormat,
    points: Option<config::InputSpec>,
    strict: bool,
    quiet: bool,
}

fn io_args(input: Option<PathBuf>, output: Option<PathBuf>, quiet: bool) -> IoArgs {
    IoArgs {
        input,
        output,
        format: Some(crate::cli::OutputFormat::Json),
        input_format: None,
        read: Default::default(),
        quiet,
    }
}

impl Config {
    /// Resolves the input, the point file and the output.
    ///
    /// # Errors
    /// A missing input or point file, a missing output folder.
    pub fn resolve(args: Args) -> Result<Config> {
        let mut a = io_args(args.input, args.output, args.quiet);
        a.input_format = args.input_format;
        let (input, output) = config::resolve_io(&a)?;
        let points = match args.points {
            Some(p) => Some(config::resolve_io(&io_args(Some(p), None, args.quiet))?.0),
            None => None,
        };
        if matches!((&input.source, &points), (Source::Stdin, Some(p)) if p.source == Source::Stdin)
        {
            return Err(CliError::usage(
                "the triangulation and --points cannot both be standard input",
                "give one of them as a file",
            ));
        }
        Ok(Config {
            input,
            output,
            format: args.format,
            points,
            strict: args.strict,
            quiet: args.quiet,
        })
    }
}

/// The statistics as the json object used by `triangulate` ("stats") and `stats`; NaN (no
/// triangles) becomes null.
pub fn stats_json(s: &Stats, flips: Option<usize>) -> Value {
    let num = |v: f64| if v.is_finite() { json!(v) } else { Value::Null };
    let mut v = json!({
        "points": s.points,
        "vertices": s.vertices,
        "duplicates": s.duplicates,
        "triangles": s.triangles,
        "edges": s.edges,
        "hull": s.hull,
        "min_angle_deg": num(s.min_angle_deg),
        "max_angle_deg": num(s.max_angle_deg),
        "mean_aspect": num(s.mean_aspect),
        "max_aspect": num(s.max_aspect),
    });
    if let Some(k) = flips {
        v["flips"] = json!(k);
    }
    v
}

fn read_all(spec: &config::InputSpec) -> Result<Vec<u8>> {
    let mut bytes = Vec::new();
    let res = match &spec.source {
        Source::Stdin => std::io::stdin().lock().read_to_end(&mut bytes),
        Source::File(p) => std::fs::File::open(p).and_then(|mut f| f.read_to_end(&mut bytes)),
    };
    res.map_err(|e| CliError::io(&spec.name, "cannot read the input", &e))?;
    Ok(bytes)
}

/// A tessera json triangulation, when `bytes` is one.
fn as_tessera_json(bytes: &[u8]) -> Option<Value> {
    let start = bytes.iter().position(|b| !b.is_ascii_whitespace())?;
    if bytes[start] != b'{' {
        return None;
    }
    let v: Value = serde_json::from_slice(bytes).ok()?;
    (v["type"] == "triangulation").then_some(v)
}

/// The index arrays of a tessera json triangulation.
fn index_array<const K: usize>(v: &Value, key: &str, name: &str) -> Result<Vec<[u32; K]>> {
    let bad = || {
        CliError::input(
            name,
            format!("\"{key}\" is not a list of {K}-index arrays"),
            "give the json written by tessera triangulate",
        )
    };
    let arr = v[key].as_array().ok_or_else(bad)?;
    arr.iter()
        .map(|item| {
            let a = item.as_array().filter(|a| a.len() == K).ok_or_else(bad)?;
            let mut out = [0u32; K];
            for (o, x) in out.iter_mut().zip(a) {
                *o = x
                    .as_u64()
                    .and_then(|x| u32::try_from(x).ok())
                    .ok_or_else(bad)?;
            }
            Ok(out)
        })
        .collect()
}

/// What was read: the points, the triangles, and for tessera json its hull and duplicates.
struct Input {
    name: String,
    points: io::Coords,
    triangles: Vec<[u32; 3]>,
    hull: Option<Vec<u32>>,
    duplicates: Option<Vec<[u32; 2]>>,
}

fn read_tessera_json(config: &Config, v: &Value) -> Result<Input> {
    let name = &config.input.name;
    let Some(spec) = &config.points else {
        return Err(CliError::usage(
            format!("{name} is a tessera json triangulation: it has indices but no coordinates"),
            "give the point file it was computed from with --points FILE",
        ));
    };
    let mut set = config::read_input(spec, true)?;
    let points = set.take_coords().into_2d();
    if let Some(n) = v["points"].as_u64() {
        if n != points.len() as u64 {
            return Err(CliError::input(
                name.clone(),
                format!(
                    "the triangulation is of {n} points, but {} has {}",
                    spec.name,
                    points.len()
                ),
                "give the point file it was computed from with --points",
            ));
        }
    }
    let triangles = index_array::<3>(v, "triangles", name)?;
    let hull: Vec<u32> = v["hull"]
        .as_array()
        .and_then(|a| {
            a.iter()
                .map(|x| x.as_u64().and_then(|x| u32::try_from(x).ok()))
                .collect::<Option<Vec<u32>>>()
        })
        .ok_or_else(|| {
            CliError::input(
                name.clone(),
                "\"hull\" is not a list of indices",
                "give the json written by tessera triangulate",
            )
        })?;
    let duplicates = if v.get("duplicates").is_some() {
        index_array::<2>(v, "duplicates", name)?
    } else {
        Vec::new()
    };
    Ok(Input {
        name: name.clone(),
        points: io::Coords::D2(points),
        triangles,
        hull: Some(hull),
        duplicates: Some(duplicates),
    })
}

fn read_mesh(config: &Config, bytes: &[u8]) -> Result<Input> {
    let spec = &config.input;
    let format = spec
        .format
        .unwrap_or_else(|| detect::input_from_content(bytes));
    if !matches!(
        format,
        InputFormat::Off | InputFormat::Obj | InputFormat::Ply
    ) {
        return Err(CliError::input(
            spec.name.clone(),
            "not a triangulation: a point file has no triangles",
            "give a mesh (.off .obj .ply) or the json of tessera triangulate (with --points)",
        ));
    }
    let mut set = io::read_points(bytes, format, &spec.name, &Progress::hidden())?;
    for n in &set.notes {
        super::note(config.quiet, n);
    }
    if let Some(p) = &config.points {
        super::note(
            config.quiet,
            &format!(
                "{} is a mesh with its own vertices: --points {} is not used (it is for the \
                 json of tessera triangulate)",
                spec.name, p.name
            ),
        );
    }
    let mut triangles = Vec::with_capacity(set.faces.len());
    for (k, f) in set.faces.iter().enumerate() {
        match f.as_slice() {
            &[a, b, c] => triangles.push([a, b, c]),
            other => {
                return Err(CliError::input(
                    spec.name.clone(),
                    format!(
                        "face {k} has {} corners; a triangulation has triangles only",
                        other.len()
                    ),
                    "triangulate the faces first",
                ))
            }
        }
    }
    let points = set.take_coords();
    Ok(Input {
        name: spec.name.clone(),
        points,
        triangles,
        hull: None,
        duplicates: None,
    })
}

/// Runs `tessera stats`.
///
/// # Errors
/// Unreadable input, a json triangulation without `--points`, indices past the points, a
/// face that is not a triangle; with `--strict` a failed check (its first violation); write
/// errors.
pub fn run(config: Config) -> Result<()> {
    let bytes = read_all(&config.input)?;
    let input = match as_tessera_json(&bytes) {
        Some(v) => read_tessera_json(&config, &v)?,
        None => read_mesh(&config, &bytes)?,
    };
    let n = input.points.len();
    if let Some(k) = input
        .triangles
        .iter()
        .position(|t| t.iter().any(|&i| i as usize >= n))
        .or_else(|| {
            input
                .hull
                .iter()
                .flatten()
                .any(|&i| i as usize >= n)
                .then_some(input.triangles.len())
        })
    {
        let what = if k < input.triangles.len() {
            format!("triangle {k} names a point past the {n} points")
        } else {
            format!("the hull names a point past the {n} points")
        };
        return Err(CliError::input(
            input.name.clone(),
            what,
            "give the point file the triangulation was computed from",
        ));
    }
    if input
        .duplicates
        .iter()
        .flatten()
        .any(|d| d.iter().any(|&i| i as usize >= n))
    {
        return Err(CliError::input(
            input.name.clone(),
            format!("\"duplicates\" names a point past the {n} points"),
            "give the point file the triangulation was computed from",
        ));
    }
    let surface = tessera::quality::surface(&input.triangles, n);
    // Planar: 2D, or z = 0 everywhere (exactly).
    let dups2 = |p: &[[f64; 2]]| tessera::input::duplicates(p).len();
    let (planar, quality, duplicates) = match &input.points {
        io::Coords::D2(p) => (
            Some(p.clone()),
            tessera::quality::mesh(p, &input.triangles),
            dups2(p),
        ),
        io::Coords::D3(p) if p.iter().all(|q| q[2] == 0.0) => {
            let flat: Vec<[f64; 2]> = p.iter().map(|q| [q[0], q[1]]).collect();
            let quality = tessera::quality::mesh(&flat, &input.triangles);
            let d = dups2(&flat);
            (Some(flat), quality, d)
        }
        io::Coords::D3(p) => (
            None,
            tessera::quality::mesh3(p, &input.triangles),
            tessera::input::duplicates(p).len(),
        ),
    };
    let num = |v: f64| if v.is_finite() { json!(v) } else { Value::Null };
    let mut v = json!({
        "type": "stats",
        "input": input.name,
        "dimension": input.points.dimension(),
        "points": n,
        "vertices": n - duplicates,
        "duplicates": duplicates,
        "triangles": surface.faces,
        "edges": surface.edges,
        "euler": surface.euler,
        "components": surface.components,
        "closed": surface.closed(),
        "manifold": surface.manifold(),
        "oriented": surface.oriented,
        "orientable": surface.orientable,
        "genus": surface.genus(),
        "boundary_edges": surface.boundary_edges,
        "boundary_loops": surface.boundary_loops,
        "non_manifold_edges": surface.non_manifold_edges,
        "non_manifold_vertices": surface.non_manifold_vertices,
        "inconsistent_edges": surface.inconsistent_edges,
        "duplicate_triangles": surface.duplicate_faces,
        "duplicated_triangle_sets": surface.duplicated_sets,
        "degenerate_triangles": surface.degenerate_faces,
        "flat_triangles": quality.flat,
        "unused_vertices": surface.unused_vertices,
        "min_angle_deg": num(quality.min_angle_deg),
        "max_angle_deg": num(quality.max_angle_deg),
        "mean_aspect": num(quality.mean_aspect),
        "max_aspect": num(quality.max_aspect),
        "planar": planar.is_some(),
    });
    let mut failure: Option<String> = None;
    if let Some(points) = &planar {
        v["clockwise_triangles"] = json!(quality.clockwise.unwrap_or(0));
        match planar_triangulation(points, &input) {
            Ok((tri, delaunay)) => {
                v["triangulation"] = json!(true);
                v["hull"] = json!(tri.hull().len());
                v["delaunay"] = json!(delaunay);
            }
            Err(violation) => {
                v["triangulation"] = json!(false);
                v["violation"] = json!(violation);
                v["hull"] = Value::Null;
                v["delaunay"] = Value::Null;
                failure = Some(format!("not a valid triangulation: {violation}"));
            }
        }
    } else {
        failure = surface_failure(&surface);
    }
    if let (true, Some(what)) = (config.strict, failure) {
        return Err(CliError::input(
            input.name.clone(),
            what,
            if planar.is_some() {
                "fix the file (triangles must be counter-clockwise and cover the convex hull), \
                 or drop --strict for the statistics"
            } else {
                "fix the mesh, or drop --strict for the statistics"
            },
        ));
    }
    let what = format!("the statistics of {}", input.name);
    match config.format {
        StatsFormat::Json => config.output.write(config.quiet, &what, |w| {
            serde_json::to_writer(&mut *w, &v)?;
            w.write_all(b"\n")
        }),
        StatsFormat::Txt => {
            let table = txt_table(&input.name, &v);
            config
                .output
                .write(config.quiet, &what, |w| w.write_all(table.as_bytes()))
        }
    }
}

/// The planar mesh as a triangulation of its points, validated exactly (a tessera json
/// states its hull and duplicates: those are checked as written), and whether it is Delaunay;
/// or the first violation.
fn planar_triangulation(
    points: &[[f64; 2]],
    input: &Input,
) -> std::result::Result<(Triangulation, bool), String> {
    let tri =
        Triangulation::from_triangles(points, input.triangles.clone()).map_err(|e| match e {
            tessera::Error::InvalidArgument { what } => what,
            other => other.to_string(),
        })?;
    let tri = match (&input.hull, &input.duplicates) {
        (None, None) => tri,
        (hull, dups) => Triangulation::from_parts(
            points.len(),
            tri.triangles().to_vec(),
            tri.halfedges().to_vec(),
            hull.clone().unwrap_or_else(|| tri.hull().to_vec()),
            dups.clone().unwrap_or_else(|| tri.duplicates().to_vec()),
        ),
    };
    tessera::validate::validate(points, &tri).map_err(|v| v.to_string())?;
    let delaunay = tessera::validate::validate_delaunay(points, &tri).is_ok();
    Ok((tri, delaunay))
}

/// Why a 3D mesh is not a closed, manifold, consistently oriented surface, naming the first
/// offending edge or vertex; `None` when it is one.
fn surface_failure(s: &tessera::quality::Surface) -> Option<String> {
    let count = |k: usize, what: &str| format!("{k} {what}{}", if k == 1 { "" } else { "s" });
    if s.degenerate_faces > 0 {
        return Some(format!(
            "not a closed surface: {} (a repeated vertex)",
            count(s.degenerate_faces, "degenerate triangle")
        ));
    }
    if let Some([a, b]) = s.first_non_manifold_edge {
        return Some(format!(
            "not a manifold: {} with more than 2 triangles (first: {a}-{b})",
            count(s.non_manifold_edges, "edge")
        ));
    }
    if let Some(x) = s.first_non_manifold_vertex {
        return Some(format!(
            "not a manifold: {} whose triangles form more than one fan (first: {x})",
            count(s.non_manifold_vertices, "vertex")
        ));
    }
    if let Some([a, b]) = s.first_boundary_edge {
        return Some(format!(
            "not a closed surface: {} in {} (first: {a}-{b})",
            count(s.boundary_edges, "boundary edge"),
            count(s.boundary_loops.len(), "loop")
        ));
    }
    if let Some([a, b]) = s.first_inconsistent_edge {
        return Some(format!(
            "not consistently oriented: {} used twice in the same direction (first: {a}-{b})",
            count(s.inconsistent_edges, "edge")
        ));
    }
    None
}

fn txt_table(name: &str, v: &Value) -> String {
    let rows = [
        ("dimension", "dimension"),
        ("points", "points"),
        ("distinct points", "vertices"),
        ("duplicates", "duplicates"),
        ("triangles", "triangles"),
        ("edges", "edges"),
        ("euler (V-E+F)", "euler"),
        ("components", "components"),
        ("closed", "closed"),
        ("manifold", "manifold"),
        ("oriented", "oriented"),
        ("orientable", "orientable"),
        ("genus", "genus"),
        ("boundary edges", "boundary_edges"),
        ("boundary loops", "boundary_loops"),
        ("non-manifold edges", "non_manifold_edges"),
        ("non-manifold vertices", "non_manifold_vertices"),
        ("inconsistent edges", "inconsistent_edges"),
        ("duplicate triangles", "duplicate_triangles"),
        ("degenerate triangles", "degenerate_triangles"),
        ("flat triangles", "flat_triangles"),
        ("unused vertices", "unused_vertices"),
        ("min angle (deg)", "min_angle_deg"),
        ("max angle (deg)", "max_angle_deg"),
        ("mean aspect", "mean_aspect"),
        ("max aspect", "max_aspect"),
        ("planar", "planar"),
        ("clockwise triangles", "clockwise_triangles"),
        ("triangulation", "triangulation"),
        ("violation", "violation"),
        ("hull vertices", "hull"),
        ("delaunay", "delaunay"),
    ];
    let mut out = format!("mesh {name}\n");
    for (label, key) in rows {
        let value = match v.get(key) {
            None => continue,
            Some(Value::Null) => "-".to_string(),
            Some(Value::Number(x)) if x.is_f64() => {
                let f = x.as_f64().unwrap_or(f64::NAN);
                if f.abs() < 1e6 {
                    format!("{f:.6}")
                } else {
                    format!("{f:.6e}")
                }
            }
            Some(Value::Bool(b)) => if *b { "yes" } else { "no" }.to_string(),
            Some(Value::String(t)) => t.clone(),
            Some(Value::Array(a)) if a.is_empty() => "none".to_string(),
            Some(Value::Array(a)) => a.iter().map(Value::to_string).collect::<Vec<_>>().join(" "),
            Some(other) => other.to_string(),
        };
        out += &format!("  {label:<22} {value}\n");
    }
    out
}
