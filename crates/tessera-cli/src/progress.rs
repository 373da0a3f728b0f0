//! A progress bar on standard error, only when it is a terminal and `--quiet` is off, and only
//! once the work has taken more than a second (short runs stay silent; pipes never see it).

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::cell::RefCell;
use std::io::{IsTerminal, Read};
use std::time::{Duration, Instant};

/// Progress reporting for reading a (possibly big) input.
pub struct Progress {
    state: Option<RefCell<State>>,
}

struct State {
    start: Instant,
    total: Option<u64>,
    label: String,
    bar: Option<ProgressBar>,
}

impl Progress {
    /// A reporter for `label` over `total` bytes (unknown for stdin); silent when `quiet` or
    /// when standard error is not a terminal.
    pub fn new(label: &str, total: Option<u64>, quiet: bool) -> Self {
        let enabled = !quiet && std::io::stderr().is_terminal();
        Progress {
            state: enabled.then(|| {
                RefCell::new(State {
                    start: Instant::now(),
                    total,
                    label: label.to_string(),
                    bar: None,
                })
            }),
        }
    }

    /// A reporter that never draws.
    pub fn hidden() -> Self {
        Progress { state: None }
    }

    /// Reports that `done` bytes have been consumed.
    pub fn set(&self, done: u64) {
        let Some(state) = &self.state else { return };
        let mut s = state.borrow_mut();
        if s.bar.is_none() {
            if s.start.elapsed() < Duration::from_secs(1) {
                return;
            }
            let bar = match s.total {
                Some(t) => ProgressBar::with_draw_target(Some(t), ProgressDrawTarget::stderr()),
                None => ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr()),
            };
            // The bar appears a second into the work, so indicatif's own rate and eta (measured
            // from the bar's creation) would be wrong: show amounts only.
            let template = if s.total.is_some() {
                "{msg} [{bar:30}] {bytes}/{total_bytes} {percent}%"
            } else {
                "{msg} {bytes}"
            };
            if let Ok(style) = ProgressStyle::with_template(template) {
                bar.set_style(style.progress_chars("=> "));
            }
            bar.set_message(format!("reading {}", s.label));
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
