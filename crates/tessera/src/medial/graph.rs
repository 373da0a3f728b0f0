//! The axis: the Voronoi graph of the inside triangles (cocircular groups as one vertex),
//! pruned by λ, angle and branch length, traced into polylines.

use super::inside::Inside;
use super::recovery::apex;
use super::{MedialAxis, Options};
use crate::point::{circumcenter, dist2};
use crate::predicates::{cmp_dist2, dot_sign, incircle, CircleSide};
use crate::triangulation::NONE;
use crate::union_find::UnionFind;
use crate::Point2;
use std::cmp::Ordering;

/// Angle at `a` in the triangle `p a q`, radians (rounded).
pub(super) fn apex_angle(p: Point2, a: Point2, q: Point2) -> f64 {
    let (ux, uy) = (p[0] - a[0], p[1] - a[1]);
    let (vx, vy) = (q[0] - a[0], q[1] - a[1]);
    let (up, _) = crate::point::pow2_scale(ux.abs().max(uy.abs()).max(vx.abs()).max(vy.abs()));
    let (ux, uy, vx, vy) = (ux * up, uy * up, vx * up, vy * up);
    (ux * vy - uy * vx).abs().atan2(ux * vx + uy * vy)
}

/// The largest angle at which `pq` is seen from the Voronoi edge between the circumcentres of
/// `p q a` (`a` left of `p → q`) and `q p b`, degrees.
pub(super) fn max_subtended(p: Point2, q: Point2, a: Point2, b: Point2) -> f64 {
    let acute_a = dot_sign(a, p, a, q);
    let acute_b = dot_sign(b, p, b, q);
    // The centre of p q a is on a's side iff the angle at a is acute (on pq when right).
    if acute_a != Ordering::Less && acute_b != Ordering::Less {
        return 180.0;
    }
    let central = |x: f64| 2.0 * x.min(std::f64::consts::PI - x);
    central(apex_angle(p, a, q))
        .max(central(apex_angle(p, b, q)))
        .to_degrees()
}

/// The axis graph on triangle ids (merged cocircular triangles share a representative).
pub(super) struct Graph {
    pub(super) centre: Vec<Point2>,
    pub(super) radius: Vec<f64>,
    pub(super) edges: Vec<[u32; 2]>,
    /// Inside clusters with no Voronoi edge at all (a cocircular polygon): the axis is a point.
    pub(super) lonely: Vec<u32>,
}

pub(super) fn voronoi_graph(
    pts: &[Point2],
    tri: &crate::Triangulation,
    inside: &Inside,
    o: &Options,
) -> Graph {
    let tris = tri.triangles();
    let half = tri.halfedges();
    let mut groups = UnionFind::new(tris.len());
    let interior = |e: usize| {
        half[e] != NONE
            && (half[e] as usize) > e
            && !inside.barrier[e]
            && inside.inside[e / 3]
            && inside.inside[half[e] as usize / 3]
    };
    for e in 0..half.len() {
        if !interior(e) {
            continue;
        }
        let t = tris[e / 3].map(|i| pts[i as usize]);
        let d = pts[apex(tri, half[e]) as usize];
        if incircle(t[0], t[1], t[2], d) == CircleSide::On {
            groups.union(e as u32 / 3, half[e] / 3);
        }
    }
    // Each cocircular group is one axis vertex, named by its smallest triangle.
    let root = groups.smallest_members();
    let mut centre = vec![[f64::NAN; 2]; tris.len()];
    let mut radius = vec![f64::NAN; tris.len()];
    for t in 0..tris.len() {
        if inside.inside[t] && root[t] == t as u32 {
            let [a, b, c] = tris[t].map(|i| pts[i as usize]);
            centre[t] = circumcenter(a, b, c);
            radius[t] = dist2(centre[t], a);
        }
    }
    let lambda = [o.lambda, 0.0];
    let mut edges = Vec::new();
    let mut touched = vec![false; tris.len()];
    for e in 0..half.len() {
        if !interior(e) {
            continue;
        }
        let (a, b) = (root[e / 3], root[half[e] as usize / 3]);
        if a == b {
            continue;
        }
        touched[a as usize] = true;
        touched[b as usize] = true;
        let tr = tris[e / 3];
        let p = pts[tr[e % 3] as usize];
        let q = pts[tr[(e % 3 + 1) % 3] as usize];
        if o.lambda > 0.0 && cmp_dist2(p, q, [0.0, 0.0], lambda) == Ordering::Less {
            continue;
        }
        if o.angle > 0.0 {
            let x = pts[apex(tri, e as u32) as usize];
            let y = pts[apex(tri, half[e]) as usize];
            if max_subtended(p, q, x, y) < o.angle {
                continue;
            }
        }
        edges.push([a.min(b), a.max(b)]);
    }
    edges.sort_unstable();
    edges.dedup();
    let lonely = (0..tris.len() as u32)
        .filter(|&t| inside.inside[t as usize] && root[t as usize] == t && !touched[t as usize])
        .collect();
    Graph {
        centre,
        radius,
        edges,
        lonely,
    }
}

impl Graph {
    pub(super) fn adjacency(&self) -> Vec<Vec<(u32, usize)>> {
        let mut adj = vec![Vec::new(); self.centre.len()];
        for (k, &[a, b]) in self.edges.iter().enumerate() {
            adj[a as usize].push((b, k));
            adj[b as usize].push((a, k));
        }
        adj
    }

