//! Triangle splitting: triangulate the hull polygon, then insert the interior points one by
//! one into the triangle (or onto the edge) containing them.

use super::scan::{angular, scan_core};
use super::{build_halfedges, collinear_case, finish, prepare};
use crate::hull::{convex_hull_with, Algorithm, HullOptions};
use crate::predicates::{orient2d, Orientation};
use crate::triangulation::NONE;
use crate::{Error, Triangulation};

/// The triangle-splitting triangulation of `points`.
///
/// The convex hull with every collinear boundary point is triangulated as a convex polygon
/// (a fan from its lowest vertex whose first and last spokes are the chains of collinear
/// points on the two sides through that vertex, so no triangle is degenerate). Every
/// remaining (interior) point is then put in the bucket of the triangle whose closed region
/// holds it (one randomised visibility walk in angular order around the lowest vertex, exact
/// orient2d), and triangles with non-empty buckets are split at a pseudo-random point of their
/// bucket: into three when the point is interior, or, when it lies on an edge, both triangles
/// of that edge into two each; the other bucket points go to the child holding them.
///
/// O(n log n) expected (a fixed-seed generator picks the splitting points, so the output is
/// deterministic; each point is redistributed O(log n) times in expectation, as in
/// quicksort); the initial walk is O(n + h). Triangles counter-clockwise; hull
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
    // Interior points lie strictly inside the hull, so strictly above its lowest vertex's
    // horizontal ray: the angular order around it is total, and walking in that order sweeps
    // the initial fan once.
    let o = p(hull[0]);
    inner.sort_unstable_by(|&a, &b| angular(o, p(a), p(b)));
    let halfedges = build_halfedges(&tris);
    let mut mesh = Mesh {
        points,
        tris,
        halfedges,
        rng: 0x9E37_79B9_7F4A_7C15,
    };
    // Each triangle's bucket: the points not yet inserted in its closed region.
    let mut buckets: Vec<Vec<u32>> = vec![Vec::new(); mesh.tris.len()];
    let mut start = 0usize;
    for &i in &inner {
        start = mesh.locate(p(i), start)?;
        buckets[start].push(i);
    }
    let mut work: Vec<usize> = (0..buckets.len())
        .filter(|&t| !buckets[t].is_empty())
        .collect();
    let mut pending: Vec<u32> = Vec::new();
    while let Some(t) = work.pop() {
        if buckets[t].is_empty() {
            continue;
        }
        pending.clear();
        pending.append(&mut buckets[t]);
        // A random point of the bucket splits it: expected O(log n) redistributions per point,
        // as in quicksort.
        let pick = (mesh.random() % pending.len() as u64) as usize;
        let q = pending.swap_remove(pick);
        let children = match mesh.edge_containing(t, p(q)) {
            None => mesh.split3(t, q).to_vec(),
            Some(e) => {
                let o = mesh.halfedges[e];
                if o != NONE {
                    pending.append(&mut buckets[o as usize / 3]);
                }
                mesh.split_edge(e as u32, q)
            }
        };
        buckets.resize(mesh.tris.len(), Vec::new());
        for &r in &pending {
            let pr = p(r);
            let c = children
                .iter()
                .copied()
                .find(|&c| mesh.contains(c, pr))
                .unwrap_or(children[0]);
            buckets[c].push(r);
        }
        work.extend(children.iter().copied().filter(|&c| !buckets[c].is_empty()));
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

    /// xorshift64: the walk's random start edge and the bucket's splitting point (fixed seed,
    /// so the output is deterministic).
    fn random(&mut self) -> u64 {
        self.rng ^= self.rng << 13;
        self.rng ^= self.rng >> 7;
        self.rng ^= self.rng << 17;
        self.rng
    }

    /// Sets the opposite of `a` to `b` and, unless `b` is NONE, the opposite of `b` to `a`.
    fn link(&mut self, a: u32, b: u32) {
        self.halfedges[a as usize] = b;
        if b != NONE {
            self.halfedges[b as usize] = a;
        }
    }

    /// The triangle whose closed region holds the interior point `q`, by a randomised
    /// visibility walk from triangle `start`.
    fn locate(&mut self, q: [f64; 2], start: usize) -> Result<usize, Error> {
        let mut t = start;
        // Each step crosses an edge separating the triangle from q; the bound only guards
        // against a broken invariant (q outside the hull).
        let mut steps = 0usize;
        loop {
            let off = (self.random() % 3) as usize;
            let mut next = None;
            for d in 0..3 {
                let k = (off + d) % 3;
                let tri = self.tris[t];
                if orient2d(self.pt(tri[k]), self.pt(tri[(k + 1) % 3]), q) == Orientation::Cw {
                    next = Some(self.halfedges[3 * t + k]);
                    break;
                }
            }
            match next {
                None => return Ok(t),
                Some(o) if o != NONE && steps <= 64 * self.tris.len() + 64 => t = o as usize / 3,
                Some(_) => {
                    return Err(Error::Degenerate {
                        what: "interior point not found in the hull triangulation",
                    })
                }
            }
            steps += 1;
        }
    }

    /// Whether the closed triangle `t` holds `q`.
    fn contains(&self, t: usize, q: [f64; 2]) -> bool {
        let [a, b, c] = self.tris[t].map(|v| self.pt(v));
        orient2d(a, b, q) != Orientation::Cw
            && orient2d(b, c, q) != Orientation::Cw
            && orient2d(c, a, q) != Orientation::Cw
    }

    /// For `q` in the closed triangle `t` and not a vertex: the half-edge whose open segment
    /// holds `q`, or `None` when `q` is interior.
    fn edge_containing(&self, t: usize, q: [f64; 2]) -> Option<usize> {
        let tri = self.tris[t];
        (0..3).find_map(|k| {
            let (a, b) = (self.pt(tri[k]), self.pt(tri[(k + 1) % 3]));
            (orient2d(a, b, q) == Orientation::Collinear).then_some(3 * t + k)
        })
    }

    /// Splits triangle `t` at the interior point `i` into three.
    fn split3(&mut self, t: usize, i: u32) -> [usize; 3] {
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
        [t, t1, t2]
    }

    /// Splits the edge of half-edge `ea` at the point `i` in its interior: both triangles of
    /// the edge (one on the hull) into two each.
    fn split_edge(&mut self, ea: u32, i: u32) -> Vec<usize> {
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
            return vec![t, t2];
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
        vec![t, t2, u, u2]
    }
}
