//! Point-source kernels.
//!
//! In units of the body length ℓ and the self-propelled speed U, a source at the
//! origin induces at displacement **r**
//!
//! ```text
//!   u(r) = r / |r|^p ,      p = 3 (three-dimensional model, paper eq. 1 with σ/4π = Uℓ²)
//!                           p = 2 (two-dimensional model, σ/2π = Uℓ)
//! ```
//!
//! and a sink induces −u(r). The normalisation is the paper's: the speed a source
//! induces on a sink one body length away is exactly U.
//!
//! The velocity gradient (needed by the analytic Jacobians) is
//!
//! ```text
//!   ∇u(r) = I / |r|^p − p r rᵀ / |r|^(p+2)
//! ```
//!
//! Both kernels are odd, u(−r) = −u(r), and O(d)-equivariant, u(Qr) = Q u(r);
//! the symmetry module relies on both.

use nalgebra::{SMatrix, SVector};

/// A radially symmetric point-source kernel `u(r) = r / |r|^p`.
///
/// The kernel is a type (not a value) so that the 2D/3D distinction is resolved
/// at compile time and the field evaluations inline.
pub trait Kernel: Copy + Clone + Send + Sync + std::fmt::Debug + Default + 'static {
    /// The decay exponent p of `r / |r|^p` (3 in 3D, 2 in 2D).
    const EXPONENT: f64;
    /// The command-line name of the model (`"3d"`, `"2d"`).
    const NAME: &'static str;

    /// `1 / |r|^p` as a function of `|r|²` (written per kernel to avoid `powf`).
    fn inv_rp(r2: f64) -> f64;

    /// Velocity induced at displacement `r` from a unit source.
    #[inline]
    fn velocity<const D: usize>(r: &SVector<f64, D>) -> SVector<f64, D> {
        r * Self::inv_rp(r.norm_squared())
    }

    /// Velocity gradient `∂u_i/∂r_j` at displacement `r` from a unit source.
    #[inline]
    fn gradient<const D: usize>(r: &SVector<f64, D>) -> SMatrix<f64, D, D> {
        let r2 = r.norm_squared();
        let a = Self::inv_rp(r2);
        let mut g = r * r.transpose() * (-Self::EXPONENT * a / r2);
        for i in 0..D {
            g[(i, i)] += a;
        }
        g
    }
}

/// The three-dimensional kernel `r / |r|³` (paper eq. 1).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Kernel3d;

/// The two-dimensional kernel `r / |r|²` (paper §II, last paragraph).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Kernel2d;

impl Kernel for Kernel3d {
    const EXPONENT: f64 = 3.0;
    const NAME: &'static str = "3d";
    #[inline]
    fn inv_rp(r2: f64) -> f64 {
        1.0 / (r2 * r2.sqrt())
    }
}

impl Kernel for Kernel2d {
    const EXPONENT: f64 = 2.0;
    const NAME: &'static str = "2d";
    #[inline]
    fn inv_rp(r2: f64) -> f64 {
        1.0 / r2
    }
}

/// The source–sink models selectable at run time (`--model 3d|2d`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum ModelKind {
    /// Three-dimensional hydrodynamics, kernel `r/|r|³`.
    #[serde(rename = "3d")]
    ThreeD,
    /// Two-dimensional hydrodynamics, kernel `r/|r|²`.
    #[serde(rename = "2d")]
    TwoD,
    /// Short, fat swimmers: thin vortex rings of fixed shape (three-dimensional).
    #[serde(rename = "ring")]
    Ring,
}

impl ModelKind {
    /// The command-line name of the model.
    pub fn name(self) -> &'static str {
        match self {
            ModelKind::ThreeD => Kernel3d::NAME,
            ModelKind::TwoD => Kernel2d::NAME,
            ModelKind::Ring => "ring",
        }
    }
}

impl std::fmt::Display for ModelKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for ModelKind {
    type Err = crate::ModelError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "3d" => Ok(ModelKind::ThreeD),
            "2d" => Ok(ModelKind::TwoD),
            "ring" => Ok(ModelKind::Ring),
            _ => Err(crate::ModelError::UnknownModel(s.to_string())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    #[test]
    fn unit_source_induces_unit_speed_at_unit_distance() {
        let r = Vector3::new(0.0, 0.0, 1.0);
        assert_eq!(Kernel3d::velocity(&r), r);
        assert_eq!(Kernel2d::velocity(&r), r);
    }

    #[test]
    fn decay_exponents() {
        let r = Vector3::new(2.0, 0.0, 0.0);
        assert!((Kernel3d::velocity(&r).x - 0.25).abs() < 1e-15);
        assert!((Kernel2d::velocity(&r).x - 0.5).abs() < 1e-15);
    }

    #[test]
    fn gradient_matches_central_differences() {
        let r = Vector3::new(0.3, -0.7, 1.1);
        let h = 1e-6;
        for j in 0..3 {
            let mut e = Vector3::zeros();
            e[j] = h;
            let fd3 = (Kernel3d::velocity(&(r + e)) - Kernel3d::velocity(&(r - e))) / (2.0 * h);
            let fd2 = (Kernel2d::velocity(&(r + e)) - Kernel2d::velocity(&(r - e))) / (2.0 * h);
            for i in 0..3 {
                assert!((Kernel3d::gradient(&r)[(i, j)] - fd3[i]).abs() < 1e-8);
                assert!((Kernel2d::gradient(&r)[(i, j)] - fd2[i]).abs() < 1e-8);
            }
        }
    }
}
