//! Relative periodic orbits of the planar pair (braids and orbits, paper Figs. 8,
//! 10, 11b): refinement, Floquet multipliers, drift, and families.
//!
//! Every cohesive motion the classifier proves periodic is a *symmetric* orbit: it
//! meets the fixed set of a reversor S (R: Δθ ∈ 2πℤ, or M∘R) at a point p and again
//! half a period later. The orbit is refined by half-period shooting: Newton's
//! method on σ_S(φ_τ(p)) = 0 for the half period τ, the start p held on Fix(S) (its
//! two coordinates there are the family's parameters, which makes the problem
//! well posed, cf. Muñoz-Almaraz et al. 2003). Families are continued by
//! pseudo-arclength in (u, τ), u a coordinate along Fix(S) (`ReturnProblem`).
//! The monodromy matrix of the full period comes from the variational equations; all
//! three multipliers of these orbits are 1 (time shift and the two family
//! directions), and the size of the Jordan block, read from the ranks, says how far
//! numerical error may split them (`Floquet::unit_multiplier_tolerance`).

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use cohesion_analysis::{
    ContinuationOptions, Dop853, Floquet, IntegrateOptions, NewtonOptions, ReturnProblem, Sampling,
    continue_curve, floquet, integrate, monodromy, newton,
};
use cohesion_model::nalgebra::DMatrix;
use cohesion_model::{
    Jacobian, Kernel, Kernel2d, Kernel3d, ModelKind, PairModel, PlanarPair, ReconstructedPair,
};
use plotters::style::RGBColor;

use cohesion_plot::chart::{Axes, Panel, Series, panels};
use cohesion_studies::ClassifyOptions;
use cohesion_studies::classify::classify_pair;

/// Arguments of `cohesion orbit`.
#[derive(Clone, Debug, clap::Args)]
pub struct OrbitArgs {
    /// Model: 3d or 2d.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Guess: Δx.
    #[arg(long, allow_hyphen_values = true)]
    pub dx: f64,
    /// Guess: Δy.
    #[arg(long, allow_hyphen_values = true)]
    pub dy: f64,
    /// Guess: Δθ (radians; pi/4 accepted).
    #[arg(long, allow_hyphen_values = true, value_parser = crate::angle::parse_angle, default_value = "0")]
    pub dtheta: f64,
    /// Integration tolerance of the shooting and the monodromy matrix.
    #[arg(long, default_value_t = 1e-12)]
    pub rtol: f64,
    /// Print the report as JSON.
    #[arg(long)]
    pub json: bool,
    /// Plot the lab-frame paths over `--periods` periods.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Periods to plot.
    #[arg(long, default_value_t = 3.0)]
    pub periods: f64,
    /// Non-planar guess (paper §III.D convention, `docs/model.md`).
    #[command(flatten)]
    pub nonplanar: crate::args::NonPlanarArgs,
    /// Also the stability of the (planar, 3d) orbit to out-of-plane tilts.
    #[arg(long)]
    pub transverse: bool,
}

/// Which reversor's fixed set the orbit is symmetric about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Symmetry {
    /// R = E∘T, Fix(R) = {Δθ ∈ 2πℤ}.
    R,
    /// M∘R, Fix = {Δx cos(Δθ/2) + Δy sin(Δθ/2) = 0}.
    MR,
}

fn sigma(s: Symmetry, x: &[f64]) -> (f64, Vec<f64>) {
    let (sn, cs) = (0.5 * x[2]).sin_cos();
    match s {
        Symmetry::R => (sn, vec![0.0, 0.0, 0.5 * cs]),
        Symmetry::MR => (
            x[0] * cs + x[1] * sn,
            vec![cs, sn, 0.5 * (-x[0] * sn + x[1] * cs)],
        ),
    }
}

/// The family coordinate's direction along the fixed set through p: Δx for R (at fixed
/// Δy and Δθ), along the line Δx cos(Δθ/2) + Δy sin(Δθ/2) = 0 for M∘R.
fn fixed_set_direction(s: Symmetry, p: &[f64]) -> [f64; 3] {
    match s {
        Symmetry::R => [1.0, 0.0, 0.0],
        Symmetry::MR => {
            let (sn, cs) = (0.5 * p[2]).sin_cos();
            [-sn, cs, 0.0]
        }
    }
}

