//! # tessera-bench — tessera side by side with its peers
//!
//! Every library under comparison is wrapped in a [`Peer`] adapter (as in spade's
//! `delaunay_compare`): a name and one call from plain `[f64; D]` points to a count — the hull
//! size for hulls, the number of triangles for triangulations. The `report` binary runs every
//! adapter on every [`Dist2`]/[`Dist3`] distribution and size in one process, checks that the
//! counts agree, measures peak heap with [`alloc::Counting`], and writes `BENCHMARKS.md` (see
//! [`markdown`]).
//!
//! The crate is not a default workspace member, so `cargo test` never compiles the peers:
//!
//! ```text
//! cargo run --release --manifest-path crates/tessera-bench/Cargo.toml --bin report -- --quick
//! ```
//!
//! ```
//! use tessera_bench::{peers2, Dist2};
//! let points = Dist2::Uniform.points(1000, 1);
//! for peer in peers2() {
//!     let mut run = peer.prepare(&points);
//!     let size = run().expect("every 2D peer handles 1000 uniform points");
//!     assert!(size >= 3);
//! }
//! ```
//!
//! ## Constrained Delaunay and polygons (issue 13)
//!
//! Points and segments, or rings, do not fit [`Peer`], so these suites have their own
//! adapters, [`CdtPeer`] and [`PolygonPeer`] (one file per crate in [`peers`] as for the
//! others), and their own modules:
//!
//! * `--only cdt` ([`constrained`]): `tessera::cdt::triangulate` against spade's
//!   `bulk_load_cdt` and the `cdt` crate's `triangulate_with_edges` on
//!   [`constrained::tiling`] — a jittered k × k grid whose even rows and columns are
//!   segments (2 × 2 cells tiling a square, about n points and n segments, no crossings, so
//!   every peer accepts it) — at n = 10⁴, 10⁵, 10⁶; then the same points without segments,
//!   against `delaunay::triangulate` too; then the peak heap of each column at the largest n
//!   in a child process.
//! * `--only polygon` ([`polygons`]): `polygon::triangulate_with` (the CDT engine, default
//!   options) and ear clipping (`Method::EarClip`, strict checks) against earcutr on
//!   every `../shared/data/earcut/fixtures/*.json`, one row per fixture, each sample a batch
//!   of calls of at least 1 ms ([`timing::measure_batched`]); then [`polygons::star`] rings of
//!   10⁴, 3·10⁴ and 10⁵ vertices against spade's `bulk_load_cdt` of the ring's edges and the
//!   `cdt` crate's `triangulate_contours`. earcutr (it never returns on `issue107.json`) and
//!   tessera's ear clipping on stars (quadratic) run in child processes with the time limit.
//!
//! Every peer gets the same input in the same order; converting it to the peer's types is not
//! timed. Their goals are the last five of [`markdown::goals`].
//!
//! ```text
//! cargo run --release --manifest-path crates/tessera-bench/Cargo.toml --bin report -- \
//!     --only cdt,polygon --out /tmp/issue13.md
//! ```
//!
//! ## Quality meshing against Triangle (issue 13)
//!
//! `--only quality` ([`quality`]): `cdt::triangulate` + `Cdt::refine` at a 30° bound against
//! Jonathan Shewchuk's Triangle (`triangle -pq30`) on the Natural Earth land and lake polygons
//! and the earcut `water*` fixtures. Triangle is PyPI's `triangle` binding, run by
//! `python/triangle_peer.py` in a child process with `$TESSERA_BENCH_PYTHON` or this crate's
//! `.venv` (gitignored); nothing Python is needed to build or test the crate, and without the
//! interpreter the Triangle columns say how to make it:
//!
//! ```text
//! python3 -m venv crates/tessera-bench/.venv
//! crates/tessera-bench/.venv/bin/pip install -r crates/tessera-bench/python/requirements.txt
//! cargo run --release --manifest-path crates/tessera-bench/Cargo.toml --bin report -- \
//!     --only quality --out /tmp/quality.md
//! ```

use tessera_testing::rng::Rng;
use tessera_testing::{gen2 as dist2, gen3 as dist3};
pub mod alloc;
pub mod cli;
pub mod constrained;
pub mod markdown;
pub mod peers;
pub mod polygons;
pub mod proximity;
pub mod quality;
pub mod timing;
pub mod voronoi;

