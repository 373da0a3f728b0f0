//! Shewchuk's expansion arithmetic on the stack: exact sums and products of `f64` values as
//! non-overlapping sequences of `f64` components ordered by increasing magnitude.
//!
//! This is the middle stage of the derived predicates (the four classic ones use the `robust`
//! crate's adaptive code for the same stage), and the home of the checked-`f64` evaluation that
//! all predicates try first inside the window. It is exact only inside the exponent window of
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

#[inline(always)]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let x = a + b;
    let bv = x - a;
    let av = x - bv;
    (x, (a - av) + (b - bv))
}

#[inline(always)]
fn two_diff(a: f64, b: f64) -> (f64, f64) {
    let x = a - b;
    let bv = a - x;
    let av = x + bv;
    (x, (a - av) + (bv - b))
}

#[inline(always)]
fn split(a: f64) -> (f64, f64) {
    let c = SPLITTER * a;
    let big = c - a;
    let hi = c - big;
    (hi, a - hi)
}

/// `a · b = x + y` exactly, with `b` already split.
#[inline(always)]
fn two_product_presplit(a: f64, b: f64, bhi: f64, blo: f64) -> (f64, f64) {
    let x = a * b;
    let (ahi, alo) = split(a);
    let err1 = x - ahi * bhi;
    let err2 = err1 - alo * bhi;
    let err3 = err2 - ahi * blo;
    (x, alo * blo - err3)
}

/// Pushes `v` unless it is zero (zero elimination).
#[inline(always)]
fn push(out: &mut [f64], n: &mut usize, v: f64) {
    if v != 0.0 {
        out[*n] = v;
        *n += 1;
    }
}

/// `e + f` into `out` (capacity at least `e.len() + f.len()`); returns the length.
#[inline]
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

impl Exp<1> {
    fn of(x: f64) -> Self {
        Exp { c: [x], n: 1 }
    }
}

type E1 = Exp<1>;
type E2 = Exp<2>;

/// `a − b` as a 2-component expansion, and whether it was exact in one double.
fn diff_exp(a: f64, b: f64) -> (E2, bool) {
    let e = E2::diff(a, b);
    (e, e.n == 1)
}

// The polynomials below are written once as macros and instantiated twice: with one-component
// differences when every coordinate difference is exact in a double (grids, integer data, the
// common degenerate case) and with two-component differences otherwise. The capacities are
// the literal bounds of each intermediate: a product of expansions of n and m components has
// at most 2nm, a sum at most n + m.

/// `x0·y1 − x1·y0` (`sub`) or `x0·y0 + x1·y1` (`add`) of expansions.
macro_rules! two_by_two {
    ($x0:expr, $y0:expr, $x1:expr, $y1:expr, $op:ident, $prod:literal, $sum:literal) => {{
        let l: Exp<$prod> = $x0.mul(&$y0);
        let r: Exp<$prod> = $x1.mul(&$y1);
        let s: Exp<$sum> = l.$op(&r);
        s
    }};
}

/// |p|² for a vector of expansions of capacity `$c` (`$sq` = 2c², `$acc` ≥ 3·$sq).
macro_rules! norm {
    ($v:expr, $sq:literal, $acc:literal, $grow:literal) => {{
        let mut acc: Exp<$acc> = Exp {
            c: [0.0; $acc],
            n: 1,
        };
        for x in $v.iter() {
            let sq: Exp<$sq> = x.mul(x);
            let next: Exp<$grow> = acc.add(&sq);
            // A sum of at most three squares has at most 3·$sq ≤ $acc components.
            acc.n = next.n;
            acc.c[..next.n].copy_from_slice(next.comps());
        }
        acc
    }};
}

