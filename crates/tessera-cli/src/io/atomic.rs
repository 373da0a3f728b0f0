//! Output files appear complete or not at all: the writer fills a temporary file in the same
//! directory, flushes and fsyncs it, then renames it over the destination. On any error the
//! temporary file is removed and the destination is left as it was.

use crate::error::{CliError, Result};
use std::fs::{self, File, OpenOptions};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU32, Ordering};

static COUNTER: AtomicU32 = AtomicU32::new(0);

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

/// Writes `dest` atomically with `write`.
///
/// # Errors
/// Any failure creating, writing, syncing or renaming, naming `dest`; the destination is then
/// untouched and no temporary file remains.
pub fn write_file(dest: &Path, write: impl FnOnce(&mut dyn Write) -> io::Result<()>) -> Result<()> {
    let place = dest.display().to_string();
    let tmp = temp_path(dest);
    let file = OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&tmp)
        .map_err(|e| CliError::io(&place, "cannot create the output file", &e))?;
    let result = (|| -> io::Result<()> {
        let mut w = BufWriter::with_capacity(1 << 16, file);
        write(&mut w)?;
        let file: File = w.into_inner().map_err(|e| e.into_error())?;
        file.sync_all()?;
        drop(file);
        fs::rename(&tmp, dest)
    })();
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
            let _ = fs::remove_file(&tmp);
            Err(CliError::io(&place, "cannot write the output file", &e))
        }
    }
}

/// Writes to standard output; a closed pipe (`tessera ... | head`) is not an error.
///
/// # Errors
/// Any other write failure.
pub fn write_stdout(write: impl FnOnce(&mut dyn Write) -> io::Result<()>) -> Result<()> {
    let stdout = io::stdout();
    let mut w = BufWriter::with_capacity(1 << 16, stdout.lock());
    match write(&mut w).and_then(|()| w.flush()) {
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
            w.write_all(b"partial")?;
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
