//! Options and results of the heteroclinic study.

use cohesion_model::ModelKind;

use crate::error::{Result, StudyError, at_least, at_most, positive};

/// The curve of Δθ = 0 relative equilibria a connection starts from. Both are curves
/// of the locus G = 0 (see [`crate::pair::boundary`]); which one consists of saddles
/// depends on the model: the boundary for the source–sink swimmers (their in-line
/// equilibria are centres), the co-linear line for the rings (whose boundary
/// equilibria are centres). Serialised in kebab case.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SourceCurve {
    /// The cohesion boundary, branch I (first quadrant).
    Boundary,
    /// The co-linear in-line equilibria (0, Δy, 0).
    InLine,
}

impl SourceCurve {
    /// The name as serialised (`"boundary"`, `"in-line"`).
    pub fn as_str(self) -> &'static str {
        match self {
            SourceCurve::Boundary => "boundary",
            SourceCurve::InLine => "in-line",
        }
    }
}

impl std::fmt::Display for SourceCurve {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl std::str::FromStr for SourceCurve {
    type Err = StudyError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "boundary" => Ok(SourceCurve::Boundary),
            "in-line" => Ok(SourceCurve::InLine),
            _ => Err(StudyError::invalid("curve", s, "`boundary` or `in-line`")),
        }
    }
}

/// What a branch of the unstable manifold does (serialised in snake case).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ConnectionOutcome {
    /// It approaches an equilibrium of the locus (refined into a connection).
    Connection,
    /// The bodies touch.
    Collision,
    /// The pair separates.
    Divergence,
    /// None of the above within the time limit.
    Undetermined,
}

impl ConnectionOutcome {
    /// The name as serialised.
    pub fn as_str(self) -> &'static str {
        match self {
            ConnectionOutcome::Connection => "connection",
            ConnectionOutcome::Collision => "collision",
            ConnectionOutcome::Divergence => "divergence",
            ConnectionOutcome::Undetermined => "undetermined",
        }
    }
}

impl std::fmt::Display for ConnectionOutcome {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.pad(self.as_str())
    }
}

impl PartialEq<&str> for ConnectionOutcome {
    fn eq(&self, other: &&str) -> bool {
        self.as_str() == *other
    }
}

/// One branch of the unstable manifold and, if it connects, the refined connection.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Connection {
    /// Source equilibrium (Δx, Δy, Δθ).
    pub from: [f64; 3],
    /// `+1` or `−1`: the side of the unstable eigenvector.
    pub side: f64,
    /// What the branch does.
    pub outcome: ConnectionOutcome,
    /// Target equilibrium (refined).
    pub to: Option<[f64; 3]>,
    /// Unstable eigenvalue at the source.
    pub unstable_eigenvalue: f64,
    /// Stable eigenvalue at the target.
    pub stable_eigenvalue_at_target: Option<f64>,
    /// Residual of the refined connection: the larger of the centre projection (solved
    /// by Newton) and the unstable projection ℓ_u·(x(T) − p_b) (zero for a connection).
    pub residual: Option<f64>,
    /// |F| at both ends (source, target).
    pub end_field_norms: Option<[f64; 2]>,
    /// Flight time from the start to the truncation point.
    pub time: Option<f64>,
    /// Arclength of the path in the reduced space.
    pub length: Option<f64>,
    /// Distance of the truncation point from the target.
    pub end_distance: Option<f64>,
    /// |cos| of the angle between the arrival direction and the target's stable eigenvector.
    pub arrival_alignment: Option<f64>,
    /// Difference of the refined targets for ε and ε/2 (error estimate).
    pub error_estimate: Option<f64>,
    /// The path, (Δx, Δy, Δθ) samples.
    pub path: Vec<[f64; 3]>,
}

impl Connection {
    /// The outcome, with the target, flight time, residual and error estimate of a
    /// connection, in words.
    pub fn describe(&self) -> String {
        let target = self.to.map_or(String::new(), |t| {
            format!(
                " to ({:.9}, {:.9}, {:.1e}), T = {:.6}, residual {:.1e}, error estimate {:.1e}",
                t[0],
                t[1],
                t[2],
                self.time.unwrap_or(f64::NAN),
                self.residual.unwrap_or(f64::NAN),
                self.error_estimate.unwrap_or(f64::NAN)
            )
        });
        format!("{}{target}", self.outcome)
    }
}

/// One side of a step of the family: the outcome and the target.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FamilySide {
    /// What the branch does.
    pub outcome: ConnectionOutcome,
    /// The refined target of a connection.
    pub to: Option<[f64; 3]>,
}

/// One step of the family of connections.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FamilyStep {
    /// Δy of the source.
    pub source_dy: f64,
    /// The two sides (+, −).
    pub sides: Vec<FamilySide>,
}

/// The most steps of a family of connections (each a shooting problem of seconds).
pub const MAX_FAMILY_STEPS: usize = 10_000;

/// Options of the heteroclinic study.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct HeteroclinicOptions {
    /// Δy of the source equilibrium (on branch I of the boundary above the branch
    /// point, or on the in-line line).
    pub dy: f64,
    /// The curve the source lies on; `None`: the one with a saddle at `dy` (the
    /// boundary first).
    pub curve: Option<SourceCurve>,
    /// Also continue the connection as the source moves along its curve, in this many
    /// steps (at least 1).
    pub family: Option<usize>,
}

impl Default for HeteroclinicOptions {
    fn default() -> Self {
        HeteroclinicOptions {
            dy: 2.0,
            curve: None,
            family: None,
        }
    }
}

impl HeteroclinicOptions {
    /// Checks the options.
    pub fn validate(&self) -> Result<()> {
        positive("dy", self.dy)?;
        if let Some(n) = self.family {
            at_least("family", n, 1)?;
            at_most("family", n, MAX_FAMILY_STEPS, "steps")?;
        }
        Ok(())
    }
}

/// The result of the heteroclinic study.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Heteroclinic {
    /// Model.
    pub model: ModelKind,
    /// The curve the source lies on.
    pub curve: SourceCurve,
    /// Both branches of the source's unstable manifold (sides +1, −1).
    pub branches: Vec<Connection>,
    /// Where the family ends (the connecting branch collides), if it was asked for and
    /// ends before the start of the curve.
    pub family_ends_at_source_dy: Option<f64>,
    /// The family, if asked for.
    pub family: Option<Vec<FamilyStep>>,
}
