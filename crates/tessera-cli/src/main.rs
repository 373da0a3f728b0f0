//! The `tessera` command-line tool: parse the arguments (clap), resolve them into a validated
//! configuration, run the command through the library, write the result, and on failure print
//! one error line.
//!
//! Exit codes: 0 success; 1 bad input (unparsable, NaN, too few points, ...) or a processing or
//! writing error; 2 usage error (from clap, or flags that cannot work together).

mod cli;
mod commands;
mod config;
mod error;
mod io;
mod progress;
mod render;

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = cli::Cli::parse();
    match commands::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
