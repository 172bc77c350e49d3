//! What a school run hands to its caller: the state to resume from, the rows of the
//! metrics time series, the collisions, the snapshots (through a [`SchoolSink`]) and
//! the summary at the end. Swimmers are numbered from 1 (their position in the
//! initial group + 1) and keep their number when others are removed.

use cohesion_model::metrics::GroupMetrics;

use crate::error::Result;
use crate::simulate::ContactKind;

/// The state of a school run: enough to resume it (the CLI's checkpoint).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SchoolState {
    /// Time.
    pub t: f64,
    /// Flat state of the swimmers still in the run (`cohesion_model::pack`).
    pub state: Vec<f64>,
    /// The number (from 1) of each swimmer in `state`, in order.
    pub swimmers: Vec<usize>,
    /// Swimmers at the start of the run.
    pub initial_count: usize,
}

impl SchoolState {
    /// The start of a run from the flat state `x` of `dim`-dimensional swimmers.
    pub fn start(x: Vec<f64>, dim: usize) -> Self {
        let n = x.len() / (2 * dim);
        SchoolState {
            t: 0.0,
            state: x,
            swimmers: (1..=n).collect(),
            initial_count: n,
        }
    }
}

/// How a run begins.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Start {
    /// A new run at t = 0 from a flat state (`super::initial_group`): its first
    /// metrics row and snapshot are those of t = 0.
    Fresh(Vec<f64>),
    /// A run resumed from a checkpointed state.
    Resume(SchoolState),
}

/// One row of the metrics time series (`cohesion_model::metrics`).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MetricsRow {
    /// Time.
    pub t: f64,
    /// Swimmers left.
    pub alive: usize,
    /// Number of subgroups (connected components at the cohesion distance).
    pub subgroups: usize,
    /// Size of the largest subgroup.
    pub largest: usize,
    /// 1 − largest/N.
    pub diverged_fraction: f64,
    /// |Σ n| / N.
    pub polarisation: f64,
    /// |Σ r̂ × n| / N about the centroid.
    pub milling: f64,
    /// Subgroup sizes, largest first.
    pub sizes: Vec<usize>,
}

impl MetricsRow {
    /// The row of metrics `m` at time `t`.
    pub fn new(t: f64, m: &GroupMetrics) -> Self {
        MetricsRow {
            t,
            alive: m.labels.len(),
            subgroups: m.sizes.len(),
            largest: m.sizes.first().copied().unwrap_or(0),
            diverged_fraction: m.diverged_fraction,
            polarisation: m.polarisation,
            milling: m.milling,
            sizes: m.sizes.clone(),
        }
    }
}

/// A collision of two swimmers.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Collision {
    /// Time.
    pub t: f64,
    /// The two swimmers, numbered from 1.
    pub swimmers: [usize; 2],
    /// How they touch.
    pub contact: ContactKind,
    /// The limiting distance.
    pub distance: f64,
}

/// The final group metrics of a run.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FinalMetrics {
    /// Subgroup sizes, largest first.
    pub subgroups: Vec<usize>,
    /// 1 − largest/N.
    pub diverged_fraction: f64,
    /// |Σ n| / N.
    pub polarisation: f64,
    /// |Σ r̂ × n| / N.
    pub milling: f64,
}

/// The summary of a school run (the CLI's `summary.json`).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SchoolSummary {
    /// Swimmers at the start.
    pub swimmers: usize,
    /// Swimmers left.
    pub alive: usize,
    /// The time reached.
    pub t_final: f64,
    /// Why the run stopped before its end time, in words (`None`: it did not).
    pub stopped: Option<String>,
    /// The collision that stopped it.
    #[serde(default)]
    pub stopped_by: Option<Collision>,
    /// The final metrics.
    #[serde(rename = "final")]
    pub last: FinalMetrics,
}

/// The end of a school run: its summary, the final state and the subgroup (0 = the
/// largest) of each swimmer in it.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SchoolRun {
    /// Summary.
    pub summary: SchoolSummary,
    /// Final state.
    pub state: SchoolState,
    /// Subgroup of each swimmer of `state`.
    pub subgroups: Vec<usize>,
}

/// Where a school run puts its time series (a file writer, a notebook, a test).
/// An error of the sink ends the run with that error.
pub trait SchoolSink {
    /// A row of the metrics: at t = 0 of a fresh run and after each `metrics_dt`.
    fn metrics(&mut self, row: &MetricsRow) -> Result<()>;
    /// A collision (with `remove`, the pair is taken out after this call).
    fn collision(&mut self, collision: &Collision) -> Result<()>;
    /// A snapshot: the state and each swimmer's subgroup (0 = the largest). At t = 0
    /// of a fresh run, at every multiple of `snapshot_dt` and at the end time with
    /// `checkpoint` (the run can resume from `state`), and at a stopping collision
    /// without.
    fn snapshot(
        &mut self,
        state: &SchoolState,
        subgroups: &[usize],
        checkpoint: bool,
    ) -> Result<()>;
}

/// A sink that keeps everything in memory.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Recorder {
    /// The metrics rows.
    pub metrics: Vec<MetricsRow>,
    /// The collisions.
    pub collisions: Vec<Collision>,
    /// The snapshots with their subgroups and whether each is a checkpoint.
    pub snapshots: Vec<(SchoolState, Vec<usize>, bool)>,
}

impl SchoolSink for Recorder {
    fn metrics(&mut self, row: &MetricsRow) -> Result<()> {
        self.metrics.push(row.clone());
        Ok(())
    }
    fn collision(&mut self, collision: &Collision) -> Result<()> {
        self.collisions.push(collision.clone());
        Ok(())
    }
    fn snapshot(
        &mut self,
        state: &SchoolState,
        subgroups: &[usize],
        checkpoint: bool,
    ) -> Result<()> {
        self.snapshots
            .push((state.clone(), subgroups.to_vec(), checkpoint));
        Ok(())
    }
}
