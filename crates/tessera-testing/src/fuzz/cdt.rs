//! The constrained Delaunay triangulation: validator, brute-force oracle, dynamic edits.

use super::{byte_seed, canonical, expect_input_error, points2, points_literal};
use crate::oracle_cdt::{any_segments, cdt as oracle, planar_segments};
use tessera::cdt;
use tessera::predicates::{incircle, orient2d, CircleSide, Orientation};
use tessera::validate::validate_cdt;
use tessera::Point2;

/// CDT: [`cdt::triangulate`] of the points and segments drawn from the bytes (crossing,
/// overlapping, repeated and zero-length ones among them) passes
/// [`validate_cdt`], every Steiner vertex stands for at least two segments, and
/// for up to 14 distinct points in general position with non-crossing segments the triangles
/// are the brute-force oracle's. Then a point inserted at a rounded midpoint and a vertex
/// removed keep it valid. Bad input is the right error.
///
/// # Panics
/// On the first violation, with the points and segments as a paste-ready literal.
///
/// ```
/// tessera_testing::fuzz::check_cdt(b"\x00\x00 segments between lattice points");
/// ```
pub fn check_cdt(data: &[u8]) {
    let pts = points2(data, 40);
    let n = pts.len();
    let seed = byte_seed(data);
    let segs = if n == 0 {
        Vec::new()
    } else {
        any_segments(n, n / 2 + 2, seed)
    };
    let lit = || format!("{} with segments {segs:?}", points_literal(&pts));
    let r = cdt::triangulate(&pts, &segs);
    if expect_input_error("cdt::triangulate", &pts, &r) {
        return;
    }
    let mut t = r.unwrap_or_else(|e| panic!("cdt::triangulate: {e:?} on {}", lit()));
    if let Err(v) = validate_cdt(&t) {
        panic!("cdt::triangulate: {v} on {}", lit());
    }
    for st in t.steiner() {
        assert!(
            st.segments.len() >= 2,
            "cdt::triangulate: Steiner vertex {} of one segment on {}",
            st.vertex,
            lit()
        );
    }
    if n <= 14 && general_position(&pts) {
        let planar = planar_segments(&pts, n / 2 + 1, seed);
        let c = cdt::triangulate(&pts, &planar)
            .unwrap_or_else(|e| panic!("cdt::triangulate: {e:?} on {} ({planar:?})", lit()));
        assert_eq!(
            canonical(c.triangles().iter().copied()),
            oracle(&pts, &planar),
            "cdt::triangulate differs from the oracle on {} with segments {planar:?}",
            points_literal(&pts)
        );
    }
    if let (Some(&[a, b]), true) = (segs.first(), n >= 2) {
        let (p, q) = (pts[a as usize], pts[b as usize]);
        let mid = [p[0] * 0.5 + q[0] * 0.5, p[1] * 0.5 + q[1] * 0.5];
        t.insert_point(mid)
            .unwrap_or_else(|e| panic!("insert_point({mid:?}): {e:?} on {}", lit()));
        if let Err(v) = validate_cdt(&t) {
            panic!("insert_point({mid:?}): {v} on {}", lit());
        }
    }
    if n >= 4 {
        let v = (seed % n as u64) as u32;
        // A duplicate's copy or a vertex whose removal would leave no triangle may be refused.
        if t.remove_point(v).is_ok() {
            if let Err(e) = validate_cdt(&t) {
                panic!("remove_point({v}): {e} on {}", lit());
            }
        }
    }
}

/// No two points equal, no three on a line, no four on a circle (what makes the CDT unique).
fn general_position(p: &[Point2]) -> bool {
    let n = p.len();
    for i in 0..n {
        for j in i + 1..n {
            if p[i] == p[j] {
                return false;
            }
            for k in j + 1..n {
                if orient2d(p[i], p[j], p[k]) == Orientation::Collinear {
                    return false;
                }
                for l in k + 1..n {
                    if incircle(p[i], p[j], p[k], p[l]) == CircleSide::On {
                        return false;
                    }
                }
            }
        }
    }
    true
}
