//! `medial::medial_axis` against shapes whose medial axis is known exactly: a rectangle (the
//! middle segment and four corner diagonals), a disk (its centre), an annulus (the middle
//! circle), a square with a square hole (a loop); the pruning filters on noisy samples; a real
//! polygon with holes; the error cases. Distances are Hausdorff distances between the axis
//! polylines and the exact axis, both sampled finely, with bounds derived from the spacing.

use tessera::medial::{medial_axis, medial_axis_polyline, MedialAxis, Options, Sampling};
use tessera::predicates::{orient2d, Orientation};
use tessera::Error;
use tessera_testing::rng::Rng;

type P = [f64; 2];

fn dist(a: P, b: P) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn seg_dist(p: P, a: P, b: P) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = dx * dx + dy * dy;
    let t = if l2 == 0.0 {
        0.0
    } else {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0)
    };
    dist(p, [a[0] + t * dx, a[1] + t * dy])
}

/// Points every `step` along the segments (end points included).
fn densify(segs: &[[P; 2]], step: f64) -> Vec<P> {
    let mut out = Vec::new();
    for &[a, b] in segs {
        let k = (dist(a, b) / step).ceil().max(1.0) as usize;
        for i in 0..=k {
            let t = i as f64 / k as f64;
            out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
        }
    }
    out
}

fn axis_segments(axis: &MedialAxis) -> Vec<[P; 2]> {
    let v = axis.vertices();
    let mut segs: Vec<[P; 2]> = axis
        .edges()
        .iter()
        .map(|e| [v[e[0] as usize], v[e[1] as usize]])
        .collect();
    // A one-point axis.
    segs.extend(
        axis.polylines()
            .iter()
            .filter(|l| l.len() == 1)
            .map(|l| [v[l[0] as usize]; 2]),
    );
    segs
}

/// Largest distance from a point of `a` to the segments `b` (both as segment lists; `a` is
/// sampled every `step`).
fn directed(a: &[[P; 2]], b: &[[P; 2]], step: f64) -> f64 {
    densify(a, step)
        .iter()
        .map(|&p| {
            b.iter()
                .map(|s| seg_dist(p, s[0], s[1]))
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max)
}

/// (from the axis to the truth, from the truth to the axis).
fn hausdorff(axis: &MedialAxis, truth: &[[P; 2]], step: f64) -> (f64, f64) {
    let segs = axis_segments(axis);
    assert!(!segs.is_empty(), "empty axis");
    (directed(&segs, truth, step), directed(truth, &segs, step))
}

fn rect(w: f64, h: f64) -> Vec<P> {
    vec![[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]]
}

/// The exact medial axis of the rectangle [0, w] × [0, h], w ≥ h.
fn rect_axis(w: f64, h: f64) -> Vec<[P; 2]> {
    let r = h / 2.0;
    let (a, b) = ([r, r], [w - r, r]);
    vec![
        [a, b],
        [[0.0, 0.0], a],
        [[0.0, h], a],
        [[w, 0.0], b],
        [[w, h], b],
    ]
}

/// Samples of the rectangle's boundary every `s` (counter-clockwise from the origin).
fn rect_samples(w: f64, h: f64, s: f64) -> Vec<P> {
    let c = rect(w, h);
    let mut out = Vec::new();
    for i in 0..4 {
        let (a, b) = (c[i], c[(i + 1) % 4]);
        let k = (dist(a, b) / s).round() as usize;
        for j in 0..k {
            let t = j as f64 / k as f64;
            out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
        }
    }
    out
}

/// Euler characteristic bookkeeping: independent cycles of the axis graph, E − V + C.
fn cycles(axis: &MedialAxis) -> usize {
    let n = axis.vertices().len();
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            x = p[x];
        }
        x
    }
    let mut comps = n;
    for e in axis.edges() {
        let (a, b) = (
            find(&mut parent, e[0] as usize),
            find(&mut parent, e[1] as usize),
        );
        if a != b {
            parent[a] = b;
            comps -= 1;
        }
    }
    axis.edges().len() + comps - n
}

/// Exact point-in-polygon (even–odd over all rings) with orient2d.
fn inside(rings: &[Vec<P>], p: P) -> bool {
    let mut odd = false;
    for r in rings {
        for i in 0..r.len() {
            let (a, b) = (r[i], r[(i + 1) % r.len()]);
            if (a[1] > p[1]) != (b[1] > p[1]) {
                let (lo, hi) = if a[1] < b[1] { (a, b) } else { (b, a) };
                if orient2d(lo, hi, p) == Orientation::Ccw {
                    odd = !odd;
                }
            }
        }
    }
    odd
}

