//! Test problems with known bifurcations, kept beside the solvers (as
//! [`crate::problems`] keeps flows with exact solutions). Each states its exact
//! special points; the tests measure the located ones against them.

use super::field::ParameterField;

/// ẋ = μ − x²: equilibria x = ±√μ meeting in a fold at (x, μ) = (0, 0); x = √μ is
/// stable (F_x = −2x), x = −√μ unstable.
#[derive(Clone, Copy, Debug, Default)]
pub struct FoldNormalForm;

impl ParameterField for FoldNormalForm {
    fn dim(&self) -> usize {
        1
    }
    fn eval(&self, x: &[f64], mu: f64, f: &mut [f64]) {
        f[0] = mu - x[0] * x[0];
    }
    fn jacobian(&self, x: &[f64], _mu: f64, jac: &mut [f64]) {
        jac[0] = -2.0 * x[0];
    }
    fn parameter_derivative(&self, _x: &[f64], _mu: f64, dmu: &mut [f64]) {
        dmu[0] = 1.0;
    }
}

/// ẋ = μx − x³: the branches x = 0 and μ = x² cross at the branch point (0, 0);
/// x = 0 is stable for μ < 0 and unstable for μ > 0, x = ±√μ stable.
#[derive(Clone, Copy, Debug, Default)]
pub struct PitchforkNormalForm;

impl ParameterField for PitchforkNormalForm {
    fn dim(&self) -> usize {
        1
    }
    fn eval(&self, x: &[f64], mu: f64, f: &mut [f64]) {
        f[0] = mu * x[0] - x[0].powi(3);
    }
    fn jacobian(&self, x: &[f64], mu: f64, jac: &mut [f64]) {
        jac[0] = mu - 3.0 * x[0] * x[0];
    }
    fn parameter_derivative(&self, x: &[f64], _mu: f64, dmu: &mut [f64]) {
        dmu[0] = x[0];
    }
}

/// The Bautin (generalised Hopf) normal form about a moving centre, with a
/// nonlinear unfolding: with c(μ) = c₀ + c₁μ + c₂μ², w = x − c(μ), r² = |w|²,
/// ν = (μ − μ_H) + k(μ − μ_H)² and g = ν + a r² + b r⁴,
///
/// ```text
///   F₁ = w₁ g − ω w₂,   F₂ = w₂ g + ω w₁,   i.e.  ṙ = r g(r),  θ̇ = ω.
/// ```
///
/// Equilibrium x = c(μ), eigenvalues ν ± iω: a Hopf point at μ = μ_H, x = c(μ_H)
/// (and one at ν = 0 on the other root, μ = μ_H − 1/k, if k ≠ 0). Cycles: r = R
/// with g(R) = 0, period 2π/ω, non-trivial multiplier exp((2π/ω)(2aR² + 4bR⁴));
/// for k = 0 and ab < 0 a fold of cycles at R² = −a/(2b), μ = μ_H + a²/(4b).
///
/// First Lyapunov coefficient (Kuznetsov's formula with ⟨q, q⟩ = ⟨p, q⟩ = 1): the
/// translation by c does not change F_x, B or C at the equilibrium; at w = 0 the
/// quadratic form B vanishes and C(u, v, w) = 2a[u(v·w) + v(u·w) + w(u·v)] (from
/// F = a w|w|², the r⁴ term being of order five); q = (1, −i)/√2 has q·q = 0,
/// q·q̄ = 1, so C(q, q, q̄) = 4a q, ⟨p, C⟩ = 4a and l₁ = 4a/(2ω) = 2a/ω. (The same
/// from the complex form: z = ⟨p, x⟩ obeys ż = (ν + iω)z + 2a z|z|², as
/// |x|² = 2|z|², so c₁ = 2a and l₁ = Re c₁/ω.)
#[derive(Clone, Copy, Debug)]
pub struct Bautin {
    /// Frequency ω.
    pub omega: f64,
    /// Cubic coefficient a (l₁ = 2a/ω).
    pub a: f64,
    /// Quintic coefficient b.
    pub b: f64,
    /// The Hopf parameter μ_H.
    pub mu_h: f64,
    /// Curvature k of the unfolding ν(μ).
    pub k: f64,
    /// Centre coefficients c₀, c₁, c₂ (c = c₀ + c₁μ + c₂μ²).
    pub centre: [[f64; 2]; 3],
}

