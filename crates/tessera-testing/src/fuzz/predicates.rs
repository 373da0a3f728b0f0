//! The predicates' check: fast signs against the exact reference.

use super::{finite, points2, points3};
use tessera::predicates::{self, exact};

/// Every fast predicate equals its exact reference (`predicates::exact`) on points decoded
/// from `data` (non-finite coordinates become zero), taken in sliding windows so that
/// repeated and related points meet.
///
/// # Panics
/// On the first disagreement, naming the predicate and its arguments.
///
/// ```
/// tessera_testing::fuzz::check_predicates(b"\x00\x00 collinear? cocircular?");
/// ```
pub fn check_predicates(data: &[u8]) {
    let p2 = finite(&points2(data, 24));
    let p3 = finite(&points3(data, 16));
    let m = finite(&points2(data.get(1..).unwrap_or(&[]), 24));
    let n2 = p2.len().max(1);
    let at2 = |i: usize| p2.get(i % n2).copied().unwrap_or([0.0, 0.0]);
    let n3 = p3.len().max(1);
    let at3 = |i: usize| p3.get(i % n3).copied().unwrap_or([0.0; 3]);
    macro_rules! same {
        ($name:ident($($arg:expr),+)) => {{
            let (fast, slow) = (predicates::$name($($arg),+), exact::$name($($arg),+));
            assert_eq!(
                fast, slow,
                "predicates::{} disagrees with exact on {:?}",
                stringify!($name), ($($arg),+)
            );
        }};
    }
    for i in 0..p2.len().max(1) {
        let (a, b, c, d) = (at2(i), at2(i + 1), at2(i + 2), at2(i + 3));
        same!(orient2d(a, b, c));
        same!(incircle(a, b, c, d));
        same!(cross_sign(a, b, c, d));
        same!(dot_sign(a, b, c, d));
        same!(cmp_dist2(a, b, c, d));
        same!(cmp_line_distance(a, b, c, d));
        // `m` from a differently aligned decoding, and the points' own coordinates (where
        // tangency is likeliest).
        let mx = m.get(i % m.len().max(1)).map_or(0.0, |q| q[0]);
        for x in [mx, a[0], d[0], d[1]] {
            same!(cmp_circle_max_x(a, b, c, x));
        }
    }
    for i in 0..p3.len().max(1) {
        let (a, b, c, d, e) = (at3(i), at3(i + 1), at3(i + 2), at3(i + 3), at3(i + 4));
        same!(orient3d(a, b, c, d));
        same!(insphere(a, b, c, d, e));
        same!(cmp_dist3(a, b, c, d));
        same!(cmp_plane_distance(a, b, c, d, e));
    }
}
