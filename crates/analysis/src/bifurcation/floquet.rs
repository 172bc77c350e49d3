//! Multipliers along a branch of cycles, their test functions, and the location of
//! period doublings and Neimark–Sacker points (see [`super::cycles`]).

use super::field::ParameterField;
use super::shooting::{Chord, ShootingMap};
use super::types::{Bifurcation, BifurcationKind, BranchPoint, Rejected};
use crate::brent::brent_root;
use crate::error::AnalysisError;
use crate::newton::{NewtonOptions, newton};
use crate::stability::{Complex, stability};

/// The multipliers at z = (x₀, T, μ) by decreasing modulus, and the index of the
/// trivial one (nearest 1).
pub fn multipliers<P: ParameterField + Clone>(
    map: &ShootingMap<P>,
    z: &[f64],
) -> Result<(Vec<Complex>, usize), AnalysisError> {
    let n = z.len() - 2;
    let m = map.monodromy(z).ok_or(AnalysisError::NonFinite {
        t: z[n],
        component: 0,
    })?;
    let mut mult = stability(m.as_slice(), n, 1e-300)?.eigenvalues;
    mult.sort_by(|a, b| b[0].hypot(b[1]).total_cmp(&a[0].hypot(a[1])));
    let trivial = (0..n)
        .min_by(|&i, &j| {
            (mult[i][0] - 1.0)
                .hypot(mult[i][1])
                .total_cmp(&(mult[j][0] - 1.0).hypot(mult[j][1]))
        })
        .ok_or(AnalysisError::EigenFailed)?;
    Ok((mult, trivial))
}

fn nontrivial(mult: &[Complex], trivial: usize) -> Vec<Complex> {
    (0..mult.len())
        .filter(|&i| i != trivial)
        .map(|i| mult[i])
        .collect()
}

fn cmul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

/// ψ_PD = Re Π(1 + mᵢ) or ψ_NS = Re Π_{i<j}(mᵢmⱼ − 1) over the non-trivial multipliers.
pub fn test_function(kind: BifurcationKind, m: &[Complex]) -> f64 {
    let mut p = (1.0, 0.0);
    match kind {
        BifurcationKind::PeriodDoubling => m.iter().for_each(|z| p = cmul(p, (1.0 + z[0], z[1]))),
        _ => {
            for i in 0..m.len() {
                for j in i + 1..m.len() {
                    let q = cmul((m[i][0], m[i][1]), (m[j][0], m[j][1]));
                    p = cmul(p, (q.0 - 1.0, q.1));
                }
            }
        }
    }
    p.0
}

/// A regular point of a cycle branch at z = (x₀, T, μ).
pub fn orbit_point<P: ParameterField + Clone>(
    map: &ShootingMap<P>,
    z: &[f64],
    s: f64,
    tol: f64,
) -> Result<BranchPoint, AnalysisError> {
    let n = z.len() - 2;
    let (mult, trivial) = multipliers(map, z)?;
    let unstable = nontrivial(&mult, trivial)
        .iter()
        .filter(|m| m[0].hypot(m[1]) > 1.0 + tol)
        .count();
    Ok(BranchPoint {
        parameter: z[n + 1],
        x: z[..n].to_vec(),
        s,
        unstable,
        eigenvalues: Vec::new(),
        period: Some(z[n]),
        multipliers: Some(mult),
        special: None,
    })
}

fn labelled(
    mut p: BranchPoint,
    kind: BifurcationKind,
    residual: f64,
    omega: Option<f64>,
) -> BranchPoint {
    p.special = Some(Bifurcation {
        kind,
        residual,
        omega,
        first_lyapunov: None,
    });
    p
}

