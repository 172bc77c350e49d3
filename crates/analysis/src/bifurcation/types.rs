//! The output of a continuation in a parameter: a branch of labelled points.
//!
//! A [`Branch`] lists its points in order of arclength; the located special points
//! are points of the list too, with [`BranchPoint::special`] set (as AUTO labels
//! them in its output). [`Branch::csv`] writes the rows
//! `parameter,<state names>,stability,special` (+ `period,multipliers` for orbits).

use std::fmt::Write as _;

use crate::continuation::ContinuationStop;
use crate::stability::Complex;

/// What a special point is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BifurcationKind {
    /// A fold (limit point) of equilibria: one real eigenvalue through 0.
    Fold,
    /// A branch point of equilibria: two branches cross.
    BranchPoint,
    /// A Hopf point: a pair ±iω, ω > 0.
    Hopf,
    /// A fold of cycles: a second multiplier through +1.
    CycleFold,
    /// A period doubling: a multiplier through −1.
    PeriodDoubling,
    /// A Neimark–Sacker (torus) point: a complex pair through the unit circle.
    NeimarkSacker,
}

/// `fold`, `branch_point`, `hopf`, `cycle_fold`, `period_doubling`, `neimark_sacker`.
impl std::fmt::Display for BifurcationKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            BifurcationKind::Fold => "fold",
            BifurcationKind::BranchPoint => "branch_point",
            BifurcationKind::Hopf => "hopf",
            BifurcationKind::CycleFold => "cycle_fold",
            BifurcationKind::PeriodDoubling => "period_doubling",
            BifurcationKind::NeimarkSacker => "neimark_sacker",
        })
    }
}

/// A located special point's data.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Bifurcation {
    /// What it is.
    pub kind: BifurcationKind,
    /// The residual of its defining system after refinement; for period doublings
    /// and Neimark–Sacker points |ψ| at the located point, for folds of cycles the
    /// distance of the second multiplier from 1.
    pub residual: f64,
    /// Hopf: the frequency ω of the critical pair ±iω. Neimark–Sacker: the angle
    /// θ ∈ (0, π) of the critical multipliers e^{±iθ}.
    pub omega: Option<f64>,
    /// Hopf: the first Lyapunov coefficient l₁ (negative: supercritical).
    pub first_lyapunov: Option<f64>,
}

/// One point of a branch.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BranchPoint {
    /// The parameter μ.
    pub parameter: f64,
    /// The state (equilibrium, or the orbit's point on the phase condition).
    pub x: Vec<f64>,
    /// Arclength from the start in (x, μ) (orbits: (x, T, μ)).
    pub s: f64,
    /// Number of unstable eigenvalues (Re λ > 0), or multipliers (|m| > 1, the
    /// trivial one excluded); the known zero eigenvalues are not counted.
    pub unstable: usize,
    /// Eigenvalues of F_x by decreasing real part (equilibria; empty for orbits).
    pub eigenvalues: Vec<Complex>,
    /// The period (orbits).
    pub period: Option<f64>,
    /// The Floquet multipliers by decreasing modulus, the trivial one included (orbits).
    pub multipliers: Option<Vec<Complex>>,
    /// Set on located special points.
    pub special: Option<Bifurcation>,
}

impl BranchPoint {
    /// The special point's label (`hopf`, …), empty on a regular point.
    pub fn label(&self) -> String {
        self.special
            .as_ref()
            .map_or_else(String::new, |b| b.kind.to_string())
    }
}

/// A change of the number of unstable eigenvalues between consecutive regular points.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StabilityChange {
    /// Index of the regular point before the change.
    pub before: usize,
    /// Index of the regular point after it.
    pub after: usize,
    /// Unstable count before and after.
    pub unstable: (usize, usize),
    /// Index of a located special point between the two, if any.
    pub special: Option<usize>,
}

/// A candidate special point the checks rejected (e.g. a neutral saddle λ₁ + λ₂ = 0
/// with real λ₁ = −λ₂, which zeroes the Hopf test function too).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Rejected {
    /// What it was tested for.
    pub kind: BifurcationKind,
    /// Where, approximately.
    pub parameter: f64,
    /// Why it was rejected.
    pub reason: String,
}

/// A continued branch of equilibria or periodic orbits.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Branch {
    /// The points in order of arclength, special points included.
    pub points: Vec<BranchPoint>,
    /// Changes of stability and the special points that explain them.
    pub stability_changes: Vec<StabilityChange>,
    /// Rejected candidates.
    pub rejected: Vec<Rejected>,
    /// Why the continuation stopped.
    pub stop: ContinuationStop,
}

impl Branch {
    /// The located special points, in order.
    pub fn special(&self) -> impl Iterator<Item = &BranchPoint> {
        self.points.iter().filter(|p| p.special.is_some())
    }

    /// The special points of one kind.
    pub fn of_kind(&self, kind: BifurcationKind) -> Vec<&BranchPoint> {
        self.special()
            .filter(|p| p.special.as_ref().is_some_and(|b| b.kind == kind))
            .collect()
    }

    /// CSV with a header: `parameter,<names>,stability,special`, and for orbits
    /// `,period,multipliers` (multipliers as `re:im` separated by `;`).
    /// `names` label the state components (e.g. `["dx", "dy", "dtheta"]`).
    pub fn csv(&self, names: &[&str]) -> String {
        let orbit = self.points.iter().any(|p| p.period.is_some());
        let mut out = format!("parameter,{},stability,special", names.join(","));
        out.push_str(if orbit { ",period,multipliers\n" } else { "\n" });
        for p in &self.points {
            let xs: Vec<String> = p.x.iter().map(|v| format!("{v:.15e}")).collect();
            let _ = write!(
                out,
                "{:.15e},{},{},{}",
                p.parameter,
                xs.join(","),
                p.unstable,
                p.label()
            );
            if orbit {
                let m: Vec<String> = (p.multipliers.iter().flatten())
                    .map(|z| format!("{:.12e}:{:.12e}", z[0], z[1]))
                    .collect();
                let _ = write!(
                    out,
                    ",{:.15e},{}",
                    p.period.unwrap_or(f64::NAN),
                    m.join(";")
                );
            }
            out.push('\n');
        }
        out
    }
}
