//! Seeded generators of hard predicate inputs: nearly degenerate configurations a few ulps off
//! (rounded constructions plus nextafter steps), exactly degenerate integer configurations at
//! power-of-two scales down to the subnormals, scales 1e-300 … 1e300 with 1e15 offsets, mixed
//! magnitudes within one call, duplicates, and plain random points.

use tessera_testing::rng::Rng;

/// How many families each generator draws from (see `Gen::family`).
pub const FAMILIES: u64 = 6;

/// `x` moved by `k` representable doubles (staying finite).
pub fn ulps(x: f64, k: i64) -> f64 {
    let bits = x.to_bits() as i64;
    let ordered = if bits < 0 { -(bits & i64::MAX) } else { bits };
    let moved = ordered.saturating_add(k);
    let out = if moved < 0 {
        f64::from_bits(((-moved) as u64) | (1 << 63))
    } else {
        f64::from_bits(moved as u64)
    };
    if out.is_finite() {
        out
    } else {
        x
    }
}

/// Plain scales, plus the thresholds where degree-2…5 products under- or overflow
/// (1e-162, 1e-108, 1e-81, 1e-65 and 1e154, 1e102, 1e77, 1e61).
const SCALES: [f64; 18] = [
    1e-300, 1e-150, 1e-10, 1.0, 1.0, 1.0, 1e150, 1e300, 1e-308, 1e307, 1e-162, 1e-108, 1e-81,
    1e-65, 1e154, 1e102, 1e77, 1e61,
];

const MIXED: [f64; 12] = [
    0.0, 5e-324, 1e-310, 1e-300, 1e-200, 1e-150, 1e-10, 1.0, 1e15, 1e150, 1e200, 1e300,
];

pub struct Gen {
    pub rng: Rng,
}

#[derive(Clone, Copy)]
pub struct Transform {
    scale: f64,
    offset: [f64; 3],
}

impl Transform {
    pub fn apply<const D: usize>(&self, p: [f64; D]) -> [f64; D] {
        std::array::from_fn(|k| p[k] * self.scale + self.offset[k])
    }
}

impl Gen {
    pub fn new(seed: u64) -> Self {
        Gen {
            rng: Rng::new(seed),
        }
    }

    pub fn family(&mut self) -> u64 {
        self.rng.below(FAMILIES)
    }

    pub fn unit(&mut self) -> f64 {
        self.rng.range(-1.0, 1.0)
    }

    pub fn int(&mut self, n: i64) -> f64 {
        (self.rng.below((2 * n + 1) as u64) as i64 - n) as f64
    }

