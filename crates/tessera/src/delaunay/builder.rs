//! The incremental build itself: the first triangle and its ghosts, point location by a
//! remembering stochastic walk, insertion by splitting a triangle or an edge, Lawson flips
//! under the tie rule.

use super::storage::Grow;
use super::tie::inside_perturbed;
use crate::predicates::{orient2d, orient2d_det_bound, Orientation};
use crate::triangulation::{next, prev, NONE};
use crate::Point2;

/// The virtual vertex at infinity shared by all ghost triangles.
pub(super) const INF: u32 = u32::MAX - 1;
/// Position in its triangle of the half-edge after / before the one at position `k`.
const NEXT: [u32; 3] = [1, 2, 0];
const PREV: [u32; 3] = [2, 0, 1];
/// The side to cross for each set of outer sides (bit k: side k) and a random bit.
const CROSS: [[u32; 2]; 8] = [
    [0, 0],
    [0, 0],
    [1, 1],
    [0, 1],
    [2, 2],
    [0, 2],
    [1, 2],
    [0, 1],
];

/// Where the walk found a point.
enum Location {
    /// Strictly inside this triangle (real or ghost).
    Face(u32),
    /// On the interior of this half-edge of a real triangle.
    Edge(u32),
    /// On this existing vertex (insertion id): the point is a copy of it.
    Vertex(u32),
}

/// Triangles (with ghosts) under construction, over the points in insertion order.
pub(super) struct Builder<'a, A, B> {
    pts: &'a [Point2],
    tri: A,
    twin: B,
    stack: Vec<u32>,
    /// Copies met by the walk: `[copy, vertex]` in insertion ids.
    dups: Vec<[u32; 2]>,
    last: u32,
    seed: u32,
}

impl<'a, A: Grow<[u32; 3]>, B: Grow<u32>> Builder<'a, A, B> {
    /// The first triangle (points 0, `second` and `third`, made counter-clockwise) and its 3
    /// ghosts, written into the empty `tri` and `twin`.
    pub(super) fn new(pts: &'a [Point2], second: u32, third: u32, tri: A, twin: B) -> Self {
        let mut b = Builder {
            pts,
            tri,
            twin,
            stack: Vec::with_capacity(64),
            dups: Vec::new(),
            last: 0,
            seed: 0x9e37_79b9,
        };
        let (p, q) =
            if orient2d(pts[0], pts[second as usize], pts[third as usize]) == Orientation::Ccw {
                (second, third)
            } else {
                (third, second)
            };
        let v = [0, p, q];
        b.tri.push(v);
        for k in 0..3 {
            b.tri.push([v[(k + 1) % 3], v[k], INF]);
        }
        b.twin.extend_from_slice(&[NONE; 12]);
        for e in 0..12 {
            for f in 0..12 {
                let (e32, f32) = (e as u32, f as u32);
                if b.v(e32) == b.v(next(f32)) && b.v(next(e32)) == b.v(f32) {
                    b.twin[e] = f as u32;
                }
            }
        }
        b
    }

    #[inline]
    fn is_ghost(&self, t: u32) -> bool {
        self.tri[t as usize].contains(&INF)
    }

    /// The start vertex of half-edge `e` (through the flat view: no division by 3).
    #[inline]
    fn v(&self, e: u32) -> u32 {
        self.tri.as_flattened()[e as usize]
    }

    #[inline]
    fn set(&mut self, e: u32, x: u32) {
        self.tri.as_flattened_mut()[e as usize] = x;
    }

    #[inline]
    fn link(&mut self, e: u32, f: u32) {
        self.twin[e as usize] = f;
        self.twin[f as usize] = e;
    }

    /// A random bit (xorshift).
    #[inline]
    fn rand_bit(&mut self) -> usize {
        self.seed ^= self.seed << 13;
        self.seed ^= self.seed >> 17;
        self.seed ^= self.seed << 5;
        (self.seed >> 31) as usize
    }

    /// Remembering stochastic walk from the last insertion: cross any edge that has `p`
    /// strictly on its outer side, entering a ghost only through a hull edge.
    fn locate(&mut self, p: Point2) -> Location {
        let mut t = self.last;
        if self.is_ghost(t) {
            // Step through the ghost's one finite edge into the real triangle behind it.
            for k in 0..3 {
                let e = 3 * t + k;
                if self.v(e) != INF && self.v(next(e)) != INF {
                    t = self.twin[e as usize] / 3;
                    break;
                }
            }
        }
        let mut from = NONE;
        loop {
            let corners = self.tri[t as usize];
            let q = corners.map(|v| self.pts[v as usize]);
            // All three sides at once, then one branch: which sides have `p` strictly on
            // their outer side (the entry side never has). Cheaper than a branch per test,
            // whose outcome the predictor cannot guess.
            let mut outer = 0usize;
            let mut unsure = 0usize;
            for k in 0..3 {
                let (det, bound) = orient2d_det_bound(q[k], q[NEXT[k] as usize], p);
                let entry = 3 * t + k as u32 == from;
                outer |= usize::from((det < -bound) & !entry) << k;
                // Not `<=`: an overflow makes `det` NaN, which only the exact stages settle.
                let sure = det.abs() > bound;
                unsure |= usize::from(!sure & !entry) << k;
            }
            let mut on = [false; 3];
            if unsure != 0 {
                for k in 0..3 {
                    if unsure & (1 << k) != 0 {
                        match orient2d(q[k], q[NEXT[k] as usize], p) {
                            Orientation::Cw => outer |= 1 << k,
                            Orientation::Collinear => on[k] = true,
                            Orientation::Ccw => {}
                        }
                    }
                }
            }
            if outer != 0 {
                // Of two outer sides, a random one: the stochastic walk, which always ends.
                let k = CROSS[outer][self.rand_bit()];
                let f = self.twin[(3 * t + k) as usize];
                let u = f / 3;
                if self.is_ghost(u) {
                    return Location::Face(u);
                }
                from = f;
                t = u;
                continue;
            }
            // On the lines of two edges means on their common vertex.
            return match on {
                [false, false, false] => Location::Face(t),
                [true, false, false] => Location::Edge(3 * t),
                [false, true, false] => Location::Edge(3 * t + 1),
                [false, false, true] => Location::Edge(3 * t + 2),
                [true, true, _] => Location::Vertex(self.v(3 * t + 1)),
                [false, true, true] => Location::Vertex(self.v(3 * t + 2)),
                [true, false, true] => Location::Vertex(self.v(3 * t)),
            };
        }
    }

