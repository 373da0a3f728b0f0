//! Cells clipped to a convex region: cells strictly inside keep their Voronoi vertex
//! cycles (found in pieces of the triangle list), the others are clipped by the region's
//! edges.

use super::builder::{simplify, Builder};
use super::labels::{Clipper, Key, Poly, L, V};
use crate::predicates::{line_side, surely_inside_convex, surely_inside_rect, Line};
use crate::triangulation::NONE;
use crate::voronoi::diagram::{Threads, Voronoi};
use crate::voronoi::grid::{down, up};
use crate::Point2;
use std::cmp::Ordering;
use std::sync::atomic::{AtomicBool, Ordering as AtomicOrdering};
/// The cells clipped to a strictly convex counter-clockwise polygon.
pub(super) fn convex_cells<'a>(vor: &'a Voronoi, k: &'a [Point2], threads: Threads) -> Builder<'a> {
    let m = k.len() as u32;
    let kline = |j: u32| Line::Through(k[j as usize], k[((j + 1) % m) as usize]);
    // Voronoi vertices strictly inside the region: cells made of them need no clipping.
    let tris = vor.tri.triangles();
    // (every triangle of a vertex's group: a group can hold circumcentres a rounding apart).
    // A float filter settles almost all; the rest go through the exact predicates.
    let rect = is_rect(k);
    let sure: Vec<bool> = vor
        .vertices
        .iter()
        .zip(&vor.vertex_error)
        .map(|(&c, &e)| match rect {
            Some((lo, hi)) => surely_inside_rect(c, e, lo, hi),
            None => surely_inside_convex(c, e, k),
        })
        .collect();
    let mut inside = vec![true; sure.len()];
    for (t, tr) in tris.iter().enumerate() {
        let c = vor.vertex_of_triangle(t as u32) as usize;
        if !sure[c] {
            let [a, b, d] = tr.map(|i| vor.points[i as usize]);
            let (l1, l2) = (Line::Bisector(a, b), Line::Bisector(a, d));
            inside[c] =
                inside[c] && (0..m).all(|j| line_side(l1, l2, kline(j)) == Ordering::Greater);
        }
    }
    let start = Poly {
        v: (0..m).map(V::Corner).collect(),
        e: (0..m).map(|j| L::Clip(j, (j + 1) % m)).collect(),
    };
    // Claims: each site is handled by the first piece of the triangle list that meets it.
    let claimed: Vec<AtomicBool> = kept_sites(vor)
        .iter()
        .map(|&kept| AtomicBool::new(!kept))
        .collect();
    let pieces = star_rings(vor, &inside, &claimed, false, threads);
    let mut b = Builder::new(vor, k);
    // Vertices the float filter could not place surely inside: those near the boundary.
    b.register_vertices((0..sure.len() as u32).filter(|&c| !sure[c as usize]));
    let mut clipper = Clipper::new(vor, k);
    let mut clip = |b: &mut Builder, s: u32, from: u32| {
        let first_ring = b.cells.rings_so_far();
        clipper.set_site(s, from);
        let mut poly = start.clone();
        if clipper.clip_cell(&mut poly) && poly.v.len() >= 3 {
            let keys: Vec<Key> = clipper.keyed(&poly).iter().map(|k| k.0).collect();
            b.push_clipped(&keys, false);
        }
        b.cells.end_cell(s, first_ring);
    };
    // A site met by two threads at once may be in two pieces: the first one listed keeps
    // it (the other's ring stays unused).
    let mut done = vec![0u64; vor.points.len().div_ceil(64)];
    let mut first_time = |s: u32| {
        let (word, bit) = (s as usize / 64, 1u64 << (s % 64));
        let fresh = done[word] & bit == 0;
        done[word] |= bit;
        fresh
    };
    let clipped: usize = pieces.iter().map(|p| p.slow.len()).sum();
    let mut pieces = pieces.into_iter();
    if let Some(piece) = pieces.next() {
        // The first piece's rings become the cells' (one piece with one thread: no copy).
        let cells = &mut b.cells;
        cells.ring_vertices = piece.ring;
        cells.ring_start = piece.starts;
        cells.ring_hole = vec![false; piece.sites.len()];
        let r = cells.ring_hole.len();
        cells.ring_hole.reserve(r / 2 + 8 * clipped + 8);
        cells.ring_start.reserve(r / 2 + 8 * clipped + 8);
        cells.ring_vertices.reserve(r + 8 * clipped + 8);
        for (i, &s) in piece.sites.iter().enumerate() {
            if first_time(s) {
                cells.cell_rings[s as usize] = [i as u32, i as u32 + 1];
            }
        }
        let rest: Vec<StarRings> = std::iter::once(StarRings {
            sites: Vec::new(),
            starts: vec![0],
            ring: Vec::new(),
            empty: piece.empty,
            slow: piece.slow,
            ..StarRings::default()
        })
        .chain(pieces)
        .collect();
        for piece in &rest {
            // The other pieces' rings go in whole: one copy, offsets shifted.
            let (base, first) = (b.cells.ring_vertices.len() as u32, b.cells.rings_so_far());
            b.cells.ring_vertices.extend_from_slice(&piece.ring);
            b.cells
                .ring_start
                .extend(piece.starts[1..].iter().map(|&x| x + base));
            b.cells
                .ring_hole
                .resize((first as usize) + piece.sites.len(), false);
            for (i, &s) in piece.sites.iter().enumerate() {
                if first_time(s) {
                    let r = first + i as u32;
                    b.cells.cell_rings[s as usize] = [r, r + 1];
                }
            }
            for &s in &piece.empty {
                first_time(s);
            }
            for &(s, from) in &piece.slow {
                if first_time(s) {
                    clip(&mut b, s, from);
                }
            }
        }
    }
    // Sites in no triangle (collinear input): clipped from their line neighbours.
    for s in 0..vor.points.len() as u32 {
        if !claimed[s as usize].load(AtomicOrdering::Relaxed) {
            clip(&mut b, s, NONE);
        }
    }
    b
}

