//! The members of a family of symmetric orbits: one side of the curve g(u, τ) = 0,
//! its located special points, and each member's multipliers and stability.
//!
//! The curve is continued in (u, τ) by pseudo-arclength; the test functions are the
//! tangent's components (Keller's method with Brent's root of each sign change,
//! [`continue_curve`]): a zero of du/ds is a **fold** (the family turns back along
//! the fixed set), a zero of dτ/ds an **extremum of the period**, dT/du = 0. At the
//! latter the period–amplitude shear vanishes: the multiplier 1, triple on every
//! member (the flow, the family and its reversible partner), loses the Jordan block
//! the shear makes, and the twist condition of the KAM theory of reversible systems
//! fails there (Sevryuk, *Reversible Systems*, 1986, §4; Muñoz-Almaraz et al. 2003).

use cohesion_analysis::{
    ContinuationOptions, ReturnProblem, SpecialKind, continue_curve, floquet, monodromy,
};
use cohesion_model::{Jacobian, PairModel};

use super::options::FamilyOptions;
use super::report::{OrbitReport, OrbitStability};
use super::shooting::{fixed_set_line, section};
use crate::MotionClass;
use crate::classify::{ClassifyOptions, classify_pair};
use crate::error::{Result, StudyError};

/// A located special point of a family.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FamilySpecial {
    /// du/ds = 0: the family turns back along the fixed set.
    Fold,
    /// dT/du = 0: the period is extremal, the period–amplitude shear vanishes.
    PeriodExtremum,
}

impl std::fmt::Display for FamilySpecial {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            FamilySpecial::Fold => "fold",
            FamilySpecial::PeriodExtremum => "period_extremum",
        })
    }
}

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
    /// Their verdict, as `cohesion orbit` gives it (with the multipliers).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stability: Option<OrbitStability>,
    /// Set on a located special point.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub special: Option<FamilySpecial>,
}

impl Member {
    /// Computes the multipliers and the stability (one monodromy matrix at `rtol`).
    pub fn floquet<P: PairModel + Jacobian>(&mut self, pair: &P, rtol: f64) -> Result<()> {
        let (_, mm) = monodromy(pair, &self.state, self.period, rtol)?;
        let mut f0 = vec![0.0; 3];
        pair.eval(0.0, &self.state, &mut f0);
        let fl = floquet(&mm, &f0, 1e-6)?;
        self.stability = Some(OrbitStability::of(&fl));
        self.multipliers = Some(fl.multipliers);
        Ok(())
    }
}

/// The members on one side (`sgn` = ±1) of the start, by increasing u, the special
/// points among them.
pub(super) fn branch<P: PairModel + Jacobian>(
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
        fold_coordinates: vec![0, 1],
        ..Default::default()
    };
    let curve = continue_curve(&fam, &[0.0, base.period / 2.0], &[sgn, 0.0], &opts)
        .map_err(|e| StudyError::failed("continuing the family", e))?;
    // The start (u = 0) belongs to the positive side.
    let skip = if sgn > 0.0 { 0 } else { 1 };
    let mut points: Vec<(f64, &[f64], Option<FamilySpecial>)> = curve
        .points
        .iter()
        .skip(skip)
        .map(|q| (q.s, &q.x[..], None))
        .collect();
    for sp in &curve.special {
        let kind = match sp.kind {
            SpecialKind::Fold { coordinate: 0 } => FamilySpecial::Fold,
            SpecialKind::Fold { coordinate: 1 } => FamilySpecial::PeriodExtremum,
            _ => continue,
        };
        points.push((sp.s, &sp.x[..], Some(kind)));
    }
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut pts = Vec::new();
    for (_, x, special) in points {
        let state = [p[0] + x[0] * dir[0], p[1] + x[0] * dir[1], p[2]];
        let kind = classify_pair(pair, state, &ClassifyOptions::default())
            .ok()
            .map(|c| c.class)
            .filter(|k| is_periodic(*k));
        // Stop at the first member that is not a physical periodic motion.
        let Some(kind) = kind else { break };
        pts.push(Member {
            u: x[0],
            state,
            period: 2.0 * x[1],
            kind,
            multipliers: None,
            stability: None,
            special,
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