/// The drift of a relative periodic orbit over one period: the rigid motion of the
/// plane taking the pair at the start to the pair one period later.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Drift {
    /// Rotation angle, wrapped to (−π, π] (0 for braids).
    pub rotation: f64,
    /// Translation of swimmer 1 (lab frame = swimmer 1's body frame at the start).
    pub translation: [f64; 2],
    /// For rotating orbits: the centre the pair circles.
    pub centre: Option<[f64; 2]>,
}

/// A refined relative periodic orbit.
#[derive(Clone, Debug, serde::Serialize)]
pub struct OrbitReport {
    /// Model.
    pub model: ModelKind,
    /// Braid, complex braid, orbit or complex orbit (the classifier's criteria).
    pub kind: String,
    /// The guess given.
    pub guess: [f64; 3],
    /// The orbit's point on the fixed set of its reversor.
    pub state: [f64; 3],
    /// Which reversor.
    pub symmetry: Symmetry,
    /// The period T.
    pub period: f64,
    /// ‖φ_T(x₀) − x₀‖ (integrated at `rtol`).
    pub residual: f64,
    /// Newton iterations of the half-period shooting.
    pub newton_iterations: usize,
    /// |σ| at each Newton iterate.
    pub residual_history: Vec<f64>,
    /// Floquet multipliers as (re, im).
    pub multipliers: Vec<[f64; 2]>,
    /// The monodromy matrix, column-major 3 × 3.
    pub monodromy: Vec<f64>,
    /// Cross-check by full-period shooting (Newton on (x₀, T) with the phase condition,
    /// Δy held as the family coordinate): its period and residual. It needs no symmetry,
    /// so it also serves orbits that have none. Not computed for rings (cost).
    pub full_period_check: Option<[f64; 2]>,
    /// Floquet analysis (trivial-multiplier check, singular values of M − I,
    /// Jordan block, tolerance on the unit multipliers).
    pub floquet: Floquet,
    /// "neutral (family)" when every multiplier is within the tolerance of the unit
    /// circle, else "unstable".
    pub stability: String,
    /// Period–amplitude shear dT/du along the fixed set (u = Δx at fixed Δy for R).
    pub period_shear: f64,
    /// Drift per period.
    pub drift: Drift,
    /// The state half a period later.
    pub half_period_state: [f64; 3],
    /// For R-symmetric orbits: ‖q(T/2) − M q(0)‖ (zero for the mirror-symmetric braids
    /// of the Δθ = 0 plane).
    pub mirror_defect: Option<f64>,
    /// Integration tolerance used.
    pub rtol: f64,
}

/// Refines the orbit through (or near) `guess` for kernel `K`.
pub fn refine<K: Kernel>(model: ModelKind, guess: [f64; 3], rtol: f64) -> Result<OrbitReport> {
    refine_pair(model, PlanarPair::<K>::new(), guess, rtol)
}

