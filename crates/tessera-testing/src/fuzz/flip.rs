//! Edge flips and Lawson's algorithm keep a valid triangulation and end Delaunay; the quality
//! measures are consistent.

use super::{expect_input_error, points2, points_literal};
use tessera::flip::{flip, is_flippable, is_locally_delaunay, lawson, legalize};
use tessera::predicates::{incircle, orient2d, CircleSide, Orientation};
use tessera::triangulate::{self, Method};
use tessera::triangulation::{next, prev, Triangulation, NONE};
use tessera::{quality, validate, Point2};

/// The quadrilateral `a b c d` of interior half-edge `e` (`e` runs a→b in triangle a b c, its
/// twin b→a in b a d), or `None` on the hull.
fn quad(t: &Triangulation, e: u32) -> Option<[u32; 4]> {
    let twin = *t.halfedges().get(e as usize)?;
    if twin == NONE {
        return None;
    }
    let v = |h: u32| t.triangles()[(h / 3) as usize][(h % 3) as usize];
    Some([v(e), v(next(e)), v(prev(e)), v(prev(twin))])
}

/// [`flip`], [`is_flippable`], [`is_locally_delaunay`], [`legalize`] and [`lawson`] on a
/// triangulation of up to 60 decoded points by a non-Delaunay method (Scan, Split,
/// Incremental or Greedy, chosen by the last byte): up to 24 half-edges chosen by the bytes
/// are tested and flipped; `is_flippable` is true exactly for interior edges whose
/// quadrilateral is strictly convex (exact orientations), `flip` succeeds exactly then,
/// keeps [`validate::validate`] and makes the edge the other diagonal, and leaves the
/// triangulation unchanged when it fails; `is_locally_delaunay` is the exact in-circle test
/// of the quadrilateral; `legalize` keeps a valid triangulation; `lawson` then ends
/// [`validate::validate_delaunay`] with the hull unchanged, and a second run flips nothing.
/// Quality: `angles` has 3t values in `[0, π]` summing to tπ (relative 10⁻⁹), sorted, with
/// `min_angle`/`max_angle` its ends; `stats` counts points, duplicates, triangles, edges
/// and the hull; the Delaunay triangulation's smallest angle is no smaller than the
/// starting one's (10⁻⁹). Bad input is the right error.
///
/// # Panics
/// On the first violation, with the points as a paste-ready literal.
///
/// ```
/// tessera_testing::fuzz::check_flip(b"\x00\x00 a few points to flip between\x02");
/// ```
pub fn check_flip(data: &[u8]) {
    let pts = points2(data, 60);
    let lit = || points_literal(&pts);
    let method = [
        Method::Scan,
        Method::Split,
        Method::Incremental,
        Method::Greedy,
    ][usize::from(data.last().copied().unwrap_or(0) % 4)];
    let r = triangulate::triangulate(&pts, method);
    if expect_input_error("triangulate", &pts, &r) {
        return;
    }
    let start = r.unwrap_or_else(|e| panic!("{method:?}: {e:?} on {}", lit()));
    let mut t = start.clone();
    let p = |v: u32| pts[v as usize];
    let halfedges = 3 * t.triangles().len() as u32;
    for (step, pair) in data.chunks(2).take(24).enumerate() {
        let e = match halfedges {
            0 => u32::from(pair[0]),
            h => (u32::from(pair[0]) << 8 | u32::from(pair.get(1).copied().unwrap_or(0))) % (h + 2),
        };
        let what = || format!("step {step}, {method:?}, half-edge {e}: {}", lit());
        let q = quad(&t, e);
        let convex = q.is_some_and(|[a, b, c, d]| {
            [[a, d, b], [d, b, c], [b, c, a], [c, a, d]]
                .iter()
                .all(|&[x, y, z]| orient2d(p(x), p(y), p(z)) == Orientation::Ccw)
        });
        assert_eq!(
            is_flippable(&t, &pts, e),
            convex,
            "is_flippable: {}",
            what()
        );
        let legal = match q {
            None => true,
            Some([a, b, c, d]) => incircle(p(a), p(b), p(c), p(d)) != CircleSide::Inside,
        };
        assert_eq!(
            is_locally_delaunay(&t, &pts, e),
            legal,
            "is_locally_delaunay: {}",
            what()
        );
        let before = t.clone();
        match flip(&mut t, &pts, e) {
            Ok(()) => {
                assert!(convex, "flip of a non-convex quadrilateral: {}", what());
                if let Err(v) = validate::validate(&pts, &t) {
                    panic!("flip: {v}: {}", what());
                }
                let [_, _, c, d] = q.unwrap_or([0; 4]);
                let (o, dst) = (t.origin(e), t.dest(e));
                assert!(
                    (o, dst) == (Some(c), Some(d)) || (o, dst) == (Some(d), Some(c)),
                    "flip: the edge is now {o:?}-{dst:?}, not {c}-{d}: {}",
                    what()
                );
            }
            Err(_) => {
                assert!(!convex, "flip refuses a convex quadrilateral: {}", what());
                assert_eq!(
                    t,
                    before,
                    "a refused flip changed the triangulation: {}",
                    what()
                );
            }
        }
        if step % 4 == 3 {
            legalize(&mut t, &pts, e);
            if let Err(v) = validate::validate(&pts, &t) {
                panic!("legalize: {v}: {}", what());
            }
        }
    }
    let mut del = t.clone();
    lawson(&mut del, &pts);
    if let Err(v) = validate::validate_delaunay(&pts, &del) {
        panic!("lawson from {method:?} and flips: {v} on {}", lit());
    }
    assert_eq!(
        del.hull(),
        start.hull(),
        "lawson changed the hull on {}",
        lit()
    );
    assert_eq!(
        lawson(&mut del, &pts),
        0,
        "lawson twice flips again on {}",
        lit()
    );
    // Angles are constructions: where coordinate differences overflow (near f64::MAX) they
    // are not numbers, and only the exact parts above are checked.
    // Mixed magnitudes (subnormal next to 1e100 in one triangle) lose the small differences
    // in `angles`' normalisation: see quality_angles_of_a_mixed_magnitude_needle in
    // tests/all/fuzz_replay.rs; the angles are checked on points within 2^±400 whose nonzero
    // magnitudes are within 2^40 of each other.
    let magnitudes = pts.iter().flatten().filter(|c| **c != 0.0).map(|c| c.abs());
    let (lo, hi) = magnitudes.fold((f64::INFINITY, 0.0f64), |(lo, hi), c| {
        (lo.min(c), hi.max(c))
    });
    let well_scaled = hi < 2f64.powi(400) && lo > 2f64.powi(-400) && hi <= lo * 2f64.powi(40);
    if !well_scaled {
        return;
    }
    for tri in [&start, &del] {
        check_quality(&pts, tri, &lit);
    }
    if let (Some(a), Some(b)) = (
        quality::min_angle(&pts, &del),
        quality::min_angle(&pts, &start),
    ) {
        assert!(
            a >= b - 1e-9,
            "the Delaunay min angle {a} is below {method:?}'s {b} on {}",
            lit()
        );
    }
}

