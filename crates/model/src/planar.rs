//! The symmetry-reduced planar pair field F(Δx, Δy, Δθ) (paper §III.A) and its
//! analytic Jacobian.
//!
//! # Convention
//! Swimmer 1 is at the origin pointing along +y, **n**₁ = (0, 1). Swimmer 2's centre
//! is at **d** = (Δx, Δy) in swimmer 1's body frame and its orientation is **n**₁
//! rotated counter-clockwise by Δθ: **n**₂ = (−sin Δθ, cos Δθ). A heading θ means
//! **n** = (−sin θ, cos θ); the angular velocity ω = dθ/dt satisfies
//! d**n**/dt = ω J**n** with J the counter-clockwise quarter turn.
//!
//! # The field
//! With sources **f**ᵢ and sinks **b**ᵢ, write K_ab = u(**a**₁ − **b**₂) for the four
//! displacements from swimmer 2's charges to swimmer 1's (a, b ∈ {f, b}). By the
//! oddness of the kernel the reverse interactions are the same four vectors, and
//!
//! ```text
//!   V₂ − V₁ = n₂ − n₁ − K_ff + K_bb                     (relative centre velocity)
//!   Δ₁ = v_f,1 − v_b,1 = K_ff − K_fb − K_bf + K_bb,      Δ₂ = −Δ₁
//!   ω₁ = Δ₁ · J n₁,   ω₂ = Δ₂ · J n₂                    (paper eq. 10 projected)
//! ```
//!
//! The body frame rotates with ω₁, so (d/dt) **d** = (V₂ − V₁) − ω₁ J **d**:
//!
//! ```text
//!   dΔx/dt = (V₂ − V₁)_x + ω₁ Δy
//!   dΔy/dt = (V₂ − V₁)_y − ω₁ Δx
//!   dΔθ/dt = ω₂ − ω₁
//! ```
//!
//! At Δθ = 0 this vanishes exactly where ω₁ = 0, which is the paper's implicit
//! boundary equation (eq. 13 in 3D, eq. 14 in 2D).

use std::marker::PhantomData;

use nalgebra::{Matrix2, Vector2};

use crate::dynamics::{Jacobian, VectorField};
use crate::kernel::Kernel;
use crate::parameters::PairParameters;
use crate::unequal;

/// Quarter turn counter-clockwise: J(x, y) = (−y, x).
#[inline]
pub fn perp(v: &Vector2<f64>) -> Vector2<f64> {
    Vector2::new(-v.y, v.x)
}

/// Unit heading vector for the angle θ measured counter-clockwise from +y.
#[inline]
pub fn heading(theta: f64) -> Vector2<f64> {
    let (s, c) = theta.sin_cos();
    // `+ 0.0` turns −0 into +0 so that output files do not show "-0".
    Vector2::new(-s + 0.0, c)
}

/// The reduced planar field of a pair of source–sink swimmers with kernel `K`:
/// identical ones ([`new`](Self::new)), or swimmer 2 of its own speed and length
/// ([`with_parameters`](Self::with_parameters), the field of [`crate::unequal`]).
#[derive(Clone, Copy, Debug, Default)]
pub struct PlanarPair<K: Kernel> {
    params: PairParameters,
    _kernel: PhantomData<K>,
}

/// Body-frame kinematics of the pair at a reduced state: what the reconstruction of
/// the lab-frame motion needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairKinematics {
    /// Velocity of swimmer 1's centre in its own body frame.
    pub v1: Vector2<f64>,
    /// Velocity of swimmer 2's centre in swimmer 1's body frame.
    pub v2: Vector2<f64>,
    /// Angular velocity of swimmer 1.
    pub omega1: f64,
    /// Angular velocity of swimmer 2.
    pub omega2: f64,
}

struct Geometry {
    d: Vector2<f64>,
    n2: Vector2<f64>,
    t2: Vector2<f64>,
    r: [Vector2<f64>; 4], // ff, fb, bf, bb
}