/// det[u; v; w] for rows of expansions: w_z (u × v)_z + u_z (v × w)_z + v_z (w × u)_z.
macro_rules! det3 {
    ($u:expr, $v:expr, $w:expr, $prod:literal, $minor:literal, $term:literal, $two:literal, $three:literal) => {{
        let (u, v, w) = (&$u, &$v, &$w);
        let m_uv = two_by_two!(u[0], v[1], u[1], v[0], sub, $prod, $minor);
        let m_vw = two_by_two!(v[0], w[1], v[1], w[0], sub, $prod, $minor);
        let m_wu = two_by_two!(w[0], u[1], w[1], u[0], sub, $prod, $minor);
        let t1: Exp<$term> = w[2].mul(&m_uv);
        let t2: Exp<$term> = u[2].mul(&m_vw);
        let t3: Exp<$term> = v[2].mul(&m_wu);
        let t12: Exp<$two> = t1.add(&t2);
        let all: Exp<$three> = t12.add(&t3);
        all.sign()
    }};
}

/// The differences `x[k] − y[k]`; `Ok` with one-double differences when all are exact.
fn diffs<const K: usize>(pairs: [(f64, f64); K]) -> Result<[E1; K], [E2; K]> {
    let full: [(E2, bool); K] = pairs.map(|(a, b)| diff_exp(a, b));
    if full.iter().all(|d| d.1) {
        Ok(full.map(|d| E1::of(d.0.c[0])))
    } else {
        Err(full.map(|d| d.0))
    }
}

/// Exact sign of `(b − a) × (d − c)` beyond the filter.
#[inline(never)]
pub(super) fn cross_slow(a: Point2, b: Point2, c: Point2, d: Point2) -> Ordering {
    match Window::find(&[a, b, c, d], 2) {
        Window::AllZero => Ordering::Equal,
        Window::Shift(s) => {
            let [a, b, c, d] = [a, b, c, d].map(|p| window::scale2(p, s));
            if let Some(o) = pair_checked(a, b, c, d, true) {
                return o;
            }
            match diffs([(b[0], a[0]), (b[1], a[1]), (d[0], c[0]), (d[1], c[1])]) {
                Ok([ux, uy, vx, vy]) => two_by_two!(ux, vy, uy, vx, sub, 2, 4).sign(),
                Err([ux, uy, vx, vy]) => two_by_two!(ux, vy, uy, vx, sub, 8, 16).sign(),
            }
        }
        Window::Outside => match exact::cross_sign(a, b, c, d) {
            super::Orientation::Ccw => Ordering::Greater,
            super::Orientation::Cw => Ordering::Less,
            super::Orientation::Collinear => Ordering::Equal,
        },
    }
}

/// Exact sign of `(b − a) · (d − c)` beyond the filter.
#[inline(never)]
pub(super) fn dot_slow(a: Point2, b: Point2, c: Point2, d: Point2) -> Ordering {
    match Window::find(&[a, b, c, d], 2) {
        Window::AllZero => Ordering::Equal,
        Window::Shift(s) => {
            let [a, b, c, d] = [a, b, c, d].map(|p| window::scale2(p, s));
            if let Some(o) = pair_checked(a, b, c, d, false) {
                return o;
            }
            match diffs([(b[0], a[0]), (b[1], a[1]), (d[0], c[0]), (d[1], c[1])]) {
                Ok([ux, uy, vx, vy]) => two_by_two!(ux, vx, uy, vy, add, 2, 4).sign(),
                Err([ux, uy, vx, vy]) => two_by_two!(ux, vx, uy, vy, add, 8, 16).sign(),
            }
        }
        Window::Outside => exact::dot_sign(a, b, c, d),
    }
}

/// |a − b|² − |c − d|² for points of dimension D ≤ 3 (inside the window).
fn dist_diff<const D: usize>(a: [f64; D], b: [f64; D], c: [f64; D], d: [f64; D]) -> Ordering {
    if let Some(o) = dist_checked(a, b, c, d) {
        return o;
    }
    let l: [(f64, f64); D] = std::array::from_fn(|k| (a[k], b[k]));
    let r: [(f64, f64); D] = std::array::from_fn(|k| (c[k], d[k]));
    match (diffs(l), diffs(r)) {
        (Ok(l), Ok(r)) => {
            let (nl, nr) = (norm!(l, 2, 6, 8), norm!(r, 2, 6, 8));
            nl.sub::<6, 12>(&nr).sign()
        }
        (l, r) => {
            let widen = |x: Result<[E1; D], [E2; D]>| match x {
                Ok(v) => v.map(|e| E2::diff(e.c[0], 0.0)),
                Err(v) => v,
            };
            let (l, r) = (widen(l), widen(r));
            let (nl, nr) = (norm!(l, 8, 24, 32), norm!(r, 8, 24, 32));
            nl.sub::<24, 48>(&nr).sign()
        }
    }
}

