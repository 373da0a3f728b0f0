//! The quality-meshing suite (issue 13): `cdt::triangulate` + [`Cdt::refine`] at a 30° bound
//! against Jonathan Shewchuk's Triangle (`triangle -pq30`, PyPI's `triangle` binding, run by
//! `python/triangle_peer.py` in a child process) on real polygons: the Natural Earth land and
//! lake files (all polygons of a file as one planar graph, and a few of the largest polygons
//! alone) and the earcut `water*` fixtures.
//!
//! **The same domain for both.** tessera gets what a user gives it: every ring's vertices and
//! its edges as segments, one hole point inside each hole ring (as `tessera mesh` seeds
//! GeoJSON holes). Triangle gets the planar graph tessera's CDT resolved from that input —
//! [`Cdt::points`] that are vertices (exact duplicates merged, crossings split at Steiner
//! points) and [`Cdt::constrained_edges`] — with the same hole points, so that both mesh
//! exactly the same set; the table's area column checks it.
//!
//! Nothing Python is needed to build or test this module: without the interpreter the
//! Triangle columns say how to install it ([`install_hint`]).
//!
//! ```
//! use tessera_bench::quality::{pslg, tessera_mesh};
//! // A square with a square hole.
//! let outer = vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
//! let hole = vec![[1.0, 1.0], [1.0, 3.0], [3.0, 3.0], [3.0, 1.0]];
//! let input = pslg("square", &[vec![outer, hole]]);
//! assert_eq!((input.points.len(), input.segments.len(), input.holes.len()), (8, 8, 1));
//! let mesh = tessera_mesh(&input, 30.0).unwrap();
//! assert!(mesh.min_angle >= 30.0 && mesh.below_bound == 0);
//! assert!((mesh.area - 12.0).abs() < 1e-12);
//! ```

use crate::markdown::{ms, Goal, RunInfo};
use crate::polygons::Rings;
use crate::timing::{self, Policy, Sample};
use std::fmt::Write as _;
use std::io::Read as _;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};
use tessera::cdt::{self, refine::Quality, Cdt};
use tessera::triangulation::{next, prev};

/// The angle bound of the suite, degrees (`triangle -pq30`).
pub const MIN_ANGLE: f64 = 30.0;

/// The goal on the triangle count: at most this many times Triangle's.
pub const COUNT_FACTOR: f64 = 1.1;

/// One input: a name and a planar straight-line graph with hole points.
#[derive(Clone, Debug, PartialEq)]
pub struct Input {
    /// The row's name.
    pub name: String,
    /// Every ring vertex (closing repeats dropped), ring after ring.
    pub points: Vec<[f64; 2]>,
    /// Each ring's edges, closing edge included, as index pairs into `points`.
    pub segments: Vec<[u32; 2]>,
    /// One point inside each hole ring.
    pub holes: Vec<[f64; 2]>,
    /// Polygons (outer rings).
    pub polygons: usize,
    /// Hole rings.
    pub hole_rings: usize,
}

/// A point inside `ring`: the centroid of the first triangle of its own triangulation, by
/// `polygon::triangulate` as the CLI's `mesh` seeds GeoJSON holes, or — for a ring that is not
/// simple, which the CLI leaves unseeded — by `polygon::triangulate_with` (crossings split,
/// even–odd rule). `None` for a ring without area (fewer than three distinct points, or all on
/// a line).
///
/// ```
/// use tessera_bench::quality::inside;
/// assert_eq!(inside(&[[0.0, 0.0], [3.0, 0.0], [0.0, 3.0]]), Some([1.0, 1.0]));
/// // A bow tie: a point in one of its two lobes.
/// let p = inside(&[[0.0, 0.0], [4.0, 2.0], [4.0, 0.0], [0.0, 2.0]]).unwrap();
/// assert!(p[1] > 0.0 && p[1] < 2.0 && (p[0] - 2.0).abs() > 0.5);
/// assert_eq!(inside(&[[0.0, 0.0], [1.0, 1.0]]), None);
/// ```
pub fn inside(ring: &[[f64; 2]]) -> Option<[f64; 2]> {
    let rings = [ring.to_vec()];
    let centroid = |pts: &[[f64; 2]], t: [u32; 3]| {
        let [a, b, c] = t.map(|v| pts[v as usize]);
        [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0]
    };
    if let Ok(tris) = tessera::polygon::triangulate(&rings) {
        return tris.first().map(|&t| centroid(ring, t));
    }
    let even_odd = tessera::polygon::Options {
        fill: tessera::polygon::Fill::EvenOdd,
        ..Default::default()
    };
    let out = tessera::polygon::triangulate_with(&rings, &even_odd).ok()?;
    out.triangles.first().map(|&t| centroid(&out.points, t))
}

/// A planar graph from polygons (each: ring 0 outer, the others holes): the rings' vertices
/// without a closing repeat, their edges as segments (a ring of one or two points gives a
/// zero-length or a doubled segment, as the CLI reads it), and a point inside each hole ring
/// ([`inside`]).
pub fn pslg(name: &str, polygons: &[Rings]) -> Input {
    let mut input = Input {
        name: name.to_string(),
        points: Vec::new(),
        segments: Vec::new(),
        holes: Vec::new(),
        polygons: polygons.len(),
        hole_rings: 0,
    };
    for rings in polygons {
        for (k, ring) in rings.iter().enumerate() {
            let mut ring: &[[f64; 2]] = ring;
            if ring.len() > 1 && ring.first() == ring.last() {
                ring = &ring[..ring.len() - 1];
            }
            if ring.is_empty() {
                continue;
            }
            let base = input.points.len() as u32;
            let n = ring.len() as u32;
            input.points.extend_from_slice(ring);
            input
                .segments
                .extend((0..n).map(|i| [base + i, base + (i + 1) % n]));
            if k > 0 {
                input.hole_rings += 1;
                if let Some(p) = inside(ring) {
                    input.holes.push(p);
                }
            }
        }
    }
    input
}

/// A polygon's rings with its feature's `name`, when it has one.
pub type Named = (Option<String>, Rings);

/// A planar graph: vertices and segments (index pairs into them).
pub type Graph = (Vec<[f64; 2]>, Vec<[u32; 2]>);

