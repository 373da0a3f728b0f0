//! SplitMix64: the one small seeded generator behind every random choice of the library
//! (insertion orders, fracture sites) and its test generators. Its stream is fixed by this
//! code, not by a crate's version, so seeded outputs stay the same across releases.
//! Public but hidden: the dev-only `tessera-testing` crate seeds its generator with it.

/// Advances `state` and returns the next 64 random bits.
#[inline]
pub fn next(state: &mut u64) -> u64 {
    *state = state.wrapping_add(GAMMA);
    finish(*state)
}

/// The step of the stream (the golden ratio in 64 bits).
const GAMMA: u64 = 0x9e37_79b9_7f4a_7c15;

/// The output function of the stream: a bijective 64-bit mix in which every input bit
/// reaches every output bit.
#[inline]
fn finish(mut x: u64) -> u64 {
    x = (x ^ (x >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    x ^ (x >> 31)
}

/// A hash of `z`: the value the stream seeded with `z` gives first (`next(&mut z)`), for
/// pseudo-random choices keyed by an index (the insertion rounds of the Delaunay build).
#[inline]
pub(crate) fn mix(z: u64) -> u64 {
    finish(z.wrapping_add(GAMMA))
}
