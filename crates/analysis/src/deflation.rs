//! Deflation of known roots of a square system G(x) = 0 (Farrell, Birkisson & Funke,
//! "Deflation techniques for finding distinct solutions of nonlinear partial
//! differential equations", SIAM J. Sci. Comput. 37 (2015) A2026–A2045, §2):
//!
//! ```text
//!   H(x) = M(x) G(x),      M(x) = Π_r ( 1/‖x − r‖^p + σ ),
//!   ∂H/∂x = M ∂G/∂x + G ∇Mᵀ,      ∇M = M Σ_r ∇m_r / m_r,
//! ```
//!
//! with m_r = ‖x − r‖^(−p) + σ. H has the roots of G except the deflated ones r
//! (where M → ∞ faster than G → 0 for p ≥ 1), and the shift σ > 0 keeps H ≈ σ^k G far
//! from them, so Newton's method on H from a start that converged to r before goes
//! elsewhere. The paper's defaults are p = 2, σ = 1.
//!
//! Coordinates flagged periodic (angles, period 2π) are measured by the chord
//! 2 sin(Δ/2), so ‖x − r‖² = Σ (x_i − r_i)² + Σ_periodic 2(1 − cos(x_i − r_i)), a
//! smooth distance on the cylinder.

use cohesion_model::Map;

/// The deflation operator M of a set of roots.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Deflation {
    /// The power p (default 2).
    pub power: f64,
    /// The shift σ (default 1).
    pub shift: f64,
    /// Which coordinates are angles of period 2π.
    pub periodic: Vec<bool>,
    /// The deflated roots.
    pub roots: Vec<Vec<f64>>,
}

impl Deflation {
    /// No roots yet, p = 2, σ = 1, with the given periodic coordinates.
    pub fn new(periodic: Vec<bool>) -> Self {
        Deflation {
            power: 2.0,
            shift: 1.0,
            periodic,
            roots: Vec::new(),
        }
    }

    /// ‖x − r‖² and its gradient in x.
    fn distance2(&self, x: &[f64], r: &[f64], grad: &mut [f64]) -> f64 {
        let mut d2 = 0.0;
        for i in 0..x.len() {
            let d = x[i] - r[i];
            if self.periodic.get(i).copied().unwrap_or(false) {
                d2 += 2.0 * (1.0 - d.cos());
                grad[i] = 2.0 * d.sin();
            } else {
                d2 += d * d;
                grad[i] = 2.0 * d;
            }
        }
        d2
    }

    /// M(x) and ∇M(x) (written into `grad`).
    pub fn factor(&self, x: &[f64], grad: &mut [f64]) -> f64 {
        grad.iter_mut().for_each(|g| *g = 0.0);
        let mut m = 1.0;
        let mut g2 = vec![0.0; x.len()];
        for r in &self.roots {
            let d2 = self.distance2(x, r, &mut g2);
            let inv = d2.powf(-0.5 * self.power);
            let mr = inv + self.shift;
            // ∇m_r = −(p/2) d2^(−p/2 − 1) ∇d2; accumulate Σ ∇m_r / m_r.
            let c = -0.5 * self.power * inv / d2 / mr;
            for i in 0..x.len() {
                grad[i] += c * g2[i];
            }
            m *= mr;
        }
        grad.iter_mut().for_each(|g| *g *= m);
        m
    }

    /// The deflated map H = M G of `map`.
    pub fn apply<'a, M: Map + ?Sized>(&'a self, map: &'a M) -> Deflated<'a, M> {
        Deflated {
            map,
            deflation: self,
        }
    }
}

/// H(x) = M(x) G(x) (see the module).
#[derive(Debug)]
pub struct Deflated<'a, M: ?Sized> {
    map: &'a M,
    deflation: &'a Deflation,
}

impl<M: Map + ?Sized> Map for Deflated<'_, M> {
    fn inputs(&self) -> usize {
        self.map.inputs()
    }
    fn outputs(&self) -> usize {
        self.map.outputs()
    }
    fn eval(&self, x: &[f64], g: &mut [f64]) {
        self.map.eval(x, g);
        let mut grad = vec![0.0; x.len()];
        let m = self.deflation.factor(x, &mut grad);
        g.iter_mut().for_each(|v| *v *= m);
    }
    fn jacobian(&self, x: &[f64], jac: &mut [f64]) {
        let (rows, n) = (self.map.outputs(), x.len());
        let mut g = vec![0.0; rows];
        self.map.eval(x, &mut g);
        self.map.jacobian(x, jac);
        let mut grad = vec![0.0; n];
        let m = self.deflation.factor(x, &mut grad);
        for j in 0..n {
            for i in 0..rows {
                jac[i + rows * j] = m * jac[i + rows * j] + g[i] * grad[j];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::newton::{NewtonOptions, newton};

    /// G(x, y) = (x² − 1, y − x): roots (±1, ±1).
    struct Two;
    impl Map for Two {
        fn inputs(&self) -> usize {
            2
        }
        fn outputs(&self) -> usize {
            2
        }
        fn eval(&self, x: &[f64], g: &mut [f64]) {
            g[0] = x[0] * x[0] - 1.0;
            g[1] = x[1] - x[0];
        }
        fn jacobian(&self, x: &[f64], j: &mut [f64]) {
            j.copy_from_slice(&[2.0 * x[0], -1.0, 0.0, 1.0]);
        }
    }

    #[test]
    fn deflation_finds_the_other_root_from_the_same_start() {
        // Starts in the basin of (1, 1): with (1, 1) deflated, Newton never returns
        // to it, and from some of them reaches (−1, −1).
        let mut d = Deflation::new(vec![false, false]);
        d.roots.push(vec![1.0, 1.0]);
        let mut other = 0;
        for start in [
            [0.8, 0.3],
            [0.5, 0.5],
            [0.3, 0.0],
            [0.2, -0.5],
            [0.6, -0.2],
            [0.4, 0.9],
        ] {
            let first = newton(&Two, &start, NewtonOptions::default()).unwrap();
            assert!((first.x[0] - 1.0).abs() < 1e-12, "{start:?}");
            if let Ok(r) = newton(&d.apply(&Two), &start, NewtonOptions::default()) {
                assert!((r.x[0] + 1.0).abs() < 1e-10, "{start:?}: {:?}", r.x);
                other += 1;
            }
        }
        assert!(other > 0);
    }

    #[test]
    fn deflated_jacobian_matches_central_differences() {
        let mut d = Deflation::new(vec![false, true]);
        d.roots = vec![vec![1.0, 1.0], vec![0.2, -2.5]];
        let h = d.apply(&Two);
        let x = [0.4, 0.9];
        let mut j = [0.0; 4];
        h.jacobian(&x, &mut j);
        for k in 0..2 {
            let (mut p, mut m) = (x, x);
            p[k] += 1e-6;
            m[k] -= 1e-6;
            let (mut gp, mut gm) = ([0.0; 2], [0.0; 2]);
            h.eval(&p, &mut gp);
            h.eval(&m, &mut gm);
            for i in 0..2 {
                let fd = (gp[i] - gm[i]) / 2e-6;
                assert!(
                    (j[i + 2 * k] - fd).abs() < 1e-7 * (1.0 + fd.abs()),
                    "{i}{k}"
                );
            }
        }
    }
}
