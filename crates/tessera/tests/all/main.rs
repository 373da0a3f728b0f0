//! The library's one integration-test binary (link once, run everything).

mod constructions;
mod delaunay;
mod fuzz_replay;
mod hull;
mod hull3d;
mod input;
mod parallel;
mod predicates;
mod triangulation;
