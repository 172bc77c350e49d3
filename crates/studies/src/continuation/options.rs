//! The options of a continuation in a pair parameter.

use crate::error::{Result, StudyError, finite};
use crate::pair::PairParameter;

/// Options of [`super::continue_pair`] (CLI `cohesion continue`).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContinueOptions {
    /// The ratio continued in.
    pub parameter: PairParameter,
    /// The start (Δx, Δy, Δθ): an equilibrium at `from`, or near one; with `orbit`, a
    /// point of (or near) the periodic orbit.
    pub start: [f64; 3],
    /// The parameter at the start.
    pub from: f64,
    /// The parameter the branch is continued towards (it stops there at the latest).
    pub to: f64,
    /// The other ratio's value, held fixed.
    pub other: f64,
    /// Continue a relative periodic orbit through `start` instead of an equilibrium.
    pub orbit: bool,
    /// A guess of the orbit's period (default: the first return of the motion from
    /// `start` near itself).
    pub period: Option<f64>,
    /// The largest number of points of the branch.
    pub max_points: usize,
    /// The first arclength step in (q, μ).
    pub step: f64,
    /// The largest arclength step.
    pub max_step: f64,
    /// The branch stops where the separation |d| exceeds this (body lengths).
    pub max_separation: f64,
}

impl Default for ContinueOptions {
    fn default() -> Self {
        ContinueOptions {
            parameter: PairParameter::SpeedRatio,
            start: [0.0, 1.7, 0.0],
            from: 1.1,
            to: 0.9,
            other: 1.0,
            orbit: false,
            period: None,
            max_points: 400,
            step: 0.005,
            max_step: 0.05,
            max_separation: 50.0,
        }
    }
}

impl ContinueOptions {
    /// Checks every option (an error names it).
    pub fn validate(&self) -> Result<()> {
        for (name, v) in [
            ("dx", self.start[0]),
            ("dy", self.start[1]),
            ("dtheta", self.start[2]),
        ] {
            finite(name, v)?;
        }
        let any = cohesion_model::PairParameters::IDENTICAL;
        self.parameter
            .with(&any, self.from)
            .map_err(|_| invalid_ratio("from", self.from))?;
        self.parameter
            .with(&any, self.to)
            .map_err(|_| invalid_ratio("to", self.to))?;
        let other = self.parameter.other();
        other.with(&any, self.other)?;
        if self.from == self.to {
            return Err(StudyError::invalid("to", self.to, "different from `from`"));
        }
        if !(2..=100_000).contains(&self.max_points) {
            return Err(StudyError::invalid(
                "max_points",
                self.max_points,
                "between 2 and 100000",
            ));
        }
        for (name, v) in [("step", self.step), ("max_step", self.max_step)] {
            if !(v.is_finite() && v > 0.0 && v <= 1.0) {
                return Err(StudyError::invalid(name, v, "in (0, 1]"));
            }
        }
        if self.max_step < self.step {
            return Err(StudyError::invalid(
                "max_step",
                self.max_step,
                "at least `step`",
            ));
        }
        if !(self.max_separation.is_finite() && self.max_separation > 1.0) {
            let why = "finite and above 1";
            return Err(StudyError::invalid(
                "max_separation",
                self.max_separation,
                why,
            ));
        }
        if let Some(t) = self.period
            && !(t.is_finite() && t > 0.0 && t <= 1e4)
        {
            return Err(StudyError::invalid("period", t, "positive, at most 10⁴"));
        }
        Ok(())
    }
}

fn invalid_ratio(name: &'static str, v: f64) -> StudyError {
    StudyError::invalid(name, v, "a ratio between 0.01 and 100")
}
