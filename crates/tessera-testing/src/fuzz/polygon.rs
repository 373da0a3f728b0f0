//! Polygon triangulation: the triangles tile the polygon exactly, and only truly invalid
//! rings are refused.

use super::{expect_input_error, first_non_finite, rings, rings_literal};
use crate::oracle_polygon::{strictly_simple, tiles, without_repeats};
use tessera::{polygon, Error, Point2};

/// [`polygon::triangulate`] on rings decoded by [`rings`] (up to 64 vertices): when it
/// succeeds, the triangles pass [`tiles`] (strictly counter-clockwise, inside, no overlaps,
/// areas summing to the polygon's exactly); on input that [`strictly_simple`] accepts it
/// succeeds, with n + 2k − 2 triangles for n vertices and k holes. Refusals of other input
/// are not judged (weakly simple rings are allowed but not required). Bad input: a NaN or
/// infinite coordinate is `NonFinite` naming the flattened index, no ring `TooFewPoints`.
///
/// # Panics
/// On the first violation, with the rings as a paste-ready literal.
///
/// ```
/// tessera_testing::fuzz::check_polygon(b"\x00\x00\xc3 a star polygon, then edits");
/// ```
pub fn check_polygon(data: &[u8]) {
    let rings = rings(data, 64);
    let flat: Vec<Point2> = rings.iter().flatten().copied().collect();
    let lit = || rings_literal(&rings);
    let r = polygon::triangulate(&rings);
    if first_non_finite(&flat).is_some() || rings.is_empty() {
        if rings.is_empty() {
            assert!(
                matches!(r, Err(Error::TooFewPoints { .. })),
                "polygon::triangulate of no ring: {r:?}"
            );
        } else {
            expect_input_error("polygon::triangulate", &flat, &r);
        }
        return;
    }
    let strict = strictly_simple(&rings);
    match r {
        Ok(triangles) => {
            if let Err(why) = tiles(&rings, &triangles) {
                panic!(
                    "polygon::triangulate: {why}; triangles {triangles:?} of {}",
                    lit()
                );
            }
            if strict.is_ok() {
                let n: usize = rings.iter().map(|r| without_repeats(r).len()).sum();
                let k = rings.len() - 1;
                assert_eq!(
                    triangles.len(),
                    n + 2 * k - 2,
                    "polygon::triangulate: not n + 2k - 2 triangles on {}",
                    lit()
                );
            }
        }
        Err(e) => {
            if strict.is_ok() {
                panic!(
                    "polygon::triangulate refuses a simple polygon: {e} on {}",
                    lit()
                );
            }
        }
    }
}
