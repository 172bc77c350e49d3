//! The options of a school run.

use cohesion_model::ModelKind;

use crate::error::{Result, StudyError, positive};
use crate::simulate::Scheme;

/// The shortest snapshot interval (snapshot names give the time to 10⁻³).
pub const MIN_SNAPSHOT_DT: f64 = 1e-3;

/// How the induced velocities are summed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Summation {
    /// The exact O(N²) sum (parallel from `cohesion_model::group::PARALLEL_FROM`).
    Direct,
    /// The fast multipole method (3d; `cohesion_model::fmm`), to `accuracy`.
    Fmm,
    /// Barnes–Hut with quadrupoles (3d; `cohesion_model::tree`), opening angle `theta`.
    Tree,
}

impl Summation {
    /// The name (`"direct"`, `"fmm"`, `"tree"`).
    pub fn as_str(self) -> &'static str {
        match self {
            Summation::Direct => "direct",
            Summation::Fmm => "fmm",
            Summation::Tree => "tree",
        }
    }
}

impl std::str::FromStr for Summation {
    type Err = StudyError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "direct" => Ok(Summation::Direct),
            "fmm" => Ok(Summation::Fmm),
            "tree" => Ok(Summation::Tree),
            _ => Err(StudyError::invalid("summation", s, "direct, fmm or tree")),
        }
    }
}

/// What a collision does to the run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CollisionPolicy {
    /// End the run at the first contact.
    Stop,
    /// Take the pair out and continue (the run stops when fewer than two would remain).
    Remove,
}

impl std::str::FromStr for CollisionPolicy {
    type Err = StudyError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "stop" => Ok(CollisionPolicy::Stop),
            "remove" => Ok(CollisionPolicy::Remove),
            _ => Err(StudyError::invalid("on_collision", s, "stop or remove")),
        }
    }
}

/// Options of a school run ([`super::run_school`]).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SchoolOptions {
    /// Model: 3d or 2d.
    pub model: ModelKind,
    /// End time.
    pub t_end: f64,
    /// Integrator.
    pub integrator: Scheme,
    /// RK4 step.
    pub dt: f64,
    /// DOP853 relative tolerance (absolute: 1e-2 of it).
    pub rtol: f64,
    /// Interval of the metric rows (the run advances in chunks of this length).
    pub metrics_dt: f64,
    /// Interval of the snapshots and checkpoints: a multiple of `metrics_dt`, at least
    /// [`MIN_SNAPSHOT_DT`].
    pub snapshot_dt: f64,
    /// Summation of the induced velocities.
    pub summation: Summation,
    /// Relative accuracy of the FMM (sets the expansion degree,
    /// `cohesion_model::fmm::FmmParams::for_accuracy`).
    pub accuracy: f64,
    /// Opening angle of the tree summation.
    pub theta: f64,
    /// What a collision does.
    pub on_collision: CollisionPolicy,
    /// Swimmers within this distance of each other belong to one subgroup.
    pub cohesion_distance: f64,
}

impl Default for SchoolOptions {
    fn default() -> Self {
        SchoolOptions {
            model: ModelKind::ThreeD,
            t_end: 100.0,
            integrator: Scheme::Rk4,
            dt: 0.01,
            rtol: 1e-8,
            metrics_dt: 1.0,
            snapshot_dt: 10.0,
            summation: Summation::Direct,
            accuracy: 1e-6,
            theta: 0.3,
            on_collision: CollisionPolicy::Stop,
            cohesion_distance: 3.0,
        }
    }
}

/// `value` if it lies in (0, 1).
fn unit_interval(option: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 && value < 1.0 {
        Ok(value)
    } else {
        Err(StudyError::invalid(option, value, "in (0, 1)"))
    }
}

impl SchoolOptions {
    /// Metric rows per snapshot: `snapshot_dt / metrics_dt`, a whole number.
    pub fn rows_per_snapshot(&self) -> u64 {
        (self.snapshot_dt / self.metrics_dt).round().max(1.0) as u64
    }

    /// Whether time `t` lies on the grid of the metric rows (k × `metrics_dt`).
    pub fn on_metrics_grid(&self, t: f64) -> bool {
        let k = (t / self.metrics_dt).round();
        (t - k * self.metrics_dt).abs() <= 1e-9 * self.metrics_dt.max(t.abs())
    }

    /// `snapshot_dt` is a whole multiple of `metrics_dt` and not below the resolution
    /// of the snapshot names.
    fn snapshot_multiple(&self) -> Result<()> {
        let min = MIN_SNAPSHOT_DT;
        if self.snapshot_dt < min * (1.0 - 1e-9) {
            return Err(StudyError::invalid(
                "snapshot_dt",
                self.snapshot_dt,
                format!("at least {min} (snapshot names give the time to 10⁻³)"),
            ));
        }
        let k = (self.snapshot_dt / self.metrics_dt).round();
        if k < 1.0 || (self.snapshot_dt - k * self.metrics_dt).abs() > 1e-9 * self.snapshot_dt {
            return Err(StudyError::Conflict {
                option: "snapshot_dt",
                other: "metrics_dt",
                reason: format!(
                    "the snapshot interval must be a whole multiple of the metrics interval, got {} and {}",
                    self.snapshot_dt, self.metrics_dt
                ),
            });
        }
        Ok(())
    }

    /// Checks the times, tolerances and the choice of model and summation.
    pub fn validate(&self) -> Result<()> {
        positive("t_end", self.t_end)?;
        positive("dt", self.dt)?;
        positive("rtol", self.rtol)?;
        positive("metrics_dt", self.metrics_dt)?;
        positive("snapshot_dt", self.snapshot_dt)?;
        positive("cohesion_distance", self.cohesion_distance)?;
        self.snapshot_multiple()?;
        unit_interval("theta", self.theta)?;
        unit_interval("accuracy", self.accuracy)?;
        if self.summation != Summation::Direct && self.model != ModelKind::ThreeD {
            return Err(StudyError::Conflict {
                option: "summation",
                other: "model",
                reason: format!(
                    "{} summation is for the 3d model, got {}",
                    self.summation.as_str(),
                    self.model
                ),
            });
        }
        if self.model == ModelKind::Ring {
            return Err(StudyError::invalid(
                "model",
                self.model,
                "3d or 2d (schools of vortex rings are not available)",
            ));
        }
        Ok(())
    }
}