impl Geometry {
    #[inline]
    fn new(q: &[f64; 3]) -> Self {
        let d = Vector2::new(q[0], q[1]);
        let n2 = heading(q[2]);
        let f1 = Vector2::new(0.0, 0.5);
        let b1 = Vector2::new(0.0, -0.5);
        let f2 = d + n2 * 0.5;
        let b2 = d - n2 * 0.5;
        Geometry {
            d,
            n2,
            t2: perp(&n2),
            r: [f1 - f2, f1 - b2, b1 - f2, b1 - b2],
        }
    }
}

/// The general kinematics as [`PairKinematics`].
fn to_pair(k: unequal::Kin<f64>) -> PairKinematics {
    PairKinematics {
        v1: k.v1.into(),
        v2: k.v2.into(),
        omega1: k.w1,
        omega2: k.w2,
    }
}

const N1: Vector2<f64> = Vector2::new(0.0, 1.0);
const T1: Vector2<f64> = Vector2::new(-1.0, 0.0);

impl<K: Kernel> PlanarPair<K> {
    /// The reduced field of identical swimmers for kernel `K`.
    pub fn new() -> Self {
        Self::with_parameters(PairParameters::IDENTICAL)
    }

    /// The reduced field with swimmer 2's speed and length ratios `params`.
    pub fn with_parameters(params: PairParameters) -> Self {
        PlanarPair {
            params,
            _kernel: PhantomData,
        }
    }

    /// Swimmer 2's speed and length relative to swimmer 1.
    pub fn parameters(&self) -> PairParameters {
        self.params
    }

    /// The general field of [`crate::unequal`] at these parameters.
    fn unequal(&self, q: &[f64; 3]) -> ([f64; 3], unequal::Kin<f64>) {
        let p = self.params;
        unequal::field_and_kinematics::<K, f64>(*q, p.speed_ratio, p.length_ratio)
    }

    /// Centre velocities and angular velocities of both swimmers, in swimmer 1's
    /// body frame.
    pub fn kinematics(&self, q: &[f64; 3]) -> PairKinematics {
        if !self.params.is_identical() {
            return to_pair(self.unequal(q).1);
        }
        let g = Geometry::new(q);
        let [kff, kfb, kbf, kbb] = g.r.map(|r| K::velocity(&r));
        let delta1 = kff - kfb - kbf + kbb;
        PairKinematics {
            v1: N1 + (kff - kfb + kbf - kbb) * 0.5,
            v2: g.n2 + (kbf - kff + kbb - kfb) * 0.5,
            omega1: delta1.dot(&T1),
            omega2: -delta1.dot(&g.t2),
        }
    }

    /// F(q) and the kinematics at q from one set of the four interactions: the
    /// values of [`field`](Self::field) and [`kinematics`](Self::kinematics), bit for
    /// bit (the same expressions), at the cost of one of them (the lab-frame
    /// reconstruction needs both at every evaluation).
    #[inline]
    pub fn field_and_kinematics(&self, q: &[f64; 3]) -> ([f64; 3], PairKinematics) {
        if !self.params.is_identical() {
            let (f, k) = self.unequal(q);
            return (f, to_pair(k));
        }
        let g = Geometry::new(q);
        let [kff, kfb, kbf, kbb] = g.r.map(|r| K::velocity(&r));
        let s = g.n2 - N1 - kff + kbb;
        let delta1 = kff - kfb - kbf + kbb;
        let w1 = delta1.dot(&T1);
        let w2 = -delta1.dot(&g.t2);
        let kin = PairKinematics {
            v1: N1 + (kff - kfb + kbf - kbb) * 0.5,
            v2: g.n2 + (kbf - kff + kbb - kfb) * 0.5,
            omega1: w1,
            omega2: w2,
        };
        ([s.x + w1 * g.d.y, s.y - w1 * g.d.x, w2 - w1], kin)
    }

