//! geo: `ConvexHull` (quickhull over geo's robust orientation kernel) and `graham_hull`.

use crate::{Hull2Peer, Kind, Peer, Run};
use geo::algorithm::convex_hull::graham_hull;
use geo::{ConvexHull, Coord, MultiPoint, Point};

/// Both geo adapters.
pub(super) fn peers() -> Vec<Box<Hull2Peer>> {
    vec![Box::new(GeoQuickhull), Box::new(GeoGraham)]
}

/// `MultiPoint::convex_hull`, geo's default (quickhull).
struct GeoQuickhull;

impl Peer<2> for GeoQuickhull {
    fn id(&self) -> &'static str {
        "geo-quickhull"
    }
    fn name(&self) -> &'static str {
        "geo ConvexHull (quickhull)"
    }
    fn kind(&self) -> Kind {
        Kind::Peer
    }
    fn may_hang(&self, _dist: &str) -> bool {
        false
    }
    fn prepare<'a>(&'a self, points: &'a [[f64; 2]]) -> Run<'a> {
        let mp: MultiPoint<f64> = points.iter().map(|&[x, y]| Point::new(x, y)).collect();
        Box::new(move || {
            let hull = super::guarded(self.name(), || mp.convex_hull())?;
            // geo closes the ring by repeating the first vertex.
            Ok(hull.exterior().0.len().saturating_sub(1))
        })
    }
}

/// `graham_hull(points, include_on_hull = false)`.
struct GeoGraham;

impl Peer<2> for GeoGraham {
    fn id(&self) -> &'static str {
        "geo-graham"
    }
    fn name(&self) -> &'static str {
        "geo graham_hull"
    }
    fn kind(&self) -> Kind {
        Kind::Peer
    }
    fn may_hang(&self, _dist: &str) -> bool {
        false
    }
    fn prepare<'a>(&'a self, points: &'a [[f64; 2]]) -> Run<'a> {
        let coords: Vec<Coord<f64>> = points.iter().map(|&[x, y]| Coord { x, y }).collect();
        Box::new(move || {
            super::guarded(self.name(), || {
                // graham_hull sorts its input in place; the copy is what a caller pays too,
                // just as geo's own ConvexHull trait copies before its quickhull.
                let mut scratch = coords.clone();
                graham_hull(&mut scratch, false).0.len().saturating_sub(1)
            })
        })
    }
}
