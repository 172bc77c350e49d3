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

mod bounded;
mod classification;
mod events;
mod paper;

pub use classification::{
    CIRCLE_ROUGHNESS, DRIFT_TOL, NonPlanarClassification, PERIODIC_TOL, TORUS_TURNS,
};
pub use events::{CollisionEv, SectionEv, extended, lab_trajectory, pair_frame};
pub use paper::{PaperParameters, paper_state, planar_of};

use cohesion_analysis::{
    EventRecord, IntegrateOptions, Sampling, Termination, integrate_to_singularity,
};
use cohesion_model::{Contact, Kernel3d, NonPlanarPair, ReconstructedNonPlanar};

use super::planar::{DivergenceEv, classify};
use crate::error::{Result, StudyError};
use crate::{ClassifyOptions, MotionClass};

/// Classifies the body-frame state `x0` (see the module documentation).
pub fn classify_nonplanar(x0: [f64; 6], o: &ClassifyOptions) -> Result<NonPlanarClassification> {
    if let Some(v) = x0.iter().find(|v| !v.is_finite()) {
        return Err(StudyError::invalid("state", v, "finite"));
    }
    let contact = Contact::new(o.charge_contact, o.body_contact)?;
    if events::gap(&contact, &x0) <= 0.0 {
        return Ok(NonPlanarClassification::new(
            MotionClass::Overlap,
            "the swimmers touch or overlap at the start".into(),
        ));
    }
    if let Some(q) = planar_of(&x0) {
        let c = classify::<Kernel3d>(q, o)?;
        let mut out = NonPlanarClassification::new(
            c.class,
            format!(
                "planar configuration, reduced to (Δx, Δy, Δθ) = ({:.6}, {:.6}, {:.6}): {}",
                q[0], q[1], q[2], c.reason
            ),
        );
        out.planar = true;
        out.t_event = c.t_event;
        out.period = c.period;
        out.evaluations = c.evaluations;
        return Ok(out);
    }
    let f0 = NonPlanarPair::IDENTICAL.field(&x0);
    if f0.iter().map(|v| v * v).sum::<f64>().sqrt() <= o.equilibrium_tol {
        return Ok(NonPlanarClassification::new(
            MotionClass::Following,
            "a relative equilibrium".into(),
        ));
    }
    let sep0 = (x0[0] * x0[0] + x0[1] * x0[1] + x0[2] * x0[2]).sqrt();
    let radius = o.divergence_radius.max(o.divergence_factor * sep0);
    integrate_sections(x0, contact, radius, o)
}

/// Integrates the S¹-lift with the reconstruction in chunks (100, then doubling) so
/// that a motion proven periodic stops early; a chunk restarts the integrator from the
/// last state (its events and times continue). Collision, divergence, or the reading
/// of the section points ([`bounded::classify`]).
fn integrate_sections(
    x0: [f64; 6],
    contact: Contact,
    radius: f64,
    o: &ClassifyOptions,
) -> Result<NonPlanarClassification> {
    let (ev_col, ev_far) = (CollisionEv(contact), DivergenceEv(radius, 3));
    let mut state = extended(x0).to_vec();
    let (mut t, mut chunk) = (0.0, 100.0f64);
    let mut sections: Vec<EventRecord> = Vec::new();
    let mut evaluations = 0;
    let mut out = loop {
        let t_end = (t + chunk).min(o.t_max);
        let mut s = crate::classify::options::solver::<18>(o.rtol)?;
        // A contact closer than the integrator resolves is the collision (event 0).
        let tr = integrate_to_singularity(
            &ReconstructedNonPlanar::IDENTICAL,
            &mut s,
            (t, &state),
            t_end,
            &[&ev_col, &ev_far, &SectionEv],
            IntegrateOptions {
                max_steps: 50_000_000,
                sampling: Sampling::Ends,
            },
            0,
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
                let refs: Vec<&EventRecord> = sections.iter().collect();
                let c = bounded::classify(&refs);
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
