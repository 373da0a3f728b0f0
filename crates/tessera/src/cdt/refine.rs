//! Quality meshes: Ruppert's Delaunay refinement of a CDT, with Chew's and Üngör's choices
//! where they help.
//!
//! * The **domain** is what segments enclose: the faces of the CDT (triangles joined across
//!   unconstrained edges) less those reachable from an unconstrained hull edge (the
//!   concavities, as Triangle eats them; [`Quality::keep_convex_hull`] keeps them and makes
//!   the hull a boundary) and less the faces of hole seeds. Each face takes the region of the
//!   seed inside it (attribute and area bound).
//! * **Encroached subsegments first**: a boundary piece with a vertex inside its diametral
//!   lens is split; a piece that meets another at one end is split on a circle of
//!   power-of-two radius around that end (Ruppert's concentric shells), so that pieces meeting
//!   at a small input angle are cut at the same distances and do not encroach on each other
//!   for ever.
//! * **Then the worst triangle** (the smallest angle below the bound, or an area above the
//!   region's bound): its off-centre (the circumcentre, or closer to the shortest edge where
//!   that already meets the bound) is inserted, unless it lies beyond a segment or would
//!   encroach on one, which is split instead.
//! * A triangle whose smallest angle lies between two constrained edges is forced by the input
//!   (a small input angle), and so is one across such an angle whose shortest edge joins two
//!   boundary points on one shell around the apex (Shewchuk's rule in Triangle: splitting it
//!   would only move the wedge towards the apex for ever): they are left and counted in the
//!   report.
//! * Boundary pieces are cut on power-of-two shells around an end where they meet another
//!   piece in a triangle, else in the middle; "encroached" means inside the diametral lens
//!   (the angle subtended at least 180° − 2θ), Triangle's default; the bad triangles are taken
//!   shortest edge first, and the off-centre is 95 % of the way that meets the bound.
//!
//! Termination is guaranteed for bounds up to 20.7° when input angles are at least 60°;
//! larger bounds (to about 33°) terminate in practice, and the Steiner budget bounds the rest.

use super::mesh::{Location, Mesh, INF};
use super::{Cdt, Steiner};
use crate::predicates::{dot_sign, incircle, orient2d, CircleSide, Orientation};
use crate::triangulation::{next, prev, NONE};
use crate::{Error, Point2};
use std::cmp::Ordering;

/// A region seed: the face that contains `point` gets `attribute` and the area bound.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RegionSeed {
    /// A point inside the region.
    pub point: Point2,
    /// The region's attribute (reported per triangle).
    pub attribute: f64,
    /// The largest triangle area allowed in the region.
    pub max_area: Option<f64>,
}

/// What a quality mesh must satisfy.
#[derive(Clone, Debug, PartialEq)]
pub struct Quality {
    /// The smallest angle allowed, in degrees (default 20.7, where termination is proven; up
    /// to about 33 works in practice).
    pub min_angle: f64,
    /// The largest triangle area allowed anywhere.
    pub max_area: Option<f64>,
    /// The most Steiner points to add.
    pub max_steiner: Option<usize>,
    /// Points inside holes: their faces are not meshed.
    pub holes: Vec<Point2>,
    /// Region seeds.
    pub regions: Vec<RegionSeed>,
    /// Mesh the whole convex hull (its edges become boundary), instead of only what the
    /// segments enclose. Known limit: a hull piece that no float point splits on its line
    /// (a straight run of hull vertices at a slope no float lies on) is cut at an exact
    /// midpoint or not at all, so on thin hulls some triangles stay below the bound unforced
    /// (about 2 % in the random tests); segments on the hull bend inward instead.
    pub keep_convex_hull: bool,
}

impl Default for Quality {
    fn default() -> Self {
        Quality {
            min_angle: 20.7,
            max_area: None,
            max_steiner: None,
            holes: Vec::new(),
            regions: Vec::new(),
            keep_convex_hull: false,
        }
    }
}

/// What a refinement achieved.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// Triangles in the domain.
    pub triangles: usize,
    /// The smallest angle of a domain triangle, degrees.
    pub min_angle: f64,
    /// The largest angle of a domain triangle, degrees.
    pub max_angle: f64,
    /// Steiner points added by the refinement.
    pub steiner: usize,
    /// Domain triangles below the angle bound: forced by the input, left when no split point
    /// could be placed (rounding), or when the budget ran out.
    pub below_bound: usize,
    /// Of those, the ones the input forces: the smallest angle between two constrained edges
    /// (a small input angle), or the triangle across such an angle with its short edge's ends
    /// on both sides at the same distance from the apex (the shells' wedge).
    pub forced: usize,
    /// Whether the Steiner budget stopped the refinement.
    pub budget_exhausted: bool,
    /// Every angle of every domain triangle, counted in 10° bins: `histogram[k]` for angles in
    /// `[10k, 10k + 10)` degrees.
    pub histogram: [usize; 18],
}

/// The region value of triangles outside the domain.
pub const OUTSIDE: u32 = NONE;

/// Ratio of circumradius to shortest edge for the angle bound: `1 / (2 sin θ)`.
fn ratio_bound(deg: f64) -> f64 {
    1.0 / (2.0 * deg.to_radians().sin())
}

