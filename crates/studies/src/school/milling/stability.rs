//! The stability of a milling ring: the eigenvalues of the linearisation in the
//! co-rotating frame, sorted by their Bloch index under the cyclic shift.

use cohesion_analysis::stability;
use cohesion_model::{FreeSwimmers, Kernel, VectorField};

use super::ring::{Milling, ring_state};
use crate::error::Result;

/// The eigen-analysis of `m` in the co-rotating frame.
pub fn stability_of<K: Kernel>(m: &mut Milling) -> Result<()> {
    let n = m.n;
    let x = ring_state(n, m.radius, m.tilt);
    let field = FreeSwimmers::<K, 2>::new(n);
    let rot = |y: &[f64]| {
        let mut f = vec![0.0; y.len()];
        field.eval(0.0, y, &mut f);
        for c in 0..2 * n {
            let (a, b) = (y[2 * c], y[2 * c + 1]);
            f[2 * c] += m.omega * b;
            f[2 * c + 1] -= m.omega * a;
        }
        f
    };
    let dim = 4 * n;
    let mut jac = vec![0.0; dim * dim];
    for j in 0..dim {
        let h = 1e-6 * (1.0 + x[j].abs());
        let (mut p, mut q) = (x.clone(), x.clone());
        p[j] += h;
        q[j] -= h;
        let (fp, fq) = (rot(&p), rot(&q));
        for i in 0..dim {
            jac[i + dim * j] = (fp[i] - fq[i]) / (2.0 * h);
        }
    }
    let st = stability(&jac, dim, 1e-7)?;
    let (sr, cr) = (std::f64::consts::TAU / n as f64).sin_cos();
    let tol = 1e-5 * (1.0 + m.omega.abs());
    let (mut sym, mut asym, mut fastest): (Option<f64>, Option<f64>, Option<(f64, usize)>) =
        (None, None, None);
    for (lam, v) in st.eigenvalues.iter().zip(&st.eigenvectors) {
        // Bloch index: (S v)_k = R v_{k−1}; compare with v through the overlap.
        let mut num = [0.0, 0.0];
        for k in 0..n {
            let prev = (k + n - 1) % n;
            for b in 0..2 {
                let (vx, vy) = (v[4 * prev + 2 * b], v[4 * prev + 2 * b + 1]);
                // Rotate the complex 2-vector (vx, vy) by 2π/N.
                let rx = [cr * vx[0] - sr * vy[0], cr * vx[1] - sr * vy[1]];
                let ry = [sr * vx[0] + cr * vy[0], sr * vx[1] + cr * vy[1]];
                let (ux, uy) = (v[4 * k + 2 * b], v[4 * k + 2 * b + 1]);
                // num += conj(u) · Sv
                num[0] += ux[0] * rx[0] + ux[1] * rx[1] + uy[0] * ry[0] + uy[1] * ry[1];
                num[1] += ux[0] * rx[1] - ux[1] * rx[0] + uy[0] * ry[1] - uy[1] * ry[0];
            }
        }
        let phase = num[1].atan2(num[0]).rem_euclid(std::f64::consts::TAU);
        let mode = ((phase / std::f64::consts::TAU * n as f64).round() as usize) % n;
        let trivial = lam[0].abs() < tol
            && (lam[1].abs() < tol || (lam[1].abs() - m.omega.abs()).abs() < tol);
        if trivial {
            continue;
        }
        let slot = if mode == 0 { &mut sym } else { &mut asym };
        *slot = Some(slot.map_or(lam[0], |s: f64| s.max(lam[0])));
        if fastest.is_none_or(|(g, _)| lam[0] > g) {
            fastest = Some((lam[0], mode.min(n - mode)));
        }
    }
    m.growth_symmetric = sym;
    m.growth_asymmetric = asym;
    m.fastest_mode = fastest.map(|f| f.1);
    Ok(())
}
