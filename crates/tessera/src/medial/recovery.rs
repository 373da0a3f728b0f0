//! The Delaunay triangulation of the samples with the boundary recovered: a sample pair
//! that is not a Delaunay edge is split (as in Ruppert's algorithm) until every boundary
//! piece is an edge.

use super::sampling::{split_point, Sample};
use super::{MAX_ROUNDS, MAX_SAMPLES};
use crate::predicates::dot_sign;
use crate::triangulation::NONE;
use crate::{Error, Point2};
use std::cmp::Ordering;

/// The samples (flattened), their triangulation, each sample's kept copy among exact
/// duplicates, and the half-edge lookup.
pub(super) struct Recovered {
    pub(super) samples: Vec<Point2>,
    pub(super) tri: crate::Triangulation,
    pub(super) rep: Vec<u32>,
    pub(super) out_edges: Outgoing,
}

/// Triangulates the samples, splitting boundary pieces until each is an unencroached Delaunay
/// edge. Returns the flattened samples, their triangulation and each sample's kept copy.
pub(super) fn recover(rings: &mut [Vec<Sample>]) -> Result<Recovered, Error> {
    // Recovery of a simple boundary converges after a few rounds and far fewer splits than
    // this budget; a boundary that is not simple (a vertex exactly on another piece) never
    // does, and must not run into MAX_SAMPLES doubling every round.
    let initial: usize = rings.iter().map(Vec::len).sum();
    let budget = MAX_SAMPLES.min(64 * initial + 10_000);
    for _ in 0..MAX_ROUNDS {
        let samples: Vec<Point2> = rings.iter().flatten().map(|s| s.p).collect();
        if samples.len() > budget {
            break;
        }
        let tri = crate::delaunay::triangulate(&samples)?;
        let mut rep: Vec<u32> = (0..samples.len() as u32).collect();
        for &[dropped, kept] in tri.duplicates() {
            rep[dropped as usize] = kept;
        }
        let out_edges = Outgoing::new(&tri, samples.len());
        let mut any = false;
        let mut base = 0usize;
        let mut next_rings = Vec::with_capacity(rings.len());
        for ring in rings.iter() {
            let n = ring.len();
            let mut out = Vec::with_capacity(n);
            for i in 0..n {
                let j = (i + 1) % n;
                out.push(ring[i]);
                let (u, v) = (rep[base + i], rep[base + j]);
                if u == v || piece_ok(&samples, &tri, &out_edges, u, v) {
                    continue;
                }
                let m = split_point(ring[i], ring[j]).ok_or(Error::Degenerate {
                    what: "boundary samples too close together to recover the boundary",
                })?;
                out.push(Sample {
                    p: m,
                    corner: false,
                });
                any = true;
            }
            base += n;
            next_rings.push(out);
        }
        if !any {
            return Ok(Recovered {
                samples,
                tri,
                rep,
                out_edges,
            });
        }
        for (r, n) in rings.iter_mut().zip(next_rings) {
            *r = n;
        }
    }
    Err(Error::Degenerate {
        what: "the boundary could not be recovered in the Delaunay triangulation (a vertex on another edge, or corners too sharp for the sampling)",
    })
}

/// The half-edges leaving each vertex (compressed rows), to find the half-edge `u → v`.
pub(super) struct Outgoing {
    pub(super) start: Vec<u32>,
    pub(super) edges: Vec<u32>,
}

impl Outgoing {
    pub(super) fn new(tri: &crate::Triangulation, n: usize) -> Outgoing {
        let tris = tri.triangles();
        let mut start = vec![0u32; n + 1];
        for t in tris {
            for &v in t {
                start[v as usize + 1] += 1;
            }
        }
        for i in 0..n {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut edges = vec![0u32; 3 * tris.len()];
        for (t, tr) in tris.iter().enumerate() {
            for (k, &v) in tr.iter().enumerate() {
                edges[fill[v as usize] as usize] = 3 * t as u32 + k as u32;
                fill[v as usize] += 1;
            }
        }
        Outgoing { start, edges }
    }

    /// The half-edge `u → v` (its triangle is on the left), if the triangulation has one.
    pub(super) fn find(&self, tri: &crate::Triangulation, u: u32, v: u32) -> Option<u32> {
        let row = &self.edges[self.start[u as usize] as usize..self.start[u as usize + 1] as usize];
        let tris = tri.triangles();
        row.iter()
            .copied()
            .find(|&e| tris[(e / 3) as usize][((e % 3 + 1) % 3) as usize] == v)
    }
}

pub(super) fn apex(tri: &crate::Triangulation, e: u32) -> u32 {
    tri.triangles()[(e / 3) as usize][((e % 3 + 2) % 3) as usize]
}

/// Is `u → v` an edge with no apex strictly inside its diametral circle?
pub(super) fn piece_ok(
    pts: &[Point2],
    tri: &crate::Triangulation,
    out_edges: &Outgoing,
    u: u32,
    v: u32,
) -> bool {
    let Some(e) = out_edges
        .find(tri, u, v)
        .or_else(|| out_edges.find(tri, v, u))
    else {
        return false;
    };
    let (p, q) = (pts[u as usize], pts[v as usize]);
    let encroached = |e: u32| {
        let a = pts[apex(tri, e) as usize];
        dot_sign(a, p, a, q) == Ordering::Less
    };
    let twin = tri.halfedges()[e as usize];
    !(encroached(e) || (twin != NONE && encroached(twin)))
}
