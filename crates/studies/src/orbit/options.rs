//! The options of the orbit studies: refinement ([`RefineOptions`]) and families
//! ([`FamilyOptions`]).

use crate::error::{Result, at_least, at_most, positive};

/// Options of the refinement of a relative periodic orbit (planar or non-planar).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RefineOptions {
    /// Relative tolerance of the shooting integrations and of the monodromy matrix
    /// (absolute: 1e-2 of it).
    pub rtol: f64,
}

impl Default for RefineOptions {
    fn default() -> Self {
        RefineOptions { rtol: 1e-12 }
    }
}

impl RefineOptions {
    /// The options with tolerance `rtol`.
    pub fn with_rtol(rtol: f64) -> Self {
        RefineOptions { rtol }
    }

    /// Checks the tolerance.
    pub fn validate(&self) -> Result<()> {
        positive("rtol", self.rtol)?;
        Ok(())
    }
}

/// The most members of a family of orbits (one Newton refinement each, about a
/// millisecond to a second: 10⁵ is hours of work).
pub const MAX_FAMILY_MEMBERS: usize = 100_000;

/// Options of the continuation of a family of symmetric relative periodic orbits.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FamilyOptions {
    /// Members to compute (in both directions from the start together).
    pub points: usize,
    /// Continuation step along the family (pseudo-arclength in (u, τ)).
    pub step: f64,
    /// Stop when the half period exceeds this.
    pub max_half_period: f64,
    /// Integration tolerance (of the refinement of the start and of the members).
    pub rtol: f64,
    /// Also the Floquet multipliers of every member (one monodromy matrix each).
    pub multipliers: bool,
}

impl Default for FamilyOptions {
    fn default() -> Self {
        FamilyOptions {
            points: 100,
            step: 0.02,
            max_half_period: 500.0,
            rtol: 1e-11,
            multipliers: false,
        }
    }
}

impl FamilyOptions {
    /// The default options with `points` members.
    pub fn with_points(points: usize) -> Self {
        FamilyOptions {
            points,
            ..Default::default()
        }
    }

    /// Checks every option.
    pub fn validate(&self) -> Result<()> {
        at_least("points", self.points, 2)?;
        at_most("points", self.points, MAX_FAMILY_MEMBERS, "members")?;
        positive("step", self.step)?;
        positive("max_half_period", self.max_half_period)?;
        positive("rtol", self.rtol)?;
        Ok(())
    }

    /// The refinement options of the family's start.
    pub fn refine(&self) -> RefineOptions {
        RefineOptions { rtol: self.rtol }
    }
}
