//! The two inner loops of the FMM, written for the vector units: the direct sum
//! (P2P) and the multipole-to-local translation (M2L).
//!
//! Both are plain Rust over split (structure-of-arrays) data with independent lanes,
//! so that the compiler vectorises them without reassociating any sum; they are
//! compiled for the baseline target and with AVX2 + FMA (M2L with fused
//! multiply–adds), and the direct sum also with AVX-512 intrinsics (1/r by the
//! hardware estimate and Newton steps); the best version the processor has is
//! chosen at run time. The versions agree to round-off, not bit for bit: a run is
//! reproducible on one kind of processor, and across kinds to ~1e-15 per evaluation.
#![allow(unsafe_code)]

/// Lanes of the direct sum.
const LANES: usize = 4;

/// Charges in structure-of-arrays form.
#[derive(Clone, Copy, Debug)]
pub struct Sources<'a> {
    /// x coordinates.
    pub x: &'a [f64],
    /// y coordinates.
    pub y: &'a [f64],
    /// z coordinates.
    pub z: &'a [f64],
    /// Charges.
    pub q: &'a [f64],
}

#[inline(always)]
fn pair(t: [f64; 3], x: f64, y: f64, z: f64, q: f64) -> [f64; 3] {
    let (dx, dy, dz) = (t[0] - x, t[1] - y, t[2] - z);
    let r2 = dx * dx + dy * dy + dz * dz;
    let w = q / (r2 * r2.sqrt());
    let w = if r2 > 0.0 { w } else { 0.0 };
    [dx * w, dy * w, dz * w]
}

#[inline(always)]
fn p2p_body(t: [f64; 3], s: Sources<'_>) -> [f64; 3] {
    let (mut ux, mut uy, mut uz) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
    let chunks =
        s.x.chunks_exact(LANES)
            .zip(s.y.chunks_exact(LANES))
            .zip(s.z.chunks_exact(LANES))
            .zip(s.q.chunks_exact(LANES));
    for (((x, y), z), q) in chunks {
        for l in 0..LANES {
            let w = pair(t, x[l], y[l], z[l], q[l]);
            ux[l] += w[0];
            uy[l] += w[1];
            uz[l] += w[2];
        }
    }
    let sum = |a: &[f64; LANES]| a.iter().sum::<f64>();
    let mut u = [sum(&ux), sum(&uy), sum(&uz)];
    for j in s.q.len() - s.q.len() % LANES..s.q.len() {
        let w = pair(t, s.x[j], s.y[j], s.z[j], s.q[j]);
        u = [u[0] + w[0], u[1] + w[1], u[2] + w[2]];
    }
    u
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn p2p_avx2(t: [f64; 3], s: Sources<'_>) -> [f64; 3] {
    p2p_body(t, s)
}

/// The direct sum with AVX-512 for [`TARGETS`] targets at once (each source load
/// serves all of them): 1/r by the hardware estimate `vrsqrt14pd` (relative error
/// < 2⁻¹⁴) and two Newton steps y ← y (3 − r² y²)/2, which square the error twice
/// (< 6.1e-5 → 5.6e-9 → round-off); no division or square root, whose throughput
/// bounds the portable loop. Eight sources per step.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn p2p_avx512(t: &[[f64; 3]; TARGETS], s: Sources<'_>) -> [[f64; 3]; TARGETS] {
    use std::arch::x86_64::*;
    let n = s.q.len().min(s.x.len()).min(s.y.len()).min(s.z.len());
    let whole = n - n % 8;
    let tv = t.map(|t| {
        [
            _mm512_set1_pd(t[0]),
            _mm512_set1_pd(t[1]),
            _mm512_set1_pd(t[2]),
        ]
    });
    let zero = _mm512_setzero_pd();
    let mut u = [[zero; 3]; TARGETS];
    let mut j = 0;
    while j < whole {
        // SAFETY: j + 8 ≤ n ≤ the length of every slice read.
        let (x, y, z, q) = unsafe {
            (
                _mm512_loadu_pd(s.x.as_ptr().add(j)),
                _mm512_loadu_pd(s.y.as_ptr().add(j)),
                _mm512_loadu_pd(s.z.as_ptr().add(j)),
                _mm512_loadu_pd(s.q.as_ptr().add(j)),
            )
        };
        for (tv, u) in tv.iter().zip(u.iter_mut()) {
            let (dx, dy, dz) = (
                _mm512_sub_pd(tv[0], x),
                _mm512_sub_pd(tv[1], y),
                _mm512_sub_pd(tv[2], z),
            );
            let r2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
            let w = _mm512_mul_pd(q, inv_cube_avx512::<2>(r2));
            let w = _mm512_maskz_mov_pd(_mm512_cmp_pd_mask::<_CMP_GT_OQ>(r2, zero), w);
            u[0] = _mm512_fmadd_pd(dx, w, u[0]);
            u[1] = _mm512_fmadd_pd(dy, w, u[1]);
            u[2] = _mm512_fmadd_pd(dz, w, u[2]);
        }
        j += 8;
    }
    let mut out = u.map(|u| u.map(|v| _mm512_reduce_add_pd(v)));
    for (o, t) in out.iter_mut().zip(t) {
        for j in whole..n {
            let w = pair(*t, s.x[j], s.y[j], s.z[j], s.q[j]);
            *o = [o[0] + w[0], o[1] + w[1], o[2] + w[2]];
        }
    }
    out
}