fn dist2(a: Point2, b: Point2) -> f64 {
    let (dx, dy) = (a[0] - b[0], a[1] - b[1]);
    dx * dx + dy * dy
}

fn area(a: Point2, b: Point2, c: Point2) -> f64 {
    0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])).abs()
}

/// Is `p` inside the diametral lens of `a b` for the angle bound: does `a b` subtend an angle
/// of at least 180° − 2θ at `p` (`lens` = cos²(2θ))? Triangle's default (Shewchuk): a lens
/// is thinner than the diametral circle (90°), so fewer boundary splits, with the same
/// termination argument. The obtuse test is an exact [`dot_sign`]; the angle against the
/// bound is a rounded comparison, a choice of where to refine (either answer leaves a valid
/// triangulation).
#[inline]
fn encroaches(p: Point2, a: Point2, b: Point2, lens: f64) -> bool {
    if dot_sign(p, a, p, b) != Ordering::Less {
        return false;
    }
    let (u, w) = ([a[0] - p[0], a[1] - p[1]], [b[0] - p[0], b[1] - p[1]]);
    let dot = u[0] * w[0] + u[1] * w[1];
    let (lu, lw) = (u[0] * u[0] + u[1] * u[1], w[0] * w[0] + w[1] * w[1]);
    // dot < 0 exactly; where the rounded comparison fails (overflow to NaN) or ties, inside.
    (dot * dot).partial_cmp(&(lens * lu * lw)) != Some(Ordering::Less)
}

/// Two vertices on one shell around a common apex: squared distances within this factor
/// (Triangle's 0.1 %; the rounded shell points are far closer).
const SAME_SHELL: f64 = 1.001;

struct Refiner<'a> {
    m: &'a mut Mesh,
    /// Per region: its area bound.
    bound: Vec<Option<f64>>,
    global_area: Option<f64>,
    /// cos²θ: the angle test of [`Refiner::skinny`].
    cos2: f64,
    ratio: f64,
    /// cos²(2θ): the diametral lens of [`encroaches`].
    lens: f64,
    /// The vertices before refinement (input points and crossings): shells are centred on
    /// them; later vertices are the refinement's.
    start: usize,
    /// Per refinement vertex (`v - start`): the two pre-refinement vertices at the ends of the
    /// boundary piece it was put on, or `[NONE, NONE]` for a free vertex.
    ends: Vec<[u32; 2]>,
    segs: Vec<[u32; 2]>,
    /// Bad triangles by the length of their shortest edge.
    tris: Queue,
    /// The cavity of a candidate point (reused).
    cavity: Vec<u32>,
    added: Vec<u32>,
    budget: usize,
    exhausted: bool,
}

impl Cdt {
    /// Refines the CDT into a quality mesh of its domain (see [`Quality`] and the module docs
    /// of [`crate::cdt`]); afterwards [`Cdt::regions`] tells which triangles are in the domain.
    /// The Steiner points it adds are listed in [`Cdt::steiner`] (with the segments they lie
    /// on, none for interior points).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for an angle bound outside (0°, 35°], a non-positive or
    /// non-finite area bound, or a non-finite hole or seed; [`Error::Degenerate`] when all
    /// points are on one line.
    ///
    /// ```
    /// # fn main() -> Result<(), tessera::Error> {
    /// use tessera::cdt::refine::Quality;
    /// // A long thin rectangle, bounded by its four sides.
    /// let pts = [[0.0, 0.0], [10.0, 0.0], [10.0, 1.0], [0.0, 1.0]];
    /// let mut cdt = tessera::cdt::triangulate(&pts, &[[0, 1], [1, 2], [2, 3], [3, 0]])?;
    /// let report = cdt.refine(&Quality { min_angle: 30.0, ..Quality::default() })?;
    /// assert!(report.min_angle >= 30.0);
    /// assert!(report.steiner > 0);
    /// tessera::validate::validate_cdt(&cdt).unwrap();
    /// # Ok(())
    /// # }
    /// ```
    pub fn refine(&mut self, quality: &Quality) -> Result<Report, Error> {
        check(quality)?;
        self.materialize();
        self.view = std::sync::OnceLock::new();
        let Some(mut mesh) = self.mesh.take() else {
            return Err(Error::Degenerate {
                what: "all points are on one line: there is nothing to mesh",
            });
        };
        if quality.keep_convex_hull {
            for e in 0..mesh.twin.len() as u32 {
                let g = mesh.twin[e as usize];
                if mesh.is_live(e / 3)
                    && !mesh.is_ghost(e / 3)
                    && mesh.is_ghost(g / 3)
                    && mesh.cons[e as usize] == NONE
                {
                    mesh.cons[e as usize] = HULL;
                    mesh.cons[g as usize] = HULL;
                }
            }
        }
        assign_regions(&mut mesh, quality);
        let mut bound: Vec<Option<f64>> = quality.regions.iter().map(|r| r.max_area).collect();
        bound.push(None);
        let start = mesh.pts.len();
        let mut r = Refiner {
            m: &mut mesh,
            bound,
            global_area: quality.max_area,
            ratio: ratio_bound(quality.min_angle),
            lens: (2.0 * quality.min_angle).to_radians().cos().powi(2),
            cos2: quality.min_angle.to_radians().cos().powi(2),
            start,
            ends: Vec::new(),
            segs: Vec::new(),
            tris: Queue::default(),
            cavity: Vec::new(),
            added: Vec::new(),
            // Without a budget: far more than any terminating refinement of this input needs,
            // so that a loop near small input angles still ends.
            budget: quality
                .max_steiner
                .unwrap_or(1_000_000 + 1000 * self.input_points),
            exhausted: false,
        };
        r.run();
        let forced = r.count_forced();
        let added = std::mem::take(&mut r.added);
        let exhausted = r.exhausted;
        // New vertices: on the segments of the edges they split, or interior.
        for &v in &added {
            let mut segments = Vec::new();
            for e in mesh.star(v) {
                let l = mesh.cons[e as usize];
                if l != NONE && l != HULL {
                    for s in self.segments_of(l) {
                        if !segments.contains(&s) {
                            segments.push(s);
                        }
                    }
                }
            }
            self.rep.push(v);
            self.steiner_at.insert(v, self.steiner.len() as u32);
            self.steiner.push(Steiner {
                vertex: v,
                segments,
            });
        }
        debug_assert_eq!(self.rep.len(), mesh.pts.len());
        // Hull labels were only a boundary for the refinement.
        for l in mesh.cons.iter_mut() {
            if *l == HULL {
                *l = NONE;
            }
        }
        self.mesh = Some(mesh);
        self.region_attributes = quality.regions.iter().map(|r| r.attribute).collect();
        let mut report = self.report(quality.min_angle, added.len(), exhausted);
        report.forced = forced;
        Ok(report)
    }

