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
//! seeded family from [`gen2::mixed`] (uniform, grid, collinear, cocircular, duplicates, on
//! hull edges, scaled to 1e±300 or offset; in 3D one of the [`gen3`] families) of 8 to 135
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

use std::cmp::Ordering;
use std::collections::BTreeSet;
use std::fmt::Write as _;

use crate::rng::Rng;
use crate::{gen2, gen3, oracle2, oracle3, oracle_tri};
use tessera::delaunay;
use tessera::hull::{self, measures, Algorithm, HullOptions};
use tessera::hull3d::{self, Hull3};
use tessera::predicates::{self, exact};
use tessera::triangulate::{self, Method};
use tessera::triangulation::Triangulation;
use tessera::validate;
use tessera::{Error, Point2, Point3};

/// Powers of two: exact scalings of the small integers (2⁻¹⁰⁷⁴ makes them subnormal).
const SCALES: [i32; 8] = [0, 0, -30, 30, -520, 520, -1074, 960];
/// Offsets in units of the scale: integers up to 2⁵⁰ + 64 stay exact in 53 bits.
const OFFSETS: [f64; 8] = [
    0.0,
    0.0,
    0.0,
    1048576.0,
    -1099511627776.0,
    1125899906842624.0,
    3.0,
    -7.0,
];
/// Values that often break floating-point code.
const SPECIALS: [f64; 14] = [
    0.0,
    -0.0,
    f64::MIN_POSITIVE,
    -f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    f64::MAX,
    f64::MIN,
    2.220446049250313e-16, // the machine epsilon
    1.0000000000000002,    // the successor of 1
    1e-300,
    1e300,
    0.1,
    1.0 / 3.0,
];
/// Bad input, rare on purpose (4 of 256 selector values behind one tag of 16): most inputs
/// must reach the algorithms.
const NON_FINITE: [f64; 4] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -f64::NAN];

/// A reader that yields zero once the bytes run out.
struct Bytes<'a> {
    data: &'a [u8],
    pos: usize,
}

impl Bytes<'_> {
    fn done(&self) -> bool {
        self.pos >= self.data.len()
    }

    fn u8(&mut self) -> u8 {
        let b = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos += 1;
        b
    }

    fn u64(&mut self) -> u64 {
        (0..8).fold(0u64, |acc, _| (acc << 8) | u64::from(self.u8()))
    }
}

/// `2^e` for `e` in −1074..=1023, built from bits (no rounding, no `powi` surprises).
fn pow2(e: i32) -> f64 {
    if e >= -1022 {
        f64::from_bits(((e + 1023) as u64) << 52)
    } else {
        f64::from_bits(1u64 << (e + 1074))
    }
}

/// The next `f64` above `x` (`f64::next_up`, which needs a newer Rust than the MSRV).
fn step_up(x: f64) -> f64 {
    if x.is_nan() || x == f64::INFINITY {
        x
    } else if x == 0.0 {
        f64::from_bits(1)
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() + 1)
    } else {
        f64::from_bits(x.to_bits() - 1)
    }
}

/// Moves `x` by `steps` units in the last place (towards +∞ when positive).
fn nudge(mut x: f64, steps: i32) -> f64 {
    for _ in 0..steps.unsigned_abs() {
        x = if steps > 0 { step_up(x) } else { -step_up(-x) };
    }
    x
}

/// Decodes coordinates as described in the module docs.
struct Decoder<'a> {
    bytes: Bytes<'a>,
    scale: f64,
    offset: f64,
    /// Whether a generated family comes before the decoded points.
    family: bool,
    seen: Vec<f64>,
}

impl<'a> Decoder<'a> {
    fn new(data: &'a [u8]) -> Self {
        let mut bytes = Bytes { data, pos: 0 };
        let first = bytes.u8();
        let scale = pow2(SCALES[usize::from(first % 8)]);
        let offset = OFFSETS[usize::from(bytes.u8() % 8)];
        Decoder {
            bytes,
            scale,
            offset,
            family: first >= 128,
            seen: Vec::new(),
        }
    }

    /// The family's size (at most `max`) and seed, when there is one.
    fn family(&mut self, max: usize) -> Option<(usize, u64)> {
        if !self.family {
            return None;
        }
        let n = (usize::from(self.bytes.u8() % 128) + 8).min(max);
        Some((n, u64::from(self.bytes.u8())))
    }

    /// Lets later copies (tag 12) reuse the family's coordinates: points on its lines.
    fn remember<const D: usize>(&mut self, points: &[[f64; D]]) {
        self.seen.extend(points.iter().flatten());
    }