/// The polygons of a GeoJSON text (Polygon and MultiPolygon geometries, bare or in Features
/// of a FeatureCollection), in file order, each with its properties' `name` when it has one.
///
/// # Errors
/// Text that is not JSON, or a polygon whose coordinates are not rings of number pairs.
///
/// ```
/// let text = r#"{"type": "FeatureCollection", "features": [
///   {"type": "Feature", "properties": {"name": "a"},
///    "geometry": {"type": "Polygon", "coordinates": [[[0,0],[1,0],[0,1],[0,0]]]}},
///   {"type": "Feature", "properties": {},
///    "geometry": {"type": "MultiPolygon", "coordinates": [[[[5,5],[6,5],[5,6]]], [[[9,9],[8,9],[9,8]]]]}}]}"#;
/// let polys = tessera_bench::quality::geojson_polygons(text).unwrap();
/// assert_eq!(polys.len(), 3);
/// assert_eq!(polys[0].0.as_deref(), Some("a"));
/// assert_eq!(polys[0].1[0].len(), 4);
/// assert_eq!(polys[2].1, vec![vec![[9.0, 9.0], [8.0, 9.0], [9.0, 8.0]]]);
/// ```
pub fn geojson_polygons(text: &str) -> Result<Vec<Named>, String> {
    use serde_json::Value;
    let value: Value = serde_json::from_str(text).map_err(|e| e.to_string())?;
    let ring = |v: &Value| -> Result<Vec<[f64; 2]>, String> {
        v.as_array()
            .ok_or("a ring is not an array")?
            .iter()
            .map(|p| match p.as_array().map(|a| &a[..]) {
                Some([x, y, ..]) => match (x.as_f64(), y.as_f64()) {
                    (Some(x), Some(y)) => Ok([x, y]),
                    _ => Err("a position is not numbers".to_string()),
                },
                _ => Err("a position is not an array of two or more numbers".to_string()),
            })
            .collect()
    };
    let rings = |v: &Value| -> Result<Rings, String> {
        v.as_array()
            .ok_or("polygon coordinates are not an array")?
            .iter()
            .map(ring)
            .collect()
    };
    let mut out = Vec::new();
    let mut geometry = |g: &Value, name: Option<String>| -> Result<(), String> {
        let coords = &g["coordinates"];
        match g["type"].as_str() {
            Some("Polygon") => out.push((name, rings(coords)?)),
            Some("MultiPolygon") => {
                for p in coords.as_array().ok_or("MultiPolygon coordinates")? {
                    out.push((name.clone(), rings(p)?));
                }
            }
            _ => {}
        }
        Ok(())
    };
    match value["type"].as_str() {
        Some("FeatureCollection") => {
            for f in value["features"].as_array().into_iter().flatten() {
                let name = f["properties"]["name"].as_str().map(str::to_string);
                geometry(&f["geometry"], name)?;
            }
        }
        Some("Feature") => geometry(&value["geometry"], None)?,
        _ => geometry(&value, None)?,
    }
    Ok(out)
}

/// `../shared/data/naturalearth` beside the repository.
pub fn naturalearth_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/naturalearth")
}

/// The Natural Earth files of the suite, each meshed whole.
pub const NATURALEARTH: [&str; 3] = ["ne_110m_land", "ne_110m_lakes", "ne_50m_lakes"];

/// The earcut fixtures of the suite (those present are used).
pub const WATER: [&str; 8] = [
    "water",
    "water2",
    "water3",
    "water3b",
    "water4",
    "water-huge",
    "water-huge2",
    "water-huge3",
];

fn vertices(rings: &Rings) -> usize {
    rings.iter().map(Vec::len).sum()
}

/// The suite's inputs, in table order: each Natural Earth file whole (all its polygons as one
/// graph), the three largest land polygons of ne_110m_land alone, the largest lake with islands
/// of ne_50m_lakes alone, then the earcut `water*` fixtures. The second list says what could
/// not be read.
pub fn inputs(naturalearth: &Path, fixtures: &Path) -> (Vec<Input>, Vec<String>) {
    let mut out = Vec::new();
    let mut missing = Vec::new();
    let mut files: Vec<(&str, Vec<Named>)> = Vec::new();
    for name in NATURALEARTH {
        let path = naturalearth.join(format!("{name}.geojson"));
        match std::fs::read_to_string(&path)
            .map_err(|e| e.to_string())
            .and_then(|t| geojson_polygons(&t))
        {
            Ok(polys) => files.push((name, polys)),
            Err(e) => missing.push(format!("{}: {e}", path.display())),
        }
    }
    for (name, polys) in &files {
        let all: Vec<Rings> = polys.iter().map(|p| p.1.clone()).collect();
        out.push(pslg(&format!("{name} (all {} polygons)", all.len()), &all));
    }
    // The largest polygons alone: by vertex count, ties by file order.
    let largest = |file: &str, k: usize, with_holes: bool| -> Vec<Input> {
        let Some((_, polys)) = files.iter().find(|f| f.0 == file) else {
            return Vec::new();
        };
        let mut order: Vec<usize> = (0..polys.len())
            .filter(|&i| !with_holes || polys[i].1.len() > 1)
            .collect();
        order.sort_by_key(|&i| (std::cmp::Reverse(vertices(&polys[i].1)), i));
        order
            .into_iter()
            .take(k)
            .map(|i| {
                let (name, rings) = &polys[i];
                let label = match name {
                    Some(n) => format!("{file} #{i} {n}"),
                    None => format!("{file} #{i}"),
                };
                pslg(&label, std::slice::from_ref(rings))
            })
            .collect()
    };
    out.extend(largest("ne_110m_land", 3, false));
    out.extend(largest("ne_50m_lakes", 1, true));
    for name in WATER {
        let path = fixtures.join(format!("{name}.json"));
        match std::fs::read_to_string(&path)
            .map_err(|e| e.to_string())
            .and_then(|t| crate::polygons::parse_rings(&t))
        {
            Ok(rings) => out.push(pslg(&format!("earcut {name}"), &[rings])),
            Err(e) => missing.push(format!("{}: {e}", path.display())),
        }
    }
    (out, missing)
}

/// What one quality mesh is like (tessera's or Triangle's).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Triangles in the domain.
    pub triangles: usize,
    /// Vertices of the whole mesh.
    pub vertices: usize,
    /// The smallest and largest angle of a domain triangle, degrees.
    pub min_angle: f64,
    /// See `min_angle`.
    pub max_angle: f64,
    /// Domain triangles whose smallest angle is below the bound.
    pub below_bound: usize,
    /// Of those, the ones whose smallest angle lies between two constrained edges (a small
    /// input angle forces it).
    pub forced: usize,
    /// The meshed area (sum of the triangles' areas, rounded).
    pub area: f64,
}