fn check_structure(axis: &MedialAxis) {
    let n = axis.vertices().len() as u32;
    assert_eq!(axis.radii().len(), axis.vertices().len());
    assert!(axis.radii().iter().all(|r| r.is_finite() && *r > 0.0));
    assert!(axis.edges().iter().all(|e| e[0] < e[1] && e[1] < n));
    // Every edge is in exactly one polyline.
    let mut seen = 0;
    for l in axis.polylines() {
        assert!(!l.is_empty());
        seen += l.len() - 1;
    }
    assert_eq!(seen, axis.edges().len());
    // The radius is the distance to the nearest sample (brute force; both rounded: relative
    // 1e-9, plus a few ulps of the vertex's coordinates, which limit the circumcentre).
    for (v, r) in axis.vertices().iter().zip(axis.radii()) {
        let near = axis
            .samples()
            .iter()
            .map(|&s| dist(*v, s))
            .fold(f64::INFINITY, f64::min);
        let ulps = 4.0 * f64::EPSILON * (v[0].abs() + v[1].abs());
        assert!(
            (near - r).abs() <= 1e-9 * r + ulps,
            "radius {r} vs nearest {near}"
        );
    }
}

#[test]
fn rectangle_axis_within_the_spacing() {
    // Pieces of equal length on all sides (6 × 2), and of different lengths on the long and
    // short sides (6.3 × 2.1, 5 × 4.7), so the samples are not symmetric about the axis.
    for (w, h) in [(6.0, 2.0), (6.3, 2.1), (5.0, 4.7)] {
        for s in [0.5, 0.2, 0.1, 0.05] {
            let axis = medial_axis(&[rect(w, h)], &Options::spacing(s)).unwrap();
            check_structure(&axis);
            let (to_truth, from_truth) = hausdorff(&axis, &rect_axis(w, h), s / 4.0);
            println!(
                "rectangle {w}x{h} spacing {s}: {} samples, {} vertices, {} polylines, hausdorff {to_truth:.4} / {from_truth:.4}",
                axis.samples().len(),
                axis.vertices().len(),
                axis.polylines().len()
            );
            // Every boundary point is within s/2 of a sample, and a Voronoi vertex is as far
            // from its nearest samples as from the sides they lie on, up to that: the axis
            // stays within about s/2 of the exact one. From the other side, the exact axis
            // reaches the corners, where the first Voronoi vertex is the circumcentre of the
            // corner and its two neighbouring samples: s/√2 away at most.
            assert!(
                to_truth <= s / 2.0,
                "{w}x{h} spacing {s}: axis {to_truth} from the exact one"
            );
            assert!(
                from_truth <= s / 2f64.sqrt() + 1e-9,
                "{w}x{h} spacing {s}: exact axis {from_truth} from ours"
            );
            assert_eq!(cycles(&axis), 0, "a rectangle's axis is a tree");
            assert_eq!(
                axis.polylines().len(),
                5,
                "{w}x{h} spacing {s}: centre line and 4 branches"
            );
            assert!(axis.vertices().iter().all(|&v| inside(&[rect(w, h)], v)));
        }
    }
}

#[test]
fn disk_collapses_to_its_centre() {
    for n in [16, 64, 500] {
        let circle: Vec<P> = (0..n)
            .map(|i| {
                let t = i as f64 * std::f64::consts::TAU / n as f64;
                [3.0 + 2.0 * t.cos(), -1.0 + 2.0 * t.sin()]
            })
            .collect();
        let axis = medial_axis_polyline(&circle, &Options::default()).unwrap();
        check_structure(&axis);
        let far = axis
            .vertices()
            .iter()
            .map(|&v| dist(v, [3.0, -1.0]))
            .fold(0.0, f64::max);
        println!(
            "disk of {n} samples: {} vertices, {} samples, farthest {far:e}",
            axis.vertices().len(),
            axis.samples().len()
        );
        assert!(far < 1e-9, "{n} samples: vertex {far} from the centre");
        assert!(axis.radii().iter().all(|r| (r - 2.0).abs() < 1e-9));
    }
}

