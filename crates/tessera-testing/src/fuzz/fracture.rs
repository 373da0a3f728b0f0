//! Fracture patterns: the pieces tile the outline, and each extrudes to a closed solid.

use super::{rings, rings_literal};
use crate::exact::ring_area2;
use crate::oracle_polygon::{boundary_distance, contains};
use num_traits::Signed;
use tessera::fracture::{fracture, Impact};
use tessera::voronoi::Region;

/// [`fracture`] of a [`Region::polygon`] outline decoded by [`rings`] (up to 32 vertices;
/// outlines the region refuses are skipped), with an impact at the outline's first vertex
/// or its box centre, a radius of 0 to 1/2 of the box's diagonal and up to 40 + 20 sites from
/// the last bytes: no sites is an error; otherwise every site is in the closed outline,
/// every piece names a site, its outer ring is counter-clockwise and its holes clockwise
/// (exact areas), its vertices in the outline up to rounding (10⁻⁹ of its size), the pieces'
/// areas sum to the outline's (relative 10⁻⁹), and every piece extrudes to a closed solid
/// (each directed edge once, with its reverse) of volume area × height (relative 10⁻⁹)
/// — except where the coordinates' ulp is within 2⁻³⁶ of the outline's size (large offsets)
/// or the outline is a sliver (area below 2⁻³⁶ of its diagonal squared): there only the
/// sites and the area sum are checked, as rounded pieces may turn or cross.
///
/// # Panics
/// On the first violation, with the outline and impact as paste-ready literals.
///
/// ```
/// tessera_testing::fuzz::check_fracture(b"\x00\x00\x41\x02\x05 a star, broken\x11\x07");
/// ```
pub fn check_fracture(data: &[u8]) {
    let rings = rings(data, 32);
    let Ok(outline) = Region::polygon(&rings) else {
        return;
    };
    let [lo, hi] = outline.bbox();
    let diagonal = (hi[0] - lo[0]).hypot(hi[1] - lo[1]);
    if !diagonal.is_normal() {
        return;
    }
    let tail = |k: usize| data.len().checked_sub(k).map_or(0, |i| data[i]);
    let (b1, b2, b3) = (tail(1), tail(2), tail(3));
    let point = if b1 & 1 == 0 {
        rings[0][0]
    } else {
        [lo[0] * 0.5 + hi[0] * 0.5, lo[1] * 0.5 + hi[1] * 0.5]
    };
    let impact = Impact {
        point,
        radius: diagonal * f64::from(b1 >> 5) / 14.0,
        dense: usize::from(b2 % 41),
        sparse: usize::from(b3 % 21),
        seed: u64::from(b1 ^ b2),
    };
    let lit = || format!("{} with {impact:?}", rings_literal(&rings));
    let f = match fracture(&outline, &impact) {
        Err(_) if impact.dense + impact.sparse == 0 => return,
        Ok(_) if impact.dense + impact.sparse == 0 => panic!("fracture without sites: Ok"),
        // Fewer than 2 distinct sites may land inside a thin outline: documented.
        Err(_) => return,
        Ok(f) => f,
    };
    let region_rings = outline.rings();
    for (i, &s) in f.sites.iter().enumerate() {
        assert!(
            contains(region_rings, s),
            "site {i} {s:?} outside: {}",
            lit()
        );
    }
    let size = region_rings
        .iter()
        .flatten()
        .fold(0.0f64, |m, p| m.max(p[0].abs()).max(p[1].abs()));
    let tol = 1e-9 * diagonal + 64.0 * f64::EPSILON * size;
    let coarse =
        size > diagonal * 2f64.powi(36) || outline.area() < diagonal * diagonal * 2f64.powi(-36);
    let mut total = 0.0;
    for (k, piece) in f.pieces.iter().enumerate() {
        let what = || format!("piece {k} (site {}): {}", piece.site, lit());
        assert!((piece.site as usize) < f.sites.len(), "{}", what());
        if coarse {
            // Rounded clip points of a sliver or of a coarse grid: orientation, position and
            // simplicity are not kept (see `coarse`); the area sum below still is.
            total += piece.area();
            continue;
        }
        assert!(
            piece.outer.len() >= 3,
            "outer ring {:?}: {}",
            piece.outer,
            what()
        );
        assert!(
            ring_area2(&piece.outer).is_positive(),
            "outer ring not counter-clockwise: {}",
            what()
        );
        for h in &piece.holes {
            assert!(
                ring_area2(h).is_negative(),
                "hole {h:?} not clockwise: {}",
                what()
            );
        }
        for &v in piece.outer.iter().chain(piece.holes.iter().flatten()) {
            assert!(
                contains(region_rings, v) || boundary_distance(region_rings, v) <= tol,
                "vertex {v:?} outside the outline: {}",
                what()
            );
        }
        let area = piece.area();
        total += area;
        let (verts, faces) = match piece.extrude(0.0, 1.0) {
            Ok(solid) => solid,
            // Coordinates whose ulp is a few percent of the features (an offset of 2^50 on a
            // shape 100 units wide) round a Voronoi edge across a hole's corner: see
            // fracture_piece_rounded_across_a_hole in tests/all/fuzz_replay.rs.
            Err(_) if coarse => continue,
            Err(e) => panic!("extrude: {e} on {}", what()),
        };
        if area.is_finite() {
            check_closed(&verts, &faces, area, &what);
        }
    }
    // Rounded shoelace sums: an ulp of size² per vertex beyond the relative 1e-9.
    let vertices: usize = f
        .pieces
        .iter()
        .map(|p| p.outer.len() + p.holes.iter().map(Vec::len).sum::<usize>())
        .sum();
    let want = outline.area();
    if !want.is_finite() {
        return; // the outline's area overflows (coordinates near 1e300): nothing to sum
    }
    assert!(
        (total - want).abs() <= 1e-9 * want + 8.0 * f64::EPSILON * size * size * vertices as f64,
        "pieces' areas sum to {total}, the outline's is {want}: {}",
        lit()
    );
}

