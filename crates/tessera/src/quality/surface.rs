//! The topology of a triangle mesh as given (a surface in 3D, a planar mesh, a soup): counts,
//! Euler characteristic, boundary, manifoldness, orientation, components, genus.
//!
//! Purely combinatorial: faces are index triples, positions are never read. Every count is
//! exact. A face that repeats a vertex (or names one past the end) is *degenerate*: it is
//! counted and left out of everything else; all other faces count, duplicates included, so a
//! face given twice makes its edges carry more faces.

use crate::union_find::UnionFind;
use std::cmp::Ordering;

/// The topology of a triangle mesh, from [`surface`].
///
/// ```
/// // Two triangles sharing an edge: a disk.
/// let s = tessera::quality::surface(&[[0, 1, 2], [0, 2, 3]], 4);
/// assert_eq!((s.edges, s.euler, s.boundary_loops.as_slice()), (5, 1, &[4][..]));
/// assert!(s.oriented && !s.closed());
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub struct Surface {
    /// The vertex count given.
    pub vertices: usize,
    /// Vertices used by no (non-degenerate) face.
    pub unused_vertices: usize,
    /// The faces given.
    pub faces: usize,
    /// Faces that repeat a vertex or name one past the end (left out of everything else).
    pub degenerate_faces: usize,
    /// Faces whose vertex set an earlier face already has (any orientation).
    pub duplicate_faces: usize,
    /// Vertex sets given by more than one face.
    pub duplicated_sets: usize,
    /// Distinct undirected edges.
    pub edges: usize,
    /// V − E + F over the used vertices, the edges and the non-degenerate faces.
    pub euler: i64,
    /// Connected components (faces joined across shared edges).
    pub components: usize,
    /// Edges with exactly one face.
    pub boundary_edges: usize,
    /// The boundary edges' connected pieces, by their number of edges, longest first: for a
    /// manifold mesh each piece is one closed loop (a hole's rim or the outline).
    pub boundary_loops: Vec<usize>,
    /// Edges with more than two faces.
    pub non_manifold_edges: usize,
    /// Vertices whose faces form more than one fan (faces joined across edges at the
    /// vertex): two cones touching at their tips, or a bow tie of triangles.
    pub non_manifold_vertices: usize,
    /// Edges with two faces that use it in the same direction (one of the faces is flipped).
    pub inconsistent_edges: usize,
    /// Every edge with two faces is used once in each direction: the faces are consistently
    /// oriented.
    pub oriented: bool,
    /// The faces could be flipped to be consistently oriented (no Möbius band or Klein bottle
    /// among the two-face edges).
    pub orientable: bool,
    /// The smallest boundary edge (`[a, b]`, `a < b`), if any.
    pub first_boundary_edge: Option<[u32; 2]>,
    /// The smallest edge with more than two faces, if any.
    pub first_non_manifold_edge: Option<[u32; 2]>,
    /// The smallest vertex with more than one fan, if any.
    pub first_non_manifold_vertex: Option<u32>,
    /// The smallest edge used twice in the same direction, if any.
    pub first_inconsistent_edge: Option<[u32; 2]>,
}

impl Surface {
    /// No boundary edges.
    pub fn closed(&self) -> bool {
        self.boundary_edges == 0
    }

    /// No edge with more than two faces and no vertex with more than one fan.
    pub fn manifold(&self) -> bool {
        self.non_manifold_edges == 0 && self.non_manifold_vertices == 0
    }

    /// The genus (the number of handles, summed over the components) of a closed, manifold,
    /// orientable mesh: `(2c − χ) / 2` for c components. `None` otherwise.
    ///
    /// ```
    /// // A tetrahedron's surface: a sphere, genus 0.
    /// let s = tessera::quality::surface(&[[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]], 4);
    /// assert_eq!((s.euler, s.genus()), (2, Some(0)));
    /// ```
    pub fn genus(&self) -> Option<i64> {
        (self.closed() && self.manifold() && self.orientable && self.faces > self.degenerate_faces)
            .then(|| (2 * self.components as i64 - self.euler) / 2)
    }
}

