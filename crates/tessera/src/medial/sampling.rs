//! Boundary samples: the rings walked at the chosen spacing, or their vertices.

use super::{Sampling, MAX_SAMPLES};
use crate::{Error, Point2};

/// A boundary sample; `corner` marks ring vertices (split next to them on shells).
#[derive(Clone, Copy, Debug)]
pub(super) struct Sample {
    pub(super) p: Point2,
    pub(super) corner: bool,
}

/// Linear interpolation that cannot overflow for finite end points.
pub(super) fn lerp(a: Point2, b: Point2, t: f64) -> Point2 {
    [a[0] * (1.0 - t) + b[0] * t, a[1] * (1.0 - t) + b[1] * t]
}

/// Length without overflow for spans up to 2·f64::MAX.
pub(super) fn length(a: Point2, b: Point2) -> f64 {
    2.0 * (a[0] * 0.5 - b[0] * 0.5).hypot(a[1] * 0.5 - b[1] * 0.5)
}

pub(super) fn sample(rings: &[Vec<Point2>], sampling: Sampling) -> Result<Vec<Vec<Sample>>, Error> {
    let too_many = |n: f64| {
        Error::InvalidArgument {
        what: format!(
            "the spacing gives about {n:.3e} boundary samples, more than {MAX_SAMPLES}; use a larger spacing"
        ),
    }
    };
    let spacing = match sampling {
        Sampling::Vertices => None,
        Sampling::Spacing(s) => Some(s),
    };
    let mut total = 0.0;
    let mut pieces: Vec<Vec<usize>> = Vec::with_capacity(rings.len());
    for r in rings {
        let mut per = Vec::with_capacity(r.len());
        for (i, &a) in r.iter().enumerate() {
            let b = r[(i + 1) % r.len()];
            let k = spacing.map_or(1.0, |s| (length(a, b) / s).ceil().max(1.0));
            total += k;
            if total > MAX_SAMPLES as f64 {
                return Err(too_many(total));
            }
            per.push(k as usize);
        }
        pieces.push(per);
    }
    Ok(rings
        .iter()
        .zip(&pieces)
        .map(|(r, per)| {
            let mut out = Vec::new();
            for (i, &a) in r.iter().enumerate() {
                let b = r[(i + 1) % r.len()];
                out.push(Sample { p: a, corner: true });
                let k = per[i];
                for j in 1..k {
                    out.push(Sample {
                        p: lerp(a, b, j as f64 / k as f64),
                        corner: false,
                    });
                }
            }
            out
        })
        .collect())
}

/// The point that splits the boundary piece `a → b`, or `None` when no float lies strictly
/// between them.
pub(super) fn split_point(a: Sample, b: Sample) -> Option<Point2> {
    let m = if a.corner != b.corner {
        // Concentric shells: the power of two in (L/3, 2L/3] as the distance from the corner.
        let (c, o) = if a.corner { (a.p, b.p) } else { (b.p, a.p) };
        let l = length(c, o);
        let d = (2.0 * l / 3.0).log2().floor().exp2();
        let t = d / l;
        if t.is_finite() && t > 0.0 && t < 1.0 {
            lerp(c, o, t)
        } else {
            lerp(a.p, b.p, 0.5)
        }
    } else {
        lerp(a.p, b.p, 0.5)
    };
    (m != a.p && m != b.p && m[0].is_finite() && m[1].is_finite()).then_some(m)
}