/// tessera's result on one input.
#[derive(Clone, Debug, PartialEq)]
pub struct TesseraRow {
    /// The mesh of the last run.
    pub mesh: Mesh,
    /// Steiner points the refinement added.
    pub steiner: usize,
    /// Whether the Steiner budget stopped the refinement.
    pub budget_exhausted: bool,
    /// Below the bound and forced by the input as the refinement counts them
    /// (`Report::forced`): the corner between two constrained edges, and also the triangle
    /// across a small input angle with its short edge on one shell around the apex.
    pub forced: usize,
    /// `cdt::triangulate` + `Cdt::refine`, per run (`size`: triangles).
    pub full: Sample,
    /// `Cdt::refine` alone, in the same runs.
    pub refine: Sample,
}

/// Triangle's result on one input.
#[derive(Clone, Debug, PartialEq)]
pub struct TriangleRow {
    /// Its mesh (from the Python peer's own angle computation).
    pub mesh: Mesh,
    /// The median of the timed `triangle.triangulate` calls.
    pub median: Duration,
    /// How many calls were timed.
    pub runs: usize,
}

/// One input's row.
#[derive(Clone, Debug, PartialEq)]
pub struct QualityRow {
    /// The input's name.
    pub name: String,
    /// Ring vertices and segments as given to tessera.
    pub points: usize,
    /// See `points`.
    pub segments: usize,
    /// Rings (outer and holes).
    pub rings: usize,
    /// Hole rings (and hole points given).
    pub hole_rings: usize,
    /// See `hole_rings`.
    pub holes: usize,
    /// The planar graph given to Triangle: vertices and segments of tessera's CDT.
    pub pslg: (usize, usize),
    /// tessera's result, or its error.
    pub tessera: Result<TesseraRow, String>,
    /// Triangle's result, or why there is none.
    pub triangle: Result<TriangleRow, String>,
}

/// The suite's measurements.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Suite {
    /// One row per input.
    pub rows: Vec<QualityRow>,
    /// Inputs that could not be read.
    pub missing: Vec<String>,
    /// The `triangle` package's version, when the peer ran.
    pub triangle_version: Option<String>,
    /// Whether the suite ran at all.
    pub measured: bool,
}

/// The mesh statistics of a refined CDT: domain triangles (region not
/// [`OUTSIDE`](cdt::refine::OUTSIDE)), angles, forced small angles and area.
pub fn mesh_stats(cdt: &Cdt, bound: f64) -> Mesh {
    let pts = cdt.points();
    let tris = cdt.triangles();
    let regions = cdt.regions();
    let mut m = Mesh {
        min_angle: 180.0,
        ..Mesh::default()
    };
    let mut used = vec![false; pts.len()];
    for (t, (tri, &r)) in tris.iter().zip(&regions).enumerate() {
        for &v in tri {
            used[v as usize] = true;
        }
        if r == cdt::refine::OUTSIDE {
            continue;
        }
        m.triangles += 1;
        let [a, b, c] = tri.map(|v| pts[v as usize]);
        let q = tessera::quality::triangle(a, b, c);
        let (lo, hi) = (q.min_angle().to_degrees(), q.max_angle().to_degrees());
        m.min_angle = m.min_angle.min(lo);
        m.max_angle = m.max_angle.max(hi);
        m.area += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])).abs();
        if lo < bound {
            m.below_bound += 1;
            // The corner k lies between half-edges 3t + k (out of it) and 3t + prev(k) (into it).
            let k = (0..3)
                .min_by(|&i, &j| q.angles[i].total_cmp(&q.angles[j]))
                .unwrap_or(0);
            let e = 3 * t as u32 + k as u32;
            let into = prev(e);
            debug_assert_eq!(next(into), e);
            if cdt.is_constrained(e) && cdt.is_constrained(into) {
                m.forced += 1;
            }
        }
    }
    if m.triangles == 0 {
        m.min_angle = 0.0;
    }
    m.vertices = used.iter().filter(|&&u| u).count();
    m
}

/// tessera's quality mesh of `input` at `min_angle`, once (the statistics of [`mesh_stats`]).
///
/// # Errors
/// tessera's error, or a panic's message.
pub fn tessera_mesh(input: &Input, min_angle: f64) -> Result<Mesh, String> {
    let q = Quality {
        min_angle,
        holes: input.holes.clone(),
        ..Quality::default()
    };
    let mut cdt = build(input)?;
    caught(|| cdt.refine(&q))?;
    Ok(mesh_stats(&cdt, min_angle))
}

fn caught<T>(f: impl FnOnce() -> Result<T, tessera::Error>) -> Result<T, String> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r.map_err(|e| e.to_string()),
        Err(p) => Err(format!(
            "panicked: {}",
            p.downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default()
        )),
    }
}

fn build(input: &Input) -> Result<Cdt, String> {
    caught(|| cdt::triangulate(&input.points, &input.segments))
}

/// The planar graph tessera's CDT of `input` resolved: its vertices (every point of a
/// triangle, renumbered from 0 in [`Cdt::points`] order) and its constrained edges.
///
/// # Errors
/// tessera's error.
pub fn resolved(input: &Input) -> Result<Graph, String> {
    let cdt = build(input)?;
    let pts = cdt.points();
    let mut index = vec![u32::MAX; pts.len()];
    for t in cdt.triangles() {
        for &v in t {
            index[v as usize] = 0;
        }
    }
    let mut vertices = Vec::new();
    for (v, slot) in index.iter_mut().enumerate() {
        if *slot == 0 {
            *slot = vertices.len() as u32;
            vertices.push(pts[v]);
        }
    }
    let segments = cdt
        .constrained_edges()
        .into_iter()
        .map(|e| e.map(|v| index[v as usize]))
        .collect();
    Ok((vertices, segments))
}

/// Times tessera on `input` under `policy`: each run builds the CDT and refines it; the
/// whole call and the refinement alone are timed in the same runs.
///
/// # Errors
/// As [`tessera_mesh`], or a triangle count that changes between runs.
pub fn time_tessera(policy: &Policy, input: &Input) -> Result<TesseraRow, String> {
    let q = Quality {
        min_angle: MIN_ANGLE,
        holes: input.holes.clone(),
        ..Quality::default()
    };
    let start = Instant::now();
    let mut full = Vec::new();
    let mut refine = Vec::new();
    let mut last: Option<(Cdt, cdt::refine::Report)> = None;
    let mut wanted = policy.min_runs;
    while full.len() < policy.max_runs && (full.len() < wanted || start.elapsed() < policy.budget) {
        let t0 = Instant::now();
        let mut cdt = build(input)?;
        let t1 = Instant::now();
        let report = caught(|| cdt.refine(&q))?;
        let t2 = Instant::now();
        full.push(t2 - t0);
        refine.push(t2 - t1);
        if full.len() == 1 {
            wanted = policy.wanted_runs(t2 - t0);
        }
        if let Some((_, r)) = &last {
            if r.triangles != report.triangles {
                return Err(format!(
                    "the triangle count changed between runs: {} then {}",
                    r.triangles, report.triangles
                ));
            }
        }
        last = Some((cdt, report));
    }
    let (cdt, report) = last.ok_or("no run")?;
    let sample = |times: &mut Vec<Duration>| Sample {
        median: timing::median(times),
        min: times.iter().copied().min().unwrap_or_default(),
        runs: times.len(),
        size: report.triangles,
    };
    let mesh = mesh_stats(&cdt, MIN_ANGLE);
    debug_assert_eq!(mesh.triangles, report.triangles);
    Ok(TesseraRow {
        mesh,
        steiner: report.steiner,
        budget_exhausted: report.budget_exhausted,
        forced: report.forced,
        full: sample(&mut full),
        refine: sample(&mut refine),
    })
}

