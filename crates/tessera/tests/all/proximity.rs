//! `proximity` against the definitions checked by brute force (exactly, over all triples):
//! Gabriel (closed diametral disk), RNG (open lune), β-skeletons (the regions documented on
//! `beta_skeleton`); the inclusion chain and monotonicity in β; the skeleton predicates
//! against a `num-rational` oracle.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, Zero};
use std::cmp::Ordering;
use std::collections::HashSet;
use tessera::predicates::{cmp_apex_angle, cmp_circle_disk, cmp_dist2, cmp_lune_disk, dot_sign};
use tessera::proximity::{beta_skeleton, gabriel, relative_neighbourhood, Skeleton};
use tessera_testing::{gen2, rng::Rng};

type P = [f64; 2];
type Gen = fn(usize, u64) -> Vec<P>;

/// The indices that are not dropped duplicates (the first copy of each point is kept).
fn kept(points: &[P]) -> Vec<u32> {
    let dropped: HashSet<u32> = tessera::input::duplicates(points)
        .iter()
        .map(|d| d[0])
        .collect();
    (0..points.len() as u32)
        .filter(|i| !dropped.contains(i))
        .collect()
}

/// Every pair of kept points whose region (`blocks(p, q, r)`) holds no other kept point.
fn brute(points: &[P], blocks: impl Fn(P, P, P) -> bool) -> Vec<[u32; 2]> {
    let ids = kept(points);
    let p = |i: u32| points[i as usize];
    let mut out = Vec::new();
    for (x, &i) in ids.iter().enumerate() {
        for &j in &ids[x + 1..] {
            let empty = ids
                .iter()
                .filter(|&&k| k != i && k != j)
                .all(|&k| !blocks(p(i), p(j), p(k)));
            if empty {
                out.push([i, j]);
            }
        }
    }
    out
}

fn gabriel_blocks(p: P, q: P, r: P) -> bool {
    dot_sign(r, p, r, q) != Ordering::Greater
}

fn rng_blocks(p: P, q: P, r: P) -> bool {
    cmp_dist2(p, r, p, q) == Ordering::Less && cmp_dist2(q, r, p, q) == Ordering::Less
}

/// The region of `beta_skeleton`, straight from its documentation (the circle-based one by
/// the apex angle, not by the two disks the implementation searches).
fn skeleton_blocks(beta: f64, kind: Skeleton) -> impl Fn(P, P, P) -> bool {
    move |p, q, r| {
        if beta < 1.0 {
            cmp_apex_angle(p, q, r, beta) != Ordering::Less
        } else if beta == 1.0 {
            gabriel_blocks(p, q, r)
        } else {
            match kind {
                Skeleton::Lune => {
                    cmp_lune_disk(p, q, r, beta) == Ordering::Greater
                        && cmp_lune_disk(q, p, r, beta) == Ordering::Greater
                }
                Skeleton::Circle => cmp_apex_angle(p, q, r, beta) == Ordering::Greater,
            }
        }
    }
}

fn gens() -> [Gen; 11] {
    [
        gen2::axes,
        gen2::centred_grid,
        gen2::uniform,
        gen2::gaussian,
        gen2::grid,
        gen2::circle,
        gen2::cocircular,
        gen2::duplicates,
        gen2::collinear,
        gen2::mixed,
        clustered,
    ]
}

/// Tight clusters far apart: many short edges next to a few long ones.
fn clustered(n: usize, seed: u64) -> Vec<P> {
    let mut r = Rng::new(seed);
    let centres: Vec<P> = (0..4)
        .map(|_| [r.range(-1e3, 1e3), r.range(-1e3, 1e3)])
        .collect();
    (0..n)
        .map(|i| {
            let c = centres[i % 4];
            [c[0] + 1e-6 * r.gaussian(), c[1] + 1e-6 * r.gaussian()]
        })
        .collect()
}

