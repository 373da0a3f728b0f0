//! The insertion order of the build: a biased randomized insertion order whose rounds are
//! sorted along a Hilbert curve.

use crate::radix::sort_by_bits;
use crate::Point2;

/// Insertion order of `points[subset[..]]` (all points when `subset` is `None`), as input
/// indices: a biased randomized insertion order (BRIO: rounds growing geometrically by a
/// factor 8, the last one seven eighths of the points, as CGAL's multiscale sort, drawn by a
/// hash of the index) with each round sorted along a Hilbert curve over the bounding square on a
/// 2¹⁶ × 2¹⁶ grid, fine enough that even dense clusters spread over many cells (on a grid of
/// about n cells a cluster shares a few cells, which leaves its points in random order and
/// makes the walks long). The rounds keep the expected number of flips per insertion
/// constant, the curve keeps the walks short and the memory accesses local. The order
/// affects speed only, never the result.
pub(super) fn hilbert_order(points: &[Point2], subset: Option<&[u32]>) -> Vec<u32> {
    const BITS: u32 = 16;
    let len = subset.map_or(points.len(), <[u32]>::len);
    let id = |i: usize| subset.map_or(i as u32, |s| s[i]);
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for i in 0..len {
        let p = points[id(i) as usize];
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    // About log₈ len rounds.
    let rounds = (usize::BITS - len.leading_zeros()) as usize / 3 + 1;
    let round_of = |i: u32| {
        let level = (crate::splitmix::mix(u64::from(i)).trailing_zeros() / 3) as usize;
        rounds - 1 - level.min(rounds - 1)
    };
    // Halved so that spans near f64::MAX do not overflow; the order only affects speed. One
    // scale for both axes, so that the curve's cells are square: on a long strip (a piece of
    // the parallel build) square cells keep consecutive points as close as on a square.
    let half = [0, 1].map(|k| hi[k] * 0.5 - lo[k] * 0.5);
    let span = [half[0].max(half[1]); 2];
    let side = f64::from((1u32 << BITS) - 1);
    let quant = |c: f64, k: usize| -> u32 {
        if span[k] > 0.0 {
            let s = (c * 0.5 - lo[k] * 0.5) / span[k] * side;
            s.clamp(0.0, side) as u32
        } else {
            0
        }
    };
    // Rounds by a counting sort (index order inside each), then each round by its keys.
    let mut start = vec![0usize; rounds + 1];
    for i in 0..len {
        start[round_of(id(i)) + 1] += 1;
    }
    for r in 0..rounds {
        start[r + 1] += start[r];
    }
    let mut fill = start.clone();
    let mut keyed = vec![0u64; len];
    for i in 0..len {
        let i = id(i);
        let p = points[i as usize];
        let r = round_of(i);
        let h = hilbert(BITS, quant(p[0], 0), quant(p[1], 1));
        keyed[fill[r]] = (u64::from(h) << 32) | u64::from(i);
        fill[r] += 1;
    }
    drop(fill);
    let mut buf = vec![0u64; len];
    for r in start.windows(2) {
        // By the Hilbert key in the high half; ties stay in index order (stable).
        sort_by_bits(&mut keyed[r[0]..r[1]], &mut buf[r[0]..r[1]], |&k| k, 32, 64);
    }
    drop(buf);
    keyed.into_iter().map(|k| k as u32).collect()
}

/// Position of cell (x, y) of the 2^bits × 2^bits grid along the Hilbert curve (`bits` ≤ 16),
/// branch-free: the state machine of the classic loop run as a parallel prefix scan over the
/// bits (Fabian Giesen's formulation, public domain).
pub(crate) fn hilbert(bits: u32, x: u32, y: u32) -> u32 {
    const FULL: u32 = 0xffff;
    let (x, y) = (x << (16 - bits), y << (16 - bits));
    let (mut a, mut b, mut c, mut d);
    {
        let a0 = x ^ y;
        let b0 = FULL ^ a0;
        let c0 = FULL ^ (x | y);
        let d0 = x & (y ^ FULL);
        a = a0 | (b0 >> 1);
        b = (a0 >> 1) ^ a0;
        c = ((c0 >> 1) ^ (b0 & (d0 >> 1))) ^ c0;
        d = ((a0 & (c0 >> 1)) ^ (d0 >> 1)) ^ d0;
    }
    for s in [2, 4] {
        let (a0, b0, c0, d0) = (a, b, c, d);
        a = (a0 & (a0 >> s)) ^ (b0 & (b0 >> s));
        b = (a0 & (b0 >> s)) ^ (b0 & ((a0 ^ b0) >> s));
        c ^= (a0 & (c0 >> s)) ^ (b0 & (d0 >> s));
        d ^= (b0 & (c0 >> s)) ^ ((a0 ^ b0) & (d0 >> s));
    }
    let (c0, d0) = (c, d);
    c ^= (a & (c0 >> 8)) ^ (b & (d0 >> 8));
    d ^= (b & (c0 >> 8)) ^ ((a ^ b) & (d0 >> 8));
    let a = c ^ (c >> 1);
    let b = d ^ (d >> 1);
    let i0 = x ^ y;
    let i1 = b | (FULL ^ (i0 | a));
    ((interleave(i1) << 1) | interleave(i0)) >> (32 - 2 * bits)
}

/// Spreads the low 16 bits of `x` to the even bit positions.
fn interleave(mut x: u32) -> u32 {
    x = (x | (x << 8)) & 0x00ff_00ff;
    x = (x | (x << 4)) & 0x0f0f_0f0f;
    x = (x | (x << 2)) & 0x3333_3333;
    x = (x | (x << 1)) & 0x5555_5555;
    x
}
