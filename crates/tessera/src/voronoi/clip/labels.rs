//! Clipping one cell exactly: its lines and vertices as labels, every decision a predicate
//! on the labels (see the module docs of `clip`).

use crate::predicates::{line_side, point_side, unit_scale, Line};
use crate::triangulation::NONE;
use crate::voronoi::diagram::{Neighbour, Voronoi};
use crate::Point2;
use std::cmp::Ordering;
/// A line of a clipped cell: a region edge `i → j` (inside on the left) or the bisector of the
/// cell's site and neighbour `q` (inside: nearer the site).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) enum L {
    Clip(u32, u32),
    Bis(u32),
}

impl L {
    /// The same line whatever its direction.
    pub(super) fn key(self) -> L {
        match self {
            L::Clip(i, j) if i > j => L::Clip(j, i),
            other => other,
        }
    }
}

/// A vertex label: a region point, or where two lines meet (incoming, outgoing when created).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) enum V {
    Corner(u32),
    Meet(L, L),
}

/// A point's canonical identity, which fixes its coordinates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) enum Key {
    /// A Voronoi vertex.
    Vertex(u32),
    /// A region point.
    Corner(u32),
    /// The bisector of sites `a < b` crossing the region line through points `i < j`.
    Cross(u32, u32, u32, u32),
}

/// A convex polygon of labels: edge `e[k]` runs from `v[k]` to `v[k + 1]`.
#[derive(Clone, Debug, Default)]
pub(super) struct Poly {
    pub(super) v: Vec<V>,
    pub(super) e: Vec<L>,
}

/// Clips the cell of one site.
pub(super) struct Clipper<'a> {
    pub(super) vor: &'a Voronoi,
    pub(super) region: &'a [Point2],
    pub(super) site: u32,
    pub(super) star: Vec<Neighbour>,
    pub(super) sides: Vec<Ordering>,
    pub(super) scratch: Poly,
}

impl<'a> Clipper<'a> {
    pub(super) fn new(vor: &'a Voronoi, region: &'a [Point2]) -> Clipper<'a> {
        Clipper {
            vor,
            region,
            site: 0,
            star: Vec::new(),
            sides: Vec::new(),
            scratch: Poly::default(),
        }
    }

    /// Clip the cell of `s` next; `from` is a half-edge leaving it (or [`NONE`]).
    pub(super) fn set_site(&mut self, s: u32, from: u32) {
        self.site = s;
        let mut star = std::mem::take(&mut self.star);
        self.vor.star(s, from, &mut star);
        self.star = star;
    }

    pub(super) fn line(&self, l: L) -> Line {
        match l {
            L::Clip(i, j) => Line::Through(self.region[i as usize], self.region[j as usize]),
            L::Bis(q) => Line::Bisector(
                self.vor.points[self.site as usize],
                self.vor.points[q as usize],
            ),
        }
    }

    pub(super) fn side(&self, v: V, l: L) -> Ordering {
        match v {
            V::Corner(i) => point_side(self.region[i as usize], self.line(l)),
            V::Meet(a, b) => line_side(self.line(a), self.line(b), self.line(l)),
        }
    }

    /// Clips `poly` to the positive side of `l`. Returns false when nothing is left, not even
    /// a touching point.
    pub(super) fn clip(&mut self, poly: &mut Poly, l: L) -> bool {
        self.sides.clear();
        for k in 0..poly.v.len() {
            let s = self.side(poly.v[k], l);
            self.sides.push(s);
        }
        if !self.sides.contains(&Ordering::Less) {
            return true;
        }
        if !self.sides.contains(&Ordering::Greater) {
            let touching = self.sides.contains(&Ordering::Equal);
            poly.v.clear();
            poly.e.clear();
            return touching;
        }
        let out = &mut self.scratch;
        out.v.clear();
        out.e.clear();
        let m = poly.v.len();
        for k in 0..m {
            let next = self.sides[(k + 1) % m];
            match self.sides[k] {
                Ordering::Greater => {
                    out.v.push(poly.v[k]);
                    out.e.push(poly.e[k]);
                    if next == Ordering::Less {
                        out.v.push(V::Meet(poly.e[k], l));
                        out.e.push(l);
                    }
                }
                Ordering::Equal => {
                    out.v.push(poly.v[k]);
                    out.e
                        .push(if next == Ordering::Less { l } else { poly.e[k] });
                }
                Ordering::Less => {
                    if next == Ordering::Greater {
                        out.v.push(V::Meet(l, poly.e[k]));
                        out.e.push(poly.e[k]);
                    }
                }
            }
        }
        std::mem::swap(poly, out);
        true
    }

    /// Clips `poly` by every bisector of the site; false when the cell misses it.
    pub(super) fn clip_cell(&mut self, poly: &mut Poly) -> bool {
        for k in 0..self.star.len() {
            let q = self.star[k].site;
            if !self.clip(poly, L::Bis(q)) {
                return false;
            }
        }
        true
    }

    /// Is the circumcentre of Voronoi vertex `c` on line `l`?
    pub(super) fn vertex_on(&self, c: u32, l: Line) -> bool {
        let t = self.vor.tri.triangles()[self.vor.triangle_of_vertex(c) as usize];
        let [a, b, d] = t.map(|i| self.vor.points[i as usize]);
        line_side(Line::Bisector(a, b), Line::Bisector(a, d), l) == Ordering::Equal
    }

    pub(super) fn neighbour(&self, q: u32) -> Option<Neighbour> {
        self.star.iter().find(|n| n.site == q).copied()
    }

    /// The canonical key of the vertex between edges `inc` and `out` (label `v`).
    pub(super) fn key(&self, v: V, inc: L, out: L) -> Key {
        let t = self.vor.tri.triangles();
        match (inc, out) {
            (L::Bis(q), L::Bis(_)) => {
                // Between the edges of neighbours q and r (counter-clockwise): the circumcentre
                // of the Delaunay triangle of s → q.
                if let Some(n) = self.neighbour(q).filter(|n| n.out != NONE) {
                    return Key::Vertex(self.vor.vertex_of_triangle(n.out / 3));
                }
                self.fallback(v)
            }
            (L::Clip(..), L::Clip(..)) => {
                let V::Corner(i) = v else {
                    return self.fallback(v);
                };
                let p = self.region[i as usize];
                let s = self.vor.points[self.site as usize];
                let on = |q: u32| {
                    point_side(p, Line::Bisector(s, self.vor.points[q as usize])) == Ordering::Equal
                };
                for n in self.star.iter().filter(|n| n.out != NONE) {
                    let third = t[n.out as usize / 3][(n.out as usize % 3 + 2) % 3];
                    if on(n.site) && on(third) {
                        return Key::Vertex(self.vor.vertex_of_triangle(n.out / 3));
                    }
                }
                Key::Corner(i)
            }
            (L::Bis(q), L::Clip(i, j)) | (L::Clip(i, j), L::Bis(q)) => {
                let line = Line::Through(self.region[i as usize], self.region[j as usize]);
                if let Some(n) = self.neighbour(q) {
                    for e in [n.out, n.back] {
                        if e != NONE {
                            let c = self.vor.vertex_of_triangle(e / 3);
                            if self.vertex_on(c, line) {
                                return Key::Vertex(c);
                            }
                        }
                    }
                }
                let bis = self.line(L::Bis(q));
                for k in [i, j] {
                    if point_side(self.region[k as usize], bis) == Ordering::Equal {
                        return Key::Corner(k);
                    }
                }
                let (a, b) = (self.site.min(q), self.site.max(q));
                Key::Cross(a, b, i.min(j), i.max(j))
            }
        }
    }

    /// Never reached for consistent input; a key that at least has the right coordinates.
    pub(super) fn fallback(&self, v: V) -> Key {
        match v {
            V::Corner(i) => Key::Corner(i),
            V::Meet(L::Bis(q), L::Clip(i, j)) | V::Meet(L::Clip(i, j), L::Bis(q)) => {
                Key::Cross(self.site.min(q), self.site.max(q), i.min(j), i.max(j))
            }
            V::Meet(..) => Key::Corner(0),
        }
    }

    /// The keys of a clipped polygon's vertices with the line leaving each, consecutive
    /// repeats removed.
    pub(super) fn keyed(&self, poly: &Poly) -> Vec<(Key, L)> {
        let m = poly.v.len();
        let mut out: Vec<(Key, L)> = Vec::with_capacity(m);
        for k in 0..m {
            let inc = poly.e[(k + m - 1) % m];
            let key = self.key(poly.v[k], inc, poly.e[k]);
            // A run of vertices with one key is one vertex, left along the run's last line.
            match out.last_mut() {
                Some(last) if last.0 == key => last.1 = poly.e[k],
                _ => out.push((key, poly.e[k])),
            }
        }
        while out.len() > 1 && out.first().map(|f| f.0) == out.last().map(|l| l.0) {
            out.pop();
        }
        out
    }
}

