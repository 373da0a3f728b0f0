//! One file per command: its clap `Args`, the resolution to a `Config`, and `run`.

pub mod demo;
pub mod hull;
pub mod measures;
pub mod stats;
pub mod triangulate;

use crate::cli::{Cli, Command};
use crate::error::Result;

/// Runs the parsed command line.
///
/// # Errors
/// Whatever the command reports.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Hull(args) => hull::run(hull::Config::resolve(args)?),
        Command::Demo(args) => demo::run(demo::Config::resolve(args)?),
        Command::Triangulate(args) => triangulate::run(triangulate::Config::resolve(args)?),
        Command::Stats(args) => stats::run(stats::Config::resolve(args)?),
    }
}

/// Prints a note on standard error unless `quiet`.
pub fn note(quiet: bool, text: &str) {
    if !quiet {
        eprintln!("note: {text}");
    }
}