/// Every generator at several sizes and seeds, plus 1e-300 and 1e300 scalings of a grid and
/// of uniform points.
fn inputs(sizes: &[usize], seeds: u64) -> Vec<Vec<P>> {
    let mut out = Vec::new();
    for gen in gens() {
        for &n in sizes {
            for seed in 0..seeds {
                out.push(gen(n, seed));
            }
        }
    }
    for scale in [1e-300, 1e300] {
        out.push(gen2::scaled(&gen2::grid(60, 1), scale, 0.0));
        out.push(gen2::scaled(&gen2::uniform(40, 2), scale, 0.0));
    }
    out
}

fn seeds() -> u64 {
    if cfg!(debug_assertions) {
        2
    } else {
        8
    }
}

#[test]
fn gabriel_matches_the_definition() {
    for pts in inputs(&[2, 3, 5, 12, 40, 120], seeds()) {
        let Ok(g) = gabriel(&pts) else { continue };
        assert_eq!(g, brute(&pts, gabriel_blocks), "{pts:?}");
    }
    assert!(gabriel(&[]).is_err());
}

#[test]
fn rng_matches_the_definition() {
    let mut edges = 0;
    for pts in inputs(&[2, 3, 5, 12, 40, 120], seeds()) {
        let Ok(g) = relative_neighbourhood(&pts) else {
            assert!(gabriel(&pts).is_err());
            continue;
        };
        let want = brute(&pts, rng_blocks);
        assert_eq!(g, want, "{pts:?}");
        edges += g.len();
    }
    assert!(edges > 1000);
    assert!(relative_neighbourhood(&[]).is_err());
}

/// A lune point whose only Delaunay neighbours are outside the lune: why the search cannot
/// stop at the neighbours of p and q.
#[test]
fn rng_killer_beyond_the_neighbours() {
    let pts = [[0.0, 0.0], [1.0, 0.0], [0.2, 0.72], [0.8, 0.7], [0.5, 0.85]];
    let tri = tessera::delaunay::triangulate(&pts).expect("valid");
    let mut near_r: Vec<u32> = tri
        .edges()
        .filter(|e| e.contains(&4))
        .map(|e| e[0] + e[1] - 4)
        .collect();
    near_r.sort_unstable();
    assert_eq!(near_r, vec![2, 3]);
    assert!(tri.edges().any(|e| e == [0, 1] || e == [1, 0]));
    assert!(gabriel(&pts).expect("valid").contains(&[0, 1]));
    assert!(rng_blocks(pts[0], pts[1], pts[4]));
    let rng = relative_neighbourhood(&pts).expect("valid");
    assert!(!rng.contains(&[0, 1]));
    assert_eq!(rng, brute(&pts, rng_blocks));
}

#[test]
fn skeletons_match_the_definition() {
    let betas = [1.0, 1.5, 2.0, 3.0, 1.0 + f64::EPSILON, 0.9, 0.5, 0.0];
    let mut total = 0;
    for pts in inputs(&[3, 5, 12, 40, 90], seeds()) {
        for beta in betas {
            for kind in [Skeleton::Lune, Skeleton::Circle] {
                let Ok(g) = beta_skeleton(&pts, beta, kind) else {
                    assert!(gabriel(&pts).is_err());
                    continue;
                };
                assert_eq!(
                    g,
                    brute(&pts, skeleton_blocks(beta, kind)),
                    "beta {beta} {kind:?} {pts:?}"
                );
                total += g.len();
            }
        }
    }
    assert!(total > 10_000);
}

#[test]
fn named_skeletons_are_gabriel_and_rng() {
    for pts in inputs(&[2, 3, 5, 12, 40, 200], seeds()) {
        let Ok(g) = gabriel(&pts) else { continue };
        for kind in [Skeleton::Lune, Skeleton::Circle] {
            assert_eq!(beta_skeleton(&pts, 1.0, kind).expect("valid"), g);
        }
        assert_eq!(
            beta_skeleton(&pts, 2.0, Skeleton::Lune).expect("valid"),
            relative_neighbourhood(&pts).expect("valid"),
            "{pts:?}"
        );
    }
}

