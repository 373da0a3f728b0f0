//! 2D hulls: every algorithm against the brute-force hull; farthest and closest pairs.

use super::{expect_input_error, first_non_finite, points2, points_literal};
use crate::oracle2;
use std::cmp::Ordering;
use tessera::hull::{self, measures, Algorithm, HullOptions};
use tessera::predicates;
use tessera::{Error, Point2};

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
    check_measures(&pts);
}

fn check_measures(pts: &[Point2]) {
    let lit = || points_literal(pts);
    let fp = measures::farthest_pair(pts);
    let cp = measures::closest_pair(pts);
    if first_non_finite(pts).is_some() || pts.len() < 2 {
        expect_input_error("farthest_pair", pts, &fp);
        expect_input_error("closest_pair", pts, &cp);
        if pts.len() == 1 && first_non_finite(pts).is_none() {
            assert!(
                matches!(fp, Err(Error::TooFewPoints { .. })),
                "farthest_pair of one point: {fp:?}"
            );
            assert!(
                matches!(cp, Err(Error::TooFewPoints { .. })),
                "closest_pair of one point: {cp:?}"
            );
        }
        return;
    }
    let p = |i: u32| pts[i as usize];
    let (fa, fb, _) = fp.unwrap_or_else(|e| panic!("farthest_pair: {e:?} on {}", lit()));
    let (ca, cb, _) = cp.unwrap_or_else(|e| panic!("closest_pair: {e:?} on {}", lit()));
    assert!(
        fa < fb && (fb as usize) < pts.len() && ca < cb && (cb as usize) < pts.len(),
        "pair indices ({fa}, {fb}) / ({ca}, {cb}) out of order on {}",
        lit()
    );
    if pts.len() <= 64 {
        if let Some((a, b)) = oracle2::farthest_pair(pts) {
            assert_eq!(
                predicates::cmp_dist2(p(fa), p(fb), p(a), p(b)),
                Ordering::Equal,
                "farthest_pair ({fa}, {fb}) is not as far as ({a}, {b}) on {}",
                lit()
            );
        }
        if let Some((a, b)) = oracle2::closest_pair(pts) {
            assert_eq!(
                predicates::cmp_dist2(p(ca), p(cb), p(a), p(b)),
                Ordering::Equal,
                "closest_pair ({ca}, {cb}) is not as close as ({a}, {b}) on {}",
                lit()
            );
        }
    }
    if let Ok(h) = hull::convex_hull(pts, Algorithm::Auto) {
        for (i, &q) in pts.iter().enumerate() {
            let loc = measures::locate_in_convex(pts, &h, q);
            let on_hull = h.contains(&(i as u32));
            assert!(
                loc != measures::Containment::Outside
                    && (!on_hull || loc == measures::Containment::Boundary),
                "point {i} located {loc:?} in its own hull {h:?} of {}",
                lit()
            );
        }
    }
}