/// Exact comparison of `|a − b|²` and `|c − d|²` beyond the filter.
#[inline(never)]
pub(super) fn dist2_slow(a: Point2, b: Point2, c: Point2, d: Point2) -> Ordering {
    match Window::find(&[a, b, c, d], 2) {
        Window::AllZero => Ordering::Equal,
        Window::Shift(s) => {
            let [a, b, c, d] = [a, b, c, d].map(|p| window::scale2(p, s));
            dist_diff(a, b, c, d)
        }
        Window::Outside => exact::cmp_dist2(a, b, c, d),
    }
}

/// Exact comparison of `|a − b|²` and `|c − d|²` (3D) beyond the filter.
#[inline(never)]
pub(super) fn dist3_slow(a: Point3, b: Point3, c: Point3, d: Point3) -> Ordering {
    match Window::find(&[a, b, c, d], 2) {
        Window::AllZero => Ordering::Equal,
        Window::Shift(s) => {
            let [a, b, c, d] = [a, b, c, d].map(|p| window::scale3(p, s));
            dist_diff(a, b, c, d)
        }
        Window::Outside => exact::cmp_dist3(a, b, c, d),
    }
}

/// Exact sign of `det[b − a; c − a; q − p]` beyond the filter.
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
            if let Some(o) = plane_distance_checked(a, b, c, p, q) {
                return o;
            }
            let pairs = [
                (b[0], a[0]),
                (b[1], a[1]),
                (b[2], a[2]),
                (c[0], a[0]),
                (c[1], a[1]),
                (c[2], a[2]),
                (q[0], p[0]),
                (q[1], p[1]),
                (q[2], p[2]),
            ];
            match diffs(pairs) {
                Ok(x) => {
                    let (u, v, w) = ([x[0], x[1], x[2]], [x[3], x[4], x[5]], [x[6], x[7], x[8]]);
                    det3!(u, v, w, 2, 4, 8, 16, 24)
                }
                Err(x) => {
                    let (u, v, w) = ([x[0], x[1], x[2]], [x[3], x[4], x[5]], [x[6], x[7], x[8]]);
                    det3!(u, v, w, 8, 16, 64, 128, 192)
                }
            }
        }
        Window::Outside => exact::cmp_plane_distance(a, b, c, p, q),
    }
}

/// Evaluation in plain `f64` that checks every operation for exactness with error-free
/// transformations. On data whose values have few significant bits (integer grids, exactly
/// degenerate constructions) every operation is exact, the final value is the exact
/// determinant, and its sign costs a few dozen flops and no data-dependent branches.
/// Only valid inside the window (no overflow in Dekker's split, no underflow).
pub(super) struct Checked {
    exact: bool,
}

impl Checked {
    pub(super) fn new() -> Self {
        Checked { exact: true }
    }

    #[inline(always)]
    pub(super) fn sub(&mut self, a: f64, b: f64) -> f64 {
        let (x, y) = two_diff(a, b);
        self.exact &= y == 0.0;
        x
    }

    #[inline(always)]
    pub(super) fn add(&mut self, a: f64, b: f64) -> f64 {
        let (x, y) = two_sum(a, b);
        self.exact &= y == 0.0;
        x
    }

    #[inline(always)]
    pub(super) fn mul(&mut self, a: f64, b: f64) -> f64 {
        let (bhi, blo) = split(b);
        let (x, y) = two_product_presplit(a, b, bhi, blo);
        self.exact &= y == 0.0;
        x
    }

    /// The exact sign of `v` if every operation so far was exact.
    #[inline(always)]
    pub(super) fn sign(&self, v: f64) -> Option<Ordering> {
        if self.exact {
            v.partial_cmp(&0.0)
        } else {
            None
        }
    }
}

