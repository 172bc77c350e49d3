//! Rotations of solid harmonics, for the multipole-to-local translation along an axis.
//!
//! M2L by rotation ("point and shoot": C. A. White & M. Head-Gordon, "Rotating around
//! the quartic angular momentum barrier in fast multipole method calculations",
//! J. Chem. Phys. 105 (1996) 5061; H. Cheng, L. Greengard & V. Rokhlin, J. Comput.
//! Phys. 155 (1999) 468, §3): rotate the multipole so that the displacement D points
//! along +z, translate along z, where Θ_n^m(d ẑ) = n!/d^{n+1} δ_{m0} leaves one sum
//! per order, and rotate the local expansion back. Each step costs O(p³) instead of
//! the O(p⁴) of the direct M2L ([`super::harmonics::m2l`]), and the result is the
//! same truncated expansion (rotations keep the degree).
//!
//! With the harmonics of [`super::harmonics`], a rotation R acts on each degree as a
//! matrix T: `Υ_n^m(R s) = Σ_j T^n_{mj} Υ_n^j(s)`. For D = d (sin ϑ cos φ,
//! sin ϑ sin φ, cos ϑ) take R = R_y(−ϑ) R_z(−φ); R_z(α) is the phase e^{imα}, and the
//! rotation about y by β (x' = x cos β + z sin β, z' = −x sin β + z cos β) has a real
//! T, computed degree by degree from the recurrences Υ_n^m = [(2n − 1) z Υ_{n−1}^m −
//! r² Υ_{n−2}^m]/((n + m)(n − m)) and Υ_n^n = −w Υ_{n−1}^{n−1}/(2n) evaluated at R s:
//! r² is invariant, and the harmonic projection H of a linear factor times a degree
//! n − 1 harmonic is (Fischer inner product, in which multiplication by x_i is adjoint
//! to ∂_i and ‖Υ_n^m‖² = (2n − 1)!!/((n + m)!(n − m)!); S. Axler, P. Bourdon &
//! W. Ramey, *Harmonic Function Theory*, 2nd ed., Springer 2001, ch. 5)
//!
//! ```text
//!   H[z Υ_{n−1}^k] = (n + k)(n − k)/(2n − 1) Υ_n^k,
//!   H[w Υ_{n−1}^k] = −(n + k)(n + k + 1)/(2n − 1) Υ_n^{k+1},   w = x + iy,
//!   H[w̄ Υ_{n−1}^k] = (n − k)(n − k + 1)/(2n − 1) Υ_n^{k−1}.
//! ```
//!
//! With T_{−m,−j} = (−1)^{m+j} T_{mj} and X^{−j} = (−1)^j conj(X^j), a rotation of
//! the orders m ≥ 0 splits into real sums: for P^j = e^{ijφ} M^j,
//! `Re M̃^m = Σ_{j≥0} A_{mj} Re P^j / (1 + δ_{j0})`, `Im M̃^m = Σ_{j≥1} B_{mj} Im P^j`
//! with A_{mj} = T_{mj} + (−1)^j T_{m,−j}, B_{mj} = T_{mj} − (−1)^j T_{m,−j}. The
//! local expansion goes back (L = conj(T)ᵀ L̃) with the transposes:
//! `L^j = e^{ijφ} (Σ_k A_{kj} Re L̃^k / (1 + δ_{k0}) + i Σ_k B_{kj} Im L̃^k)`, and
//! along the axis
//! `L̃_l^k = (−1)^{l+k} Σ_{n ≤ p − l} (n + l)!/d^{n+l+1} conj(M̃_n^k)`.

/// The rotation and axial translation data of one displacement D = c_target − c_source.
#[derive(Clone, Debug)]
pub struct Rotation {
    /// Degree p.
    pub p: usize,
    /// (cos jφ, sin jφ) for j = 0 … p.
    pub phase: Vec<[f64; 2]>,
    /// A^n_{mj} for m, j = 0 … n, degree by degree from [`offset`]`(n)`, row-major;
    /// only the rows m ≤ min(n, p − n) that the axial translation uses are filled.
    pub a: Vec<f64>,
    /// B^n_{mj}, laid out as `a` (column 0 is zero).
    pub b: Vec<f64>,
    /// j!/d^{j+1} for j = 0 … p, then zeros to 2p + 4 (for blocked sums).
    pub axial: Vec<f64>,
}

/// Start of degree n in [`Rotation::a`]: Σ_{k<n} (k + 1)².
#[inline]
pub fn offset(n: usize) -> usize {
    n * (n + 1) * (2 * n + 1) / 6
}

