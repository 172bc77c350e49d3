//! The symmetry-reduced non-planar pair (3D model): the body-frame field, its
//! analytic Jacobian, its symmetries and the invariant coordinates of the
//! four-dimensional reduced space.
//!
//! # Reduction
//! Two swimmers in space have 10 degrees of freedom (two centres, two unit
//! orientations). Translations remove 3. Rotating swimmer 1 onto **e**_y removes 2
//! more; what remains is swimmer 2's centre **d** ∈ ℝ³ and orientation **n** ∈ S² in
//! swimmer 1's body frame (5 dimensions), with one residual symmetry: the rotations
//! about swimmer 1's axis, S¹ = {R_y(φ)}, which act on both **d** and **n**. The
//! reduced space proper is the 4-dimensional quotient (ℝ³ × S²)/S¹. It has no global
//! chart: the co-linear aligned states (**d** ∥ **n** ∥ **e**_y, the in-line relative
//! equilibria) are fixed by all of S¹ (a conical point of the quotient), and every
//! slice of the form "make a linear combination of **d**, **n** lie in a half-plane"
//! (the paper's "swimmer 2's centre in z = 0", or "n₂ in the xy-plane") is singular on
//! a surface that planar braids cross (Δx = 0 or Δθ = 0). This module therefore
//! evolves the S¹-equivariant lift on ℝ³ × S² (state **x** = (**d**, **n**), six
//! numbers), which is regular everywhere, and reads off the quotient through the
//! S¹-invariants [`Invariants`] (four numbers); [`ReducedChart`] is the 4D field in
//! the chart (ρ, Δy, γ, ψ), valid away from its singular set. This is the method of slices'
//! standard alternative (Budanur, Cvitanović, Davidchack & Siminos, "Reduction of
//! SO(2) symmetry for spatially extended dynamical systems", PRL 114, 084102, 2015,
//! discuss the slice borders that force it).
//!
//! # The field
//! Swimmer 1 sits at the origin with **n**₁ = **e**_y (the planar convention of
//! [`crate::planar`], **e**_z out of the plane), the body frame turning with swimmer
//! 1's angular velocity **Ω**₁ = **n**₁ × ṅ₁ (no spin about its own axis). With
//! **n̂** = **n**/|**n**| (so |**n**| is an exact first integral, as in [`crate::group`]),
//! charges **f**₁,₂ = (0, ±½, 0), **f**₂ = **d** + **n̂**/2, **b**₂ = **d** − **n̂**/2 and
//! K_ab = u(**a**₁ − **b**₂):
//!
//! ```text
//!   ΔV = n̂ − e_y − K_ff + K_bb,       Δ₁ = K_ff − K_fb − K_bf + K_bb,
//!   Ω₁ = e_y × Δ₁ = (Δ₁z, 0, −Δ₁x),    ṅ₂ = −Δ₁ + (Δ₁·n̂) n̂,
//!   dd/dt = ΔV − Ω₁ × d,               dn/dt = ṅ₂ − Ω₁ × n.
//! ```
//!
//! Swimmer 2 of speed u and length λ relative to swimmer 1 ([`NonPlanarPair::params`])
//! has strength s = u λ² and charges **d** ± (λ/2) **n̂**; the general expressions are
//! in [`crate::nonplanar_terms`] (identical swimmers: the ones above, to the bit).
//! The S¹, Z and M symmetries hold for every (u, λ); the reversor R only for u = λ = 1.
//!
//! On the planar subspace d_z = n_z = 0 with **n** = (−sin Δθ, cos Δθ, 0) this is
//! exactly the planar field F(Δx, Δy, Δθ) (**Ω**₁ = ω₁ **e**_z).
//!
//! # Symmetries (tested in `crates/model/tests/nonplanar.rs`)
//! * S¹: R_y(φ) acting on **d** and **n** (equivariance; its generator at **x** is
//!   ξ(**x**) = (**e**_y × **d**, **e**_y × **n**));
//! * the reflection Z: z → −z (fixed set: the planar subspace, invariant);
//! * the mirror M: x → −x (= Z∘R_y(π); on the planar subspace, the planar mirror);
//! * the reversor R = E∘T of the planar model, lifted: exchange the swimmers and
//!   reverse both orientations ([`reversor`], defined up to S¹).

