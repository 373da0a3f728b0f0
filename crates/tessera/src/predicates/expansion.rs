//! Shewchuk's expansion arithmetic on the stack: exact sums and products of `f64` values as
//! non-overlapping sequences of `f64` components ordered by increasing magnitude.
//!
//! This is the middle stage of the derived predicates (the four classic ones use the `robust`
//! crate's adaptive code for the same stage). It is exact only inside the exponent window of
//! `super::window`; every entry point here first moves its inputs there, or hands them to the
//! big-number stage.

use super::exact;
use super::window::{self, Window};
use crate::point::{Point2, Point3};
use std::cmp::Ordering;

/// 2^27 + 1, Dekker's splitting constant for 53-bit significands.
const SPLITTER: f64 = 134_217_729.0;

/// A non-overlapping expansion of at most `N` components, increasing magnitude, zero-free
/// except for the single component of zero itself.
#[derive(Clone, Copy)]
struct Exp<const N: usize> {
    c: [f64; N],
    n: usize,
}

#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let x = a + b;
    let bv = x - a;
    let av = x - bv;
    (x, (a - av) + (b - bv))
}

#[inline]
fn two_diff(a: f64, b: f64) -> (f64, f64) {
    let x = a - b;
    let bv = a - x;
    let av = x + bv;
    (x, (a - av) + (bv - b))
}

#[inline]
fn split(a: f64) -> (f64, f64) {
    let c = SPLITTER * a;
    let big = c - a;
    let hi = c - big;
    (hi, a - hi)
}

/// `a · b = x + y` exactly, with `b` already split.
#[inline]
fn two_product_presplit(a: f64, b: f64, bhi: f64, blo: f64) -> (f64, f64) {
    let x = a * b;
    let (ahi, alo) = split(a);
    let err1 = x - ahi * bhi;
    let err2 = err1 - alo * bhi;
    let err3 = err2 - ahi * blo;
    (x, alo * blo - err3)
}

/// Pushes `v` unless it is zero (zero elimination).
#[inline]
fn push(out: &mut [f64], n: &mut usize, v: f64) {
    if v != 0.0 {
        out[*n] = v;
        *n += 1;
    }
}

/// `e + f` into `out` (capacity at least `e.len() + f.len()`); returns the length.
fn sum_into(e: &[f64], f: &[f64], out: &mut [f64]) -> usize {
    // Merge by magnitude, then sweep with exact two-sums (Shewchuk's fast_expansion_sum with
    // Two_Sum in place of Fast_Two_Sum, which gives the same results and needs no ordering).
    let (mut i, mut j, mut n) = (0, 0, 0);
    let mut next = || {
        let take_e = match (e.get(i), f.get(j)) {
            (Some(x), Some(y)) => x.abs() < y.abs(),
            (Some(_), None) => true,
            (None, Some(_)) => false,
            (None, None) => return None,
        };
        if take_e {
            i += 1;
            Some(e[i - 1])
        } else {
            j += 1;
            Some(f[j - 1])
        }
    };
    let mut q = next().unwrap_or(0.0);
    while let Some(g) = next() {
        let (s, h) = two_sum(q, g);
        push(out, &mut n, h);
        q = s;
    }
    if q != 0.0 || n == 0 {
        out[n] = q;
        n += 1;
    }
    n
}

impl<const N: usize> Exp<N> {
    fn comps(&self) -> &[f64] {
        &self.c[..self.n]
    }

    fn diff(a: f64, b: f64) -> Self {
        const { assert!(N >= 2) };
        let (x, y) = two_diff(a, b);
        let mut e = Exp { c: [0.0; N], n: 0 };
        push(&mut e.c, &mut e.n, y);
        if x != 0.0 || e.n == 0 {
            e.c[e.n] = x;
            e.n += 1;
        }
        e
    }

    fn sign(&self) -> Ordering {
        // The largest component carries the sign of a non-overlapping expansion.
        let top = self.c[self.n - 1];
        top.partial_cmp(&0.0).unwrap_or(Ordering::Equal)
    }

    fn neg(mut self) -> Self {
        for x in &mut self.c[..self.n] {
            *x = -*x;
        }
        self
    }

    fn add<const M: usize, const R: usize>(&self, other: &Exp<M>) -> Exp<R> {
        const { assert!(R >= N + M) };
        let mut out = Exp { c: [0.0; R], n: 0 };
        out.n = sum_into(self.comps(), other.comps(), &mut out.c);
        out
    }

    fn sub<const M: usize, const R: usize>(&self, other: &Exp<M>) -> Exp<R> {
        self.add(&other.neg())
    }

    /// `self · b` into `out` (capacity at least `2 · self.n`); returns the length.
    fn scale_into(&self, b: f64, out: &mut [f64]) -> usize {
        let (bhi, blo) = split(b);
        let (mut q, h) = two_product_presplit(self.c[0], b, bhi, blo);
        let mut n = 0;
        push(out, &mut n, h);
        for &e in &self.c[1..self.n] {
            let (p1, p0) = two_product_presplit(e, b, bhi, blo);
            let (s, h) = two_sum(q, p0);
            push(out, &mut n, h);
            let (s2, h2) = two_sum(p1, s);
            push(out, &mut n, h2);
            q = s2;
        }
        if q != 0.0 || n == 0 {
            out[n] = q;
            n += 1;
        }
        n
    }

    fn mul<const M: usize, const R: usize>(&self, other: &Exp<M>) -> Exp<R> {
        // After k components of `other` the partial sum has at most 2·N·k components.
        const { assert!(R >= 2 * N * M) };
        let mut acc = Exp { c: [0.0; R], n: 0 };
        let mut term = [0.0; R];
        let mut tmp = [0.0; R];
        for &b in other.comps() {
            let tn = self.scale_into(b, &mut term);
            let n = sum_into(acc.comps(), &term[..tn], &mut tmp);
            acc.c[..n].copy_from_slice(&tmp[..n]);
            acc.n = n;
        }
        acc
    }
}

