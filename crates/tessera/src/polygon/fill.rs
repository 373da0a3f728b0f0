//! Polygons through the constrained Delaunay triangulation: the rings' edges are the segments,
//! each triangle's winding number is found by one walk across the triangulation (crossing an
//! edge changes it by the signed count of ring edges on it), and the fill rule keeps the
//! triangles inside.

use super::{Fill, Triangulated};
use crate::cdt::Cdt;
use crate::order::{cmp_yx, same2};
use crate::predicates::{dot_sign, orient2d, Orientation};
use crate::triangulation::NONE;
use crate::{Error, Point2, PolygonDefect, RingEdge};
use std::cmp::Ordering;

/// The rings' edges as segments, with where each came from.
pub(super) struct Rings {
    pub(super) flat: Vec<Point2>,
    pub(super) segments: Vec<[u32; 2]>,
    /// Per segment: the ring edge it is, positions as given.
    pub(super) origin: Vec<RingEdge>,
    /// Per segment: +1, or −1 where the nesting rule turns its ring around (an outer ring
    /// given clockwise, a hole counter-clockwise).
    pub(super) nesting_sign: Vec<i32>,
}

/// The segments of `rings`: consecutive distinct vertices (a repeated vertex, such as the
/// closing one, makes no edge). A ring of one or two distinct points adds only points.
pub(super) fn segments(rings: &[Vec<Point2>]) -> Result<Rings, Error> {
    let flat: Vec<Point2> = rings.iter().flatten().copied().collect();
    crate::input::check_points(&flat)?;
    if rings.is_empty() {
        return Err(Error::TooFewPoints {
            needed: 3,
            found: 0,
        });
    }
    // At most one segment a point.
    let mut out = Rings {
        flat: Vec::new(),
        segments: Vec::with_capacity(flat.len()),
        origin: Vec::with_capacity(flat.len()),
        nesting_sign: Vec::with_capacity(flat.len()),
    };
    let mut base = 0u32;
    for (r, ring) in rings.iter().enumerate() {
        let v = super::check::ring_vertices(base, ring.len(), flat.as_slice());
        if r == 0 {
            let found = distinct_up_to_3(v.iter().map(|&i| flat[i as usize]));
            if found < 3 {
                return Err(Error::TooFewPoints { needed: 3, found });
            }
        }
        if v.len() >= 3 {
            let sign = orientation(&v, &flat);
            let want = if r == 0 { 1 } else { -1 };
            let s = if sign == 0 { 1 } else { sign * want };
            let n = v.len();
            for k in 0..n {
                let (a, b) = (v[k], v[(k + 1) % n]);
                out.segments.push([a, b]);
                out.origin.push(RingEdge {
                    ring: r,
                    from: (a - base) as usize,
                    to: (b - base) as usize,
                });
                out.nesting_sign.push(s);
            }
        }
        base += ring.len() as u32;
    }
    out.flat = flat;
    Ok(out)
}

/// How many distinct points `points` has, counting no further than 3.
fn distinct_up_to_3(points: impl Iterator<Item = Point2>) -> usize {
    let mut seen: [Point2; 2] = [[0.0; 2]; 2];
    let mut found = 0;
    for p in points {
        if seen[..found].iter().all(|&q| !same2(p, q)) {
            if found == 2 {
                return 3;
            }
            seen[found] = p;
            found += 1;
        }
    }
    found
}

/// Sets the nesting signs from rings the checks oriented exactly (simple rings: the turn at
/// the lowest vertex), in place of the rounded area signs of [`segments`].
pub(super) fn orient_as(rings: &mut Rings, checked: &[super::Ring]) {
    let mut sign = vec![None; rings.origin.last().map_or(0, |e| e.ring + 1)];
    for ring in checked {
        if let Some(s) = sign.get_mut(ring.index) {
            *s = Some(if ring.reversed { -1 } else { 1 });
        }
    }
    for (edge, s) in rings.origin.iter().zip(&mut rings.nesting_sign) {
        if let Some(Some(exact)) = sign.get(edge.ring) {
            *s = *exact;
        }
    }
}

