//! Cells clipped to a polygon region (holes allowed): the cells certainly inside or outside
//! are decided on the boundary grid, the rest clipped triangle by triangle of the region's
//! exact triangulation and glued.

use super::builder::{Builder, Inside, Map};
use super::cells::ring_moments;
use super::convex::{kept_sites, star_rings};
use super::labels::{Clipper, Key, Poly, L, V};
use super::region::Region;
use crate::order::key2;
use crate::predicates::cmp_dist2;
use crate::triangulation::NONE;
use crate::voronoi::diagram::{Neighbour, Threads, Voronoi};
use crate::voronoi::grid::{surely_apart, BoundaryGrid, Side};
use crate::Point2;
use std::cmp::Ordering;
use std::sync::atomic::AtomicBool;
/// The cells clipped to a polygon (holes allowed). With `fast`, every bounded cell whose
/// box is certainly inside the region keeps its Voronoi vertex ring as is, and every cell
/// certainly outside is empty ([`BoundaryGrid`]); the others are clipped triangle by triangle
/// of the region's triangulation, then glued.
pub(super) fn polygon_cells<'a>(
    vor: &'a Voronoi,
    region: &'a Region,
    fast: bool,
    threads: Threads,
) -> Builder<'a> {
    let r = &region.points;
    let n = vor.points.len();
    let mut b = Builder::new(vor, r);
    // Where each cell lies, and a box containing it (the whole plane for cells to clip).
    let whole = [[f64::NEG_INFINITY; 2], [f64::INFINITY; 2]];
    let mut at = vec![
        SiteState {
            bbox: whole,
            walk: u32::MAX,
            side: Side::Near,
        };
        n
    ];
    // A box with a NaN (from a vertex beyond f64) would fail every overlap test.
    let usable = |b: [Point2; 2]| {
        if b.iter().flatten().any(|v| v.is_nan()) {
            whole
        } else {
            b
        }
    };
    let lengths: Vec<usize> = region.rings.iter().map(Vec::len).collect();
    let grid = fast.then(|| BoundaryGrid::new(r, &lengths, n)).flatten();
    if let Some(mut grid) = grid {
        let claimed: Vec<AtomicBool> = kept_sites(vor)
            .iter()
            .map(|&kept| AtomicBool::new(!kept))
            .collect();
        let all = vec![true; vor.vertices.len()];
        // As in `convex_cells`: the first piece listed that meets a site decides it.
        let mut done = vec![0u64; n.div_ceil(64)];
        let mut first_time = |s: u32| {
            let (word, bit) = (s as usize / 64, 1u64 << (s % 64));
            let fresh = done[word] & bit == 0;
            done[word] |= bit;
            fresh
        };
        for piece in star_rings(vor, &all, &claimed, true, threads) {
            for (i, &s) in piece.sites.iter().enumerate() {
                if !first_time(s) {
                    continue;
                }
                let [lo, hi] = piece.boxes[i];
                let state = &mut at[s as usize];
                state.side = grid.classify(vor.points[s as usize], lo, hi);
                state.bbox = usable([lo, hi]);
                if state.side == Side::Inside {
                    let ring = &piece.ring[piece.starts[i] as usize..piece.starts[i + 1] as usize];
                    let first = b.cells.rings_so_far();
                    b.cells.push_ring(ring, false);
                    b.cells.end_cell(s, first);
                }
            }
            for (i, &s) in piece.empty.iter().enumerate() {
                if first_time(s) {
                    let [lo, hi] = piece.empty_boxes[i];
                    // Inside or outside, a collapsed ring is an empty cell; near the
                    // boundary, clipping may leave a sliver.
                    let state = &mut at[s as usize];
                    state.side = grid.classify(vor.points[s as usize], lo, hi);
                    state.bbox = usable([lo, hi]);
                }
            }
        }
        let mut sides = [0; 3];
        for state in &at {
            sides[state.side as usize] += 1;
        }
        b.inside = Some(Inside {
            grid,
            ring_vertices: b.cells.ring_vertices.len(),
            at_point: None,
            sides,
        });
    }
    // Walks start from a kept site (a dropped duplicate has no neighbours).
    let kept = kept_sites(vor);
    let mut prev_first = kept.iter().position(|&k| k).unwrap_or(0) as u32;
    let mut clipper = Clipper::new(vor, r);
    // (site, piece) for every triangle and every cell meeting it with positive area.
    let mut pieces: Vec<(u32, Vec<(Key, L)>)> = Vec::new();
    let mut queue: Vec<u32> = Vec::new();
    let mut star: Vec<Neighbour> = Vec::new();
    let incident = vor.tri.incident_halfedges();
    let from = |s: u32| incident.get(s as usize).copied().unwrap_or(NONE);
    // Region points given twice (rings touching, holes bridged at a shared vertex) are one
    // label: the two triangles along a diagonal then name it alike, so the glue cancels it.
    let mut first_at: Map<[u64; 2], u32> = Map::default();
    let canon: Vec<u32> = (0..r.len() as u32)
        .map(|i| {
            // + 0.0 makes -0.0 into 0.0: the same point.
            let p = r[i as usize];
            *first_at.entry(key2(p)).or_insert(i)
        })
        .collect();
    // Per triangle, a walk over the Delaunay graph from the cell of a corner through the
    // cells that meet the triangle (they form a connected set: they tile it). The walk
    // without the fast path expands exactly the cells whose clip is not empty. With it,
    // it expands every cell not outside whose box meets the triangle's box: a superset,
    // as a cell meeting the triangle has its box meet the triangle's, and an outside cell
    // meets no point of the region. So it still reaches every cell to clip that meets the
    // triangle, and clips it exactly as before: the same pieces, in the same order.
    for (ti, t) in region.triangles.iter().enumerate() {
        let t = t.map(|i| canon[i as usize]);
        let corners = t.map(|i| r[i as usize]);
        let (mut tlo, mut thi) = (corners[0], corners[0]);
        for p in &corners[1..] {
            for k in 0..2 {
                tlo[k] = tlo[k].min(p[k]);
                thi[k] = thi[k].max(p[k]);
            }
        }
        let start = Poly {
            v: t.iter().map(|&i| V::Corner(i)).collect(),
            e: (0..3).map(|k| L::Clip(t[k], t[(k + 1) % 3])).collect(),
        };
        let first = nearest_site(vor, corners[0], prev_first, from, &mut star);
        prev_first = first;
        queue.clear();
        queue.push(first);
        at[first as usize].walk = ti as u32;
        while let Some(s) = queue.pop() {
            let [lo, hi] = at[s as usize].bbox;
            let meets = lo[0] <= thi[0]
                && tlo[0] <= hi[0]
                && lo[1] <= thi[1]
                && tlo[1] <= hi[1]
                && !surely_apart(lo, hi, corners);
            match at[s as usize].side {
                Side::Outside => continue,
                Side::Inside if !meets => continue,
                Side::Inside => {}
                Side::Near => {
                    if !meets {
                        continue;
                    }
                    clipper.set_site(s, from(s));
                    let mut poly = start.clone();
                    if !clipper.clip_cell(&mut poly) {
                        continue;
                    }
                    if poly.v.len() >= 3 {
                        let keyed = clipper.keyed(&poly);
                        if keyed.len() >= 3 {
                            pieces.push((s, keyed));
                        }
                    }
                }
            }
            vor.star(s, from(s), &mut star);
            for n in &star {
                let state = &mut at[n.site as usize];
                if state.walk != ti as u32 {
                    state.walk = ti as u32;
                    queue.push(n.site);
                }
            }
        }
    }
    pieces.sort_by_key(|p| p.0);
    b.register_vertices(pieces.iter().flat_map(|p| {
        p.1.iter().filter_map(|&(k, _)| match k {
            Key::Vertex(c) => Some(c),
            _ => None,
        })
    }));
    for cell in pieces.chunk_by(|p, q| p.0 == q.0) {
        let first_ring = b.cells.rings_so_far();
        glue(&mut b, cell);
        b.cells.end_cell(cell[0].0, first_ring);
    }
    b
}

