//! Lloyd's relaxation: sites moved to their clipped cells' centroids.

use super::{Region, Voronoi};
use crate::{Error, Point2};
/// Lloyd's relaxation: `iterations` times, move every site to the centroid of its cell clipped
/// to `region` (sites whose cell is empty stay). Converges towards a centroidal Voronoi
/// tessellation: evenly spread sites.
///
/// # Errors
/// As [`Voronoi::new`]; a merge of sites into fewer than 2 distinct ones.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::voronoi::{lloyd, Region};
/// let region = Region::rect([0.0, 0.0], [1.0, 1.0])?;
/// let start = [[0.1, 0.1], [0.2, 0.15], [0.15, 0.3], [0.9, 0.9]];
/// let relaxed = lloyd(&start, &region, 20)?;
/// assert!(relaxed.iter().all(|p| (0.0..=1.0).contains(&p[0]) && (0.0..=1.0).contains(&p[1])));
/// # Ok(())
/// # }
/// ```
pub fn lloyd(sites: &[Point2], region: &Region, iterations: usize) -> Result<Vec<Point2>, Error> {
    let mut current = sites.to_vec();
    for _ in 0..iterations {
        let cells = Voronoi::new(&current)?.cells(region);
        for (s, cell) in cells.iter().enumerate() {
            if let Some(c) = cell.centroid() {
                current[s] = c;
            }
        }
    }
    Ok(current)
}
