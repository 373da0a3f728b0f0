//! The `quickhull` crate (glam f32 vectors): `ConvexHull2d` and `ConvexTriangleMesh`.
//!
//! The conversion to f32 loses precision: hull sizes may differ from the exact ones, and the
//! report shows where.

use crate::{Kind, Peer, Run};
use glam::{Vec2, Vec3A};

/// `quickhull::ConvexHull2d::from_points`.
pub(super) struct Quickhull2;

impl Peer<2> for Quickhull2 {
    fn id(&self) -> &'static str {
        "quickhull2d"
    }
    fn name(&self) -> &'static str {
        "quickhull ConvexHull2d (f32)"
    }
    fn kind(&self) -> Kind {
        Kind::Peer
    }
    fn may_hang(&self, _dist: &str) -> bool {
        false
    }
    fn prepare<'a>(&'a self, points: &'a [[f64; 2]]) -> Run<'a> {
        let pts: Vec<Vec2> = points
            .iter()
            .map(|&[x, y]| Vec2::new(x as f32, y as f32))
            .collect();
        Box::new(move || {
            super::guarded(self.name(), || {
                quickhull::ConvexHull2d::from_points(&pts).vertices().len()
            })
        })
    }
}

/// `quickhull::ConvexTriangleMesh::try_from_points` (triangulated hull, no face merging).
pub(super) struct Quickhull3;

impl Peer<3> for Quickhull3 {
    fn id(&self) -> &'static str {
        "quickhull3d"
    }
    fn name(&self) -> &'static str {
        "quickhull ConvexTriangleMesh (f32)"
    }
    fn kind(&self) -> Kind {
        Kind::Peer
    }
    fn may_hang(&self, _dist: &str) -> bool {
        true
    }
    fn prepare<'a>(&'a self, points: &'a [[f64; 3]]) -> Run<'a> {
        let pts: Vec<Vec3A> = points
            .iter()
            .map(|&[x, y, z]| Vec3A::new(x as f32, y as f32, z as f32))
            .collect();
        Box::new(move || {
            super::guarded(self.name(), || {
                quickhull::ConvexTriangleMesh::try_from_points(&pts, None)
                    .map(|mesh| mesh.vertices().len())
                    .map_err(|e| format!("quickhull: {e:?}"))
            })?
        })
    }
}
