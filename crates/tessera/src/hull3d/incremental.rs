//! Randomized incremental 3D hull with one conflict face per outside point.
//!
//! Layout: faces are 32-byte slots (vertices, twin half-edges `3g + j`, first conflict
//! point, visit stamp); points carry a link: their conflict face and the next point in
//! the same conflict list. Freed face slots are reused, so the arrays stay
//! about `2 n` long even on a sphere.
//!
//! Each outside point is assigned to one face it sees strictly (`orient3d == Above`). To insert
//! it, the visible region is grown from that face through the adjacency, the horizon is
//! replaced by a cone of new faces, and the conflict points of the dead faces are re-tested
//! against the new faces only: a point that saw a dead face and sees none of the new faces is
//! inside the new hull (qhull's partitioning lemma). Points on a face plane count as not
//! visible, so no zero-area face is ever made; the price is that an early vertex may end in
//! the middle of a later edge or facet, which the caller's final check removes.
//!
//! The throw-away filter: the extreme points in 14 directions seed the hull, then the largest
//! box (around the bounding-box centre) whose 8 corners are strictly inside that seed hull is
//! found by exact tests on the corners; points strictly inside the box are inside the hull and
//! are dropped by six coordinate comparisons.
//!
//! The survivors are then copied in Morton (Z-curve) order and inserted in a biased randomized
//! insertion order (random rounds, Morton order inside a round): the expected work of a random
//! order, with consecutive insertions touching nearby memory. On 10^6 points on a sphere this
//! took the build from 11 s to about 1.3 s.

use super::{flat_error, initial_simplex, non_extreme_vertices, smallest_duplicates, Hull3, NONE};
use crate::predicates::{orient3d, PlaneSide};
use crate::{Error, Point3};

/// `Link::face` of a point that has been inserted.
const DONE: u32 = u32::MAX - 1;

pub(crate) fn hull(points: &[Point3]) -> Result<Hull3, Error> {
    let all: Vec<u32> = (0..points.len() as u32).collect();
    // Stage 1, on the caller's points: the filter. What survives is the seed hull's vertices
    // and the points outside it; `near` also keeps the points on its boundary, the only ones
    // that can duplicate a hull vertex.
    let mut b = Builder::new(points);
    let (cand, near) = b.filter(&all)?;
    drop(b);
    // Stage 2, on a copy of the candidates relabelled along a Morton curve: the conflict
    // lists then hold points that are close in memory as well as in space.
    let (mut faces, mut neighbors, mut bad) = build_local(points, cand)?;
    let mut dup_candidates = near;
    // One rebuild suffices (see below); the bound only guards the invariant.
    for _ in 0..3 {
        if bad.is_empty() {
            break;
        }
        // Rebuild from the extreme points only: every inserted point is then a final vertex,
        // so the second run has nothing left to remove.
        let mut is_bad = vec![false; points.len()];
        for &v in &bad {
            is_bad[v as usize] = true;
        }
        let mut keep: Vec<u32> = faces.iter().flatten().copied().collect();
        keep.sort_unstable();
        keep.dedup();
        keep.retain(|&v| !is_bad[v as usize]);
        (faces, neighbors, bad) = build_local(points, keep)?;
        dup_candidates.clear();
        dup_candidates.extend_from_slice(&all);
    }
    if !bad.is_empty() {
        return Err(Error::Degenerate {
            what: "internal error: the incremental hull kept a non-extreme vertex",
        });
    }
    let mut vertices: Vec<u32> = {
        let mut seen = vec![false; points.len()];
        let mut v = Vec::new();
        for &x in faces.iter().flatten() {
            if !seen[x as usize] {
                seen[x as usize] = true;
                v.push(x);
            }
        }
        v
    };
    // Only a point that is not itself a vertex can be a smaller copy of one.
    let mut is_vertex = vec![false; points.len()];
    for &v in &vertices {
        is_vertex[v as usize] = true;
    }
    smallest_duplicates(
        points,
        &mut faces,
        &mut vertices,
        dup_candidates
            .iter()
            .copied()
            .filter(|&q| !is_vertex[q as usize]),
    );
    Ok(Hull3 {
        faces,
        neighbors,
        vertices,
    })
}

