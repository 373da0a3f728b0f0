//! Bridges for the holes, then ear clipping on one linked ring (nodes may share a vertex: the
//! two ends of each bridge).

use super::{closer, in_corner, point_on_segment, segments_meet, Ring};
use crate::order::cmp_xy;
use crate::predicates::{orient2d, Orientation};
use crate::{Error, Point2};

/// The ring under construction: node `i` is vertex `vert[i]`, between `prev[i]` and `next[i]`.
struct Nodes<'a> {
    flat: &'a [Point2],
    vert: Vec<u32>,
    prev: Vec<u32>,
    next: Vec<u32>,
    alive: Vec<bool>,
}

impl Nodes<'_> {
    fn pos(&self, i: u32) -> Point2 {
        self.flat[self.vert[i as usize] as usize]
    }

    /// Appends a ring as a closed cycle of new nodes; returns its first node.
    fn add_ring(&mut self, ring: &Ring) -> u32 {
        let first = self.vert.len() as u32;
        let n = ring.vertices.len() as u32;
        for (k, &v) in ring.vertices.iter().enumerate() {
            let k = k as u32;
            self.vert.push(v);
            self.prev.push(first + (k + n - 1) % n);
            self.next.push(first + (k + 1) % n);
            self.alive.push(true);
        }
        first
    }

    /// A new node for vertex `v` (a bridge end's second copy), unlinked.
    fn copy(&mut self, of: u32) -> u32 {
        self.vert.push(self.vert[of as usize]);
        self.prev.push(of);
        self.next.push(of);
        self.alive.push(true);
        (self.vert.len() - 1) as u32
    }

    fn cycle(&self, start: u32) -> Vec<u32> {
        let mut out = vec![start];
        let mut i = self.next[start as usize];
        while i != start {
            out.push(i);
            i = self.next[i as usize];
        }
        out
    }
}

pub(super) fn triangulate(rings: &[Ring], flat: &[Point2]) -> Result<Vec<[u32; 3]>, Error> {
    let total: usize =
        rings.iter().map(|r| r.vertices.len()).sum::<usize>() + 2 * (rings.len() - 1);
    let mut nodes = Nodes {
        flat,
        vert: Vec::with_capacity(total),
        prev: Vec::with_capacity(total),
        next: Vec::with_capacity(total),
        alive: Vec::with_capacity(total),
    };
    let outer = nodes.add_ring(&rings[0]);
    let mut holes: Vec<u32> = rings[1..].iter().map(|r| nodes.add_ring(r)).collect();
    // Each hole by its leftmost vertex (then lowest), left to right, as the classic bridge
    // order: a hole's bridge then rarely has to pass another unbridged hole.
    let key = |nodes: &Nodes, h: u32| {
        nodes
            .cycle(h)
            .into_iter()
            .min_by(|&a, &b| cmp_xy(nodes.pos(a), nodes.pos(b)))
            .unwrap_or(h)
    };
    holes = holes.iter().map(|&h| key(&nodes, h)).collect();
    holes.sort_by(|&a, &b| cmp_xy(nodes.pos(a), nodes.pos(b)));
    let mut total = total;
    for (k, &h) in holes.iter().enumerate() {
        let rest = &holes[k + 1..];
        if !bridge(&mut nodes, outer, h, rest)? {
            total -= 2;
        }
    }
    clip(&mut nodes, outer, total)
}

