//! Fuzz target `cdt`: the assertions live in `tessera_testing::fuzz::check_cdt`, shared with
//! the `fuzz_replay` test that runs this target's corpus in CI.
#![no_main]

mod shared;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    shared::run(data, shared::Dim::Two, tessera_testing::fuzz::check_cdt);
});
