//! Pre-fracture patterns (the lecture's "breaking things" example): Voronoi cells of sites
//! packed densely around an impact point, clipped to an object's outline, as 2D pieces and as
//! extruded 3D pieces that tile the extruded object: [`fracture`], [`Impact`], [`Piece`].

use crate::voronoi::{Region, Voronoi};
use crate::{Error, Point2, Point3};

/// Where and how an object breaks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Impact {
    /// The impact point.
    pub point: Point2,
    /// The radius of the dense zone around it (in the outline's units).
    pub radius: f64,
    /// Sites in the dense zone (more sites: smaller pieces near the impact).
    pub dense: usize,
    /// Sites spread uniformly over the rest of the object.
    pub sparse: usize,
    /// The seed of the site sampler: one seed, one pattern.
    pub seed: u64,
}

/// One piece: a simple polygon (counter-clockwise) with holes (clockwise).
#[derive(Clone, Debug, PartialEq)]
pub struct Piece {
    /// The site whose Voronoi cell (or one part of it) this piece is.
    pub site: u32,
    /// The outer boundary, counter-clockwise.
    pub outer: Vec<Point2>,
    /// Holes, clockwise.
    pub holes: Vec<Vec<Point2>>,
}

/// A fracture pattern: the sites and the pieces.
#[derive(Clone, Debug, PartialEq)]
pub struct Fracture {
    /// The sampled sites (all inside the outline).
    pub sites: Vec<Point2>,
    /// The pieces; they tile the outline.
    pub pieces: Vec<Piece>,
}

/// Breaks `outline` at `impact`: samples the sites, takes their Voronoi cells clipped to the
/// outline (exact clipping, shared vertices: see [`Region`]), one piece per part of a cell.
///
/// Dense sites fall in the disk of `radius` around the impact point with a density that grows
/// towards it (radius · u², u uniform), as shards are smaller near the blow; sparse sites are
/// uniform over the outline. Sites outside the outline are resampled (up to a limit).
///
/// # Errors
/// A non-finite impact or a negative or non-finite radius; no site (both counts zero) or
/// fewer than 2 distinct sites landing inside the outline; more than 10⁷ sites.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// use tessera::fracture::{fracture, Impact};
/// use tessera::voronoi::Region;
/// let plate = Region::rect([0.0, 0.0], [4.0, 2.0])?;
/// let hit = Impact { point: [1.0, 1.0], radius: 0.5, dense: 30, sparse: 10, seed: 7 };
/// let f = fracture(&plate, &hit)?;
/// let area: f64 = f.pieces.iter().map(|p| p.area()).sum();
/// assert!((area - 8.0).abs() < 1e-9);
/// # Ok(())
/// # }
/// ```
pub fn fracture(outline: &Region, impact: &Impact) -> Result<Fracture, Error> {
    let Impact {
        point: c,
        radius,
        dense,
        sparse,
        seed,
    } = *impact;
    if !(c[0].is_finite() && c[1].is_finite()) {
        return Err(Error::InvalidArgument {
            what: format!("impact point {c:?} is not finite"),
        });
    }
    if !(radius.is_finite() && radius >= 0.0) {
        return Err(Error::InvalidArgument {
            what: format!("impact radius {radius} must be a finite number >= 0"),
        });
    }
    if dense.saturating_add(sparse) > 10_000_000 {
        return Err(Error::InvalidArgument {
            what: format!("{} sites is more than 10^7", dense.saturating_add(sparse)),
        });
    }
    let mut rng = SplitMix(seed ^ 0x5eed_f4ac_7e11);
    let [lo, hi] = outline.bbox();
    let mut sites: Vec<Point2> = Vec::with_capacity(dense + sparse);
    let tries = 64;
    for _ in 0..dense {
        for _ in 0..tries {
            let u = rng.unit();
            let r = radius * u * u;
            let a = std::f64::consts::TAU * rng.unit();
            let p = [c[0] + r * a.cos(), c[1] + r * a.sin()];
            if outline.contains(p) {
                sites.push(p);
                break;
            }
        }
    }
    for _ in 0..sparse {
        for _ in 0..tries {
            let p = [
                lo[0] + (hi[0] - lo[0]) * rng.unit(),
                lo[1] + (hi[1] - lo[1]) * rng.unit(),
            ];
            if outline.contains(p) {
                sites.push(p);
                break;
            }
        }
    }
    let cells = Voronoi::new(&sites)?.cells(outline);
    let mut pieces = Vec::new();
    for cell in cells.iter() {
        for (outer, holes) in cell.polygons() {
            pieces.push(Piece {
                site: cell.site(),
                outer,
                holes,
            });
        }
    }
    Ok(Fracture { sites, pieces })
}