/// The rectangle 6 × 2 sampled every 0.1, with one bottom sample pushed inwards by 0.04 or
/// every sample moved by up to 0.02 in x and y (seeded).
fn noisy_rectangle(seed: u64) -> Vec<P> {
    let mut pts = rect_samples(6.0, 2.0, 0.1);
    if seed == 0 {
        let k = pts
            .iter()
            .position(|p| (p[0] - 3.0).abs() < 1e-9 && p[1] == 0.0)
            .unwrap();
        pts[k][1] = 0.04;
    } else {
        let mut rng = Rng::new(seed);
        for p in &mut pts {
            p[0] += rng.range(-0.02, 0.02);
            p[1] += rng.range(-0.02, 0.02);
        }
    }
    pts
}

#[test]
fn one_noisy_sample_spoils_the_axis_and_pruning_repairs_it() {
    let s = 0.1;
    let truth = rect_axis(6.0, 2.0);
    let pts = noisy_rectangle(0);
    let raw = medial_axis_polyline(&pts, &Options::default()).unwrap();
    check_structure(&raw);
    let (spur, _) = hausdorff(&raw, &truth, s / 4.0);
    println!(
        "one noisy sample, unpruned: {} polylines, {spur:.3} from the exact axis",
        raw.polylines().len()
    );
    // The spurious branch reaches from the centre line (y = 1) down towards the bump at y = 0.04.
    assert!(spur > 0.5, "no spurious branch: {spur}");
    let filters = [
        (
            "lambda 5 spacings",
            Options {
                lambda: 5.0 * s,
                ..Options::default()
            },
            5.0 * s,
        ),
        (
            "angle 60",
            Options {
                angle: 60.0,
                ..Options::default()
            },
            s,
        ),
        (
            "branches < 1",
            Options {
                min_branch: 1.0,
                ..Options::default()
            },
            s,
        ),
    ];
    for (name, o, cut) in filters {
        let axis = medial_axis_polyline(&pts, &o).unwrap();
        check_structure(&axis);
        let (to_truth, from_truth) = hausdorff(&axis, &truth, s / 4.0);
        println!(
            "one noisy sample, {name}: {} polylines, hausdorff {to_truth:.3} / {from_truth:.3}",
            axis.polylines().len()
        );
        // The bump moves the axis by half its height; the filters shorten the corner branches
        // by about their threshold (λ: where the two nearest samples get closer than λ).
        assert!(to_truth <= s / 2.0, "{name}: {to_truth}");
        assert!(from_truth <= cut + s, "{name}: {from_truth}");
        // The rectangle's shape: one centre line and four corner branches.
        assert_eq!(axis.polylines().len(), 5, "{name}");
        assert_eq!(cycles(&axis), 0);
    }
}

#[test]
fn noise_everywhere_pruned_by_lambda_and_branch_length() {
    let s = 0.1;
    let truth = rect_axis(6.0, 2.0);
    for seed in 1..=5 {
        let pts = noisy_rectangle(seed);
        let raw = medial_axis_polyline(&pts, &Options::default()).unwrap();
        check_structure(&raw);
        let (hairy, _) = hausdorff(&raw, &truth, s / 4.0);
        assert!(
            raw.polylines().len() > 20,
            "seed {seed}: {} polylines",
            raw.polylines().len()
        );
        assert!(hairy > 0.5, "seed {seed}: {hairy}");
        for (o, cut) in [
            (
                Options {
                    lambda: 5.0 * s,
                    ..Options::default()
                },
                5.0 * s + 2.0 * s,
            ),
            (
                Options {
                    min_branch: 1.0,
                    ..Options::default()
                },
                s,
            ),
        ] {
            let axis = medial_axis_polyline(&pts, &o).unwrap();
            check_structure(&axis);
            let (to_truth, from_truth) = hausdorff(&axis, &truth, s / 4.0);
            println!(
                "seed {seed}, {o:?}: {} -> {} polylines, hausdorff {hairy:.3} -> {to_truth:.3} / {from_truth:.3}",
                raw.polylines().len(),
                axis.polylines().len()
            );
            assert!(to_truth <= s / 2.0, "seed {seed} {o:?}: {to_truth}");
            assert!(from_truth <= cut, "seed {seed} {o:?}: {from_truth}");
            assert_eq!(axis.polylines().len(), 5, "seed {seed} {o:?}");
        }
    }
}

