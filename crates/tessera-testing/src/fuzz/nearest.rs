//! Nearest sites: every query of [`Sites`] against a full scan.

use super::{expect_input_error, first_non_finite, points2, points_literal};
use crate::oracle_graph;
use tessera::voronoi::Sites;
use tessera::{Error, Point2};

/// [`Sites`] on the first half of up to 100 decoded points, queried (80 at most) at the
/// second half, at every site and at midpoints of consecutive sites (ties): `nearest` and `nearest_from`
/// (from several starts, out-of-range ones included) equal the smallest-index nearest site
/// of a full scan ([`oracle_graph::nearest`]); `k_nearest` and `k_nearest_from` for
/// k = 0, 1, 2, 5 and n + 1 equal [`oracle_graph::k_nearest`]; `nearest_all`,
/// `k_nearest_all` and `k_nearest_flat` equal the single queries, or are `NonFinite` naming
/// the first bad query; `distinct_sites` counts the distinct points. A non-finite query to
/// `nearest` gets some site, no panic. Bad sites are the right error.
///
/// # Panics
/// On the first violation, with the sites and the query as paste-ready literals.
///
/// ```
/// tessera_testing::fuzz::check_nearest(b"\x00\x00 sites and queries on a small grid");
/// ```
pub fn check_nearest(data: &[u8]) {
    let pts = points2(data, 100);
    let (sites, extra) = pts.split_at(pts.len().div_ceil(2));
    let lit = || points_literal(sites);
    let r = Sites::new(sites);
    if expect_input_error("Sites::new", sites, &r) {
        return;
    }
    let s = r.unwrap_or_else(|e| panic!("Sites::new: {e:?} on {}", lit()));
    let n = sites.len();
    assert_eq!(
        s.distinct_sites(),
        oracle_graph::distinct(sites).len(),
        "distinct_sites on {}",
        lit()
    );
    let mut queries: Vec<Point2> = extra.to_vec();
    queries.extend_from_slice(sites);
    queries.extend(
        sites
            .windows(2)
            .map(|w| [w[0][0] * 0.5 + w[1][0] * 0.5, w[0][1] * 0.5 + w[1][1] * 0.5]),
    );
    let ks = [0, 1, 2, 5, n + 1];
    let mut singles: Vec<u32> = Vec::new();
    let mut k_singles: Vec<Vec<Vec<u32>>> = vec![Vec::new(); ks.len()];
    queries.truncate(80);
    let kept = oracle_graph::distinct(sites);
    for &q in &queries {
        if !(q[0].is_finite() && q[1].is_finite()) {
            let v = s.nearest(q);
            assert!((v as usize) < n, "nearest of {q:?}: {v} on {}", lit());
            continue;
        }
        let what = || format!("query {} on {}", points_literal(&[q]), lit());
        let order = oracle_graph::by_distance(sites, q);
        let want = order[0];
        assert_eq!(s.nearest(q), want, "nearest: {}", what());
        for start in [0, n as u32 - 1, n as u32 + 3, u32::MAX, want] {
            assert_eq!(
                s.nearest_from(q, start),
                want,
                "nearest_from {start}: {}",
                what()
            );
        }
        singles.push(want);
        for (i, &k) in ks.iter().enumerate() {
            let want: Vec<u32> = order
                .iter()
                .copied()
                .filter(|i| kept.binary_search(i).is_ok())
                .take(k)
                .collect();
            assert_eq!(s.k_nearest(q, k), want, "k_nearest {k}: {}", what());
            let start = (n / 2) as u32;
            assert_eq!(
                s.k_nearest_from(q, k, start),
                want,
                "k_nearest_from {k}: {}",
                what()
            );
            k_singles[i].push(want);
        }
    }
    let bad = first_non_finite(&queries);
    let all = s.nearest_all(&queries);
    match bad {
        Some(index) => assert!(
            matches!(all, Err(Error::NonFinite { index: i }) if i == index),
            "nearest_all with bad query {index}: {all:?} on {}",
            lit()
        ),
        None => assert_eq!(
            all.unwrap_or_else(|e| panic!("nearest_all: {e:?} on {}", lit())),
            singles,
            "nearest_all on {}",
            lit()
        ),
    }
    for (i, &k) in ks.iter().enumerate() {
        let nested = s.k_nearest_all(&queries, k);
        let flat = s.k_nearest_flat(&queries, k);
        if let Some(index) = bad {
            for r in [nested.map(|_| ()), flat.map(|_| ())] {
                assert!(
                    matches!(r, Err(Error::NonFinite { index: i }) if i == index),
                    "k_nearest_all/flat {k} with bad query {index}: {r:?} on {}",
                    lit()
                );
            }
            continue;
        }
        let nested = nested.unwrap_or_else(|e| panic!("k_nearest_all {k}: {e:?} on {}", lit()));
        assert_eq!(nested, k_singles[i], "k_nearest_all {k} on {}", lit());
        let flat = flat.unwrap_or_else(|e| panic!("k_nearest_flat {k}: {e:?} on {}", lit()));
        assert_eq!(
            flat,
            k_singles[i].concat(),
            "k_nearest_flat {k} on {}",
            lit()
        );
    }
}
