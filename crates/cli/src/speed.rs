//! `cohesion speed`: the in-line speed of a co-linear pair against separation with
//! the paper's asymptotes (`cohesion_studies::pair::speed`), as CSV, a log–log SVG
//! and JSON.

use std::path::{Path, PathBuf};

use anyhow::Result;
use cohesion_model::ModelKind;
use cohesion_studies::pair::speed::{SpeedCurve, SpeedOptions, speed, speed_pair};

use crate::num::N;
pub use cohesion_studies::pair::speed::SpeedSample;

/// Arguments of `cohesion speed`.
#[derive(Clone, Debug, clap::Args)]
pub struct SpeedArgs {
    /// Model: 3d, 2d or ring.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Smallest separation |Δy|, above contact (1 + λ)/2 [default: 1.001, or
    /// (1 + λ)/2 + 0.001 for λ > 1].
    #[arg(long)]
    pub min_separation: Option<f64>,
    /// Largest separation |Δy|.
    #[arg(long, default_value_t = cohesion_studies::pair::speed::SpeedOptions::default().max_separation)]
    pub max_separation: f64,
    /// Number of separations (logarithmically spaced in |Δy| − 1).
    #[arg(long, default_value_t = cohesion_studies::pair::speed::SpeedOptions::default().points)]
    pub points: usize,
    /// Write the curve as CSV (`dy,speed,excess,near_asymptote,far_asymptote`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write an SVG plot (log–log excess speed v − 1 against |Δy|).
    #[arg(long, value_parser = crate::files::svg_path)]
    pub plot: Option<PathBuf>,
    /// Print the curve as JSON on stdout.
    #[arg(long)]
    pub json: bool,
    /// Swimmer 2's (ahead) speed and length ratios: the two speeds then differ, and
    /// the CSV gains `speed_2,separation_rate`.
    #[command(flatten)]
    pub pair: crate::pairflags::PairFlags,
}

impl SpeedArgs {
    /// The study's options (the default smallest separation just beyond contact for
    /// a longer swimmer 2).
    pub fn options(&self) -> SpeedOptions {
        let default = SpeedOptions::default().min_separation;
        let contact = 0.5 * (1.0 + self.pair.length_ratio);
        SpeedOptions {
            min_separation: self
                .min_separation
                .unwrap_or(default.max(contact + (default - 1.0))),
            max_separation: self.max_separation,
            points: self.points,
        }
    }
}

/// The in-line speed at `points` separations between the bounds.
pub fn curve(model: ModelKind, min: f64, max: f64, points: usize) -> Result<Vec<SpeedSample>> {
    let options = SpeedOptions {
        min_separation: min,
        max_separation: max,
        points,
    };
    Ok(speed(model, &options)?.samples)
}

/// The CSV text: `dy,speed,excess,near_asymptote,far_asymptote` (`NaN` where there is
/// no near-contact asymptote), and for unequal swimmers `speed_2,separation_rate`.
fn csv(c: &SpeedCurve) -> String {
    let mut s = String::from("dy,speed,excess,near_asymptote,far_asymptote");
    s.push_str(if c.pair.is_some() {
        ",speed_2,separation_rate\n"
    } else {
        "\n"
    });
    for q in &c.samples {
        s.push_str(&format!(
            "{},{},{},{},{}",
            N(q.dy),
            N(q.speed),
            N(q.speed - 1.0),
            N(q.near.unwrap_or(f64::NAN)),
            N(q.far)
        ));
        if let Some(v2) = q.speed_2 {
            s.push_str(&format!(",{},{}", N(v2), N(v2 - q.speed)));
        }
        s.push('\n');
    }
    s
}

/// Writes the speed curve's CSV and SVG where asked.
pub fn write_files(c: &SpeedCurve, out: Option<&Path>, plot: Option<&Path>) -> Result<()> {
    if let Some(p) = out {
        crate::files::write_text(p, &csv(c))?;
    }
    if let Some(p) = plot {
        crate::files::write_svg(p, cohesion_plot::pair::speed(c))?;
    }
    Ok(())
}

/// `cohesion speed`.
pub fn run(a: &SpeedArgs) -> Result<()> {
    crate::files::one_stdout(&[a.out.as_deref()], a.json)?;
    let o = a.options();
    o.validate()?;
    // The samples, held once by the study and once more by the plot or the JSON.
    let each = 2 * std::mem::size_of::<SpeedSample>() as u128;
    crate::limits::budget().check("points", o.points, o.points as u128, each)?;
    let p = a.pair.parameters()?;
    let c = speed_pair(a.model, p, &o).map_err(crate::flags::to_cli)?;
    write_files(&c, a.out.as_deref(), a.plot.as_deref())?;
    if a.json {
        return crate::json::print_json(&c);
    }
    let (near, far) = (&c.samples[0], &c.samples[c.samples.len() - 1]);
    eprintln!(
        "{} model: v = {:.6} at |Δy| = {} (near asymptote 1 + {:.6}), v = {:.9} at |Δy| = {} (far asymptote 1 + {:.3e})",
        a.model,
        near.speed,
        near.dy,
        near.near.unwrap_or(f64::NAN),
        far.speed,
        far.dy,
        far.far
    );
    Ok(())
}
