//! The exact checks before triangulating: rings, simplicity, nesting.

use super::{on_segment, segments_meet, Ring};
use crate::hash::FastMap;
use crate::order::{cmp_yx, key2, same2};
use crate::predicates::{orient2d, Orientation};
use crate::{Error, Point2};

/// The rings with consecutive repeats skipped, the outer ring counter-clockwise and the holes
/// clockwise (their orientation decided exactly at their lowest, then leftmost, vertex).
pub(super) fn rings(input: &[Vec<Point2>], flat: &[Point2]) -> Result<Vec<Ring>, Error> {
    // Ring numbers in messages are the caller's.
    let mut out = Vec::with_capacity(input.len());
    let mut base = 0u32;
    for (r, ring) in input.iter().enumerate() {
        let mut v: Vec<u32> = Vec::with_capacity(ring.len());
        for i in 0..ring.len() as u32 {
            let id = base + i;
            if v.last()
                .map_or(true, |&l| !same2(flat[l as usize], flat[id as usize]))
            {
                v.push(id);
            }
        }
        while v.len() > 1 && same2(flat[v[0] as usize], flat[v[v.len() - 1] as usize]) {
            v.pop();
        }
        remove_spikes(&mut v, flat);
        base += ring.len() as u32;
        if v.len() < 3 {
            if r > 0 {
                // A hole of one or two points covers nothing: skipped.
                continue;
            }
            return Err(Error::TooFewPoints {
                needed: 3,
                found: v.len(),
            });
        }
        let p = |k: usize| flat[v[k] as usize];
        let low = (0..v.len())
            .min_by(|&i, &j| cmp_yx(p(i), p(j)))
            .unwrap_or(0);
        let n = v.len();
        let turn = orient2d(p((low + n - 1) % n), p(low), p((low + 1) % n));
        let want = if r == 0 {
            Orientation::Ccw
        } else {
            Orientation::Cw
        };
        match turn {
            // A flat hole covers nothing: skipped.
            Orientation::Collinear if r > 0 => continue,
            Orientation::Collinear => {
                return Err(Error::Degenerate {
                    what: "the outer ring has no area (its vertices are collinear)",
                })
            }
            t if t != want => v.reverse(),
            _ => {}
        }
        out.push(Ring {
            index: r,
            vertices: v,
        });
    }
    Ok(out)
}

/// Removes zero-width spikes (`a → b → a`: out and back along one segment, common in map
/// data), and the repeats they leave, until none is left. Rare, so whole passes are fine.
fn remove_spikes(v: &mut Vec<u32>, flat: &[Point2]) {
    loop {
        let n = v.len();
        if n < 3 {
            return;
        }
        let p = |k: usize| flat[v[k % n] as usize];
        let Some(i) = (0..n).find(|&i| same2(p(i + n - 1), p(i + 1)) || same2(p(i), p(i + 1)))
        else {
            return;
        };
        if same2(p(i), p(i + 1)) {
            v.remove((i + 1) % n);
        } else {
            // Drop the tip and the copy of its predecessor after it.
            let (tip, back) = (i, (i + 1) % n);
            let (first, second) = (tip.max(back), tip.min(back));
            v.remove(first);
            v.remove(second);
        }
    }
}

