//! The stability report of a model (`cohesion report`), computed afresh: the relative
//! equilibria with eigenvalues; the Δθ = 0 locus with its seeds and asymptotes; a
//! representative relative periodic orbit with its Floquet multipliers and the family
//! through it (and, in 3D, the family's stability to out-of-plane tilts and the
//! Fig. 15b non-planar orbit with its screw); the heteroclinic connections from a
//! locus equilibrium; and the fractions of each motion class over a volume of
//! configurations. The report is typed data; the CLI renders it as Markdown.

use cohesion_model::{Jacobian, ModelKind, PairModel};

use crate::classify::{ClassifyOptions, PaperParameters};
use crate::error::Result;
use crate::orbit::{
    FamilyOptions, Member, NonPlanarOrbitReport, OrbitReport, RefineOptions, TransverseOrbit,
    TransverseSummary, family_pair, refine_nonplanar, refine_pair, transverse_family,
    transverse_summary,
};
use crate::pair::boundary::{Boundary, BoundaryOptions, compute};
use crate::pair::equilibria::{Equilibrium, find_pair};
use crate::pair::heteroclinic::{Connection, SourceCurve, connections};
use crate::progress::Silent;
use crate::sweep::{Axis, ClassCounts, Discard, PlanarGrid, SweepOptions, sweep_planar};

/// What the report computes, and how finely.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ReportOptions {
    /// Coarser volume grid and shorter families (seconds instead of a minute).
    pub quick: bool,
}

impl ReportOptions {
    /// Checks the options (every combination is valid; here for uniformity with the
    /// other studies).
    pub fn validate(&self) -> Result<()> {
        Ok(())
    }
}

/// The settings that produced a report.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ReportSettings {
    /// Version of the toolkit.
    pub version: String,
    /// Model.
    pub model: ModelKind,
    /// The classifier's options (for the volume fractions).
    pub options: ClassifyOptions,
    /// Coarse grids.
    pub quick: bool,
}

/// The orbits of a report.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ReportOrbits {
    /// The representative orbit: the Fig. 8c braid (an oscillation for rings).
    pub representative: OrbitReport,
    /// The family through it.
    pub family: Vec<Member>,
    /// The tilt stability of each member (3D only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub transverse: Option<Vec<TransverseOrbit>>,
    /// Its summary over the family (3D only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub transverse_summary: Option<TransverseSummary>,
    /// The Fig. 15b non-planar orbit with its screw (3D only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nonplanar_fig15b: Option<NonPlanarOrbitReport>,
}

/// The heteroclinic connections of a report.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ReportConnections {
    /// The curve of relative equilibria the source lies on.
    pub curve: SourceCurve,
    /// Δy of the source.
    pub source_dy: f64,
    /// The branches of its unstable manifold.
    pub branches: Vec<Connection>,
}

/// The class fractions over a volume of configurations.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct VolumeFractions {
    /// Points along Δx, Δy and Δθ.
    pub grid: [usize; 3],
    /// Δx and Δy run over [−range, range]; Δθ over [−π/2, π/2].
    pub range: f64,
    /// The class counts.
    pub counts: ClassCounts,
}

/// A stability report.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StabilityReport {
    /// The settings.
    pub settings: ReportSettings,
    /// The relative equilibria.
    pub equilibria: Vec<Equilibrium>,
    /// The Δθ = 0 locus to |Δy| = 50.
    pub locus: Boundary,
    /// The orbits.
    pub orbits: ReportOrbits,
    /// The heteroclinic connections.
    pub heteroclinic: ReportConnections,
    /// The class fractions.
    pub volume: VolumeFractions,
    /// Unequal swimmers: what a small difference in speed or length does to the
    /// equilibria and the cohesive set (source–sink models only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unequal: Option<crate::report_unequal::UnequalSection>,
}

/// The stability report of `pair` (of `model`).
pub fn report_pair<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    o: &ReportOptions,
) -> Result<StabilityReport> {
    o.validate()?;
    let options = ClassifyOptions::default();
    let locus = compute(
        model,
        pair,
        &BoundaryOptions {
            max_separation: 50.0,
        },
    )?;
    let dy = if model == ModelKind::Ring { 2.0 } else { 1.0 };
    let (curve, branches) = connections(model, pair, dy, None)?;
    Ok(StabilityReport {
        settings: ReportSettings {
            version: env!("CARGO_PKG_VERSION").into(),
            model,
            options,
            quick: o.quick,
        },
        equilibria: find_pair(model, pair)?,
        locus,
        orbits: orbits(model, pair, o)?,
        heteroclinic: ReportConnections {
            curve,
            source_dy: dy,
            branches,
        },
        volume: volume(model, &options, o)?,
        unequal: match model {
            ModelKind::Ring => None,
            _ => Some(crate::report_unequal::unequal_section(model, o.quick)?),
        },
    })
}

/// [`report_pair`] for a run-time model choice.
pub fn report(model: ModelKind, o: &ReportOptions) -> Result<StabilityReport> {
    crate::with_pair!(model, pair => report_pair(model, pair, o))
}

/// The representative orbit and its family (100 members, 30 quick, 8 for rings); in
/// 3D the family's tilt stability and the Fig. 15b orbit.
fn orbits<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    o: &ReportOptions,
) -> Result<ReportOrbits> {
    let guess = if model == ModelKind::Ring {
        [2.0, 0.3, 0.0]
    } else {
        [1.0, 1.0, 0.0]
    };
    let representative = refine_pair(model, pair, guess, &RefineOptions::default())?;
    let points = match (model, o.quick) {
        (ModelKind::Ring, _) => 8,
        (_, true) => 30,
        _ => 100,
    };
    let family = family_pair(model, pair, guess, &FamilyOptions::with_points(points))?.members;
    let mut out = ReportOrbits {
        representative,
        family,
        transverse: None,
        transverse_summary: None,
        nonplanar_fig15b: None,
    };
    if model == ModelKind::ThreeD {
        let t = transverse_family(&out.family, 1e-11)?;
        out.transverse_summary = Some(transverse_summary(&t));
        out.transverse = Some(t);
        let p = PaperParameters::from([1.5, 1.0, 0.0, -15.0, -15.0]);
        out.nonplanar_fig15b = Some(refine_nonplanar(p, &RefineOptions::default())?);
    }
    Ok(out)
}

/// The classes over [−3, 3]² × [−π/2, π/2]: 41 × 41 × 13 points (21 × 21 × 7 quick;
/// rings 21 × 21 × 5, or 9 × 9 × 3 quick).
fn volume(
    model: ModelKind,
    options: &ClassifyOptions,
    o: &ReportOptions,
) -> Result<VolumeFractions> {
    let (n, nt, range) = match (model, o.quick) {
        (ModelKind::Ring, true) => (9, 3, 3.0),
        (ModelKind::Ring, false) => (21, 5, 3.0),
        (_, true) => (21, 7, 3.0),
        _ => (41, 13, 3.0),
    };
    let half = std::f64::consts::FRAC_PI_2;
    let grid = PlanarGrid {
        dx: Axis::new(-range, range, n),
        dy: Axis::new(-range, range, n),
        dtheta: Axis::new(-half, half, nt).values(),
    };
    let r = sweep_planar(
        model,
        &grid.points()?,
        options,
        &SweepOptions::default(),
        &Silent,
        &Discard,
    )?;
    Ok(VolumeFractions {
        grid: [n, n, nt],
        range,
        counts: ClassCounts::of(&r.items),
    })
}
