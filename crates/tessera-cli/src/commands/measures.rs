//! Hull measures for `--measures` and the demo: computed by `tessera::hull::measures` (2D) and
//! `tessera::hull3d::Hull3` (3D), turned here into json, GeoJSON features, picture overlays
//! and caption lines (no geometry is computed here).

use crate::render::svg::Overlay;
use serde_json::{json, Value};
use tessera::hull::measures as m;

/// The measures of one 2D point set; a measure the library cannot give for this input (for
/// instance the closest pair of a single point) is `None` and written as `null`.
pub struct Measures {
    area: f64,
    perimeter: f64,
    diameter: Option<(u32, u32, f64)>,
    width: Option<f64>,
    rect: Option<m::Rect>,
    closest: Option<(u32, u32, f64)>,
}

/// Computes every measure of `points` from their convex hull `hull` (computed once by the
/// caller; the hull measures take it as it is).
pub fn compute(points: &[[f64; 2]], hull: &[u32]) -> Measures {
    Measures {
        area: m::area(points, hull),
        perimeter: m::perimeter(points, hull),
        diameter: m::farthest_pair_of_hull(points, hull),
        width: (!hull.is_empty()).then(|| m::width_of_hull(points, hull)),
        rect: m::min_area_rect_of_hull(points, hull),
        closest: m::closest_pair(points).ok(),
    }
}

impl Measures {
    /// The `"measures"` json object.
    pub fn to_json(&self) -> Value {
        json!({
            "area": self.area,
            "perimeter": self.perimeter,
            "diameter": self.diameter.map(|(i, j, l)| json!({"pair": [i, j], "length": l})),
            "width": self.width,
            "min_area_rect": self.rect.as_ref().map(|r| json!({"corners": r.corners, "area": r.area})),
            "closest_pair": self.closest.map(|(i, j, d)| json!({"pair": [i, j], "distance": d})),
        })
    }

    /// GeoJSON features: the diameter as a LineString and the rectangle as a Polygon.
    pub fn features(&self, points: &[[f64; 2]]) -> Vec<Value> {
        let mut out = Vec::new();
        if let Some((i, j, l)) = self.diameter {
            out.push(json!({"type": "Feature", "properties": {"type": "diameter", "length": l},
                "geometry": {"type": "LineString", "coordinates": [points[i as usize], points[j as usize]]}}));
        }
        if let Some(r) = &self.rect {
            let mut ring = r.corners.to_vec();
            ring.push(r.corners[0]);
            out.push(
                json!({"type": "Feature", "properties": {"type": "min_area_rect", "area": r.area},
                "geometry": {"type": "Polygon", "coordinates": [ring]}}),
            );
        }
        out
    }

    /// Picture overlays: the diameter and the minimum-area rectangle.
    pub fn overlays(&self, points: &[[f64; 2]]) -> Vec<Overlay> {
        let mut out = Vec::new();
        if let Some((i, j, l)) = self.diameter {
            out.push(Overlay {
                label: format!("diameter {}", short(l)),
                color: "#2a9d8f",
                path: vec![points[i as usize], points[j as usize]],
                closed: false,
            });
        }
        if let Some(r) = &self.rect {
            out.push(Overlay {
                label: format!("min-area rectangle, area {}", short(r.area)),
                color: "#264653",
                path: r.corners.to_vec(),
                closed: true,
            });
        }
        out
    }

    /// One line for the demo's summary.
    pub fn summary(&self) -> String {
        let mut s = format!(
            "area {}, perimeter {}",
            short(self.area),
            short(self.perimeter)
        );
        if let Some((i, j, l)) = self.diameter {
            s += &format!(", diameter {} (points {i}-{j})", short(l));
        }
        if let Some(w) = self.width {
            s += &format!(", width {}", short(w));
        }
        s
    }
}

/// The measures of a 3D hull: volume, surface area and the farthest pair.
pub struct Measures3 {
    volume: f64,
    area: f64,
    diameter: (u32, u32, f64),
}

/// Computes the measures of the 3D hull `hull` of `points` (the hull computed once by the
/// caller).
pub fn compute_3d(points: &[[f64; 3]], hull: &tessera::hull3d::Hull3) -> Measures3 {
    Measures3 {
        volume: hull.volume(points),
        area: hull.area(points),
        diameter: hull.farthest_pair(points),
    }
}

impl Measures3 {
    /// The `"measures"` json object (scipy's names: `volume`, `area` of the surface).
    pub fn to_json(&self) -> Value {
        let (i, j, l) = self.diameter;
        json!({
            "volume": self.volume,
            "area": self.area,
            "diameter": {"pair": [i, j], "length": l},
        })
    }

    /// One line for captions, notes and mesh comments.
    pub fn summary(&self) -> String {
        let (i, j, l) = self.diameter;
        format!(
            "volume {}, surface area {}, diameter {} (points {i}-{j})",
            short(self.volume),
            short(self.area),
            short(l)
        )
    }
}

/// Six significant digits, for captions.
fn short(x: f64) -> String {
    let s = format!("{x:.6e}");
    match s.parse::<f64>() {
        Ok(v) if (1e-3..1e7).contains(&v.abs()) => format!("{}", (v * 1e6).round() / 1e6),
        _ => format!("{x:.5e}"),
    }
}
