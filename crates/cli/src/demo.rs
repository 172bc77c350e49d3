//! `cohesion demo`: a meaningful subset of the toolkit in about 13 s on 2 cores.
//! Every figure of the paper (`cohesion figure all`, full resolution, except the
//! vortex-ring diagram Fig. 14 on its coarse grid and the cohesive volume Fig. 11a on
//! 41 × 41 × 13 voxels instead of 61 × 61 × 25, which keeps the whole output under
//! 15 MB): `fig*.svg` with `fig*.csv.gz`, and
//! `index.md`/`index.json` saying what the paper shows, what the model gives and
//! whether they agree; then the cohesion boundary of each model (`boundary_*.csv.gz/.svg`)
//! and its relative equilibria (`equilibria_*.json`), the refined Fig. 8c braid,
//! Fig. 10a orbit and Fig. 15b/c non-planar orbits with their screw drift
//! (`orbit_*.json`), the braid family with its tilt stability (`family_3d.csv.gz`,
//! `family_3d.svg`, `family_3d-transverse.svg`), a (Δα, Δβ) slice of the non-planar
//! phase diagram and the heteroclinic connection of a locus equilibrium
//! (`heteroclinic_3d.svg`). If any step fails, the files the demo created are
//! removed ([`crate::files::Outputs`]).
//!
//! The data are compressed: at the end every CSV the demo wrote is replaced by
//! `NAME.csv.gz` (gzip, written through a temporary and renamed, then the `.csv`
//! removed): with Fig. 11a on the demo's grid the folder is about 13 MB instead of
//! 69 MB (most of it the phase sweeps' full-precision data). The gzip stream is reproducible: no
//! file name, modification time 0, so the same data give the same bytes. pandas
//! reads them as they are (`pd.read_csv("demo-output/fig9.csv.gz")`), `zcat` prints
//! them, and `gunzip` gives back the bytes `cohesion figure` writes. A sweep's sidecar
//! keeps its name (`fig9.csv.json` describes `fig9.csv`, the decompressed data).
//! `index.md`, `index.json` and `summary.json` name the files as they are at the end.
//! Only the demo compresses: `cohesion figure` writes plain CSV.

use std::path::Path;
use std::path::PathBuf;

use anyhow::{Context, Result};
use cohesion_model::ModelKind;
use cohesion_studies::ClassifyOptions;
use cohesion_studies::orbit::{FamilyOptions, RefineOptions};
use serde_json::json;

use crate::figure::FigureNote;