    /// For each triangle of [`Cdt::triangles`]: its region after [`Cdt::refine`] (the index of
    /// the seed in [`Quality::regions`], `regions.len()` for domain faces without a seed), or
    /// [`OUTSIDE`] for triangles outside the domain. All 0 before any refinement.
    pub fn regions(&self) -> Vec<u32> {
        match &self.mesh {
            None => vec![0; self.triangles().len()],
            Some(m) => (0..m.tri.len())
                .filter(|&t| m.is_live(t as u32) && !m.is_ghost(t as u32))
                .map(|t| m.region[t])
                .collect(),
        }
    }

    /// The attribute of each region seed of the last refinement, by region index.
    pub fn region_attributes(&self) -> &[f64] {
        &self.region_attributes
    }

    fn report(&self, bound: f64, steiner: usize, exhausted: bool) -> Report {
        let regions = self.regions();
        let pts = self.points();
        let mut rep = Report {
            triangles: 0,
            min_angle: 180.0,
            max_angle: 0.0,
            steiner,
            below_bound: 0,
            forced: 0,
            budget_exhausted: exhausted,
            histogram: [0; 18],
        };
        for (t, &r) in self.triangles().iter().zip(&regions) {
            if r == OUTSIDE {
                continue;
            }
            rep.triangles += 1;
            let q = crate::quality::triangle(
                pts[t[0] as usize],
                pts[t[1] as usize],
                pts[t[2] as usize],
            );
            for a in q.angles {
                let d = a.to_degrees();
                rep.histogram[((d / 10.0) as usize).min(17)] += 1;
            }
            let (lo, hi) = (q.min_angle().to_degrees(), q.max_angle().to_degrees());
            rep.min_angle = rep.min_angle.min(lo);
            rep.max_angle = rep.max_angle.max(hi);
            if lo < bound {
                rep.below_bound += 1;
            }
        }
        if rep.triangles == 0 {
            rep.min_angle = 0.0;
        }
        rep
    }
}

/// The label of hull edges made boundary for a refinement (removed after it).
const HULL: u32 = NONE - 1;

fn check(q: &Quality) -> Result<(), Error> {
    let bad = |what: String| Err(Error::InvalidArgument { what });
    if !(q.min_angle > 0.0 && q.min_angle <= 35.0) {
        return bad(format!(
            "minimum angle {} is outside (0°, 35°]: refinement would not end (20.7° is proven, about 33° works in practice)",
            q.min_angle
        ));
    }
    let areas = q
        .max_area
        .iter()
        .chain(q.regions.iter().filter_map(|r| r.max_area.as_ref()));
    for &a in areas {
        if !(a.is_finite() && a > 0.0) {
            return bad(format!("maximum area {a} must be positive and finite"));
        }
    }
    let finite = |p: &Point2| p[0].is_finite() && p[1].is_finite();
    if !q.holes.iter().all(finite) || !q.regions.iter().all(|r| finite(&r.point)) {
        return bad("hole and region points must be finite".into());
    }
    Ok(())
}

