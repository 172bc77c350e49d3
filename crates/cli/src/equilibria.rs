//! `cohesion equilibria`: every relative equilibrium of a pair in a box
//! (`cohesion_studies::pair::equilibria::search`): isolated roots, families with
//! their stability changes, the coverage and the refinement check, on stderr, as
//! CSV (`--roots-csv`, `--families-csv`) and as a JSON summary. The ring model keeps
//! the list of the symmetric sets (`cohesion_studies::pair::equilibria::legacy`).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Result, bail};
use cohesion_model::{ModelKind, PairParameters};
use cohesion_studies::pair::equilibria::{
    Equilibrium, EquilibriumKind, Family, FamilyEnd, Root, Search, SearchOptions, search_model,
};

use crate::num::N;
use crate::pairflags::PairFlags;

pub use cohesion_studies::pair::equilibria::{find, find_pair};

/// Arguments of `cohesion equilibria`.
#[derive(Clone, Debug, clap::Args)]
pub struct EquilibriaArgs {
    /// Model: 3d, 2d or ring (ring: the symmetric sets only, no search).
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Swimmer 2's speed and length ratios.
    #[command(flatten)]
    pub pair: PairFlags,
    /// The box: |Δx| ≤ this (body lengths).
    #[arg(long, default_value_t = SearchOptions::default().dx_max)]
    pub dx_max: f64,
    /// The box: |Δy| ≤ this (body lengths).
    #[arg(long, default_value_t = SearchOptions::default().dy_max)]
    pub dy_max: f64,
    /// Seed grid: points in Δx, Δy, Δθ, as NX,NY,NT.
    #[arg(long, default_value = "21,21,12", value_parser = parse_seeds)]
    pub seeds: [usize; 3],
    /// Newton's residual tolerance |F|.
    #[arg(long, default_value_t = SearchOptions::default().tol)]
    pub tol: f64,
    /// Newton's iteration limit per start.
    #[arg(long, default_value_t = SearchOptions::default().max_iter)]
    pub max_iter: usize,
    /// Skip the refinement check (the search on the grid refined by 2 per axis).
    #[arg(long)]
    pub no_refine: bool,
    /// Write the isolated roots as CSV.
    #[arg(long)]
    pub roots_csv: Option<PathBuf>,
    /// Write the family samples as CSV (one file, a `family` column).
    #[arg(long)]
    pub families_csv: Option<PathBuf>,
    /// Print the JSON summary on stdout.
    #[arg(long)]
    pub json: bool,
}

fn parse_seeds(s: &str) -> Result<[usize; 3], String> {
    let v: Vec<usize> = s
        .split(',')
        .map(|p| p.trim().parse::<usize>())
        .collect::<Result<_, _>>()
        .map_err(|e| format!("three counts NX,NY,NT expected: {e}"))?;
    <[usize; 3]>::try_from(v).map_err(|_| "three counts NX,NY,NT expected".to_string())
}

impl EquilibriaArgs {
    /// The search options of the flags.
    pub fn options(&self) -> SearchOptions {
        SearchOptions {
            dx_max: self.dx_max,
            dy_max: self.dy_max,
            seeds: self.seeds,
            tol: self.tol,
            max_iter: self.max_iter,
            refine: !self.no_refine,
            ..SearchOptions::default()
        }
    }
}

/// The list of the symmetric sets for identical swimmers (as before the search), or
/// the search's isolated roots for unequal ones.
fn listing(model: ModelKind, p: PairParameters, s: Option<&Search>) -> Result<Vec<Equilibrium>> {
    match s {
        Some(s) if !p.is_identical() => Ok(s.roots.iter().map(as_equilibrium).collect()),
        _ => Ok(cohesion_studies::pair::equilibria::equilibria(model)?),
    }
}

