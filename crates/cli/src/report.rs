//! `cohesion report --model 3d|2d|ring --out report.md [--json] [--quick]`: a stability
//! report a referee can read, computed afresh: the relative equilibria with
//! eigenvalues; the Δθ = 0 locus, its seeds and asymptotes; a representative family of
//! relative periodic orbits with periods, Floquet multipliers and the trivial-multiplier
//! check (and, in 3D, its stability to out-of-plane tilts and the Fig. 15b non-planar
//! orbit with its screw); the heteroclinic connections; the volume fractions of each
//! motion class; and the options and version that produced them.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::Result;
use cohesion_model::ModelKind;
use cohesion_studies::report::{ReportOptions, StabilityReport, report};

/// Arguments of `cohesion report`.
#[derive(Clone, Debug, clap::Args)]
pub struct ReportArgs {
    /// Model: 3d, 2d or ring.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Output Markdown file (`-`: standard output).
    #[arg(long, default_value = "report.md")]
    pub out: PathBuf,
    /// Also print the report's data as one JSON document on stdout.
    #[arg(long)]
    pub json: bool,
    /// Coarser volume grid and shorter families (seconds instead of a minute).
    #[arg(long)]
    pub quick: bool,
}

fn c(z: &[f64; 2]) -> String {
    if z[1].abs() < 1e-12 {
        format!("{:.6}", z[0])
    } else {
        format!("{:.6}{:+.6}i", z[0], z[1])
    }
}

/// `cohesion report`.
pub fn run(a: &ReportArgs) -> Result<()> {
    crate::files::one_stdout(&[Some(&a.out)], a.json)?;
    if let Some(dir) = a.out.parent()
        && !dir.as_os_str().is_empty()
        && !dir.is_dir()
    {
        anyhow::bail!(
            "cannot write {}: the directory {} does not exist",
            a.out.display(),
            dir.display()
        );
    }
    let r = report(a.model, &ReportOptions { quick: a.quick })?;
    crate::files::write_text(&a.out, &markdown(&r)?)?;
    eprintln!("wrote {}", crate::files::shown(&a.out));
    if a.json {
        crate::json::print_json(&r)?;
    }
    Ok(())
}

/// The report as Markdown.
pub fn markdown(r: &StabilityReport) -> Result<String> {
    let mut md = String::new();
    settings(&mut md, r)?;
    equilibria(&mut md, r)?;
    locus(&mut md, r)?;
    orbits(&mut md, r)?;
    connections(&mut md, r)?;
    volume(&mut md, r)?;
    crate::report_unequal::section(&mut md, r)?;
    writeln!(
        md,
        "\nMethods, tolerances and their checks: `docs/methods.md`; conventions: `docs/model.md`."
    )?;
    Ok(md)
}

fn settings(md: &mut String, r: &StabilityReport) -> Result<()> {
    let (m, opts) = (r.settings.model, &r.settings.options);
    writeln!(md, "# Stability report: the {m} model\n")?;
    writeln!(
        md,
        "cohesion {} · model `{m}` · classifier options: equilibrium tol {:e}, divergence radius {} (factor {}), t_max {}, rtol {:e}, contact {} (charges) / {} (bodies){}\n",
        r.settings.version,
        opts.equilibrium_tol,
        opts.divergence_radius,
        opts.divergence_factor,
        opts.t_max,
        opts.rtol,
        opts.charge_contact,
        opts.body_contact,
        if r.settings.quick {
            " · quick grids"
        } else {
            ""
        }
    )?;
    Ok(())
}

fn equilibria(md: &mut String, r: &StabilityReport) -> Result<()> {
    writeln!(md, "## 1. Relative equilibria\n")?;
    writeln!(
        md,
        "| kind | (Δx, Δy, Δθ) | eigenvalues | stability |\n|---|---|---|---|"
    )?;
    for e in &r.equilibria {
        let ev: Vec<String> = e.eigenvalues.iter().map(c).collect();
        writeln!(
            md,
            "| {} | ({:.9}, {:.9}, {:.6}) | {} | {}{} |",
            e.kind,
            e.state[0],
            e.state[1],
            e.state[2],
            ev.join(", "),
            e.stability,
            if e.overlapping {
                " (bodies overlap)"
            } else {
                ""
            }
        )?;
    }
    Ok(())
}