use nalgebra::{Matrix3, Rotation3, Vector3};

use crate::dynamics::{Jacobian, VectorField};
use crate::nonplanar_terms::{self as terms, Coefficients, EY, Geometry, Terms, cross_matrix};
use crate::parameters::PairParameters;

/// The S¹-equivariant body-frame field of a non-planar pair of 3D source–sink
/// swimmers; state (d_x, d_y, d_z, n_x, n_y, n_z). Swimmer 2 has speed u and length
/// λ relative to swimmer 1 ([`NonPlanarPair::IDENTICAL`], the default: u = λ = 1;
/// the expressions for unequal swimmers are in [`crate::nonplanar_terms`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NonPlanarPair {
    /// Swimmer 2's speed and length relative to swimmer 1.
    pub params: PairParameters,
}

/// Body-frame kinematics: what the lab-frame reconstruction needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NonPlanarKinematics {
    /// Velocity of swimmer 1's centre, in its body frame.
    pub v1: Vector3<f64>,
    /// Angular velocity of swimmer 1's body frame, in that frame.
    pub omega1: Vector3<f64>,
}

impl NonPlanarPair {
    /// Identical swimmers.
    pub const IDENTICAL: NonPlanarPair = NonPlanarPair {
        params: PairParameters::IDENTICAL,
    };

    /// The field of identical swimmers.
    pub fn new() -> Self {
        Self::IDENTICAL
    }

    /// The field with swimmer 2 of speed ratio u and length ratio λ.
    pub fn with_parameters(params: PairParameters) -> Self {
        NonPlanarPair { params }
    }

    fn coefficients(&self) -> Coefficients {
        Coefficients::of(&self.params)
    }

    /// Swimmer 1's velocity and angular velocity in its body frame.
    pub fn kinematics(&self, x: &[f64]) -> NonPlanarKinematics {
        self.field_and_kinematics(x).1
    }

    /// dx/dt at `x`.
    pub fn field(&self, x: &[f64]) -> [f64; 6] {
        self.field_and_kinematics(x).0
    }

    /// dx/dt at `x` and swimmer 1's kinematics, from one set of kernel evaluations.
    pub fn field_and_kinematics(&self, x: &[f64]) -> ([f64; 6], NonPlanarKinematics) {
        let c = self.coefficients();
        let g = Geometry::new(x, c.lambda);
        let t = Terms::new(&g, &g.velocities(), &c);
        (
            t.field(),
            NonPlanarKinematics {
                v1: t.v1,
                omega1: t.omega1,
            },
        )
    }

    /// The field and its Jacobian, `jac[i + 6 j] = ∂F_i/∂x_j` (column-major).
    pub fn field_and_jacobian(&self, x: &[f64]) -> ([f64; 6], [f64; 36]) {
        terms::field_and_jacobian(x, &self.coefficients())
    }

    /// The derivatives of the field with respect to the parameters at `x`:
    /// `[∂F/∂u, ∂F/∂λ]`.
    pub fn parameter_derivatives(&self, x: &[f64]) -> [[f64; 6]; 2] {
        terms::parameter_derivatives(x, &self.coefficients())
    }
}

impl VectorField for NonPlanarPair {
    fn dim(&self) -> usize {
        6
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        dxdt.copy_from_slice(&self.field(x));
    }
    fn project(&self, x: &mut [f64]) {
        let len = (x[3] * x[3] + x[4] * x[4] + x[5] * x[5]).sqrt();
        if len > 0.0 {
            x[3..6].iter_mut().for_each(|v| *v /= len);
        }
    }
}

impl Jacobian for NonPlanarPair {
    fn jacobian(&self, _t: f64, x: &[f64], jac: &mut [f64]) {
        jac.copy_from_slice(&self.field_and_jacobian(x).1);
    }
}

/// The residual S¹: rotations about swimmer 1's axis.
impl crate::dynamics::OneParameterSymmetry for NonPlanarPair {
    fn act(&self, phi: f64, x: &[f64], out: &mut [f64]) {
        out.copy_from_slice(&rotate_about_axis(x, phi));
    }
    fn generator(&self, x: &[f64], out: &mut [f64]) {
        out.copy_from_slice(&generator(x));
    }
}