impl Bautin {
    /// The plain form: μ_H = 0, k = 0, centre at the origin.
    pub fn plain(omega: f64, a: f64, b: f64) -> Self {
        Bautin {
            omega,
            a,
            b,
            mu_h: 0.0,
            k: 0.0,
            centre: [[0.0; 2]; 3],
        }
    }

    /// The exact first Lyapunov coefficient 2a/ω.
    pub fn first_lyapunov(&self) -> f64 {
        2.0 * self.a / self.omega
    }

    /// The centre c(μ), the equilibrium.
    pub fn centre_at(&self, mu: f64) -> [f64; 2] {
        let c = &self.centre;
        [0, 1].map(|i| c[0][i] + c[1][i] * mu + c[2][i] * mu * mu)
    }

    fn local(&self, x: &[f64], mu: f64) -> ([f64; 2], f64, [[f64; 2]; 2]) {
        let c = self.centre_at(mu);
        let w = [x[0] - c[0], x[1] - c[1]];
        let r2 = w[0] * w[0] + w[1] * w[1];
        let d = mu - self.mu_h;
        let g = d + self.k * d * d + self.a * r2 + self.b * r2 * r2;
        let h = 2.0 * self.a + 4.0 * self.b * r2;
        let j = [
            [g + h * w[0] * w[0], h * w[0] * w[1] - self.omega],
            [h * w[0] * w[1] + self.omega, g + h * w[1] * w[1]],
        ];
        (w, g, j)
    }
}

impl ParameterField for Bautin {
    fn dim(&self) -> usize {
        2
    }
    fn eval(&self, x: &[f64], mu: f64, f: &mut [f64]) {
        let (w, g, _) = self.local(x, mu);
        f[0] = w[0] * g - self.omega * w[1];
        f[1] = w[1] * g + self.omega * w[0];
    }
    fn jacobian(&self, x: &[f64], mu: f64, jac: &mut [f64]) {
        let (_, _, j) = self.local(x, mu);
        jac.copy_from_slice(&[j[0][0], j[1][0], j[0][1], j[1][1]]);
    }
    fn parameter_derivative(&self, x: &[f64], mu: f64, dmu: &mut [f64]) {
        // ∂F/∂μ = w ∂g/∂μ − F_x c′(μ).
        let (w, _, j) = self.local(x, mu);
        let dg = 1.0 + 2.0 * self.k * (mu - self.mu_h);
        let c = &self.centre;
        let dc = [0, 1].map(|i| c[1][i] + 2.0 * c[2][i] * mu);
        for i in 0..2 {
            dmu[i] = w[i] * dg - j[i][0] * dc[0] - j[i][1] * dc[1];
        }
    }
}

/// F₁ = μ − h(x₁) + β(x₂ − x₁²), F₂ = x₁² − x₂ with h(x₁) = x₁² − x₁⁴/2:
/// equilibria x₂ = x₁², μ = h(x₁); det F_x = h′(x₁) = 2x₁ − 2x₁³ there, so the folds
/// are at x₁ = 0 (μ = 0) and x₁ = ±1 (x₂ = 1, μ = 1/2).
#[derive(Clone, Copy, Debug)]
pub struct QuarticFold {
    /// The coupling β.
    pub beta: f64,
}

impl ParameterField for QuarticFold {
    fn dim(&self) -> usize {
        2
    }
    fn eval(&self, x: &[f64], mu: f64, f: &mut [f64]) {
        let h = x[0] * x[0] - 0.5 * x[0].powi(4);
        f[0] = mu - h + self.beta * (x[1] - x[0] * x[0]);
        f[1] = x[0] * x[0] - x[1];
    }
    fn jacobian(&self, x: &[f64], _mu: f64, jac: &mut [f64]) {
        let dh = 2.0 * x[0] - 2.0 * x[0].powi(3);
        jac.copy_from_slice(&[-dh - 2.0 * self.beta * x[0], 2.0 * x[0], self.beta, -1.0]);
    }
    fn parameter_derivative(&self, _x: &[f64], _mu: f64, dmu: &mut [f64]) {
        dmu.copy_from_slice(&[1.0, 0.0]);
    }
}

/// ẋ = μx + y, ẏ = x + μy: eigenvalues μ ± 1, so the Hopf test function
/// λ₁ + λ₂ = 2μ changes sign at μ = 0 with real eigenvalues ±1: a neutral saddle,
/// not a Hopf point. (Branch points at μ = ±1.)
#[derive(Clone, Copy, Debug, Default)]
pub struct NeutralSaddle;

