//! The expressions of the non-planar pair field ([`crate::nonplanar`]) for swimmer 2
//! of speed u and length λ relative to swimmer 1 (`docs/model.md`, "Unequal swimmers:
//! N swimmers and the non-planar pair"), with their derivatives.
//!
//! Swimmer 1: charges **f**₁,**b**₁ = (0, ±½, 0), strength 1, speed 1, length 1.
//! Swimmer 2: centre **d**, **n̂** = **n**/|**n**|, charges **f**₂,**b**₂ = **d** ± (λ/2) **n̂**,
//! strength s = u λ² (3D, [`crate::species`]). With K_ab = u(**a**₁ − **b**₂) and
//! D = K_ff − K_fb − K_bf + K_bb:
//!
//! ```text
//!   v₁ = e_y + (s/2)(K_ff − K_fb + K_bf − K_bb),     Δ₁ = s D,   Ω₁ = e_y × Δ₁,
//!   v₂ = u n̂ + ½(−K_ff + K_bf − K_fb + K_bb),       ṅ₂ = (−D + (D·n̂) n̂)/λ,
//!   ΔV = v₂ − v₁,   dd/dt = ΔV − Ω₁ × d,   dn/dt = ṅ₂ − Ω₁ × n .
//! ```
//!
//! At u = λ = 1, ΔV = n̂ − e_y − K_ff + K_bb; that case keeps the identical pair's
//! expression (the general one rounds differently), every other factor is an exact
//! 1, so identical swimmers get the identical pair's bits.
//!
//! The Jacobian is the derivative of these expressions: ∂K_ab = ∇u(r_ab) ∂r_ab,
//! ∂n̂/∂n = (I − n̂n̂ᵀ)/|n|, ∂(Ω × v) = −[v]× ∂Ω + [Ω]× ∂v; the parameter derivatives
//! add ∂s/∂u = λ², ∂s/∂λ = 2uλ, ∂f₂/∂λ = n̂/2 = −∂b₂/∂λ and ∂(1/λ)/∂λ = −1/λ².

use nalgebra::{Matrix3, Vector3};

use crate::kernel::{Kernel, Kernel3d};
use crate::parameters::PairParameters;

/// Swimmer 1's axis.
pub const EY: Vector3<f64> = Vector3::new(0.0, 1.0, 0.0);

/// The parameters as the expressions use them.
#[derive(Clone, Copy, Debug)]
pub struct Coefficients {
    /// Strength s = u λ².
    pub s: f64,
    /// Speed ratio u.
    pub u: f64,
    /// Length ratio λ.
    pub lambda: f64,
    /// u = λ = 1 exactly.
    pub identical: bool,
}

impl Coefficients {
    /// Of `p`.
    pub fn of(p: &PairParameters) -> Self {
        Coefficients {
            s: p.strength::<Kernel3d>(),
            u: p.speed_ratio,
            lambda: p.length_ratio,
            identical: p.is_identical(),
        }
    }
}

/// Swimmer 2's geometry at a state.
pub struct Geometry {
    /// Centre.
    pub d: Vector3<f64>,
    /// Orientation as stored.
    pub n: Vector3<f64>,
    /// Unit orientation.
    pub nh: Vector3<f64>,
    /// ∂n̂/∂n = (I − n̂n̂ᵀ)/|n|.
    pub p: Matrix3<f64>,
    /// The displacements ff, fb, bf, bb.
    pub r: [Vector3<f64>; 4],
}

impl Geometry {
    /// At state `x` for swimmer 2 of length λ.
    pub fn new(x: &[f64], lambda: f64) -> Self {
        let d = Vector3::new(x[0], x[1], x[2]);
        let n = Vector3::new(x[3], x[4], x[5]);
        let len = n.norm();
        let nh = n / len;
        let (f1, b1) = (EY * 0.5, -EY * 0.5);
        let h = nh * (0.5 * lambda);
        let (f2, b2) = (d + h, d - h);
        Geometry {
            d,
            n,
            nh,
            p: (Matrix3::identity() - nh * nh.transpose()) / len,
            r: [f1 - f2, f1 - b2, b1 - f2, b1 - b2],
        }
    }

    /// The kernel velocities K_ff, K_fb, K_bf, K_bb.
    pub fn velocities(&self) -> [Vector3<f64>; 4] {
        self.r.map(|r| Kernel3d::velocity(&r))
    }
}

/// The terms of the field from the four kernel velocities.
pub struct Terms {
    /// D = K_ff − K_fb − K_bf + K_bb.
    pub dd: Vector3<f64>,
    /// Ω₁.
    pub omega1: Vector3<f64>,
    /// dd/dt.
    pub fd: Vector3<f64>,
    /// dn/dt.
    pub fnn: Vector3<f64>,
    /// Swimmer 1's velocity in its body frame.
    pub v1: Vector3<f64>,
}

/// ΔV = v₂ − v₁ without the self-propulsion u n̂ − e_y, from K_ff, K_fb, K_bf, K_bb.
#[inline]
fn induced_difference(c: &Coefficients, k: &[Vector3<f64>; 4]) -> Vector3<f64> {
    let [kff, kfb, kbf, kbb] = *k;
    ((kbf - kff) + (kbb - kfb) - (kff - kfb + kbf - kbb) * c.s) * 0.5
}