/// The hull of `ids` (in the caller's numbering), built on a Morton-ordered copy; also
/// returns its non-extreme vertices (checked on the copy, where memory access is local).
#[allow(clippy::type_complexity)]
fn build_local(
    points: &[Point3],
    mut ids: Vec<u32>,
) -> Result<(Vec<[u32; 3]>, Vec<[u32; 3]>, Vec<u32>), Error> {
    morton_sort(points, &mut ids);
    let local: Vec<Point3> = ids.iter().map(|&i| points[i as usize]).collect();
    let mut b = Builder::new(&local);
    let lids: Vec<u32> = (0..local.len() as u32).collect();
    b.run(&lids)?;
    let (mut faces, neighbors) = b.output();
    drop(b);
    let bad = non_extreme_vertices(&local, &faces, &neighbors, local.len())
        .into_iter()
        .map(|v| ids[v as usize])
        .collect();
    for f in faces.iter_mut() {
        *f = f.map(|v| ids[v as usize]);
    }
    Ok((faces, neighbors, bad))
}

/// Sorts point ids along a Morton (Z-order) curve of their bounding box. The keys are rounded
/// constructions used for memory order only.
fn morton_sort(points: &[Point3], ids: &mut [u32]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for &i in ids.iter() {
        let q = points[i as usize];
        for k in 0..3 {
            lo[k] = lo[k].min(q[k]);
            hi[k] = hi[k].max(q[k]);
        }
    }
    let scale = [0, 1, 2].map(|k| {
        let w = 0.5 * hi[k] - 0.5 * lo[k];
        if w > 0.0 && w.is_finite() {
            1048575.0 / (2.0 * w)
        } else {
            0.0
        }
    });
    let spread = |x: u64| {
        let mut x = x & 0x1f_ffff;
        x = (x | (x << 32)) & 0x1f00000000ffff;
        x = (x | (x << 16)) & 0x1f0000ff0000ff;
        x = (x | (x << 8)) & 0x100f00f00f00f00f;
        x = (x | (x << 4)) & 0x10c30c30c30c30c3;
        (x | (x << 2)) & 0x1249249249249249
    };
    let mut keyed: Vec<(u64, u32)> = ids
        .iter()
        .map(|&i| {
            let q = points[i as usize];
            let c = [0, 1, 2].map(|k| {
                let t = ((q[k] - lo[k]) * scale[k]).clamp(0.0, 1048575.0);
                t as u64
            });
            (spread(c[0]) | (spread(c[1]) << 1) | (spread(c[2]) << 2), i)
        })
        .collect();
    keyed.sort_unstable();
    for (slot, (_, i)) in ids.iter_mut().zip(keyed) {
        *slot = i;
    }
}

/// One face slot: its vertices, twin half-edges, first conflict point and visit stamp, in
/// one 32-byte record so that visiting a face touches one cache line.
#[derive(Clone, Copy)]
struct Face {
    v: [u32; 3],
    tw: [u32; 3],
    head: u32,
    mark: u32,
}

/// A point's conflict face (or `NONE` inside, `DONE` inserted) and the next point in the
/// same conflict list, side by side.
#[derive(Clone, Copy)]
struct Link {
    next: u32,
    face: u32,
}

struct Builder<'a> {
    pts: &'a [Point3],
    faces: Vec<Face>,
    free: Vec<u32>,
    pl: Vec<Link>,
    vnew: Vec<u32>,
    stamp: u32,
    visible: Vec<u32>,
    horizon: Vec<[u32; 3]>,
    newf: Vec<u32>,
    heads: Vec<u32>,
    stack: Vec<u32>,
}

impl<'a> Builder<'a> {
    fn new(pts: &'a [Point3]) -> Self {
        let n = pts.len();
        Builder {
            pts,
            faces: Vec::new(),
            free: Vec::new(),
            pl: vec![
                Link {
                    next: NONE,
                    face: NONE
                };
                n
            ],
            vnew: vec![NONE; n],
            stamp: 0,
            visible: Vec::new(),
            horizon: Vec::new(),
            newf: Vec::new(),
            heads: Vec::new(),
            stack: Vec::new(),
        }
    }

