//! delaunator 1: `triangulate` (sweep-hull).

use crate::{Kind, Peer, Run};
use delaunator::Point;

/// `delaunator::triangulate`.
pub(super) struct Delaunator;

impl Peer<2> for Delaunator {
    fn id(&self) -> &'static str {
        "delaunator"
    }
    fn name(&self) -> &'static str {
        "delaunator triangulate"
    }
    fn kind(&self) -> Kind {
        Kind::Peer
    }
    fn may_hang(&self, dist: &str) -> bool {
        // Its sweep keeps every point of a circle on the advancing hull: quadratic.
        dist == "circle"
    }
    fn prepare<'a>(&'a self, points: &'a [[f64; 2]]) -> Run<'a> {
        let pts: Vec<Point> = points.iter().map(|&[x, y]| Point { x, y }).collect();
        Box::new(move || {
            super::guarded(self.name(), || {
                delaunator::triangulate(&pts).triangles.len() / 3
            })
        })
    }
}
