//! The motion classes and their names in files.

/// The motion that follows from a configuration (`docs/classifier.md`). Serialised
/// (and written in files) in kebab case: `complex-braid`, `quasi-periodic`, …
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "kebab-case")]
pub enum MotionClass {
    /// The swimmers touch.
    Collision,
    /// The separation grows past the divergence radius.
    Divergence,
    /// A relative equilibrium (or convergence to one).
    Following,
    /// A translating relative periodic orbit (paper Fig. 8c).
    Braid,
    /// The rings' braid whose paths do not cross (paper §III.E).
    Oscillatory,
    /// A braid in which a swimmer's path crosses itself.
    ComplexBraid,
    /// A rotating relative periodic orbit.
    Orbit,
    /// A rotating orbit in which dθ/dt changes sign for each swimmer.
    ComplexOrbit,
    /// The swimmers start in contact; no motion is computed.
    Overlap,
    /// None of the above before `t_max`.
    Undetermined,
    /// Non-planar: the section point repeats after one return.
    RelativePeriodic,
    /// Non-planar: the section point repeats after 2..8 returns.
    ComplexRelativePeriodic,
    /// Non-planar: the section points lie on an invariant circle (a 2-torus).
    QuasiPeriodic,
    /// Non-planar: bounded, neither periodic nor on a smooth circle.
    Bounded,
}

impl MotionClass {
    /// Every class, in the order of the docs.
    pub const ALL: [MotionClass; 14] = [
        MotionClass::Collision,
        MotionClass::Divergence,
        MotionClass::Following,
        MotionClass::Braid,
        MotionClass::Oscillatory,
        MotionClass::ComplexBraid,
        MotionClass::Orbit,
        MotionClass::ComplexOrbit,
        MotionClass::Overlap,
        MotionClass::Undetermined,
        MotionClass::RelativePeriodic,
        MotionClass::ComplexRelativePeriodic,
        MotionClass::QuasiPeriodic,
        MotionClass::Bounded,
    ];

    /// The name as written in files.
    pub fn as_str(self) -> &'static str {
        match self {
            MotionClass::Collision => "collision",
            MotionClass::Divergence => "divergence",
            MotionClass::Following => "following",
            MotionClass::Braid => "braid",
            MotionClass::Oscillatory => "oscillatory",
            MotionClass::ComplexBraid => "complex-braid",
            MotionClass::Orbit => "orbit",
            MotionClass::ComplexOrbit => "complex-orbit",
            MotionClass::Overlap => "overlap",
            MotionClass::Undetermined => "undetermined",
            MotionClass::RelativePeriodic => "relative-periodic",
            MotionClass::ComplexRelativePeriodic => "complex-relative-periodic",
            MotionClass::QuasiPeriodic => "quasi-periodic",
            MotionClass::Bounded => "bounded",
        }
    }

    /// Whether the motion is cohesive (bounded: the pair stays together).
    pub fn is_cohesive(self) -> bool {
        matches!(
            self,
            MotionClass::Following
                | MotionClass::Braid
                | MotionClass::ComplexBraid
                | MotionClass::Oscillatory
                | MotionClass::Orbit
                | MotionClass::ComplexOrbit
                | MotionClass::RelativePeriodic
                | MotionClass::ComplexRelativePeriodic
                | MotionClass::QuasiPeriodic
                | MotionClass::Bounded
        )
    }
}

impl std::fmt::Display for MotionClass {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Compares with the name as written in files (`class == "braid"`).
impl PartialEq<&str> for MotionClass {
    fn eq(&self, other: &&str) -> bool {
        self.as_str() == *other
    }
}

impl std::str::FromStr for MotionClass {
    type Err = crate::StudyError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        MotionClass::ALL
            .into_iter()
            .find(|c| c.as_str() == s)
            .ok_or_else(|| crate::StudyError::invalid("class", format!("{s:?}"), "a motion class"))
    }
}

#[cfg(test)]
mod tests {
    use super::MotionClass;

    #[test]
    fn names_round_trip_through_serde_and_from_str() {
        for c in MotionClass::ALL {
            let json = serde_json::to_string(&c).unwrap();
            assert_eq!(json, format!("\"{}\"", c.as_str()));
            assert_eq!(c.as_str().parse::<MotionClass>().unwrap(), c);
        }
        assert!("error".parse::<MotionClass>().is_err());
    }
}