#[test]
fn annulus_axis_is_the_middle_circle() {
    let ring = |r: f64, n: usize| -> Vec<P> {
        (0..n)
            .map(|i| {
                let t = i as f64 * std::f64::consts::TAU / n as f64;
                [r * t.cos(), r * t.sin()]
            })
            .collect()
    };
    // Radii 1 and 2, samples about 0.05 apart on both circles.
    let (outer, hole) = (ring(2.0, 250), ring(1.0, 125));
    let axis = medial_axis(&[outer, hole], &Options::default()).unwrap();
    check_structure(&axis);
    let off = axis
        .vertices()
        .iter()
        .map(|v| (v[0].hypot(v[1]) - 1.5).abs())
        .fold(0.0, f64::max);
    println!(
        "annulus: {} vertices, {} polylines, off the middle circle by {off:.2e}",
        axis.vertices().len(),
        axis.polylines().len()
    );
    // The sagitta of a chord 0.05 long is below 0.001.
    assert!(off < 2e-3, "{off}");
    assert!(axis.radii().iter().all(|r| (r - 0.5).abs() < 2e-3));
    assert_eq!(cycles(&axis), 1);
    assert_eq!(axis.polylines().len(), 1);
    let l = &axis.polylines()[0];
    assert_eq!(l.first(), l.last(), "a closed loop");
}

#[test]
fn square_with_hole_gives_one_loop() {
    let outer = rect(10.0, 10.0);
    let hole = vec![[3.0, 3.0], [3.0, 7.0], [7.0, 7.0], [7.0, 3.0]];
    let rings = [outer, hole];
    for o in [
        Options::spacing(0.25),
        Options {
            lambda: 1.0,
            ..Options::spacing(0.25)
        },
        Options {
            angle: 45.0,
            ..Options::spacing(0.25)
        },
    ] {
        let axis = medial_axis(&rings, &o).unwrap();
        check_structure(&axis);
        assert_eq!(cycles(&axis), 1, "{o:?}");
        // Between the hole and the outer square: the loop lies in the 1.5-wide middle band.
        assert!(axis.vertices().iter().all(|&v| inside(&rings, v)), "{o:?}");
        let loop_ok = axis.vertices().iter().all(|v| {
            let d = (v[0] - 5.0).abs().max((v[1] - 5.0).abs());
            d >= 2.0 - 1e-9
        });
        assert!(loop_ok, "{o:?}");
        // Four branches into the outer corners (the hole's corners are reflex: none).
        let ends = axis
            .polylines()
            .iter()
            .filter(|l| l.first() != l.last())
            .count();
        println!(
            "square with hole {o:?}: {} vertices, {} polylines",
            axis.vertices().len(),
            axis.polylines().len()
        );
        assert!(ends >= 4, "{o:?}: {ends}");
    }
}

/// See: mapbox/earcut test/fixtures/dude.json (a drawn figure with two holes).
#[test]
fn earcut_dude_has_one_cycle_per_hole() {
    let Some(text) = crate::data_text("earcut/fixtures/dude.json") else {
        return;
    };
    let rings: Vec<Vec<P>> = serde_json::from_str(&text).unwrap();
    let flat: Vec<P> = rings.iter().flatten().copied().collect();
    let [lo, hi] = tessera::point::bbox2(&flat).unwrap();
    let s = dist(lo, hi) / 300.0;
    for o in [
        Options::spacing(s),
        Options {
            lambda: 5.0 * s,
            ..Options::spacing(s)
        },
    ] {
        let axis = medial_axis(&rings, &o).unwrap();
        check_structure(&axis);
        println!(
            "dude {o:?}: {} samples, {} vertices, {} polylines, {} cycles",
            axis.samples().len(),
            axis.vertices().len(),
            axis.polylines().len(),
            cycles(&axis)
        );
        // No interior samples: the inside triangles' dual graph has the topology of the shape.
        // Pruning may open a loop where a hole comes within λ of the outline.
        if o.lambda == 0.0 {
            assert_eq!(cycles(&axis), rings.len() - 1);
        } else {
            assert!(cycles(&axis) < rings.len());
        }
        let scale = dist(lo, hi);
        for &v in axis.vertices() {
            let near_boundary = rings.iter().any(|r| {
                (0..r.len()).any(|i| seg_dist(v, r[i], r[(i + 1) % r.len()]) <= 1e-9 * scale)
            });
            assert!(inside(&rings, v) || near_boundary, "{v:?} outside");
        }
    }
}