/// Faces, exterior, holes and seeds: sets every live triangle's region.
fn assign_regions(m: &mut Mesh, q: &Quality) {
    let n = m.tri.len();
    let mut face = vec![NONE; n];
    let mut faces = 0u32;
    let mut exterior: Vec<bool> = Vec::new();
    let mut stack = Vec::new();
    for s in 0..n as u32 {
        if face[s as usize] != NONE || !m.is_live(s) || m.is_ghost(s) {
            continue;
        }
        let mut ext = false;
        face[s as usize] = faces;
        stack.push(s);
        while let Some(t) = stack.pop() {
            for k in 0..3 {
                let e = 3 * t + k;
                let h = m.twin[e as usize];
                if m.cons[e as usize] != NONE {
                    continue;
                }
                let u = h / 3;
                if m.is_ghost(u) {
                    ext = true;
                    continue;
                }
                if face[u as usize] == NONE {
                    face[u as usize] = faces;
                    stack.push(u);
                }
            }
        }
        exterior.push(ext);
        faces += 1;
    }
    // Seeds: the face of the triangle that contains each point.
    let mut region_of_face = vec![q.regions.len() as u32; faces as usize];
    for (f, &ext) in exterior.iter().enumerate() {
        if ext {
            region_of_face[f] = NONE;
        }
    }
    let find = |m: &mut Mesh, p: Point2| -> Option<u32> {
        match m.locate(p, None) {
            Location::Face(t) => Some(t),
            Location::Edge(e) => Some(e / 3),
            Location::Vertex(_) | Location::Outside(_) => None,
        }
    };
    for (i, seed) in q.regions.iter().enumerate() {
        if let Some(t) = find(m, seed.point) {
            let f = face[t as usize] as usize;
            region_of_face[f] = i as u32;
        }
    }
    for &h in &q.holes {
        if let Some(t) = find(m, h) {
            region_of_face[face[t as usize] as usize] = NONE;
        }
    }
    for t in 0..n {
        m.region[t] = if face[t] == NONE {
            NONE
        } else {
            region_of_face[face[t] as usize]
        };
    }
}

