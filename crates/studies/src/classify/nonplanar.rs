//! Non-planar pairs of 3D swimmers: classification in the reduced space, the paper's
//! parameters, and the section data behind the frequencies.
//!
//! Configurations are given in the paper's convention (§III.D, Fig. 15): swimmer 1 at
//! the origin along +x, swimmer 2's centre at (Δx, Δy, Δz) and
//! n₂ = R_z(Δα) R_y(Δβ) n₁, angles in degrees. They are reduced to the body frame of
//! [`cohesion_model::nonplanar`] (swimmer 1 along +y there): d = (−Δy, Δx, Δz).
//!
//! # Classification
//! * `overlap` at the start, `following` at a relative equilibrium, and a planar
//!   configuration (both axes and both centres in one plane: an invariant subspace)
//!   is handed to the planar classifier, whose classes it keeps.
//! * Otherwise the S¹-lift and the reconstruction are integrated (DOP853) with the
//!   events `collision`, `divergence` (as in the planar classifier) and the section
//!   Σ = {local maxima of the separation |d|}, recorded without stopping, to `t_max`
//!   (in chunks of 100, 200, 400, … time units, stopping early once the motion is
//!   proven periodic).
//! * A bounded motion is read off its section points Pₖ, taken in the S¹-invariants
//!   (ρ, Δy, γ, det[d, n₁, n₂]) of the 4D reduced space: `relative-periodic` when Pₖ
//!   repeats after one return to [`PERIODIC_TOL`] (a relative periodic orbit of the
//!   reduced space), `complex-relative-periodic` after k = 2..8 returns;
//!   `quasi-periodic` when the points lie on a smooth invariant circle of the return
//!   map (a 2-torus of the reduced flow; `cohesion_analysis::torus`) around which
//!   they make at least [`TORUS_TURNS`] turns, with frequencies ω₁ = 2π/⟨return time⟩
//!   and ω₂ = ρ ω₁ (ρ the rotation number); periodic again when the point repeats
//!   only to [`DRIFT_TOL`] (drift along a neutral family at the integration error,
//!   said in the reason); `bounded` for anything else (irregular, or not resolved by
//!   `t_max`).
//! * The lab frame adds the third scale: the rotation of the pair's frame ([`pair_frame`]),
//!   reported as the mean rotation angle per return and per unit time (for a relative
//!   periodic orbit with one return, the screw angle of `cohesion orbit`).

use cohesion_analysis::{Dop853, IntegrateOptions, Sampling, Termination, integrate, torus};
use cohesion_model::nalgebra::{Matrix3, Rotation3, Vector3};
use cohesion_model::nonplanar::{Invariants, body_state, rotate_about_axis};
use cohesion_model::{
    Contact, Direction, EventFunction, Kernel3d, NonPlanarPair, ReconstructedNonPlanar,
    nonplanar_pair,
};

use super::planar::{DivergenceEv, classify};
use super::{ClassifyOptions, MotionClass};
use crate::error::{Result, StudyError};

/// The paper's parameters of a non-planar configuration (§III.D, Fig. 15): swimmer
/// 1 at the origin along +x, swimmer 2's centre at (Δx, Δy, Δz) and
/// n₂ = R_z(Δα) R_y(Δβ) n₁, the angles in degrees as the paper states them. The one
/// shape of `paper_parameters` in every output.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PaperParameters {
    /// Swimmer 2's centre, x.
    pub dx: f64,
    /// Swimmer 2's centre, y.
    pub dy: f64,
    /// Swimmer 2's centre, z.
    pub dz: f64,
    /// Rotation of n₂ about z, degrees.
    pub dalpha_deg: f64,
    /// Rotation of n₂ about y, degrees.
    pub dbeta_deg: f64,
}

impl From<[f64; 5]> for PaperParameters {
    fn from(p: [f64; 5]) -> Self {
        PaperParameters {
            dx: p[0],
            dy: p[1],
            dz: p[2],
            dalpha_deg: p[3],
            dbeta_deg: p[4],
        }
    }
}

impl From<PaperParameters> for [f64; 5] {
    fn from(p: PaperParameters) -> Self {
        [p.dx, p.dy, p.dz, p.dalpha_deg, p.dbeta_deg]
    }
}

