//! Each site's record keeps its neighbours' positions as offsets rounded to 8 bits, so that a
//! search can bound a neighbour's distance from the query without reading the neighbour's
//! own record: neighbours certainly too far are dropped unread, and only the others (the
//! ones a search expands, or whose exact distance decides something) cost a memory read.
//! The bounds only ever drop a site that is certainly too far; every answer is still
//! decided on exact distances.
//!
//! # The rounding and its bound
//!
//! For a site v with neighbours u, the record stores a power of two s = 2^e with
//! 127·s ≥ every |fl(u − v)| coordinate, and o = round(fl(u − v) / s) as two `i8`. Then
//! per coordinate |o·s − (u − v)| ≤ s/2 + 2⁻⁵³·|u − v| < 0.5001·s (the difference rounds
//! once, the division by s is exact, the rounding to an integer errs by at most a half).
//! For a query q, with d = fl(q − v) (error ≤ 2⁻⁵³|q − v|) and a = fl(d − o·s) (o·s is
//! exact; error ≤ 2⁻⁵³|a|), q − u = a + (errors), each coordinate's error below
//! 0.5002·s + 2⁻⁵²·|d|, so |(q − u) − a| ≤ E = 1.1·s + 2⁻⁵⁰·(|d_x| + |d_y|) with room to
//! spare. |a| itself is computed as r = √fl(a_x² + a_y²) within a relative 2⁻⁵¹ (plus
//! 2⁻⁵³⁶ where squares underflow), so |q − u| lies in [r(1 − 2⁻⁴⁶) − E', r(1 + 2⁻⁴⁶) + E']
//! with E' = E(1 + 2⁻⁵⁰) + 2⁻⁵⁰⁰, and squaring the ends with one more rounding covered
//! gives bounds on |q − u|². A NaN or an infinity anywhere (overflowing differences, a
//! non-finite query) gives the bounds [0, ∞): nothing is dropped. A site whose exponent
//! does not fit an `i8` (neighbours farther than about 10⁴⁰ or nearer than 10⁻³⁷) is
//! marked [`NONE`] and gets the same bounds.

use crate::Point2;

/// The exponent of a site without usable offsets.
pub(super) const NONE: i8 = i8::MIN;

/// The exponent e (s = 2^e) for a site whose neighbours lie at the rounded offsets
/// `offsets`, or [`NONE`] when no `i8` exponent fits (or an offset is not finite).
pub(super) fn exponent(offsets: impl Iterator<Item = Point2>) -> i8 {
    let mut m = 0.0f64;
    for o in offsets {
        m = m.max(o[0].abs()).max(o[1].abs());
    }
    if !m.is_finite() || m < f64::MIN_POSITIVE {
        return NONE;
    }
    // m = 1.f · 2^b: 127 · 2^(b−6) ≥ m unless the fraction is past 127/64 − 1; then b − 5.
    // One less never fits: 127 · 2^(b−7) < 2^b ≤ m.
    let b = ((m.to_bits() >> 52) & 0x7ff) as i32 - 1023;
    let mut e = b - 6;
    if 127.0 * pow2(e) < m {
        e += 1;
    }
    if (-127..=127).contains(&e) {
        e as i8
    } else {
        NONE
    }
}

/// 2^e for e within ±1022 (a normal number, exact).
fn pow2(e: i32) -> f64 {
    f64::from_bits(((e.clamp(-1022, 1023) + 1023) as u64) << 52)
}

/// The offset `o` (a rounded difference of two sites) in units of 2^`e`, rounded to the
/// nearest integer; `e` from [`exponent`] of a set holding `o`.
pub(super) fn quantize(o: Point2, e: i8) -> [i8; 2] {
    if e == NONE {
        return [0, 0];
    }
    let s = pow2(i32::from(e));
    // |o / s| ≤ 127, so the rounded value fits; rounding half away from zero by a
    // truncating conversion (no libm call), within 0.5 + 2⁻⁴⁵ of o / s.
    o.map(|c| {
        let t = c / s;
        (t + 0.5f64.copysign(t)) as i8
    })
}

/// The view of one site's neighbours from a query: bounds on their squared distances from
/// their offsets alone.
#[derive(Clone, Copy, Debug)]
pub(super) struct View {
    /// fl(q − v).
    d: Point2,
    /// The offsets' unit.
    s: f64,
    /// E': the bound on |(q − u) − a|, plus the room for the rounding of |a|.
    e: f64,
}

impl View {
    /// The view from `q` of the neighbours of the site at `at` with exponent `exp`.
    #[inline]
    pub(super) fn new(q: Point2, at: Point2, exp: i8) -> View {
        let d = [q[0] - at[0], q[1] - at[1]];
        if exp == NONE {
            return View {
                d,
                s: 0.0,
                e: f64::INFINITY,
            };
        }
        let s = pow2(i32::from(exp));
        let e = 1.1 * s + (d[0].abs() + d[1].abs()) * TINY_50;
        View {
            d,
            s,
            e: e + e * TINY_50 + TINY_500,
        }
    }

