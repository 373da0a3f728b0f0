//! Shared by every target: the decoded input printed as paste-ready Rust when a check fails.
//!
//! libFuzzer only keeps the raw bytes of a crashing input; the panic hook installed here also
//! prints the points they decode to (through `tessera_testing::fuzz`, the same decoder the
//! checks use), as `FuzzPoint`s whose `Debug` is a Rust array literal, ready to paste into a
//! regression test.

// Each target uses the half of this module that matches its dimension.
#![allow(dead_code)]

use std::cell::RefCell;
use std::fmt;
use std::sync::Once;

use tessera_testing::fuzz::{
    bytes_literal, coordinate_literal, points2, points3, rings, rings_literal,
};

/// A point whose `Debug` is a paste-ready literal: `[0.1, -0.0]`, `[f64::NAN, 1e300]`.
#[derive(Clone, Copy, PartialEq)]
pub struct FuzzPoint<const D: usize>(pub [f64; D]);

impl<const D: usize> fmt::Debug for FuzzPoint<D> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("[")?;
        for (k, &c) in self.0.iter().enumerate() {
            if k > 0 {
                f.write_str(", ")?;
            }
            f.write_str(&coordinate_literal(c))?;
        }
        f.write_str("]")
    }
}

/// How the target's bytes become points, for the crash report.
#[derive(Clone, Copy)]
pub enum Dim {
    Two,
    Three,
    /// Polygon rings (`tessera_testing::fuzz::rings`).
    Rings,
}

thread_local! {
    static CURRENT: RefCell<Vec<u8>> = const { RefCell::new(Vec::new()) };
}

static HOOK: Once = Once::new();

/// Runs `check` on `data`; if it panics, prints the input as bytes and as points first.
pub fn run(data: &[u8], dim: Dim, check: fn(&[u8])) {
    HOOK.call_once(|| {
        // libfuzzer-sys's hook (print, then abort) runs after ours.
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            CURRENT.with(|c| {
                if let Ok(bytes) = c.try_borrow() {
                    report(&bytes, dim);
                }
            });
            previous(info);
        }));
    });
    CURRENT.with(|c| {
        let mut c = c.borrow_mut();
        c.clear();
        c.extend_from_slice(data);
    });
    check(data);
}

fn report(bytes: &[u8], dim: Dim) {
    eprintln!("==== tessera fuzz input ====");
    eprintln!("bytes: {}", bytes_literal(bytes));
    // The decoders cap the point count per check; 4096 covers every cap.
    match dim {
        Dim::Two => {
            let pts: Vec<FuzzPoint<2>> = points2(bytes, 4096).into_iter().map(FuzzPoint).collect();
            eprintln!("points: {pts:?}");
        }
        Dim::Three => {
            let pts: Vec<FuzzPoint<3>> = points3(bytes, 4096).into_iter().map(FuzzPoint).collect();
            eprintln!("points: {pts:?}");
        }
        Dim::Rings => eprintln!("rings: {}", rings_literal(&rings(bytes, 4096))),
    }
}