    fn int(&self, v: f64) -> f64 {
        // v + offset is an integer below 2⁵¹ and the scale a power of two with room to
        // spare at both ends: no rounding, so exact degeneracies survive.
        (v + self.offset) * self.scale
    }

    fn coord(&mut self) -> f64 {
        let tag = self.bytes.u8();
        let x = match tag >> 4 {
            0..=5 => {
                let v = (self.bytes.u8() % 9) as i8 - 4;
                self.int(f64::from(v))
            }
            6..=9 => {
                let v = (self.bytes.u8() % 128) as i8 - 64;
                self.int(f64::from(v))
            }
            10 | 11 => {
                let v = (self.bytes.u8() % 9) as i8 - 4;
                nudge(self.int(f64::from(v)), i32::from(tag % 7) - 3)
            }
            12 => match self.seen.len() {
                0 => self.int(0.0),
                n => self.seen[usize::from(self.bytes.u8()) % n],
            },
            13 => match self.bytes.u8() {
                b @ 252.. => NON_FINITE[usize::from(b - 252)],
                b => SPECIALS[usize::from(b) % SPECIALS.len()],
            },
            _ => f64::from_bits(self.bytes.u64()),
        };
        self.seen.push(x);
        x
    }
}

/// Up to `max` 2D points decoded from `data` (see the module docs); may contain NaN or
/// infinities.
///
/// ```
/// let pts = tessera_testing::fuzz::points2(&[0, 0, 0, 5, 0, 6], 8);
/// assert_eq!(pts, vec![[1.0, 2.0]]);
/// ```
pub fn points2(data: &[u8], max: usize) -> Vec<Point2> {
    let mut d = Decoder::new(data);
    let mut out = match d.family(max) {
        Some((n, seed)) => gen2::mixed(n, seed),
        None => Vec::new(),
    };
    d.remember(&out);
    while !d.bytes.done() && out.len() < max {
        out.push([d.coord(), d.coord()]);
    }
    out
}

/// Up to `max` 3D points decoded from `data` (see the module docs); may contain NaN or
/// infinities.
///
/// ```
/// let pts = tessera_testing::fuzz::points3(&[0, 0, 0, 5, 0, 6, 0, 7], 8);
/// assert_eq!(pts, vec![[1.0, 2.0, 3.0]]);
/// ```
pub fn points3(data: &[u8], max: usize) -> Vec<Point3> {
    let mut d = Decoder::new(data);
    let mut out = match d.family(max) {
        Some((n, seed)) => match seed % 7 {
            0 => gen3::cube(n, seed),
            1 => gen3::sphere(n, seed),
            2 => gen3::small_grid(n, 3, seed),
            3 => gen3::many_on_face(n.saturating_sub(8), seed),
            4 => gen3::duplicates(n, seed),
            5 => gen3::coplanar(n, seed),
            _ => gen3::snapped_sphere(n, 8, seed),
        },
        None => Vec::new(),
    };
    out.truncate(max);
    d.remember(&out);
    while !d.bytes.done() && out.len() < max {
        out.push([d.coord(), d.coord(), d.coord()]);
    }
    out
}

/// A coordinate as a Rust expression that reproduces it exactly (`{:?}` of a finite `f64` is
/// the shortest round-trip literal).
///
/// ```
/// use tessera_testing::fuzz::coordinate_literal;
/// assert_eq!(coordinate_literal(0.1), "0.1");
/// assert_eq!(coordinate_literal(-0.0), "-0.0");
/// assert_eq!(coordinate_literal(f64::NAN), "f64::NAN");
/// assert_eq!(coordinate_literal(f64::NEG_INFINITY), "f64::NEG_INFINITY");
/// ```
pub fn coordinate_literal(x: f64) -> String {
    if x.is_nan() {
        "f64::NAN".into()
    } else if x == f64::INFINITY {
        "f64::INFINITY".into()
    } else if x == f64::NEG_INFINITY {
        "f64::NEG_INFINITY".into()
    } else {
        format!("{x:?}")
    }
}

/// Points as a paste-ready Rust array literal, `[[x, y], ...]`.
///
/// ```
/// let s = tessera_testing::fuzz::points_literal(&[[1.0, 2.5], [0.0, -1e-300]]);
/// assert_eq!(s, "[[1.0, 2.5], [0.0, -1e-300]]");
/// ```
pub fn points_literal<const D: usize>(points: &[[f64; D]]) -> String {
    let mut s = String::from("[");
    for (i, p) in points.iter().enumerate() {
        if i > 0 {
            s.push_str(", ");
        }
        s.push('[');
        for (k, &c) in p.iter().enumerate() {
            if k > 0 {
                s.push_str(", ");
            }
            s.push_str(&coordinate_literal(c));
        }
        s.push(']');
    }
    s.push(']');
    s
}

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

