//! Where a query's walk starts when there is no previous answer to start from: the sites'
//! cells along the Hilbert curve they are stored in.
//!
//! The sites are sorted by their position along a Hilbert curve over a square around them,
//! and the curve visits every aligned square block of the grid in one stretch, so the sites
//! of each block at the level with about one site per block are one range of the sorted
//! list: a table of the ranges' starts (a counting sort's bucket starts, 4^level + 1
//! entries) finds the block of a query in O(1). Inside a crowded block (clusters) a binary
//! search on the curve position at the finest level narrows the range; an empty block gives
//! the sites just before and after it along the curve. The site found is near the query in
//! all but rare cases, and only the walk's length depends on it, never its answer.

use crate::delaunay::hilbert;
use crate::Point2;

/// Bits per axis of the finest curve grid (2¹⁶ × 2¹⁶ cells, 32-bit positions).
const BITS: u32 = 16;

/// A Hilbert curve over a square around some points: one scale for both axes, so that the
/// blocks of elongated sets (a road, a coastline) stay square instead of stretched.
#[derive(Clone, Copy, Debug)]
pub(super) struct Curve {
    /// The square's lower corner.
    lo: [f64; 2],
    /// Half the square's side (halved so that spans near `f64::MAX` stay finite).
    half: f64,
}

impl Curve {
    /// The curve over the bounding square of `points` (of none: a degenerate one).
    pub(super) fn around(points: &[Point2]) -> Curve {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in points {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let half = (hi[0] * 0.5 - lo[0] * 0.5).max(hi[1] * 0.5 - lo[1] * 0.5);
        Curve {
            lo,
            // No points, or one point: every key 0.
            half: if half > 0.0 { half } else { 0.0 },
        }
    }

    /// The cell of coordinate `c` on axis `k`, clamped into the grid (points outside the
    /// square, NaN: an edge cell, never a panic).
    fn cell(&self, c: f64, k: usize) -> u32 {
        if self.half > 0.0 {
            let side = f64::from((1u32 << BITS) - 1);
            ((c * 0.5 - self.lo[k] * 0.5) / self.half * side).clamp(0.0, side) as u32
        } else {
            0
        }
    }

    /// The position of `p` along the curve.
    pub(super) fn key(&self, p: Point2) -> u32 {
        hilbert(BITS, self.cell(p[0], 0), self.cell(p[1], 1))
    }

    /// `(key << 32) | index` of every point: sorted, the points along the curve (ties in
    /// index order).
    pub(super) fn sorted_keys(
        &self,
        points: &[Point2],
        ids: impl Iterator<Item = u32>,
    ) -> Vec<u64> {
        let mut keyed: Vec<u64> = ids
            .map(|i| (u64::from(self.key(points[i as usize])) << 32) | u64::from(i))
            .collect();
        keyed.sort_unstable();
        keyed
    }
}

/// Indices of `points` along a Hilbert curve over their bounding square: consecutive
/// points are close. Only speed depends on it.
pub(super) fn curve_order(points: &[Point2]) -> Vec<u32> {
    let curve = Curve::around(points);
    curve
        .sorted_keys(points, 0..points.len() as u32)
        .into_iter()
        .map(|k| k as u32)
        .collect()
}

/// The block table of sites sorted along a [`Curve`].
#[derive(Clone, Debug)]
pub(super) struct Locator {
    curve: Curve,
    /// A key's block: `key >> shift` (64-bit shift: 32 for the one-block table).
    shift: u32,
    /// `cells[b]..cells[b + 1]`: the sites (sorted indices) of block b.
    cells: Vec<u32>,
}

impl Locator {
    /// The table of sites whose curve keys, sorted, are `keys`: about one site per block.
    /// O(n) time, 4 bytes per block (4^level ≥ n blocks, fewer than 4n).
    pub(super) fn new(curve: Curve, keys: impl ExactSizeIterator<Item = u32> + Clone) -> Locator {
        let n = keys.len();
        // The smallest level with 4^level ≥ n, at most the finest.
        let mut level = 0;
        while level < BITS && (1usize << (2 * level)) < n {
            level += 1;
        }
        let shift = 2 * (BITS - level);
        let blocks = 1usize << (2 * level);
        let mut cells = vec![0u32; blocks + 1];
        for k in keys {
            cells[(u64::from(k) >> shift) as usize + 1] += 1;
        }
        for b in 0..blocks {
            cells[b + 1] += cells[b];
        }
        Locator {
            curve,
            shift,
            cells,
        }
    }

    /// A site (an index into the `len` sites sorted along the curve, `at` their positions)
    /// near `q`: the nearest of the (at most two) sites of q's block the binary search
    /// leaves and the site on each side of them along the curve (for an empty block, the
    /// sites just before and after it). `len` must not be 0.
    pub(super) fn start(&self, q: Point2, len: usize, at: impl Fn(usize) -> Point2) -> u32 {
        let key = self.curve.key(q);
        let block = (u64::from(key) >> self.shift) as usize;
        let (a, b) = (self.cells[block] as usize, self.cells[block + 1] as usize);
        let (mut lo, mut hi) = (a, b);
        // A crowded block: binary search by curve position (keys recomputed: the table
        // stays 4 bytes per block).
        while hi - lo > 2 {
            let mid = lo + (hi - lo) / 2;
            if self.curve.key(at(mid)) < key {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        // The nearest of the few sites left and the one on each side along the curve
        // (an empty block: the sites before and after it), consecutive in memory.
        let d2 = |i: usize| {
            let p = at(i);
            let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
            dx * dx + dy * dy
        };
        let (from, to) = (lo.saturating_sub(1), (hi + 1).min(len));
        let mut best = from;
        let mut kb = d2(from);
        for i in from + 1..to {
            let ki = d2(i);
            if ki < kb {
                (best, kb) = (i, ki);
            }
        }
        best as u32
    }
}
