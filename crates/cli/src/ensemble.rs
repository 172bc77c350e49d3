//! `cohesion ensemble`: many school runs (seeds × group sizes) sharded like the
//! phase-diagram sweeps, and `cohesion ensemble-merge`, which joins their results.
//!
//! Member i (in the order sizes × seeds) runs `cohesion school` with its seed and
//! size into `OUT/member-<i>`; `--shard K/N` runs the members with i ≡ K − 1 (mod N),
//! so N machines (or a job array) share an ensemble without talking to each other.
//! A finished member (its `summary.json` exists) is skipped and an interrupted one
//! resumes from its checkpoint, so rerunning the same command after a kill loses
//! nothing. `OUT/ensemble.json` records the members and the school options; a rerun
//! with other options is refused. `ensemble-merge` reads the members from one or
//! more such directories (e.g. copied back from each machine), checks that they
//! belong to one ensemble and that none is missing, and writes one CSV row per
//! member with the final group metrics, and a JSON file with their statistics.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use serde_json::{Value, json};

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

/// Arguments of `cohesion ensemble-merge`.
#[derive(Clone, Debug, clap::Args)]
pub struct EnsembleMergeArgs {
    /// Ensemble directories (one per shard, or one with every member).
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// The merged CSV (statistics beside it, with extension .json).
    #[arg(long, default_value = "ensemble.csv")]
    pub out: PathBuf,
}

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
        (a..=b).collect()
    } else {
        s.split(',')
            .map(|t| t.trim().parse().with_context(bad))
            .collect::<Result<_>>()?
    };
    if v.is_empty() {
        bail!("invalid {what} {s:?}: no values");
    }
    Ok(v)
}

/// The members (size, seed) in index order.
fn members(a: &EnsembleArgs) -> Result<Vec<(usize, u64)>> {
    let seeds = parse_list("--seeds", &a.seeds)?;
    let sizes = match &a.sizes {
        Some(s) => parse_list("--sizes", s)?
            .into_iter()
            .map(|v| v as usize)
            .collect(),
        None => vec![a.school.n],
    };
    Ok(sizes
        .iter()
        .flat_map(|&n| seeds.iter().map(move |&s| (n, s)))
        .collect())
}

fn member_dir(root: &Path, i: usize) -> PathBuf {
    root.join(format!("member-{i:05}"))
}

/// The ensemble's description: members and the options they share.
fn spec(a: &EnsembleArgs, list: &[(usize, u64)]) -> Result<Value> {
    let mut school = serde_json::to_value(&a.school)?;
    if let Some(o) = school.as_object_mut() {
        for k in ["out", "seed", "n"] {
            o.remove(k);
        }
    }
    Ok(json!({
        "version": env!("CARGO_PKG_VERSION"),
        "school": school,
        "members": list.iter().enumerate().map(|(i, &(n, s))| json!({"index": i, "n": n, "seed": s})).collect::<Vec<_>>(),
    }))
}

/// `cohesion ensemble`.
pub fn run(a: &EnsembleArgs) -> Result<()> {
    let list = members(a)?;
    let root = &a.school.out;
    std::fs::create_dir_all(root).with_context(|| format!("cannot create {}", root.display()))?;
    let spec = spec(a, &list)?;
    let spec_path = root.join("ensemble.json");
    if let Ok(text) = std::fs::read_to_string(&spec_path) {
        let old: Value = serde_json::from_str(&text)
            .with_context(|| format!("malformed {}", spec_path.display()))?;
        if old != spec {
            bail!(
                "{} describes a different ensemble (members or school options differ): use another --out or the same options",
                spec_path.display()
            );
        }
    } else {
        std::fs::write(&spec_path, serde_json::to_string_pretty(&spec)? + "\n")?;
    }
    let mine: Vec<usize> = (0..list.len())
        .filter(|i| a.shard.is_none_or(|(k, n)| i % n == k - 1))
        .collect();
    let (mut done, mut ran) = (0, 0);
    for &i in &mine {
        let dir = member_dir(root, i);
        if dir.join("summary.json").exists() {
            done += 1;
            continue;
        }
        let mut m = a.school.clone();
        (m.n, m.seed) = list[i];
        m.out = dir.clone();
        m.resume = dir.join("checkpoint.json").exists();
        eprintln!(
            "ensemble: member {i} of {} (N = {}, seed {}){}",
            list.len(),
            m.n,
            m.seed,
            if m.resume { ", resumed" } else { "" }
        );
        crate::school::run(&m)
            .with_context(|| format!("member {i} (N = {}, seed {})", m.n, m.seed))?;
        ran += 1;
    }
    eprintln!(
        "ensemble: {} member(s) in this shard, {ran} run now, {done} already done; {} in all (wrote {})",
        mine.len(),
        list.len(),
        root.display()
    );
    Ok(())
}

