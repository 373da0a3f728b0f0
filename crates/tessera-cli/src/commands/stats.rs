//! `tessera stats`: quality statistics of a triangulation file (a triangle mesh, or the json
//! of `tessera triangulate` with its points), after an exact validation.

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
  tessera stats mesh.off                               json statistics of a triangle mesh
  tessera stats mesh.ply --format txt                  a readable table
  tessera triangulate points.txt -o tri.json && tessera stats tri.json --points points.txt
  tessera triangulate points.txt --method greedy | tessera stats --points points.txt

Input: a mesh (.off .obj .ply) whose faces are triangles over its own vertices (x y; z is
ignored), or the json output of `tessera triangulate` (it holds indices only, so --points
gives the point file it was computed from). The triangulation is first checked exactly:
counter-clockwise triangles, consistent edges, every vertex used, the boundary the convex hull;
the first violation is reported as an error. \"delaunay\" says whether it is a Delaunay
triangulation (checked exactly).

Exit codes: 0 success, 1 bad input or an invalid triangulation, 2 usage error.";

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
    points: Vec<[f64; 2]>,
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
        points,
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
    if matches!(&set.coords, io::Coords::D3(p) if p.iter().any(|q| q[2] != 0.0)) {
        super::note(
            config.quiet,
            &format!("{}: the statistics use x y of the vertices", spec.name),
        );
    }
    let points = set.take_coords().into_2d();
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
/// Unreadable input, a json triangulation without `--points`, an invalid triangulation (its
/// first violation), write errors.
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
    let invalid = |what: String| {
        CliError::input(
            input.name.clone(),
            format!("not a valid triangulation: {what}"),
            "fix the file (triangles must be counter-clockwise and cover the convex hull)",
        )
    };
    let tri =
        Triangulation::from_triangles(&input.points, input.triangles).map_err(|e| match e {
            tessera::Error::InvalidArgument { what } => invalid(what),
            other => invalid(other.to_string()),
        })?;
    // A tessera json states its hull and duplicates: the validation checks those, as written.
    let tri = match (input.hull, input.duplicates) {
        (None, None) => tri,
        (hull, dups) => Triangulation::from_parts(
            n,
            tri.triangles().to_vec(),
            tri.halfedges().to_vec(),
            hull.unwrap_or_else(|| tri.hull().to_vec()),
            dups.unwrap_or_else(|| tri.duplicates().to_vec()),
        ),
    };
    tessera::validate::validate(&input.points, &tri).map_err(|v| invalid(v.to_string()))?;
    let delaunay = tessera::validate::validate_delaunay(&input.points, &tri).is_ok();
    let stats = tessera::quality::stats(&input.points, &tri);
    let mut v = stats_json(&stats, None);
    v["delaunay"] = json!(delaunay);
    let what = format!("the statistics of {}", input.name);
    match config.format {
        StatsFormat::Json => {
            let mut o = json!({"type": "stats", "input": input.name});
            if let (Some(o), Some(fields)) = (o.as_object_mut(), v.as_object()) {
                o.extend(fields.clone());
            }
            config.output.write(config.quiet, &what, |w| {
                serde_json::to_writer(&mut *w, &o)?;
                w.write_all(b"\n")
            })
        }
        StatsFormat::Txt => {
            let table = txt_table(&input.name, &v);
            config
                .output
                .write(config.quiet, &what, |w| w.write_all(table.as_bytes()))
        }
    }
}

fn txt_table(name: &str, v: &Value) -> String {
    let rows = [
        ("points", "points"),
        ("distinct points", "vertices"),
        ("duplicates", "duplicates"),
        ("triangles", "triangles"),
        ("edges", "edges"),
        ("hull vertices", "hull"),
        ("min angle (deg)", "min_angle_deg"),
        ("max angle (deg)", "max_angle_deg"),
        ("mean aspect", "mean_aspect"),
        ("max aspect", "max_aspect"),
        ("delaunay", "delaunay"),
    ];
    let mut out = format!("triangulation {name}\n");
    for (label, key) in rows {
        let value = match &v[key] {
            Value::Null => "-".to_string(),
            Value::Number(x) if x.is_f64() => {
                let f = x.as_f64().unwrap_or(f64::NAN);
                if f.abs() < 1e6 {
                    format!("{f:.6}")
                } else {
                    format!("{f:.6e}")
                }
            }
            Value::Bool(b) => if *b { "yes" } else { "no" }.to_string(),
            other => other.to_string(),
        };
        out += &format!("  {label:<16} {value}\n");
    }
    out
}