/// Every fast predicate equals its exact reference (`predicates::exact`) on points decoded
/// from `data` (non-finite coordinates become zero), taken in sliding windows so that
/// repeated and related points meet.
///
/// # Panics
/// On the first disagreement, naming the predicate and its arguments.
///
/// ```
/// tessera_testing::fuzz::check_predicates(b"\x00\x00 collinear? cocircular?");
/// ```
pub fn check_predicates(data: &[u8]) {
    let p2 = finite(&points2(data, 24));
    let p3 = finite(&points3(data, 16));
    let m = finite(&points2(data.get(1..).unwrap_or(&[]), 24));
    let n2 = p2.len().max(1);
    let at2 = |i: usize| p2.get(i % n2).copied().unwrap_or([0.0, 0.0]);
    let n3 = p3.len().max(1);
    let at3 = |i: usize| p3.get(i % n3).copied().unwrap_or([0.0; 3]);
    macro_rules! same {
        ($name:ident($($arg:expr),+)) => {{
            let (fast, slow) = (predicates::$name($($arg),+), exact::$name($($arg),+));
            assert_eq!(
                fast, slow,
                "predicates::{} disagrees with exact on {:?}",
                stringify!($name), ($($arg),+)
            );
        }};
    }
    for i in 0..p2.len().max(1) {
        let (a, b, c, d) = (at2(i), at2(i + 1), at2(i + 2), at2(i + 3));
        same!(orient2d(a, b, c));
        same!(incircle(a, b, c, d));
        same!(cross_sign(a, b, c, d));
        same!(dot_sign(a, b, c, d));
        same!(cmp_dist2(a, b, c, d));
        same!(cmp_line_distance(a, b, c, d));
        // `m` from a differently aligned decoding, and the points' own coordinates (where
        // tangency is likeliest).
        let mx = m.get(i % m.len().max(1)).map_or(0.0, |q| q[0]);
        for x in [mx, a[0], d[0], d[1]] {
            same!(cmp_circle_max_x(a, b, c, x));
        }
    }
    for i in 0..p3.len().max(1) {
        let (a, b, c, d, e) = (at3(i), at3(i + 1), at3(i + 2), at3(i + 3), at3(i + 4));
        same!(orient3d(a, b, c, d));
        same!(insphere(a, b, c, d, e));
        same!(cmp_dist3(a, b, c, d));
        same!(cmp_plane_distance(a, b, c, d, e));
    }
}

const HULL_ALGORITHMS: [Algorithm; 9] = [
    Algorithm::GiftWrap,
    Algorithm::Graham,
    Algorithm::Monotone,
    Algorithm::DivideConquer,
    Algorithm::Quickhull,
    Algorithm::Chan,
    Algorithm::AklToussaint,
    Algorithm::Melkman,
    Algorithm::Auto,
];

/// 2D hulls: every [`Algorithm`], with and without collinear points, returns the same list,
/// which is the brute-force [`oracle2::hull`] for up to 24 points; the farthest and closest
/// pairs are as far/close as the brute-force pairs; every point is located inside or on the
/// hull. Bad input is the right error from every algorithm.
///
/// # Panics
/// On the first violation, with the points as a paste-ready literal.
///
/// ```
/// tessera_testing::fuzz::check_hull(b"\x00\x00 a small grid of points");
/// ```
pub fn check_hull(data: &[u8]) {
    let pts = points2(data, 300);
    let lit = || points_literal(&pts);
    for keep_collinear in [false, true] {
        let mut first: Option<Vec<u32>> = None;
        for algorithm in HULL_ALGORITHMS {
            let opts = HullOptions {
                algorithm,
                keep_collinear,
            };
            let r = hull::convex_hull_with(&pts, opts);
            if expect_input_error(&format!("{opts:?}"), &pts, &r) {
                continue;
            }
            let h = r.unwrap_or_else(|e| panic!("{opts:?}: {e:?} on {}", lit()));
            match &first {
                None => {
                    if pts.len() <= 24 {
                        let want = oracle2::hull(&pts, keep_collinear);
                        assert_eq!(h, want, "{opts:?} differs from the oracle on {}", lit());
                    }
                    first = Some(h);
                }
                Some(f) => assert_eq!(&h, f, "{opts:?} differs from GiftWrap on {}", lit()),
            }
        }
    }
    check_measures(&pts);
}

