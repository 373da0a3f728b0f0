//! Checks at the library boundary: finite coordinates, `u32`-addressable counts, exact
//! duplicates. Past this boundary algorithms assume valid input.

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

/// The key under which two coordinates compare equal exactly (`-0.0` equals `0.0`).
#[inline]
fn key(c: f64) -> u64 {
    // Adding 0.0 turns -0.0 into +0.0 and leaves every other value unchanged.
    (c + 0.0).to_bits()
}

/// Exact duplicate points, as pairs `[dropped, kept]`: `kept` is the smallest index with the
/// same coordinates and `dropped` every later copy. Sorted by `dropped`. O(n log n).
///
/// ```
/// let pts = [[0.0, 0.0], [1.0, 1.0], [0.0, 0.0], [-0.0, 0.0]];
/// assert_eq!(tessera::input::duplicates(&pts), vec![[2, 0], [3, 0]]);
/// ```
pub fn duplicates<const D: usize>(points: &[[f64; D]]) -> Vec<[u32; 2]> {
    let mut order: Vec<u32> = (0..points.len() as u32).collect();
    let keys = |i: u32| points[i as usize].map(key);
    order.sort_unstable_by_key(|&i| (keys(i), i));
    let mut out = Vec::new();
    let mut start = 0;
    while start < order.len() {
        let k = keys(order[start]);
        let mut end = start + 1;
        while end < order.len() && keys(order[end]) == k {
            out.push([order[end], order[start]]);
            end += 1;
        }
        start = end;
    }
    out.sort_unstable();
    out
}
