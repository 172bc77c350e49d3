//! Initial arrangements of schools (groups of swimmers), in `D` = 2 or 3 dimensions.
//!
//! Conventions: swimming direction +y (as for the pair), lengths in body lengths.
//! * [`triangle`]: a planar triangular lattice, the leader in front (y = 0), row k
//!   (k = 0, 1, …) of k + 1 swimmers at y = −k h, lateral spacing `spacing`,
//!   h = spacing·√3/2;
//! * [`diamond`]: the rhombic lattice of rows 1, 2, …, m, …, 2, 1;
//! * [`ring`]: N swimmers on a circle of radius R in the xy-plane, each tangent to it
//!   (counter-clockwise: the milling configuration);
//! * [`octahedron`]: the 3D diamond lattice, the points of the cubic lattice with
//!   |i| + |j| + |k| ≤ L (D = 3);
//! * [`sphere`]: N swimmers uniformly in a ball of the given number density, no two
//!   centres closer than `min_distance`, orientations e_y perturbed by a Gaussian of
//!   standard deviation `noise` (radians) per transverse component; seeded.

use nalgebra::SVector;

use crate::error::ModelError;
use crate::swimmer::Swimmer;

fn swimmer<const D: usize>(x: f64, y: f64, z: f64, n: [f64; 3]) -> Result<Swimmer<D>, ModelError> {
    let mut c = SVector::<f64, D>::zeros();
    let mut o = SVector::<f64, D>::zeros();
    let (p, q) = ([x, y, z], n);
    for k in 0..D.min(3) {
        c[k] = p[k];
        o[k] = q[k];
    }
    Swimmer::new(0, c, o)
}

fn at_least_one(name: &'static str, v: usize) -> Result<(), ModelError> {
    if v == 0 {
        return Err(ModelError::BadParameter { name, value: 0.0 });
    }
    Ok(())
}

fn positive(name: &'static str, v: f64) -> Result<(), ModelError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(ModelError::BadParameter { name, value: v })
    }
}

/// The planar triangular school of `rows` rows.
pub fn triangle<const D: usize>(rows: usize, spacing: f64) -> Result<Vec<Swimmer<D>>, ModelError> {
    positive("spacing", spacing)?;
    at_least_one("rows", rows)?;
    let h = spacing * 3f64.sqrt() / 2.0;
    let mut v = Vec::new();
    for k in 0..rows {
        for j in 0..=k {
            let x = (j as f64 - 0.5 * k as f64) * spacing;
            v.push(swimmer(x, -(k as f64) * h, 0.0, [0.0, 1.0, 0.0])?);
        }
    }
    Ok(v)
}

/// The planar diamond (rhombic) school with `width` swimmers in its widest row.
pub fn diamond<const D: usize>(width: usize, spacing: f64) -> Result<Vec<Swimmer<D>>, ModelError> {
    positive("spacing", spacing)?;
    at_least_one("width", width)?;
    let h = spacing * 3f64.sqrt() / 2.0;
    let mut v = Vec::new();
    for k in 0..(2 * width - 1) {
        let count = if k < width { k + 1 } else { 2 * width - 1 - k };
        for j in 0..count {
            let x = (j as f64 - 0.5 * (count - 1) as f64) * spacing;
            v.push(swimmer(x, -(k as f64) * h, 0.0, [0.0, 1.0, 0.0])?);
        }
    }
    Ok(v)
}

/// The milling ring: `n` swimmers on the circle of radius `radius`, tangent to it,
/// swimming counter-clockwise; swimmer k at angle 2πk/n.
pub fn ring<const D: usize>(n: usize, radius: f64) -> Result<Vec<Swimmer<D>>, ModelError> {
    positive("radius", radius)?;
    if n < 2 {
        return Err(ModelError::TooFewSwimmers { need: 2, got: n });
    }
    (0..n)
        .map(|k| {
            let (s, c) = (std::f64::consts::TAU * k as f64 / n as f64).sin_cos();
            swimmer(radius * c, radius * s, 0.0, [-s, c, 0.0])
        })
        .collect()
}

/// The 3D diamond (octahedral) school: cubic-lattice points with |i| + |j| + |k| ≤ L.
pub fn octahedron(layers: usize, spacing: f64) -> Result<Vec<Swimmer<3>>, ModelError> {
    positive("spacing", spacing)?;
    let l = layers as i64;
    let mut v = Vec::new();
    for i in -l..=l {
        for j in -l..=l {
            for k in -l..=l {
                if i.abs() + j.abs() + k.abs() <= l {
                    v.push(swimmer(
                        i as f64 * spacing,
                        j as f64 * spacing,
                        k as f64 * spacing,
                        [0.0, 1.0, 0.0],
                    )?);
                }
            }
        }
    }
    Ok(v)
}

/// SplitMix64 (Steele, Lea & Flood, OOPSLA 2014): a small, reproducible generator.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator with this seed.
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform on [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Standard normal (Box–Muller).
    pub fn normal(&mut self) -> f64 {
        let u = 1.0 - self.uniform();
        let v = self.uniform();
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }
}

/// `n` swimmers in a ball of number density `density` (swimmers per unit volume; the
/// radius is (3n/(4π density))^{1/3}), centres at least `min_distance` apart
/// (rejection sampling), orientations e_y + noise, seeded.
pub fn sphere(
    n: usize,
    density: f64,
    min_distance: f64,
    noise: f64,
    seed: u64,
) -> Result<Vec<Swimmer<3>>, ModelError> {
    positive("density", density)?;
    if !(noise.is_finite() && noise >= 0.0) {
        return Err(ModelError::BadParameter {
            name: "noise",
            value: noise,
        });
    }
    let radius = (3.0 * n as f64 / (4.0 * std::f64::consts::PI * density)).cbrt();
    let mut rng = SplitMix64::new(seed);
    let cell = min_distance.max(1e-9);
    let mut grid: std::collections::HashMap<[i64; 3], Vec<SVector<f64, 3>>> =
        std::collections::HashMap::new();
    let key = |p: &SVector<f64, 3>| [0, 1, 2].map(|k| (p[k] / cell).floor() as i64);
    let mut v = Vec::with_capacity(n);
    let mut tries = 0usize;
    while v.len() < n {
        tries += 1;
        if tries > 1000 * n.max(1) {
            return Err(ModelError::BadParameter {
                name: "density (too dense for the minimum distance)",
                value: density,
            });
        }
        let p = SVector::<f64, 3>::new(
            radius * (2.0 * rng.uniform() - 1.0),
            radius * (2.0 * rng.uniform() - 1.0),
            radius * (2.0 * rng.uniform() - 1.0),
        );
        if p.norm() > radius {
            continue;
        }
        let k = key(&p);
        let close = (-1..=1).any(|a| {
            (-1..=1).any(|b| {
                (-1..=1).any(|c| {
                    grid.get(&[k[0] + a, k[1] + b, k[2] + c])
                        .is_some_and(|ps| ps.iter().any(|q| (q - p).norm() < min_distance))
                })
            })
        });
        if close {
            continue;
        }
        grid.entry(k).or_default().push(p);
        let o = [noise * rng.normal(), 1.0, noise * rng.normal()];
        v.push(swimmer(p.x, p.y, p.z, o)?);
    }
    Ok(v)
}
