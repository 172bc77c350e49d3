//! Test flows whose cycle r = 1, z = 0 (θ̇ = 1, period 2π) has known multipliers,
//! built in tube coordinates: (x, y) = r(cos θ, sin θ), ρ = r − 1, u = (ρ, z) and
//! u̇ = M(θ, μ) u, in Cartesian (x, y, z): ẋ = ρ̇ cos θ − y, ẏ = ρ̇ sin θ + x, ż = u̇₂.
//! The normal dynamics are linear, so the multipliers are those of u over one turn.
//!
//! * [`TwistedTube`] (period doubling): with ξ = R(−θ/2) u the normal frame turns by
//!   half a turn per period and ξ̇ = diag(μ, −1) ξ; so M = ½J + R(θ/2) diag(μ, −1)
//!   R(θ/2)ᵀ (J the rotation generator) and u(2π) = R(π) e^{2π diag(μ, −1)} u(0):
//!   multipliers 1, −e^{2πμ}, −e^{−2π}: one through −1 at μ = 0.
//! * [`RotatingTube`] (Neimark–Sacker): M = [[μ, −β], [β, μ]], multipliers 1 and
//!   e^{2π(μ ± iβ)}: a complex pair through the unit circle at μ = 0, at the angle
//!   2πβ (mod 2π).
//!
//! (Linear normal dynamics make these bifurcations degenerate, a continuum of
//! period-2 orbits or of invariant tori at μ = 0; they test the location of the
//! multiplier crossing, which is exact.)

use super::field::ParameterField;

/// M, ∂M/∂cos θ, ∂M/∂sin θ and ∂M/∂μ.
type Transverse = [[[f64; 2]; 2]; 4];

/// F, F_x (row-major) and F_μ of the tube flow with transverse matrix `m`.
fn tube(q: &[f64], m: &Transverse) -> ([f64; 3], [[f64; 3]; 3], [f64; 3]) {
    let r = q[0].hypot(q[1]);
    let (c, s) = (q[0] / r, q[1] / r);
    let u = [r - 1.0, q[2]];
    let du = [[c, s, 0.0], [0.0, 0.0, 1.0]];
    let dc = [s * s / r, -c * s / r, 0.0];
    let ds = [-c * s / r, c * c / r, 0.0];
    let mut ud = [0.0; 2];
    let mut dud = [[0.0; 3]; 2];
    let mut udmu = [0.0; 2];
    for i in 0..2 {
        for k in 0..2 {
            ud[i] += m[0][i][k] * u[k];
            udmu[i] += m[3][i][k] * u[k];
            for (l, d) in dud[i].iter_mut().enumerate() {
                *d += (m[1][i][k] * dc[l] + m[2][i][k] * ds[l]) * u[k] + m[0][i][k] * du[k][l];
            }
        }
    }
    let f = [ud[0] * c - q[1], ud[0] * s + q[0], ud[1]];
    let mut j = [[0.0; 3]; 3];
    for l in 0..3 {
        j[0][l] = dud[0][l] * c + ud[0] * dc[l];
        j[1][l] = dud[0][l] * s + ud[0] * ds[l];
        j[2][l] = dud[1][l];
    }
    j[0][1] -= 1.0;
    j[1][0] += 1.0;
    (f, j, [udmu[0] * c, udmu[0] * s, udmu[1]])
}

fn column_major(j: &[[f64; 3]; 3], jac: &mut [f64]) {
    for r in 0..3 {
        for c in 0..3 {
            jac[r + 3 * c] = j[r][c];
        }
    }
}

macro_rules! tube_field {
    ($t:ty) => {
        impl ParameterField for $t {
            fn dim(&self) -> usize {
                3
            }
            fn eval(&self, x: &[f64], mu: f64, f: &mut [f64]) {
                f.copy_from_slice(&tube(x, &self.transverse(x, mu)).0);
            }
            fn jacobian(&self, x: &[f64], mu: f64, jac: &mut [f64]) {
                column_major(&tube(x, &self.transverse(x, mu)).1, jac);
            }
            fn parameter_derivative(&self, x: &[f64], mu: f64, dmu: &mut [f64]) {
                dmu.copy_from_slice(&tube(x, &self.transverse(x, mu)).2);
            }
        }
    };
}

/// The period-doubling tube (see the module documentation).
#[derive(Clone, Copy, Debug, Default)]
pub struct TwistedTube;

impl TwistedTube {
    fn transverse(&self, x: &[f64], mu: f64) -> Transverse {
        let r = x[0].hypot(x[1]);
        let (c, s) = (x[0] / r, x[1] / r);
        let (p, h) = (mu + 1.0, 0.5);
        let (s11, s22, s12) = (
            ((mu - 1.0) + p * c) * h,
            ((mu - 1.0) - p * c) * h,
            p * s * h,
        );
        [
            [[s11, s12 - h], [s12 + h, s22]],
            [[p * h, 0.0], [0.0, -p * h]],
            [[0.0, p * h], [p * h, 0.0]],
            [[(1.0 + c) * h, s * h], [s * h, (1.0 - c) * h]],
        ]
    }
}

tube_field!(TwistedTube);

/// The Neimark–Sacker tube (see the module documentation).
#[derive(Clone, Copy, Debug)]
pub struct RotatingTube {
    /// Rotation rate β of the normal plane (multiplier angle 2πβ).
    pub beta: f64,
}

impl RotatingTube {
    fn transverse(&self, _x: &[f64], mu: f64) -> Transverse {
        let z = [[0.0; 2]; 2];
        [
            [[mu, -self.beta], [self.beta, mu]],
            z,
            z,
            [[1.0, 0.0], [0.0, 1.0]],
        ]
    }
}

tube_field!(RotatingTube);
