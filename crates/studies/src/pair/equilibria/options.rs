//! The options of the complete search: the box, the seed grid, the tolerances, with
//! their checks (ranges, and the cost of the request before it is run).

use std::f64::consts::PI;

use crate::error::{Result, StudyError};

/// The largest number of Newton iterations one search may ask for (the worst case:
/// every start of every grid run to `max_iter`, [`cost`]): about a minute of work.
pub const MAX_NEWTON_ITERATIONS: u128 = 100_000_000;

/// Options of [`super::search::search`].
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SearchOptions {
    /// The box is |Δx| ≤ `dx_max`, |Δy| ≤ `dy_max`, Δθ ∈ (−π, π] (default 5, 5).
    pub dx_max: f64,
    /// See `dx_max`.
    pub dy_max: f64,
    /// Seed grid: points in Δx and in Δy (on [−max, max], ends included) and in Δθ
    /// (−π + 2πk/n, k = 1..n) (default 21, 21, 12).
    pub seeds: [usize; 3],
    /// Newton's residual tolerance |F| (default 1e-12).
    pub tol: f64,
    /// Newton's iteration limit per start (default 60).
    pub max_iter: usize,
    /// Roots closer than this are one root (default 1e-7).
    pub merge_tol: f64,
    /// σ_min/max(1, σ_max) of ∂F/∂q below this: rank-deficient, a family (1e-7).
    pub rank_tol: f64,
    /// Eigenvalues with |Re λ| ≤ this · max(1, |λ|max) are neutral (default 1e-8).
    pub neutral_tol: f64,
    /// Largest continuation step along a family (default 0.05).
    pub max_step: f64,
    /// A root within this of a traced family belongs to it (default 2e-3; the
    /// chord of a step is within 1e-3 of the curve at the default steps).
    pub absorb_tol: f64,
    /// The deflation power p and shift σ (Farrell et al. 2015; default 2, 1).
    pub deflation: [f64; 2],
    /// Repeat the search on the seed grid refined by 2 per axis (default true).
    pub refine: bool,
    /// Refinement levels at most: a level after the first runs only if the one
    /// before found something new and the budget allows (default 2, 1 to 6).
    pub max_refinements: usize,
}

impl Default for SearchOptions {
    fn default() -> Self {
        SearchOptions {
            dx_max: 5.0,
            dy_max: 5.0,
            seeds: [21, 21, 12],
            tol: 1e-12,
            max_iter: 60,
            merge_tol: 1e-7,
            rank_tol: 1e-7,
            neutral_tol: 1e-8,
            max_step: 0.05,
            absorb_tol: 2e-3,
            deflation: [2.0, 1.0],
            refine: true,
            max_refinements: 2,
        }
    }
}

/// The worst-case Newton iterations of one start of [`super::roots`]: the plain and
/// the deflated run, each with its polish of 4.
pub fn iterations_per_start(max_iter: usize) -> u128 {
    2 * (max_iter as u128 + 4)
}

/// The worst-case Newton iterations of one pass on the grid of `seeds`.
pub fn cost(o: &SearchOptions, seeds: [usize; 3]) -> u128 {
    let starts = seeds.iter().map(|&n| n as u128).product::<u128>();
    starts * iterations_per_start(o.max_iter)
}

/// The seed counts of the grid refined by 2 per axis: every interval halved
/// (2n − 1 points on the closed Δx, Δy ranges, 2n on the Δθ circle).
pub fn refined(seeds: [usize; 3]) -> [usize; 3] {
    [2 * seeds[0] - 1, 2 * seeds[1] - 1, 2 * seeds[2]]
}

/// The seed grid (Δx fastest varying last: ordered by Δx, then Δy, then Δθ).
pub fn seed_grid(o: &SearchOptions, seeds: [usize; 3]) -> Vec<[f64; 3]> {
    let axis = |n: usize, m: f64| -> Vec<f64> {
        if n == 1 {
            vec![0.0]
        } else {
            (0..n)
                .map(|i| -m + 2.0 * m * i as f64 / (n - 1) as f64)
                .collect()
        }
    };
    let (xs, ys) = (axis(seeds[0], o.dx_max), axis(seeds[1], o.dy_max));
    let ts: Vec<f64> = (1..=seeds[2])
        .map(|k| -PI + 2.0 * PI * k as f64 / seeds[2] as f64)
        .collect();
    let mut out = Vec::with_capacity(xs.len() * ys.len() * ts.len());
    for &x in &xs {
        for &y in &ys {
            for &t in &ts {
                out.push([x, y, t]);
            }
        }
    }
    out
}

fn positive(option: &'static str, v: f64, max: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 && v <= max {
        Ok(())
    } else {
        Err(StudyError::invalid(option, v, format!("in (0, {max}]")))
    }
}

impl SearchOptions {
    /// Checks every option and the cost: the worst case of the first pass and, if
    /// `refine`, of the first refinement ≤ [`MAX_NEWTON_ITERATIONS`] (later levels
    /// run only within what is left, see [`super::search`]).
    pub fn validate(&self) -> Result<()> {
        positive("dx_max", self.dx_max, 1e3)?;
        positive("dy_max", self.dy_max, 1e3)?;
        for &n in &self.seeds {
            if !(1..=10_000).contains(&n) {
                return Err(StudyError::invalid(
                    "seeds",
                    format!("{:?}", self.seeds),
                    "three counts, each from 1 to 10000",
                ));
            }
        }
        if !(1..=1000).contains(&self.max_iter) {
            return Err(StudyError::invalid("max_iter", self.max_iter, "1 to 1000"));
        }
        positive("tol", self.tol, 1e-6)?;
        positive("merge_tol", self.merge_tol, 0.1)?;
        positive("rank_tol", self.rank_tol, 1e-2)?;
        positive("neutral_tol", self.neutral_tol, 1e-2)?;
        positive("max_step", self.max_step, 1.0)?;
        positive("absorb_tol", self.absorb_tol, 0.1)?;
        positive("deflation", self.deflation[0], 10.0)?;
        positive("deflation", self.deflation[1], 1e3)?;
        if !(1..=6).contains(&self.max_refinements) {
            let n = self.max_refinements;
            return Err(StudyError::invalid("max_refinements", n, "1 to 6"));
        }
        let mut requested = cost(self, self.seeds);
        if self.refine {
            requested += cost(self, refined(self.seeds));
        }
        if requested > MAX_NEWTON_ITERATIONS {
            return Err(StudyError::TooLarge {
                option: "seeds",
                value: format!("{:?} (seeds) × {} (max_iter)", self.seeds, self.max_iter),
                requested,
                unit: "Newton iterations",
                limit: MAX_NEWTON_ITERATIONS,
            });
        }
        Ok(())
    }
}
