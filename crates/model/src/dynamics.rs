//! The capability traits of a dynamical system, as the analysis crate sees it.
//!
//! A phase-space point is a flat `&[f64]`; the analysis crate never knows whether it
//! holds swimmer positions, reduced coordinates or a fundamental matrix. Matrices are
//! column-major `n × n` slices (the layout of both nalgebra and faer).
//!
//! * [`VectorField`]: `dx/dt = f(t, x)`, plus an optional projection onto an invariant
//!   manifold (unit orientation vectors) applied by fixed-step integrators;
//! * [`Jacobian`]: `∂f/∂x`, for Newton, continuation and the variational equations;
//! * [`EventFunction`]: a scalar `g(t, x)` whose zeros are events (collision,
//!   divergence, crossing a Poincaré section);
//! * [`Involution`]: a linear or nonlinear map of phase space squaring to the
//!   identity, used as a symmetry or a reversor;
//! * [`OneParameterSymmetry`]: a continuous symmetry group, for relative periodic orbits;
//! * [`Map`]: a smooth map G: ℝⁿ → ℝᵐ with its Jacobian, the problem type of root
//!   finding (m = n) and of continuation (m = n − 1).

/// A vector field `dx/dt = f(t, x)` on ℝⁿ.
pub trait VectorField {
    /// Phase-space dimension n.
    fn dim(&self) -> usize;

    /// Writes `f(t, x)` into `dxdt` (both of length [`dim`](Self::dim)).
    fn eval(&self, t: f64, x: &[f64], dxdt: &mut [f64]);

    /// Re-imposes the invariants of the exact flow on `x` (for example, unit length
    /// of orientation vectors). The exact flow preserves them; fixed-step schemes
    /// call this after every step. The default does nothing.
    fn project(&self, _x: &mut [f64]) {}
}

/// A vector field with an analytic Jacobian.
pub trait Jacobian: VectorField {
    /// Writes `∂f_i/∂x_j` into `jac[i + n j]` (column-major, n = [`dim`](VectorField::dim)).
    fn jacobian(&self, t: f64, x: &[f64], jac: &mut [f64]);
}

impl<F: VectorField + ?Sized> VectorField for &F {
    fn dim(&self) -> usize {
        (**self).dim()
    }
    fn eval(&self, t: f64, x: &[f64], dxdt: &mut [f64]) {
        (**self).eval(t, x, dxdt)
    }
    fn project(&self, x: &mut [f64]) {
        (**self).project(x)
    }
}

impl<F: Jacobian + ?Sized> Jacobian for &F {
    fn jacobian(&self, t: f64, x: &[f64], jac: &mut [f64]) {
        (**self).jacobian(t, x, jac)
    }
}

/// A one-parameter group of linear symmetries g_φ = exp(φL) of a vector field,
/// F(g_φ x) = g_φ F(x) (e.g. rotations about an axis). Relative periodic orbits,
/// φ_T(x) = g_φ x, are found with it.
pub trait OneParameterSymmetry {
    /// Writes g_φ x into `out`.
    fn act(&self, phi: f64, x: &[f64], out: &mut [f64]);
    /// Writes the generator L x = d/dφ g_φ x at φ = 0 into `out`.
    fn generator(&self, x: &[f64], out: &mut [f64]);
}

/// Which zero crossings of an event function count.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Direction {
    /// `g` goes from negative to positive.
    Increasing,
    /// `g` goes from positive to negative.
    Decreasing,
    /// Either way.
    Either,
}

impl Direction {
    /// Whether a change of `g` from `g0` to `g1` is a crossing in this direction.
    pub fn crossed(self, g0: f64, g1: f64) -> bool {
        match self {
            Direction::Increasing => g0 < 0.0 && g1 >= 0.0,
            Direction::Decreasing => g0 > 0.0 && g1 <= 0.0,
            Direction::Either => (g0 < 0.0 && g1 >= 0.0) || (g0 > 0.0 && g1 <= 0.0),
        }
    }
}

/// A scalar function of the state whose zero crossings are events.
pub trait EventFunction {
    /// A short name, reported with the event (`"collision"`, `"divergence"`, ...).
    fn name(&self) -> &str;
    /// The value `g(t, x)`; an event is a crossing of zero in [`direction`](Self::direction).
    fn value(&self, t: f64, x: &[f64]) -> f64;
    /// Which crossings count (default: either).
    fn direction(&self) -> Direction {
        Direction::Either
    }
    /// Whether the integration stops at this event (default: yes).
    fn terminal(&self) -> bool {
        true
    }
    /// For a terminal event, the occurrence within one integration that stops it
    /// (default 1, the first; 2 stops at the second crossing, the earlier ones being
    /// recorded as non-terminal events).
    fn terminal_occurrence(&self) -> usize {
        1
    }
}

/// A map of phase space that is its own inverse, `S(S(x)) = x`.
///
/// As a *symmetry* of a field it satisfies `f(S x) = DS(x) f(x)`; as a *reversor*,
/// `f(S x) = −DS(x) f(x)`, so that `S` maps orbits to orbits traversed backwards.
pub trait Involution {
    /// Writes `S(x)` into `out`.
    fn apply(&self, x: &[f64], out: &mut [f64]);
}

/// A smooth map G: ℝⁿ → ℝᵐ with its Jacobian.
pub trait Map {
    /// Number of unknowns n.
    fn inputs(&self) -> usize;
    /// Number of equations m.
    fn outputs(&self) -> usize;
    /// Writes G(x) into `g` (length m).
    fn eval(&self, x: &[f64], g: &mut [f64]);
    /// Writes ∂G_i/∂x_j into `jac[i + m j]` (column-major m × n).
    fn jacobian(&self, x: &[f64], jac: &mut [f64]);
}

impl<M: Map + ?Sized> Map for &M {
    fn inputs(&self) -> usize {
        (**self).inputs()
    }
    fn outputs(&self) -> usize {
        (**self).outputs()
    }
    fn eval(&self, x: &[f64], g: &mut [f64]) {
        (**self).eval(x, g)
    }
    fn jacobian(&self, x: &[f64], jac: &mut [f64]) {
        (**self).jacobian(x, jac)
    }
}

#[cfg(test)]
mod tests {
    use super::Direction;

    #[test]
    fn crossing_directions() {
        assert!(Direction::Increasing.crossed(-1.0, 0.5));
        assert!(!Direction::Increasing.crossed(1.0, -0.5));
        assert!(Direction::Decreasing.crossed(1.0, 0.0));
        assert!(Direction::Either.crossed(1.0, -1.0));
        assert!(!Direction::Either.crossed(1.0, 2.0));
    }
}