/// T^n_{mj}(β) of the rotation about y for the rows m ≤ min(n, limit − n) (all rows
/// for limit ≥ 2p) and j = −n … n, degree by degree: row m of degree n starts at
/// m (2n + 5), column j at j + n + 2 (two zeros pad each side, for the recurrence).
pub fn y_rotation(cos_b: f64, sin_b: f64, p: usize, limit: usize) -> Vec<Vec<f64>> {
    let rows = |n: usize| n.min(limit.saturating_sub(n)) + 1;
    let mut all = vec![vec![0.0, 0.0, 1.0, 0.0, 0.0]];
    let (hc, hs) = (0.5 * (1.0 + cos_b), 0.5 * (1.0 - cos_b));
    for n in 1..=p {
        let prev = &all[n - 1];
        let (w, wp) = (2 * n + 5, 2 * n + 3);
        let ni = n as isize;
        let mut t = vec![0.0; rows(n) * w];
        // Column j of degree n at j + n + 2; column k of degree n − 1 at k + n + 1.
        for m in 0..rows(n) {
            let (out, top) = (&mut t[m * w..(m + 1) * w], m == n);
            let old = &prev[if top { n - 1 } else { m } * wp..][..wp];
            let scale = if top {
                -1.0 / (2 * n * (2 * n - 1)) as f64
            } else {
                1.0 / ((n + m) * (n - m)) as f64
            };
            for j in -ni..=ni {
                let up = ((ni + j - 1) * (ni + j)) as f64; // from Υ^{j−1}
                let down = ((ni - j - 1) * (ni - j)) as f64; // from Υ^{j+1}
                let same = ((ni + j) * (ni - j)) as f64;
                let k = (j + ni + 1) as usize;
                let (lo, mid, hi) = (old[k - 1], old[k], old[k + 1]);
                out[k + 1] = scale
                    * if top {
                        // Υ_n^n(Rs) = −w' Υ_{n−1}^{n−1}(Rs)/(2n),
                        // w' = (1 + cos β)/2 w − (1 − cos β)/2 w̄ + sin β z.
                        -hc * up * lo - hs * down * hi + sin_b * same * mid
                    } else {
                        // Υ_n^m(Rs) ∝ H[z' Υ_{n−1}^m(Rs)], z' = −sin β (w + w̄)/2 + cos β z.
                        cos_b * same * mid + 0.5 * sin_b * (up * lo - down * hi)
                    };
            }
        }
        all.push(t);
    }
    all
}

impl Rotation {
    /// The data for displacement `dvec` (non-zero) and degree p.
    pub fn new(dvec: [f64; 3], p: usize) -> Self {
        let [x, y, z] = dvec;
        let rho = x.hypot(y);
        let d = rho.hypot(z);
        let (c, s) = if rho > 0.0 {
            (x / rho, y / rho)
        } else {
            (1.0, 0.0)
        };
        let mut phase = vec![[1.0, 0.0]; p + 1];
        for j in 1..=p {
            let [pr, pi] = phase[j - 1];
            phase[j] = [pr * c - pi * s, pr * s + pi * c];
        }
        // R_y(−ϑ): cos = z/d, sin = −ρ/d takes (ρ, 0, z) to (0, 0, d).
        let t = y_rotation(z / d, -rho / d, p, p);
        // RB − 1 zeros past the end, read by the blocked transposed products.
        let size = offset(p + 1) + 3;
        let (mut a, mut b) = (vec![0.0; size], vec![0.0; size]);
        for (n, tn) in t.iter().enumerate() {
            let w = 2 * n + 5;
            for m in 0..tn.len() / w {
                for j in 0..=n {
                    let (plus, minus) = (tn[m * w + n + 2 + j], tn[m * w + n + 2 - j]);
                    let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
                    let at = offset(n) + m * (n + 1) + j;
                    a[at] = plus + sign * minus;
                    // B_{0j} = 0 (T_{0,−j} = (−1)^j T_{0j}): the m = 0 orders stay real.
                    b[at] = if j == 0 || m == 0 {
                        0.0
                    } else {
                        plus - sign * minus
                    };
                }
            }
        }
        let mut axial = vec![0.0; 2 * p + 4];
        axial[0] = 1.0 / d;
        for j in 1..=p {
            axial[j] = axial[j - 1] * j as f64 / d;
        }
        Rotation {
            p,
            phase,
            a,
            b,
            axial,
        }
    }
}