fn subset(small: &[[u32; 2]], big: &[[u32; 2]]) -> bool {
    let big: HashSet<_> = big.iter().collect();
    small.iter().all(|e| big.contains(e))
}

#[test]
fn inclusion_chain_and_monotonicity() {
    let betas = [0.0, 0.3, 0.7, 0.95, 1.0, 1.2, 1.5, 2.0, 2.5, 4.0];
    for pts in inputs(&[3, 12, 60, 300], seeds()) {
        let Ok(tri) = tessera::delaunay::triangulate(&pts) else {
            continue;
        };
        let delaunay: Vec<[u32; 2]> = tri.edges().map(|[a, b]| [a.min(b), a.max(b)]).collect();
        let dups: HashSet<[u32; 2]> = tri
            .duplicates()
            .iter()
            .map(|&[d, k]| [d.min(k), d.max(k)])
            .collect();
        let emst: Vec<[u32; 2]> = tessera::emst(&pts)
            .expect("valid")
            .into_iter()
            .filter(|e| !dups.contains(e))
            .collect();
        let rng = relative_neighbourhood(&pts).expect("valid");
        let gab = gabriel(&pts).expect("valid");
        assert!(subset(&emst, &rng), "{pts:?}");
        assert!(subset(&rng, &gab));
        assert!(subset(&gab, &delaunay));
        for kind in [Skeleton::Lune, Skeleton::Circle] {
            let mut prev: Option<Vec<[u32; 2]>> = None;
            for beta in betas {
                if beta < 1.0 && pts.len() > 100 {
                    continue;
                }
                let g = beta_skeleton(&pts, beta, kind).expect("valid");
                if let Some(prev) = &prev {
                    assert!(subset(&g, prev), "beta {beta} {kind:?} {pts:?}");
                }
                if beta >= 1.0 {
                    assert!(subset(&g, &gab));
                }
                if kind == Skeleton::Circle {
                    let lune = beta_skeleton(&pts, beta, Skeleton::Lune).expect("valid");
                    assert!(subset(&g, &lune), "beta {beta} {pts:?}");
                }
                prev = Some(g);
            }
        }
    }
}

#[test]
fn bad_beta_and_large_inputs_are_errors() {
    let pts = gen2::uniform(10, 1);
    for beta in [
        f64::NAN,
        -0.5,
        f64::INFINITY,
        f64::NEG_INFINITY,
        -f64::MIN_POSITIVE,
    ] {
        for kind in [Skeleton::Lune, Skeleton::Circle] {
            let e = beta_skeleton(&pts, beta, kind).expect_err("bad beta");
            assert!(e.to_string().contains("beta"), "{e}");
        }
    }
    assert!(beta_skeleton(&pts, -0.0, Skeleton::Lune).is_ok());
    let big = gen2::uniform(tessera::proximity::BETA_BELOW_ONE_MAX_POINTS + 1, 3);
    let e = beta_skeleton(&big, 0.5, Skeleton::Lune).expect_err("too many for beta < 1");
    assert!(e.to_string().contains("at most"), "{e}");
    // Duplicates do not count against the cap, and collinear input needs no search.
    let mut dup = gen2::uniform(100, 4);
    dup.extend_from_within(..);
    assert!(beta_skeleton(&dup, 0.5, Skeleton::Circle).is_ok());
    let line: Vec<P> = (0..5000).map(|i| [i as f64, 2.0 * i as f64]).collect();
    let path = beta_skeleton(&line, 0.5, Skeleton::Lune).expect("collinear");
    assert_eq!(path.len(), 4999);
    assert!(beta_skeleton(&[], 2.0, Skeleton::Lune).is_err());
    assert!(beta_skeleton(&[[0.0, f64::NAN]], 2.0, Skeleton::Lune).is_err());
}

// ---- The skeleton predicates against exact rational arithmetic ----

fn q(x: f64) -> BigRational {
    BigRational::from_float(x).expect("finite")
}

