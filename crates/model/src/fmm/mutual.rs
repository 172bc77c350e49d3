//! The mutual direct sum of two leaves: every pair (i ∈ A, j ∈ B) is computed once
//! and acts on both charges (Newton's third law for the swimmers' kernel),
//!
//! ```text
//!   u_i += q_j (x_i − x_j)/r³,    u_j −= q_i (x_i − x_j)/r³,    r = |x_i − x_j|,
//! ```
//!
//! which halves the work of the near field against summing A ← B and B ← A
//! separately (W. Dehnen, "A hierarchical O(N) force calculation algorithm",
//! J. Comput. Phys. 179 (2002) 27–42, §3.2, mutual interactions). A pair at zero
//! distance contributes nothing.
//!
//! As in [`super::kernels`], the AVX-512 version (1/r by `vrsqrt14pd` and one or two
//! Newton steps, eight sources of B per vector, four charges of A at a time,
//! the velocities of B read and written as vectors) is chosen at run time, and a
//! portable loop serves other processors; with two Newton steps the two agree to
//! round-off.
#![allow(unsafe_code)]

use super::kernels::Sources;
#[cfg(target_arch = "x86_64")]
use super::kernels::inv_cube_avx512;

/// Charges of A per pass of the AVX-512 loop (of 2, 3 and 4, 4 was fastest: 0.645,
/// 0.654 and 0.680 ns per pair with one Newton step).
const TARGETS: usize = 4;

/// Squared distances are clamped to at least this, so that 1/r³ stays finite: a
/// pair at zero distance then contributes (x_i − x_j) · finite = 0 exactly, and
/// lanes past the end of B (charge 0) contribute 0 · finite = 0.
const TINY: f64 = 1e-200;

/// Velocity accumulators of a block of charges, structure of arrays.
#[derive(Debug)]
pub struct Acc<'a> {
    /// x components.
    pub x: &'a mut [f64],
    /// y components.
    pub y: &'a mut [f64],
    /// z components.
    pub z: &'a mut [f64],
}

/// Adds the mutual interactions of the charges `a` and `b` to their accumulators
/// `ua` and `ub` (each as long as its charges). `newton` is the number of Newton
/// steps after the hardware estimate of 1/r (AVX-512 only): 1 leaves a relative
/// error below 1.7e-8 in 1/r³ (the estimate's 2⁻¹⁴ squared, times 3/2 · 3), 2 or
/// more round-off. Pairs closer than 1e-100 count as at that distance (exactly 0
/// at zero distance).
pub fn p2p_mutual(a: Sources<'_>, ua: Acc<'_>, b: Sources<'_>, ub: Acc<'_>, newton: usize) {
    let fits = |s: &Sources<'_>, u: &Acc<'_>| {
        let n = s.x.len();
        [
            s.y.len(),
            s.z.len(),
            s.q.len(),
            u.x.len(),
            u.y.len(),
            u.z.len(),
        ] == [n; 6]
    };
    assert!(
        fits(&a, &ua) && fits(&b, &ub),
        "p2p_mutual: charges and accumulators of unequal length"
    );
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx512f") && std::arch::is_x86_feature_detected!("fma")
    {
        // SAFETY: the processor supports AVX-512F (checked at run time); the lengths
        // were checked above.
        return unsafe {
            if newton <= 1 {
                mutual_avx512::<1>(a, ua, b, ub)
            } else {
                mutual_avx512::<2>(a, ua, b, ub)
            }
        };
    }
    p2p_mutual_portable(a, ua, b, ub)
}

/// The portable loop of [`p2p_mutual`] (exact 1/r³; public so that the tests check it
/// on processors where the AVX-512 version is the one chosen).
pub fn p2p_mutual_portable(a: Sources<'_>, ua: Acc<'_>, b: Sources<'_>, ub: Acc<'_>) {
    for i in 0..a.x.len() {
        let (xi, yi, zi, qi) = (a.x[i], a.y[i], a.z[i], a.q[i]);
        let (mut sx, mut sy, mut sz) = (0.0, 0.0, 0.0);
        for j in 0..b.x.len() {
            let (dx, dy, dz) = (xi - b.x[j], yi - b.y[j], zi - b.z[j]);
            let r2 = (dx * dx + dy * dy + dz * dz).max(TINY);
            let w = 1.0 / (r2 * r2.sqrt());
            let (wi, wj) = (b.q[j] * w, qi * w);
            (sx, sy, sz) = (sx + dx * wi, sy + dy * wi, sz + dz * wi);
            ub.x[j] -= dx * wj;
            ub.y[j] -= dy * wj;
            ub.z[j] -= dz * wj;
        }
        ua.x[i] += sx;
        ua.y[i] += sy;
        ua.z[i] += sz;
    }
}