type E2 = Exp<2>;

fn cross_exact(ux: E2, uy: E2, vx: E2, vy: E2) -> Ordering {
    let l: Exp<8> = ux.mul(&vy);
    let r: Exp<8> = uy.mul(&vx);
    l.sub::<8, 16>(&r).sign()
}

/// Exact sign of `(b − a) × (d − c)` beyond the filter.
#[cold]
#[inline(never)]
pub(super) fn cross_slow(a: Point2, b: Point2, c: Point2, d: Point2) -> Ordering {
    match Window::find(&[a, b, c, d], 2) {
        Window::AllZero => Ordering::Equal,
        Window::Shift(s) => {
            let [a, b, c, d] = [a, b, c, d].map(|p| window::scale2(p, s));
            cross_exact(
                E2::diff(b[0], a[0]),
                E2::diff(b[1], a[1]),
                E2::diff(d[0], c[0]),
                E2::diff(d[1], c[1]),
            )
        }
        Window::Outside => match exact::cross_sign(a, b, c, d) {
            super::Orientation::Ccw => Ordering::Greater,
            super::Orientation::Cw => Ordering::Less,
            super::Orientation::Collinear => Ordering::Equal,
        },
    }
}

/// Exact sign of `(b − a) · (d − c)` beyond the filter.
#[cold]
#[inline(never)]
pub(super) fn dot_slow(a: Point2, b: Point2, c: Point2, d: Point2) -> Ordering {
    match Window::find(&[a, b, c, d], 2) {
        Window::AllZero => Ordering::Equal,
        Window::Shift(s) => {
            let [a, b, c, d] = [a, b, c, d].map(|p| window::scale2(p, s));
            let l: Exp<8> = E2::diff(b[0], a[0]).mul(&E2::diff(d[0], c[0]));
            let r: Exp<8> = E2::diff(b[1], a[1]).mul(&E2::diff(d[1], c[1]));
            l.add::<8, 16>(&r).sign()
        }
        Window::Outside => exact::dot_sign(a, b, c, d),
    }
}

fn norm2<const D: usize>(a: [f64; D], b: [f64; D]) -> Exp<24> {
    let mut acc = Exp { c: [0.0; 24], n: 1 };
    for k in 0..D {
        let x = E2::diff(a[k], b[k]);
        let sq: Exp<8> = x.mul(&x);
        let next: Exp<32> = acc.add(&sq);
        // A sum of D ≤ 3 squares of 2-component differences has at most 8·D components.
        acc.n = next.n;
        acc.c[..next.n].copy_from_slice(next.comps());
    }
    acc
}

/// Exact comparison of `|a − b|²` and `|c − d|²` beyond the filter.
#[cold]
#[inline(never)]
pub(super) fn dist2_slow(a: Point2, b: Point2, c: Point2, d: Point2) -> Ordering {
    match Window::find(&[a, b, c, d], 2) {
        Window::AllZero => Ordering::Equal,
        Window::Shift(s) => {
            let [a, b, c, d] = [a, b, c, d].map(|p| window::scale2(p, s));
            norm2(a, b).sub::<24, 48>(&norm2(c, d)).sign()
        }
        Window::Outside => exact::cmp_dist2(a, b, c, d),
    }
}

/// Exact comparison of `|a − b|²` and `|c − d|²` (3D) beyond the filter.
#[cold]
#[inline(never)]
pub(super) fn dist3_slow(a: Point3, b: Point3, c: Point3, d: Point3) -> Ordering {
    match Window::find(&[a, b, c, d], 2) {
        Window::AllZero => Ordering::Equal,
        Window::Shift(s) => {
            let [a, b, c, d] = [a, b, c, d].map(|p| window::scale3(p, s));
            norm2(a, b).sub::<24, 48>(&norm2(c, d)).sign()
        }
        Window::Outside => exact::cmp_dist3(a, b, c, d),
    }
}

/// Exact sign of `det[b − a; c − a; q − p]` beyond the filter.
#[cold]
#[inline(never)]
pub(super) fn plane_distance_slow(
    a: Point3,
    b: Point3,
    c: Point3,
    p: Point3,
    q: Point3,
) -> Ordering {
    match Window::find(&[a, b, c, p, q], 3) {
        Window::AllZero => Ordering::Equal,
        Window::Shift(s) => {
            let [a, b, c, p, q] = [a, b, c, p, q].map(|x| window::scale3(x, s));
            let u: [E2; 3] = std::array::from_fn(|k| E2::diff(b[k], a[k]));
            let v: [E2; 3] = std::array::from_fn(|k| E2::diff(c[k], a[k]));
            let w: [E2; 3] = std::array::from_fn(|k| E2::diff(q[k], p[k]));
            // det[u; v; w] = w_z (u × v)_z + u_z (v × w)_z + v_z (w × u)_z.
            let minor = |x: &[E2; 3], y: &[E2; 3]| -> Exp<16> {
                let l: Exp<8> = x[0].mul(&y[1]);
                let r: Exp<8> = x[1].mul(&y[0]);
                l.sub(&r)
            };
            let t1: Exp<64> = w[2].mul(&minor(&u, &v));
            let t2: Exp<64> = u[2].mul(&minor(&v, &w));
            let t3: Exp<64> = v[2].mul(&minor(&w, &u));
            let t12: Exp<128> = t1.add(&t2);
            t12.add::<64, 192>(&t3).sign()
        }
        Window::Outside => exact::cmp_plane_distance(a, b, c, p, q),
    }
}