/// 1/r³ from r² (r² > 0), eight lanes: the hardware estimate `vrsqrt14pd` of 1/r
/// (relative error < 2⁻¹⁴) and `NEWTON` steps y ← y (3/2 − r² y²/2), each squaring
/// the error (< 6.1e-5 → 5.6e-9 → round-off), cubed.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
#[inline]
pub(super) fn inv_cube_avx512<const NEWTON: usize>(
    r2: std::arch::x86_64::__m512d,
) -> std::arch::x86_64::__m512d {
    use std::arch::x86_64::*;
    let h = _mm512_mul_pd(_mm512_set1_pd(0.5), r2);
    let mut inv = _mm512_rsqrt14_pd(r2);
    for _ in 0..NEWTON {
        let e = _mm512_fnmadd_pd(h, _mm512_mul_pd(inv, inv), _mm512_set1_pd(1.5));
        inv = _mm512_mul_pd(inv, e);
    }
    _mm512_mul_pd(inv, _mm512_mul_pd(inv, inv))
}

/// Targets per pass of the direct sum.
pub const TARGETS: usize = 4;

/// The direct sum [`p2p`] for [`TARGETS`] targets.
pub fn p2p_many(t: &[[f64; 3]; TARGETS], s: Sources<'_>) -> [[f64; 3]; TARGETS] {
    #[cfg(target_arch = "x86_64")]
    if has_avx512() {
        // SAFETY: the processor supports AVX-512F (checked at run time).
        return unsafe { p2p_avx512(t, s) };
    }
    t.map(|t| p2p(t, s))
}

/// Σ_j q_j (t − y_j)/|t − y_j|³ over the sources (a source at t itself contributes 0).
pub fn p2p(t: [f64; 3], s: Sources<'_>) -> [f64; 3] {
    #[cfg(target_arch = "x86_64")]
    if has_avx2() {
        // SAFETY: the processor supports AVX2 and FMA (checked at run time).
        return unsafe { p2p_avx2(t, s) };
    }
    p2p_body(t, s)
}

/// Number of M2L translations computed together, one per vector lane.
pub const BATCH: usize = 4;

/// A batch of coefficients, lane-interleaved: `[coefficient][lane]`.
pub type Lanes = [f64; BATCH];

/// The inputs of one M2L batch: multipoles M (one lane per translation) and the
/// irregular harmonics Θ(D) of their common displacement D, split into real and
/// imaginary parts, full layout n² + n + m.
#[derive(Clone, Copy, Debug)]
pub struct Batch<'a> {
    /// Re M.
    pub mre: &'a [Lanes],
    /// Im M.
    pub mim: &'a [Lanes],
    /// Re Θ(D), shared by the lanes.
    pub tre: &'a [f64],
    /// Im Θ(D), shared by the lanes.
    pub tim: &'a [f64],
}

/// Target orders k summed together by [`m2l_body`] (register blocking).
const KB: usize = 4;