pub use peers::{
    cdt_peer, cdt_peers, delaunay_peers, peer2, peer3, peers2, peers3, polygon_fixture_peers,
    polygon_star_peers, seed_peers, tri_peer,
};

/// One timed call prepared by [`Peer::prepare`]: computes the hull (triangulation) and
/// returns the number of hull vertices (triangles), or a one-line reason why the peer could
/// not.
pub type Run<'a> = Box<dyn FnMut() -> Result<usize, String> + 'a>;

/// One call prepared by [`Peer::prepare_once`] for the peak-memory measurement: everything
/// the peer needs as input is already allocated, so the heap the call adds is its own.
pub type Once<'a> = Box<dyn FnOnce() -> Result<usize, String> + 'a>;

/// What a [`Peer`] is, which decides how the report treats its hull size.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A tessera algorithm: exact, so its hull size is the reference and any disagreement
    /// among tessera algorithms is a bug.
    Tessera,
    /// Another crate; its hull size is compared with tessera's and differences are reported.
    Peer,
    /// Not a hull: one pass over the points, the memory-bandwidth floor.
    Floor,
    /// A tessera call that returns a count of something else (Lawson's flips), shown next to
    /// its time and not compared with the others.
    Flips,
}

/// An adapter around one implementation under test (a convex hull or a triangulation of
/// `D`-dimensional points).
///
/// Converting the points to the peer's own type happens in [`prepare`](Self::prepare),
/// outside the timed call; whatever the peer copies or allocates itself is timed.
pub trait Peer<const D: usize>: Sync {
    /// A stable identifier for the command line (`--child`) and for [`peer2`]/[`peer3`].
    fn id(&self) -> &'static str;
    /// The name shown in the report, including the crate and its algorithm.
    fn name(&self) -> &'static str;
    /// How the report treats this adapter's hull size.
    fn kind(&self) -> Kind;
    /// Whether the peer may take very long (or never finish) on inputs of this
    /// distribution, so that the report runs it in a child process with a time limit.
    fn may_hang(&self, dist: &str) -> bool;
    /// Converts `points` to the peer's input type and returns the timed call.
    fn prepare<'a>(&'a self, points: &'a [[f64; D]]) -> Run<'a>;
    /// One call for the peak-heap measurement. The default is [`prepare`](Self::prepare)'s
    /// call; a peer that consumes its input by value builds that input here, outside the call,
    /// so that the copy it takes ownership of counts as input, not as the peer's memory.
    fn prepare_once<'a>(&'a self, points: &'a [[f64; D]]) -> Once<'a> {
        Box::new(self.prepare(points))
    }
    /// Why the peer does not accept `n` points (a documented limit), if it does not.
    fn refuses(&self, n: usize) -> Option<String> {
        let _ = n;
        None
    }
}

/// An adapter around one constrained Delaunay triangulation (issue 13): points and segments
/// (index pairs into the points) to the number of triangles it returns.
///
/// As for [`Peer`], converting the input to the peer's own types happens in
/// [`prepare`](Self::prepare), outside the timed call.
pub trait CdtPeer: Sync {
    /// A stable identifier (the report's `--child-mem-cdt` and the goals).
    fn id(&self) -> &'static str;
    /// The name shown in the report, including the crate and its call.
    fn name(&self) -> &'static str;
    /// How the report treats this adapter's triangle count.
    fn kind(&self) -> Kind;
    /// Why the peer does not take this input (an unconstrained triangulation takes no
    /// segments), if it does not.
    fn refuses(&self, segments: &[[u32; 2]]) -> Option<String> {
        let _ = segments;
        None
    }
    /// Converts the input to the peer's types and returns the timed call.
    fn prepare<'a>(&'a self, points: &'a [[f64; 2]], segments: &'a [[u32; 2]]) -> Run<'a>;
    /// One call for the peak-heap measurement; as [`Peer::prepare_once`], a peer that consumes
    /// its input by value builds it here, outside the call.
    fn prepare_once<'a>(&'a self, points: &'a [[f64; 2]], segments: &'a [[u32; 2]]) -> Once<'a> {
        Box::new(self.prepare(points, segments))
    }
}

