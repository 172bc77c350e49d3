//! Criteria 3–4 of [`super`]: the reduced field integrated (DOP853) until contact,
//! divergence, or the second crossing of the fixed set of one reversor, which proves a
//! symmetric periodic orbit (Lamb & Roberts 1998, "Time-reversal symmetry in dynamical
//! systems: a survey", §4: an orbit meeting Fix(S) twice is S-symmetric and periodic).

use cohesion_analysis::{IntegrateOptions, Sampling, Termination, integrate_to_singularity};
use cohesion_model::symmetry::FixedSet;
use cohesion_model::{Contact, EventFunction, PairModel};

use super::classification::Classification;
use super::events::{CollisionEv, DivergenceEv, Section};
use crate::classify::options::solver;
use crate::error::Result;
use crate::{ClassifyOptions, MotionClass};

/// How the integration ended.
pub(super) enum Outcome {
    /// Contact, divergence or nothing before `t_max`: the classification.
    Decided(Box<Classification>),
    /// Two crossings of one fixed set, at these times; the evaluations spent.
    Periodic {
        crossings: Vec<f64>,
        evaluations: usize,
    },
}

/// Integrates from `q0` in growing chunks (10, 15, 22.5, … time units) until an
/// outcome. A section event stops the integration only at the second return to its
/// fixed set (counting the chunks before): the integration never restarts on a
/// section, where the sign of the event function is ambiguous.
pub(super) fn two_returns<P: PairModel>(
    field: P,
    contact: Contact,
    q0: [f64; 3],
    radius: f64,
    residual: f64,
    o: &ClassifyOptions,
) -> Result<Outcome> {
    let (collision, divergence) = (CollisionEv(contact, field), DivergenceEv(radius, 2));
    let sets = [FixedSet::R, FixedSet::MR];
    let iopts = IntegrateOptions {
        max_steps: 2_000_000,
        sampling: Sampling::Ends,
    };
    let mut hits: [Vec<f64>; 2] = [Vec::new(), Vec::new()];
    for (k, set) in sets.into_iter().enumerate() {
        if Section(set, 2).value(0.0, &q0) == 0.0 {
            hits[k].push(0.0);
        }
    }
    let (mut t, mut q) = (0.0, q0);
    // One integrator for every chunk: each chunk starts it afresh (a new starting
    // step), on the buffers of the last.
    let mut stepper = solver::<3>(o.rtol)?;
    let (mut evaluations, mut chunk) = (0, 10.0);
    let decided = |class, t_event, reason: String, hits: &[Vec<f64>; 2], evaluations| {
        Outcome::Decided(Box::new(Classification {
            crossings: hits.iter().flatten().copied().collect(),
            evaluations,
            ..Classification::simple(class, t_event, residual, reason)
        }))
    };
    loop {
        if let Some(k) = (0..2).find(|&k| hits[k].len() >= 2) {
            let crossings = std::mem::take(&mut hits[k]);
            return Ok(Outcome::Periodic {
                crossings,
                evaluations,
            });
        }
        if t >= o.t_max {
            let reason = "no collision, divergence or second return to the fixed set of a reversor before t_max";
            return Ok(decided(
                MotionClass::Undetermined,
                None,
                reason.into(),
                &hits,
                evaluations,
            ));
        }
        let t_end = (t + chunk).min(o.t_max);
        chunk *= 1.5;
        let sections = [0, 1].map(|k| Section(sets[k], 2 - hits[k].len()));
        let events: [&dyn EventFunction; 4] = [&collision, &divergence, &sections[0], &sections[1]];
        // A contact closer than the integrator resolves is the collision (event 0).
        let tr = integrate_to_singularity(&field, &mut stepper, (t, &q), t_end, &events, iopts, 0)?;
        evaluations += tr.stats.evaluations;
        for e in tr.events.iter().filter(|e| e.index >= 2) {
            hits[e.index - 2].push(e.t);
        }
        let t_final = Some(tr.t_final());
        match tr.termination {
            Termination::Event(0) => {
                let c = decided(
                    MotionClass::Collision,
                    t_final,
                    "contact".into(),
                    &hits,
                    evaluations,
                );
                return Ok(c);
            }
            Termination::Event(2 | 3) => {} // the second return: periodic
            Termination::Event(_) => {
                let reason = format!("separation above {radius} and growing");
                return Ok(decided(
                    MotionClass::Divergence,
                    t_final,
                    reason,
                    &hits,
                    evaluations,
                ));
            }
            Termination::EndTime => {
                let x = tr.final_state();
                q = [x[0], x[1], x[2]];
                t = tr.t_final();
            }
        }
    }
}