/// `angles`, `min_angle`, `max_angle` and `stats` agree with each other and the counts.
fn check_quality(pts: &[Point2], t: &Triangulation, lit: &dyn Fn() -> String) {
    let a = quality::angles(pts, t);
    let nt = t.triangles().len();
    assert_eq!(a.len(), 3 * nt, "angles: not 3t on {}", lit());
    assert!(
        a.windows(2).all(|w| w[0] <= w[1]),
        "angles not sorted on {}",
        lit()
    );
    assert!(
        a.iter().all(|&x| (0.0..=std::f64::consts::PI).contains(&x)),
        "an angle outside [0, pi] on {}",
        lit()
    );
    let sum: f64 = a.iter().sum();
    let pi_t = std::f64::consts::PI * nt as f64;
    assert!(
        (sum - pi_t).abs() <= 1e-9 * pi_t.max(1.0),
        "angles sum to {sum}, not {pi_t} on {}",
        lit()
    );
    assert_eq!(
        quality::min_angle(pts, t),
        a.first().copied(),
        "min_angle on {}",
        lit()
    );
    assert_eq!(
        quality::max_angle(pts, t),
        a.last().copied(),
        "max_angle on {}",
        lit()
    );
    let s = quality::stats(pts, t);
    assert_eq!(
        (
            s.points,
            s.duplicates,
            s.vertices,
            s.triangles,
            s.edges,
            s.hull
        ),
        (
            pts.len(),
            t.duplicates().len(),
            pts.len() - t.duplicates().len(),
            nt,
            t.num_edges(),
            t.hull().len()
        ),
        "stats counts on {}",
        lit()
    );
}
