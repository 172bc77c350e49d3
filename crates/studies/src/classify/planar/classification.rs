//! A planar classification with its evidence.

use crate::MotionClass;

/// A classification with its evidence.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Classification {
    /// The class.
    pub class: MotionClass,
    /// Time of the deciding event: collision, divergence, the second crossing of
    /// Fix(R), or convergence to an equilibrium.
    pub t_event: Option<f64>,
    /// Period of the relative periodic orbit.
    pub period: Option<f64>,
    /// Times of the crossings of Fix(R) used as proof of periodicity.
    pub crossings: Vec<f64>,
    /// Heading change of each swimmer over one period, in turns (winding numbers).
    pub windings: Option<[f64; 2]>,
    /// Heading change per period, wrapped to (−π, π]: 0 for braids.
    pub rotation: Option<f64>,
    /// Displacement of swimmer 1 over one period (lab frame, in its initial body frame).
    pub translation: Option<[f64; 2]>,
    /// Self-intersections of each swimmer's path over two periods.
    pub self_intersections: Option<[usize; 2]>,
    /// Sign changes of dθ/dt of each swimmer over one period.
    pub heading_reversals: Option<[usize; 2]>,
    /// Crossings of one swimmer's path with the other's over two periods.
    pub mutual_crossings: Option<usize>,
    /// |F(q₀)|.
    pub residual: f64,
    /// Right-hand-side evaluations spent (reduced and reconstruction fields).
    pub evaluations: usize,
    /// A one-line explanation.
    pub reason: String,
    /// Unequal swimmers: the limit cycle (or the periodic point of the return map)
    /// that the motion converges to, by which its periodicity was decided (absent for
    /// identical swimmers, whose proof is by reversibility).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cycle: Option<Cycle>,
}

/// The periodic orbit that a motion of unequal swimmers converges to, read off the
/// section Σ of the local maxima of the separation (module `cycles`).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Cycle {
    /// The last section point (Δx, Δy, Δθ): on the cycle to `repeat`; the evidence
    /// (lab-frame motion over a period) starts here, at time `t_event`.
    pub point: [f64; 3],
    /// Returns to Σ per period (1: a fixed point of the return map).
    pub returns: usize,
    /// The largest |P_i − P_{i+k}| over the last returns (k = `returns`), in
    /// (Δx, Δy, cos Δθ, sin Δθ).
    pub repeat: f64,
    /// The ratio of successive |P_{i+k} − P_i| before convergence: the leading
    /// multiplier of the k-th return map (below 1: attracting), where measurable.
    pub contraction: Option<f64>,
    /// Section points recorded.
    pub section_points: usize,
}

impl Classification {
    pub(super) fn simple(
        class: MotionClass,
        t_event: Option<f64>,
        residual: f64,
        reason: String,
    ) -> Self {
        Classification {
            class,
            t_event,
            period: None,
            crossings: Vec::new(),
            windings: None,
            rotation: None,
            translation: None,
            self_intersections: None,
            heading_reversals: None,
            mutual_crossings: None,
            residual,
            evaluations: 0,
            reason,
            cycle: None,
        }
    }
}
