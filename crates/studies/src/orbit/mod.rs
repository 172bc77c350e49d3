//! Relative periodic orbits of the pair (braids and orbits, paper Figs. 8, 10, 11b,
//! 15): refinement, Floquet multipliers, drift, families, the non-planar orbits and
//! their screw, and the stability of planar orbits to out-of-plane tilts.
//!
//! Every cohesive motion the classifier proves periodic is a *symmetric* orbit: it
//! meets the fixed set of a reversor S (R: Δθ ∈ 2πℤ, or M∘R;
//! [`cohesion_model::symmetry::FixedSet`]) at a point p and again half a period
//! later. The orbit is refined by half-period shooting: Newton's method on
//! σ_S(φ_τ(p)) = 0 for the half period τ, the start p held on Fix(S) (its two
//! coordinates there are the family's parameters, which makes the problem well
//! posed, cf. Muñoz-Almaraz et al. 2003) ([`refine_pair`]). Families are continued by
//! pseudo-arclength in (u, τ), u a coordinate along Fix(S) ([`family_pair`]). The
//! monodromy matrix of the full period comes from the variational equations; all
//! three multipliers of these orbits are 1 (time shift and the two family
//! directions), and the size of the Jordan block, read from the ranks, says how far
//! numerical error may split them (`Floquet::unit_multiplier_tolerance`).
//!
//! Unequal swimmers have no reversor: their periodic orbits are isolated cycles,
//! refined by full-period shooting ([`refine_cycle`], [`CycleReport`]) and typed by
//! their two non-trivial multipliers; they have no family at fixed ratios, and are
//! continued in a ratio instead (`crate::continuation`).
//!
//! Non-planar orbits ([`refine_nonplanar`]) are relative periodic orbits of the 4D
//! reduced space, φ_T(x₀) = R_y(φ) x₀ in the S¹-lift, whose lab drift is a screw
//! ([`Screw`]); the tilt stability of planar orbits is [`transverse`].
//!
//! Angles are in radians in every field (a field in degrees ends in `_deg`);
//! multipliers are [re, im].

mod cycle;
mod drift;
mod family;
mod members;
mod nonplanar;
mod options;
mod points;
mod refine;
mod report;
pub mod screw;
mod shooting;
pub mod transverse;

pub use cohesion_model::symmetry::FixedSet;
pub use cycle::{
    CycleReport, CycleStability, cycle_type, first_return, refine_cycle, refine_cycle_model,
};
pub use drift::{Drift, drift, mirror_defect};
pub use family::{Family, FamilySummary, family, family_model, family_pair};
pub use members::{FamilySpecial, Member};
pub use nonplanar::{NonPlanarOrbitReport, refine_nonplanar};
pub use options::{FamilyOptions, MAX_FAMILY_MEMBERS, RefineOptions};
pub use points::{
    SAMPLES_PER_PERIOD, SampledOrbit, orbit_points, orbit_points_pair, sample_members,
};
pub use refine::{refine, refine_model, refine_pair};
pub use report::{OrbitReport, OrbitStability};
pub use screw::{Screw, screw, screw_of};
pub use transverse::{
    TiltVerdict, TransverseEquilibrium, TransverseOrbit, TransverseSummary, transverse_equilibrium,
    transverse_family, transverse_orbit, transverse_summary,
};