/// The AVX-512 loop: [`TARGETS`] charges of A (broadcast) against eight of B per
/// step; the partial sums of B over those targets are added to its accumulators with
/// one masked load and store per component (masks cover the last, partial vector).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn mutual_avx512<const NEWTON: usize>(a: Sources<'_>, ua: Acc<'_>, b: Sources<'_>, ub: Acc<'_>) {
    use std::arch::x86_64::*;
    let (na, nb) = (a.x.len(), b.x.len());
    let (zero, tiny) = (_mm512_setzero_pd(), _mm512_set1_pd(TINY));
    let mut i = 0;
    while i < na {
        let m = (na - i).min(TARGETS);
        // Unused target slots repeat the first target with charge 0 (they add 0 to B).
        let t: [[__m512d; 4]; TARGETS] = std::array::from_fn(|k| {
            let (ix, q) = if k < m { (i + k, a.q[i + k]) } else { (i, 0.0) };
            [
                _mm512_set1_pd(a.x[ix]),
                _mm512_set1_pd(a.y[ix]),
                _mm512_set1_pd(a.z[ix]),
                _mm512_set1_pd(q),
            ]
        });
        let mut u = [[zero; 3]; TARGETS];
        let mut j = 0;
        while j < nb {
            let valid: __mmask8 = if j + 8 <= nb {
                0xff
            } else {
                (1u8 << (nb - j)) - 1
            };
            // SAFETY: the mask keeps every lane read or written below index nb, the
            // length of each of B's slices (checked by the caller).
            let (x, y, z, q) = unsafe {
                (
                    _mm512_maskz_loadu_pd(valid, b.x.as_ptr().add(j)),
                    _mm512_maskz_loadu_pd(valid, b.y.as_ptr().add(j)),
                    _mm512_maskz_loadu_pd(valid, b.z.as_ptr().add(j)),
                    _mm512_maskz_loadu_pd(valid, b.q.as_ptr().add(j)),
                )
            };
            let (mut vx, mut vy, mut vz) = (zero, zero, zero);
            for (t, u) in t.iter().zip(u.iter_mut()) {
                let (dx, dy, dz) = (
                    _mm512_sub_pd(t[0], x),
                    _mm512_sub_pd(t[1], y),
                    _mm512_sub_pd(t[2], z),
                );
                let r2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
                let w = inv_cube_avx512::<NEWTON>(_mm512_max_pd(r2, tiny));
                let (wi, wj) = (_mm512_mul_pd(q, w), _mm512_mul_pd(t[3], w));
                u[0] = _mm512_fmadd_pd(dx, wi, u[0]);
                u[1] = _mm512_fmadd_pd(dy, wi, u[1]);
                u[2] = _mm512_fmadd_pd(dz, wi, u[2]);
                vx = _mm512_fnmadd_pd(dx, wj, vx);
                vy = _mm512_fnmadd_pd(dy, wj, vy);
                vz = _mm512_fnmadd_pd(dz, wj, vz);
            }
            for (acc, v) in [(&mut *ub.x, vx), (&mut *ub.y, vy), (&mut *ub.z, vz)] {
                // SAFETY: as for the loads above (acc has length nb).
                unsafe {
                    let p = acc.as_mut_ptr().add(j);
                    let old = _mm512_maskz_loadu_pd(valid, p);
                    _mm512_mask_storeu_pd(p, valid, _mm512_add_pd(old, v));
                }
            }
            j += 8;
        }
        for (k, u) in u.iter().enumerate().take(m) {
            ua.x[i + k] += _mm512_reduce_add_pd(u[0]);
            ua.y[i + k] += _mm512_reduce_add_pd(u[1]);
            ua.z[i + k] += _mm512_reduce_add_pd(u[2]);
        }
        i += TARGETS;
    }
}
