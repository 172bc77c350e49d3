//! `cohesion milling`: milling rings of N swimmers, the relative equilibrium, its
//! rotation and stability (`cohesion_studies::school::milling`), printed, written
//! as CSV and plotted. The range is refused before any work above
//! `MillingOptions::MAX_N` (20 000 swimmers) or `MillingOptions::MAX_WORK` (Σ N² over
//! the range at most 10⁹ pair evaluations, about 20 minutes).

use crate::num::N;
use anyhow::{Context, Result};
use cohesion_model::ModelKind;
use cohesion_studies::Silent;
use cohesion_studies::school::milling::{MillingOptions, MillingTable, milling};

/// Arguments of `cohesion milling`.
#[derive(Clone, Debug, clap::Args)]
pub struct MillingArgs {
    /// Model: 3d (planar motion of 3D swimmers) or 2d.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Ring sizes, `lo:hi` (every N) or one N.
    #[arg(long, default_value = "3:24")]
    pub n: String,
    /// Compute the eigenvalues (O(N³); up to N = 200).
    #[arg(long)]
    pub stability: bool,
    /// Write the states as CSV.
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
    /// Plot R, Ω and the growth rates against N.
    #[arg(long, value_parser = crate::files::svg_path)]
    pub plot: Option<std::path::PathBuf>,
    /// Print the table as JSON on stdout (`model`, `stability`, `rows`, `failed`).
    #[arg(long)]
    pub json: bool,
}

fn range(s: &str) -> Result<(usize, usize)> {
    let parse = |t: &str| -> Result<usize> {
        t.trim()
            .parse()
            .with_context(|| format!("--n: {t:?} is not a whole number"))
    };
    let (lo, hi) = match s.split_once(':') {
        Some((a, b)) => (parse(a)?, parse(b)?),
        None => (parse(s)?, parse(s)?),
    };
    if lo < 3 || hi < lo {
        anyhow::bail!("--n must be N or lo:hi with 3 ≤ lo ≤ hi, got {s:?}");
    }
    Ok((lo, hi))
}

/// The milling table as CSV.
fn csv(t: &MillingTable) -> String {
    let mut s = String::from(
        "n,radius,tilt,omega,period,residual,growth_symmetric,growth_asymmetric,fastest_mode\n",
    );
    for m in &t.rows {
        let o = crate::num::opt;
        s.push_str(&format!(
            "{},{},{},{},{},{},{},{},{}\n",
            m.n,
            N(m.radius),
            N(m.tilt),
            N(m.omega),
            N(m.period),
            N(m.residual),
            o(m.growth_symmetric),
            o(m.growth_asymmetric),
            m.fastest_mode.map_or(String::new(), |v| v.to_string())
        ));
    }
    s
}

/// The table in words, one line per N (failures included), in the order of N.
fn print(t: &MillingTable) {
    let mut lines: Vec<(usize, String)> = t
        .failed
        .iter()
        .map(|f| (f.n, format!("N = {:>3}: {}", f.n, f.reason)))
        .collect();
    for m in &t.rows {
        lines.push((
            m.n,
            format!(
                "N = {:>3}: R = {:.9}, tilt {:.6} rad, Ω = {:.9}, period {:.6}, residual {:.1e}{}",
                m.n,
                m.radius,
                m.tilt,
                m.omega,
                m.period,
                m.residual,
                match (m.growth_symmetric, m.growth_asymmetric) {
                    (Some(s), Some(b)) => format!(
                        "; growth: symmetric {s:.4e}, symmetry-breaking {b:.4e} (fastest m = {})",
                        m.fastest_mode.unwrap_or(0)
                    ),
                    _ => String::new(),
                }
            ),
        ));
    }
    lines.sort_by_key(|l| l.0);
    for (_, l) in lines {
        println!("{l}");
    }
}

/// `cohesion milling`.
pub fn run(a: &MillingArgs) -> Result<()> {
    crate::files::one_stdout(&[a.out.as_deref()], a.json)?;
    let (n_min, n_max) = range(&a.n)?;
    let options = MillingOptions {
        model: a.model,
        n_min,
        n_max,
        stability: a.stability,
    };
    let table = milling(&options, &Silent).map_err(crate::flags::to_cli)?;
    if a.json {
        crate::json::print_json(&table)?;
    } else {
        print(&table);
    }
    if let Some(p) = &a.out {
        crate::files::write_text(p, &csv(&table))?;
    }
    if let Some(p) = &a.plot {
        crate::files::write_svg(p, cohesion_plot::school::milling_chart(&table))?;
    }
    Ok(())
}
