//! The invariant co-linear line Δx = 0, Δθ = π (the mirror's fixed set): the motion is
//! one-dimensional, y' = F_y(0, y, π), and ends in contact, separation or the facing
//! equilibrium.

use cohesion_analysis::{IntegrateOptions, Sampling, Termination, integrate};
use cohesion_model::{Contact, PairModel};

use super::classification::Classification;
use super::events::{ColinearOpposed, Converged, LineCollision, LineDivergence};
use crate::classify::options::solver;
use crate::error::Result;
use crate::{ClassifyOptions, MotionClass};

/// Classifies the co-linear, opposed start at separation `y`.
pub(super) fn classify<P: PairModel>(
    field: P,
    contact: Contact,
    y: f64,
    radius: f64,
    residual: f64,
    o: &ClassifyOptions,
) -> Result<Classification> {
    let line = ColinearOpposed(field);
    let conv = Converged(&line, o.equilibrium_tol);
    let col = LineCollision(contact, field);
    let div = LineDivergence(radius);
    let tr = integrate(
        &line,
        &mut solver::<1>(o.rtol)?,
        0.0,
        &[y],
        o.t_max,
        &[&col, &div, &conv],
        IntegrateOptions {
            max_steps: 2_000_000,
            sampling: Sampling::Ends,
        },
    )?;
    let t = tr.t_final();
    let (class, t_event, reason) = match tr.termination {
        Termination::Event(0) => (MotionClass::Collision, Some(t), "the swimmers meet"),
        Termination::Event(1) => (MotionClass::Divergence, Some(t), "the swimmers separate"),
        Termination::Event(_) => (
            MotionClass::Following,
            Some(t),
            "converges to the facing equilibrium",
        ),
        Termination::EndTime => (MotionClass::Undetermined, None, "no event before t_max"),
    };
    Ok(Classification {
        evaluations: tr.stats.evaluations,
        ..Classification::simple(
            class,
            t_event,
            residual,
            format!("co-linear, opposed: {reason}"),
        )
    })
}
