//! The serialisable summary of a run (`simulate --json`).

use super::options::{RunOptions, Scheme};
use super::output::{Outcome, SimEvent, SimOutput};

/// One swimmer of a state.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SwimmerState {
    /// Centre.
    pub centre: Vec<f64>,
    /// Orientation (unit vector from sink to source).
    pub orientation: Vec<f64>,
    /// Speed U, for runs of unequal swimmers.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed: Option<f64>,
    /// Length ℓ, for runs of unequal swimmers.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length: Option<f64>,
}

/// The swimmers of a flat state in `dim` dimensions.
pub fn swimmer_states(x: &[f64], dim: usize) -> Vec<SwimmerState> {
    x.chunks_exact(2 * dim)
        .map(|c| SwimmerState {
            centre: c[..dim].to_vec(),
            orientation: c[dim..].to_vec(),
            speed: None,
            length: None,
        })
        .collect()
}

/// [`swimmer_states`] with each swimmer's speed and length, if the run has them.
fn states_of(
    x: &[f64],
    dim: usize,
    species: Option<&[cohesion_model::Species]>,
) -> Vec<SwimmerState> {
    let mut v = swimmer_states(x, dim);
    if let Some(sp) = species {
        for (s, p) in v.iter_mut().zip(sp) {
            (s.speed, s.length) = (Some(p.speed), Some(p.length));
        }
    }
    v
}

/// The work counters of the integration (`cohesion_analysis::Stats`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct StepStats {
    /// Right-hand-side evaluations.
    pub evaluations: usize,
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps.
    pub rejected: usize,
}

/// The summary of a run (`simulate --json`).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SimSummary {
    /// Model.
    pub model: cohesion_model::ModelKind,
    /// The configuration, in words.
    pub configuration: String,
    /// Spatial dimension.
    pub dimension: usize,
    /// Number of swimmers.
    pub swimmers: usize,
    /// Integrator.
    pub integrator: Scheme,
    /// The time reached.
    pub t_end: f64,
    /// The time asked for.
    pub t_requested: f64,
    /// How the run ended.
    pub outcome: Outcome,
    /// The events located.
    pub events: Vec<SimEvent>,
    /// Swimmers at the start (in order: swimmer 1 first).
    pub initial_state: Vec<SwimmerState>,
    /// Swimmers at the end.
    pub final_state: Vec<SwimmerState>,
    /// Number of samples.
    pub samples: usize,
    /// Work counters.
    pub stats: StepStats,
    /// Largest | |n| − 1 | over the samples.
    pub max_unit_norm_error: f64,
    /// The options of the run.
    pub options: RunOptions,
    /// Planar pairs: the reduced state `[dx, dy, dtheta]` at the start.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub initial_reduced: Option<[f64; 3]>,
    /// Planar pairs: the reduced state at the end.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub final_reduced: Option<[f64; 3]>,
}

impl SimOutput {
    /// The summary of the run made with `options`.
    pub fn summary(&self, options: &RunOptions) -> SimSummary {
        let dim = self.initial.dim;
        let reduced = self.reduced_series();
        let s = self.traj.stats;
        SimSummary {
            model: self.initial.model,
            configuration: self.initial.label.clone(),
            dimension: dim,
            swimmers: self.initial.count,
            integrator: self.integrator,
            t_end: self.traj.t_final(),
            t_requested: options.t_end,
            outcome: self.outcome(),
            events: self.events.clone(),
            initial_state: states_of(&self.initial.x0, dim, self.initial.species.as_deref()),
            final_state: states_of(
                self.traj.final_state(),
                dim,
                self.initial.species.as_deref(),
            ),
            samples: self.traj.len(),
            stats: StepStats {
                evaluations: s.evaluations,
                accepted: s.accepted,
                rejected: s.rejected,
            },
            max_unit_norm_error: self.unit_norm_error,
            options: options.clone(),
            initial_reduced: reduced.as_ref().map(|r| r[0]),
            final_reduced: reduced.as_ref().map(|r| r[r.len() - 1]),
        }
    }
}