fn locus(md: &mut String, r: &StabilityReport) -> Result<()> {
    let b = &r.locus;
    writeln!(
        md,
        "\n## 2. The Δθ = 0 locus of relative equilibria (cohesion boundary)\n"
    )?;
    let computed: Vec<String> = b
        .branches
        .iter()
        .map(|br| {
            format!(
                "{:.6} (branch {}, separation {:.1})",
                br.end_slope, br.name, br.end_separation
            )
        })
        .collect();
    writeln!(
        md,
        "Branch points on Δx = 0: {:?}; crossings of Δy = 0: {:?}. Far-field slope |Δy|/|Δx|: computed at the branches' ends {}; expected {:.6} ({}).\n",
        b.branch_points,
        b.axis_crossings,
        computed.join(", "),
        b.paper_slope,
        crate::boundary::slope_quote(r.settings.model)
    )?;
    writeln!(
        md,
        "| branch | start | points | slope at the end | separation | stability along it |\n|---|---|---|---|---|---|"
    )?;
    for br in &b.branches {
        let mut kinds: BTreeMap<&str, usize> = BTreeMap::new();
        for p in &br.points {
            *kinds.entry(p.stability.as_str()).or_insert(0) += 1;
        }
        writeln!(
            md,
            "| {} | ({:.9}, {:.9}) | {} | {:.6} | {:.2} | {:?} |",
            br.name,
            br.start[0],
            br.start[1],
            br.points.len(),
            br.end_slope,
            br.end_separation,
            kinds
        )?;
    }
    Ok(())
}

fn orbits(md: &mut String, rep: &StabilityReport) -> Result<()> {
    let (r, members) = (&rep.orbits.representative, &rep.orbits.family);
    writeln!(md, "\n## 3. Relative periodic orbits\n")?;
    writeln!(
        md,
        "Representative: the {} through ({:.9}, {:.9}, {:.6}) ({:?}-symmetric), period {:.10}, residual {:.1e}. Multipliers: {}. Trivial-multiplier check ‖Mf − f‖/‖f‖ = {:.1e}; Jordan block {}; multipliers at 1 are expected within {:.1e}; verdict: {}.\n",
        r.kind,
        r.state[0],
        r.state[1],
        r.state[2],
        r.symmetry,
        r.period,
        r.residual,
        r.multipliers.iter().map(c).collect::<Vec<_>>().join(", "),
        r.floquet.trivial_multiplier_error,
        r.floquet.jordan_block,
        r.floquet.unit_multiplier_tolerance,
        r.stability
    )?;
    let (tmin, tmax) = members.iter().fold((f64::INFINITY, 0.0f64), |(a, b), m| {
        (a.min(m.period), b.max(m.period))
    });
    writeln!(
        md,
        "Family through it: {} members, periods {tmin:.4} to {tmax:.4}.\n",
        members.len()
    )?;
    if let (Some(sm), Some(np)) = (&rep.orbits.transverse_summary, &rep.orbits.nonplanar_fig15b) {
        writeln!(
            md,
            "Out-of-plane tilts: max ||μ⊥| − 1| = {:.1e} over the family (reversibility requires μ⊥ = ±1), verdicts {:?}; a tilt makes the orbit precess about swimmer 1's axis by s ∈ [{:.3}, {:.3}] rad per period per unit tilt.\n",
            sm.worst, sm.verdicts, sm.precession[0], sm.precession[1]
        )?;
        writeln!(
            md,
            "Non-planar (Fig. 15b, (1.5, 1, 0, −15°, −15°)): a relative periodic orbit of the 4D reduced space, {}.\n",
            np.describe()
        )?;
    }
    Ok(())
}

fn connections(md: &mut String, r: &StabilityReport) -> Result<()> {
    let (curve, dy, cs) = (
        &r.heteroclinic.curve,
        r.heteroclinic.source_dy,
        &r.heteroclinic.branches,
    );
    writeln!(md, "\n## 4. Heteroclinic connections\n")?;
    writeln!(md, "From the {curve} equilibrium at Δy = {dy}:\n")?;
    for k in cs {
        writeln!(md, "- side {:+}: {}", k.side, k.describe())?;
    }
    Ok(())
}

fn volume(md: &mut String, r: &StabilityReport) -> Result<()> {
    let v = &r.volume;
    let ([n, _, nt], range) = (v.grid, v.range);
    let total = v.counts.total.max(1) as f64;
    writeln!(
        md,
        "\n## 5. Volume fractions\n\n{n} × {n} × {nt} configurations on [−{range}, {range}]² × [−π/2, π/2]:\n"
    )?;
    writeln!(md, "| class | fraction |\n|---|---|")?;
    // By class name, as the sweep files count them (failed points as `error`).
    for (k, n) in crate::sweep_files::by_name(&v.counts) {
        writeln!(md, "| {k} | {:.4} |", n as f64 / total)?;
    }
    Ok(())
}
