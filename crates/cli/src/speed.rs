//! In-line speed of a co-linear pair against separation (paper Figs. 7 and 12),
//! computed from the model (the N-swimmer field of two aligned swimmers one behind
//! the other), with the paper's asymptotes: near contact 1/(2(|Δy| − 1)²) (3D) or
//! 1/(2(|Δy| − 1)) (2D), far away 2/|Δy|³ (3D) or 1/Δy² (2D), for the excess speed
//! v − 1. For `--model ring` (coaxial rings) the far-field asymptote is that of the
//! ring's dipole, Γa²/(2|Δy|³), and there is no near-contact formula. The plot is log–log in the gap |Δy| − 1 between the bodies, where both
//! asymptotes are straight lines.

use std::path::PathBuf;

use anyhow::{Result, bail};
use cohesion_model::{
    FreeSwimmers, Kernel, Kernel2d, Kernel3d, ModelKind, VectorField, pack, planar_pair,
};
use plotters::style::RGBColor;

use cohesion_plot::chart::{Axes, Series, line_chart};

/// Arguments of `cohesion speed`.
#[derive(Clone, Debug, clap::Args)]
pub struct SpeedArgs {
    /// Model: 3d or 2d.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Smallest separation |Δy| (above 1).
    #[arg(long, default_value_t = 1.001)]
    pub min_separation: f64,
    /// Largest separation |Δy|.
    #[arg(long, default_value_t = 100.0)]
    pub max_separation: f64,
    /// Number of separations (logarithmically spaced in |Δy| − 1).
    #[arg(long, default_value_t = 200)]
    pub points: usize,
    /// Write the curve as CSV (`dy,speed,excess,near_asymptote,far_asymptote`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write an SVG plot (log–log excess speed v − 1 against |Δy|).
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// One sample of the in-line speed.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct SpeedSample {
    /// Separation Δy.
    pub dy: f64,
    /// Speed of the pair (from the model).
    pub speed: f64,
    /// Near-contact asymptote of v − 1.
    pub near: f64,
    /// Far-field asymptote of v − 1.
    pub far: f64,
}

fn sample<K: Kernel>(dy: f64) -> Result<f64> {
    let x = pack(&planar_pair::<2>([0.0, dy, 0.0])?);
    let mut f = vec![0.0; 8];
    FreeSwimmers::<K, 2>::new(2).eval(0.0, &x, &mut f);
    Ok(f[1])
}

/// The in-line speed at `points` separations between the bounds.
pub fn curve(model: ModelKind, min: f64, max: f64, points: usize) -> Result<Vec<SpeedSample>> {
    if !(min.is_finite() && max.is_finite() && min > 1.0 && max > min) {
        bail!("need 1 < --min-separation < --max-separation, got {min} and {max}");
    }
    if points < 2 {
        bail!("--points must be at least 2, got {points}");
    }
    let (a, b) = ((min - 1.0).ln(), (max - 1.0).ln());
    (0..points)
        .map(|k| {
            let dy = 1.0 + (a + (b - a) * k as f64 / (points - 1) as f64).exp();
            let (speed, near, far) = match model {
                ModelKind::ThreeD => (
                    sample::<Kernel3d>(dy)?,
                    0.5 / (dy - 1.0).powi(2),
                    2.0 / dy.powi(3),
                ),
                ModelKind::TwoD => (sample::<Kernel2d>(dy)?, 0.5 / (dy - 1.0), 1.0 / (dy * dy)),
                ModelKind::Ring => {
                    // Coaxial rings; far field of a dipole of moment Γπa² on its axis:
                    // u = 2m/(4π Δy³) = Γa²/(2Δy³). No near-contact asymptote.
                    let ring = cohesion_studies::ring_pair();
                    let a = ring.model.radius;
                    (
                        ring.kinematics(&[0.0, dy, 0.0]).v1.y,
                        f64::NAN,
                        ring.model.circulation * a * a / (2.0 * dy.powi(3)),
                    )
                }
            };
            Ok(SpeedSample {
                dy,
                speed,
                near,
                far,
            })
        })
        .collect()
}

/// `cohesion speed`.
pub fn run(a: &SpeedArgs) -> Result<()> {
    let c = curve(a.model, a.min_separation, a.max_separation, a.points)?;
    if let Some(p) = &a.out {
        let mut s = String::from("dy,speed,excess,near_asymptote,far_asymptote\n");
        for q in &c {
            s.push_str(&format!(
                "{},{},{},{},{}\n",
                q.dy,
                q.speed,
                q.speed - 1.0,
                q.near,
                q.far
            ));
        }
        std::fs::write(p, s)?;
    }
    if let Some(p) = &a.plot {
        let (near, far) = match a.model {
            ModelKind::ThreeD => ("1/(2(|Δy| − 1)²)", "2/|Δy|³"),
            ModelKind::TwoD => ("1/(2(|Δy| − 1))", "1/Δy²"),
            ModelKind::Ring => ("", "Γa²/(2|Δy|³) (dipole)"),
        };
        let mut series = vec![
            Series {
                name: "model: v − 1".into(),
                points: c.iter().map(|q| (q.dy - 1.0, q.speed - 1.0)).collect(),
                colour: RGBColor(0, 114, 178),
                dashed: false,
                markers: false,
            },
            Series {
                name: format!("near contact: {near}"),
                points: c
                    .iter()
                    .filter(|q| q.dy < 3.0)
                    .map(|q| (q.dy - 1.0, q.near))
                    .collect(),
                colour: RGBColor(213, 94, 0),
                dashed: true,
                markers: false,
            },
            Series {
                name: format!("far field: {far}"),
                points: c
                    .iter()
                    .filter(|q| q.dy > 1.5)
                    .map(|q| (q.dy - 1.0, q.far))
                    .collect(),
                colour: RGBColor(0, 158, 115),
                dashed: true,
                markers: false,
            },
        ];
        // No near-contact asymptote for rings.
        series.retain(|s| s.points.iter().all(|p| p.1.is_finite()));
        crate::files::write_svg(
            p,
            line_chart(
                &format!(
                    "{} model: in-line speed of a co-linear pair (Δx = 0, Δθ = 0)",
                    a.model
                ),
                (
                    "gap between the bodies |Δy| − 1, in ℓ",
                    "excess speed (v − U) / U",
                ),
                &series,
                Axes::LogLog,
                (820, 620),
            ),
        )?;
    }
    let near = c.first().expect("points ≥ 2");
    let far = c.last().expect("points ≥ 2");
    eprintln!(
        "{} model: v = {:.6} at |Δy| = {} (near asymptote 1 + {:.6}), v = {:.9} at |Δy| = {} (far asymptote 1 + {:.3e})",
        a.model, near.speed, near.dy, near.near, far.speed, far.dy, far.far
    );
    Ok(())
}
