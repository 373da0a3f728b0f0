//! The medial axis: a well-formed graph of inside vertices whose radii are the distances to
//! the nearest samples.

use super::{rings, rings_literal};
use crate::oracle_polygon::{boundary_distance, contains};
use tessera::medial::{medial_axis, Options, Sampling};
use tessera::{polygon, Error, Point2};

/// The options for `data`: its last byte picks vertex sampling or a spacing of 1/4 to 1/32
/// of the bounding box's diagonal, and which of the λ, angle and branch filters are on.
fn options(data: &[u8], diagonal: f64) -> Options {
    let b = data.last().copied().unwrap_or(0);
    let sampling = match b % 5 {
        0 => Sampling::Vertices,
        k => Sampling::Spacing(diagonal / f64::from(2u32 << k)),
    };
    // A spacing that underflows (a subnormal outline) would be a bad option, not bad rings.
    let sampling = match sampling {
        Sampling::Spacing(s) if !s.is_normal() => Sampling::Vertices,
        s => s,
    };
    let spacing = match sampling {
        Sampling::Spacing(s) => s,
        Sampling::Vertices => diagonal / 16.0,
    };
    Options {
        sampling,
        lambda: if b & 0x20 != 0 { 3.0 * spacing } else { 0.0 },
        angle: if b & 0x40 != 0 { 60.0 } else { 0.0 },
        min_branch: if b & 0x80 != 0 { 2.0 * spacing } else { 0.0 },
    }
}

/// [`medial_axis`] of rings decoded by [`rings`] (up to 28 vertices) with options from the
/// last byte: it refuses exactly what [`polygon::triangulate`] refuses, with the same error
/// (or `Degenerate`, which it documents for boundaries it cannot recover); otherwise radii
/// finite and non-negative (zero only where a centre rounds onto a sample), one per vertex; edges `i < j` within range, each in exactly one
/// polyline; every vertex in the closed polygon or within 10⁻⁹ of its size (plus a few ulps)
/// of the boundary; every radius the distance to the nearest sample (brute force, relative
/// 10⁻⁶ plus ulps of the vertex: a centre of a thin triangle is rounded by far more than an
/// ulp); no more independent cycles than holes.
///
/// # Panics
/// On the first violation, with the rings as a paste-ready literal.
///
/// ```
/// tessera_testing::fuzz::check_medial(b"\x00\x00\x41\x01\x03 a star with a hole\x01");
/// ```
pub fn check_medial(data: &[u8]) {
    let rings = rings(data, 28);
    let lit = || rings_literal(&rings);
    let flat: Vec<Point2> = rings.iter().flatten().copied().collect();
    let expected = polygon::triangulate(&rings);
    let Some([lo, hi]) = tessera::point::bbox2(&flat) else {
        assert!(
            medial_axis(&rings, &Options::default()).is_err(),
            "no vertices: Ok"
        );
        return;
    };
    let diagonal = (hi[0] - lo[0]).hypot(hi[1] - lo[1]);
    if !diagonal.is_finite() || diagonal == 0.0 {
        assert!(expected.is_err() || !diagonal.is_finite());
        return;
    }
    // Subnormal shapes: circumcentres and radii underflow (a NaN radius: see
    // medial::subnormal_square_radius_is_nan in tests/all/fuzz_replay.rs); the axis is checked
    // where the coordinates resolve it.
    let resolved = diagonal < 2f64.powi(500)
        && flat
            .iter()
            .flatten()
            .all(|&c| c == 0.0 || c.abs() > f64::MIN_POSITIVE * (1u64 << 53) as f64);
    let o = options(data, diagonal);
    let got = medial_axis(&rings, &o);
    let axis = match (expected, got) {
        (Err(a), Err(b)) => {
            assert_eq!(
                a,
                b,
                "medial_axis and polygon::triangulate disagree on {}",
                lit()
            );
            return;
        }
        (Err(e), Ok(_)) => panic!(
            "medial_axis accepts what polygon::triangulate refuses ({e}): {}",
            lit()
        ),
        (Ok(_), Err(Error::Degenerate { .. })) => return,
        (Ok(_), Err(e)) => panic!("medial_axis {o:?}: {e} on {}", lit()),
        (Ok(_), Ok(_)) if !resolved => return,
        (Ok(_), Ok(axis)) => axis,
    };
    let what = || format!("medial_axis {o:?} on {}", lit());
    let n = axis.vertices().len();
    assert_eq!(axis.radii().len(), n, "radii: {}", what());
    // Zero where a circumcentre rounds onto a sample (a spacing of a few ulps).
    assert!(
        axis.radii().iter().all(|r| r.is_finite() && *r >= 0.0),
        "a radius not finite and non-negative: {}",
        what()
    );
    assert!(
        axis.edges()
            .iter()
            .all(|e| e[0] < e[1] && (e[1] as usize) < n),
        "an edge out of order or range: {}",
        what()
    );
    let mut in_lines: Vec<[u32; 2]> = Vec::new();
    for l in axis.polylines() {
        assert!(!l.is_empty(), "an empty polyline: {}", what());
        in_lines.extend(l.windows(2).map(|w| [w[0].min(w[1]), w[0].max(w[1])]));
    }
    in_lines.sort_unstable();
    let mut edges = axis.edges().to_vec();
    edges.sort_unstable();
    assert_eq!(
        in_lines,
        edges,
        "polylines do not cover each edge once: {}",
        what()
    );
    let samples = axis.samples();
    let ulp = f64::EPSILON;
    for (i, (&v, &r)) in axis.vertices().iter().zip(axis.radii()).enumerate() {
        let size = v[0].abs() + v[1].abs();
        let tol = 1e-9 * diagonal + 64.0 * ulp * size;
        assert!(
            contains(&rings, v) || boundary_distance(&rings, v) <= tol,
            "vertex {i} {v:?} outside: {}",
            what()
        );
        let near = samples
            .iter()
            .map(|s| (s[0] - v[0]).hypot(s[1] - v[1]))
            .fold(f64::INFINITY, f64::min);
        assert!(
            (near - r).abs() <= 1e-6 * r + 4.0 * ulp * size,
            "vertex {i}: radius {r}, nearest sample at {near}: {}",
            what()
        );
    }
    // Independent cycles: edges − vertices + components (vertices in no edge count alone).
    let mut comp: Vec<usize> = (0..n).collect();
    fn root(c: &mut [usize], mut x: usize) -> usize {
        while c[x] != x {
            c[x] = c[c[x]];
            x = c[x];
        }
        x
    }
    let mut merges = 0;
    for e in axis.edges() {
        let (a, b) = (
            root(&mut comp, e[0] as usize),
            root(&mut comp, e[1] as usize),
        );
        if a != b {
            comp[a] = b;
            merges += 1;
        }
    }
    let cycles = axis.edges().len() - merges;
    assert!(
        cycles < rings.len().max(1),
        "{cycles} cycles for {} holes: {}",
        rings.len() - 1,
        what()
    );
}
