//! The classifier's thresholds.

use cohesion_analysis::{Dop853, Dop853Options};
use cohesion_model::{Contact, ModelKind, PairParameters};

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
    /// Swimmer 2's speed and length relative to swimmer 1 (source–sink models only;
    /// identical by default, and then not serialised, so that the descriptions and
    /// sidecars of identical swimmers are those written before).
    #[serde(skip_serializing_if = "PairParameters::is_identical")]
    pub pair: PairParameters,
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
            pair: PairParameters::IDENTICAL,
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
        check_pair(self.pair)?;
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

/// Checks the speed and length ratios ([`PairParameters::new`]), naming the field at
/// fault (`speed_ratio`, `length_ratio`).
pub fn check_pair(p: PairParameters) -> Result<()> {
    for (name, v) in [
        ("speed_ratio", p.speed_ratio),
        ("length_ratio", p.length_ratio),
    ] {
        if !(PairParameters::MIN_RATIO..=PairParameters::MAX_RATIO).contains(&v) {
            return Err(StudyError::invalid(name, v, "between 0.01 and 100"));
        }
    }
    Ok(())
}

/// Checks that `model` can take the parameters `p`: the vortex rings are identical
/// (a ratio other than 1 is refused, naming the ratio).
pub fn check_pair_model(model: ModelKind, p: PairParameters) -> Result<()> {
    check_pair(p)?;
    if model == ModelKind::Ring {
        for (name, v) in [
            ("speed_ratio", p.speed_ratio),
            ("length_ratio", p.length_ratio),
        ] {
            if v != 1.0 {
                return Err(StudyError::invalid(
                    name,
                    v,
                    "1 for the vortex rings (unequal swimmers are source–sink pairs: --model 3d or 2d)",
                ));
            }
        }
    }
    Ok(())
}

/// The integrator of every classification, planar and non-planar: DOP853 at `rtol`
/// (absolute 1e-2 of it), for a system of dimension `N`, its state in arrays (the
/// solution of the run-time sized DOP853 bit for bit, at less cost per step).
pub(crate) fn solver<const N: usize>(rtol: f64) -> Result<Dop853<[f64; N]>> {
    Ok(Dop853::fixed(Dop853Options {
        rtol,
        atol: rtol * 1e-2,
        ..Dop853Options::default()
    })?)
}
