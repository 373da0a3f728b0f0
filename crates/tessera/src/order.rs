//! The one order on coordinates and points that every algorithm uses.
//!
//! **The rule: `-0.0 == 0.0`.** Coordinates compare as numbers, so the two zeros are one
//! value here exactly as they are in the predicates (`orient2d` cannot tell them apart) and
//! in duplicate detection ([`crate::input::duplicates`]). An order that told them apart
//! (`f64::total_cmp` on raw coordinates) would sort a point between two copies of itself, or
//! put three collinear sites out of line order; that is how Voronoi cells once overlapped.
//! Every sort, search, tie-break and hash key on coordinates goes through this module.
//!
//! The orders are total on every `f64` (NaN included, after every number), so a sort never
//! panics, but callers only pass finite coordinates ([`crate::input`] rejects the others).
//!
//! ```
//! use std::cmp::Ordering;
//! use tessera::order::{cmp_xy, cmp_yx, key2, same2};
//! assert_eq!(cmp_xy([-0.0, 1.0], [0.0, 1.0]), Ordering::Equal);
//! assert_eq!(cmp_xy([0.0, 5.0], [1.0, 0.0]), Ordering::Less);
//! assert_eq!(cmp_yx([0.0, 5.0], [1.0, 0.0]), Ordering::Greater);
//! assert!(same2([-0.0, 0.0], [0.0, -0.0]));
//! assert_eq!(key2([-0.0, 2.0]), key2([0.0, 2.0]));
//! ```

use crate::{Point2, Point3};
use std::cmp::Ordering;

/// The numeric order of two coordinates, `-0.0 == 0.0`; total (NaN sorts after +∞).
///
/// ```
/// use std::cmp::Ordering;
/// assert_eq!(tessera::order::cmp_coord(-0.0, 0.0), Ordering::Equal);
/// assert_eq!(tessera::order::cmp_coord(-1.0, 0.0), Ordering::Less);
/// ```
#[inline]
pub fn cmp_coord(a: f64, b: f64) -> Ordering {
    // Adding +0.0 maps -0.0 to +0.0 and changes nothing else, so `total_cmp` (one integer
    // comparison of the bits) is then the numeric order.
    (a + 0.0).total_cmp(&(b + 0.0))
}

/// Lexicographic order by `(x, y)`.
///
/// ```
/// use std::cmp::Ordering;
/// assert_eq!(tessera::order::cmp_xy([1.0, 0.0], [1.0, 2.0]), Ordering::Less);
/// ```
#[inline]
pub fn cmp_xy(p: Point2, q: Point2) -> Ordering {
    cmp_coord(p[0], q[0]).then_with(|| cmp_coord(p[1], q[1]))
}

/// Lexicographic order by `(y, x)`: the lowest point (smallest y, then smallest x) first, the
/// start of every 2D hull and of every collinear order.
///
/// ```
/// use std::cmp::Ordering;
/// assert_eq!(tessera::order::cmp_yx([5.0, 0.0], [0.0, 1.0]), Ordering::Less);
/// ```
#[inline]
pub fn cmp_yx(p: Point2, q: Point2) -> Ordering {
    cmp_coord(p[1], q[1]).then_with(|| cmp_coord(p[0], q[0]))
}

/// Lexicographic order by `(x, y, z)`.
///
/// ```
/// use std::cmp::Ordering;
/// assert_eq!(tessera::order::cmp_xyz([0.0, 0.0, -0.0], [0.0, -0.0, 0.0]), Ordering::Equal);
/// ```
#[inline]
pub fn cmp_xyz(p: Point3, q: Point3) -> Ordering {
    cmp_coord(p[0], q[0])
        .then_with(|| cmp_coord(p[1], q[1]))
        .then_with(|| cmp_coord(p[2], q[2]))
}

/// The same point: equal coordinates (`-0.0 == 0.0`).
///
/// ```
/// assert!(tessera::order::same2([0.0, 1.0], [-0.0, 1.0]));
/// ```
#[inline]
pub fn same2(p: Point2, q: Point2) -> bool {
    p[0] == q[0] && p[1] == q[1]
}

