//! Bytes into points: the one decoder every check reads its input with (see the [module
//! docs](super) for the encoding).

use crate::{gen2, gen3};
use tessera::{Point2, Point3};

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
pub(super) struct Decoder<'a> {
    bytes: Bytes<'a>,
    scale: f64,
    offset: f64,
    /// Whether a generated family comes before the decoded points.
    family: bool,
    seen: Vec<f64>,
}

impl<'a> Decoder<'a> {
    pub(super) fn new(data: &'a [u8]) -> Self {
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

    /// The next byte (zero once they run out).
    pub(super) fn byte(&mut self) -> u8 {
        self.bytes.u8()
    }

    /// Whether every byte has been read.
    pub(super) fn done(&self) -> bool {
        self.bytes.done()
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

    pub(super) fn int(&self, v: f64) -> f64 {
        // v + offset is an integer below 2⁵¹ and the scale a power of two with room to
        // spare at both ends: no rounding, so exact degeneracies survive.
        (v + self.offset) * self.scale
    }

    pub(super) fn coord(&mut self) -> f64 {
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

/// Integer points `(x, y)` sorted by their exact angle around the origin (from the positive x
/// axis, counter-clockwise), one per direction (the first given): the vertices of a polygon
/// that is star-shaped around the origin. Integers below 2⁶² in size: exact in `i64`.
fn star(points: &[[i64; 2]]) -> Vec<[i64; 2]> {
    let upper = |p: [i64; 2]| p[1] > 0 || (p[1] == 0 && p[0] > 0);
    let cross = |a: [i64; 2], b: [i64; 2]| a[0] * b[1] - a[1] * b[0];
    let mut out: Vec<[i64; 2]> = Vec::new();
    for &p in points {
        let same_direction = |q: &[i64; 2]| upper(*q) == upper(p) && cross(*q, p) == 0;
        if p != [0, 0] && !out.iter().any(same_direction) {
            out.push(p);
        }
    }
    out.sort_by(|&a, &b| upper(b).cmp(&upper(a)).then_with(|| 0.cmp(&cross(a, b))));
    out
}

/// Up to `extra` integer points of the square annulus `inner ≤ max(|x|, |y|) ≤ outer`, two
/// bytes each, after the four axis points at `outer` (which keep every angular gap at most
/// 90°).
fn annulus(d: &mut Decoder<'_>, extra: usize, inner: i64, outer: i64) -> Vec<[i64; 2]> {
    let mut pts = vec![[outer, 0], [0, outer], [-outer, 0], [0, -outer]];
    let span = 2 * outer + 1;
    for _ in 0..extra {
        let mut p = [0, 0].map(|_| i64::from(d.byte()) % span - outer);
        if p[0].abs() < inner && p[1].abs() < inner {
            // Pushed out along its larger coordinate.
            let k = usize::from(p[1].abs() > p[0].abs());
            p[k] += if p[k] < 0 { -inner } else { inner };
        }
        pts.push(p);
    }
    pts
}

/// Rings (ring 0 the outer boundary, the others holes) decoded from `data`, at most `max`
/// vertices in all, for the polygon, medial axis and fracture checks. After the two header
/// bytes (scale, offset), a mode byte:
///
/// * below 64: raw rings, 1 to 3 of up to 11 decoded vertices each (often invalid: crossing
///   edges, holes outside, too few vertices);
/// * otherwise (64 + k, k = 0..=4 holes, modulo 5) a valid polygon built on integers: an outer ring star-shaped around the
///   origin with vertices at Chebyshev radius 32 to 64 (so it contains the disk of radius
///   22), and up to four holes, star-shaped around (±8, ±8) within Chebyshev radius 6,
///   each in its own quadrant; all times a small integer factor, then scaled and offset
///   exactly.
///
/// Then each remaining byte pair edits the rings: reverse or rotate a ring, repeat its
/// closing vertex or one vertex, move or insert a vertex (a decoded point), insert a
/// zero-width spike, swap two rings, drop a ring, insert the rounded midpoint of an edge.
///
/// ```
/// use tessera_testing::fuzz::rings;
/// // Raw mode, one ring of three vertices (tag 0: small integers).
/// let r = rings(&[0, 0, 0, 0, 3, 0, 4, 0, 4, 0, 5, 0, 4, 0, 4, 0, 5], 64);
/// assert_eq!(r, vec![vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]]);
/// let star = rings(&[0, 0, 66, 7, 1], 64); // mode 64 + 2: two holes
/// assert_eq!(star.len(), 3);
/// assert!(tessera_testing::oracle_polygon::strictly_simple(&star).is_ok());
/// ```
pub fn rings(data: &[u8], max: usize) -> Vec<Vec<Point2>> {
    let mut d = Decoder::new(data);
    let mode = d.byte();
    let mut rings: Vec<Vec<Point2>> = Vec::new();
    let mut total = 0;
    if mode < 64 {
        let count = 1 + usize::from(d.byte() % 3);
        for _ in 0..count {
            let len = usize::from(d.byte() % 12).min(max - total.min(max));
            total += len;
            rings.push((0..len).map(|_| [d.coord(), d.coord()]).collect());
        }
    } else {
        let holes = usize::from((mode - 64) % 5);
        let factor = 1 + i64::from(d.byte() % 4);
        let extra = usize::from(d.byte() % 20).min(max.saturating_sub(4 + 4 * holes));
        let mut polygon = vec![star(&annulus(&mut d, extra, 32, 64))];
        for h in 0..holes {
            let room = max.saturating_sub(polygon.iter().map(Vec::len).sum::<usize>() + 4);
            let extra = usize::from(d.byte() % 8).min(room);
            let centre = [[8, 8], [-8, 8], [-8, -8], [8, -8]][h];
            let ring: Vec<[i64; 2]> = star(&annulus(&mut d, extra, 2, 6))
                .into_iter()
                .map(|p| [p[0] + centre[0], p[1] + centre[1]])
                .collect();
            polygon.push(ring);
        }
        for ring in polygon {
            let ring: Vec<Point2> = ring
                .into_iter()
                .map(|p| p.map(|c| d.int((c * factor) as f64)))
                .collect();
            total += ring.len();
            rings.push(ring);
        }
    }
    // Edits, while bytes remain (at most 8, and never past `max` vertices).
    for _ in 0..8 {
        if d.done() || rings.is_empty() {
            break;
        }
        let op = d.byte();
        let k = usize::from(d.byte()) % rings.len();
        let len = rings[k].len();
        let at = usize::from(op >> 4) % len.max(1);
        match op % 9 {
            0 => rings[k].reverse(),
            1 => rings[k].rotate_left(at),
            2 if len > 0 && total < max => {
                let first = rings[k][0];
                rings[k].push(first);
                total += 1;
            }
            3 if len > 0 && total < max => {
                let v = rings[k][at];
                rings[k].insert(at, v);
                total += 1;
            }
            4 if len > 0 => rings[k][at] = [d.coord(), d.coord()],
            5 if total < max => {
                rings[k].insert(at.min(len), [d.coord(), d.coord()]);
                total += 1;
            }
            6 if len > 0 && total + 2 <= max => {
                let v = rings[k][at];
                let tip = [d.coord(), d.coord()];
                rings[k].splice(at + 1..at + 1, [tip, v]);
                total += 2;
            }
            7 => {
                let j = usize::from(op >> 4) % rings.len();
                rings.swap(k, j);
            }
            8 if rings.len() > 1 => {
                total -= len;
                rings.remove(k);
            }
            _ if len > 1 && total < max => {
                let (a, b) = (rings[k][at], rings[k][(at + 1) % len]);
                rings[k].insert(at + 1, [a[0] * 0.5 + b[0] * 0.5, a[1] * 0.5 + b[1] * 0.5]);
                total += 1;
            }
            _ => {}
        }
    }
    rings
}