/// The body-frame state of the paper's non-planar configuration
/// (Δx, Δy, Δz, Δα°, Δβ°).
pub fn paper_state(p: [f64; 5]) -> Result<[f64; 6]> {
    for (name, v) in ["dx", "dy", "dz", "dalpha_deg", "dbeta_deg"]
        .into_iter()
        .zip(p)
    {
        crate::error::finite(name, v)?;
    }
    let s = nonplanar_pair(p[0], p[1], p[2], p[3], p[4])?;
    Ok(body_state(
        &s[0].centre,
        &s[0].orientation,
        &s[1].centre,
        &s[1].orientation,
    ))
}

/// The planar reduced state (Δx, Δy, Δθ) of a body-frame state whose configuration is
/// planar (d⊥ ∥ n⊥ in the plane normal to swimmer 1's axis), or `None`.
pub fn planar_of(x: &[f64; 6]) -> Option<[f64; 3]> {
    let (dx, dz, nx, nz) = (x[0], x[2], x[3], x[5]);
    let scale = 1.0 + dx.hypot(dz) * nx.hypot(nz);
    if (dz * nx - dx * nz).abs() > 1e-13 * scale {
        return None;
    }
    // Rotate about the axis so that the larger of d⊥, n⊥ lies in the xy-plane.
    let (ux, uz) = if dx.hypot(dz) >= nx.hypot(nz) {
        (dx, dz)
    } else {
        (nx, nz)
    };
    let phi = if ux == 0.0 && uz == 0.0 {
        0.0
    } else {
        // R_y(φ) maps (x, z) to (x cos φ + z sin φ, −x sin φ + z cos φ).
        uz.atan2(ux)
    };
    let y = rotate_about_axis(x, phi);
    Some([y[0], y[1], (-y[3]).atan2(y[4])])
}

/// The contact function of the body-frame state: positive apart, zero at contact.
fn gap(contact: &Contact, x: &[f64]) -> f64 {
    let n = Vector3::new(x[3], x[4], x[5]).normalize();
    let lab = [
        0.0, 0.0, 0.0, 0.0, 1.0, 0.0, x[0], x[1], x[2], n.x, n.y, n.z,
    ];
    contact.gap::<3>(&lab).value
}

/// Collision of the non-planar pair: the contact function of the body-frame state.
pub struct CollisionEv(pub Contact);
impl EventFunction for CollisionEv {
    fn name(&self) -> &str {
        "collision"
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        gap(&self.0, x)
    }
    fn direction(&self) -> Direction {
        Direction::Decreasing
    }
}

