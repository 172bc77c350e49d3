//! Short, fat swimmers: thin vortex rings of fixed shape (paper §II.A, §III.E).
//!
//! A ring of diameter 1 (radius a = 1/2), unit normal **n** (its direction of
//! travel) and centre **c** is discretised into M material points
//! **y**ⱼ = **c** + a(cos φⱼ **e**₁ + sin φⱼ **e**₂), φⱼ = 2πj/M, **e**₁ × **e**₂ = **n**. The
//! velocity it induces is the Biot–Savart integral over the points, de-singularised
//! by the cut-off (Rosenhead–Moore) kernel (P. G. Saffman, *Vortex Dynamics*, CUP
//! 1992, §11.1–11.2):
//!
//! ```text
//!   u(x) = −Γ/(4π) Σⱼ (x − yⱼ) × Δyⱼ / (|x − yⱼ|² + μ²)^{3/2},   Δyⱼ = (2πa/M) e_φ(φⱼ).
//! ```
//!
//! For a continuous ring this kernel gives the speed Γ/(4πa)(ln(8a/μ) − 1) (Saffman
//! §11.2), and Kelvin's formula for a core of size δ is U = Γ/(4πa)(ln(8a/δ) − Δ) with
//! Δ = 1/4 (uniform core) or 1/2 (hollow core); they agree for μ = δ e^{Δ − 1}
//! (μ ≈ 0.472 δ for a uniform core). The discretised speed converges to this as M
//! grows (`crates/model/tests/ring.rs` measures the rate). The
//! circulation Γ is then chosen so that the *discretised* isolated ring moves at
//! exactly U = 1 (measured, not assumed), which fixes the units as for the
//! source–sink swimmer. Default core: δ = 0.1 (a fifth of the radius), uniform.
//!
//! The ring keeps its shape: the velocities at its points (induced by the other rings
//! and by itself) are projected onto the rigid motion that fits them best in least
//! squares, **V** = mean of **u**ⱼ and **Ω** from the inertia tensor,
//! I**Ω** = Σ **r**ⱼ × (**u**ⱼ − **V**), I = Σ(|**r**ⱼ|² 𝟙 − **r**ⱼ**r**ⱼᵀ), and the ring moves
//! rigidly: d**c**/dt = **V**, d**n**/dt = **Ω** × **n**. The spin about **n** is not tracked
//! (the points are re-laid from (**c**, **n**) at each evaluation).

use nalgebra::{Matrix3, Vector3};

use crate::dynamics::VectorField;
use crate::error::ModelError;

/// Core models for Kelvin's formula.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum CoreModel {
    /// Uniform vorticity in the core, Δ = 1/4.
    Uniform,
    /// Hollow core, Δ = 1/2.
    Hollow,
}

impl CoreModel {
    /// Kelvin's constant Δ.
    pub fn delta(self) -> f64 {
        match self {
            CoreModel::Uniform => 0.25,
            CoreModel::Hollow => 0.5,
        }
    }
}

/// The discretised vortex-ring model.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct RingModel {
    /// Number of material points M.
    pub points: usize,
    /// Ring radius a (1/2: diameter one body length).
    pub radius: f64,
    /// Core size δ.
    pub core: f64,
    /// Core model.
    pub core_model: CoreModel,
    /// Cut-off μ = δ e^{Δ − 1}.
    pub cutoff: f64,
    /// Circulation Γ, set so that an isolated ring moves at U = 1.
    pub circulation: f64,
}

/// Kelvin's speed of a thin ring: Γ/(4πa)(ln(8a/δ) − Δ).
pub fn kelvin_speed(circulation: f64, radius: f64, core: f64, model: CoreModel) -> f64 {
    circulation / (4.0 * std::f64::consts::PI * radius)
        * ((8.0 * radius / core).ln() - model.delta())
}

/// An orthonormal pair (e₁, e₂) with e₁ × e₂ = n, chosen deterministically.
pub fn ring_frame(n: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let helper = if n.z.abs() < 0.9 {
        Vector3::z()
    } else {
        Vector3::x()
    };
    let e1 = helper.cross(n).normalize();
    let e2 = n.cross(&e1);
    (e1, e2)
}

impl RingModel {
    /// The model with M points, core δ and core model, with Γ calibrated so that the
    /// discretised isolated ring moves at U = 1.
    pub fn new(points: usize, core: f64, core_model: CoreModel) -> Result<Self, ModelError> {
        if points < 8 {
            return Err(ModelError::BadParameter {
                name: "ring points (at least 8)",
                value: points as f64,
            });
        }
        if !(core.is_finite() && core > 0.0 && core < 0.5) {
            return Err(ModelError::BadParameter {
                name: "ring core size (0 < δ < a = 0.5)",
                value: core,
            });
        }
        let mut m = RingModel {
            points,
            radius: 0.5,
            core,
            core_model,
            cutoff: core * (core_model.delta() - 1.0).exp(),
            circulation: 1.0,
        };
        let u = m.self_speed();
        m.circulation = 1.0 / u;
        Ok(m)
    }

