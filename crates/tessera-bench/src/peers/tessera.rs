//! tessera itself: every 2D `hull::Algorithm` and the 3D hull.

use crate::{Hull2Peer, Hull3Peer, HullPeer, Kind, Run};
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

impl HullPeer<2> for Hull2 {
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

impl HullPeer<3> for Hull3 {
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
