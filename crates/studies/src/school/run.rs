//! The school run: chunks of `metrics_dt` on the N-swimmer field with the contact
//! event; at a collision the run stops or, with `remove`, takes the pair out and goes
//! on from the collision time within the chunk. RK4 restarts exactly at the chunk
//! ends, so a resumed run repeats the steps of a run straight through. Checkpoints
//! (snapshots with `checkpoint`) are at t = 0, at every multiple of `snapshot_dt`
//! (counted from t = 0, not from the resume) and at the end time.

use cohesion_analysis::{
    Dop853, IntegrateOptions, Rk4, Sampling, Termination, Trajectory, integrate,
};
use cohesion_model::fmm::{FmmParams, FmmSwimmers};
use cohesion_model::metrics::metrics;
use cohesion_model::tree::TreeSwimmers;
use cohesion_model::{
    Contact, EventFunction, FreeSwimmers, Kernel, Kernel2d, Kernel3d, ModelKind, VectorField,
};

use super::options::{CollisionPolicy, SchoolOptions, Summation};
use super::state::{
    Collision, FinalMetrics, MetricsRow, SchoolRun, SchoolSink, SchoolState, SchoolSummary, Start,
};
use crate::error::{Result, StudyError};
use crate::progress::Progress;
use crate::simulate::{ContactKind, Scheme};

/// Runs a school from `start` to `options.t_end`, handing the metrics, collisions
/// and snapshots to `sink` and one step of `progress` per `metrics_dt`. The progress
/// observer may cancel between chunks (`StudyError::Cancelled`): the state at that
/// chunk end is then a checkpoint (a snapshot with `checkpoint`, unless the last
/// one was already there), so a resumed run goes on from it.
pub fn run_school(
    start: Start,
    options: &SchoolOptions,
    sink: &mut dyn SchoolSink,
    progress: &dyn Progress,
) -> Result<SchoolRun> {
    options.validate()?;
    let r = match options.model {
        ModelKind::ThreeD => go::<Kernel3d, 3>(start, options, sink, progress),
        _ => go::<Kernel2d, 2>(start, options, sink, progress),
    };
    progress.finish();
    r
}

fn go<K: Kernel, const D: usize>(
    start: Start,
    a: &SchoolOptions,
    sink: &mut dyn SchoolSink,
    progress: &dyn Progress,
) -> Result<SchoolRun> {
    let mut s = match start {
        Start::Resume(s) => s,
        Start::Fresh(x) => {
            let s = SchoolState::start(x, D);
            let m = metrics::<D>(&s.state, a.cohesion_distance);
            sink.metrics(&MetricsRow::new(0.0, &m))?;
            sink.snapshot(&s, &m.labels, true)?;
            s
        }
    };
    let contact = Contact::default().event::<D>();
    let chunks = ((a.t_end - s.t) / a.metrics_dt).ceil().max(0.0) as u64;
    progress.start(chunks as usize, 0);
    let every = a.rows_per_snapshot();
    let mut k = 0u64;
    let mut stop: Option<Collision> = None;
    // The time of the last checkpoint: the start's (t = 0, or the resumed one's).
    let mut checkpoint = s.t;
    while s.t < a.t_end - 1e-12 {
        if progress.cancelled() {
            if checkpoint != s.t {
                let m = metrics::<D>(&s.state, a.cohesion_distance);
                sink.snapshot(&s, &m.labels, true)?;
            }
            return Err(StudyError::Cancelled {
                done: k as usize,
                total: chunks as usize,
            });
        }
        // The next row's time from its number, not by accumulation: row k is at
        // k·metrics_dt exactly as in a run straight through (no drift, no extra row).
        let t1 = (((s.t / a.metrics_dt).round() + 1.0) * a.metrics_dt).min(a.t_end);
        // One chunk; with `remove`, each collision inside it takes out the pair and
        // the chunk goes on from the collision time.
        while s.t < t1 - 1e-12 && stop.is_none() {
            let tr = chunk::<K, D>(a, &s, t1, &contact)?;
            s.state = tr.final_state().to_vec();
            s.t = tr.t_final();
            if matches!(tr.termination, Termination::Event(_)) {
                stop = collide::<D>(a, &mut s, sink)?;
            }
        }
        let m = metrics::<D>(&s.state, a.cohesion_distance);
        sink.metrics(&MetricsRow::new(s.t, &m))?;
        k += 1;
        progress.advance(1);
        if stop.is_some() {
            sink.snapshot(&s, &m.labels, false)?;
            break;
        }
        // The snapshots keep the schedule of the time, not of this process's chunks, so
        // a resumed run writes the snapshots of a run straight through.
        let row = (s.t / a.metrics_dt).round() as u64;
        if (a.on_metrics_grid(s.t) && row.is_multiple_of(every)) || s.t >= a.t_end - 1e-12 {
            sink.snapshot(&s, &m.labels, true)?;
            checkpoint = s.t;
        }
    }
    let m = metrics::<D>(&s.state, a.cohesion_distance);
    let summary = SchoolSummary {
        swimmers: s.initial_count,
        alive: s.swimmers.len(),
        t_final: s.t,
        stopped: stop.as_ref().map(|c| {
            format!(
                "collision of swimmers {} and {} at t = {:.6} ({} distance {:.3e})",
                c.swimmers[0], c.swimmers[1], c.t, c.contact, c.distance
            )
        }),
        stopped_by: stop,
        last: FinalMetrics {
            subgroups: m.sizes,
            diverged_fraction: m.diverged_fraction,
            polarisation: m.polarisation,
            milling: m.milling,
        },
    };
    Ok(SchoolRun {
        summary,
        state: s,
        subgroups: m.labels,
    })
}

