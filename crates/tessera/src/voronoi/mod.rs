//! The Voronoi diagram as the dual of the exact Delaunay triangulation, and what it gives.
//!
//! * [`Voronoi`]: vertices (circumcentres, one per cocircular group), edges (segments, rays,
//!   lines), and cells clipped to a [`Region`] — a rectangle, a convex polygon, or a simple
//!   polygon with holes — as [`Cells`] that share their vertices exactly; [`lloyd`] relaxation.
//! * [`Sites`]: nearest-site queries, point location in the Voronoi diagram by a walk on the
//!   Delaunay graph.

mod clip;
mod diagram;
mod grid;
mod lloyd;
mod nearest;

pub(crate) use clip::ring_moments;
pub use clip::{Cell, Cells, Region};
pub use diagram::{Edge, EdgeKind, Voronoi};
pub use lloyd::lloyd;
pub use nearest::Sites;
