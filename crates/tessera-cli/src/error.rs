//! `CliError`: one line saying what went wrong, where (file and line, byte offset or point), and
//! what to do about it.

use std::fmt;

/// Which exit code an error maps to (documented in `main.rs` and `--help`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Bad input data or a failure while processing or writing: exit code 1.
    Input,
    /// A command line that cannot work (conflicting flags, unknown extension): exit code 2,
    /// the same as clap's own usage errors.
    Usage,
}

/// A command-line error, displayed as `where: what — hint` on one line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CliError {
    /// What went wrong, lowercase.
    pub what: String,
    /// Where: `file:line`, `file: byte N`, `file` or empty when there is no place.
    pub place: String,
    /// What to do next, lowercase; empty when nothing useful can be said.
    pub hint: String,
    /// The exit code class.
    pub kind: Kind,
}

impl CliError {
    /// An input or processing error (exit code 1).
    pub fn input(
        place: impl Into<String>,
        what: impl Into<String>,
        hint: impl Into<String>,
    ) -> Self {
        CliError {
            what: what.into(),
            place: place.into(),
            hint: hint.into(),
            kind: Kind::Input,
        }
    }

    /// A usage error (exit code 2).
    pub fn usage(what: impl Into<String>, hint: impl Into<String>) -> Self {
        CliError {
            what: what.into(),
            place: String::new(),
            hint: hint.into(),
            kind: Kind::Usage,
        }
    }

    /// The process exit code for this error.
    pub fn exit_code(&self) -> u8 {
        match self.kind {
            Kind::Input => 1,
            Kind::Usage => 2,
        }
    }

    /// An I/O failure on `place` while doing `doing` ("cannot open", "cannot write").
    pub fn io(place: &str, doing: &str, err: &std::io::Error) -> Self {
        let hint = match err.kind() {
            std::io::ErrorKind::NotFound => "check the path",
            std::io::ErrorKind::PermissionDenied => "check the permissions",
            std::io::ErrorKind::InvalidData => "the file is not valid UTF-8 text",
            _ => "",
        };
        let text = err.to_string();
        // "No such file or directory (os error 2)": the number helps nobody.
        let text = match text.find(" (os error") {
            Some(k) => &text[..k],
            None => &text,
        };
        CliError::input(place, format!("{doing}: {}", lower_first(text)), hint)
    }
}

fn lower_first(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_lowercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

/// Writes `s` with control characters escaped (`\r`, `\u{1b}`), so that text quoted from the
/// input can never break the one-line message.
fn write_one_line(f: &mut fmt::Formatter<'_>, s: &str) -> fmt::Result {
    if !s.chars().any(char::is_control) {
        return f.write_str(s);
    }
    for c in s.chars() {
        if c.is_control() {
            write!(f, "{}", c.escape_default())?;
        } else {
            write!(f, "{c}")?;
        }
    }
    Ok(())
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if !self.place.is_empty() {
            write_one_line(f, &self.place)?;
            f.write_str(": ")?;
        }
        write_one_line(f, &self.what)?;
        if !self.hint.is_empty() {
            f.write_str(" — ")?;
            write_one_line(f, &self.hint)?;
        }
        Ok(())
    }
}

impl std::error::Error for CliError {}

/// Result alias for the CLI.
pub type Result<T> = std::result::Result<T, CliError>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_is_one_line_with_place_and_hint() {
        let e = CliError::input(
            "points.txt:14",
            "cannot parse \"1.2.3\" as a number",
            "fix the line or remove it",
        );
        assert_eq!(
            e.to_string(),
            "points.txt:14: cannot parse \"1.2.3\" as a number — fix the line or remove it"
        );
        assert_eq!(e.exit_code(), 1);
        // Text quoted from the input cannot break the line.
        let e = CliError::input("a.pcd:3", "unknown header line \"HEI\rHT\n\"", "");
        assert_eq!(
            e.to_string(),
            "a.pcd:3: unknown header line \"HEI\\rHT\\n\""
        );
        let u = CliError::usage("--facets needs --3d", "");
        assert_eq!(u.to_string(), "--facets needs --3d");
        assert_eq!(u.exit_code(), 2);
    }
}
