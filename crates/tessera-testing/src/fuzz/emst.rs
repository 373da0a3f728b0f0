//! The Euclidean minimum spanning tree: a tree on every point, in the documented order,
//! equal to Prim's.

use super::{expect_input_error, points2, points_literal};
use crate::oracle_graph;
use std::cmp::Ordering;
use tessera::predicates::cmp_dist2;

/// [`tessera::emst`] on up to 200 decoded points: n − 1 edges `[i, j]` with `i < j < n` that
/// connect every point (duplicates included) without a cycle, in order of exact length with
/// ties by index pair; for up to 40 points the same lengths as Prim's tree
/// ([`oracle_graph::emst`]), and the very tree the documented tie rule selects;
/// [`tessera::emst_parallel`] returns the same list. Bad input is the right error from both.
///
/// # Panics
/// On the first violation, with the points as a paste-ready literal.
///
/// ```
/// tessera_testing::fuzz::check_emst(b"\x00\x00 points with equal distances");
/// ```
pub fn check_emst(data: &[u8]) {
    let pts = points2(data, 200);
    let lit = || points_literal(&pts);
    let r = tessera::emst(&pts);
    let rp = tessera::emst_parallel(&pts);
    if expect_input_error("emst", &pts, &r) {
        expect_input_error("emst_parallel", &pts, &rp);
        return;
    }
    let tree = r.unwrap_or_else(|e| panic!("emst: {e:?} on {}", lit()));
    let par = rp.unwrap_or_else(|e| panic!("emst_parallel: {e:?} on {}", lit()));
    assert_eq!(par, tree, "emst_parallel differs from emst on {}", lit());
    let n = pts.len();
    assert_eq!(tree.len(), n - 1, "emst: not n - 1 edges on {}", lit());
    // A tree: n − 1 edges that reach every point from point 0.
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
    for e in &tree {
        assert!(
            e[0] < e[1] && (e[1] as usize) < n,
            "emst: edge {e:?} on {}",
            lit()
        );
        adj[e[0] as usize].push(e[1] as usize);
        adj[e[1] as usize].push(e[0] as usize);
    }
    let mut seen = vec![false; n];
    let mut stack = vec![0];
    seen[0] = true;
    while let Some(v) = stack.pop() {
        for &w in &adj[v] {
            if !seen[w] {
                seen[w] = true;
                stack.push(w);
            }
        }
    }
    assert!(
        seen.iter().all(|&s| s),
        "emst: point {} not connected on {}",
        seen.iter().position(|&s| !s).unwrap_or(0),
        lit()
    );
    let p = |i: u32| pts[i as usize];
    for w in tree.windows(2) {
        let (a, b) = (w[0], w[1]);
        match cmp_dist2(p(a[0]), p(a[1]), p(b[0]), p(b[1])) {
            Ordering::Less => {}
            Ordering::Equal => assert!(a < b, "emst: tie {a:?} before {b:?} on {}", lit()),
            Ordering::Greater => panic!("emst: {a:?} longer than the next {b:?} on {}", lit()),
        }
    }
    if n <= 40 {
        let prim = oracle_graph::emst(&pts);
        assert_eq!(
            oracle_graph::edge_lengths(&pts, &tree),
            oracle_graph::edge_lengths(&pts, &prim),
            "emst: not the minimum weight (Prim: {prim:?}, emst: {tree:?}) on {}",
            lit()
        );
        assert_eq!(
            tree,
            prim,
            "emst: not the tree of the tie rule (length, then pair) on {}",
            lit()
        );
    }
}