/// Refines the orbit through (or near) `guess` for any pair model with a Jacobian
/// (the vortex rings use a finite-difference one).
pub fn refine_pair<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    guess: [f64; 3],
    rtol: f64,
) -> Result<OrbitReport> {
    for (n, v) in [("dx", guess[0]), ("dy", guess[1]), ("dtheta", guess[2])] {
        cohesion_model::finite(n, v)?;
    }
    if !(rtol.is_finite() && rtol > 0.0) {
        bail!("--rtol must be positive and finite, got {rtol}");
    }
    // A finite-difference Jacobian (rings) bounds the attainable tolerance.
    let rtol = rtol.max(pair.variational_rtol_floor());
    // A loose classification (rtol 1e-8) finds the symmetry and a first guess of the
    // return; Newton at `rtol` then refines it (and shows its quadratic convergence).
    let copts = ClassifyOptions {
        rtol: 1e-8,
        ..ClassifyOptions::default()
    };
    let c = classify_pair(&pair, guess, &copts)?;
    if c.period.is_none() {
        bail!(
            "no periodic orbit through ({}, {}, {}): the motion is `{}` ({})",
            guess[0],
            guess[1],
            guess[2],
            c.class,
            c.reason
        );
    }
    let field = pair;
    let mut s = Dop853::with_tolerances(rtol, rtol * 1e-2)?;
    let ends = IntegrateOptions {
        max_steps: 10_000_000,
        sampling: Sampling::Ends,
    };
    let t_a = c.crossings[0];
    let p: Vec<f64> = if t_a > 0.0 {
        integrate(&field, &mut s, 0.0, &guess, t_a, &[], ends)?
            .final_state()
            .to_vec()
    } else {
        guess.to_vec()
    };
    let symmetry = if sigma(Symmetry::R, &p).0.abs() <= sigma(Symmetry::MR, &p).0.abs() {
        Symmetry::R
    } else {
        Symmetry::MR
    };
    // Put the start exactly on the fixed set (every point of it with a return lies on
    // a periodic orbit, so this only picks the family member).
    let p: Vec<f64> = match symmetry {
        Symmetry::R => vec![
            p[0],
            p[1],
            std::f64::consts::TAU * (p[2] / std::f64::consts::TAU).round(),
        ],
        Symmetry::MR => {
            let (g, grad) = sigma(Symmetry::MR, &p);
            let n2 = grad[0] * grad[0] + grad[1] * grad[1];
            vec![p[0] - g * grad[0] / n2, p[1] - g * grad[1] / n2, p[2]]
        }
    };
    let start = |_: &[f64]| (p.clone(), DMatrix::zeros(3, 0));
    let sec = move |x: &[f64]| sigma(symmetry, x);
    let problem = ReturnProblem::new(field, 0, &start, &sec, rtol);
    let tau0 = c.crossings[1] - c.crossings[0];
    let nr = newton(
        &problem,
        &[tau0],
        NewtonOptions {
            residual_tol: 1e-14,
            max_iter: 20,
            ..Default::default()
        },
    )
    .context("half-period shooting")?;
    let tau = nr.x[0];
    let period = 2.0 * tau;
    let (xt, m) = monodromy(&field, &p, period, rtol)?;
    let residual = xt
        .iter()
        .zip(&p)
        .map(|(a, b)| (a - b).powi(2))
        .sum::<f64>()
        .sqrt();
    let mut f0 = vec![0.0; 3];
    field.eval(0.0, &p, &mut f0);
    let fl = floquet(&m, &f0, 1e-6)?;
    let stability = if fl
        .multipliers
        .iter()
        .all(|z| (z[0].hypot(z[1]) - 1.0).abs() <= fl.unit_multiplier_tolerance)
    {
        "neutral (family)"
    } else {
        "unstable"
    };
    // Shear along the fixed set: the one-parameter return problem's implicit derivative.
    let dir = fixed_set_direction(symmetry, &p);
    let line = |u: &[f64]| {
        (
            vec![p[0] + u[0] * dir[0], p[1] + u[0] * dir[1], p[2]],
            DMatrix::from_column_slice(3, 1, &dir),
        )
    };
    let fam = ReturnProblem::new(field, 1, &line, &sec, rtol);
    let mut j = [0.0; 2];
    cohesion_model::Map::jacobian(&fam, &[0.0, tau], &mut j);
    let period_shear = -2.0 * j[0] / j[1];
    // Drift from the reconstruction over one period.
    let ext = ReconstructedPair::new(pair);
    let tr = integrate(
        &ext,
        &mut s,
        0.0,
        &[p[0], p[1], p[2], 0.0, 0.0, 0.0],
        period,
        &[],
        ends,
    )?;
    let e = tr.final_state();
    let rotation = cohesion_model::pair::wrap_angle(e[3]);
    let translation = [e[4], e[5]];
    let centre = (rotation.abs() > copts.rotation_tol).then(|| {
        // c = R(φ) c + b  ⇒  (I − R(φ)) c = b.
        let (sn, cs) = rotation.sin_cos();
        let (a11, a12, a21, a22) = (1.0 - cs, sn, -sn, 1.0 - cs);
        let det = a11 * a22 - a12 * a21;
        [
            (a22 * translation[0] - a12 * translation[1]) / det,
            (-a21 * translation[0] + a11 * translation[1]) / det,
        ]
    });
    let half = integrate(&field, &mut s, 0.0, &p, tau, &[], ends)?;
    let h = half.final_state();
    let mirror_defect = (symmetry == Symmetry::R)
        .then(|| ((h[0] + p[0]).powi(2) + (h[1] - p[1]).powi(2) + (h[2] + p[2]).powi(2)).sqrt());
    Ok(OrbitReport {
        model,
        kind: c.class.to_string(),
        guess,
        state: [p[0], p[1], p[2]],
        symmetry,
        period,
        residual,
        newton_iterations: nr.iterations,
        residual_history: nr.residuals,
        multipliers: fl.multipliers.clone(),
        monodromy: m.as_slice().to_vec(),
        // Skipped for models with a finite-difference Jacobian (rings), for which each
        // variational integration takes seconds.
        full_period_check: (pair.variational_rtol_floor() == 0.0)
            .then(|| {
                cohesion_analysis::shoot(
                    &field,
                    &p,
                    period,
                    cohesion_analysis::ShootingOptions {
                        rtol,
                        tol: 1e-10,
                        max_iter: 20,
                        fixed: [Some(1), None, None, None],
                    },
                )
                .ok()
                .map(|o| [o.period, o.residual])
            })
            .flatten(),
        floquet: fl,
        stability: stability.into(),
        period_shear,
        drift: Drift {
            rotation,
            translation,
            centre,
        },
        half_period_state: [h[0], h[1], h[2]],
        mirror_defect,
        rtol,
    })
}

