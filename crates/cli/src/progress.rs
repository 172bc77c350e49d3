//! Progress on stderr for long runs: an indicatif bar on a terminal, and where
//! stderr is not a terminal (a cluster job's log, a pipe) one plain line every
//! `COHESION_PROGRESS_SECONDS` seconds (default 60; 0 turns the lines off):
//!
//! ```text
//! progress: 4100/10201 configurations (40.2 %), 57.0/s, 1m 12s elapsed, about 1m 47s left
//! ```

use std::io::IsTerminal;
use std::time::{Duration, Instant};

use cohesion_studies::Progress;
use indicatif::{ProgressBar, ProgressStyle};

/// The seconds between two progress lines off a terminal, by default.
const DEFAULT_SECONDS: u64 = 60;

/// A progress bar drawn with `template` (indicatif's syntax) on a terminal; off a
/// terminal, progress lines counting `what` (e.g. `configurations`).
pub fn bar(template: &str, what: &str) -> ProgressBar {
    let bar = ProgressBar::new(0);
    bar.set_style(ProgressStyle::with_template(template).expect("a valid template"));
    if !std::io::stderr().is_terminal()
        && let Some(every) = interval()
    {
        log_lines(&bar, what.to_string(), every);
    }
    bar
}

/// A bar as the studies' [`Progress`] observer (a sweep's points, a school's metrics
/// rows), which also reports a stop asked by SIGTERM or SIGINT ([`crate::interrupt`]).
pub struct Bar(pub ProgressBar);

impl Bar {
    /// A bar counting `what` (e.g. `configurations`), with rate and time left.
    pub fn counting(what: &str) -> Bar {
        Bar(bar(
            &format!("{{bar:40}} {{pos}}/{{len}} {what}, {{per_sec}}, {{eta}} left"),
            what,
        ))
    }
}

impl Progress for Bar {
    /// The bar counts the items still to do.
    fn start(&self, total: usize, done: usize) {
        self.0.set_length(total.saturating_sub(done) as u64);
        self.0.reset();
    }
    fn advance(&self, n: usize) {
        self.0.inc(n as u64);
    }
    fn finish(&self) {
        self.0.finish_and_clear();
    }
    fn cancelled(&self) -> bool {
        crate::interrupt::requested()
    }
    fn cancel_flag(&self) -> Option<std::sync::Arc<std::sync::atomic::AtomicBool>> {
        Some(crate::interrupt::flag())
    }
}

fn interval() -> Option<Duration> {
    let seconds = std::env::var("COHESION_PROGRESS_SECONDS")
        .ok()
        .and_then(|s| s.trim().parse::<f64>().ok())
        .filter(|s| s.is_finite() && *s >= 0.0)
        .unwrap_or(DEFAULT_SECONDS as f64);
    // At most a day: an interval beyond it is the same as none in a log.
    (seconds > 0.0).then(|| Duration::from_secs_f64(seconds.min(86_400.0)))
}

/// Prints a line every `every` until the bar finishes or is dropped.
fn log_lines(bar: &ProgressBar, what: String, every: Duration) {
    let weak = bar.downgrade();
    let started = Instant::now();
    std::thread::spawn(move || {
        let mut next = started + every;
        loop {
            std::thread::sleep(Duration::from_millis(100).min(every));
            let Some(bar) = weak.upgrade() else { return };
            if bar.is_finished() {
                return;
            }
            if Instant::now() >= next {
                eprintln!("{}", line(&bar, &what, started.elapsed()));
                next = Instant::now() + every;
            }
        }
    });
}

/// One progress line.
fn line(bar: &ProgressBar, what: &str, elapsed: Duration) -> String {
    let pos = bar.position();
    let len = bar.length().unwrap_or(0);
    let mut text = format!("progress: {pos}/{len} {what}");
    if len > 0 {
        let share = (pos as f64 / len as f64).min(1.0);
        text += &format!(" ({:.1} %)", 100.0 * share);
        text += &rate(pos, elapsed);
        text += &format!(", {} elapsed", clock(elapsed));
        if pos > 0 {
            let left = elapsed.as_secs_f64() * (1.0 - share) / share;
            if let Ok(left) = Duration::try_from_secs_f64(left) {
                text += &format!(", about {} left", clock(left));
            }
        }
    } else {
        text += &rate(pos, elapsed);
        text += &format!(", {} elapsed", clock(elapsed));
    }
    let message = bar.message();
    if !message.is_empty() {
        text += &format!(" [{message}]");
    }
    text
}

/// `, 57.0/s` (or `/min`, `/h` for slow runs: at least 0.1 of the unit), or nothing
/// before any time has passed.
fn rate(pos: u64, elapsed: Duration) -> String {
    let seconds = elapsed.as_secs_f64();
    if seconds <= 0.0 {
        return String::new();
    }
    let per_second = pos as f64 / seconds;
    let (value, unit) = [(1.0, "s"), (60.0, "min"), (3600.0, "h")]
        .into_iter()
        .map(|(k, unit)| (per_second * k, unit))
        .find(|(v, _)| *v >= 0.1 || *v == 0.0)
        .unwrap_or((per_second * 3600.0, "h"));
    format!(", {value:.1}/{unit}")
}

/// `1h 02m 03s`, `2m 03s` or `3s`.
fn clock(d: Duration) -> String {
    let s = d.as_secs();
    match (s / 3600, s / 60 % 60, s % 60) {
        (0, 0, sec) => format!("{sec}s"),
        (0, m, sec) => format!("{m}m {sec:02}s"),
        (h, m, sec) => format!("{h}h {m:02}m {sec:02}s"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_counts_and_extrapolates() {
        let bar = ProgressBar::hidden();
        bar.set_length(200);
        bar.set_position(50);
        let l = line(&bar, "points", Duration::from_secs(30));
        // A quarter done in 30 s (50 / 30 = 1.67 per second): three quarters left at
        // the same rate take 90 s.
        assert_eq!(
            l,
            "progress: 50/200 points (25.0 %), 1.7/s, 30s elapsed, about 1m 30s left"
        );
        assert_eq!(clock(Duration::from_secs(3723)), "1h 02m 03s");
        // A position past the length (a last row beyond the estimate) is done.
        bar.set_position(250);
        let l = line(&bar, "points", Duration::from_secs(30));
        assert_eq!(
            l,
            "progress: 250/200 points (100.0 %), 8.3/s, 30s elapsed, about 0s left"
        );
        // Slow runs count per minute, slower ones per hour: 3 in 1 h is 0.05/min.
        bar.set_position(3);
        let l = line(&bar, "rows", Duration::from_secs(3600));
        assert!(l.contains(", 3.0/h, 1h 00m 00s elapsed"), "{l}");
        bar.set_position(12);
        let l = line(&bar, "rows", Duration::from_secs(600));
        assert!(l.contains(", 1.2/min, 10m 00s elapsed"), "{l}");
    }
}