impl Refiner<'_> {
    fn p(&self, v: u32) -> Point2 {
        self.m.p(v)
    }

    fn in_domain(&self, t: u32) -> bool {
        self.m.is_live(t) && !self.m.is_ghost(t) && self.m.region[t as usize] != NONE
    }

    /// The smallest angle's quality key (smaller = worse) when triangle `t` is bad, else None.
    /// Forced triangles (smallest angle between two constrained edges) are not bad.
    fn badness(&self, t: u32) -> Option<u64> {
        if !self.in_domain(t) {
            return None;
        }
        let [a, b, c] = self.m.tri[t as usize];
        let (pa, pb, pc) = (self.p(a), self.p(b), self.p(c));
        let skinny = self.skinny([pa, pb, pc]);
        let area_bound = {
            let r = self.m.region[t as usize] as usize;
            match (self.bound.get(r).copied().flatten(), self.global_area) {
                (Some(x), Some(y)) => Some(x.min(y)),
                (x, y) => x.or(y),
            }
        };
        let too_big = area_bound.is_some_and(|ab| area(pa, pb, pc) > ab);
        match skinny {
            None if !too_big => return None,
            Some(k) if !too_big && self.forced(t, k) => return None,
            _ => {}
        }
        // The shortest edge first (Triangle's order): small features are resolved before the
        // large triangles around them (measured: up to a third fewer points than worst angle
        // first).
        let short = dist2(pa, pb).min(dist2(pb, pc)).min(dist2(pc, pa));
        Some(short.max(0.0).to_bits())
    }

    /// The corner of the smallest angle of the triangle `p` when that angle is below the
    /// bound (else `None`): opposite the shortest edge, its cosine by the law of cosines,
    /// compared squared with cos²θ (no square roots or arc tangents on the hot path).
    fn skinny(&self, p: [Point2; 3]) -> Option<usize> {
        let l = [dist2(p[1], p[2]), dist2(p[2], p[0]), dist2(p[0], p[1])];
        let k = if l[0] <= l[1] && l[0] <= l[2] {
            0
        } else if l[1] <= l[2] {
            1
        } else {
            2
        };
        let (lb, lc) = (l[(k + 1) % 3], l[(k + 2) % 3]);
        let num = lb + lc - l[k];
        (num > 0.0 && num * num > 4.0 * self.cos2 * lb * lc).then_some(k)
    }

    /// Is the small angle of triangle `t` (at corner `k`) the input's? The corner between two
    /// constrained edges, or the shortest edge (opposite that corner) across a small input
    /// angle: ends on two pieces of boundary that meet at an apex, on one shell around it,
    /// where splitting would only cut the wedge closer to the apex for ever (Shewchuk's rule
    /// in Triangle).
    fn forced(&self, t: u32, k: usize) -> bool {
        let e_out = 3 * t + k as u32;
        let e_in = prev(e_out);
        if self.m.cons[e_out as usize] != NONE && self.m.cons[e_in as usize] != NONE {
            return true;
        }
        self.across_a_wedge(self.m.v(next(e_out)), self.m.v(prev(e_out)))
    }

    /// Domain triangles below the angle bound that the input forces ([`Refiner::forced`]).
    fn count_forced(&self) -> usize {
        (0..self.m.tri.len() as u32)
            .filter(|&t| self.in_domain(t))
            .filter(|&t| {
                let p = self.m.tri[t as usize].map(|v| self.p(v));
                self.skinny(p).is_some_and(|k| self.forced(t, k))
            })
            .count()
    }

    /// The pre-refinement ends of the boundary piece refinement vertex `v` lies on.
    fn ends_of(&self, v: u32) -> Option<[u32; 2]> {
        let i = (v as usize).checked_sub(self.start)?;
        self.ends.get(i).copied().filter(|e| e[0] != NONE)
    }

    /// Are `u` and `w` refinement vertices on two different boundary pieces with a common end
    /// (the apex), at the same distance from it?
    fn across_a_wedge(&self, u: u32, w: u32) -> bool {
        let (Some(a), Some(b)) = (self.ends_of(u), self.ends_of(w)) else {
            return false;
        };
        let same = |x: [u32; 2], y: [u32; 2]| {
            (x[0] == y[0] && x[1] == y[1]) || (x[0] == y[1] && x[1] == y[0])
        };
        if same(a, b) {
            return false;
        }
        let Some(&apex) = a.iter().find(|&&x| b.contains(&x)) else {
            return false;
        };
        let o = self.p(apex);
        let (du, dw) = (dist2(self.p(u), o), dist2(self.p(w), o));
        du < SAME_SHELL * dw && dw < SAME_SHELL * du
    }

    fn push_triangle(&mut self, t: u32) {
        if let Some(k) = self.badness(t) {
            self.tris.push(k, t, self.m.tri[t as usize]);
        }
    }

    /// Is the constrained edge `e` encroached by the far corner of a domain triangle beside it?
    fn encroached(&self, e: u32) -> bool {
        let (a, b) = (self.m.v(e), self.m.v(next(e)));
        let (pa, pb) = (self.p(a), self.p(b));
        [e, self.m.twin[e as usize]].iter().any(|&h| {
            let t = h / 3;
            let apex = self.m.v(prev(h));
            self.in_domain(t) && apex != INF && encroaches(self.p(apex), pa, pb, self.lens)
        })
    }

    /// Queues every bad triangle and encroached constrained edge among the triangles written
    /// since the last call (the star of a new vertex, flipped and re-triangulated ones).
    fn around(&mut self) {
        let mut log = self.m.log.take().unwrap_or_default();
        log.sort_unstable();
        log.dedup();
        for &t in &log {
            if !self.m.is_live(t) || self.m.is_ghost(t) {
                continue;
            }
            self.push_triangle(t);
            for h in [3 * t, 3 * t + 1, 3 * t + 2] {
                if self.m.cons[h as usize] != NONE && self.encroached(h) {
                    let (a, b) = (self.m.v(h), self.m.v(next(h)));
                    self.segs.push([a, b]);
                }
            }
        }
        log.clear();
        self.m.log = Some(log);
    }

    fn run(&mut self) {
        self.m.log = Some(Vec::new());
        let n = self.m.tri.len() as u32;
        for t in 0..n {
            if !self.in_domain(t) {
                continue;
            }
            self.push_triangle(t);
            for k in 0..3 {
                let e = 3 * t + k;
                if self.m.cons[e as usize] != NONE && self.encroached(e) {
                    self.segs.push([self.m.v(e), self.m.v(next(e))]);
                }
            }
        }
        loop {
            if self.added.len() >= self.budget {
                self.exhausted = !(self.segs.is_empty() && self.tris.is_empty());
                self.m.log = None;
                return;
            }
            if let Some([a, b]) = self.segs.pop() {
                let Some(e) = self.edge(a, b) else { continue };
                if self.m.cons[e as usize] == NONE || !self.encroached(e) {
                    continue;
                }
                self.split_segment(e);
                continue;
            }
            let Some((t, [a, b, c])) = self.tris.pop() else {
                self.m.log = None;
                return;
            };
            let now = self.m.tri[t as usize];
            if !self.m.is_live(t) || !(now == [a, b, c] || now == [b, c, a] || now == [c, a, b]) {
                continue;
            }
            if self.badness(t).is_none() {
                continue;
            }
            self.split_triangle(t);
        }
    }

    fn edge(&self, a: u32, b: u32) -> Option<u32> {
        if self.m.out[a as usize] == NONE {
            return None;
        }
        self.m.star(a).find(|&e| self.m.v(next(e)) == b)
    }

    /// Splits the constrained edges `[a, b]` the triangle `abc` defers to; re-queues the
    /// triangle when one was split.
    fn defer(&mut self, hit: Vec<[u32; 2]>, t: u32, tri: [u32; 3]) {
        let mut any = false;
        for [u, w] in hit {
            if let Some(e) = self.edge(u, w) {
                if self.m.cons[e as usize] != NONE {
                    any |= self.split_segment(e);
                }
            }
        }
        if any {
            self.tris.retry(t, tri);
        }
    }

    /// Splits the constrained edge `e`: on a power-of-two shell around an end that meets
    /// another constrained edge in a triangle beside it (two pieces at an angle below 180°,
    /// which could otherwise encroach on each other for ever: Ruppert's concentric shells, as
    /// Triangle places them), else at its midpoint. False when it is too short to split.
    fn split_segment(&mut self, e: u32) -> bool {
        let (a, b) = (self.m.v(e), self.m.v(next(e)));
        let (pa, pb) = (self.p(a), self.p(b));
        let f = self.m.twin[e as usize];
        let cons = |h: u32| self.m.cons[h as usize] != NONE;
        let ghost = self.m.is_ghost(f / 3);
        let at_a = cons(prev(e)) || (!ghost && cons(next(f)));
        let at_b = cons(next(e)) || (!ghost && cons(prev(f)));
        let t = match (at_a, at_b) {
            (_, true) => 1.0 - shell(pb, pa),
            (true, false) => shell(pa, pb),
            (false, false) => 0.5,
        };
        let x = [pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1])];
        // The rounded point may be off the edge's line by a rounding error: the edge is split
        // there anyway (the piece bends by that much) when the new triangles are all strictly
        // counter-clockwise and, on the hull, the hull stays convex; all exactly checked. The
        // plain midpoint is the second choice.
        let mid = [pa[0] * 0.5 + pb[0] * 0.5, pa[1] * 0.5 + pb[1] * 0.5];
        // On a hull edge a point rounded inside would dent the hull: a few ulps outward too.
        let out = [pb[1] - pa[1], pa[0] - pb[0]];
        // `k` ulps outward (inward for negative `k`) in each coordinate.
        let step = |x: Point2, k: i32| {
            let mv = |c: f64, d: f64| {
                let mut c = c;
                for _ in 0..k.unsigned_abs() {
                    let d = if k < 0 { -d } else { d };
                    c = if d > 0.0 {
                        next_float(c, true)
                    } else if d < 0.0 {
                        next_float(c, false)
                    } else {
                        c
                    };
                }
                c
            };
            [mv(x[0], out[0]), mv(x[1], out[1])]
        };
        let fits = |r: &Self, x: Point2| {
            !crate::order::same2(x, pa) && !crate::order::same2(x, pb) && r.splits(e, x)
        };
        let shell_point = [x, step(x, 1), step(x, 2)]
            .into_iter()
            .find(|&x| fits(self, x));
        // On the hull (or beside a flat outside triangle) the shell point can fail the checks:
        // it becomes a vertex beside the piece rather than giving way to the midpoint (often
        // exact on the hull, but off the shells: two pieces at a small angle would then be cut
        // at unequal distances from the apex and encroach on each other for ever).
        let x = match shell_point {
            Some(x) => x,
            None if self.split_bent(
                e,
                &[
                    x,
                    step(x, -1),
                    step(x, 1),
                    step(x, -2),
                    step(x, 2),
                    mid,
                    step(mid, -1),
                    step(mid, 1),
                ],
            ) =>
            {
                return true
            }
            None => match [mid, step(mid, 1), step(mid, 2)]
                .into_iter()
                .find(|&x| fits(self, x))
            {
                Some(x) => x,
                None => return false,
            },
        };
        let ends = self.piece_ends(a, b);
        let v = self.m.push_point(x);
        self.m.insert_at(v, Location::Edge(e));
        // The spokes to the apexes are Delaunay when the point is on the old edge's line;
        // rounded off it beside a sliver (a bent piece, or the sliver of a hull split) one can
        // fail: legalized too.
        let spokes: Vec<u32> = self
            .m
            .star(v)
            .filter(|&h| self.m.cons[h as usize] == NONE)
            .collect();
        self.m.legalize_edges(&spokes);
        self.added.push(v);
        self.mark(v, ends);
        self.around();
        true
    }

    /// Splits the boundary piece `e` where no candidate point passes [`Refiner::splits`]: on
    /// the convex hull where no point on or outside it keeps the hull convex (a straight run
    /// of hull vertices, a slope no float point lies on), or beside a flat triangle outside the
    /// domain. A candidate strictly inside the domain triangle beside the piece becomes its
    /// vertex; the piece bends through it (both new edges take `e`'s label) and the sliver left
    /// between it and the old edge joins the outside (the old edge is legalized there). Not for
    /// a piece with the domain on both sides, nor for the hull edges of `keep_convex_hull`,
    /// which must stay edges.
    fn split_bent(&mut self, e: u32, candidates: &[Point2]) -> bool {
        let label = self.m.cons[e as usize];
        if label == HULL {
            return false;
        }
        let outside =
            |r: &Self, h: u32| r.m.is_ghost(h / 3) || r.m.region[(h / 3) as usize] == NONE;
        let f = self.m.twin[e as usize];
        let e = match (outside(self, e), outside(self, f)) {
            (false, true) => e,
            (true, false) => f,
            _ => return false,
        };
        let (a, b, c) = (self.m.v(e), self.m.v(next(e)), self.m.v(prev(e)));
        let (pa, pb, pc) = (self.p(a), self.p(b), self.p(c));
        let ccw = |p: Point2, q: Point2, r: Point2| orient2d(p, q, r) == Orientation::Ccw;
        let Some(x) = candidates
            .iter()
            .copied()
            .find(|&x| ccw(pa, pb, x) && ccw(pb, pc, x) && ccw(pc, pa, x))
        else {
            return false;
        };
        let v = self.m.push_point(x);
        self.m.insert_at(v, Location::Face(e / 3));
        // Lawson flips only the edges opposite `v`: a → b (constrained) stays, and so do the
        // spokes v–a and v–b, now the piece.
        let (Some(ab), Some(bv), Some(va)) = (self.edge(a, b), self.edge(b, v), self.edge(v, a))
        else {
            debug_assert!(false, "the sliver a b v after inserting v beside a b");
            return false;
        };
        let ba = self.m.twin[ab as usize];
        for h in [ab, ba] {
            self.m.cons[h as usize] = NONE;
        }
        for h in [bv, va] {
            self.m.cons[h as usize] = label;
            let g = self.m.twin[h as usize];
            self.m.cons[g as usize] = label;
        }
        self.m.region[(ab / 3) as usize] = NONE;
        if !self.m.is_ghost(ba / 3) {
            // Both sides of a → b are outside now: flips there keep the outside's region.
            self.m.legalize_edges(&[ab]);
        }
        let ends = self.piece_ends(a, b);
        self.added.push(v);
        self.mark(v, ends);
        self.around();
        true
    }

    /// The pre-refinement ends of the boundary piece `a b`: its own, or those of a refinement
    /// vertex at an end (every vertex along one piece has the same).
    fn piece_ends(&self, a: u32, b: u32) -> [u32; 2] {
        self.ends_of(a)
            .or_else(|| self.ends_of(b))
            .unwrap_or([a, b])
    }

    /// Records the piece ends of a new refinement vertex (`[NONE, NONE]`: free).
    fn mark(&mut self, v: u32, ends: [u32; 2]) {
        let i = v as usize - self.start;
        if self.ends.len() <= i {
            self.ends.resize(i + 1, [NONE, NONE]);
        }
        self.ends[i] = ends;
    }

    /// Can the edge of half-edge `e` (in a real triangle) be split at `x`, near its line?
    fn splits(&self, e: u32, x: Point2) -> bool {
        let f = self.m.twin[e as usize];
        let (a, b) = (self.m.v(e), self.m.v(next(e)));
        let (c, d) = (self.m.v(prev(e)), self.m.v(prev(f)));
        let (pa, pb) = (self.p(a), self.p(b));
        let ccw = |p: Point2, q: Point2, r: Point2| orient2d(p, q, r) == Orientation::Ccw;
        if !(ccw(pa, x, self.p(c)) && ccw(x, pb, self.p(c))) {
            return false;
        }
        if d != INF {
            return ccw(pb, x, self.p(d)) && ccw(x, pa, self.p(d));
        }
        // A hull edge: x on it, or outside with convex corners at a and b. Ghost f = (b, a, ∞):
        // its slot 1 (a → ∞) meets the ghost of the hull edge into a, its slot 2 (∞ → b) the
        // ghost of the hull edge out of b.
        match orient2d(pa, pb, x) {
            Orientation::Collinear => true,
            Orientation::Ccw => false,
            Orientation::Cw => {
                let ghost_next = self.m.twin[prev(f) as usize] / 3;
                let ghost_prev = self.m.twin[next(f) as usize] / 3;
                let after_b = self.m.tri[ghost_next as usize][0];
                let before_a = self.m.tri[ghost_prev as usize][1];
                ccw(self.p(before_a), pa, x) && ccw(x, pb, self.p(after_b))
            }
        }
    }

    /// Inserts the off-centre of bad triangle `t`, or splits the segments it would encroach.
    fn split_triangle(&mut self, t: u32) {
        let [a, b, c] = self.m.tri[t as usize];
        let (pa, pb, pc) = (self.p(a), self.p(b), self.p(c));
        let cc = crate::point::circumcenter(pa, pb, pc);
        if !(cc[0].is_finite() && cc[1].is_finite()) {
            return;
        }
        let x = self.offcentre([pa, pb, pc], cc);
        // Walk from t to x; a constrained edge on the way is split instead.
        let mut cur = t;
        let mut from = NONE;
        let mut steps = 0usize;
        let loc = loop {
            steps += 1;
            if steps > 1 << 20 {
                return;
            }
            let q = self.m.tri[cur as usize].map(|v| self.p(v));
            let mut crossed = None;
            let mut on = [false; 3];
            for k in 0..3 {
                let e = 3 * cur + k as u32;
                if e == from {
                    continue;
                }
                match orient2d(q[k], q[(k + 1) % 3], x) {
                    Orientation::Cw => {
                        crossed = Some(e);
                        break;
                    }
                    Orientation::Collinear => on[k] = true,
                    Orientation::Ccw => {}
                }
            }
            match crossed {
                Some(e) => {
                    if self.m.cons[e as usize] != NONE {
                        let s = [self.m.v(e), self.m.v(next(e))];
                        self.defer(vec![s], t, [a, b, c]);
                        return;
                    }
                    let h = self.m.twin[e as usize];
                    if self.m.is_ghost(h / 3) {
                        return;
                    }
                    from = h;
                    cur = h / 3;
                }
                None => {
                    break match on {
                        [false, false, false] => Location::Face(cur),
                        [true, false, false] => Location::Edge(3 * cur),
                        [false, true, false] => Location::Edge(3 * cur + 1),
                        [false, false, true] => Location::Edge(3 * cur + 2),
                        _ => return, // on a vertex: nothing to insert
                    };
                }
            }
        };
        if !self.in_domain(match loc {
            Location::Face(t) => t,
            Location::Edge(e) => e / 3,
            _ => return,
        }) {
            return;
        }
        if let Location::Edge(e) = loc {
            if self.m.cons[e as usize] != NONE {
                let s = [self.m.v(e), self.m.v(next(e))];
                self.defer(vec![s], t, [a, b, c]);
                return;
            }
        }
        // The cavity of x: would it encroach on a constrained edge there?
        let start = match loc {
            Location::Face(t) => t,
            Location::Edge(e) => e / 3,
            _ => return,
        };
        // A handful of triangles: a list searched in place beats a hash set.
        let mut cavity = std::mem::take(&mut self.cavity);
        cavity.clear();
        cavity.push(start);
        if let Location::Edge(e) = loc {
            let u = self.m.twin[e as usize] / 3;
            if u != start {
                cavity.push(u);
            }
        }
        let mut i = 0;
        let mut hit = Vec::new();
        while i < cavity.len() {
            let t = cavity[i];
            i += 1;
            for k in 0..3 {
                let e = 3 * t + k;
                if self.m.cons[e as usize] != NONE {
                    let (u, w) = (self.m.v(e), self.m.v(next(e)));
                    if encroaches(x, self.p(u), self.p(w), self.lens) {
                        hit.push([u, w]);
                    }
                    continue;
                }
                let h = self.m.twin[e as usize];
                let u = h / 3;
                if self.m.is_ghost(u) || cavity.contains(&u) {
                    continue;
                }
                let [p0, p1, p2] = self.m.tri[u as usize].map(|v| self.p(v));
                if incircle(p0, p1, p2, x) == CircleSide::Inside {
                    cavity.push(u);
                }
            }
        }
        self.cavity = cavity;
        if !hit.is_empty() {
            self.defer(hit, t, [a, b, c]);
            return;
        }
        let v = self.m.push_point(x);
        self.m.insert_at(v, loc);
        self.added.push(v);
        self.around();
    }

    /// Üngör's off-centre: on the bisector of the shortest edge, no farther than needed for
    /// the angle bound; the circumcentre when that is nearer.
    fn offcentre(&self, p: [Point2; 3], cc: Point2) -> Point2 {
        let lens = [dist2(p[0], p[1]), dist2(p[1], p[2]), dist2(p[2], p[0])];
        let k = (0..3)
            .min_by(|&i, &j| lens[i].total_cmp(&lens[j]))
            .unwrap_or(0);
        let (u, w) = (p[k], p[(k + 1) % 3]);
        let m = [(u[0] + w[0]) * 0.5, (u[1] + w[1]) * 0.5];
        let l = lens[k].sqrt();
        let beta = self.ratio;
        // 95 % of the way (Triangle's 0.475): a new triangle exactly at the bound comes out a
        // rounding error below it about half the time and is split again (measured: a third
        // more points on polygons of a hundred vertices).
        let h = 0.95 * l * (beta + (beta * beta - 0.25).max(0.0).sqrt());
        let dc = dist2(m, cc).sqrt();
        if dc.is_nan() || dc <= h || dc == 0.0 {
            return cc;
        }
        let s = h / dc;
        [m[0] + (cc[0] - m[0]) * s, m[1] + (cc[1] - m[1]) * s]
    }
}

