//! The machine's limits, read before any work: the memory a command may use and the
//! free space where it writes.
//!
//! The memory budget handed to the studies ([`cohesion_studies::Budget`]) is 80 %
//! of the smallest of: the machine's available memory (`MemAvailable` in
//! `/proc/meminfo`), the room left under the process's address-space limit
//! (`ulimit -v`, minus what the process already maps), and `--max-memory` when
//! given. `--max-memory` can raise the budget above the available memory (swap,
//! memory that will be freed), never above the address-space limit, which would
//! abort the process. Where none can be read the budget is 16 GiB.

use std::path::Path;
use std::sync::OnceLock;

use anyhow::{Result, bail};
use cohesion_studies::Budget;

static MAX_MEMORY: OnceLock<u128> = OnceLock::new();

/// The share of the available memory a command may plan to use.
const SHARE: f64 = 0.8;
/// The budget when the machine's memory cannot be read.
const FALLBACK: u128 = 16 << 30;

/// Records `--max-memory` (once, from `main`).
pub fn set_max_memory(bytes: u128) {
    let _ = MAX_MEMORY.set(bytes);
}

/// The memory budget of this process's command.
pub fn budget() -> Budget {
    let room = address_space_room();
    let chosen = match MAX_MEMORY.get() {
        Some(&flag) => flag.min(room.unwrap_or(u128::MAX)),
        None => match (available_memory(), room) {
            (Some(a), Some(r)) => a.min(r),
            (Some(a), None) => a,
            (None, Some(r)) => r.min(FALLBACK),
            (None, None) => FALLBACK,
        },
    };
    Budget::bytes((chosen as f64 * SHARE) as u128)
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

/// A byte count as `1.5 GiB`.
pub fn human(bytes: u128) -> String {
    let units = ["bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"];
    let mut v = bytes as f64;
    let mut u = 0;
    while v >= 1024.0 && u + 1 < units.len() {
        v /= 1024.0;
        u += 1;
    }
    if u == 0 {
        format!("{bytes} bytes")
    } else {
        format!("{v:.1} {}", units[u])
    }
}

/// `MemAvailable` of `/proc/meminfo`, in bytes.
fn available_memory() -> Option<u128> {
    let info = std::fs::read_to_string("/proc/meminfo").ok()?;
    kib_field(&info, "MemAvailable:")
}

/// The address-space limit (`ulimit -v`) less what the process maps now.
fn address_space_room() -> Option<u128> {
    let limits = std::fs::read_to_string("/proc/self/limits").ok()?;
    let line = limits
        .lines()
        .find(|l| l.starts_with("Max address space"))?;
    let soft = line.split_whitespace().nth(3)?;
    let limit: u128 = soft.parse().ok()?; // "unlimited" does not parse: no limit
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let used = kib_field(&status, "VmSize:").unwrap_or(0);
    Some(limit.saturating_sub(used))
}

fn kib_field(text: &str, key: &str) -> Option<u128> {
    let line = text.lines().find(|l| l.starts_with(key))?;
    let kib: u128 = line[key.len()..].split_whitespace().next()?.parse().ok()?;
    Some(kib * 1024)
}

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

    #[test]
    fn the_budget_is_positive_and_below_the_machine() {
        let b = budget().bytes;
        assert!(b > 0);
        if let Some(a) = available_memory() {
            assert!(b <= a);
        }
    }
}