/// The ring's orientation for the nesting rule: +1 counter-clockwise, −1 clockwise, 0 flat.
/// The sign of its signed area (the shoelace sum about its first vertex, rounded: a ring that
/// crosses itself has lobes of both turns, and the larger decides, as in earcut); where that
/// sum is zero, the exact turn at the lowest vertex.
fn orientation(v: &[u32], flat: &[Point2]) -> i32 {
    let p = |k: usize| flat[v[k % v.len()] as usize];
    let n = v.len();
    let o = p(0);
    let mut area = 0.0;
    for k in 1..n {
        let (a, b) = (p(k), p(k + 1));
        area += (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    }
    if area > 0.0 {
        return 1;
    }
    if area < 0.0 {
        return -1;
    }
    let low = (0..n).min_by(|&i, &j| cmp_yx(p(i), p(j))).unwrap_or(0);
    let prev = p(low + n - 1);
    for k in 1..n {
        match orient2d(prev, p(low), p(low + k)) {
            Orientation::Ccw => return 1,
            Orientation::Cw => return -1,
            Orientation::Collinear => {}
        }
    }
    0
}

/// Triangulates the rings by the fill rule over their CDT (with `extra` isolated points).
pub(super) fn triangulate(rings: &Rings, fill: Fill) -> Result<Triangulated, Error> {
    let cdt = crate::cdt::triangulate(&rings.flat, &rings.segments)?;
    Ok(inside(cdt, rings, fill))
}

/// Is every ring edge a single edge of `cdt`, alone on it, with no crossing anywhere? Then no
/// two ring edges cross, overlap or end on each other: what the exact simplicity check would
/// find, known from the CDT in O(n).
pub(super) fn clean(cdt: &Cdt, rings: &Rings) -> bool {
    if !cdt.steiner().is_empty() || !cdt.snapped().is_empty() || !cdt.cut_segments().is_empty() {
        return false;
    }
    let constraints = cdt.constraints();
    constraints.len() == rings.segments.len() && constraints.iter().all(|(_, s)| s.len() == 1)
}

/// The triangles of `cdt` inside the rings by the fill rule.
pub(super) fn inside(cdt: Cdt, rings: &Rings, fill: Fill) -> Triangulated {
    let wind = winding(&cdt, rings, fill);
    let inside = |w: i32| match fill {
        Fill::Nesting => w > 0,
        Fill::EvenOdd => w % 2 != 0,
        Fill::NonZero => w != 0,
    };
    let triangles: Vec<[u32; 3]> = cdt
        .triangles()
        .iter()
        .zip(&wind)
        .filter(|(_, &w)| inside(w))
        .map(|(t, _)| *t)
        .collect();
    let steiner: Vec<u32> = cdt.steiner().iter().map(|s| s.vertex).collect();
    Triangulated {
        points: cdt.points().to_vec(),
        triangles,
        steiner,
        cdt: Some(cdt),
    }
}

/// The winding number of every triangle: 0 outside the hull, and across an edge `x → y` (the
/// triangle on its left) it drops by the number of ring edges running `x → y` on it, less
/// those running `y → x`. One walk over the triangles.
fn winding(cdt: &Cdt, rings: &Rings, fill: Fill) -> Vec<i32> {
    let tris = cdt.triangles();
    let he = cdt.halfedges();
    let pts = cdt.points();
    let delta = |e: usize| -> i32 {
        if !cdt.is_constrained(e as u32) {
            return 0;
        }
        let t = tris[e / 3];
        let (i, j) = (t[e % 3], t[(e + 1) % 3]);
        let (x, y) = (pts[i as usize], pts[j as usize]);
        cdt.edge_segments(e as u32)
            .iter()
            .map(|&s| {
                let [a, b] = rings.segments[s as usize];
                // The segment itself (the common case) needs no predicate.
                let dir = if [a, b] == [i, j] {
                    1
                } else if [a, b] == [j, i] {
                    -1
                } else {
                    match dot_sign(x, y, pts[a as usize], pts[b as usize]) {
                        Ordering::Less => -1,
                        _ => 1,
                    }
                };
                let sign = match fill {
                    Fill::Nesting => rings.nesting_sign[s as usize],
                    _ => 1,
                };
                dir * sign
            })
            .sum()
    };
    let mut w = vec![i32::MIN; tris.len()];
    let mut stack = Vec::new();
    for t in 0..tris.len() {
        if w[t] != i32::MIN {
            continue;
        }
        // A start on the hull: the outside has winding 0.
        let Some(e) = (0..3).map(|k| 3 * t + k).find(|&e| he[e] == NONE) else {
            continue;
        };
        w[t] = delta(e);
        stack.push(t);
        while let Some(t) = stack.pop() {
            for k in 0..3 {
                let e = 3 * t + k;
                let h = he[e];
                if h == NONE {
                    continue;
                }
                let u = h as usize / 3;
                if w[u] == i32::MIN {
                    w[u] = w[t] - delta(e);
                    stack.push(u);
                }
            }
        }
    }
    w
}

/// The defect to report when a result needs Steiner points that the caller cannot be told
/// about: the first crossing, by its two ring edges.
pub(super) fn crossing(rings: &Rings, cdt: &Cdt) -> Option<Error> {
    let st = cdt.steiner().iter().find(|s| s.segments.len() > 1)?;
    let edge = |s: u32| rings.origin[s as usize];
    Some(Error::InvalidPolygon(PolygonDefect::Crossing {
        edges: [edge(st.segments[0]), edge(st.segments[1])],
        at: cdt.points()[st.vertex as usize],
    }))
}