/// The lift of a planar state (Δx, Δy, Δθ): d = (Δx, Δy, 0), n = (−sin Δθ, cos Δθ, 0).
pub fn lift(q: [f64; 3]) -> [f64; 6] {
    let (s, c) = q[2].sin_cos();
    [q[0], q[1], 0.0, -s + 0.0, c, 0.0]
}

/// R_y(φ) applied to d and n: the residual S¹ symmetry.
pub fn rotate_about_axis(x: &[f64], phi: f64) -> [f64; 6] {
    let r = Rotation3::from_axis_angle(&Vector3::y_axis(), phi);
    let d = r * Vector3::new(x[0], x[1], x[2]);
    let n = r * Vector3::new(x[3], x[4], x[5]);
    [d.x, d.y, d.z, n.x, n.y, n.z]
}

/// The generator ξ(x) = (e_y × d, e_y × n) of the S¹ action at `x`.
pub fn generator(x: &[f64]) -> [f64; 6] {
    [x[2], 0.0, -x[0], x[5], 0.0, -x[3]]
}

/// The reflection Z: z → −z (fixed set: the planar subspace).
pub fn reflect_z(x: &[f64]) -> [f64; 6] {
    [x[0], x[1], -x[2], x[3], x[4], -x[5]]
}

/// The mirror M: x → −x (on the planar subspace, the planar mirror (Δx, Δy, Δθ) →
/// (−Δx, Δy, −Δθ)).
pub fn mirror(x: &[f64]) -> [f64; 6] {
    [-x[0], x[1], x[2], -x[3], x[4], x[5]]
}

/// The reversor R = E∘T lifted to the body frame: swimmer 2 becomes the reference
/// with both orientations reversed. Swimmer 2's frame is the rotation Q taking −n̂
/// onto e_y about the axis −n̂ × e_y (the S¹ gauge of the image, which is defined only
/// up to S¹; compare images through [`Invariants`]). The image state is
/// d' = Q(0 − d) ... with swimmer 1 at −d relative to swimmer 2, i.e. d' = −Q d, and
/// n' = Q(−e_y). Time runs backwards: F(R x) = −DR F(x) up to S¹.
pub fn reversor(x: &[f64]) -> [f64; 6] {
    let d = Vector3::new(x[0], x[1], x[2]);
    let n = Vector3::new(x[3], x[4], x[5]).normalize();
    let q = Rotation3::rotation_between(&(-n), &EY)
        .unwrap_or_else(|| Rotation3::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI));
    let dd = -(q * d);
    let nn = q * (-EY);
    [dd.x, dd.y, dd.z, nn.x, nn.y, nn.z]
}

/// The S¹-invariant coordinates of the 4D reduced space.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Invariants {
    /// Distance of swimmer 2's centre from swimmer 1's axis, ρ = |d − (d·e_y) e_y|.
    pub rho: f64,
    /// Position of swimmer 2's centre along swimmer 1's axis, Δy = d·e_y.
    pub dy: f64,
    /// Angle between the orientations, γ = ∠(n₁, n₂) ∈ [0, π].
    pub tilt: f64,
    /// Out-of-plane measure det[d, n₁, n₂] = (d × e_y)·n̂: zero exactly on the planar
    /// configurations (both centres and both axes in one plane).
    pub twist: f64,
}

impl Invariants {
    /// The invariants of `x`.
    pub fn of(x: &[f64]) -> Self {
        let d = Vector3::new(x[0], x[1], x[2]);
        let n = Vector3::new(x[3], x[4], x[5]).normalize();
        Invariants {
            rho: x[0].hypot(x[2]),
            dy: x[1],
            tilt: n.y.clamp(-1.0, 1.0).acos(),
            twist: d.cross(&EY).dot(&n),
        }
    }

    /// As an array (ρ, Δy, γ, det).
    pub fn to_array(self) -> [f64; 4] {
        [self.rho, self.dy, self.tilt, self.twist]
    }
}

