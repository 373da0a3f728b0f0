//! The `tessera` command-line tool as a library: the binary (`main.rs`) parses the arguments and
//! calls [`run`]; the fuzz targets in `fuzz/` call the readers in [`io`] directly.
//!
//! Stages: raw clap arguments ([`cli`]) → a resolved, checked configuration ([`config`]) →
//! [`commands`] → the library → writers ([`io`], [`render`]).
//!
//! Exit codes: 0 success; 1 bad input (unparsable, NaN, too few points, ...) or a processing or
//! writing error; 2 usage error (from clap, or flags that cannot work together).

pub mod cli;
pub mod commands;
pub mod config;
pub mod error;
pub mod io;
pub mod progress;
pub mod render;

use std::process::ExitCode;

/// Parses the process arguments, runs the command and prints one error line on failure.
pub fn main() -> ExitCode {
    use clap::Parser;
    let cli = cli::Cli::parse();
    match commands::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