/// Mean, standard deviation, minimum and maximum.
fn stats(v: &[f64]) -> Value {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
    json!({
        "mean": mean,
        "std": var.sqrt(),
        "min": v.iter().copied().fold(f64::INFINITY, f64::min),
        "max": v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    })
}

/// `cohesion ensemble-merge`.
pub fn merge(a: &EnsembleMergeArgs) -> Result<()> {
    let mut spec: Option<Value> = None;
    let mut found: BTreeMap<usize, Value> = BTreeMap::new();
    for d in &a.dirs {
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
                a.dirs[0].display()
            ),
            _ => {}
        }
        let count = s["members"].as_array().map_or(0, Vec::len);
        for i in 0..count {
            let sp = member_dir(d, i).join("summary.json");
            if let Ok(text) = std::fs::read_to_string(&sp) {
                let v: Value = serde_json::from_str(&text)
                    .with_context(|| format!("malformed {}", sp.display()))?;
                found.insert(i, v);
            }
        }
    }
    let spec = spec.expect("at least one directory (clap requires it)");
    let members = spec["members"].as_array().cloned().unwrap_or_default();
    let missing: Vec<usize> = (0..members.len())
        .filter(|i| !found.contains_key(i))
        .collect();
    if !missing.is_empty() {
        bail!(
            "{} of {} members are finished; missing e.g. member {} (run its shard, or rerun to resume it)",
            found.len(),
            members.len(),
            missing[0]
        );
    }
    let mut csv = String::from(
        "member,n,seed,alive,t_final,stopped,subgroups,largest,diverged_fraction,polarisation,milling\n",
    );
    let mut cols: BTreeMap<&str, Vec<f64>> = BTreeMap::new();
    for (i, m) in members.iter().enumerate() {
        let s = &found[&i];
        let sizes = s["final"]["subgroups"]
            .as_array()
            .cloned()
            .unwrap_or_default();
        let largest = sizes.first().and_then(Value::as_f64).unwrap_or(0.0);
        let num = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
        let row = [
            ("alive", num(&s["alive"])),
            ("t_final", num(&s["t_final"])),
            ("subgroups", sizes.len() as f64),
            ("largest", largest),
            ("diverged_fraction", num(&s["final"]["diverged_fraction"])),
            ("polarisation", num(&s["final"]["polarisation"])),
            ("milling", num(&s["final"]["milling"])),
        ];
        let stopped = s["stopped"].as_str().map_or("", |_| "collision");
        csv.push_str(&format!("{i},{},{},", m["n"], m["seed"]));
        csv.push_str(&format!("{},{},{stopped}", row[0].1, row[1].1));
        for (k, v) in &row[2..] {
            csv.push_str(&format!(",{v}"));
            cols.entry(k).or_default().push(*v);
        }
        for (k, v) in &row[..2] {
            cols.entry(k).or_default().push(*v);
        }
        csv.push('\n');
    }
    std::fs::write(&a.out, csv).with_context(|| format!("cannot write {}", a.out.display()))?;
    let summary = json!({
        "members": members.len(),
        "school": spec["school"],
        "statistics": cols.iter().map(|(k, v)| (k.to_string(), stats(v))).collect::<serde_json::Map<_, _>>(),
    });
    let js = a.out.with_extension("json");
    std::fs::write(&js, serde_json::to_string_pretty(&summary)? + "\n")?;
    eprintln!(
        "merged {} members from {} director{} into {} and {}",
        members.len(),
        a.dirs.len(),
        if a.dirs.len() == 1 { "y" } else { "ies" },
        a.out.display(),
        js.display()
    );
    Ok(())
}
