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

use anyhow::{Context, Result};
use cohesion_model::{Jacobian, ModelKind, PairModel};
use rayon::prelude::*;
use serde_json::{Value, json};

use cohesion_studies::ClassifyOptions;
use cohesion_studies::classify::classify_model;

/// Arguments of `cohesion report`.
#[derive(Clone, Debug, clap::Args)]
pub struct ReportArgs {
    /// Model: 3d, 2d or ring.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Output Markdown file.
    #[arg(long, default_value = "report.md")]
    pub out: PathBuf,
    /// Also write the report's data as JSON (`<out>.json`).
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
    let (md, data) = cohesion_studies::with_pair!(a.model, pair => build(a, pair))?;
    std::fs::write(&a.out, md).with_context(|| format!("cannot write {}", a.out.display()))?;
    if a.json {
        let mut p = a.out.as_os_str().to_owned();
        p.push(".json");
        std::fs::write(PathBuf::from(p), serde_json::to_string_pretty(&data)?)?;
    }
    eprintln!("wrote {}", a.out.display());
    Ok(())
}

fn build<P: PairModel + Jacobian>(a: &ReportArgs, pair: P) -> Result<(String, Value)> {
    let m = a.model;
    let opts = ClassifyOptions::default();
    let mut md = String::new();
    let mut data = serde_json::Map::new();
    writeln!(md, "# Stability report: the {m} model\n")?;
    writeln!(
        md,
        "cohesion {} · model `{m}` · classifier options: equilibrium tol {:e}, divergence radius {} (factor {}), t_max {}, rtol {:e}, contact {} (charges) / {} (bodies){}\n",
        env!("CARGO_PKG_VERSION"),
        opts.equilibrium_tol,
        opts.divergence_radius,
        opts.divergence_factor,
        opts.t_max,
        opts.rtol,
        opts.charge_contact,
        opts.body_contact,
        if a.quick { " · quick grids" } else { "" }
    )?;
    data.insert(
        "settings".into(),
        json!({"version": env!("CARGO_PKG_VERSION"), "model": m, "options": opts, "quick": a.quick}),
    );

    // 1. Relative equilibria.
    let eq = crate::equilibria::find_pair(m, pair)?;
    writeln!(md, "## 1. Relative equilibria\n")?;
    writeln!(
        md,
        "| kind | (Δx, Δy, Δθ) | eigenvalues | stability |\n|---|---|---|---|"
    )?;
    for e in &eq {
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
    data.insert("equilibria".into(), serde_json::to_value(&eq)?);

    // 2. The locus.
    let b = crate::boundary::compute(m, pair, 50.0)?;
    writeln!(
        md,
        "\n## 2. The Δθ = 0 locus of relative equilibria (cohesion boundary)\n"
    )?;
    writeln!(
        md,
        "Branch points on Δx = 0: {:?}; crossings of Δy = 0: {:?}. Far-field slope |Δy|/|Δx| → {:.6} ({}).\n",
        b.branch_points,
        b.axis_crossings,
        b.paper_slope,
        crate::boundary::slope_source(m)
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
    data.insert("locus".into(), serde_json::to_value(&b)?);

    // 3. Relative periodic orbits.
    let (guess, from) = if m == ModelKind::Ring {
        ([2.0, 0.3, 0.0], "2,0.3,0")
    } else {
        ([1.0, 1.0, 0.0], "1,1,0")
    };
    let r = cohesion_studies::orbit::refine_pair(m, pair, guess, &Default::default())?;
    let points = match (m, a.quick) {
        (ModelKind::Ring, _) => 8,
        (_, true) => 30,
        _ => 100,
    };
    let fa = crate::orbit::FamilyArgs::new(m, from, points);
    let (_, members) = crate::orbit::family_pair(m, pair, guess, &fa)?;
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
    let mut orbits = json!({"representative": r, "family": members});
    if m == ModelKind::ThreeD {
        let t = cohesion_studies::orbit::transverse_family(&members, 1e-11)?;
        let sm = cohesion_studies::orbit::transverse_summary(&t);
        writeln!(
            md,
            "Out-of-plane tilts: max ||μ⊥| − 1| = {:.1e} over the family (reversibility requires μ⊥ = ±1), verdicts {:?}; a tilt makes the orbit precess about swimmer 1's axis by s ∈ [{:.3}, {:.3}] rad per period per unit tilt.\n",
            sm.worst, sm.verdicts, sm.precession[0], sm.precession[1]
        )?;
        let np = cohesion_studies::orbit::refine_nonplanar(
            [1.5, 1.0, 0.0, -15.0, -15.0].into(),
            &Default::default(),
        )?;
        writeln!(
            md,
            "Non-planar (Fig. 15b, (1.5, 1, 0, −15°, −15°)): a relative periodic orbit of the 4D reduced space, {}.\n",
            np.describe()
        )?;
        orbits["transverse"] = serde_json::to_value(&t)?;
        orbits["nonplanar_fig15b"] = serde_json::to_value(&np)?;
    }
    data.insert("orbits".into(), orbits);

    // 4. Heteroclinic connections.
    let dy = if m == ModelKind::Ring { 2.0 } else { 1.0 };
    let (curve, cs) = crate::heteroclinic::connections(m, pair, dy, None)?;
    writeln!(md, "\n## 4. Heteroclinic connections\n")?;
    writeln!(md, "From the {curve:?} equilibrium at Δy = {dy}:\n")?;
    for k in &cs {
        writeln!(md, "- side {:+}: {}", k.side, k.describe())?;
    }
    data.insert(
        "heteroclinic".into(),
        json!({"curve": curve, "source_dy": dy, "branches": cs.iter().map(|k| json!({"side": k.side, "outcome": k.outcome, "to": k.to, "residual": k.residual, "error_estimate": k.error_estimate, "time": k.time})).collect::<Vec<_>>()}),
    );

    // 5. Volume fractions.
    let (n, nt, range) = match (m, a.quick) {
        (ModelKind::Ring, true) => (9, 3, 3.0),
        (ModelKind::Ring, false) => (21, 5, 3.0),
        (_, true) => (21, 7, 3.0),
        _ => (41, 13, 3.0),
    };
    let axis: Vec<f64> = (0..n)
        .map(|k| -range + 2.0 * range * k as f64 / (n - 1) as f64)
        .collect();
    let thetas: Vec<f64> = (0..nt)
        .map(|k| -std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * k as f64 / (nt - 1) as f64)
        .collect();
    let points: Vec<[f64; 3]> = thetas
        .iter()
        .flat_map(|&t| {
            let axis = axis.clone();
            axis.clone()
                .into_iter()
                .flat_map(move |x| axis.clone().into_iter().map(move |y| [x, y, t]))
        })
        .collect();
    let classes: Vec<&str> = points
        .par_iter()
        .map(|&q| classify_model(m, q, &opts).map_or("error", |c| c.class.as_str()))
        .collect();
    let mut counts: BTreeMap<&str, usize> = BTreeMap::new();
    for k in &classes {
        *counts.entry(k).or_insert(0) += 1;
    }
    writeln!(
        md,
        "\n## 5. Volume fractions\n\n{n} × {n} × {nt} configurations on [−{range}, {range}]² × [−π/2, π/2]:\n"
    )?;
    writeln!(md, "| class | fraction |\n|---|---|")?;
    for (k, v) in &counts {
        writeln!(md, "| {k} | {:.4} |", *v as f64 / points.len() as f64)?;
    }
    data.insert(
        "volume".into(),
        json!({"grid": [n, n, nt], "range": range, "counts": counts}),
    );
    writeln!(
        md,
        "\nMethods, tolerances and their checks: `docs/methods.md`; conventions: `docs/model.md`."
    )?;
    Ok((md, Value::Object(data)))
}
