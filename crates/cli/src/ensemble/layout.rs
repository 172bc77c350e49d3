//! Where an ensemble's members live on disk.

use std::path::{Path, PathBuf};

/// The directory of member `i` of the ensemble in `root`.
pub(crate) fn member_dir(root: &Path, i: usize) -> PathBuf {
    root.join(format!("member-{i:05}"))
}
