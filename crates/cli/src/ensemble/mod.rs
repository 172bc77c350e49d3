//! `cohesion ensemble`: many school runs (seeds × group sizes) sharded like the
//! phase-diagram sweeps, and `cohesion ensemble-merge`, which joins their results.
//!
//! Member i (in the order sizes × seeds) runs `cohesion school` with its seed and
//! size into `OUT/member-<i>`; `--shard K/N` runs the members with i ≡ K − 1 (mod N),
//! so N machines (or a job array) share an ensemble without talking to each other.
//! A finished member (its `summary.json` exists) is skipped and an interrupted one
//! resumes from its checkpoint, so rerunning the same command after a kill loses
//! nothing. `OUT/ensemble.json` records the members and the school options; a rerun
//! with other options is refused, unless `--force`, which runs every member afresh
//! (each member's old output removed). At most 100 000 members ([`MAX_MEMBERS`]),
//! counted before they are listed, and every group size is checked against the
//! school's limits before the first member runs. `ensemble-merge` reads the members from one or
//! more such directories (e.g. copied back from each machine), checks that they
//! belong to one ensemble and that none is missing, and writes one CSV row per
//! member with the final group metrics, and a JSON file with their statistics. The
//! members, shards, rows and statistics are `cohesion_studies::school::ensemble`.

use anyhow::{Context, Result, bail};
use cohesion_studies::school::ensemble::{Member, in_shard};
use serde_json::{Value, json};

use crate::school::SchoolArgs;

mod args;
mod found;
mod layout;
mod list;
mod merge;
pub use args::EnsembleArgs;
use layout::member_dir;
pub use list::MAX_MEMBERS;
use list::list;
pub use merge::{EnsembleMergeArgs, merge};

// `--json` (one document on stdout: the members of this shard, how many ran and how
// many were done) is the flattened school flag.

/// The ensemble's description: members and the options they share.
fn spec(a: &EnsembleArgs, list: &[Member]) -> Result<Value> {
    let mut school = serde_json::to_value(&a.school)?;
    if let Some(o) = school.as_object_mut() {
        for k in ["out", "seed", "n"] {
            o.remove(k);
        }
    }
    Ok(json!({
        "version": env!("CARGO_PKG_VERSION"),
        "school": school,
        "members": list,
    }))
}

/// The school arguments of member `m`.
fn member(a: &EnsembleArgs, m: &Member) -> SchoolArgs {
    let mut s = a.school.clone();
    (s.n, s.seed) = (m.n, m.seed);
    s.out = member_dir(&a.school.out, m.index);
    s
}

/// The limits of every group size of the ensemble, before any member runs.
fn check_sizes(a: &EnsembleArgs, list: &[Member]) -> Result<()> {
    let mut sizes: Vec<&Member> = list.iter().collect();
    sizes.dedup_by_key(|m| m.n);
    for m in sizes {
        crate::school::check(&member(a, m))?;
    }
    Ok(())
}

/// Runs the members `mine` of an ensemble of `count` (the finished ones skipped):
/// how many ran and how many were already done. A member stopped by a signal stops
/// the ensemble with [`crate::interrupt::Interrupted`].
fn run_members(a: &EnsembleArgs, mine: &[&Member], count: usize) -> Result<(usize, usize)> {
    let root = &a.school.out;
    let (mut done, mut ran) = (0, 0);
    for m in mine {
        let dir = member_dir(root, m.index);
        if dir.join("summary.json").exists() && !a.school.force {
            done += 1;
            continue;
        }
        let mut s = member(a, m);
        s.resume = dir.exists() && !a.school.force;
        s.json = false;
        eprintln!(
            "ensemble: member {} of {count} (N = {}, seed {}){}",
            m.index,
            m.n,
            m.seed,
            if s.resume { ", resumed" } else { "" }
        );
        let r = crate::school::run(&s);
        if let Err(e) = &r
            && e.chain().any(|c| c.is::<crate::interrupt::Interrupted>())
        {
            let kept = format!(
                "{} of {} member(s) of this shard finished, member {} kept up to its last checkpoint in {}",
                done + ran,
                mine.len(),
                m.index,
                dir.display()
            );
            return Err(crate::interrupt::Interrupted { kept }.into());
        }
        r.with_context(|| format!("member {} (N = {}, seed {})", m.index, m.n, m.seed))?;
        ran += 1;
    }
    Ok((ran, done))
}

/// `cohesion ensemble`.
pub fn run(a: &EnsembleArgs) -> Result<()> {
    crate::interrupt::install();
    let list = list(a)?;
    check_sizes(a, &list)?;
    let root = &a.school.out;
    std::fs::create_dir_all(root).with_context(|| format!("cannot create {}", root.display()))?;
    let spec = spec(a, &list)?;
    let spec_path = root.join("ensemble.json");
    if a.school.force {
        crate::files::write_text(&spec_path, &(serde_json::to_string_pretty(&spec)? + "\n"))?;
    } else if let Ok(text) = std::fs::read_to_string(&spec_path) {
        let old: Value = serde_json::from_str(&text)
            .with_context(|| format!("malformed {}", spec_path.display()))?;
        if old != spec {
            bail!(
                "{} describes a different ensemble (members or school options differ): use another --out or the same options",
                spec_path.display()
            );
        }
    } else {
        crate::files::write_text(&spec_path, &(serde_json::to_string_pretty(&spec)? + "\n"))?;
    }
    let mine: Vec<&Member> = list.iter().filter(|m| in_shard(m.index, a.shard)).collect();
    let (ran, done) = run_members(a, &mine, list.len())?;
    if ran == 0 && !a.school.force {
        eprintln!(
            "ensemble: all {} member(s) of this shard are already finished: nothing to do",
            mine.len()
        );
    } else {
        eprintln!(
            "ensemble: {} member(s) in this shard, {ran} run now, {done} already done; {} in all (wrote {})",
            mine.len(),
            list.len(),
            root.display()
        );
    }
    if a.school.json {
        crate::json::print_json(&json!({
            "out": root,
            "members": list.len(),
            "shard": a.shard.map(|(k, n)| json!({"k": k, "n": n})),
            "in_shard": mine,
            "ran": ran,
            "done": done,
        }))?;
    }
    Ok(())
}

/// The number of members of the ensemble `a`, after the checks [`run`] makes
/// before its first member (for `cohesion slurm`).
pub fn plan(a: &EnsembleArgs) -> Result<usize> {
    let list = list(a)?;
    check_sizes(a, &list)?;
    Ok(list.len())
}
