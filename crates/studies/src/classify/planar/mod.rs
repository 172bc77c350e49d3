//! The motion classifier of a planar pair (paper §III): `collision`, `divergence`,
//! `following`, `braid`, `complex-braid`, `orbit`, `complex-orbit`, `overlap` (the
//! configuration starts in contact) or `undetermined`.
//!
//! # Criteria (thresholds are [`ClassifyOptions`], documented in `docs/classifier.md`)
//! 1. **overlap**: the start is in contact (`Contact`), no motion is computed.
//! 2. **following**: |F(q₀)| ≤ `equilibrium_tol` (a relative equilibrium: the co-linear
//!    line or the Δθ = 0 locus). On the invariant line Δx = 0, Δθ = π (fixed by the
//!    mirror) the motion is one-dimensional and is integrated as such; converging to
//!    the facing equilibrium (|F| ≤ `equilibrium_tol`) is `following`.
//! 3. The reduced field is integrated (DOP853) with three events: **collision**
//!    (contact), **divergence** (separation above max(`divergence_radius`,
//!    `divergence_factor` · |d₀|) and growing) and crossings of the fixed set
//!    of the reversors' fixed sets (below).
//! 4. **Periodicity by reversibility**: an orbit meeting the fixed set of a reversor
//!    twice, at t_a and t_b, is a symmetric periodic orbit of period
//!    T = 2(t_b − t_a) (t_a = 0 when q₀ lies on it). Two reversors have
//!    two-dimensional fixed sets: R = E∘T (Δθ ∈ 2πℤ) and M∘R
//!    (Δx cos(Δθ/2) + Δy sin(Δθ/2) = 0); braids are R-symmetric, the rotating orbits
//!    of the Δθ ≠ 0 slices M∘R-symmetric. This is a proof, up to the integration
//!    tolerance, not a guess.
//! 5. For a periodic orbit, the lab-frame motion over [0, 2T] is reconstructed
//!    (`ReconstructedPair`): the heading change per period φ decides translating
//!    (|φ mod 2π| ≤ `rotation_tol`: **braid**) from rotating (**orbit**); a braid
//!    whose swimmer path intersects itself is a **complex-braid**; an orbit in which
//!    dθ/dt changes sign for each swimmer is a **complex-orbit**.
//! 6. Anything else within `t_max` is **undetermined**.
//!
//! # Unequal swimmers
//! For swimmers of different speeds or lengths (`PlanarPair::with_parameters`) the
//! exchange is not a symmetry and R, M∘R are not reversors ([`reversible`] checks the
//! identity F(Rq) = −DR F(q)); `ClassifyOptions::pair` other than identical (which
//! must describe the model) selects the section method. Criteria 3–4 are replaced by the
//! Poincaré section of the maxima of the separation (`cycles.rs`): convergence of the
//! section points to a periodic point of the return map (a limit cycle), or
//! `quasi-periodic` / `undetermined` at `t_max`; criteria 1, 2, 5 are unchanged.

mod classification;
mod cycles;
mod events;
mod evidence;
mod line;
mod returns;
pub mod reversible;
mod sections;

pub use classification::{Classification, Cycle};
pub use cycles::EQUILIBRIUM_SECTION;
pub use events::{CollisionEv, DivergenceEv};
pub use sections::CONFIRM;

use crate::error::Result;
use crate::{ClassifyOptions, MotionClass};
use cohesion_model::pair::wrap_angle;
use cohesion_model::{Contact, Kernel, PairModel, PlanarPair};

/// Classifies the motion from the reduced planar state `q0` for kernel `K`.
pub fn classify<K: Kernel>(q0: [f64; 3], o: &ClassifyOptions) -> Result<Classification> {
    classify_pair(&PlanarPair::<K>::new(), q0, o)
}