#[test]
fn bad_input_is_an_error() {
    let tri = vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
    let bad = |rings: &[Vec<P>], o: Options| medial_axis(rings, &o).unwrap_err();
    assert!(matches!(
        bad(&[vec![[0.0, 0.0], [1.0, 1.0]]], Options::default()),
        Error::TooFewPoints { .. }
    ));
    assert!(matches!(
        bad(&[], Options::default()),
        Error::TooFewPoints { .. }
    ));
    let bow = vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]];
    assert!(matches!(
        bad(&[bow], Options::default()),
        Error::InvalidPolygon(_)
    ));
    let nan = vec![[0.0, 0.0], [f64::NAN, 0.0], [0.0, 1.0]];
    assert_eq!(
        bad(&[nan], Options::default()),
        Error::NonFinite { index: 1 }
    );
    let inf = vec![[0.0, 0.0], [1.0, 0.0], [0.0, f64::INFINITY]];
    assert_eq!(
        bad(&[inf], Options::default()),
        Error::NonFinite { index: 2 }
    );
    for s in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(
            matches!(
                bad(std::slice::from_ref(&tri), Options::spacing(s)),
                Error::InvalidArgument { .. }
            ),
            "{s}"
        );
    }
    for o in [
        Options {
            lambda: -1.0,
            ..Options::default()
        },
        Options {
            lambda: f64::NAN,
            ..Options::default()
        },
        Options {
            angle: 181.0,
            ..Options::default()
        },
        Options {
            angle: f64::NAN,
            ..Options::default()
        },
        Options {
            min_branch: f64::INFINITY,
            ..Options::default()
        },
    ] {
        assert!(
            matches!(
                bad(std::slice::from_ref(&tri), o),
                Error::InvalidArgument { .. }
            ),
            "{o:?}"
        );
    }
    // Too many samples is refused before any allocation.
    assert!(matches!(
        bad(std::slice::from_ref(&tri), Options::spacing(1e-12)),
        Error::InvalidArgument { .. }
    ));
    // A hole outside the outer ring.
    let far = vec![[5.0, 5.0], [6.0, 5.0], [5.0, 6.0]];
    assert!(bad(&[tri.clone(), far], Options::default())
        .to_string()
        .contains("hole"));
    // A flat ring.
    let flat = vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]];
    assert!(medial_axis(&[flat], &Options::default()).is_err());
    // Sampling::Vertices with no spacing is fine on a bare triangle.
    let o = Options {
        sampling: Sampling::Vertices,
        ..Options::default()
    };
    assert!(medial_axis(&[tri], &o).is_ok());
}

#[test]
fn scale_and_offset_do_not_change_the_shape() {
    let base = medial_axis(&[rect(6.0, 2.0)], &Options::spacing(0.1)).unwrap();
    // Power-of-two scales are exact: the same axis, scaled.
    for k in [
        2f64.powi(-40),
        2f64.powi(30),
        2f64.powi(-1000),
        2f64.powi(1000),
    ] {
        let ring: Vec<P> = rect(6.0, 2.0)
            .iter()
            .map(|p| [p[0] * k, p[1] * k])
            .collect();
        let axis = medial_axis(&[ring], &Options::spacing(0.1 * k)).unwrap();
        assert_eq!(axis.edges(), base.edges(), "{k}");
        assert_eq!(axis.polylines(), base.polylines(), "{k}");
        for (v, b) in axis.vertices().iter().zip(base.vertices()) {
            assert_eq!([v[0] / k, v[1] / k], *b, "{k}");
        }
    }
    // Far from the origin the samples round differently, but the axis stays within the bound.
    for off in [1e6, -1e9] {
        let ring: Vec<P> = rect(6.0, 2.0)
            .iter()
            .map(|p| [p[0] + off, p[1] + off])
            .collect();
        let axis = medial_axis(&[ring], &Options::spacing(0.1)).unwrap();
        check_structure(&axis);
        let shifted: Vec<[P; 2]> = rect_axis(6.0, 2.0)
            .iter()
            .map(|s| s.map(|p| [p[0] + off, p[1] + off]))
            .collect();
        let (a, b) = hausdorff(&axis, &shifted, 0.025);
        assert!(a <= 0.1 && b <= 0.1, "{off}: {a} {b}");
    }
}

