//! The milling ring of N swimmers as a relative equilibrium: its state, the
//! conditions it satisfies and their Newton solution.

use cohesion_analysis::{NewtonOptions, newton};
use cohesion_model::{FreeSwimmers, Kernel, Map, VectorField};

use crate::error::{Result, StudyError, at_least};

/// The flat state of the ring (N, R, ψ), D = 2.
pub fn ring_state(n: usize, r: f64, psi: f64) -> Vec<f64> {
    let mut x = Vec::with_capacity(4 * n);
    let (sp, cp) = psi.sin_cos();
    for k in 0..n {
        let (s, c) = (std::f64::consts::TAU * k as f64 / n as f64).sin_cos();
        let (nx, ny) = (-sp, cp);
        x.extend([r * c, r * s, c * nx - s * ny, s * nx + c * ny]);
    }
    x
}

struct Condition<K: Kernel> {
    n: usize,
    field: FreeSwimmers<K, 2>,
}

impl<K: Kernel> Condition<K> {
    /// (v₀ₓ, v₀ᵧ − ω₀R) and ω₀.
    fn g(&self, r: f64, psi: f64) -> ([f64; 2], f64) {
        let x = ring_state(self.n, r, psi);
        let mut f = vec![0.0; x.len()];
        self.field.eval(0.0, &x, &mut f);
        // ω = ṅ · J n with J n = (−n_y, n_x).
        let omega = f[2] * (-x[3]) + f[3] * x[2];
        ([f[0], f[1] - omega * r], omega)
    }
}

impl<K: Kernel> Map for Condition<K> {
    fn inputs(&self) -> usize {
        2
    }
    fn outputs(&self) -> usize {
        2
    }
    fn eval(&self, z: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&self.g(z[0], z[1]).0);
    }
    fn jacobian(&self, z: &[f64], jac: &mut [f64]) {
        for j in 0..2 {
            let h = 1e-6 * (1.0 + z[j].abs());
            let (mut p, mut m) = ([z[0], z[1]], [z[0], z[1]]);
            p[j] += h;
            m[j] -= h;
            let (gp, gm) = (self.g(p[0], p[1]).0, self.g(m[0], m[1]).0);
            for i in 0..2 {
                jac[i + 2 * j] = (gp[i] - gm[i]) / (2.0 * h);
            }
        }
    }
}

/// A milling state with its stability.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Milling {
    /// Number of swimmers.
    pub n: usize,
    /// Radius R.
    pub radius: f64,
    /// Tilt ψ of the headings towards the centre, radians.
    pub tilt: f64,
    /// Rotation rate Ω.
    pub omega: f64,
    /// Period 2π/Ω.
    pub period: f64,
    /// |G| at the solution.
    pub residual: f64,
    /// Largest real part among the ring-symmetric modes (m = 0), trivial zeros excluded.
    pub growth_symmetric: Option<f64>,
    /// Largest real part among the symmetry-breaking modes (m ≠ 0), the translations
    /// (±iΩ) and |n| zeros excluded.
    pub growth_asymmetric: Option<f64>,
    /// The Bloch index m of the fastest-growing mode.
    pub fastest_mode: Option<usize>,
}

/// The milling state of `n` swimmers (Newton from a list of radii).
pub fn solve<K: Kernel>(n: usize) -> Result<Milling> {
    at_least("n", n, 3)?;
    let cond = Condition::<K> {
        n,
        field: FreeSwimmers::new(n),
    };
    let circumference_per = [1.2, 1.6, 2.0, 1.0, 2.5, 3.0];
    let mut last = None;
    for s in circumference_per {
        let r0 = s * n as f64 / std::f64::consts::TAU;
        match newton(
            &cond,
            &[r0, 0.0],
            NewtonOptions {
                residual_tol: 1e-12,
                ..Default::default()
            },
        ) {
            Ok(rep)
                if rep.x[0] > 0.0
                    && cohesion_model::Contact::default()
                        .gap::<2>(&ring_state(n, rep.x[0], rep.x[1]))
                        .value
                        > 0.0 =>
            {
                let (g, omega) = cond.g(rep.x[0], rep.x[1]);
                return Ok(Milling {
                    n,
                    radius: rep.x[0],
                    tilt: rep.x[1],
                    omega,
                    period: std::f64::consts::TAU / omega.abs(),
                    residual: g[0].hypot(g[1]),
                    growth_symmetric: None,
                    growth_asymmetric: None,
                    fastest_mode: None,
                });
            }
            Ok(_) => {}
            Err(e) => last = Some(e),
        }
    }
    Err(StudyError::failed(
        "milling state",
        format!(
            "none found for N = {n}{}",
            last.map_or(String::new(), |e| format!(": {e}"))
        ),
    ))
}
