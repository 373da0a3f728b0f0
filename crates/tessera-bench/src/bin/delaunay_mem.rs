//! Peak heap of `tessera::delaunay::triangulate`, beyond the input and beyond input + output,
//! through a counting global allocator; also a plain repeated-run driver for profilers, and a
//! side-by-side timing on a clustered set (which the `delaunay` table does not have).
//!
//! ```sh
//! cargo run --release --manifest-path crates/tessera-bench/Cargo.toml --bin delaunay_mem -- \
//!     [uniform|gaussian|grid|circle|clustered] [N] [RUNS] [--peers]
//! ```
//!
//! The counter adds two relaxed atomic updates per allocation; the triangulation allocates a
//! few dozen times, so timings are not affected measurably.

use spade::Triangulation as _;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};
use std::time::Instant;
use tessera_testing::{gen2, rng::Rng};

/// The system allocator, counting live and peak bytes.
struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call is forwarded unchanged to `System`; the counters only observe sizes.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: same contract as the caller's.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            grow(layout.size());
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) };
        LIVE.fetch_sub(layout.size(), Relaxed);
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: same contract as the caller's.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            LIVE.fetch_sub(layout.size(), Relaxed);
            grow(new_size);
        }
        p
    }
}

fn grow(size: usize) {
    let now = LIVE.fetch_add(size, Relaxed) + size;
    PEAK.fetch_max(now, Relaxed);
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Gaussian blobs of very different sizes around random centres: dense clusters next to
/// empty space, the case that defeats uniform-grid bucketing.
fn clustered(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    let centres: Vec<([f64; 2], f64)> = (0..64)
        .map(|_| ([r.f64(), r.f64()], 10f64.powf(r.range(-4.0, -1.5))))
        .collect();
    (0..n)
        .map(|_| {
            let (c, s) = centres[r.below(centres.len() as u64) as usize];
            [c[0] + s * r.gaussian(), c[1] + s * r.gaussian()]
        })
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let peers = args.iter().any(|a| a == "--peers");
    let mut pos = args.iter().filter(|a| !a.starts_with("--"));
    let dist = pos.next().map_or("uniform", String::as_str);
    let n = pos
        .next()
        .and_then(|s| s.parse::<f64>().ok())
        .map_or(1_000_000, |v| v as usize);
    let runs = pos
        .next()
        .and_then(|s| s.parse::<usize>().ok())
        .unwrap_or(1);
    let pts = match dist {
        "gaussian" => gen2::gaussian(n, 7),
        "grid" => gen2::grid(n, 7),
        "circle" => gen2::circle(n, 7),
        "clustered" => clustered(n, 7),
        _ => gen2::uniform(n, 7),
    };

    let base = LIVE.load(Relaxed);
    PEAK.store(base, Relaxed);
    let t = tessera::delaunay::triangulate(&pts);
    let peak = PEAK.load(Relaxed) - base;
    let output = LIVE.load(Relaxed) - base;
    let tris = t.as_ref().map_or(0, |t| t.triangles().len());
    drop(t);
    let per = |b: usize| b as f64 / n as f64;
    println!(
        "{dist} n={n}: {tris} triangles; peak heap beyond input {peak} B ({:.1} B/pt), \
         output {output} B ({:.1} B/pt), working storage {} B ({:.1} B/pt)",
        per(peak),
        per(output),
        peak - output,
        per(peak - output)
    );

    // The peers run interleaved with tessera, so that a change of machine load hits all three.
    let sp: Vec<spade::Point2<f64>> = pts.iter().map(|p| spade::Point2::new(p[0], p[1])).collect();
    let dp: Vec<delaunator::Point> = pts
        .iter()
        .map(|p| delaunator::Point { x: p[0], y: p[1] })
        .collect();
    let (mut ours, mut ts, mut td) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..runs {
        let start = Instant::now();
        let t = tessera::delaunay::triangulate(&pts);
        ours.push(start.elapsed().as_secs_f64() * 1e3);
        std::hint::black_box(t.map(|t| t.triangles().len()).ok());
        if peers {
            let start = Instant::now();
            let t = spade::DelaunayTriangulation::<spade::Point2<f64>>::bulk_load(sp.clone());
            ts.push(start.elapsed().as_secs_f64() * 1e3);
            std::hint::black_box(t.map(|t| t.num_inner_faces()).ok());
            let start = Instant::now();
            let t = delaunator::triangulate(&dp);
            td.push(start.elapsed().as_secs_f64() * 1e3);
            std::hint::black_box(t.triangles.len());
        }
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
    };
    let ours = median(&mut ours);
    println!("tessera: median {ours:.3} ms over {runs} runs");
    if peers {
        let (s, d) = (median(&mut ts), median(&mut td));
        println!(
            "spade: median {s:.3} ms (×{:.2}); delaunator: median {d:.3} ms (×{:.2})",
            s / ours,
            d / ours
        );
    }
}