    /// The default: M = 64 points, δ = 0.1, uniform core.
    pub fn standard() -> Self {
        RingModel::new(64, 0.1, CoreModel::Uniform).expect("valid defaults")
    }

    /// Material points of a ring with centre c and normal n, and their tangents
    /// e_φ scaled by the arc length 2πa/M.
    pub fn points(&self, c: &Vector3<f64>, n: &Vector3<f64>) -> Vec<(Vector3<f64>, Vector3<f64>)> {
        let (e1, e2) = ring_frame(n);
        let ds = std::f64::consts::TAU * self.radius / self.points as f64;
        (0..self.points)
            .map(|j| {
                let p = std::f64::consts::TAU * j as f64 / self.points as f64;
                let (s, co) = p.sin_cos();
                (
                    c + (e1 * co + e2 * s) * self.radius,
                    (e2 * co - e1 * s) * ds,
                )
            })
            .collect()
    }

    /// Velocity induced at x by a ring given by its points (cut-off Biot–Savart).
    pub fn induced(&self, ring: &[(Vector3<f64>, Vector3<f64>)], x: &Vector3<f64>) -> Vector3<f64> {
        let mu2 = self.cutoff * self.cutoff;
        let mut u = Vector3::zeros();
        for (y, dy) in ring {
            let r = x - y;
            let d2 = r.norm_squared() + mu2;
            u -= r.cross(dy) / (d2 * d2.sqrt());
        }
        u * (self.circulation / (4.0 * std::f64::consts::PI))
    }

    /// Speed of an isolated discretised ring along its normal (at the current Γ).
    pub fn self_speed(&self) -> f64 {
        let (c, n) = (Vector3::zeros(), Vector3::z());
        let pts = self.points(&c, &n);
        pts.iter()
            .map(|(y, _)| self.induced(&pts, y).dot(&n))
            .sum::<f64>()
            / pts.len() as f64
    }

    /// The rigid motion (V, Ω) best fitting velocities `u` at points `y` about centre c.
    pub fn rigid_fit(
        c: &Vector3<f64>,
        y: &[Vector3<f64>],
        u: &[Vector3<f64>],
    ) -> (Vector3<f64>, Vector3<f64>) {
        let v = u.iter().fold(Vector3::zeros(), |a, b| a + b) / u.len() as f64;
        let mut inertia = Matrix3::zeros();
        let mut l = Vector3::zeros();
        for (p, w) in y.iter().zip(u) {
            let r = p - c;
            inertia += Matrix3::identity() * r.norm_squared() - r * r.transpose();
            l += r.cross(&(w - v));
        }
        let omega = inertia.lu().solve(&l).unwrap_or_else(Vector3::zeros);
        (v, omega)
    }
}

/// A ring laid out for evaluation: centre, unit normal, points with tangent elements.
type LaidRing = (
    Vector3<f64>,
    Vector3<f64>,
    Vec<(Vector3<f64>, Vector3<f64>)>,
);

/// N vortex rings (state layout as for swimmers: [c₁, n₁, c₂, n₂, …], D = 3).
#[derive(Clone, Copy, Debug)]
pub struct Rings {
    /// The ring model.
    pub model: RingModel,
    /// Number of rings.
    pub count: usize,
}

impl VectorField for Rings {
    fn dim(&self) -> usize {
        6 * self.count
    }

    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        let rings: Vec<LaidRing> = (0..self.count)
            .map(|i| {
                let c = Vector3::new(x[6 * i], x[6 * i + 1], x[6 * i + 2]);
                let n = Vector3::new(x[6 * i + 3], x[6 * i + 4], x[6 * i + 5]).normalize();
                let pts = self.model.points(&c, &n);
                (c, n, pts)
            })
            .collect();
        for (i, (c, n, pts)) in rings.iter().enumerate() {
            // The self-induced velocity at a ring's own points is exactly U n = n: by
            // its M-fold rotational symmetry and its reflection symmetry in its own
            // plane, and by the calibration of Γ. Only the other rings are summed.
            let y: Vec<Vector3<f64>> = pts.iter().map(|p| p.0).collect();
            let u: Vec<Vector3<f64>> = y
                .iter()
                .map(|p| {
                    rings
                        .iter()
                        .enumerate()
                        .filter(|(j, _)| *j != i)
                        .fold(Vector3::zeros(), |acc, (_, (_, _, other))| {
                            acc + self.model.induced(other, p)
                        })
                })
                .collect();
            let (v, omega) = RingModel::rigid_fit(c, &y, &u);
            let dn = omega.cross(n);
            dxdt[6 * i..6 * i + 3].copy_from_slice((v + n).as_slice());
            dxdt[6 * i + 3..6 * i + 6].copy_from_slice(dn.as_slice());
        }
    }

    fn project(&self, x: &mut [f64]) {
        for c in x.chunks_exact_mut(6) {
            let len = (c[3] * c[3] + c[4] * c[4] + c[5] * c[5]).sqrt();
            if len > 0.0 {
                c[3..].iter_mut().for_each(|v| *v /= len);
            }
        }
    }
}

