//! The types of a continued curve: its options ([`ContinuationOptions`]), points,
//! special points and the reason it stopped ([`crate::continuation`] traces it).

/// Options of [`crate::continue_curve`].
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ContinuationOptions {
    /// First step length (default 0.01).
    pub step: f64,
    /// Smallest step length before giving up (default 1e-9).
    pub min_step: f64,
    /// Largest step length (default 1).
    pub max_step: f64,
    /// Largest number of points (default 100 000).
    pub max_points: usize,
    /// Largest arclength (default: unbounded).
    pub max_arclength: f64,
    /// Lower bounds of the box, one per coordinate (empty: none).
    pub lower: Vec<f64>,
    /// Upper bounds of the box (empty: none).
    pub upper: Vec<f64>,
    /// Corrector residual tolerance (default 1e-12).
    pub tol: f64,
    /// Corrector iteration limit (default 8).
    pub corrector_iterations: usize,
    /// Largest angle between successive tangents, radians (default 0.2).
    pub max_turn: f64,
    /// Coordinates with respect to which folds are detected.
    pub fold_coordinates: Vec<usize>,
    /// Whether to detect branch points (default true).
    pub branch_points: bool,
}

impl Default for ContinuationOptions {
    fn default() -> Self {
        ContinuationOptions {
            step: 0.01,
            min_step: 1e-9,
            max_step: 1.0,
            max_points: 100_000,
            max_arclength: f64::INFINITY,
            lower: Vec::new(),
            upper: Vec::new(),
            tol: 1e-12,
            corrector_iterations: 8,
            max_turn: 0.2,
            fold_coordinates: Vec::new(),
            branch_points: true,
        }
    }
}

/// A point of a continued curve.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CurvePoint {
    /// The solution.
    pub x: Vec<f64>,
    /// Arclength from the start (along the polygon of predictor steps).
    pub s: f64,
    /// Unit tangent (oriented).
    pub tangent: Vec<f64>,
    /// det[J; tᵀ], the branch-point test function.
    pub det: f64,
}

/// What a special point is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SpecialKind {
    /// A fold (turning point) with respect to the coordinate.
    Fold {
        /// The coordinate index.
        coordinate: usize,
    },
    /// A simple branch point (two curves cross).
    BranchPoint,
    /// The exit through the bound of the box in this coordinate.
    Boundary {
        /// The coordinate index.
        coordinate: usize,
    },
}

/// A located special point.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SpecialPoint {
    /// What it is.
    pub kind: SpecialKind,
    /// Where.
    pub x: Vec<f64>,
    /// Arclength from the start.
    pub s: f64,
}

/// Why a continuation stopped.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ContinuationStop {
    /// The curve left the box (the last point is on its boundary).
    LeftBox,
    /// The maximum arclength was reached.
    MaxArclength,
    /// The maximum number of points was reached.
    MaxPoints,
    /// The step fell below the minimum (the corrector kept failing) at this arclength.
    StepTooSmall {
        /// Arclength reached.
        s: f64,
    },
}

/// `left the box`, `reached the maximum arclength`, …, `the step fell below its
/// minimum at arclength 1.25`.
impl std::fmt::Display for ContinuationStop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ContinuationStop::LeftBox => f.write_str("left the box"),
            ContinuationStop::MaxArclength => f.write_str("reached the maximum arclength"),
            ContinuationStop::MaxPoints => f.write_str("reached the maximum number of points"),
            ContinuationStop::StepTooSmall { s } => write!(
                f,
                "the step fell below its minimum (the corrector kept failing) at arclength {s:.6}"
            ),
        }
    }
}

/// A continued curve.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Curve {
    /// The accepted points in order.
    pub points: Vec<CurvePoint>,
    /// Folds, branch points and the exit, in order of arclength.
    pub special: Vec<SpecialPoint>,
    /// Why it stopped.
    pub stop: ContinuationStop,
}
