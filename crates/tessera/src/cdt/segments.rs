//! Inserting a segment into the mesh: walk from one end along it; an edge along the segment is
//! labelled; a vertex on it splits it there; a constrained edge across it is split at the
//! (rounded) crossing, a Steiner vertex, and both pieces of both go back on the work list;
//! otherwise the triangles it crosses are removed and the two pseudo-polygons on either side
//! are re-triangulated (Anglada's recursion: each base edge takes the chain vertex whose circle
//! holds no other), the segment being an edge of both.

use super::mesh::{Location, Mesh, INF};
use crate::hash::FastMap;
use crate::predicates::{dot_sign, incircle, orient2d, CircleSide, Orientation};
use crate::triangulation::{next, prev, NONE};
use std::cmp::Ordering;

/// How the segment from vertex `a` toward `b` leaves `a`.
enum Leave {
    /// Along the edge of this half-edge `a → v` (`v` on the segment).
    Along(u32),
    /// Through the interior of this half-edge `p → q` of the triangle `(a, p, q)`.
    Through(u32),
}

/// What the walk from `a` along the segment met.
enum Walk {
    /// It reached vertex `c` (the far end or a vertex on the segment) after crossing the
    /// edges listed (in order), with the chains on its left and right.
    Reached { c: u32 },
    /// It met this constrained half-edge, crossing it in its interior.
    Blocked(u32),
}

/// A crossing found while inserting a segment: the caller splits both at a Steiner point.
pub(crate) struct Crossing {
    /// The constrained half-edge crossed, `p → q`.
    pub(crate) edge: u32,
}

/// Scratch storage reused across segment insertions.
#[derive(Default)]
pub(crate) struct Scratch {
    crossed: Vec<u32>,
    left: Vec<u32>,
    right: Vec<u32>,
    fill: Vec<[u32; 3]>,
    stack: Vec<(u32, u32, usize, usize)>,
    boundary: FastMap<u64, (u32, u32)>,
    region: crate::hash::FastSet<u32>,
    made: FastMap<u64, u32>,
    /// Labels of constrained edges inside a replaced region.
    inside: FastMap<u64, u32>,
    slots: Vec<u32>,
}

#[inline]
fn key(u: u32, v: u32) -> u64 {
    (u64::from(u) << 32) | u64::from(v)
}

impl Mesh {
    fn leave(&self, a: u32, b: u32) -> Option<Leave> {
        // Most segments are edges already (polygon rings): found without a predicate.
        if let Some(e) = self.star(a).find(|&e| self.v(next(e)) == b) {
            return Some(Leave::Along(e));
        }
        let (pa, pb) = (self.p(a), self.p(b));
        for e in self.star(a) {
            let (p, q) = (self.v(next(e)), self.v(prev(e)));
            if p == INF {
                continue;
            }
            let pp = self.p(p);
            let op = orient2d(pa, pp, pb);
            if op == Orientation::Collinear && dot_sign(pa, pp, pa, pb) == Ordering::Greater {
                return Some(Leave::Along(e));
            }
            if q != INF && op == Orientation::Ccw && orient2d(pa, self.p(q), pb) == Orientation::Cw
            {
                return Some(Leave::Through(next(e)));
            }
        }
        None
    }

    /// Walks from `a` toward `b` starting across half-edge `f`; fills the scratch lists.
    fn walk(&self, a: u32, b: u32, mut f: u32, s: &mut Scratch) -> Walk {
        let (pa, pb) = (self.p(a), self.p(b));
        s.crossed.clear();
        s.left.clear();
        s.right.clear();
        s.right.push(self.v(f));
        s.left.push(self.v(next(f)));
        loop {
            if self.cons[f as usize] != NONE {
                return Walk::Blocked(f);
            }
            s.crossed.push(f);
            let g = self.twin[f as usize];
            let w = self.v(prev(g));
            if w == b {
                return Walk::Reached { c: b };
            }
            match orient2d(pa, pb, self.p(w)) {
                Orientation::Collinear => return Walk::Reached { c: w },
                Orientation::Ccw => {
                    s.left.push(w);
                    f = next(g);
                }
                Orientation::Cw => {
                    s.right.push(w);
                    f = prev(g);
                }
            }
        }
    }

    /// The vertices on the segment from `a` to `b` in order, `a` and `b` included, as far as
    /// the walk gets before a constrained edge across it (then `b` follows directly): the
    /// pieces the segment is split into, found before anything is inserted.
    pub(crate) fn chain(&self, a: u32, b: u32, s: &mut Scratch, out: &mut Vec<u32>) {
        out.clear();
        out.push(a);
        let mut cur = a;
        while cur != b {
            let c = match self.leave(cur, b) {
                Some(Leave::Along(e)) => self.v(next(e)),
                Some(Leave::Through(f)) => match self.walk(cur, b, f, s) {
                    Walk::Reached { c } => c,
                    Walk::Blocked(_) => b,
                },
                None => b,
            };
            out.push(c);
            cur = c;
        }
    }

    /// Inserts the segment between vertices `a` and `b` with `label`, up to the first vertex on
    /// it or the first constrained edge across it. Returns the vertex reached (`b`, or one
    /// between), or the crossing to split.
    pub(crate) fn insert_piece(
        &mut self,
        a: u32,
        b: u32,
        label: u32,
        merge: &mut impl FnMut(u32, u32) -> u32,
        s: &mut Scratch,
    ) -> Result<u32, Crossing> {
        // A segment between two vertices always leaves its first end inside the hull; `NONE`
        // reports a mesh that says otherwise.
        let Some(leave) = self.leave(a, b) else {
            return Err(Crossing { edge: NONE });
        };
        let f = match leave {
            Leave::Along(e) => {
                let old = self.cons[e as usize];
                let lab = if old == NONE || old == label {
                    label
                } else {
                    merge(old, label)
                };
                self.set_cons(e, lab);
                return Ok(self.v(next(e)));
            }
            Leave::Through(f) => f,
        };
        let c = match self.walk(a, b, f, s) {
            Walk::Blocked(edge) => return Err(Crossing { edge }),
            Walk::Reached { c } => c,
        };
        self.retriangulate(a, c, label, s);
        Ok(c)
    }

