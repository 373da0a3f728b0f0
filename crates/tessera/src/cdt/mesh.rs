//! The mutable triangulation under a CDT: triangles with ghosts (one per hull edge, sharing the
//! vertex at infinity), twins, a constraint label per half-edge, an outgoing half-edge per
//! vertex; point location by a stochastic walk, insertion of a point (in a triangle, on an
//! edge, outside the hull) with Lawson flips that never cross a constrained edge, and flips.
//!
//! Slot layout as in [`crate::triangulation`]: half-edge `e = 3t + k` runs from
//! `tri[t][k]` to `tri[t][(k + 1) % 3]`; a ghost `(v, u, INF)` sits outside hull edge `u → v`.
//! Removed triangles are `DEAD` and wait in `free` for reuse.

use crate::predicates::{incircle, orient2d, CircleSide, Orientation};
use crate::triangulation::{next, prev, Triangulation, NONE};
use crate::Point2;

/// The virtual vertex at infinity shared by all ghost triangles.
pub(crate) const INF: u32 = u32::MAX - 1;
/// A removed triangle's corners.
pub(crate) const DEAD: [u32; 3] = [NONE; 3];

/// Where a point lies in the mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Location {
    /// Strictly inside this real triangle.
    Face(u32),
    /// Strictly outside the hull, beyond the hull edge of this ghost.
    Outside(u32),
    /// In the interior of this half-edge (of a real triangle).
    Edge(u32),
    /// On this vertex.
    Vertex(u32),
}

/// The triangles, twins and labels of a CDT under construction or edit.
#[derive(Clone, Debug)]
pub(crate) struct Mesh {
    pub(crate) pts: Vec<Point2>,
    pub(crate) tri: Vec<[u32; 3]>,
    pub(crate) twin: Vec<u32>,
    /// Per half-edge: [`NONE`] or the label of the input segment(s) the edge lies on; both
    /// half-edges of an edge carry the same label, ghost edges none.
    pub(crate) cons: Vec<u32>,
    /// Per point: an outgoing half-edge, or [`NONE`] when the point is not a vertex (a
    /// duplicate, or removed).
    pub(crate) out: Vec<u32>,
    /// Per triangle slot: its region (0 until a refinement assigns them; [`NONE`] outside the
    /// domain). Regions are bounded by constrained edges, which no flip crosses.
    pub(crate) region: Vec<u32>,
    pub(crate) free: Vec<u32>,
    /// When set, every triangle slot written is logged here (the refinement re-examines them).
    pub(crate) log: Option<Vec<u32>>,
    last: u32,
    stack: Vec<u32>,
    seed: u32,
}

impl Mesh {
    /// The mesh of a Delaunay triangulation of `pts` (which has triangles), ghosts added.
    pub(crate) fn from_triangulation(pts: Vec<Point2>, dt: &Triangulation) -> Mesh {
        // Room for the ghosts from the start: one allocation each, no copy on growth.
        let hull = dt.hull().len();
        let mut tri = Vec::with_capacity(dt.triangles().len() + hull);
        tri.extend_from_slice(dt.triangles());
        let mut twin = Vec::with_capacity(dt.halfedges().len() + 3 * hull);
        twin.extend_from_slice(dt.halfedges());
        Mesh::from_arrays(pts, tri, twin)
    }

