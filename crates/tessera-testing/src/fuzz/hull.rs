//! 2D hulls: every algorithm against the brute-force hull (and the pairs of `measures`).

use super::{expect_input_error, points2, points_literal};
use crate::oracle2;
use tessera::hull::{self, Algorithm, HullOptions};

const HULL_ALGORITHMS: [Algorithm; 9] = [
    Algorithm::GiftWrap,
    Algorithm::Graham,
    Algorithm::Monotone,
    Algorithm::DivideConquer,
    Algorithm::Quickhull,
    Algorithm::Chan,
    Algorithm::AklToussaint,
    Algorithm::Melkman,
    Algorithm::Auto,
];

/// 2D hulls: every [`Algorithm`], with and without collinear points, returns the same list,
/// which is the brute-force [`oracle2::hull`] for up to 24 points; the farthest and closest
/// pairs are as far/close as the brute-force pairs; every point is located inside or on the
/// hull. Bad input is the right error from every algorithm.
///
/// # Panics
/// On the first violation, with the points as a paste-ready literal.
///
/// ```
/// tessera_testing::fuzz::check_hull(b"\x00\x00 a small grid of points");
/// ```
pub fn check_hull(data: &[u8]) {
    let pts = points2(data, 300);
    let lit = || points_literal(&pts);
    for keep_collinear in [false, true] {
        let mut first: Option<Vec<u32>> = None;
        for algorithm in HULL_ALGORITHMS {
            let opts = HullOptions {
                algorithm,
                keep_collinear,
            };
            let r = hull::convex_hull_with(&pts, opts);
            if expect_input_error(&format!("{opts:?}"), &pts, &r) {
                continue;
            }
            let h = r.unwrap_or_else(|e| panic!("{opts:?}: {e:?} on {}", lit()));
            match &first {
                None => {
                    if pts.len() <= 24 {
                        let want = oracle2::hull(&pts, keep_collinear);
                        assert_eq!(h, want, "{opts:?} differs from the oracle on {}", lit());
                    }
                    first = Some(h);
                }
                Some(f) => assert_eq!(&h, f, "{opts:?} differs from GiftWrap on {}", lit()),
            }
        }
    }
    super::measures::check_pairs(&pts);
}
