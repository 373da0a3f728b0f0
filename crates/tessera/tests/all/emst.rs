//! `tessera::emst` against Prim's algorithm on the complete graph (exact comparisons): the
//! same multiset of edge lengths (every minimum spanning tree has it), a spanning tree, and
//! every edge a Delaunay edge (the lecture's theorem) or a duplicate's zero-length link.
//! And against Kruskal on the complete graph under the documented total order (exact length,
//! then index pair): the very same edge list, order included, on thousands of small and some
//! larger degenerate inputs (grids of equal lengths, duplicates, collinear, cocircular,
//! extreme scales, large offsets, rounded-equal lengths that differ exactly).

use proptest::prelude::*;
use std::cmp::Ordering;
use std::collections::HashSet;
use tessera::predicates::cmp_dist2;
use tessera_testing::gen2;

type P = [f64; 2];

/// Prim on the complete graph, O(n²), exact.
fn prim(points: &[P]) -> Vec<[u32; 2]> {
    let n = points.len();
    let mut in_tree = vec![false; n];
    let mut best: Vec<Option<usize>> = vec![None; n];
    let mut out = Vec::new();
    let mut cur = 0;
    in_tree[0] = true;
    for _ in 1..n {
        for j in 0..n {
            if in_tree[j] {
                continue;
            }
            let better = match best[j] {
                None => true,
                Some(b) => {
                    cmp_dist2(points[cur], points[j], points[b], points[j]) == Ordering::Less
                }
            };
            if better {
                best[j] = Some(cur);
            }
        }
        let next = (0..n)
            .filter(|&j| !in_tree[j])
            .min_by(|&i, &j| {
                let (bi, bj) = (best[i].expect("set"), best[j].expect("set"));
                cmp_dist2(points[bi], points[i], points[bj], points[j])
            })
            .expect("a vertex left");
        in_tree[next] = true;
        out.push([best[next].expect("set") as u32, next as u32]);
        cur = next;
    }
    out
}

fn sorted_lengths(points: &[P], edges: &[[u32; 2]]) -> Vec<[u32; 2]> {
    let mut v = edges.to_vec();
    v.sort_by(|x, y| {
        cmp_dist2(
            points[x[0] as usize],
            points[x[1] as usize],
            points[y[0] as usize],
            points[y[1] as usize],
        )
    });
    v
}

fn check(points: &[P]) {
    let tree = tessera::emst(points).expect("valid input");
    assert_eq!(tree.len(), points.len() - 1, "n − 1 edges");
    // Spanning: union–find over the edges joins everything.
    let mut parent: Vec<usize> = (0..points.len()).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            x = p[x];
        }
        x
    }
    for e in &tree {
        assert!(e[0] < e[1], "{e:?}");
        let (a, b) = (
            find(&mut parent, e[0] as usize),
            find(&mut parent, e[1] as usize),
        );
        assert_ne!(a, b, "a cycle through {e:?}");
        parent[a] = b;
    }
    // Increasing lengths, and the same lengths as Prim's tree, pairwise exactly.
    let p = |i: u32| points[i as usize];
    for w in tree.windows(2) {
        assert_ne!(
            cmp_dist2(p(w[0][0]), p(w[0][1]), p(w[1][0]), p(w[1][1])),
            Ordering::Greater
        );
    }
    let theirs = sorted_lengths(points, &prim(points));
    let ours = sorted_lengths(points, &tree);
    for (a, b) in ours.iter().zip(&theirs) {
        assert_eq!(
            cmp_dist2(p(a[0]), p(a[1]), p(b[0]), p(b[1])),
            Ordering::Equal,
            "{a:?} vs {b:?}"
        );
    }
    // Every edge is Delaunay or joins a duplicate to its kept copy.
    let tri = tessera::delaunay::triangulate(points).expect("valid input");
    let mut del: HashSet<[u32; 2]> = HashSet::new();
    for t in tri.triangles() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            del.insert([a.min(b), a.max(b)]);
        }
    }
    for w in tri.hull().windows(2) {
        del.insert([w[0].min(w[1]), w[0].max(w[1])]);
    }
    let dups: HashSet<[u32; 2]> = tri
        .duplicates()
        .iter()
        .map(|&[d, k]| [d.min(k), d.max(k)])
        .collect();
    for e in &tree {
        assert!(
            del.contains(e) || dups.contains(e),
            "{e:?} is not a Delaunay edge"
        );
    }
}

