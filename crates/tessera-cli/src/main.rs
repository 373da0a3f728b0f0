//! The `tessera` command-line tool (being written).
fn main() {}
