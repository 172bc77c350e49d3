//! Equilibria of a vector field as a root-finding problem: the [`Map`] x ↦ f(0, x)
//! with the field's Jacobian, for [`crate::newton()`].

use cohesion_model::{Jacobian, Map};

/// The equilibrium problem f(0, x) = 0 of an autonomous field.
#[derive(Clone, Copy, Debug)]
pub struct Equilibria<F>(pub F);

impl<F: Jacobian> Map for Equilibria<F> {
    fn inputs(&self) -> usize {
        self.0.dim()
    }
    fn outputs(&self) -> usize {
        self.0.dim()
    }
    fn eval(&self, x: &[f64], g: &mut [f64]) {
        self.0.eval(0.0, x, g)
    }
    fn jacobian(&self, x: &[f64], jac: &mut [f64]) {
        self.0.jacobian(0.0, x, jac)
    }
}
