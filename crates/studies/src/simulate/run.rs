//! The integration of a simulation: the field, the events and the scheme.

use cohesion_analysis::{
    Dop853, EventRecord, IntegrateOptions, Rk4, Sampling, Trajectory, integrate_to_singularity,
};
use cohesion_model::swimmer::unit_norm_error;
use cohesion_model::{
    Contact, Divergence, EventFunction, FreeSwimmers, Kernel, Kernel2d, Kernel3d, ModelKind,
};

use super::initial::Initial;
use super::options::{RunOptions, Scheme};
use super::output::{ContactKind, EventKind, SimEvent, SimOutput};
use crate::error::{Result, StudyError};

/// The run of `initial` sampled every `output_dt`, on the field of its model.
pub(super) fn dispatch(initial: &Initial, run: &RunOptions, output_dt: f64) -> Result<SimOutput> {
    let initial = initial.clone();
    match (initial.model, initial.dim) {
        (ModelKind::ThreeD, 2) => go::<Kernel3d, 2>(initial, run, output_dt),
        (ModelKind::ThreeD, 3) => go::<Kernel3d, 3>(initial, run, output_dt),
        (ModelKind::TwoD, 2) => go::<Kernel2d, 2>(initial, run, output_dt),
        (ModelKind::Ring, 3) => go_rings(initial, run, output_dt),
        (m, d) => Err(StudyError::invalid(
            "model",
            m,
            format!("a model that runs in {d} dimensions"),
        )),
    }
}

fn go<K: Kernel, const D: usize>(
    initial: Initial,
    run: &RunOptions,
    output_dt: f64,
) -> Result<SimOutput> {
    let contact = Contact::new(run.charge_contact, run.body_contact)?;
    let lengths: Option<Vec<f64>> = initial
        .species
        .as_ref()
        .map(|s| s.iter().map(|s| s.length).collect());
    let (field, collision): (FreeSwimmers<K, D>, Box<dyn EventFunction>) =
        match (&initial.species, &lengths) {
            (Some(sp), Some(l)) => {
                contact.check_of::<D>(&initial.x0, l)?;
                (
                    FreeSwimmers::with_species(sp),
                    Box::new(contact.event_of::<D>(l.clone())),
                )
            }
            _ => {
                contact.check::<D>(&initial.x0)?;
                (
                    FreeSwimmers::new(initial.count),
                    Box::new(contact.event::<D>()),
                )
            }
        };
    let divergence = Divergence::<D>::new(run.divergence_radius)?;
    let mut events: Vec<&dyn EventFunction> = vec![collision.as_ref()];
    if !run.no_divergence {
        events.push(&divergence);
    }
    let traj = integrate_with(&field, &initial.x0, run, &events, output_dt)?;
    let events = traj
        .events
        .iter()
        .map(|e| describe::<D>(&contact, lengths.as_deref(), e))
        .collect();
    Ok(finish::<D>(initial, run.integrator, traj, events))
}

/// The simulation result, with the largest | |n| − 1 | over the samples.
fn finish<const D: usize>(
    initial: Initial,
    integrator: Scheme,
    traj: Trajectory,
    events: Vec<SimEvent>,
) -> SimOutput {
    let unit_norm_error = (0..traj.len())
        .map(|k| unit_norm_error::<D>(traj.state(k)))
        .fold(0.0, f64::max);
    SimOutput {
        initial,
        integrator,
        traj,
        events,
        unit_norm_error,
    }
}

/// Integrates `field` from `x0` with the scheme, tolerances and limits of `run`.
fn integrate_with<F: cohesion_model::VectorField>(
    field: &F,
    x0: &[f64],
    run: &RunOptions,
    events: &[&dyn EventFunction],
    output_dt: f64,
) -> Result<Trajectory> {
    let opts = IntegrateOptions {
        max_steps: run.max_steps,
        sampling: Sampling::Every(output_dt),
    };
    integrate_scheme(field, x0, run, events, opts).map_err(|e| steps_hint(e, run))
}

