//! `voronoi::Sites` against brute force (exact comparisons, ties to the smaller index) on
//! every generator: nearest site, k nearest, batch queries with warm starts; queries on sites,
//! on Voronoi edges and vertices (equidistant), far outside, and at awkward scales; the
//! float-key fast path (small k: candidate list; large k: heap) and its exact fallbacks on
//! degenerate sets (grid, cocircular, duplicates, collinear) and awkward coordinates.

use proptest::prelude::*;
use std::cmp::Ordering;
use tessera::predicates::cmp_dist2;
use tessera::voronoi::Sites;
use tessera_testing::{gen2, rng::Rng};

type P = [f64; 2];

/// The k nearest by brute force: distinct sites (the kept copy of duplicates), sorted by
/// exact distance, then index.
fn brute(sites: &[P], q: P, k: usize) -> Vec<u32> {
    let dups = tessera::input::duplicates(sites);
    let dropped: std::collections::HashSet<u32> = dups.iter().map(|d| d[0]).collect();
    let mut ids: Vec<u32> = (0..sites.len() as u32)
        .filter(|i| !dropped.contains(i))
        .collect();
    ids.sort_by(|&a, &b| cmp_dist2(q, sites[a as usize], q, sites[b as usize]).then(a.cmp(&b)));
    ids.truncate(k);
    ids
}

