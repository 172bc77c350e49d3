//! Writing one output: to standard output, to a stream in place, or to a temporary
//! file beside a regular file's path that is flushed, synced and renamed onto it
//! (removed on any error, so no half-written file or temporary is left).

use std::fs::{File, OpenOptions};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use anyhow::Result;

use super::outputs;
use super::target::{Target, resolve};

/// The name of `path` in messages (`standard output` for `-`).
pub fn shown(path: &Path) -> String {
    if super::target::is_stdout_name(path) {
        "standard output".into()
    } else {
        path.display().to_string()
    }
}

/// `cannot write PATH: REASON`.
pub fn failure(path: &Path, e: impl std::fmt::Display) -> anyhow::Error {
    anyhow::anyhow!("cannot write {}: {e}", shown(path))
}

/// Writes the output `path` with `body` (see the module rules of [`crate::files`]).
pub fn write_with(path: &Path, body: impl FnOnce(&mut dyn Write) -> io::Result<()>) -> Result<()> {
    let target = resolve(path).map_err(|e| failure(path, e))?;
    let done = match target {
        Target::Stdout => {
            outputs::note_stdout();
            stream(io::stdout().lock(), body)
        }
        Target::Stderr => stream(io::stderr().lock(), body),
        Target::Stream(p) => OpenOptions::new()
            .write(true)
            .open(p)
            .and_then(|f| stream(BufWriter::new(f), body)),
        Target::Replace(dest) => return replace(path, &dest, body),
    };
    done.map_err(|e| failure(path, e))
}

fn stream(
    mut w: impl Write,
    body: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> io::Result<()> {
    body(&mut w)?;
    w.flush()
}

/// A temporary file, removed when dropped unless renamed.
struct Temp {
    path: PathBuf,
    file: Option<File>,
}

impl Temp {
    /// A new temporary `.NAME.PID[.K].tmp` in the directory of `dest`.
    fn beside(dest: &Path) -> io::Result<Temp> {
        let name = dest
            .file_name()
            .ok_or_else(|| io::Error::other("no file name"))?;
        let dir = dest.parent().unwrap_or(Path::new(""));
        let mut last = None;
        for k in 0..16 {
            let mut n = std::ffi::OsString::from(".");
            n.push(name);
            n.push(format!(".{}", std::process::id()));
            if k > 0 {
                n.push(format!(".{k}"));
            }
            n.push(".tmp");
            let path = dir.join(n);
            match OpenOptions::new().write(true).create_new(true).open(&path) {
                Ok(f) => {
                    return Ok(Temp {
                        path,
                        file: Some(f),
                    });
                }
                Err(e) if e.kind() == io::ErrorKind::AlreadyExists => last = Some(e),
                Err(e) => return Err(e),
            }
        }
        Err(last.unwrap_or_else(|| io::Error::other("no temporary name")))
    }
}

impl Drop for Temp {
    fn drop(&mut self) {
        if self.file.take().is_some() {
            let _ = std::fs::remove_file(&self.path);
        }
    }
}

/// Writes `dest` (the resolved `path`) through a temporary and a rename.
fn replace(
    path: &Path,
    dest: &Path,
    body: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<()> {
    let old = std::fs::metadata(dest).ok();
    let mut tmp = Temp::beside(dest).map_err(|e| failure(path, e))?;
    let file = tmp.file.as_ref().expect("a fresh temporary is open");
    let written = stream(BufWriter::new(file), body)
        .and_then(|()| file.sync_all())
        .and_then(|()| match &old {
            Some(m) => file.set_permissions(m.permissions()),
            None => Ok(()),
        });
    written
        .and_then(|()| std::fs::rename(&tmp.path, dest))
        .map_err(|e| failure(path, e))?;
    tmp.file = None; // renamed: nothing to remove
    if old.is_none() {
        outputs::note_created(dest);
    }
    Ok(())
}

/// The file a temporary `.NAME.PID[.K].tmp` written here stands for (`NAME`), or
/// `None` for any other name.
pub fn temporary_of(name: &str) -> Option<&str> {
    let stem = name.strip_prefix('.')?.strip_suffix(".tmp")?;
    let number = |p: &str| !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit());
    let (rest, last) = stem.rsplit_once('.')?;
    if !number(last) {
        return None;
    }
    // `.NAME.PID.K.tmp`: a second number before the last one is the PID.
    let inner = match rest.rsplit_once('.') {
        Some((inner, pid)) if number(pid) && !inner.is_empty() => inner,
        _ => rest,
    };
    (!inner.is_empty()).then_some(inner)
}

/// Removes the temporaries that a killed process left in `dir` for the files
/// `ours` accepts (by name); the number removed. Other files are never touched.
pub fn remove_temporaries(dir: &Path, ours: impl Fn(&str) -> bool) -> io::Result<usize> {
    let mut removed = 0;
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Ok(0);
    };
    for e in entries.flatten() {
        let name = e.file_name();
        let of = name.to_str().and_then(temporary_of);
        if of.is_some_and(&ours) && e.file_type()?.is_file() {
            std::fs::remove_file(e.path())?;
            removed += 1;
        }
    }
    Ok(removed)
}