    /// Replaces the triangles crossed by the segment `a → c` (listed in the scratch) by the
    /// CDTs of the two pseudo-polygons on its sides; the segment becomes an edge with `label`.
    fn retriangulate(&mut self, a: u32, c: u32, label: u32, s: &mut Scratch) {
        // The cavity: the triangle before each crossed edge, and the last one after.
        s.slots.clear();
        for &f in &s.crossed {
            s.slots.push(f / 3);
        }
        let last = self.twin[*s.crossed.last().unwrap_or(&0) as usize] / 3;
        s.slots.push(last);
        s.fill.clear();
        let left = std::mem::take(&mut s.left);
        let mut right = std::mem::take(&mut s.right);
        right.reverse();
        self.fill(a, c, &left, s);
        self.fill(c, a, &right, s);
        s.left = left;
        s.right = right;
        let slots = std::mem::take(&mut s.slots);
        let fill = std::mem::take(&mut s.fill);
        self.replace(&slots, &fill, Some((a, c, label)), s);
        s.slots = slots;
        s.fill = fill;
    }

    /// Replaces the triangles in `slots` (a region whose boundary half-edges keep their
    /// outside twins and labels) by `fill` (as many or fewer triangles over the same boundary;
    /// spare slots are freed). The edge `inner` `(a, c, label)`, if given, gets the label.
    pub(crate) fn replace(
        &mut self,
        slots: &[u32],
        fill: &[[u32; 3]],
        inner: Option<(u32, u32, u32)>,
        s: &mut Scratch,
    ) {
        s.region.clear();
        s.region.extend(slots.iter().copied());
        // The boundary half-edges, by their ends, with their outside twins and labels.
        s.boundary.clear();
        s.inside.clear();
        for &t in slots {
            for k in 0..3 {
                let h = 3 * t + k;
                let g = self.twin[h as usize];
                let (u, v) = (self.v(h), self.v(next(h)));
                if !s.region.contains(&(g / 3)) {
                    s.boundary.insert(key(u, v), (g, self.cons[h as usize]));
                } else if self.cons[h as usize] != NONE {
                    // A constrained edge with the region on both sides: a segment passing
                    // around a vertex crosses every triangle of its star but this edge (a
                    // slit in the cavity, walked on both sides, made again by the fill).
                    s.inside.insert(key(u, v), self.cons[h as usize]);
                }
            }
        }
        debug_assert!(fill.len() <= slots.len());
        s.made.clear();
        for (i, &t) in slots.iter().enumerate().take(fill.len()) {
            self.tri[t as usize] = fill[i];
            for k in 0..3 {
                let h = 3 * t + k;
                let (u, v) = (self.v(h), self.v(next(h)));
                s.made.insert(key(u, v), h);
            }
        }
        for &t in &slots[fill.len()..] {
            self.kill(t);
        }
        for &t in &slots[..fill.len()] {
            for k in 0..3 {
                let h = 3 * t + k;
                let (u, v) = (self.v(h), self.v(next(h)));
                if let Some(&g) = s.made.get(&key(v, u)) {
                    self.twin[h as usize] = g;
                    let lab = match inner {
                        Some((a, c, label)) if (u, v) == (a, c) || (u, v) == (c, a) => label,
                        _ => s.inside.get(&key(u, v)).copied().unwrap_or(NONE),
                    };
                    self.cons[h as usize] = lab;
                } else if let Some(&(g, lab)) = s.boundary.get(&key(u, v)) {
                    self.link(h, g);
                    self.cons[h as usize] = lab;
                }
            }
            self.touch(t);
        }
    }

    /// Triangulates the pseudo-polygon `x, y, chain[m−1], …, chain[0]` (counter-clockwise; the
    /// chain lies left of `x → y`, listed from `x`'s end), pushing triangles onto the scratch.
    fn fill(&self, x: u32, y: u32, chain: &[u32], s: &mut Scratch) {
        s.stack.clear();
        s.stack.push((x, y, 0, chain.len()));
        while let Some((x, y, lo, hi)) = s.stack.pop() {
            if lo >= hi {
                continue;
            }
            let (px, py) = (self.p(x), self.p(y));
            let mut c = lo;
            for i in lo + 1..hi {
                if incircle(px, py, self.p(chain[c]), self.p(chain[i])) == CircleSide::Inside {
                    c = i;
                }
            }
            let v = chain[c];
            s.fill.push([x, y, v]);
            s.stack.push((x, v, lo, c));
            s.stack.push((v, y, c + 1, hi));
        }
    }

    /// Removes the label of the constrained edge of half-edge `e`, then restores the Delaunay
    /// property around it.
    pub(crate) fn unconstrain(&mut self, e: u32) {
        self.set_cons(e, NONE);
        self.legalize_edges(&[e]);
    }

    /// Locates `p` near triangle `hint` and makes it a vertex; returns the vertex (an
    /// existing one when `p` is one).
    pub(crate) fn insert_point(&mut self, p: crate::Point2, hint: Option<u32>) -> u32 {
        let loc = self.locate(p, hint);
        if let Location::Vertex(w) = loc {
            return w;
        }
        let v = self.push_point(p);
        self.insert_at(v, loc);
        v
    }
}
