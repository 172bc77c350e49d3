//! `cohesion equilibria`: every relative equilibrium of a pair in a box
//! (`cohesion_studies::pair::equilibria::search`): isolated roots, families with
//! their stability changes, the coverage and the refinement check, on stderr, as
//! CSV (`--roots-csv`, `--families-csv`) and as a JSON summary. The ring model keeps
//! the list of the symmetric sets (`cohesion_studies::pair::equilibria::legacy`).

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Result, bail};
use cohesion_model::{ModelKind, PairParameters};
use cohesion_studies::pair::equilibria::{Equilibrium, Search, SearchOptions, search_model};

use crate::pairflags::PairFlags;
use output::{print_list, summary, write_families, write_roots};

mod output;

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
    /// Refinement levels at most (a level after the first runs only if the one
    /// before found a new root or family, and within the budget of Newton iterations).
    #[arg(long, default_value_t = SearchOptions::default().max_refinements)]
    pub max_refinements: usize,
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
            max_refinements: self.max_refinements,
            ..SearchOptions::default()
        }
    }
}

/// The list of the symmetric sets for identical swimmers (as before the search), or
/// the search's isolated roots for unequal ones.
fn listing(model: ModelKind, p: PairParameters, s: Option<&Search>) -> Result<Vec<Equilibrium>> {
    match s {
        Some(s) if !p.is_identical() => Ok(s.roots.iter().map(Equilibrium::of_root).collect()),
        _ => Ok(cohesion_studies::pair::equilibria::equilibria(model)?),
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
