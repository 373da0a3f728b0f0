//! Arbitrary-precision dyadic numbers `±m · 2^e` (big-integer mantissa, `i64` exponent) with
//! exact addition, subtraction and multiplication.
//!
//! This is the last stage of every predicate: it takes any finite `f64` (subnormals and values
//! near `f64::MAX` included) and never rounds, so a polynomial evaluated with it has the exact
//! sign. It is slow (heap-allocated limbs, schoolbook multiplication) and only runs when the
//! inputs span more binary orders of magnitude than the expansion arithmetic can hold.

use std::cmp::Ordering;
use std::ops::{Add, Mul, Neg, Sub};

/// An exact dyadic rational `(-1)^neg · mag · 2^exp`.
///
/// Invariants: `mag` has no most-significant zero limbs and its least-significant limb is
/// non-zero (whole zero limbs are folded into `exp`); zero is the empty `mag` with `neg == false`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Dyadic {
    neg: bool,
    mag: Vec<u64>,
    exp: i64,
}

impl Dyadic {
    /// Zero.
    pub(crate) fn zero() -> Self {
        Dyadic {
            neg: false,
            mag: Vec::new(),
            exp: 0,
        }
    }

    /// The exact value of a finite `f64` (NaN and infinities become zero; callers pass only
    /// finite values, which the public predicates document).
    pub(crate) fn from_f64(x: f64) -> Self {
        let bits = x.to_bits();
        let neg = bits >> 63 == 1;
        let biased = ((bits >> 52) & 0x7ff) as i64;
        let frac = bits & ((1u64 << 52) - 1);
        if biased == 0x7ff {
            return Dyadic::zero();
        }
        let (m, e) = if biased == 0 {
            (frac, -1074)
        } else {
            (frac | (1u64 << 52), biased - 1075)
        };
        Dyadic::normalized(neg, vec![m], e)
    }

    /// The value as `f · 2^k` with `|f|` in [1, 2) (to within 2⁻⁵² relative: the top 64 bits
    /// of the mantissa, rounded to 53), or `(0.0, 0)` for zero: an approximation whose
    /// exponent no `f64` range limits.
    pub(crate) fn approx(&self) -> (f64, i64) {
        let n = self.mag.len();
        if n == 0 {
            return (0.0, 0);
        }
        let top = self.mag[n - 1];
        let below = if n >= 2 { self.mag[n - 2] } else { 0 };
        let lz = top.leading_zeros();
        let window = ((u128::from(top) << 64) | u128::from(below)) << lz;
        let w = (window >> 64) as u64;
        let f = w as f64 / (1u64 << 63) as f64;
        let k = self.exp + 64 * (n as i64 - 1) + 63 - i64::from(lz);
        (if self.neg { -f } else { f }, k)
    }

    /// The sign of the value.
    pub(crate) fn sign(&self) -> Ordering {
        if self.mag.is_empty() {
            Ordering::Equal
        } else if self.neg {
            Ordering::Less
        } else {
            Ordering::Greater
        }
    }

    fn normalized(neg: bool, mut mag: Vec<u64>, mut exp: i64) -> Self {
        while mag.last() == Some(&0) {
            mag.pop();
        }
        let low_zero_limbs = mag.iter().take_while(|&&l| l == 0).count();
        if low_zero_limbs > 0 {
            mag.drain(..low_zero_limbs);
            exp += 64 * low_zero_limbs as i64;
        }
        if mag.is_empty() {
            return Dyadic::zero();
        }
        Dyadic { neg, mag, exp }
    }

    /// The mantissa shifted left by `bits` (so that it refers to exponent `exp - bits`).
    fn mag_shifted(&self, bits: u64) -> Vec<u64> {
        let limbs = (bits / 64) as usize;
        let rem = (bits % 64) as u32;
        let mut out = vec![0u64; limbs + self.mag.len() + 1];
        for (i, &l) in self.mag.iter().enumerate() {
            if rem == 0 {
                out[limbs + i] |= l;
            } else {
                out[limbs + i] |= l << rem;
                out[limbs + i + 1] |= l >> (64 - rem);
            }
        }
        out
    }

    fn add_signed(&self, other: &Dyadic, flip_other: bool) -> Dyadic {
        let other_neg = other.neg ^ flip_other;
        if other.mag.is_empty() {
            return self.clone();
        }
        if self.mag.is_empty() {
            return Dyadic {
                neg: other_neg,
                mag: other.mag.clone(),
                exp: other.exp,
            };
        }
        // Align both mantissas to the smaller exponent; the shift is exact.
        let exp = self.exp.min(other.exp);
        let a = self.mag_shifted((self.exp - exp) as u64);
        let b = other.mag_shifted((other.exp - exp) as u64);
        if self.neg == other_neg {
            Dyadic::normalized(self.neg, mag_add(&a, &b), exp)
        } else {
            match mag_cmp(&a, &b) {
                Ordering::Equal => Dyadic::zero(),
                Ordering::Greater => Dyadic::normalized(self.neg, mag_sub(&a, &b), exp),
                Ordering::Less => Dyadic::normalized(other_neg, mag_sub(&b, &a), exp),
            }
        }
    }
}

