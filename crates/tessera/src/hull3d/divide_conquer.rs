//! Divide and conquer 3D hull (Preparata–Hong), exact on degenerate input.
//!
//! The points are sorted lexicographically and de-duplicated; each half's hull is built
//! recursively and the two are merged: a first bridge edge is the lower common tangent of the
//! two hulls projected on the xy-plane, then a band of triangles is wrapped around both hulls
//! (gift-wrapping around the current bridge edge; the next apex is always a hull neighbour of
//! one of the two bridge ends), and the faces hidden behind the band are removed.
//!
//! ## Degeneracies
//!
//! The merge is only simple in general position, so it runs on symbolically perturbed points
//! (Edelsbrunner–Mücke *simulation of simplicity*): point of rank r (in lexicographic order) is
//! moved by `ε^(2^k)` along each axis, with `k` decreasing in r and z moved most. A zero
//! determinant is then decided by the first non-zero coefficient of the perturbed
//! determinant's expansion; each coefficient is a smaller minor evaluated by the exact
//! predicates (orient2d on a projection, a coordinate comparison, or the constant 1), so no
//! sign is ever zero and no sign is ever guessed. With this perturbation the perturbed x order
//! is the rank order, so the two halves are always strictly x-separated.
//!
//! The perturbed hull is a triangulation of the real hull's surface, except that it may keep
//! non-extreme points as vertices and zero-area faces. A vertex is extreme exactly when its
//! non-zero-area faces span at least three planes (exact test); if some vertex is not, the
//! hull is rebuilt from the extreme points alone, whose perturbed hull has only real,
//! non-degenerate faces (no three extreme points are collinear).
//!
//! Cost: O(n log n) for the sort; each merge step scans the neighbours of the two bridge ends,
//! which is linear per merge for bounded degrees (O(n log n) total on typical inputs) and
//! quadratic in the worst case.

use super::{collinear3, flat_error, initial_simplex, Hull3, NONE};
use crate::hash::FastMap;
use crate::order::{cmp_coord, cmp_xyz, same3};
use crate::predicates::{orient2d, orient3d, Orientation, PlaneSide};
use crate::{Error, Point3};
use std::cmp::Ordering;

pub(crate) fn hull(points: &[Point3]) -> Result<Hull3, Error> {
    let p = |i: u32| points[i as usize];
    let mut ids: Vec<u32> = (0..points.len() as u32).collect();
    ids.sort_unstable_by(|&i, &j| cmp_xyz(p(i), p(j)).then(i.cmp(&j)));
    // The first of each run of equal points is the smallest index.
    ids.dedup_by(|cur, prev| same3(p(*cur), p(*prev)));
    if initial_simplex(points, &ids, &[]).is_none() {
        return Err(flat_error(points, &ids));
    }
    let local: Vec<Point3> = ids.iter().map(|&i| p(i)).collect();
    let mut subset: Vec<u32> = (0..local.len() as u32).collect();
    let mut dc = Dc::new(&local);
    // The second pass (on extreme points only) always ends the loop; the third is a guard.
    for pass in 0..3 {
        let faces = dc.hull_of(&subset)?;
        let extreme = extreme_vertices(&local, &dc, &faces);
        if extreme.len() == count_vertices(&dc, &faces) {
            let (mut out, neighbors) = dc.compact(&faces);
            for f in out.iter_mut() {
                *f = f.map(|v| ids[v as usize]);
            }
            let mut vertices: Vec<u32> = extreme.iter().map(|&v| ids[v as usize]).collect();
            vertices.sort_unstable();
            return Ok(Hull3 {
                faces: out,
                neighbors,
                vertices,
            });
        }
        // The extreme points of a set in convex position keep the same hull: rebuild on them.
        if pass == 2 {
            break;
        }
        subset = extreme;
        dc = Dc::new(&local);
    }
    Err(Error::Degenerate {
        what: "internal error: divide-and-conquer kept a non-extreme vertex",
    })
}

fn count_vertices(dc: &Dc, faces: &[u32]) -> usize {
    let mut seen = vec![false; dc.p.len()];
    let mut count = 0;
    for &f in faces {
        for v in dc.fv[f as usize] {
            if !seen[v as usize] {
                seen[v as usize] = true;
                count += 1;
            }
        }
    }
    count
}

