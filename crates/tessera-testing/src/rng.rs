//! A small seeded generator (xoshiro256++) so tests and benchmarks are reproducible without a
//! dependency.

/// xoshiro256++ seeded through SplitMix64.
///
/// ```
/// use tessera_testing::rng::Rng;
/// let mut a = Rng::new(7);
/// let mut b = Rng::new(7);
/// assert_eq!(a.next_u64(), b.next_u64());
/// let x = a.f64();
/// assert!((0.0..1.0).contains(&x));
/// ```
#[derive(Clone, Debug)]
pub struct Rng {
    s: [u64; 4],
}

impl Rng {
    /// A generator from a seed; equal seeds give equal streams.
    ///
    /// ```
    /// let mut r = tessera_testing::rng::Rng::new(1);
    /// assert_ne!(r.next_u64(), r.next_u64());
    /// ```
    pub fn new(seed: u64) -> Self {
        let mut z = seed;
        let mut next = || tessera::splitmix::next(&mut z);
        Rng {
            s: [next(), next(), next(), next()],
        }
    }

    /// The next 64 random bits.
    ///
    /// ```
    /// let (mut a, mut b) = (tessera_testing::rng::Rng::new(3), tessera_testing::rng::Rng::new(4));
    /// assert_ne!(a.next_u64(), b.next_u64());
    /// ```
    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = s[0].wrapping_add(s[3]).rotate_left(23).wrapping_add(s[0]);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// Uniform in `[0, 1)` with 53 random bits.
    ///
    /// ```
    /// let x = tessera_testing::rng::Rng::new(5).f64();
    /// assert!((0.0..1.0).contains(&x));
    /// ```
    pub fn f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in `[lo, hi)`.
    ///
    /// ```
    /// let x = tessera_testing::rng::Rng::new(5).range(-2.0, 2.0);
    /// assert!((-2.0..2.0).contains(&x));
    /// ```
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.f64()
    }

    /// Uniform integer in `0..n` (n > 0).
    ///
    /// ```
    /// let mut r = tessera_testing::rng::Rng::new(5);
    /// assert!((0..1000).all(|_| r.below(7) < 7));
    /// ```
    pub fn below(&mut self, n: u64) -> u64 {
        ((self.next_u64() as u128 * n as u128) >> 64) as u64
    }

    /// A standard normal sample (Box–Muller).
    ///
    /// ```
    /// let mut r = tessera_testing::rng::Rng::new(5);
    /// let mean = (0..10_000).map(|_| r.gaussian()).sum::<f64>() / 10_000.0;
    /// assert!(mean.abs() < 0.05);
    /// ```
    pub fn gaussian(&mut self) -> f64 {
        let u = 1.0 - self.f64();
        let v = self.f64();
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }
}
