//! The house's one hasher for internal hash maps and sets: rustc's Fx (`rustc-hash`), a
//! multiply–rotate hash much cheaper than the default SipHash on the small integer and
//! coordinate-bit keys the algorithms use (edge pairs, labels, [`crate::order::key2`]).
//!
//! Rules for its users: keys of coordinates go through [`crate::order`] (so `-0.0` and `0.0`
//! are one key); a map's iteration order never reaches a result (look up only, or sort
//! first), so the hasher changes no output; the keys are not adversarial — crafted collisions
//! cost time, never correctness.

pub(crate) use rustc_hash::{FxHashMap as FastMap, FxHashSet as FastSet};
