//! The machine's limits, read before any work: the memory a command may use and the
//! free space where it writes.
//!
//! The memory budget handed to the studies is [`cohesion_studies::Budget::of_machine`]
//! with `--max-memory`: 80 % of the smallest of the machine's available memory, the
//! room under `ulimit -v` and `--max-memory` when given (which can raise the budget
//! above the available memory, never above the address-space limit).

use std::path::Path;
use std::sync::OnceLock;

use anyhow::{Result, bail};
use cohesion_studies::Budget;

static MAX_MEMORY: OnceLock<u128> = OnceLock::new();

/// Records `--max-memory` (once, from `main`).
pub fn set_max_memory(bytes: u128) {
    let _ = MAX_MEMORY.set(bytes);
}

/// The memory budget of this process's command ([`Budget::of_machine`] with
/// `--max-memory`).
pub fn budget() -> Budget {
    Budget::of_machine(MAX_MEMORY.get().copied())
}

/// Parses a size: bytes, or a number with a suffix K, M, G or T (powers of 1024),
/// e.g. `512M`, `4G`, `1.5G`.
pub fn parse_size(text: &str) -> Result<u128, String> {
    let t = text.trim();
    let (number, scale) = match t.char_indices().last() {
        Some((i, c)) if c.is_ascii_alphabetic() => {
            let scale = match c.to_ascii_uppercase() {
                'K' => 1u128 << 10,
                'M' => 1 << 20,
                'G' => 1 << 30,
                'T' => 1 << 40,
                _ => {
                    return Err(format!(
                        "unknown size suffix in {text:?} (use K, M, G or T)"
                    ));
                }
            };
            (&t[..i], scale)
        }
        _ => (t, 1),
    };
    let value: f64 = number
        .parse()
        .map_err(|_| format!("{text:?} is not a size (bytes, or a number with K, M, G or T)"))?;
    if !(value.is_finite() && value > 0.0) {
        return Err(format!("{text:?} must be a positive size"));
    }
    let bytes = value * scale as f64;
    if bytes < 1.0 {
        return Err(format!("{text:?} is less than one byte"));
    }
    Ok(bytes as u128)
}

/// Refuses to write `bytes` bytes (estimated from `option` = `value`) to `path` if
/// the file system that holds it has less free space. `COHESION_DISK_CHECK=off`
/// skips the check (for the tests of what a full disk does to a write).
pub fn check_disk(path: &Path, option: &str, value: &str, bytes: u128) -> Result<()> {
    if std::env::var("COHESION_DISK_CHECK").is_ok_and(|v| v == "off") {
        return Ok(());
    }
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if let Some(free) = free_space(dir)
        && bytes > free
    {
        bail!(
            "{option} = {value} would write about {} to {}, more than the {} free there",
            human(bytes),
            path.display(),
            human(free)
        );
    }
    Ok(())
}

pub use cohesion_studies::budget::human;

fn free_space(dir: &Path) -> Option<u128> {
    let s = rustix::fs::statvfs(dir).ok()?;
    Some(s.f_bavail as u128 * s.f_frsize as u128)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_parse_with_binary_suffixes() {
        assert_eq!(parse_size("512").unwrap(), 512);
        assert_eq!(parse_size("4K").unwrap(), 4096);
        assert_eq!(parse_size("1.5G").unwrap(), 3 << 29);
        assert!(parse_size("0").is_err());
        assert!(parse_size("-1G").is_err());
        assert!(parse_size("4X").is_err());
        assert!(parse_size("G").is_err());
        assert!(parse_size("0.5").is_err());
    }
}
