//! Seeded 2D point generators: the distributions the benchmarks use and the degenerate
//! families the tests need. Equal `(n, seed)` give equal points.
//!
//! ```
//! use tessera_testing::gen2;
//! assert_eq!(gen2::uniform(100, 7), gen2::uniform(100, 7));
//! assert_eq!(gen2::grid(10, 1).len(), 10);
//! ```

use super::rng::Rng;

/// Uniform in the unit square `[0, 1)²`.
///
/// ```
/// use tessera_testing::gen2;
/// assert!(gen2::uniform(50, 1).iter().all(|p| (0.0..1.0).contains(&p[0])));
/// ```
pub fn uniform(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    (0..n).map(|_| [r.f64(), r.f64()]).collect()
}

/// Standard normal in both coordinates.
///
/// ```
/// use tessera_testing::gen2;
/// assert_eq!(gen2::gaussian(50, 1).len(), 50);
/// ```
pub fn gaussian(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    (0..n).map(|_| [r.gaussian(), r.gaussian()]).collect()
}

/// Uniform in the unit disk (rejection sampling).
///
/// ```
/// use tessera_testing::gen2;
/// assert!(gen2::disk(50, 1).iter().all(|p| p[0] * p[0] + p[1] * p[1] < 1.0));
/// ```
pub fn disk(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let (x, y) = (r.range(-1.0, 1.0), r.range(-1.0, 1.0));
        if x * x + y * y < 1.0 {
            out.push([x, y]);
        }
    }
    out
}

/// Points at random angles on the unit circle, rounded to `f64` (so only nearly cocircular:
/// some are slightly inside the hull of the others, which exact code must notice).
///
/// ```
/// use tessera_testing::gen2;
/// assert!(gen2::circle(50, 1).iter().all(|p| (p[0].hypot(p[1]) - 1.0).abs() < 1e-15));
/// ```
pub fn circle(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    (0..n)
        .map(|_| {
            let t = r.range(0.0, std::f64::consts::TAU);
            [t.cos(), t.sin()]
        })
        .collect()
}

/// All integer points on the circle x² + y² = r², in counter-clockwise order from (r, 0).
/// For r = 5·13·17·29·37 = 1185665 there are 972; every one is a hull vertex, exactly.
///
/// ```
/// use tessera_testing::gen2;
/// assert_eq!(gen2::lattice_circle(5).len(), 12);
/// ```
pub fn lattice_circle(r: i64) -> Vec<[f64; 2]> {
    let r2 = r as i128 * r as i128;
    let mut quarter = Vec::new();
    for x in (1..=r).rev() {
        let y2 = r2 - x as i128 * x as i128;
        let mut y = (y2 as f64).sqrt() as i128;
        while y * y > y2 {
            y -= 1;
        }
        while (y + 1) * (y + 1) <= y2 {
            y += 1;
        }
        if y * y == y2 {
            quarter.push((x, y as i64));
        }
    }
    // quarter runs from (r, 0) up to (·, ·) with x > 0; rotate it four times.
    let mut out = Vec::with_capacity(4 * quarter.len());
    for k in 0..4 {
        for &(x, y) in &quarter {
            let (a, b) = match k {
                0 => (x, y),
                1 => (-y, x),
                2 => (-x, -y),
                _ => (y, -x),
            };
            out.push([a as f64, b as f64]);
        }
    }
    out
}

/// `n` points drawn (with repeats once `n` exceeds 972) from [`lattice_circle`]`(1185665)`:
/// exactly cocircular, in random order.
///
/// ```
/// use tessera_testing::gen2;
/// assert!(gen2::cocircular(20, 1).iter().all(|p| p[0] * p[0] + p[1] * p[1] == 1185665f64 * 1185665.0));
/// ```
pub fn cocircular(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let all = lattice_circle(5 * 13 * 17 * 29 * 37);
    let mut r = Rng::new(seed);
    let mut out: Vec<[f64; 2]> = all.iter().copied().cycle().take(n).collect();
    shuffle(&mut out, &mut r);
    out
}

