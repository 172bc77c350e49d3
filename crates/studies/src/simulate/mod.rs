//! Simulations of a pair or a group of swimmers in the lab frame: the trajectory,
//! its events (collision, divergence) and a summary.
//!
//! The state of N swimmers in D dimensions is the flat vector of their centres and
//! orientations, x = (**x**₁, **n**₁, …, **x**_N, **n**_N), advanced by the N-swimmer
//! field ẋ = F(x) of the chosen model (`cohesion_model::FreeSwimmers`: the kernel
//! r/|r|³ in 3D, r/|r|² in 2D; `cohesion_model::Rings` for vortex rings). The run
//! stops at the first collision (charges closer than `charge_contact` or bodies
//! closer than `body_contact`; ring cores within `charge_contact`) or, unless
//! `no_divergence`, when the group's diameter exceeds `divergence_radius`.
//!
//! Swimmers are numbered from 1 in every event and summary.

mod initial;
mod options;
mod output;
mod run;
mod summary;

pub use initial::{Initial, SwimmerSpec};
pub use options::{DEFAULT_OUTPUT_DT, MIN_SAMPLES, RunOptions, Scheme};
pub use output::{ContactKind, EventKind, Outcome, SimEvent, SimOutput};
pub use summary::{SimSummary, StepStats, SwimmerState, swimmer_states};

use crate::error::Result;

/// Runs a simulation from an initial configuration.
///
/// With the default output interval, a run that ends (by an event) with fewer than
/// [`MIN_SAMPLES`] samples is integrated again with the interval `t_end / MIN_SAMPLES`;
/// the steps, and so the trajectory and its events, do not depend on the sampling.
///
/// ```
/// use cohesion_model::ModelKind;
/// use cohesion_studies::simulate::{Initial, RunOptions, simulate};
/// // Two swimmers in line (Δx = 0, Δθ = 0) stay in line: the mirror Δx → −Δx is a
/// // symmetry, so the line Δx = 0 is invariant.
/// let run = RunOptions { t_end: 5.0, ..RunOptions::default() };
/// let out = simulate(Initial::planar(ModelKind::ThreeD, [0.0, 2.0, 0.0])?, &run)?;
/// let q = *out.reduced_series().unwrap().last().unwrap();
/// assert!(q[0].abs() < 1e-12 && q[2].abs() < 1e-12);
/// # Ok::<(), cohesion_studies::StudyError>(())
/// ```
pub fn simulate(initial: Initial, options: &RunOptions) -> Result<SimOutput> {
    options.validate()?;
    let first = run::dispatch(
        &initial,
        options,
        options.output_dt.unwrap_or(DEFAULT_OUTPUT_DT),
    )?;
    if options.output_dt.is_none() && first.traj.len() < MIN_SAMPLES && first.traj.t_final() > 0.0 {
        return run::dispatch(&initial, options, first.traj.t_final() / MIN_SAMPLES as f64);
    }
    Ok(first)
}
