//! The members of an ensemble from `--seeds` and `--sizes`, counted before they are
//! listed: at most [`MAX_MEMBERS`] (and within the memory budget), each size within
//! the school's limits, so `--seeds 1:100000000000` is refused, never allocated.

use anyhow::{Context, Result, bail};
use cohesion_studies::school::ensemble::{Member, members};

use super::args::EnsembleArgs;

/// The most members of an ensemble.
pub const MAX_MEMBERS: u128 = 100_000;
/// Bytes of one member in memory and in `ensemble.json`, about.
const MEMBER_BYTES: u128 = 256;

/// The values of `s` (`A:B` inclusive, or a comma-separated list), at most
/// [`MAX_MEMBERS`] of them.
fn parse_list(what: &str, s: &str) -> Result<Vec<u64>> {
    let bad = || format!("invalid {what} {s:?}: expected A:B or a comma-separated list");
    let v: Vec<u64> = if let Some((a, b)) = s.split_once(':') {
        let (a, b): (u64, u64) = (
            a.trim().parse().with_context(bad)?,
            b.trim().parse().with_context(bad)?,
        );
        if b < a {
            bail!("invalid {what} {s:?}: the range is empty");
        }
        too_many(what, s, (b - a) as u128 + 1)?;
        (a..=b).collect()
    } else {
        too_many(what, s, s.split(',').count() as u128)?;
        s.split(',')
            .map(|t| t.trim().parse().with_context(bad))
            .collect::<Result<_>>()?
    };
    if v.is_empty() {
        bail!("invalid {what} {s:?}: no values");
    }
    Ok(v)
}

fn too_many(what: &str, value: &str, count: u128) -> Result<()> {
    if count > MAX_MEMBERS {
        bail!("{what} = {value} asks for {count} members, above the limit of {MAX_MEMBERS}");
    }
    Ok(())
}

/// The members in index order: sizes × seeds, at most [`MAX_MEMBERS`], within the
/// memory budget.
pub(super) fn list(a: &EnsembleArgs) -> Result<Vec<Member>> {
    let seeds = parse_list("--seeds", &a.seeds)?;
    let sizes: Vec<usize> = match &a.sizes {
        Some(s) => parse_list("--sizes", s)?
            .into_iter()
            .map(|v| usize::try_from(v).context("--sizes: a size beyond this machine's range"))
            .collect::<Result<_>>()?,
        None => vec![a.school.n],
    };
    let count = (seeds.len() as u128).saturating_mul(sizes.len() as u128);
    if count > MAX_MEMBERS {
        bail!(
            "--sizes × --seeds = {} × {} asks for {count} members, above the limit of {MAX_MEMBERS}",
            sizes.len(),
            seeds.len()
        );
    }
    crate::limits::budget()
        .check("seeds", &a.seeds, count, MEMBER_BYTES)
        .map_err(crate::flags::to_cli)?;
    Ok(members(&sizes, &seeds))
}
