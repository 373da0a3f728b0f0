//! The fuzz checks: each `check_*` function decodes arbitrary bytes into inputs and
//! **asserts** the library's contracts against an independent oracle, panicking with a
//! paste-ready point list on the first violation.
//!
//! They are shared by the cargo-fuzz targets in `fuzz/` (one thin target per function) and by
//! the `fuzz_replay` integration test, which runs them over the committed corpus and over
//! seeded random bytes so CI exercises them without cargo-fuzz.
//!
//! ## How bytes become points
//!
//! The first byte picks a power-of-two scale (from 2⁻¹⁰⁷⁴, where the integers below are
//! subnormal, up to 2⁹⁶⁰; its low three bits) and the second an offset (0 up to 2⁵⁰ units),
//! both applied without rounding. When the first byte is 128 or more, two more bytes choose a
//! seeded family from [`crate::gen2::mixed`] (uniform, grid, collinear, cocircular, duplicates, on
//! hull edges, scaled to 1e±300 or offset; in 3D one of the [`crate::gen3`] families) of 8 to 135
//! points, which come first. Then each coordinate starts with a tag byte choosing its form:
//!
//! * a small integer in −4..=4 or −64..=63 (most tags): grids, duplicates, collinear and
//!   cocircular sets are common and stay exact under the scale and offset;
//! * such an integer moved by up to 3 ulps: points a hair off lines and circles;
//! * a copy of an earlier coordinate: shared rows and columns, more duplicates;
//! * a special value (0, −0, the smallest subnormal, the largest finite, …, and rarely NaN or
//!   an infinity: bad input that must come back as an [`tessera::Error`]);
//! * eight bytes as raw `f64` bits.
//!
//! Missing bytes read as zero, so every byte string decodes, and the number of points is
//! capped per check to keep the brute-force oracles fast.
//!
//! ```
//! use tessera_testing::fuzz;
//! // Scale 1, offset 0, then (tag 0, value) pairs: the points (1, 2) and (3, 4).
//! let bytes = [0, 0, 0, 5, 0, 6, 0, 7, 0, 8];
//! assert_eq!(fuzz::points2(&bytes, 8), vec![[1.0, 2.0], [3.0, 4.0]]);
//! fuzz::check_hull(&bytes);
//! ```

mod cdt;
mod decode;
mod delaunay;
mod emst;
mod flip;
mod fracture;
mod hull;
mod hull3d;
mod literal;
mod measures;
mod medial;
mod nearest;
mod polygon;
mod predicates;
mod proximity;
mod triangulate;
mod validate;
mod voronoi;

pub use cdt::check_cdt;
pub use decode::{points2, points3, rings};
pub use delaunay::check_delaunay;
pub use emst::check_emst;
pub use flip::check_flip;
pub use fracture::check_fracture;
pub use hull::check_hull;
pub use hull3d::check_hull3d;
pub use literal::{bytes_literal, coordinate_literal, points_literal, rings_literal};
pub use measures::check_measures;
pub use medial::check_medial;
pub use nearest::check_nearest;
pub use polygon::check_polygon;
pub use predicates::check_predicates;
pub use proximity::check_proximity;
pub use triangulate::check_triangulate;
pub use validate::check_validate;
pub use voronoi::check_voronoi;

use tessera::triangulation::Triangulation;
use tessera::{Error, Point2};

/// A check function: decodes the bytes and panics on a broken contract.
///
/// ```
/// let c: tessera_testing::fuzz::Check = tessera_testing::fuzz::check_hull;
/// c(b"\x00\x00\x00\x05");
/// ```
pub type Check = fn(&[u8]);

