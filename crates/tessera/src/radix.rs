//! The house's one radix sort: stable LSD over a range of bits of a `u64` key, 11 bits a pass
//! (the 2048 counters stay in L1), every pass's histogram from one read of the input, passes
//! whose digit every key shares skipped. Used by the Delaunay build (Hilbert keys) and the
//! EMST (rounded edge lengths, then index pairs).

/// Somewhere to put items between passes: a slice of them, or any other storage the caller
/// has spare (the EMST reuses the triangulation's `u32` arrays, four words an edge).
pub(crate) trait Scratch<T> {
    /// Room for this many items.
    fn room(&self) -> usize;
    /// Item `i`.
    fn get(&self, i: usize) -> T;
    /// Stores `v` as item `i`.
    fn put(&mut self, i: usize, v: T);
}

impl<T: Copy> Scratch<T> for [T] {
    #[inline]
    fn room(&self) -> usize {
        self.len()
    }

    #[inline]
    fn get(&self, i: usize) -> T {
        self[i]
    }

    #[inline]
    fn put(&mut self, i: usize, v: T) {
        self[i] = v;
    }
}

const DIGIT: u32 = 11;
const RADIX: usize = 1 << DIGIT;
/// Below this many items [`sort_by_bits`] sorts by comparison.
const SMALL: usize = 256;

/// Sorts `items` stably by the bits `lo..hi` of `key` (bits at and above `hi` are ignored;
/// items whose keys agree on `lo..hi` keep their order). `scratch` must have room for
/// `items.len()` items.
///
/// # Panics
/// If `scratch` is too small (a caller's invariant, never input).
pub(crate) fn sort_by_bits<T: Copy, S: Scratch<T> + ?Sized>(
    items: &mut [T],
    scratch: &mut S,
    key: impl Fn(&T) -> u64,
    lo: u32,
    hi: u32,
) {
    assert!(scratch.room() >= items.len(), "radix scratch too small");
    if hi <= lo {
        return;
    }
    if items.len() < SMALL {
        // Each pass clears and sums 2048 counters: on a few hundred items a comparison sort
        // is faster (measured: 15 points spent half their Delaunay build here).
        let width = hi - lo;
        let mask = if width >= 64 {
            u64::MAX
        } else {
            (1u64 << width) - 1
        };
        items.sort_by_key(|e| (key(e) >> lo) & mask); // stable
        return;
    }
    // One body per pass count, so that the passes unroll (measured: a loop over a variable
    // pass count doubled the cost of the Delaunay build's key sort).
    match (hi - lo).div_ceil(DIGIT) {
        1 => passes::<T, S, 1>(items, scratch, &key, lo, hi),
        2 => passes::<T, S, 2>(items, scratch, &key, lo, hi),
        3 => passes::<T, S, 3>(items, scratch, &key, lo, hi),
        4 => passes::<T, S, 4>(items, scratch, &key, lo, hi),
        5 => passes::<T, S, 5>(items, scratch, &key, lo, hi),
        _ => passes::<T, S, 6>(items, scratch, &key, lo, hi),
    }
}

/// [`sort_by_bits`] in `P` passes of at most [`DIGIT`] bits each, covering `lo..hi`.
#[inline(always)]
fn passes<T: Copy, S: Scratch<T> + ?Sized, const P: usize>(
    items: &mut [T],
    scratch: &mut S,
    key: &impl Fn(&T) -> u64,
    lo: u32,
    hi: u32,
) {
    let mut shift = [0u32; P];
    let mut mask = [0u64; P];
    for p in 0..P {
        shift[p] = lo + p as u32 * DIGIT;
        let width = hi.saturating_sub(shift[p]).min(DIGIT);
        mask[p] = (1u64 << width) - 1;
    }
    let mut count = vec![[0u32; RADIX]; P];
    for e in items.iter() {
        let k = key(e);
        for p in 0..P {
            count[p][((k >> shift[p]) & mask[p]) as usize] += 1;
        }
    }
    let mut in_scratch = false;
    for (p, count) in count.iter_mut().enumerate() {
        if count.iter().any(|&c| c as usize == items.len()) {
            // Every key has the same digit: the pass would be the identity.
            continue;
        }
        let mut start = 0;
        for c in count.iter_mut() {
            let here = *c;
            *c = start;
            start += here;
        }
        let digit = |k: u64| ((k >> shift[p]) & mask[p]) as usize;
        if in_scratch {
            for i in 0..items.len() {
                let e = scratch.get(i);
                let d = digit(key(&e));
                items[count[d] as usize] = e;
                count[d] += 1;
            }
        } else {
            for e in items.iter() {
                let d = digit(key(e));
                scratch.put(count[d] as usize, *e);
                count[d] += 1;
            }
        }
        in_scratch = !in_scratch;
    }
    if in_scratch {
        for (i, e) in items.iter_mut().enumerate() {
            *e = scratch.get(i);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lcg(state: &mut u64) -> u64 {
        *state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        *state
    }

    #[test]
    fn sorts_stably_on_the_chosen_bits() {
        let mut s = 7u64;
        // Below and above the comparison sort's threshold.
        for len in [3000, SMALL - 1, 40] {
            for (lo, hi) in [(0, 64), (32, 64), (5, 17), (60, 64), (0, 11), (10, 10)] {
                let mut keys: Vec<u64> = (0..len as u64)
                    .map(|i| (lcg(&mut s) & 0xFFFF_FFFF_0000_0000) | i)
                    .collect();
                let field = |k: &u64| {
                    if hi == lo {
                        0
                    } else {
                        (k >> lo) & (u64::MAX >> (64 - (hi - lo)))
                    }
                };
                let mut expected = keys.clone();
                expected.sort_by_key(field); // stable
                let mut buf = vec![0u64; keys.len()];
                sort_by_bits(&mut keys, &mut buf[..], |k| *k, lo, hi);
                assert_eq!(keys, expected, "{len} keys, bits {lo}..{hi}");
            }
        }
    }

    #[test]
    fn equal_keys_and_tiny_inputs() {
        let mut v = vec![[5u32, 1], [5, 0], [5, 2]];
        let mut buf = [[0u32; 2]; 3];
        sort_by_bits(&mut v, &mut buf[..], |e| u64::from(e[0]), 0, 64);
        assert_eq!(v, [[5, 1], [5, 0], [5, 2]]);
        let mut e: Vec<u64> = Vec::new();
        sort_by_bits(&mut e, &mut [][..], |k| *k, 0, 64);
        assert!(e.is_empty());
    }
}
