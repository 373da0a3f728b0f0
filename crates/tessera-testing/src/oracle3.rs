//! Brute-force 3D hull oracle and an exact validator of [`Hull3`] outputs.
//!
//! Both use only [`tessera::predicates`] and coordinate comparisons. The oracle is O(n^4); use it
//! for n up to a few dozen points.

use std::collections::{BTreeSet, HashMap};
use tessera::hull3d::Hull3;
use tessera::predicates::{orient2d, orient3d, Orientation, PlaneSide};
use tessera::Point3;

/// The brute-force answer: extreme points and facets.
///
/// ```
/// use tessera_testing::oracle3::{brute_force_hull3, OracleHull3};
/// let pts = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// let h: OracleHull3 = brute_force_hull3(&pts).unwrap();
/// assert_eq!(h.vertices, vec![0, 1, 2, 3]);
/// assert_eq!(h.facets, vec![vec![0, 1, 2], vec![0, 1, 3], vec![0, 2, 3], vec![1, 2, 3]]);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OracleHull3 {
    /// Extreme points (smallest index among duplicates), ascending.
    pub vertices: Vec<u32>,
    /// Each facet as its ascending list of extreme points; the list is sorted.
    pub facets: Vec<Vec<u32>>,
}

fn proj(p: Point3, axis: usize) -> [f64; 2] {
    match axis {
        0 => [p[1], p[2]],
        1 => [p[2], p[0]],
        _ => [p[0], p[1]],
    }
}

fn collinear(a: Point3, b: Point3, c: Point3) -> bool {
    (0..3).all(|ax| orient2d(proj(a, ax), proj(b, ax), proj(c, ax)) == Orientation::Collinear)
}

fn same(a: Point3, b: Point3) -> bool {
    a[0] == b[0] && a[1] == b[1] && a[2] == b[2]
}

/// Strictly between `a` and `b` on a line through them (the three points are collinear).
fn strictly_between(a: Point3, v: Point3, b: Point3) -> bool {
    (0..3).any(|k| (a[k] < v[k] && v[k] < b[k]) || (b[k] < v[k] && v[k] < a[k]))
}

/// The brute-force hull: a triple of distinct non-collinear points spans a facet plane iff no
/// point is strictly on one of its sides; the facet's extreme points are the endpoints of the
/// 2D hull edges of the points on that plane (pairs with every point weakly on one side and
/// the collinear ones inside the segment). `None` for flat input (no facet plane). O(n^4).
///
/// ```
/// use tessera_testing::oracle3::brute_force_hull3;
/// let mut pts = tessera_testing::gen3::cubic_grid(2);
/// pts.push([0.5, 0.5, 0.0]);
/// let h = brute_force_hull3(&pts).unwrap();
/// assert_eq!(h.vertices, (0..8).collect::<Vec<u32>>());
/// assert_eq!(h.facets.len(), 6);
/// ```
pub fn brute_force_hull3(points: &[Point3]) -> Option<OracleHull3> {
    let n = points.len();
    let uniq: Vec<u32> = (0..n as u32)
        .filter(|&i| (0..i).all(|j| !same(points[j as usize], points[i as usize])))
        .collect();
    let p = |i: u32| points[i as usize];
    let mut planes: BTreeSet<Vec<u32>> = BTreeSet::new();
    for (x, &i) in uniq.iter().enumerate() {
        for (y, &j) in uniq.iter().enumerate().skip(x + 1) {
            for &k in uniq.iter().skip(y + 1) {
                if collinear(p(i), p(j), p(k)) {
                    continue;
                }
                let (mut above, mut below) = (false, false);
                let mut on = Vec::new();
                for &q in &uniq {
                    match orient3d(p(i), p(j), p(k), p(q)) {
                        PlaneSide::Above => above = true,
                        PlaneSide::Below => below = true,
                        PlaneSide::On => on.push(q),
                    }
                }
                if !(above && below) && (above || below) {
                    planes.insert(on);
                }
            }
        }
    }
    if planes.is_empty() {
        return None;
    }
    let mut vertices = BTreeSet::new();
    let mut facets = Vec::new();
    for on in &planes {
        // A projection in which the plane does not collapse.
        let (i, j, k) = first_triangle(points, on)?;
        let ax = (0..3).find(|&ax| {
            orient2d(proj(p(i), ax), proj(p(j), ax), proj(p(k), ax)) != Orientation::Collinear
        })?;
        let mut ext = BTreeSet::new();
        for &u in on {
            for &w in on {
                if u == w {
                    continue;
                }
                let (mut left, mut right, mut outside) = (false, false, false);
                for &q in on {
                    match orient2d(proj(p(u), ax), proj(p(w), ax), proj(p(q), ax)) {
                        Orientation::Ccw => left = true,
                        Orientation::Cw => right = true,
                        Orientation::Collinear => {
                            if q != u && q != w && !strictly_between(p(u), p(q), p(w)) {
                                outside = true;
                            }
                        }
                    }
                }
                if !(outside || left && right) {
                    ext.insert(u);
                    ext.insert(w);
                }
            }
        }
        vertices.extend(ext.iter().copied());
        facets.push(ext.into_iter().collect::<Vec<u32>>());
    }
    facets.sort();
    Some(OracleHull3 {
        vertices: vertices.into_iter().collect(),
        facets,
    })
}