/// What [`polygon_cells`] knows of one site, in one place: the walks read all of it for each
/// site they meet, in no spatial order (sites are in input order), so one cache line each.
#[derive(Clone, Copy)]
pub(super) struct SiteState {
    /// Contains the exact cell.
    pub(super) bbox: [Point2; 2],
    /// The last triangle whose walk met the site.
    pub(super) walk: u32,
    pub(super) side: Side,
}

/// A site nearest to `q` (its closed cell contains `q`): the greedy walk over the Delaunay
/// graph from site `start`, moving while a neighbour is strictly nearer (exact distance
/// comparisons). On a Delaunay graph a site no neighbour beats is a nearest one. Each step
/// brings the walk strictly nearer, so it ends.
pub(super) fn nearest_site(
    vor: &Voronoi,
    q: Point2,
    start: u32,
    from: impl Fn(u32) -> u32,
    star: &mut Vec<Neighbour>,
) -> u32 {
    let mut s = start;
    loop {
        vor.star(s, from(s), star);
        let here = vor.points[s as usize];
        let nearer = star
            .iter()
            .map(|n| n.site)
            .find(|&u| cmp_dist2(q, vor.points[u as usize], q, here) == Ordering::Less);
        match nearer {
            Some(u) => s = u,
            None => return s,
        }
    }
}

