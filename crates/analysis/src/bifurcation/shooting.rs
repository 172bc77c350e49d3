//! The shooting system of periodic orbits in a parameter, as a [`Map`] for
//! pseudo-arclength continuation (Doedel's lecture notes, §6; Seydel, 3rd ed., §7.3).
//!
//! Unknowns z = (x₀, T, μ) ∈ ℝⁿ⁺², equations
//!
//! ```text
//!   φ_T(x₀; μ) − x₀ = 0,     f̂ᵀ(x₀ − x̂) = 0,
//! ```
//!
//! the second a fixed Poincaré section through the refined start x̂ normal to
//! f̂ = F(x̂, μ₀) (the branch must keep crossing it transversally). The Jacobian is
//! [[M − I, F(φ_T), ∂φ_T/∂μ], [f̂ᵀ, 0, 0]], with M and ∂φ_T/∂μ from the variational
//! equations of the [`Suspended`] field (μ̇ = 0).

use std::cell::RefCell;

use cohesion_model::Map;
use nalgebra::{DMatrix, DVector};

use super::field::{ParameterField, Suspended};
use crate::periodic::flow_with_derivative;

/// The last evaluation: input, residual, Jacobian (column-major).
type Cache = Option<(Vec<f64>, Vec<f64>, Vec<f64>)>;

/// The shooting system (see the module documentation).
pub struct ShootingMap<P> {
    field: Suspended<P>,
    n: usize,
    xhat: DVector<f64>,
    fhat: DVector<f64>,
    rtol: f64,
    cache: RefCell<Cache>,
}

impl<P: ParameterField + Clone> ShootingMap<P> {
    /// The system for `field` with the section through `xhat` at parameter `mu0`,
    /// integrated with relative tolerance `rtol`.
    pub fn new(field: P, xhat: &[f64], mu0: f64, rtol: f64) -> Self {
        let n = field.dim();
        let mut f = vec![0.0; n];
        field.eval(xhat, mu0, &mut f);
        ShootingMap {
            field: Suspended(field),
            n,
            xhat: DVector::from_column_slice(xhat),
            fhat: DVector::from_vec(f),
            rtol,
            cache: RefCell::new(None),
        }
    }

    /// The monodromy matrix at z = (x₀, T, μ) (`None` if the integration fails).
    pub fn monodromy(&self, z: &[f64]) -> Option<DMatrix<f64>> {
        let n = self.n;
        let (_, phi) =
            flow_with_derivative(&self.field, z_state(z, n).as_slice(), z[n], self.rtol).ok()?;
        Some(phi.view((0, 0), (n, n)).into_owned())
    }

    fn compute(&self, z: &[f64]) -> (Vec<f64>, Vec<f64>) {
        if let Some((zz, g, j)) = self.cache.borrow().as_ref()
            && zz == z
        {
            return (g.clone(), j.clone());
        }
        let (n, rows) = (self.n, self.n + 1);
        let nan = || (vec![f64::NAN; rows], vec![f64::NAN; rows * (n + 2)]);
        let res = if z[n] > 0.0 {
            flow_with_derivative(&self.field, z_state(z, n).as_slice(), z[n], self.rtol).ok()
        } else {
            None
        };
        let (g, jac) = match res {
            Some((xt, phi)) => self.assemble(z, &xt, &phi),
            None => nan(),
        };
        *self.cache.borrow_mut() = Some((z.to_vec(), g.clone(), jac.clone()));
        (g, jac)
    }

    fn assemble(&self, z: &[f64], xt: &[f64], phi: &DMatrix<f64>) -> (Vec<f64>, Vec<f64>) {
        let (n, rows) = (self.n, self.n + 1);
        let x0 = DVector::from_column_slice(&z[..n]);
        let mut g: Vec<f64> = (0..n).map(|i| xt[i] - z[i]).collect();
        g.push(self.fhat.dot(&(&x0 - &self.xhat)));
        let mut jac = vec![0.0; rows * (n + 2)];
        for c in 0..n {
            for r in 0..n {
                jac[c * rows + r] = phi[(r, c)] - if r == c { 1.0 } else { 0.0 };
            }
            jac[c * rows + n] = self.fhat[c];
        }
        let mut ft = vec![0.0; n + 1];
        cohesion_model::VectorField::eval(&self.field, 0.0, xt, &mut ft);
        jac[n * rows..n * rows + n].copy_from_slice(&ft[..n]);
        for r in 0..n {
            jac[(n + 1) * rows + r] = phi[(r, n)];
        }
        (g, jac)
    }
}

/// (x₀, μ): the start of the suspended flow.
fn z_state(z: &[f64], n: usize) -> Vec<f64> {
    let mut s = z[..n].to_vec();
    s.push(z[n + 1]);
    s
}

impl<P: ParameterField + Clone> Map for ShootingMap<P> {
    fn inputs(&self) -> usize {
        self.n + 2
    }
    fn outputs(&self) -> usize {
        self.n + 1
    }
    fn eval(&self, z: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&self.compute(z).0);
    }
    fn jacobian(&self, z: &[f64], jac: &mut [f64]) {
        jac.copy_from_slice(&self.compute(z).1);
    }
}

/// The curve map G completed by the chord condition dᵀ(z − z_a) = σ|d|², d = z_b − z_a:
/// a point at fraction σ of a step, for locating test functions between points.
pub struct Chord<'a, M: ?Sized> {
    /// The curve's map (n unknowns, n − 1 equations).
    pub map: &'a M,
    /// Start of the step.
    pub za: &'a [f64],
    /// Its direction z_b − z_a.
    pub d: &'a [f64],
    /// The fraction of the step.
    pub sigma: f64,
}

impl<M: Map + ?Sized> Map for Chord<'_, M> {
    fn inputs(&self) -> usize {
        self.map.inputs()
    }
    fn outputs(&self) -> usize {
        self.map.inputs()
    }
    fn eval(&self, z: &[f64], g: &mut [f64]) {
        let m = self.map.outputs();
        self.map.eval(z, &mut g[..m]);
        let dd: f64 = self.d.iter().map(|v| v * v).sum();
        g[m] = (0..z.len())
            .map(|i| self.d[i] * (z[i] - self.za[i]))
            .sum::<f64>()
            - self.sigma * dd;
    }
    fn jacobian(&self, z: &[f64], jac: &mut [f64]) {
        let (m, n) = (self.map.outputs(), self.map.inputs());
        let mut j = vec![0.0; m * n];
        self.map.jacobian(z, &mut j);
        for c in 0..n {
            jac[c * n..c * n + m].copy_from_slice(&j[c * m..(c + 1) * m]);
            jac[c * n + m] = self.d[c];
        }
    }
}
