//! One branch of the unstable manifold of a saddle of the locus: followed by DOP853
//! (Hairer, Nørsett & Wanner 1993) until it approaches an equilibrium, collides or
//! diverges, and, if it approaches, refined with projection boundary conditions
//! (Beyn 1990, `cohesion_analysis::heteroclinic`).

use cohesion_analysis::{
    ConnectionProblem, Dop853, IntegrateOptions, NewtonOptions, Sampling, Termination, Trajectory,
    integrate, newton, real_eigenpairs,
};
use cohesion_model::nalgebra::DVector;
use cohesion_model::{Contact, Direction, EventFunction, Jacobian, PairModel};

use super::locus::{centre_target, jacobian, target_fn};
use super::types::{Connection, ConnectionOutcome, SourceCurve};
use crate::classify::planar::{CollisionEv, DivergenceEv};
use crate::error::{Result, StudyError};

/// The approach of an equilibrium away from the source: |F| ≤ `tol` at a distance of
/// at least `min_distance` from `from`.
struct Approach<'a, P> {
    from: &'a [f64],
    tol: f64,
    min_distance: f64,
    field: P,
}

impl<P: PairModel> EventFunction for Approach<'_, P> {
    fn name(&self) -> &str {
        "approach"
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        let f = self.field.field(&[x[0], x[1], x[2]]);
        let fnorm = f.iter().map(|v| v * v).sum::<f64>().sqrt();
        let d = ((x[0] - self.from[0]).powi(2)
            + (x[1] - self.from[1]).powi(2)
            + (x[2] - self.from[2]).powi(2))
        .sqrt();
        (fnorm - self.tol).max(self.min_distance - d)
    }
    fn direction(&self) -> Direction {
        Direction::Decreasing
    }
}

fn states(tr: &Trajectory) -> Vec<[f64; 3]> {
    (0..tr.len())
        .map(|k| [tr.state(k)[0], tr.state(k)[1], tr.state(k)[2]])
        .collect()
}

/// Follows the branch on `side` of the unstable manifold of `pa`, starting at
/// pa + side · ε v_u; returns the branch and, if it connects, the refined target.
pub(super) fn branch<P: PairModel + Jacobian>(
    pair: P,
    curve: SourceCurve,
    pa: [f64; 3],
    side: f64,
    eps: f64,
) -> Result<(Connection, Option<[f64; 3]>)> {
    let pairs = real_eigenpairs(&jacobian(&pair, &pa))?;
    let (lambda, vu) = (pairs[0].0, pairs[0].1.clone() * side);
    let x0: Vec<f64> = (0..3).map(|i| pa[i] + eps * vu[i]).collect();
    let scale = pa[0].hypot(pa[1]);
    // Numerically a connection passes the target at the distance the errors allow
    // (~1e-6 here) and leaves again: the approach counts once |F| ≤ 1e-5 λ.
    let ev_app = Approach {
        from: &pa,
        tol: 1e-5 * lambda,
        min_distance: 0.02 * scale + 0.01,
        field: pair,
    };
    let ev_col = CollisionEv(Contact::default(), pair);
    let ev_far = DivergenceEv(3.0 * scale + 10.0, 2);
    let mut s = Dop853::with_tolerances(1e-12, 1e-14)?;
    let tmax = 200.0 / lambda.max(1e-3);
    let tr = integrate(
        &pair,
        &mut s,
        0.0,
        &x0,
        tmax,
        &[&ev_app, &ev_col, &ev_far],
        IntegrateOptions {
            max_steps: 10_000_000,
            sampling: Sampling::Steps,
        },
    )?;
    let c = Connection {
        from: pa,
        side,
        outcome: match tr.termination {
            Termination::Event(0) => ConnectionOutcome::Connection,
            Termination::Event(1) => ConnectionOutcome::Collision,
            Termination::Event(_) => ConnectionOutcome::Divergence,
            Termination::EndTime => ConnectionOutcome::Undetermined,
        },
        to: None,
        unstable_eigenvalue: lambda,
        stable_eigenvalue_at_target: None,
        residual: None,
        end_field_norms: None,
        time: None,
        length: None,
        end_distance: None,
        arrival_alignment: None,
        error_estimate: None,
        path: states(&tr),
    };
    if c.outcome != ConnectionOutcome::Connection {
        return Ok((c, None));
    }
    refine(pair, curve, c, &x0, &tr)
}

/// Refines a branch that approached the locus: the target from the centre
/// projection, the defect from the unstable projection, the path resampled.
fn refine<P: PairModel + Jacobian>(
    pair: P,
    curve: SourceCurve,
    mut c: Connection,
    x0: &[f64],
    tr: &Trajectory,
) -> Result<(Connection, Option<[f64; 3]>)> {
    let pa = c.from;
    let end = tr.final_state();
    let guess_target = [end[0], end[1]];
    // The target's parameter along its curve: Δx on the boundary, Δy on the line.
    let param = match curve {
        SourceCurve::Boundary => guess_target[0],
        SourceCurve::InLine => guess_target[1],
    };
    // Reversibility makes W^u(locus) = W^s(locus) here, so the unstable projection
    // holds for every long enough flight: fix the flight time at the approach and
    // solve the centre projection for the target.
    let t = tr.t_final();
    let target = centre_target(pair, curve, std::cell::Cell::new(guess_target[1]));
    let prob = ConnectionProblem::new(pair, x0.to_vec(), 1, &target, 1e-12).with_fixed_time(t);
    let r = newton(
        &prob,
        &[param],
        NewtonOptions {
            residual_tol: 1e-13,
            max_iter: 30,
            ..Default::default()
        },
    )
    .map_err(|e| StudyError::failed("refining the connection", e))?;
    let full = target_fn(pair, curve, std::cell::Cell::new(guess_target[1]));
    let (pb, lfull) = full(&[r.x[0]])?;
    let mut s2 = Dop853::with_tolerances(1e-12, 1e-14)?;
    let path = integrate(
        &pair,
        &mut s2,
        0.0,
        x0,
        t,
        &[],
        IntegrateOptions {
            max_steps: 10_000_000,
            sampling: Sampling::Every(t / 2000.0),
        },
    )?;
    let pts = states(&path);
    let length = pts
        .windows(2)
        .map(|w| {
            ((w[1][0] - w[0][0]).powi(2)
                + (w[1][1] - w[0][1]).powi(2)
                + (w[1][2] - w[0][2]).powi(2))
            .sqrt()
        })
        .sum();
    let xe = path.final_state();
    let d = DVector::from_column_slice(xe) - DVector::from_column_slice(&pb);
    // The unstable projection: zero for a connection (up to O(|d|²) and rounding).
    let defect = (lfull.row(0) * &d)[0].abs();
    let tpairs = real_eigenpairs(&jacobian(&pair, &pb))?;
    let vs = &tpairs[2].1;
    let norm = |q: &[f64]| {
        pair.field(&[q[0], q[1], q[2]])
            .iter()
            .map(|v| v * v)
            .sum::<f64>()
            .sqrt()
    };
    let to = [pb[0], pb[1], pb[2]];
    c.to = Some(to);
    c.stable_eigenvalue_at_target = Some(tpairs[2].0);
    c.residual = Some(r.residual().max(defect));
    c.end_field_norms = Some([norm(&pa), norm(&pb)]);
    c.time = Some(t);
    c.length = Some(length);
    c.end_distance = Some(d.norm());
    c.arrival_alignment = Some((d.dot(vs) / d.norm()).abs());
    c.path = pts;
    Ok((c, Some(to)))
}
