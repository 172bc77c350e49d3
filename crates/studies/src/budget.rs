//! Memory budgets: what a study will hold in memory, estimated from its options
//! before any work is done, checked against what the caller allows.
//!
//! A study (or its front end) states its dominant allocations as
//! `count × bytes-per-item` through [`Budget::check`]; the product is formed in
//! `u128` with saturation, so a request of 10¹¹ swimmers or a grid of 10¹⁶ points
//! is refused with [`StudyError::TooLarge`] naming the option that sets the size,
//! never attempted. The library sets no budget of its own ([`Budget::UNLIMITED`]
//! is the default); front ends (the CLI, the Python package) pass in
//! [`Budget::of_machine`]: 80 % of the smallest of the machine's available memory
//! (`MemAvailable` in `/proc/meminfo`), the room left under the process's
//! address-space limit (`ulimit -v`, minus what the process already maps) and the
//! caller's own limit (the CLI's `--max-memory`). The caller's limit can raise the
//! budget above the available memory (swap, memory that will be freed), never above
//! the address-space limit, which would abort the process. Where none can be read
//! the budget is 16 GiB.

use crate::{Result, StudyError};

/// The memory a caller allows a study to use, in bytes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Budget {
    /// Bytes of memory the study may hold.
    pub bytes: u128,
}

impl Default for Budget {
    fn default() -> Self {
        Budget::UNLIMITED
    }
}

impl Budget {
    /// No limit beyond the process's own (the library default).
    pub const UNLIMITED: Budget = Budget { bytes: u128::MAX };

    /// A budget of `bytes` bytes.
    pub fn bytes(bytes: u128) -> Self {
        Budget { bytes }
    }

    /// `Ok` if `count` items of `each` bytes fit in the budget; otherwise
    /// [`StudyError::TooLarge`] naming `option` (set to `value`) in bytes.
    pub fn check(
        &self,
        option: &'static str,
        value: impl ToString,
        count: u128,
        each: u128,
    ) -> Result<()> {
        let requested = count.saturating_mul(each);
        if requested <= self.bytes {
            Ok(())
        } else {
            Err(StudyError::TooLarge {
                option,
                value: value.to_string(),
                requested,
                unit: "bytes of memory",
                limit: self.bytes,
            })
        }
    }
}

/// A byte count as `1.5 GiB` (binary units).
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

/// The share of the available memory a study may plan to use.
const SHARE: f64 = 0.8;
/// The budget when the machine's memory cannot be read.
const FALLBACK: u128 = 16 << 30;

impl Budget {
    /// The budget of this process on this machine (module docs): 80 % of the
    /// smallest of the available memory, the room under `ulimit -v` and `limit`.
    pub fn of_machine(limit: Option<u128>) -> Budget {
        let room = address_space_room();
        let chosen = match limit {
            Some(bytes) => bytes.min(room.unwrap_or(u128::MAX)),
            None => match (available_memory(), room) {
                (Some(a), Some(r)) => a.min(r),
                (Some(a), None) => a,
                (None, Some(r)) => r.min(FALLBACK),
                (None, None) => FALLBACK,
            },
        };
        Budget::bytes((chosen as f64 * SHARE) as u128)
    }
}

/// `MemAvailable` of `/proc/meminfo`, in bytes.
pub fn available_memory() -> Option<u128> {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_what_exceeds_and_saturates() {
        let b = Budget::bytes(1000);
        assert!(b.check("n", 10, 10, 100).is_ok());
        let e = b.check("n", 11, 11, 100).unwrap_err();
        assert!(matches!(
            e,
            StudyError::TooLarge {
                requested: 1100,
                limit: 1000,
                ..
            }
        ));
        // 10³⁰ × 10¹⁰ overflows u128's 3.4e38 only after saturation, and is refused.
        let e = b.check("n", "huge", u128::MAX / 2, 10).unwrap_err();
        assert!(matches!(
            e,
            StudyError::TooLarge {
                requested: u128::MAX,
                ..
            }
        ));
        assert!(Budget::UNLIMITED.check("n", 1, 1 << 60, 1 << 60).is_ok());
    }

    #[test]
    fn the_machine_budget_is_positive_below_the_machine_and_the_limit() {
        let b = Budget::of_machine(None).bytes;
        assert!(b > 0);
        if let Some(a) = available_memory() {
            assert!(b <= a);
        }
        assert_eq!(Budget::of_machine(Some(1000)).bytes, 800);
    }
}
