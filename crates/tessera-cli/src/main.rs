//! The `tessera` command-line tool: parse the arguments (clap), resolve them into a validated
//! configuration, run the command through the library, write the result, and on failure print
//! one error line. Everything lives in the `tessera_cli` library (so that the fuzz targets can
//! call the readers).
//!
//! Exit codes: 0 success; 1 bad input (unparsable, NaN, too few points, ...) or a processing or
//! writing error; 2 usage error (from clap, or flags that cannot work together).

fn main() -> std::process::ExitCode {
    tessera_cli::main()
}
