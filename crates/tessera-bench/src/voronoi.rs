//! The Voronoi suite: cells of n uniform sites clipped to their box, against the peers'
//! nearest equivalents — delaunator's triangulation plus one circumcentre per triangle
//! (**computed in the bench crate**, unclipped: the Voronoi vertices without cells), and spade's
//! Voronoi edges (`undirected_voronoi_edges`, both ends' positions). Tessera does more: it
//! assembles every cell as a polygon and clips those that cross the box exactly.
//!
//! ```
//! let points = tessera_bench::Dist2::Uniform.points(1000, 1);
//! for col in tessera_bench::voronoi::columns() {
//!     assert!((col.run)(&points).expect("1000 uniform points") > 0);
//! }
//! ```

use crate::timing::{self, Policy, Sample};
use tessera::voronoi::{Region, Voronoi};

/// One column: points to a count (cells, vertices or edges: what the column built).
pub struct Column {
    /// Stable identifier (used by the goal).
    pub id: &'static str,
    /// The name shown in the report.
    pub name: &'static str,
    /// The work; returns its count.
    pub run: fn(&[[f64; 2]]) -> Result<usize, String>,
}

/// The columns, tessera first.
pub fn columns() -> Vec<Column> {
    vec![
        Column {
            id: "tessera-cells",
            name: "tessera Voronoi cells clipped to the box (one thread)",
            run: |p| crate::proximity::one_thread(|| tessera_cells(p, false))?,
        },
        Column {
            id: "tessera-cells-parallel",
            name: "tessera, same, every core (triangulate_parallel, parallel cells)",
            run: |p| tessera_cells(p, true),
        },
        Column {
            id: "delaunator-circumcentres",
            name: "delaunator triangulate + circumcentres (bench crate), unclipped",
            run: delaunator_centres,
        },
        Column {
            id: "spade-voronoi-edges",
            name: "spade bulk_load + undirected_voronoi_edges positions",
            run: spade_edges,
        },
    ]
}

