//! The description of a sweep: what it covers (model, points, classifier options,
//! version, number of points). It is the identity of a sweep in its files: a
//! resumed run or a merged shard must have the same description, and the sidecar of
//! a sweep's output records it.
//!
//! Axes are recorded as the caller wrote them ([`AxisLabel`]): two sweeps are the
//! same only if their axes are written alike. The serialised form is that of the
//! sidecars written so far (field names and order), so that old partial files of
//! planar sweeps still resume and their sidecars still merge; non-planar slices name
//! their degree fields `dalpha_deg`, `dbeta_deg` (`docs/data.md`), so a non-planar run
//! interrupted by an older version is recomputed (its old names are still read).
//! A planar sweep that fills points from their symmetry images records
//! `"symmetry": true` (its results differ from computed ones by rounding): a resume
//! or merge with the other choice is refused.

use cohesion_model::ModelKind;

use crate::classify::ClassifyOptions;

/// What a sweep covers.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SweepDescription {
    /// Model.
    pub model: ModelKind,
    /// The points.
    pub points: PointsDescription,
    /// Classifier options.
    pub options: ClassifyOptions,
    /// Program version.
    pub version: String,
    /// Number of points.
    pub count: usize,
    /// Points filled from their symmetry images ([`super::SweepOptions::symmetry`]
    /// of a planar sweep); absent (`false`) when every point is computed, as in the
    /// sidecars written before, so that their runs resume with `symmetry` off.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub symmetry: bool,
}

/// An axis or a single value of a sweep, as the caller wrote it (`-5:5:101`,
/// `-pi/2:pi/2:13`, `1.5`); the typed axis is [`super::Axis`].
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct AxisLabel {
    /// As written.
    pub spec: String,
}

impl From<&str> for AxisLabel {
    fn from(s: &str) -> Self {
        AxisLabel { spec: s.into() }
    }
}

/// The Δθ of a planar grid: a list of values (radians) or an axis.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(untagged)]
pub enum DthetaDescription {
    /// The values (one Δθ, or the slices kπ/n).
    Values(Vec<f64>),
    /// An axis (a volume sweep).
    Axis(AxisLabel),
}

/// A planar grid: Δθ outermost, then Δx, then Δy.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GridDescription {
    /// Δx axis.
    pub dx: AxisLabel,
    /// Δy axis.
    pub dy: AxisLabel,
    /// Δθ.
    pub dtheta: DthetaDescription,
}

/// A list of planar points.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct ListDescription {
    /// Where the list comes from (the points file, as named by the caller).
    pub file: String,
}

/// The convention of non-planar slices, as recorded in their descriptions.
pub const NONPLANAR_CONVENTION: &str =
    "paper §III.D: swimmer 1 along +x, n2 = Rz(dalpha) Ry(dbeta) n1, degrees";

/// A slice of the non-planar phase space ([`super::NonPlanarSlice`]); the angles in
/// degrees, in the `_deg` fields (`docs/data.md`; sidecars written before version
/// 0.1 named them `dalpha`, `dbeta`, which are still read).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NonPlanarDescription {
    /// Always `true` (marks the description as non-planar).
    pub nonplanar: bool,
    /// Δx.
    pub dx: AxisLabel,
    /// Δy.
    pub dy: AxisLabel,
    /// Δz.
    pub dz: f64,
    /// Δα, degrees.
    #[serde(alias = "dalpha")]
    pub dalpha_deg: AxisLabel,
    /// Δβ, degrees.
    #[serde(alias = "dbeta")]
    pub dbeta_deg: AxisLabel,
    /// [`NONPLANAR_CONVENTION`].
    pub convention: String,
}

impl NonPlanarDescription {
    /// The description of a slice with these parameters (Δx, Δy, Δα°, Δβ° as
    /// written) and Δz.
    pub fn new(labels: [AxisLabel; 4], dz: f64) -> Self {
        let [dx, dy, dalpha_deg, dbeta_deg] = labels;
        NonPlanarDescription {
            nonplanar: true,
            dx,
            dy,
            dz,
            dalpha_deg,
            dbeta_deg,
            convention: NONPLANAR_CONVENTION.into(),
        }
    }
}

/// The points of a sweep.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(untagged)]
pub enum PointsDescription {
    /// A non-planar slice.
    NonPlanar(NonPlanarDescription),
    /// A planar grid.
    Grid(GridDescription),
    /// A list of planar points.
    List(ListDescription),
}
