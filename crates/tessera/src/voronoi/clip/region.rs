//! The clip region: a rectangle, a convex polygon, or a simple polygon with holes.

use crate::predicates::{orient2d, Orientation};
use crate::{Error, Point2};
/// Where Voronoi cells are clipped: a rectangle, a convex polygon, or any simple polygon with
/// holes.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::voronoi::Region;
/// let square = Region::rect([0.0, 0.0], [4.0, 4.0])?;
/// assert!(square.is_convex());
/// assert_eq!(square.area(), 16.0);
/// let frame = Region::polygon(&[
///     vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]],
///     vec![[1.0, 1.0], [1.0, 3.0], [3.0, 3.0], [3.0, 1.0]],
/// ])?;
/// assert!(!frame.is_convex());
/// assert_eq!(frame.area(), 12.0);
/// assert!(Region::rect([0.0, 0.0], [0.0, 1.0]).is_err());
/// # Ok(())
/// # }
/// ```
#[derive(Clone, Debug)]
pub struct Region {
    /// Convex: the strictly convex vertices, counter-clockwise. Otherwise: the rings flattened.
    pub(super) points: Vec<Point2>,
    /// Empty for a convex region; otherwise the exact triangulation of the polygon.
    pub(super) triangles: Vec<[u32; 3]>,
    /// The rings as given, for drawing.
    pub(super) rings: Vec<Vec<Point2>>,
    pub(super) area: f64,
}

impl Region {
    /// The axis-parallel rectangle with corners `min` and `max`.
    ///
    /// # Errors
    /// A non-finite coordinate, or `min` not strictly below and left of `max`.
    pub fn rect(min: Point2, max: Point2) -> Result<Region, Error> {
        if !(min.iter().chain(&max).all(|v| v.is_finite()) && min[0] < max[0] && min[1] < max[1]) {
            return Err(Error::InvalidArgument {
                what: format!(
                    "clip rectangle {min:?}..{max:?}: needs finite corners with x0 < x1 and y0 < y1"
                ),
            });
        }
        let ring = vec![min, [max[0], min[1]], max, [min[0], max[1]]];
        Ok(Region {
            area: (max[0] - min[0]) * (max[1] - min[1]),
            points: ring.clone(),
            triangles: Vec::new(),
            rings: vec![ring],
        })
    }

    /// A polygon: `rings[0]` the outer boundary, the others holes, in either orientation
    /// (the repeated closing vertex may be given or not). Checked exactly to be simple, with
    /// holes inside and apart, as [`crate::polygon::triangulate`] does. A single convex ring is
    /// recognised and clipped by the faster convex method.
    ///
    /// # Errors
    /// As [`crate::polygon::triangulate`]: crossing edges, holes outside, too few vertices,
    /// non-finite coordinates; a polygon of zero area.
    pub fn polygon(rings: &[Vec<Point2>]) -> Result<Region, Error> {
        let triangles = crate::polygon::triangulate(rings)?;
        let flat: Vec<Point2> = rings.iter().flatten().copied().collect();
        let area: f64 = triangles
            .iter()
            .map(|t| triangle_area(t.map(|i| flat[i as usize])))
            .sum();
        if triangles.is_empty() || area.is_nan() || area <= 0.0 {
            return Err(Error::Degenerate {
                what: "the clip polygon has no area",
            });
        }
        if rings.len() == 1 {
            if let Some(convex) = strictly_convex(&rings[0]) {
                return Ok(Region {
                    points: convex,
                    triangles: Vec::new(),
                    rings: rings.to_vec(),
                    area,
                });
            }
        }
        Ok(Region {
            points: flat,
            triangles,
            rings: rings.to_vec(),
            area,
        })
    }

    /// Is the region convex (clipped by the direct method)?
    pub fn is_convex(&self) -> bool {
        self.triangles.is_empty()
    }

    /// The area (rounded: the sum of the exact triangulation's triangle areas).
    pub fn area(&self) -> f64 {
        self.area
    }

    /// The rings as given (for drawing).
    pub fn rings(&self) -> &[Vec<Point2>] {
        &self.rings
    }

    /// The bounding box `[min, max]`.
    pub fn bbox(&self) -> [Point2; 2] {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in self.rings.iter().flatten() {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        [lo, hi]
    }

    /// Is `p` in the closed region (boundary included)? Exact. O(size of the region).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let r = tessera::voronoi::Region::rect([0.0, 0.0], [1.0, 1.0])?;
    /// assert!(r.contains([1.0, 0.5]) && !r.contains([1.0, 1.5]));
    /// # Ok(())
    /// # }
    /// ```
    pub fn contains(&self, p: Point2) -> bool {
        let ccw_or_on = |a: Point2, b: Point2| orient2d(a, b, p) != Orientation::Cw;
        if self.is_convex() {
            let k = &self.points;
            (0..k.len()).all(|i| ccw_or_on(k[i], k[(i + 1) % k.len()]))
        } else {
            self.triangles.iter().any(|t| {
                let [a, b, c] = t.map(|i| self.points[i as usize]);
                ccw_or_on(a, b) && ccw_or_on(b, c) && ccw_or_on(c, a)
            })
        }
    }
}

/// The vertices of a simple ring with collinear ones dropped, counter-clockwise, if they form a
/// strictly convex polygon.
pub(super) fn strictly_convex(ring: &[Point2]) -> Option<Vec<Point2>> {
    let mut v: Vec<Point2> = Vec::with_capacity(ring.len());
    for &p in ring {
        if v.last() != Some(&p) {
            v.push(p);
        }
    }
    while v.len() > 1 && v.first() == v.last() {
        v.pop();
    }
    // Drop collinear vertices until every turn is a real one.
    loop {
        let n = v.len();
        if n < 3 {
            return None;
        }
        let drop = (0..n).find(|&i| {
            orient2d(v[(i + n - 1) % n], v[i], v[(i + 1) % n]) == Orientation::Collinear
        });
        match drop {
            Some(i) => {
                v.remove(i);
            }
            None => break,
        }
    }
    let n = v.len();
    let turn = |i: usize| orient2d(v[(i + n - 1) % n], v[i], v[(i + 1) % n]);
    let first = turn(0);
    if (1..n).any(|i| turn(i) != first) {
        return None;
    }
    // The ring is simple (checked by the caller), so turning one way throughout means convex.
    if first == Orientation::Cw {
        v.reverse();
    }
    Some(v)
}

pub(super) fn triangle_area([a, b, c]: [Point2; 3]) -> f64 {
    0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
}