/// The bad triangles, smallest first by a key's binary exponent (the key is a squared length:
/// classes of lengths within a factor √2, as Triangle's queues), first in first out within
/// a class: O(1) a step, where a heap's order costs a logarithm and buys nothing.
#[derive(Default)]
struct Queue {
    /// Per exponent: slot and corners (the slot still holds them while the triangle exists).
    buckets: Vec<std::collections::VecDeque<(u32, [u32; 3])>>,
    /// No bucket below this one has entries.
    low: usize,
    /// Triangles to retry first (their encroached segments were just split).
    urgent: Vec<(u32, [u32; 3])>,
}

impl Queue {
    /// Queues triangle `t` (slot, corners) under `key`, the bits of a non-negative float.
    fn push(&mut self, key: u64, t: u32, tri: [u32; 3]) {
        let b = (key >> 52) as usize;
        if self.buckets.len() <= b {
            self.buckets.resize_with(b + 1, Default::default);
        }
        self.buckets[b].push_back((t, tri));
        self.low = self.low.min(b);
    }

    /// Queues triangle `t` ahead of all others.
    fn retry(&mut self, t: u32, tri: [u32; 3]) {
        self.urgent.push((t, tri));
    }

    fn pop(&mut self) -> Option<(u32, [u32; 3])> {
        if let Some(x) = self.urgent.pop() {
            return Some(x);
        }
        while self.low < self.buckets.len() {
            if let Some(x) = self.buckets[self.low].pop_front() {
                return Some(x);
            }
            self.low += 1;
        }
        None
    }