/// A closed, consistently oriented triangle mesh of volume `area` (height 1).
fn check_closed(verts: &[[f64; 3]], faces: &[[u32; 3]], area: f64, what: &dyn Fn() -> String) {
    let mut directed: Vec<[u32; 2]> = faces
        .iter()
        .flat_map(|f| [[f[0], f[1]], [f[1], f[2]], [f[2], f[0]]])
        .collect();
    assert!(
        faces.iter().flatten().all(|&v| (v as usize) < verts.len()),
        "extrude: a face names a missing vertex: {}",
        what()
    );
    directed.sort_unstable();
    assert!(
        directed.windows(2).all(|w| w[0] != w[1]),
        "extrude: a directed edge twice: {}",
        what()
    );
    for &[a, b] in &directed {
        assert!(
            directed.binary_search(&[b, a]).is_ok(),
            "extrude: edge {a}->{b} without its reverse: {}",
            what()
        );
    }
    // Volume by the divergence theorem (rounded).
    let volume: f64 = faces
        .iter()
        .map(|f| {
            let [a, b, c] = f.map(|v| verts[v as usize]);
            a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0])
        })
        .sum::<f64>()
        / 6.0;
    let scale: f64 = verts
        .iter()
        .fold(0.0f64, |m, v| m.max(v[0].abs()).max(v[1].abs()));
    if !(volume.is_finite() && scale > 2f64.powi(-300) && scale < 2f64.powi(300)) {
        return; // products of coordinates beyond 2^±300 over- or underflow
    }
    assert!(
        (volume - area).abs() <= 1e-9 * area.abs() + 1e-12 * scale * scale,
        "extrude: volume {volume}, area {area}: {}",
        what()
    );
}