    pub fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.rng.below(xs.len() as u64) as usize]
    }

    pub fn point<const D: usize>(&mut self) -> [f64; D] {
        std::array::from_fn(|_| self.unit())
    }

    pub fn int_point<const D: usize>(&mut self, n: i64) -> [f64; D] {
        std::array::from_fn(|_| self.int(n))
    }

    /// A random coordinate of random magnitude (each call its own binade range).
    pub fn mixed(&mut self) -> f64 {
        let s = self.pick(&MIXED);
        let x = self.unit() * s;
        if self.rng.below(4) == 0 {
            // Also whole multiples of the smallest subnormal.
            self.int(5) * 5e-324
        } else {
            x
        }
    }

    pub fn mixed_point<const D: usize>(&mut self) -> [f64; D] {
        std::array::from_fn(|_| self.mixed())
    }

    /// x ↦ x·scale + offset: scales 1e-308 … 1e307, offsets 0, small or 1e15 times the scale.
    pub fn transform(&mut self) -> Transform {
        let scale = self.pick(&SCALES);
        let factor = match self.rng.below(4) {
            0 if scale <= 1e290 => 1e15 * self.int(3),
            1 => self.int(10),
            _ => 0.0,
        };
        let mut offset = [0.0; 3];
        for o in &mut offset {
            *o = factor * scale * self.rng.range(0.5, 1.5);
        }
        Transform { scale, offset }
    }

    /// 2^e for a random e in [-1074, 990] (exact scaling of small integers, subnormals included).
    pub fn pow2(&mut self) -> f64 {
        let e = self.rng.below(2065) as i32 - 1074;
        if e < -1022 {
            f64::from_bits(1u64 << (e + 1074))
        } else {
            f64::from_bits(((e + 1023) as u64) << 52)
        }
    }

    /// Moves about half of the coordinates by 1 to 4 ulps.
    pub fn jitter<const D: usize>(&mut self, pts: &mut [[f64; D]]) {
        for p in pts.iter_mut() {
            for x in p.iter_mut() {
                if self.rng.below(2) == 0 {
                    let k = self.rng.below(4) as i64 + 1;
                    *x = ulps(*x, if self.rng.below(2) == 0 { k } else { -k });
                }
            }
        }
    }

    /// Moves one random coordinate by one ulp (with probability 1/2).
    pub fn nudge<const D: usize>(&mut self, pts: &mut [[f64; D]]) {
        if self.rng.below(2) == 0 {
            let i = self.rng.below(pts.len() as u64) as usize;
            let k = self.rng.below(D as u64) as usize;
            pts[i][k] = ulps(pts[i][k], if self.rng.below(2) == 0 { 1 } else { -1 });
        }
    }

    /// Replaces some points by copies of others (duplicates), some coordinates by zero.
    pub fn duplicate<const D: usize>(&mut self, pts: &mut [[f64; D]]) {
        let n = pts.len() as u64;
        let (i, j) = (self.rng.below(n) as usize, self.rng.below(n) as usize);
        pts[i] = pts[j];
        if self.rng.below(3) == 0 {
            let k = self.rng.below(D as u64) as usize;
            let i = self.rng.below(n) as usize;
            pts[i][k] = 0.0;
        }
    }

    /// Applies a random transform and then jitter to a nearly degenerate unit configuration.
    pub fn finish<const D: usize>(&mut self, pts: &mut [[f64; D]]) {
        let t = self.transform();
        for p in pts.iter_mut() {
            *p = t.apply(*p);
        }
        self.jitter(pts);
    }

    /// Scales an exactly degenerate integer configuration by 2^e (exact), optionally nudged.
    pub fn finish_exact<const D: usize>(&mut self, pts: &mut [[f64; D]]) {
        let s = self.pow2();
        for p in pts.iter_mut() {
            *p = p.map(|x| x * s);
        }
        self.nudge(pts);
    }
}

/// p + Σ tᵢ·vᵢ, rounded (a nearly degenerate construction).
pub fn comb<const D: usize>(p: [f64; D], terms: &[(f64, [f64; D])]) -> [f64; D] {
    std::array::from_fn(|k| p[k] + terms.iter().map(|(t, v)| t * v[k]).sum::<f64>())
}

pub fn sub<const D: usize>(a: [f64; D], b: [f64; D]) -> [f64; D] {
    std::array::from_fn(|k| a[k] - b[k])
}

/// Lattice points on the circle x² + y² = 65 (16 points).
pub fn circle65() -> Vec<[f64; 2]> {
    let mut v = Vec::new();
    for (x, y) in [(1.0, 8.0), (4.0, 7.0), (7.0, 4.0), (8.0, 1.0)] {
        for (sx, sy) in [(1.0, 1.0), (-1.0, 1.0), (1.0, -1.0), (-1.0, -1.0)] {
            v.push([sx * x, sy * y]);
        }
    }
    v
}

/// Lattice points on the sphere x² + y² + z² = 9 (30 points).
pub fn sphere9() -> Vec<[f64; 3]> {
    let mut v = Vec::new();
    for k in 0..3 {
        for s in [-3.0, 3.0] {
            let mut p = [0.0; 3];
            p[k] = s;
            v.push(p);
        }
    }
    for k in 0..3 {
        for s0 in [-1.0, 1.0] {
            for s1 in [-2.0, 2.0] {
                for s2 in [-2.0, 2.0] {
                    v.push(match k {
                        0 => [s0, s1, s2],
                        1 => [s1, s0, s2],
                        _ => [s1, s2, s0],
                    });
                }
            }
        }
    }
    v
}