fn as_equilibrium(r: &Root) -> Equilibrium {
    let q = r.state;
    let opposed = q[0].abs() < 1e-9 && (q[2].abs() - std::f64::consts::PI).abs() < 1e-9;
    let kind = match (opposed, q[0].abs() < 1e-9 && q[2].abs() < 1e-9) {
        (true, _) if q[1] > 0.0 => EquilibriumKind::Facing,
        (true, _) => EquilibriumKind::FacingAway,
        (false, true) => EquilibriumKind::Inline,
        _ => EquilibriumKind::Other,
    };
    Equilibrium {
        kind,
        state: q,
        eigenvalues: r.spectrum.eigenvalues.clone(),
        stability: r.spectrum.kind.clone(),
        zero_eigenvalues: r.spectrum.neutral,
        isolated: true,
        overlapping: false,
        residual: r.residual,
        note: "the complete search (unequal swimmers)".to_string(),
    }
}

/// `cohesion equilibria`.
pub fn run(a: &EquilibriaArgs) -> Result<()> {
    crate::files::one_stdout(&[a.roots_csv.as_deref(), a.families_csv.as_deref()], a.json)?;
    let p = a.pair.parameters()?;
    let started = Instant::now();
    let search = if a.model == ModelKind::Ring {
        if !p.is_identical() {
            bail!("--speed-ratio/--length-ratio: the ring model has identical swimmers only");
        }
        None
    } else {
        Some(search_model(a.model, p, &a.options())?)
    };
    let list = listing(a.model, p, search.as_ref())?;
    let seconds = started.elapsed().as_secs_f64();
    if let Some(s) = &search {
        if let Some(path) = &a.roots_csv {
            write_roots(path, s)?;
        }
        if let Some(path) = &a.families_csv {
            write_families(path, s)?;
        }
        eprint!("{}", summary(s));
    } else {
        print_list(&list);
    }
    eprintln!("({seconds:.2} s)");
    if a.json {
        let doc = serde_json::json!({
            "model": a.model.name(),
            "speed_ratio": p.speed_ratio,
            "length_ratio": p.length_ratio,
            "equilibria": list,
            "search": search,
        });
        return crate::json::print_json(&doc);
    }
    Ok(())
}

fn print_list(list: &[Equilibrium]) {
    for e in list {
        let overlap = if e.overlapping {
            " (bodies overlap)"
        } else {
            ""
        };
        eprintln!(
            "{:<22} {}  {}  {}{}",
            e.kind,
            state(&e.state),
            eigs(&e.eigenvalues),
            e.stability,
            overlap
        );
    }
}

fn state(q: &[f64; 3]) -> String {
    format!("({:+.12}, {:+.12}, {:+.12})", q[0], q[1], q[2])
}

fn eigs(e: &[[f64; 2]]) -> String {
    let v: Vec<String> = e
        .iter()
        .map(|z| format!("{:+.6}{:+.6}i", z[0], z[1]))
        .collect();
    format!("[{}]", v.join(", "))
}

fn end(e: &FamilyEnd) -> String {
    match e {
        FamilyEnd::Box { coordinate } => format!("box edge {}", ["|Δx|", "|Δy|"][*coordinate]),
        other => format!("{other:?}").to_lowercase(),
    }
}

fn family_line(f: &Family) -> String {
    let (a, b) = (&f.points[0], f.points.last().expect("points"));
    let mut kinds: Vec<String> = f.points.iter().map(|p| p.spectrum.label()).collect();
    kinds.dedup();
    let mut s = format!(
        "family {} {}: {} points, length {:.6}, {} starts absorbed\n  from {} ({}) to {} ({})\n  types along it: {}\n",
        f.id,
        f.shape,
        f.points.len(),
        f.length,
        f.absorbed,
        state(&a.state),
        end(&f.ends[0]),
        state(&b.state),
        end(&f.ends[1]),
        kinds.join(" → ")
    );
    for c in &f.changes {
        let _ = writeln!(
            s,
            "  {:?} at {} (s = {:.9}): {} → {}",
            c.kind,
            state(&c.state),
            c.arclength,
            c.from,
            c.to
        );
    }
    s
}