    /// The mesh of triangles and their twins ([`NONE`] on the hull), ghosts added.
    pub(crate) fn from_arrays(
        pts: Vec<Point2>,
        mut tri: Vec<[u32; 3]>,
        mut twin: Vec<u32>,
    ) -> Mesh {
        let real = tri.len();
        let hull = twin.iter().filter(|&&t| t == NONE).count();
        tri.reserve_exact(hull);
        twin.reserve_exact(3 * hull);
        // Ghost of hull half-edge e (u → v): (v, u, INF). Its slot 1 (u → INF) meets the slot 2
        // (INF → u) of the ghost of the hull edge ending at u.
        let mut ghost_from = vec![NONE; pts.len()];
        for e in 0..3 * real {
            if twin[e] == NONE {
                let (u, v) = (tri[e / 3][e % 3], tri[e / 3][(e + 1) % 3]);
                let g = tri.len() as u32;
                tri.push([v, u, INF]);
                twin[e] = 3 * g;
                twin.extend_from_slice(&[e as u32, NONE, NONE]);
                ghost_from[u as usize] = g;
            }
        }
        for g in real..tri.len() {
            let v = tri[g][0];
            let h = ghost_from[v as usize];
            twin[3 * g + 2] = 3 * h + 1;
            twin[3 * h as usize + 1] = 3 * g as u32 + 2;
        }
        let mut out = vec![NONE; pts.len()];
        for (e, &v) in tri.as_flattened().iter().enumerate() {
            if v != INF && out[v as usize] == NONE {
                out[v as usize] = e as u32;
            }
        }
        let cons = vec![NONE; twin.len()];
        let region = vec![0; tri.len()];
        Mesh {
            pts,
            tri,
            twin,
            cons,
            out,
            region,
            free: Vec::new(),
            log: None,
            last: 0,
            stack: Vec::new(),
            seed: 0x9e37_79b9,
        }
    }

    /// The start vertex of half-edge `e`.
    #[inline]
    pub(crate) fn v(&self, e: u32) -> u32 {
        self.tri.as_flattened()[e as usize]
    }

    #[inline]
    pub(crate) fn p(&self, v: u32) -> Point2 {
        self.pts[v as usize]
    }

    #[inline]
    pub(crate) fn is_ghost(&self, t: u32) -> bool {
        self.tri[t as usize][2] == INF
            || self.tri[t as usize][0] == INF
            || self.tri[t as usize][1] == INF
    }

    #[inline]
    pub(crate) fn is_live(&self, t: u32) -> bool {
        self.tri[t as usize][0] != NONE
    }

    #[inline]
    pub(crate) fn link(&mut self, e: u32, f: u32) {
        self.twin[e as usize] = f;
        self.twin[f as usize] = e;
    }

    /// Labels the edge of half-edge `e` (both halves).
    #[inline]
    pub(crate) fn set_cons(&mut self, e: u32, label: u32) {
        self.cons[e as usize] = label;
        let f = self.twin[e as usize];
        self.cons[f as usize] = label;
    }

    /// Points every finite corner of triangle `t` at its half-edge there.
    #[inline]
    pub(crate) fn touch(&mut self, t: u32) {
        if let Some(log) = &mut self.log {
            log.push(t);
        }
        for k in 0..3 {
            let v = self.tri[t as usize][k];
            if v != INF {
                self.out[v as usize] = 3 * t + k as u32;
            }
        }
    }

    /// A fresh triangle slot (a freed one first) holding `v` in `region`, its twins and labels
    /// unset.
    pub(crate) fn alloc(&mut self, v: [u32; 3], region: u32) -> u32 {
        if let Some(t) = self.free.pop() {
            self.tri[t as usize] = v;
            self.region[t as usize] = region;
            for k in 0..3 {
                self.twin[3 * t as usize + k] = NONE;
                self.cons[3 * t as usize + k] = NONE;
            }
            t
        } else {
            let t = self.tri.len() as u32;
            self.tri.push(v);
            self.region.push(region);
            self.twin.extend_from_slice(&[NONE; 3]);
            self.cons.extend_from_slice(&[NONE; 3]);
            t
        }
    }

    pub(crate) fn kill(&mut self, t: u32) {
        self.tri[t as usize] = DEAD;
        self.free.push(t);
    }

    /// Adds a point (not yet a vertex) and returns its index.
    pub(crate) fn push_point(&mut self, p: Point2) -> u32 {
        self.pts.push(p);
        self.out.push(NONE);
        (self.pts.len() - 1) as u32
    }

