//! The memory-bandwidth floor: one pass over the points computing their bounding box, the
//! least work any hull algorithm must do.

use crate::{Kind, Peer, Run};

/// One pass over `D`-dimensional points (bounding box).
pub(super) struct Floor<const D: usize>;

impl<const D: usize> Peer<D> for Floor<D> {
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
            std::hint::black_box(bbox(points));
            Ok(points.len())
        })
    }
}

/// The bounding box, with `LANES` independent accumulators so that the loop is limited by
/// memory bandwidth rather than by the latency of one chain of comparisons. Plain `<`
/// selects (not `f64::min`, whose NaN rule blocks vectorisation) keep it a fair floor.
fn bbox<const D: usize>(points: &[[f64; D]]) -> ([f64; D], [f64; D]) {
    const LANES: usize = 8;
    let mut lo = [[f64::INFINITY; D]; LANES];
    let mut hi = [[f64::NEG_INFINITY; D]; LANES];
    let chunks = points.chunks_exact(LANES);
    let rest = chunks.remainder();
    for chunk in chunks {
        for j in 0..LANES {
            for k in 0..D {
                let c = chunk[j][k];
                lo[j][k] = if c < lo[j][k] { c } else { lo[j][k] };
                hi[j][k] = if c > hi[j][k] { c } else { hi[j][k] };
            }
        }
    }
    for (j, p) in rest.iter().enumerate() {
        for k in 0..D {
            lo[j][k] = if p[k] < lo[j][k] { p[k] } else { lo[j][k] };
            hi[j][k] = if p[k] > hi[j][k] { p[k] } else { hi[j][k] };
        }
    }
    let mut out = (lo[0], hi[0]);
    for j in 1..LANES {
        for k in 0..D {
            out.0[k] = out.0[k].min(lo[j][k]);
            out.1[k] = out.1[k].max(hi[j][k]);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn bbox_of_every_remainder_length() {
        for n in 1..20 {
            let pts: Vec<[f64; 2]> = (0..n).map(|i| [i as f64, -(i as f64)]).collect();
            let m = (n - 1) as f64;
            assert_eq!(super::bbox(&pts), ([0.0, -m], [m, 0.0]));
        }
    }
}
