//! Where every output goes: a [`Sink`], one buffered writer over a file or standard output,
//! counting the bytes for the progress bar.
//!
//! Output files appear complete or not at all: the writer fills a temporary file in the same
//! directory, flushes and fsyncs it, then renames it over the destination. On any error the
//! temporary file is removed and the destination is left as it was.

use crate::error::{CliError, Result};
use crate::progress::Progress;
use std::fs::{self, File, OpenOptions};
use std::io::{self, BufWriter, IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU32, Ordering};

static COUNTER: AtomicU32 = AtomicU32::new(0);

/// The buffer between the writers and the file: the writers issue many small writes (a
/// number, a comma), which stay in memory until 256 KiB have gathered.
const BUFFER: usize = 256 << 10;

/// The writer every command writes its result into: a buffer in front of the file or
/// standard output. A concrete type (not `dyn Write`), so that the writers' many small
/// writes inline into a copy into the buffer.
pub type Sink<'p> = BufWriter<Target<'p>>;

/// The destination under a [`Sink`]'s buffer; counts what passes for the progress bar.
pub struct Target<'p> {
    place: Place,
    written: u64,
    progress: &'p Progress,
}

enum Place {
    File(File),
    Stdout(io::StdoutLock<'static>),
}

#[cfg(test)]
impl Target<'_> {
    /// Bytes written so far.
    pub fn written(&self) -> u64 {
        self.written
    }
}

impl Write for Target<'_> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let n = match &mut self.place {
            Place::File(f) => f.write(buf)?,
            Place::Stdout(s) => s.write(buf)?,
        };
        self.written += n as u64;
        self.progress.set(self.written);
        Ok(n)
    }

    fn flush(&mut self) -> io::Result<()> {
        match &mut self.place {
            Place::File(f) => f.flush(),
            Place::Stdout(s) => s.flush(),
        }
    }
}

fn temp_path(dest: &Path) -> PathBuf {
    let dir = dest.parent().filter(|d| !d.as_os_str().is_empty());
    let file = dest
        .file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_else(|| "output".into());
    let unique = format!(
        ".{file}.tessera-{}-{}.tmp",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    );
    match dir {
        Some(d) => d.join(unique),
        None => PathBuf::from(unique),
    }
}

/// Writes `dest` atomically with `write`, without a progress bar (small files).
///
/// # Errors
/// Any failure creating, writing, syncing or renaming, naming `dest`; the destination is then
/// untouched and no temporary file remains.
pub fn write_file(dest: &Path, write: impl FnOnce(&mut Sink<'_>) -> io::Result<()>) -> Result<()> {
    write_file_with(dest, &Progress::hidden(), write)
}

/// Writes `dest` atomically with `write`, reporting the bytes written to `progress`.
///
/// # Errors
/// As [`write_file`].
pub fn write_file_with(
    dest: &Path,
    progress: &Progress,
    write: impl FnOnce(&mut Sink<'_>) -> io::Result<()>,
) -> Result<()> {
    let place = dest.display().to_string();
    let tmp = temp_path(dest);
    let file = OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&tmp)
        .map_err(|e| CliError::io(&place, "cannot create the output file", &e))?;
    let mut w = BufWriter::with_capacity(
        BUFFER,
        Target {
            place: Place::File(file),
            written: 0,
            progress,
        },
    );
    let result = write(&mut w).and_then(|()| {
        let target = w.into_inner().map_err(|e| e.into_error())?;
        let Place::File(file) = target.place else {
            return Err(io::Error::other(
                "the output is not the file that was opened",
            ));
        };
        file.sync_all()?;
        drop(file);
        fs::rename(&tmp, dest)
    });
    progress.finish();
    match result {
        Ok(()) => {
            // Persist the rename itself; a failure here cannot un-write the file, so it is
            // not reported.
            if let Some(dir) = dest.parent().filter(|d| !d.as_os_str().is_empty()) {
                if let Ok(d) = File::open(dir) {
                    let _ = d.sync_all();
                }
            }
            Ok(())
        }
        Err(e) => {
            // The writer (and its file handle) is gone by now: `into_inner` took it, or the
            // closure's error dropped it above without a retry.
            let _ = fs::remove_file(&tmp);
            Err(CliError::io(&place, "cannot write the output file", &e))
        }
    }
}

/// Writes to standard output; a closed pipe (`tessera ... | head`) is not an error. A
/// progress bar (unless `quiet`) only when standard output is not the terminal itself.
///
/// # Errors
/// Any other write failure.
pub fn write_stdout(
    quiet: bool,
    write: impl FnOnce(&mut Sink<'_>) -> io::Result<()>,
) -> Result<()> {
    let stdout = io::stdout();
    let quiet = quiet || stdout.is_terminal();
    let progress = Progress::writing("<stdout>", quiet);
    let mut w = BufWriter::with_capacity(
        BUFFER,
        Target {
            place: Place::Stdout(stdout.lock()),
            written: 0,
            progress: &progress,
        },
    );
    let result = write(&mut w).and_then(|()| w.flush());
    progress.finish();
    match result {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(CliError::io("<stdout>", "cannot write", &e)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp_dir(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("tessera-atomic-{tag}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn success_replaces_and_failure_leaves_nothing() {
        let d = temp_dir("a");
        let dest = d.join("out.json");
        write_file(&dest, |w| w.write_all(b"one")).unwrap();
        assert_eq!(fs::read(&dest).unwrap(), b"one");
        let err = write_file(&dest, |w| {
            // More than the buffer, so that part of it reached the temporary file.
            w.write_all(&vec![b'x'; 3 * BUFFER])?;
            assert!(w.get_ref().written() >= BUFFER as u64);
            Err(io::Error::other("disk full"))
        })
        .unwrap_err();
        assert!(
            err.to_string().contains("cannot write the output file"),
            "{err}"
        );
        assert_eq!(fs::read(&dest).unwrap(), b"one", "old content kept");
        let names: Vec<_> = fs::read_dir(&d)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 1, "no temporary file left: {names:?}");
        let err = write_file(&d.join("missing/dir/x.json"), |w| w.write_all(b"x")).unwrap_err();
        assert!(
            err.to_string().contains("cannot create the output file"),
            "{err}"
        );
        fs::remove_dir_all(&d).unwrap();
    }
}
