//! Divide and conquer: sort by `(x, y)`, split in halves, solve each recursively and merge the
//! lower and the upper chains by their common tangents (bridges).

use super::common::{self};
use crate::predicates::{orient2d, Orientation};
use crate::{Error, Point2};

/// Below this size a block's chains are built directly by one stack scan.
const BASE: usize = 6;

/// The convex hull by divide and conquer, in the normal form of
/// [`convex_hull`](super::convex_hull).
///
/// After the sort, every block is split at its middle: the halves are separated in the
/// `(x, y)` order, their lower chains are merged by the lower tangent and their upper chains
/// by the upper tangent, each found by walking inwards from the two facing ends until both
/// turns at the bridge are strict left turns. Collinear boundary points (`keep_collinear`)
/// come from the shared O(n log h) boundary pass.
///
/// O(n log n) time, recursion depth O(log n). Predicates: `orient2d`.
///
/// # Errors
/// [`Error::TooFewPoints`] when empty, [`Error::NonFinite`], [`Error::TooManyPoints`].
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// let pts = [[0.0, 0.0], [4.0, 0.0], [2.0, 1.0], [4.0, 4.0], [0.0, 4.0], [2.0, 4.0]];
/// assert_eq!(tessera::hull::divide_conquer::hull(&pts, false)?, vec![0, 1, 3, 4]);
/// # Ok(())
/// # }
/// ```
pub fn hull(points: &[Point2], keep_collinear: bool) -> Result<Vec<u32>, Error> {
    common::check(points)?;
    let mut idx: Vec<u32> = (0..points.len() as u32).collect();
    common::sort_dedup_xy(points, &mut idx);
    if idx.len() == 1 {
        return Ok(idx);
    }
    // The recursion runs over the sorted points copied together (sequential access).
    let sorted: Vec<Point2> = idx.iter().map(|&i| points[i as usize]).collect();
    let order: Vec<u32> = (0..sorted.len() as u32).collect();
    let (mut lower, mut upper) = solve(&sorted, &order);
    lower.pop();
    upper.pop();
    lower.extend(upper);
    let h = lower.iter().map(|&k| idx[k as usize]).collect();
    Ok(common::finish(points, h, keep_collinear))
}

/// The lower chain (left to right) and the upper chain (right to left) of a sorted block,
/// both with the two end points and only strict left turns.
fn solve(points: &[Point2], block: &[u32]) -> (Vec<u32>, Vec<u32>) {
    if block.len() <= BASE {
        return (scan(points, block.iter()), scan(points, block.iter().rev()));
    }
    let (left, right) = block.split_at(block.len() / 2);
    let (ll, lu) = solve(points, left);
    let (rl, ru) = solve(points, right);
    (bridge(points, &ll, &rl), bridge(points, &ru, &lu))
}

/// One stack pass over points in chain order, keeping strict left turns.
fn scan<'a>(points: &[Point2], order: impl Iterator<Item = &'a u32>) -> Vec<u32> {
    let pt = |i: u32| points[i as usize];
    let mut chain: Vec<u32> = Vec::new();
    for &i in order {
        while chain.len() >= 2
            && orient2d(
                pt(chain[chain.len() - 2]),
                pt(chain[chain.len() - 1]),
                pt(i),
            ) != Orientation::Ccw
        {
            chain.pop();
        }
        chain.push(i);
    }
    chain
}

/// Joins two chains whose points are separated in traversal order (all of `first` before
/// all of `second`) by their common tangent: `first[..=i] ++ second[j..]`.
fn bridge(points: &[Point2], first: &[u32], second: &[u32]) -> Vec<u32> {
    let pt = |i: u32| points[i as usize];
    let mut i = first.len() - 1;
    let mut j = 0;
    loop {
        let mut moved = false;
        while i > 0 && orient2d(pt(first[i - 1]), pt(first[i]), pt(second[j])) != Orientation::Ccw {
            i -= 1;
            moved = true;
        }
        while j + 1 < second.len()
            && orient2d(pt(first[i]), pt(second[j]), pt(second[j + 1])) != Orientation::Ccw
        {
            j += 1;
            moved = true;
        }
        if !moved {
            break;
        }
    }
    let mut out = Vec::with_capacity(i + 1 + second.len() - j);
    out.extend_from_slice(&first[..=i]);
    out.extend_from_slice(&second[j..]);
    out
}