/// M2L for [`BATCH`] (source, displacement) pairs at once, lane by lane: for every
/// source degree n ≤ p and target degree l ≤ p − n,
/// `L[l, k] += Σ_m M[n, m] · Θ[n + l, m + k]`, m = −n … n, k = 0 … l (complex, split
/// re/im), with `L` in the half layout l(l + 1)/2 + k and M, Θ in the full layout
/// n² + n + m. Every lane follows the same index pattern, so the lane loop
/// vectorises fully; [`KB`] consecutive orders k are summed at once in registers,
/// so that each M[n, m] is loaded once for all of them and the sums are stored once
/// per (n, l) instead of once per term.
#[inline(always)]
fn m2l_body<const FUSED: bool>(p: usize, input: Batch<'_>, lre: &mut [Lanes], lim: &mut [Lanes]) {
    let Batch { mre, mim, tre, tim } = input;
    // a·b + c, fused where the processor has FMA (one rounding instead of two).
    let madd = |a: f64, b: f64, c: f64| if FUSED { a.mul_add(b, c) } else { a * b + c };
    for n in 0..=p {
        let (mr, mi) = (
            &mre[n * n..(n + 1) * (n + 1)],
            &mim[n * n..(n + 1) * (n + 1)],
        );
        for l in 0..=(p - n) {
            let h = l * (l + 1) / 2;
            // Θ_{n+l}^{m+k} for m = −n … n, k = 0 … l: the slice of row n + l from
            // order −n to n + l.
            let row = (n + l) * (n + l) + l;
            let (tr, ti) = (&tre[row..=row + 2 * n + l], &tim[row..=row + 2 * n + l]);
            let mut k = 0;
            while k + KB <= l + 1 {
                let (mut sr, mut si) = ([[0.0; BATCH]; KB], [[0.0; BATCH]; KB]);
                for j in 0..=2 * n {
                    let (ar, ai) = (mr[j], mi[j]);
                    let (yr, yi) = (&tr[j + k..j + k + KB], &ti[j + k..j + k + KB]);
                    for q in 0..KB {
                        for b in 0..BATCH {
                            sr[q][b] = madd(ar[b], yr[q], madd(-ai[b], yi[q], sr[q][b]));
                            si[q][b] = madd(ar[b], yi[q], madd(ai[b], yr[q], si[q][b]));
                        }
                    }
                }
                for q in 0..KB {
                    for b in 0..BATCH {
                        lre[h + k + q][b] += sr[q][b];
                        lim[h + k + q][b] += si[q][b];
                    }
                }
                k += KB;
            }
            for k in k..=l {
                let (mut sr, mut si) = ([0.0; BATCH], [0.0; BATCH]);
                for j in 0..=2 * n {
                    let (ar, ai, yr, yi) = (mr[j], mi[j], tr[j + k], ti[j + k]);
                    for b in 0..BATCH {
                        sr[b] = madd(ar[b], yr, madd(-ai[b], yi, sr[b]));
                        si[b] = madd(ar[b], yi, madd(ai[b], yr, si[b]));
                    }
                }
                for b in 0..BATCH {
                    lre[h + k][b] += sr[b];
                    lim[h + k][b] += si[b];
                }
            }
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn m2l_avx2(p: usize, input: Batch<'_>, lre: &mut [Lanes], lim: &mut [Lanes]) {
    m2l_body::<true>(p, input, lre, lim)
}

/// See `m2l_body`: the M2L sums of a batch, without the (−1)^l factor.
pub fn m2l(p: usize, input: Batch<'_>, lre: &mut [Lanes], lim: &mut [Lanes]) {
    #[cfg(target_arch = "x86_64")]
    {
        if has_avx2() {
            // SAFETY: the processor supports AVX2 and FMA (checked at run time).
            return unsafe { m2l_avx2(p, input, lre, lim) };
        }
    }
    m2l_body::<false>(p, input, lre, lim)
}

#[cfg(target_arch = "x86_64")]
fn has_avx2() -> bool {
    std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
}

#[cfg(target_arch = "x86_64")]
fn has_avx512() -> bool {
    std::arch::is_x86_feature_detected!("avx512f") && std::arch::is_x86_feature_detected!("fma")
}
