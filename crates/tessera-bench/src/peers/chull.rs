//! The `chull` crate: an n-dimensional quickhull over `Vec<f64>` points with a distance
//! threshold.

use crate::{Kind, Peer, Run};

/// `chull::ConvexHull::try_new` with the threshold its README uses (`200 ε`).
pub(super) struct Chull;

impl Peer<3> for Chull {
    fn id(&self) -> &'static str {
        "chull"
    }
    fn name(&self) -> &'static str {
        "chull ConvexHull"
    }
    fn kind(&self) -> Kind {
        Kind::Peer
    }
    fn may_hang(&self, _dist: &str) -> bool {
        true
    }
    fn prepare<'a>(&'a self, points: &'a [[f64; 3]]) -> Run<'a> {
        let pts: Vec<Vec<f64>> = points.iter().map(|p| p.to_vec()).collect();
        Box::new(move || {
            super::guarded(self.name(), || {
                chull::ConvexHull::try_new(&pts, f64::EPSILON * 200.0, None)
                    .map(|hull| hull.points.len())
                    .map_err(|e| format!("chull: {e}"))
            })?
        })
    }
}
