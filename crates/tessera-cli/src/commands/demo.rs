//! `tessera demo`: several families on a small real data set shipped inside the binary — the
//! hull and its measures, the Delaunay triangulation coloured by angle, the Voronoi cells
//! clipped to the sample's hull, the minimum spanning tree — drawn into one folder.

use super::note;
use crate::error::{CliError, Result};
use crate::io::{atomic, json};
use crate::progress::Progress;
use crate::render::svg;
use std::path::{Path, PathBuf};
use tessera::hull::Algorithm;
use tessera::voronoi::{Region, Voronoi};

/// The `--help` epilogue.
pub const AFTER_HELP: &str = "\
Examples:
  tessera demo                    writes the pictures into ./tessera-demo (created if needed)
  tessera demo -o pictures        writes them into ./pictures instead

It writes, each a picture of the same real point set:
  hull.svg, hull.json   the convex hull, its diameter and minimum-area rectangle (json: the
                        hull and all its measures)
  delaunay.svg          the Delaunay triangulation, each triangle coloured by its smallest angle
  voronoi.svg           the Voronoi cells, clipped to the set's convex hull
  emst.svg              the Euclidean minimum spanning tree
and says where, one line per file.

The data set is delaunator's ukraine.json test fixture (874 points with integer coordinates;
ISC licence, copyright Mapbox), embedded in the binary. Its y axis points down (screen
coordinates), so the pictures mirror it to show north up.

Exit codes: 0 success, 1 a processing/writing error, 2 usage error.";

/// The embedded data set (see `data/LICENSE-delaunator`).
const UKRAINE: &str = include_str!("../../data/ukraine.json");

/// `tessera demo` arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The folder to write the pictures into (created if it does not exist).
    #[arg(
        short,
        long,
        visible_alias = "dir",
        value_name = "DIR",
        default_value = "tessera-demo"
    )]
    output: PathBuf,
    /// No notes on standard error (errors are still printed).
    #[arg(short, long)]
    quiet: bool,
}

/// A validated demo configuration.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Config {
    /// Where to write.
    pub dir: PathBuf,
    /// No notes.
    pub quiet: bool,
}

impl Config {
    /// Checks that the folder is not a file.
    ///
    /// # Errors
    /// A usage error when the path names something that is not a folder.
    pub fn resolve(args: Args) -> Result<Config> {
        if args.output.exists() && !args.output.is_dir() {
            return Err(CliError::usage(
                format!("\"{}\" exists and is not a folder", args.output.display()),
                "give a folder for the pictures with -o DIR",
            ));
        }
        Ok(Config {
            dir: args.output,
            quiet: args.quiet,
        })
    }
}

/// The caption's second line: where the data comes from.
const SOURCE: &str =
    "ukraine.json (delaunator test fixture, ISC licence), y mirrored to show north up";