/// The full set of S¹-invariant polynomials of (d, n), which separate S¹-orbits:
/// d_y, n_y, |d_⊥|², |n_⊥|², d_⊥·n_⊥ and (d_⊥ × n_⊥)·e_y (⊥: the x–z components).
/// Two states are on one S¹-orbit exactly when these agree.
pub fn orbit_invariants(x: &[f64]) -> [f64; 6] {
    let (dx, dz, nx, nz) = (x[0], x[2], x[3], x[5]);
    [
        x[1],
        x[4],
        dx * dx + dz * dz,
        nx * nx + nz * nz,
        dx * nx + dz * nz,
        dz * nx - dx * nz,
    ]
}

/// The body-frame state of a lab-frame pair (centres `c1`, `c2`, orientations `n1`,
/// `n2`): swimmer 1's frame has e_y = n̂₁ and e_z the lab z-axis made orthogonal to it
/// (or the lab x-axis if n₁ ∥ z); any other choice differs by an element of S¹.
pub fn body_state(
    c1: &Vector3<f64>,
    n1: &Vector3<f64>,
    c2: &Vector3<f64>,
    n2: &Vector3<f64>,
) -> [f64; 6] {
    let (ex, ey, ez) = body_axes(n1);
    let r = c2 - c1;
    [
        r.dot(&ex),
        r.dot(&ey),
        r.dot(&ez),
        n2.dot(&ex),
        n2.dot(&ey),
        n2.dot(&ez),
    ]
}

/// Swimmer 1's body axes (e_x, e_y = n̂₁, e_z) for [`body_state`].
pub fn body_axes(n1: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
    let ey = n1.normalize();
    let helper = if ey.z.abs() < 0.9 {
        Vector3::z()
    } else {
        Vector3::x()
    };
    let ez = (helper - ey * helper.dot(&ey)).normalize();
    let ex = ey.cross(&ez);
    (ex, ey, ez)
}

/// The 4D reduced field in the chart c = (ρ, Δy, γ, ψ) of the quotient: ρ > 0 the
/// distance of swimmer 2's centre from swimmer 1's axis, Δy its position along it,
/// γ ∈ (0, π) the angle between the axes, ψ the dihedral angle about swimmer 1's axis
/// from the half-plane of swimmer 2's centre to that of its axis. The representative
/// of c is d = (ρ, Δy, 0), n = (sin γ cos ψ, cos γ, sin γ sin ψ), and
///
/// ```text
///   ρ' = ḋ_x,  Δy' = ḋ_y,  γ' = −ṅ_y / sin γ,
///   ψ' = (n_x ṅ_z − n_z ṅ_x)/(n_x² + n_z²) − ḋ_z/ρ        (at the representative).
/// ```
///
/// The chart is singular at ρ = 0 (swimmer 2 on swimmer 1's axis) and γ ∈ {0, π}
/// (parallel axes), which planar braids reach; use it away from there, and the
/// S¹-lift [`NonPlanarPair`] elsewhere. The planar configurations are ψ ∈ {0, π}
/// (invariant): ψ = π, γ = Δθ is the planar state (Δx, Δy, Δθ) = (ρ, Δy, γ) with
/// Δθ > 0, ψ = 0 the one with Δθ = −γ. Its Jacobian is by central differences
/// ([`Jacobian`] implementation; the lift's is analytic).
#[derive(Clone, Copy, Debug, Default)]
pub struct ReducedChart;

impl ReducedChart {
    /// The representative (d, n) of the chart point `c`.
    pub fn embed(c: &[f64]) -> [f64; 6] {
        let (sg, cg) = c[2].sin_cos();
        let (sp, cp) = c[3].sin_cos();
        [c[0], c[1], 0.0, sg * cp, cg, sg * sp]
    }

    /// The chart point of a lift state (its S¹-orbit's coordinates).
    pub fn chart(x: &[f64]) -> [f64; 4] {
        let n = Vector3::new(x[3], x[4], x[5]).normalize();
        let psi = n.z.atan2(n.x) - x[2].atan2(x[0]);
        [
            x[0].hypot(x[2]),
            x[1],
            n.y.clamp(-1.0, 1.0).acos(),
            psi.sin().atan2(psi.cos()),
        ]
    }
}