/// The cells of interior sites whose Voronoi vertices are all inside (their rings of vertex
/// indices, with boxes containing the exact cells if `boxes`), and the other sites met, for
/// clipping; over pieces of the triangle list, on a pool for [`Threads::Pool`].
pub(super) fn star_rings(
    vor: &Voronoi,
    inside: &[bool],
    claimed: &[AtomicBool],
    boxes: bool,
    threads: Threads,
) -> Vec<StarRings> {
    let nt = vor.tri.triangles().len();
    #[cfg(feature = "parallel")]
    if threads == Threads::Pool {
        use rayon::prelude::*;
        // A few pieces per thread, for balance; one with one thread, so nothing is copied.
        let threads = rayon::current_num_threads();
        let piece = if threads > 1 {
            nt.div_ceil(4 * threads).max(1 << 15)
        } else {
            nt.max(1)
        };
        let count = nt.div_ceil(piece).max(1);
        return (0..count)
            .into_par_iter()
            .map(|i| {
                let triangles = i * piece..((i + 1) * piece).min(nt);
                star_rings_of(vor, inside, claimed, triangles, boxes)
            })
            .collect();
    }
    let _ = threads; // one thread from here on
    vec![star_rings_of(vor, inside, claimed, 0..nt, boxes)]
}

/// What [`star_rings`] gives for one piece of the triangle list.
#[derive(Default)]
pub(super) struct StarRings {
    pub(super) sites: Vec<u32>,
    /// Ring of `sites[i]`: `ring[starts[i]..starts[i + 1]]`.
    pub(super) starts: Vec<u32>,
    pub(super) ring: Vec<u32>,
    /// Sites whose ring collapsed (all their vertices rounded to fewer than 3 points).
    pub(super) empty: Vec<u32>,
    /// Sites to clip, each with a half-edge leaving it.
    pub(super) slow: Vec<(u32, u32)>,
    /// When asked for: a box `[lo, hi]` containing the exact cell of each of `sites`, and of
    /// each of `empty`.
    pub(super) boxes: Vec<[Point2; 2]>,
    pub(super) empty_boxes: Vec<[Point2; 2]>,
}

