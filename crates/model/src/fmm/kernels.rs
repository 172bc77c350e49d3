//! The two inner loops of the FMM, written for the vector units: the direct sum
//! (P2P) and the multipole-to-local translation (M2L, by rotation).
//!
//! Both are plain Rust over split (structure-of-arrays) data with independent lanes,
//! so that the compiler vectorises them without reassociating any sum; they are
//! compiled for the baseline target and with AVX2 + FMA (fused multiply–adds), M2L
//! also with AVX-512 (one vector of eight lanes), and the direct sum with AVX-512
//! intrinsics (1/r by the hardware estimate and Newton steps); the best version the
//! processor has is chosen at run time. The versions agree to round-off, not bit for bit: a run is
//! reproducible on one kind of processor, and across kinds to ~1e-15 per evaluation.
#![allow(unsafe_code)]

use super::rotation::{Rotation, offset};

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

/// Number of M2L translations computed together, one per lane (one AVX-512 vector,
/// two AVX2 vectors; 4 lanes measured the same at N = 10⁶).
pub const BATCH: usize = 8;

/// A batch of coefficients, lane-interleaved: `[coefficient][lane]`.
pub type Lanes = [f64; BATCH];

/// Outputs summed together in the matrix–vector loops of [`m2l_body`] (register
/// blocking: independent sums hide the latency of the multiply–adds).
const RB: usize = 4;

/// `y[r] = Σ_{c ∈ cols} mat[r · stride + c] x[c]` for r < `rows`, lane by lane.
#[inline(always)]
fn rows_times<const FUSED: bool>(
    mat: &[f64],
    stride: usize,
    rows: usize,
    cols: std::ops::Range<usize>,
    x: &[Lanes],
    y: &mut [Lanes],
) {
    let madd = |a: f64, b: f64, c: f64| if FUSED { a.mul_add(b, c) } else { a * b + c };
    let x = &x[cols.clone()];
    let mut r = 0;
    while r < rows {
        // RB rows at a time; a short last block repeats its last row.
        let m: [&[f64]; RB] = std::array::from_fn(|q| {
            let row = (r + q).min(rows - 1) * stride + cols.start;
            &mat[row..row + x.len()]
        });
        let mut acc = [[0.0; BATCH]; RB];
        for (c, xc) in x.iter().enumerate() {
            for q in 0..RB {
                for b in 0..BATCH {
                    acc[q][b] = madd(m[q][c], xc[b], acc[q][b]);
                }
            }
        }
        for (q, a) in acc.iter().enumerate().take(rows - r) {
            y[r + q] = *a;
        }
        r += RB;
    }
}

/// `y[c] = Σ_{r ∈ rows} mat[r · stride + c] x[r]` for c < `cols` (the transpose);
/// `mat` holds RB − 1 readable entries past the last column.
#[inline(always)]
fn cols_times<const FUSED: bool>(
    mat: &[f64],
    stride: usize,
    rows: std::ops::Range<usize>,
    cols: usize,
    x: &[Lanes],
    y: &mut [Lanes],
) {
    let madd = |a: f64, b: f64, c: f64| if FUSED { a.mul_add(b, c) } else { a * b + c };
    let mut c = 0;
    while c < cols {
        let mut acc = [[0.0; BATCH]; RB];
        for r in rows.clone() {
            let (xr, m) = (x[r], &mat[r * stride + c..r * stride + c + RB]);
            for q in 0..RB {
                for b in 0..BATCH {
                    acc[q][b] = madd(m[q], xr[b], acc[q][b]);
                }
            }
        }
        for (q, a) in acc.iter().enumerate().take(cols - c) {
            y[c + q] = *a;
        }
        c += RB;
    }
}

/// The lanes of one [`m2l`] batch, expansions of (p + 1)(p + 2)/2 coefficients in
/// the half layout n(n + 1)/2 + m (orders m ≥ 0), split re/im: the multipoles in, the
/// local expansions out, and the kernel's work arrays.
#[derive(Clone, Debug)]
pub struct M2lLanes {
    /// Re M, one translation per lane.
    pub mre: Vec<Lanes>,
    /// Im M.
    pub mim: Vec<Lanes>,
    /// Re L, written.
    pub lre: Vec<Lanes>,
    /// Im L, written.
    pub lim: Vec<Lanes>,
    pr: Vec<Lanes>,
    pi: Vec<Lanes>,
    rr: Vec<Lanes>,
    ri: Vec<Lanes>,
    lr: Vec<Lanes>,
    li: Vec<Lanes>,
}

impl M2lLanes {
    /// Zero lanes for degree p.
    pub fn new(p: usize) -> Self {
        let v = vec![[0.0; BATCH]; (p + 1) * (p + 2) / 2];
        M2lLanes {
            mre: v.clone(),
            mim: v.clone(),
            lre: v.clone(),
            lim: v.clone(),
            pr: v.clone(),
            pi: v.clone(),
            rr: v.clone(),
            ri: v.clone(),
            lr: v.clone(),
            li: v,
        }
    }
}

/// (x + iy) · (c + is) lane by lane: a coefficient turned by its phase e^{ijφ}.
#[inline(always)]
fn turn<const FUSED: bool>(x: Lanes, y: Lanes, [c, s]: [f64; 2]) -> (Lanes, Lanes) {
    let madd = |a: f64, b: f64, c: f64| if FUSED { a.mul_add(b, c) } else { a * b + c };
    let (mut u, mut v) = ([0.0; BATCH], [0.0; BATCH]);
    for b in 0..BATCH {
        u[b] = madd(x[b], c, -y[b] * s);
        v[b] = madd(x[b], s, y[b] * c);
    }
    (u, v)
}

