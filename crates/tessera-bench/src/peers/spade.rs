//! spade 2: `DelaunayTriangulation::bulk_load`.

use crate::{Kind, Once, Peer, Run};
use spade::{DelaunayTriangulation, Point2, Triangulation as _};

/// `spade::DelaunayTriangulation::<Point2<f64>>::bulk_load`.
pub(super) struct SpadeBulk;

fn bulk_load(points: Vec<Point2<f64>>) -> Result<usize, String> {
    DelaunayTriangulation::<Point2<f64>>::bulk_load(points)
        .map(|t| t.num_inner_faces())
        .map_err(|e| format!("spade: {e:?}"))
}

impl Peer<2> for SpadeBulk {
    fn id(&self) -> &'static str {
        "spade"
    }
    fn name(&self) -> &'static str {
        "spade bulk_load"
    }
    fn kind(&self) -> Kind {
        Kind::Peer
    }
    fn may_hang(&self, dist: &str) -> bool {
        // Seconds at 10^5 points on a circle, growing about quadratically.
        dist == "circle"
    }
    fn prepare<'a>(&'a self, points: &'a [[f64; 2]]) -> Run<'a> {
        let pts = to_spade(points);
        // `bulk_load` takes its points by value, so each timed call copies them (a memcpy,
        // about 1 % of the call).
        Box::new(move || super::guarded(self.name(), || bulk_load(pts.clone()))?)
    }
    fn prepare_once<'a>(&'a self, points: &'a [[f64; 2]]) -> Once<'a> {
        // Built before the measurement: the vector spade consumes is its input.
        let pts = to_spade(points);
        Box::new(move || super::guarded(self.name(), move || bulk_load(pts))?)
    }
}

fn to_spade(points: &[[f64; 2]]) -> Vec<Point2<f64>> {
    points.iter().map(|&[x, y]| Point2::new(x, y)).collect()
}