fn sign(v: &BigRational) -> Ordering {
    if v.is_zero() {
        Ordering::Equal
    } else if v.is_positive() {
        Ordering::Greater
    } else {
        Ordering::Less
    }
}

/// Inside the disk centred at p + β/2 (q − p) of radius β/2 |pq|: compares the squared radius
/// with the squared distance to the (rational) centre.
fn lune_disk_oracle(p: P, q_: P, x: P, beta: f64) -> Ordering {
    let half = BigRational::new(BigInt::from(1), BigInt::from(2));
    let b = q(beta);
    let c: Vec<BigRational> = (0..2)
        .map(|k| q(p[k]) + &b * &half * (q(q_[k]) - q(p[k])))
        .collect();
    let r2 = &b * &b * &half * &half * ((q(q_[0]) - q(p[0])).pow(2) + (q(q_[1]) - q(p[1])).pow(2));
    let d2 = (q(x[0]) - &c[0]).pow(2) + (q(x[1]) - &c[1]).pow(2);
    sign(&(r2 - d2))
}

/// The apex angle against θ(β) through its cosine: cos∠ = D / √N with N = |a|²|b|²,
/// cos θ = √(1 − 1/β²) for β ≥ 1, −√(1 − β²) below.
fn apex_oracle(p: P, q_: P, x: P, beta: f64) -> Ordering {
    let a = [q(p[0]) - q(x[0]), q(p[1]) - q(x[1])];
    let b = [q(q_[0]) - q(x[0]), q(q_[1]) - q(x[1])];
    let dd = &a[0] * &b[0] + &a[1] * &b[1];
    let n = (a[0].pow(2) + a[1].pow(2)) * (b[0].pow(2) + b[1].pow(2));
    if n.is_zero() {
        return Ordering::Equal;
    }
    let bb = q(beta).pow(2);
    let one = BigRational::from_integer(BigInt::from(1));
    // The angle is larger exactly when its cosine is smaller.
    if beta >= 1.0 {
        let cos2 = (&bb - &one) / &bb; // cos²θ, cos θ ≥ 0
        if dd.is_negative() {
            return Ordering::Greater;
        }
        sign(&(&cos2 * &n - dd.pow(2)))
    } else {
        let cos2 = &one - &bb; // cos²θ, cos θ ≤ 0
        if !dd.is_negative() {
            return Ordering::Less;
        }
        sign(&(dd.pow(2) - cos2 * n))
    }
}

/// Inside the disk of diameter β|pq| through p and q centred left of p → q: on the left of the
/// line the points seeing pq at more than θ(β), on the right those seeing it at more than
/// π − θ(β) (cos² the same, cosine negative), on the line the open segment.
fn circle_disk_oracle(p: P, q_: P, x: P, beta: f64) -> Ordering {
    let beta = beta.max(1.0);
    let a = [q(p[0]) - q(x[0]), q(p[1]) - q(x[1])];
    let b = [q(q_[0]) - q(x[0]), q(q_[1]) - q(x[1])];
    let dd = &a[0] * &b[0] + &a[1] * &b[1];
    let cross = &a[0] * &b[1] - &a[1] * &b[0];
    let n = (a[0].pow(2) + a[1].pow(2)) * (b[0].pow(2) + b[1].pow(2));
    if cross.is_zero() || beta == 1.0 {
        // The open segment, or the diametral disk.
        return sign(&dd).reverse();
    }
    let bb = q(beta).pow(2);
    let cos2 = (&bb - BigRational::from_integer(BigInt::from(1))) / &bb;
    if cross.is_positive() {
        apex_oracle(p, q_, x, beta)
    } else if !dd.is_negative() {
        Ordering::Less
    } else {
        sign(&(dd.pow(2) - cos2 * n))
    }
}

