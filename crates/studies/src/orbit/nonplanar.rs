//! Non-planar relative periodic orbits (paper §III.D).
//!
//! A motion that is periodic in the 4D reduced space returns after one period T to
//! its S¹-orbit: φ_T(x₀) = R_y(φ) x₀ in the lift. It is refined by
//! [`cohesion_analysis::shoot_relative`] from a guess built from the classifier's
//! section returns (period = time of k returns, shift φ by aligning the states'
//! components across swimmer 1's axis); its drift is a screw ([`super::screw`]).

use cohesion_analysis::{Floquet, IntegrateOptions, Sampling, ShootingOptions, integrate};
use cohesion_model::NonPlanarPair;
use cohesion_model::nonplanar::Invariants;

use super::options::RefineOptions;
use super::screw::{Screw, screw};
use crate::MotionClass;
use crate::classify::ClassifyOptions;
use crate::classify::nonplanar::{
    NonPlanarClassification, PaperParameters, SectionEv, classify_nonplanar, paper_state,
};
use crate::error::{Result, StudyError};

/// A refined non-planar relative periodic orbit.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NonPlanarOrbitReport {
    /// The guess in the paper's parameters.
    pub paper_parameters: PaperParameters,
    /// The classifier's verdict on the guess.
    pub guess_class: MotionClass,
    /// Section returns per period used for the guess.
    pub returns: usize,
    /// The orbit's point (body-frame lift (d, n)).
    #[serde(rename = "body_state")]
    pub state: [f64; 6],
    /// Its S¹-invariants (ρ, Δy, γ, det[d, n₁, n₂]).
    pub invariants: Invariants,
    /// Period T in the reduced space.
    pub period: f64,
    /// Shift φ (radians): φ_T(x₀) = R_y(φ) x₀.
    pub shift: f64,
    /// ‖φ_T(x₀) − R_y(φ) x₀‖.
    pub residual: f64,
    /// Newton iterations.
    pub newton_iterations: usize,
    /// ‖H‖ per iterate.
    pub residual_history: Vec<f64>,
    /// Floquet multipliers of the co-moving return map as [re, im] (6 in the lift:
    /// three are 1 by the flow, the S¹ and |n|).
    pub multipliers: Vec<[f64; 2]>,
    /// Floquet accuracy data.
    pub floquet: Floquet,
    /// The screw drift per period (three scales of motion), its fields at the top
    /// level of the report: `screw_angle` (radians), `screw_angle_deg`, `axis`,
    /// `pitch`, `helix_radius`, `periods_per_turn`, `translation`.
    #[serde(flatten)]
    pub screw: Screw,
    /// Integration tolerance.
    pub rtol: f64,
}

impl NonPlanarOrbitReport {
    /// One line: period, shift, residual and the screw.
    pub fn describe(&self) -> String {
        let sc = &self.screw;
        format!(
            "period {:.12}, shift {:.9} rad, residual {:.2e}; screw: {:.6}° per period about ({:.4}, {:.4}, {:.4}), pitch {:.6}, helix radius {:.4}, {:.3} periods per turn",
            self.period,
            self.shift,
            self.residual,
            sc.angle_deg,
            sc.axis[0],
            sc.axis[1],
            sc.axis[2],
            sc.pitch,
            sc.helix_radius,
            sc.periods_per_turn.unwrap_or(f64::INFINITY)
        )
    }
}

/// The section returns per period of a classified guess, or why there is no
/// relative periodic orbit to refine.
fn returns_of(p: &PaperParameters, c: &NonPlanarClassification) -> Result<usize> {
    let at = format!(
        "(Δx, Δy, Δz, Δα°, Δβ°) = ({}, {}, {}, {}, {})",
        p.dx, p.dy, p.dz, p.dalpha_deg, p.dbeta_deg
    );
    match (c.class, c.returns) {
        (_, Some(k)) => Ok(k),
        (MotionClass::QuasiPeriodic, _) => Err(StudyError::failed(
            "non-planar orbit refinement",
            format!(
                "{at} is quasi-periodic (a torus, rotation number {}): no relative periodic orbit to refine there",
                c.rotation_number
                    .map_or("unknown".into(), |r| format!("{r:.6}"))
            ),
        )),
        (class, _) => Err(StudyError::failed(
            "non-planar orbit refinement",
            format!(
                "{at} is {class} ({}): no periodic motion to refine",
                c.reason
            ),
        )),
    }
}

/// Refines the relative periodic orbit near the paper configuration `p`.
pub fn refine_nonplanar(p: PaperParameters, o: &RefineOptions) -> Result<NonPlanarOrbitReport> {
    o.validate()?;
    let rtol = o.rtol;
    let x0 = paper_state(p.into())?;
    let copts = ClassifyOptions {
        rtol: rtol.max(1e-12),
        ..Default::default()
    };
    let c = classify_nonplanar(x0, &copts)?;
    let k = returns_of(&p, &c)?;
    // The guess: the first section point and its k-th return.
    let mut s = super::shooting::stepper(copts.rtol)?;
    let horizon = c.period.unwrap_or(10.0) * (k as f64 + 3.0) + 50.0;
    let tr = integrate(
        &NonPlanarPair::IDENTICAL,
        &mut s,
        0.0,
        &x0,
        horizon,
        &[&SectionEv],
        IntegrateOptions {
            max_steps: 50_000_000,
            sampling: Sampling::Ends,
        },
    )?;
    let missing = |why: &str| StudyError::failed("non-planar orbit refinement", why);
    let a = tr
        .events
        .first()
        .ok_or_else(|| missing("no return to the section"))?;
    let b = tr
        .events
        .get(k)
        .ok_or_else(|| missing("too few returns to the section"))?;
    let (xa, xb) = (&a.state, &b.state);
    // R_y(φ) maps (x, z) to (x cos φ + z sin φ, −x sin φ + z cos φ): align d⊥ and n⊥.
    let (mut num, mut den) = (0.0, 0.0);
    for (i, j) in [(0, 2), (3, 5)] {
        num += xa[j] * xb[i] - xa[i] * xb[j];
        den += xa[i] * xb[i] + xa[j] * xb[j];
    }
    let phi = num.atan2(den);
    let shooting = ShootingOptions {
        rtol,
        tol: 1e-10,
        max_iter: 30,
        fixed: [None; 4],
    };
    let orbit =
        cohesion_analysis::shoot_relative(&NonPlanarPair::IDENTICAL, xa, b.t - a.t, phi, shooting)
            .map_err(|e| StudyError::failed("refining the relative periodic orbit", e))?;
    let x: [f64; 6] = orbit
        .x0
        .clone()
        .try_into()
        .map_err(|_| missing("not six components"))?;
    let screw = screw(x, orbit.period, orbit.shift, rtol)?;
    Ok(NonPlanarOrbitReport {
        paper_parameters: p,
        guess_class: c.class,
        returns: k,
        state: x,
        invariants: Invariants::of(&x),
        period: orbit.period,
        shift: orbit.shift,
        residual: orbit.residual,
        newton_iterations: orbit.iterations,
        residual_history: orbit.residual_history.clone(),
        multipliers: orbit.floquet.multipliers.clone(),
        floquet: orbit.floquet.clone(),
        screw,
        rtol,
    })
}
