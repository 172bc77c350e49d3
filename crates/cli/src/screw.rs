//! Non-planar relative periodic orbits and their screw drift.
//!
//! A motion that is periodic in the 4D reduced space returns after one period T to
//! its S¹-orbit: φ_T(x₀) = R_y(φ) x₀ in the lift. It is refined by
//! [`cohesion_analysis::shoot_relative`] from a guess built from the classifier's
//! section returns (period = time of k returns, shift φ by aligning the states'
//! components across swimmer 1's axis).
//!
//! Over one period the lab configuration moves by a rigid motion p ↦ Q p + X with
//! Q = R(T) R_y(φ) (R(T): swimmer 1's frame after one period, from the reconstruction
//! equation; the body state is R_y(φ) x₀ in it) and X = swimmer 1's displacement.
//! By Chasles' theorem it is a screw: a rotation by the screw angle α about an axis
//! **u** and a translation along it, the pitch h = X·**u** per period; the pair's
//! centre winds around the axis at the helix radius. These are the paper's "three
//! scales" of the non-planar braids (§III.D): the oscillation (T), the mean
//! straight-line motion (h/T along **u**) and the larger-scale oscillation (the helix,
//! one turn every 2π/α periods).

use anyhow::{Context, Result, bail};
use cohesion_analysis::{Dop853, IntegrateOptions, Sampling, ShootingOptions, integrate};
use cohesion_model::nalgebra::{Matrix3, Rotation3, Vector3};
use cohesion_model::nonplanar::Invariants;
use cohesion_model::{NonPlanarPair, ReconstructedNonPlanar};

use cohesion_studies::ClassifyOptions;
use cohesion_studies::classify::nonplanar::{SectionEv, classify_nonplanar, extended, paper_state};

/// The screw motion of one period.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Screw {
    /// Rotation angle per period, in [0, π] (radians).
    pub angle: f64,
    /// Unit axis (lab frame = swimmer 1's body frame at the start).
    pub axis: [f64; 3],
    /// Translation along the axis per period.
    pub pitch: f64,
    /// Distance of the pair's centre from the screw axis (the helix radius).
    pub helix_radius: f64,
    /// Periods per turn of the helix, 2π/α (∞ for a pure translation).
    pub periods_per_turn: f64,
    /// Swimmer 1's displacement over the period.
    pub translation: [f64; 3],
}

/// The screw of the rigid motion p ↦ q p + x, the pair's centre at `centre`.
pub fn screw_of(q: &Matrix3<f64>, x: &Vector3<f64>, centre: &Vector3<f64>) -> Screw {
    let rot = Rotation3::from_matrix_unchecked(*q);
    let angle = rot.angle();
    let axis = rot.axis().map_or_else(
        || x.try_normalize(1e-300).unwrap_or(Vector3::x()),
        |a| a.into_inner(),
    );
    let pitch = x.dot(&axis);
    // A point p₀ of the axis: (I − Q) p₀ = x − h u, solved in the plane ⊥ u.
    let helix_radius = if angle > 1e-9 {
        let rhs = x - axis * pitch;
        let a = Matrix3::identity() - q + axis * axis.transpose();
        let p0 = a.lu().solve(&rhs).unwrap_or_else(Vector3::zeros);
        let r = centre - p0;
        (r - axis * r.dot(&axis)).norm()
    } else {
        0.0
    };
    Screw {
        angle,
        axis: [axis.x, axis.y, axis.z],
        pitch,
        helix_radius,
        periods_per_turn: if angle > 0.0 {
            std::f64::consts::TAU / angle
        } else {
            f64::INFINITY
        },
        translation: [x.x, x.y, x.z],
    }
}

/// The screw drift of the relative periodic orbit (x₀, T, φ) of the lift.
pub fn screw(x0: [f64; 6], period: f64, shift: f64, rtol: f64) -> Result<Screw> {
    let mut s = Dop853::with_tolerances(rtol, rtol * 1e-2)?;
    let tr = integrate(
        &ReconstructedNonPlanar,
        &mut s,
        0.0,
        &extended(x0),
        period,
        &[],
        IntegrateOptions {
            max_steps: 50_000_000,
            sampling: Sampling::Ends,
        },
    )?;
    let e = tr.final_state();
    let r = Matrix3::from_column_slice(&e[6..15]);
    let g = Rotation3::from_axis_angle(&Vector3::y_axis(), shift).into_inner();
    let x = Vector3::new(e[15], e[16], e[17]);
    let centre = Vector3::new(x0[0], x0[1], x0[2]) * 0.5;
    Ok(screw_of(&(r * g), &x, &centre))
}

