//! The ring model's parameters, its calibration, and the M-point discretisation kept
//! as the reference ([`super`] has the equations).

use nalgebra::{Matrix3, Vector3};

use super::velocity::Filament;
use crate::error::ModelError;

/// Core models for Kelvin's formula.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum CoreModel {
    /// Uniform vorticity in the core, Δ = 1/4.
    Uniform,
    /// Hollow core, Δ = 1/2.
    Hollow,
}

impl CoreModel {
    /// Kelvin's constant Δ.
    pub fn delta(self) -> f64 {
        match self {
            CoreModel::Uniform => 0.25,
            CoreModel::Hollow => 0.5,
        }
    }
}

/// The vortex-ring model.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct RingModel {
    /// The least number of material points M over which the induced motion is
    /// fitted ([`RingModel::fit_points`] uses more where another ring is close), and
    /// the number of points of the discretised reference model
    /// ([`discrete::DiscreteRingPair`]).
    pub points: usize,
    /// Ring radius a (1/2: diameter one body length).
    pub radius: f64,
    /// Core size δ.
    pub core: f64,
    /// Core model.
    pub core_model: CoreModel,
    /// Cut-off μ = δ e^{Δ − 1}.
    pub cutoff: f64,
    /// Circulation Γ, set so that an isolated ring moves at U = 1.
    pub circulation: f64,
}

/// Kelvin's speed of a thin ring: Γ/(4πa)(ln(8a/δ) − Δ).
pub fn kelvin_speed(circulation: f64, radius: f64, core: f64, model: CoreModel) -> f64 {
    circulation / (4.0 * std::f64::consts::PI * radius)
        * ((8.0 * radius / core).ln() - model.delta())
}

/// An orthonormal pair (e₁, e₂) with e₁ × e₂ = n, chosen deterministically.
pub fn ring_frame(n: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let helper = if n.z.abs() < 0.9 {
        Vector3::z()
    } else {
        Vector3::x()
    };
    let e1 = helper.cross(n).normalize();
    let e2 = n.cross(&e1);
    (e1, e2)
}

impl RingModel {
    /// The model with M points (even, at least 8), core δ and core model, with Γ
    /// calibrated so that the isolated ring moves at U = 1.
    pub fn new(points: usize, core: f64, core_model: CoreModel) -> Result<Self, ModelError> {
        if points < 8 || points % 2 == 1 {
            return Err(ModelError::BadParameter {
                name: "ring points (even, at least 8)",
                value: points as f64,
            });
        }
        if !(core.is_finite() && core > 0.0 && core < 0.5) {
            return Err(ModelError::BadParameter {
                name: "ring core size (0 < δ < a = 0.5)",
                value: core,
            });
        }
        let mut m = RingModel {
            points,
            radius: 0.5,
            core,
            core_model,
            cutoff: core * (core_model.delta() - 1.0).exp(),
            circulation: 1.0,
        };
        m.circulation = 1.0 / m.filament().self_speed();
        Ok(m)
    }

    /// The default: at least M = 16 fitting points, δ = 0.1, uniform core.
    pub fn standard() -> Self {
        RingModel::new(16, 0.1, CoreModel::Uniform).expect("valid defaults")
    }

    /// The continuous ring of this model (radius, cut-off and circulation).
    pub fn filament(&self) -> Filament {
        Filament {
            radius: self.radius,
            cutoff: self.cutoff,
            circulation: self.circulation,
        }
    }

    /// Velocity induced at x by the continuous ring with centre c and unit normal n.
    pub fn velocity(&self, c: &Vector3<f64>, n: &Vector3<f64>, x: &Vector3<f64>) -> Vector3<f64> {
        Vector3::from(
            self.filament()
                .velocity((*c).into(), (*n).into(), (*x).into()),
        )
    }

    /// Speed of an isolated ring along its normal (at the current Γ).
    pub fn self_speed(&self) -> f64 {
        self.filament().self_speed()
    }

    /// Material points of a ring with centre c and normal n, and their tangents
    /// e_φ scaled by the arc length 2πa/M.
    pub fn points(&self, c: &Vector3<f64>, n: &Vector3<f64>) -> Vec<(Vector3<f64>, Vector3<f64>)> {
        let (e1, e2) = ring_frame(n);
        let ds = std::f64::consts::TAU * self.radius / self.points as f64;
        (0..self.points)
            .map(|j| {
                let p = std::f64::consts::TAU * j as f64 / self.points as f64;
                let (s, co) = p.sin_cos();
                (
                    c + (e1 * co + e2 * s) * self.radius,
                    (e2 * co - e1 * s) * ds,
                )
            })
            .collect()
    }

    /// Velocity induced at x by a ring given by its points: the M-point cut-off
    /// Biot–Savart sum (the trapezoidal rule of the integral), the reference that
    /// [`velocity`](Self::velocity) is checked against.
    pub fn discrete_velocity(
        &self,
        ring: &[(Vector3<f64>, Vector3<f64>)],
        x: &Vector3<f64>,
    ) -> Vector3<f64> {
        let mu2 = self.cutoff * self.cutoff;
        let mut u = Vector3::zeros();
        for (y, dy) in ring {
            let r = x - y;
            let d2 = r.norm_squared() + mu2;
            u -= r.cross(dy) / (d2 * d2.sqrt());
        }
        u * (self.circulation / (4.0 * std::f64::consts::PI))
    }

    /// The rigid motion (V, Ω) best fitting velocities `u` at points `y` about centre c.
    pub fn rigid_fit(
        c: &Vector3<f64>,
        y: &[Vector3<f64>],
        u: &[Vector3<f64>],
    ) -> (Vector3<f64>, Vector3<f64>) {
        let v = u.iter().fold(Vector3::zeros(), |a, b| a + b) / u.len() as f64;
        let mut inertia = Matrix3::zeros();
        let mut l = Vector3::zeros();
        for (p, w) in y.iter().zip(u) {
            let r = p - c;
            inertia += Matrix3::identity() * r.norm_squared() - r * r.transpose();
            l += r.cross(&(w - v));
        }
        let omega = inertia.lu().solve(&l).unwrap_or_else(Vector3::zeros);
        (v, omega)
    }
}