#[cfg(test)]
mod tests {
    //! The rotation against the harmonics evaluated at the rotated point, and the
    //! rotated M2L (the dispatched kernel and the portable one) against the direct one
    //! ([`super::super::harmonics::m2l`], itself tested against exact potentials).
    use super::*;
    use crate::fmm::harmonics::{C, idx, len, m2l, regular};
    use crate::fmm::kernels::{self, BATCH, M2lLanes};

    /// A deterministic pseudo-random number in [−1, 1).
    fn rnd(k: &mut u64) -> f64 {
        *k = k
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*k >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    #[test]
    fn y_rotation_maps_the_harmonics() {
        let p = 30;
        let mut k = 7;
        for beta in [0.0, 0.3, -1.1, 2.0, std::f64::consts::PI] {
            let t = y_rotation(f64::cos(beta), f64::sin(beta), p, 2 * p);
            let s = [rnd(&mut k), rnd(&mut k), rnd(&mut k)];
            let r = [
                s[0] * beta.cos() + s[2] * beta.sin(),
                s[1],
                -s[0] * beta.sin() + s[2] * beta.cos(),
            ];
            let (mut ys, mut yr) = (
                vec![C::new(0.0, 0.0); len(p)],
                vec![C::new(0.0, 0.0); len(p)],
            );
            regular(s, p, &mut ys);
            regular(r, p, &mut yr);
            for n in 0..=p {
                let (w, ni) = (2 * n + 5, n as isize);
                // The size of the terms: Σ_j |T_{mj} Υ_n^j(s)|.
                for m in 0..=n {
                    let (mut sum, mut size) = (C::new(0.0, 0.0), 0.0);
                    for j in -ni..=ni {
                        let term = ys[idx(n, j)] * t[n][m * w + (j + ni + 2) as usize];
                        sum += term;
                        size += term.norm();
                    }
                    let err = (sum - yr[idx(n, m as isize)]).norm();
                    assert!(
                        err <= 1e-13 * size.max(yr[idx(n, m as isize)].norm()),
                        "β {beta} n {n} m {m}: {err:e} of {size:e}"
                    );
                }
            }
        }
    }

    #[test]
    fn rotated_m2l_equals_the_direct_m2l() {
        let mut k = 11;
        for p in [1, 2, 5, 13, 20, 30] {
            for dvec in [
                [2.5, -1.0, 3.0],
                [0.0, 0.0, 4.0],
                [0.0, 0.0, -4.0],
                [3.0, 4.0, 0.0],
                [-0.7, 0.2, -2.9],
            ] {
                // Multipoles of random charges within radius 1 of the source centre.
                let mut mults = vec![vec![C::new(0.0, 0.0); len(p)]; BATCH];
                let mut scratch = vec![C::new(0.0, 0.0); len(p)];
                for m in &mut mults {
                    for _ in 0..5 {
                        let s = [rnd(&mut k), rnd(&mut k), rnd(&mut k)].map(|v| v * 0.57);
                        crate::fmm::harmonics::p2m(s, rnd(&mut k), p, m, &mut scratch);
                    }
                    crate::fmm::harmonics::fill_negative(p, m);
                }
                let rot = Rotation::new(dvec, p);
                for kernel in [kernels::m2l, kernels::m2l_portable] {
                    let mut w = M2lLanes::new(p);
                    for (b, m) in mults.iter().enumerate() {
                        for n in 0..=p {
                            for o in 0..=n {
                                let c = m[idx(n, o as isize)];
                                (w.mre[n * (n + 1) / 2 + o][b], w.mim[n * (n + 1) / 2 + o][b]) =
                                    (c.re, c.im);
                            }
                        }
                    }
                    kernel(&rot, &mut w);
                    let (lre, lim) = (&w.lre, &w.lim);
                    for (b, m) in mults.iter().enumerate() {
                        let mut want = vec![C::new(0.0, 0.0); len(p)];
                        m2l(m, dvec, p, &mut want, &mut scratch);
                        let size = want.iter().map(|c| c.norm()).fold(0.0, f64::max);
                        for n in 0..=p {
                            for o in 0..=n {
                                let got = C::new(
                                    lre[n * (n + 1) / 2 + o][b],
                                    lim[n * (n + 1) / 2 + o][b],
                                );
                                let w = want[idx(n, o as isize)];
                                assert!(
                                    (got - w).norm() <= 1e-12 * size,
                                    "p {p} D {dvec:?} lane {b} ({n}, {o}): {got} vs {w}"
                                );
                            }
                        }
                    }
                }
            }
        }
    }
}
