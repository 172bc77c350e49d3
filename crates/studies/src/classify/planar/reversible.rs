//! Whether a pair model has the reversor R = E∘T, which the proof of periodicity by
//! two returns needs (identical swimmers; the vortex rings), or not (unequal
//! swimmers, classified by `cycles.rs`).
//!
//! R(q) = (R(−Δθ)**d**, −Δθ) is a reversor when F(Rq) = −DR(q) F(q)
//! (`cohesion_model::symmetry`), with
//!
//! ```text
//!   DR(q) F = ( c F_x + s F_y + (−s Δx + c Δy) F_θ,
//!              −s F_x + c F_y − (c Δx + s Δy) F_θ,
//!              −F_θ ),          c = cos Δθ, s = sin Δθ.
//! ```
//!
//! The identity is checked at three fixed points of the reduced space, apart and out
//! of contact, to [`TOL`] relative to |F|: it holds to rounding for identical
//! swimmers and is broken at first order in u − 1 and λ − 1 otherwise (a pair model
//! known only as a `PairModel` says nothing else about its swimmers).

use cohesion_model::PairModel;

/// Relative tolerance of the reversibility identity.
pub const TOL: f64 = 1e-10;

/// The probe points (Δx, Δy, Δθ).
const PROBES: [[f64; 3]; 3] = [[0.9, 1.7, 0.5], [-1.6, 0.8, -2.2], [2.3, -1.1, 1.3]];

/// The residual |F(Rq) + DR(q) F(q)| / (1 + |F(q)|) at `q`.
pub fn reversor_defect<P: PairModel>(model: &P, q: [f64; 3]) -> f64 {
    let f = model.field(&q);
    let (s, c) = q[2].sin_cos();
    let rq = [c * q[0] + s * q[1], -s * q[0] + c * q[1], -q[2]];
    let dr = [
        c * f[0] + s * f[1] + (-s * q[0] + c * q[1]) * f[2],
        -s * f[0] + c * f[1] - (c * q[0] + s * q[1]) * f[2],
        -f[2],
    ];
    let fr = model.field(&rq);
    let defect = (0..3).map(|k| (fr[k] + dr[k]).powi(2)).sum::<f64>().sqrt();
    defect / (1.0 + f.iter().map(|v| v * v).sum::<f64>().sqrt())
}

/// Whether R = E∘T is a reversor of `model` (at the probe points, to [`TOL`]).
pub fn exchange_symmetric<P: PairModel>(model: &P) -> bool {
    PROBES.iter().all(|&q| reversor_defect(model, q) <= TOL)
}