    /// The outgoing half-edges of vertex `a`, counter-clockwise (ghost triangles included).
    pub(crate) fn star(&self, a: u32) -> Star<'_> {
        let first = self.out[a as usize];
        Star {
            mesh: self,
            first,
            e: first,
            done: first == NONE,
        }
    }

    fn rand_bit(&mut self) -> usize {
        self.seed ^= self.seed << 13;
        self.seed ^= self.seed >> 17;
        self.seed ^= self.seed << 5;
        (self.seed >> 31) as usize
    }

    /// A real triangle to start walks from: the last one touched, else any live one.
    fn start(&self) -> u32 {
        let t = self.last;
        if (t as usize) < self.tri.len() && self.is_live(t) && !self.is_ghost(t) {
            return t;
        }
        (0..self.tri.len() as u32)
            .find(|&t| self.is_live(t) && !self.is_ghost(t))
            .unwrap_or(0)
    }

    /// Locates `p` by a stochastic walk from `hint` (a triangle) or the last insertion:
    /// crosses any edge that has `p` strictly on its outer side.
    pub(crate) fn locate(&mut self, p: Point2, hint: Option<u32>) -> Location {
        let mut t = match hint {
            Some(t) if self.is_live(t) && !self.is_ghost(t) => t,
            Some(t) if self.is_live(t) => {
                let k = (0..3)
                    .find(|&k| self.tri[t as usize][k] == INF)
                    .unwrap_or(2);
                // The ghost's finite edge is opposite its INF corner.
                self.twin[3 * t as usize + (k + 1) % 3] / 3
            }
            _ => self.start(),
        };
        let mut from = NONE;
        loop {
            let q = self.tri[t as usize].map(|v| self.p(v));
            let mut outer = [false; 3];
            let mut on = [false; 3];
            for k in 0..3 {
                if 3 * t + k as u32 == from {
                    continue;
                }
                match orient2d(q[k], q[(k + 1) % 3], p) {
                    Orientation::Cw => outer[k] = true,
                    Orientation::Collinear => on[k] = true,
                    Orientation::Ccw => {}
                }
            }
            let n = outer.iter().filter(|&&o| o).count();
            if n > 0 {
                let pick = if n == 2 { self.rand_bit() } else { 0 };
                let k = (0..3).filter(|&k| outer[k]).nth(pick).unwrap_or(0);
                let f = self.twin[3 * t as usize + k];
                let u = f / 3;
                if self.is_ghost(u) {
                    return Location::Outside(u);
                }
                from = f;
                t = u;
                continue;
            }
            self.last = t;
            return match on {
                [false, false, false] => Location::Face(t),
                [true, false, false] => Location::Edge(3 * t),
                [false, true, false] => Location::Edge(3 * t + 1),
                [false, false, true] => Location::Edge(3 * t + 2),
                [true, true, _] => Location::Vertex(self.tri[t as usize][1]),
                [false, true, true] => Location::Vertex(self.tri[t as usize][2]),
                [true, false, true] => Location::Vertex(self.tri[t as usize][0]),
            };
        }
    }

    /// Makes point `v` (pushed, not yet a vertex) a vertex where `loc` says, restoring the
    /// constrained Delaunay property. An edge it splits keeps its label on both halves.
    pub(crate) fn insert_at(&mut self, v: u32, loc: Location) {
        match loc {
            Location::Face(t) => self.split_face(t, v),
            Location::Edge(e) => self.split_edge(e, v),
            Location::Outside(g) => self.extend_hull(g, v),
            Location::Vertex(_) => {}
        }
    }

    /// Splits real triangle `t` into three around `v`.
    fn split_face(&mut self, t: u32, v: u32) {
        let [v0, v1, v2] = self.tri[t as usize];
        let t3 = 3 * t;
        let (h1, h2) = (self.twin[t3 as usize + 1], self.twin[t3 as usize + 2]);
        let (c1, c2) = (self.cons[t3 as usize + 1], self.cons[t3 as usize + 2]);
        self.tri[t as usize][2] = v;
        self.cons[t3 as usize + 1] = NONE;
        self.cons[t3 as usize + 2] = NONE;
        let r = self.region[t as usize];
        let u = self.alloc([v1, v2, v], r);
        let w = self.alloc([v2, v0, v], r);
        let (u3, w3) = (3 * u, 3 * w);
        self.link(u3, h1);
        self.cons[u3 as usize] = c1;
        self.link(w3, h2);
        self.cons[w3 as usize] = c2;
        self.link(t3 + 1, u3 + 2);
        self.link(u3 + 1, w3 + 2);
        self.link(w3 + 1, t3 + 2);
        for x in [t, u, w] {
            self.touch(x);
        }
        self.legalize_from(&[t3, u3, w3]);
        self.last = t;
    }

    /// Splits the edge of half-edge `e` (in a real triangle; its twin real or ghost) at `v`.
    fn split_edge(&mut self, e: u32, v: u32) {
        let f = self.twin[e as usize];
        let (ne, pe, nf, pf) = (next(e), prev(e), next(f), prev(f));
        let (a, b, c, d) = (self.v(e), self.v(ne), self.v(pe), self.v(pf));
        let (hc, hd) = (self.twin[pe as usize], self.twin[pf as usize]);
        let (cc, cd) = (self.cons[pe as usize], self.cons[pf as usize]);
        let label = self.cons[e as usize];
        self.tri.as_flattened_mut()[e as usize] = v;
        self.tri.as_flattened_mut()[f as usize] = v;
        let (re, rf) = (self.region[(e / 3) as usize], self.region[(f / 3) as usize]);
        let t2 = self.alloc([a, v, c], re);
        let u2 = self.alloc([b, v, d], rf);
        let (t3, u3) = (3 * t2, 3 * u2);
        self.link(e, u3);
        self.link(pe, t3 + 1);
        self.link(t3, f);
        self.link(pf, u3 + 1);
        self.link(t3 + 2, hc);
        self.link(u3 + 2, hd);
        self.cons[pe as usize] = NONE;
        self.cons[pf as usize] = NONE;
        self.cons[t3 as usize + 2] = cc;
        self.cons[u3 as usize + 2] = cd;
        for h in [e, u3, t3, f] {
            self.cons[h as usize] = label;
        }
        for x in [e / 3, f / 3, t2, u2] {
            self.touch(x);
        }
        let mut todo = vec![ne, t3 + 2];
        if d != INF {
            todo.extend([nf, u3 + 2]);
        }
        self.legalize_from(&todo);
        self.last = e / 3;
    }

    /// Adds `v`, strictly outside the hull beyond ghost `g`'s edge: every hull edge that has
    /// `v` strictly outside becomes a triangle with `v`, two new ghosts close the hull.
    fn extend_hull(&mut self, g: u32, v: u32) {
        let p = self.p(v);
        let visible = |m: &Mesh, g: u32| {
            let [x, y, _] = m.tri[g as usize];
            // Ghost (x, y, INF) sits outside hull edge y → x.
            orient2d(m.p(y), m.p(x), p) == Orientation::Cw
        };
        // Ghost (x, y, INF): slot 1 (y → INF) meets the ghost before (the hull edge into y),
        // slot 2 (INF → x) the ghost after.
        let mut first = g;
        loop {
            let before = self.twin[3 * first as usize + 1] / 3;
            if before == g || !visible(self, before) {
                break;
            }
            first = before;
        }
        let mut last = g;
        loop {
            let after = self.twin[3 * last as usize + 2] / 3;
            if after == first || !visible(self, after) {
                break;
            }
            last = after;
        }
        let before = self.twin[3 * first as usize + 1];
        let after = self.twin[3 * last as usize + 2];
        let u0 = self.tri[first as usize][1];
        let wk = self.tri[last as usize][0];
        let mut chain = Vec::new();
        let mut t = first;
        loop {
            self.tri[t as usize][2] = v;
            self.region[t as usize] = 0;
            chain.push(t);
            if t == last {
                break;
            }
            t = self.twin[3 * t as usize + 2] / 3;
        }
        let ga = self.alloc([v, u0, INF], NONE);
        let gb = self.alloc([wk, v, INF], NONE);
        self.link(3 * ga, 3 * first + 1);
        self.link(3 * ga + 1, before);
        self.link(3 * gb, 3 * last + 2);
        self.link(3 * gb + 2, after);
        self.link(3 * ga + 2, 3 * gb + 1);
        for &t in &chain {
            self.touch(t);
        }
        self.touch(ga);
        self.touch(gb);
        let todo: Vec<u32> = chain.iter().map(|&t| 3 * t).collect();
        self.legalize_from(&todo);
        self.last = chain[0];
    }

    /// Flips the edge of half-edge `e` (both triangles real, their union convex): the
    /// quadrilateral `a, d, b, c` (`e = a → b`, `c` and `d` the far corners) becomes `(c, a, d)`
    /// in `e`'s slot and `(d, b, c)` in its twin's. Returns the four outer half-edges
    /// `[c → a, a → d, d → b, b → c]`; the middle two are opposite `c`.
    pub(crate) fn flip(&mut self, e: u32) -> [u32; 4] {
        let f = self.twin[e as usize];
        let (n1, p1, n2, p2) = (next(e), prev(e), next(f), prev(f));
        let (a, b, c, d) = (self.v(e), self.v(n1), self.v(p1), self.v(p2));
        let ext = |m: &Mesh, h: u32| (m.twin[h as usize], m.cons[h as usize]);
        let (h_ca, h_ad, h_db, h_bc) = (ext(self, p1), ext(self, n2), ext(self, p2), ext(self, n1));
        let (t1, t2) = (e / 3, f / 3);
        // Write the corners so that e = c → a, next(e) = a → d, prev(e) = d → c and
        // f = d → b, next(f) = b → c, prev(f) = c → d.
        let flat = self.tri.as_flattened_mut();
        flat[e as usize] = c;
        flat[n1 as usize] = a;
        flat[p1 as usize] = d;
        flat[f as usize] = d;
        flat[n2 as usize] = b;
        flat[p2 as usize] = c;
        for (slot, (h, lab)) in [(e, h_ca), (n1, h_ad), (f, h_db), (n2, h_bc)] {
            self.link(slot, h);
            self.cons[slot as usize] = lab;
        }
        self.link(p1, p2);
        self.cons[p1 as usize] = NONE;
        self.cons[p2 as usize] = NONE;
        self.touch(t1);
        self.touch(t2);
        [e, n1, f, n2]
    }

    /// Should the edge of half-edge `a` be flipped: unconstrained, between two real
    /// triangles, the far corner strictly inside the circle of `a`'s triangle?
    #[inline]
    fn illegal(&self, a: u32) -> bool {
        if self.cons[a as usize] != NONE {
            return false;
        }
        let b = self.twin[a as usize];
        let (t1, t2) = (a / 3, b / 3);
        if self.is_ghost(t1) || self.is_ghost(t2) {
            return false;
        }
        let (x, y, z, w) = (self.v(a), self.v(next(a)), self.v(prev(a)), self.v(prev(b)));
        incircle(self.p(x), self.p(y), self.p(z), self.p(w)) == CircleSide::Inside
    }

    /// Lawson flips from the given half-edges, each opposite the new point in its triangle.
    fn legalize_from(&mut self, edges: &[u32]) {
        let mut stack = std::mem::take(&mut self.stack);
        stack.clear();
        stack.extend_from_slice(edges);
        while let Some(a) = stack.pop() {
            if self.illegal(a) {
                // The new point is `prev(a)`'s start: c of the flip.
                let [_, x, y, _] = self.flip(a);
                stack.push(x);
                stack.push(y);
            }
        }
        self.stack = stack;
    }

    /// Restores the Delaunay property by flips from the given half-edges (any edges, after a
    /// retriangulation or an unconstraining): flips until no edge on the stack is illegal.
    pub(crate) fn legalize_edges(&mut self, edges: &[u32]) {
        let mut stack = std::mem::take(&mut self.stack);
        stack.clear();
        stack.extend_from_slice(edges);
        while let Some(a) = stack.pop() {
            if !self.is_live(a / 3) {
                continue;
            }
            if self.illegal(a) {
                // The four outer edges of the new pair may have become illegal.
                stack.extend(self.flip(a));
            }
        }
        self.stack = stack;
    }

    /// The triangle a walk should start from for a point near vertex `v`.
    pub(crate) fn near(&self, v: u32) -> Option<u32> {
        let e = self.out[v as usize];
        (e != NONE).then_some(e / 3)
    }
}

/// The outgoing half-edges of a vertex, counter-clockwise.
pub(crate) struct Star<'a> {
    mesh: &'a Mesh,
    first: u32,
    e: u32,
    done: bool,
}

impl Iterator for Star<'_> {
    type Item = u32;
    fn next(&mut self) -> Option<u32> {
        if self.done {
            return None;
        }
        let e = self.e;
        let back = self.mesh.twin[prev(e) as usize];
        self.e = back;
        if back == self.first || back == NONE {
            self.done = true;
        }
        Some(e)
    }
}
