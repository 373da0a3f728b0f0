//! Hull measures: farthest and closest pairs, width and the minimum-area rectangle against
//! brute force. Written against today's API (`measures::*(points)`, each computing its hull).

use super::{expect_input_error, first_non_finite, points2, points_literal};
use crate::oracle2;
use std::cmp::Ordering;
use tessera::hull::{self, measures, Algorithm};
use tessera::predicates::{self, orient2d, Orientation};
use tessera::{Error, Point2};

/// Farthest and closest pairs against brute force, and every point located in its own hull:
/// the part of the `hull` check about `measures`.
pub(super) fn check_pairs(pts: &[Point2]) {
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

/// [`measures::width`] and [`measures::min_area_rect`] on up to 80 decoded points against
/// brute force over every pair of points that is a hull edge (all points on its closed
/// left): the width is the smallest largest distance to such an edge's line, the minimum
/// rectangle's area the smallest box area in such an edge's frame (both rounded
/// constructions: relative 10⁻⁹ plus ulps of the coordinates); the rectangle's corners are
/// counter-clockwise and enclose every point (within the same tolerance); the hull's
/// [`measures::area`] is the rectangle's at most; plus the farthest and closest pairs of the
/// `hull` check. Bad input is the right error.
///
/// # Panics
/// On the first violation, with the points as a paste-ready literal.
///
/// ```
/// tessera_testing::fuzz::check_measures(b"\x00\x00 points in a slanted band");
/// ```
pub fn check_measures(data: &[u8]) {
    let pts = points2(data, 80);
    let lit = || points_literal(&pts);
    check_pairs(&pts);
    let w = measures::width(&pts);
    let r = measures::min_area_rect(&pts);
    if expect_input_error("width", &pts, &w) {
        expect_input_error("min_area_rect", &pts, &r);
        return;
    }
    let w = w.unwrap_or_else(|e| panic!("width: {e:?} on {}", lit()));
    let r = r.unwrap_or_else(|e| panic!("min_area_rect: {e:?} on {}", lit()));
    let size = pts
        .iter()
        .fold(0.0f64, |m, p| m.max(p[0].abs()).max(p[1].abs()));
    let ulps = 64.0 * f64::EPSILON * size;
    // Brute force over hull edges (ordered pairs with every point on the closed left).
    let (mut width, mut area) = (f64::INFINITY, f64::INFINITY);
    for (i, &a) in pts.iter().enumerate() {
        for (j, &b) in pts.iter().enumerate() {
            if i == j || a == b || pts.iter().any(|&q| orient2d(a, b, q) == Orientation::Cw) {
                continue;
            }
            let len = (b[0] - a[0]).hypot(b[1] - a[1]);
            let u = [(b[0] - a[0]) / len, (b[1] - a[1]) / len];
            let (mut lo, mut hi, mut far) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
            for q in &pts {
                let (dx, dy) = (q[0] - a[0], q[1] - a[1]);
                let along = dx * u[0] + dy * u[1];
                lo = lo.min(along);
                hi = hi.max(along);
                far = far.max(u[0] * dy - u[1] * dx);
            }
            width = width.min(far);
            area = area.min((hi - lo) * far);
        }
    }
    if !width.is_finite() {
        // No hull edge: all points equal or collinear.
        width = 0.0;
        area = 0.0;
    }
    // The brute force's products over- or underflow beyond 2^±500: nothing to compare there.
    let scaled = size < 2f64.powi(500)
        && pts
            .iter()
            .flatten()
            .all(|&c| c == 0.0 || c.abs() > 2f64.powi(-500));
    if !(scaled && width.is_finite() && area.is_finite() && w.is_finite() && r.area.is_finite()) {
        return;
    }
    assert!(
        (w - width).abs() <= 1e-9 * width + ulps,
        "width {w}, brute force {width} on {}",
        lit()
    );
    assert!(
        (r.area - area).abs() <= 1e-9 * area + 4.0 * ulps * size,
        "min_area_rect area {}, brute force {area} on {}",
        r.area,
        lit()
    );
    let c = r.corners;
    for k in 0..4 {
        let (a, b) = (c[k], c[(k + 1) % 4]);
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        if len == 0.0 {
            continue;
        }
        for (i, q) in pts.iter().enumerate() {
            let left = ((b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0])) / len;
            assert!(
                left >= -(1e-9 * len + ulps),
                "point {i} outside side {k} of the rectangle {c:?} on {}",
                lit()
            );
        }
    }
    if let Ok(h) = hull::convex_hull(&pts, Algorithm::Auto) {
        let hull_area = measures::area(&pts, &h);
        assert!(
            hull_area <= r.area * (1.0 + 1e-9) + 4.0 * ulps * size,
            "hull area {hull_area} above the rectangle's {} on {}",
            r.area,
            lit()
        );
    }
}