/// Refines for a run-time model.
pub fn refine_model(model: ModelKind, guess: [f64; 3], rtol: f64) -> Result<OrbitReport> {
    match model {
        ModelKind::ThreeD => refine::<Kernel3d>(model, guess, rtol),
        ModelKind::TwoD => refine::<Kernel2d>(model, guess, rtol),
        ModelKind::Ring => refine_pair(model, cohesion_studies::ring_pair(), guess, rtol),
    }
}

/// `cohesion orbit` for a non-planar guess.
fn run_nonplanar(a: &OrbitArgs) -> Result<()> {
    if a.model != ModelKind::ThreeD {
        bail!(
            "non-planar orbits (--dz, --dalpha, --dbeta) need --model 3d, got --model {}",
            a.model
        );
    }
    if a.dtheta != 0.0 {
        bail!("--dtheta is planar; a non-planar guess takes --dalpha and --dbeta (degrees)");
    }
    let p = a.nonplanar.paper(a.dx, a.dy);
    let r = crate::screw::refine_nonplanar(p, a.rtol)?;
    if let Some(path) = &a.plot {
        if !(a.periods.is_finite() && a.periods > 0.0) {
            bail!("--periods must be positive, got {}", a.periods);
        }
        let x: [f64; 6] = r.state.clone().try_into().expect("six components");
        let lab = cohesion_model::nonplanar::lab_state(
            &cohesion_studies::classify::nonplanar::extended(x),
        );
        let init = crate::simulate::Initial {
            model: a.model,
            dim: 3,
            count: 2,
            x0: lab.to_vec(),
            reduced: None,
            label: format!("relative periodic orbit near {p:?}"),
        };
        let run = crate::simulate::RunArgs {
            t_end: a.periods * r.period,
            output_dt: Some(r.period / 200.0),
            ..crate::simulate::RunArgs::for_plots()
        };
        crate::plot::trajectory(path, &crate::simulate::simulate(init, &run)?)?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&r)?);
    } else {
        println!(
            "relative periodic orbit ({} return(s) of the guess, {}): {}; multipliers {:?}",
            r.returns,
            r.guess_class,
            r.describe(),
            r.multipliers
        );
    }
    Ok(())
}