/// The vertices whose non-degenerate incident faces span at least three distinct planes
/// (exact, unperturbed predicates), ascending.
fn extreme_vertices(p: &[Point3], dc: &Dc, faces: &[u32]) -> Vec<u32> {
    let mut reps: Vec<([u32; 3], u8)> = vec![([NONE; 3], 0); p.len()];
    let pt = |i: u32| p[i as usize];
    for &f in faces {
        let fv = dc.fv[f as usize];
        if collinear3(pt(fv[0]), pt(fv[1]), pt(fv[2])) {
            continue;
        }
        for k in 0..3 {
            let v = fv[k] as usize;
            let (ref mut r, ref mut cnt) = reps[v];
            if *cnt >= 3 {
                continue;
            }
            let (u, w) = (fv[(k + 1) % 3], fv[(k + 2) % 3]);
            let fresh = r[..*cnt as usize].iter().all(|&g| {
                let gv = dc.fv[g as usize];
                let on = |x: u32| orient3d(pt(gv[0]), pt(gv[1]), pt(gv[2]), pt(x)) == PlaneSide::On;
                !(on(u) && on(w))
            });
            if fresh {
                r[*cnt as usize] = f;
                *cnt += 1;
            }
        }
    }
    (0..p.len() as u32)
        .filter(|&v| reps[v as usize].1 >= 3)
        .collect()
}

/// Sign of the symbolically perturbed determinant `det [[p_r[c] for c in cols] + [1]]` over
/// the rows `rows` (local ids = ranks; 3 or 4 rows, `cols` = `[0, 1]` or `[0, 1, 2]`): never
/// zero.
///
/// Perturbation exponents: within the call, the rows sorted by rank descending get positions
/// q = 0, 1, ...; entry (row, col) is moved by ε^(2^k) with k = 3q + (2 − col), so higher ranks
/// move most and z more than x. The coefficient of the product of the ε's of a set S of
/// entries (distinct rows and columns) is the determinant with those rows replaced by the unit
/// vectors of their columns; its exponent is the bitmask of the k's, and smaller exponents
/// dominate, so the bitmasks are tried in increasing order until a coefficient is non-zero.
/// A full set of columns leaves `det [[1]] = 1`, which ends the search by mask 2^(3m) at most.
fn sos_sign(p: &[Point3], rows: &[u32], cols: &[usize]) -> i8 {
    let s = minor_sign(p, rows, cols);
    if s != 0 {
        return s;
    }
    let m = rows.len();
    let mut row_at_q = [0usize; 4];
    {
        let mut order = [0usize, 1, 2, 3];
        order[..m].sort_unstable_by(|&i, &j| rows[j].cmp(&rows[i]));
        row_at_q[..m].copy_from_slice(&order[..m]);
    }
    let ncols = cols.len();
    'keys: for key in 1u32..(1u32 << (3 * m)) {
        // Decode the entries of S and check that they form a matching.
        let mut unit_col = [u8::MAX; 4]; // per row position: the column replaced, if any
        let mut used_cols = 0u8;
        let mut bits = key;
        while bits != 0 {
            let k = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let (q, c) = (k / 3, 2 - k % 3);
            if c >= ncols || used_cols & (1 << c) != 0 {
                continue 'keys;
            }
            let row = row_at_q[q];
            if unit_col[row] != u8::MAX {
                continue 'keys;
            }
            unit_col[row] = c as u8;
            used_cols |= 1 << c;
        }
        // Expand along each unit row: a factor (-1)^(row position + column position) in the
        // shrinking matrix (the column of ones stays last and is never removed).
        let mut rr = [0u32; 4];
        let mut nr = 0;
        let mut live_cols = [0usize, 1, 2];
        let mut nc = ncols;
        let mut sign = 1i8;
        let mut pos = 0;
        for (row, &r) in rows.iter().enumerate() {
            let c = unit_col[row];
            if c == u8::MAX {
                rr[nr] = r;
                nr += 1;
                pos += 1;
                continue;
            }
            let cj = live_cols[..nc]
                .iter()
                .position(|&x| x == c as usize)
                .unwrap_or(0);
            if (pos + cj) % 2 == 1 {
                sign = -sign;
            }
            live_cols.copy_within(cj + 1..nc, cj);
            nc -= 1;
        }
        let mut cc = [0usize; 3];
        for (slot, &c) in cc.iter_mut().zip(&live_cols[..nc]) {
            *slot = cols[c];
        }
        let s = minor_sign(p, &rr[..nr], &cc[..nc]);
        if s != 0 {
            return sign * s;
        }
    }
    1
}

