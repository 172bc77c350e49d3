//! Heteroclinic connections between the relative equilibria of the Δθ = 0 locus
//! (paper §III.B, Fig. 11b: they make up the top and bottom surfaces of the cohesive
//! volume).
//!
//! Every equilibrium p of the locus is a saddle with eigenvalues (λ, 0, −λ): the zero
//! eigenvalue is tangent to the locus, and the reversor R (whose fixed set contains p)
//! pairs λ with −λ. From the source p_a the two branches of the one-dimensional
//! unstable manifold start at p_a ± ε v_u (ε = 1e-6: the linear approximation's error
//! is O(ε²)) and are followed until they approach an equilibrium (|F| ≤ 1e-5 λ away
//! from p_a: rounding puts the computed branch a little off the target's stable
//! manifold, so it passes the target at a distance of about 1e-6 and would leave
//! again), collide or diverge. A branch that approaches the locus is refined by
//! shooting onto the stable manifold of the target with projection boundary
//! conditions (`cohesion_analysis::heteroclinic`, Beyn 1990). Reversibility makes the
//! unstable manifold of the locus coincide with its stable manifold (the connections
//! fill surfaces), so the unstable projection ℓ_u·(x(T) − p_b) vanishes for every
//! long flight: it is reported as the connection's defect, and the flight time is
//! fixed at the approach; the unknown is the target's position Δx_b along the locus,
//! from the centre projection ℓ_0·(x(T) − p_b) = 0 (ℓ: the target's left
//! eigenvectors of λ_b and 0). The error estimate compares the refined target for ε
//! and ε/2.

mod branch;
mod connect;
mod family;
mod locus;
mod types;

pub use connect::connections;
pub use family::{family, family_end};
pub use types::{
    Connection, ConnectionOutcome, FamilySide, FamilyStep, Heteroclinic, HeteroclinicOptions,
    MAX_FAMILY_STEPS, SourceCurve,
};

use cohesion_model::{Jacobian, ModelKind, PairModel};

use crate::error::Result;

/// The heteroclinic study of `cohesion heteroclinic`: the connections from the source
/// at `options.dy`, and with `options.family` the family as the source moves down
/// branch I with where it ends.
pub fn study_pair<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    options: &HeteroclinicOptions,
) -> Result<Heteroclinic> {
    options.validate()?;
    let (curve, branches) = connections(model, pair, options.dy, options.curve)?;
    let family = match options.family {
        Some(n) => Some(family(model, pair, curve, options.dy, n)?),
        None => None,
    };
    let connected = branches
        .iter()
        .any(|c| c.outcome == ConnectionOutcome::Connection);
    let family_ends_at_source_dy = match options.family {
        Some(_) if connected => family_end(model, pair, curve, options.dy)?,
        _ => None,
    };
    Ok(Heteroclinic {
        model,
        curve,
        branches,
        family_ends_at_source_dy,
        family,
    })
}

/// [`study_pair`] for a run-time model choice.
pub fn heteroclinic(model: ModelKind, options: &HeteroclinicOptions) -> Result<Heteroclinic> {
    crate::with_pair!(model, pair => study_pair(model, pair, options))
}
