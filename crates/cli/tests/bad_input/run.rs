//! The runner of the corpus: a case, the child process under a memory cap and a
//! time limit in a fresh directory, and the verdict.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// How long a child may run before it is killed (and the case fails).
const TIME_LIMIT: Duration = Duration::from_secs(20);

/// What a case expects of the command.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Expect {
    /// Exit code 2, one `error:` line holding every needle, no file left behind.
    Refused,
    /// Exit code 0 (output files allowed).
    Succeeds,
    /// The value is taken as a value: success, or a one-line validation error that
    /// is not clap's "unexpected argument".
    Validated,
}

/// One bad input: the command line, the input files to create first, the texts
/// the error must hold (`a|b`: either), and what is expected.
pub struct Case {
    /// Arguments after `cohesion`.
    pub args: &'static [&'static str],
    /// Input files (name, contents) written to the directory before the run.
    pub files: &'static [(&'static str, &'static [u8])],
    /// Texts the error line must contain.
    pub needles: &'static [&'static str],
    /// The expected outcome.
    pub expect: Expect,
}

/// A command line to refuse, with the texts its error must hold.
pub const fn bad(args: &'static [&'static str], needles: &'static [&'static str]) -> Case {
    with(args, &[], needles)
}

/// A command line with input files, to refuse.
pub const fn with(
    args: &'static [&'static str],
    files: &'static [(&'static str, &'static [u8])],
    needles: &'static [&'static str],
) -> Case {
    Case {
        args,
        files,
        needles,
        expect: Expect::Refused,
    }
}

/// A command line (with input files) that must succeed.
pub const fn good(
    args: &'static [&'static str],
    files: &'static [(&'static str, &'static [u8])],
) -> Case {
    Case {
        args,
        files,
        needles: &[],
        expect: Expect::Succeeds,
    }
}

/// A command line whose value must be taken as a value, then validated.
pub const fn validated(args: &'static [&'static str]) -> Case {
    Case {
        args,
        files: &[],
        needles: &[],
        expect: Expect::Validated,
    }
}

/// What a child did.
struct Run {
    /// Its exit code (`None`: killed by a signal).
    code: Option<i32>,
    /// Its standard error.
    stderr: String,
}

/// Runs `case` in a fresh directory numbered `index`: `Err` describes a failure.
pub fn check(index: usize, case: &Case) -> Result<(), String> {
    let dir = std::env::temp_dir().join(format!("cohesion-bad-{}-{index}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    for (name, bytes) in case.files {
        std::fs::write(dir.join(name), bytes).map_err(|e| e.to_string())?;
    }
    let result = run(&dir, case.args).and_then(|r| verdict(case, &r, &dir));
    let _ = std::fs::remove_dir_all(&dir);
    result
}

/// Runs `cohesion args` in `dir` under `ulimit -v` and [`TIME_LIMIT`].
fn run(dir: &Path, args: &[&str]) -> Result<Run, String> {
    let mut child = Command::new("sh")
        .arg("-c")
        .arg(r#"ulimit -v 4000000; exec "$0" "$@""#)
        .arg(env!("CARGO_BIN_EXE_cohesion"))
        .args(args)
        .current_dir(dir)
        .env("COHESION_PROGRESS_SECONDS", "3600")
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot run: {e}"))?;
    let mut pipe = child.stderr.take().expect("piped stderr");
    let reader = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = pipe.by_ref().take(1 << 20).read_to_end(&mut s);
        String::from_utf8_lossy(&s).into_owned()
    });
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().map_err(|e| e.to_string())? {
            break s;
        }
        if start.elapsed() > TIME_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("still running after {TIME_LIMIT:?}: killed"));
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let stderr = reader.join().unwrap_or_default();
    Ok(Run {
        code: status.code(),
        stderr,
    })
}

/// The verdict on `run` of `case` in `dir`.
fn verdict(case: &Case, run: &Run, dir: &Path) -> Result<(), String> {
    let say = |what: String| Err(format!("{what}; stderr: {:?}", cut(&run.stderr)));
    if run.stderr.contains("panicked") {
        return say("panicked".into());
    }
    match (case.expect, run.code) {
        (Expect::Succeeds | Expect::Validated, Some(0)) => return Ok(()),
        (Expect::Succeeds, c) => return say(format!("exit code {c:?}, expected 0")),
        (_, Some(2)) => {}
        (_, c) => return say(format!("exit code {c:?}, expected 2")),
    }
    let lines: Vec<&str> = run.stderr.lines().collect();
    if lines.len() != 1 || !lines[0].starts_with("error:") {
        return say(format!(
            "{} stderr lines, expected one `error:` line",
            lines.len()
        ));
    }
    if case.expect == Expect::Validated && lines[0].contains("unexpected argument") {
        return say("the value was taken for an argument".into());
    }
    for needle in case.needles {
        if !needle.split('|').any(|n| lines[0].contains(n)) {
            return say(format!("the error does not contain {needle:?}"));
        }
    }
    let left = leftovers(case, dir);
    if !left.is_empty() {
        return say(format!("left behind {left:?}"));
    }
    Ok(())
}

/// The entries of `dir` that are not the case's input files.
fn leftovers(case: &Case, dir: &Path) -> Vec<PathBuf> {
    let inputs: Vec<&str> = case.files.iter().map(|(n, _)| *n).collect();
    std::fs::read_dir(dir)
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .filter(|e| !inputs.iter().any(|n| e.file_name() == *n))
                .map(|e| e.file_name().into())
                .collect()
        })
        .unwrap_or_default()
}

/// The first line of `s` (cut to 300 characters), and how many lines follow.
fn cut(s: &str) -> String {
    let first: String = s.lines().next().unwrap_or("").chars().take(300).collect();
    match s.lines().count() {
        0 | 1 => first,
        n => format!("{first} [+{} lines]", n - 1),
    }
}
