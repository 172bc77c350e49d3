//! `cohesion merge`: joins the outputs of sharded sweeps into the file a single run
//! gives (checked: same sweep, no point differing between parts, none missing).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use cohesion_studies::sweep::{ClassCounts, SweepDescription};

use super::files::{beside, write_final};
use super::rows::{HEADER, NONPLANAR_HEADER, canonical, class_column, class_of};

/// The part of a sidecar that identifies the sweep.
#[derive(serde::Deserialize)]
struct SidecarSpec {
    spec: SweepDescription,
}

/// A merged sweep file.
#[derive(Clone, Debug)]
pub struct Merged {
    /// The sweep.
    pub spec: SweepDescription,
    /// Class counts of all its points.
    pub counts: ClassCounts,
}

fn read_spec(part: &Path) -> Result<SweepDescription> {
    let path = beside(part, ".json");
    let text = std::fs::read_to_string(&path).with_context(|| {
        format!(
            "cannot read the sidecar {} of {}",
            path.display(),
            part.display()
        )
    })?;
    let side: SidecarSpec = serde_json::from_str(&text)
        .with_context(|| format!("malformed sidecar {}", path.display()))?;
    Ok(side.spec)
}

/// Joins shard outputs `parts` into `out` (and its sidecar). `out` must be a
/// regular file's name (not `-`, a stream or a device); if writing fails, the files created are removed.
pub fn merge(parts: &[PathBuf], out: &Path) -> Result<Merged> {
    let why = "a merge writes its sidecar beside its output";
    crate::files::regular_file("--out", out, why)?;
    let Some(first) = parts.first() else {
        bail!("merge needs at least one part");
    };
    let text = std::fs::read_to_string(first)
        .with_context(|| format!("cannot read {}", first.display()))?;
    let header = text.lines().next().unwrap_or("").to_string();
    if header != HEADER && header != NONPLANAR_HEADER {
        bail!("{} is not a sweep file (wrong header)", first.display());
    }
    let (fields, column) = (header.split(',').count(), class_column(&header));
    let spec = read_spec(first)?;
    let mut rows = BTreeMap::new();
    for p in parts {
        if read_spec(p)? != spec {
            bail!(
                "{} belongs to a different sweep than {}",
                p.display(),
                first.display()
            );
        }
        let text =
            std::fs::read_to_string(p).with_context(|| format!("cannot read {}", p.display()))?;
        let mut lines = text.lines();
        if lines.next() != Some(header.as_str()) {
            bail!("{} is not a sweep file (wrong header)", p.display());
        }
        for (k, l) in lines.enumerate() {
            let i: usize = l
                .split(',')
                .next()
                .unwrap_or("")
                .parse()
                .with_context(|| format!("{} line {}: bad index", p.display(), k + 2))?;
            if l.split(',').count() != fields {
                bail!("{} line {}: wrong number of fields", p.display(), k + 2);
            }
            if class_of(l, column).is_none() {
                bail!("{} line {}: no class", p.display(), k + 2);
            }
            let row = canonical(l);
            if let Some(prev) = rows.insert(i, row.clone())
                && prev != row
            {
                bail!("point {i} differs between parts");
            }
        }
    }
    if let Some(i) = (0..spec.count).find(|i| !rows.contains_key(i)) {
        bail!(
            "the parts cover {} of {} points; missing e.g. point {i} (run the missing shards)",
            rows.len(),
            spec.count,
        );
    }
    let counts = ClassCounts::from_classes(rows.values().map(|l| class_of(l, column).flatten()));
    crate::files::transaction(|| write_final(out, &header, &spec, &rows, &counts, None))?;
    Ok(Merged { spec, counts })
}
