//! The report's section on unequal swimmers: what a small difference in speed or
//! length does to the relative equilibria of identical swimmers (which points of the
//! in-line line and of the Δθ = 0 locus persist, [`crate::pair::persistence`]), and
//! to the cohesive set of the Δθ = 0 phase diagram (its class fractions at
//! u = 0.9, 1 and 1.1 beside each other); and, far from identical, the isolated
//! cycles born in Hopf bifurcations of foci (`docs/unequal.md`), refined from starts
//! near them by full-period shooting ([`crate::orbit::refine_cycle_model`]).

use cohesion_model::{ModelKind, PairParameters};

use crate::classify::ClassifyOptions;
use crate::error::Result;
use crate::orbit::{CycleReport, RefineOptions, refine_cycle_model};
use crate::pair::PairParameter;
use crate::pair::persistence::{Persistence, PersistenceOptions, persistence};
use crate::progress::Silent;
use crate::sweep::{Axis, ClassCounts, Discard, PlanarGrid, SweepOptions, sweep_planar};

/// The class counts of a Δθ = 0 diagram at one pair of ratios.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RatioDiagram {
    /// Swimmer 2's speed and length ratios.
    pub pair: PairParameters,
    /// Points along Δx and Δy, over [−range, range]².
    pub grid: usize,
    /// Half-width of the square.
    pub range: f64,
    /// The class counts.
    pub counts: ClassCounts,
}

/// The unequal-swimmer section of a report (source–sink models only).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct UnequalSection {
    /// The persistent points when the speed ratio, then the length ratio, moves
    /// away from 1.
    pub persistence: Vec<Persistence>,
    /// Δθ = 0 diagrams at u = 0.9, 1, 1.1 (λ = 1).
    pub diagrams: Vec<RatioDiagram>,
    /// Limit cycles far from identical (beyond the Hopf points of `docs/unequal.md`).
    #[serde(default)]
    pub cycles: Vec<CycleReport>,
}

/// Starts (u, λ, guess, period guess) of the cycles of `model`, found near the Hopf
/// points of foci continued in λ (2D: u = 0.5, λ_H = 1.483188015; 3D: u = 0.3,
/// λ_H = 1.510140424; `docs/unequal.md`).
fn cycle_starts(model: ModelKind) -> &'static [(f64, f64, [f64; 3], f64)] {
    match model {
        ModelKind::TwoD => &[
            (0.5, 1.49, [0.9465, 0.8129, -1.4331], 1.3),
            (0.5, 1.50787, [-0.965048, -0.790655, -1.421784], 1.49),
        ],
        _ => &[(0.3, 1.52, [1.2038, 0.3215, -2.2735], 3.58)],
    }
}

/// The section for `model` (3d or 2d): 41 × 41 diagrams on [−3, 3]² (21 × 21 quick).
pub fn unequal_section(model: ModelKind, quick: bool) -> Result<UnequalSection> {
    let o = PersistenceOptions::default();
    let persistence = [PairParameter::SpeedRatio, PairParameter::LengthRatio]
        .into_iter()
        .map(|p| persistence(model, p, &o))
        .collect::<Result<Vec<_>>>()?;
    let (n, range) = (if quick { 21 } else { 41 }, 3.0);
    let grid = PlanarGrid {
        dx: Axis::new(-range, range, n),
        dy: Axis::new(-range, range, n),
        dtheta: vec![0.0],
    };
    let points = grid.points()?;
    let mut diagrams = Vec::new();
    for u in [0.9, 1.0, 1.1] {
        let pair = PairParameters::new(u, 1.0)?;
        let options = ClassifyOptions {
            pair,
            ..ClassifyOptions::default()
        };
        let r = sweep_planar(
            model,
            &points,
            &options,
            &SweepOptions::default(),
            &Silent,
            &Discard,
        )?;
        diagrams.push(RatioDiagram {
            pair,
            grid: n,
            range,
            counts: ClassCounts::of(&r.items),
        });
    }
    let cycles = cycle_starts(model)
        .iter()
        .map(|&(u, l, q, t)| {
            let p = PairParameters::new(u, l)?;
            refine_cycle_model(model, p, q, Some(t), &RefineOptions::default())
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(UnequalSection {
        persistence,
        diagrams,
        cycles,
    })
}