#[test]
fn sharp_corners_are_recovered() {
    // Thin wedges (10° and 2°): the boundary pieces near the apex need concentric-shell splits.
    for deg in [30.0f64, 10.0, 2.0] {
        let t = deg.to_radians();
        // Sides 10 and 7.3 long: with spacing 0.5 the pieces at the apex differ (0.5, 0.487),
        // so the shorter one encroaches on the longer until shells even them out.
        let wedge = vec![[0.0, 0.0], [10.0, 0.0], [7.3 * t.cos(), 7.3 * t.sin()]];
        for o in [Options::default(), Options::spacing(0.5)] {
            let axis = medial_axis(std::slice::from_ref(&wedge), &o).unwrap();
            check_structure(&axis);
            // The axis of a thin wedge runs along its bisector from the apex.
            let bis = [(t / 2.0).cos(), (t / 2.0).sin()];
            let off = axis
                .vertices()
                .iter()
                .filter(|v| v[0] < 3.0)
                .map(|v| (v[0] * bis[1] - v[1] * bis[0]).abs())
                .fold(0.0, f64::max);
            println!(
                "wedge {deg}° {:?}: {} samples, {} vertices, off the bisector {off:.2e}",
                o.sampling,
                axis.samples().len(),
                axis.vertices().len()
            );
            assert!(axis
                .vertices()
                .iter()
                .all(|&v| inside(std::slice::from_ref(&wedge), v)));
            // Near the apex the wedge is thinner than a piece: the axis stays nearer the bisector
            // than the sides.
            if o.sampling != Sampling::Vertices {
                assert!(off <= 0.75 * 3.0 * (t / 2.0).tan(), "{deg}: {off}");
            }
        }
    }
}

/// See: mapbox/earcut test/fixtures (59 files: map data, holes touching the shell, pinched
/// rings, degenerate cases). With the vertices as samples (the recovery splits what it must):
/// the same inputs fail as in `polygon::triangulate`, and every axis vertex lies in the
/// closed polygon, is as far from its nearest sample as its radius, and the axis has no more
/// independent cycles than the polygon has holes.
#[test]
fn earcut_fixtures_vertices_inside_and_radii_exact() {
    let Some(dir) = crate::data_path("earcut/fixtures") else {
        return;
    };
    let entries = std::fs::read_dir(&dir).expect("readable fixture folder");
    let mut names: Vec<_> = entries.flatten().map(|e| e.path()).collect();
    names.sort();
    let (mut ok, mut failed) = (0, 0);
    for path in names {
        let text = std::fs::read_to_string(&path).unwrap();
        let rings: Vec<Vec<P>> = serde_json::from_str(&text).unwrap();
        let flat: Vec<P> = rings.iter().flatten().copied().collect();
        if flat.len() > 5000 {
            continue; // the water-huge family: the O(samples²) brute-force checks below
        }
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let expected = tessera::polygon::triangulate(&rings);
        let got = medial_axis(&rings, &Options::default());
        let axis = match (expected, got) {
            (Ok(_), Ok(axis)) => axis,
            (Err(a), Err(b)) => {
                assert_eq!(a, b, "{name}");
                failed += 1;
                continue;
            }
            (e, g) => panic!("{name}: polygon {:?}, medial {:?}", e.err(), g.err()),
        };
        check_structure(&axis);
        let [lo, hi] = tessera::point::bbox2(&flat).unwrap();
        let scale = dist(lo, hi);
        for &v in axis.vertices() {
            let on_boundary = rings.iter().any(|r| {
                (0..r.len()).any(|i| seg_dist(v, r[i], r[(i + 1) % r.len()]) <= 1e-9 * scale)
            });
            assert!(inside(&rings, v) || on_boundary, "{name}: {v:?} outside");
        }
        assert!(cycles(&axis) < rings.len().max(1), "{name}");
        ok += 1;
    }
    println!("earcut fixtures: {ok} axes, {failed} rejected like polygon::triangulate");
    assert!(ok >= 30, "{ok}");
}