/// Every check, by the name of its fuzz target (the directory under `fuzz/corpus/`).
///
/// ```
/// let names: Vec<&str> = tessera_testing::fuzz::CHECKS.iter().map(|c| c.0).collect();
/// assert!(names.contains(&"delaunay"));
/// ```
pub const CHECKS: [(&str, Check); 16] = [
    ("predicates", check_predicates),
    ("hull", check_hull),
    ("hull3d", check_hull3d),
    ("delaunay", check_delaunay),
    ("triangulate", check_triangulate),
    ("voronoi", check_voronoi),
    ("polygon", check_polygon),
    ("emst", check_emst),
    ("nearest", check_nearest),
    ("proximity", check_proximity),
    ("medial", check_medial),
    ("fracture", check_fracture),
    ("flip", check_flip),
    ("measures", check_measures),
    ("validate", check_validate),
    // Last, so that the seeded random inputs of the others stay what they were.
    ("cdt", check_cdt),
];

fn first_non_finite<const D: usize>(points: &[[f64; D]]) -> Option<usize> {
    points.iter().position(|p| p.iter().any(|c| !c.is_finite()))
}

/// Replaces non-finite coordinates by zero (the predicates' domain is the finite numbers).
fn finite<const D: usize>(points: &[[f64; D]]) -> Vec<[f64; D]> {
    points
        .iter()
        .map(|p| p.map(|c| if c.is_finite() { c } else { 0.0 }))
        .collect()
}

/// Checks the input-error contract shared by the 2D and 3D entry points: a non-finite
/// coordinate is `NonFinite` naming the first bad point, an empty input `TooFewPoints`.
/// Returns whether the input was bad (and the result checked).
fn expect_input_error<T, const D: usize>(
    what: &str,
    points: &[[f64; D]],
    result: &Result<T, Error>,
) -> bool {
    if let Some(index) = first_non_finite(points) {
        match result {
            Err(Error::NonFinite { index: i }) if *i == index => {}
            Err(e) => panic!(
                "{what}: {e:?} instead of NonFinite {{ index: {index} }} on {}",
                points_literal(points)
            ),
            Ok(_) => panic!(
                "{what}: Ok on non-finite point {index} of {}",
                points_literal(points)
            ),
        }
        return true;
    }
    if points.is_empty() {
        match result {
            Err(Error::TooFewPoints { .. }) => {}
            Err(e) => panic!("{what}: {e:?} instead of TooFewPoints on an empty input"),
            Ok(_) => panic!("{what}: Ok on an empty input"),
        }
        return true;
    }
    false
}

/// A seed from the input bytes (FNV-1a), for checks that draw more input from a generator.
fn byte_seed(data: &[u8]) -> u64 {
    data.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3)
    })
}

/// Rotates each triangle to start at its smallest vertex (keeping the orientation) and sorts.
fn canonical(triangles: impl IntoIterator<Item = [u32; 3]>) -> Vec<[u32; 3]> {
    let mut out: Vec<[u32; 3]> = triangles
        .into_iter()
        .map(|[a, b, c]| {
            if a < b && a < c {
                [a, b, c]
            } else if b < c {
                [b, c, a]
            } else {
                [c, a, b]
            }
        })
        .collect();
    out.sort_unstable();
    out
}

/// The counting identities of a triangulation of `n` points with `d` duplicates: `2n − 2 − h`
/// triangles and `3n − 3 − h` edges, or no triangles and the distinct points along the hull.
fn check_counts(what: &str, pts: &[Point2], t: &Triangulation) {
    let distinct = pts.len() - t.duplicates().len();
    let h = t.hull().len();
    if t.triangles().is_empty() {
        assert_eq!(
            h,
            distinct,
            "{what}: collinear hull on {}",
            points_literal(pts)
        );
        return;
    }
    assert_eq!(
        t.triangles().len() + 2 + h,
        2 * distinct,
        "{what}: t = 2n - 2 - h fails on {}",
        points_literal(pts)
    );
    assert_eq!(
        t.num_edges() + 3 + h,
        3 * distinct,
        "{what}: e = 3n - 3 - h fails on {}",
        points_literal(pts)
    );
}
