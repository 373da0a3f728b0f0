//! TEMPORARY private copies of the derived exact predicates the hull code needs.
//!
//! The predicates helper adds `cross_sign`, `dot_sign`, `cmp_dist2` and `cmp_line_distance`
//! to `crate::predicates` on another branch; until the merge these copies keep the hull code
//! exact. Each is a floating-point filter with a generous error bound that falls back to exact
//! dyadic big-integer arithmetic, so they are exact for every finite input (slow only when the
//! filter cannot decide).

use crate::predicates::Orientation;
use crate::Point2;
use std::cmp::Ordering;

/// Sign of `t1 − t2` where `t1 = p·q`, `t2 = r·s`, given the rounded values and the operands.
/// The filter's bound covers the rounding of the four differences, the two products and the
/// subtraction (about 4 ulps of the permanent), with a wide margin, plus an absolute term for
/// products that fall into the subnormal range.
#[inline]
fn filtered(det: f64, permanent: f64) -> Option<Ordering> {
    if !permanent.is_finite() {
        return None;
    }
    let bound = permanent * 1e-14 + 1e-300;
    if det > bound {
        Some(Ordering::Greater)
    } else if det < -bound {
        Some(Ordering::Less)
    } else {
        None
    }
}

/// `a − b` when it is exactly representable (checked with the two-sum error term).
#[inline]
fn exact_diff(a: f64, b: f64) -> Option<f64> {
    let x = a - b;
    let bvirt = a - x;
    let avirt = x + bvirt;
    let err = (a - avirt) + (bvirt - b);
    (err == 0.0 && x.is_finite()).then_some(x)
}

/// `u · v` when it is exactly representable: no rounding (fma residual zero) and no underflow.
#[inline]
fn exact_prod(u: f64, v: f64) -> Option<f64> {
    let t = u * v;
    if u == 0.0 || v == 0.0 {
        return Some(0.0);
    }
    (t.is_finite() && t.abs() >= f64::MIN_POSITIVE * 4.0 && u.mul_add(v, -t) == 0.0).then_some(t)
}

/// Exact sign of `p·q − r·s` (differences given as operand pairs) when plain `f64` arithmetic
/// happens to be exact, as on small integer grids: saves the big-integer path on the many
/// exactly degenerate calls of grid inputs.
#[inline]
fn exact_small(p: [f64; 2], q: [f64; 2], r: [f64; 2], s: [f64; 2]) -> Option<Ordering> {
    let t1 = exact_prod(exact_diff(p[0], p[1])?, exact_diff(q[0], q[1])?)?;
    let t2 = exact_prod(exact_diff(r[0], r[1])?, exact_diff(s[0], s[1])?)?;
    let d = exact_diff(t1, t2)?;
    d.partial_cmp(&0.0)
}

// TEMPORARY: replaced by crate::predicates::cross_sign at merge
/// Sign of `(b − a) × (d − c)`: `Ccw` when the direction `d − c` is counter-clockwise from `b − a`.
#[inline]
pub(crate) fn cross_sign(a: Point2, b: Point2, c: Point2, d: Point2) -> Orientation {
    let (ux, uy) = (b[0] - a[0], b[1] - a[1]);
    let (vx, vy) = (d[0] - c[0], d[1] - c[1]);
    let (t1, t2) = (ux * vy, uy * vx);
    let ord = filtered(t1 - t2, t1.abs() + t2.abs())
        .or_else(|| exact_small([b[0], a[0]], [d[1], c[1]], [b[1], a[1]], [d[0], c[0]]))
        .unwrap_or_else(|| {
            let e = |p: f64, q: f64| Dyadic::from_f64(p).sub(&Dyadic::from_f64(q));
            let (ux, uy, vx, vy) = (e(b[0], a[0]), e(b[1], a[1]), e(d[0], c[0]), e(d[1], c[1]));
            ux.mul(&vy).sub(&uy.mul(&vx)).sign()
        });
    match ord {
        Ordering::Greater => Orientation::Ccw,
        Ordering::Less => Orientation::Cw,
        Ordering::Equal => Orientation::Collinear,
    }
}