/// Classifies the motion from `q0` for any pair model (source–sink or vortex ring).
///
/// ```
/// use cohesion_model::{Kernel3d, PlanarPair};
/// use cohesion_studies::classify::{ClassifyOptions, MotionClass, classify_pair};
/// // The paper's Fig. 8c start: a braid, with its period as evidence.
/// let c = classify_pair(&PlanarPair::<Kernel3d>::new(), [1.0, 1.0, 0.0], &ClassifyOptions::default())?;
/// assert_eq!(c.class, MotionClass::Braid);
/// assert!(c.period.unwrap() > 0.0);
/// # Ok::<(), cohesion_studies::StudyError>(())
/// ```
pub fn classify_pair<P: PairModel>(
    model: &P,
    q0: [f64; 3],
    o: &ClassifyOptions,
) -> Result<Classification> {
    for (name, v) in [("dx", q0[0]), ("dy", q0[1]), ("dtheta", q0[2])] {
        crate::error::finite(name, v)?;
    }
    let contact = Contact::new(o.charge_contact, o.body_contact)?;
    let field = *model;
    let f0 = field.field(&q0);
    let residual = f0.iter().map(|v| v * v).sum::<f64>().sqrt();
    let g0 = field.gap(&contact, &q0);
    if g0 <= 0.0 {
        return Ok(Classification::simple(
            MotionClass::Overlap,
            None,
            residual,
            "the swimmers are in contact at the start".into(),
        ));
    }
    if residual <= o.equilibrium_tol {
        return Ok(Classification::simple(
            MotionClass::Following,
            Some(0.0),
            residual,
            "a relative equilibrium".into(),
        ));
    }
    let radius = o
        .divergence_radius
        .max(o.divergence_factor * q0[0].hypot(q0[1]));
    // The invariant line Δx = 0, Δθ = π (the mirror's fixed set): one-dimensional motion.
    if q0[0] == 0.0 && wrap_angle(q0[2]).abs() == std::f64::consts::PI {
        return line::classify(field, contact, q0[1], radius, residual, o);
    }
    // Unequal swimmers (`o.pair`, which must describe the model): no reversor, the
    // section method (`cycles.rs`); `reversible` checks the premise.
    if !o.pair.is_identical() {
        return cycles::classify(field, contact, q0, radius, residual, o);
    }
    let (crossings, evals) = match returns::two_returns(field, contact, q0, radius, residual, o)? {
        returns::Outcome::Decided(c) => return Ok(*c),
        returns::Outcome::Periodic {
            crossings,
            evaluations,
        } => (crossings, evaluations),
    };
    let period = 2.0 * (crossings[1] - crossings[0]);
    let why = "two returns to a reversor's fixed set";
    let mut c = evidence::evidence(field, q0, period, crossings, residual, why, o)?;
    c.evaluations += evals;
    // The paper's name for the rings' braid-like motion whose paths do not cross
    // (§III.E): `oscillatory`.
    if field.name() == "ring" && c.class == MotionClass::Braid && c.mutual_crossings == Some(0) {
        c.class = MotionClass::Oscillatory;
        c.reason = "periodic (two returns to a reversor's fixed set), translating, the paths do not cross (oscillatory)".into();
    }
    Ok(c)
}

/// The class of a known relative periodic orbit through `q0` of period `period`
/// (a refined limit cycle of unequal swimmers, say): the classifier's lab-frame
/// evidence over the period and its image under the drift (`evidence.rs`).
pub fn classify_periodic<P: PairModel>(
    model: &P,
    q0: [f64; 3],
    period: f64,
    o: &ClassifyOptions,
) -> Result<Classification> {
    crate::error::positive("period", period)?;
    let residual = model.field(&q0).iter().map(|v| v * v).sum::<f64>().sqrt();
    let why = "a refined relative periodic orbit";
    evidence::evidence(*model, q0, period, vec![0.0, period], residual, why, o)
}

/// Classifies for a run-time model choice, with swimmer 2's speed and length ratios
/// `o.pair` (identical by default; the rings take identical swimmers only).
pub fn classify_model(
    model: cohesion_model::ModelKind,
    q: [f64; 3],
    o: &ClassifyOptions,
) -> Result<Classification> {
    super::options::check_pair_model(model, o.pair)?;
    crate::with_pair!(model, o.pair, pair => classify_pair(&pair, q, o))
}
