//! The options of a simulation: the integrator, its tolerances, the sampling and
//! the events that end a run.

use cohesion_model::{Contact, Divergence};

use crate::Budget;
use crate::error::{Result, StudyError, at_least, positive};

/// Integration scheme (serialised in lower case: `dop853`, `rk4`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Scheme {
    /// Adaptive Dormand–Prince 8(5,3) with dense output (E. Hairer, S. P. Nørsett and
    /// G. Wanner, *Solving Ordinary Differential Equations I*, 2nd ed., 1993, §II.10).
    Dop853,
    /// Classical RK4 with a fixed step and renormalised orientations (the paper's
    /// scheme).
    Rk4,
}

impl Scheme {
    /// The name (`"dop853"`, `"rk4"`).
    pub fn as_str(self) -> &'static str {
        match self {
            Scheme::Dop853 => "dop853",
            Scheme::Rk4 => "rk4",
        }
    }
}

impl std::fmt::Display for Scheme {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl std::str::FromStr for Scheme {
    type Err = StudyError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "dop853" => Ok(Scheme::Dop853),
            "rk4" => Ok(Scheme::Rk4),
            _ => Err(StudyError::invalid("integrator", s, "dop853 or rk4")),
        }
    }
}

/// Options of a simulation ([`super::simulate`]).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RunOptions {
    /// End time, in units of ℓ/U.
    pub t_end: f64,
    /// Integrator.
    pub integrator: Scheme,
    /// Step of the RK4 integrator.
    pub dt: f64,
    /// Relative tolerance of DOP853.
    pub rtol: f64,
    /// Absolute tolerance of DOP853.
    pub atol: f64,
    /// Interval between the samples. `None`: [`DEFAULT_OUTPUT_DT`], refined so that a
    /// run ending early still has at least [`MIN_SAMPLES`] samples.
    pub output_dt: Option<f64>,
    /// Collision: charges of two swimmers closer than this (body lengths).
    pub charge_contact: f64,
    /// Collision: bodies (sink-to-source segments) closer than this (body lengths).
    pub body_contact: f64,
    /// Divergence: stop when the largest centre distance exceeds this (body lengths).
    pub divergence_radius: f64,
    /// Do not stop on divergence (integrate to `t_end`).
    pub no_divergence: bool,
    /// Largest number of integrator steps.
    pub max_steps: usize,
}

/// Default interval between output samples.
pub const DEFAULT_OUTPUT_DT: f64 = 0.05;
/// With the default output interval, a run that ends early is sampled again so that
/// it has at least this many samples.
pub const MIN_SAMPLES: usize = 400;

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            t_end: 100.0,
            integrator: Scheme::Dop853,
            dt: 0.01,
            rtol: 1e-10,
            atol: 1e-12,
            output_dt: None,
            charge_contact: Contact::DEFAULT_CHARGE,
            body_contact: Contact::DEFAULT_BODY,
            divergence_radius: Divergence::<3>::DEFAULT_RADIUS,
            no_divergence: false,
            max_steps: 10_000_000,
        }
    }
}

impl RunOptions {
    /// Settings for drawing a known bounded motion: DOP853 at rtol 1e-10, no
    /// divergence stop, the default contact distances, to t = 1.
    pub fn for_plots() -> Self {
        RunOptions {
            t_end: 1.0,
            divergence_radius: 1e6,
            no_divergence: true,
            ..RunOptions::default()
        }
    }

    /// Checks the times, tolerances and the step limit (the contact and divergence
    /// distances are checked by the model when the events are built).
    pub fn validate(&self) -> Result<()> {
        positive("t_end", self.t_end)?;
        positive("dt", self.dt)?;
        positive("output_dt", self.output_dt.unwrap_or(DEFAULT_OUTPUT_DT))?;
        positive("rtol", self.rtol)?;
        positive("atol", self.atol)?;
        at_least("max_steps", self.max_steps, 1)?;
        self.check_rk4_steps()
    }

    /// An upper bound on the samples a run keeps: ⌈`t_end` / `output_dt`⌉ + 2 (the
    /// start, the end or an event), at least [`MIN_SAMPLES`] + 2 with the default
    /// interval (saturating at `u128::MAX` for an interval of 10⁻³⁰⁰).
    pub fn samples(&self) -> u128 {
        let dt = self.output_dt.unwrap_or(DEFAULT_OUTPUT_DT);
        let n = (self.t_end / dt).ceil();
        let n = if n.is_finite() && n < 1e38 {
            n as u128
        } else {
            u128::MAX
        };
        let floor = if self.output_dt.is_none() {
            MIN_SAMPLES as u128
        } else {
            0
        };
        n.max(floor).saturating_add(2)
    }

    /// The memory of a sample of a state of `len` components: time and state, the
    /// reduced (Δx, Δy, Δθ) of a pair, and room for one copy.
    pub fn sample_bytes(len: usize) -> u128 {
        2 * 8 * (len as u128 + 1) + 24
    }

    /// Checks the memory of the samples of a run of a state of `len` components
    /// against `budget`, before any work: the error names `output_dt` (or `t_end`
    /// when the default interval is used).
    pub fn check_memory(&self, len: usize, budget: &Budget) -> Result<()> {
        let (option, value) = match self.output_dt {
            Some(dt) => ("output_dt", dt),
            None => ("t_end", self.t_end),
        };
        budget.check(option, value, self.samples(), Self::sample_bytes(len))
    }

    /// The steps RK4 takes to `t_end`: ⌈`t_end` / `dt`⌉ (exactly `t_end` / `dt`
    /// when that is a whole number, `cohesion_analysis::Rk4`), saturating.
    pub fn rk4_steps(&self) -> u128 {
        let n = (self.t_end / self.dt * (1.0 - 4.0 * f64::EPSILON)).ceil();
        if n < 1e38 { n as u128 } else { u128::MAX }
    }

    /// For RK4, refuses before any work a step limit below the steps to `t_end`.
    fn check_rk4_steps(&self) -> Result<()> {
        let needed = self.rk4_steps();
        if self.integrator == Scheme::Rk4 && needed > self.max_steps as u128 {
            return Err(StudyError::invalid(
                "max_steps",
                self.max_steps,
                format!(
                    "at least {needed}, the steps of rk4 to t_end = {} at dt = {} (or a larger dt)",
                    self.t_end, self.dt
                ),
            ));
        }
        Ok(())
    }
}
