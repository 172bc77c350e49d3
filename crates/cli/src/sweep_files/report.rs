//! What a sweep command tells its user: the report line on stderr and, with
//! `--json`, one JSON document on stdout.

use std::path::{Path, PathBuf};

use cohesion_model::ModelKind;
use cohesion_studies::sweep::{ClassCounts, ClassFractions, Shard};

use super::files::{Outcome, beside};
use super::rows::by_name;

/// The `--json` document of `cohesion phase`, `volume` and `merge`.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Summary {
    /// The output CSV.
    pub out: PathBuf,
    /// Its sidecar.
    pub sidecar: PathBuf,
    /// The SVG written, if any.
    pub plot: Option<PathBuf>,
    /// Model.
    pub model: ModelKind,
    /// Points in the output (this shard's).
    pub points: usize,
    /// Points of the whole sweep (all shards).
    pub count: usize,
    /// The shard computed (`null`: all points).
    pub shard: Option<Shard>,
    /// Points done by this run (classified or filled from a symmetry image).
    pub computed: usize,
    /// Configurations classified by this run: one per symmetry orbit of the points
    /// (representatives of points done elsewhere included), all with `--no-symmetry`.
    pub classified: usize,
    /// Points taken from an interrupted run (`--resume`).
    pub resumed: usize,
    /// Wall time of the computation, seconds.
    pub seconds: f64,
    /// Class counts (and failed points).
    pub class_counts: ClassCounts,
    /// Class fractions (and the failed and cohesive fractions).
    pub fractions: ClassFractions,
    /// Fraction of the points whose motion is cohesive.
    pub cohesive_fraction: f64,
    /// Swimmer 2's speed and length ratios, when the swimmers differ (absent for
    /// identical swimmers, as in the summaries written before).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pair: Option<cohesion_model::PairParameters>,
}

impl Summary {
    /// The summary of a sweep run.
    pub fn of<P>(
        out: &Path,
        model: ModelKind,
        count: usize,
        shard: Option<(usize, usize)>,
        o: &Outcome<P>,
    ) -> Summary {
        let mut s = Summary::counts(out, model, count, &o.counts);
        s.shard = shard.map(|(k, n)| Shard { k, n });
        (s.computed, s.resumed, s.seconds) = (o.computed, o.resumed, o.seconds);
        s.classified = o.classified;
        s
    }

    /// The summary of a file with these counts (a merge: nothing computed).
    pub fn counts(out: &Path, model: ModelKind, count: usize, counts: &ClassCounts) -> Summary {
        let fractions = counts.fractions();
        Summary {
            out: out.to_path_buf(),
            sidecar: beside(out, ".json"),
            plot: None,
            model,
            points: counts.total,
            count,
            shard: None,
            computed: 0,
            classified: 0,
            resumed: 0,
            seconds: 0.0,
            class_counts: counts.clone(),
            cohesive_fraction: fractions.cohesive,
            fractions,
            pair: None,
        }
    }
}

/// The class fractions as `name 0.1234, ...`, in name order (`error` for failed).
pub fn fractions_line(counts: &ClassCounts) -> String {
    let total = counts.total.max(1) as f64;
    by_name(counts)
        .iter()
        .map(|(k, v)| format!("{k} {:.4}", *v as f64 / total))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Prints where a sweep went, its speed and its class fractions (stderr).
/// Nothing for an output that was already complete (said when found).
pub fn report<P>(o: &Outcome<P>, out: &Path) {
    if o.already_complete {
        return;
    }
    eprintln!(
        "wrote {}: {} points ({} computed, {} classified, in {:.2} s, {:.0} per second; {} resumed); fractions: {}",
        out.display(),
        o.rows.len(),
        o.computed,
        o.classified,
        o.seconds,
        o.computed as f64 / o.seconds.max(1e-9),
        o.resumed,
        fractions_line(&o.counts)
    );
}
