//! parry (f64 builds): `transformation::convex_hull` in 2D and 3D.

use crate::{Kind, Peer, Run};

/// `parry2d_f64::transformation::convex_hull_idx`.
pub(super) struct Parry2;

impl Peer<2> for Parry2 {
    fn id(&self) -> &'static str {
        "parry2d"
    }
    fn name(&self) -> &'static str {
        "parry2d-f64 convex_hull"
    }
    fn kind(&self) -> Kind {
        Kind::Peer
    }
    fn may_hang(&self, dist: &str) -> bool {
        // Grows faster than n log n when every point is on the hull.
        dist == "circle"
    }
    fn prepare<'a>(&'a self, points: &'a [[f64; 2]]) -> Run<'a> {
        use parry2d_f64::math::Vector;
        let pts: Vec<Vector> = points.iter().map(|&[x, y]| Vector::new(x, y)).collect();
        Box::new(move || {
            super::guarded(self.name(), || {
                parry2d_f64::transformation::convex_hull_idx(&pts).len()
            })
        })
    }
}

/// `parry3d_f64::transformation::try_convex_hull`.
pub(super) struct Parry3;

impl Peer<3> for Parry3 {
    fn id(&self) -> &'static str {
        "parry3d"
    }
    fn name(&self) -> &'static str {
        "parry3d-f64 convex_hull"
    }
    fn kind(&self) -> Kind {
        Kind::Peer
    }
    fn may_hang(&self, _dist: &str) -> bool {
        // Quadratic behaviour on spheres: all points on the hull.
        true
    }
    fn prepare<'a>(&'a self, points: &'a [[f64; 3]]) -> Run<'a> {
        use parry3d_f64::math::Vector;
        let pts: Vec<Vector> = points
            .iter()
            .map(|&[x, y, z]| Vector::new(x, y, z))
            .collect();
        Box::new(move || {
            super::guarded(self.name(), || {
                parry3d_f64::transformation::try_convex_hull(&pts)
                    .map(|(_, faces)| super::distinct_vertices(&faces))
                    .map_err(|e| format!("parry3d: {e:?}"))
            })?
        })
    }
}