    /// F(q): the first part of [`field_and_kinematics`](Self::field_and_kinematics)
    /// (inlined, the kinematics it does not use are not computed).
    #[inline]
    pub fn field(&self, q: &[f64; 3]) -> [f64; 3] {
        self.field_and_kinematics(q).0
    }

    /// F(q), its Jacobian `jac[i][j] = ∂F_i/∂q_j` and its derivatives
    /// [∂F/∂u, ∂F/∂λ] in the speed and length ratios, by dual numbers
    /// ([`crate::unequal::derivatives`]; at any parameters, identical ones included).
    pub fn field_and_parameter_derivatives(
        &self,
        q: &[f64; 3],
    ) -> ([f64; 3], [[f64; 3]; 3], [[f64; 3]; 2]) {
        unequal::derivatives::<K>(q, &self.params)
    }

    /// F(q) and its Jacobian `jac[i][j] = ∂F_i/∂q_j` (row-major): analytic for
    /// identical swimmers, by dual numbers otherwise.
    pub fn field_and_jacobian(&self, q: &[f64; 3]) -> ([f64; 3], [[f64; 3]; 3]) {
        if !self.params.is_identical() {
            let (f, j, _) = self.field_and_parameter_derivatives(q);
            return (f, j);
        }
        let g = Geometry::new(q);
        let [kff, kfb, kbf, kbb] = g.r.map(|r| K::velocity(&r));
        let [gff, gfb, gbf, gbb] = g.r.map(|r| K::gradient(&r));
        let (d, n2, t2) = (g.d, g.n2, g.t2);

        let s = n2 - N1 - kff + kbb;
        let delta1 = kff - kfb - kbf + kbb;
        let w1 = delta1.dot(&T1);
        let w2 = -delta1.dot(&t2);

        // ∂r_ab/∂d = −I for all four; ∂r_ab/∂θ = −t₂/2 (b = f) or +t₂/2 (b = b).
        let ds_dd: Matrix2<f64> = gff - gbb;
        let ds_dth = t2 + (gff + gbb) * t2 * 0.5;
        let a: Matrix2<f64> = -gff + gfb + gbf - gbb; // ∂Δ₁/∂d (symmetric)
        let ddelta_dth = (-gff - gfb + gbf + gbb) * t2 * 0.5;

        let dw1 = [(a * T1).x, (a * T1).y, ddelta_dth.dot(&T1)];
        let dw2 = [
            -(a * t2).x,
            -(a * t2).y,
            -ddelta_dth.dot(&t2) + delta1.dot(&n2), // ∂t₂/∂θ = −n₂
        ];

        let f = [s.x + w1 * d.y, s.y - w1 * d.x, w2 - w1];
        let jac = [
            [
                ds_dd[(0, 0)] + d.y * dw1[0],
                ds_dd[(0, 1)] + d.y * dw1[1] + w1,
                ds_dth.x + d.y * dw1[2],
            ],
            [
                ds_dd[(1, 0)] - d.x * dw1[0] - w1,
                ds_dd[(1, 1)] - d.x * dw1[1],
                ds_dth.y - d.x * dw1[2],
            ],
            [dw2[0] - dw1[0], dw2[1] - dw1[1], dw2[2] - dw1[2]],
        ];
        (f, jac)
    }
}

impl<K: Kernel> VectorField for PlanarPair<K> {
    fn dim(&self) -> usize {
        3
    }
    #[inline]
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        dxdt.copy_from_slice(&self.field(&[x[0], x[1], x[2]]));
    }
}

impl<K: Kernel> Jacobian for PlanarPair<K> {
    fn jacobian(&self, _t: f64, x: &[f64], jac: &mut [f64]) {
        let (_, j) = self.field_and_jacobian(&[x[0], x[1], x[2]]);
        for (c, col) in jac.chunks_exact_mut(3).enumerate() {
            for (r, v) in col.iter_mut().enumerate() {
                *v = j[r][c];
            }
        }
    }
}
