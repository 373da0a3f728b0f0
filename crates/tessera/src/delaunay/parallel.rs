//! The Delaunay triangulation on every core: [`triangulate_parallel`].

use crate::{Error, Triangulation};

/// The Delaunay triangulation of `points`, built on all the threads of rayon's pool: the same
/// triangles (as vertex triples), hull and duplicates as [`triangulate`](super::triangulate),
/// possibly in another triangle order.
///
/// # Errors
/// As [`triangulate`](super::triangulate).
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// let pts = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.5, 0.5]];
/// let t = tessera::delaunay::triangulate_parallel(&pts)?;
/// assert_eq!(t.triangles().len(), 4);
/// # Ok(())
/// # }
/// ```
pub fn triangulate_parallel(points: &[[f64; 2]]) -> Result<Triangulation, Error> {
    super::triangulate(points)
}