    #[inline]
    fn above(&self, f: u32, q: u32) -> bool {
        let [a, b, c] = self.faces[f as usize].v;
        let p = self.pts;
        orient3d(p[a as usize], p[b as usize], p[c as usize], p[q as usize]) == PlaneSide::Above
    }

    fn alloc(&mut self, v: [u32; 3]) -> u32 {
        if let Some(f) = self.free.pop() {
            let face = &mut self.faces[f as usize];
            face.v = v;
            face.head = NONE;
            f
        } else {
            self.faces.push(Face {
                v,
                tw: [NONE; 3],
                head: NONE,
                mark: 0,
            });
            (self.faces.len() - 1) as u32
        }
    }

    fn live_faces(&self) -> impl Iterator<Item = u32> + '_ {
        (0..self.faces.len() as u32).filter(|&f| self.faces[f as usize].v[0] != NONE)
    }

    /// The throw-away filter over `ids`: returns the candidates (seed-hull vertices and the
    /// points strictly outside the seed hull) and the points outside the inscribed box.
    fn filter(&mut self, ids: &[u32]) -> Result<(Vec<u32>, Vec<u32>), Error> {
        let pts = self.pts;
        let p = |i: u32| pts[i as usize];
        // Seeds: extreme points along the axes and the 8 diagonals. The sums are rounded
        // constructions used only to choose seeds; every decision below is exact.
        let mut seeds: Vec<u32> = Vec::with_capacity(14);
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        let mut best = [(f64::NEG_INFINITY, NONE); 14];
        for &i in ids {
            let q = p(i);
            for k in 0..3 {
                lo[k] = lo[k].min(q[k]);
                hi[k] = hi[k].max(q[k]);
            }
            let s1 = q[0] + q[1] + q[2];
            let s2 = q[0] + q[1] - q[2];
            let s3 = q[0] - q[1] + q[2];
            let s4 = -q[0] + q[1] + q[2];
            let vals = [
                q[0], -q[0], q[1], -q[1], q[2], -q[2], s1, -s1, s2, -s2, s3, -s3, s4, -s4,
            ];
            for (b, v) in best.iter_mut().zip(vals) {
                if v > b.0 {
                    *b = (v, i);
                }
            }
        }
        for &(_, i) in &best {
            if i != NONE && !seeds.contains(&i) {
                seeds.push(i);
            }
        }
        self.seed_hull(ids, &seeds)?;
        let faces: Vec<u32> = self.live_faces().collect();
        let boxed = self.inscribed_box(&faces, lo, hi);
        let mut near = Vec::new();
        let mut cand: Vec<u32> = faces
            .iter()
            .flat_map(|&f| self.faces[f as usize].v)
            .collect();
        cand.sort_unstable();
        cand.dedup();
        for &i in ids {
            let q = p(i);
            if let Some((bl, bh)) = boxed {
                if q[0] > bl[0]
                    && q[0] < bh[0]
                    && q[1] > bl[1]
                    && q[1] < bh[1]
                    && q[2] > bl[2]
                    && q[2] < bh[2]
                {
                    continue;
                }
            }
            near.push(i);
            if self.pl[i as usize].face == DONE {
                continue;
            }
            if faces.iter().any(|&f| self.above(f, i)) {
                cand.push(i);
            }
        }
        Ok((cand, near))
    }

    /// The initial tetrahedron plus the seeds, inserted by brute-force location (few).
    fn seed_hull(&mut self, ids: &[u32], seeds: &[u32]) -> Result<(), Error> {
        let Some([a, b, c, d]) = initial_simplex(self.pts, ids, seeds) else {
            return Err(flat_error(self.pts, ids));
        };
        self.make_tetrahedron([a, b, c, d]);
        for &v in &[a, b, c, d] {
            self.pl[v as usize].face = DONE;
        }
        for &s in seeds {
            if self.pl[s as usize].face == DONE {
                continue;
            }
            let found = self.live_faces().find(|&f| self.above(f, s));
            if let Some(f) = found {
                self.pl[s as usize].face = f;
                self.pl[s as usize].next = NONE;
                self.faces[f as usize].head = s;
                self.insert(s);
            }
        }
        Ok(())
    }

    /// The hull of `ids`, inserted in random order with conflict lists.
    fn run(&mut self, ids: &[u32]) -> Result<(), Error> {
        self.seed_hull(ids, &[])?;
        let faces: Vec<u32> = self.live_faces().collect();
        let mut order = Vec::with_capacity(ids.len());
        for &i in ids {
            if self.pl[i as usize].face == DONE {
                continue;
            }
            for &f in &faces {
                if self.above(f, i) {
                    self.pl[i as usize].face = f;
                    self.pl[i as usize].next = self.faces[f as usize].head;
                    self.faces[f as usize].head = i;
                    order.push(i);
                    break;
                }
            }
        }
        // Biased randomized insertion order (Amenta–Choi–Rote): each point falls in round k
        // with probability 2^-(k+1); rounds go from the smallest (random sample) to the
        // largest, and within a round the ids keep their Morton order. The expected work is
        // that of a random order while consecutive insertions touch nearby memory. A fixed
        // seed keeps the output deterministic.
        let mut state = 0x005e_ed3d_u64;
        let mut keyed: Vec<(u32, u32)> = order
            .iter()
            .map(|&q| {
                let round = crate::splitmix::next(&mut state).trailing_zeros().min(30);
                (30 - round, q)
            })
            .collect();
        keyed.sort_unstable();
        for (slot, (_, q)) in order.iter_mut().zip(keyed) {
            *slot = q;
        }
        for &q in &order {
            let f = self.pl[q as usize].face;
            if f != NONE && f != DONE {
                self.insert(q);
            }
        }
        Ok(())
    }

    fn make_tetrahedron(&mut self, t: [u32; 4]) {
        // orient3d(t0, t1, t2, t3) is Below: (t0, t1, t2) is outward; the other three faces
        // follow from it.
        let [a, b, c, d] = t;
        let faces = [[a, b, c], [a, d, b], [b, d, c], [c, d, a]];
        for f in faces {
            self.alloc(f);
        }
        let nb = super::adjacency(&faces);
        for (f, row) in nb.iter().enumerate() {
            for k in 0..3 {
                let g = row[k];
                let (x, y) = (faces[f][k], faces[f][(k + 1) % 3]);
                let j = (0..3)
                    .find(|&j| faces[g as usize][j] == y && faces[g as usize][(j + 1) % 3] == x)
                    .unwrap_or(0);
                self.faces[f].tw[k] = 3 * g + j as u32;
            }
        }
    }

    /// The largest box around the bounding-box centre (bisection on the scale) whose corners
    /// are strictly below every face: its interior is strictly inside the current hull.
    fn inscribed_box(&self, faces: &[u32], lo: Point3, hi: Point3) -> Option<(Point3, Point3)> {
        let mid = [0, 1, 2].map(|k| 0.5 * lo[k] + 0.5 * hi[k]);
        let half = [0, 1, 2].map(|k| 0.5 * hi[k] - 0.5 * lo[k]);
        let make = |s: f64| {
            let bl = [0, 1, 2].map(|k| mid[k] - s * half[k]);
            let bh = [0, 1, 2].map(|k| mid[k] + s * half[k]);
            (bl, bh)
        };
        let fits = |(bl, bh): (Point3, Point3)| {
            let pts = self.pts;
            (0..8).all(|m| {
                let q = [
                    if m & 1 == 0 { bl[0] } else { bh[0] },
                    if m & 2 == 0 { bl[1] } else { bh[1] },
                    if m & 4 == 0 { bl[2] } else { bh[2] },
                ];
                faces.iter().all(|&f| {
                    let [a, b, c] = self.faces[f as usize].v;
                    orient3d(pts[a as usize], pts[b as usize], pts[c as usize], q)
                        == PlaneSide::Below
                })
            })
        };
        let (mut ok, mut bad) = (0.0, 1.0);
        for _ in 0..14 {
            let s = 0.5 * (ok + bad);
            if fits(make(s)) {
                ok = s;
            } else {
                bad = s;
            }
        }
        (ok > 0.0).then(|| make(ok))
    }

    fn insert(&mut self, p: u32) {
        let f0 = self.pl[p as usize].face;
        if self.stamp >= u32::MAX - 4 {
            self.faces.iter_mut().for_each(|f| f.mark = 0);
            self.stamp = 0;
        }
        self.stamp += 2;
        let (vis, inv) = (self.stamp, self.stamp + 1);
        self.visible.clear();
        self.horizon.clear();
        self.stack.clear();
        self.stack.push(f0);
        self.faces[f0 as usize].mark = vis;
        while let Some(f) = self.stack.pop() {
            self.visible.push(f);
            for k in 0..3 {
                let h = self.faces[f as usize].tw[k];
                let g = h / 3;
                let m = self.faces[g as usize].mark;
                if m == vis {
                    continue;
                }
                if m != inv {
                    if self.above(g, p) {
                        self.faces[g as usize].mark = vis;
                        self.stack.push(g);
                        continue;
                    }
                    self.faces[g as usize].mark = inv;
                }
                let fv = self.faces[f as usize].v;
                self.horizon.push([fv[k], fv[(k + 1) % 3], h]);
            }
        }
        self.heads.clear();
        for i in 0..self.visible.len() {
            let f = self.visible[i] as usize;
            if self.faces[f].head != NONE {
                self.heads.push(self.faces[f].head);
            }
            self.faces[f].v[0] = NONE;
            self.free.push(f as u32);
        }
        self.newf.clear();
        for i in 0..self.horizon.len() {
            let [a, b, h] = self.horizon[i];
            let n = self.alloc([a, b, p]);
            self.faces[n as usize].tw[0] = h;
            self.faces[(h / 3) as usize].tw[(h % 3) as usize] = 3 * n;
            self.vnew[a as usize] = n;
            self.newf.push(n);
        }
        for i in 0..self.newf.len() {
            let n = self.newf[i];
            let b = self.faces[n as usize].v[1];
            let m = self.vnew[b as usize];
            self.faces[n as usize].tw[1] = 3 * m + 2;
            self.faces[m as usize].tw[2] = 3 * n + 1;
        }
        self.pl[p as usize].face = DONE;
        for i in 0..self.heads.len() {
            let mut q = self.heads[i];
            let mut start = 0;
            while q != NONE {
                let nx = self.pl[q as usize].next;
                if q != p {
                    self.assign(q, &mut start);
                }
                q = nx;
            }
        }
    }

    #[inline]
    /// Puts q in the conflict list of the first new face it sees, trying first the face that
    /// took the previous point of the same old list (neighbours in a list are close in space).
    fn assign(&mut self, q: u32, start: &mut usize) {
        let len = self.newf.len();
        for i in 0..len {
            let at = if *start + i < len {
                *start + i
            } else {
                *start + i - len
            };
            let n = self.newf[at];
            if self.above(n, q) {
                *start = at;
                self.pl[q as usize].face = n;
                self.pl[q as usize].next = self.faces[n as usize].head;
                self.faces[n as usize].head = q;
                return;
            }
        }
        self.pl[q as usize].face = NONE;
    }

    /// The live faces compacted, with their adjacency as face ids.
    fn output(&self) -> (Vec<[u32; 3]>, Vec<[u32; 3]>) {
        let mut id = vec![NONE; self.faces.len()];
        let mut faces = Vec::new();
        for f in self.live_faces() {
            id[f as usize] = faces.len() as u32;
            faces.push(self.faces[f as usize].v);
        }
        let neighbors = self
            .live_faces()
            .map(|f| self.faces[f as usize].tw.map(|h| id[(h / 3) as usize]))
            .collect();
        (faces, neighbors)
    }
}