/// A fold of cycles located by the continuation at z, checked by a second
/// multiplier within 10⁻³ of 1.
pub fn cycle_fold<P: ParameterField + Clone>(
    map: &ShootingMap<P>,
    z: &[f64],
    s: f64,
    tol: f64,
) -> Result<Result<BranchPoint, Rejected>, AnalysisError> {
    let p = orbit_point(map, z, s, tol)?;
    let (mult, trivial) = multipliers(map, z)?;
    let second = nontrivial(&mult, trivial)
        .iter()
        .map(|m| (m[0] - 1.0).hypot(m[1]))
        .fold(f64::INFINITY, f64::min);
    if second > 1e-3 {
        return Ok(Err(Rejected {
            kind: BifurcationKind::CycleFold,
            parameter: p.parameter,
            reason: format!("no second multiplier near 1 (nearest at distance {second:.3e})"),
        }));
    }
    Ok(Ok(labelled(p, BifurcationKind::CycleFold, second, None)))
}

/// The point at fraction σ of the step za → zb, corrected onto the branch.
fn on_chord<P: ParameterField + Clone>(
    map: &ShootingMap<P>,
    za: &[f64],
    d: &[f64],
    sigma: f64,
) -> Option<Vec<f64>> {
    let chord = Chord { map, za, d, sigma };
    let guess: Vec<f64> = za.iter().zip(d).map(|(a, b)| a + sigma * b).collect();
    let opts = NewtonOptions {
        residual_tol: 1e-11,
        max_iter: 20,
        ..NewtonOptions::default()
    };
    newton(&chord, &guess, opts).ok().map(|r| r.x)
}

/// Locates a zero of ψ_PD or ψ_NS in the step between `z` = (za, zb), whose points
/// are `pts`; `None` if the test function keeps its sign.
pub fn locate<P: ParameterField + Clone>(
    map: &ShootingMap<P>,
    (za, zb): (&[f64], &[f64]),
    pts: (&BranchPoint, &BranchPoint),
    kind: BifurcationKind,
    tol: f64,
) -> Result<Option<Result<BranchPoint, Rejected>>, AnalysisError> {
    let psi_of = |p: &BranchPoint| {
        let mult = p.multipliers.as_deref().unwrap_or(&[]);
        let tr = (0..mult.len()).min_by(|&i, &j| {
            (mult[i][0] - 1.0)
                .hypot(mult[i][1])
                .total_cmp(&(mult[j][0] - 1.0).hypot(mult[j][1]))
        });
        tr.map_or(1.0, |t| test_function(kind, &nontrivial(mult, t)))
    };
    let (pa, pb) = (psi_of(pts.0), psi_of(pts.1));
    if (pa > 0.0) == (pb > 0.0) || pa == 0.0 {
        return Ok(None);
    }
    let d: Vec<f64> = za.iter().zip(zb).map(|(a, b)| b - a).collect();
    let psi = |sigma: f64| -> f64 {
        on_chord(map, za, &d, sigma)
            .and_then(|z| multipliers(map, &z).ok())
            .map_or(f64::NAN, |(m, t)| test_function(kind, &nontrivial(&m, t)))
    };
    let sigma = brent_root(psi, 0.0, 1.0, pa, pb, 1e-12);
    let reject = |reason: String, mu: f64| {
        Ok(Some(Err(Rejected {
            kind,
            parameter: mu,
            reason,
        })))
    };
    let Some(z) = on_chord(map, za, &d, sigma) else {
        return reject(
            "the corrector failed at the located point".into(),
            pts.0.parameter,
        );
    };
    let p = orbit_point(map, &z, pts.0.s + sigma * (pts.1.s - pts.0.s), tol)?;
    let (mult, trivial) = multipliers(map, &z)?;
    let m = nontrivial(&mult, trivial);
    let residual = test_function(kind, &m).abs();
    let check = match kind {
        BifurcationKind::PeriodDoubling => m
            .iter()
            .find(|z| (z[0] + 1.0).hypot(z[1]) < 1e-6)
            .map(|_| None),
        _ => m
            .iter()
            .find(|z| z[1] > 1e-6 && (z[0].hypot(z[1]) - 1.0).abs() < 1e-6)
            .map(|z| Some(z[1].atan2(z[0]))),
    };
    match check {
        Some(omega) => Ok(Some(Ok(labelled(p, kind, residual, omega)))),
        None => reject(
            format!("the critical multipliers are not at the expected place: {m:?}"),
            p.parameter,
        ),
    }
}
