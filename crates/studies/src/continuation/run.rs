//! The continuation of a pair's equilibrium or orbit in one of its ratios.

use cohesion_analysis::bifurcation::{
    Branch, BranchOptions, CycleOptions, continue_cycles, continue_equilibria,
};
use cohesion_model::{Contact, Kernel, Kernel2d, Kernel3d, ModelKind, PairModel, PairParameters};

use super::field::PairInParameter;
use super::options::ContinueOptions;
use crate::error::{Result, StudyError};

/// A continued branch of the pair, with what it was computed from.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PairBranch {
    /// Model (3d or 2d).
    pub model: ModelKind,
    /// The options.
    pub options: ContinueOptions,
    /// The branch: points in order, special points labelled (`parameter` is μ, `x` is
    /// (Δx, Δy, Δθ) — for orbits the point on the phase condition).
    pub branch: Branch,
    /// Why it stopped: the engine's reason, or `contact` / `separation` where the
    /// points beyond were cut off.
    pub stop: String,
}

/// Continues the equilibrium (or, with `orbit`, the periodic orbit) of `o.start` of
/// the `model` pair in `o.parameter` from `o.from` towards `o.to`.
pub fn continue_pair(model: ModelKind, o: &ContinueOptions) -> Result<PairBranch> {
    o.validate()?;
    match model {
        ModelKind::ThreeD => run::<Kernel3d>(model, o),
        ModelKind::TwoD => run::<Kernel2d>(model, o),
        ModelKind::Ring => Err(StudyError::invalid(
            "model",
            "ring",
            "3d or 2d (the ring pair has no speed or length ratio)",
        )),
    }
}

fn run<K: Kernel>(model: ModelKind, o: &ContinueOptions) -> Result<PairBranch> {
    let other = o.parameter.other();
    let base = o
        .parameter
        .with(&other.with(&PairParameters::IDENTICAL, o.other)?, o.from)?;
    let field = PairInParameter::<K>::new(o.parameter, base);
    let mut branch_opts = BranchOptions {
        mu_min: o.from.min(o.to),
        mu_max: o.from.max(o.to),
        direction: (o.to - o.from).signum(),
        ..BranchOptions::default()
    };
    let c = &mut branch_opts.continuation;
    (c.step, c.max_step, c.max_points) = (o.step, o.max_step, o.max_points);
    let failed =
        |e: cohesion_analysis::AnalysisError| StudyError::failed("continuation", e.to_string());
    let branch = if o.orbit {
        let period = match o.period {
            Some(t) => t,
            None => crate::orbit::first_return(&field.pair(o.from), o.start)?,
        };
        let mut co = CycleOptions::default();
        let tol = co.branch.continuation.tol;
        co.branch = branch_opts;
        (
            co.branch.continuation.tol,
            co.branch.continuation.branch_points,
        ) = (tol, false);
        continue_cycles(&field, &o.start, period, o.from, &co).map_err(failed)?
    } else {
        continue_equilibria(&field, &o.start, o.from, &branch_opts).map_err(failed)?
    };
    Ok(cut(model, o, &field, branch))
}

/// The branch up to its first point in contact or beyond the maximum separation.
fn cut<K: Kernel>(
    model: ModelKind,
    o: &ContinueOptions,
    field: &PairInParameter<K>,
    mut branch: Branch,
) -> PairBranch {
    let contact = Contact::default();
    let stop_at = branch.points.iter().position(|p| {
        let q = [p.x[0], p.x[1], p.x[2]];
        if field.pair(p.parameter).gap(&contact, &q) <= 0.0 {
            return true;
        }
        q[0].hypot(q[1]) > o.max_separation
    });
    let mut stop = branch.stop.to_string();
    if let Some(k) = stop_at {
        let q = &branch.points[k].x;
        stop = if q[0].hypot(q[1]) > o.max_separation {
            "separation".into()
        } else {
            "contact".into()
        };
        branch.points.truncate(k);
        branch.stability_changes.retain(|c| c.after < k);
    }
    PairBranch {
        model,
        options: *o,
        branch,
        stop,
    }
}