/// Collision of rings in space (terminal, decreasing): the closest distance between
/// material points of two different rings falls below `distance` (default: the
/// charge contact distance 0.05).
#[derive(Clone, Copy, Debug)]
pub struct RingCollision {
    /// The ring model (for the points).
    pub model: RingModel,
    /// Contact distance between the vortex cores.
    pub distance: f64,
}

impl RingCollision {
    /// Closest core-to-core distance between different rings of a flat state.
    pub fn closest(&self, x: &[f64]) -> f64 {
        let rings: Vec<Vec<Vector3<f64>>> = x
            .chunks_exact(6)
            .map(|c| {
                let n = Vector3::new(c[3], c[4], c[5]).normalize();
                self.model
                    .points(&Vector3::new(c[0], c[1], c[2]), &n)
                    .into_iter()
                    .map(|p| p.0)
                    .collect()
            })
            .collect();
        let mut best = f64::INFINITY;
        for i in 0..rings.len() {
            for j in (i + 1)..rings.len() {
                for p in &rings[i] {
                    for q in &rings[j] {
                        best = best.min((p - q).norm());
                    }
                }
            }
        }
        best
    }
}

impl crate::dynamics::EventFunction for RingCollision {
    fn name(&self) -> &str {
        "collision"
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        self.closest(x) - self.distance
    }
    fn direction(&self) -> crate::dynamics::Direction {
        crate::dynamics::Direction::Decreasing
    }
}

/// The reduced planar field F(Δx, Δy, Δθ) of a pair of rings whose normals lie in the
/// plane of motion, with the conventions of [`crate::planar`] (ring 1 at the origin
/// moving along +y, ring 2 at (Δx, Δy) with normal (−sin Δθ, cos Δθ)). It is computed
/// from the two-ring field and the same rotating-frame kinematics as the source–sink
/// pair: dd/dt = V₂ − V₁ − ω₁ J d, dΔθ/dt = ω₂ − ω₁, ωᵢ = ṅᵢ · J nᵢ.
#[derive(Clone, Copy, Debug)]
pub struct RingPair {
    /// The ring model.
    pub model: RingModel,
}

impl RingPair {
    /// Body-frame kinematics of the ring pair at q.
    pub fn kinematics(&self, q: &[f64; 3]) -> crate::PairKinematics {
        let (s, c) = q[2].sin_cos();
        let x = [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, q[0], q[1], 0.0, -s, c, 0.0];
        let mut d = [0.0; 12];
        Rings {
            model: self.model,
            count: 2,
        }
        .eval(0.0, &x, &mut d);
        // J n for n = (−sin θ, cos θ): (−cos θ, −sin θ).
        let omega1 = -d[3];
        let omega2 = d[9] * -c + d[10] * -s;
        crate::PairKinematics {
            v1: nalgebra::Vector2::new(d[0], d[1]),
            v2: nalgebra::Vector2::new(d[6], d[7]),
            omega1,
            omega2,
        }
    }

    /// F(q).
    pub fn field(&self, q: &[f64; 3]) -> [f64; 3] {
        let k = self.kinematics(q);
        let dv = k.v2 - k.v1;
        [
            dv.x + k.omega1 * q[1],
            dv.y - k.omega1 * q[0],
            k.omega2 - k.omega1,
        ]
    }
}

impl VectorField for RingPair {
    fn dim(&self) -> usize {
        3
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        dxdt.copy_from_slice(&self.field(&[x[0], x[1], x[2]]));
    }
}

/// The Jacobian of the ring-pair field by central differences (step 1e-6 relative):
/// the ring field has no closed-form derivative; this serves Newton's method and the
/// variational equations (monodromy matrices) at an accuracy of about 1e-9.
impl crate::dynamics::Jacobian for RingPair {
    fn jacobian(&self, _t: f64, x: &[f64], jac: &mut [f64]) {
        for j in 0..3 {
            let h = 1e-6 * (1.0 + x[j].abs());
            let (mut p, mut m) = ([x[0], x[1], x[2]], [x[0], x[1], x[2]]);
            p[j] += h;
            m[j] -= h;
            let (fp, fm) = (self.field(&p), self.field(&m));
            for i in 0..3 {
                jac[i + 3 * j] = (fp[i] - fm[i]) / (2.0 * h);
            }
        }
    }
}
