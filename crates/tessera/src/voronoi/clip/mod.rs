//! Voronoi cells clipped to a region: [`Region`], [`Cells`], [`Cell`], [`lloyd`].
//!
//! # How the clipping stays exact
//!
//! A cell that reaches the region's boundary is clipped as a convex polygon whose vertices are
//! not coordinates but *labels*: a region corner, or the meeting point of two lines, each line
//! a region edge or the bisector of the cell's site and a Delaunay neighbour. Every
//! inside/outside decision is [`line_side`] or [`point_side`] on those labels, so it is exact,
//! and two cells that share an edge make the same decisions about it. Only at the end is each
//! vertex given coordinates, through a canonical key (a Voronoi vertex, a region corner, or
//! "bisector of sites a, b crossing region edge i–j", checked exactly against the first two so
//! that one point never gets two keys): both cells computing a shared vertex get the same key,
//! hence bit-identical coordinates and one index in [`Cells::vertices`].
//!
//! A convex region clips each cell directly (cells strictly inside keep their Delaunay vertex
//! cycle untouched). A general polygon (holes allowed) first sorts the bounded cells on a grid
//! of its bounding box whose cells the boundary may touch are marked (every rounding of the
//! marking bounded, so the marks cover the exact boundary; see `grid.rs`): a cell whose box
//! (its rounded vertices grown by their error bounds, so containing the exact cell) covers
//! only unmarked grid cells lies in one boundary-free connected set, wholly inside the region
//! or wholly outside, which one exact ray-crossing test per connected set decides. Inside, it
//! keeps its vertex cycle; outside, it is empty. Only the others — cells the boundary may
//! cross, and unbounded ones — are clipped exactly: the region is triangulated exactly, each
//! triangle clips the cells it meets (found by a walk over the Delaunay graph, which passes
//! through cells kept whole without clipping them), and the pieces of one cell are glued back
//! along the triangulation's diagonals by cancelling opposite edges; what remains is traced
//! into parts and holes. The sorting only ever says "inside" or "outside" when that is
//! certain, so the cells are those of clipping every cell, vertex for vertex (the tests
//! compare the two).

mod builder;
mod cells;
mod convex;
mod labels;
mod polygon;
mod region;

pub(crate) use cells::ring_moments;
pub use cells::{Cell, Cells};
pub use region::Region;

use crate::voronoi::diagram::{Threads, Voronoi};
use convex::convex_cells;
use polygon::polygon_cells;
/// The cells clipped to `region`, with only the clip points as vertices: see
/// [`Cells::with_vertices`].
pub(super) fn cells(vor: &Voronoi, region: &Region, threads: Threads) -> Cells {
    cells_with(vor, region, true, threads)
}

/// [`cells`] with every cell of a polygon region clipped (no fast path): the tests' oracle.
pub(super) fn cells_all_clipped(vor: &Voronoi, region: &Region) -> Cells {
    cells_with(vor, region, false, Threads::One)
}

/// [`cells`], with or without the polygon fast path (`fast`).
pub(super) fn cells_with(vor: &Voronoi, region: &Region, fast: bool, threads: Threads) -> Cells {
    if region.is_convex() {
        convex_cells(vor, &region.points, threads).cells
    } else {
        polygon_cells(vor, region, fast, threads).cells
    }
}

/// How many cells a polygon region's fast path finds inside, outside, and to clip.
pub(super) fn polygon_sides(vor: &Voronoi, region: &Region) -> [usize; 3] {
    if region.is_convex() {
        return [0; 3];
    }
    match polygon_cells(vor, region, true, Threads::One).inside {
        Some(inside) => inside.sides,
        None => [0, 0, vor.points.len()],
    }
}
