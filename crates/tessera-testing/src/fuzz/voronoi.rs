//! Voronoi cells clipped to regions: they tile each region.

use super::{expect_input_error, points2, points_literal};
use crate::oracle2;
use tessera::{Error, Point2};

/// Voronoi cells of the decoded sites (up to 120), clipped to three regions around them (the
/// box enlarged, a box cutting through them, a square with a square hole: the convex and the
/// polygon paths): the cells tile each region (their areas sum to its area, relative 1e-9,
/// wherever the areas are normal numbers), every directed cell edge is used once and its
/// reverse, if used, by another cell, and none has length zero (where the sites are far
/// enough apart for the coordinates to resolve their cells), a kept site strictly inside the
/// region has a non-empty cell (it lies in it) and no coordinate is NaN, dropped duplicates
/// have empty ones; [`tessera::voronoi::Voronoi::cells`]
/// and [`tessera::voronoi::Voronoi::into_cells`] agree. Bad input (non-finite, fewer than 2
/// distinct sites) is the right error.
///
/// # Panics
/// On the first violation, with the sites as a paste-ready literal.
///
/// ```
/// tessera_testing::fuzz::check_voronoi(b"\x00\x00 sites on a grid, some cocircular");
/// ```
pub fn check_voronoi(data: &[u8]) {
    use tessera::voronoi::{Region, Voronoi};
    let pts = points2(data, 120);
    let lit = || points_literal(&pts);
    let r = Voronoi::new(&pts);
    if expect_input_error("Voronoi::new", &pts, &r) {
        return;
    }
    let distinct = pts.len() - tessera::input::duplicates(&pts).len();
    let vor = match r {
        Err(Error::TooFewPoints { .. }) if distinct < 2 => return,
        Err(e) => panic!("Voronoi::new: {e:?} on {}", lit()),
        Ok(_) if distinct < 2 => panic!("Voronoi::new: Ok with {distinct} distinct sites"),
        Ok(v) => v,
    };
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in &pts {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    // Regions from the box's centre and half-width (halved first: no overflow near f64::MAX).
    let c = [lo[0] * 0.5 + hi[0] * 0.5, lo[1] * 0.5 + hi[1] * 0.5];
    let w = (hi[0] * 0.5 - lo[0] * 0.5).max(hi[1] * 0.5 - lo[1] * 0.5);
    let at = |x: f64, y: f64| [c[0] + x * w, c[1] + y * w];
    let square = |s: f64| vec![at(-s, -s), at(s, -s), at(s, s), at(-s, s)];
    let regions = [
        Region::rect(at(-1.25, -1.25), at(1.25, 1.25)),
        Region::rect(at(-0.3, -0.45), at(0.35, 0.2)),
        Region::polygon(&[square(1.1), square(0.4)]),
    ];
    // Cells thinner than the rounding of the coordinates (sites 1e-300 apart seen at 1e225,
    // or a grid of the smallest subnormals, whose Voronoi vertices fall between two floats)
    // round onto each other: their edges are checked only where the sites are resolved.
    let magnitude = pts.iter().fold(w, |m, p| m.max(p[0].abs()).max(p[1].abs()));
    let nearest_gap = |p: Point2| {
        pts.iter()
            .filter(|q| **q != p)
            .map(|q| (q[0] - p[0]).hypot(q[1] - p[1]))
            .fold(f64::INFINITY, f64::min)
    };
    let min_gap = pts
        .iter()
        .map(|&p| nearest_gap(p))
        .fold(f64::INFINITY, f64::min);
    let resolved = min_gap > magnitude * ROUNDING * (1u64 << 12) as f64
        && min_gap > f64::MIN_POSITIVE * (1u64 << 52) as f64;
    let kept: Vec<bool> = {
        let mut k = vec![true; pts.len()];
        for d in vor.triangulation().duplicates() {
            k[d[0] as usize] = false;
        }
        k
    };
    for (name, region) in ["outer box", "inner box", "square with a hole"]
        .into_iter()
        .zip(regions)
    {
        // Degenerate boxes (collinear sites: no height) are refused, rightly.
        let Ok(region) = region else { continue };
        let cells = vor.cells(&region);
        let what = || format!("{name} {:?}: {}", region.rings(), lit());
        assert_eq!(cells.len(), pts.len(), "{}", what());
        let v = cells.vertices();
        let mut seen: std::collections::HashMap<(u32, u32), u32> = Default::default();
        let mut total = 0.0;
        for cell in cells.iter() {
            let s = cell.site();
            if !kept[s as usize] {
                assert!(cell.is_empty(), "dropped copy {s} has a cell: {}", what());
                continue;
            }
            // It contains the disk of half its distance to the nearest other site (clipped
            // by the region, at most halved): where that radius is far above the rounding of
            // the coordinates, the cell cannot round away.
            let p = pts[s as usize];
            let gap = nearest_gap(p);
            let roomy = gap.is_finite() && gap > magnitude * ROUNDING * 1024.0;
            if roomy && region.contains(p) && !on_region_boundary(&region, p) {
                assert!(!cell.is_empty(), "site {s} inside has no cell: {}", what());
            }
            for ring in cell.part_indices().chain(cell.hole_indices()) {
                assert!(ring.len() >= 3, "site {s}: ring {ring:?}: {}", what());
                if !resolved {
                    continue;
                }
                for i in 0..ring.len() {
                    let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
                    assert_ne!(v[a as usize], v[b as usize], "zero-length edge: {}", what());
                    let before = seen.insert((a, b), s);
                    assert!(before.is_none(), "edge {a}->{b} twice: {}", what());
                }
            }
            for ring in cell.parts().iter().chain(&cell.holes()) {
                assert!(
                    ring.iter().all(|q| !q[0].is_nan() && !q[1].is_nan()),
                    "site {s}: NaN in {ring:?}: {}",
                    what()
                );
            }
            total += cell.area();
        }
        for (&(a, b), &s) in &seen {
            if let Some(&t) = seen.get(&(b, a)) {
                assert_ne!(s, t, "an edge and its reverse in cell {s}: {}", what());
            }
        }
        let area = region.area();
        if area.is_normal() && total.is_finite() && area > f64::MIN_POSITIVE * 1e30 {
            // Bisector crossings are rounded off slanted edges by an ulp of the coordinates.
            let [rlo, rhi] = region.bbox();
            let big = rlo.iter().chain(&rhi).fold(0.0f64, |m, x| m.max(x.abs()));
            let per = 2.0 * ((rhi[0] - rlo[0]) + (rhi[1] - rlo[1])) * 2.0;
            let tol = (1e-9 * area).max(8.0 * per * big * ROUNDING);
            assert!(
                (total - area).abs() <= tol,
                "cell areas sum to {total}, region {area}: {}",
                what()
            );
        }
        let moved = Voronoi::new(&pts)
            .unwrap_or_else(|e| panic!("Voronoi::new again: {e:?}"))
            .into_cells(&region);
        // Bit for bit: a vertex beyond the range of f64 is not a number.
        let bits =
            |v: &[Point2]| -> Vec<[u64; 2]> { v.iter().map(|p| p.map(f64::to_bits)).collect() };
        assert_eq!(
            bits(moved.vertices()),
            bits(v),
            "into_cells vertices: {}",
            what()
        );
        for s in 0..pts.len() as u32 {
            assert_eq!(
                moved.cell(s).parts(),
                cells.cell(s).parts(),
                "into_cells cell {s}: {}",
                what()
            );
        }
    }
}

/// The relative spacing of `f64` at 1 (2⁻⁵²): the oracle's tolerances for rounded
/// coordinates (areas, resolution) are in its units. Never a decision of the library.
const ROUNDING: f64 = 1.0 / (1u64 << 52) as f64;

/// Is `p` on the boundary of `region` (exactly: on one of its edges)?
fn on_region_boundary(region: &tessera::voronoi::Region, p: Point2) -> bool {
    region.rings().iter().any(|ring| {
        (0..ring.len()).any(|i| oracle2::on_segment(ring[i], ring[(i + 1) % ring.len()], p))
    })
}