/// The same point in 3D: equal coordinates (`-0.0 == 0.0`).
///
/// ```
/// assert!(tessera::order::same3([0.0, 1.0, -0.0], [-0.0, 1.0, 0.0]));
/// ```
#[inline]
pub fn same3(p: Point3, q: Point3) -> bool {
    p[0] == q[0] && p[1] == q[1] && p[2] == q[2]
}

/// The bits of a coordinate with `-0.0` mapped to `0.0`: equal keys exactly for equal
/// coordinates, for hashing and for equality on keys.
///
/// ```
/// assert_eq!(tessera::order::coord_key(-0.0), tessera::order::coord_key(0.0));
/// ```
#[inline]
pub fn coord_key(c: f64) -> u64 {
    (c + 0.0).to_bits()
}

/// A hash key of a 2D point: equal exactly when [`same2`] holds (finite coordinates).
///
/// ```
/// assert_eq!(tessera::order::key2([-0.0, 3.0]), tessera::order::key2([0.0, 3.0]));
/// ```
#[inline]
pub fn key2(p: Point2) -> [u64; 2] {
    [coord_key(p[0]), coord_key(p[1])]
}

/// A hash key of a 3D point: equal exactly when [`same3`] holds (finite coordinates).
///
/// ```
/// assert_ne!(tessera::order::key3([0.0, 0.0, 1.0]), tessera::order::key3([0.0, 1.0, 0.0]));
/// ```
#[inline]
pub fn key3(p: Point3) -> [u64; 3] {
    [coord_key(p[0]), coord_key(p[1]), coord_key(p[2])]
}

/// A `u64` whose unsigned order is the order of [`cmp_coord`] on finite coordinates (`-0.0`
/// and `0.0` get one key): for radix sorts and packed sort keys.
///
/// ```
/// use tessera::order::sort_key;
/// assert!(sort_key(-1.0) < sort_key(-0.0));
/// assert_eq!(sort_key(-0.0), sort_key(0.0));
/// assert!(sort_key(0.0) < sort_key(5e-324));
/// ```
#[inline]
pub fn sort_key(c: f64) -> u64 {
    let b = coord_key(c);
    // Negative numbers: all bits flipped (larger magnitude, smaller key); the others: the
    // sign bit set, so they follow every negative one.
    if b >> 63 == 1 {
        !b
    } else {
        b | (1 << 63)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const VALUES: [f64; 11] = [
        f64::NEG_INFINITY,
        -1e300,
        -1.0,
        -f64::MIN_POSITIVE,
        -5e-324,
        -0.0,
        0.0,
        5e-324,
        1.0,
        1e300,
        f64::INFINITY,
    ];

    #[test]
    fn cmp_coord_is_the_numeric_order_and_agrees_with_equality() {
        for &a in &VALUES {
            for &b in &VALUES {
                assert_eq!(cmp_coord(a, b), a.partial_cmp(&b).unwrap(), "{a} vs {b}");
                assert_eq!(cmp_coord(a, b) == Ordering::Equal, a == b);
                assert_eq!(coord_key(a) == coord_key(b), a == b);
                assert_eq!(sort_key(a).cmp(&sort_key(b)), cmp_coord(a, b));
            }
        }
        assert_eq!(cmp_coord(f64::NAN, f64::INFINITY), Ordering::Greater);
        assert_eq!(cmp_coord(f64::NAN, f64::NAN), Ordering::Equal);
    }

    #[test]
    fn point_orders_agree_with_same() {
        for &a in &VALUES[4..8] {
            for &b in &VALUES[4..8] {
                for &c in &VALUES[4..8] {
                    let (p, q) = ([a, b], [b, c]);
                    assert_eq!(cmp_xy(p, q) == Ordering::Equal, same2(p, q));
                    assert_eq!(cmp_yx(p, q) == Ordering::Equal, same2(p, q));
                    assert_eq!(key2(p) == key2(q), same2(p, q));
                    let (p3, q3) = ([a, b, c], [c, a, b]);
                    assert_eq!(cmp_xyz(p3, q3) == Ordering::Equal, same3(p3, q3));
                    assert_eq!(key3(p3) == key3(q3), same3(p3, q3));
                }
            }
        }
    }
}
