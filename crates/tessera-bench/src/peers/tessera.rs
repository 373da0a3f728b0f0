//! tessera itself: every 2D `hull::Algorithm`, the 3D hull, the Delaunay triangulation
//! (sequential and parallel), every `triangulate::Method`, the constrained Delaunay
//! triangulation and both polygon engines.

use crate::{CdtPeer, Hull2Peer, Hull3Peer, Kind, Peer, PolygonPeer, Run, TriPeer};
use tessera::hull::{self, Algorithm};

/// One `tessera::hull::Algorithm`.
struct Hull2 {
    id: &'static str,
    name: &'static str,
    algorithm: Algorithm,
}

/// Every 2D algorithm, `Auto` first because the report's ratios are against it.
pub(super) fn hull2_peers() -> Vec<Box<Hull2Peer>> {
    const ALL: [(&str, &str, Algorithm); 9] = [
        ("tessera-auto", "tessera Auto", Algorithm::Auto),
        ("tessera-monotone", "tessera Monotone", Algorithm::Monotone),
        ("tessera-graham", "tessera Graham", Algorithm::Graham),
        (
            "tessera-quickhull",
            "tessera Quickhull",
            Algorithm::Quickhull,
        ),
        (
            "tessera-divide-conquer",
            "tessera DivideConquer",
            Algorithm::DivideConquer,
        ),
        ("tessera-chan", "tessera Chan", Algorithm::Chan),
        (
            "tessera-akl-toussaint",
            "tessera AklToussaint",
            Algorithm::AklToussaint,
        ),
        ("tessera-melkman", "tessera Melkman", Algorithm::Melkman),
        ("tessera-gift-wrap", "tessera GiftWrap", Algorithm::GiftWrap),
    ];
    ALL.into_iter()
        .map(|(id, name, algorithm)| {
            Box::new(Hull2 {
                id,
                name,
                algorithm,
            }) as Box<Hull2Peer>
        })
        .collect()
}

impl Peer<2> for Hull2 {
    fn id(&self) -> &'static str {
        self.id
    }
    fn name(&self) -> &'static str {
        self.name
    }
    fn kind(&self) -> Kind {
        Kind::Tessera
    }
    fn may_hang(&self, dist: &str) -> bool {
        // Gift wrapping is O(nh): quadratic when every point is on the hull.
        self.algorithm == Algorithm::GiftWrap && matches!(dist, "circle" | "disk")
    }
    fn prepare<'a>(&'a self, points: &'a [[f64; 2]]) -> Run<'a> {
        Box::new(move || {
            super::guarded(self.name, || hull::convex_hull(points, self.algorithm))?
                .map(|h| h.len())
                .map_err(|e| e.to_string())
        })
    }
}

/// One way to call tessera's 3D hull.
struct Hull3 {
    id: &'static str,
    name: &'static str,
    call: fn(&[[f64; 3]]) -> Result<tessera::hull3d::Hull3, tessera::Error>,
}

/// The 3D hull: `convex_hull` first (the report's baseline), then every
/// `hull3d::Algorithm` variant.
pub(super) fn hull3_peers() -> Vec<Box<Hull3Peer>> {
    let mut out: Vec<Box<Hull3Peer>> = vec![Box::new(Hull3 {
        id: "tessera",
        name: "tessera hull3d (Auto)",
        call: tessera::hull3d::convex_hull,
    })];
    out.extend(hull3_variants());
    out
}

fn hull3_variants() -> Vec<Box<Hull3Peer>> {
    use tessera::hull3d::{convex_hull_with, Algorithm};
    vec![
        Box::new(Hull3 {
            id: "tessera-incremental",
            name: "tessera hull3d Incremental",
            call: |p| convex_hull_with(p, Algorithm::Incremental),
        }),
        Box::new(Hull3 {
            id: "tessera-divide-conquer",
            name: "tessera hull3d DivideConquer",
            call: |p| convex_hull_with(p, Algorithm::DivideConquer),
        }),
    ]
}

