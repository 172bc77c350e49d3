//! Families of symmetric relative periodic orbits by pseudo-arclength continuation.
//!
//! Every point of Fix(S) with a return to it lies on a periodic orbit, so the
//! symmetric orbits through the line p + u **t** (**t** the fixed set's tangent at
//! fixed Δθ) form a one-parameter family: the curve g(u, τ) = σ_S(φ_τ(p + u **t**)) = 0
//! in (u, τ), continued by pseudo-arclength ([`continue_curve`], Keller's method) in
//! both directions from the refined start (u = 0). The family is followed only while
//! its members are physical periodic motions: it ends where the start configuration
//! reaches contact (or stops being periodic, by the classifier). Its special points
//! (folds along the fixed set, extrema of the period) are located on the curve and
//! listed among the members ([`Member::special`], module `members`).

use cohesion_model::symmetry::FixedSet;
use cohesion_model::{Jacobian, Kernel, ModelKind, PairModel, PlanarPair};

use super::members::{Member, branch};
use super::options::FamilyOptions;
use super::refine::refine_pair;
use super::report::OrbitReport;
use crate::error::Result;

/// A family: the refined start and the members in order of u.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Family {
    /// The refined start (u = 0).
    pub base: OrbitReport,
    /// The members, by increasing u.
    pub members: Vec<Member>,
}

/// The family in a few numbers.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FamilySummary {
    /// Members computed.
    pub members: usize,
    /// The reversor whose fixed set the members start on.
    pub symmetry: FixedSet,
    /// The refined start.
    pub start: [f64; 3],
    /// The shortest and the longest period, if there are members.
    pub period_range: Option<[f64; 2]>,
    /// The range of u, if there are members.
    pub u_range: Option<[f64; 2]>,
}

impl Family {
    /// The [`FamilySummary`].
    pub fn summary(&self) -> FamilySummary {
        let range = |f: &dyn Fn(&Member) -> f64| {
            (!self.members.is_empty()).then(|| {
                self.members
                    .iter()
                    .map(f)
                    .fold([f64::INFINITY, f64::NEG_INFINITY], |[a, b], v| {
                        [a.min(v), b.max(v)]
                    })
            })
        };
        FamilySummary {
            members: self.members.len(),
            symmetry: self.base.symmetry,
            start: self.base.state,
            period_range: range(&|m| m.period),
            u_range: range(&|m| m.u),
        }
    }
}

/// Continues the family through `from` for kernel `K`.
pub fn family<K: Kernel>(model: ModelKind, from: [f64; 3], o: &FamilyOptions) -> Result<Family> {
    family_pair(model, PlanarPair::<K>::new(), from, o)
}

/// Continues the family through `from` for a run-time model.
pub fn family_model(model: ModelKind, from: [f64; 3], o: &FamilyOptions) -> Result<Family> {
    crate::with_pair!(model, pair => family_pair(model, pair, from, o))
}

/// Continues the family through `from` (refined first) for any pair model with a
/// Jacobian.
pub fn family_pair<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    from: [f64; 3],
    o: &FamilyOptions,
) -> Result<Family> {
    o.validate()?;
    let base = refine_pair(model, pair, from, &o.refine())?;
    let mut members = Vec::new();
    for sgn in [-1.0, 1.0] {
        members.extend(branch(&pair, &base, sgn, o)?);
    }
    if o.multipliers {
        for m in &mut members {
            m.floquet(&pair, o.rtol)?;
        }
    }
    Ok(Family { base, members })
}