pub(super) fn star_rings_of(
    vor: &Voronoi,
    inside: &[bool],
    claimed: &[AtomicBool],
    triangles: std::ops::Range<usize>,
    boxes: bool,
) -> StarRings {
    let tris = vor.tri.triangles();
    let he = vor.tri.halfedges();
    let prev = |e: u32| if e % 3 == 0 { e + 2 } else { e - 1 };
    // About one new site per two triangles, six vertices each.
    let mut out = StarRings {
        sites: Vec::with_capacity(triangles.len() / 2 + 8),
        starts: Vec::with_capacity(triangles.len() / 2 + 9),
        ring: Vec::with_capacity(3 * triangles.len() + 64),
        empty: Vec::new(),
        slow: Vec::new(),
        boxes: Vec::with_capacity(if boxes { triangles.len() / 2 + 8 } else { 0 }),
        empty_boxes: Vec::new(),
    };
    out.starts.push(0);
    // Sites in the order the triangles meet them: the triangles follow the Delaunay build's
    // space-filling order, so the walks stay in cache (input order would not).
    let mut pending =
        triangles.flat_map(|t| (0..3).map(move |c| (tris[t][c], 3 * t as u32 + c as u32)));
    // The star walks are chains of dependent loads: run LANES of them side by side so the
    // memory system serves several at once (which is also why the claims are a plain load
    // and store, not a read-modify-write: that would be a fence between the lanes' loads;
    // two threads racing for one site both handle it, and the assembly keeps one).
    const LANES: usize = 8;
    let mut lanes: Vec<Lane> = (0..LANES).map(|_| Lane::default()).collect();
    let mut exhausted = false;
    while !exhausted {
        let mut used = 0;
        while used < LANES {
            let Some((s, from)) = pending.next() else {
                exhausted = true;
                break;
            };
            let flag = &claimed[s as usize];
            if flag.load(AtomicOrdering::Relaxed) {
                continue;
            }
            flag.store(true, AtomicOrdering::Relaxed);
            let lane = &mut lanes[used];
            lane.site = s;
            lane.from = from;
            lane.e = from;
            lane.ring.clear();
            lane.fast = true;
            lane.walking = true;
            used += 1;
        }
        let mut steps = 0;
        loop {
            let mut any = false;
            for lane in &mut lanes[..used] {
                if !lane.walking {
                    continue;
                }
                let c = vor.vertex_of_triangle(lane.e / 3);
                lane.fast &= inside[c as usize];
                if lane.ring.last() != Some(&c) {
                    lane.ring.push(c);
                }
                let e = he[prev(lane.e) as usize];
                // Reaching the hull: the cell is unbounded and needs clipping.
                lane.fast &= e != NONE;
                lane.walking = e != lane.from && e != NONE;
                lane.e = e;
                any |= lane.walking;
            }
            steps += 1;
            if !any || steps > he.len() {
                break;
            }
        }
        for lane in &mut lanes[..used] {
            if !lane.fast {
                out.slow.push((lane.site, lane.from));
                continue;
            }
            let ring = &mut lane.ring;
            // Before `simplify`, which may drop a spike's tip: the exact cell reaches it.
            let cell_box = boxes.then(|| ring_box(vor, ring));
            // Only groups formed by rounding can make spikes; exact groups are contiguous.
            if vor.rounded {
                simplify(ring);
            } else if ring.len() > 1 && ring.first() == ring.last() {
                ring.pop();
            }
            if ring.len() < 3 {
                out.empty.push(lane.site);
                out.empty_boxes.extend(cell_box);
                continue;
            }
            out.sites.push(lane.site);
            out.boxes.extend(cell_box);
            out.ring.extend_from_slice(ring);
            out.starts.push(out.ring.len() as u32);
        }
    }
    out
}

/// A box containing the exact cell whose Voronoi vertices (each one at least once) are
/// `ring`: the cell is the convex hull of its vertices' exact circumcentres, each within
/// `vertex_error` (per coordinate) of the rounded vertex, so the box of the rounded vertices
/// grown by the largest error contains it. The growth is rounded outwards by one float step
/// ([`down`], [`up`]). Infinite or NaN when a vertex is (the caller then clips the cell).
pub(super) fn ring_box(vor: &Voronoi, ring: &[u32]) -> [Point2; 2] {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    let mut error = 0.0f64;
    for &c in ring {
        let p = vor.vertices[c as usize];
        for k in 0..2 {
            // NaN sticks (`min`/`max` would drop it).
            lo[k] = if p[k] < lo[k] || p[k].is_nan() {
                p[k]
            } else {
                lo[k]
            };
            hi[k] = if p[k] > hi[k] || p[k].is_nan() {
                p[k]
            } else {
                hi[k]
            };
        }
        let e = vor.vertex_error[c as usize];
        error = if e > error || e.is_nan() { e } else { error };
    }
    [
        [down(lo[0] - error), down(lo[1] - error)],
        [up(hi[0] + error), up(hi[1] + error)],
    ]
}

/// One star walk of [`convex_cells`].
#[derive(Default)]
pub(super) struct Lane {
    pub(super) site: u32,
    pub(super) from: u32,
    pub(super) e: u32,
    pub(super) ring: Vec<u32>,
    /// All vertices so far inside, and no hull edge met.
    pub(super) fast: bool,
    pub(super) walking: bool,
}

/// The corners of an axis-parallel rectangle given counter-clockwise from its lowest-left.
pub(super) fn is_rect(k: &[Point2]) -> Option<(Point2, Point2)> {
    match k {
        [a, b, c, d] if a[1] == b[1] && b[0] == c[0] && c[1] == d[1] && d[0] == a[0] => {
            (a[0] < c[0] && a[1] < c[1]).then_some((*a, *c))
        }
        _ => None,
    }
}

/// Which sites have a cell: all but the dropped copies of duplicates.
pub(super) fn kept_sites(vor: &Voronoi) -> Vec<bool> {
    let mut kept = vec![true; vor.points.len()];
    for d in vor.tri.duplicates() {
        kept[d[0] as usize] = false;
    }
    kept
}