    fn is_empty(&self) -> bool {
        self.urgent.is_empty()
            && self.buckets[self.low.min(self.buckets.len())..]
                .iter()
                .all(|b| b.is_empty())
    }
}

/// Where to split the piece from `a` to `b` around `a`: the fraction of the way to a circle
/// of power-of-two radius between a third and two thirds of its length (Triangle's choice).
fn shell(a: Point2, b: Point2) -> f64 {
    let l = dist2(a, b).sqrt();
    if !(l > 0.0 && l.is_finite()) {
        return 0.5;
    }
    // 2^k with l/3 <= 2^k <= 2l/3.
    let mut r = 2f64.powi((l / 3.0).log2().ceil() as i32);
    if r > l / 1.5 {
        r *= 0.5;
    }
    let t = r / l;
    if (0.25..=0.75).contains(&t) {
        t
    } else {
        0.5
    }
}

/// The next float above (`up`) or below a finite `x` (`f64::next_up` is newer than the crate's
/// minimum Rust).
fn next_float(x: f64, up: bool) -> f64 {
    if x == 0.0 {
        let tiny = f64::from_bits(1);
        return if up { tiny } else { -tiny };
    }
    let b = x.to_bits();
    let away = (x > 0.0) == up;
    f64::from_bits(if away { b + 1 } else { b - 1 })
}
