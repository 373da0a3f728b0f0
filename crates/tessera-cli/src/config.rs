//! The second stage of argument handling: raw clap args become a validated configuration —
//! formats resolved, input present, output directory present — before any work starts.

use crate::cli::{InputFormatArg, IoArgs, OutputFormat};
use crate::error::{CliError, Result};
use crate::io::{self, detect, InputFormat, PointSet};
use crate::progress::Progress;
use std::fs::File;
use std::io::{BufRead, BufReader, Read};
use std::path::{Path, PathBuf};

/// Where the input comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Source {
    /// Standard input.
    Stdin,
    /// A file that existed when the configuration was made.
    File(PathBuf),
}

/// A resolved input.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InputSpec {
    /// Where.
    pub source: Source,
    /// The format, or `None` to recognise it from the content.
    pub format: Option<InputFormat>,
    /// The name used in messages.
    pub name: String,
}

/// Where the output goes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Dest {
    /// Standard output.
    Stdout,
    /// A file, written atomically.
    File(PathBuf),
}

/// A resolved output.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OutputSpec {
    /// Where.
    pub dest: Dest,
    /// The format.
    pub format: OutputFormat,
}

impl OutputSpec {
    /// Writes the result with `write` — atomically for a file, straight through for standard
    /// output — and says so: after a file is complete, the one line
    /// `note: wrote <path>: <what>` (unless `quiet`); nothing for standard output, where the
    /// result speaks for itself. Every command writes through here, so none can forget the
    /// note or write a file half.
    ///
    /// # Errors
    /// The write failures of [`io::atomic`], naming the destination.
    pub fn write(
        &self,
        quiet: bool,
        what: &str,
        write: impl FnOnce(&mut io::atomic::Sink<'_>) -> std::io::Result<()>,
    ) -> Result<()> {
        match &self.dest {
            Dest::Stdout => io::atomic::write_stdout(quiet, write),
            Dest::File(p) => {
                let progress = Progress::writing(&p.display().to_string(), quiet);
                io::atomic::write_file_with(p, &progress, write)?;
                crate::commands::wrote(quiet, p, what);
                Ok(())
            }
        }
    }
}

fn input_format(arg: InputFormatArg) -> InputFormat {
    match arg {
        InputFormatArg::Text => InputFormat::Text,
        InputFormatArg::Geojson => InputFormat::GeoJson,
        InputFormatArg::Ply => InputFormat::Ply,
        InputFormatArg::Obj => InputFormat::Obj,
        InputFormatArg::Off => InputFormat::Off,
    }
}

/// The output format named by an extension.
pub fn output_from_extension(path: &Path) -> Option<OutputFormat> {
    let ext = path.extension()?.to_str()?.to_ascii_lowercase();
    Some(match ext.as_str() {
        "json" => OutputFormat::Json,
        "geojson" => OutputFormat::Geojson,
        "svg" => OutputFormat::Svg,
        "off" => OutputFormat::Off,
        "obj" => OutputFormat::Obj,
        "ply" => OutputFormat::Ply,
        _ => return None,
    })
}

/// Resolves the shared input/output arguments.
///
/// # Errors
/// A missing input file (exit 1), an output format that cannot be determined, an output
/// directory that does not exist, or an output that would overwrite the input (exit 2).
pub fn resolve_io(args: &IoArgs) -> Result<(InputSpec, OutputSpec)> {
    let forced = args.input_format.map(input_format);
    let input = match &args.input {
        None => InputSpec {
            source: Source::Stdin,
            format: forced,
            name: "<stdin>".into(),
        },
        Some(p) if p.as_os_str() == "-" => InputSpec {
            source: Source::Stdin,
            format: forced,
            name: "<stdin>".into(),
        },
        Some(p) => {
            let name = p.display().to_string();
            match std::fs::metadata(p) {
                Ok(m) if m.is_dir() => {
                    return Err(CliError::input(
                        name,
                        "is a directory, not a point file",
                        "give a file",
                    ))
                }
                Ok(_) => {}
                Err(e) => return Err(CliError::io(&name, "cannot open the input", &e)),
            }
            InputSpec {
                source: Source::File(p.clone()),
                format: forced.or_else(|| detect::input_from_extension(p)),
                name,
            }
        }
    };
    let output = match &args.output {
        None => OutputSpec {
            dest: Dest::Stdout,
            format: args.format.unwrap_or(OutputFormat::Json),
        },
        Some(p) if p.as_os_str() == "-" => OutputSpec {
            dest: Dest::Stdout,
            format: args.format.unwrap_or(OutputFormat::Json),
        },
        Some(p) => {
            let format = match args.format.or_else(|| output_from_extension(p)) {
                Some(f) => f,
                None => {
                    return Err(CliError::usage(
                        format!("cannot tell the output format from \"{}\"", p.display()),
                        "use an extension .json .geojson .svg .off .obj .ply or give --format",
                    ))
                }
            };
            if let Some(dir) = p.parent().filter(|d| !d.as_os_str().is_empty()) {
                if !dir.is_dir() {
                    return Err(CliError::usage(
                        format!("the output folder \"{}\" does not exist", dir.display()),
                        "create it first or choose another -o",
                    ));
                }
            }
            if let Source::File(inp) = &input.source {
                let same = match (inp.canonicalize(), p.canonicalize()) {
                    (Ok(a), Ok(b)) => a == b,
                    _ => false,
                };
                if same {
                    return Err(CliError::usage(
                        format!("the output \"{}\" is the input file", p.display()),
                        "write the result to another file",
                    ));
                }
            }
            OutputSpec {
                dest: Dest::File(p.clone()),
                format,
            }
        }
    };
    Ok((input, output))
}

/// Opens and reads the input, recognising the format from the content when needed; shows a
/// progress bar for long reads unless `quiet`.
///
/// # Errors
/// Everything the readers report, plus open failures.
pub fn read_input(spec: &InputSpec, quiet: bool) -> Result<PointSet> {
    match &spec.source {
        Source::Stdin => {
            let progress = Progress::new(&spec.name, None, quiet);
            read_from(std::io::stdin().lock(), spec, &progress)
        }
        Source::File(p) => {
            let file =
                File::open(p).map_err(|e| CliError::io(&spec.name, "cannot open the input", &e))?;
            let size = file.metadata().ok().map(|m| m.len());
            let progress = Progress::new(&spec.name, size, quiet);
            read_from(file, spec, &progress)
        }
    }
}

fn read_from(reader: impl Read, spec: &InputSpec, progress: &Progress) -> Result<PointSet> {
    let mut reader = BufReader::with_capacity(1 << 16, reader);
    let format = match spec.format {
        Some(f) => f,
        None => {
            let head = reader
                .fill_buf()
                .map_err(|e| CliError::io(&spec.name, "cannot read", &e))?;
            detect::input_from_content(head)
        }
    };
    io::read_points(reader, format, &spec.name, progress)
}

/// The command line as typed, for captions: `tessera hull points.txt -o hull.svg`.
pub fn command_line() -> String {
    let mut args = std::env::args();
    let _program = args.next();
    std::iter::once("tessera".to_string())
        .chain(args)
        .collect::<Vec<_>>()
        .join(" ")
}

/// The usage error for a mesh format (off, obj, ply) asked of a result without faces.
pub fn no_faces(what: &str) -> CliError {
    CliError::usage(
        format!("{what} have no faces: off, obj and ply are for meshes"),
        "write .json, .geojson or .svg (or --format json|geojson|svg)",
    )
}
