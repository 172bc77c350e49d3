//! The arguments of `cohesion ensemble`.

use crate::school::SchoolArgs;
use crate::sweep::parse_shard;

/// Arguments of `cohesion ensemble`.
#[derive(Clone, Debug, clap::Args)]
pub struct EnsembleArgs {
    /// Options of every member (`--out` is the ensemble's directory).
    #[command(flatten)]
    pub school: SchoolArgs,
    /// Seeds of the members: `A:B` (inclusive) or a comma-separated list.
    #[arg(long, default_value = "1:8")]
    pub seeds: String,
    /// Group sizes (`--n` of the members), comma-separated; default: `--n`.
    #[arg(long)]
    pub sizes: Option<String>,
    /// Run only the members with index ≡ K − 1 (mod N).
    #[arg(long, value_parser = parse_shard)]
    pub shard: Option<(usize, usize)>,
}