impl ParameterField for NeutralSaddle {
    fn dim(&self) -> usize {
        2
    }
    fn eval(&self, x: &[f64], mu: f64, f: &mut [f64]) {
        f[0] = mu * x[0] + x[1];
        f[1] = x[0] + mu * x[1];
    }
    fn jacobian(&self, _x: &[f64], mu: f64, jac: &mut [f64]) {
        jac.copy_from_slice(&[mu, 1.0, 1.0, mu]);
    }
    fn parameter_derivative(&self, x: &[f64], _mu: f64, dmu: &mut [f64]) {
        dmu.copy_from_slice(&x[..2]);
    }
}

/// ẋ = μx − ωy + f(x, y), ẏ = ωx + μy + g(x, y) with
/// f = p₁x² + p₂xy + p₃y² + p₄x³ + p₅xy², g = q₁x² + q₂xy + q₃y² + q₄x²y + q₅y³:
/// the origin is an equilibrium for all μ with eigenvalues μ ± iω, a Hopf point at
/// μ = 0. The cubic coefficient of ṙ = a r³ + … is Guckenheimer & Holmes' (1983,
/// eq. (3.4.11)) a = [f_xxx + f_xyy + g_xxy + g_yyy]/16 + [f_xy(f_xx + f_yy) −
/// g_xy(g_xx + g_yy) − f_xx g_xx + f_yy g_yy]/(16ω), and l₁ = 2a/ω in Kuznetsov's
/// normalisation ⟨q, q⟩ = 1 (as for [`Bautin`], where ṙ = a r³ gives l₁ = 2a/ω).
#[derive(Clone, Copy, Debug)]
pub struct QuadraticHopf {
    /// Frequency ω.
    pub omega: f64,
    /// p₁ … p₅.
    pub p: [f64; 5],
    /// q₁ … q₅.
    pub q: [f64; 5],
}

impl QuadraticHopf {
    /// l₁ = 2a/ω with a from Guckenheimer & Holmes' formula.
    pub fn first_lyapunov(&self) -> f64 {
        let (p, q, w) = (self.p, self.q, self.omega);
        let (fxx, fxy, fyy, fxxx, fxyy) = (2.0 * p[0], p[1], 2.0 * p[2], 6.0 * p[3], 2.0 * p[4]);
        let (gxx, gxy, gyy, gxxy, gyyy) = (2.0 * q[0], q[1], 2.0 * q[2], 2.0 * q[3], 6.0 * q[4]);
        let a = (fxxx + fxyy + gxxy + gyyy) / 16.0
            + (fxy * (fxx + fyy) - gxy * (gxx + gyy) - fxx * gxx + fyy * gyy) / (16.0 * w);
        2.0 * a / w
    }
}

impl ParameterField for QuadraticHopf {
    fn dim(&self) -> usize {
        2
    }
    fn eval(&self, x: &[f64], mu: f64, f: &mut [f64]) {
        let (a, b, p, q) = (x[0], x[1], self.p, self.q);
        f[0] = mu * a - self.omega * b
            + p[0] * a * a
            + p[1] * a * b
            + p[2] * b * b
            + p[3] * a.powi(3)
            + p[4] * a * b * b;
        f[1] = self.omega * a
            + mu * b
            + q[0] * a * a
            + q[1] * a * b
            + q[2] * b * b
            + q[3] * a * a * b
            + q[4] * b.powi(3);
    }
    fn jacobian(&self, x: &[f64], mu: f64, jac: &mut [f64]) {
        let (a, b, p, q) = (x[0], x[1], self.p, self.q);
        jac[0] = mu + 2.0 * p[0] * a + p[1] * b + 3.0 * p[3] * a * a + p[4] * b * b;
        jac[1] = self.omega + 2.0 * q[0] * a + q[1] * b + 2.0 * q[3] * a * b;
        jac[2] = -self.omega + p[1] * a + 2.0 * p[2] * b + 2.0 * p[4] * a * b;
        jac[3] = mu + q[1] * a + 2.0 * q[2] * b + q[3] * a * a + 3.0 * q[4] * b * b;
    }
    fn parameter_derivative(&self, x: &[f64], _mu: f64, dmu: &mut [f64]) {
        dmu.copy_from_slice(&x[..2]);
    }
}