#[test]
fn emst_matches_prim() {
    type Gen = fn(usize, u64) -> Vec<P>;
    let gens: [Gen; 10] = [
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
    ];
    let seeds = if cfg!(debug_assertions) { 3 } else { 25 };
    for gen in gens {
        for n in [2, 3, 5, 17, 60, 250] {
            for seed in 0..seeds {
                check(&gen(n, seed));
            }
        }
    }
    check(&gen2::scaled(&gen2::uniform(100, 1), 1e-300, 0.0));
    check(&gen2::scaled(&gen2::grid(100, 1), 1e300, 0.0));
    check(&gen2::scaled(&gen2::uniform(100, 2), 1.0, 1e15));
}

#[test]
fn emst_edge_cases() {
    assert!(tessera::emst(&[]).is_err());
    assert_eq!(
        tessera::emst(&[[1.0, 2.0]]).expect("one point"),
        Vec::<[u32; 2]>::new()
    );
    assert_eq!(
        tessera::emst(&[[1.0, 2.0], [1.0, 2.0]]).expect("a duplicate"),
        vec![[0, 1]]
    );
    assert!(tessera::emst(&[[0.0, f64::NAN]]).is_err());
}

/// Kruskal on all pairs `i < j` sorted by exact length, then `(i, j)`: the tree that order
/// defines, in the order it takes its edges. Duplicates need no special case: their
/// zero-length pairs come first, and each one's pair with the smallest copy comes before its
/// other pairs, so it is joined to its kept copy, as documented.
fn brute_kruskal(points: &[P]) -> Vec<[u32; 2]> {
    let n = points.len();
    let mut pairs: Vec<[u32; 2]> = (0..n as u32)
        .flat_map(|i| (i + 1..n as u32).map(move |j| [i, j]))
        .collect();
    let p = |i: u32| points[i as usize];
    pairs.sort_by(|x, y| cmp_dist2(p(x[0]), p(x[1]), p(y[0]), p(y[1])).then(x.cmp(y)));
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    let mut out = Vec::new();
    for e in pairs {
        let (a, b) = (
            find(&mut parent, e[0] as usize),
            find(&mut parent, e[1] as usize),
        );
        if a != b {
            parent[a] = b;
            out.push(e);
        }
    }
    out
}

fn same_as_brute_force(points: &[P]) {
    let ours = tessera::emst(points).expect("valid input");
    let theirs = brute_kruskal(points);
    assert_eq!(ours, theirs, "{} points: {points:?}", points.len());
}

#[test]
fn emst_is_the_brute_force_kruskal_tree() {
    type Gen = fn(usize, u64) -> Vec<P>;
    let gens: [Gen; 14] = [
        gen2::axes,
        gen2::centred_grid,
        gen2::uniform,
        gen2::gaussian,
        gen2::disk,
        gen2::grid,
        gen2::circle,
        gen2::cocircular,
        gen2::duplicates,
        gen2::collinear,
        gen2::all_equal,
        gen2::on_hull_edges,
        gen2::mixed,
        // A grid with a random tenth of its points repeated.
        |n, seed| {
            let mut v = gen2::grid(n, seed);
            let extra: Vec<P> = v.iter().step_by(10).copied().collect();
            v.extend(extra);
            v
        },
    ];
    // Scales whose squared lengths stay normal, underflow, overflow; offsets that quantise
    // the coordinates (many equal lengths) or leave few bits for the differences.
    let transforms: [(f64, f64); 7] = [
        (1.0, 0.0),
        (1e-150, 0.0),
        (1e150, 0.0),
        (1e-160, 0.0),
        (1e160, 0.0),
        (1.0, 1e9),
        (1e-7, 1e9),
    ];
    let seeds = if cfg!(debug_assertions) { 2 } else { 12 };
    let mut cases = 0;
    for gen in gens {
        for n in [1, 2, 3, 4, 6, 9, 16, 30, 50] {
            for seed in 0..seeds {
                let base = gen(n, seed);
                for &(scale, offset) in &transforms {
                    let pts = gen2::scaled(&base, scale, offset);
                    // `mixed` may be scaled by 1e300 already: past the finite range, an error.
                    if pts.iter().flatten().all(|c| c.is_finite()) {
                        same_as_brute_force(&pts);
                        cases += 1;
                    } else {
                        assert!(tessera::emst(&pts).is_err());
                    }
                }
            }
        }
    }
    // Thousands of sets in release (a debug build runs a sixth of them).
    let floor = if cfg!(debug_assertions) { 1000 } else { 5000 };
    assert!(cases > floor, "{cases} cases");
}

