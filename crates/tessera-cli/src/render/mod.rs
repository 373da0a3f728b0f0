//! Pictures of results.

pub mod svg;