/// The human-readable summary (stderr).
pub fn summary(s: &Search) -> String {
    let (o, c) = (&s.options, &s.coverage);
    let mut out = format!(
        "box |Δx| ≤ {}, |Δy| ≤ {}, Δθ ∈ (−π, π]; seeds {} × {} × {} = {}: {} Newton starts \
         ({} in contact skipped), {} converged ({} to isolated roots, {} onto families; \
         discarded {} in contact, {} outside the box); deflation {}\n",
        o.dx_max,
        o.dy_max,
        c.seeds[0],
        c.seeds[1],
        c.seeds[2],
        c.grid_points,
        c.starts,
        c.skipped_in_contact,
        c.converged,
        c.to_roots,
        c.to_families,
        c.discarded_in_contact,
        c.discarded_outside,
        s.deflation
    );
    for (k, r) in s.roots.iter().enumerate() {
        let _ = writeln!(
            out,
            "root {k} {}  {}  {}  residual {:.1e}",
            state(&r.state),
            eigs(&r.spectrum.eigenvalues),
            r.spectrum.label(),
            r.residual
        );
    }
    for f in &s.families {
        out.push_str(&family_line(f));
    }
    for x in &s.crossings {
        let _ = writeln!(
            out,
            "crossing: family {} with {:?}/{:?} at {}",
            x.family,
            x.other_family,
            x.root,
            state(&x.state)
        );
    }
    match &s.refinement {
        Some(r) => {
            let g = r.coverage.seeds;
            let _ = writeln!(
                out,
                "refinement check: seeds {} × {} × {} ({} starts, {} converged): {} new roots, {} new families",
                g[0],
                g[1],
                g[2],
                r.coverage.starts,
                r.coverage.converged,
                r.new_roots,
                r.new_families
            );
        }
        None => out.push_str("refinement check: not run (--no-refine)\n"),
    }
    out
}

/// `id,dx,dy,dtheta,eig1_re,…,eig3_im,type,neutral,residual,starts`.
fn write_roots(path: &Path, s: &Search) -> Result<()> {
    let mut t = String::from(
        "id,dx,dy,dtheta,eig1_re,eig1_im,eig2_re,eig2_im,eig3_re,eig3_im,type,neutral,residual,starts\n",
    );
    for (k, r) in s.roots.iter().enumerate() {
        write!(
            t,
            "{k},{},{},{}",
            N(r.state[0]),
            N(r.state[1]),
            N(r.state[2])
        )?;
        for e in &r.spectrum.eigenvalues {
            write!(t, ",{},{}", N(e[0]), N(e[1]))?;
        }
        writeln!(
            t,
            ",{},{},{},{}",
            r.spectrum.kind,
            r.spectrum.neutral,
            N(r.residual),
            r.starts
        )?;
    }
    crate::files::write_text(path, &t)
}

/// `family,dx,dy,dtheta,arclength,eig1_re,…,eig3_im,type,neutral,residual`.
fn write_families(path: &Path, s: &Search) -> Result<()> {
    let mut t = String::from(
        "family,dx,dy,dtheta,arclength,eig1_re,eig1_im,eig2_re,eig2_im,eig3_re,eig3_im,type,neutral,residual\n",
    );
    for f in &s.families {
        for p in &f.points {
            write!(
                t,
                "{},{},{},{},{}",
                f.id,
                N(p.state[0]),
                N(p.state[1]),
                N(p.state[2]),
                N(p.arclength)
            )?;
            for e in &p.spectrum.eigenvalues {
                write!(t, ",{},{}", N(e[0]), N(e[1]))?;
            }
            writeln!(
                t,
                ",{},{},{}",
                p.spectrum.kind,
                p.spectrum.neutral,
                N(p.residual)
            )?;
        }
    }
    crate::files::write_text(path, &t)
}
