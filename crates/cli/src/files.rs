//! Writing output files: every file the CLI writes goes through here. The rules
//! (`docs/cli.md`, "Output files"):
//!
//! * `-` is standard output (for the outputs written here: CSV, JSON, Markdown);
//!   `/dev/stdout`, `/dev/stderr`, `/dev/fd/1|2` and `/proc/self/fd/1|2` are the
//!   process's own streams.
//! * A regular file, or a path where nothing exists, is written to a temporary
//!   `.NAME.PID.tmp` in the same directory, flushed, synced and renamed onto the
//!   path: a reader sees the old file or the whole new one, never a part. On any
//!   error the temporary is removed and the old file (if any) is untouched.
//! * A symbolic link is followed, never replaced: the file it finally points to is
//!   written as above (a dangling link's target is created), so the link stays.
//! * A FIFO, a device or a socket (or a link under `/proc`) is a stream: opened and
//!   written in place, never created, truncated or renamed over.
//! * Every error names the file: `cannot write PATH: REASON`.
//! * Files and directories created under an [`Outputs`] guard are removed when the
//!   command fails ([`transaction`]), except those exempted by [`keep`].
//! * A plot path must end in `.svg` ([`svg_path`], checked when the flags are parsed).

mod outputs;
mod target;
mod write;

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

pub use outputs::{Outputs, create_dir_all, keep, note_created, stdout_used, transaction};
pub use target::{Target, is_stdout_name, resolve};
pub use write::{failure, remove_temporaries, shown, temporary_of, write_with};

/// Writes `text` to `path` (see the module rules).
pub fn write_text(path: &Path, text: &str) -> Result<()> {
    write_with(path, |w| w.write_all(text.as_bytes()))
}

/// Writes an SVG document drawn by `cohesion-plot` to `path`.
pub fn write_svg(path: &Path, svg: cohesion_plot::Result<String>) -> Result<()> {
    let svg = svg.with_context(|| format!("cannot draw {}", path.display()))?;
    write_text(path, &svg)
}

/// The clap value parser of plot paths (`--plot`): the name must end in `.svg`
/// (the plots are SVG documents; any case).
pub fn svg_path(s: &str) -> Result<PathBuf, String> {
    let p = PathBuf::from(s);
    match p.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("svg") => Ok(p),
        _ => Err("a plot is an SVG document: the file name must end in .svg".into()),
    }
}

/// Refuses, for an output that needs files beside it (a sweep's CSV, with its
/// sidecar and partial files), anything but a regular file's name: `-`, the
/// standard streams, FIFOs and devices.
pub fn regular_file(flag: &str, path: &Path, why: &str) -> Result<()> {
    match resolve(path) {
        Ok(Target::Replace(_)) => Ok(()),
        Ok(_) => anyhow::bail!(
            "{flag} {}: {why}; give a regular file's name",
            path.display()
        ),
        Err(e) => Err(failure(path, e)),
    }
}

/// Refuses, before any work, an output path whose directory does not exist (a plot
/// written after a long computation, say).
pub fn parent_exists(flag: &str, path: &Path) -> Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => return Ok(()),
    };
    if !dir.is_dir() {
        anyhow::bail!(
            "{flag} {}: the directory {} does not exist",
            path.display(),
            dir.display()
        );
    }
    Ok(())
}

/// Refuses, before any work, two outputs on standard output: `-` for more than one
/// of `outs`, or `-` with `--json` (`json`), whose document goes to stdout too.
pub fn one_stdout(outs: &[Option<&Path>], json: bool) -> Result<()> {
    let n = outs.iter().flatten().filter(|p| is_stdout_name(p)).count();
    if n + usize::from(json && n > 0) > 1 {
        anyhow::bail!(
            "only one output can go to standard output (-): give the others a file name (or drop --json)"
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn temporaries_are_recognised_by_their_name() {
        assert_eq!(
            temporary_of(".t000004.000.csv.31965.tmp"),
            Some("t000004.000.csv")
        );
        assert_eq!(temporary_of(".metrics.csv.12.3.tmp"), Some("metrics.csv"));
        assert_eq!(temporary_of("t000004.000.csv"), None);
        assert_eq!(temporary_of(".notes.tmp"), None);
        assert_eq!(temporary_of(".12.tmp"), None);
    }

    #[test]
    fn plot_paths_end_in_svg() {
        assert!(svg_path("a/b.svg").is_ok());
        assert!(svg_path("B.SVG").is_ok());
        assert!(svg_path("x.png").is_err());
        assert!(svg_path("svg").is_err());
        assert!(svg_path("-").is_err());
    }

    #[test]
    fn one_output_on_stdout() {
        let dash = Some(Path::new("-"));
        assert!(one_stdout(&[dash, None], false).is_ok());
        assert!(one_stdout(&[dash, None], true).is_err());
        assert!(one_stdout(&[dash, dash], false).is_err());
        assert!(one_stdout(&[Some(Path::new("a.csv"))], true).is_ok());
    }
}