/// A refined non-planar relative periodic orbit.
#[derive(Clone, Debug, serde::Serialize)]
pub struct NonPlanarOrbitReport {
    /// The guess in the paper's parameters (Δx, Δy, Δz, Δα°, Δβ°).
    pub paper_parameters: [f64; 5],
    /// The classifier's verdict on the guess.
    pub guess_class: String,
    /// Section returns per period used for the guess.
    pub returns: usize,
    /// The orbit's point (body-frame lift (d, n)).
    pub state: Vec<f64>,
    /// Its S¹-invariants (ρ, Δy, γ, det[d, n₁, n₂]).
    pub invariants: Invariants,
    /// Period T in the reduced space.
    pub period: f64,
    /// Shift φ: φ_T(x₀) = R_y(φ) x₀.
    pub shift: f64,
    /// ‖φ_T(x₀) − R_y(φ) x₀‖.
    pub residual: f64,
    /// Newton iterations and residual history.
    pub newton_iterations: usize,
    /// ‖H‖ per iterate.
    pub residual_history: Vec<f64>,
    /// Floquet multipliers of the co-moving return map (6 in the lift: three are 1 by
    /// the flow, the S¹ and |n|).
    pub multipliers: Vec<[f64; 2]>,
    /// Floquet accuracy data.
    pub floquet: cohesion_analysis::Floquet,
    /// The screw drift per period (three scales of motion).
    pub screw: Screw,
    /// The screw angle in degrees, and the pitch, for the JSON's readers.
    pub screw_angle: f64,
    /// Translation along the screw axis per period.
    pub pitch: f64,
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
            self.screw_angle,
            sc.axis[0],
            sc.axis[1],
            sc.axis[2],
            self.pitch,
            sc.helix_radius,
            sc.periods_per_turn
        )
    }
}

/// Refines the relative periodic orbit near the paper configuration `p`.
pub fn refine_nonplanar(p: [f64; 5], rtol: f64) -> Result<NonPlanarOrbitReport> {
    let x0 = paper_state(p)?;
    let o = ClassifyOptions {
        rtol: rtol.max(1e-12),
        ..Default::default()
    };
    let c = classify_nonplanar(x0, &o)?;
    let k = match (c.class.as_str(), c.returns) {
        (_, Some(k)) => k,
        ("quasi-periodic", _) => bail!(
            "{p:?} is quasi-periodic (a torus, rotation number {:.6}): no relative periodic orbit to refine there",
            c.rotation_number.unwrap_or(f64::NAN)
        ),
        (class, _) => bail!(
            "{p:?} is {class} ({}): no periodic motion to refine",
            c.reason
        ),
    };
    // The guess: the first section point and its k-th return.
    let mut s = Dop853::with_tolerances(o.rtol, o.rtol * 1e-2)?;
    let horizon = c.period.unwrap_or(10.0) * (k as f64 + 3.0) + 50.0;
    let tr = integrate(
        &NonPlanarPair,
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
    let (a, b) = (
        tr.events.first().context("no return to the section")?,
        tr.events.get(k).context("too few returns to the section")?,
    );
    let (xa, xb) = (&a.state, &b.state);
    // R_y(φ) maps (x, z) to (x cos φ + z sin φ, −x sin φ + z cos φ): align d⊥ and n⊥.
    let (mut num, mut den) = (0.0, 0.0);
    for (i, j) in [(0, 2), (3, 5)] {
        num += xa[j] * xb[i] - xa[i] * xb[j];
        den += xa[i] * xb[i] + xa[j] * xb[j];
    }
    let phi = num.atan2(den);
    let orbit = cohesion_analysis::shoot_relative(
        &NonPlanarPair,
        xa,
        b.t - a.t,
        phi,
        ShootingOptions {
            rtol,
            tol: 1e-10,
            max_iter: 30,
            fixed: [None; 4],
        },
    )
    .context("refining the relative periodic orbit")?;
    let x: [f64; 6] = orbit.x0.clone().try_into().expect("six components");
    let sc = screw(x, orbit.period, orbit.shift, rtol)?;
    Ok(NonPlanarOrbitReport {
        paper_parameters: p,
        guess_class: c.class.to_string(),
        returns: k,
        state: orbit.x0.clone(),
        invariants: Invariants::of(&x),
        period: orbit.period,
        shift: orbit.shift,
        residual: orbit.residual,
        newton_iterations: orbit.iterations,
        residual_history: orbit.residual_history.clone(),
        multipliers: orbit.floquet.multipliers.clone(),
        floquet: orbit.floquet.clone(),
        screw_angle: sc.angle.to_degrees(),
        pitch: sc.pitch,
        screw: sc,
        rtol,
    })
}