impl Terms {
    /// The terms at geometry `g`.
    #[inline]
    pub fn new(g: &Geometry, k: &[Vector3<f64>; 4], c: &Coefficients) -> Self {
        let [kff, kfb, kbf, kbb] = *k;
        let dv = if c.identical {
            g.nh - EY - kff + kbb
        } else {
            g.nh * c.u - EY + induced_difference(c, k)
        };
        let dd = kff - kfb - kbf + kbb;
        let delta1 = dd * c.s;
        let omega1 = Vector3::new(delta1.z, 0.0, -delta1.x);
        let dn2 = (-dd + g.nh * dd.dot(&g.nh)) / c.lambda;
        Terms {
            dd,
            omega1,
            fd: dv - omega1.cross(&g.d),
            fnn: dn2 - omega1.cross(&g.n),
            v1: EY + (kff - kfb + kbf - kbb) * (0.5 * c.s),
        }
    }

    /// The field as an array.
    #[inline]
    pub fn field(&self) -> [f64; 6] {
        let (a, b) = (self.fd, self.fnn);
        [a.x, a.y, a.z, b.x, b.y, b.z]
    }
}

/// The matrix of v ↦ a × v.
#[inline]
pub fn cross_matrix(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// Ω₁ = L Δ₁.
const L: Matrix3<f64> = Matrix3::new(0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0);

/// The field and its Jacobian, `jac[i + 6 j] = ∂F_i/∂x_j` (column-major).
pub fn field_and_jacobian(x: &[f64], c: &Coefficients) -> ([f64; 6], [f64; 36]) {
    let g = Geometry::new(x, c.lambda);
    let t = Terms::new(&g, &g.velocities(), c);
    let [gff, gfb, gbf, gbb] = g.r.map(|r| Kernel3d::gradient(&r));
    let (dd, omega1) = (t.dd, t.omega1);
    let (cd, cn, co) = (
        cross_matrix(&g.d),
        cross_matrix(&g.n),
        cross_matrix(&omega1),
    );
    let half = 0.5 * c.lambda;
    let mut jac = [0.0; 36];
    // Column blocks: derivatives with respect to d (block 0) and n (block 1).
    for block in 0..2 {
        // ∂f₂/∂z and ∂b₂/∂z (r = a₁ − charge₂, so ∂r/∂z = −∂charge₂/∂z).
        let (df2, db2, dnh) = if block == 0 {
            (Matrix3::identity(), Matrix3::identity(), Matrix3::zeros())
        } else {
            (g.p * half, -g.p * half, g.p)
        };
        let dk = [-gff * df2, -gfb * db2, -gbf * df2, -gbb * db2];
        let [dkff, dkfb, dkbf, dkbb] = dk;
        let ddv = if c.identical {
            dnh - dkff + dkbb
        } else {
            dnh * c.u + ((dkbf - dkff) + (dkbb - dkfb) - (dkff - dkfb + dkbf - dkbb) * c.s) * 0.5
        };
        let ddd = dkff - dkfb - dkbf + dkbb;
        let domega = L * (ddd * c.s);
        let ddn2 =
            (-ddd + g.nh * (g.nh.transpose() * ddd + dd.transpose() * dnh) + dnh * dd.dot(&g.nh))
                / c.lambda;
        let (dd_dz, dn_dz) = if block == 0 {
            (Matrix3::identity(), Matrix3::zeros())
        } else {
            (Matrix3::zeros(), Matrix3::identity())
        };
        // ∂(Ω × v) = −[v]× ∂Ω + [Ω]× ∂v.
        let jd = ddv - (-cd * domega + co * dd_dz);
        let jn = ddn2 - (-cn * domega + co * dn_dz);
        for col in 0..3 {
            for r in 0..3 {
                jac[r + 6 * (3 * block + col)] = jd[(r, col)];
                jac[3 + r + 6 * (3 * block + col)] = jn[(r, col)];
            }
        }
    }
    (t.field(), jac)
}

/// ∂F/∂u and ∂F/∂λ at `x` (the state held fixed).
pub fn parameter_derivatives(x: &[f64], c: &Coefficients) -> [[f64; 6]; 2] {
    let g = Geometry::new(x, c.lambda);
    let k = g.velocities();
    let t = Terms::new(&g, &k, c);
    let [kff, kfb, kbf, kbb] = k;
    let mean1 = (kff - kfb + kbf - kbb) * 0.5;
    let pack = |dv: Vector3<f64>, domega: Vector3<f64>, dn2: Vector3<f64>| {
        let (a, b) = (dv - domega.cross(&g.d), dn2 - domega.cross(&g.n));
        [a.x, a.y, a.z, b.x, b.y, b.z]
    };
    let lift = |v: Vector3<f64>| Vector3::new(v.z, 0.0, -v.x);
    // ∂/∂u: s = u λ², ∂s/∂u = λ²; the geometry and ṅ₂ do not change.
    let ds_du = c.lambda * c.lambda;
    let by_u = pack(g.nh - mean1 * ds_du, lift(t.dd * ds_du), Vector3::zeros());
    // ∂/∂λ: ∂s/∂λ = 2uλ, the charges of swimmer 2 move by ±n̂/2, ṅ₂ ∝ 1/λ.
    let ds_dl = 2.0 * c.u * c.lambda;
    let [gff, gfb, gbf, gbb] = g.r.map(|r| Kernel3d::gradient(&r));
    let h = g.nh * 0.5;
    let (dkff, dkfb, dkbf, dkbb) = (-gff * h, gfb * h, -gbf * h, gbb * h);
    let ddd = dkff - dkfb - dkbf + dkbb;
    let dv =
        ((dkbf - dkff) + (dkbb - dkfb) - (dkff - dkfb + dkbf - dkbb) * c.s) * 0.5 - mean1 * ds_dl;
    let perp = |v: Vector3<f64>| -v + g.nh * v.dot(&g.nh);
    let dn2 = perp(t.dd) * (-1.0 / (c.lambda * c.lambda)) + perp(ddd) / c.lambda;
    let by_lambda = pack(dv, lift(t.dd * ds_dl + ddd * c.s), dn2);
    [by_u, by_lambda]
}
