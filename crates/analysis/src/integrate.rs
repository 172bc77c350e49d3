//! The integration driver: one loop for every [`Stepper`], with sampled output and
//! event location.
//!
//! After each accepted step every event function is evaluated at the new point; a
//! sign change in the event's direction is located on the stepper's continuous
//! output by Brent's method ([`crate::brent`]) to the resolution of `t`. Events in a
//! step are processed in time order; the first terminal one ends the integration at
//! the event time, with the state interpolated there (a terminal event whose
//! [`terminal_occurrence`](EventFunction::terminal_occurrence) is n ends it at its
//! n-th crossing; the earlier ones are recorded as non-terminal). An event function that changes
//! sign twice inside one step is not seen: bound the step (`h_max`) where that
//! matters.

use cohesion_model::{EventFunction, VectorField};

use crate::brent::brent_root;
use crate::error::{AnalysisError, check_finite, positive};
use crate::stepper::{Stats, Stepper};

/// Which states the trajectory keeps.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub enum Sampling {
    /// Every accepted step.
    Steps,
    /// Every `dt` time units from the start (through the continuous output), and the
    /// final state.
    Every(f64),
    /// Only the initial and the final state.
    Ends,
}

/// Options of the driver.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct IntegrateOptions {
    /// Largest number of accepted steps (default 10⁶).
    pub max_steps: usize,
    /// Which states to keep (default: every step).
    pub sampling: Sampling,
}

impl Default for IntegrateOptions {
    fn default() -> Self {
        IntegrateOptions {
            max_steps: 1_000_000,
            sampling: Sampling::Steps,
        }
    }
}

/// One located event.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct EventRecord {
    /// The event function's name.
    pub kind: String,
    /// Its position in the list passed to [`integrate`].
    pub index: usize,
    /// Time of the zero crossing.
    pub t: f64,
    /// State at that time (from the continuous output).
    pub state: Vec<f64>,
    /// Whether it ended the integration.
    pub terminal: bool,
}

/// Why the integration stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Termination {
    /// The end time was reached.
    EndTime,
    /// A terminal event (its index in the event list).
    Event(usize),
}

/// The result of [`integrate`]: sampled states, events and work counters.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Trajectory {
    /// Phase-space dimension.
    pub dim: usize,
    /// Sample times.
    pub t: Vec<f64>,
    /// Sampled states, flat: sample `k` is `x[k·dim..(k+1)·dim]`.
    pub x: Vec<f64>,
    /// Events in time order.
    pub events: Vec<EventRecord>,
    /// Why it stopped.
    pub termination: Termination,
    /// Work counters.
    pub stats: Stats,
}

impl Trajectory {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }
    /// Whether there are no samples (never the case for a finished integration).
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
    /// Sample `k`.
    pub fn state(&self, k: usize) -> &[f64] {
        &self.x[k * self.dim..(k + 1) * self.dim]
    }
    /// The last time reached.
    pub fn t_final(&self) -> f64 {
        *self.t.last().expect("a trajectory has at least one sample")
    }
    /// The last state reached.
    pub fn final_state(&self) -> &[f64] {
        self.state(self.len() - 1)
    }
    fn push(&mut self, t: f64, x: &[f64]) {
        self.t.push(t);
        self.x.extend_from_slice(x);
    }
}

/// Integrates `f` from `(t0, x0)` to `t_end` (forwards or backwards) with `stepper`,
/// stopping early at the first terminal event.
pub fn integrate<F, S>(
    f: &F,
    stepper: &mut S,
    t0: f64,
    x0: &[f64],
    t_end: f64,
    events: &[&dyn EventFunction],
    opts: IntegrateOptions,
) -> Result<Trajectory, AnalysisError>
where
    F: VectorField + ?Sized,
    S: Stepper,
{
    drive(f, stepper, t0, x0, t_end, events, opts, None)
}

/// [`integrate`] for a field whose only singularities are the zeros of the terminal
/// event `singular` (e.g. coincident point charges: a collision). The solution
/// blows up in finite time there, so an event with a contact distance below the
/// resolution of the integrator may not be reached before the step size underflows
/// (HNW I, §II.4: the adaptive step shrinks without bound near a singularity). A
/// step-size underflow within [`SINGULAR_REACH`] of the event's zero then ends the
/// integration as that event, at the time and state reached (the last accepted
/// step), instead of failing.
pub fn integrate_to_singularity<F, S>(
    f: &F,
    stepper: &mut S,
    (t0, x0): (f64, &[f64]),
    t_end: f64,
    events: &[&dyn EventFunction],
    opts: IntegrateOptions,
    singular: usize,
) -> Result<Trajectory, AnalysisError>
where
    F: VectorField + ?Sized,
    S: Stepper,
{
    drive(f, stepper, t0, x0, t_end, events, opts, Some(singular))
}

/// How close to its zero the singular event must be for a step-size underflow to
/// stand for it (in the event's units: body lengths beyond contact for a collision).
/// Farther away the underflow has another cause (a tolerance below what the
/// arithmetic can meet, say) and stays an error.
pub const SINGULAR_REACH: f64 = 1e-2;

/// The step failed: a step-size underflow within [`SINGULAR_REACH`] of the zero of
/// the `singular` event ends `traj` as that event; any other error is returned.
fn singular_end<S: Stepper>(
    e: AnalysisError,
    singular: Option<usize>,
    stepper: &S,
    events: &[&dyn EventFunction],
    mut traj: Trajectory,
) -> Result<Trajectory, AnalysisError> {
    let (AnalysisError::StepSizeUnderflow { .. }, Some(k)) = (&e, singular) else {
        return Err(e);
    };
    let Some(event) = events.get(k) else {
        return Err(e);
    };
    let (t, x) = (stepper.t(), stepper.x());
    if event.value(t, x).abs() > SINGULAR_REACH {
        return Err(e);
    }
    traj.events.push(EventRecord {
        kind: event.name().to_string(),
        index: k,
        t,
        state: x.to_vec(),
        terminal: true,
    });
    if traj.t.last() != Some(&t) {
        traj.push(t, x);
    }
    traj.termination = Termination::Event(k);
    traj.stats = stepper.stats();
    Ok(traj)
}