/// Joins the hole through node `h` to the ring through `outer` by the shortest valid segment
/// from `h` to a node of that ring: inside the node's corner, outside the hole's corner at
/// `h`, and meeting no edge of the ring or of the holes still apart (`rest`) but at its ends.
/// Returns whether two nodes were added (`false` for a pinch at a shared point).
fn bridge(nodes: &mut Nodes, outer: u32, h: u32, rest: &[u32]) -> Result<bool, Error> {
    let hp = nodes.pos(h);
    let ring = nodes.cycle(outer);
    let mut candidates = ring.clone();
    candidates.sort_by(|&a, &b| closer(hp, nodes.pos(a), nodes.pos(b)));
    let mut edges: Vec<(u32, u32)> = ring.iter().map(|&i| (i, nodes.next[i as usize])).collect();
    for &o in rest.iter().chain(std::iter::once(&h)) {
        edges.extend(
            nodes
                .cycle(o)
                .into_iter()
                .map(|i| (i, nodes.next[i as usize])),
        );
    }
    let (hprev, hnext) = (
        nodes.pos(nodes.prev[h as usize]),
        nodes.pos(nodes.next[h as usize]),
    );
    let found = candidates.into_iter().find(|&v| {
        let vp = nodes.pos(v);
        let (vprev, vnext) = (
            nodes.pos(nodes.prev[v as usize]),
            nodes.pos(nodes.next[v as usize]),
        );
        if vp == hp {
            // The hole touches the ring here: join them at the shared point if the hole's
            // two edges leave it inside this node's corner.
            return in_corner(vprev, vp, vnext, hprev) && in_corner(vprev, vp, vnext, hnext);
        }
        if !in_corner(vprev, vp, vnext, hp) || !in_corner(hprev, hp, hnext, vp) {
            return false;
        }
        !edges.iter().any(|&(a, b)| {
            let (pa, pb) = (nodes.pos(a), nodes.pos(b));
            let at_end = |p: Point2| p == vp || p == hp;
            match (at_end(pa), at_end(pb)) {
                // An edge from an end of the segment: only a fold onto it is in the way.
                (true, true) => false,
                (true, false) => point_on_segment(hp, vp, pb),
                (false, true) => point_on_segment(hp, vp, pa),
                (false, false) => segments_meet(hp, vp, pa, pb),
            }
        })
    });
    let Some(v) = found else {
        return Err(Error::Degenerate {
            what: "no bridge from a hole to the outer boundary",
        });
    };
    if nodes.pos(v) == hp {
        // v → (the hole after h) … h → old successor of v: a pinch, no new nodes.
        let (vn, hn) = (nodes.next[v as usize], nodes.next[h as usize]);
        nodes.next[v as usize] = hn;
        nodes.prev[hn as usize] = v;
        nodes.next[h as usize] = vn;
        nodes.prev[vn as usize] = h;
        return Ok(false);
    }
    // v → h … (the hole) … h' → v' → old successor of v.
    let (h2, v2) = (nodes.copy(h), nodes.copy(v));
    let (vn, hp_) = (nodes.next[v as usize], nodes.prev[h as usize]);
    nodes.next[v as usize] = h;
    nodes.prev[h as usize] = v;
    nodes.next[hp_ as usize] = h2;
    nodes.prev[h2 as usize] = hp_;
    nodes.next[h2 as usize] = v2;
    nodes.prev[v2 as usize] = h2;
    nodes.next[v2 as usize] = vn;
    nodes.prev[vn as usize] = v2;
    Ok(true)
}

/// A grid of the nodes by position, to find those near a candidate ear.
struct Grid {
    lo: Point2,
    span: [f64; 2],
    side: usize,
    cells: Vec<Vec<u32>>,
}