/// The topology of the triangle mesh `faces` over `vertices` vertices. O(F log F).
///
/// ```
/// // An octahedron with one face flipped: closed, but not consistently oriented (three edges
/// // are used twice in the same direction), though it could be.
/// let mut f = vec![[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]];
/// f[0] = [0, 4, 2];
/// let s = tessera::quality::surface(&f, 6);
/// assert!(s.closed() && s.manifold() && s.orientable && !s.oriented);
/// assert_eq!(s.inconsistent_edges, 3);
/// assert_eq!(s.genus(), Some(0));
/// ```
pub fn surface(faces: &[[u32; 3]], vertices: usize) -> Surface {
    let ok = |f: &[u32; 3]| {
        f.iter().all(|&v| (v as usize) < vertices) && f[0] != f[1] && f[1] != f[2] && f[0] != f[2]
    };
    let good: Vec<[u32; 3]> = faces.iter().copied().filter(ok).collect();
    let nf = good.len();

    // Duplicates: faces with equal vertex sets.
    let mut sets: Vec<[u32; 3]> = good
        .iter()
        .map(|f| {
            let mut s = *f;
            s.sort_unstable();
            s
        })
        .collect();
    sets.sort_unstable();
    let (mut duplicate_faces, mut duplicated_sets) = (0, 0);
    for run in sets.chunk_by(|a, b| a == b).filter(|r| r.len() > 1) {
        duplicate_faces += run.len() - 1;
        duplicated_sets += 1;
    }

    // Half-edges by undirected edge: (low, high, face, forward = low → high).
    let mut half: Vec<(u32, u32, u32, bool)> = Vec::with_capacity(3 * nf);
    for (f, t) in good.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            half.push((a.min(b), a.max(b), f as u32, a < b));
        }
    }
    half.sort_unstable();

    let mut used = vec![false; vertices];
    for &v in good.iter().flatten() {
        used[v as usize] = true;
    }
    let used_count = used.iter().filter(|&&u| u).count();

    let mut components = UnionFind::new(nf);
    // Orientation parity: faces x, y in one set with flip[x] ^ flip[y] = parity.
    let mut parity = Parity::new(nf);
    let mut orientable = true;
    // Corners 3f + k joined across edges at their vertex: the fans.
    let mut fans = UnionFind::new(3 * nf);
    let corner = |f: u32, v: u32| {
        let k = good[f as usize].iter().position(|&w| w == v).unwrap_or(0);
        3 * f + k as u32
    };
    let mut boundary = UnionFind::new(vertices);
    let mut boundary_ends: Vec<u32> = Vec::new();
    let (mut edges, mut boundary_edges, mut non_manifold_edges, mut inconsistent_edges) =
        (0, 0, 0, 0);
    let (mut first_boundary_edge, mut first_non_manifold_edge, mut first_inconsistent_edge) =
        (None, None, None);
    for run in half.chunk_by(|x, y| (x.0, x.1) == (y.0, y.1)) {
        edges += 1;
        let (a, b) = (run[0].0, run[0].1);
        match run.len().cmp(&2) {
            Ordering::Less => {
                boundary_edges += 1;
                first_boundary_edge.get_or_insert([a, b]);
                boundary.union(a, b);
                boundary_ends.push(a);
            }
            Ordering::Equal => {
                let same_direction = run[0].3 == run[1].3;
                if same_direction {
                    inconsistent_edges += 1;
                    first_inconsistent_edge.get_or_insert([a, b]);
                }
                // Consistent faces use the edge in opposite directions: equal flips.
                if !parity.join(run[0].2, run[1].2, same_direction) {
                    orientable = false;
                }
            }
            Ordering::Greater => {
                non_manifold_edges += 1;
                first_non_manifold_edge.get_or_insert([a, b]);
            }
        }
        for w in run.windows(2) {
            let (f, g) = (w[0].2, w[1].2);
            components.union(f, g);
            for v in [a, b] {
                fans.union(corner(f, v), corner(g, v));
            }
        }
    }

    // Fans per vertex: distinct roots among its corners.
    let mut roots: Vec<(u32, u32)> = (0..3 * nf as u32)
        .map(|c| (good[(c / 3) as usize][(c % 3) as usize], fans.find(c)))
        .collect();
    roots.sort_unstable();
    roots.dedup();
    let mut non_manifold_vertices = 0;
    let mut first_non_manifold_vertex = None;
    for run in roots.chunk_by(|x, y| x.0 == y.0).filter(|r| r.len() > 1) {
        non_manifold_vertices += 1;
        first_non_manifold_vertex.get_or_insert(run[0].0);
    }

    let mut component_roots: Vec<u32> = (0..nf as u32).map(|f| components.find(f)).collect();
    component_roots.sort_unstable();
    component_roots.dedup();

    // Boundary pieces: edges per root of the boundary vertex sets.
    let mut pieces: Vec<u32> = boundary_ends.iter().map(|&a| boundary.find(a)).collect();
    pieces.sort_unstable();
    let mut boundary_loops: Vec<usize> = pieces.chunk_by(|x, y| x == y).map(<[u32]>::len).collect();
    boundary_loops.sort_unstable_by(|x, y| y.cmp(x));

    Surface {
        vertices,
        unused_vertices: vertices - used_count,
        faces: faces.len(),
        degenerate_faces: faces.len() - nf,
        duplicate_faces,
        duplicated_sets,
        edges,
        euler: used_count as i64 - edges as i64 + nf as i64,
        components: component_roots.len(),
        boundary_edges,
        boundary_loops,
        non_manifold_edges,
        non_manifold_vertices,
        inconsistent_edges,
        oriented: inconsistent_edges == 0,
        orientable,
        first_boundary_edge,
        first_non_manifold_edge,
        first_non_manifold_vertex,
        first_inconsistent_edge,
    }
}

/// Union–find with the parity of each element relative to its root: `join(x, y, p)` records
/// `flip(x) ^ flip(y) = p` and says whether that agrees with what is known.
struct Parity {
    parent: Vec<u32>,
    /// The parity to the parent.
    up: Vec<bool>,
}

impl Parity {
    fn new(n: usize) -> Parity {
        Parity {
            parent: (0..n as u32).collect(),
            up: vec![false; n],
        }
    }

    /// The root of `x` and the parity of `x` relative to it (path compression by halving
    /// keeps the parities right: a node's parity to its grandparent is the sum of two).
    fn find(&mut self, mut x: u32) -> (u32, bool) {
        let mut total = false;
        while self.parent[x as usize] != x {
            let p = self.parent[x as usize];
            let g = self.parent[p as usize];
            let to_g = self.up[x as usize] ^ self.up[p as usize];
            self.parent[x as usize] = g;
            self.up[x as usize] = to_g;
            total ^= to_g;
            x = g;
        }
        (x, total)
    }

    fn join(&mut self, x: u32, y: u32, p: bool) -> bool {
        let ((rx, px), (ry, py)) = (self.find(x), self.find(y));
        if rx == ry {
            return px ^ py == p;
        }
        self.parent[rx as usize] = ry;
        self.up[rx as usize] = px ^ py ^ p;
        true
    }
}