/// An adapter around one polygon triangulation (issue 13): rings (ring 0 outer, the others
/// holes, as in GeoJSON and the earcut fixtures) to the number of triangles it returns.
pub trait PolygonPeer: Sync {
    /// A stable identifier (used by the goals).
    fn id(&self) -> &'static str;
    /// The name shown in the report, including the crate and its call.
    fn name(&self) -> &'static str;
    /// Whether this is one of tessera's calls.
    fn kind(&self) -> Kind;
    /// Whether the peer may take very long or never finish on `input` (a fixture's name, or
    /// `"star"` for the star polygons), so that the report runs it in a child process with a
    /// time limit.
    fn may_hang(&self, input: &str) -> bool {
        let _ = input;
        false
    }
    /// Converts the rings to the peer's types and returns the timed call.
    fn prepare<'a>(&'a self, rings: &'a [Vec<[f64; 2]>]) -> Run<'a>;
}

/// A 2D hull adapter: `name` + `fn(&[[f64; 2]]) -> hull size`.
pub type Hull2Peer = dyn Peer<2>;
/// A 3D hull adapter: `name` + `fn(&[[f64; 3]]) -> number of hull vertices`.
pub type Hull3Peer = dyn Peer<3>;
/// A 2D triangulation adapter: `name` + `fn(&[[f64; 2]]) -> number of triangles`.
pub type TriPeer = dyn Peer<2>;

/// The 2D point distributions of the report.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dist2 {
    /// Uniform in the unit square (hull size O(log n)).
    Uniform,
    /// Standard normal (hull size O(sqrt(log n))).
    Gaussian,
    /// Uniform in the unit disk (hull size O(n^(1/3))).
    Disk,
    /// On the unit circle (every point on the hull).
    Circle,
    /// A shuffled integer grid (collinear everywhere; hull size at most 6).
    Grid,
    /// 100 gaussian clusters ([`clustered`]).
    Clustered,
}

impl Dist2 {
    /// The 2D hull suite's distributions, in report order.
    pub const ALL: [Dist2; 5] = [
        Dist2::Uniform,
        Dist2::Gaussian,
        Dist2::Disk,
        Dist2::Circle,
        Dist2::Grid,
    ];

    /// The Delaunay suite's distributions, in report order.
    pub const DELAUNAY: [Dist2; 5] = [
        Dist2::Uniform,
        Dist2::Gaussian,
        Dist2::Clustered,
        Dist2::Grid,
        Dist2::Circle,
    ];

    /// The lowercase name used on the command line and in the report.
    pub fn name(self) -> &'static str {
        match self {
            Dist2::Uniform => "uniform",
            Dist2::Gaussian => "gaussian",
            Dist2::Disk => "disk",
            Dist2::Circle => "circle",
            Dist2::Grid => "grid",
            Dist2::Clustered => "clustered",
        }
    }

    /// The distribution called `name`, if any.
    ///
    /// ```
    /// use tessera_bench::Dist2;
    /// assert_eq!(Dist2::from_name("clustered"), Some(Dist2::Clustered));
    /// assert_eq!(Dist2::from_name("cube"), None);
    /// ```
    pub fn from_name(name: &str) -> Option<Dist2> {
        Dist2::ALL
            .into_iter()
            .chain(Dist2::DELAUNAY)
            .find(|d| d.name() == name)
    }

    /// `n` points of this distribution; equal seeds give equal points.
    ///
    /// ```
    /// use tessera_bench::Dist2;
    /// assert_eq!(Dist2::Grid.points(9, 1).len(), 9);
    /// ```
    pub fn points(self, n: usize, seed: u64) -> Vec<[f64; 2]> {
        match self {
            Dist2::Uniform => dist2::uniform(n, seed),
            Dist2::Gaussian => dist2::gaussian(n, seed),
            Dist2::Disk => dist2::disk(n, seed),
            Dist2::Circle => dist2::circle(n, seed),
            Dist2::Grid => dist2::grid(n, seed),
            Dist2::Clustered => clustered(n, seed),
        }
    }
}

/// The number of clusters of [`clustered`].
pub const CLUSTERS: usize = 100;

