//! The memory-bandwidth floor: one pass over the points computing their bounding box, the
//! least work any hull algorithm must do.

use crate::{HullPeer, Kind, Run};

/// One pass over `D`-dimensional points (bounding box).
pub(super) struct Floor<const D: usize>;

impl<const D: usize> HullPeer<D> for Floor<D> {
    fn id(&self) -> &'static str {
        "floor"
    }
    fn name(&self) -> &'static str {
        "floor: one pass (bbox)"
    }
    fn kind(&self) -> Kind {
        Kind::Floor
    }
    fn may_hang(&self, _dist: &str) -> bool {
        false
    }
    fn prepare<'a>(&'a self, points: &'a [[f64; D]]) -> Run<'a> {
        Box::new(move || {
            let mut lo = [f64::INFINITY; D];
            let mut hi = [f64::NEG_INFINITY; D];
            for p in points {
                for k in 0..D {
                    lo[k] = lo[k].min(p[k]);
                    hi[k] = hi[k].max(p[k]);
                }
            }
            // black_box keeps the optimiser from dropping the pass whose result is unused.
            std::hint::black_box((lo, hi));
            Ok(points.len())
        })
    }
}
