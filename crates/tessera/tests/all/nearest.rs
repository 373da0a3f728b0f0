//! `voronoi::Sites` against brute force (exact comparisons, ties to the smaller index) on
//! every generator: nearest site, k nearest, batch queries with warm starts; queries on sites,
//! on Voronoi edges and vertices (equidistant), far outside, and at awkward scales; the
//! float-key fast path (small k: candidate list; large k: heap) and its exact fallbacks on
//! degenerate sets (grid, cocircular, duplicates, collinear) and awkward coordinates; single
//! queries in random order from the start table (clustered, elongated, ±0.0, far away);
//! radius queries (exact against r, with r exactly at a site's distance); distances; the
//! `_parallel` batches equal to the sequential ones on pools of 1, 2, 3, 4 and 8 threads.

use proptest::prelude::*;
use std::cmp::Ordering;
use tessera::predicates::{cmp_dist2, exact};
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
        // Radii at these scales too (squares that overflow or underflow).
        let index = Sites::new(&sites).expect("valid sites");
        for (i, &q) in qs.iter().enumerate() {
            let s = sites[i * 7 % sites.len()];
            let rad = (q[0] - s[0]).hypot(q[1] - s[1]);
            assert_eq!(
                index.within(q, rad),
                brute_within(&sites, q, rad),
                "scale {scale}"
            );
        }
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

    /// Radii on the same tiny integer sets: integer and half-integer radii put sites exactly
    /// on the circle everywhere.
    #[test]
    fn prop_small_integer_sets_radius(
        raw in prop::collection::vec((-4i32..=4, -4i32..=4), 1..50),
        rawq in prop::collection::vec((-10i32..=10, -10i32..=10), 1..12),
        r2 in 0i32..=12,
    ) {
        let sites: Vec<P> = raw.iter().map(|&(x, y)| [f64::from(x), f64::from(y)]).collect();
        let qs: Vec<P> = rawq.iter().map(|&(x, y)| [f64::from(x) * 0.5, f64::from(y) * 0.5]).collect();
        let rad = f64::from(r2) * 0.5;
        let index = Sites::new(&sites).expect("valid sites");
        let batch = index.within_all(&qs, rad).expect("finite");
        for (i, &q) in qs.iter().enumerate() {
            let want = brute_within(&sites, q, rad);
            prop_assert_eq!(&batch[i], &want);
            prop_assert_eq!(index.within(q, rad), want);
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

/// `n` sites in a few tight gaussian clusters (σ = 1e-4 in a unit box: most start blocks of
/// a grid over the box are empty, the others crowded), plus a few far outliers.
fn clustered(n: usize, seed: u64) -> Vec<P> {
    let mut r = Rng::new(seed);
    let centres: Vec<P> = (0..5).map(|_| [r.f64(), r.f64()]).collect();
    let mut out: Vec<P> = (0..n)
        .map(|_| {
            let c = centres[r.below(5) as usize];
            [c[0] + 1e-4 * r.gaussian(), c[1] + 1e-4 * r.gaussian()]
        })
        .collect();
    out.extend([[-3.0, 2.0], [5.0, 5.0]]);
    out
}

/// Sites along a thin diagonal strip 10⁴ times longer than wide (the start table's square
/// blocks, not stretched ones).
fn elongated(n: usize, seed: u64) -> Vec<P> {
    let mut r = Rng::new(seed);
    (0..n)
        .map(|_| {
            let t = r.range(0.0, 1e4);
            [t, 0.5 * t + r.f64()]
        })
        .collect()
}

/// Every site on ±0.0 and small integers: -0.0 and 0.0 are one point.
fn signed_zeros(n: usize, seed: u64) -> Vec<P> {
    let mut r = Rng::new(seed);
    let c = |r: &mut Rng| match r.below(5) {
        0 => 0.0,
        1 => -0.0,
        2 => 1.0,
        3 => -1.0,
        _ => 2.0,
    };
    (0..n).map(|_| [c(&mut r), c(&mut r)]).collect()
}

#[test]
fn single_queries_in_random_order_match_brute_force() {
    type Gen = fn(usize, u64) -> Vec<P>;
    let gens: [(&str, Gen); 8] = [
        ("uniform", gen2::uniform),
        ("gaussian", gen2::gaussian),
        ("clustered", clustered),
        ("elongated", elongated),
        ("signed zeros", signed_zeros),
        ("grid", gen2::grid),
        ("duplicates", gen2::duplicates),
        ("cocircular", gen2::cocircular),
    ];
    let mut r = Rng::new(12);
    for (name, gen) in gens {
        for n in [1, 4, 50, 2000] {
            let sites = gen(n, 3);
            let index = Sites::new(&sites).expect("valid sites");
            let mut qs = queries(&sites, &mut r, 300);
            // Far away in every direction, and on ±0.0.
            for (dx, dy) in [(1e6, 0.0), (-1e9, 3.0), (0.5, -1e12), (-1e15, -1e15)] {
                qs.push([sites[0][0] + dx, sites[0][1] + dy]);
            }
            qs.extend([[0.0, -0.0], [-0.0, 0.0]]);
            for &q in &qs {
                let want = brute(&sites, q, 10);
                assert_eq!(index.nearest(q), want[0], "{name} n={n} q={q:?}");
                assert_eq!(index.k_nearest(q, 1), want[..1], "{name} k=1 q={q:?}");
                assert_eq!(index.k_nearest(q, 10), want, "{name} k=10 q={q:?}");
                // A warm start anywhere gives the same answers.
                let start = r.below(n as u64 + 3) as u32;
                assert_eq!(index.nearest_from(q, start), want[0], "{name} from {start}");
            }
        }
    }
}

/// The sites within `r` of `q` by brute force: distinct sites (kept copies) with
/// |q − s|² ≤ r² in big-number arithmetic, sorted by exact distance, then index.
fn brute_within(sites: &[P], q: P, r: f64) -> Vec<u32> {
    let mut ids = brute(sites, q, sites.len());
    if r.is_nan() || r < 0.0 {
        ids.clear();
    } else if r.is_finite() {
        ids.retain(|&i| {
            exact::cmp_dist2(q, sites[i as usize], [0.0, 0.0], [r, 0.0]) != Ordering::Greater
        });
    }
    ids
}

#[test]
fn radius_queries_match_brute_force() {
    type Gen = fn(usize, u64) -> Vec<P>;
    let gens: [(&str, Gen); 7] = [
        ("uniform", gen2::uniform),
        ("grid", gen2::grid),
        ("duplicates", gen2::duplicates),
        ("cocircular", gen2::cocircular),
        ("collinear", gen2::collinear),
        ("clustered", clustered),
        ("all_equal", gen2::all_equal),
    ];
    let mut r = Rng::new(31);
    for (name, gen) in gens {
        for n in [1, 6, 300] {
            let sites = gen(n, 2);
            let index = Sites::new(&sites).expect("valid sites");
            let qs = queries(&sites, &mut r, 60);
            // Radii exactly at a site's distance (rounded: the exact comparison decides),
            // zero, and ones that take in a few, many or all sites.
            let mut radii = vec![0.0, -1.0, f64::INFINITY];
            for _ in 0..4 {
                let (a, b) = (
                    sites[r.below(n as u64) as usize],
                    qs[r.below(qs.len() as u64) as usize],
                );
                radii.push((a[0] - b[0]).hypot(a[1] - b[1]));
            }
            let span = sites
                .iter()
                .fold(0.0f64, |m, p| m.max(p[0].abs()).max(p[1].abs()));
            radii.extend([span * 0.01, span * 0.1, span * 3.0]);
            for &rad in &radii {
                let batch = index.within_all(&qs, rad).expect("finite queries");
                for (i, &q) in qs.iter().enumerate() {
                    let want = brute_within(&sites, q, rad);
                    assert_eq!(index.within(q, rad), want, "{name} n={n} r={rad} q={q:?}");
                    assert_eq!(batch[i], want, "{name} batch r={rad}");
                    for &s in want.iter().take(3) {
                        assert!(index.is_within(q, s, rad), "{name} is_within");
                    }
                    // The k nearest within r: k_nearest cut where is_within fails.
                    let cut: Vec<u32> = index
                        .k_nearest(q, 4)
                        .into_iter()
                        .take_while(|&s| index.is_within(q, s, rad))
                        .collect();
                    assert_eq!(cut, want[..want.len().min(4)], "{name} k within r={rad}");
                }
            }
        }
    }
}

#[test]
fn radius_is_exact_against_r_not_a_rounded_square() {
    let sites = [
        [0.3, 0.4],
        [0.6, 0.8],
        [1.0, 1e-9],
        [1.0, 0.0],
        [-0.5, 0.0],
        [9.0, 9.0],
    ];
    let index = Sites::new(&sites).expect("valid sites");
    let o = [0.0, 0.0];
    // 0.3² + 0.4² of the doubles is a little above 0.25 (and rounds to 0.25): outside the
    // closed disk of radius 0.5; (-0.5, 0) is on its circle: inside.
    assert_eq!(index.within(o, 0.5), vec![4]);
    assert!(!index.is_within(o, 0, 0.5));
    // (1, 1e-9): 1 + 1e-18 rounds to 1 = 1²; the exact test keeps it out, (1, 0) is in;
    // so is (0.6, 0.8) of the doubles, whose squares sum to a little more than 1.
    assert_eq!(index.within(o, 1.0), vec![4, 0, 3]);
    assert!(!index.is_within(o, 1, 1.0));
    assert!(index.is_within(o, 2, 1.0 + 1e-15));
    // Degenerate radii and queries: nothing, or everything for an infinite radius.
    assert!(index.within(o, -0.0).is_empty());
    assert!(index.within(o, f64::NAN).is_empty());
    assert!(index.within([f64::NAN, 0.0], 1.0).is_empty());
    assert_eq!(index.within(o, f64::INFINITY).len(), 6);
    assert!(index.within_all(&[o], f64::NAN).is_err());
    assert!(index.within_all(&[[f64::INFINITY, 0.0]], 1.0).is_err());
    assert!(!index.is_within(o, 99, 10.0));
    // Huge radii whose squares overflow, at huge coordinates whose keys overflow.
    let far = [[1e300, 0.0], [-1e300, 0.0], [0.0, 1e300]];
    let index = Sites::new(&far).expect("valid sites");
    assert_eq!(index.within(o, 1e300), vec![0, 1, 2]);
    assert_eq!(index.within([1e300, 1e300], 1e300), vec![0, 2]);
    assert_eq!(index.within([1e300, 1e300], 9.99e299), Vec::<u32>::new());
}

#[test]
fn radius_queries_reaching_thousands_of_sites() {
    // Beyond the search set's window (4096 sites) and the thread's kept lists.
    let sites = gen2::uniform(20_000, 9);
    let index = Sites::new(&sites).expect("valid sites");
    for (q, rad) in [([0.5, 0.5], 0.3), ([0.0, 0.0], 2.0), ([0.9, 0.1], 0.05)] {
        let got = index.within(q, rad);
        assert_eq!(got, brute_within(&sites, q, rad), "r = {rad}");
        // The thread's lists are fine afterwards.
        assert_eq!(index.k_nearest(q, 3), brute(&sites, q, 3));
    }
    assert_eq!(index.within([0.5, 0.5], 2.0).len(), 20_000);
}

#[test]
fn distances_are_the_rounded_euclidean_ones() {
    let sites = gen2::duplicates(300, 4);
    let index = Sites::new(&sites).expect("valid sites");
    let mut r = Rng::new(2);
    for q in queries(&sites, &mut r, 100) {
        for (i, s) in sites.iter().enumerate() {
            let d = index.distance(q, i as u32);
            assert_eq!(d, (q[0] - s[0]).hypot(q[1] - s[1]), "site {i}");
        }
        let near = index.k_nearest(q, 5);
        let d: Vec<f64> = near.iter().map(|&s| index.distance(q, s)).collect();
        assert!(d.windows(2).all(|w| w[0] <= w[1]), "{d:?}");
    }
    assert!(index.distance([0.0, 0.0], 300).is_nan());
}

#[test]
fn parallel_batches_equal_sequential_ones_for_every_thread_count() {
    // Enough queries for many pieces of the curve (pieces of at least 4096 queries).
    let mut sites = gen2::uniform(3000, 5);
    sites.extend(gen2::grid(400, 1));
    sites.extend_from_within(..200);
    let mut r = Rng::new(17);
    let mut qs = queries(&sites, &mut r, 40_000);
    qs.extend(gen2::gaussian(10_000, 3));
    let index = Sites::new(&sites).expect("valid sites");
    let one = index.nearest_all(&qs).expect("finite");
    let flat = index.k_nearest_flat(&qs, 7).expect("finite");
    let lists = index.k_nearest_all(&qs, 40).expect("finite");
    let within = index.within_all(&qs, 0.02).expect("finite");
    for (i, &q) in qs.iter().enumerate().step_by(97) {
        let want = brute(&sites, q, 40);
        assert_eq!(one[i], want[0]);
        assert_eq!(flat[i * 7..(i + 1) * 7], want[..7]);
        assert_eq!(lists[i], want);
        assert_eq!(within[i], brute_within(&sites, q, 0.02));
    }
    for threads in [1, 2, 3, 4, 8] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a thread pool");
        pool.install(|| {
            let built = Sites::new_parallel(&sites).expect("valid sites");
            for ix in [&index, &built] {
                assert_eq!(
                    ix.nearest_all_parallel(&qs).expect("finite"),
                    one,
                    "{threads} threads"
                );
                assert_eq!(
                    ix.k_nearest_flat_parallel(&qs, 7).expect("finite"),
                    flat,
                    "{threads}"
                );
                assert_eq!(
                    ix.k_nearest_all_parallel(&qs, 40).expect("finite"),
                    lists,
                    "{threads}"
                );
                assert_eq!(
                    ix.within_all_parallel(&qs, 0.02).expect("finite"),
                    within,
                    "{threads}"
                );
            }
            assert_eq!(built.nearest_all(&qs).expect("finite"), one);
            assert!(index.nearest_all_parallel(&[[f64::NAN, 0.0]]).is_err());
            assert!(index.within_all_parallel(&qs, f64::NAN).is_err());
        });
    }
}

/// The walk skips neighbours by their offsets rounded to bytes: sets whose neighbourhoods mix
/// spacings of 1e-12 and 1e12 (exponents that do not fit, offsets rounded to 0 next to
/// offsets of 127 units), near-ties on Voronoi edges and ±0.0, against brute force.
#[test]
fn rounded_offsets_never_drop_a_nearer_site() {
    let mut r = Rng::new(12);
    for round in 0..40 {
        let mut sites: Vec<P> = Vec::new();
        let spread = [1e-12, 1e-3, 1.0, 1e6, 1e12][round % 5];
        for _ in 0..60 {
            sites.push([r.range(-1.0, 1.0) * spread, r.range(-1.0, 1.0) * spread]);
        }
        // A tight cluster beside far sites, and points on the axes with both zeros.
        for i in 0..30 {
            let t = f64::from(i) * 1e-9 * spread;
            sites.push([spread + t, spread - t]);
        }
        sites.extend([
            [0.0, 0.0],
            [-0.0, spread],
            [spread, -0.0],
            [1e12, 1e12],
            [-1e-12, 0.0],
        ]);
        let index = Sites::new(&sites).expect("valid sites");
        let mut qs = queries(&sites, &mut r, 150);
        // Queries on the bisectors of close pairs: the rounded bounds cannot tell them.
        for w in sites.windows(2).take(40) {
            qs.push([(w[0][0] + w[1][0]) / 2.0, (w[0][1] + w[1][1]) / 2.0]);
        }
        for &q in &qs {
            let want = brute(&sites, q, 10);
            assert_eq!(index.nearest(q), want[0], "round {round} q {q:?}");
            assert_eq!(index.k_nearest(q, 1), want[..1], "round {round} q {q:?}");
            assert_eq!(index.k_nearest(q, 10), want, "round {round} q {q:?}");
            let s = sites[want[3] as usize];
            let rad = (q[0] - s[0]).hypot(q[1] - s[1]);
            assert_eq!(
                index.within(q, rad),
                brute_within(&sites, q, rad),
                "round {round}"
            );
        }
    }
}