/// The peer script, `python/triangle_peer.py` in this crate.
pub fn peer_script() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("python/triangle_peer.py")
}

/// The Python that runs the peer: `$TESSERA_BENCH_PYTHON`, else this crate's `.venv`.
pub fn python() -> PathBuf {
    match std::env::var_os("TESSERA_BENCH_PYTHON") {
        Some(p) if !p.is_empty() => PathBuf::from(p),
        _ => Path::new(env!("CARGO_MANIFEST_DIR")).join(".venv/bin/python"),
    }
}

/// What the Triangle column says when there is no Python to run the peer with.
pub fn install_hint(python: &Path) -> String {
    format!(
        "not installed: no {} — create it with `python3 -m venv crates/tessera-bench/.venv && \
         crates/tessera-bench/.venv/bin/pip install -r crates/tessera-bench/python/requirements.txt` \
         (from the repository root), or set TESSERA_BENCH_PYTHON to a Python with `triangle` and `numpy`",
        python.display()
    )
}

/// The input file of the peer: `{"vertices": ..., "segments": ..., "holes": ...}` (shortest
/// round-trip decimals, so Python reads back the same doubles).
pub fn peer_json(vertices: &[[f64; 2]], segments: &[[u32; 2]], holes: &[[f64; 2]]) -> String {
    let mut s = String::with_capacity(40 * vertices.len() + 16 * segments.len() + 64);
    let points = |s: &mut String, pts: &[[f64; 2]]| {
        for (i, p) in pts.iter().enumerate() {
            let _ = write!(s, "{}[{:?},{:?}]", if i > 0 { "," } else { "" }, p[0], p[1]);
        }
    };
    s.push_str("{\"vertices\":[");
    points(&mut s, vertices);
    s.push_str("],\"segments\":[");
    for (i, e) in segments.iter().enumerate() {
        let _ = write!(s, "{}[{},{}]", if i > 0 { "," } else { "" }, e[0], e[1]);
    }
    s.push_str("],\"holes\":[");
    points(&mut s, holes);
    s.push_str("]}");
    s
}

/// Parses the peer's output line (its JSON object) into a row and the package's version.
///
/// # Errors
/// The peer's own `{"error": ...}`, or output that is not its JSON.
///
/// ```
/// let line = r#"{"triangles": 10, "vertices": 9, "min_angle": 31.5, "max_angle": 110.0,
///   "below_bound": 1, "forced": 1, "area": 2.5, "median_ms": 0.25, "runs": 7, "version": "20250106"}"#;
/// let (row, version) = tessera_bench::quality::parse_peer(line).unwrap();
/// assert_eq!((row.mesh.triangles, row.mesh.forced, row.runs), (10, 1, 7));
/// assert_eq!(row.median, std::time::Duration::from_micros(250));
/// assert_eq!(version, "20250106");
/// assert_eq!(tessera_bench::quality::parse_peer(r#"{"error": "boom"}"#).unwrap_err(), "boom");
/// ```
pub fn parse_peer(text: &str) -> Result<(TriangleRow, String), String> {
    let v: serde_json::Value = serde_json::from_str(text.trim())
        .map_err(|e| format!("unexpected output from the peer ({e}): {}", text.trim()))?;
    if let Some(e) = v["error"].as_str() {
        return Err(e.to_string());
    }
    let f = |k: &str| v[k].as_f64().ok_or(format!("the peer's output lacks {k}"));
    let u = |k: &str| {
        v[k].as_u64()
            .map(|x| x as usize)
            .ok_or(format!("the peer's output lacks {k}"))
    };
    Ok((
        TriangleRow {
            mesh: Mesh {
                triangles: u("triangles")?,
                vertices: u("vertices")?,
                min_angle: f("min_angle")?,
                max_angle: f("max_angle")?,
                below_bound: u("below_bound")?,
                forced: u("forced")?,
                area: f("area")?,
            },
            median: Duration::from_secs_f64(f("median_ms")? / 1e3),
            runs: u("runs")?,
        },
        v["version"].as_str().unwrap_or("?").to_string(),
    ))
}

/// Runs the Triangle peer on a planar graph with `python`, killed after `limit`.
///
/// # Errors
/// No Python ([`install_hint`]), a peer that failed or timed out, or unreadable output.
pub fn run_triangle(
    python: &Path,
    policy: &Policy,
    limit: Duration,
    vertices: &[[f64; 2]],
    segments: &[[u32; 2]],
    holes: &[[f64; 2]],
) -> Result<(TriangleRow, String), String> {
    if !python.exists() {
        return Err(install_hint(python));
    }
    static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let k = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let path = std::env::temp_dir().join(format!(
        "tessera-bench-quality-{}-{k}.json",
        std::process::id()
    ));
    std::fs::write(&path, peer_json(vertices, segments, holes))
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let result = run_peer_file(python, policy, limit, &path);
    let _ = std::fs::remove_file(&path);
    result
}

fn run_peer_file(
    python: &Path,
    policy: &Policy,
    limit: Duration,
    input: &Path,
) -> Result<(TriangleRow, String), String> {
    let mut child = Command::new(python)
        .arg(peer_script())
        .arg(input)
        .args(["--angle", &format!("{MIN_ANGLE}")])
        .args(["--min-runs", &policy.min_runs.to_string()])
        .args(["--max-runs", &policy.max_runs.to_string()])
        .args(["--budget", &format!("{}", policy.budget.as_secs_f64())])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot run {}: {e}", python.display()))?;
    // Read both pipes on threads so a chatty child never blocks on a full pipe.
    let mut stdout = child.stdout.take().ok_or("no stdout")?;
    let mut stderr = child.stderr.take().ok_or("no stderr")?;
    let out = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = stdout.read_to_string(&mut s);
        s
    });
    let err = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = stderr.read_to_string(&mut s);
        s
    });
    let deadline = Instant::now() + limit + policy.budget + Duration::from_secs(10);
    let status = loop {
        match child.try_wait() {
            Ok(Some(s)) => break Some(s),
            Ok(None) if Instant::now() > deadline => {
                let _ = child.kill();
                let _ = child.wait();
                break None;
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(5)),
            Err(e) => return Err(format!("waiting for the peer: {e}")),
        }
    };
    let out = out.join().unwrap_or_default();
    let err = err.join().unwrap_or_default();
    let Some(status) = status else {
        return Err(format!("timeout (> {:.0} s)", limit.as_secs_f64()));
    };
    match parse_peer(&out) {
        Ok(r) => Ok(r),
        Err(e) if !status.success() && out.trim().is_empty() => Err(format!(
            "the peer exited with {status}: {}",
            err.lines().last().unwrap_or(&e)
        )),
        Err(e) => Err(e),
    }
}