/// No two edges meet except consecutive edges of a ring at their shared vertex (and those do
/// not fold back onto each other). Edges are bucketed in a grid over the bounding box, so
/// only nearby pairs are tested: O(n) expected for well-shaped polygons.
pub(super) fn simple(rings: &[Ring], flat: &[Point2]) -> Result<(), Error> {
    // Edge (ring, position): vertices[position] → vertices[position + 1].
    let edges: Vec<(usize, usize)> = rings
        .iter()
        .enumerate()
        .flat_map(|(r, ring)| (0..ring.vertices.len()).map(move |i| (r, i)))
        .collect();
    let ends = |(r, i): (usize, usize)| {
        let v = &rings[r].vertices;
        (v[i], v[(i + 1) % v.len()])
    };
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in flat {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let side = ((edges.len() as f64).sqrt().ceil() as usize).clamp(1, 1024);
    // Halved so that spans near f64::MAX do not overflow; cells only group, never decide.
    let span = [0, 1].map(|k| (hi[k] * 0.5 - lo[k] * 0.5).max(f64::MIN_POSITIVE));
    let cell = |c: f64, k: usize| -> usize {
        let s = (c * 0.5 - lo[k] * 0.5) / span[k] * side as f64;
        (s.max(0.0) as usize).min(side - 1)
    };
    let mut grid: Vec<Vec<u32>> = vec![Vec::new(); side * side];
    for (e, &edge) in edges.iter().enumerate() {
        let (a, b) = ends(edge);
        let (p, q) = (flat[a as usize], flat[b as usize]);
        let (x0, x1) = (cell(p[0].min(q[0]), 0), cell(p[0].max(q[0]), 0));
        let (y0, y1) = (cell(p[1].min(q[1]), 1), cell(p[1].max(q[1]), 1));
        for y in y0..=y1 {
            for x in x0..=x1 {
                grid[y * side + x].push(e as u32);
            }
        }
    }
    for bucket in &grid {
        for (k, &e) in bucket.iter().enumerate() {
            for &f in &bucket[k + 1..] {
                let (ee, ff) = (edges[e as usize], edges[f as usize]);
                let ((a, b), (c, d)) = (ends(ee), ends(ff));
                let (pa, pb, pc, pd) = (
                    flat[a as usize],
                    flat[b as usize],
                    flat[c as usize],
                    flat[d as usize],
                );
                let bad = if same2(pa, pc) || same2(pa, pd) || same2(pb, pc) || same2(pb, pd) {
                    // They share an end point (consecutive edges, or rings touching at a
                    // vertex, which GIS data has): allowed unless they overlap beyond it.
                    let (x, shared, y) = if same2(pb, pc) || same2(pb, pd) {
                        (pa, pb, if same2(pb, pc) { pd } else { pc })
                    } else {
                        (pb, pa, if same2(pa, pc) { pd } else { pc })
                    };
                    let crosses_other = same2(x, y)
                        || (orient2d(x, shared, y) == Orientation::Collinear
                            && (on_segment(x, shared, y) || on_segment(shared, y, x)));
                    // Two shared ends: the same segment twice.
                    crosses_other
                } else {
                    segments_meet(pa, pb, pc, pd)
                };
                if bad {
                    return Err(Error::InvalidArgument {
                        what: format!(
                            "polygon not simple: edge {a}–{b} (ring {}) meets edge {c}–{d} \
                             (ring {})",
                            rings[ee.0].index, rings[ff.0].index
                        ),
                    });
                }
            }
        }
    }
    Ok(())
}

/// Where a ring passes through one point more than once (or rings touch at a vertex), the
/// passes must not cross. Around the point, the side just counter-clockwise of an outgoing
/// edge is interior (it is the edge's left), and so is the side just clockwise of an incoming
/// one; the labels agree on every sector between two edges exactly when the edges alternate,
/// outgoing and incoming, in angular order. [`simple`] allows edges that share an end point,
/// so this is the rest of weak simplicity. Exact: the edges are sorted around the point by
/// half-plane (coordinate comparisons) and [`orient2d`].
pub(super) fn passes(rings: &[Ring], flat: &[Point2]) -> Result<(), Error> {
    // Every pass: (point, previous vertex, next vertex, ring), grouped by point.
    let mut at: Vec<([u64; 2], u32, u32, usize)> = Vec::new();
    for (r, ring) in rings.iter().enumerate() {
        let v = &ring.vertices;
        let n = v.len();
        for i in 0..n {
            at.push((
                key2(flat[v[i] as usize]),
                v[(i + n - 1) % n],
                v[(i + 1) % n],
                r,
            ));
        }
    }
    at.sort_unstable_by_key(|x| x.0);
    let mut ends: Vec<(u32, usize, bool)> = Vec::new();
    for group in at.chunk_by(|x, y| x.0 == y.0).filter(|g| g.len() > 1) {
        let c = [f64::from_bits(group[0].0[0]), f64::from_bits(group[0].0[1])];
        // Each pass's two edge ends, tagged (pass, outgoing?).
        ends.clear();
        for (k, &(_, prev, next, _)) in group.iter().enumerate() {
            ends.push((prev, k, false));
            ends.push((next, k, true));
        }
        // Counter-clockwise from the direction of +x: first the upper half-plane.
        let lower = |p: Point2| p[1] < c[1] || (p[1] == c[1] && p[0] < c[0]);
        ends.sort_by(|x, y| {
            let (p, q) = (flat[x.0 as usize], flat[y.0 as usize]);
            lower(p)
                .cmp(&lower(q))
                .then_with(|| match orient2d(c, p, q) {
                    Orientation::Ccw => std::cmp::Ordering::Less,
                    Orientation::Cw => std::cmp::Ordering::Greater,
                    Orientation::Collinear => std::cmp::Ordering::Equal,
                })
        });
        let m = ends.len();
        for i in 0..m {
            let (_, k, out) = ends[i];
            let (_, k2, out2) = ends[(i + 1) % m];
            if out == out2 {
                let (r1, r2) = (group[k].3, group[k2].3);
                return Err(Error::InvalidArgument {
                    what: if r1 == r2 {
                        format!(
                            "polygon not simple: ring {} crosses itself at ({}, {}), which it \
                             passes through more than once",
                            rings[r1].index, c[0], c[1]
                        )
                    } else {
                        format!(
                            "polygon not simple: rings {} and {} cross at their common vertex \
                             ({}, {})",
                            rings[r1].index, rings[r2].index, c[0], c[1]
                        )
                    },
                });
            }
        }
    }
    Ok(())
}

/// Winding number of the ring around `p` (not on the ring), exactly.
fn winding(ring: &Ring, flat: &[Point2], p: Point2) -> i32 {
    let v = &ring.vertices;
    let mut w = 0;
    for i in 0..v.len() {
        let (a, b) = (flat[v[i] as usize], flat[v[(i + 1) % v.len()] as usize]);
        if a[1] <= p[1] && b[1] > p[1] && orient2d(a, b, p) == Orientation::Ccw {
            w += 1;
        } else if b[1] <= p[1] && a[1] > p[1] && orient2d(a, b, p) == Orientation::Cw {
            w -= 1;
        }
    }
    w
}

/// Every hole inside the outer ring and outside the others. No edges meet (checked before),
/// so one vertex of a ring decides its position.
pub(super) fn nesting(rings: &[Ring], flat: &[Point2]) -> Result<(), Error> {
    let mut owners: FastMap<[u64; 2], usize> = FastMap::default();
    for (r, ring) in rings.iter().enumerate() {
        for &v in &ring.vertices {
            let o = owners.entry(key2(flat[v as usize])).or_insert(r);
            if *o != r {
                *o = usize::MAX;
            }
        }
    }
    for (h, hole) in rings.iter().enumerate().skip(1) {
        // A vertex that touches no other ring decides (a hole touching rings at every vertex
        // is a shape the simplicity check already limits; it is taken as placed).
        let Some(&first) = hole
            .vertices
            .iter()
            .find(|&&v| owners.get(&key2(flat[v as usize])) == Some(&h))
        else {
            continue;
        };
        let p = flat[first as usize];
        let name = hole.index;
        if winding(&rings[0], flat, p) == 0 {
            return Err(Error::InvalidArgument {
                what: format!("hole {name} (vertex {first}) is outside the outer ring"),
            });
        }
        for (g, other) in rings.iter().enumerate().skip(1) {
            if g != h && winding(other, flat, p) != 0 {
                return Err(Error::InvalidArgument {
                    what: format!(
                        "hole {name} (vertex {first}) is inside hole {}",
                        other.index
                    ),
                });
            }
        }
    }
    Ok(())
}
