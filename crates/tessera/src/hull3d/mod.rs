//! 3D convex hulls.
//!
//! PRELIMINARY API SKELETON (issue 2): the algorithms are being written.

use crate::{input, Error, Point3};

/// A 3D convex hull: triangles wound counter-clockwise seen from outside.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Hull3 {
    pub(crate) faces: Vec<[u32; 3]>,
    pub(crate) vertices: Vec<u32>,
}

impl Hull3 {
    /// The triangular faces, counter-clockwise seen from outside.
    pub fn faces(&self) -> &[[u32; 3]] {
        &self.faces
    }
    /// The hull vertices (extreme points), ascending.
    pub fn vertices(&self) -> &[u32] {
        &self.vertices
    }
}

/// The convex hull of 3D points.
///
/// # Errors
/// [`Error::Degenerate`] for flat input.
pub fn convex_hull(points: &[Point3]) -> Result<Hull3, Error> {
    input::check_points(points)?;
    Err(Error::Degenerate {
        what: "3d hull not yet available",
    })
}
