//! The validators: a valid triangulation passes, corrupted ones are caught.

use super::{finite, points2, points_literal};
use crate::oracle_tri;
use tessera::predicates::{incircle, orient2d, CircleSide, Orientation};
use tessera::triangulation::{next, prev, Triangulation, NONE};
use tessera::{delaunay, validate};

/// [`validate::validate`] and [`validate::validate_delaunay`] on the Delaunay triangulation
/// of up to 60 decoded points (non-finite coordinates made zero): both pass, and the
/// brute-force [`oracle_tri::is_triangulation`] and [`oracle_tri::is_delaunay`] agree (up to
/// 12 points). Then corrupted copies are caught: a triangle turned clockwise and a triangle
/// removed fail `validate` (whether rebuilt by `from_parts` or `from_triangles`); flipping
/// an edge whose quadrilateral is strictly convex and not cocircular keeps `validate` and
/// fails `validate_delaunay`; and for up to 12 points, a triangle list with one vertex
/// replaced (chosen by the bytes) passes `validate` exactly when the brute-force oracle
/// calls it a triangulation, and `validate_delaunay` exactly when it is also empty-circle.
///
/// # Panics
/// On the first violation, with the points as a paste-ready literal.
///
/// ```
/// tessera_testing::fuzz::check_validate(b"\x00\x00 points to triangulate and corrupt");
/// ```
pub fn check_validate(data: &[u8]) {
    let pts = finite(&points2(data, 60));
    if pts.is_empty() {
        return;
    }
    let lit = || points_literal(&pts);
    let t =
        delaunay::triangulate(&pts).unwrap_or_else(|e| panic!("triangulate: {e:?} on {}", lit()));
    if let Err(v) = validate::validate_delaunay(&pts, &t) {
        panic!(
            "validate_delaunay rejects the Delaunay triangulation: {v} on {}",
            lit()
        );
    }
    let small = pts.len() <= 12;
    if small {
        assert!(
            oracle_tri::is_triangulation(&pts, t.triangles()),
            "oracle on {}",
            lit()
        );
        assert!(
            oracle_tri::is_delaunay(&pts, &t),
            "oracle (Delaunay) on {}",
            lit()
        );
    }
    let nt = t.triangles().len();
    if nt == 0 {
        return;
    }
    let pick = |k: usize| usize::from(data.get(k).copied().unwrap_or(0));
    let k = pick(data.len() / 2) % nt;
    // A triangle turned clockwise, half-edges kept.
    let mut tris = t.triangles().to_vec();
    tris[k].swap(1, 2);
    let cw = Triangulation::from_parts(
        pts.len(),
        tris.clone(),
        t.halfedges().to_vec(),
        t.hull().to_vec(),
        t.duplicates().to_vec(),
    );
    assert!(
        validate::validate(&pts, &cw).is_err(),
        "validate passes triangle {k} turned clockwise on {}",
        lit()
    );
    if let Ok(rebuilt) = Triangulation::from_triangles(&pts, tris) {
        assert!(
            validate::validate(&pts, &rebuilt).is_err(),
            "validate passes a rebuilt triangulation with triangle {k} clockwise on {}",
            lit()
        );
    }
    // A triangle removed.
    let mut fewer = t.triangles().to_vec();
    fewer.remove(k);
    if let Ok(rebuilt) = Triangulation::from_triangles(&pts, fewer) {
        assert!(
            validate::validate(&pts, &rebuilt).is_err(),
            "validate passes the triangulation less triangle {k} on {}",
            lit()
        );
    }
    // A strictly non-Delaunay edge made by one flip.
    let p = |v: u32| pts[v as usize];
    let v = |t: &Triangulation, h: u32| t.triangles()[(h / 3) as usize][(h % 3) as usize];
    let start = (pick(1) * 3 + pick(2)) % (3 * nt);
    for e in (0..3 * nt as u32).cycle().skip(start).take(3 * nt) {
        let twin = t.halfedges()[e as usize];
        if twin == NONE {
            continue;
        }
        let [a, b, c, d] = [v(&t, e), v(&t, next(e)), v(&t, prev(e)), v(&t, prev(twin))];
        let convex = [[a, d, b], [d, b, c], [b, c, a], [c, a, d]]
            .iter()
            .all(|&[x, y, z]| orient2d(p(x), p(y), p(z)) == Orientation::Ccw);
        if !convex || incircle(p(a), p(b), p(c), p(d)) != CircleSide::Outside {
            continue;
        }
        let mut flipped = t.clone();
        assert!(flipped.flip_edge(e), "flip_edge refuses interior edge {e}");
        if let Err(v) = validate::validate(&pts, &flipped) {
            panic!(
                "validate rejects a flip of a convex quadrilateral: {v} on {}",
                lit()
            );
        }
        assert!(
            validate::validate_delaunay(&pts, &flipped).is_err(),
            "validate_delaunay passes the illegal edge {c}-{d} on {}",
            lit()
        );
        break;
    }
    // One vertex replaced: the validators agree with the brute-force oracles.
    if small {
        let mut tris = t.triangles().to_vec();
        let corner = pick(3) % 3;
        tris[k][corner] = (pick(4) % pts.len()) as u32;
        if let Ok(rebuilt) = Triangulation::from_triangles(&pts, tris.clone()) {
            let is_tri = oracle_tri::is_triangulation(&pts, &tris);
            assert_eq!(
                validate::validate(&pts, &rebuilt).is_ok(),
                is_tri,
                "validate and the oracle disagree on {tris:?} of {}",
                lit()
            );
            assert_eq!(
                validate::validate_delaunay(&pts, &rebuilt).is_ok(),
                is_tri && oracle_tri::is_delaunay(&pts, &rebuilt),
                "validate_delaunay and the oracle disagree on {tris:?} of {}",
                lit()
            );
        }
    }
}
