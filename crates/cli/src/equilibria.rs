//! `cohesion equilibria`: the relative equilibria of a pair
//! (`cohesion_studies::pair::equilibria`), listed on stderr or as a JSON array.

use anyhow::Result;
use cohesion_model::ModelKind;

pub use cohesion_studies::pair::equilibria::{Equilibrium, find, find_pair};

/// Arguments of `cohesion equilibria`.
#[derive(Clone, Debug, clap::Args)]
pub struct EquilibriaArgs {
    /// Model: 3d, 2d or ring.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Print the list as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// `cohesion equilibria`.
pub fn run(a: &EquilibriaArgs) -> Result<()> {
    let list = cohesion_studies::pair::equilibria::equilibria(a.model)?;
    if a.json {
        return crate::json::print_json(&list);
    }
    for e in &list {
        let eig: Vec<String> = e
            .eigenvalues
            .iter()
            .map(|z| format!("{:+.6}{:+.6}i", z[0], z[1]))
            .collect();
        eprintln!(
            "{:<22} ({:+.12}, {:+.12}, {:+.12})  [{}]  {}{}",
            e.kind,
            e.state[0],
            e.state[1],
            e.state[2],
            eig.join(", "),
            e.stability,
            if e.overlapping {
                " (bodies overlap)"
            } else {
                ""
            }
        );
    }
    Ok(())
}
