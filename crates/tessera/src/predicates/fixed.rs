//! Exact signs in fixed-point integer arithmetic, for calls whose coordinates share a short
//! binary grid.
//!
//! Every finite `f64` is an integer times a power of two. Let 2^q be the lowest set bit among
//! the non-zero coordinates of a call and 2^t the power just above the largest magnitude. When
//! t − q ≤ 61, every coordinate is an integer multiple of 2^q below 2^61 · 2^q: dividing by 2^q
//! (which scales a determinant of degree k by 2^(−kq) > 0) turns the call into one on `i64`
//! integers, where differences take 62 bits, 2×2 minors and squared lengths 125 bits (`i128`),
//! and the incircle determinant 252 bits, summed here in a two-word integer. Nothing rounds,
//! overflows or underflows, so the sign is exact whatever the exponents are (subnormals
//! included).
//!
//! This is the common case of the exact stage in a Delaunay build: the four points of a
//! near-degenerate incircle test are neighbours (points on a circle, grids, lattices), so their
//! coordinates agree in their leading bits and the adaptive expansion stages would spend their
//! time on a sign that a few integer multiplications settle.

use crate::point::Point2;
use std::cmp::Ordering;

/// The largest span t − q (in binary orders of magnitude) the integer stage takes.
const SPAN: u64 = 61;

/// The span below which the incircle determinant fits in `i128`.
const SMALL: u64 = 29;

/// The coordinates as integers on their common grid, all below 2^span in magnitude, and that
/// span (or a bound on it); `None` when they span more than [`SPAN`] binary orders of magnitude (or one is not
/// finite).
#[inline]
fn integers<const N: usize>(coords: [f64; N]) -> Option<([i64; N], u64)> {
    // Integer lattices first: a conversion and a comparison per coordinate, no bit fiddling.
    // (The span reported is an upper bound, which is all the callers need.)
    let small = coords.map(|x| x as i64);
    let mut fits = true;
    for (&x, &i) in coords.iter().zip(&small) {
        fits &= i as f64 == x && i.unsigned_abs() < 1 << SMALL;
    }
    if fits {
        return Some((small, SMALL));
    }
    // Per coordinate: the exponent field (subnormals read as 1, the grid 2^-1074) and the
    // integer significand, so that |x| = m · 2^(field − 1075).
    let mut low = u64::MAX;
    let mut high = 0u64;
    let mut top_field = 0u64;
    let mut parts = [(0u64, 0u64, false); N];
    for (part, x) in parts.iter_mut().zip(coords) {
        let bits = x.to_bits();
        let field = (bits >> 52) & 0x7ff;
        let fraction = bits & ((1u64 << 52) - 1);
        top_field = top_field.max(field);
        let m = if field == 0 {
            fraction
        } else {
            fraction | (1u64 << 52)
        };
        let field = field.max(1);
        if m != 0 {
            // The lowest set bit is 2^(field + tz − 1075), and |x| < 2^(field + width − 1075).
            low = low.min(field + u64::from(m.trailing_zeros()));
            high = high.max(field + 64 - u64::from(m.leading_zeros()));
        }
        *part = (m, field, bits >> 63 == 1);
    }
    if low == u64::MAX {
        return Some(([0; N], 0));
    }
    if top_field == 0x7ff || high - low > SPAN {
        // Infinity or NaN, or too wide a span.
        return None;
    }
    let ints = parts.map(|(m, field, negative)| {
        if m == 0 {
            return 0;
        }
        // m · 2^(field − low) with field − low ≥ −tz(m): shift out only zero bits, then up.
        let tz = m.trailing_zeros();
        let v = ((m >> tz) << (field + u64::from(tz) - low)) as i64;
        if negative {
            -v
        } else {
            v
        }
    });
    Some((ints, high - low))
}

/// The sign of `orient2d(a, b, c)`, exact, when the coordinates share a short grid.
#[inline]
pub(super) fn orient2d(a: Point2, b: Point2, c: Point2) -> Option<Ordering> {
    let ([ax, ay, bx, by, cx, cy], _) = integers([a[0], a[1], b[0], b[1], c[0], c[1]])?;
    // Differences below 2^62, products below 2^124: i128 holds the determinant.
    let (acx, acy, bcx, bcy) = (ax - cx, ay - cy, bx - cx, by - cy);
    let det = i128::from(acx) * i128::from(bcy) - i128::from(acy) * i128::from(bcx);
    Some(det.cmp(&0))
}