/// `cohesion orbit`.
pub fn run(a: &OrbitArgs) -> Result<()> {
    if a.nonplanar.given() {
        return run_nonplanar(a);
    }
    if a.transverse && a.model != ModelKind::ThreeD {
        bail!(
            "--transverse needs --model 3d (the {} model has no out-of-plane direction)",
            a.model
        );
    }
    let r = refine_model(a.model, [a.dx, a.dy, a.dtheta], a.rtol)?;
    let transverse = if a.transverse {
        Some(crate::transverse::orbit(r.state, r.period, a.rtol)?)
    } else {
        None
    };
    if let Some(path) = &a.plot {
        if !(a.periods.is_finite() && a.periods > 0.0) {
            bail!("--periods must be positive, got {}", a.periods);
        }
        let run = crate::simulate::RunArgs {
            t_end: a.periods * r.period,
            output_dt: Some(r.period / 200.0),
            ..crate::simulate::RunArgs::for_plots()
        };
        let out =
            crate::simulate::simulate(crate::simulate::Initial::planar(a.model, r.state)?, &run)?;
        crate::plot::trajectory(path, &out)?;
    }
    if a.json {
        let mut v = serde_json::to_value(&r)?;
        if let Some(t) = &transverse {
            v["transverse"] = serde_json::to_value(t)?;
        }
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        if let Some(t) = &transverse {
            println!(
                "transverse (tilt) multiplier {:.12} (accuracy {:.1e}): {} to a small tilt",
                t.multiplier, t.accuracy, t.verdict
            );
        }
        println!(
            "{} ({:?}-symmetric) through ({:.12}, {:.12}, {:.12}): period {:.12}, residual {:.2e}, multipliers {:?}, drift rotation {:.3e}, translation ({:.6}, {:.6})",
            r.kind,
            r.symmetry,
            r.state[0],
            r.state[1],
            r.state[2],
            r.period,
            r.residual,
            r.multipliers,
            r.drift.rotation,
            r.drift.translation[0],
            r.drift.translation[1]
        );
    }
    Ok(())
}

/// Arguments of `cohesion orbit-family`.
#[derive(Clone, Debug, clap::Args)]
pub struct FamilyArgs {
    /// Model: 3d or 2d.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Start of the family: DX,DY,DTHETA (a guess, refined first).
    #[arg(long, allow_hyphen_values = true)]
    pub from: String,
    /// Members to compute (in both directions from the start together).
    #[arg(long, default_value_t = 100)]
    pub points: usize,
    /// Continuation step along the family.
    #[arg(long, default_value_t = 0.02)]
    pub step: f64,
    /// Stop when the half period exceeds this.
    #[arg(long, default_value_t = 500.0)]
    pub max_half_period: f64,
    /// Integration tolerance.
    #[arg(long, default_value_t = 1e-11)]
    pub rtol: f64,
    /// Write the family as CSV.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Plot period against the family coordinate and the orbits in the reduced space.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Also the transverse (tilt) multiplier and precession of every member (3d), in
    /// the CSV and as a map (`<plot>` with `-transverse` before the extension).
    #[arg(long)]
    pub transverse: bool,
}

impl FamilyArgs {
    /// A family of `points` members through `from` with the default step (0.02),
    /// half-period limit (500) and tolerance (1e-11), without files.
    pub fn new(model: ModelKind, from: &str, points: usize) -> Self {
        FamilyArgs {
            model,
            from: from.into(),
            points,
            step: 0.02,
            max_half_period: 500.0,
            rtol: 1e-11,
            out: None,
            plot: None,
            transverse: false,
        }
    }
}

/// One member of a family.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Member {
    /// Family coordinate u (along the fixed set).
    pub u: f64,
    /// Start on the fixed set.
    pub state: [f64; 3],
    /// Period.
    pub period: f64,
    /// Class.
    pub kind: String,
}

/// Continues the family through `from`.
pub fn family<K: Kernel>(
    model: ModelKind,
    from: [f64; 3],
    a: &FamilyArgs,
) -> Result<(OrbitReport, Vec<Member>)> {
    family_pair(model, PlanarPair::<K>::new(), from, a)
}

