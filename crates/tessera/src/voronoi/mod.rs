//! The Voronoi diagram as the dual of the exact Delaunay triangulation, and what it gives.
//!
//! So far: nearest-site queries ([`Sites`]), point location in the Voronoi diagram by a walk
//! on the Delaunay graph.

mod nearest;

pub use nearest::Sites;