fn first_triangle(points: &[Point3], ids: &[u32]) -> Option<(u32, u32, u32)> {
    let p = |i: u32| points[i as usize];
    for (x, &i) in ids.iter().enumerate() {
        for (y, &j) in ids.iter().enumerate().skip(x + 1) {
            for &k in ids.iter().skip(y + 1) {
                if !collinear(p(i), p(j), p(k)) {
                    return Some((i, j, k));
                }
            }
        }
    }
    None
}

/// Exact validation of a 3D hull, returning the first violation found:
/// faces are non-degenerate triangles of valid distinct indices; every directed edge is used
/// once and its reverse once (a closed oriented 2-manifold), each vertex's faces form one
/// cycle, `neighbors()` matches, V − E + F = 2; `vertices()` is the ascending set of face
/// vertices; no point is strictly above any face (exact orient3d, O(F·n)); every vertex is
/// extreme (its incident faces span at least three distinct planes) and is the smallest index
/// among its exact duplicates.
///
/// ```
/// let pts = tessera_testing::gen3::sphere(50, 3);
/// let hull = tessera::hull3d::convex_hull(&pts).unwrap();
/// assert_eq!(tessera_testing::oracle3::validate_hull3(&pts, &hull), Ok(()));
/// ```
pub fn validate_hull3(points: &[Point3], hull: &Hull3) -> Result<(), String> {
    let n = points.len();
    let faces = hull.faces();
    let p = |i: u32| points[i as usize];
    if faces.len() < 4 {
        return Err(format!("only {} faces", faces.len()));
    }
    let mut dir: HashMap<(u32, u32), usize> = HashMap::new();
    for (f, &[a, b, c]) in faces.iter().enumerate() {
        if [a, b, c].iter().any(|&v| v as usize >= n) {
            return Err(format!("face {f} has an index out of range"));
        }
        if a == b || b == c || a == c {
            return Err(format!("face {f} repeats a vertex"));
        }
        if collinear(p(a), p(b), p(c)) {
            return Err(format!("face {f} = {:?} has zero area", [a, b, c]));
        }
        for (u, w) in [(a, b), (b, c), (c, a)] {
            if dir.insert((u, w), f).is_some() {
                return Err(format!("directed edge {u}->{w} is used twice"));
            }
        }
    }
    for &(u, w) in dir.keys() {
        if !dir.contains_key(&(w, u)) {
            return Err(format!(
                "edge {u}->{w} has no twin: the surface is not closed"
            ));
        }
    }
    let nb = hull.neighbors();
    if nb.len() != faces.len() {
        return Err("neighbors() has the wrong length".into());
    }
    for (f, fv) in faces.iter().enumerate() {
        for k in 0..3 {
            let twin = dir[&(fv[(k + 1) % 3], fv[k])];
            if nb[f][k] as usize != twin {
                return Err(format!("neighbors()[{f}][{k}] is {} not {twin}", nb[f][k]));
            }
        }
    }
    let mut verts: Vec<u32> = faces.iter().flatten().copied().collect();
    verts.sort_unstable();
    verts.dedup();
    if verts != hull.vertices() {
        return Err("vertices() is not the ascending set of face vertices".into());
    }
    let (v, e, f) = (verts.len() as i64, dir.len() as i64 / 2, faces.len() as i64);
    if v - e + f != 2 {
        return Err(format!("V - E + F = {v} - {e} + {f} != 2"));
    }
    // One cycle of faces around each vertex: walk the fan via "next edge out of v".
    let mut incident: HashMap<u32, Vec<usize>> = HashMap::new();
    for (fi, fv) in faces.iter().enumerate() {
        for &x in fv {
            incident.entry(x).or_default().push(fi);
        }
    }
    for (&x, inc) in &incident {
        let f0 = inc[0];
        let mut fi = f0;
        let mut count = 0;
        loop {
            let fv = faces[fi];
            let k = fv.iter().position(|&w| w == x).unwrap_or(0);
            let prev = fv[(k + 2) % 3];
            fi = dir[&(x, prev)];
            count += 1;
            if fi == f0 || count > inc.len() {
                break;
            }
        }
        if count != inc.len() {
            return Err(format!("vertex {x} is not a manifold vertex"));
        }
        // Distinct planes among the incident faces.
        let mut reps: Vec<usize> = Vec::new();
        for &g in inc {
            let gv = faces[g];
            let fresh = reps.iter().all(|&r| {
                let rv = faces[r];
                !gv.iter()
                    .all(|&w| orient3d(p(rv[0]), p(rv[1]), p(rv[2]), p(w)) == PlaneSide::On)
            });
            if fresh {
                reps.push(g);
            }
        }
        if reps.len() < 3 {
            return Err(format!(
                "vertex {x} is not extreme: its faces span {} plane(s)",
                reps.len()
            ));
        }
        if let Some(j) = (0..x).find(|&j| same(p(j), p(x))) {
            return Err(format!("vertex {x} duplicates the smaller index {j}"));
        }
    }
    for (fi, &[a, b, c]) in faces.iter().enumerate() {
        for (q, &pt) in points.iter().enumerate() {
            if orient3d(p(a), p(b), p(c), pt) == PlaneSide::Above {
                return Err(format!(
                    "point {q} is strictly outside face {fi} = {:?}",
                    [a, b, c]
                ));
            }
        }
    }
    Ok(())
}
