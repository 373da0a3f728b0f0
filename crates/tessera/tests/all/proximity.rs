//! `proximity::gabriel` against the definition checked by brute force (exactly): an edge is
//! Gabriel when no other distinct point is in its closed diametral disk, i.e. every other
//! point sees it under a strictly acute angle.

use std::cmp::Ordering;
use tessera::predicates::dot_sign;
use tessera::testing::gen2;

type P = [f64; 2];

fn brute(points: &[P]) -> Vec<[u32; 2]> {
    let dropped: std::collections::HashSet<u32> = tessera::input::duplicates(points)
        .iter()
        .map(|d| d[0])
        .collect();
    let ids: Vec<u32> = (0..points.len() as u32)
        .filter(|i| !dropped.contains(i))
        .collect();
    let p = |i: u32| points[i as usize];
    let mut out = Vec::new();
    for (x, &i) in ids.iter().enumerate() {
        for &j in &ids[x + 1..] {
            let empty = ids
                .iter()
                .filter(|&&k| k != i && k != j)
                .all(|&k| dot_sign(p(k), p(i), p(k), p(j)) == Ordering::Greater);
            if empty {
                out.push([i, j]);
            }
        }
    }
    out
}

#[test]
fn gabriel_matches_the_definition() {
    type Gen = fn(usize, u64) -> Vec<P>;
    let gens: [Gen; 8] = [
        gen2::uniform,
        gen2::gaussian,
        gen2::grid,
        gen2::circle,
        gen2::cocircular,
        gen2::duplicates,
        gen2::collinear,
        gen2::mixed,
    ];
    let seeds = if cfg!(debug_assertions) { 2 } else { 12 };
    for gen in gens {
        for n in [2, 3, 5, 12, 40, 120] {
            for seed in 0..seeds {
                let pts = gen(n, seed);
                assert_eq!(
                    tessera::proximity::gabriel(&pts).expect("valid"),
                    brute(&pts),
                    "{pts:?}"
                );
            }
        }
    }
    let tiny = gen2::scaled(&gen2::grid(60, 1), 1e-300, 0.0);
    assert_eq!(
        tessera::proximity::gabriel(&tiny).expect("valid"),
        brute(&tiny)
    );
    assert!(tessera::proximity::gabriel(&[]).is_err());
}
