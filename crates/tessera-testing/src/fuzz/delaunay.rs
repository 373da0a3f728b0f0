//! The Delaunay triangulation: validator, brute-force triangles, input order, parallel build.

use super::{byte_seed, canonical, check_counts, expect_input_error, points2, points_literal};
use crate::oracle_tri;
use crate::rng::Rng;
use std::collections::BTreeSet;
use tessera::delaunay;
use tessera::triangulation::Triangulation;
use tessera::validate;
use tessera::Point2;

/// A seeded shuffle driven by the input bytes.
fn permutation(data: &[u8], n: usize) -> Vec<usize> {
    let mut rng = Rng::new(byte_seed(data));
    let mut perm: Vec<usize> = (0..n).collect();
    for i in (1..n).rev() {
        let j = rng.below(i as u64 + 1) as usize;
        perm.swap(i, j);
    }
    perm
}

/// Delaunay: [`delaunay::triangulate`] passes [`validate::validate_delaunay`] and the
/// counting identities, contains every triangle of the brute-force oracle (those with no
/// point inside or on their circle) for up to 16 points, gives the same triangles and hull
/// (as coordinates) after a shuffle of the input, and
/// `delaunay::triangulate_parallel_from(points, 8)` gives the same triangles, hull and
/// duplicates, never by `Path::Inconsistent`. Bad input is the right error from both.
///
/// # Panics
/// On the first violation, with the points as a paste-ready literal.
///
/// ```
/// tessera_testing::fuzz::check_delaunay(b"\x00\x00 cocircular points on a lattice");
/// ```
pub fn check_delaunay(data: &[u8]) {
    let pts = points2(data, 300);
    let lit = || points_literal(&pts);
    let r = delaunay::triangulate(&pts);
    if expect_input_error("triangulate", &pts, &r) {
        expect_input_error(
            "triangulate_parallel_from",
            &pts,
            &delaunay::triangulate_parallel_from(&pts, 8),
        );
        return;
    }
    let t = r.unwrap_or_else(|e| panic!("triangulate: {e:?} on {}", lit()));
    if let Err(v) = validate::validate_delaunay(&pts, &t) {
        panic!("triangulate: {v} on {}", lit());
    }
    check_counts("triangulate", &pts, &t);
    let tris = canonical(t.triangles().iter().copied());
    if pts.len() <= 16 {
        let have: BTreeSet<[u32; 3]> = tris.iter().copied().collect();
        for o in oracle_tri::delaunay_triangles(&pts) {
            assert!(
                have.contains(&o),
                "triangulate misses the empty-circle triangle {o:?} of {}",
                lit()
            );
        }
    }

    // The same triangle set, as coordinates, for another input order: compare through the
    // smallest original index of each coordinate pair.
    let mut rep: Vec<u32> = (0..pts.len() as u32).collect();
    for &[dropped, kept] in t.duplicates() {
        rep[dropped as usize] = kept;
    }
    let perm = permutation(data, pts.len());
    let shuffled: Vec<Point2> = perm.iter().map(|&i| pts[i]).collect();
    let s = delaunay::triangulate(&shuffled)
        .unwrap_or_else(|e| panic!("shuffled: {e:?} on {}", points_literal(&shuffled)));
    let back = |v: u32| rep[perm[v as usize]];
    let s_tris = canonical(s.triangles().iter().map(|tr| tr.map(back)));
    assert_eq!(
        s_tris,
        tris,
        "triangles change with the input order: {} shuffled to {}",
        lit(),
        points_literal(&shuffled)
    );
    let s_hull: Vec<u32> = s.hull().iter().map(|&v| back(v)).collect();
    assert_eq!(
        s_hull,
        t.hull(),
        "hull changes with the input order: {} shuffled to {}",
        lit(),
        points_literal(&shuffled)
    );

    check_parallel(&pts, &t, &tris);
}

/// The parallel build splits from 8 points on, so small fuzz inputs reach its seam.
fn check_parallel(pts: &[Point2], t: &Triangulation, tris: &[[u32; 3]]) {
    let lit = || points_literal(pts);
    let (p, path) = delaunay::triangulate_parallel_from(pts, 8)
        .unwrap_or_else(|e| panic!("triangulate_parallel_from: {e:?} on {}", lit()));
    assert_ne!(
        path,
        delaunay::Path::Inconsistent,
        "parallel path on {}",
        lit()
    );
    assert_eq!(
        canonical(p.triangles().iter().copied()),
        tris,
        "parallel ({path:?}) triangles differ on {}",
        lit()
    );
    assert_eq!(p.hull(), t.hull(), "parallel ({path:?}) hull on {}", lit());
    assert_eq!(
        p.duplicates(),
        t.duplicates(),
        "parallel ({path:?}) duplicates on {}",
        lit()
    );
    if let Err(v) = validate::validate(pts, &p) {
        panic!("parallel ({path:?}): {v} on {}", lit());
    }
}
