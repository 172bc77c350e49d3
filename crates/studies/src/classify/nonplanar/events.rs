//! Events and frames of the non-planar pair: contact, the section Σ of maxima of the
//! separation, the pair's lab frame and the extended (body + frame) state.

use cohesion_analysis::{IntegrateOptions, Sampling, integrate};
use cohesion_model::nalgebra::{Matrix3, Vector3};
use cohesion_model::{Contact, Direction, EventFunction, NonPlanarPair, ReconstructedNonPlanar};

use crate::classify::options::solver;
use crate::error::Result;

/// The contact function of the body-frame state: positive apart, zero at contact.
pub(super) fn gap(contact: &Contact, x: &[f64]) -> f64 {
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
        let f = NonPlanarPair::IDENTICAL.field(&x[..6]);
        x[0] * f[0] + x[1] * f[1] + x[2] * f[2]
    }
    fn direction(&self) -> Direction {
        Direction::Decreasing
    }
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

/// The lab-frame motion of a body-frame state: the extended trajectory sampled every
/// `dt` to `t_end`, stopping at contact (default contact distances).
pub fn lab_trajectory(
    x0: [f64; 6],
    t_end: f64,
    dt: f64,
    rtol: f64,
) -> Result<cohesion_analysis::Trajectory> {
    let ev_col = CollisionEv(Contact::default());
    let mut s = solver::<18>(rtol)?;
    Ok(integrate(
        &ReconstructedNonPlanar::IDENTICAL,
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
