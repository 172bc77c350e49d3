//! Test problems with known solutions, kept beside the solvers (as diffsol keeps
//! its test problems with reference solutions). Each gives its exact flow so that
//! tests can measure errors and convergence orders against it.

use cohesion_model::{Jacobian, VectorField};

/// The harmonic oscillator `x' = v, v' = −ω² x`.
///
/// Exact flow: `x(t) = x₀ cos ωt + (v₀/ω) sin ωt`, `v(t) = −x₀ ω sin ωt + v₀ cos ωt`;
/// its fundamental matrix is the same rotation-like matrix, and the energy
/// `v² + ω² x²` is conserved.
#[derive(Clone, Copy, Debug)]
pub struct HarmonicOscillator {
    /// Angular frequency ω.
    pub omega: f64,
}

impl HarmonicOscillator {
    /// Exact state at time `t` from `x0` at time 0.
    pub fn exact(&self, x0: &[f64], t: f64) -> [f64; 2] {
        let (s, c) = (self.omega * t).sin_cos();
        [
            x0[0] * c + x0[1] / self.omega * s,
            -x0[0] * self.omega * s + x0[1] * c,
        ]
    }

    /// Exact fundamental matrix at time `t`, column-major.
    pub fn exact_fundamental(&self, t: f64) -> [f64; 4] {
        let (s, c) = (self.omega * t).sin_cos();
        [c, -self.omega * s, s / self.omega, c]
    }
}

impl VectorField for HarmonicOscillator {
    fn dim(&self) -> usize {
        2
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        dxdt[0] = x[1];
        dxdt[1] = -self.omega * self.omega * x[0];
    }
}

impl Jacobian for HarmonicOscillator {
    fn jacobian(&self, _t: f64, _x: &[f64], jac: &mut [f64]) {
        jac.copy_from_slice(&[0.0, -self.omega * self.omega, 1.0, 0.0]);
    }
}

/// The Hopf normal form (supercritical, μ > 0)
///
/// ```text
///   x' = μx − ωy − x(x² + y²),   y' = ωx + μy − y(x² + y²),
/// ```
///
/// i.e. r' = r(μ − r²), φ' = ω. Its limit cycle has radius √μ and period 2π/ω;
/// the Floquet multipliers are 1 and exp(−2μ · 2π/ω). Exact flow:
/// r(t)² = μ r₀² / (r₀² + (μ − r₀²) e^{−2μt}), φ(t) = φ₀ + ωt.
#[derive(Clone, Copy, Debug)]
pub struct HopfNormalForm {
    /// Growth parameter μ (cycle radius √μ).
    pub mu: f64,
    /// Angular frequency ω.
    pub omega: f64,
}

impl HopfNormalForm {
    /// Exact state at time `t` from `x0` at time 0.
    pub fn exact(&self, x0: &[f64], t: f64) -> [f64; 2] {
        let r02 = x0[0] * x0[0] + x0[1] * x0[1];
        let r2 = self.mu * r02 / (r02 + (self.mu - r02) * (-2.0 * self.mu * t).exp());
        let phi = x0[1].atan2(x0[0]) + self.omega * t;
        let r = r2.sqrt();
        [r * phi.cos(), r * phi.sin()]
    }

    /// The period of the limit cycle, 2π/ω.
    pub fn period(&self) -> f64 {
        std::f64::consts::TAU / self.omega
    }

    /// The non-trivial Floquet multiplier, exp(−4πμ/ω).
    pub fn multiplier(&self) -> f64 {
        (-2.0 * self.mu * self.period()).exp()
    }
}

impl VectorField for HopfNormalForm {
    fn dim(&self) -> usize {
        2
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        let r2 = x[0] * x[0] + x[1] * x[1];
        dxdt[0] = self.mu * x[0] - self.omega * x[1] - x[0] * r2;
        dxdt[1] = self.omega * x[0] + self.mu * x[1] - x[1] * r2;
    }
}

impl Jacobian for HopfNormalForm {
    fn jacobian(&self, _t: f64, x: &[f64], jac: &mut [f64]) {
        let (a, b) = (x[0], x[1]);
        let r2 = a * a + b * b;
        // Column-major: [∂f0/∂x, ∂f1/∂x, ∂f0/∂y, ∂f1/∂y].
        jac[0] = self.mu - r2 - 2.0 * a * a;
        jac[1] = self.omega - 2.0 * a * b;
        jac[2] = -self.omega - 2.0 * a * b;
        jac[3] = self.mu - r2 - 2.0 * b * b;
    }
}

/// Scalar logistic growth `x' = x(1 − x)`, exact `x(t) = x₀ eᵗ / (1 − x₀ + x₀ eᵗ)`;
/// the level `x = 1/2` is crossed from `x₀ < 1/2` at `t* = ln((1 − x₀)/x₀)`, a
/// reference for event location.
#[derive(Clone, Copy, Debug, Default)]
pub struct Logistic;