impl Grid {
    fn new(nodes: &Nodes) -> Grid {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for i in 0..nodes.vert.len() as u32 {
            let p = nodes.pos(i);
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let side = (((nodes.vert.len() / 2) as f64).sqrt().ceil() as usize).clamp(1, 1024);
        let span = [0, 1].map(|k| (hi[k] * 0.5 - lo[k] * 0.5).max(f64::MIN_POSITIVE));
        let mut g = Grid {
            lo,
            span,
            side,
            cells: vec![Vec::new(); side * side],
        };
        for i in 0..nodes.vert.len() as u32 {
            let p = nodes.pos(i);
            let c = g.cell(p[1], 1) * side + g.cell(p[0], 0);
            g.cells[c].push(i);
        }
        g
    }

    /// Halved so that spans near f64::MAX do not overflow; cells only group, never decide.
    fn cell(&self, c: f64, k: usize) -> usize {
        let s = (c * 0.5 - self.lo[k] * 0.5) / self.span[k] * self.side as f64;
        (s.max(0.0) as usize).min(self.side - 1)
    }
}

/// Is the corner at node `b` an ear?
fn is_ear(nodes: &Nodes, grid: &Grid, b: u32) -> bool {
    let (a, c) = (nodes.prev[b as usize], nodes.next[b as usize]);
    let (pa, pb, pc) = (nodes.pos(a), nodes.pos(b), nodes.pos(c));
    if orient2d(pa, pb, pc) != Orientation::Ccw {
        return false;
    }
    let lo = [pa[0].min(pb[0]).min(pc[0]), pa[1].min(pb[1]).min(pc[1])];
    let hi = [pa[0].max(pb[0]).max(pc[0]), pa[1].max(pb[1]).max(pc[1])];
    let (x0, x1) = (grid.cell(lo[0], 0), grid.cell(hi[0], 0));
    let (y0, y1) = (grid.cell(lo[1], 1), grid.cell(hi[1], 1));
    use Orientation::{Ccw, Cw};
    for y in y0..=y1 {
        for x in x0..=x1 {
            for &p in &grid.cells[y * grid.side + x] {
                if !nodes.alive[p as usize] || p == a || p == b || p == c {
                    continue;
                }
                let pp = nodes.pos(p);
                if pp[0] < lo[0] || pp[0] > hi[0] || pp[1] < lo[1] || pp[1] > hi[1] {
                    continue;
                }
                let around = [
                    nodes.pos(nodes.prev[p as usize]),
                    nodes.pos(nodes.next[p as usize]),
                ];
                // A second copy of a corner blocks when one of its edges enters the triangle
                // (or runs along the closing diagonal).
                // An edge that is the diagonal itself (the ear closes a lobe of a pinched
                // ring) does not block: the spike it leaves is removed after the cut.
                let blocks = if pp == pa {
                    around.iter().any(|&q| {
                        q != pc && orient2d(pa, pb, q) == Ccw && orient2d(pa, pc, q) != Ccw
                    })
                } else if pp == pc {
                    around
                        .iter()
                        .any(|&q| q != pa && orient2d(pc, pb, q) == Cw && orient2d(pc, pa, q) != Cw)
                } else if pp == pb {
                    around
                        .iter()
                        .any(|&q| orient2d(pb, pc, q) == Ccw && orient2d(pb, pa, q) == Cw)
                } else {
                    orient2d(pa, pb, pp) != Cw
                        && orient2d(pb, pc, pp) != Cw
                        && orient2d(pc, pa, pp) != Cw
                };
                if blocks {
                    return false;
                }
            }
        }
    }
    true
}

/// Removes the zero-width parts a cut can leave at node `x` of a pinched ring: an edge of
/// length zero, or a spike out and back along one segment. Returns how many nodes went and
/// a node still in the ring (`x` or the one before the removed spike).
fn remove_spikes(nodes: &mut Nodes, x: u32) -> (usize, u32) {
    let mut removed = 0;
    let mut x = x;
    loop {
        let (p, n) = (nodes.prev[x as usize], nodes.next[x as usize]);
        if p == n || nodes.next[n as usize] == p {
            return (removed, x); // three nodes or fewer: the caller's loop ends
        }
        let unlink = |nodes: &mut Nodes, y: u32| {
            let (yp, yn) = (nodes.prev[y as usize], nodes.next[y as usize]);
            nodes.next[yp as usize] = yn;
            nodes.prev[yn as usize] = yp;
            nodes.alive[y as usize] = false;
        };
        if nodes.pos(x) == nodes.pos(n) {
            unlink(nodes, n);
            removed += 1;
        } else if nodes.pos(p) == nodes.pos(n) {
            // p → x → n with n at p's place: drop x and n, keep p.
            unlink(nodes, x);
            unlink(nodes, n);
            removed += 2;
            x = p;
        } else {
            return (removed, x);
        }
    }
}

fn clip(nodes: &mut Nodes, start: u32, total: usize) -> Result<Vec<[u32; 3]>, Error> {
    let grid = Grid::new(nodes);
    let mut out = Vec::with_capacity(total.saturating_sub(2));
    let mut left = total;
    let mut ear = start;
    let mut stop = ear;
    while left > 3 {
        if is_ear(nodes, &grid, ear) {
            let (a, c) = (nodes.prev[ear as usize], nodes.next[ear as usize]);
            out.push([a, ear, c].map(|i| nodes.vert[i as usize]));
            nodes.next[a as usize] = c;
            nodes.prev[c as usize] = a;
            nodes.alive[ear as usize] = false;
            left -= 1;
            let (gone, a) = remove_spikes(nodes, a);
            left -= gone;
            let c = if nodes.alive[c as usize] { c } else { a };
            let (gone, c) = remove_spikes(nodes, c);
            left -= gone;
            ear = c;
            stop = ear;
        } else {
            ear = nodes.next[ear as usize];
            if ear == stop {
                return Err(Error::Degenerate {
                    what: "no ear left to clip: the polygon is not simple",
                });
            }
        }
    }
    let (a, c) = (nodes.prev[ear as usize], nodes.next[ear as usize]);
    if orient2d(nodes.pos(a), nodes.pos(ear), nodes.pos(c)) != Orientation::Ccw {
        return Err(Error::Degenerate {
            what: "the last ear is flat: the polygon is not simple",
        });
    }
    out.push([a, ear, c].map(|i| nodes.vert[i as usize]));
    Ok(out)
}