/// Random star-shaped polygons on an integer grid (collinear vertices, sharp spikes and
/// reflex corners everywhere), both samplings: every vertex in the closed polygon (Ruppert's
/// lemma on the recovered boundary, up to the rounding of the circumcentres), radii equal to
/// the nearest-sample distance, a tree (no holes), and polylines that cover every edge once.
#[test]
fn random_star_polygons() {
    let mut rng = Rng::new(0x6d65_6469_616c);
    let pinched = |r: &[P]| (0..r.len()).any(|i| r[i + 1..].contains(&r[i]));
    let (mut done, mut splits, mut pinched_kept) = (0, 0usize, 0);
    for _ in 0..300 {
        let n = 3 + rng.below(40) as usize;
        let mut angles: Vec<f64> = (0..n)
            .map(|_| rng.range(0.0, std::f64::consts::TAU))
            .collect();
        angles.sort_by(f64::total_cmp);
        let ring: Vec<P> = angles
            .iter()
            .map(|&t| {
                let r = rng.range(1.0, 20.0);
                [(r * t.cos()).round(), (r * t.sin()).round()]
            })
            .collect();
        let rings = vec![ring];
        if tessera::polygon::triangulate(&rings).is_err() {
            continue;
        }
        for o in [Options::default(), Options::spacing(1.5)] {
            // Rings through one grid point twice are kept when the passes only touch there
            // (polygon::triangulate rejects those that cross).
            pinched_kept += usize::from(pinched(&rings[0]));
            let axis = medial_axis(&rings, &o).unwrap_or_else(|e| panic!("{e}: {o:?} {rings:?}"));
            check_structure(&axis);
            // Zeros of either sign are one value: the same axis.
            let flipped = vec![tessera_testing::gen2::signed_zeros(&rings[0], done as u64)];
            let again = medial_axis(&flipped, &o).unwrap_or_else(|e| panic!("{e}: ±0 {rings:?}"));
            assert_eq!(again.vertices(), axis.vertices(), "±0: {rings:?}");
            assert_eq!(again.edges(), axis.edges(), "±0: {rings:?}");
            assert_eq!(cycles(&axis), 0, "{rings:?}");
            for &v in axis.vertices() {
                let on_boundary = (0..rings[0].len())
                    .any(|i| seg_dist(v, rings[0][i], rings[0][(i + 1) % rings[0].len()]) <= 1e-9);
                assert!(inside(&rings, v) || on_boundary, "{v:?} outside {rings:?}");
            }
            if o.sampling == Sampling::Vertices {
                splits += axis.samples().len() - rings[0].len();
            }
        }
        done += 1;
    }
    println!("{done} star polygons, {splits} recovery splits with the vertices as samples, {pinched_kept} passes through a repeated point");
    assert!(done > 100 && splits > 0);
}

/// The angle filter's scale: seen from a point of a right-angled corner's branch (the
/// diagonal), the two nearest boundary points subtend 90°; from the centre line of a
/// rectangle, nearly 180°. With samples the corner branches' angles swing around 90°, and the
/// circumcentre of a corner sample and its two neighbours sees them at 180° (the triangle is
/// right-angled). So a small θ keeps the corner branches; a large one keeps the centre line
/// and one edge at each corner tip, which the short-piece filter then removes.
#[test]
fn angle_filter_keeps_the_centre_line() {
    let (w, h, s) = (6.0, 2.0, 0.1);
    let middle = [[[1.0, 1.0], [5.0, 1.0]]];
    for theta in [10.0, 30.0, 45.0] {
        let o = Options {
            angle: theta,
            ..Options::spacing(s)
        };
        let keep = medial_axis(&[rect(w, h)], &o).unwrap();
        assert_eq!(keep.polylines().len(), 5, "{theta}");
        let (a, b) = hausdorff(&keep, &rect_axis(w, h), s / 4.0);
        assert!(a <= s / 2.0 && b <= s, "{theta}: {a} {b}");
    }
    for theta in [130.0, 150.0, 170.0] {
        let o = Options {
            angle: theta,
            ..Options::spacing(s)
        };
        let cut = medial_axis(&[rect(w, h)], &o).unwrap();
        check_structure(&cut);
        assert_eq!(cut.polylines().len(), 5, "{theta}: centre line and 4 tips");
        let corner = |v: P| {
            [[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]]
                .iter()
                .any(|&c| dist(v, c) <= 3.0 * s)
        };
        let tips = cut
            .polylines()
            .iter()
            .filter(|l| l.len() == 2 && l.iter().all(|&v| corner(cut.vertices()[v as usize])));
        assert_eq!(tips.count(), 4, "{theta}");
        let clean = medial_axis(
            &[rect(w, h)],
            &Options {
                min_branch: 0.5,
                ..o
            },
        )
        .unwrap();
        check_structure(&clean);
        let (a, b) = hausdorff(&clean, &middle, s / 4.0);
        println!("angle {theta} + short pieces: {} polylines, hausdorff to the centre line {a:.4} / {b:.4}", clean.polylines().len());
        assert_eq!(clean.polylines().len(), 1, "{theta}");
        assert!(a <= s / 2.0 && b <= s, "{theta}: {a} {b}");
    }
}

