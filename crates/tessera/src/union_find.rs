//! The house's one union–find (disjoint sets over `u32` ids): EMST's Kruskal, the Voronoi
//! grouping of cocircular triangles, the medial axis's inside regions.

/// Disjoint sets of the ids `0..n`: `find` with path halving, `union` putting the root of
/// lower priority under the other, the priorities a fixed pseudo-random permutation of the
/// ids. For random priorities that is as fast as linking by rank (Goel, Khanna, Larkin,
/// Tarjan, "Disjoint set union with randomized linking", SODA 2014), without a rank or size
/// array to miss in the cache (measured: about 2% of the 10⁶-point EMST).
///
/// Which element becomes a set's root is deterministic but arbitrary: callers that need a
/// canonical representative (the smallest id, say) pick it themselves.
pub(crate) struct UnionFind {
    parent: Vec<u32>,
}

/// The linking priority of a root: multiplication by an odd constant permutes the u32 ids.
#[inline]
fn priority(x: u32) -> u32 {
    x.wrapping_mul(0x9E37_79B9)
}

impl UnionFind {
    /// `n` singletons.
    pub(crate) fn new(n: usize) -> Self {
        UnionFind::in_storage(Vec::new(), n)
    }

    /// `n` singletons, the parents stored in `spare` (grown if needed): reuses a buffer the
    /// caller no longer needs.
    pub(crate) fn in_storage(mut spare: Vec<u32>, n: usize) -> Self {
        spare.clear();
        spare.extend(0..n as u32);
        UnionFind { parent: spare }
    }

    /// The root of `x`'s set.
    #[inline]
    pub(crate) fn find(&mut self, mut x: u32) -> u32 {
        loop {
            let p = self.parent[x as usize];
            if p == x {
                return x;
            }
            let g = self.parent[p as usize];
            self.parent[x as usize] = g;
            x = g;
        }
    }

    /// Joins the sets of `a` and `b`; false when they were one already.
    #[inline]
    pub(crate) fn union(&mut self, a: u32, b: u32) -> bool {
        let (a, b) = (self.find(a), self.find(b));
        if a == b {
            return false;
        }
        let (low, high) = if priority(a) < priority(b) {
            (a, b)
        } else {
            (b, a)
        };
        self.parent[low as usize] = high;
        true
    }

    /// For every id, the smallest id of its set: the canonical representative, independent
    /// of the linking order. O(n).
    pub(crate) fn smallest_members(&mut self) -> Vec<u32> {
        let n = self.parent.len();
        let mut first = vec![u32::MAX; n];
        let mut out = Vec::with_capacity(n);
        for x in 0..n as u32 {
            let r = self.find(x) as usize;
            if first[r] == u32::MAX {
                // Ids are visited in increasing order: the first one met is the smallest.
                first[r] = x;
            }
            out.push(first[r]);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sets_join_and_stay_joined() {
        let mut u = UnionFind::new(10);
        assert!(u.union(1, 2));
        assert!(u.union(3, 4));
        assert!(!u.union(2, 1));
        assert!(u.union(2, 4));
        assert_eq!(u.find(1), u.find(3));
        assert_ne!(u.find(0), u.find(1));
        let roots: std::collections::BTreeSet<u32> = (0..10).map(|i| u.find(i)).collect();
        assert_eq!(roots.len(), 7);
        assert_eq!(u.smallest_members(), [0, 1, 1, 1, 1, 5, 6, 7, 8, 9]);
        let mut again = UnionFind::in_storage(vec![7; 3], 5);
        assert_eq!(
            (0..5).map(|i| again.find(i)).collect::<Vec<_>>(),
            [0, 1, 2, 3, 4]
        );
    }
}