impl VectorField for ReducedChart {
    fn dim(&self) -> usize {
        4
    }
    fn eval(&self, _t: f64, c: &[f64], dcdt: &mut [f64]) {
        let x = Self::embed(c);
        let f = NonPlanarPair::IDENTICAL.field(&x);
        let n2 = x[3] * x[3] + x[5] * x[5];
        dcdt[0] = f[0];
        dcdt[1] = f[1];
        dcdt[2] = -f[4] / c[2].sin();
        dcdt[3] = (x[3] * f[5] - x[5] * f[3]) / n2 - f[2] / c[0];
    }
}

impl Jacobian for ReducedChart {
    fn jacobian(&self, t: f64, c: &[f64], jac: &mut [f64]) {
        for j in 0..4 {
            let h = 1e-6 * (1.0 + c[j].abs());
            let (mut p, mut m) = ([c[0], c[1], c[2], c[3]], [c[0], c[1], c[2], c[3]]);
            p[j] += h;
            m[j] -= h;
            let (mut fp, mut fm) = ([0.0; 4], [0.0; 4]);
            self.eval(t, &p, &mut fp);
            self.eval(t, &m, &mut fm);
            for i in 0..4 {
                jac[i + 4 * j] = (fp[i] - fm[i]) / (2.0 * h);
            }
        }
    }
}

/// The non-planar field extended by swimmer 1's lab frame and centre: state
/// `[d (3), n (3), R (9, column-major: the body axes e_x, e_y, e_z in lab
/// coordinates), X₁ (3)]`, with dR/dt = R \[Ω₁\]× and dX₁/dt = R v₁ (the reconstruction
/// equation for SE(3); cf. [`crate::reconstruction`]). Swimmer 2 is at X₁ + R d with
/// orientation R n.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ReconstructedNonPlanar {
    /// The reduced field (and so the parameters u, λ).
    pub pair: NonPlanarPair,
}

impl ReconstructedNonPlanar {
    /// Identical swimmers.
    pub const IDENTICAL: ReconstructedNonPlanar = ReconstructedNonPlanar {
        pair: NonPlanarPair::IDENTICAL,
    };
}

impl VectorField for ReconstructedNonPlanar {
    fn dim(&self) -> usize {
        18
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        let (f, k) = self.pair.field_and_kinematics(&x[..6]);
        dxdt[..6].copy_from_slice(&f);
        let r = Matrix3::from_column_slice(&x[6..15]);
        let dr = r * cross_matrix(&k.omega1);
        dxdt[6..15].copy_from_slice(dr.as_slice());
        let v = r * k.v1;
        dxdt[15..18].copy_from_slice(v.as_slice());
    }
    fn project(&self, x: &mut [f64]) {
        self.pair.project(&mut x[..6]);
    }
}

/// The extended state of a lab-frame pair for [`ReconstructedNonPlanar`].
pub fn extended_state(
    c1: &Vector3<f64>,
    n1: &Vector3<f64>,
    c2: &Vector3<f64>,
    n2: &Vector3<f64>,
) -> [f64; 18] {
    let (ex, ey, ez) = body_axes(n1);
    let b = body_state(c1, n1, c2, n2);
    let mut out = [0.0; 18];
    out[..6].copy_from_slice(&b);
    out[6..9].copy_from_slice(ex.as_slice());
    out[9..12].copy_from_slice(ey.as_slice());
    out[12..15].copy_from_slice(ez.as_slice());
    out[15..18].copy_from_slice(c1.as_slice());
    out
}

/// Lab-frame centres and orientations `(X₁, n₁, X₂, n₂)` of an extended state, in the
/// flat layout of [`crate::group::FreeSwimmers`].
pub fn lab_state(x: &[f64]) -> [f64; 12] {
    let r = Matrix3::from_column_slice(&x[6..15]);
    let c1 = Vector3::new(x[15], x[16], x[17]);
    let n1 = r.column(1).into_owned();
    let c2 = c1 + r * Vector3::new(x[0], x[1], x[2]);
    let n2 = r * Vector3::new(x[3], x[4], x[5]);
    let mut out = [0.0; 12];
    out[..3].copy_from_slice(c1.as_slice());
    out[3..6].copy_from_slice(n1.as_slice());
    out[6..9].copy_from_slice(c2.as_slice());
    out[9..12].copy_from_slice(n2.as_slice());
    out
}
