//! Heteroclinic connections between saddle equilibria: the start on the unstable
//! manifold, and the refined connection by shooting onto the stable manifold of the
//! target with projection boundary conditions.
//!
//! References: W.-J. Beyn, "The numerical computation of connecting orbits in
//! dynamical systems", IMA J. Numer. Anal. 10 (1990) 379–405 (projection boundary
//! conditions: the end point of the truncated orbit has no component along the
//! target's unstable and centre directions, measured by the left eigenvectors);
//! E. J. Doedel & M. J. Friedman, "Numerical computation of heteroclinic orbits",
//! J. Comput. Appl. Math. 26 (1989) 155–170; B. Krauskopf et al., "A survey of methods
//! for computing (un)stable manifolds of vector fields", Int. J. Bifurcation Chaos 15
//! (2005) 763–791 (starting on the linear approximation at a small distance ε, with
//! the error O(ε²)).
//!
//! The connection problem is a [`Map`]: unknowns (s, T), s the parameters of the
//! target equilibrium (none for an isolated target; one for a target on a curve of
//! equilibria), T the flight time from the fixed start x₀ = p_a + ε v_u; equations
//! L(s) (φ_T(x₀) − p_b(s)) = 0, L(s) the left eigenvectors of the target's unstable
//! and centre eigenvalues. It is square when the number of those equals
//! dim s + 1. The Jacobian: ∂/∂T = L f(φ_T(x₀)); ∂/∂s by central differences.

use cohesion_model::{Jacobian, Map};
use nalgebra::{DMatrix, DVector};

use crate::Dop853;
use crate::error::AnalysisError;
use crate::integrate::{IntegrateOptions, Sampling, integrate};

/// A target equilibrium as a function of its parameters: p_b(s) and the rows of L(s).
pub type Target<'a> = dyn Fn(&[f64]) -> Result<(Vec<f64>, DMatrix<f64>), AnalysisError> + 'a;

/// The connection problem (see the module documentation).
pub struct ConnectionProblem<'a, F> {
    field: F,
    x0: Vec<f64>,
    params: usize,
    target: &'a Target<'a>,
    rtol: f64,
    time: Option<f64>,
}

impl<'a, F: Jacobian + Clone> ConnectionProblem<'a, F> {
    /// The problem from the start `x0` with `params` target parameters and the
    /// flight time as the last unknown.
    pub fn new(field: F, x0: Vec<f64>, params: usize, target: &'a Target<'a>, rtol: f64) -> Self {
        ConnectionProblem {
            field,
            x0,
            params,
            target,
            rtol,
            time: None,
        }
    }

    /// The same with the flight time held at `t` (unknowns: the target parameters
    /// only). This is the well-posed form when every branch of the unstable manifold
    /// lies in the stable manifold of the target curve (as reversibility forces for
    /// the swimmers' locus): then the unstable projection vanishes for every large T
    /// and only the centre projections (which target) are conditions.
    pub fn with_fixed_time(mut self, t: f64) -> Self {
        self.time = Some(t);
        self
    }

    fn unknowns(&self) -> usize {
        self.params + usize::from(self.time.is_none())
    }

    fn flight_time(&self, z: &[f64]) -> f64 {
        self.time.unwrap_or_else(|| z[self.params])
    }

    /// φ_T(x₀).
    pub fn end(&self, t: f64) -> Result<Vec<f64>, AnalysisError> {
        let mut s = Dop853::with_tolerances(self.rtol, self.rtol * 1e-2)?;
        let tr = integrate(
            &self.field,
            &mut s,
            0.0,
            &self.x0,
            t,
            &[],
            IntegrateOptions {
                max_steps: 10_000_000,
                sampling: Sampling::Ends,
            },
        )?;
        Ok(tr.final_state().to_vec())
    }

    fn residual(&self, z: &[f64], xt: &[f64]) -> Result<DVector<f64>, AnalysisError> {
        let (p, l) = (self.target)(&z[..self.params])?;
        let d = DVector::from_column_slice(xt) - DVector::from_vec(p);
        Ok(l * d)
    }
}

impl<F: Jacobian + Clone> Map for ConnectionProblem<'_, F> {
    fn inputs(&self) -> usize {
        self.unknowns()
    }
    fn outputs(&self) -> usize {
        self.unknowns()
    }
    fn eval(&self, z: &[f64], g: &mut [f64]) {
        let r = self
            .end(self.flight_time(z))
            .and_then(|xt| self.residual(z, &xt));
        match r {
            Ok(v) => g.copy_from_slice(v.as_slice()),
            Err(_) => g.iter_mut().for_each(|x| *x = f64::NAN),
        }
    }
    fn jacobian(&self, z: &[f64], jac: &mut [f64]) {
        let k = self.params;
        let m = self.unknowns();
        let Ok(xt) = self.end(self.flight_time(z)) else {
            jac.iter_mut().for_each(|x| *x = f64::NAN);
            return;
        };
        for j in 0..k {
            let h = 1e-6 * (1.0 + z[j].abs());
            let (mut zp, mut zm) = (z.to_vec(), z.to_vec());
            zp[j] += h;
            zm[j] -= h;
            match (self.residual(&zp, &xt), self.residual(&zm, &xt)) {
                (Ok(a), Ok(b)) => {
                    for i in 0..m {
                        jac[i + m * j] = (a[i] - b[i]) / (2.0 * h);
                    }
                }
                _ => (0..m).for_each(|i| jac[i + m * j] = f64::NAN),
            }
        }
        if self.time.is_some() {
            return;
        }
        let mut f = vec![0.0; xt.len()];
        self.field.eval(0.0, &xt, &mut f);
        let Ok((_, l)) = (self.target)(&z[..k]) else {
            (0..m).for_each(|i| jac[i + m * k] = f64::NAN);
            return;
        };
        let lf = l * DVector::from_vec(f);
        for i in 0..m {
            jac[i + m * k] = lf[i];
        }
    }
}

/// Real eigenvectors of a real matrix with real eigenvalues: (eigenvalue, unit
/// vector) pairs sorted by decreasing eigenvalue; complex pairs are an error.
pub fn real_eigenpairs(a: &DMatrix<f64>) -> Result<Vec<(f64, DVector<f64>)>, AnalysisError> {
    let n = a.nrows();
    let st = crate::stability::stability(a.as_slice(), n, 1e-12)?;
    let mut out = Vec::with_capacity(n);
    for (val, vec) in st.eigenvalues.iter().zip(&st.eigenvectors) {
        if val[1].abs() > 1e-9 * (1.0 + val[0].abs()) {
            return Err(AnalysisError::BadOption {
                name: "eigenvalue",
                value: val[1],
                reason: "complex eigenvalues: not a real saddle",
            });
        }
        // A real eigenvector may come with a complex phase: rotate it real.
        let k = (0..n)
            .max_by(|&p, &q| {
                vec[p][0]
                    .hypot(vec[p][1])
                    .total_cmp(&vec[q][0].hypot(vec[q][1]))
            })
            .expect("n > 0");
        let (c, s) = (vec[k][0], vec[k][1]);
        let r = c.hypot(s);
        let v = DVector::from_iterator(n, vec.iter().map(|z| (z[0] * c + z[1] * s) / r));
        out.push((val[0], v.normalize()));
    }
    Ok(out)
}