/// Points near the boundaries (a point of the boundary rounded, then moved by a few ulps),
/// on integer lattices (exact ties), and scaled to 1e-300 / 1e300 or mixed with both.
fn cases(count: usize, seed: u64) -> Vec<(P, P, P, f64)> {
    let mut r = Rng::new(seed);
    let nudge = |v: f64, k: i64| {
        let bits = v.to_bits() as i64 + k;
        if v == 0.0 {
            v
        } else {
            f64::from_bits(bits as u64)
        }
    };
    let mut out = Vec::with_capacity(count);
    while out.len() < count {
        let beta = match r.below(6) {
            0 => 1.0,
            1 => 2.0,
            2 => 1.5,
            3 => r.range(0.0, 1.0),
            4 => r.range(1.0, 5.0),
            _ => (r.below(8) as f64) * 0.25,
        };
        let (p, qq, x) = if r.below(3) == 0 {
            let g = |r: &mut Rng| [(r.below(9) as f64) - 4.0, (r.below(9) as f64) - 4.0];
            (g(&mut r), g(&mut r), g(&mut r))
        } else {
            let p = [r.range(-1.0, 1.0), r.range(-1.0, 1.0)];
            let qq = [r.range(-1.0, 1.0), r.range(-1.0, 1.0)];
            let t = r.range(0.0, std::f64::consts::TAU);
            // A point near one of the circles involved: the lune disk, or the circle of the
            // threshold angle (radius β/2 |pq| or |pq|/(2β), centre on the bisector).
            let (ux, uy) = (qq[0] - p[0], qq[1] - p[1]);
            let d = ux.hypot(uy);
            let x = if r.below(2) == 0 {
                let c = [p[0] + beta / 2.0 * ux, p[1] + beta / 2.0 * uy];
                [
                    c[0] + beta / 2.0 * d * t.cos(),
                    c[1] + beta / 2.0 * d * t.sin(),
                ]
            } else {
                let rad = if beta >= 1.0 {
                    beta / 2.0 * d
                } else {
                    d / (2.0 * beta.max(1e-3))
                };
                let h = (rad * rad - d * d / 4.0).max(0.0).sqrt();
                let side = if r.below(2) == 0 { 1.0 } else { -1.0 };
                let c = [
                    (p[0] + qq[0]) / 2.0 - side * h * uy / d,
                    (p[1] + qq[1]) / 2.0 + side * h * ux / d,
                ];
                [c[0] + rad * t.cos(), c[1] + rad * t.sin()]
            };
            let k = r.below(7) as i64 - 3;
            (p, qq, [nudge(x[0], k), nudge(x[1], -k)])
        };
        let scale = match r.below(5) {
            0 => 1e-300,
            1 => 1e300,
            _ => 1.0,
        };
        let s = |v: P| [v[0] * scale, v[1] * scale];
        let (p, qq, x) = if r.below(8) == 0 {
            // Mix magnitudes inside one call: the exact stage.
            ([p[0] * 1e-300, p[1]], s(qq), [x[0], x[1] * 1e-200])
        } else {
            (s(p), s(qq), s(x))
        };
        if [p, qq, x].iter().flatten().all(|v| v.is_finite()) {
            out.push((p, qq, x, beta));
        }
    }
    out
}

#[test]
fn skeleton_predicates_match_rationals() {
    let n = if cfg!(debug_assertions) {
        3_000
    } else {
        40_000
    };
    let mut seen = [[0usize; 3]; 3];
    for (p, qq, x, beta) in cases(n, 11) {
        let want = [
            lune_disk_oracle(p, qq, x, beta),
            apex_oracle(p, qq, x, beta),
            circle_disk_oracle(p, qq, x, beta),
        ];
        let got = [
            cmp_lune_disk(p, qq, x, beta),
            cmp_apex_angle(p, qq, x, beta),
            cmp_circle_disk(p, qq, x, beta),
        ];
        let exact = [
            tessera::predicates::exact::cmp_lune_disk(p, qq, x, beta),
            tessera::predicates::exact::cmp_apex_angle(p, qq, x, beta),
            tessera::predicates::exact::cmp_circle_disk(p, qq, x, beta),
        ];
        assert_eq!(got, want, "{p:?} {qq:?} {x:?} beta {beta}");
        assert_eq!(exact, want, "{p:?} {qq:?} {x:?} beta {beta}");
        for k in 0..3 {
            seen[k][want[k] as i8 as usize + 1] += 1;
        }
    }
    // Every outcome of every predicate occurs, ties included.
    for s in seen {
        assert!(s.iter().all(|&c| c > 10), "{seen:?}");
    }
}

