//! Proximity graphs: Gabriel, relative neighbourhood and β-skeletons against their
//! definitions.

use super::{expect_input_error, points2, points_literal};
use crate::oracle_graph;
use tessera::proximity::{beta_skeleton, gabriel, relative_neighbourhood, Skeleton};
use tessera::{delaunay, Error};

/// The β values tried: both sides of 1 and 2, an ulp above 1, and large.
const BETAS: [f64; 12] = [
    0.0,
    0.25,
    0.5,
    0.9,
    1.0,
    1.0000000000000002,
    1.25,
    1.5,
    2.0,
    2.5,
    3.0,
    10.0,
];

/// [`gabriel`], [`relative_neighbourhood`] and [`beta_skeleton`] (two β from [`BETAS`]
/// chosen by the last bytes, both [`Skeleton`]s) on up to 60 decoded points: sorted pairs
/// `i < j` of kept (smallest-index) copies; RNG ⊆ Gabriel ⊆ Delaunay edges; for β ≥ 1 the
/// lune skeleton within Gabriel and the circle one within the lune one; β = 1 is Gabriel and
/// β = 2 (lune) the RNG; for up to 10 distinct points every graph equals the brute-force definition
/// ([`oracle_graph::skeleton`], exact big integers). β NaN, infinite or negative is
/// `InvalidArgument`; bad points the right error.
///
/// # Panics
/// On the first violation, with the points as a paste-ready literal.
///
/// ```
/// tessera_testing::fuzz::check_proximity(b"\x00\x00 cocircular and collinear points");
/// ```
pub fn check_proximity(data: &[u8]) {
    let pts = points2(data, 60);
    let lit = || points_literal(&pts);
    let g = gabriel(&pts);
    if expect_input_error("gabriel", &pts, &g) {
        expect_input_error(
            "relative_neighbourhood",
            &pts,
            &relative_neighbourhood(&pts),
        );
        expect_input_error(
            "beta_skeleton",
            &pts,
            &beta_skeleton(&pts, 1.5, Skeleton::Lune),
        );
        return;
    }
    let g = g.unwrap_or_else(|e| panic!("gabriel: {e:?} on {}", lit()));
    let rng = relative_neighbourhood(&pts)
        .unwrap_or_else(|e| panic!("relative_neighbourhood: {e:?} on {}", lit()));
    let kept = oracle_graph::distinct(&pts);
    let well_formed = |name: &str, edges: &[[u32; 2]]| {
        assert!(
            edges.windows(2).all(|w| w[0] < w[1]),
            "{name}: not sorted on {}",
            lit()
        );
        for e in edges {
            assert!(
                e[0] < e[1]
                    && kept.binary_search(&e[0]).is_ok()
                    && kept.binary_search(&e[1]).is_ok(),
                "{name}: edge {e:?} on {}",
                lit()
            );
        }
    };
    let within = |small: &str, a: &[[u32; 2]], big: &str, b: &[[u32; 2]]| {
        if let Some(e) = a.iter().find(|e| b.binary_search(e).is_err()) {
            panic!("{small} has {e:?}, which {big} lacks, on {}", lit());
        }
    };
    well_formed("gabriel", &g);
    well_formed("rng", &rng);
    let t = delaunay::triangulate(&pts).unwrap_or_else(|e| panic!("triangulate: {e:?}"));
    let mut del: Vec<[u32; 2]> = t.edges().map(|[a, b]| [a.min(b), a.max(b)]).collect();
    del.sort_unstable();
    if !t.triangles().is_empty() {
        within("gabriel", &g, "the Delaunay triangulation", &del);
    }
    within("rng", &rng, "gabriel", &g);
    let n = kept.len();
    let small = n <= 10;
    if small {
        assert_eq!(
            g,
            oracle_graph::skeleton(&pts, 1.0, true),
            "gabriel vs definition on {}",
            lit()
        );
        assert_eq!(
            rng,
            oracle_graph::skeleton(&pts, 2.0, true),
            "rng vs definition on {}",
            lit()
        );
    }
    let last = data.last().copied().unwrap_or(0);
    let second = data.len().checked_sub(2).map_or(0, |i| data[i]);
    for beta in [
        BETAS[usize::from(last) % BETAS.len()],
        BETAS[usize::from(second) % BETAS.len()],
    ] {
        let run = |kind| {
            beta_skeleton(&pts, beta, kind)
                .unwrap_or_else(|e| panic!("beta_skeleton {beta} {kind:?}: {e:?} on {}", lit()))
        };
        let (lune, circle) = (run(Skeleton::Lune), run(Skeleton::Circle));
        well_formed("lune skeleton", &lune);
        well_formed("circle skeleton", &circle);
        if beta >= 1.0 {
            within("the lune skeleton", &lune, "gabriel", &g);
            within("the circle skeleton", &circle, "the lune skeleton", &lune);
        } else {
            assert_eq!(
                lune,
                circle,
                "beta {beta} < 1: lune and circle differ on {}",
                lit()
            );
        }
        if beta == 1.0 {
            assert_eq!(lune, g, "beta 1 is not gabriel on {}", lit());
        }
        if beta == 2.0 {
            assert_eq!(lune, rng, "beta 2 (lune) is not the rng on {}", lit());
        }
        if small {
            for (kind, got) in [(Skeleton::Lune, &lune), (Skeleton::Circle, &circle)] {
                let want = oracle_graph::skeleton(&pts, beta, kind == Skeleton::Lune);
                assert_eq!(
                    got,
                    &want,
                    "beta_skeleton {beta} {kind:?} vs definition on {}",
                    lit()
                );
            }
        }
    }
    for beta in [f64::NAN, f64::INFINITY, -0.5] {
        let r = beta_skeleton(&pts, beta, Skeleton::Lune);
        assert!(
            matches!(r, Err(Error::InvalidArgument { .. })),
            "beta {beta}: {r:?}"
        );
    }
}
