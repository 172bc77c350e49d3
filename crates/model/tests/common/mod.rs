//! Helpers of the unequal-swimmer tests.
#![allow(dead_code)]

use cohesion_model::VectorField;
use cohesion_model::nalgebra::Vector3;
use cohesion_model::school::SplitMix64;

/// A random body-frame pair state (d, n), d in [−3, 3]³, n a random direction.
pub fn random_pair_state(rng: &mut SplitMix64) -> [f64; 6] {
    let d = [0, 1, 2].map(|_| 6.0 * rng.uniform() - 3.0);
    let n = Vector3::new(rng.normal(), rng.normal(), rng.normal()).normalize();
    [d[0], d[1], d[2], n.x, n.y, n.z]
}

/// Whether swimmer 2 (length `l`) of the pair state `x` keeps every charge at least
/// 0.3 from swimmer 1's (length 1, along e_y at the origin) and from its body.
pub fn apart(x: &[f64; 6], l: f64) -> bool {
    let d = Vector3::new(x[0], x[1], x[2]);
    let n = Vector3::new(x[3], x[4], x[5]).normalize();
    let c2 = [d + n * (0.5 * l), d - n * (0.5 * l)];
    let c1 = [Vector3::y() * 0.5, -Vector3::y() * 0.5];
    c1.iter().all(|a| c2.iter().all(|b| (a - b).norm() > 0.3))
        && (0..=20).all(|k| {
            let p = d + n * (l * (k as f64 / 20.0 - 0.5));
            let q = Vector3::new(p.x, p.y.clamp(-0.5, 0.5), p.z);
            (p - q).norm() > 0.3
        })
}

/// `n` swimmers with centres at least `spacing` apart in a box, random orientations.
pub fn random_group_state(rng: &mut SplitMix64, n: usize, spacing: f64) -> Vec<f64> {
    let mut centres: Vec<Vector3<f64>> = Vec::new();
    while centres.len() < n {
        let c =
            Vector3::new(rng.uniform(), rng.uniform(), rng.uniform()) * (2.0 * spacing * n as f64);
        if centres.iter().all(|o| (o - c).norm() > spacing) {
            centres.push(c);
        }
    }
    centres
        .iter()
        .flat_map(|c| {
            let o = Vector3::new(rng.normal(), rng.normal(), rng.normal()).normalize();
            [c.x, c.y, c.z, o.x, o.y, o.z]
        })
        .collect()
}

/// f(x).
pub fn eval(f: &impl VectorField, x: &[f64]) -> Vec<f64> {
    let mut v = vec![0.0; x.len()];
    f.eval(0.0, x, &mut v);
    v
}
