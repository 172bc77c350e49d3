//! Unequal swimmers: periodicity read off a Poincaré section, without a reversor.
//!
//! For u, λ ≠ 1 the exchange E is not a symmetry, so R = E∘T and M∘R are not
//! reversors (module doc of [`super`]; `docs/classifier.md`, "Unequal swimmers").
//! What survives is the mirror M(q) = (−Δx, Δy, −Δθ), F(Mq) = M F(q), and the time
//! reversal T(q) = (−Δx, −Δy, Δθ), F(Tq) = −T F(q), whose fixed set (d = 0) is a
//! line in contact, as is that of M∘T, {Δy = 0, Δθ = 0}: an orbit meets neither
//! generically, and periodic orbits need not be symmetric (they may attract).
//!
//! So the reduced field is integrated (DOP853, the classifier's tolerances) in
//! chunks of 100, 200, 400, … to `t_max`, with the events collision, divergence and
//! the section Σ = {d·ḋ = 0, |d| at a local maximum} (as the non-planar classifier
//! does, the non-planar classifier module). The section points Pₖ, taken in
//! (Δx, Δy, cos Δθ, sin Δθ), are read after each chunk:
//!
//! * **periodic with k returns** (k = 1..8): |P_i − P_{i+k}| < `PERIODIC_TOL`·(1 + max|d|)
//!   for the last `CONFIRM` (3) i: the motion has converged to a fixed point of the
//!   k-th return map, a relative periodic orbit (a limit cycle when the distances
//!   decayed before: the `contraction` ratio). Its period is t_n − t_{n−k}, and the
//!   lab-frame evidence (braid, orbit, …; `evidence.rs`) is that of the cycle,
//!   started from the last section point;
//! * **following**: |F| ≤ `equilibrium_tol` at the end of a chunk, or the section
//!   points converge onto a relative equilibrium (|F(P)| < [`EQUILIBRIUM_SECTION`]);
//! * at `t_max`: **quasi-periodic** when the points lie on a smooth invariant circle
//!   of the return map (`cohesion_analysis::torus`, the non-planar thresholds) without
//!   contracting, else **undetermined**.

use cohesion_analysis::{
    EventRecord, IntegrateOptions, Sampling, Termination, integrate_to_singularity,
};
use cohesion_model::{Contact, Direction, EventFunction, PairModel};

use super::classification::{Classification, Cycle};
use super::events::{CollisionEv, DivergenceEv};
use super::sections::{PERIODIC_TOL, at_t_max, embed, periodic};
use crate::classify::options::solver;
use crate::error::Result;
use crate::{ClassifyOptions, MotionClass};

/// A section point converged with |F| below this is a relative equilibrium.
pub const EQUILIBRIUM_SECTION: f64 = 1e-6;

/// Σ: d·ḋ = 0 with |d| at a maximum (non-terminal).
pub(super) struct SeparationMax<P>(pub(super) P);
impl<P: PairModel> EventFunction for SeparationMax<P> {
    fn name(&self) -> &str {
        "max separation"
    }
    fn terminal(&self) -> bool {
        false
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        let f = self.0.field(&[x[0], x[1], x[2]]);
        x[0] * f[0] + x[1] * f[1]
    }
    fn direction(&self) -> Direction {
        Direction::Decreasing
    }
}

/// Classifies the motion of unequal swimmers from `q0` (module doc).
pub(super) fn classify<P: PairModel>(
    field: P,
    contact: Contact,
    q0: [f64; 3],
    radius: f64,
    residual: f64,
    o: &ClassifyOptions,
) -> Result<Classification> {
    let (col, far, sec) = (
        CollisionEv(contact, field),
        DivergenceEv(radius, 2),
        SeparationMax(field),
    );
    let events: [&dyn EventFunction; 3] = [&col, &far, &sec];
    let opts = IntegrateOptions {
        max_steps: 2_000_000,
        sampling: Sampling::Ends,
    };
    let mut stepper = solver::<3>(o.rtol)?;
    let (mut t, mut q, mut chunk) = (0.0, q0.to_vec(), 100.0f64);
    let mut sections: Vec<EventRecord> = Vec::new();
    let mut evaluations = 0;
    let decided = |class, t_event, reason: String, evaluations| Classification {
        evaluations,
        ..Classification::simple(class, t_event, residual, reason)
    };
    loop {
        let t_end = (t + chunk).min(o.t_max);
        let tr = integrate_to_singularity(&field, &mut stepper, (t, &q), t_end, &events, opts, 0)?;
        evaluations += tr.stats.evaluations;
        sections.extend(tr.events.iter().filter(|e| e.index == 2).cloned());
        let t_final = Some(tr.t_final());
        match tr.termination {
            Termination::Event(0) => {
                return Ok(decided(
                    MotionClass::Collision,
                    t_final,
                    "contact".into(),
                    evaluations,
                ));
            }
            Termination::Event(_) => {
                let reason = format!("separation above {radius} and growing");
                return Ok(decided(
                    MotionClass::Divergence,
                    t_final,
                    reason,
                    evaluations,
                ));
            }
            Termination::EndTime => {}
        }
        q = tr.final_state().to_vec();
        t = tr.t_final();
        let f = field.field(&[q[0], q[1], q[2]]);
        if norm(&f) <= o.equilibrium_tol {
            let reason = "converges to a relative equilibrium (|F| below equilibrium_tol)";
            return Ok(decided(
                MotionClass::Following,
                t_final,
                reason.into(),
                evaluations,
            ));
        }
        if let Some(c) = read(field, &sections, residual, o)? {
            let mut c = c;
            c.evaluations += evaluations;
            return Ok(c);
        }
        if t >= o.t_max {
            let mut c = at_t_max(&sections, residual);
            c.evaluations = evaluations;
            return Ok(c);
        }
        chunk *= 2.0;
    }
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn scale(sections: &[EventRecord]) -> f64 {
    1.0 + sections
        .iter()
        .map(|e| e.state[0].hypot(e.state[1]))
        .fold(0.0, f64::max)
}

/// A periodic class (or convergence to an equilibrium) if the section points repeat.
fn read<P: PairModel>(
    field: P,
    sections: &[EventRecord],
    residual: f64,
    o: &ClassifyOptions,
) -> Result<Option<Classification>> {
    let pts: Vec<[f64; 4]> = sections.iter().map(|e| embed(&e.state)).collect();
    let Some((k, repeat, contraction)) = periodic(&pts, PERIODIC_TOL * scale(sections)) else {
        return Ok(None);
    };
    let n = sections.len();
    let last = &sections[n - 1];
    let point = [last.state[0], last.state[1], last.state[2]];
    if norm(&field.field(&point)) < EQUILIBRIUM_SECTION {
        let reason = "the section points converge onto a relative equilibrium";
        return Ok(Some(Classification::simple(
            MotionClass::Following,
            Some(last.t),
            residual,
            reason.into(),
        )));
    }
    let period = last.t - sections[n - 1 - k].t;
    let times: Vec<f64> = sections[n - 1 - k..].iter().map(|e| e.t).collect();
    let why = match contraction {
        Some(r) if r < 1.0 => format!(
            "a limit cycle: the section point converges, repeating after {k} return(s) to {repeat:.1e}, contraction {r:.3} per period"
        ),
        _ => format!("the section point repeats after {k} return(s) to {repeat:.1e}"),
    };
    let mut c = super::evidence::evidence(field, point, period, times, residual, &why, o)?;
    c.cycle = Some(Cycle {
        point,
        returns: k,
        repeat,
        contraction,
        section_points: n,
    });
    Ok(Some(c))
}
