//! The crate-internal door to the Delaunay build for consumers that read the coordinates of
//! every triangle or edge (the Voronoi vertices, the EMST's edge lengths): the triangulation
//! over the points in insertion order (spatial order), before its vertices are renamed to
//! input indices. Reading coordinates through [`Local::pts`] walks memory in spatial order
//! instead of at random through the input indices. Nothing else of the builder is visible
//! outside `delaunay`: use [`triangulate_local`] and the fields of [`Local`], never the
//! builder's types.

use super::{build, check};
use crate::{Error, Point2, Triangulation};

/// [`triangulate`] before the renaming to input indices (see [`Local`]), with its checks.
pub(crate) fn triangulate_local(points: &[Point2]) -> Result<Built, Error> {
    check(points)?;
    Ok(build(points, None))
}

/// The Delaunay triangulation over the points in insertion order (Hilbert order within the
/// rounds), before its vertices are renamed to input indices: consumers that read the
/// coordinates of every triangle or edge (Voronoi vertices, the EMST's edge lengths) read
/// them here from memory in spatial order instead of at random through the input indices.
pub(crate) struct Local {
    /// The coordinates of local vertex `v`: `points[order[v]]`.
    pub(crate) pts: Vec<Point2>,
    /// Local vertex → input index (for duplicates, the kept copy: the smallest index).
    pub(crate) order: Vec<u32>,
    /// Counter-clockwise triangles over local vertices, no ghosts.
    pub(crate) tri: Vec<[u32; 3]>,
    /// Half-edge twins as in [`Triangulation::halfedges`].
    pub(crate) twin: Vec<u32>,
    /// The hull in input indices, from the lowest point, as in [`Triangulation::hull`].
    pub(crate) hull: Vec<u32>,
    /// As [`Triangulation::duplicates`] (input indices).
    pub(crate) duplicates: Vec<[u32; 2]>,
}

/// What [`build`] gives: triangles over local vertices, or the all-collinear case, which has
/// no triangles and is built in input indices directly.
pub(crate) enum Built {
    Local(Local),
    Collinear(Triangulation),
}

impl Local {
    /// The shared [`Triangulation`] in input indices (the triangle order is kept).
    pub(crate) fn into_triangulation(self, num_points: usize) -> Triangulation {
        let Local {
            pts,
            order,
            mut tri,
            twin,
            hull,
            duplicates,
        } = self;
        drop(pts);
        for t in tri.iter_mut() {
            *t = t.map(|i| order[i as usize]);
        }
        Triangulation::from_parts(num_points, tri, twin, hull, duplicates)
    }
}
