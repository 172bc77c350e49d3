//! Where an output path leads: standard output, a stream written in place (a FIFO,
//! a device, a descriptor link such as `/dev/stdout`), or a regular file (present or
//! not) that is replaced through a temporary and a rename. Symbolic links are
//! followed, never replaced.

use std::io;
use std::path::{Path, PathBuf};

/// Symbolic links followed before giving up (as the kernel's `MAXSYMLINKS`).
const MAX_LINKS: usize = 40;

/// What writing to an output path means.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Target {
    /// The process's standard output (`-`, `/dev/stdout`, `/dev/fd/1`, `/proc/self/fd/1`).
    Stdout,
    /// The process's standard error (`/dev/stderr`, `/dev/fd/2`, `/proc/self/fd/2`).
    Stderr,
    /// A FIFO, a device, a socket or another descriptor link: opened and written in
    /// place (never created, truncated or renamed over).
    Stream(PathBuf),
    /// A regular file, or a path where none exists yet (the final target of any
    /// symbolic links): written to a temporary beside it and renamed onto it.
    Replace(PathBuf),
}

/// `true` for `-`, the name of standard output.
pub fn is_stdout_name(path: &Path) -> bool {
    path.as_os_str() == "-"
}

/// The descriptor a path names directly, if it is one of the usual names.
fn descriptor(path: &Path) -> Option<Target> {
    let s = path.to_str()?;
    match s {
        "/dev/stdout" | "/dev/fd/1" | "/proc/self/fd/1" => Some(Target::Stdout),
        "/dev/stderr" | "/dev/fd/2" | "/proc/self/fd/2" => Some(Target::Stderr),
        _ => None,
    }
}

/// Whether the link `p` is one of the kernel's under `/proc` (also when reached
/// through a linked directory, as `/dev/fd/N`).
fn in_proc(p: &Path) -> bool {
    let parent = p.parent().and_then(|d| d.canonicalize().ok());
    p.starts_with("/proc") || parent.is_some_and(|d| d.starts_with("/proc"))
}

/// Resolves `path` to the [`Target`] written for it.
///
/// Errors: a directory, a link loop, or a path that cannot be inspected.
pub fn resolve(path: &Path) -> io::Result<Target> {
    if is_stdout_name(path) {
        return Ok(Target::Stdout);
    }
    if let Some(t) = descriptor(path) {
        return Ok(t);
    }
    let mut p = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        let meta = match std::fs::symlink_metadata(&p) {
            Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(Target::Replace(p)),
            Err(e) => return Err(e),
            Ok(m) => m,
        };
        let kind = meta.file_type();
        if kind.is_symlink() {
            // Links under /proc are the kernel's (descriptors, `pipe:[…]`): their
            // text is not a path to follow, but opening them reaches the object.
            if in_proc(&p) {
                return Ok(Target::Stream(p));
            }
            let link = std::fs::read_link(&p)?;
            p = match p.parent() {
                Some(dir) => dir.join(link),
                None => link,
            };
        } else if kind.is_file() {
            return Ok(Target::Replace(p));
        } else if kind.is_dir() {
            return Err(io::Error::new(
                io::ErrorKind::IsADirectory,
                "it is a directory",
            ));
        } else {
            return Ok(Target::Stream(p));
        }
    }
    Err(io::Error::other("too many levels of symbolic links"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_of_standard_streams() {
        assert_eq!(resolve(Path::new("-")).unwrap(), Target::Stdout);
        assert_eq!(resolve(Path::new("/dev/stdout")).unwrap(), Target::Stdout);
        assert_eq!(resolve(Path::new("/dev/stderr")).unwrap(), Target::Stderr);
    }

    #[test]
    fn devices_are_streams_and_absent_files_replaced() {
        let null = Path::new("/dev/null");
        assert_eq!(resolve(null).unwrap(), Target::Stream(null.into()));
        let absent = Path::new("/nonexistent-dir-of-cohesion/x.csv");
        assert_eq!(resolve(absent).unwrap(), Target::Replace(absent.into()));
        assert!(resolve(Path::new("/")).is_err());
    }
}