/// Continues the family through `from` for any pair model with a Jacobian.
pub fn family_pair<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    from: [f64; 3],
    a: &FamilyArgs,
) -> Result<(OrbitReport, Vec<Member>)> {
    if a.points < 2
        || !(a.step.is_finite() && a.step > 0.0)
        || !(a.max_half_period.is_finite() && a.max_half_period > 0.0)
    {
        bail!("need --points ≥ 2, a positive --step and a positive --max-half-period");
    }
    let base = refine_pair(model, pair, from, a.rtol)?;
    let p = base.state;
    let symmetry = base.symmetry;
    let dir = fixed_set_direction(symmetry, &p);
    let line = |u: &[f64]| {
        (
            vec![p[0] + u[0] * dir[0], p[1] + u[0] * dir[1], p[2]],
            DMatrix::from_column_slice(3, 1, &dir),
        )
    };
    let sec = move |x: &[f64]| sigma(symmetry, x);
    let fam = ReturnProblem::new(pair, 1, &line, &sec, a.rtol);
    let half = a.points / 2;
    let mut members = Vec::new();
    for sgn in [-1.0, 1.0] {
        let opts = ContinuationOptions {
            step: a.step,
            max_step: 5.0 * a.step,
            max_points: if sgn < 0.0 {
                half.max(1) + 1
            } else {
                a.points - half
            },
            lower: vec![-6.0, 1e-3],
            upper: vec![6.0, a.max_half_period],
            tol: 1e-11,
            ..Default::default()
        };
        let curve = continue_curve(&fam, &[0.0, base.period / 2.0], &[sgn, 0.0], &opts)
            .context("continuing the family")?;
        let mut pts: Vec<Member> = curve
            .points
            .iter()
            .skip(if sgn > 0.0 { 0 } else { 1 })
            .map(|q| {
                let state = [p[0] + q.x[0] * dir[0], p[1] + q.x[0] * dir[1], p[2]];
                let kind = classify_pair(&pair, state, &ClassifyOptions::default())
                    .map_or_else(|_| "error".to_string(), |c| c.class.to_string());
                Member {
                    u: q.x[0],
                    state,
                    period: 2.0 * q.x[1],
                    kind,
                }
            })
            .collect();
        // The family is followed only while its members are physical periodic motions:
        // it ends where the start configuration reaches contact (or stops being periodic).
        if let Some(cut) = pts.iter().position(|m| {
            !matches!(
                m.kind.as_str(),
                "braid" | "complex-braid" | "oscillatory" | "orbit" | "complex-orbit"
            )
        }) {
            pts.truncate(cut);
        }
        if sgn < 0.0 {
            pts.reverse();
        }
        members.extend(pts);
    }
    Ok((base, members))
}

/// Parses a reduced state "Δx,Δy,Δθ" (angles in the units `crate::angle` accepts)
/// given to option `name`.
pub fn parse_state(text: &str, name: &str) -> Result<[f64; 3]> {
    let v: Vec<f64> = text
        .split(',')
        .map(|s| crate::angle::parse_angle(s.trim()).map_err(|e| anyhow::anyhow!("{name}: {e}")))
        .collect::<Result<_>>()?;
    if v.len() != 3 {
        bail!("{name} needs three values DX,DY,DTHETA, got {text:?}");
    }
    Ok([v[0], v[1], v[2]])
}

/// `cohesion orbit-family`.
pub fn run_family(a: &FamilyArgs) -> Result<()> {
    let from = parse_state(&a.from, "--from")?;
    let (base, members) = match a.model {
        ModelKind::ThreeD => family::<Kernel3d>(a.model, from, a)?,
        ModelKind::TwoD => family::<Kernel2d>(a.model, from, a)?,
        ModelKind::Ring => family_pair(a.model, cohesion_studies::ring_pair(), from, a)?,
    };
    if a.transverse && a.model != ModelKind::ThreeD {
        bail!(
            "--transverse needs --model 3d (the {} model has no out-of-plane direction)",
            a.model
        );
    }
    let transverse: Vec<crate::transverse::TransverseOrbit> = if a.transverse {
        members
            .iter()
            .map(|m| crate::transverse::orbit(m.state, m.period, a.rtol))
            .collect::<Result<_>>()?
    } else {
        Vec::new()
    };
    if let Some(path) = &a.out {
        let mut s = String::from("member,u,dx,dy,dtheta,period,kind");
        s.push_str(if a.transverse {
            ",transverse_multiplier,transverse_accuracy,precession,transverse_verdict\n"
        } else {
            "\n"
        });
        for (k, m) in members.iter().enumerate() {
            s.push_str(&format!(
                "{k},{},{},{},{},{},{}",
                m.u, m.state[0], m.state[1], m.state[2], m.period, m.kind
            ));
            if let Some(t) = transverse.get(k) {
                s.push_str(&format!(
                    ",{},{},{},{}",
                    t.multiplier,
                    t.accuracy,
                    t.precession.unwrap_or(f64::NAN),
                    t.verdict
                ));
            }
            s.push('\n');
        }
        std::fs::write(path, s).with_context(|| format!("cannot write {}", path.display()))?;
    }
    if let Some(path) = &a.plot {
        plot_family(path, a.model, &base, &members)?;
        if a.transverse {
            crate::transverse::plot_map(
                &path.with_file_name(format!(
                    "{}-transverse.svg",
                    path.file_stem()
                        .and_then(|s| s.to_str())
                        .unwrap_or("family")
                )),
                &members,
                &transverse,
            )?;
        }
    }
    if a.transverse {
        let sm = crate::transverse::summary(&transverse);
        eprintln!(
            "transverse: max ||μ⊥| − 1| = {:.2e} over {} members; verdicts {:?}; precession {:.3}..{:.3}",
            sm.worst,
            members.len(),
            sm.verdicts,
            sm.precession[0],
            sm.precession[1]
        );
    }
    eprintln!(
        "{} members of the {:?}-symmetric family through ({:.6}, {:.6}, {:.6}): periods {:.4}..{:.4}",
        members.len(),
        base.symmetry,
        base.state[0],
        base.state[1],
        base.state[2],
        members
            .iter()
            .map(|m| m.period)
            .fold(f64::INFINITY, f64::min),
        members.iter().map(|m| m.period).fold(0.0, f64::max)
    );
    Ok(())
}

