//! The trajectory figures (paper Figs. 8a–d, 10a–b, 15a–c): the classifier's class of
//! the start, and the lab-frame motion to t = 60 drawn as in the paper.

use std::path::PathBuf;

use anyhow::{Result, bail};
use cohesion_model::ModelKind;
use cohesion_studies::ClassifyOptions;
use cohesion_studies::classify::{classify_model, classify_nonplanar, paper_state};
use cohesion_studies::simulate::{Initial, Outcome, RunOptions, simulate};

use super::table::{FIGURES, Made};

/// The classifier's verdict on the start of a trajectory figure.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Verdict {
    /// The class, as the classifier names it (`divergence`, `braid`, …).
    pub class: String,
    /// Whether the non-planar classifier found the configuration planar (and the
    /// planar classifier decided).
    pub planar: bool,
}

impl Verdict {
    /// The class in words for the index: "divergence", or "divergence (a planar
    /// configuration)" where the non-planar start turned out planar. For display
    /// only: [`agrees`] compares the bare class.
    pub fn describe(&self) -> String {
        if self.planar {
            format!("{} (a planar configuration)", self.class)
        } else {
            self.class.clone()
        }
    }
}

/// The initial condition of a trajectory figure and the classifier's verdict on it.
pub fn trajectory_case(id: &str) -> Result<(Initial, Verdict)> {
    use std::f64::consts::PI;
    let o = ClassifyOptions::default();
    let planar = |q: [f64; 3]| -> Result<(Initial, Verdict)> {
        let c = classify_model(ModelKind::ThreeD, q, &o)?;
        let v = Verdict {
            class: c.class.to_string(),
            planar: false,
        };
        Ok((Initial::planar(ModelKind::ThreeD, q)?, v))
    };
    let nonplanar = |p: [f64; 5]| -> Result<(Initial, Verdict)> {
        let c = classify_nonplanar(paper_state(p)?, &o)?;
        let v = Verdict {
            class: c.class.to_string(),
            planar: c.planar,
        };
        Ok((
            Initial::nonplanar(ModelKind::ThreeD, [p[0], p[1], p[2]], p[3], p[4])?,
            v,
        ))
    };
    match id {
        "8a" => planar([0.5, 0.0, 0.0]),
        "8b" => planar([5.0, 0.5, 0.0]),
        "8c" => planar([1.0, 1.0, 0.0]),
        "8d" => planar([0.5, 1.0, 0.0]),
        "10a" => planar([-0.5, 1.5, PI / 4.0]),
        "10b" => planar([0.5, 1.0, PI / 3.0]),
        "15a" => nonplanar([2.0, 0.0, 0.0, -30.0, -15.0]),
        "15b" => nonplanar([1.5, 1.0, 0.0, -15.0, -15.0]),
        "15c" => nonplanar([1.0, 0.5, 0.0, -18.0, -18.0]),
        other => bail!("figure {other} is not a trajectory"),
    }
}

/// Whether the classifier's verdict matches the paper's caption for trajectory
/// figure `id` (the bare class is compared, never its decorated description).
pub fn agrees(id: &str, verdict: &Verdict) -> bool {
    class_agrees(id, &verdict.class)
}

/// Whether the model's class matches the paper's caption for a trajectory figure.
/// The non-planar "three-scale braids" are bounded non-planar motions (relative
/// periodic or quasi-periodic); "complex" ones close after several returns. An id
/// that is not a trajectory figure agrees with nothing.
pub fn class_agrees(id: &str, class: &str) -> bool {
    let Some(paper) = FIGURES.iter().find(|f| f.0 == id).map(|f| f.2) else {
        return false;
    };
    match id {
        "15b" => matches!(class, "relative-periodic" | "quasi-periodic"),
        "15c" => matches!(class, "complex-relative-periodic" | "quasi-periodic"),
        _ => class == paper,
    }
}

/// Draws trajectory figure `id`: DOP853 at rtol 1e-10 to t = 60, stopping at contact
/// or at the default divergence radius.
pub fn make(id: &str, file: &dyn Fn(&str) -> PathBuf) -> Result<Made> {
    let (init, verdict) = trajectory_case(id)?;
    let run = RunOptions {
        t_end: 60.0,
        no_divergence: false,
        divergence_radius: cohesion_model::Divergence::<3>::DEFAULT_RADIUS,
        ..RunOptions::for_plots()
    };
    let out = simulate(init, &run)?;
    crate::output::write_csv(&file("csv"), &out)?;
    crate::plot::trajectory(&file("svg"), &out)?;
    Ok(Made {
        model: format!(
            "{} (classifier); {}",
            verdict.describe(),
            ending(out.outcome(), out.traj.t_final())
        ),
        agrees: Some(agrees(id, &verdict)),
        settings: "DOP853 rtol 1e-10 to t = 60; class by `cohesion classify`".into(),
        data: vec!["csv".into()],
    })
}

/// How the run of a trajectory figure ended, in words: "runs to t = 60 ℓ/U without
/// collision or divergence", "collision at t = 2.287 ℓ/U".
fn ending(outcome: Outcome, t: f64) -> String {
    match outcome {
        Outcome::EndTime => format!(
            "runs to t = {} ℓ/U without collision or divergence",
            crate::num::fmt(t)
        ),
        o => format!("{} at t = {t:.3} ℓ/U", o.describe()),
    }
}