/// `n` points in [`CLUSTERS`] gaussian clusters: centres uniform in the unit square, each point
/// a centre (chosen uniformly) plus a normal offset with standard deviation 0.01, so clusters
/// are dense, unequal and sometimes overlap — the case where a walk from the previous point
/// keeps jumping between far-apart dense regions unless the insertion order is spatial.
///
/// ```
/// let pts = tessera_bench::clustered(1000, 3);
/// assert_eq!(pts.len(), 1000);
/// assert_eq!(pts, tessera_bench::clustered(1000, 3));
/// ```
pub fn clustered(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut r = Rng::new(seed);
    let centres: Vec<[f64; 2]> = (0..CLUSTERS).map(|_| [r.f64(), r.f64()]).collect();
    (0..n)
        .map(|_| {
            let c = centres[r.below(CLUSTERS as u64) as usize];
            [c[0] + 0.01 * r.gaussian(), c[1] + 0.01 * r.gaussian()]
        })
        .collect()
}

/// The positional arguments of the small side-by-side binaries (`--bin emst`, `--bin
/// nearest`): counts and a distribution by position, with their defaults.
///
/// ```
/// use tessera_bench::{Args, Dist2};
/// let a = Args(vec!["1000".into(), "gaussian".into()]);
/// assert_eq!(a.count(0, 5), Ok(1000));
/// assert_eq!(a.count(3, 5), Ok(5));
/// assert_eq!(a.dist2(1), Ok(Dist2::Gaussian));
/// assert_eq!(a.dist2(2), Ok(Dist2::Uniform));
/// assert!(a.dist2(0).is_err());
/// ```
pub struct Args(pub Vec<String>);

impl Args {
    /// The process's arguments after the program name.
    pub fn from_env() -> Args {
        Args(std::env::args().skip(1).collect())
    }

    /// Argument `i` as a count, `default` when absent.
    ///
    /// # Errors
    /// An argument that is not a count.
    pub fn count(&self, i: usize, default: usize) -> Result<usize, String> {
        self.0.get(i).map_or(Ok(default), |a| {
            a.parse().map_err(|_| format!("not a count: {a:?}"))
        })
    }

    /// Argument `i` as a 2D distribution's name, uniform when absent.
    ///
    /// # Errors
    /// A name that is not a distribution.
    pub fn dist2(&self, i: usize) -> Result<Dist2, String> {
        self.0.get(i).map_or(Ok(Dist2::Uniform), |d| {
            Dist2::from_name(d).ok_or_else(|| format!("no distribution {d:?}"))
        })
    }
}

/// The 3D point distributions of the report.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dist3 {
    /// Uniform in a cube (hull size O(log^2 n)).
    Cube,
    /// On the unit sphere (every point on the hull).
    Sphere,
}

impl Dist3 {
    /// Every 3D distribution, in report order.
    pub const ALL: [Dist3; 2] = [Dist3::Cube, Dist3::Sphere];

    /// The lowercase name used on the command line and in the report.
    pub fn name(self) -> &'static str {
        match self {
            Dist3::Cube => "cube",
            Dist3::Sphere => "sphere",
        }
    }

    /// The distribution called `name`, if any.
    pub fn from_name(name: &str) -> Option<Dist3> {
        Dist3::ALL.into_iter().find(|d| d.name() == name)
    }

    /// `n` points of this distribution; equal seeds give equal points.
    ///
    /// ```
    /// use tessera_bench::Dist3;
    /// assert_eq!(Dist3::Sphere.points(5, 1).len(), 5);
    /// ```
    pub fn points(self, n: usize, seed: u64) -> Vec<[f64; 3]> {
        match self {
            Dist3::Cube => dist3::cube(n, seed),
            Dist3::Sphere => dist3::sphere(n, seed),
        }
    }
}

/// The seed of the point set for `(distribution, n)`: fixed, so a report is reproducible and
/// a child process regenerates exactly the parent's points.
///
/// ```
/// assert_eq!(tessera_bench::seed_for("uniform", 1000), tessera_bench::seed_for("uniform", 1000));
/// assert_ne!(tessera_bench::seed_for("uniform", 1000), tessera_bench::seed_for("disk", 1000));
/// ```
pub fn seed_for(dist: &str, n: usize) -> u64 {
    // FNV-1a over the name, mixed with n: stable across platforms and releases.
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in dist.bytes() {
        h = (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3);
    }
    h ^ (n as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15)
}
