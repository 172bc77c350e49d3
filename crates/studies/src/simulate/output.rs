//! The result of a simulation: the sampled trajectory, its events with their
//! physical details, and a serialisable summary.

use cohesion_analysis::{Termination, Trajectory};
use cohesion_model::reduce_planar;

use super::initial::Initial;
use super::options::Scheme;

/// What ended a run, or a located event.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EventKind {
    /// Two swimmers (or rings) touch.
    Collision,
    /// The group's diameter exceeds the divergence radius.
    Divergence,
}

/// How two swimmers touch.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ContactKind {
    /// Source or sink to source or sink.
    Charge,
    /// Segment to segment.
    Body,
    /// Vortex-ring core to core.
    Core,
}

impl ContactKind {
    /// The name (`"charge"`, `"body"`, `"core"`).
    pub fn as_str(self) -> &'static str {
        match self {
            ContactKind::Charge => "charge",
            ContactKind::Body => "body",
            ContactKind::Core => "core",
        }
    }

    /// The contact named by `cohesion_model::contact::Gap::what`.
    pub fn of_gap(what: &str) -> Self {
        if what == "body" {
            ContactKind::Body
        } else {
            ContactKind::Charge
        }
    }
}

impl std::fmt::Display for ContactKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// An event with the physical details a user needs.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SimEvent {
    /// Collision or divergence.
    pub kind: EventKind,
    /// Time of the event.
    pub t: f64,
    /// The swimmers involved (collision: the closest pair), numbered from 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub swimmers: Option<[usize; 2]>,
    /// Collision: how they touch; divergence: absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact: Option<ContactKind>,
    /// Collision: the contact distance; divergence: the group diameter.
    pub distance: f64,
}

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// It reached the end time.
    EndTime,
    /// A collision ended it.
    Collision,
    /// A divergence ended it.
    Divergence,
}

impl Outcome {
    /// The name (`"end_time"`, `"collision"`, `"divergence"`).
    pub fn as_str(self) -> &'static str {
        match self {
            Outcome::EndTime => "end_time",
            Outcome::Collision => "collision",
            Outcome::Divergence => "divergence",
        }
    }

    /// In words, for notes and captions ([`Outcome::as_str`] is the token of data
    /// files): "no collision or divergence by the end time", "collision",
    /// "divergence".
    pub fn describe(self) -> &'static str {
        match self {
            Outcome::EndTime => "no collision or divergence by the end time",
            Outcome::Collision => "collision",
            Outcome::Divergence => "divergence",
        }
    }
}

impl std::fmt::Display for Outcome {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The result of a simulation.
#[derive(Clone, Debug, PartialEq)]
pub struct SimOutput {
    /// The configuration simulated.
    pub initial: Initial,
    /// The integrator.
    pub integrator: Scheme,
    /// Sampled trajectory.
    pub traj: Trajectory,
    /// Events with details.
    pub events: Vec<SimEvent>,
    /// Largest | |n| − 1 | over the samples.
    pub unit_norm_error: f64,
}

impl SimOutput {
    /// How the run ended.
    pub fn outcome(&self) -> Outcome {
        match self.traj.termination {
            Termination::EndTime => Outcome::EndTime,
            Termination::Event(_) => match self.events.last().map(|e| e.kind) {
                Some(EventKind::Divergence) => Outcome::Divergence,
                _ => Outcome::Collision,
            },
        }
    }

    /// The reduced planar coordinates `[dx, dy, dtheta]` of every sample of a planar
    /// pair (none for other runs). Rings are integrated in space; a planar pair of
    /// them stays in its plane z = 0 (the mirror z → −z is a symmetry), so its
    /// reduction reads the x, y components.
    pub fn reduced_series(&self) -> Option<Vec<[f64; 3]>> {
        self.initial.reduced?;
        let reduce = match self.initial.dim {
            2 => reduce_planar::<2>,
            _ => reduce_planar::<3>,
        };
        Some(
            (0..self.traj.len())
                .map(|k| reduce(self.traj.state(k)))
                .collect(),
        )
    }
}
