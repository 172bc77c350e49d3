//! A non-planar classification with its evidence, and the thresholds that read it.

use crate::MotionClass;

/// A non-planar classification with its evidence.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NonPlanarClassification {
    /// The class.
    pub class: MotionClass,
    /// Whether the configuration is planar (then the planar classifier decided).
    pub planar: bool,
    /// Time of the collision or divergence event.
    pub t_event: Option<f64>,
    /// Returns to the section after which the section point repeats.
    pub returns: Option<usize>,
    /// Period of the reduced motion (relative periodic orbits).
    pub period: Option<f64>,
    /// Frequencies of the reduced motion: ω₁ (and ω₂ on a torus).
    pub frequencies: Vec<f64>,
    /// Rotation number of the return map on its invariant circle.
    pub rotation_number: Option<f64>,
    /// Roughness of the invariant-circle fit (O(1) on a smooth circle).
    pub roughness: Option<f64>,
    /// Mean rotation angle of swimmer 1's frame between returns, radians.
    pub lab_rotation_per_return: Option<f64>,
    /// Mean rotation rate of swimmer 1's frame, rad per unit time.
    pub lab_rotation_rate: Option<f64>,
    /// Number of section points.
    pub section_points: usize,
    /// Range of the separation |d| over the section points.
    pub separation_range: Option<[f64; 2]>,
    /// Field evaluations spent.
    pub evaluations: usize,
    /// A sentence saying why.
    pub reason: String,
}

impl NonPlanarClassification {
    pub(super) fn new(class: MotionClass, reason: String) -> Self {
        NonPlanarClassification {
            class,
            planar: false,
            t_event: None,
            returns: None,
            period: None,
            frequencies: Vec::new(),
            rotation_number: None,
            roughness: None,
            lab_rotation_per_return: None,
            lab_rotation_rate: None,
            section_points: 0,
            separation_range: None,
            evaluations: 0,
            reason,
        }
    }
}

/// Roughness below which section points count as an invariant circle (the threshold
/// of `cohesion_analysis::torus`, tested from both sides there).
pub const CIRCLE_ROUGHNESS: f64 = cohesion_analysis::torus::CIRCLE_ROUGHNESS;
/// The section point repeats to this (relative to 1 + the largest separation): periodic.
pub const PERIODIC_TOL: f64 = 1e-6;
/// Turns the section points must make around their circle to count as a torus.
pub const TORUS_TURNS: f64 = 2.0;
/// A repeat to this (relative) without a torus is a periodic orbit drifting along its
/// family at the integration error (reversible families are neutral, so the error
/// accumulates there: tightening the tolerance turns such cases into strict repeats).
pub const DRIFT_TOL: f64 = 1e-4;