/// The first `n` points of the integer grid with side ⌈√n⌉, in random order.
///
/// ```
/// use tessera_testing::gen2;
/// assert!(gen2::grid(10, 1).iter().all(|p| p[0].fract() == 0.0 && p[1] < 4.0));
/// ```
pub fn grid(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let side = ((n as f64).sqrt().ceil() as usize).max(1);
    let mut out: Vec<[f64; 2]> = (0..n)
        .map(|i| [(i % side) as f64, (i / side) as f64])
        .collect();
    shuffle(&mut out, &mut Rng::new(seed));
    out
}

/// Exactly collinear points `p + t·d` with small integer `p`, `d` and `t` (some repeated).
///
/// ```
/// use tessera_testing::gen2;
/// assert_eq!(gen2::collinear(30, 2).len(), 30);
/// ```
pub fn collinear(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    let p = [r.below(21) as f64 - 10.0, r.below(21) as f64 - 10.0];
    let mut d = [r.below(9) as f64 - 4.0, r.below(9) as f64 - 4.0];
    if d == [0.0, 0.0] {
        d = [1.0, 2.0];
    }
    (0..n)
        .map(|_| {
            let t = r.below(2 * n as u64 + 1) as f64 - n as f64;
            [p[0] + t * d[0], p[1] + t * d[1]]
        })
        .collect()
}

/// `n` copies of one point.
///
/// ```
/// use tessera_testing::gen2;
/// let p = gen2::all_equal(5, 1);
/// assert!(p.iter().all(|q| *q == p[0]));
/// ```
pub fn all_equal(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    let p = [r.range(-5.0, 5.0), r.range(-5.0, 5.0)];
    vec![p; n]
}

/// Many points on the edges of an integer square and a triangle on top of it, plus a few
/// interior points: collinear boundary points on every edge.
///
/// ```
/// use tessera_testing::gen2;
/// assert_eq!(gen2::on_hull_edges(40, 1).len(), 40);
/// ```
pub fn on_hull_edges(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    let k = 8u64;
    (0..n)
        .map(|_| {
            let t = r.below(k + 1) as f64;
            match r.below(6) {
                0 => [t, 0.0],
                1 => [k as f64, t],
                2 => [t, k as f64],
                3 => [0.0, t],
                // The hypotenuse of the triangle (0, k) – (k, 2k) – … on the line y = x + k.
                4 => [t, t + k as f64],
                _ => [r.below(k) as f64 + 0.5, r.below(k) as f64 + 0.5],
            }
        })
        .collect()
}

/// Uniform points, each repeated 1–4 times, in random order, with some `-0.0` coordinates.
///
/// ```
/// use tessera_testing::gen2;
/// assert_eq!(gen2::duplicates(40, 1).len(), 40);
/// ```
pub fn duplicates(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let p = [(r.below(9) as f64) * 0.25, (r.below(9) as f64) * 0.25];
        for _ in 0..=r.below(4) {
            if out.len() < n {
                let neg0 = |c: f64, flip: bool| if c == 0.0 && flip { -0.0 } else { c };
                out.push([neg0(p[0], r.below(2) == 0), neg0(p[1], r.below(2) == 0)]);
            }
        }
    }
    shuffle(&mut out, &mut r);
    out
}

/// `pts` with every zero coordinate given a random sign (`0.0` or `-0.0`): the same points
/// to every predicate, but different bits, so any order or key that tells the zeros apart
/// shows up. Apply it to the families that hit zero ([`grid`], [`collinear`],
/// [`on_hull_edges`], [`axes`], [`centred_grid`]).
///
/// ```
/// use tessera_testing::gen2;
/// let p = gen2::signed_zeros(&[[0.0, 1.0]; 64], 3);
/// assert!(p.iter().any(|q| q[0].is_sign_negative()) && p.iter().any(|q| q[0].is_sign_positive()));
/// assert!(p.iter().all(|q| q[0] == 0.0 && q[1] == 1.0));
/// ```
pub fn signed_zeros(pts: &[[f64; 2]], seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed ^ 0x5157_2e50);
    pts.iter()
        .map(|p| p.map(|c| if c == 0.0 && r.below(2) == 0 { -c } else { c }))
        .collect()
}