impl Logistic {
    /// Exact solution from `x0` at time 0.
    pub fn exact(x0: f64, t: f64) -> f64 {
        x0 * t.exp() / (1.0 - x0 + x0 * t.exp())
    }
    /// Time at which the solution from `x0 < 1/2` crosses 1/2.
    pub fn half_time(x0: f64) -> f64 {
        ((1.0 - x0) / x0).ln()
    }
}

impl VectorField for Logistic {
    fn dim(&self) -> usize {
        1
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        dxdt[0] = x[0] * (1.0 - x[0]);
    }
}

/// Finite-time blow-up `x' = x²`, exact `x(t) = x₀ / (1 − x₀ t)`: from x₀ > 0 the
/// solution is singular at `t = 1/x₀`, a reference for integrators that must stop
/// there with an error rather than crawl (or pass through it).
#[derive(Clone, Copy, Debug, Default)]
pub struct BlowUp;

impl BlowUp {
    /// Exact solution from `x0` at time 0 (for t < 1/x₀).
    pub fn exact(x0: f64, t: f64) -> f64 {
        x0 / (1.0 - x0 * t)
    }
}

impl VectorField for BlowUp {
    fn dim(&self) -> usize {
        1
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        dxdt[0] = x[0] * x[0];
    }
}

/// The circle x² + y² = r², as a curve G(x, y) = 0 for continuation. Its folds with
/// respect to x are at (±r, 0), where the tangent (−y, x) has a vanishing x component.
#[derive(Clone, Copy, Debug)]
pub struct Circle {
    /// Radius r.
    pub r: f64,
}

impl cohesion_model::Map for Circle {
    fn inputs(&self) -> usize {
        2
    }
    fn outputs(&self) -> usize {
        1
    }
    fn eval(&self, x: &[f64], g: &mut [f64]) {
        g[0] = x[0] * x[0] + x[1] * x[1] - self.r * self.r;
    }
    fn jacobian(&self, x: &[f64], jac: &mut [f64]) {
        jac[0] = 2.0 * x[0];
        jac[1] = 2.0 * x[1];
    }
}

/// The pitchfork G(x, λ) = x (λ − x²): the trivial branch x = 0 and the parabola
/// λ = x² cross at the simple branch point (0, 0) with tangents (0, 1) and (1, 0).
#[derive(Clone, Copy, Debug, Default)]
pub struct Pitchfork;

impl cohesion_model::Map for Pitchfork {
    fn inputs(&self) -> usize {
        2
    }
    fn outputs(&self) -> usize {
        1
    }
    fn eval(&self, x: &[f64], g: &mut [f64]) {
        g[0] = x[0] * (x[1] - x[0] * x[0]);
    }
    fn jacobian(&self, x: &[f64], jac: &mut [f64]) {
        jac[0] = x[1] - 3.0 * x[0] * x[0];
        jac[1] = x[0];
    }
}

/// A square system with the known root (√2, √2): x² + y² = 4, x = y.
#[derive(Clone, Copy, Debug, Default)]
pub struct CircleAndLine;

impl cohesion_model::Map for CircleAndLine {
    fn inputs(&self) -> usize {
        2
    }
    fn outputs(&self) -> usize {
        2
    }
    fn eval(&self, x: &[f64], g: &mut [f64]) {
        g[0] = x[0] * x[0] + x[1] * x[1] - 4.0;
        g[1] = x[0] - x[1];
    }
    fn jacobian(&self, x: &[f64], jac: &mut [f64]) {
        jac.copy_from_slice(&[2.0 * x[0], 1.0, 2.0 * x[1], -1.0]);
    }
}

/// A twist system in the plane, x' = −ω(r) y, y' = ω(r) x with ω(r) = 1 + r²:
/// every circle is a periodic orbit, of period T(r) = 2π/(1 + r²), so the orbits
/// form a one-parameter family with a period–amplitude shear. Its monodromy matrix
/// at (r, 0) is I + N with N nilpotent, a 2 × 2 Jordan block at the double
/// multiplier 1 (see [`Twist::monodromy`]).
#[derive(Clone, Copy, Debug, Default)]
pub struct Twist;

impl Twist {
    /// Angular frequency on the circle of radius r.
    pub fn omega(r: f64) -> f64 {
        1.0 + r * r
    }
    /// Period of the circle of radius r.
    pub fn period(r: f64) -> f64 {
        std::f64::consts::TAU / Self::omega(r)
    }
    /// Exact monodromy matrix (column-major) of the orbit through (r, 0): the flow
    /// maps (r + δr, 0) to angle T(r)ω(r + δr) = 2π + T(r)·2rδr, so
    /// M = [[1, 0], [2 r² T(r), 1]] in (x, y) at (r, 0).
    pub fn monodromy(r: f64) -> [f64; 4] {
        [1.0, 2.0 * r * r * Self::period(r), 0.0, 1.0]
    }
}