/// A disk whose 2000 boundary samples are each moved radially by up to 1e-4 (seeded): the
/// unpruned axis is a hairy star reaching almost to the boundary; the angle filter (the
/// samples around a round shape's centre are seen at nearly 180°, the hairs' neighbouring
/// samples at a few degrees) collapses it back to the centre.
#[test]
fn noisy_disk_collapses_under_the_angle_filter() {
    let mut rng = Rng::new(2);
    let n = 2000;
    let circle: Vec<P> = (0..n)
        .map(|i| {
            let t = i as f64 * std::f64::consts::TAU / n as f64;
            let r = 1.0 + rng.range(-1e-4, 1e-4);
            [r * t.cos(), r * t.sin()]
        })
        .collect();
    let reach = |axis: &MedialAxis| {
        axis.vertices()
            .iter()
            .map(|v| v[0].hypot(v[1]))
            .fold(0.0, f64::max)
    };
    let raw = medial_axis_polyline(&circle, &Options::default()).unwrap();
    check_structure(&raw);
    println!(
        "noisy disk, unpruned: {} polylines, reaching {:.3} from the centre",
        raw.polylines().len(),
        reach(&raw)
    );
    assert!(reach(&raw) > 0.5 && raw.polylines().len() > 100);
    for theta in [60.0, 90.0] {
        let axis = medial_axis_polyline(
            &circle,
            &Options {
                angle: theta,
                ..Options::default()
            },
        )
        .unwrap();
        check_structure(&axis);
        println!(
            "noisy disk, angle {theta}: {} polylines, reaching {:.2e}",
            axis.polylines().len(),
            reach(&axis)
        );
        // The centre moves by about the noise.
        assert!(reach(&axis) < 1e-3, "{theta}: {}", reach(&axis));
        assert!(axis.radii().iter().all(|r| (r - 1.0).abs() < 1e-3));
    }
}

/// Random rings on a 4 × 4 grid (duplicates, collinear runs, spikes, self-crossings, holes
/// touching or outside), at several scales: the medial axis is computed when
/// `polygon::triangulate` accepts the rings, the same error otherwise, and it never panics
/// or runs away. Exceptions, `Degenerate` errors: rings crossing at a repeated vertex, and
/// rings that `polygon::triangulate` accepts at 1e-150 but rejects at scale 1 (a vertex on
/// another edge), where the boundary recovery gives up within its budget.
#[test]
fn random_grid_rings_never_panic() {
    let mut rng = Rng::new(77);
    let (mut ok, mut rejected, mut degenerate) = (0, 0, 0);
    for _ in 0..2000 {
        let scale = [1.0, 1e-150, 1e150, 3.0][rng.below(4) as usize];
        let ring = |rng: &mut Rng| -> Vec<P> {
            let n = 3 + rng.below(7) as usize;
            (0..n)
                .map(|_| [rng.below(4) as f64 * scale, rng.below(4) as f64 * scale])
                .collect()
        };
        let mut rings = vec![ring(&mut rng)];
        if rng.below(3) == 0 {
            rings.push(ring(&mut rng));
        }
        let spacing = Options::spacing(0.7 * scale);
        for o in [
            Options::default(),
            spacing,
            Options {
                angle: 45.0,
                lambda: scale,
                ..spacing
            },
        ] {
            match (
                tessera::polygon::triangulate(&rings),
                medial_axis(&rings, &o),
            ) {
                (Ok(_), Ok(axis)) => {
                    check_structure(&axis);
                    ok += 1;
                }
                (Ok(_), Err(Error::Degenerate { .. })) => degenerate += 1,
                (Err(a), Err(b)) => {
                    assert_eq!(a, b, "{rings:?}");
                    rejected += 1;
                }
                (a, b) => panic!(
                    "{rings:?} {o:?}: polygon {:?}, medial {:?}",
                    a.err(),
                    b.err()
                ),
            }
        }
    }
    println!("random grid rings: {ok} axes, {rejected} rejected, {degenerate} degenerate");
    assert!(ok > 500 && rejected > 500);
}