fn check_measures(pts: &[Point2]) {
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

/// A seeded shuffle driven by the input bytes.
fn permutation(data: &[u8], n: usize) -> Vec<usize> {
    let seed = data.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3)
    });
    let mut rng = Rng::new(seed);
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
pub const CHECKS: [(&str, Check); 6] = [
    ("predicates", check_predicates),
    ("hull", check_hull),
    ("hull3d", check_hull3d),
    ("delaunay", check_delaunay),
    ("triangulate", check_triangulate),
    ("voronoi", check_voronoi),
];

/// Voronoi cells of the decoded sites (up to 120), clipped to three regions around them (the
/// box enlarged, a box cutting through them, a square with a square hole: the convex and the
/// polygon paths): the cells tile each region (their areas sum to its area, relative 1e-9,
/// wherever the areas are normal numbers), every directed cell edge is used once and its
/// reverse, if used, by another cell, and none has length zero (where the sites are far
/// enough apart for the coordinates to resolve their cells), a kept site strictly inside the
/// region has a non-empty cell (it lies in it) and no coordinate is NaN, dropped duplicates
/// have empty ones; [`tessera::voronoi::Voronoi::cells`]
/// and [`tessera::voronoi::Voronoi::into_cells`] agree. Bad input (non-finite, fewer than 2
/// distinct sites) is the right error.
///
/// # Panics
/// On the first violation, with the sites as a paste-ready literal.
///
/// ```
/// tessera_testing::fuzz::check_voronoi(b"\x00\x00 sites on a grid, some cocircular");
/// ```
pub fn check_voronoi(data: &[u8]) {
    use tessera::voronoi::{Region, Voronoi};
    let pts = points2(data, 120);
    let lit = || points_literal(&pts);
    let r = Voronoi::new(&pts);
    if expect_input_error("Voronoi::new", &pts, &r) {
        return;
    }
    let distinct = pts.len() - tessera::input::duplicates(&pts).len();
    let vor = match r {
        Err(Error::TooFewPoints { .. }) if distinct < 2 => return,
        Err(e) => panic!("Voronoi::new: {e:?} on {}", lit()),
        Ok(_) if distinct < 2 => panic!("Voronoi::new: Ok with {distinct} distinct sites"),
        Ok(v) => v,
    };
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in &pts {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    // Regions from the box's centre and half-width (halved first: no overflow near f64::MAX).
    let c = [lo[0] * 0.5 + hi[0] * 0.5, lo[1] * 0.5 + hi[1] * 0.5];
    let w = (hi[0] * 0.5 - lo[0] * 0.5).max(hi[1] * 0.5 - lo[1] * 0.5);
    let at = |x: f64, y: f64| [c[0] + x * w, c[1] + y * w];
    let square = |s: f64| vec![at(-s, -s), at(s, -s), at(s, s), at(-s, s)];
    let regions = [
        Region::rect(at(-1.25, -1.25), at(1.25, 1.25)),
        Region::rect(at(-0.3, -0.45), at(0.35, 0.2)),
        Region::polygon(&[square(1.1), square(0.4)]),
    ];
    // Cells thinner than the rounding of the coordinates (sites 1e-300 apart seen at 1e225,
    // or a grid of the smallest subnormals, whose Voronoi vertices fall between two floats)
    // round onto each other: their edges are checked only where the sites are resolved.
    let magnitude = pts.iter().fold(w, |m, p| m.max(p[0].abs()).max(p[1].abs()));
    let nearest_gap = |p: Point2| {
        pts.iter()
            .filter(|q| **q != p)
            .map(|q| (q[0] - p[0]).hypot(q[1] - p[1]))
            .fold(f64::INFINITY, f64::min)
    };
    let min_gap = pts
        .iter()
        .map(|&p| nearest_gap(p))
        .fold(f64::INFINITY, f64::min);
    let resolved = min_gap > magnitude * ROUNDING * (1u64 << 12) as f64
        && min_gap > f64::MIN_POSITIVE * (1u64 << 52) as f64;
    let kept: Vec<bool> = {
        let mut k = vec![true; pts.len()];
        for d in vor.triangulation().duplicates() {
            k[d[0] as usize] = false;
        }
        k
    };
    for (name, region) in ["outer box", "inner box", "square with a hole"]
        .into_iter()
        .zip(regions)
    {
        // Degenerate boxes (collinear sites: no height) are refused, rightly.
        let Ok(region) = region else { continue };
        let cells = vor.cells(&region);
        let what = || format!("{name} {:?}: {}", region.rings(), lit());
        assert_eq!(cells.len(), pts.len(), "{}", what());
        let v = cells.vertices();
        let mut seen: std::collections::HashMap<(u32, u32), u32> = Default::default();
        let mut total = 0.0;
        for cell in cells.iter() {
            let s = cell.site();
            if !kept[s as usize] {
                assert!(cell.is_empty(), "dropped copy {s} has a cell: {}", what());
                continue;
            }
            // It contains the disk of half its distance to the nearest other site (clipped
            // by the region, at most halved): where that radius is far above the rounding of
            // the coordinates, the cell cannot round away.
            let p = pts[s as usize];
            let gap = nearest_gap(p);
            let roomy = gap.is_finite() && gap > magnitude * ROUNDING * 1024.0;
            if roomy && region.contains(p) && !on_region_boundary(&region, p) {
                assert!(!cell.is_empty(), "site {s} inside has no cell: {}", what());
            }
            for ring in cell.part_indices().chain(cell.hole_indices()) {
                assert!(ring.len() >= 3, "site {s}: ring {ring:?}: {}", what());
                if !resolved {
                    continue;
                }
                for i in 0..ring.len() {
                    let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
                    assert_ne!(v[a as usize], v[b as usize], "zero-length edge: {}", what());
                    let before = seen.insert((a, b), s);
                    assert!(before.is_none(), "edge {a}->{b} twice: {}", what());
                }
            }
            for ring in cell.parts().iter().chain(&cell.holes()) {
                assert!(
                    ring.iter().all(|q| !q[0].is_nan() && !q[1].is_nan()),
                    "site {s}: NaN in {ring:?}: {}",
                    what()
                );
            }
            total += cell.area();
        }
        for (&(a, b), &s) in &seen {
            if let Some(&t) = seen.get(&(b, a)) {
                assert_ne!(s, t, "an edge and its reverse in cell {s}: {}", what());
            }
        }
        let area = region.area();
        if area.is_normal() && total.is_finite() && area > f64::MIN_POSITIVE * 1e30 {
            // Bisector crossings are rounded off slanted edges by an ulp of the coordinates.
            let [rlo, rhi] = region.bbox();
            let big = rlo.iter().chain(&rhi).fold(0.0f64, |m, x| m.max(x.abs()));
            let per = 2.0 * ((rhi[0] - rlo[0]) + (rhi[1] - rlo[1])) * 2.0;
            let tol = (1e-9 * area).max(8.0 * per * big * ROUNDING);
            assert!(
                (total - area).abs() <= tol,
                "cell areas sum to {total}, region {area}: {}",
                what()
            );
        }
        let moved = Voronoi::new(&pts)
            .unwrap_or_else(|e| panic!("Voronoi::new again: {e:?}"))
            .into_cells(&region);
        // Bit for bit: a vertex beyond the range of f64 is not a number.
        let bits =
            |v: &[Point2]| -> Vec<[u64; 2]> { v.iter().map(|p| p.map(f64::to_bits)).collect() };
        assert_eq!(
            bits(moved.vertices()),
            bits(v),
            "into_cells vertices: {}",
            what()
        );
        for s in 0..pts.len() as u32 {
            assert_eq!(
                moved.cell(s).parts(),
                cells.cell(s).parts(),
                "into_cells cell {s}: {}",
                what()
            );
        }
    }
}

/// The relative spacing of `f64` at 1 (2⁻⁵²): the oracle's tolerances for rounded
/// coordinates (areas, resolution) are in its units. Never a decision of the library.
const ROUNDING: f64 = 1.0 / (1u64 << 52) as f64;

/// Is `p` on the boundary of `region` (exactly: on one of its edges)?
fn on_region_boundary(region: &tessera::voronoi::Region, p: Point2) -> bool {
    region.rings().iter().any(|ring| {
        (0..ring.len()).any(|i| oracle2::on_segment(ring[i], ring[(i + 1) % ring.len()], p))
    })
}

/// A hex dump of `data` as a Rust byte-string literal, for regression tests.
///
/// ```
/// assert_eq!(tessera_testing::fuzz::bytes_literal(&[0, 65, 255]), "b\"\\x00\\x41\\xff\"");
/// ```
pub fn bytes_literal(data: &[u8]) -> String {
    let mut s = String::from("b\"");
    for b in data {
        let _ = write!(s, "\\x{b:02x}");
    }
    s.push('"');
    s
}