/// Index of (n, m ≥ 0) in the half layout.
#[inline(always)]
fn half(n: usize, m: usize) -> usize {
    n * (n + 1) / 2 + m
}

/// M2L by rotation for [`BATCH`] translations sharing one displacement (one per
/// lane; [`Rotation`] and the module doc of [`super::rotation`]): the multipoles
/// `w.mre`, `w.mim` are turned by the phase and the real matrices A, B, translated
/// along the axis, turned back, and written to `w.lre`, `w.lim`. Only the orders the axial sum uses are rotated:
/// m ≤ min(n, p − n) on the way in, k ≤ min(l, p − l) on the way out.
#[inline(always)]
fn m2l_body<const FUSED: bool>(rot: &Rotation, w: &mut M2lLanes) {
    let madd = |a: f64, b: f64, c: f64| if FUSED { a.mul_add(b, c) } else { a * b + c };
    let p = rot.p;
    let M2lLanes {
        mre,
        mim,
        lre,
        lim,
        pr,
        pi,
        rr,
        ri,
        lr,
        li,
    } = w;
    for n in 0..=p {
        for j in 0..=n {
            let h = half(n, j);
            (pr[h], pi[h]) = turn::<FUSED>(mre[h], mim[h], rot.phase[j]);
        }
        // A_{m0} = 2 T_{m0}.
        pr[half(n, 0)].iter_mut().for_each(|v| *v *= 0.5);
    }
    for n in 0..=p {
        let (h, rows, at) = (half(n, 0), n.min(p - n) + 1, offset(n));
        rows_times::<FUSED>(&rot.a[at..], n + 1, rows, 0..n + 1, &pr[h..], &mut rr[h..]);
        rows_times::<FUSED>(&rot.b[at..], n + 1, rows, 1..n + 1, &pi[h..], &mut ri[h..]);
    }
    // Along the axis, for each order k: L̃_l^k = Σ_n c_{n+l} M̃_n^k over k ≤ n ≤ p − l
    // (c_j = 0 for j > p ends the sums), RB degrees l at a time.
    for k in 0..=p / 2 {
        let mut l0 = k;
        while l0 <= p - k {
            let (mut sr, mut si) = ([[0.0; BATCH]; RB], [[0.0; BATCH]; RB]);
            for n in k..=p - l0 {
                let (xr, xi, c) = (
                    rr[half(n, k)],
                    ri[half(n, k)],
                    &rot.axial[n + l0..n + l0 + RB],
                );
                for q in 0..RB {
                    for b in 0..BATCH {
                        sr[q][b] = madd(c[q], xr[b], sr[q][b]);
                        si[q][b] = madd(c[q], xi[b], si[q][b]);
                    }
                }
            }
            for q in 0..RB.min(p - k + 1 - l0) {
                let l = l0 + q;
                // (−1)^{l+k} conj(·); Re L̃^0 halved for the way back (A_{0j} = 2 T_{0j}).
                let sign = if (l + k) % 2 == 0 { 1.0 } else { -1.0 };
                let h = half(l, k);
                let re = if k == 0 { 0.5 * sign } else { sign };
                for b in 0..BATCH {
                    lr[h][b] = re * sr[q][b];
                    li[h][b] = -sign * si[q][b];
                }
            }
            l0 += RB;
        }
    }
    for l in 0..=p {
        let (h, rows, at) = (half(l, 0), l.min(p - l) + 1, offset(l));
        // Q = Aᵀ Re L̃ + i Bᵀ Im L̃, held in pr, pi.
        cols_times::<FUSED>(&rot.a[at..], l + 1, 0..rows, l + 1, &lr[h..], &mut pr[h..]);
        cols_times::<FUSED>(&rot.b[at..], l + 1, 1..rows, l + 1, &li[h..], &mut pi[h..]);
        for j in 0..=l {
            let g = h + j;
            (lre[g], lim[g]) = turn::<FUSED>(pr[g], pi[g], rot.phase[j]);
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn m2l_avx2(rot: &Rotation, w: &mut M2lLanes) {
    m2l_body::<true>(rot, w)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,fma")]
fn m2l_avx512(rot: &Rotation, w: &mut M2lLanes) {
    m2l_body::<true>(rot, w)
}

/// [`m2l`] without the processor-specific versions (for tests on any processor).
pub fn m2l_portable(rot: &Rotation, w: &mut M2lLanes) {
    m2l_body::<false>(rot, w)
}

/// See `m2l_body`: [`BATCH`] rotated M2L translations with one displacement, from
/// `w.mre`, `w.mim`, written to `w.lre`, `w.lim`.
pub fn m2l(rot: &Rotation, w: &mut M2lLanes) {
    #[cfg(target_arch = "x86_64")]
    {
        if has_avx512() {
            // SAFETY: the processor supports AVX-512F and FMA (checked at run time).
            return unsafe { m2l_avx512(rot, w) };
        }
        if has_avx2() {
            // SAFETY: the processor supports AVX2 and FMA (checked at run time).
            return unsafe { m2l_avx2(rot, w) };
        }
    }
    m2l_body::<false>(rot, w)
}

#[cfg(target_arch = "x86_64")]
fn has_avx2() -> bool {
    std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
}

#[cfg(target_arch = "x86_64")]
fn has_avx512() -> bool {
    std::arch::is_x86_feature_detected!("avx512f") && std::arch::is_x86_feature_detected!("fma")
}