impl Peer<3> for Hull3 {
    fn id(&self) -> &'static str {
        self.id
    }
    fn name(&self) -> &'static str {
        self.name
    }
    fn kind(&self) -> Kind {
        Kind::Tessera
    }
    fn may_hang(&self, _dist: &str) -> bool {
        true
    }
    fn prepare<'a>(&'a self, points: &'a [[f64; 3]]) -> Run<'a> {
        Box::new(move || {
            super::guarded(self.name, || (self.call)(points))?
                .map(|h| h.vertices().len())
                .map_err(|e| e.to_string())
        })
    }
}

/// One of tessera's triangulation calls; `call` returns the number of triangles (or, for
/// [`Kind::Flips`], of flips).
struct Tri {
    id: &'static str,
    name: &'static str,
    kind: Kind,
    slow: bool,
    call: fn(&[[f64; 2]]) -> Result<usize, tessera::Error>,
}

impl Peer<2> for Tri {
    fn id(&self) -> &'static str {
        self.id
    }
    fn name(&self) -> &'static str {
        self.name
    }
    fn kind(&self) -> Kind {
        self.kind
    }
    fn may_hang(&self, _dist: &str) -> bool {
        self.slow
    }
    fn prepare<'a>(&'a self, points: &'a [[f64; 2]]) -> Run<'a> {
        Box::new(move || {
            super::guarded(self.name, || (self.call)(points))?.map_err(|e| e.to_string())
        })
    }
    fn refuses(&self, n: usize) -> Option<String> {
        (self.id == "greedy" && n > greedy::MAX_POINTS)
            .then(|| format!("refused (n > {})", greedy::MAX_POINTS))
    }
}

use tessera::triangulate::{self, greedy, Method};

fn count(t: tessera::Triangulation) -> usize {
    t.triangles().len()
}

/// The Delaunay suite's tessera columns: `delaunay::triangulate` first (the baseline), then
/// `triangulate_parallel`.
pub(super) fn delaunay_peers() -> Vec<Box<TriPeer>> {
    vec![
        Box::new(Tri {
            id: "tessera-delaunay",
            name: "tessera triangulate",
            kind: Kind::Tessera,
            slow: false,
            call: |p| tessera::delaunay::triangulate(p).map(count),
        }),
        Box::new(Tri {
            id: "tessera-parallel",
            name: "tessera triangulate_parallel",
            kind: Kind::Tessera,
            slow: false,
            call: |p| tessera::delaunay::triangulate_parallel(p).map(count),
        }),
    ]
}

/// Every `triangulate::Method` (Delaunay first, the baseline of the seed table) and
/// Lawson's flip count from the scan. The slow constructions run in child processes.
pub(super) fn seed_peers() -> Vec<Box<TriPeer>> {
    let method = |id, name, slow, call| -> Box<TriPeer> {
        Box::new(Tri {
            id,
            name,
            kind: Kind::Tessera,
            slow,
            call,
        })
    };
    vec![
        method("seed-delaunay", "Method::Delaunay", false, |p| {
            triangulate::triangulate(p, Method::Delaunay).map(count)
        }),
        method("scan", "Method::Scan", false, |p| {
            triangulate::triangulate(p, Method::Scan).map(count)
        }),
        method("split", "Method::Split", true, |p| {
            triangulate::triangulate(p, Method::Split).map(count)
        }),
        method("incremental", "Method::Incremental", true, |p| {
            triangulate::triangulate(p, Method::Incremental).map(count)
        }),
        method("greedy", "Method::Greedy", true, |p| {
            triangulate::triangulate(p, Method::Greedy).map(count)
        }),
        method("lawson", "Method::Lawson", true, |p| {
            triangulate::triangulate(p, Method::Lawson).map(count)
        }),
        Box::new(Tri {
            id: "lawson-flips",
            name: "lawson(points, Method::Scan): flips",
            kind: Kind::Flips,
            slow: true,
            call: |p| triangulate::lawson(p, Method::Scan).map(|(_, flips)| flips),
        }),
    ]
}