/// Runs the suite: every [`inputs`] entry through tessera (timed in-process) and through
/// Triangle (`python`, `None` to leave it out), logging a line per input.
pub fn run(policy: &Policy, limit: Duration, python: Option<&Path>) -> Suite {
    let (inputs, missing) = inputs(&naturalearth_dir(), &crate::polygons::fixtures_dir());
    for m in &missing {
        eprintln!("quality not read: {m}");
    }
    let mut suite = Suite {
        missing,
        measured: true,
        ..Suite::default()
    };
    for input in &inputs {
        let row = measure_input(policy, limit, python, input, &mut suite.triangle_version);
        eprintln!("quality {}", log_line(&row));
        suite.rows.push(row);
    }
    suite
}

/// One input's row: tessera timed, its resolved graph given to Triangle.
pub fn measure_input(
    policy: &Policy,
    limit: Duration,
    python: Option<&Path>,
    input: &Input,
    version: &mut Option<String>,
) -> QualityRow {
    let tessera = time_tessera(policy, input);
    let graph = resolved(input);
    let pslg = graph.as_ref().map_or((0, 0), |(v, s)| (v.len(), s.len()));
    let triangle = match (&graph, python) {
        (_, None) => Err("not run".to_string()),
        (Err(e), _) => Err(format!("no input: tessera's CDT failed ({e})")),
        (Ok((v, s)), Some(py)) => {
            run_triangle(py, policy, limit, v, s, &input.holes).map(|(row, ver)| {
                *version = Some(ver);
                row
            })
        }
    };
    QualityRow {
        name: input.name.clone(),
        points: input.points.len(),
        segments: input.segments.len(),
        rings: input.polygons + input.hole_rings,
        hole_rings: input.hole_rings,
        holes: input.holes.len(),
        pslg,
        tessera,
        triangle,
    }
}

fn log_line(row: &QualityRow) -> String {
    let t = match &row.tessera {
        Ok(t) => format!(
            "tessera {} tris, min {:.2}°, below {} (forced {}), {} ms (refine {} ms)",
            t.mesh.triangles,
            t.mesh.min_angle,
            t.mesh.below_bound,
            t.mesh.forced,
            ms(t.full.median),
            ms(t.refine.median)
        ),
        Err(e) => format!("tessera error: {e}"),
    };
    let p = match &row.triangle {
        Ok(p) => format!(
            "Triangle {} tris, min {:.2}°, below {} (forced {}), {} ms",
            p.mesh.triangles,
            p.mesh.min_angle,
            p.mesh.below_bound,
            p.mesh.forced,
            ms(p.median)
        ),
        Err(e) => format!("Triangle: {e}"),
    };
    format!("{:<40} {t} | {p}", row.name)
}

/// The relative difference of the two meshed areas.
fn area_difference(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(f64::MIN_POSITIVE)
}

/// Whether the two meshes cover the same area (up to rounding the sums).
pub const SAME_AREA: f64 = 1e-9;

