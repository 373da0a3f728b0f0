//! Peak heap of one call: a counting global allocator.
//!
//! A binary opts in by installing [`Counting`] as its global allocator and measures with
//! [`peak_during`]. Counting is off until a measurement starts, so timed
//! calls in the same binary pay one relaxed load per allocation and nothing else. While on,
//! the counter is the *net* heap growth since the start (frees of older blocks make it go
//! down, possibly below zero), and the peak is its maximum: exactly the heap the call needed
//! on top of what was already allocated, over every thread (rayon's workers included).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicBool, AtomicIsize, Ordering::Relaxed};

static ON: AtomicBool = AtomicBool::new(false);
static NET: AtomicIsize = AtomicIsize::new(0);
static PEAK: AtomicIsize = AtomicIsize::new(0);

/// The system allocator, counting net growth and its peak while a measurement runs.
///
/// ```
/// use tessera_bench::alloc::{peak_during, Counting};
///
/// #[global_allocator]
/// static ALLOC: Counting = Counting;
///
/// fn main() {
///     let before = vec![1u8; 1 << 20];
///     let (len, peak) = peak_during(|| {
///         let mut v: Vec<u64> = Vec::with_capacity(1 << 17); // 1 MiB
///         v.push(1);
///         drop(before); // freeing older memory lowers the net growth
///         v.len()
///     });
///     assert_eq!(len, 1);
///     // The peak was reached before the old megabyte was freed.
///     assert!(peak >= 1 << 20 && peak < (1 << 20) + 4096, "{peak}");
/// }
/// ```
pub struct Counting;

fn grow(bytes: usize) {
    if ON.load(Relaxed) {
        let now = NET.fetch_add(bytes as isize, Relaxed) + bytes as isize;
        PEAK.fetch_max(now, Relaxed);
    }
}

fn shrink(bytes: usize) {
    if ON.load(Relaxed) {
        NET.fetch_sub(bytes as isize, Relaxed);
    }
}

// SAFETY: every method forwards to `System` with the caller's arguments unchanged; the
// counters are side effects that never touch the memory.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller upholds `GlobalAlloc::alloc`'s contract, which we forward.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            grow(layout.size());
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: as for `alloc`.
        let p = unsafe { System.alloc_zeroed(layout) };
        if !p.is_null() {
            grow(layout.size());
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` was allocated by `System` (every block of this allocator is).
        unsafe { System.dealloc(ptr, layout) };
        shrink(layout.size());
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: as for `dealloc`; the caller upholds `realloc`'s contract.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            // Counted as a change of size: large blocks move by remapping pages (no copy, no
            // moment with both blocks resident), and small moves are negligible.
            if new_size >= layout.size() {
                grow(new_size - layout.size());
            } else {
                shrink(layout.size() - new_size);
            }
        }
        p
    }
}

/// Runs `f` and returns its result with the peak net heap growth (bytes) during the call,
/// when [`Counting`] is the global allocator; the peak is 0 otherwise. Not reentrant: one
/// measurement at a time per process.
///
/// ```
/// // Without the counting allocator installed (as in this doc test) nothing is counted.
/// let (v, peak) = tessera_bench::alloc::peak_during(|| vec![0u8; 1 << 20].len());
/// assert_eq!(v, 1 << 20);
/// assert_eq!(peak, 0);
/// ```
pub fn peak_during<T>(f: impl FnOnce() -> T) -> (T, usize) {
    NET.store(0, Relaxed);
    PEAK.store(0, Relaxed);
    ON.store(true, Relaxed);
    let out = f();
    ON.store(false, Relaxed);
    (out, PEAK.load(Relaxed).max(0) as usize)
}