fn queries(sites: &[P], r: &mut Rng, m: usize) -> Vec<P> {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in sites {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let mut out = Vec::new();
    for i in 0..m {
        let q = match i % 4 {
            // On a site, or the midpoint of two (on a Voronoi edge when they are neighbours).
            0 => sites[r.below(sites.len() as u64) as usize],
            1 => {
                let (a, b) = (
                    sites[r.below(sites.len() as u64) as usize],
                    sites[r.below(sites.len() as u64) as usize],
                );
                [a[0] * 0.5 + b[0] * 0.5, a[1] * 0.5 + b[1] * 0.5]
            }
            // Anywhere around, including far outside the sites' box.
            2 => [
                lo[0] + (hi[0] - lo[0]) * r.range(-1.0, 2.0),
                lo[1] + (hi[1] - lo[1]) * r.range(-1.0, 2.0),
            ],
            _ => [
                r.range(lo[0], hi[0] + f64::MIN_POSITIVE),
                r.range(lo[1], hi[1] + f64::MIN_POSITIVE),
            ],
        };
        if q[0].is_finite() && q[1].is_finite() {
            out.push(q);
        }
    }
    out
}

#[test]
fn nearest_and_k_nearest_match_brute_force() {
    type Gen = fn(usize, u64) -> Vec<P>;
    let gens: [(&str, Gen); 9] = [
        ("uniform", gen2::uniform),
        ("gaussian", gen2::gaussian),
        ("grid", gen2::grid),
        ("circle", gen2::circle),
        ("cocircular", gen2::cocircular),
        ("duplicates", gen2::duplicates),
        ("collinear", gen2::collinear),
        ("all_equal", gen2::all_equal),
        ("mixed", gen2::mixed),
    ];
    let mut r = Rng::new(8);
    let seeds = if cfg!(debug_assertions) { 2 } else { 10 };
    for (name, gen) in gens {
        for n in [1, 2, 3, 7, 40, 300] {
            for seed in 0..seeds {
                let sites = gen(n, seed);
                let index = Sites::new(&sites).expect("valid sites");
                let qs = queries(&sites, &mut r, 40);
                let batch = index.nearest_all(&qs).expect("finite queries");
                let batch_k = index.k_nearest_all(&qs, 5).expect("finite queries");
                for (i, &q) in qs.iter().enumerate() {
                    let want = brute(&sites, q, 12);
                    assert_eq!(index.nearest(q), want[0], "{name} n={n} q={q:?}");
                    assert_eq!(batch[i], want[0], "{name} batch");
                    for k in [1, 3, 12] {
                        let got = index.k_nearest(q, k);
                        assert_eq!(got, want[..k.min(want.len())], "{name} n={n} k={k} q={q:?}");
                    }
                    assert_eq!(batch_k[i], want[..5.min(want.len())], "{name} batch k");
                }
            }
        }
    }
}

#[test]
fn awkward_scales() {
    let mut r = Rng::new(3);
    for (scale, offset) in [(1e-300, 0.0), (1e300, 0.0), (1.0, 1e15)] {
        let sites = gen2::scaled(&gen2::grid(200, 1), scale, offset);
        let index = Sites::new(&sites).expect("valid sites");
        for q in queries(&sites, &mut r, 200) {
            assert_eq!(
                index.nearest(q),
                brute(&sites, q, 1)[0],
                "scale {scale} offset {offset}"
            );
        }
    }
}

#[test]
fn bad_input_is_an_error() {
    assert!(Sites::new(&[]).is_err());
    let index = Sites::new(&[[0.0, 0.0], [1.0, 0.0]]).expect("valid");
    assert!(index.nearest_all(&[[0.0, f64::NAN]]).is_err());
    // A non-finite single query never panics.
    let _ = index.nearest([f64::INFINITY, 0.0]);
    assert_eq!(
        cmp_dist2([0.0, 0.0], [1.0, 0.0], [0.0, 0.0], [0.0, 1.0]),
        Ordering::Equal
    );
}

/// Every k of the batch and of single queries against brute force: small k (the candidate
/// list), k past 32 (the heap), and k beyond the number of sites.
fn check_all_k(sites: &[P], qs: &[P], what: &str) {
    let index = Sites::new(sites).expect("valid sites");
    let n = sites.len();
    for k in [1, 2, 10, 32, 33, 50, n + 3] {
        let batch = index.k_nearest_all(qs, k).expect("finite queries");
        let flat = index.k_nearest_flat(qs, k).expect("finite queries");
        let m = k.min(index.distinct_sites());
        assert_eq!(flat.len(), qs.len() * m, "{what} flat k={k}");
        for (i, &q) in qs.iter().enumerate() {
            let want = brute(sites, q, k);
            assert_eq!(want.len(), m, "{what} k={k}: every answer has m sites");
            assert_eq!(batch[i], want, "{what} batch k={k} q={q:?}");
            assert_eq!(flat[i * m..(i + 1) * m], want, "{what} flat k={k} q={q:?}");
            assert_eq!(index.k_nearest(q, k), want, "{what} k={k} q={q:?}");
            // A warm start anywhere, including a duplicate's index and out of range.
            let start = (i * 7 % (n + 2)) as u32;
            assert_eq!(
                index.k_nearest_from(q, k, start),
                want,
                "{what} from {start}"
            );
        }
    }
}

#[test]
fn large_k_and_every_path_on_degenerate_sets() {
    let mut r = Rng::new(21);
    type Gen = fn(usize, u64) -> Vec<P>;
    let gens: [(&str, Gen); 6] = [
        ("uniform", gen2::uniform),
        ("grid", gen2::grid),
        ("cocircular", gen2::cocircular),
        ("duplicates", gen2::duplicates),
        ("collinear", gen2::collinear),
        ("all_equal", gen2::all_equal),
    ];
    for (name, gen) in gens {
        for n in [5, 60, 400] {
            let sites = gen(n, 4);
            let qs = queries(&sites, &mut r, 30);
            check_all_k(&sites, &qs, name);
        }
    }
}

#[test]
fn k_nearest_at_awkward_scales() {
    let mut r = Rng::new(5);
    // 1e200: squared distances overflow (the exact fallback); 1e-300: they underflow.
    for (scale, offset) in [(1e-300, 0.0), (1e300, 0.0), (1e200, 0.0), (1.0, 1e15)] {
        let sites = gen2::scaled(&gen2::grid(150, 2), scale, offset);
        let qs = queries(&sites, &mut r, 40);
        check_all_k(&sites, &qs, &format!("scale {scale} offset {offset}"));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, ..ProptestConfig::default() })]

    /// Tiny integer sites and queries (half-integers too): duplicates, collinear runs,
    /// cocircular sets and exact distance ties everywhere.
    #[test]
    fn prop_small_integer_sets(
        raw in prop::collection::vec((-4i32..=4, -4i32..=4), 1..50),
        rawq in prop::collection::vec((-10i32..=10, -10i32..=10), 1..12),
        k in 1usize..40,
    ) {
        let sites: Vec<P> = raw.iter().map(|&(x, y)| [f64::from(x), f64::from(y)]).collect();
        let qs: Vec<P> = rawq.iter().map(|&(x, y)| [f64::from(x) * 0.5, f64::from(y) * 0.5]).collect();
        let index = Sites::new(&sites).expect("valid sites");
        let batch = index.k_nearest_all(&qs, k).expect("finite");
        let flat = index.k_nearest_flat(&qs, k).expect("finite");
        let one = index.nearest_all(&qs).expect("finite");
        let m = k.min(index.distinct_sites());
        prop_assert_eq!(flat.len(), qs.len() * m);
        for (i, &q) in qs.iter().enumerate() {
            let want = brute(&sites, q, k);
            prop_assert_eq!(&batch[i], &want);
            prop_assert_eq!(&flat[i * m..(i + 1) * m], &want[..]);
            prop_assert_eq!(one[i], want[0]);
        }
    }

    /// Near-ties the float keys cannot order: around the query (the origin, so that every
    /// coordinate difference is exact and only the squares and their sums round), random
    /// points b and sites on the axes at b's rounded radius a few ulps in or out, whose
    /// exact distances differ from b's in bits the rounded keys lose (a few in a thousand
    /// such pairs order the other way by key).
    #[test]
    fn prop_near_ties_beyond_float_keys(
        bs in prop::collection::vec((0.1f64..10.0, 0.1f64..10.0), 1..6),
        k in 1usize..48,
    ) {
        let bump = |x: f64, i: i64| f64::from_bits((x.to_bits() as i64 + i) as u64);
        let mut sites: Vec<P> = Vec::new();
        for (j, b) in bs.iter().enumerate() {
            sites.push([b.0, b.1]);
            let r = b.0.hypot(b.1);
            for i in -3..=3 {
                let d = bump(r, i);
                sites.push(match (j as i64 + i).rem_euclid(4) {
                    0 => [d, 0.0],
                    1 => [0.0, d],
                    2 => [-d, 0.0],
                    _ => [0.0, -d],
                });
            }
        }
        let q = [0.0, 0.0];
        let index = Sites::new(&sites).expect("valid sites");
        let want = brute(&sites, q, k);
        prop_assert_eq!(index.k_nearest(q, k), want.clone());
        prop_assert_eq!(index.k_nearest_all(&[q], k).expect("finite")[0].clone(), want);
    }
}