/// The classic predicates for inputs already inside the window, when every operation of the
/// plain evaluation happens to be exact (see [`Checked`]); `None` otherwise.
pub(super) fn orient2d_checked(a: Point2, b: Point2, c: Point2) -> Option<Ordering> {
    let mut k = Checked::new();
    let (acx, acy) = (k.sub(a[0], c[0]), k.sub(a[1], c[1]));
    let (bcx, bcy) = (k.sub(b[0], c[0]), k.sub(b[1], c[1]));
    let (l, r) = (k.mul(acx, bcy), k.mul(acy, bcx));
    let det = k.sub(l, r);
    k.sign(det)
}

/// See [`orient2d_checked`]; rows `[p − d, |p − d|²]`.
pub(super) fn incircle_checked(a: Point2, b: Point2, c: Point2, d: Point2) -> Option<Ordering> {
    let mut k = Checked::new();
    let [ax, ay, bx, by, cx, cy] = [
        (a[0], d[0]),
        (a[1], d[1]),
        (b[0], d[0]),
        (b[1], d[1]),
        (c[0], d[0]),
        (c[1], d[1]),
    ]
    .map(|(p, q)| k.sub(p, q));
    let mut lift = |x: f64, y: f64| {
        let (xx, yy) = (k.mul(x, x), k.mul(y, y));
        k.add(xx, yy)
    };
    let (la, lb, lc) = (lift(ax, ay), lift(bx, by), lift(cx, cy));
    let mut minor = |x0: f64, y1: f64, x1: f64, y0: f64| {
        let (p, q) = (k.mul(x0, y1), k.mul(x1, y0));
        k.sub(p, q)
    };
    let (mbc, mca, mab) = (
        minor(bx, cy, cx, by),
        minor(cx, ay, ax, cy),
        minor(ax, by, bx, ay),
    );
    let (t1, t2, t3) = (k.mul(la, mbc), k.mul(lb, mca), k.mul(lc, mab));
    let t12 = k.add(t1, t2);
    let det = k.add(t12, t3);
    k.sign(det)
}

/// `det[u; v; w]` in checked arithmetic.
fn det3_checked(k: &mut Checked, u: [f64; 3], v: [f64; 3], w: [f64; 3]) -> f64 {
    let mut minor = |x: [f64; 3], y: [f64; 3]| {
        let (p, q) = (k.mul(x[0], y[1]), k.mul(x[1], y[0]));
        k.sub(p, q)
    };
    let (m_uv, m_vw, m_wu) = (minor(u, v), minor(v, w), minor(w, u));
    let (t1, t2, t3) = (k.mul(w[2], m_uv), k.mul(u[2], m_vw), k.mul(v[2], m_wu));
    let t12 = k.add(t1, t2);
    k.add(t12, t3)
}

/// See [`orient2d_checked`]; `det[a − d; b − d; c − d]`.
pub(super) fn orient3d_checked(a: Point3, b: Point3, c: Point3, d: Point3) -> Option<Ordering> {
    let mut k = Checked::new();
    let mut row = |p: Point3| [k.sub(p[0], d[0]), k.sub(p[1], d[1]), k.sub(p[2], d[2])];
    let (u, v, w) = (row(a), row(b), row(c));
    let det = det3_checked(&mut k, u, v, w);
    k.sign(det)
}