/// Exact sign of `det [[p_r[c] for c in cols] + [1]]` (unperturbed).
fn minor_sign(p: &[Point3], rows: &[u32], cols: &[usize]) -> i8 {
    let pt = |i: u32| p[i as usize];
    match cols.len() {
        0 => 1,
        1 => match cmp_coord(pt(rows[0])[cols[0]], pt(rows[1])[cols[0]]) {
            Ordering::Greater => 1,
            Ordering::Less => -1,
            Ordering::Equal => 0,
        },
        2 => {
            let pr = |i: u32| [pt(i)[cols[0]], pt(i)[cols[1]]];
            match orient2d(pr(rows[0]), pr(rows[1]), pr(rows[2])) {
                Orientation::Ccw => 1,
                Orientation::Cw => -1,
                Orientation::Collinear => 0,
            }
        }
        _ => {
            // Always called with cols = [0, 1, 2]; det4 equals Shewchuk's orient3d.
            match orient3d(pt(rows[0]), pt(rows[1]), pt(rows[2]), pt(rows[3])) {
                PlaneSide::Below => 1,
                PlaneSide::Above => -1,
                PlaneSide::On => 0,
            }
        }
    }
}

struct Dc<'a> {
    p: &'a [Point3],
    fv: Vec<[u32; 3]>,
    tw: Vec<[u32; 3]>,
    cut: Vec<u8>,
    mark: Vec<u32>,
    free: Vec<u32>,
    vface: Vec<u32>,
    stamp: u32,
    nbuf: Vec<u32>,
}

impl<'a> Dc<'a> {
    fn new(p: &'a [Point3]) -> Self {
        Dc {
            p,
            fv: Vec::new(),
            tw: Vec::new(),
            cut: Vec::new(),
            mark: Vec::new(),
            free: Vec::new(),
            vface: vec![NONE; p.len()],
            stamp: 0,
            nbuf: Vec::new(),
        }
    }

    /// Perturbed "q strictly above the oriented plane (a, b, c)".
    #[inline]
    fn above(&self, a: u32, b: u32, c: u32, q: u32) -> bool {
        let p = self.p;
        match orient3d(p[a as usize], p[b as usize], p[c as usize], p[q as usize]) {
            PlaneSide::Above => true,
            PlaneSide::Below => false,
            PlaneSide::On => sos_sign(p, &[a, b, c, q], &[0, 1, 2]) < 0,
        }
    }

    /// Perturbed "q strictly right of a -> b" in the xy projection.
    #[inline]
    fn cw_xy(&self, a: u32, b: u32, q: u32) -> bool {
        let p = self.p;
        let pr = |i: u32| [p[i as usize][0], p[i as usize][1]];
        match orient2d(pr(a), pr(b), pr(q)) {
            Orientation::Cw => true,
            Orientation::Ccw => false,
            Orientation::Collinear => sos_sign(p, &[a, b, q], &[0, 1]) < 0,
        }
    }

    fn alloc(&mut self, v: [u32; 3]) -> u32 {
        if let Some(f) = self.free.pop() {
            self.fv[f as usize] = v;
            self.cut[f as usize] = 0;
            f
        } else {
            self.fv.push(v);
            self.tw.push([NONE; 3]);
            self.cut.push(0);
            self.mark.push(0);
            (self.fv.len() - 1) as u32
        }
    }

    fn next_stamp(&mut self) -> u32 {
        if self.stamp >= u32::MAX - 2 {
            self.mark.iter_mut().for_each(|m| *m = 0);
            self.stamp = 0;
        }
        self.stamp += 1;
        self.stamp
    }

    /// The hull of `ids` (ascending local ids); returns its live faces.
    fn hull_of(&mut self, ids: &[u32]) -> Result<Vec<u32>, Error> {
        let f = self.build(ids)?;
        // Collect the faces reachable from f.
        let st = self.next_stamp();
        let mut out = vec![f];
        self.mark[f as usize] = st;
        let mut i = 0;
        while i < out.len() {
            let g = out[i];
            i += 1;
            for h in self.tw[g as usize] {
                let x = h / 3;
                if self.mark[x as usize] != st {
                    self.mark[x as usize] = st;
                    out.push(x);
                }
            }
        }
        Ok(out)
    }

    fn build(&mut self, ids: &[u32]) -> Result<u32, Error> {
        if ids.len() <= 7 {
            return Ok(self.base(ids));
        }
        let mid = ids.len() / 2;
        self.build(&ids[..mid])?;
        self.build(&ids[mid..])?;
        self.merge(ids[mid - 1], ids[mid], ids[mid])
    }

