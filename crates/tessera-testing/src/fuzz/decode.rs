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