#[test]
fn emst_is_the_brute_force_kruskal_tree_on_larger_sets() {
    // Past the short-input thresholds: the radix sort, the long runs of equal lengths sorted
    // by pair with the radix sort, the union–find on the triangulation's memory.
    let n = if cfg!(debug_assertions) { 300 } else { 900 };
    same_as_brute_force(&gen2::grid(n, 1));
    same_as_brute_force(&gen2::scaled(&gen2::grid(n, 2), 1e160, 0.0));
    same_as_brute_force(&gen2::scaled(&gen2::grid(n, 3), 0.125, 1e9));
    same_as_brute_force(&gen2::uniform(n, 4));
    same_as_brute_force(&gen2::scaled(&gen2::uniform(n, 5), 1e-6, 1e9));
    same_as_brute_force(&gen2::duplicates(n, 6));
    same_as_brute_force(&gen2::collinear(n, 7));
    same_as_brute_force(&gen2::cocircular(n, 8));
    same_as_brute_force(&gen2::lattice_circle(25));
}

#[test]
fn emst_orders_rounded_ties_exactly() {
    // |CA|² = 1 and |CB|² = 1 + 2⁻⁶⁰ round to the same key; the pair order alone would take
    // the longer CB (pair (0, 1)) before CA (pair (0, 2)).
    let e = (2.0f64).powi(-30);
    let tri = [[1.0, 0.0], [0.0, e], [0.0, 0.0]];
    assert_eq!(tessera::emst(&tri).expect("valid"), vec![[1, 2], [0, 2]]);
    assert_eq!(tessera::emst(&tri).expect("valid"), brute_kruskal(&tri));
    // Two far-apart unit-ish edges in separate triangles: (0, 1) has length² 1 + 2⁻⁶⁰,
    // (2, 3) exactly 1, so (2, 3) comes first although both keys are 1.
    let pts = [
        [0.0, 5.0],
        [1.0, 5.0 + e],
        [100.0, 0.0],
        [101.0, 0.0],
        [50.0, 40.0],
    ];
    let tree = tessera::emst(&pts).expect("valid");
    assert_eq!(tree[..2], [[2, 3], [0, 1]]);
    assert_eq!(tree, brute_kruskal(&pts));
    // Many such near ties at once, in random index order.
    let mut r = tessera_testing::rng::Rng::new(9);
    for _ in 0..if cfg!(debug_assertions) { 20 } else { 200 } {
        let pts: Vec<P> = (0..40)
            .map(|_| {
                let (x, y) = (r.below(6) as f64, r.below(6) as f64);
                let nudge = if r.below(2) == 0 {
                    0.0
                } else {
                    e * r.below(4) as f64
                };
                [x * 3.0 + nudge, y * 3.0 + r.below(2) as f64]
            })
            .collect();
        same_as_brute_force(&pts);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1500, ..ProptestConfig::default() })]

    /// Tiny integer coordinates: duplicates, collinear runs, cocircular sets and equal
    /// lengths everywhere.
    #[test]
    fn prop_emst_small_integer_sets(raw in prop::collection::vec((-3i32..=3, -3i32..=3), 1..40)) {
        let pts: Vec<P> = raw.iter().map(|&(x, y)| [x as f64, y as f64]).collect();
        prop_assert_eq!(tessera::emst(&pts).expect("valid"), brute_kruskal(&pts));
    }

    /// Arbitrary floats from a pool of awkward values (signed zeros, subnormals, huge).
    #[test]
    fn prop_emst_awkward_floats(raw in prop::collection::vec((0usize..12, 0usize..12), 1..24)) {
        const POOL: [f64; 12] = [0.0, -0.0, 1.0, -1.0, 0.5, 3.0, 5e-324, -5e-324, 1e-300, 1e300, -1e300, 0.1];
        let pts: Vec<P> = raw.iter().map(|&(i, j)| [POOL[i], POOL[j]]).collect();
        prop_assert_eq!(tessera::emst(&pts).expect("valid"), brute_kruskal(&pts));
    }
}

/// The parallel build gives the same tree, edge for edge and in the same order, on sets large
/// enough to be split (and on small and degenerate ones, which are not).
#[test]
fn emst_parallel_is_emst() {
    for (name, g) in [
        ("uniform", gen2::uniform as fn(usize, u64) -> Vec<P>),
        ("grid", gen2::grid),
        ("duplicates", gen2::duplicates),
        ("cocircular", gen2::cocircular),
        ("collinear", gen2::collinear),
        ("mixed", gen2::mixed),
        ("axes", gen2::axes),
        ("centred_grid", gen2::centred_grid),
    ] {
        // The parallel build splits from 2¹⁶ points on.
        for &n in &[1usize, 2, 7, 300, 70_000] {
            let points = g(n, 3);
            let one = tessera::emst(&points).expect("finite points");
            let all = tessera::emst_parallel(&points).expect("finite points");
            assert_eq!(one, all, "{name} n={n}");
        }
    }
}
