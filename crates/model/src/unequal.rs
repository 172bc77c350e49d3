//! The reduced planar field of two unequal swimmers (speed ratio u, length ratio λ;
//! [`crate::parameters`]), written once over [`Real`] so that dual numbers give its
//! Jacobian and its derivatives in u and λ exactly.
//!
//! # The field
//! In the convention of [`crate::planar`] (swimmer 1 at the origin along
//! **n**₁ = (0, 1), swimmer 2 at **d** with heading **n**₂ = (−sin Δθ, cos Δθ)),
//! swimmer 1's charges are at ±½**n**₁ and swimmer 2's at **d** ± (λ/2)**n**₂. With
//! K_ab = K(**a**₁ − **b**₂) the kernel at the four displacements between swimmer 2's
//! charges b and swimmer 1's charges a, and s = u λ^(p−1) swimmer 2's strength:
//!
//! ```text
//!   V₁ = n₁ + (s/2)(K_ff − K_fb + K_bf − K_bb)      (swimmer 1's centre velocity)
//!   V₂ = u n₂ + ½(K_bf − K_ff + K_bb − K_fb)        (swimmer 2's)
//!   ω₁ = s (K_ff − K_fb − K_bf + K_bb) · J n₁       (ℓ₁ = 1)
//!   ω₂ = (1/λ)(K_bf − K_ff + K_fb − K_bb) · J n₂     (ℓ₂ = λ)
//!   F  = (V₂ − V₁ + ω₁ (Δy, −Δx),  ω₂ − ω₁)
//! ```
//!
//! (paper eqs. 9–10 with each swimmer's own strength and length; the velocity that a
//! swimmer's source induces at its own sink is its speed, so the self-propelled terms
//! are u n₂ and n₁). At u = λ = 1 these are the identical-swimmer expressions of
//! [`crate::planar`], which keeps its own arithmetic for that case (same values to
//! round-off; the tests compare them).

use crate::dual::{Dual, Real};
use crate::kernel::Kernel;
use crate::parameters::PairParameters;

type V2<T> = [T; 2];

fn sub<T: Real>(a: V2<T>, b: V2<T>) -> V2<T> {
    [a[0] - b[0], a[1] - b[1]]
}
fn add<T: Real>(a: V2<T>, b: V2<T>) -> V2<T> {
    [a[0] + b[0], a[1] + b[1]]
}
fn scale<T: Real>(a: V2<T>, s: T) -> V2<T> {
    [a[0] * s, a[1] * s]
}
fn dot<T: Real>(a: V2<T>, b: V2<T>) -> T {
    a[0] * b[0] + a[1] * b[1]
}

/// K(r) = r/|r|^p for kernel `K` over [`Real`].
fn kernel<K: Kernel, T: Real>(r: V2<T>) -> V2<T> {
    let r2 = dot(r, r);
    let inv = if K::EXPONENT == 3.0 {
        T::constant(1.0) / (r2 * r2.sqrt())
    } else {
        T::constant(1.0) / r2
    };
    scale(r, inv)
}

/// F(q) and the kinematics for swimmer 2 of speed ratio `u` and length ratio `lambda`
/// (the module's equations), over any [`Real`].
pub fn field_and_kinematics<K: Kernel, T: Real>(q: [T; 3], u: T, lambda: T) -> ([T; 3], Kin<T>) {
    let (zero, half) = (T::constant(0.0), T::constant(0.5));
    let s = u * pow_p_minus_1::<K, T>(lambda);
    let (sn, cs) = q[2].sin_cos();
    let n2 = [-sn, cs];
    let t2 = [-cs, -sn]; // J n₂
    let (n1, t1) = ([zero, T::constant(1.0)], [T::constant(-1.0), zero]);
    let d = [q[0], q[1]];
    let (f1, b1) = ([zero, half], [zero, -half]);
    let (f2, b2) = (
        add(d, scale(n2, lambda * half)),
        sub(d, scale(n2, lambda * half)),
    );
    let kff = kernel::<K, T>(sub(f1, f2));
    let kfb = kernel::<K, T>(sub(f1, b2));
    let kbf = kernel::<K, T>(sub(b1, f2));
    let kbb = kernel::<K, T>(sub(b1, b2));
    let v1 = add(n1, scale(sub(add(sub(kff, kfb), kbf), kbb), s * half));
    let v2 = add(scale(n2, u), scale(sub(add(sub(kbf, kff), kbb), kfb), half));
    let delta = sub(add(sub(kff, kfb), kbb), kbf); // K_ff − K_fb − K_bf + K_bb
    let w1 = s * dot(delta, t1);
    let w2 = -dot(delta, t2) / lambda;
    let v = sub(v2, v1);
    let f = [v[0] + w1 * d[1], v[1] - w1 * d[0], w2 - w1];
    (f, Kin { v1, v2, w1, w2 })
}

/// λ^(p−1): λ² in 3D, λ in 2D.
fn pow_p_minus_1<K: Kernel, T: Real>(lambda: T) -> T {
    if K::EXPONENT == 3.0 {
        lambda * lambda
    } else {
        lambda
    }
}

/// Body-frame kinematics over [`Real`] (as `planar::PairKinematics`).
#[derive(Clone, Copy, Debug)]
pub struct Kin<T> {
    /// Swimmer 1's centre velocity.
    pub v1: [T; 2],
    /// Swimmer 2's centre velocity.
    pub v2: [T; 2],
    /// Swimmer 1's angular velocity.
    pub w1: T,
    /// Swimmer 2's angular velocity.
    pub w2: T,
}

/// F(q), ∂F/∂q (`jac[i][j] = ∂Fᵢ/∂qⱼ`) and [∂F/∂u, ∂F/∂λ] at the parameters `p`, by
/// forward-mode differentiation of [`field_and_kinematics`] (exact to round-off).
pub fn derivatives<K: Kernel>(
    q: &[f64; 3],
    p: &PairParameters,
) -> ([f64; 3], [[f64; 3]; 3], [[f64; 3]; 2]) {
    let x: [Dual<5>; 3] = std::array::from_fn(|k| Dual::variable(q[k], k));
    let u = Dual::variable(p.speed_ratio, 3);
    let lambda = Dual::variable(p.length_ratio, 4);
    let (f, _) = field_and_kinematics::<K, Dual<5>>(x, u, lambda);
    let jac = std::array::from_fn(|i| std::array::from_fn(|j| f[i].d[j]));
    let dp = std::array::from_fn(|k| std::array::from_fn(|i| f[i].d[3 + k]));
    (f.map(|v| v.v), jac, dp)
}
