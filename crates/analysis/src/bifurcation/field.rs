//! The parameterised field F(x, μ) and its adapters to the crate's problem types.
//!
//! * [`ParameterField`]: F, F_x (n × n) and F_μ (n) at (x, μ);
//! * [`Extended`]: the [`Map`] (x, μ) ↦ F(x, μ), ℝⁿ⁺¹ → ℝⁿ, whose solution curve is
//!   the branch of equilibria (continued by [`crate::continue_curve`]);
//! * [`Frozen`]: the autonomous field x ↦ F(x, μ) at a fixed μ (shooting, monodromy);
//! * [`Suspended`]: the field (x, μ) ↦ (F(x, μ), 0) on ℝⁿ⁺¹, whose variational
//!   equations give ∂φ_t/∂x and ∂φ_t/∂μ together.

use cohesion_model::{Jacobian, Map, VectorField};

/// A smooth field F(x, μ) ∈ ℝⁿ in a state x ∈ ℝⁿ and a scalar parameter μ.
pub trait ParameterField {
    /// State dimension n.
    fn dim(&self) -> usize;
    /// Writes F(x, μ) into `f` (length n).
    fn eval(&self, x: &[f64], mu: f64, f: &mut [f64]);
    /// Writes ∂F_i/∂x_j into `jac[i + n j]` (column-major n × n).
    fn jacobian(&self, x: &[f64], mu: f64, jac: &mut [f64]);
    /// Writes ∂F/∂μ into `dmu` (length n).
    fn parameter_derivative(&self, x: &[f64], mu: f64, dmu: &mut [f64]);
}

impl<P: ParameterField + ?Sized> ParameterField for &P {
    fn dim(&self) -> usize {
        (**self).dim()
    }
    fn eval(&self, x: &[f64], mu: f64, f: &mut [f64]) {
        (**self).eval(x, mu, f)
    }
    fn jacobian(&self, x: &[f64], mu: f64, jac: &mut [f64]) {
        (**self).jacobian(x, mu, jac)
    }
    fn parameter_derivative(&self, x: &[f64], mu: f64, dmu: &mut [f64]) {
        (**self).parameter_derivative(x, mu, dmu)
    }
}

/// F(x, μ) as a map of z = (x, μ) ∈ ℝⁿ⁺¹ to ℝⁿ; its Jacobian is [F_x | F_μ].
#[derive(Clone, Copy, Debug)]
pub struct Extended<P>(pub P);

impl<P: ParameterField> Map for Extended<P> {
    fn inputs(&self) -> usize {
        self.0.dim() + 1
    }
    fn outputs(&self) -> usize {
        self.0.dim()
    }
    fn eval(&self, z: &[f64], g: &mut [f64]) {
        let n = self.0.dim();
        self.0.eval(&z[..n], z[n], g)
    }
    fn jacobian(&self, z: &[f64], jac: &mut [f64]) {
        let n = self.0.dim();
        let (jx, jmu) = jac.split_at_mut(n * n);
        self.0.jacobian(&z[..n], z[n], jx);
        self.0.parameter_derivative(&z[..n], z[n], jmu);
    }
}

/// The field x ↦ F(x, μ) at a fixed parameter.
#[derive(Clone, Copy, Debug)]
pub struct Frozen<P> {
    /// The parameterised field.
    pub field: P,
    /// The parameter value.
    pub mu: f64,
}

impl<P: ParameterField> VectorField for Frozen<P> {
    fn dim(&self) -> usize {
        self.field.dim()
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        self.field.eval(x, self.mu, dxdt)
    }
}

impl<P: ParameterField> Jacobian for Frozen<P> {
    fn jacobian(&self, _t: f64, x: &[f64], jac: &mut [f64]) {
        self.field.jacobian(x, self.mu, jac)
    }
}

/// The suspended field ẋ = F(x, μ), μ̇ = 0 on ℝⁿ⁺¹: the last column of its
/// fundamental matrix is (∂φ_t/∂μ, 1).
#[derive(Clone, Copy, Debug)]
pub struct Suspended<P>(pub P);

impl<P: ParameterField> VectorField for Suspended<P> {
    fn dim(&self) -> usize {
        self.0.dim() + 1
    }
    fn eval(&self, _t: f64, z: &[f64], dzdt: &mut [f64]) {
        let n = self.0.dim();
        self.0.eval(&z[..n], z[n], &mut dzdt[..n]);
        dzdt[n] = 0.0;
    }
}

impl<P: ParameterField> Jacobian for Suspended<P> {
    fn jacobian(&self, _t: f64, z: &[f64], jac: &mut [f64]) {
        let n = self.0.dim();
        let m = n + 1;
        let mut jx = vec![0.0; n * n];
        let mut jmu = vec![0.0; n];
        self.0.jacobian(&z[..n], z[n], &mut jx);
        self.0.parameter_derivative(&z[..n], z[n], &mut jmu);
        jac.fill(0.0);
        for c in 0..n {
            jac[c * m..c * m + n].copy_from_slice(&jx[c * n..(c + 1) * n]);
        }
        jac[n * m..n * m + n].copy_from_slice(&jmu);
    }
}