/// The sign of `incircle(a, b, c, d)`, exact, when the coordinates share a short grid.
#[inline]
pub(super) fn incircle(a: Point2, b: Point2, c: Point2, d: Point2) -> Option<Ordering> {
    let ([ax, ay, bx, by, cx, cy, dx, dy], span) =
        integers([a[0], a[1], b[0], b[1], c[0], c[1], d[0], d[1]])?;
    // Differences below 2^(span + 1) (in i64), squared lengths and minors below 2^(2 span + 3),
    // the determinant below 2^(4 span + 8).
    let (adx, ady, bdx, bdy, cdx, cdy) = (ax - dx, ay - dy, bx - dx, by - dy, cx - dx, cy - dy);
    if span <= SMALL {
        // Small grids (integer lattices): minors in i64, the determinant in i128.
        let lift = |x: i64, y: i64| i128::from(x * x + y * y);
        let minor = |x0: i64, y1: i64, x1: i64, y0: i64| i128::from(x0 * y1 - x1 * y0);
        let det = lift(adx, ady) * minor(bdx, cdy, cdx, bdy)
            + lift(bdx, bdy) * minor(cdx, ady, adx, cdy)
            + lift(cdx, cdy) * minor(adx, bdy, bdx, ady);
        return Some(det.cmp(&0));
    }
    let m = |x: i64, y: i64| i128::from(x) * i128::from(y);
    let lift = |x: i64, y: i64| (m(x, x) + m(y, y)) as u128;
    let minor = |x0: i64, y1: i64, x1: i64, y0: i64| m(x0, y1) - m(x1, y0);
    let det = Wide::product(lift(adx, ady), minor(bdx, cdy, cdx, bdy))
        .add(Wide::product(lift(bdx, bdy), minor(cdx, ady, adx, cdy)))
        .add(Wide::product(lift(cdx, cdy), minor(adx, bdy, bdx, ady)));
    Some(det.sign())
}

/// A two's-complement integer of 256 bits: `high · 2^128 + low`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Wide {
    high: i128,
    low: u128,
}

impl Wide {
    /// `u · v` for `u < 2^125` and `|v| < 2^125`, exact.
    #[inline]
    fn product(u: u128, v: i128) -> Wide {
        let magnitude = v.unsigned_abs();
        let (u1, u0) = (u >> 64, u & u128::from(u64::MAX));
        let (v1, v0) = (magnitude >> 64, magnitude & u128::from(u64::MAX));
        // Each partial product is below 2^128; the middle two sum below 2^126.
        let middle = u0 * v1 + u1 * v0;
        let (low, carry) = (u0 * v0).overflowing_add(middle << 64);
        let high = (u1 * v1 + (middle >> 64) + u128::from(carry)) as i128;
        let w = Wide { high, low };
        if v < 0 {
            w.negated()
        } else {
            w
        }
    }

    #[inline]
    fn negated(self) -> Wide {
        let low = (!self.low).wrapping_add(1);
        let high = (!self.high).wrapping_add(i128::from(low == 0));
        Wide { high, low }
    }

    /// The sum; exact while it stays below 2^255 in magnitude (here below 2^252).
    #[inline]
    fn add(self, other: Wide) -> Wide {
        let (low, carry) = self.low.overflowing_add(other.low);
        Wide {
            high: self
                .high
                .wrapping_add(other.high)
                .wrapping_add(i128::from(carry)),
            low,
        }
    }