/// Glues the pieces of one cell along the diagonals they share and appends its rings.
pub(super) fn glue(b: &mut Builder, pieces: &[(u32, Vec<(Key, L)>)]) {
    // Directed edges: (piece, position); edge (p, k) runs from pieces[p][k] to the next vertex.
    let edge = |p: usize, k: usize| -> (Key, Key, L) {
        let ring = &pieces[p].1;
        (ring[k].0, ring[(k + 1) % ring.len()].0, ring[k].1.key())
    };
    let total: usize = pieces.iter().map(|p| p.1.len()).sum();
    // The region edges of the pieces by their ends: a table for many, a list searched from
    // its end for few (most cells: one piece, or two), where hashing would cost more. For
    // ends listed twice the last one counts, in both.
    type Ends = (Key, Key, L);
    let mut by_ends: Map<Ends, (usize, usize)> = Map::default();
    let mut listed: Vec<(Ends, (usize, usize))> = Vec::new();
    let few = total <= 32;
    for (p, piece) in pieces.iter().enumerate() {
        for k in 0..piece.1.len() {
            if matches!(piece.1[k].1, L::Clip(..)) {
                if few {
                    listed.push((edge(p, k), (p, k)));
                } else {
                    by_ends.insert(edge(p, k), (p, k));
                }
            }
        }
    }
    let twin = |p: usize, k: usize| -> Option<(usize, usize)> {
        let (a, z, l) = edge(p, k);
        if !matches!(l, L::Clip(..)) {
            None
        } else if few {
            let want = (z, a, l);
            listed.iter().rev().find(|e| e.0 == want).map(|e| e.1)
        } else {
            by_ends.get(&(z, a, l)).copied()
        }
    };
    let succ = |(p, k): (usize, usize)| (p, (k + 1) % pieces[p].1.len());
    // The edge that follows (p, k) on the glued boundary: the next one of its piece, or, where
    // that one is glued away, the one after its twin, and so on around the vertex.
    let next = |e: (usize, usize)| -> (usize, usize) {
        let mut f = succ(e);
        for _ in 0..total {
            match twin(f.0, f.1) {
                Some(t) => f = succ(t),
                None => break,
            }
        }
        f
    };
    let mut seen: Vec<Vec<bool>> = pieces.iter().map(|p| vec![false; p.1.len()]).collect();
    let mut rings: Vec<(Vec<(Key, L)>, f64)> = Vec::new();
    for p in 0..pieces.len() {
        for k in 0..pieces[p].1.len() {
            if seen[p][k] || twin(p, k).is_some() {
                continue;
            }
            let mut ring: Vec<(Key, L)> = Vec::new();
            let mut e = (p, k);
            for _ in 0..=total {
                if seen[e.0][e.1] {
                    break;
                }
                seen[e.0][e.1] = true;
                ring.push(pieces[e.0].1[e.1]);
                e = next(e);
            }
            // Where the boundary goes straight on along one line, a glued diagonal crossed it:
            // not a vertex of the cell. Region corners stay even there, as the neighbour
            // across has them too (the region's boundary touches the edge there).
            let m = ring.len();
            let keep: Vec<(Key, L)> = (0..m)
                .filter(|&i| {
                    matches!(ring[i].0, Key::Corner(_))
                        || ring[(i + m - 1) % m].1.key() != ring[i].1.key()
                })
                .map(|i| ring[i])
                .collect();
            if keep.len() >= 3 {
                let pts: Vec<Point2> = keep.iter().map(|&(key, _)| b.coordinates(key)).collect();
                let area = ring_moments(&pts).0;
                rings.push((keep, area));
            }
        }
    }
    // Parts first, then holes.
    for hole in [false, true] {
        for (ring, area) in &rings {
            if (*area < 0.0) == hole && *area != 0.0 {
                let keys: Vec<Key> = ring.iter().map(|k| k.0).collect();
                b.push_clipped(&keys, hole);
            }
        }
    }
}
