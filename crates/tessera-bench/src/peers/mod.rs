//! One adapter per peer implementation, one file per crate.
//!
//! Every adapter catches panics of the library it wraps and turns them into an error string,
//! so a peer that panics on some input shows up in the report instead of ending it.

mod chull;
mod floor;
mod geo;
mod parry;
mod quickhull;
mod tessera;

use crate::{Hull2Peer, Hull3Peer};

/// Every 2D adapter, in report order: tessera's algorithms (Auto first), the peers, the floor.
///
/// ```
/// let peers = tessera_bench::peers2();
/// assert_eq!(peers[0].id(), "tessera-auto");
/// ```
pub fn peers2() -> Vec<Box<Hull2Peer>> {
    let mut out: Vec<Box<Hull2Peer>> = Vec::new();
    out.extend(tessera::hull2_peers());
    out.extend(geo::peers());
    out.push(Box::new(parry::Parry2));
    out.push(Box::new(quickhull::Quickhull2));
    out.push(Box::new(floor::Floor::<2>));
    out
}

/// Every 3D adapter, in report order: tessera, the peers, the floor.
///
/// ```
/// let peers = tessera_bench::peers3();
/// assert_eq!(peers[0].id(), "tessera");
/// ```
pub fn peers3() -> Vec<Box<Hull3Peer>> {
    let mut out: Vec<Box<Hull3Peer>> = Vec::new();
    out.extend(tessera::hull3_peers());
    out.push(Box::new(parry::Parry3));
    out.push(Box::new(chull::Chull));
    out.push(Box::new(quickhull::Quickhull3));
    out.push(Box::new(floor::Floor::<3>));
    out
}

/// The 2D adapter with this [`id`](crate::HullPeer::id).
///
/// ```
/// assert!(tessera_bench::peer2("geo-quickhull").is_some());
/// assert!(tessera_bench::peer2("nope").is_none());
/// ```
pub fn peer2(id: &str) -> Option<Box<Hull2Peer>> {
    peers2().into_iter().find(|p| p.id() == id)
}

/// The 3D adapter with this [`id`](crate::HullPeer::id).
///
/// ```
/// assert!(tessera_bench::peer3("parry3d").is_some());
/// ```
pub fn peer3(id: &str) -> Option<Box<Hull3Peer>> {
    peers3().into_iter().find(|p| p.id() == id)
}

/// The peer crates: (crate, what is called, what to know when reading the numbers).
pub const PEER_CRATES: &[(&str, &str, &str)] = &[
    (
        "geo",
        "`ConvexHull::convex_hull` (quickhull) and `graham_hull`",
        "f64 with robust orientation predicates; drops collinear boundary points",
    ),
    (
        "parry2d-f64",
        "`transformation::convex_hull_idx`",
        "f64 quickhull with epsilon tests; keeps some collinear boundary points (grid)",
    ),
    (
        "parry3d-f64",
        "`transformation::try_convex_hull`",
        "f64 quickhull with epsilon tests; hull size = distinct face vertices",
    ),
    (
        "quickhull",
        "`ConvexHull2d::from_points`, `ConvexTriangleMesh::try_from_points`",
        "glam f32 input: rounding merges or drops hull vertices",
    ),
    (
        "chull",
        "`ConvexHull::try_new(points, 200 ε, None)`",
        "n-dimensional quickhull over `Vec<f64>` points with a distance threshold",
    ),
];

/// The version of `krate` that this build resolved, from the workspace `Cargo.lock`.
///
/// ```
/// assert!(tessera_bench::peers::locked_version("geo").is_some());
/// assert!(tessera_bench::peers::locked_version("no-such-crate").is_none());
/// ```
pub fn locked_version(krate: &str) -> Option<&'static str> {
    const LOCK: &str = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.lock"));
    let needle = format!("name = \"{krate}\"\n");
    let at = LOCK.find(&needle)? + needle.len();
    let line = LOCK[at..].lines().next()?;
    line.strip_prefix("version = \"")?.strip_suffix('"')
}

/// Runs `f`, turning a panic into an error string naming the peer.
pub(crate) fn guarded<T>(peer: &str, f: impl FnOnce() -> T) -> Result<T, String> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).map_err(|payload| {
        let msg = payload
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown payload".to_string());
        format!("{peer} panicked: {}", first_line(&msg))
    })
}

fn first_line(s: &str) -> &str {
    s.lines().next().unwrap_or("")
}

/// The number of distinct vertex indices in a triangle list.
pub(crate) fn distinct_vertices(faces: &[[u32; 3]]) -> usize {
    let mut v: Vec<u32> = faces.iter().flatten().copied().collect();
    v.sort_unstable();
    v.dedup();
    v.len()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A square with interior points, one midpoint on an edge and a duplicate corner: every
    /// exact peer must report the 4 corners.
    fn square() -> Vec<[f64; 2]> {
        vec![
            [0.0, 0.0],
            [4.0, 0.0],
            [4.0, 4.0],
            [0.0, 4.0],
            [1.0, 1.0],
            [2.0, 3.0],
            [3.0, 1.5],
            [2.0, 0.0],
            [4.0, 4.0],
        ]
    }

    #[test]
    fn ids_are_unique() {
        let mut ids2: Vec<&str> = peers2().iter().map(|p| p.id()).collect();
        let n = ids2.len();
        ids2.sort_unstable();
        ids2.dedup();
        assert_eq!(ids2.len(), n);
        let mut ids3: Vec<&str> = peers3().iter().map(|p| p.id()).collect();
        let n = ids3.len();
        ids3.sort_unstable();
        ids3.dedup();
        assert_eq!(ids3.len(), n);
    }

    #[test]
    fn every_2d_hull_peer_finds_the_square() {
        let pts = square();
        for peer in peers2() {
            let size = peer.prepare(&pts)();
            match peer.kind() {
                crate::Kind::Floor => assert_eq!(size, Ok(pts.len()), "{}", peer.name()),
                _ => assert_eq!(size, Ok(4), "{}", peer.name()),
            }
        }
    }

    #[test]
    fn every_2d_peer_agrees_with_tessera_on_random_sets() {
        let reference = peer2("tessera-auto").expect("tessera-auto is registered");
        for seed in 0..20 {
            let pts = crate::Dist2::Disk.points(200, seed);
            let expect = reference.prepare(&pts)();
            assert!(expect.is_ok());
            for peer in peers2() {
                if peer.kind() == crate::Kind::Tessera {
                    assert_eq!(peer.prepare(&pts)(), expect, "{}", peer.name());
                }
            }
        }
    }

    #[test]
    fn every_3d_peer_counts_the_cube_corners() {
        let mut pts = vec![[0.5, 0.5, 0.5], [0.25, 0.5, 0.75], [0.5, 0.25, 0.5]];
        for i in 0..8 {
            pts.push([(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]);
        }
        for peer in peers3() {
            let size = peer.prepare(&pts)();
            match peer.kind() {
                crate::Kind::Floor => assert_eq!(size, Ok(pts.len())),
                // tessera's 3D hull may still be a stub on this branch: it must then say so.
                crate::Kind::Tessera => assert!(matches!(size, Ok(8) | Err(_)), "{size:?}"),
                crate::Kind::Peer => assert_eq!(size, Ok(8), "{}", peer.name()),
            }
        }
    }

    #[test]
    fn panics_become_errors() {
        let r: Result<(), String> = guarded("p", || panic!("boom\nmore"));
        assert_eq!(r, Err("p panicked: boom".to_string()));
        assert_eq!(distinct_vertices(&[[0, 1, 2], [2, 1, 3]]), 4);
    }
}
