//! Points of orbits: the reduced orbit sampled over one period, for figures.

use cohesion_analysis::{Dop853, IntegrateOptions, Sampling, integrate};
use cohesion_model::{Kernel, PairModel, PlanarPair};

use super::members::Member;
use crate::error::{Result, positive};

/// Samples per period of [`orbit_points_pair`].
pub const SAMPLES_PER_PERIOD: f64 = 300.0;

/// One member's orbit, sampled.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SampledOrbit {
    /// Index of the member in the family's list (from 0).
    pub index: usize,
    /// The states [Δx, Δy, Δθ] over one period.
    pub points: Vec<[f64; 3]>,
}

/// Samples (300 per period) of the reduced orbit through `q` over one period.
pub fn orbit_points<K: Kernel>(q: [f64; 3], period: f64) -> Result<Vec<[f64; 3]>> {
    orbit_points_pair(PlanarPair::<K>::new(), q, period)
}

/// Samples (300 per period) of the reduced orbit of any pair model, integrated at
/// rtol 1e-10 (absolute 1e-12).
pub fn orbit_points_pair<P: PairModel>(pair: P, q: [f64; 3], period: f64) -> Result<Vec<[f64; 3]>> {
    positive("period", period)?;
    let mut s = Dop853::with_tolerances(1e-10, 1e-12)?;
    let tr = integrate(
        &pair,
        &mut s,
        0.0,
        &q,
        period,
        &[],
        IntegrateOptions {
            max_steps: 10_000_000,
            sampling: Sampling::Every(period / SAMPLES_PER_PERIOD),
        },
    )?;
    Ok((0..tr.len())
        .map(|k| [tr.state(k)[0], tr.state(k)[1], tr.state(k)[2]])
        .collect())
}

/// About `count` orbits of a family, evenly spread: every ⌈n / count⌉-th member
/// from the first.
pub fn sample_members<P: PairModel>(
    pair: P,
    members: &[Member],
    count: usize,
) -> Result<Vec<SampledOrbit>> {
    let pick = members.len().div_ceil(count.max(1)).max(1);
    members
        .iter()
        .enumerate()
        .filter(|(k, _)| k % pick == 0)
        .map(|(index, m)| {
            Ok(SampledOrbit {
                index,
                points: orbit_points_pair(pair, m.state, m.period)?,
            })
        })
        .collect()
}
