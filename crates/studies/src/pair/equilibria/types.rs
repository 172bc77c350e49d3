//! What the complete search returns: the isolated roots, the families with their
//! stability changes, the crossings, and what was searched (coverage and the
//! refinement check).

use super::options::SearchOptions;
use super::spectrum::Spectrum;

/// An isolated relative equilibrium (non-singular ∂F/∂q).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Root {
    /// (Δx, Δy, Δθ), Δθ ∈ (−π, π].
    pub state: [f64; 3],
    /// Its eigenvalues and type.
    pub spectrum: Spectrum,
    /// |F| at the state.
    pub residual: f64,
    /// The smallest singular value of ∂F/∂q over the largest (or 1).
    pub conditioning: f64,
    /// Starts whose Newton iteration ended here.
    pub starts: usize,
}

/// One sample of a family.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FamilyPoint {
    /// (Δx, Δy, Δθ).
    pub state: [f64; 3],
    /// Arclength from the family's first point.
    pub arclength: f64,
    /// Its eigenvalues and type (one eigenvalue is zero along the family).
    pub spectrum: Spectrum,
    /// |F| at the state.
    pub residual: f64,
}

/// How a family ends.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FamilyEnd {
    /// On the edge |Δx| = `dx_max` (coordinate 0) or |Δy| = `dy_max` (1).
    Box {
        /// 0 for Δx, 1 for Δy.
        coordinate: usize,
    },
    /// At contact (gap = 0).
    Contact,
    /// The family is a closed curve (both ends are its first point).
    Closed,
    /// Where the rank of ∂F/∂q drops to 1: two families cross.
    BranchPoint,
    /// The continuation step fell below its minimum.
    StepTooSmall,
    /// The point limit was reached.
    MaxPoints,
}

/// What a change of type along a family is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ChangeKind {
    /// A second eigenvalue passes through zero (c₂ = 0).
    ZeroEigenvalue,
    /// c₂ = 0 where another family or an isolated root meets this one.
    BranchPoint,
    /// A complex pair crosses the imaginary axis (τ = 0, c₂ > 0).
    HopfLike,
    /// Node ↔ focus (τ² = 4c₂): the stability does not change.
    NodeFocus,
    /// The type changed by the neutral tolerance only (not located).
    Tolerance,
}

/// A located change of type along a family.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ChangePoint {
    /// What it is.
    pub kind: ChangeKind,
    /// Where (a zero of F to the corrector's tolerance).
    pub state: [f64; 3],
    /// Arclength along the family.
    pub arclength: f64,
    /// The type before and after (in the order of arclength).
    pub from: String,
    /// See `from`.
    pub to: String,
    /// The test function there (τ, c₂ or τ² − 4c₂; zero to the located accuracy).
    pub test: f64,
    /// Width of the final bracket in the continuation parameter.
    pub bracket: f64,
}

/// A one-parameter family of relative equilibria (rank-deficient ∂F/∂q).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Family {
    /// Its index in [`Search::families`].
    pub index: usize,
    /// The samples, in order of arclength.
    pub points: Vec<FamilyPoint>,
    /// How its first and last points end it.
    pub ends: [FamilyEnd; 2],
    /// Its length.
    pub length: f64,
    /// Changes of type along it.
    pub changes: Vec<ChangePoint>,
    /// Newton starts that ended on it.
    pub absorbed: usize,
    /// `in-line (Δx = 0, Δθ = 0)`, `aligned (Δθ = 0)` or `general`.
    pub shape: String,
}

/// Two families, or a family and an isolated root, within `absorb_tol`.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Crossing {
    /// The family.
    pub family: usize,
    /// The other family, if a family.
    pub other_family: Option<usize>,
    /// The isolated root, if a root.
    pub root: Option<usize>,
    /// The closest sample of `family`.
    pub state: [f64; 3],
}

/// What one pass of the search did.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Coverage {
    /// Seed counts in Δx, Δy, Δθ.
    pub seeds: [usize; 3],
    /// Grid points.
    pub grid_points: usize,
    /// Newton starts (grid points not in contact).
    pub starts: usize,
    /// Grid points skipped because they are in contact.
    pub skipped_in_contact: usize,
    /// Starts of which a run (plain or deflated Newton) converged (|F| ≤ tol).
    pub converged: usize,
    /// Runs converged to an isolated root (new or known; a start's plain and
    /// deflated runs counted apart, as in the counts below).
    pub to_roots: usize,
    /// Converged onto a family.
    pub to_families: usize,
    /// Converged to a root in contact (discarded).
    pub discarded_in_contact: usize,
    /// Converged to a root outside the box (discarded).
    pub discarded_outside: usize,
    /// Newton iterations in all.
    pub iterations: usize,
}

/// One level of the refinement: the pass on the previous grid refined by 2 per axis.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Refinement {
    /// The refined pass.
    pub coverage: Coverage,
    /// Isolated roots it found that no earlier pass did (added to the result).
    pub new_roots: usize,
    /// Families it found that no earlier pass did (added to the result).
    pub new_families: usize,
}

/// The result of [`super::search::search`].
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Search {
    /// The options (box, grid, tolerances).
    pub options: SearchOptions,
    /// The deflation used: `M(x) = Π (1/|x − r|^p + σ)`, with p and σ.
    pub deflation: String,
    /// The isolated roots, ordered by Δθ, Δy, Δx.
    pub roots: Vec<Root>,
    /// The families.
    pub families: Vec<Family>,
    /// Crossings between families and of roots with families.
    pub crossings: Vec<Crossing>,
    /// The first pass.
    pub coverage: Coverage,
    /// The last refinement level run, the check (if asked for): the search is
    /// complete at it if it found no new root or family.
    pub refinement: Option<Refinement>,
    /// Every refinement level run, coarsest first.
    #[serde(default)]
    pub refinements: Vec<Refinement>,
    /// Whether the last refinement level found nothing new.
    #[serde(default)]
    pub complete: bool,
    /// The coverage in words: complete at which refinement, or why not shown so.
    #[serde(default)]
    pub verdict: String,
}