/// The step limit reached, as an error naming `max_steps` with the remedy of the
/// scheme (a fixed-step run is checked before it starts: see
/// [`RunOptions::validate`]).
fn steps_hint(e: cohesion_analysis::AnalysisError, run: &RunOptions) -> StudyError {
    match e {
        cohesion_analysis::AnalysisError::TooManySteps { t, steps } => {
            let remedy = match run.integrator {
                Scheme::Dop853 => "raise it, or loosen rtol and atol",
                Scheme::Rk4 => "raise it, or take a larger dt",
            };
            StudyError::invalid(
                "max_steps",
                steps,
                format!(
                    "enough steps for {} to reach t_end = {}: it gave up at t = {t}; {remedy}",
                    run.integrator, run.t_end
                ),
            )
        }
        other => other.into(),
    }
}

/// Integrates with the scheme of `run`. The fields of swimmers and rings are
/// singular only where two charges (or cores) meet, so the collision (event 0)
/// stands for a step-size underflow: a contact distance too small for the
/// integrator to resolve still ends the run as a collision
/// ([`integrate_to_singularity`]).
fn integrate_scheme<F: cohesion_model::VectorField>(
    field: &F,
    x0: &[f64],
    run: &RunOptions,
    events: &[&dyn EventFunction],
    opts: IntegrateOptions,
) -> std::result::Result<Trajectory, cohesion_analysis::AnalysisError> {
    let start = (0.0, x0);
    match run.integrator {
        Scheme::Dop853 => {
            let mut s = Dop853::with_tolerances(run.rtol, run.atol)?;
            integrate_to_singularity(field, &mut s, start, run.t_end, events, opts, 0)
        }
        Scheme::Rk4 => {
            let mut s = Rk4::new(run.dt)?;
            integrate_to_singularity(field, &mut s, start, run.t_end, events, opts, 0)
        }
    }
}

/// Vortex rings: the N-ring field, ring collision (core to core within the charge
/// contact distance) and divergence.
fn go_rings(initial: Initial, run: &RunOptions, output_dt: f64) -> Result<SimOutput> {
    let model = cohesion_model::RingModel::standard();
    let collision = cohesion_model::RingCollision {
        model,
        distance: run.charge_contact,
    };
    if collision.closest(&initial.x0) <= run.charge_contact {
        return Err(StudyError::failed(
            "the rings overlap at the start",
            format!(
                "their cores are closer than the contact distance {}",
                run.charge_contact
            ),
        ));
    }
    let divergence = Divergence::<3>::new(run.divergence_radius)?;
    let mut events: Vec<&dyn EventFunction> = vec![&collision];
    if !run.no_divergence {
        events.push(&divergence);
    }
    let field = cohesion_model::Rings {
        model,
        count: initial.count,
    };
    let traj = integrate_with(&field, &initial.x0, run, &events, output_dt)?;
    let events = traj
        .events
        .iter()
        .map(|e| {
            let hit = e.kind == "collision";
            SimEvent {
                kind: kind_of(e),
                t: e.t,
                swimmers: None,
                contact: hit.then_some(ContactKind::Core),
                distance: if hit {
                    collision.closest(&e.state)
                } else {
                    Divergence::<3>::diameter(&e.state)
                },
            }
        })
        .collect();
    Ok(finish::<3>(initial, run.integrator, traj, events))
}

fn kind_of(e: &EventRecord) -> EventKind {
    if e.kind == "collision" {
        EventKind::Collision
    } else {
        EventKind::Divergence
    }
}

/// The event with its details; the swimmers numbered from 1.
fn describe<const D: usize>(
    contact: &Contact,
    lengths: Option<&[f64]>,
    e: &EventRecord,
) -> SimEvent {
    if e.kind == "collision" {
        let g = match lengths {
            Some(l) => contact.gap_of::<D>(&e.state, l),
            None => contact.gap::<D>(&e.state),
        };
        SimEvent {
            kind: EventKind::Collision,
            t: e.t,
            swimmers: Some([g.i + 1, g.j + 1]),
            contact: Some(ContactKind::of_gap(g.what)),
            distance: g.distance,
        }
    } else {
        SimEvent {
            kind: kind_of(e),
            t: e.t,
            swimmers: None,
            contact: None,
            distance: Divergence::<D>::diameter(&e.state),
        }
    }
}
