//! Reading the section points Pₖ of unequal swimmers (module doc of
//! `cycles.rs`): repeats after k returns, the contraction before convergence,
//! and the verdict at `t_max` (quasi-periodic or undetermined).

use cohesion_analysis::{EventRecord, torus};

use super::classification::Classification;
use crate::MotionClass;

/// Consecutive repeats that decide periodicity.
pub const CONFIRM: usize = 3;
/// A repeat is |P_i − P_{i+k}| below this times (1 + max |d|) (the non-planar
/// classifier's `PERIODIC_TOL`).
pub const PERIODIC_TOL: f64 = 1e-6;
/// The largest roughness of an invariant circle (`cohesion_analysis::torus`'s, as
/// for the non-planar classifier).
const CIRCLE_ROUGHNESS: f64 = torus::CIRCLE_ROUGHNESS;
/// The fewest turns around an invariant circle (the non-planar `TORUS_TURNS`).
const TORUS_TURNS: f64 = 2.0;

/// A section point in (Δx, Δy, cos Δθ, sin Δθ).
pub(super) fn embed(x: &[f64]) -> [f64; 4] {
    let (s, c) = x[2].sin_cos();
    [x[0], x[1], c, s]
}

fn dist(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// |P_i − P_{i+k}| for every i.
fn repeats(pts: &[[f64; 4]], k: usize) -> Vec<f64> {
    (0..pts.len().saturating_sub(k))
        .map(|i| dist(&pts[i], &pts[i + k]))
        .collect()
}

/// The first k (1..8) whose last [`CONFIRM`] repeats are below `tol`, with the
/// largest of them and the contraction ratio before convergence.
pub(super) fn periodic(pts: &[[f64; 4]], tol: f64) -> Option<(usize, f64, Option<f64>)> {
    (1..=8).find_map(|k| {
        let e = repeats(pts, k);
        if e.len() < CONFIRM {
            return None;
        }
        let worst = e[e.len() - CONFIRM..].iter().copied().fold(0.0, f64::max);
        (worst < tol).then(|| (k, worst, contraction(&e, k, tol)))
    })
}

/// e_{a+k}/e_a at the last a with e_a above 100 `tol` (the noise floor well below).
fn contraction(e: &[f64], k: usize, tol: f64) -> Option<f64> {
    (0..e.len().saturating_sub(k))
        .rev()
        .find(|&a| e[a] > 100.0 * tol)
        .map(|a| e[a + k] / e[a])
}

/// At `t_max`: quasi-periodic (a smooth invariant circle of the return map whose
/// points do not contract) or undetermined.
pub(super) fn at_t_max(sections: &[EventRecord], residual: f64) -> Classification {
    let n = sections.len();
    let pts: Vec<[f64; 4]> = sections.iter().map(|e| embed(&e.state)).collect();
    let e = repeats(&pts, 1);
    let third = e.len() / 3;
    let mean = |s: &[f64]| s.iter().sum::<f64>() / s.len().max(1) as f64;
    let steady = third > 0 && mean(&e[e.len() - third..]) > 0.5 * mean(&e[..third]);
    let v: Vec<Vec<f64>> = pts.iter().map(|p| p.to_vec()).collect();
    let fit = torus::circle_fit(&v);
    match fit {
        Some(f)
            if n >= 30
                && steady
                && f.roughness < CIRCLE_ROUGHNESS
                && f.rotation_number * n as f64 >= TORUS_TURNS =>
        {
            Classification::simple(
                MotionClass::QuasiPeriodic,
                None,
                residual,
                format!(
                    "the {n} section points lie on an invariant circle of the return map (roughness {:.1}, rotation number {:.6}): a 2-torus",
                    f.roughness, f.rotation_number
                ),
            )
        }
        _ => {
            let last = e.last().copied().unwrap_or(f64::NAN);
            Classification::simple(
                MotionClass::Undetermined,
                None,
                residual,
                format!(
                    "no collision or divergence, and the section points do not converge by t_max ({n} returns, last |P − P'| = {last:.1e})"
                ),
            )
        }
    }
}