impl VectorField for Twist {
    fn dim(&self) -> usize {
        2
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        let w = Self::omega(x[0].hypot(x[1]));
        dxdt[0] = -w * x[1];
        dxdt[1] = w * x[0];
    }
}

impl Jacobian for Twist {
    fn jacobian(&self, _t: f64, x: &[f64], jac: &mut [f64]) {
        let (a, b) = (x[0], x[1]);
        let w = 1.0 + a * a + b * b;
        // f = (−w b, w a), ∂w/∂a = 2a, ∂w/∂b = 2b.
        jac[0] = -2.0 * a * b;
        jac[1] = w + 2.0 * a * a;
        jac[2] = -w - 2.0 * b * b;
        jac[3] = 2.0 * a * b;
    }
}

/// The pendulum θ'' = −sin θ, state (θ, p). The saddles (±π, 0) (eigenvalues ±1,
/// eigenvectors (1, ±1)) are joined by the separatrix θ(t) = 4 arctan(eᵗ) − π,
/// p(t) = 2 sech t, on which the energy p²/2 − cos θ equals 1.
#[derive(Clone, Copy, Debug, Default)]
pub struct Pendulum;

impl Pendulum {
    /// The energy p²/2 − cos θ.
    pub fn energy(x: &[f64]) -> f64 {
        0.5 * x[1] * x[1] - x[0].cos()
    }
}

impl VectorField for Pendulum {
    fn dim(&self) -> usize {
        2
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        dxdt[0] = x[1];
        dxdt[1] = -x[0].sin();
    }
}

impl Jacobian for Pendulum {
    fn jacobian(&self, _t: f64, x: &[f64], jac: &mut [f64]) {
        jac.copy_from_slice(&[0.0, -x[0].cos(), 1.0, 0.0]);
    }
}

/// Two uncoupled Stuart–Landau oscillators z_k' = (μ − |z_k|²) z_k + i ω_k z_k,
/// state (Re z₁, Im z₁, Re z₂, Im z₂), with the diagonal S¹ symmetry
/// (z₁, z₂) → e^{iφ}(z₁, z₂).
///
/// Known answer: the torus |z₁|² = |z₂|² = μ carries a relative periodic orbit
/// (periodic in the quotient: the phase difference turns at ω₂ − ω₁) of period
/// T = 2π/|ω₂ − ω₁| and shift ω₁T; its multipliers are 1 (flow), 1 (group) and
/// e^{−2μT} twice (each amplitude relaxes at rate 2μ).
#[derive(Clone, Copy, Debug)]
pub struct TwoOscillators {
    /// Growth rate μ > 0.
    pub mu: f64,
    /// Frequency of the first oscillator.
    pub omega1: f64,
    /// Frequency of the second oscillator.
    pub omega2: f64,
}

impl VectorField for TwoOscillators {
    fn dim(&self) -> usize {
        4
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        for (k, w) in [(0, self.omega1), (2, self.omega2)] {
            let (a, b) = (x[k], x[k + 1]);
            let g = self.mu - a * a - b * b;
            dxdt[k] = g * a - w * b;
            dxdt[k + 1] = g * b + w * a;
        }
    }
}

impl Jacobian for TwoOscillators {
    fn jacobian(&self, _t: f64, x: &[f64], jac: &mut [f64]) {
        jac.iter_mut().for_each(|v| *v = 0.0);
        for (k, w) in [(0, self.omega1), (2, self.omega2)] {
            let (a, b) = (x[k], x[k + 1]);
            let g = self.mu - a * a - b * b;
            // Rows k, k+1; columns k, k+1 (column-major, n = 4).
            jac[k + 4 * k] = g - 2.0 * a * a;
            jac[k + 4 * (k + 1)] = -2.0 * a * b - w;
            jac[k + 1 + 4 * k] = -2.0 * a * b + w;
            jac[k + 1 + 4 * (k + 1)] = g - 2.0 * b * b;
        }
    }
}

impl cohesion_model::OneParameterSymmetry for TwoOscillators {
    fn act(&self, phi: f64, x: &[f64], out: &mut [f64]) {
        let (s, c) = phi.sin_cos();
        for k in [0, 2] {
            out[k] = c * x[k] - s * x[k + 1];
            out[k + 1] = s * x[k] + c * x[k + 1];
        }
    }
    fn generator(&self, x: &[f64], out: &mut [f64]) {
        for k in [0, 2] {
            out[k] = -x[k + 1];
            out[k + 1] = x[k];
        }
    }
}