/// Runs the demo.
///
/// # Errors
/// The folder cannot be created, a write fails (each picture is written atomically).
pub fn run(config: Config) -> Result<()> {
    std::fs::create_dir_all(&config.dir).map_err(|e| {
        CliError::io(
            &config.dir.display().to_string(),
            "cannot create the folder",
            &e,
        )
    })?;
    let set = crate::io::read_points(
        UKRAINE.as_bytes(),
        crate::io::InputFormat::GeoJson,
        "ukraine.json",
        &Progress::hidden(),
    )?;
    // Screen coordinates (y down) mirrored: the library's y points up.
    let points: Vec<[f64; 2]> = set
        .coords
        .clone()
        .into_2d()
        .into_iter()
        .map(|[x, y]| [x, -y])
        .collect();
    let lib = |e| set.lib_error(e);
    let dups = tessera::input::duplicates(&points);
    let wrote = |path: &Path, what: &str| super::wrote(config.quiet, path, what);

    // The hull, once, and its measures.
    let hull = tessera::hull::convex_hull(&points, Algorithm::Auto).map_err(lib)?;
    let m = super::measures::compute(&points, &hull);
    let path = config.dir.join("hull.svg");
    let scene = svg::Scene {
        points: &points,
        hull: &hull,
        overlays: m.overlays(&points),
        caption: vec![
            "tessera demo: the convex hull, its diameter and minimum-area rectangle".into(),
            SOURCE.into(),
        ],
    };
    atomic::write_file(&path, |w| svg::write(w, &scene))?;
    wrote(
        &path,
        "the points, their convex hull, the diameter and the minimum-area rectangle",
    );
    let path = config.dir.join("hull.json");
    atomic::write_file(&path, |w| {
        let mut o = json::Object::begin(w)?;
        o.field("type", "hull")?;
        o.field("dimension", &2)?;
        o.field("points", &points.len())?;
        o.field("vertices", &hull)?;
        o.field("duplicates", &dups)?;
        o.field("measures", &m.to_json())?;
        o.end()
    })?;
    wrote(
        &path,
        "the hull and its measures as json (indices into the input)",
    );

    // The Delaunay triangulation, each triangle coloured by its smallest angle.
    let tri = tessera::delaunay::triangulate(&points).map_err(lib)?;
    let min_angles = svg::min_angles(&points, tri.triangles());
    let path = config.dir.join("delaunay.svg");
    let scene = svg::TriangleScene {
        points: &points,
        triangles: tri.triangles(),
        hull: tri.hull(),
        min_angles: Some(&min_angles),
        caption: vec![
            "tessera demo: the Delaunay triangulation, coloured by each triangle's smallest angle"
                .into(),
            SOURCE.into(),
        ],
    };
    atomic::write_file(&path, |w| svg::write_triangulation(w, &scene))?;
    wrote(
        &path,
        &format!(
            "the Delaunay triangulation ({} triangles) coloured by smallest angle",
            tri.triangles().len()
        ),
    );

    // The Voronoi cells, clipped to the set's hull (the sample has no outline of its own).
    let ring: Vec<[f64; 2]> = hull.iter().map(|&i| points[i as usize]).collect();
    let region = Region::polygon(&[ring]).map_err(lib)?;
    let cells = Voronoi::new(&points).map_err(lib)?.into_cells(&region);
    let shown = cells.iter().filter(|c| !c.is_empty()).count();
    let each: svg::EachCell<'_> = &|sink| {
        for c in cells.iter().filter(|c| !c.is_empty()) {
            let rings: Vec<Vec<[f64; 2]>> = c.parts().into_iter().chain(c.holes()).collect();
            sink(c.site(), &rings);
        }
    };
    let path = config.dir.join("voronoi.svg");
    let scene = svg::CellScene {
        sites: &points,
        count: shown,
        cells: each,
        outline: region.rings(),
        label: format!("{shown} Voronoi cells clipped to the convex hull"),
        caption: vec![
            "tessera demo: the Voronoi cells of the sites, clipped to their convex hull".into(),
            SOURCE.into(),
        ],
    };
    atomic::write_file(&path, |w| svg::write_cells(w, &scene))?;
    wrote(
        &path,
        &format!("{shown} Voronoi cells clipped to the convex hull"),
    );

    // The minimum spanning tree.
    let edges = tessera::emst(&points).map_err(lib)?;
    let length: f64 = edges
        .iter()
        .map(|e| {
            let (a, b) = (points[e[0] as usize], points[e[1] as usize]);
            (a[0] - b[0]).hypot(a[1] - b[1])
        })
        .sum();
    let path = config.dir.join("emst.svg");
    let scene = svg::GraphScene {
        points: &points,
        edges: &edges,
        label: format!("minimum spanning tree, length {length:.6}"),
        caption: vec![
            "tessera demo: the Euclidean minimum spanning tree".into(),
            SOURCE.into(),
        ],
    };
    atomic::write_file(&path, |w| svg::write_graph(w, &scene))?;
    wrote(
        &path,
        &format!(
            "the Euclidean minimum spanning tree ({} edges, length {length:.3})",
            edges.len()
        ),
    );

    note(
        config.quiet,
        &format!(
            "ukraine.json: {} points ({} distinct), {} hull vertices; {}",
            points.len(),
            points.len() - dups.len(),
            hull.len(),
            m.summary()
        ),
    );
    note(
        config.quiet,
        &format!(
            "the pictures are in {}: open {} in a browser",
            config.dir.display(),
            config.dir.join("hull.svg").display()
        ),
    );
    Ok(())
}
