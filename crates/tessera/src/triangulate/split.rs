//! Triangle splitting: triangulate the hull polygon, then insert the interior points one by
//! one into the triangle (or onto the edge) containing them.

use super::scan::scan_core;
use super::{build_halfedges, cmp_xy, collinear_case, finish, prepare};
use crate::hull::{convex_hull_with, Algorithm, HullOptions};
use crate::predicates::{orient2d, Orientation};
use crate::triangulation::NONE;
use crate::{Error, Triangulation};

/// The triangle-splitting triangulation of `points`.
///
/// The convex hull with every collinear boundary point is triangulated as a convex polygon
/// (a fan from its lowest vertex whose first and last spokes are the chains of collinear
/// points on the two sides through that vertex, so no triangle is degenerate). Then each
/// remaining (interior) point, in (x, y) order, is located by a randomised visibility walk
/// from the last new triangle (exact orient2d; the random start edge makes the walk terminate
/// in every triangulation) and splits its triangle into three, or, when it lies on an edge,
/// both triangles of that edge into two each.
///
/// O(n log n) for the hull and sort plus the walks: O(n) steps each in the worst case (the
/// split triangles grow thin), so O(n²) worst case. Triangles counter-clockwise; hull
/// counter-clockwise from the lowest point with every collinear boundary point; duplicates
/// merged into the smallest index; all collinear: no triangles.
///
/// # Errors
/// [`Error::TooFewPoints`] for an empty input, [`Error::NonFinite`] for NaN or infinite
/// coordinates, [`Error::TooManyPoints`] past `u32`.
///
/// ```
/// # fn main() -> Result<(), tessera::Error> {
/// // The centre 4 lies on the diagonal 0-2 of the first split: both triangles split.
/// let pts = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0], [1.0, 1.0]];
/// let t = tessera::triangulate::split::triangulate(&pts)?;
/// assert_eq!(t.triangles().len(), 4);
/// assert!(t.triangles().iter().all(|tri| tri.contains(&4)));
/// # Ok(())
/// # }
/// ```
pub fn triangulate(points: &[[f64; 2]]) -> Result<Triangulation, Error> {
    let prep = prepare(points)?;
    if let Some(t) = collinear_case(points, &prep) {
        return Ok(t);
    }
    let p = |i: u32| points[i as usize];
    let hull = convex_hull_with(
        points,
        HullOptions {
            algorithm: Algorithm::Auto,
            keep_collinear: true,
        },
    )?;
    let mut tris = Vec::with_capacity(2 * prep.distinct.len());
    polygon(points, &hull, &mut tris);
    let mut on_hull = vec![false; points.len()];
    for &h in &hull {
        on_hull[h as usize] = true;
    }
    let mut inner: Vec<u32> = prep
        .distinct
        .iter()
        .copied()
        .filter(|&i| !on_hull[i as usize])
        .collect();
    inner.sort_unstable_by(|&a, &b| cmp_xy(p(a), p(b)));
    let halfedges = build_halfedges(&tris);
    let mut mesh = Mesh {
        points,
        tris,
        halfedges,
        rng: 0x9E37_79B9_7F4A_7C15,
    };
    let mut start = 0u32;
    for &i in &inner {
        start = mesh.insert(i, start)?;
    }
    Ok(finish(points, prep, mesh.tris))
}

/// Triangulates the convex polygon `hull` (counter-clockwise from its lowest vertex, collinear
/// boundary points included): the scan around `hull[0]`, whose angular order is the polygon
/// order except that the last side through `hull[0]` must run outwards.
fn polygon(points: &[[f64; 2]], hull: &[u32], tris: &mut Vec<[u32; 3]>) {
    let p = |i: u32| points[i as usize];
    let m = hull.len();
    if m < 3 {
        return;
    }
    let h0 = hull[0];
    let last = hull[m - 1];
    let mut k = m - 1;
    while k > 1 && orient2d(p(h0), p(hull[k - 1]), p(last)) == Orientation::Collinear {
        k -= 1;
    }
    let mut order: Vec<u32> = hull[1..k].to_vec();
    order.extend(hull[k..].iter().rev());
    scan_core(points, h0, &order, tris);
}

/// A mutable triangulation with adjacency, for the splits.
struct Mesh<'a> {
    points: &'a [[f64; 2]],
    tris: Vec<[u32; 3]>,
    halfedges: Vec<u32>,
    rng: u64,
}

