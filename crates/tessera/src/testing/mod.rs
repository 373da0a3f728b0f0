//! Generators and brute-force oracles shared by tests, fuzz targets and benchmarks
//! (feature `testing`). Nothing here is tuned for speed except the generators.

pub mod fuzz;
pub mod gen2;
pub mod gen3;
pub mod oracle2;
pub mod oracle3;
pub mod oracle_tri;
pub mod rng;