// TEMPORARY: replaced by crate::predicates::dot_sign at merge
/// Sign of `(b − a) · (d − c)`.
#[inline]
pub(crate) fn dot_sign(a: Point2, b: Point2, c: Point2, d: Point2) -> Ordering {
    let (ux, uy) = (b[0] - a[0], b[1] - a[1]);
    let (vx, vy) = (d[0] - c[0], d[1] - c[1]);
    let (t1, t2) = (ux * vx, -(uy * vy));
    filtered(t1 - t2, t1.abs() + t2.abs())
        .or_else(|| exact_small([b[0], a[0]], [d[0], c[0]], [a[1], b[1]], [d[1], c[1]]))
        .unwrap_or_else(|| {
            let e = |p: f64, q: f64| Dyadic::from_f64(p).sub(&Dyadic::from_f64(q));
            let (ux, uy, vx, vy) = (e(b[0], a[0]), e(b[1], a[1]), e(d[0], c[0]), e(d[1], c[1]));
            ux.mul(&vx).add(&uy.mul(&vy)).sign()
        })
}

// TEMPORARY: replaced by crate::predicates::cmp_dist2 at merge
/// Compares `|a − b|²` with `|c − d|²` exactly.
#[inline]
pub(crate) fn cmp_dist2(a: Point2, b: Point2, c: Point2, d: Point2) -> Ordering {
    let (ux, uy) = (a[0] - b[0], a[1] - b[1]);
    let (vx, vy) = (c[0] - d[0], c[1] - d[1]);
    let (t1, t2) = (ux * ux + uy * uy, vx * vx + vy * vy);
    filtered(t1 - t2, t1 + t2).unwrap_or_else(|| {
        let e = |p: f64, q: f64| Dyadic::from_f64(p).sub(&Dyadic::from_f64(q));
        let (ux, uy, vx, vy) = (e(a[0], b[0]), e(a[1], b[1]), e(c[0], d[0]), e(c[1], d[1]));
        let l = ux.mul(&ux).add(&uy.mul(&uy));
        let r = vx.mul(&vx).add(&vy.mul(&vy));
        l.sub(&r).sign()
    })
}

// TEMPORARY: replaced by crate::predicates::cmp_line_distance at merge
/// Compares the signed distances of `p` and `q` from the oriented line `a → b`: `Greater`
/// when `p` is farther to the left.
#[inline]
pub(crate) fn cmp_line_distance(a: Point2, b: Point2, p: Point2, q: Point2) -> Ordering {
    // det(a, b, p) − det(a, b, q) = (b − a) × (p − q).
    match cross_sign(a, b, q, p) {
        Orientation::Ccw => Ordering::Greater,
        Orientation::Cw => Ordering::Less,
        Orientation::Collinear => Ordering::Equal,
    }
}

/// An exact dyadic number `(−1)^neg · mag · 2^exp` with a little-endian base-2^32 magnitude.
#[derive(Clone, Debug)]
struct Dyadic {
    neg: bool,
    mag: Vec<u32>,
    exp: i64,
}

impl Dyadic {
    fn from_f64(x: f64) -> Dyadic {
        let bits = x.to_bits();
        let neg = bits >> 63 == 1;
        let e = ((bits >> 52) & 0x7ff) as i64;
        let frac = bits & ((1u64 << 52) - 1);
        let (m, exp) = if e == 0 {
            (frac, -1074)
        } else {
            (frac | (1u64 << 52), e - 1075)
        };
        Dyadic {
            neg,
            mag: vec![m as u32, (m >> 32) as u32],
            exp,
        }
        .trimmed()
    }

    fn trimmed(mut self) -> Dyadic {
        while self.mag.last() == Some(&0) {
            self.mag.pop();
        }
        if self.mag.is_empty() {
            self.neg = false;
        }
        self
    }