    /// Chains of edge ids between vertices of degree ≠ 2 (and closed loops), with their end
    /// vertices, in a deterministic order.
    pub(super) fn chains(&self, adj: &[Vec<(u32, usize)>]) -> Vec<(Vec<u32>, Vec<usize>)> {
        let mut used = vec![false; self.edges.len()];
        let mut out = Vec::new();
        let walk = |start: u32, first: (u32, usize), used: &mut [bool]| {
            let mut verts = vec![start];
            let mut ids = Vec::new();
            let (mut at, mut via) = first;
            loop {
                used[via] = true;
                ids.push(via);
                verts.push(at);
                if adj[at as usize].len() != 2 || at == start {
                    break;
                }
                let Some(&nx) = adj[at as usize].iter().find(|&&(_, k)| !used[k]) else {
                    break;
                };
                (at, via) = nx;
            }
            (verts, ids)
        };
        for (v, around) in adj.iter().enumerate() {
            if around.is_empty() || around.len() == 2 {
                continue;
            }
            for &n in around {
                if !used[n.1] {
                    out.push(walk(v as u32, n, &mut used));
                }
            }
        }
        for (v, around) in adj.iter().enumerate() {
            for &n in around {
                if !used[n.1] {
                    out.push(walk(v as u32, n, &mut used));
                }
            }
        }
        out
    }

    pub(super) fn prune_branches(&mut self, min: f64) {
        // Short pieces the filters cut off (an end-to-end path), except the longest one when
        // nothing else would remain.
        let adj = self.adjacency();
        let centre = self.centre.clone();
        let length = |verts: &[u32]| -> f64 {
            verts
                .windows(2)
                .map(|w| dist2(centre[w[0] as usize], centre[w[1] as usize]))
                .sum()
        };
        let mut removed = vec![false; self.edges.len()];
        let mut pieces: Vec<(f64, Vec<usize>)> = Vec::new();
        for (verts, ids) in self.chains(&adj) {
            let (s, t) = (verts[0], verts[verts.len() - 1]);
            if s != t && adj[s as usize].len() == 1 && adj[t as usize].len() == 1 {
                let len = length(&verts);
                if len < min {
                    pieces.push((len, ids));
                }
            }
        }
        let short: usize = pieces.iter().map(|p| p.1.len()).sum();
        if short == self.edges.len() {
            // Everything is short: keep the longest piece.
            if let Some(k) = (0..pieces.len()).max_by(|&a, &b| pieces[a].0.total_cmp(&pieces[b].0))
            {
                pieces.swap_remove(k);
            }
        }
        for (_, ids) in pieces {
            for k in ids {
                removed[k] = true;
            }
        }
        self.drop_edges(&removed);
        loop {
            let adj = self.adjacency();
            let mut chains: Vec<(f64, u32, Vec<usize>)> = Vec::new();
            for (verts, ids) in self.chains(&adj) {
                let (s, t) = (verts[0], verts[verts.len() - 1]);
                let (ds, dt) = (adj[s as usize].len(), adj[t as usize].len());
                let branch = match (ds, dt) {
                    (1, d) if d >= 3 => t,
                    (d, 1) if d >= 3 => s,
                    _ => continue,
                };
                let len = length(&verts);
                if len < min {
                    chains.push((len, branch, ids));
                }
            }
            if chains.is_empty() {
                return;
            }
            chains.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut degree: Vec<usize> = adj.iter().map(Vec::len).collect();
            let mut removed = vec![false; self.edges.len()];
            let mut any = false;
            for (_, branch, ids) in chains {
                // A branch point keeps at least two branches, so pruning never disconnects.
                if degree[branch as usize] <= 2 {
                    continue;
                }
                degree[branch as usize] -= 1;
                for k in ids {
                    removed[k] = true;
                }
                any = true;
            }
            if !any {
                return;
            }
            self.drop_edges(&removed);
        }
    }

    pub(super) fn drop_edges(&mut self, removed: &[bool]) {
        let mut k = 0;
        self.edges.retain(|_| {
            k += 1;
            !removed[k - 1]
        });
    }

    pub(super) fn finish(self, samples: Vec<Point2>, sample_rings: Vec<Vec<u32>>) -> MedialAxis {
        let adj = self.adjacency();
        let mut id = vec![u32::MAX; self.centre.len()];
        let mut vertices = Vec::new();
        let mut radii = Vec::new();
        for (t, a) in adj.iter().enumerate() {
            if !a.is_empty() || self.lonely.binary_search(&(t as u32)).is_ok() {
                id[t] = vertices.len() as u32;
                vertices.push(self.centre[t]);
                radii.push(self.radius[t]);
            }
        }
        let mut polylines: Vec<Vec<u32>> = self
            .chains(&adj)
            .into_iter()
            .map(|(verts, _)| verts.iter().map(|&v| id[v as usize]).collect())
            .collect();
        polylines.extend(self.lonely.iter().map(|&t| vec![id[t as usize]]));
        let mut edges: Vec<[u32; 2]> = self
            .edges
            .iter()
            .map(|e| {
                let (a, b) = (id[e[0] as usize], id[e[1] as usize]);
                [a.min(b), a.max(b)]
            })
            .collect();
        edges.sort_unstable();
        MedialAxis {
            samples,
            sample_rings,
            vertices,
            radii,
            edges,
            polylines,
        }
    }
}