    /// Brute force on 4..=7 points: a triple is a face iff every other point is below it.
    fn base(&mut self, ids: &[u32]) -> u32 {
        let mut faces: Vec<[u32; 3]> = Vec::new();
        let m = ids.len();
        for i in 0..m {
            for j in i + 1..m {
                for k in j + 1..m {
                    let (a, b, c) = (ids[i], ids[j], ids[k]);
                    let (mut up, mut down) = (false, false);
                    for &q in ids {
                        if q == a || q == b || q == c {
                            continue;
                        }
                        if self.above(a, b, c, q) {
                            up = true;
                        } else {
                            down = true;
                        }
                    }
                    if !up {
                        faces.push([a, b, c]);
                    } else if !down {
                        faces.push([a, c, b]);
                    }
                }
            }
        }
        let mut slots = Vec::with_capacity(faces.len());
        for &f in &faces {
            slots.push(self.alloc(f));
        }
        for (x, &f) in faces.iter().enumerate() {
            for k in 0..3 {
                let (u, v) = (f[k], f[(k + 1) % 3]);
                for (y, g) in faces.iter().enumerate() {
                    if let Some(j) = (0..3).find(|&j| g[j] == v && g[(j + 1) % 3] == u) {
                        self.tw[slots[x] as usize][k] = 3 * slots[y] + j as u32;
                    }
                }
            }
            for &v in &f {
                self.vface[v as usize] = slots[x];
            }
        }
        slots[0]
    }

    /// The neighbours of v in its current hull, into `self.nbuf`.
    fn neighbors_of(&mut self, v: u32) {
        self.nbuf.clear();
        let f0 = self.vface[v as usize];
        let mut f = f0;
        let mut k = self.fv[f as usize]
            .iter()
            .position(|&w| w == v)
            .unwrap_or(0);
        loop {
            self.nbuf.push(self.fv[f as usize][(k + 1) % 3]);
            let h = self.tw[f as usize][(k + 2) % 3];
            f = h / 3;
            k = (h % 3) as usize;
            if f == f0 || self.nbuf.len() > self.fv.len() {
                break;
            }
        }
    }

    /// The face of v's hull containing the directed edge v -> w, and the edge's index.
    fn face_with_edge(&self, v: u32, w: u32) -> (u32, usize) {
        let f0 = self.vface[v as usize];
        let mut f = f0;
        let mut k = self.fv[f as usize]
            .iter()
            .position(|&x| x == v)
            .unwrap_or(0);
        for _ in 0..self.fv.len() {
            if self.fv[f as usize][(k + 1) % 3] == w {
                return (f, k);
            }
            let h = self.tw[f as usize][(k + 2) % 3];
            f = h / 3;
            k = (h % 3) as usize;
            if f == f0 {
                break;
            }
        }
        (f, k)
    }

