//! The classifier's thresholds.

use cohesion_model::Contact;

use crate::error::{Result, StudyError, positive};

/// Thresholds and limits of the classifier (`docs/classifier.md`).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ClassifyOptions {
    /// A start with |F| at most this is a relative equilibrium (`following`).
    pub equilibrium_tol: f64,
    /// Divergence: separation beyond max(this, factor · initial separation), growing.
    pub divergence_radius: f64,
    /// Divergence: the factor on the initial separation.
    pub divergence_factor: f64,
    /// Braid (translating) if the heading change per period is within this of 2πℤ
    /// (radians).
    pub rotation_tol: f64,
    /// Give up (`undetermined`) after this time.
    pub t_max: f64,
    /// Relative tolerance of the integration (absolute: 1e-2 of it).
    pub rtol: f64,
    /// Collision: charge-to-charge contact distance.
    pub charge_contact: f64,
    /// Collision: body-to-body contact distance.
    pub body_contact: f64,
    /// Samples per period for the lab-frame evidence.
    pub samples_per_period: usize,
}

impl Default for ClassifyOptions {
    fn default() -> Self {
        ClassifyOptions {
            equilibrium_tol: 1e-9,
            divergence_radius: 10.0,
            divergence_factor: 3.0,
            rotation_tol: 1e-6,
            t_max: 1000.0,
            rtol: 1e-10,
            charge_contact: Contact::DEFAULT_CHARGE,
            body_contact: Contact::DEFAULT_BODY,
            samples_per_period: 256,
        }
    }
}

impl ClassifyOptions {
    /// The largest `samples_per_period`: the evidence holds 2 periods of samples.
    pub const MAX_SAMPLES_PER_PERIOD: usize = 1 << 20;

    /// Checks every threshold.
    pub fn validate(&self) -> Result<()> {
        positive("equilibrium_tol", self.equilibrium_tol)?;
        positive("divergence_radius", self.divergence_radius)?;
        positive("divergence_factor", self.divergence_factor)?;
        positive("rotation_tol", self.rotation_tol)?;
        positive("t_max", self.t_max)?;
        positive("rtol", self.rtol)?;
        positive("charge_contact", self.charge_contact)?;
        positive("body_contact", self.body_contact)?;
        if !(16..=Self::MAX_SAMPLES_PER_PERIOD).contains(&self.samples_per_period) {
            return Err(StudyError::invalid(
                "samples_per_period",
                self.samples_per_period,
                format!("between 16 and {}", Self::MAX_SAMPLES_PER_PERIOD),
            ));
        }
        Ok(())
    }
}