    /// The triangles and twins built (ghosts included) and the copies met: `[copy, vertex]`
    /// in insertion ids.
    pub(super) fn finish(self) -> (A, B, Vec<[u32; 2]>) {
        (self.tri, self.twin, self.dups)
    }

    pub(super) fn insert(&mut self, v: u32) {
        let p = self.pts[v as usize];
        match self.locate(p) {
            Location::Face(t) => self.split_face(t, v),
            Location::Edge(e) => self.split_edge(e, v),
            Location::Vertex(w) => self.dups.push([v, w]),
        }
    }

    /// Splits triangle `t` (real or ghost) into three around `v`, then legalizes.
    fn split_face(&mut self, t: u32, v: u32) {
        let i = 3 * t as usize;
        let [v0, v1, v2] = self.tri[t as usize];
        let [h1, h2] = [self.twin[i + 1], self.twin[i + 2]];
        let u = self.tri.len() as u32;
        let w = u + 1;
        self.tri[t as usize][2] = v;
        self.tri.push([v1, v2, v]);
        self.tri.push([v2, v0, v]);
        self.twin.extend_from_slice(&[NONE; 6]);
        let (t3, u3, w3) = (3 * t, 3 * u, 3 * w);
        self.link(u3, h1);
        self.link(w3, h2);
        self.link(t3 + 1, u3 + 2);
        self.link(u3 + 1, w3 + 2);
        self.link(w3 + 1, t3 + 2);
        self.legalize(t3);
        self.legalize(u3);
        self.legalize(w3);
        self.set_last(t);
    }

    /// Splits the edge `e` of a real triangle (and its twin, real or ghost) at `v`.
    fn split_edge(&mut self, e: u32, v: u32) {
        let f = self.twin[e as usize];
        let (ne, pe, nf, pf) = (next(e), prev(e), next(f), prev(f));
        let a = self.v(e);
        let b = self.v(ne);
        let c = self.v(pe);
        let d = self.v(pf);
        let (hc, hd) = (self.twin[pe as usize], self.twin[pf as usize]);
        let t2 = self.tri.len() as u32;
        let u2 = t2 + 1;
        self.set(e, v);
        self.set(f, v);
        self.tri.push([a, v, c]);
        self.tri.push([b, v, d]);
        self.twin.extend_from_slice(&[NONE; 6]);
        let (t3, u3) = (3 * t2, 3 * u2);
        self.link(e, u3);
        self.link(pe, t3 + 1);
        self.link(t3, f);
        self.link(pf, u3 + 1);
        self.link(t3 + 2, hc);
        self.link(u3 + 2, hd);
        self.legalize(ne);
        self.legalize(t3 + 2);
        self.legalize(nf);
        self.legalize(u3 + 2);
        self.set_last(e / 3);
    }

    fn set_last(&mut self, t: u32) {
        self.last = t;
    }

    /// Lawson flips around the new point: `a0` is opposite it in its triangle. One of the two
    /// edges a flip exposes is tested next directly, the other waits on the stack.
    fn legalize(&mut self, a0: u32) {
        let mut a = a0;
        loop {
            let b = self.twin[a as usize];
            let (ka, kb) = ((a % 3) as usize, (b % 3) as usize);
            let (ta, tb) = (a - ka as u32, b - kb as u32);
            let (na, pa, pb) = (ta + NEXT[ka], ta + PREV[ka], tb + PREV[kb]);
            let pr = self.v(a);
            let pl = self.v(na);
            let p0 = self.v(pa);
            let p1 = self.v(pb);
            let pt = |i: u32| self.pts[i as usize];
            let flip = if p1 == INF {
                false
            } else if pl == INF {
                // Ghost (pr, ∞, p0): flipping makes (p0, pr, p1) real, valid when convex.
                orient2d(pt(p0), pt(pr), pt(p1)) == Orientation::Ccw
            } else if pr == INF {
                orient2d(pt(p1), pt(pl), pt(p0)) == Orientation::Ccw
            } else {
                inside_perturbed(pt(pr), pt(pl), pt(p0), pt(p1))
            };
            if !flip {
                match self.stack.pop() {
                    Some(x) => a = x,
                    None => return,
                }
                continue;
            }
            self.set(a, p1);
            self.set(b, p0);
            let (hpb, hpa) = (self.twin[pb as usize], self.twin[pa as usize]);
            self.link(a, hpb);
            self.link(b, hpa);
            self.link(pa, pb);
            self.stack.push(a);
            a = tb + NEXT[kb];
        }
    }
}
