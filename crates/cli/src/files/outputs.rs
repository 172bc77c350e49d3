//! The outputs transaction: the files (and directories) a command creates are
//! recorded while an [`Outputs`] guard is open, and removed if the guard is dropped
//! without [`Outputs::commit`] (the command failed). Files that existed before are
//! replaced whole or not at all (a rename), so they are never removed; a file
//! meant to survive a failure (a resumable run's state) is exempted by [`keep`].

use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

/// What the open guards recorded, innermost last.
static FRAMES: Mutex<Vec<Vec<Created>>> = Mutex::new(Vec::new());

/// Whether an output was written to standard output.
static STDOUT: AtomicBool = AtomicBool::new(false);

#[derive(Clone, Debug, PartialEq)]
enum Created {
    File(PathBuf),
    Dir(PathBuf),
}

fn frames() -> std::sync::MutexGuard<'static, Vec<Vec<Created>>> {
    FRAMES
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// The guard of a command's outputs (see the module rules).
#[must_use = "dropping the guard removes the outputs created under it"]
#[derive(Debug)]
pub struct Outputs {
    depth: usize,
}

impl Outputs {
    /// Starts recording the outputs created from now on (guards nest).
    pub fn begin() -> Outputs {
        let mut f = frames();
        f.push(Vec::new());
        Outputs { depth: f.len() }
    }

    /// Keeps the outputs: they pass to the enclosing guard, if any.
    pub fn commit(self) {
        let mut f = frames();
        if f.len() >= self.depth {
            let mine: Vec<Created> = f.drain(self.depth - 1..).flatten().collect();
            if let Some(parent) = f.last_mut() {
                parent.extend(mine);
            }
        }
        std::mem::forget(self);
    }
}

impl Drop for Outputs {
    fn drop(&mut self) {
        let mine: Vec<Created> = {
            let mut f = frames();
            if f.len() < self.depth {
                return;
            }
            f.drain(self.depth - 1..).flatten().collect()
        };
        for c in mine.iter().rev() {
            let _ = match c {
                Created::File(p) => std::fs::remove_file(p),
                Created::Dir(p) => std::fs::remove_dir(p), // only if left empty
            };
        }
    }
}

/// Runs `f` under an [`Outputs`] guard: committed if `f` succeeds, rolled back
/// (the files it created removed) if it fails.
pub fn transaction<T>(f: impl FnOnce() -> anyhow::Result<T>) -> anyhow::Result<T> {
    let guard = Outputs::begin();
    let r = f();
    if r.is_ok() {
        guard.commit();
    }
    r
}

fn note(c: Created) {
    if let Some(frame) = frames().last_mut() {
        frame.push(c);
    }
}

/// Records `path` as a file created by the running command.
pub fn note_created(path: &Path) {
    note(Created::File(path.to_path_buf()));
}

/// Exempts `path` from removal on failure (e.g. the partial file a run leaves for
/// `--resume`).
pub fn keep(path: &Path) {
    for frame in frames().iter_mut() {
        frame.retain(|c| c != &Created::File(path.to_path_buf()));
    }
}

/// Creates the directory `dir` and its missing parents, recording those created.
pub fn create_dir_all(dir: &Path) -> anyhow::Result<()> {
    let missing: Vec<&Path> = dir
        .ancestors()
        .take_while(|d| !d.as_os_str().is_empty() && !d.exists())
        .collect();
    std::fs::create_dir_all(dir)
        .map_err(|e| anyhow::anyhow!("cannot create the directory {}: {e}", dir.display()))?;
    for d in missing.into_iter().rev() {
        note(Created::Dir(d.to_path_buf()));
    }
    Ok(())
}

/// Records that an output went to standard output.
pub fn note_stdout() {
    STDOUT.store(true, Ordering::Relaxed);
}

/// Whether an output went to standard output (so a JSON document would mix with it).
pub fn stdout_used() -> bool {
    STDOUT.load(Ordering::Relaxed)
}
