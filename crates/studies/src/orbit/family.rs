//! Families of symmetric relative periodic orbits by pseudo-arclength continuation.
//!
//! Every point of Fix(S) with a return to it lies on a periodic orbit, so the
//! symmetric orbits through the line p + u **t** (**t** the fixed set's tangent at
//! fixed Δθ) form a one-parameter family: the curve g(u, τ) = σ_S(φ_τ(p + u **t**)) = 0
//! in (u, τ), continued by pseudo-arclength ([`continue_curve`], Keller's method) in
//! both directions from the refined start (u = 0). The family is followed only while
//! its members are physical periodic motions: it ends where the start configuration
//! reaches contact (or stops being periodic, by the classifier).

use cohesion_analysis::{ContinuationOptions, ReturnProblem, continue_curve, floquet, monodromy};
use cohesion_model::symmetry::FixedSet;
use cohesion_model::{Jacobian, Kernel, ModelKind, PairModel, PlanarPair};

use super::options::FamilyOptions;
use super::refine::refine_pair;
use super::report::OrbitReport;
use super::shooting::{fixed_set_line, section};
use crate::MotionClass;
use crate::classify::{ClassifyOptions, classify_pair};
use crate::error::{Result, StudyError};

/// One member of a family.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Member {
    /// Family coordinate u (along the fixed set, from the refined start).
    pub u: f64,
    /// Start on the fixed set, [Δx, Δy, Δθ].
    pub state: [f64; 3],
    /// Period.
    pub period: f64,
    /// Class (the classifier's, at its default options).
    pub kind: MotionClass,
    /// Floquet multipliers as [re, im], if asked for ([`FamilyOptions::multipliers`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub multipliers: Option<Vec<[f64; 2]>>,
}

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
            let (_, mm) = monodromy(&pair, &m.state, m.period, o.rtol)?;
            let mut f0 = vec![0.0; 3];
            pair.eval(0.0, &m.state, &mut f0);
            m.multipliers = Some(floquet(&mm, &f0, 1e-6)?.multipliers);
        }
    }
    Ok(Family { base, members })
}

/// The members on one side (`sgn` = ±1) of the start, by increasing u.
fn branch<P: PairModel + Jacobian>(
    pair: &P,
    base: &OrbitReport,
    sgn: f64,
    o: &FamilyOptions,
) -> Result<Vec<Member>> {
    let p = base.state;
    let dir = base.symmetry.tangent(&p);
    let line = fixed_set_line(p, base.symmetry);
    let sec = section(base.symmetry);
    let fam = ReturnProblem::new(*pair, 1, &line, &sec, o.rtol);
    let half = o.points / 2;
    let opts = ContinuationOptions {
        step: o.step,
        max_step: 5.0 * o.step,
        max_points: if sgn < 0.0 {
            half.max(1) + 1
        } else {
            o.points - half
        },
        lower: vec![-6.0, 1e-3],
        upper: vec![6.0, o.max_half_period],
        tol: 1e-11,
        ..Default::default()
    };
    let curve = continue_curve(&fam, &[0.0, base.period / 2.0], &[sgn, 0.0], &opts)
        .map_err(|e| StudyError::failed("continuing the family", e))?;
    let mut pts = Vec::new();
    // The start (u = 0) belongs to the positive side.
    for q in curve.points.iter().skip(if sgn > 0.0 { 0 } else { 1 }) {
        let state = [p[0] + q.x[0] * dir[0], p[1] + q.x[0] * dir[1], p[2]];
        let kind = classify_pair(pair, state, &ClassifyOptions::default())
            .ok()
            .map(|c| c.class)
            .filter(|k| is_periodic(*k));
        // Stop at the first member that is not a physical periodic motion.
        let Some(kind) = kind else { break };
        pts.push(Member {
            u: q.x[0],
            state,
            period: 2.0 * q.x[1],
            kind,
            multipliers: None,
        });
    }
    if sgn < 0.0 {
        pts.reverse();
    }
    Ok(pts)
}

/// The planar periodic classes a family member may have.
fn is_periodic(k: MotionClass) -> bool {
    matches!(
        k,
        MotionClass::Braid
            | MotionClass::ComplexBraid
            | MotionClass::Oscillatory
            | MotionClass::Orbit
            | MotionClass::ComplexOrbit
    )
}