/// Σ: d·ḋ = 0 with |d| at a maximum.
pub struct SectionEv;
impl EventFunction for SectionEv {
    fn name(&self) -> &str {
        "max separation"
    }
    fn terminal(&self) -> bool {
        false
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        let f = NonPlanarPair.field(&x[..6]);
        x[0] * f[0] + x[1] * f[1] + x[2] * f[2]
    }
    fn direction(&self) -> Direction {
        Direction::Decreasing
    }
}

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
    fn new(class: MotionClass, reason: String) -> Self {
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

/// Roughness below which section points count as an invariant circle.
pub const CIRCLE_ROUGHNESS: f64 = 60.0;
/// The section point repeats to this (relative to 1 + the largest separation): periodic.
pub const PERIODIC_TOL: f64 = 1e-6;
/// Turns the section points must make around their circle to count as a torus.
pub const TORUS_TURNS: f64 = 2.0;
/// A repeat to this (relative) without a torus is a periodic orbit drifting along its
/// family at the integration error (reversible families are neutral, so the error
/// accumulates there: tightening the tolerance turns such cases into strict repeats).
pub const DRIFT_TOL: f64 = 1e-4;

/// Classifies the body-frame state `x0` (see the module documentation).
pub fn classify_nonplanar(x0: [f64; 6], o: &ClassifyOptions) -> Result<NonPlanarClassification> {
    if let Some(v) = x0.iter().find(|v| !v.is_finite()) {
        return Err(StudyError::invalid("state", v, "finite"));
    }
    let contact = Contact::new(o.charge_contact, o.body_contact)?;
    if gap(&contact, &x0) <= 0.0 {
        return Ok(NonPlanarClassification::new(
            MotionClass::Overlap,
            "the swimmers touch or overlap at the start".into(),
        ));
    }
    if let Some(q) = planar_of(&x0) {
        let c = classify::<Kernel3d>(q, o)?;
        let mut out = NonPlanarClassification::new(
            c.class,
            format!("planar configuration, reduced to {q:?}: {}", c.reason),
        );
        out.planar = true;
        out.t_event = c.t_event;
        out.period = c.period;
        out.evaluations = c.evaluations;
        return Ok(out);
    }
    let f0 = NonPlanarPair.field(&x0);
    if f0.iter().map(|v| v * v).sum::<f64>().sqrt() <= o.equilibrium_tol {
        return Ok(NonPlanarClassification::new(
            MotionClass::Following,
            "a relative equilibrium".into(),
        ));
    }
    let sep0 = (x0[0] * x0[0] + x0[1] * x0[1] + x0[2] * x0[2]).sqrt();
    let radius = o.divergence_radius.max(o.divergence_factor * sep0);
    let (ev_col, ev_far) = (CollisionEv(contact), DivergenceEv(radius, 3));
    // Integrate in chunks (100, then doubling) so that a motion proven periodic stops
    // early; a chunk restarts the integrator from the last state (its events and
    // times continue).
    let mut state = extended(x0).to_vec();
    let (mut t, mut chunk) = (0.0, 100.0f64);
    let mut sections: Vec<cohesion_analysis::EventRecord> = Vec::new();
    let mut evaluations = 0;
    let mut out = loop {
        let t_end = (t + chunk).min(o.t_max);
        let mut s = Dop853::with_tolerances(o.rtol, o.rtol * 1e-2)?;
        let tr = integrate(
            &ReconstructedNonPlanar,
            &mut s,
            t,
            &state,
            t_end,
            &[&ev_col, &ev_far, &SectionEv],
            IntegrateOptions {
                max_steps: 50_000_000,
                sampling: Sampling::Ends,
            },
        )?;
        evaluations += tr.stats.evaluations;
        sections.extend(tr.events.iter().filter(|e| e.index == 2).cloned());
        match tr.termination {
            Termination::Event(0) => {
                let mut c =
                    NonPlanarClassification::new(MotionClass::Collision, "the bodies touch".into());
                c.t_event = Some(tr.t_final());
                break c;
            }
            Termination::Event(_) => {
                let mut c = NonPlanarClassification::new(
                    MotionClass::Divergence,
                    format!("the separation passed {radius} and grows"),
                );
                c.t_event = Some(tr.t_final());
                break c;
            }
            Termination::EndTime => {
                let refs: Vec<&cohesion_analysis::EventRecord> = sections.iter().collect();
                let c = bounded(&refs);
                if t_end >= o.t_max || c.returns.is_some() {
                    break c;
                }
            }
        }
        state = tr.final_state().to_vec();
        t = t_end;
        chunk *= 2.0;
    };
    out.evaluations = evaluations;
    out.section_points = sections.len();
    Ok(out)
}

/// The lab frame of the pair in an extended state: columns swimmer 1's axis, the unit
/// direction of swimmer 2's centre across that axis, and their cross product.
pub fn pair_frame(e: &[f64]) -> Matrix3<f64> {
    let r = Matrix3::from_column_slice(&e[6..15]);
    let a = r.column(1).into_owned();
    let across = r * Vector3::new(e[0], 0.0, e[2]);
    let b = across
        .try_normalize(1e-300)
        .unwrap_or_else(|| r.column(0).into_owned());
    Matrix3::from_columns(&[a, b, a.cross(&b)])
}

/// The extended state (body state, identity frame, origin) of `x0`.
pub fn extended(x0: [f64; 6]) -> [f64; 18] {
    let mut ext = [0.0; 18];
    ext[..6].copy_from_slice(&x0);
    ext[6] = 1.0;
    ext[10] = 1.0;
    ext[14] = 1.0;
    ext
}

fn bounded(sections: &[&cohesion_analysis::EventRecord]) -> NonPlanarClassification {
    let n = sections.len();
    if n < 12 {
        return NonPlanarClassification::new(
            MotionClass::Bounded,
            format!("bounded up to t_max with only {n} returns to the section"),
        );
    }
    let pts: Vec<[f64; 4]> = sections
        .iter()
        .map(|e| Invariants::of(&e.state[..6]).to_array())
        .collect();
    let seps: Vec<f64> = sections
        .iter()
        .map(|e| (e.state[0].powi(2) + e.state[1].powi(2) + e.state[2].powi(2)).sqrt())
        .collect();
    let range = [
        seps.iter().copied().fold(f64::INFINITY, f64::min),
        seps.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    ];
    let times: Vec<f64> = sections.iter().map(|e| e.t).collect();
    // Lab rotation of swimmer 1's frame between consecutive returns.
    // The pair's frame (swimmer 1's axis, the direction of swimmer 2's centre across
    // it, their cross product) in the lab: independent of the S¹ gauge of the body
    // frame, so for a relative periodic orbit its rotation per period is the screw's.
    let frames: Vec<Matrix3<f64>> = sections.iter().map(|e| pair_frame(&e.state)).collect();
    let angles: Vec<f64> = frames
        .windows(2)
        .map(|w| Rotation3::from_matrix_unchecked(w[1] * w[0].transpose()).angle())
        .collect();
    let per_return = angles.iter().sum::<f64>() / angles.len() as f64;
    let rate = angles.iter().sum::<f64>() / (times[n - 1] - times[0]);
    let dist = |a: &[f64; 4], b: &[f64; 4]| {
        a.iter()
            .zip(b)
            .map(|(p, q)| (p - q).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let scale = 1.0 + range[1];
    let tail = 10.min(n / 2);
    // err[k − 1]: the largest |P_i − P_{i+k}| over the last `tail` returns.
    let errs: Vec<(usize, f64)> = (1..=8usize)
        .take_while(|&k| n >= k + tail)
        .map(|k| {
            let e = (n - tail - k..n - k)
                .map(|i| dist(&pts[i], &pts[i + k]))
                .fold(0.0, f64::max);
            (k, e)
        })
        .collect();
    let periodic = |k: usize, err: f64, note: &str| {
        let m = (tail / k).max(1);
        let period = (times[n - 1] - times[n - 1 - k * m]) / m as f64;
        let mut r = NonPlanarClassification::new(
            if k == 1 {
                MotionClass::RelativePeriodic
            } else {
                MotionClass::ComplexRelativePeriodic
            },
            format!(
                "the section point repeats after {k} return(s) to {err:.1e}{note}: a relative periodic orbit of the reduced space"
            ),
        );
        r.returns = Some(k);
        r.period = Some(period);
        r.frequencies = vec![std::f64::consts::TAU / period];
        r
    };
    let strict = errs.iter().find(|(_, e)| *e < PERIODIC_TOL * scale);
    let mut c = if let Some(&(k, e)) = strict {
        periodic(k, e, "")
    } else {
        let v: Vec<Vec<f64>> = pts.iter().map(|p| p.to_vec()).collect();
        let mean_return = (times[n - 1] - times[0]) / (n - 1) as f64;
        let w1 = std::f64::consts::TAU / mean_return;
        let fit = torus::circle_fit(&v);
        let loose = errs
            .iter()
            .copied()
            .filter(|(_, e)| *e < DRIFT_TOL * scale)
            .min_by(|a, b| a.1.total_cmp(&b.1));
        match (fit, loose) {
            (Some(f), _)
                if n >= 30
                    && f.roughness < CIRCLE_ROUGHNESS
                    && f.rotation_number * n as f64 >= TORUS_TURNS =>
            {
                let mut r = NonPlanarClassification::new(
                    MotionClass::QuasiPeriodic,
                    format!(
                        "the section points lie on an invariant circle (roughness {:.1}, rotation number {:.6}, {:.1} turns): a 2-torus of the reduced flow",
                        f.roughness,
                        f.rotation_number,
                        f.rotation_number * n as f64
                    ),
                );
                r.frequencies = vec![w1, f.rotation_number * w1];
                r.rotation_number = Some(f.rotation_number);
                r.roughness = Some(f.roughness);
                r
            }
            (_, Some((k, e))) => periodic(
                k,
                e,
                " (a slow drift along the family at the integration tolerance; a smaller rtol sharpens it)",
            ),
            (fit, None) => {
                let mut r = NonPlanarClassification::new(
                    MotionClass::Bounded,
                    format!(
                        "bounded, neither periodic nor on a smooth invariant circle after {n} returns"
                    ),
                );
                r.frequencies = vec![w1];
                r.roughness = fit.map(|f| f.roughness);
                r
            }
        }
    };
    c.lab_rotation_per_return = Some(per_return);
    c.lab_rotation_rate = Some(rate);
    c.separation_range = Some(range);
    c
}

/// The lab-frame motion of a body-frame state: the extended trajectory sampled every
/// `dt` to `t_end` (stopping at collision or divergence beyond `radius`).
pub fn lab_trajectory(
    x0: [f64; 6],
    t_end: f64,
    dt: f64,
    rtol: f64,
) -> Result<cohesion_analysis::Trajectory> {
    let ev_col = CollisionEv(Contact::default());
    let mut s = Dop853::with_tolerances(rtol, rtol * 1e-2)?;
    Ok(integrate(
        &ReconstructedNonPlanar,
        &mut s,
        0.0,
        &extended(x0),
        t_end,
        &[&ev_col],
        IntegrateOptions {
            max_steps: 50_000_000,
            sampling: Sampling::Every(dt),
        },
    )?)
}