impl Mesh<'_> {
    fn pt(&self, i: u32) -> [f64; 2] {
        self.points[i as usize]
    }

    /// xorshift64: the walk's random start edge.
    fn random3(&mut self) -> usize {
        self.rng ^= self.rng << 13;
        self.rng ^= self.rng >> 7;
        self.rng ^= self.rng << 17;
        (self.rng % 3) as usize
    }

    /// Sets the opposite of `a` to `b` and, unless `b` is NONE, the opposite of `b` to `a`.
    fn link(&mut self, a: u32, b: u32) {
        self.halfedges[a as usize] = b;
        if b != NONE {
            self.halfedges[b as usize] = a;
        }
    }

    /// Inserts the interior point `i`, walking from triangle `start`; returns a triangle next
    /// to it (the next walk's start).
    fn insert(&mut self, i: u32, start: u32) -> Result<u32, Error> {
        let q = self.pt(i);
        let mut t = start as usize;
        // Each step crosses an edge that separates the triangle from q; the bound only guards
        // against a broken invariant (q outside the hull).
        let mut steps = 0usize;
        let on_edge = loop {
            let off = self.random3();
            let mut moved = false;
            let mut on_edge = None;
            let mut outside = false;
            for d in 0..3 {
                let k = (off + d) % 3;
                let tri = self.tris[t];
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                match orient2d(self.pt(a), self.pt(b), q) {
                    Orientation::Cw => {
                        let o = self.halfedges[3 * t + k];
                        if o == NONE {
                            outside = true;
                        } else {
                            t = o as usize / 3;
                            moved = true;
                            break;
                        }
                    }
                    Orientation::Collinear => on_edge = Some(3 * t + k),
                    Orientation::Ccw => {}
                }
            }
            if !moved && !outside {
                break on_edge;
            }
            steps += 1;
            if !moved || steps > 64 * self.tris.len() + 64 {
                return Err(Error::Degenerate {
                    what: "interior point not found in the hull triangulation",
                });
            }
        };
        match on_edge {
            None => Ok(self.split3(t, i)),
            Some(e) => Ok(self.split_edge(e as u32, i)),
        }
    }

    /// Splits triangle `t` at the interior point `i` into three.
    fn split3(&mut self, t: usize, i: u32) -> u32 {
        let [a, b, c] = self.tris[t];
        let (xab, xbc, xca) = (
            self.halfedges[3 * t],
            self.halfedges[3 * t + 1],
            self.halfedges[3 * t + 2],
        );
        let t1 = self.tris.len();
        let t2 = t1 + 1;
        self.tris[t] = [a, b, i];
        self.tris.push([b, c, i]);
        self.tris.push([c, a, i]);
        self.halfedges.extend([NONE; 6]);
        let e = |t: usize, k: usize| (3 * t + k) as u32;
        self.link(e(t, 0), xab);
        self.link(e(t1, 0), xbc);
        self.link(e(t2, 0), xca);
        self.link(e(t, 1), e(t1, 2));
        self.link(e(t1, 1), e(t2, 2));
        self.link(e(t2, 1), e(t, 2));
        t as u32
    }

    /// Splits the edge of half-edge `ea` at the point `i` in its interior: both triangles of
    /// the edge (one on the hull) into two each.
    fn split_edge(&mut self, ea: u32, i: u32) -> u32 {
        let t = ea as usize / 3;
        let k = ea as usize % 3;
        let tri = self.tris[t];
        let (a, b, c) = (tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]);
        let xbc = self.halfedges[3 * t + (k + 1) % 3];
        let xca = self.halfedges[3 * t + (k + 2) % 3];
        let o = self.halfedges[ea as usize];
        // The other triangle's apex and outer edges, read before anything is relinked.
        let other = (o != NONE).then(|| {
            let u = o as usize / 3;
            let ko = o as usize % 3;
            (
                u,
                self.tris[u][(ko + 2) % 3],
                self.halfedges[3 * u + (ko + 1) % 3],
                self.halfedges[3 * u + (ko + 2) % 3],
            )
        });
        let e = |t: usize, k: usize| (3 * t + k) as u32;
        let t2 = self.tris.len();
        self.tris[t] = [i, b, c];
        self.tris.push([a, i, c]);
        self.halfedges.extend([NONE; 3]);
        self.link(e(t, 1), xbc);
        self.link(e(t2, 2), xca);
        self.link(e(t, 2), e(t2, 1));
        let Some((u, d, xad, xdb)) = other else {
            self.link(e(t, 0), NONE);
            self.link(e(t2, 0), NONE);
            return t as u32;
        };
        let u2 = self.tris.len();
        self.tris[u] = [i, a, d];
        self.tris.push([b, i, d]);
        self.halfedges.extend([NONE; 3]);
        self.link(e(u, 1), xad);
        self.link(e(u2, 2), xdb);
        self.link(e(t, 0), e(u2, 0));
        self.link(e(t2, 0), e(u, 0));
        self.link(e(u, 2), e(u2, 1));
        t as u32
    }
}
