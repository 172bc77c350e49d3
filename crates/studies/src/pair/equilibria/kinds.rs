//! The relative equilibria as a list (the form `cohesion report`, the demo and the
//! Python `cohesion.equilibria` read): what each is, its state, eigenvalues and
//! stability.

/// What a relative equilibrium is (serialised in snake case, as `kind`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EquilibriumKind {
    /// Isolated, co-linear and facing.
    Facing,
    /// Its time-reversal image: co-linear, backs towards each other.
    FacingAway,
    /// A member of the co-linear in-line family.
    Inline,
    /// A member of the Δθ = 0 locus.
    Boundary,
    /// Where the locus crosses the co-linear line (a branch point).
    BoundaryBranchPoint,
    /// Where the locus crosses the side-by-side axis Δy = 0.
    BoundaryAxisCrossing,
    /// Any other isolated equilibrium.
    Other,
}

impl EquilibriumKind {
    /// The name as serialised.
    pub fn as_str(self) -> &'static str {
        match self {
            EquilibriumKind::Facing => "facing",
            EquilibriumKind::FacingAway => "facing_away",
            EquilibriumKind::Inline => "inline",
            EquilibriumKind::Boundary => "boundary",
            EquilibriumKind::BoundaryBranchPoint => "boundary_branch_point",
            EquilibriumKind::BoundaryAxisCrossing => "boundary_axis_crossing",
            EquilibriumKind::Other => "other",
        }
    }
}

impl std::fmt::Display for EquilibriumKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.pad(self.as_str())
    }
}

impl PartialEq<&str> for EquilibriumKind {
    fn eq(&self, other: &&str) -> bool {
        self.as_str() == *other
    }
}

/// One relative equilibrium.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Equilibrium {
    /// What it is.
    pub kind: EquilibriumKind,
    /// (Δx, Δy, Δθ).
    pub state: [f64; 3],
    /// Eigenvalues of the Jacobian as `[re, im]`, by decreasing real part.
    pub eigenvalues: Vec<[f64; 2]>,
    /// Stability class of the non-zero eigenvalues (`cohesion_analysis::stability`).
    pub stability: String,
    /// Number of zero eigenvalues.
    pub zero_eigenvalues: usize,
    /// Whether it is isolated (non-singular Jacobian) or a member of a continuum.
    pub isolated: bool,
    /// Whether the bodies overlap there (unphysical, but part of the mathematics).
    pub overlapping: bool,
    /// |F| at the state.
    pub residual: f64,
    /// Where it comes from.
    pub note: String,
}

impl Equilibrium {
    /// A root of the complete search ([`super::search`]) as an entry of the list:
    /// facing (away) on the co-linear line Δx = 0 with Δθ = π (swimmer 2 ahead:
    /// facing), in-line with Δθ = 0, else other; always isolated.
    pub fn of_root(r: &super::types::Root) -> Self {
        let q = r.state;
        let colinear = q[0].abs() < 1e-9;
        let opposed = colinear && (q[2].abs() - std::f64::consts::PI).abs() < 1e-9;
        let kind = if opposed && q[1] > 0.0 {
            EquilibriumKind::Facing
        } else if opposed {
            EquilibriumKind::FacingAway
        } else if colinear && q[2].abs() < 1e-9 {
            EquilibriumKind::Inline
        } else {
            EquilibriumKind::Other
        };
        Equilibrium {
            kind,
            state: q,
            eigenvalues: r.spectrum.eigenvalues.clone(),
            stability: r.spectrum.kind.clone(),
            zero_eigenvalues: r.spectrum.neutral,
            isolated: true,
            overlapping: false,
            residual: r.residual,
            note: "the complete search (unequal swimmers)".to_string(),
        }
    }
}
