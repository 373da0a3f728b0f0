//! `tessera demo`: the hull (and measures) of a small real data set shipped inside the binary,
//! drawn to `demo-hull.svg`, with the json result in `demo-hull.json`.

use crate::error::{CliError, Result};
use crate::io::{atomic, json};
use crate::progress::Progress;
use crate::render::svg;
use std::path::PathBuf;
use tessera::hull::Algorithm;

/// The `--help` epilogue.
pub const AFTER_HELP: &str = "\
Examples:
  tessera demo                    writes demo-hull.svg and demo-hull.json into this folder
  tessera demo --dir pictures     writes them into ./pictures (which must exist)

The data set is delaunator's ukraine.json test fixture (874 points with integer coordinates;
ISC licence, copyright Mapbox), embedded in the binary.

Exit codes: 0 success, 1 a processing/writing error, 2 usage error.";

/// The embedded data set (see `data/LICENSE-delaunator`).
const UKRAINE: &str = include_str!("../../data/ukraine.json");

/// `tessera demo` arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The folder to write the pictures into.
    #[arg(long, value_name = "DIR", default_value = ".")]
    dir: PathBuf,
}

/// A validated demo configuration.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Config {
    /// Where to write.
    pub dir: PathBuf,
}

impl Config {
    /// Checks that the folder exists.
    ///
    /// # Errors
    /// A usage error for a missing folder.
    pub fn resolve(args: Args) -> Result<Config> {
        if !args.dir.is_dir() {
            return Err(CliError::usage(
                format!("the folder \"{}\" does not exist", args.dir.display()),
                "create it first or give another --dir",
            ));
        }
        Ok(Config { dir: args.dir })
    }
}

/// Runs the demo.
///
/// # Errors
/// Write failures (the pictures are written atomically).
pub fn run(config: Config) -> Result<()> {
    let set = crate::io::read_points(
        UKRAINE.as_bytes(),
        crate::io::InputFormat::GeoJson,
        "ukraine.json",
        &Progress::hidden(),
    )?;
    let points = set.coords.clone().into_2d();
    let hull =
        tessera::hull::convex_hull(&points, Algorithm::Auto).map_err(|e| set.lib_error(e))?;
    let dups = tessera::input::duplicates(&points);
    let (overlays, measures_json, summary) = measures(&points, &hull);

    let svg_path = config.dir.join("demo-hull.svg");
    let scene = svg::Scene {
        points: &points,
        hull: &hull,
        overlays,
        caption: vec![
            "tessera demo: the convex hull of ukraine.json (delaunator test fixture, ISC licence)"
                .into(),
        ],
    };
    atomic::write_file(&svg_path, |w| svg::write(w, &scene))?;

    let json_path = config.dir.join("demo-hull.json");
    atomic::write_file(&json_path, |w| {
        let mut o = json::Object::begin(w)?;
        o.field("type", "hull")?;
        o.field("dimension", &2)?;
        o.field("points", &points.len())?;
        o.field("vertices", &hull)?;
        o.field("duplicates", &dups)?;
        if let Some(m) = &measures_json {
            o.field("measures", m)?;
        }
        o.end()
    })?;
    println!(
        "wrote {}: the points, their convex hull{}",
        svg_path.display(),
        if measures_json.is_some() {
            ", the diameter and the minimum-area rectangle"
        } else {
            ""
        }
    );
    println!(
        "wrote {}: the hull as json (indices into the input)",
        json_path.display()
    );
    println!(
        "ukraine.json: {} points ({} distinct), {} hull vertices{summary}",
        points.len(),
        points.len() - dups.len(),
        hull.len()
    );
    Ok(())
}

fn measures(
    points: &[[f64; 2]],
    hull: &[u32],
) -> (Vec<svg::Overlay>, Option<serde_json::Value>, String) {
    let m = super::measures::compute(points, hull);
    (
        m.overlays(points),
        Some(m.to_json()),
        format!("; {}", m.summary()),
    )
}
