//! The variational equations: the state together with its fundamental matrix,
//!
//! ```text
//!   dx/dt = f(t, x),      dΦ/dt = ∂f/∂x(t, x) Φ,      Φ(t₀) = I,
//! ```
//!
//! so that Φ(t) = ∂φ_t(x₀)/∂x₀ is the derivative of the flow; over one period of a
//! periodic orbit it is the monodromy matrix (HNW I, §I.14; E. J. Doedel, *Lecture
//! notes on numerical analysis of nonlinear equations*, 2007, §6).
//!
//! The augmented state is `[x (n), Φ column-major (n²)]`, of dimension n(n+1), and
//! is integrated by any [`Stepper`](crate::Stepper) like any other vector field; the
//! tolerances then control the error of Φ as well.

use cohesion_model::{Jacobian, VectorField};
use nalgebra::{DMatrix, DMatrixView, DMatrixViewMut};

/// The variational system of a vector field with a Jacobian.
#[derive(Clone, Debug)]
pub struct Variational<F> {
    field: F,
    jac: std::cell::RefCell<Vec<f64>>,
}

impl<F: Jacobian> Variational<F> {
    /// The variational system of `field`.
    pub fn new(field: F) -> Self {
        let n = field.dim();
        Variational {
            field,
            jac: std::cell::RefCell::new(vec![0.0; n * n]),
        }
    }

    /// The underlying field.
    pub fn field(&self) -> &F {
        &self.field
    }

    /// The augmented initial state `[x0, I]`.
    pub fn initial_state(&self, x0: &[f64]) -> Vec<f64> {
        let n = self.field.dim();
        let mut y = Vec::with_capacity(n * (n + 1));
        y.extend_from_slice(x0);
        y.extend(DMatrix::<f64>::identity(n, n).iter());
        y
    }

    /// Splits an augmented state into the state and the fundamental matrix.
    pub fn split<'a>(&self, y: &'a [f64]) -> (&'a [f64], DMatrixView<'a, f64>) {
        let n = self.field.dim();
        (&y[..n], DMatrixView::from_slice(&y[n..], n, n))
    }
}

impl<F: Jacobian> VectorField for Variational<F> {
    fn dim(&self) -> usize {
        let n = self.field.dim();
        n * (n + 1)
    }

    fn eval(&self, t: f64, y: &[f64], dydt: &mut [f64]) {
        let n = self.field.dim();
        let (x, phi) = y.split_at(n);
        let (dx, dphi) = dydt.split_at_mut(n);
        self.field.eval(t, x, dx);
        let mut jac = self.jac.borrow_mut();
        self.field.jacobian(t, x, &mut jac);
        let j = DMatrixView::from_slice(&jac, n, n);
        let phi = DMatrixView::from_slice(phi, n, n);
        let mut out = DMatrixViewMut::from_slice(dphi, n, n);
        out.gemm(1.0, &j, &phi, 0.0);
    }
}