/// Where the bisector of `a` and `b` crosses the line `u v` (rounded; symmetric in `a`, `b`).
/// The point is `u + t (v − u)` with `t = ((a − u)·d + (b − u)·d) / (2 (v − u)·d)`, `d = b − a`.
/// Differences of subnormal numbers are exact, and power-of-two scalings (exact) keep every
/// product in range; near the ends of the range the differences are halved first (uniformly,
/// so `t` is unchanged); components too far apart for floats take the exact quotient. The
/// same `t` comes out at 1e±300 as at 1.
pub(super) fn cross_point(a: Point2, b: Point2, u: Point2, v: Point2) -> Point2 {
    let big = |p: Point2| p[0].abs().max(p[1].abs());
    // Halved (uniformly within each group: `t` is a ratio in both) only where a difference
    // could overflow, as halving would round subnormal coordinates.
    let halve = |ps: &[Point2]| {
        if ps.iter().any(|&p| big(p) > f64::MAX / 4.0) {
            0.5
        } else {
            1.0
        }
    };
    let (kd, k) = (halve(&[a, b]), halve(&[a, b, u, v]));
    let sub = |p: Point2, q: Point2, k: f64| [p[0] * k - q[0] * k, p[1] * k - q[1] * k];
    let (p, q, d, e) = (sub(a, u, k), sub(b, u, k), sub(b, a, kd), sub(v, u, k));
    let [d1, d2] = unit_scale(big(d));
    let [w1, w2] = unit_scale(big(p).max(big(q)).max(big(e)));
    let d = d.map(|x| x * d1 * d2);
    let (ps, qs, es) = (
        p.map(|x| x * w1 * w2),
        q.map(|x| x * w1 * w2),
        e.map(|x| x * w1 * w2),
    );
    // Every non-zero scaled component at least 2^-300 of its vector's largest: no product
    // underflows. Otherwise (components over 300 binary orders apart) the exact quotient.
    let fine = |x: Point2| x.iter().all(|&c| c == 0.0 || c.abs() >= 1e-90);
    let t = if fine(d) && fine(ps) && fine(qs) && fine(es) {
        let dot = |x: Point2| x[0] * d[0] + x[1] * d[1];
        (dot(ps) + dot(qs)) * 0.5 / dot(es)
    } else {
        crate::predicates::cross_parameter(a, b, u, v)
    };
    let back = 1.0 / k;
    [u[0] + back * (t * e[0]), u[1] + back * (t * e[1])]
}