    /// Merges the hull of the ids below `first_b` (containing `a`, its largest id) with the
    /// hull of the ids from `first_b` on (containing `b`, its smallest id).
    fn merge(&mut self, a_start: u32, b_start: u32, first_b: u32) -> Result<u32, Error> {
        let in_a = |v: u32| v < first_b;
        // 1. Bridge: the lower common tangent in the xy projection. Each move lowers the
        //    tangent line's height above a fixed vertical line between the halves.
        let (mut a, mut b) = (a_start, b_start);
        loop {
            let mut moved = false;
            self.neighbors_of(a);
            if let Some(&q) = self.nbuf.iter().find(|&&q| self.cw_xy(a, b, q)) {
                a = q;
                moved = true;
            }
            self.neighbors_of(b);
            if let Some(&q) = self.nbuf.iter().find(|&&q| self.cw_xy(a, b, q)) {
                b = q;
                moved = true;
            }
            if !moved {
                break;
            }
        }
        // 2. Wrap the band: faces (b, a, c) with every point below; c is a neighbour of a in
        //    A or of b in B.
        let (a0, b0) = (a, b);
        let mut band: Vec<[u32; 3]> = Vec::new();
        let limit = 2 * self.fv.len() + 8;
        // The neighbour lists of the two ends are kept while that end stays.
        let (mut na, mut nb_) = (Vec::new(), Vec::new());
        let (mut na_of, mut nb_of) = (NONE, NONE);
        loop {
            if na_of != a {
                self.neighbors_of(a);
                std::mem::swap(&mut na, &mut self.nbuf);
                na_of = a;
            }
            if nb_of != b {
                self.neighbors_of(b);
                std::mem::swap(&mut nb_, &mut self.nbuf);
                nb_of = b;
            }
            let mut c = NONE;
            for &q in na.iter().chain(nb_.iter()) {
                if c == NONE || (q != c && self.above(b, a, c, q)) {
                    c = q;
                }
            }
            band.push([b, a, c]);
            if in_a(c) {
                a = c;
            } else {
                b = c;
            }
            if (a, b) == (a0, b0) {
                break;
            }
            if band.len() > limit {
                return Err(Error::Degenerate {
                    what: "internal error: the divide-and-conquer band did not close",
                });
            }
        }
        // 3. The side edges of the band and the faces behind them.
        let mut side: Vec<(usize, u32)> = Vec::with_capacity(band.len()); // (edge index, kept twin)
        let mut seeds: Vec<u32> = Vec::new();
        let (mut a_side, mut b_side) = (false, false);
        for &[b, a, c] in &band {
            let (u, w, k) = if in_a(c) { (a, c, 1) } else { (c, b, 2) };
            let (f, j) = self.face_with_edge(u, w);
            self.cut[f as usize] |= 1 << j;
            side.push((k, self.tw[f as usize][j]));
            seeds.push(f);
            if in_a(c) {
                a_side = true;
            } else {
                b_side = true;
            }
        }
        // A side touched at a single vertex: that whole hull is hidden behind the band.
        if !a_side {
            seeds.push(self.vface[a0 as usize]);
        }
        if !b_side {
            seeds.push(self.vface[b0 as usize]);
        }
        let st = self.next_stamp();
        let mut stack = Vec::new();
        for &s in &seeds {
            if self.mark[s as usize] != st {
                self.mark[s as usize] = st;
                stack.push(s);
            }
        }
        let mut hidden = Vec::new();
        while let Some(f) = stack.pop() {
            hidden.push(f);
            for k in 0..3 {
                if self.cut[f as usize] & (1 << k) != 0 {
                    continue;
                }
                let g = self.tw[f as usize][k] / 3;
                if self.mark[g as usize] != st {
                    self.mark[g as usize] = st;
                    stack.push(g);
                }
            }
        }
        for &f in &hidden {
            self.fv[f as usize] = [NONE; 3];
            self.free.push(f);
        }
        // 4. Band faces, linked to each other and to the kept faces. A side edge whose
        //    reverse is also a side edge lost both of its old faces: the band runs along it
        //    on both sides (a hull vertex chain with no kept face of its half).
        //    Such an edge shows as a kept twin that is itself hidden (checked before the
        //    slots are reused); the map is only built when one occurs.
        let twin_hidden = side.iter().any(|&(_, h)| self.mark[(h / 3) as usize] == st);
        let side_at: FastMap<(u32, u32), (usize, usize)> = if twin_hidden {
            band.iter()
                .enumerate()
                .map(|(i, &[b, a, c])| {
                    if in_a(c) {
                        ((a, c), (i, 1))
                    } else {
                        ((c, b), (i, 2))
                    }
                })
                .collect()
        } else {
            FastMap::default()
        };
        let ids: Vec<u32> = band.iter().map(|&f| self.alloc(f)).collect();
        let nb = band.len();
        for i in 0..nb {
            let n = ids[i];
            let [_, _, c] = band[i];
            let fwd = if in_a(c) { 2 } else { 1 };
            let next = ids[(i + 1) % nb];
            self.tw[n as usize][fwd] = 3 * next;
            self.tw[next as usize][0] = 3 * n + fwd as u32;
            let (k, h) = side[i];
            let [b, a, c] = band[i];
            let (u, w) = if in_a(c) { (a, c) } else { (c, b) };
            if let Some(&(j, kj)) = side_at.get(&(w, u)) {
                // Both faces along this hull edge are hidden: two band faces meet here.
                self.tw[n as usize][k] = 3 * ids[j] + kj as u32;
            } else {
                self.tw[n as usize][k] = h;
                self.tw[(h / 3) as usize][(h % 3) as usize] = 3 * n + k as u32;
            }
            for v in band[i] {
                self.vface[v as usize] = n;
            }
        }
        Ok(ids[0])
    }

    /// The given faces compacted, with their adjacency as face ids.
    fn compact(&self, faces: &[u32]) -> (Vec<[u32; 3]>, Vec<[u32; 3]>) {
        let mut id = vec![NONE; self.fv.len()];
        for (i, &f) in faces.iter().enumerate() {
            id[f as usize] = i as u32;
        }
        let out = faces.iter().map(|&f| self.fv[f as usize]).collect();
        let nb = faces
            .iter()
            .map(|&f| self.tw[f as usize].map(|h| id[(h / 3) as usize]))
            .collect();
        (out, nb)
    }
}
