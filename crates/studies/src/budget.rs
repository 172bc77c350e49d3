//! Memory budgets: what a study will hold in memory, estimated from its options
//! before any work is done, checked against what the caller allows.
//!
//! A study (or its front end) states its dominant allocations as
//! `count × bytes-per-item` through [`Budget::check`]; the product is formed in
//! `u128` with saturation, so a request of 10¹¹ swimmers or a grid of 10¹⁶ points
//! is refused with [`StudyError::TooLarge`] naming the option that sets the size,
//! never attempted. The library sets no budget of its own ([`Budget::UNLIMITED`]
//! is the default); the CLI reads the machine's available memory (`--max-memory`
//! overrides it) and passes it in.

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
}