    fn sign(&self) -> Ordering {
        if self.mag.is_empty() {
            Ordering::Equal
        } else if self.neg {
            Ordering::Less
        } else {
            Ordering::Greater
        }
    }

    /// The magnitude shifted left by `s` bits.
    fn shifted(mag: &[u32], s: u64) -> Vec<u32> {
        let words = (s / 32) as usize;
        let bits = (s % 32) as u32;
        let mut out = vec![0u32; words + mag.len() + 1];
        for (i, &w) in mag.iter().enumerate() {
            let v = (w as u64) << bits;
            out[i + words] |= v as u32;
            out[i + words + 1] |= (v >> 32) as u32;
        }
        out
    }

    fn cmp_mag(a: &[u32], b: &[u32]) -> Ordering {
        let (la, lb) = (
            a.iter().rposition(|&w| w != 0).map_or(0, |p| p + 1),
            b.iter().rposition(|&w| w != 0).map_or(0, |p| p + 1),
        );
        if la != lb {
            return la.cmp(&lb);
        }
        for i in (0..la).rev() {
            if a[i] != b[i] {
                return a[i].cmp(&b[i]);
            }
        }
        Ordering::Equal
    }

    fn add_mag(a: &[u32], b: &[u32]) -> Vec<u32> {
        let n = a.len().max(b.len());
        let mut out = Vec::with_capacity(n + 1);
        let mut carry = 0u64;
        for i in 0..n {
            let s = *a.get(i).unwrap_or(&0) as u64 + *b.get(i).unwrap_or(&0) as u64 + carry;
            out.push(s as u32);
            carry = s >> 32;
        }
        out.push(carry as u32);
        out
    }

    /// `a − b` for `a ≥ b`.
    fn sub_mag(a: &[u32], b: &[u32]) -> Vec<u32> {
        let mut out = Vec::with_capacity(a.len());
        let mut borrow = 0i64;
        for (i, &w) in a.iter().enumerate() {
            let mut d = w as i64 - *b.get(i).unwrap_or(&0) as i64 - borrow;
            borrow = 0;
            if d < 0 {
                d += 1 << 32;
                borrow = 1;
            }
            out.push(d as u32);
        }
        out
    }

    fn add(&self, other: &Dyadic) -> Dyadic {
        if self.mag.is_empty() {
            return other.clone();
        }
        if other.mag.is_empty() {
            return self.clone();
        }
        let exp = self.exp.min(other.exp);
        let a = Self::shifted(&self.mag, (self.exp - exp) as u64);
        let b = Self::shifted(&other.mag, (other.exp - exp) as u64);
        let (neg, mag) = if self.neg == other.neg {
            (self.neg, Self::add_mag(&a, &b))
        } else {
            match Self::cmp_mag(&a, &b) {
                Ordering::Less => (other.neg, Self::sub_mag(&b, &a)),
                _ => (self.neg, Self::sub_mag(&a, &b)),
            }
        };
        Dyadic { neg, mag, exp }.trimmed()
    }

    fn sub(&self, other: &Dyadic) -> Dyadic {
        let mut neg = other.clone();
        neg.neg = !neg.neg;
        self.add(&neg.trimmed())
    }

    fn mul(&self, other: &Dyadic) -> Dyadic {
        let mut out = vec![0u32; self.mag.len() + other.mag.len() + 1];
        for (i, &x) in self.mag.iter().enumerate() {
            let mut carry = 0u64;
            for (j, &y) in other.mag.iter().enumerate() {
                let t = out[i + j] as u64 + x as u64 * y as u64 + carry;
                out[i + j] = t as u32;
                carry = t >> 32;
            }
            let mut k = i + other.mag.len();
            while carry != 0 {
                let t = out[k] as u64 + carry;
                out[k] = t as u32;
                carry = t >> 32;
                k += 1;
            }
        }
        Dyadic {
            neg: self.neg != other.neg,
            mag: out,
            exp: self.exp + other.exp,
        }
        .trimmed()
    }
}