#[test]
fn rng_lune_disk_is_cmp_dist2() {
    for (p, qq, x, _) in cases(5_000, 12) {
        assert_eq!(cmp_lune_disk(p, qq, x, 2.0), cmp_dist2(p, qq, x, qq));
    }
}

/// Timings (no assertions): `cargo test --release -p tessera --test all proximity_speed --
/// --ignored --nocapture`. The graphs against the triangulation they start from, side by side
/// in one run, best of three. `TESSERA_SPEED_SMALL=1`: only n = 10⁵;
/// `TESSERA_SPEED_ONLY=rng` (a row name): only that row, e.g. under callgrind.
#[test]
#[ignore]
fn proximity_speed() {
    let best = |f: &dyn Fn() -> usize| {
        let mut t = f64::INFINITY;
        let mut len = 0;
        for _ in 0..3 {
            let s = std::time::Instant::now();
            len = f();
            t = t.min(s.elapsed().as_secs_f64());
        }
        (t, len)
    };
    for n in [100_000, 1_000_000] {
        if n > 100_000 && std::env::var_os("TESSERA_SPEED_SMALL").is_some() {
            break;
        }
        let pts = gen2::uniform(n, 1);
        let rows: [(&str, &dyn Fn() -> usize); 8] = [
            ("delaunay", &|| {
                tessera::delaunay::triangulate(&pts)
                    .map(|t| t.num_edges())
                    .unwrap_or(0)
            }),
            ("gabriel", &|| gabriel(&pts).map(|g| g.len()).unwrap_or(0)),
            ("rng", &|| {
                relative_neighbourhood(&pts).map(|g| g.len()).unwrap_or(0)
            }),
            ("lune 2", &|| {
                beta_skeleton(&pts, 2.0, Skeleton::Lune)
                    .map(|g| g.len())
                    .unwrap_or(0)
            }),
            ("lune 1.5", &|| {
                beta_skeleton(&pts, 1.5, Skeleton::Lune)
                    .map(|g| g.len())
                    .unwrap_or(0)
            }),
            ("circle 1.5", &|| {
                beta_skeleton(&pts, 1.5, Skeleton::Circle)
                    .map(|g| g.len())
                    .unwrap_or(0)
            }),
            ("lune 3", &|| {
                beta_skeleton(&pts, 3.0, Skeleton::Lune)
                    .map(|g| g.len())
                    .unwrap_or(0)
            }),
            ("circle 3", &|| {
                beta_skeleton(&pts, 3.0, Skeleton::Circle)
                    .map(|g| g.len())
                    .unwrap_or(0)
            }),
        ];
        let only = std::env::var("TESSERA_SPEED_ONLY").ok();
        for (name, f) in rows {
            if only.as_deref().is_some_and(|o| o != name) {
                continue;
            }
            let (t, len) = best(f);
            println!("n = {n:>8} {name:>10}: {:>8.3} s, {len} edges", t);
        }
    }
    if std::env::var_os("TESSERA_SPEED_SMALL").is_some() {
        return;
    }
    let n = tessera::proximity::BETA_BELOW_ONE_MAX_POINTS;
    let uniform = gen2::uniform(n, 2);
    let convex = gen2::circle(n, 2);
    for (name, pts) in [("uniform", &uniform), ("circle", &convex)] {
        for beta in [0.5, 0.95] {
            let (t, len) = best(&|| {
                beta_skeleton(pts, beta, Skeleton::Lune)
                    .map(|g| g.len())
                    .unwrap_or(0)
            });
            println!("n = {n:>8} {name:>8} beta {beta}: {t:>8.3} s, {len} edges");
        }
    }
}