/// Arguments of `cohesion demo`.
#[derive(Clone, Debug, clap::Args)]
pub struct DemoArgs {
    /// Output directory (created if needed).
    #[arg(long, default_value = "demo-output")]
    pub out: PathBuf,
    /// Every figure on its coarse grid (`cohesion figure all --quick`).
    #[arg(long)]
    pub quick: bool,
    /// Print the demo's summary (the figures' notes and the files) as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// `cohesion demo`.
pub fn run(args: &DemoArgs) -> Result<()> {
    let out = &args.out;
    crate::figure::index::read(out)?; // a malformed index is refused before any work
    let summary = crate::files::transaction(|| {
        crate::files::create_dir_all(out)?;
        let mut notes = figures(out, args.quick)?;
        let mut files = boundaries(out)?;
        files.extend(orbits(out)?);
        files.extend(nonplanar(out)?);
        files.extend(heteroclinic(out)?);
        for n in &mut notes {
            compress_csvs(out, &mut n.files)?;
        }
        compress_csvs(out, &mut files)?;
        crate::figure::write_index(out, &notes)?;
        let summary = json!({"out": out, "figures": notes, "files": files});
        let text = serde_json::to_string_pretty(&summary)?;
        crate::files::write_text(&out.join("summary.json"), &text)?;
        Ok(summary)
    })?;
    eprintln!(
        "wrote {} (fig*.svg with their gzipped CSV data, index.md, summary.json, orbits, boundaries)",
        out.display()
    );
    if args.json {
        crate::json::print_json(&summary)?;
    }
    Ok(())
}

/// Every figure of the paper (`cohesion figure all`; Fig. 14 on its coarse grid,
/// Fig. 11a on the demo's, [`crate::figure::Resolution::Demo`]),
/// their notes (the index is written once their CSVs are compressed).
fn figures(out: &Path, quick: bool) -> Result<Vec<FigureNote>> {
    let mut notes = Vec::new();
    for (id, _, _) in crate::figure::FIGURES {
        let res = match quick || id == "14" {
            true => crate::figure::Resolution::Quick,
            false => crate::figure::Resolution::Demo,
        };
        let n = crate::figure::make(id, out, res).with_context(|| format!("figure {id}"))?;
        crate::figure::report(&n);
        notes.push(n);
    }
    Ok(notes)
}

/// Replaces each `NAME.csv` of `files` (names in `out`) by a reproducible
/// `NAME.csv.gz` (no file name, mtime 0) and renames its entry; other files are left.
fn compress_csvs(out: &Path, files: &mut [String]) -> Result<()> {
    use rayon::prelude::*;
    files.par_iter_mut().try_for_each(|name| {
        if !name.ends_with(".csv") {
            return Ok(());
        }
        let csv = out.join(&*name);
        let gz = format!("{name}.gz");
        gzip(&csv, &out.join(&gz))?;
        std::fs::remove_file(&csv).with_context(|| format!("cannot remove {}", csv.display()))?;
        *name = gz;
        Ok(())
    })
}

/// Writes `csv` compressed to `gz` (through a temporary and a rename).
fn gzip(csv: &Path, gz: &Path) -> Result<()> {
    let mut input =
        std::fs::File::open(csv).with_context(|| format!("cannot read {}", csv.display()))?;
    crate::files::write_with(gz, |w| {
        let mut e = flate2::GzBuilder::new()
            .mtime(0)
            .write(w, flate2::Compression::default());
        std::io::copy(&mut input, &mut e)?;
        e.finish().map(drop)
    })
}

/// The cohesion boundary (to |Δy| = 50) and the relative equilibria of each model;
/// the files written.
fn boundaries(out: &Path) -> Result<Vec<String>> {
    let mut files = Vec::new();
    for model in [ModelKind::ThreeD, ModelKind::TwoD, ModelKind::Ring] {
        let b = crate::boundary::boundary(model, 50.0)?;
        let stem = format!("boundary_{}", model.name());
        crate::boundary::write_csv(&out.join(format!("{stem}.csv")), &b)?;
        crate::boundary::plot(&out.join(format!("{stem}.svg")), &b)?;
        let seed = b.branches[0].start;
        eprintln!(
            "{stem}: starts at ({:.12}, {:.12}); slope |Δy|/|Δx| at |Δy| = 50: {:.6} ({} {:.6})",
            seed[0],
            seed[1],
            b.branches[0].end_slope,
            crate::boundary::slope_source(model),
            b.paper_slope
        );
        let eq = cohesion_studies::pair::equilibria::equilibria(model)?;
        let eq_name = format!("equilibria_{}.json", model.name());
        crate::files::write_text(&out.join(&eq_name), &serde_json::to_string_pretty(&eq)?)?;
        files.extend([format!("{stem}.csv"), format!("{stem}.svg"), eq_name]);
    }
    Ok(files)
}

/// The Fig. 8c braid and the Fig. 10a orbit refined, and the family through the
/// braid (the orbits of Fig. 11b) with its stability to tilts; the files written.
fn orbits(out: &Path) -> Result<Vec<String>> {
    let mut files = Vec::new();
    for (name, q) in [
        ("orbit_fig8c", [1.0, 1.0, 0.0]),
        ("orbit_fig10a", [-0.5, 1.5, std::f64::consts::FRAC_PI_4]),
    ] {
        let r =
            cohesion_studies::orbit::refine_model(ModelKind::ThreeD, q, &RefineOptions::default())?;
        let path = out.join(format!("{name}.json"));
        crate::files::write_text(&path, &serde_json::to_string_pretty(&r)?)?;
        eprintln!(
            "{name}: {} with period {:.10}, residual {:.1e}, multipliers within {:.1e} of 1",
            r.kind, r.period, r.residual, r.floquet.unit_multiplier_tolerance
        );
        files.push(format!("{name}.json"));
    }
    let m = ModelKind::ThreeD;
    let fo = FamilyOptions::default();
    let f = cohesion_studies::orbit::family_model(m, [1.0, 1.0, 0.0], &fo)?;
    let t = cohesion_studies::orbit::transverse_family(&f.members, fo.rtol)?;
    let (csv, svg) = (out.join("family_3d.csv"), out.join("family_3d.svg"));
    crate::orbit::write_family(m, &f, Some(&t), Some(&csv), Some(&svg))?;
    files.extend(["family_3d.csv", "family_3d.svg", "family_3d-transverse.svg"].map(String::from));
    Ok(files)
}

/// The Fig. 15b and 15c relative periodic orbits with their screw drift, and a
/// (Δα, Δβ) slice of the non-planar phase diagram at (Δx, Δy) = (1.5, 1); the files
/// written.
fn nonplanar(out: &Path) -> Result<Vec<String>> {
    let mut files = Vec::new();
    for (name, p) in [
        ("orbit_fig15b", [1.5, 1.0, 0.0, -15.0, -15.0]),
        ("orbit_fig15c", [1.0, 0.5, 0.0, -18.0, -18.0]),
    ] {
        let r = cohesion_studies::orbit::refine_nonplanar(p.into(), &RefineOptions::default())?;
        let path = out.join(format!("{name}.json"));
        crate::files::write_text(&path, &serde_json::to_string_pretty(&r)?)?;
        eprintln!(
            "{name}: relative periodic orbit, period {:.10}, screw {:.4}° per period, pitch {:.6}, {:.3} periods per helix turn",
            r.period,
            r.screw.angle_deg,
            r.screw.pitch,
            r.screw.periods_per_turn.unwrap_or(f64::INFINITY)
        );
        files.push(format!("{name}.json"));
    }
    let csv = out.join("nonplanar_slice_alpha_beta.csv");
    crate::sweep_files::remove_partials(&csv);
    let run = crate::sweep_files::RunSweep {
        out: csv,
        resume: false,
        shard: None,
        threads: None,
        stop_after: None,
        symmetry: true,
    };
    let spec = crate::npsweep::SliceSpec {
        dx: "1.5",
        dy: "1",
        dalpha: "-90:90:61",
        dbeta: "-90:90:61",
        dz: 0.0,
    };
    let (_, outcome, slice) = crate::npsweep::slice(&spec, &run, &ClassifyOptions::default())?;
    crate::files::write_svg(
        &out.join("nonplanar_slice_alpha_beta.svg"),
        cohesion_plot::phase::plot_nonplanar_slice(&slice, &outcome.classes),
    )?;
    let stem = "nonplanar_slice_alpha_beta";
    files.extend(["csv", "csv.json", "svg"].map(|ext| format!("{stem}.{ext}")));
    Ok(files)
}

/// The unstable manifolds of a locus equilibrium and its heteroclinic connection;
/// the file written.
fn heteroclinic(out: &Path) -> Result<Vec<String>> {
    let m = ModelKind::ThreeD;
    let o = cohesion_studies::pair::heteroclinic::HeteroclinicOptions {
        dy: 1.0,
        ..Default::default()
    };
    let h = cohesion_studies::pair::heteroclinic::heteroclinic(m, &o)?;
    for line in crate::heteroclinic::describe(&h, o.dy) {
        eprintln!("{line}");
    }
    let b = crate::boundary::boundary(m, 6.0)?;
    crate::files::write_svg(
        &out.join("heteroclinic_3d.svg"),
        cohesion_plot::pair::connections(m, &h.branches, &b),
    )?;
    Ok(vec!["heteroclinic_3d.svg".into()])
}
