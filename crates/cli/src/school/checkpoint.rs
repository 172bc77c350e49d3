//! `checkpoint.json`: the state to resume from, the run it belongs to and how far its
//! files had got.
//!
//! The run is named by what decides its results — the arrangement (a swimmer file by
//! its swimmers, not its path) and the study's options except `t_end` — never by the
//! spelling of `--out` or of other paths, so `--out ./w2`, `w2/` and `/abs/w2` resume
//! the same run, and a larger `--t-end` extends it. For `metrics.csv` and
//! `collisions.csv` the checkpoint holds the length and the FNV-1a hash of what had
//! been written at its time: on resume each file must still begin with exactly those
//! bytes, and is cut back to them.

use std::io::Read as _;
use std::path::Path;

use anyhow::{Context, Result, bail};
use cohesion_studies::school::{Arrangement, SchoolOptions, SchoolState};
use serde_json::{Value, json};

/// How far a file had been written: its length and the FNV-1a hash of its bytes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Mark {
    pub(super) bytes: u64,
    pub(super) fnv1a: u64,
}

impl Mark {
    /// The mark of an empty file.
    pub(super) const EMPTY: Mark = Mark {
        bytes: 0,
        fnv1a: 0xcbf2_9ce4_8422_2325,
    };

    /// The mark after `data` is appended.
    pub(super) fn add(&mut self, data: &[u8]) {
        for &b in data {
            self.fnv1a = (self.fnv1a ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3);
        }
        self.bytes += data.len() as u64;
    }

    /// The mark of the first `bytes` bytes of the file at `path` (fewer if shorter).
    pub(super) fn of_file(path: &Path, bytes: u64) -> Option<Mark> {
        let f = std::fs::File::open(path).ok()?;
        let mut m = Mark::EMPTY;
        let mut buf = vec![0u8; 1 << 16];
        let mut r = f.take(bytes);
        loop {
            let k = r.read(&mut buf).ok()?;
            if k == 0 {
                return Some(m);
            }
            m.add(&buf[..k]);
        }
    }
}

/// The contents of `checkpoint.json`.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Checkpoint {
    /// The run: `{"arrangement": …, "options": …}` without `t_end` ([`run_key`]).
    pub(super) run: Value,
    /// The end time of the run that wrote it.
    pub(super) t_end: f64,
    /// `metrics.csv` at the checkpoint.
    pub(super) metrics: Mark,
    /// `collisions.csv` at the checkpoint.
    pub(super) collisions: Mark,
    /// The state.
    pub(super) state: SchoolState,
}

/// The identity of a run: what decides its results, except its end time.
pub(super) fn run_key(arrangement: &Arrangement, options: &SchoolOptions) -> Result<Value> {
    let mut o = serde_json::to_value(options)?;
    if let Some(m) = o.as_object_mut() {
        m.remove("t_end");
    }
    Ok(json!({ "arrangement": arrangement, "options": o }))
}

/// The flag of a key of the run's identity.
fn flag_of(key: &str) -> String {
    match key {
        "kind" => "--arrangement".into(),
        "layers" => "--rows".into(),
        "swimmers" => "--file".into(),
        k => crate::flags::flag(k),
    }
}

fn shown(v: Option<&Value>) -> String {
    match v {
        None | Some(Value::Null) => "not set".into(),
        Some(Value::String(s)) => s.clone(),
        Some(Value::Array(_)) => "other swimmers".into(),
        Some(Value::Number(n)) => n.as_u64().map_or_else(
            || n.as_f64().unwrap_or(f64::NAN).to_string(),
            |u| u.to_string(),
        ),
        Some(v) => v.to_string(),
    }
}

/// The first option in which run `new` differs from run `old`, as a sentence naming
/// its flag.
pub(super) fn difference(old: &Value, new: &Value) -> Option<String> {
    for part in ["arrangement", "options"] {
        let (a, b) = (&old[part], &new[part]);
        let (Some(am), Some(bm)) = (a.as_object(), b.as_object()) else {
            return (a != b).then(|| format!("its {part} is unreadable"));
        };
        let keys = bm.keys().chain(am.keys().filter(|k| !bm.contains_key(*k)));
        for k in keys {
            if am.get(k) != bm.get(k) {
                if k == "swimmers" {
                    return Some("--file holds other swimmers than the run's".into());
                }
                return Some(format!(
                    "{} is {} here, {} in the run",
                    flag_of(k),
                    shown(bm.get(k)),
                    shown(am.get(k))
                ));
            }
        }
    }
    None
}

/// The checkpoint in `dir`, if the file exists.
pub(super) fn read(dir: &Path) -> Result<Option<Checkpoint>> {
    let path = dir.join("checkpoint.json");
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => {
            return Err(e).with_context(|| format!("--resume: cannot read {}", path.display()));
        }
    };
    match serde_json::from_str(&text) {
        Ok(c) => Ok(Some(c)),
        Err(e) => bail!(
            "--resume: {} is not a checkpoint of this version ({e}); --force starts the run afresh",
            path.display()
        ),
    }
}
