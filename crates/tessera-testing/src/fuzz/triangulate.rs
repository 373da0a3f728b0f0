//! Point-set triangulations: every method against the validator and the brute-force oracle.

use super::{check_counts, expect_input_error, points2, points_literal};
use crate::oracle_tri;
use tessera::triangulate::{self, Method};
use tessera::validate;

/// A method with the hull and duplicates it returned.
type Reference = (Method, Vec<u32>, Vec<[u32; 2]>);

const METHODS: [Method; 6] = [
    Method::Scan,
    Method::Split,
    Method::Incremental,
    Method::Greedy,
    Method::Lawson,
    Method::Delaunay,
];

/// Point-set triangulations: every [`Method`] passes [`validate::validate`] and the counting
/// identities, with the same hull and duplicates as the others, and (up to 12 points) the
/// brute-force [`oracle_tri::is_triangulation`]; [`triangulate::lawson`] from every method
/// ends Delaunay. `Greedy` runs only up to 48 points. Bad input is the right error.
///
/// # Panics
/// On the first violation, with the points as a paste-ready literal.
///
/// ```
/// tessera_testing::fuzz::check_triangulate(b"\x00\x00 points on a few lines");
/// ```
pub fn check_triangulate(data: &[u8]) {
    let pts = points2(data, 200);
    let lit = || points_literal(&pts);
    // The first method's hull and duplicates, which every other method must repeat.
    let mut reference: Option<Reference> = None;
    for method in METHODS {
        if method == Method::Greedy && pts.len() > 48 {
            continue;
        }
        let r = triangulate::triangulate(&pts, method);
        if expect_input_error(&format!("{method:?}"), &pts, &r) {
            continue;
        }
        let t = r.unwrap_or_else(|e| panic!("{method:?}: {e:?} on {}", lit()));
        if let Err(v) = validate::validate(&pts, &t) {
            panic!("{method:?}: {v} on {}", lit());
        }
        check_counts(&format!("{method:?}"), &pts, &t);
        if pts.len() <= 12 {
            assert!(
                oracle_tri::is_triangulation(&pts, t.triangles()),
                "{method:?}: the oracle rejects {:?} on {}",
                t.triangles(),
                lit()
            );
        }
        match &reference {
            None => reference = Some((method, t.hull().to_vec(), t.duplicates().to_vec())),
            Some((m, h, d)) => {
                assert_eq!(
                    t.hull(),
                    h.as_slice(),
                    "{method:?} vs {m:?} hull on {}",
                    lit()
                );
                assert_eq!(
                    t.duplicates(),
                    d.as_slice(),
                    "{method:?} vs {m:?} duplicates on {}",
                    lit()
                );
            }
        }
        let (l, _) = triangulate::lawson(&pts, method)
            .unwrap_or_else(|e| panic!("lawson from {method:?}: {e:?} on {}", lit()));
        if let Err(v) = validate::validate_delaunay(&pts, &l) {
            panic!("lawson from {method:?}: {v} on {}", lit());
        }
    }
}
