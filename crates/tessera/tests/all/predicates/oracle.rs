//! Independent exact reference: every coordinate of a call becomes an integer multiple of the
//! smallest power of two among them (num-bigint), and the determinant is expanded by Laplace's
//! rule. Shares no code with the library's own big-number stage.

use num_bigint::BigInt;
use num_traits::{Signed, Zero};
use std::cmp::Ordering;

/// `x = m · 2^e` with an integer `m` (zero gives `m = 0`).
fn decompose(x: f64) -> (i64, i32) {
    assert!(x.is_finite(), "oracle input must be finite");
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    let frac = (bits & ((1 << 52) - 1)) as i64;
    let (m, e) = if biased == 0 {
        (frac, -1074)
    } else {
        (frac | (1 << 52), biased - 1075)
    };
    (if bits >> 63 == 1 { -m } else { m }, e)
}

/// All coordinates as integers over the common scale 2^emin (a positive factor, so every
/// homogeneous polynomial keeps its sign).
pub fn ints(xs: &[f64]) -> Vec<BigInt> {
    let parts: Vec<(i64, i32)> = xs.iter().map(|&x| decompose(x)).collect();
    let emin = parts
        .iter()
        .filter(|p| p.0 != 0)
        .map(|p| p.1)
        .min()
        .unwrap_or(0);
    parts
        .iter()
        .map(|&(m, e)| {
            if m == 0 {
                BigInt::zero()
            } else {
                BigInt::from(m) << ((e - emin) as usize)
            }
        })
        .collect()
}

pub fn sign(v: &BigInt) -> Ordering {
    if v.is_zero() {
        Ordering::Equal
    } else if v.is_positive() {
        Ordering::Greater
    } else {
        Ordering::Less
    }
}

pub fn det(m: &[Vec<BigInt>]) -> BigInt {
    let n = m.len();
    if n == 1 {
        return m[0][0].clone();
    }
    let mut total = BigInt::zero();
    for col in 0..n {
        if m[0][col].is_zero() {
            continue;
        }
        let minor: Vec<Vec<BigInt>> = m[1..]
            .iter()
            .map(|row| {
                row.iter()
                    .enumerate()
                    .filter(|&(j, _)| j != col)
                    .map(|(_, v)| v.clone())
                    .collect()
            })
            .collect();
        let term = &m[0][col] * det(&minor);
        if col % 2 == 0 {
            total += term;
        } else {
            total -= term;
        }
    }
    total
}

/// Shewchuk's orient2d: sign det[[ax−cx, ay−cy], [bx−cx, by−cy]].
pub fn orient2d(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> Ordering {
    let v = ints(&[a[0], a[1], b[0], b[1], c[0], c[1]]);
    let m = vec![
        vec![&v[0] - &v[4], &v[1] - &v[5]],
        vec![&v[2] - &v[4], &v[3] - &v[5]],
    ];
    sign(&det(&m))
}

/// Shewchuk's incircle: rows [p − d, |p − d|²].
pub fn incircle(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> Ordering {
    let v = ints(&[a[0], a[1], b[0], b[1], c[0], c[1], d[0], d[1]]);
    let m: Vec<Vec<BigInt>> = (0..3)
        .map(|i| {
            let x = &v[2 * i] - &v[6];
            let y = &v[2 * i + 1] - &v[7];
            let l = &x * &x + &y * &y;
            vec![x, y, l]
        })
        .collect();
    sign(&det(&m))
}

/// Shewchuk's orient3d: sign det[a − d; b − d; c − d].
pub fn orient3d(a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3]) -> Ordering {
    let flat: Vec<f64> = [a, b, c, d].iter().flatten().copied().collect();
    let v = ints(&flat);
    let m: Vec<Vec<BigInt>> = (0..3)
        .map(|i| (0..3).map(|k| &v[3 * i + k] - &v[9 + k]).collect())
        .collect();
    sign(&det(&m))
}

/// Shewchuk's insphere: rows [p − e, |p − e|²].
pub fn insphere(a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3], e: [f64; 3]) -> Ordering {
    let flat: Vec<f64> = [a, b, c, d, e].iter().flatten().copied().collect();
    let v = ints(&flat);
    let m: Vec<Vec<BigInt>> = (0..4)
        .map(|i| {
            let mut row: Vec<BigInt> = (0..3).map(|k| &v[3 * i + k] - &v[12 + k]).collect();
            let l = row.iter().map(|x| x * x).sum::<BigInt>();
            row.push(l);
            row
        })
        .collect();
    sign(&det(&m))
}

/// (b − a) × (d − c).
pub fn cross(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> Ordering {
    let v = ints(&[a[0], a[1], b[0], b[1], c[0], c[1], d[0], d[1]]);
    let (ux, uy) = (&v[2] - &v[0], &v[3] - &v[1]);
    let (wx, wy) = (&v[6] - &v[4], &v[7] - &v[5]);
    sign(&(ux * wy - uy * wx))
}

/// (b − a) · (d − c).
pub fn dot(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> Ordering {
    let v = ints(&[a[0], a[1], b[0], b[1], c[0], c[1], d[0], d[1]]);
    let (ux, uy) = (&v[2] - &v[0], &v[3] - &v[1]);
    let (wx, wy) = (&v[6] - &v[4], &v[7] - &v[5]);
    sign(&(ux * wx + uy * wy))
}

/// |a − b|² − |c − d|² for points of any dimension.
pub fn dist<const D: usize>(a: [f64; D], b: [f64; D], c: [f64; D], d: [f64; D]) -> Ordering {
    let flat: Vec<f64> = [a, b, c, d].iter().flatten().copied().collect();
    let v = ints(&flat);
    let sq = |p: usize, q: usize| -> BigInt {
        (0..D)
            .map(|k| {
                let t = &v[p * D + k] - &v[q * D + k];
                &t * &t
            })
            .sum()
    };
    sign(&(sq(0, 1) - sq(2, 3)))
}

/// orient2d-det(a, b, p) − orient2d-det(a, b, q), evaluated as two determinants.
pub fn line_distance(a: [f64; 2], b: [f64; 2], p: [f64; 2], q: [f64; 2]) -> Ordering {
    let v = ints(&[a[0], a[1], b[0], b[1], p[0], p[1], q[0], q[1]]);
    let area = |x: &BigInt, y: &BigInt| {
        // (b − a) × (x − a)
        (&v[2] - &v[0]) * (y - &v[1]) - (&v[3] - &v[1]) * (x - &v[0])
    };
    sign(&(area(&v[4], &v[5]) - area(&v[6], &v[7])))
}

/// orient3d-det(a, b, c, p) − orient3d-det(a, b, c, q), evaluated as two determinants.
pub fn plane_distance(a: [f64; 3], b: [f64; 3], c: [f64; 3], p: [f64; 3], q: [f64; 3]) -> Ordering {
    let flat: Vec<f64> = [a, b, c, p, q].iter().flatten().copied().collect();
    let v = ints(&flat);
    let o3 = |d: usize| {
        let m: Vec<Vec<BigInt>> = (0..3)
            .map(|i| (0..3).map(|k| &v[3 * i + k] - &v[3 * d + k]).collect())
            .collect();
        det(&m)
    };
    sign(&(o3(3) - o3(4)))
}
