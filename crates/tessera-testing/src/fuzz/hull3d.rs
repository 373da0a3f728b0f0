//! 3D hulls: both algorithms against the exact validator and the brute-force hull.

use super::{expect_input_error, first_non_finite, points3, points_literal};
use crate::oracle3;
use tessera::hull3d::{self, Hull3};
use tessera::{Error, Point3};

const HULL3_ALGORITHMS: [hull3d::Algorithm; 3] = [
    hull3d::Algorithm::Incremental,
    hull3d::Algorithm::DivideConquer,
    hull3d::Algorithm::Auto,
];

fn sorted_facets(h: &Hull3, pts: &[Point3]) -> Vec<Vec<u32>> {
    let mut f: Vec<Vec<u32>> = h
        .facets(pts)
        .into_iter()
        .map(|mut f| {
            f.sort_unstable();
            f
        })
        .collect();
    f.sort();
    f
}

/// 3D hulls: every [`hull3d::Algorithm`] passes the exact [`oracle3::validate_hull3`]
/// (closed, manifold, strictly convex vertices, every point inside or on), all give the same
/// vertex set, and for up to 14 points the vertices and facets of the brute-force
/// [`oracle3::brute_force_hull3`]; flat input is `Degenerate` (or `TooFewPoints`) exactly
/// when the oracle finds no facet.
///
/// # Panics
/// On the first violation, with the points as a paste-ready literal.
///
/// ```
/// tessera_testing::fuzz::check_hull3d(b"\x00\x00 corners of a small cube, and more");
/// ```
pub fn check_hull3d(data: &[u8]) {
    let pts = points3(data, 120);
    let lit = || points_literal(&pts);
    let oracle = (pts.len() <= 14 && first_non_finite(&pts).is_none())
        .then(|| oracle3::brute_force_hull3(&pts));
    let mut first: Option<(hull3d::Algorithm, Option<Vec<u32>>)> = None;
    for algorithm in HULL3_ALGORITHMS {
        let r = hull3d::convex_hull_with(&pts, algorithm);
        if expect_input_error(&format!("{algorithm:?}"), &pts, &r) {
            continue;
        }
        let got = match &r {
            Ok(h) => {
                if let Err(e) = oracle3::validate_hull3(&pts, h) {
                    panic!("{algorithm:?}: {e} on {}", lit());
                }
                Some(h.vertices().to_vec())
            }
            Err(Error::Degenerate { .. } | Error::TooFewPoints { .. }) => None,
            Err(e) => panic!("{algorithm:?}: unexpected {e:?} on {}", lit()),
        };
        if pts.len() < 4 {
            assert!(
                matches!(r, Err(Error::TooFewPoints { .. })),
                "{algorithm:?} on fewer than 4 points: {:?}",
                r.map(|h| h.vertices().to_vec())
            );
        }
        match &oracle {
            Some(Some(o)) => {
                let h = r.as_ref().unwrap_or_else(|e| {
                    panic!(
                        "{algorithm:?}: {e:?} but the oracle has a hull on {}",
                        lit()
                    )
                });
                assert_eq!(
                    h.vertices(),
                    o.vertices,
                    "{algorithm:?} vertices on {}",
                    lit()
                );
                assert_eq!(
                    sorted_facets(h, &pts),
                    o.facets,
                    "{algorithm:?} facets on {}",
                    lit()
                );
            }
            Some(None) => assert!(
                got.is_none(),
                "{algorithm:?}: a hull of a flat set {}",
                lit()
            ),
            None => {}
        }
        match &first {
            None => first = Some((algorithm, got)),
            Some((a, f)) => assert_eq!(
                &got,
                f,
                "{algorithm:?} and {a:?} differ (vertex sets or Ok/Err) on {}",
                lit()
            ),
        }
    }
}