/// Small integers on the two axes (a cross through the origin; on one axis only, hence
/// collinear, for about a third of the seeds), the origin among them, every zero with a
/// random sign: the case where `-0.0` once put collinear sites out of line order.
///
/// ```
/// use tessera_testing::gen2;
/// let p = gen2::axes(40, 1);
/// assert!(p.iter().all(|q| q[0] == 0.0 || q[1] == 0.0));
/// ```
pub fn axes(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    let k = (n as u64 / 4).clamp(2, 50);
    let which = r.below(3); // 0: y-axis only, 1: x-axis only, 2: both
    let pts: Vec<[f64; 2]> = (0..n)
        .map(|_| {
            let t = r.below(2 * k + 1) as f64 - k as f64;
            let on_x = match which {
                0 => false,
                1 => true,
                _ => r.below(2) == 0,
            };
            if on_x {
                [t, 0.0]
            } else {
                [0.0, t]
            }
        })
        .collect();
    signed_zeros(&pts, seed)
}

/// The first `n` points of an integer grid centred on the origin (coordinates −k…k), in
/// random order, every zero with a random sign.
///
/// ```
/// use tessera_testing::gen2;
/// assert_eq!(gen2::centred_grid(25, 1).len(), 25);
/// ```
pub fn centred_grid(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let side = ((n as f64).sqrt().ceil() as usize).max(1);
    let half = (side / 2) as f64;
    let mut out: Vec<[f64; 2]> = (0..n)
        .map(|i| [(i % side) as f64 - half, (i / side) as f64 - half])
        .collect();
    shuffle(&mut out, &mut Rng::new(seed));
    signed_zeros(&out, seed)
}

/// A named generator: `(n, seed)` to points.
pub type Family = fn(usize, u64) -> Vec<[f64; 2]>;

/// The degenerate families that contain zero coordinates, each with its zeros given random
/// signs: for the `-0.0 == 0.0` audit of every algorithm.
///
/// ```
/// use tessera_testing::gen2;
/// for (name, g) in gen2::signed_zero_families() {
///     assert_eq!(g(20, 1).len(), 20, "{name}");
/// }
/// ```
pub fn signed_zero_families() -> Vec<(&'static str, Family)> {
    vec![
        ("axes", axes),
        ("centred grid", centred_grid),
        ("grid ±0", |n, s| signed_zeros(&grid(n, s), s)),
        ("collinear ±0", |n, s| signed_zeros(&collinear(n, s), s)),
        ("on hull edges ±0", |n, s| {
            signed_zeros(&on_hull_edges(n, s), s)
        }),
        ("duplicates", duplicates),
    ]
}

/// `pts` scaled by `scale` and shifted by `offset` (each coordinate rounded): for sweeps over
/// 1e-300 … 1e300 and large offsets such as 1e15.
///
/// ```
/// use tessera_testing::gen2;
/// assert_eq!(gen2::scaled(&[[1.0, 2.0]], 2.0, 1.0), vec![[3.0, 5.0]]);
/// ```
pub fn scaled(pts: &[[f64; 2]], scale: f64, offset: f64) -> Vec<[f64; 2]> {
    pts.iter()
        .map(|p| [p[0] * scale + offset, p[1] * scale + offset])
        .collect()
}

/// A small random set mixing every family above (for property tests): uniform, grid,
/// collinear, duplicates, on-edge, cocircular, signed-zero axes and grids; scaled by 1e-300 or
/// 1e300 or offset by 1e15.
///
/// ```
/// use tessera_testing::gen2;
/// assert_eq!(gen2::mixed(12, 3).len(), 12);
/// ```
pub fn mixed(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    let base = match r.below(10) {
        0 => uniform(n, seed),
        1 => grid(n, seed),
        2 => collinear(n, seed),
        3 => duplicates(n, seed),
        4 => on_hull_edges(n, seed),
        5 => cocircular(n, seed),
        6 => circle(n, seed),
        7 => axes(n, seed),
        8 => centred_grid(n, seed),
        _ => all_equal(n, seed),
    };
    match r.below(6) {
        0 => scaled(&base, 1e-300, 0.0),
        1 => scaled(&base, 1e300, 0.0),
        2 => scaled(&base, 1.0, 1e15),
        _ => base,
    }
}

fn shuffle<T>(v: &mut [T], r: &mut Rng) {
    for i in (1..v.len()).rev() {
        let j = r.below(i as u64 + 1) as usize;
        v.swap(i, j);
    }
}