/// The number of samples a sampling keeps over a span, when it is known in advance
/// (the trajectory's storage is reserved once), at most 2¹⁶ (beyond, it grows).
fn expected_samples(sampling: Sampling, span: f64) -> usize {
    match sampling {
        Sampling::Ends => 2,
        Sampling::Steps => 16,
        Sampling::Every(dt) => {
            let n = (span / dt).abs();
            if n.is_finite() {
                n.min(65_536.0) as usize + 2
            } else {
                16
            }
        }
    }
}

// Long: the one driver loop (step, sample the dense output, locate events, stop);
// its phases share the interpolant borrowed from the stepper.
#[allow(clippy::too_many_arguments)]
fn drive<F, S>(
    f: &F,
    stepper: &mut S,
    t0: f64,
    x0: &[f64],
    t_end: f64,
    events: &[&dyn EventFunction],
    opts: IntegrateOptions,
    singular: Option<usize>,
) -> Result<Trajectory, AnalysisError>
where
    F: VectorField + ?Sized,
    S: Stepper,
{
    for (name, v) in [("start time", t0), ("end time", t_end)] {
        if !v.is_finite() {
            return Err(AnalysisError::BadOption {
                name,
                value: v,
                reason: "must be finite",
            });
        }
    }
    check_finite(t0, x0)?;
    if let Sampling::Every(dt) = opts.sampling {
        positive("output interval", dt)?;
    }
    let dim = f.dim();
    let dir = if t_end >= t0 { 1.0 } else { -1.0 };
    let samples = expected_samples(opts.sampling, t_end - t0);
    let mut traj = Trajectory {
        dim,
        t: Vec::with_capacity(samples),
        x: Vec::with_capacity(samples * dim),
        events: Vec::new(),
        termination: Termination::EndTime,
        stats: Stats::default(),
    };
    stepper.start(f, t0, x0, t_end)?;
    traj.push(t0, x0);
    let mut g_old: Vec<f64> = events.iter().map(|e| e.value(t0, x0)).collect();
    let mut g_new = g_old.clone();
    let mut buf = vec![0.0; dim];
    let mut next_sample = 1usize;
    let mut steps = 0usize;
    let mut found: Vec<(f64, usize)> = Vec::new();
    let mut occurrences = vec![0usize; events.len()];

    while (t_end - stepper.t()) * dir > 0.0 {
        if steps >= opts.max_steps {
            return Err(AnalysisError::TooManySteps {
                t: stepper.t(),
                steps,
            });
        }
        if crate::cancel::cancelled() {
            return Err(AnalysisError::Cancelled { t: stepper.t() });
        }
        if let Err(e) = stepper.step(f, t_end) {
            return singular_end(e, singular, stepper, events, traj);
        }
        steps += 1;
        let (ta, tb) = (stepper.t_prev(), stepper.t());

        // Locate the events of this step.
        found.clear();
        for (k, ev) in events.iter().enumerate() {
            g_new[k] = ev.value(tb, stepper.x());
            if ev.direction().crossed(g_old[k], g_new[k]) {
                let mut g = |s: f64| {
                    stepper.dense(f, s, &mut buf);
                    ev.value(s, &buf)
                };
                let tol = 4.0 * f64::EPSILON * ta.abs().max(tb.abs());
                let ts = brent_root(&mut g, ta, tb, g_old[k], g_new[k], tol);
                found.push((ts, k));
            }
        }
        found.sort_by(|a, b| ((a.0 - b.0) * dir).total_cmp(&0.0));
        let stop = found
            .iter()
            .position(|&(_, k)| {
                occurrences[k] += 1;
                events[k].terminal() && occurrences[k] >= events[k].terminal_occurrence()
            })
            .map(|p| found[p]);
        let t_stop = stop.map_or(tb, |(ts, _)| ts);

        // Sampled output up to the end of the step (or the terminal event).
        match opts.sampling {
            Sampling::Every(dt) => loop {
                let ts = t0 + dir * dt * next_sample as f64;
                if (ts - t_stop) * dir > 0.0 {
                    break;
                }
                stepper.dense(f, ts, &mut buf);
                traj.push(ts, &buf);
                next_sample += 1;
            },
            Sampling::Steps if stop.is_none() => traj.push(tb, stepper.x()),
            _ => {}
        }
        for &(ts, k) in &found {
            if (ts - t_stop) * dir > 0.0 {
                break;
            }
            stepper.dense(f, ts, &mut buf);
            traj.events.push(EventRecord {
                kind: events[k].name().to_string(),
                index: k,
                t: ts,
                state: buf.clone(),
                terminal: Some((ts, k)) == stop,
            });
        }
        if let Some((ts, k)) = stop {
            stepper.dense(f, ts, &mut buf);
            if traj.t.last() != Some(&ts) {
                traj.push(ts, &buf);
            }
            traj.termination = Termination::Event(k);
            traj.stats = stepper.stats();
            return Ok(traj);
        }
        std::mem::swap(&mut g_old, &mut g_new);
    }
    if traj.t.last() != Some(&stepper.t()) {
        traj.push(stepper.t(), stepper.x());
    }
    traj.stats = stepper.stats();
    Ok(traj)
}
