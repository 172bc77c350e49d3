//! The changes of type along a traced family, located to the corrector's accuracy.
//!
//! Between consecutive samples whose types differ, the test function that changed
//! sign (c₂, τ or τ² − 4c₂ of [`super::spectrum`], in that order of precedence) is
//! followed along the curve between them, y(h) = the corrected point on the
//! hyperplane tᵀ(y − xᵢ) = h, and its zero found by Brent's method on h (R. P.
//! Brent, *Algorithms for Minimization without Derivatives*, 1973, ch. 4) to 1e-13:
//! every evaluation is a zero of F (|F| ≤ `tol`) and the bracket in h is 1e-13 wide,
//! so the point is located on the family to about 1e-13 (what Newton's method on
//! the augmented system {F = 0, test = 0} would give, without its derivatives).

use cohesion_analysis::brent::brent_root;
use cohesion_model::pair::wrap_angle;

use super::corrector::correct;
use super::field::{SearchField, diff, distance};
use super::options::SearchOptions;
use super::spectrum::{Spectrum, invariants};
use super::trace::Node;
use super::types::{ChangeKind, ChangePoint};

/// The bracket width in h of the located changes.
pub const LOCATE_TOL: f64 = 1e-13;

/// Which test function changed sign between two Jacobians' invariants, with its
/// kind: c₂ (index 1), then τ with c₂ > 0 (0), then τ² − 4c₂ (2).
fn which(a: &[f64; 3], b: &[f64; 3]) -> Option<(usize, ChangeKind)> {
    let flips = |k: usize| (a[k] > 0.0) != (b[k] > 0.0);
    if flips(1) {
        Some((1, ChangeKind::ZeroEigenvalue))
    } else if flips(0) && a[1] > 0.0 && b[1] > 0.0 {
        Some((0, ChangeKind::HopfLike))
    } else if flips(2) {
        Some((2, ChangeKind::NodeFocus))
    } else {
        None
    }
}

/// The test function `k` at the point of the family at parameter h from `x`.
fn test_at<F: SearchField>(field: &F, o: &SearchOptions, x: &Node, h: f64, k: usize) -> f64 {
    correct(field, &x.q, &x.t, h, o.tol).map_or(f64::NAN, |c| {
        invariants(&field.field_and_jacobian(&c.y).1)[k]
    })
}

/// The located change between nodes `a` and `b` of types `from` and `to`.
fn locate<F: SearchField>(
    field: &F,
    o: &SearchOptions,
    (a, b): (&Node, &Node),
    (from, to): (&Spectrum, &Spectrum),
) -> ChangePoint {
    let ia = invariants(&field.field_and_jacobian(&a.q).1);
    let ib = invariants(&field.field_and_jacobian(&b.q).1);
    let mut point = ChangePoint {
        kind: ChangeKind::Tolerance,
        state: [b.q[0], b.q[1], wrap_angle(b.q[2])],
        arclength: b.s,
        from: from.label(),
        to: to.label(),
        test: f64::NAN,
        bracket: b.s - a.s,
    };
    let Some((k, kind)) = which(&ia, &ib) else {
        return point;
    };
    let d = diff(&b.q, &a.q);
    let hb = (0..3).map(|i| a.t[i] * d[i]).sum::<f64>();
    let g = |h: f64| test_at(field, o, a, h, k);
    let h = brent_root(g, 0.0, hb, ia[k], ib[k], LOCATE_TOL);
    if let Some(c) = correct(field, &a.q, &a.t, h, o.tol) {
        point.kind = kind;
        point.state = [c.y[0], c.y[1], wrap_angle(c.y[2])];
        point.arclength = a.s + distance(&c.y, &a.q);
        point.test = invariants(&field.field_and_jacobian(&c.y).1)[k];
        point.bracket = LOCATE_TOL;
    }
    point
}

/// Every change of type along `nodes` (types `spectra`, one per node).
pub fn changes<F: SearchField>(
    field: &F,
    o: &SearchOptions,
    nodes: &[Node],
    spectra: &[Spectrum],
) -> Vec<ChangePoint> {
    (1..nodes.len())
        .filter(|&i| spectra[i - 1].label() != spectra[i].label())
        .map(|i| {
            locate(
                field,
                o,
                (&nodes[i - 1], &nodes[i]),
                (&spectra[i - 1], &spectra[i]),
            )
        })
        .collect()
}