fn bbox(points: &[[f64; 2]]) -> ([f64; 2], [f64; 2]) {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in points {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

fn tessera_cells(points: &[[f64; 2]], parallel: bool) -> Result<usize, String> {
    let (lo, hi) = bbox(points);
    let region = Region::rect(lo, hi).map_err(|e| e.to_string())?;
    // `into_cells`: the diagram's vertex array becomes the cells' (no copy).
    let vor = if parallel {
        let tri = tessera::delaunay::triangulate_parallel(points).map_err(|e| e.to_string())?;
        Voronoi::from_triangulation(points, tri)
    } else {
        Voronoi::new(points)
    }
    .map_err(|e| e.to_string())?;
    let cells = vor.into_cells(&region);
    Ok(cells.iter().filter(|c| !c.is_empty()).count())
}

fn delaunator_centres(points: &[[f64; 2]]) -> Result<usize, String> {
    let pts: Vec<delaunator::Point> = points
        .iter()
        .map(|&[x, y]| delaunator::Point { x, y })
        .collect();
    let t = crate::peers::guarded("delaunator", || delaunator::triangulate(&pts))?;
    let centres: Vec<[f64; 2]> = t
        .triangles
        .chunks_exact(3)
        .map(|tr| {
            let (a, b, c) = (&pts[tr[0]], &pts[tr[1]], &pts[tr[2]]);
            let (bx, by, cx, cy) = (b.x - a.x, b.y - a.y, c.x - a.x, c.y - a.y);
            let (b2, c2) = (bx * bx + by * by, cx * cx + cy * cy);
            let d = 0.5 / (bx * cy - by * cx);
            [a.x + (cy * b2 - by * c2) * d, a.y + (bx * c2 - cx * b2) * d]
        })
        .collect();
    Ok(centres.len())
}

fn spade_edges(points: &[[f64; 2]]) -> Result<usize, String> {
    use spade::{DelaunayTriangulation, Point2, Triangulation as _};
    let pts: Vec<Point2<f64>> = points.iter().map(|&[x, y]| Point2::new(x, y)).collect();
    let t = crate::peers::guarded("spade", || {
        DelaunayTriangulation::<Point2<f64>>::bulk_load(pts)
    })?
    .map_err(|e| format!("spade: {e:?}"))?;
    let mut ends: Vec<[f64; 2]> = Vec::with_capacity(2 * t.num_undirected_edges());
    for e in t.undirected_voronoi_edges() {
        for v in e.vertices() {
            if let Some(c) = v.position() {
                ends.push([c.x, c.y]);
            }
        }
    }
    Ok(ends.len())
}

/// The suite's measurements: per column, per size.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Suite {
    /// The sizes measured.
    pub sizes: Vec<usize>,
    /// One row per column.
    pub rows: Vec<Row>,
}

/// A column's row: (id, name, one result per size).
pub type Row = (&'static str, &'static str, Vec<Result<Sample, String>>);

impl Suite {
    /// The median of column `id` at `n`.
    pub fn median(&self, id: &str, n: usize) -> Option<std::time::Duration> {
        let k = self.sizes.iter().position(|&s| s == n)?;
        let row = self.rows.iter().find(|r| r.0 == id)?;
        row.2.get(k)?.as_ref().ok().map(|s| s.median)
    }
}

/// Measures every column on uniform points at `sizes`.
pub fn run(policy: &Policy, sizes: &[usize], points: impl Fn(usize) -> Vec<[f64; 2]>) -> Suite {
    let cols = columns();
    let mut suite = Suite {
        sizes: sizes.to_vec(),
        rows: cols.iter().map(|c| (c.id, c.name, Vec::new())).collect(),
    };
    for &n in sizes {
        let pts = points(n);
        for (k, col) in cols.iter().enumerate() {
            let cell = timing::measure(policy, &mut || (col.run)(&pts));
            match &cell {
                Ok(s) => eprintln!(
                    "voronoi n={n:<9} {:<66} {} ms ({} built)",
                    col.name,
                    crate::markdown::ms(s.median),
                    s.size
                ),
                Err(e) => eprintln!("voronoi n={n:<9} {:<66} error: {e}", col.name),
            }
            suite.rows[k].2.push(cell);
        }
    }
    suite
}

/// Renders the table under `## Voronoi cells`.
pub fn render(out: &mut String, info: &crate::markdown::RunInfo, suite: &Suite) {
    use std::fmt::Write as _;
    if suite.sizes.is_empty() {
        return;
    }
    let _ = writeln!(out, "## Voronoi cells\n");
    let _ = writeln!(
        out,
        "Uniform sites; tessera builds every cell clipped exactly to the sites' bounding box \
         (`Voronoi::new(..).into_cells(&Region::rect(..))`; on every core \
         `from_triangulation(triangulate_parallel(..))`; cells sharing their vertices), the \
         peers only the Voronoi vertices (delaunator: one circumcentre per triangle, computed \
         in the bench crate) or spade's Voronoi edges with both ends' \
         positions — less work, unclipped. Cells: median ms, ratio to tessera's one-thread \
         column; the count is what each built (non-empty cells, circumcentres, edge ends).\n"
    );
    let _ = writeln!(
        out,
        "`{}`\n",
        crate::markdown::reproduce(info, "--only voronoi")
    );
    let mut header = String::from("| implementation |");
    let mut rule = String::from("|---|");
    for &n in &suite.sizes {
        let _ = write!(header, " n = {} |", crate::markdown::size_label(n));
        rule.push_str("---:|");
    }
    let _ = writeln!(out, "{header}\n{rule}");
    let base = suite.rows.first();
    for (_, name, cells) in &suite.rows {
        let mut line = format!("| {name} |");
        for (c, cell) in cells.iter().enumerate() {
            let reference = base.and_then(|b| b.2.get(c)).and_then(|r| r.as_ref().ok());
            match cell {
                Ok(s) => {
                    let ratio = reference
                        .map(|r| s.median.as_secs_f64() / r.median.as_secs_f64().max(1e-12))
                        .map_or(String::new(), |r| format!(" ×{r:.2}"));
                    let _ = write!(
                        line,
                        " {}{ratio} ({}) |",
                        crate::markdown::ms(s.median),
                        s.size
                    );
                }
                Err(e) => {
                    let _ = write!(line, " error: {} |", e.replace('|', "/"));
                }
            }
        }
        let _ = writeln!(out, "{line}");
    }
    out.push('\n');
}