/// Renders the section `## Quality meshing`.
pub fn render(out: &mut String, info: &RunInfo, suite: &Suite) {
    if !suite.measured {
        return;
    }
    let _ = writeln!(out, "## Quality meshing (30° bound, against Triangle)\n");
    let _ = writeln!(
        out,
        "`{}`\n",
        crate::markdown::reproduce(info, "--only quality")
    );
    let version = suite
        .triangle_version
        .as_deref()
        .map_or(String::new(), |v| format!(" {v}"));
    let _ = writeln!(
        out,
        "tessera: `cdt::triangulate(points, segments)` then `Cdt::refine(&Quality {{ min_angle: \
         30.0, holes, .. }})`, in process. Triangle: Jonathan Shewchuk's Triangle through PyPI's \
         `triangle`{version} package, `triangle.triangulate(pslg, \"pq30Q\")` in \
         `crates/tessera-bench/python/triangle_peer.py` (a child process; its own timer around \
         the call only, so Python's start-up and reading the input are not timed, while \
         converting the dict of numpy arrays to Triangle's C structures and back is). Both use \
         the same repetition (median of the runs).\n\n\
         Inputs: each Natural Earth file with all its polygons as one planar graph, the three \
         largest ne_110m_land polygons and the largest ne_50m_lakes lake with islands alone (by \
         vertex count), and the earcut `water*` fixtures. tessera gets every ring's vertices \
         (closing repeat dropped) and edges and one point inside each hole ring (the centroid of \
         the first triangle of the hole ring's own triangulation, as `tessera mesh` does). \
         Triangle gets the planar graph tessera's CDT made of that — its vertices (exact \
         duplicates merged, crossing rings split at Steiner points) and constrained edges — and \
         the same hole points, so both mesh the same domain; *area Δ* is the relative \
         difference of the two meshed areas. Both eat the concavities of the convex hull and \
         the holes.\n\n\
         *rings (holes)*: rings and hole rings read; \"k seeded\" when only k hole rings got a \
         point — the others have no inside (earcut's water-huge fixtures list holes of one or \
         two points, read as they come: a zero-length segment, dropped, or a doubled one, which \
         both tools keep as a segment). *pslg*: vertices / segments given to Triangle. \
         *below 30°*: triangles whose smallest angle is under the bound, and in brackets how many of them have it between two \
         constrained edges (forced by a small input angle); both counted the same way on each \
         side (tessera in the bench, Triangle in the peer script); for tessera, after the \
         semicolon, the refinement's own count of forced triangles (`Report::forced`: also \
         those across a small input angle whose short edge joins two points on one shell \
         around the apex, which Triangle leaves by the same rule), which the angle goal uses. *CDT + refine*: what a user \
         calls; *refine*: the refinement alone in the same runs. *speed*: Triangle's time over \
         tessera's CDT + refine (above 1: tessera faster).\n"
    );
    if !suite.missing.is_empty() {
        let _ = writeln!(out, "Not read: {}\n", suite.missing.join("; "));
    }
    let _ = writeln!(
        out,
        "| input | rings (holes) | points / segments | pslg | tessera triangles | Triangle \
         triangles | ratio | tessera min angle | tessera below 30° | Triangle min angle | \
         Triangle below 30° | area Δ | tessera CDT + refine ms | refine ms | Triangle ms | speed |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    );
    let mut notes: Vec<String> = Vec::new();
    let mut note = |e: &str| -> String {
        let k = notes.iter().position(|m| m == e).unwrap_or_else(|| {
            notes.push(e.to_string());
            notes.len() - 1
        });
        format!("[{}]", k + 1)
    };
    for row in &suite.rows {
        let rings = row.rings_label();
        let (tt, tmin, tbelow, tfull, trefine) = match &row.tessera {
            Ok(t) => (
                format!(
                    "{}{}",
                    t.mesh.triangles,
                    if t.budget_exhausted {
                        " (budget used up)"
                    } else {
                        ""
                    }
                ),
                format!("{:.2}°", t.mesh.min_angle),
                format!("{} ({}; {})", t.mesh.below_bound, t.mesh.forced, t.forced),
                ms(t.full.median),
                ms(t.refine.median),
            ),
            Err(e) => {
                let n = note(e);
                let word = if e.contains("panicked") {
                    "panic"
                } else {
                    "error"
                };
                (
                    format!("{word} {n}"),
                    "—".into(),
                    "—".into(),
                    "—".into(),
                    "—".into(),
                )
            }
        };
        let (pt, pmin, pbelow, pms) = match &row.triangle {
            Ok(p) => (
                p.mesh.triangles.to_string(),
                format!("{:.2}°", p.mesh.min_angle),
                format!("{} ({})", p.mesh.below_bound, p.mesh.forced),
                ms(p.median),
            ),
            Err(e) => (note(e), "—".into(), "—".into(), "—".into()),
        };
        let (ratio, area, speed) = match (&row.tessera, &row.triangle) {
            (Ok(t), Ok(p)) => (
                format!(
                    "{:.3}",
                    t.mesh.triangles as f64 / p.mesh.triangles.max(1) as f64
                ),
                format!("{:.0e}", area_difference(t.mesh.area, p.mesh.area)),
                format!(
                    "{:.2}",
                    p.median.as_secs_f64() / t.full.median.as_secs_f64().max(1e-12)
                ),
            ),
            _ => ("—".into(), "—".into(), "—".into()),
        };
        let _ = writeln!(
            out,
            "| {} | {rings} | {} / {} | {} / {} | {tt} | {pt} | {ratio} | {tmin} | {tbelow} | \
             {pmin} | {pbelow} | {area} | {tfull} | {trefine} | {pms} | {speed} |",
            row.name.replace('|', "\\|"),
            row.points,
            row.segments,
            row.pslg.0,
            row.pslg.1,
        );
    }
    out.push('\n');
    for (k, n) in notes.iter().enumerate() {
        let _ = writeln!(out, "[{}] {}  ", k + 1, n.replace('|', "\\|"));
    }
    if !notes.is_empty() {
        out.push('\n');
    }
}

impl QualityRow {
    /// "rings (hole rings)", with the number of hole points when a hole ring got none.
    fn rings_label(&self) -> String {
        if self.holes == self.hole_rings {
            format!("{} ({})", self.rings, self.hole_rings)
        } else {
            format!(
                "{} ({}, {} seeded)",
                self.rings, self.hole_rings, self.holes
            )
        }
    }
}

fn not_measured(goal: &str, suite: &Suite) -> Goal {
    Goal {
        goal: goal.into(),
        measured: if suite.measured {
            "no input was read".into()
        } else {
            "not measured: this run did not include the quality suite".into()
        },
        met: suite.measured.then_some(false),
    }
}

/// Issue 13's quality goals: on every input at most 1.1 × Triangle's triangles, faster than
/// Triangle (CDT + refine against `triangle.triangulate`), and no angle below 30° but those
/// the input forces.
pub fn goals(suite: &Suite, out: &mut Vec<Goal>) {
    let goal = "Quality mesh at 30° (Natural Earth land and lakes, earcut water): triangles ≤ 1.1 × Triangle's (`triangle -pq30`) on every input";
    let speed_goal =
        "Quality mesh at 30°: cdt::triangulate + refine faster than Triangle on every input";
    let angle_goal =
        "Quality mesh at 30°: every angle ≥ 30° except those the input forces, on every input";
    if suite.rows.is_empty() {
        out.push(not_measured(goal, suite));
        out.push(not_measured(speed_goal, suite));
        out.push(not_measured(angle_goal, suite));
        return;
    }
    let mut ratios: Vec<(f64, &str)> = Vec::new();
    let mut speeds: Vec<(f64, &str)> = Vec::new();
    let mut failed: Vec<String> = Vec::new();
    let mut peer_missing: Vec<String> = Vec::new();
    for row in &suite.rows {
        match (&row.tessera, &row.triangle) {
            (Ok(t), Ok(p)) => {
                ratios.push((
                    t.mesh.triangles as f64 / p.mesh.triangles.max(1) as f64,
                    &row.name,
                ));
                speeds.push((
                    p.median.as_secs_f64() / t.full.median.as_secs_f64().max(1e-12),
                    &row.name,
                ));
            }
            (Err(e), _) => failed.push(format!("{} ({e})", row.name)),
            (_, Err(e)) => peer_missing.push(e.clone()),
        }
    }
    let peer_note = || -> String {
        let mut distinct: Vec<&String> = Vec::new();
        for e in &peer_missing {
            if !distinct.contains(&e) {
                distinct.push(e);
            }
        }
        format!(
            "Triangle gave no result on {} of {} inputs: {}",
            peer_missing.len(),
            suite.rows.len(),
            distinct
                .iter()
                .map(|s| s.as_str())
                .collect::<Vec<_>>()
                .join("; ")
        )
    };
    let failed_note = || format!("tessera failed on {}", failed.join(", "));
    let summarize =
        |values: &[(f64, &str)], ok: &dyn Fn(f64) -> bool, fmt: &dyn Fn(f64) -> String| {
            let good = values.iter().filter(|v| ok(v.0)).count();
            let mut s = format!("met on {good} of {}", values.len());
            let mut bad: Vec<&(f64, &str)> = values.iter().filter(|v| !ok(v.0)).collect();
            if !bad.is_empty() {
                bad.sort_by(|a, b| a.0.total_cmp(&b.0));
                let listed: Vec<String> = bad
                    .iter()
                    .take(6)
                    .map(|(r, n)| format!("{n} {}", fmt(*r)))
                    .collect();
                let _ = write!(s, "; not on {}", listed.join(", "));
                if bad.len() > 6 {
                    let _ = write!(s, " and {} more", bad.len() - 6);
                }
            }
            if let (Some(lo), Some(hi)) = (
                values.iter().map(|v| v.0).reduce(f64::min),
                values.iter().map(|v| v.0).reduce(f64::max),
            ) {
                let _ = write!(s, "; range {} to {}", fmt(lo), fmt(hi));
            }
            (s, good == values.len())
        };
    let compared = |values: &[(f64, &str)],
                    goal: &str,
                    ok: &dyn Fn(f64) -> bool,
                    fmt: &dyn Fn(f64) -> String|
     -> Goal {
        if values.is_empty() {
            let mut parts = Vec::new();
            if !peer_missing.is_empty() {
                parts.push(peer_note());
            }
            if !failed.is_empty() {
                parts.push(failed_note());
            }
            return Goal {
                goal: goal.into(),
                measured: format!("not compared: {}", parts.join("; ")),
                met: if failed.is_empty() { None } else { Some(false) },
            };
        }
        let (mut s, all) = summarize(values, ok, fmt);
        if !failed.is_empty() {
            let _ = write!(s, "; {}", failed_note());
        }
        if !peer_missing.is_empty() {
            let _ = write!(s, "; {}", peer_note());
        }
        Goal {
            goal: goal.into(),
            measured: s,
            met: Some(all && failed.is_empty() && peer_missing.is_empty()),
        }
    };
    // Decided on the unrounded ratio of the counts (the table prints three decimals).
    out.push(compared(&ratios, goal, &|r| r <= COUNT_FACTOR, &|r| {
        format!("×{r:.3}")
    }));
    out.push(compared(&speeds, speed_goal, &|r| r > 1.0, &|r| {
        if r >= 1.0 {
            format!("{r:.2}× faster")
        } else {
            format!("{:.2}× slower", 1.0 / r.max(1e-12))
        }
    }));
    // Angles: tessera alone.
    let mut unforced: Vec<String> = Vec::new();
    let mut exhausted: Vec<&str> = Vec::new();
    let mut forced = 0;
    let mut measured = 0;
    for row in &suite.rows {
        if let Ok(t) = &row.tessera {
            measured += 1;
            forced += t.forced;
            let k = t.mesh.below_bound.saturating_sub(t.forced);
            if k > 0 {
                unforced.push(format!(
                    "{} ({k}, smallest {:.2}°)",
                    row.name, t.mesh.min_angle
                ));
            }
            if t.budget_exhausted {
                exhausted.push(&row.name);
            }
        }
    }
    let mut s = format!(
        "{} of {measured} inputs without an unforced angle below 30° ({forced} forced triangles in all)",
        measured - unforced.len()
    );
    if !unforced.is_empty() {
        let _ = write!(s, "; unforced: {}", unforced.join(", "));
    }
    if !exhausted.is_empty() {
        let _ = write!(s, "; Steiner budget used up on {}", exhausted.join(", "));
    }
    if !failed.is_empty() {
        let _ = write!(s, "; {}", failed_note());
    }
    out.push(Goal {
        goal: angle_goal.into(),
        measured: s,
        met: Some(unforced.is_empty() && exhausted.is_empty() && failed.is_empty()),
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inputs_load_and_tessera_meshes_them_without_python() {
        let (inputs, missing) = inputs(&naturalearth_dir(), &crate::polygons::fixtures_dir());
        if !missing.is_empty() {
            assert!(std::env::var_os("CI").is_none(), "{missing:?}");
            return;
        }
        let names: Vec<&str> = inputs.iter().map(|i| i.name.as_str()).collect();
        assert_eq!(inputs.len(), 15, "{names:?}");
        assert_eq!(names[0], "ne_110m_land (all 127 polygons)");
        assert_eq!(names[2], "ne_50m_lakes (all 412 polygons)");
        // The largest land polygon is Afro-Eurasia (feature 112) with the Caspian Sea hole.
        let afro = &inputs[3];
        assert_eq!(afro.name, "ne_110m_land #112");
        assert_eq!(
            (afro.points.len(), afro.hole_rings, afro.holes.len()),
            (1349, 1, 1)
        );
        assert_eq!(inputs[6].name, "ne_50m_lakes #23 Lake Huron");
        assert_eq!(inputs[6].hole_rings, 9);
        assert_eq!(names[7], "earcut water");
        assert_eq!(names[14], "earcut water-huge3");
        // Every ring edge is a segment; the closing repeats are dropped.
        for i in &inputs {
            assert_eq!(i.points.len(), i.segments.len(), "{}", i.name);
        }
        // A small fixture end to end, without Python: the peer is not run, or not installed.
        let water3b = inputs
            .iter()
            .find(|i| i.name == "earcut water3b")
            .expect("water3b");
        let mut version = None;
        let quick = Policy::QUICK;
        let row = measure_input(&quick, Duration::from_secs(5), None, water3b, &mut version);
        let t = row.tessera.as_ref().expect("tessera meshes water3b");
        assert!(t.mesh.min_angle >= MIN_ANGLE - 1e-9, "{t:?}");
        assert_eq!(t.mesh.below_bound, 0);
        assert!(t.mesh.triangles > 100 && t.steiner > 0 && !t.budget_exhausted);
        assert_eq!(t.full.size, t.mesh.triangles);
        assert!(t.refine.median <= t.full.median);
        assert_eq!(row.triangle, Err("not run".into()));
        // The planar graph Triangle would get: water3b's rings cross, so Steiner vertices.
        assert_eq!(row.pslg, (27, 29));
        let nowhere = Path::new("/nonexistent/python");
        let row = measure_input(
            &quick,
            Duration::from_secs(5),
            Some(nowhere),
            water3b,
            &mut version,
        );
        let e = row.triangle.unwrap_err();
        assert!(
            e.starts_with("not installed: no /nonexistent/python"),
            "{e}"
        );
        assert!(e.contains("pip install -r crates/tessera-bench/python/requirements.txt"));
        assert_eq!(version, None);
    }

    #[test]
    fn crossings_are_resolved_for_triangle_and_the_areas_agree() {
        // A square with a bow tie hole ring: its edges cross at (2, 2).
        let outer = vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
        let bow = vec![[1.0, 1.0], [3.0, 3.0], [3.0, 1.0], [1.0, 3.0]];
        let input = pslg("bow", &[vec![outer, bow]]);
        assert_eq!(input.holes.len(), 1);
        let (vertices, segments) = resolved(&input).unwrap();
        // The crossing is a vertex; each crossing edge is two segments.
        assert_eq!((vertices.len(), segments.len()), (9, 10));
        assert!(vertices.contains(&[2.0, 2.0]));
        let mesh = tessera_mesh(&input, MIN_ANGLE).unwrap();
        // One lobe of the bow tie (area 1) is a hole: 16 - 1.
        assert!((mesh.area - 15.0).abs() < 1e-9, "{mesh:?}");
        // The lobe's corners at the crossing are 90°, the outer corners 45°: input-forced
        // angles below 30° would be counted as forced; there are none here.
        assert_eq!(mesh.below_bound, mesh.forced);
        let json = peer_json(&vertices, &segments, &input.holes);
        let back: serde_json::Value = serde_json::from_str(&json).unwrap();
        assert_eq!(back["vertices"].as_array().unwrap().len(), 9);
        assert_eq!(back["segments"][0].as_array().unwrap().len(), 2);
        assert_eq!(back["holes"][0][0].as_f64(), Some(input.holes[0][0]));
    }

    #[test]
    fn a_small_input_angle_is_forced() {
        // A triangle with a 10° corner: the two sides meeting there are both segments.
        let a = 10f64.to_radians();
        let ring = vec![[0.0, 0.0], [10.0, 0.0], [10.0 * a.cos(), 10.0 * a.sin()]];
        let mesh = tessera_mesh(&pslg("thin", &[vec![ring]]), MIN_ANGLE).unwrap();
        assert!(mesh.below_bound >= 1, "{mesh:?}");
        assert_eq!(mesh.forced, mesh.below_bound, "{mesh:?}");
        assert!((mesh.min_angle - 10.0).abs() < 1e-9);
    }

    fn sample(ms: u64, size: usize) -> Sample {
        Sample {
            median: Duration::from_millis(ms),
            min: Duration::from_millis(ms),
            runs: 5,
            size,
        }
    }

    fn row(
        name: &str,
        tess: (usize, usize, usize, u64),
        tri: Result<(usize, u64), String>,
    ) -> QualityRow {
        let (triangles, below, forced, ms) = tess;
        QualityRow {
            name: name.into(),
            points: 100,
            segments: 100,
            rings: 2,
            hole_rings: 1,
            holes: 1,
            pslg: (100, 100),
            tessera: Ok(TesseraRow {
                mesh: Mesh {
                    triangles,
                    vertices: 80,
                    min_angle: if below > 0 { 12.5 } else { 30.2 },
                    max_angle: 110.0,
                    below_bound: below,
                    forced,
                    area: 2.0,
                },
                steiner: 30,
                budget_exhausted: false,
                forced,
                full: sample(ms, triangles),
                refine: sample(ms / 2, triangles),
            }),
            triangle: tri.map(|(triangles, ms)| TriangleRow {
                mesh: Mesh {
                    triangles,
                    vertices: 70,
                    min_angle: 31.0,
                    max_angle: 100.0,
                    below_bound: 0,
                    forced: 0,
                    area: 2.0,
                },
                median: Duration::from_millis(ms),
                runs: 7,
            }),
        }
    }

    #[test]
    fn goals_and_table() {
        let suite = Suite {
            rows: vec![
                row("a", (105, 0, 0, 4), Ok((100, 8))),
                row("b", (120, 2, 2, 10), Ok((100, 5))),
                row("c", (90, 3, 1, 2), Err("timeout (> 20 s)".into())),
            ],
            missing: vec![],
            triangle_version: Some("20250106".into()),
            measured: true,
        };
        let mut g = Vec::new();
        goals(&suite, &mut g);
        assert_eq!(g.len(), 3);
        // Counts: a ×1.05 met, b ×1.20 not; c has no Triangle result.
        assert_eq!(g[0].met, Some(false));
        assert!(
            g[0].measured
                .starts_with("met on 1 of 2; not on b ×1.200; range ×1.050 to ×1.200"),
            "{}",
            g[0].measured
        );
        assert!(
            g[0].measured
                .contains("Triangle gave no result on 1 of 3 inputs: timeout (> 20 s)"),
            "{}",
            g[0].measured
        );
        // Speed: a 2× faster, b 2× slower.
        assert_eq!(g[1].met, Some(false));
        assert!(
            g[1].measured.contains("not on b 2.00× slower"),
            "{}",
            g[1].measured
        );
        // Angles: c has 2 unforced triangles below the bound.
        assert_eq!(g[2].met, Some(false));
        assert!(
            g[2].measured
                .starts_with("2 of 3 inputs without an unforced angle below 30° (3 forced"),
            "{}",
            g[2].measured
        );
        assert!(
            g[2].measured.contains("unforced: c (2, smallest 12.50°)"),
            "{}",
            g[2].measured
        );
        let mut md = String::new();
        render(&mut md, &RunInfo::default(), &suite);
        assert!(
            md.contains("## Quality meshing (30° bound, against Triangle)"),
            "{md}"
        );
        assert!(md.contains("PyPI's `triangle` 20250106 package"), "{md}");
        assert!(
            md.contains("| a | 2 (1) | 100 / 100 | 100 / 100 | 105 | 100 | 1.050 | 30.20° | 0 (0; 0) | 31.00° | 0 (0) | 0e0 | 4.00 | 2.00 | 8.00 | 2.00 |"),
            "{md}"
        );
        assert!(
            md.contains("| c | 2 (1) | 100 / 100 | 100 / 100 | 90 | [1] | — |"),
            "{md}"
        );
        assert!(md.contains("[1] timeout (> 20 s)"), "{md}");
        // Not measured: nothing rendered, goals without a verdict.
        let mut md = String::new();
        render(&mut md, &RunInfo::default(), &Suite::default());
        assert!(md.is_empty());
        let mut g = Vec::new();
        goals(&Suite::default(), &mut g);
        assert!(g.iter().all(|g| g.met.is_none()), "{g:?}");
        // Without Python: the count and speed goals say why, the angle goal is still judged.
        let hint = install_hint(Path::new("/x/.venv/bin/python"));
        let suite = Suite {
            rows: vec![row("a", (105, 0, 0, 4), Err(hint.clone()))],
            measured: true,
            ..Suite::default()
        };
        let mut g = Vec::new();
        goals(&suite, &mut g);
        assert_eq!(g[0].met, None);
        assert!(
            g[0].measured
                .contains("not installed: no /x/.venv/bin/python"),
            "{}",
            g[0].measured
        );
        assert_eq!(g[2].met, Some(true), "{}", g[2].measured);
        let mut md = String::new();
        render(&mut md, &RunInfo::default(), &suite);
        assert!(md.contains(&format!("[1] {hint}")), "{md}");
    }
}