fn mag_cmp(a: &[u64], b: &[u64]) -> Ordering {
    let n = a.len().max(b.len());
    for i in (0..n).rev() {
        let x = a.get(i).copied().unwrap_or(0);
        let y = b.get(i).copied().unwrap_or(0);
        match x.cmp(&y) {
            Ordering::Equal => continue,
            o => return o,
        }
    }
    Ordering::Equal
}

fn mag_add(a: &[u64], b: &[u64]) -> Vec<u64> {
    let n = a.len().max(b.len());
    let mut out = Vec::with_capacity(n + 1);
    let mut carry = 0u64;
    for i in 0..n {
        let x = a.get(i).copied().unwrap_or(0);
        let y = b.get(i).copied().unwrap_or(0);
        let (s1, c1) = x.overflowing_add(y);
        let (s2, c2) = s1.overflowing_add(carry);
        out.push(s2);
        carry = (c1 as u64) + (c2 as u64);
    }
    out.push(carry);
    out
}

/// `a - b` for `a >= b`.
fn mag_sub(a: &[u64], b: &[u64]) -> Vec<u64> {
    let mut out = Vec::with_capacity(a.len());
    let mut borrow = 0u64;
    for (i, &x) in a.iter().enumerate() {
        let y = b.get(i).copied().unwrap_or(0);
        let (d1, b1) = x.overflowing_sub(y);
        let (d2, b2) = d1.overflowing_sub(borrow);
        out.push(d2);
        borrow = (b1 as u64) + (b2 as u64);
    }
    debug_assert_eq!(borrow, 0, "mag_sub requires a >= b");
    out
}

fn mag_mul(a: &[u64], b: &[u64]) -> Vec<u64> {
    let mut out = vec![0u64; a.len() + b.len()];
    for (i, &x) in a.iter().enumerate() {
        let mut carry = 0u128;
        for (j, &y) in b.iter().enumerate() {
            let t = (x as u128) * (y as u128) + (out[i + j] as u128) + carry;
            out[i + j] = t as u64;
            carry = t >> 64;
        }
        out[i + b.len()] = carry as u64;
    }
    out
}

impl Add for &Dyadic {
    type Output = Dyadic;
    fn add(self, rhs: &Dyadic) -> Dyadic {
        self.add_signed(rhs, false)
    }
}

impl Sub for &Dyadic {
    type Output = Dyadic;
    fn sub(self, rhs: &Dyadic) -> Dyadic {
        self.add_signed(rhs, true)
    }
}

impl Mul for &Dyadic {
    type Output = Dyadic;
    fn mul(self, rhs: &Dyadic) -> Dyadic {
        if self.mag.is_empty() || rhs.mag.is_empty() {
            return Dyadic::zero();
        }
        Dyadic::normalized(
            self.neg != rhs.neg,
            mag_mul(&self.mag, &rhs.mag),
            self.exp + rhs.exp,
        )
    }
}

impl Neg for &Dyadic {
    type Output = Dyadic;
    fn neg(self) -> Dyadic {
        if self.mag.is_empty() {
            return Dyadic::zero();
        }
        Dyadic {
            neg: !self.neg,
            mag: self.mag.clone(),
            exp: self.exp,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_integers() {
        let d = |x: f64| Dyadic::from_f64(x);
        let same = |x: Dyadic, y: Dyadic| (&x - &y).sign() == Ordering::Equal;
        assert!(same(&d(3.0) * &d(-4.0), d(-12.0)));
        assert!(same(&d(3.0) + &d(-4.0), d(-1.0)));
        assert!(same(&d(0.1) * &d(0.1), &d(0.1) * &d(0.1)));
        assert!(!same(&d(0.1) * &d(0.1), d(0.1 * 0.1)));
        assert_eq!((&d(0.5) - &d(0.5)).sign(), Ordering::Equal);
        assert_eq!(
            (&(&d(1e300) * &d(1e300)) - &d(1e-300)).sign(),
            Ordering::Greater
        );
        let tiny = d(f64::from_bits(1));
        assert_eq!(
            (&(&tiny * &tiny) - &(&tiny * &tiny)).sign(),
            Ordering::Equal
        );
        assert_eq!(
            (&(&d(f64::MAX) * &d(f64::MAX)) - &(&tiny * &tiny)).sign(),
            Ordering::Greater
        );
        assert_eq!((-&d(2.0)).sign(), Ordering::Less);
    }
}