/// Samples (300 per period) of the reduced orbit through `q` over one period.
pub fn orbit_points<K: Kernel>(q: [f64; 3], period: f64) -> Result<Vec<[f64; 3]>> {
    orbit_points_pair(PlanarPair::<K>::new(), q, period)
}

/// Samples (300 per period) of the reduced orbit of any pair model.
pub fn orbit_points_pair<P: PairModel>(pair: P, q: [f64; 3], period: f64) -> Result<Vec<[f64; 3]>> {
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
            sampling: Sampling::Every(period / 300.0),
        },
    )?;
    Ok((0..tr.len())
        .map(|k| [tr.state(k)[0], tr.state(k)[1], tr.state(k)[2]])
        .collect())
}

fn plot_family(
    path: &std::path::Path,
    model: ModelKind,
    base: &OrbitReport,
    members: &[Member],
) -> Result<()> {
    let c = RGBColor(0, 114, 178);
    let period = vec![Series {
        name: "period T".into(),
        points: members.iter().map(|m| (m.u, m.period)).collect(),
        colour: c,
        dashed: false,
        markers: false,
    }];
    let mut xy = Vec::new();
    let mut xt = Vec::new();
    let pick = members.len().div_ceil(8).max(1);
    for (k, m) in members.iter().enumerate().filter(|(k, _)| k % pick == 0) {
        let pts = match model {
            ModelKind::ThreeD => orbit_points::<Kernel3d>(m.state, m.period)?,
            ModelKind::TwoD => orbit_points::<Kernel2d>(m.state, m.period)?,
            ModelKind::Ring => orbit_points_pair(cohesion_studies::ring_pair(), m.state, m.period)?,
        };
        let shade = (40 + (k * 180) / members.len().max(1)) as u8;
        let colour = RGBColor(200 - shade / 2, 40, shade);
        let name = if k == 0 {
            "orbits of the family".to_string()
        } else {
            String::new()
        };
        xy.push(Series {
            name: name.clone(),
            points: pts.iter().map(|q| (q[0], q[1])).collect(),
            colour,
            dashed: false,
            markers: false,
        });
        xt.push(Series {
            name,
            points: pts.iter().map(|q| (q[0], q[2])).collect(),
            colour,
            dashed: false,
            markers: false,
        });
    }
    let label = match base.symmetry {
        Symmetry::R => "family coordinate u = Δx₀ − Δx₀(start), at fixed Δy₀ and Δθ₀",
        Symmetry::MR => "family coordinate u along Fix(M∘R)",
    };
    crate::files::write_svg(
        path,
        panels(
            &format!(
                "{model} model: family of relative periodic orbits through ({:.3}, {:.3}, {:.3})",
                base.state[0], base.state[1], base.state[2]
            ),
            &[
                Panel {
                    title: "period along the family".into(),
                    labels: (label.into(), "T / (ℓ/U)".into()),
                    series: period,
                    axes: Axes::Linear(false),
                },
                Panel {
                    title: "orbits, projection on (Δx, Δy)".into(),
                    labels: ("Δx / ℓ".into(), "Δy / ℓ".into()),
                    series: xy,
                    axes: Axes::Linear(true),
                },
                Panel {
                    title: "orbits, projection on (Δx, Δθ)".into(),
                    labels: ("Δx / ℓ".into(), "Δθ / rad".into()),
                    series: xt,
                    axes: Axes::Linear(false),
                },
            ],
            (1650, 560),
        ),
    )
}