/// One of tessera's calls on points and segments: `cdt::triangulate`, or
/// `delaunay::triangulate` on the same points (no segments: the CDT's floor).
struct Cdt {
    id: &'static str,
    name: &'static str,
    /// Takes segments (false: refuses an input that has some).
    constrained: bool,
}

impl CdtPeer for Cdt {
    fn id(&self) -> &'static str {
        self.id
    }
    fn name(&self) -> &'static str {
        self.name
    }
    fn kind(&self) -> Kind {
        Kind::Tessera
    }
    fn refuses(&self, segments: &[[u32; 2]]) -> Option<String> {
        (!self.constrained && !segments.is_empty()).then(|| "takes no segments".to_string())
    }
    fn prepare<'a>(&'a self, points: &'a [[f64; 2]], segments: &'a [[u32; 2]]) -> Run<'a> {
        Box::new(move || {
            super::guarded(self.name, || {
                if self.constrained {
                    // `triangles()` builds the compact triangle list (a lazy view): timed, as
                    // the peers' calls return their triangles too.
                    tessera::cdt::triangulate(points, segments).map(|c| c.triangles().len())
                } else {
                    tessera::delaunay::triangulate(points).map(count)
                }
            })?
            .map_err(|e| e.to_string())
        })
    }
}

/// The CDT suite's tessera columns: `cdt::triangulate` (the baseline), then
/// `delaunay::triangulate` (only on the inputs without segments).
pub(super) fn cdt_peers() -> Vec<Box<dyn CdtPeer>> {
    vec![
        Box::new(Cdt {
            id: "tessera-cdt",
            name: "tessera cdt::triangulate",
            constrained: true,
        }),
        Box::new(Cdt {
            id: "tessera-delaunay",
            name: "tessera delaunay::triangulate (no segments)",
            constrained: false,
        }),
    ]
}

/// Rings to the number of triangles.
type PolygonCall = fn(&[Vec<[f64; 2]>]) -> Result<usize, tessera::Error>;

/// One of tessera's polygon triangulations.
struct Polygon {
    id: &'static str,
    name: &'static str,
    /// Quadratic on star polygons (ear clipping: most vertices reflex).
    slow_on_stars: bool,
    call: PolygonCall,
}

impl PolygonPeer for Polygon {
    fn id(&self) -> &'static str {
        self.id
    }
    fn name(&self) -> &'static str {
        self.name
    }
    fn kind(&self) -> Kind {
        Kind::Tessera
    }
    fn may_hang(&self, input: &str) -> bool {
        self.slow_on_stars && input == "star"
    }
    fn prepare<'a>(&'a self, rings: &'a [Vec<[f64; 2]>]) -> Run<'a> {
        Box::new(move || {
            super::guarded(self.name, || (self.call)(rings))?.map_err(|e| e.to_string())
        })
    }
}

/// The polygon suite's tessera columns: `triangulate_with` with the default options (the
/// CDT engine, nesting rule, not strict; the baseline), then ear clipping (`Method::EarClip`,
/// strict checks; earcut-compatible output).
pub(super) fn polygon_peers() -> Vec<Box<dyn PolygonPeer>> {
    use tessera::polygon::{triangulate_with, Method, Options};
    vec![
        Box::new(Polygon {
            id: "tessera-polygon-cdt",
            name: "tessera polygon::triangulate_with (CDT, default options)",
            slow_on_stars: false,
            call: |r| triangulate_with(r, &Options::default()).map(|t| t.triangles.len()),
        }),
        Box::new(Polygon {
            id: "tessera-polygon-earclip",
            name: "tessera polygon::triangulate_with (ear clipping, strict checks)",
            slow_on_stars: true,
            call: |r| {
                let earclip = Options {
                    method: Method::EarClip,
                    ..Options::default()
                };
                triangulate_with(r, &earclip).map(|t| t.triangles.len())
            },
        }),
    ]
}