    #[inline]
    fn sign(self) -> Ordering {
        self.high.cmp(&0).then(if self.low == 0 {
            Ordering::Equal
        } else {
            Ordering::Greater
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::predicates::exact;

    fn big(w: Wide) -> i128 {
        // Only for values that fit in i128: the high word is the sign extension.
        assert!(w.high == 0 || w.high == -1, "{w:?}");
        w.low as i128
    }

    #[test]
    fn wide_products_and_sums_match_i128_where_they_fit() {
        let cases: [(u128, i128); 6] = [
            (0, 5),
            (7, -3),
            (u128::from(u64::MAX), i128::from(u32::MAX)),
            (1 << 60, -(1 << 60)),
            (12_345_678_901, 98_765_432_109),
            ((1 << 62) + 1, -((1 << 62) - 1)),
        ];
        for (u, v) in cases {
            let p = Wide::product(u, v);
            assert_eq!(big(p), u as i128 * v, "{u} * {v}");
            assert_eq!(big(p.negated()), -(u as i128 * v));
            assert_eq!(big(p.add(Wide::product(u, -v))), 0);
            assert_eq!(p.sign(), (u as i128 * v).cmp(&0));
        }
    }

    #[test]
    fn wide_products_at_the_largest_sizes() {
        // (2^125 − 1)² = 2^250 − 2^126 + 1 = (2^122 − 1)·2^128 + 3·2^126 + 1.
        let m = (1u128 << 125) - 1;
        let p = Wide::product(m, m as i128);
        assert_eq!(
            p,
            Wide {
                high: (1 << 122) - 1,
                low: (3 << 126) + 1
            }
        );
        let n = Wide::product(m, -(m as i128));
        assert_eq!(n.add(p), Wide { high: 0, low: 0 });
        assert_eq!(n.sign(), Ordering::Less);
        // Three of them: below 2^252, still in range.
        assert_eq!(p.add(p).add(p).sign(), Ordering::Greater);
        assert_eq!(n.add(n).add(n).sign(), Ordering::Less);
        assert_eq!(p.add(n).add(Wide::product(1, -1)).sign(), Ordering::Less);
    }

    #[test]
    fn integers_on_the_common_grid() {
        // Small integers as they are, with the bound on their span.
        assert_eq!(integers([0.0, -0.0]), Some(([0, 0], SMALL)));
        assert_eq!(integers([3.0, -6.0, 12.0]), Some(([3, -6, 12], SMALL)));
        let edge = pow2(SMALL as i32);
        assert_eq!(
            integers([edge - 1.0, 1.0]),
            Some(([(1 << SMALL) - 1, 1], SMALL))
        );
        // Anything else on the grid of its lowest set bit.
        assert_eq!(integers([edge, 1.0]), Some(([1 << SMALL, 1], SMALL + 1)));
        assert_eq!(integers([edge, 2.0 * edge]), Some(([1, 2], 2)));
        assert_eq!(integers([1.0, 0.5, -0.25]), Some(([4, 2, -1], 3)));
        let tiny = f64::from_bits(1); // 2^-1074
        assert_eq!(
            integers([tiny, 3.0 * tiny, -2.0 * tiny]),
            Some(([1, 3, -2], 2))
        );
        // A span of exactly 61 is taken, 62 is not.
        assert_eq!(integers([pow2(60), 1.0]), Some(([1 << 60, 1], 61)));
        assert_eq!(integers([pow2(61), 1.0]), None);
        let top = pow2(61) - pow2(8);
        assert_eq!(integers([top, -1.0]), Some(([(1 << 61) - 256, -1], 61)));
        assert_eq!(
            integers([pow2(1000) * 3.0, pow2(990)]),
            Some(([3 << 10, 1], 12))
        );
        assert_eq!(integers([1.0, f64::INFINITY]), None);
        assert_eq!(integers([1.0, f64::NAN]), None);
        assert_eq!(integers([1e300, 1e-300]), None);
    }

    /// Test coordinates from [`crate::splitmix`].
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            crate::splitmix::next(&mut self.0)
        }
        /// An integer below 2^bits, signed, times 2^scale.
        fn grid(&mut self, bits: u32, scale: i32) -> f64 {
            let m = (self.next() >> (64 - bits)) as i64 - (1i64 << (bits - 1));
            m as f64 * pow2(scale)
        }
    }

    /// 2^k, subnormals included.
    fn pow2(k: i32) -> f64 {
        if k >= -1022 {
            f64::from_bits(((k + 1023) as u64) << 52)
        } else {
            f64::from_bits(1 << (k + 1074))
        }
    }

    #[test]
    fn agrees_with_the_big_number_stage_across_the_span() {
        let mut rng = Rng(7);
        let mut decided = 0;
        for case in 0..200_000 {
            // Grids from very coarse to the full span, at scales from subnormal to huge;
            // every fourth case a point is moved onto the circle of the others' grid.
            let bits = 1 + (case % 53) as u32;
            let scale = [-1074, -600, -60, 0, 40, 900][case % 6];
            let mut p: [Point2; 4] =
                std::array::from_fn(|_| [rng.grid(bits, scale), rng.grid(bits, scale)]);
            if case % 4 == 0 {
                // (±x, ±y) about a centre on the grid: cocircular, and pairwise collinear
                // with the centre.
                let ([x, y], o) = (p[0], p[1]);
                p = [[x, y], [-x, y], [-x, -y], [x, -y]].map(|q| [q[0] + o[0], q[1] + o[1]]);
            }
            if case % 5 == 0 {
                // A coarse point far from the others widens the span to the limit and past it.
                p[2][0] = pow2(scale + bits as i32 + (case % 11) as i32);
            }
            let want = exact::incircle(p[0], p[1], p[2], p[3]);
            if let Some(got) = incircle(p[0], p[1], p[2], p[3]) {
                decided += 1;
                assert_eq!(exact::to_circle(got), want, "{p:?}");
            }
            let want = exact::orient2d(p[0], p[1], p[2]);
            if let Some(got) = orient2d(p[0], p[1], p[2]) {
                assert_eq!(exact::to_orientation(got), want, "{p:?}");
            }
        }
        assert!(decided > 150_000, "{decided}");
    }
}
