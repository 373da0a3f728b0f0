//! The exponent window in which Shewchuk's expansion arithmetic is exact, and the power-of-two
//! shift that moves a call's coordinates into it.
//!
//! Expansion arithmetic (two-sum, Dekker's two-product) is exact as long as no operation
//! overflows and no non-zero result is subnormal. Let every coordinate of a call be an integer
//! multiple of 2^q (2^q the smallest ulp among them) and smaller than 2^(t+1) in magnitude. Differences
//! are multiples of 2^q below 2^(t+2); every exact intermediate of polynomial degree j, and every
//! rounded value or splitting half derived from such intermediates, is a multiple of 2^(jq), so
//! it is either zero or at least 2^(jq); and its magnitude is below a small constant times
//! 2^(j(t+2)). For a predicate of degree k it is therefore enough that
//! `k·q ≥ -900` (everything non-zero stays above 2^-900, and even the adaptive stages' smallest
//! error bounds, about 2^-110 times a non-zero permanent, stay above 2^-1010, in the normal
//! range where they are computed with relative rounding error only) and
//! `k·(t+2) ≤ 940` (magnitudes stay below 2^940, leaving 2^80 for the error-bound constants,
//! permanents of up to a hundred terms and Dekker's 2^27 splitter). Multiplying all coordinates by 2^s is exact in that
//! range and multiplies the determinant by 2^(ks) > 0, so the sign is unchanged.

use crate::point::{Point2, Point3};

/// Where a call's coordinates sit relative to the safe window.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Window {
    /// Every coordinate is zero: every determinant vanishes.
    AllZero,
    /// Multiplying every coordinate by 2^s puts the call inside the window (often s = 0).
    Shift(i32),
    /// The exponents span too many binades; only big-number arithmetic is exact here.
    Outside,
}

const LOW_LIMIT: i32 = -900;
const HIGH_LIMIT: i32 = 940;

impl Window {
    /// Classifies the coordinates of `points` for a predicate of polynomial degree `degree`.
    #[inline]
    pub(crate) fn find<const D: usize>(points: &[[f64; D]], degree: i32) -> Window {
        // Biased exponent fields only (branch-free max/min): the largest bounds every
        // magnitude, the smallest non-zero one bounds every ulp from below. A subnormal counts
        // as exponent field 1, whose ulp 2^-1074 is the subnormal grid.
        let mut top_field = 0u64;
        let mut low_field = u64::MAX;
        for p in points {
            for &x in p {
                let bits = x.to_bits() & !(1u64 << 63);
                let field = bits >> 52;
                top_field = top_field.max(field);
                let candidate = if bits == 0 { u64::MAX } else { field.max(1) };
                low_field = low_field.min(candidate);
            }
        }
        if top_field == 0x7ff {
            // NaN or infinity: no window helps; the big-number stage reads them as 0.
            return Window::Outside;
        }
        if low_field == u64::MAX {
            return Window::AllZero;
        }
        // |x| < 2^(top + 1) for every coordinate, and every coordinate is a multiple of 2^low.
        let top = top_field as i32 - 1023;
        let low = low_field as i32 - 1075;
        // k·(q + s) ≥ LOW_LIMIT and k·(t + 2 + s) ≤ HIGH_LIMIT.
        let s_min = -(-LOW_LIMIT / degree) - low;
        let s_max = HIGH_LIMIT / degree - (top + 2);
        if s_min > s_max {
            Window::Outside
        } else {
            Window::Shift(0.clamp(s_min, s_max))
        }
    }
}

/// 2^k for -1022 ≤ k ≤ 1023.
fn pow2(k: i32) -> f64 {
    debug_assert!((-1022..=1023).contains(&k));
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// `x · 2^s`, exact for the shifts `Window::find` returns (the result is normal or zero).
fn scale(x: f64, s: i32) -> f64 {
    // |s| can exceed 1022 (subnormal inputs, or values near f64::MAX); then two steps, the
    // first in the direction that cannot leave the representable range (see `Window::find`).
    if s > 1000 {
        x * pow2(1000) * pow2(s - 1000)
    } else if s < -1000 {
        x * pow2(-1000) * pow2(s + 1000)
    } else {
        x * pow2(s)
    }
}

pub(crate) fn scale2(p: Point2, s: i32) -> Point2 {
    if s == 0 {
        return p;
    }
    p.map(|x| scale(x, s))
}

pub(crate) fn scale3(p: Point3, s: i32) -> Point3 {
    if s == 0 {
        return p;
    }
    p.map(|x| scale(x, s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classification() {
        assert_eq!(Window::find(&[[0.0, -0.0]], 2), Window::AllZero);
        assert_eq!(Window::find(&[[1.0, 3.0]], 2), Window::Shift(0));
        assert_eq!(Window::find(&[[1e-300, 1e300]], 2), Window::Outside);
        assert_eq!(Window::find(&[[f64::NAN, 1.0]], 2), Window::Outside);
        let sub = f64::from_bits;
        let cases = [
            (1e-300, 3e-300, 2),
            (1e300, -7e299, 5),
            (sub(1), sub(3), 5),
            (sub(1), sub(1 << 51), 4),
            (f64::MAX, f64::MAX / 3.0, 3),
        ];
        for (x, w, degree) in cases {
            match Window::find(&[[x, w]], degree) {
                Window::Shift(s) => {
                    assert_ne!(s, 0);
                    let (y, z) = (scale(x, s), scale(w, s));
                    assert!(y.is_normal() && z.is_normal());
                    // The shift is exact: shifting back restores the input.
                    assert_eq!(scale(y, -s), x);
                    assert_eq!(scale(z, -s), w);
                }
                other => panic!("{x:e}: {other:?}"),
            }
        }
    }
}
