//! `tessera::emst` against Prim's algorithm on the complete graph (exact comparisons): the
//! same multiset of edge lengths (every minimum spanning tree has it), a spanning tree, and
//! every edge a Delaunay edge (the lecture's theorem) or a duplicate's zero-length link.

use std::cmp::Ordering;
use std::collections::HashSet;
use tessera::predicates::cmp_dist2;
use tessera::testing::gen2;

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