    /// Lower and upper bounds on the exact squared distance from the query to the
    /// neighbour at offset `o`: always `lo ≤ |q − u|² ≤ hi`, `lo` finite and `hi` possibly
    /// infinite.
    #[inline]
    pub(super) fn bounds(&self, o: [i8; 2]) -> (f64, f64) {
        let ax = self.d[0] - f64::from(o[0]) * self.s;
        let ay = self.d[1] - f64::from(o[1]) * self.s;
        let r = (ax * ax + ay * ay).sqrt();
        let lo_d = r - r * TINY_46 - self.e;
        let hi_d = r + r * TINY_46 + self.e;
        // NaN (an overflow, a NaN query) compares false: [0, ∞).
        let lo = if lo_d > 0.0 {
            let l = lo_d * lo_d;
            l - l * TINY_50
        } else {
            0.0
        };
        let h = hi_d * hi_d;
        let hi = h + h * TINY_50;
        (lo, if hi.is_nan() { f64::INFINITY } else { hi })
    }
}

const TINY_46: f64 = 1.0 / (1u64 << 46) as f64;
const TINY_50: f64 = 1.0 / (1u64 << 50) as f64;
/// 2⁻⁵⁰⁰: covers the absolute error of squares that underflow.
const TINY_500: f64 = {
    let t = 1.0 / (1u128 << 100) as f64;
    t * t * t * t * t
};

#[cfg(test)]
mod tests {
    use super::*;

    /// Brute check of the bounds against exact squared distances (computed in i128 on an
    /// integer grid scaled by a power of two, where every coordinate is exact).
    #[test]
    fn bounds_hold_at_every_scale() {
        let mut x = 0x2545_f491_4f6c_dd1du64;
        let mut next = |m: i64| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x % (2 * m as u64 + 1)) as i64 - m
        };
        let mut tight = 0;
        for scale_exp in [-500, -300, -140, -40, -1, 0, 5, 60, 120, 200, 450] {
            let unit = 2f64.powi(scale_exp);
            for _ in 0..2000 {
                let v = [next(1 << 20), next(1 << 20)];
                let us: Vec<[i64; 2]> = (0..6)
                    .map(|_| [v[0] + next(1 << 12), v[1] + next(1 << 12)])
                    .collect();
                let q = [v[0] + next(1 << 14), v[1] + next(1 << 14)];
                let f = |p: [i64; 2]| [p[0] as f64 * unit, p[1] as f64 * unit];
                let offsets: Vec<Point2> = us
                    .iter()
                    .map(|&u| [f(u)[0] - f(v)[0], f(u)[1] - f(v)[1]])
                    .collect();
                let e = exponent(offsets.iter().copied());
                let view = View::new(f(q), f(v), e);
                for (u, &o) in us.iter().zip(&offsets) {
                    let (lo, hi) = view.bounds(quantize(o, e));
                    let (dx, dy) = ((q[0] - u[0]) as i128, (q[1] - u[1]) as i128);
                    // The exact squared distance in units², compared in f64 after scaling
                    // (exact: the integer is below 2^53 and the scale a power of two).
                    let exact = (dx * dx + dy * dy) as f64 * unit * unit;
                    if exact.is_finite() && exact > 0.0 && exact >= f64::MIN_POSITIVE {
                        assert!(
                            lo <= exact && exact <= hi,
                            "{lo} {exact} {hi} at 2^{scale_exp}"
                        );
                        // Bounds within 10 % of the distance: tight enough to drop sites.
                        tight += usize::from(lo > 0.9 * exact && hi < 1.1 * exact);
                    }
                }
            }
        }
        // Six of the eleven scales have offsets an i8 exponent fits, most bounds tight.
        assert!(tight > 50_000, "{tight}");
    }

    #[test]
    fn degenerate_views_drop_nothing() {
        let view = View::new([f64::NAN, 0.0], [0.0, 0.0], 3);
        assert_eq!(view.bounds([5, 5]), (0.0, f64::INFINITY));
        let view = View::new([f64::MAX, 0.0], [-f64::MAX, 0.0], 0);
        assert_eq!(view.bounds([1, 0]).0, 0.0);
        let view = View::new([1.0, 0.0], [0.0, 0.0], NONE);
        assert_eq!(view.bounds([1, 0]), (0.0, f64::INFINITY));
        assert_eq!(exponent([[f64::INFINITY, 0.0]].into_iter()), NONE);
        assert_eq!(exponent([[1e300, 0.0]].into_iter()), NONE);
        assert_eq!(exponent([[127.0, -3.0]].into_iter()), 0);
        assert_eq!(exponent([[127.5, 0.0]].into_iter()), 1);
        assert_eq!(quantize([127.0, -126.6], 0), [127, -127]);
    }
}
