//! Exact integer images of `f64` values, for oracles that must not round: every finite `f64`
//! times 2¹⁰⁷⁴ is an integer, so sums and products of such images are exact, and comparing
//! two polynomials of the same degree in the coordinates needs no division.
//!
//! Slow (big integers of up to a few thousand bits) and written for clarity; independent of
//! the library's predicates.
//!
//! ```
//! use tessera_testing::exact::{big, cross};
//! // (0.1, 0) × (0, 0.1) is 0.1², exactly (not the rounded 0.010000000000000002).
//! let c = cross([0.0, 0.0], [0.1, 0.0], [0.0, 0.1]);
//! assert_eq!(c, big(0.1) * big(0.1));
//! ```

use num_bigint::BigInt;

/// The power of two that makes every finite `f64` an integer (the smallest subnormal is
/// 2⁻¹⁰⁷⁴).
pub const SHIFT: u32 = 1074;

/// `x · 2¹⁰⁷⁴` as an exact integer (`x` finite).
///
/// # Panics
/// On NaN or an infinity: the oracles take finite input only.
///
/// ```
/// use tessera_testing::exact::big;
/// assert_eq!(big(1.0), num_bigint::BigInt::from(1) << 1074u32);
/// assert_eq!(big(-5e-324), num_bigint::BigInt::from(-1));
/// assert_eq!(big(0.5) + big(0.25), big(0.75));
/// ```
pub fn big(x: f64) -> BigInt {
    assert!(x.is_finite(), "exact::big of a non-finite value {x}");
    let bits = x.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as u32;
    let frac = bits & ((1u64 << 52) - 1);
    // A subnormal is frac · 2⁻¹⁰⁷⁴; a normal (frac + 2⁵²) · 2^(exp − 1075).
    let magnitude = if exp == 0 {
        BigInt::from(frac)
    } else {
        BigInt::from(frac | (1u64 << 52)) << (exp - 1)
    };
    if bits >> 63 == 1 {
        -magnitude
    } else {
        magnitude
    }
}

/// A point's exact image.
pub fn big2(p: [f64; 2]) -> [BigInt; 2] {
    [big(p[0]), big(p[1])]
}

/// `(b − a) × (c − a)` exactly (twice the signed area of the triangle, in units of 2⁻²¹⁴⁸):
/// positive when `a, b, c` turn counter-clockwise.
///
/// ```
/// use tessera_testing::exact::cross;
/// assert!(cross([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]) > 0.into());
/// assert_eq!(cross([0.0, 0.0], [1.0, 1.0], [3.0, 3.0]), 0.into());
/// ```
pub fn cross(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> BigInt {
    let [a, b, c] = [big2(a), big2(b), big2(c)];
    cross_big(&a, &b, &c)
}

/// [`cross`] of exact images.
pub fn cross_big(a: &[BigInt; 2], b: &[BigInt; 2], c: &[BigInt; 2]) -> BigInt {
    (&b[0] - &a[0]) * (&c[1] - &a[1]) - (&b[1] - &a[1]) * (&c[0] - &a[0])
}

/// Twice the signed area of a closed ring (the shoelace sum), exactly, in units of 2⁻²¹⁴⁸:
/// positive for a counter-clockwise ring.
///
/// ```
/// use tessera_testing::exact::{big, ring_area2};
/// let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
/// assert_eq!(ring_area2(&square), big(1.0) * big(2.0));
/// ```
pub fn ring_area2(ring: &[[f64; 2]]) -> BigInt {
    let pts: Vec<[BigInt; 2]> = ring.iter().map(|&p| big2(p)).collect();
    let mut sum = BigInt::from(0);
    for i in 0..pts.len() {
        let (p, q) = (&pts[i], &pts[(i + 1) % pts.len()]);
        sum += &p[0] * &q[1] - &q[0] * &p[1];
    }
    sum
}
