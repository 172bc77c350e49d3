//! The options and results of the boundary study, and the far-field slope.

use cohesion_analysis::ContinuationStop;
use cohesion_model::ModelKind;

use crate::error::{Result, StudyError};

/// Options of the boundary study.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BoundaryOptions {
    /// Continue each branch until |Δy| reaches this (body lengths; above 1).
    pub max_separation: f64,
}

impl Default for BoundaryOptions {
    fn default() -> Self {
        BoundaryOptions {
            max_separation: 50.0,
        }
    }
}

impl BoundaryOptions {
    /// Checks the options.
    pub fn validate(&self) -> Result<()> {
        if !(self.max_separation.is_finite() && self.max_separation > 1.0) {
            return Err(StudyError::invalid(
                "max_separation",
                self.max_separation,
                "finite and above 1",
            ));
        }
        Ok(())
    }
}

/// One point of the locus with the linear stability of the equilibrium.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LocusPoint {
    /// Δx.
    pub dx: f64,
    /// Δy.
    pub dy: f64,
    /// Arclength from the branch point.
    pub arclength: f64,
    /// Eigenvalues of the 3 × 3 Jacobian of F, as `[re, im]`, by decreasing real part.
    pub eigenvalues: Vec<[f64; 2]>,
    /// Stability class of the non-zero eigenvalues.
    pub stability: String,
}

/// Where a branch of the locus starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StartKind {
    /// A branch point on the co-linear line Δx = 0.
    BranchPoint,
    /// A transversal crossing of the side-by-side axis Δy = 0.
    AxisCrossing,
}

/// One branch of the locus.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Branch {
    /// Quadrant of the branch: "I" (Δx > 0, Δy > 0), "II", "III" or "IV".
    pub name: String,
    /// The point it starts from, (Δx, Δy).
    pub start: [f64; 2],
    /// What that point is.
    pub start_kind: StartKind,
    /// Points from the branch point outwards.
    pub points: Vec<LocusPoint>,
    /// |Δy|/|Δx| at the last point.
    pub end_slope: f64,
    /// Separation √(Δx² + Δy²) at the last point.
    pub end_separation: f64,
    /// Other special points met on the way (folds, branch points), as (Δx, Δy).
    pub special: Vec<[f64; 2]>,
    /// Why the continuation stopped (`left_box` when it reached the maximum separation).
    pub stop: ContinuationStop,
}

/// The continued locus.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Boundary {
    /// Model.
    pub model: ModelKind,
    /// Branch points on the co-linear line, (0, ±y*).
    pub branch_points: Vec<[f64; 2]>,
    /// Crossings of the side-by-side axis, (±x*, 0).
    pub axis_crossings: Vec<[f64; 2]>,
    /// The branches, by the quadrant they end in.
    pub branches: Vec<Branch>,
    /// The expected far-field slope |Δy|/|Δx| ([`asymptotic_slope`]), a constant, not
    /// computed: quoted from the paper, 1/2 in 3D (§III.B, after eq. 13) and 1/√3 in
    /// 2D (§III.C, after eq. 14); 1/2 for rings, from the dipole far field. The
    /// computed slopes are the branches' `end_slope`.
    pub paper_slope: f64,
}

/// Far-field slope |Δy|/|Δx| of the locus. For the source–sink models it is the
/// paper's (1/2 in 3D, 1/√3 in 2D). For the rings it is 1/2 as well: far away a ring
/// is the same 3D dipole as the swimmer, and it turns with ∂u_y/∂x (the body-parallel
/// flow across the body) where the swimmer turns with −∂u_x/∂y (the crossflow along
/// it); in the irrotational far field ∂u_y/∂x = ∂u_x/∂y, so both equilibrium
/// conditions tend to ∂u_x/∂y = 0 at the same places.
pub fn asymptotic_slope(model: ModelKind) -> f64 {
    match model {
        ModelKind::ThreeD | ModelKind::Ring => 0.5,
        ModelKind::TwoD => 1.0 / 3f64.sqrt(),
    }
}

/// Where [`asymptotic_slope`] comes from, for labels.
pub fn slope_source(model: ModelKind) -> &'static str {
    match model {
        ModelKind::Ring => "dipole far field",
        _ => "paper",
    }
}

impl Boundary {
    /// Branch I: the first-quadrant branch (the connections start from it).
    pub fn branch_one(&self) -> Result<&Branch> {
        self.branches
            .iter()
            .find(|br| br.name == "I")
            .ok_or_else(|| {
                StudyError::failed(
                    "branch I",
                    format!(
                        "the {} model's locus has no branch in the first quadrant",
                        self.model
                    ),
                )
            })
    }
}
