//! Checks at the library boundary: finite coordinates, `u32`-addressable counts, exact
//! duplicates. Past this boundary algorithms assume valid input.

use crate::order::coord_key;
use crate::Error;

/// Checks that every coordinate is finite and that the points can be indexed by `u32`.
///
/// # Errors
/// [`Error::NonFinite`] naming the first bad point, or [`Error::TooManyPoints`].
///
/// ```
/// use tessera::input::check_points;
/// assert!(check_points(&[[0.0, 1.0], [2.0, 3.0]]).is_ok());
/// assert_eq!(
///     check_points(&[[0.0, 1.0], [f64::NAN, 3.0]]),
///     Err(tessera::Error::NonFinite { index: 1 })
/// );
/// ```
pub fn check_points<const D: usize>(points: &[[f64; D]]) -> Result<(), Error> {
    if points.len() > u32::MAX as usize {
        return Err(Error::TooManyPoints {
            count: points.len(),
        });
    }
    // One branch-free pass: the fast path is a single sweep over memory.
    let all_finite = points
        .iter()
        .all(|p| p.iter().fold(true, |ok, c| ok & c.is_finite()));
    if !all_finite {
        let index = points
            .iter()
            .position(|p| p.iter().any(|c| !c.is_finite()))
            .unwrap_or(0);
        return Err(Error::NonFinite { index });
    }
    Ok(())
}

/// Exact duplicate points, as pairs `[dropped, kept]`: `kept` is the smallest index with the
/// same coordinates and `dropped` every later copy. Sorted by `dropped`. O(n) expected time
/// (one pass with an open-addressing table of `u32` indices), no sorting.
///
/// ```
/// let pts = [[0.0, 0.0], [1.0, 1.0], [0.0, 0.0], [-0.0, 0.0]];
/// assert_eq!(tessera::input::duplicates(&pts), vec![[2, 0], [3, 0]]);
/// ```
pub fn duplicates<const D: usize>(points: &[[f64; D]]) -> Vec<[u32; 2]> {
    const EMPTY: u32 = u32::MAX;
    let keys = |i: usize| points[i].map(coord_key);
    let capacity = (points.len() * 2).next_power_of_two().max(16);
    let mask = capacity - 1;
    let mut table = vec![EMPTY; capacity];
    let mut out = Vec::new();
    for i in 0..points.len() {
        let k = keys(i);
        let mut slot = hash(&k) & mask;
        loop {
            let t = table[slot];
            if t == EMPTY {
                // Indices arrive in increasing order, so the table keeps the first copy.
                table[slot] = i as u32;
                break;
            }
            if keys(t as usize) == k {
                out.push([i as u32, t]);
                break;
            }
            slot = (slot + 1) & mask;
        }
    }
    out
}

/// A multiplicative hash of the coordinate bits, strong enough for grids and repeated values.
#[inline]
fn hash<const D: usize>(k: &[u64; D]) -> usize {
    let mut h: u64 = 0x9e37_79b9_7f4a_7c15;
    for &c in k {
        h = (h ^ c).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        h ^= h >> 29;
    }
    (h.wrapping_mul(0x94d0_49bb_1331_11eb) >> 16) as usize
}