/// See [`orient2d_checked`]; rows `[p − e, |p − e|²]`, in the order of Shewchuk's `insphere`.
pub(super) fn insphere_checked(
    a: Point3,
    b: Point3,
    c: Point3,
    d: Point3,
    e: Point3,
) -> Option<Ordering> {
    let mut k = Checked::new();
    let mut row = |p: Point3| [k.sub(p[0], e[0]), k.sub(p[1], e[1]), k.sub(p[2], e[2])];
    let (pa, pb, pc, pd) = (row(a), row(b), row(c), row(d));
    // 2x2 minors of the x, y columns: m(p, q) = p_x q_y − q_x p_y.
    let mut m = |p: [f64; 3], q: [f64; 3]| {
        let (l, r) = (k.mul(p[0], q[1]), k.mul(q[0], p[1]));
        k.sub(l, r)
    };
    let (ab, bc, cd, da, ac, bd) = (
        m(pa, pb),
        m(pb, pc),
        m(pc, pd),
        m(pd, pa),
        m(pa, pc),
        m(pb, pd),
    );
    // 3x3 minors: z_p·m(q, r) − z_q·m(p, r) + z_r·m(p, q), as in Shewchuk's abc, bcd, cda, dab.
    let mut m3 = |z0: f64, m0: f64, z1: f64, m1: f64, z2: f64, m2: f64, minus: bool| {
        let (t0, t1, t2) = (k.mul(z0, m0), k.mul(z1, m1), k.mul(z2, m2));
        let s = if minus { k.sub(t0, t1) } else { k.add(t0, t1) };
        k.add(s, t2)
    };
    let abc = m3(pa[2], bc, pb[2], ac, pc[2], ab, true);
    let bcd = m3(pb[2], cd, pc[2], bd, pd[2], bc, true);
    let cda = m3(pc[2], da, pd[2], ac, pa[2], cd, false);
    let dab = m3(pd[2], ab, pa[2], bd, pb[2], da, false);
    let mut lift = |p: [f64; 3]| {
        let (x, y, z) = (k.mul(p[0], p[0]), k.mul(p[1], p[1]), k.mul(p[2], p[2]));
        let xy = k.add(x, y);
        k.add(xy, z)
    };
    let (la, lb, lc, ld) = (lift(pa), lift(pb), lift(pc), lift(pd));
    let (t1, t2, t3, t4) = (
        k.mul(ld, abc),
        k.mul(lc, dab),
        k.mul(lb, cda),
        k.mul(la, bcd),
    );
    let (l, r) = (k.sub(t1, t2), k.sub(t3, t4));
    let det = k.add(l, r);
    k.sign(det)
}

/// `det[b − a; c − a; q − p]` (see `cmp_plane_distance`) in checked arithmetic.
fn plane_distance_checked(
    a: Point3,
    b: Point3,
    c: Point3,
    p: Point3,
    q: Point3,
) -> Option<Ordering> {
    let mut k = Checked::new();
    let mut row = |x: Point3, y: Point3| [k.sub(x[0], y[0]), k.sub(x[1], y[1]), k.sub(x[2], y[2])];
    let (u, v, w) = (row(b, a), row(c, a), row(q, p));
    let det = det3_checked(&mut k, u, v, w);
    k.sign(det)
}

/// `(b − a) × (d − c)` (`cross`) or `(b − a) · (d − c)` in checked arithmetic.
fn pair_checked(a: Point2, b: Point2, c: Point2, d: Point2, cross: bool) -> Option<Ordering> {
    let mut k = Checked::new();
    let (ux, uy) = (k.sub(b[0], a[0]), k.sub(b[1], a[1]));
    let (vx, vy) = (k.sub(d[0], c[0]), k.sub(d[1], c[1]));
    let det = if cross {
        let (l, r) = (k.mul(ux, vy), k.mul(uy, vx));
        k.sub(l, r)
    } else {
        let (l, r) = (k.mul(ux, vx), k.mul(uy, vy));
        k.add(l, r)
    };
    k.sign(det)
}

/// `|a − b|² − |c − d|²` in checked arithmetic.
fn dist_checked<const D: usize>(
    a: [f64; D],
    b: [f64; D],
    c: [f64; D],
    d: [f64; D],
) -> Option<Ordering> {
    let mut k = Checked::new();
    let mut norm = |p: [f64; D], q: [f64; D]| {
        let mut acc = 0.0;
        for i in 0..D {
            let t = k.sub(p[i], q[i]);
            let sq = k.mul(t, t);
            acc = k.add(acc, sq);
        }
        acc
    };
    let (l, r) = (norm(a, b), norm(c, d));
    let det = k.sub(l, r);
    k.sign(det)
}
