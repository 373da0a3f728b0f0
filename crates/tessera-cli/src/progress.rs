//! Progress on standard error for the phases that can take more than a second: reading
//! (bytes of the input), computing (a spinner with the phase's name) and writing (bytes
//! written). Only when standard error is a terminal and `--quiet` is off, and only once a
//! phase has lasted about a second: short runs stay silent and pipes never see a bar.
//!
//! The delay can be changed with the environment variable `TESSERA_PROGRESS_AFTER_MS`
//! (milliseconds; the tests set it to 0 to see the bars on a pseudo-terminal).

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::cell::RefCell;
use std::io::{IsTerminal, Read};
use std::sync::mpsc::{self, RecvTimeoutError};
use std::time::{Duration, Instant};

/// How long a phase runs before its bar appears.
fn delay() -> Duration {
    let ms = std::env::var("TESSERA_PROGRESS_AFTER_MS")
        .ok()
        .and_then(|v| v.trim().parse::<u64>().ok())
        .unwrap_or(1000);
    Duration::from_millis(ms)
}

/// Whether bars may be drawn at all: a terminal on standard error and no `--quiet`.
fn shown(quiet: bool) -> bool {
    !quiet && std::io::stderr().is_terminal()
}

/// Progress of a phase measured in bytes (reading the input, writing the output).
pub struct Progress {
    state: Option<RefCell<State>>,
}

struct State {
    start: Instant,
    delay: Duration,
    total: Option<u64>,
    message: String,
    bar: Option<ProgressBar>,
}

impl Progress {
    /// A reporter for reading `label` over `total` bytes (unknown for stdin); silent when
    /// `quiet` or when standard error is not a terminal.
    pub fn new(label: &str, total: Option<u64>, quiet: bool) -> Self {
        Self::bytes(&format!("reading {label}"), total, quiet)
    }

    /// A reporter for writing `label` (the size is not known in advance).
    pub fn writing(label: &str, quiet: bool) -> Self {
        Self::bytes(&format!("writing {label}"), None, quiet)
    }

    /// A byte-count reporter shown as `message`, over `total` bytes when known.
    pub fn bytes(message: &str, total: Option<u64>, quiet: bool) -> Self {
        Progress {
            state: shown(quiet).then(|| {
                RefCell::new(State {
                    start: Instant::now(),
                    delay: delay(),
                    total,
                    message: message.to_string(),
                    bar: None,
                })
            }),
        }
    }

    /// A reporter that never draws.
    pub fn hidden() -> Self {
        Progress { state: None }
    }

    /// Reports that `done` bytes have been consumed (or produced).
    pub fn set(&self, done: u64) {
        let Some(state) = &self.state else { return };
        let mut s = state.borrow_mut();
        if s.bar.is_none() {
            if s.start.elapsed() < s.delay {
                return;
            }
            let bar = ProgressBar::with_draw_target(s.total, ProgressDrawTarget::stderr())
                .with_elapsed(s.start.elapsed());
            // indicatif measures the rate from the bar's creation, a second into the work, so
            // its rate and eta would be wrong: show amounts and the elapsed time only.
            let template = if s.total.is_some() {
                "{msg} [{bar:30}] {bytes}/{total_bytes} {percent}% ({elapsed})"
            } else {
                "{msg} {bytes} ({elapsed})"
            };
            if let Ok(style) = ProgressStyle::with_template(template) {
                bar.set_style(style.progress_chars("=> "));
            }
            bar.set_message(s.message.clone());
            s.bar = Some(bar);
        }
        if let Some(bar) = &s.bar {
            bar.set_position(done);
        }
    }

    /// Removes the bar (if one was drawn).
    pub fn finish(&self) {
        if let Some(state) = &self.state {
            if let Some(bar) = state.borrow_mut().bar.take() {
                bar.finish_and_clear();
            }
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        // An error mid-phase must not leave a bar drawn over the error line.
        self.finish();
    }
}

/// Runs `work` (a library call) on this thread while a helper thread shows a spinner named
/// `label` ("triangulating 1000000 points") once it has lasted about a second. Silent when
/// `quiet` or when standard error is not a terminal; the spinner is cleared before this
/// returns, so notes and errors printed next start on a clean line.
pub fn phase<T>(quiet: bool, label: &str, work: impl FnOnce() -> T) -> T {
    if !shown(quiet) {
        return work();
    }
    let wait = delay();
    let start = Instant::now();
    std::thread::scope(|scope| {
        let (done, finished) = mpsc::channel::<()>();
        scope.spawn(move || {
            // The work ending drops `done`: the receive then fails with Disconnected.
            if finished.recv_timeout(wait) != Err(RecvTimeoutError::Timeout) {
                return;
            }
            let spinner = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr())
                .with_elapsed(start.elapsed());
            if let Ok(style) = ProgressStyle::with_template("{spinner} {msg} ({elapsed})") {
                spinner.set_style(style);
            }
            spinner.set_message(label.to_string());
            spinner.enable_steady_tick(Duration::from_millis(120));
            let _ = finished.recv();
            spinner.finish_and_clear();
        });
        let out = work();
        drop(done);
        out
    })
}

/// A reader that reports the bytes read so far to a [`Progress`] every few megabytes.
pub struct Counting<'p, R> {
    inner: R,
    done: u64,
    next_report: u64,
    progress: &'p Progress,
}

const REPORT_EVERY: u64 = 4 << 20;

impl<'p, R: Read> Counting<'p, R> {
    /// Wraps `inner`.
    pub fn new(inner: R, progress: &'p Progress) -> Self {
        Counting {
            inner,
            done: 0,
            next_report: REPORT_EVERY,
            progress,
        }
    }
}

impl<R: Read> Read for Counting<'_, R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.done += n as u64;
        if self.done >= self.next_report {
            self.next_report = self.done + REPORT_EVERY;
            self.progress.set(self.done);
        }
        Ok(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quiet_phases_run_the_work_and_draw_nothing() {
        // `quiet` (and, under `cargo test`, a captured standard error) means no thread.
        assert_eq!(phase(true, "adding", || 2 + 2), 4);
        let p = Progress::writing("x.json", true);
        p.set(1 << 30);
        assert!(p.state.is_none());
        let mut r = Counting::new(&[7u8; 10][..], &p);
        let mut buf = Vec::new();
        assert_eq!(r.read_to_end(&mut buf).unwrap(), 10);
    }
}
