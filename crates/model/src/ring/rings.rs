//! N vortex rings in space: the field (each ring moves rigidly with the motion fitted
//! to the velocities the others induce at its material points, [`super`]) and their
//! collision event (the distance between the continuous core circles).

use nalgebra::Vector3;

use super::model::{RingModel, ring_frame};
use super::quadrature::circle;
use crate::dynamics::{Direction, EventFunction, VectorField};

/// N vortex rings (state layout as for swimmers: [c₁, n₁, c₂, n₂, …], D = 3).
#[derive(Clone, Copy, Debug)]
pub struct Rings {
    /// The ring model.
    pub model: RingModel,
    /// Number of rings.
    pub count: usize,
}

/// Centre and unit normal of ring `i` of a flat state.
fn pose(x: &[f64], i: usize) -> (Vector3<f64>, Vector3<f64>) {
    let c = Vector3::new(x[6 * i], x[6 * i + 1], x[6 * i + 2]);
    let n = Vector3::new(x[6 * i + 3], x[6 * i + 4], x[6 * i + 5]).normalize();
    (c, n)
}

impl RingModel {
    /// The rigid motion fitted to velocities `u` at the material points of the ring
    /// (c, n) with offsets `r` = **y**ⱼ − **c**: (**V**, d**n**/dt) with **V** the mean and
    /// d**n**/dt = **Ω** × **n** = (2/(Ma²)) **L** × **n**, **L** = Σ **r**ⱼ × (**u**ⱼ − **V**) (the
    /// inertia (Ma²/2)(𝟙 + **nn**ᵀ) of equally spaced points, inverted in closed form).
    pub fn fitted_motion(
        &self,
        n: &Vector3<f64>,
        r: &[Vector3<f64>],
        u: &[Vector3<f64>],
    ) -> (Vector3<f64>, Vector3<f64>) {
        let m = r.len() as f64;
        let v = u.iter().fold(Vector3::zeros(), |a, b| a + b) / m;
        let l = r
            .iter()
            .zip(u)
            .fold(Vector3::zeros(), |acc, (p, w)| acc + p.cross(&(w - v)));
        (v, l.cross(n) * (2.0 / (m * self.radius * self.radius)))
    }

    /// Offsets **y**ⱼ − **c** of `m` equally spaced material points of a ring with
    /// normal n.
    pub fn offsets(&self, n: &Vector3<f64>, m: usize) -> Vec<Vector3<f64>> {
        let (e1, e2) = ring_frame(n);
        circle(m)
            .iter()
            .map(|&(c, s)| (e1 * c + e2 * s) * self.radius)
            .collect()
    }
}

impl VectorField for Rings {
    fn dim(&self) -> usize {
        6 * self.count
    }

    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        let poses: Vec<_> = (0..self.count).map(|i| pose(x, i)).collect();
        for (i, (c, n)) in poses.iter().enumerate() {
            // The self-induced velocity at a ring's own points is exactly U n = n: by
            // its rotational symmetry and its reflection symmetry in its own plane,
            // and by the calibration of Γ. Only the other rings are summed.
            let closest = poses
                .iter()
                .enumerate()
                .filter(|(k, _)| *k != i)
                .map(|(_, (ck, _))| (ck - c).norm())
                .fold(f64::INFINITY, f64::min);
            let r = self.model.offsets(n, self.model.fit_points(closest));
            let u: Vec<Vector3<f64>> = r
                .iter()
                .map(|p| {
                    let y = c + p;
                    poses
                        .iter()
                        .enumerate()
                        .filter(|(k, _)| *k != i)
                        .fold(Vector3::zeros(), |acc, (_, (ck, nk))| {
                            acc + self.model.velocity(ck, nk, &y)
                        })
                })
                .collect();
            let (v, dn) = self.model.fitted_motion(n, &r, &u);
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

/// Collision of rings in space (terminal, decreasing): the distance between the core
/// circles of two different rings falls below `distance` (default: the charge
/// contact distance 0.05).
#[derive(Clone, Copy, Debug)]
pub struct RingCollision {
    /// The ring model (its radius).
    pub model: RingModel,
    /// Contact distance between the vortex cores.
    pub distance: f64,
}

/// Samples of the distance search along the first circle.
const SAMPLES: usize = 64;

/// Distance from p to the circle of radius a about (c, n): √((ρ − a)² + z²).
fn to_circle(p: &Vector3<f64>, c: &Vector3<f64>, n: &Vector3<f64>, a: f64) -> f64 {
    let r = p - c;
    let z = r.dot(n);
    let rho = (r - n * z).norm();
    (rho - a).hypot(z)
}

impl RingCollision {
    /// The distance between two core circles: the minimum over circle 1 of the
    /// distance to circle 2 (closed form), sampled at 64 points and refined by
    /// golden-section search about the best sample (J. Kiefer, Proc. AMS 4 (1953)
    /// 502), to 10⁻⁹ of the sample spacing.
    pub fn circle_distance(
        &self,
        (c1, n1): (Vector3<f64>, Vector3<f64>),
        other: (Vector3<f64>, Vector3<f64>),
    ) -> f64 {
        let a = self.model.radius;
        let (e1, e2) = ring_frame(&n1);
        let at = |phi: f64| {
            let (s, c) = phi.sin_cos();
            to_circle(&(c1 + (e1 * c + e2 * s) * a), &other.0, &other.1, a)
        };
        let h = std::f64::consts::TAU / SAMPLES as f64;
        let best = (0..SAMPLES)
            .map(|j| (j as f64 * h, at(j as f64 * h)))
            .fold((0.0, f64::INFINITY), |b, s| if s.1 < b.1 { s } else { b });
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let (mut lo, mut hi) = (best.0 - h, best.0 + h);
        let (mut x1, mut x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        let (mut f1, mut f2) = (at(x1), at(x2));
        while hi - lo > 1e-9 * h {
            if f1 < f2 {
                (hi, x2, f2) = (x2, x1, f1);
                x1 = hi - g * (hi - lo);
                f1 = at(x1);
            } else {
                (lo, x1, f1) = (x1, x2, f2);
                x2 = lo + g * (hi - lo);
                f2 = at(x2);
            }
        }
        best.1.min(f1).min(f2)
    }

    /// Closest core-to-core distance between different rings of a flat state.
    pub fn closest(&self, x: &[f64]) -> f64 {
        let count = x.len() / 6;
        let mut best = f64::INFINITY;
        for i in 0..count {
            for j in (i + 1)..count {
                best = best.min(self.circle_distance(pose(x, i), pose(x, j)));
            }
        }
        best
    }
}

impl EventFunction for RingCollision {
    fn name(&self) -> &str {
        "collision"
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        self.closest(x) - self.distance
    }
    fn direction(&self) -> Direction {
        Direction::Decreasing
    }
}