impl Piece {
    /// The area (rounded), holes subtracted.
    pub fn area(&self) -> f64 {
        let area = |r: &[Point2]| crate::voronoi::ring_moments(r).0;
        area(&self.outer) + self.holes.iter().map(|h| area(h)).sum::<f64>()
    }

    /// The piece as a closed solid between heights `z0 < z1`: vertices and outward
    /// counter-clockwise triangles. The top and bottom are the exact triangulation of the
    /// polygon ([`crate::polygon::triangulate`]), the walls two triangles per boundary edge,
    /// so neighbouring pieces' walls coincide exactly.
    ///
    /// # Errors
    /// `z0 >= z1` or non-finite; a piece the polygon triangulation refuses (not simple).
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// let square = tessera::fracture::Piece {
    ///     site: 0,
    ///     outer: vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
    ///     holes: vec![],
    /// };
    /// let (v, f) = square.extrude(0.0, 2.0)?;
    /// assert_eq!((v.len(), f.len()), (8, 12)); // 2 + 2 caps, 8 wall triangles
    /// # Ok(())
    /// # }
    /// ```
    pub fn extrude(&self, z0: f64, z1: f64) -> Result<(Vec<Point3>, Vec<[u32; 3]>), Error> {
        if !(z0.is_finite() && z1.is_finite() && z0 < z1) {
            return Err(Error::InvalidArgument {
                what: format!("extrusion heights {z0}..{z1}: need finite z0 < z1"),
            });
        }
        let rings: Vec<Vec<Point2>> = std::iter::once(self.outer.clone())
            .chain(self.holes.iter().cloned())
            .collect();
        let caps = crate::polygon::triangulate(&rings)?;
        let flat: Vec<Point2> = rings.iter().flatten().copied().collect();
        let n = flat.len() as u32;
        let mut vertices: Vec<Point3> = flat.iter().map(|p| [p[0], p[1], z0]).collect();
        vertices.extend(flat.iter().map(|p| [p[0], p[1], z1]));
        let mut faces: Vec<[u32; 3]> = Vec::with_capacity(2 * caps.len() + 2 * flat.len());
        for t in &caps {
            faces.push([t[0] + n, t[1] + n, t[2] + n]); // top, seen from above: as is
            faces.push([t[0], t[2], t[1]]); // bottom, seen from below: reversed
        }
        // Walls: each boundary edge a -> b (region on its left) faces outward to its right.
        let mut start = 0u32;
        for r in &rings {
            let m = r.len() as u32;
            for i in 0..m {
                let (a, b) = (start + i, start + (i + 1) % m);
                faces.push([a, b, b + n]);
                faces.push([a, b + n, a + n]);
            }
            start += m;
        }
        Ok((vertices, faces))
    }
}

/// Uniform numbers in [0, 1) from [`crate::splitmix`] (the pattern must not depend on a
/// crate's version).
struct SplitMix(u64);

impl SplitMix {
    fn unit(&mut self) -> f64 {
        (crate::splitmix::next(&mut self.0) >> 11) as f64 / (1u64 << 53) as f64
    }
}
