//! `cohesion ensemble-merge`: the shard directories of an ensemble joined into one
//! CSV row per member (`cohesion_studies::school::ensemble::MemberRow`) and the
//! statistics of each column.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use cohesion_studies::school::ensemble::{Member, MemberRow, statistics};
use serde_json::{Value, json};

use super::found::Found;
use crate::num::N;

/// Arguments of `cohesion ensemble-merge`.
#[derive(Clone, Debug, clap::Args)]
pub struct EnsembleMergeArgs {
    /// Ensemble directories (one per shard, or one with every member).
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// The merged CSV (its statistics in the sidecar `<out>.json`).
    #[arg(long, default_value = "ensemble.csv")]
    pub out: PathBuf,
    /// Print the statistics and the rows as JSON on stdout.
    #[arg(long)]
    pub json: bool,
    /// The number of shards the ensemble was run in (`--shard K/N`): names the
    /// shards to run again when members are missing.
    #[arg(long)]
    pub shards: Option<usize>,
}

/// The spec and the members found in the directories `dirs`.
fn read(dirs: &[PathBuf]) -> Result<(Value, Found)> {
    let mut spec: Option<Value> = None;
    let mut found = Found::default();
    let mut seen = Vec::new();
    for d in dirs {
        let p = d.join("ensemble.json");
        let s: Value = serde_json::from_str(
            &std::fs::read_to_string(&p).with_context(|| format!("cannot read {}", p.display()))?,
        )
        .with_context(|| format!("malformed {}", p.display()))?;
        match &spec {
            None => spec = Some(s.clone()),
            Some(first) if *first != s => bail!(
                "{} belongs to a different ensemble than {}",
                d.display(),
                dirs[0].display()
            ),
            _ => {}
        }
        let count = s["members"].as_array().map_or(0, Vec::len);
        found.add(d, count, &mut seen)?;
    }
    Ok((
        spec.expect("at least one directory (clap requires it)"),
        found,
    ))
}

/// `cohesion ensemble-merge`.
pub fn merge(a: &EnsembleMergeArgs) -> Result<()> {
    crate::files::regular_file(
        "--out",
        &a.out,
        "ensemble-merge writes a sidecar beside its output",
    )?;
    if a.shards == Some(0) {
        bail!("--shards: the number of shards must be at least 1");
    }
    let (spec, found) = read(&a.dirs)?;
    let spec_file = a.dirs[0].join("ensemble.json");
    let members: Vec<Member> = serde_json::from_value(spec["members"].clone())
        .with_context(|| format!("malformed {}: members", spec_file.display()))?;
    if let Some((i, m)) = members.iter().enumerate().find(|(i, m)| m.index != *i) {
        bail!(
            "malformed {}: member {i} has index {}",
            spec_file.display(),
            m.index
        );
    }
    if let Some(problems) = found.problems(members.len(), a.shards) {
        bail!("{problems}");
    }
    let found = found.done;
    let rows: Vec<MemberRow> = members
        .iter()
        .map(|m| {
            let done = found
                .get(&m.index)
                .context("a finished member (checked above)")?;
            Ok(MemberRow::new(m, &done.summary))
        })
        .collect::<Result<_>>()?;
    let mut csv = String::from(
        "member,n,seed,alive,t_final,stopped,subgroups,largest,diverged_fraction,polarisation,milling\n",
    );
    for r in &rows {
        csv.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{}\n",
            r.member,
            r.n,
            r.seed,
            r.alive,
            N(r.t_final),
            if r.stopped { "collision" } else { "" },
            r.subgroups,
            r.largest,
            N(r.diverged_fraction),
            N(r.polarisation),
            N(r.milling)
        ));
    }
    crate::files::write_text(&a.out, &csv)?;
    let mut summary = json!({
        "members": members.len(),
        "school": spec["school"],
        "statistics": statistics(&rows)?,
    });
    let js = crate::sweep_files::beside(&a.out, ".json");
    crate::files::write_text(&js, &(serde_json::to_string_pretty(&summary)? + "\n"))?;
    eprintln!(
        "merged {} members from {} director{} into {} and {}",
        members.len(),
        a.dirs.len(),
        if a.dirs.len() == 1 { "y" } else { "ies" },
        a.out.display(),
        js.display()
    );
    if a.json {
        summary["rows"] = serde_json::to_value(&rows)?;
        crate::json::print_json(&summary)?;
    }
    Ok(())
}