/// A collision at the end of a chunk: reported, then the run stops (returned) or the
/// pair is taken out.
fn collide<const D: usize>(
    a: &SchoolOptions,
    s: &mut SchoolState,
    sink: &mut dyn SchoolSink,
) -> Result<Option<Collision>> {
    let g = Contact::default().gap::<D>(&s.state);
    let c = Collision {
        t: s.t,
        swimmers: [s.swimmers[g.i], s.swimmers[g.j]],
        contact: ContactKind::of_gap(g.what),
        distance: g.distance,
    };
    sink.collision(&c)?;
    if a.on_collision == CollisionPolicy::Stop || s.state.len() / (2 * D) <= 3 {
        return Ok(Some(c));
    }
    for i in [g.i.max(g.j), g.i.min(g.j)] {
        s.state.drain(2 * D * i..2 * D * (i + 1));
        s.swimmers.remove(i);
    }
    Ok(None)
}

/// The integration from `s` to `t1` on the field of the chosen summation.
fn chunk<K: Kernel, const D: usize>(
    a: &SchoolOptions,
    s: &SchoolState,
    t1: f64,
    contact: &dyn EventFunction,
) -> Result<Trajectory> {
    let count = s.state.len() / (2 * D);
    match a.summation {
        Summation::Fmm => {
            let field = FmmSwimmers::new(count, FmmParams::for_accuracy(a.accuracy));
            step(a, &field, s.t, &s.state, t1, contact)
        }
        Summation::Tree => {
            let field = TreeSwimmers::new(count, a.theta);
            step(a, &field, s.t, &s.state, t1, contact)
        }
        Summation::Direct => step(
            a,
            &FreeSwimmers::<K, D>::new(count),
            s.t,
            &s.state,
            t1,
            contact,
        ),
    }
}

/// One chunk of the integration with the chosen scheme.
fn step<F: VectorField>(
    a: &SchoolOptions,
    field: &F,
    t: f64,
    x: &[f64],
    t1: f64,
    contact: &dyn EventFunction,
) -> Result<Trajectory> {
    let opts = IntegrateOptions {
        max_steps: 100_000_000,
        sampling: Sampling::Ends,
    };
    Ok(match a.integrator {
        Scheme::Rk4 => integrate(field, &mut Rk4::new(a.dt)?, t, x, t1, &[contact], opts)?,
        Scheme::Dop853 => integrate(
            field,
            &mut Dop853::with_tolerances(a.rtol, a.rtol * 1e-2)?,
            t,
            x,
            t1,
            &[contact],
            opts,
        )?,
    })
}
