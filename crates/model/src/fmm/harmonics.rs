//! Solid harmonics and the five translation operators of the Laplace FMM.
//!
//! Conventions of W. Dehnen, "A fast multipole method for stellar dynamics",
//! Comput. Astrophys. Cosmol. 1 (2014) 1, §3 (and Epton & Dembart, SIAM J. Sci.
//! Comput. 16 (1995) 865): with associated Legendre functions P_n^m that carry the
//! Condon–Shortley phase, the regular and irregular solid harmonics are
//!
//! ```text
//!   Υ_n^m(r) = r^n P_n^m(cos ϑ) e^{imφ} / (n + m)!,     Θ_n^m(r) = (n − m)! P_n^m(cos ϑ) e^{imφ} / r^{n+1},
//! ```
//!
//! both with X_n^{−m} = (−1)^m conj(X_n^m), computed by the Cartesian recurrences
//! (w = x + iy)
//!
//! ```text
//!   Υ_m^m = −w Υ_{m−1}^{m−1} / 2m,   Υ_n^m = [(2n − 1) z Υ_{n−1}^m − r² Υ_{n−2}^m] / ((n + m)(n − m)),
//!   Θ_m^m = −(2m − 1) w Θ_{m−1}^{m−1} / r²,   Θ_n^m = [(2n − 1) z Θ_{n−1}^m − ((n − 1)² − m²) Θ_{n−2}^m] / r².
//! ```
//!
//! They satisfy the addition theorems (|y| < |x|)
//!
//! ```text
//!   1/|x − y| = Σ_{n,m} conj(Υ_n^m(y)) Θ_n^m(x),
//!   Θ_n^m(x − y) = Σ_{l,k} conj(Υ_l^k(y)) Θ_{n+l}^{m+k}(x),
//!   Υ_n^m(x + y) = Σ_{l,k} Υ_l^k(x) Υ_{n−l}^{m−k}(y),
//! ```
//!
//! from which the operators follow. A cell with centre c holds the multipole
//! M_n^m = Σ q conj(Υ_n^m(y − c)), so that Φ(x) = Σ M_n^m Θ_n^m(x − c) far away, and
//! the local expansion L_n^m with Φ(c + h) = Σ L_n^m conj(Υ_n^m(h)) near c:
//!
//! ```text
//!   M2M:  M'_n^m = Σ conj(Υ_l^k(d)) M_{n−l}^{m−k},        d = c − c'
//!   M2L:  L_l^k  = (−1)^l Σ_{n ≤ p − l} M_n^m Θ_{n+l}^{m+k}(D),   D = c_target − c_source
//!   L2L:  L'_n^m = Σ_{l ≥ n} L_l^k conj(Υ_{l−n}^{k−m}(d)),   d = c' − c
//! ```
//!
//! and the velocity u = −∇Φ at c + h is read from the degree-1 coefficients of the
//! local expansion shifted to the point: u = (Re L'_1^1, Im L'_1^1, −L'_1^0). The
//! expansion is truncated at degree p (n + l ≤ p in M2L).

use nalgebra::Complex;

/// A complex coefficient.
pub type C = Complex<f64>;

/// Index of (n, m), |m| ≤ n, in a table of all degrees up to p ((p + 1)² entries).
#[inline]
pub fn idx(n: usize, m: isize) -> usize {
    (n * n + n).wrapping_add_signed(m)
}

/// Number of coefficients of an expansion of degree p.
#[inline]
pub fn len(p: usize) -> usize {
    (p + 1) * (p + 1)
}

#[inline]
fn sign(m: usize) -> f64 {
    if m.is_multiple_of(2) { 1.0 } else { -1.0 }
}

/// Fills the negative orders from X_n^{−m} = (−1)^m conj(X_n^m).
#[inline]
pub fn fill_negative(p: usize, out: &mut [C]) {
    for n in 1..=p {
        for m in 1..=n {
            out[idx(n, -(m as isize))] = out[idx(n, m as isize)].conj() * sign(m);
        }
    }
}

/// Degrees with a tabulated recursion coefficient in [`regular`].
const TABLE: usize = 32;

/// 1/((n + m)(n − m)) for m < n < [`TABLE`]: the recursion's divisions, done once.
static RECIPROCALS: [[f64; TABLE]; TABLE] = {
    let mut t = [[0.0; TABLE]; TABLE];
    let mut n = 1;
    while n < TABLE {
        let mut m = 0;
        while m < n {
            t[n][m] = 1.0 / ((n + m) * (n - m)) as f64;
            m += 1;
        }
        n += 1;
    }
    t
};

/// The regular solid harmonics Υ_n^m(r) for n ≤ p.
pub fn regular(r: [f64; 3], p: usize, out: &mut [C]) {
    regular_orders(r, p, out, |n, m| idx(n, m as isize));
    fill_negative(p, out);
}

/// The regular solid harmonics of orders m ≥ 0 for n ≤ p, in the half layout
/// n(n + 1)/2 + m.
pub fn regular_half(r: [f64; 3], p: usize, out: &mut [C]) {
    regular_orders(r, p, out, |n, m| n * (n + 1) / 2 + m);
}

/// Υ_n^m(r) for n ≤ p and m ≥ 0, written to `out[at(n, m)]`.
#[inline(always)]
fn regular_orders(r: [f64; 3], p: usize, out: &mut [C], at: impl Fn(usize, usize) -> usize) {
    let [x, y, z] = r;
    let r2 = x * x + y * y + z * z;
    let w = C::new(x, y);
    let mut diag = C::new(1.0, 0.0);
    for m in 0..=p {
        if m > 0 {
            diag = -w * diag / (2 * m) as f64;
        }
        out[at(m, m)] = diag;
        let (mut prev2, mut prev) = (C::new(0.0, 0.0), diag);
        for n in (m + 1)..=p {
            let c = if n < TABLE {
                RECIPROCALS[n][m]
            } else {
                1.0 / ((n + m) * (n - m)) as f64
            };
            let cur = (prev * ((2 * n - 1) as f64 * z) - prev2 * r2) * c;
            out[at(n, m)] = cur;
            prev2 = prev;
            prev = cur;
        }
    }
}

/// The irregular solid harmonics Θ_n^m(r) for n ≤ p (r ≠ 0).
pub fn irregular(r: [f64; 3], p: usize, out: &mut [C]) {
    let [x, y, z] = r;
    let r2 = x * x + y * y + z * z;
    let inv_r2 = 1.0 / r2;
    let w = C::new(x, y);
    let mut diag = C::new(1.0 / r2.sqrt(), 0.0);
    for m in 0..=p {
        if m > 0 {
            diag = -w * diag * ((2 * m - 1) as f64 * inv_r2);
        }
        out[idx(m, m as isize)] = diag;
        let (mut prev2, mut prev) = (C::new(0.0, 0.0), diag);
        for n in (m + 1)..=p {
            let a = ((n - 1) * (n - 1)) as f64 - (m * m) as f64;
            let cur = (prev * ((2 * n - 1) as f64 * z) - prev2 * a) * inv_r2;
            out[idx(n, m as isize)] = cur;
            prev2 = prev;
            prev = cur;
        }
    }
    fill_negative(p, out);
}

/// Adds to `m` the orders m ≥ 0 of the multipole of charge `q` at offset `s` = y − c
/// from the centre (the negative orders follow with [`fill_negative`] once all charges
/// are in); `scratch` holds (p + 1)(p + 2)/2 coefficients.
pub fn p2m(s: [f64; 3], q: f64, p: usize, m: &mut [C], scratch: &mut [C]) {
    regular_half(s, p, scratch);
    for n in 0..=p {
        let (full, half) = (
            &mut m[n * n + n..=n * n + 2 * n],
            &scratch[n * (n + 1) / 2..],
        );
        for (mi, y) in full.iter_mut().zip(half) {
            *mi += y.conj() * q;
        }
    }
}

/// Adds to `parent` the multipole `child` moved by d = c_child − c_parent.
pub fn m2m(child: &[C], d: [f64; 3], p: usize, parent: &mut [C], scratch: &mut [C]) {
    regular(d, p, scratch);
    for n in 0..=p {
        for m in 0..=n as isize {
            let mut acc = C::new(0.0, 0.0);
            for l in 0..=n {
                let nl = (n - l) as isize;
                let (lo, hi) = ((-(l as isize)).max(m - nl), (l as isize).min(m + nl));
                for k in lo..=hi {
                    acc += scratch[idx(l, k)].conj() * child[idx(n - l, m - k)];
                }
            }
            parent[idx(n, m)] += acc;
        }
    }
    fill_negative(p, parent);
}

/// Adds to `local` the expansion of multipole `mult` about a centre at offset
/// D = c_target − c_source; `scratch` holds (p + 1)² coefficients. This is the direct
/// O(p⁴) sum, the reference for the rotated M2L that the FMM uses
/// ([`super::rotation`], tested against it).
pub fn m2l(mult: &[C], dvec: [f64; 3], p: usize, local: &mut [C], scratch: &mut [C]) {
    irregular(dvec, p, scratch);
    for l in 0..=p {
        let s = sign(l);
        for k in 0..=l as isize {
            let mut acc = C::new(0.0, 0.0);
            for n in 0..=(p - l) {
                let ni = n as isize;
                let base_m = n * n + n;
                let base_t = (n + l) * (n + l) + n + l;
                for m in -ni..=ni {
                    acc += mult[base_m.wrapping_add_signed(m)]
                        * scratch[base_t.wrapping_add_signed(m + k)];
                }
            }
            local[idx(l, k)] += acc * s;
        }
    }
    fill_negative(p, local);
}

/// Adds to `child` the local expansion `parent` moved by d = c_child − c_parent.
pub fn l2l(parent: &[C], d: [f64; 3], p: usize, child: &mut [C], scratch: &mut [C]) {
    regular(d, p, scratch);
    for n in 0..=p {
        for m in 0..=n as isize {
            child[idx(n, m)] += shifted(parent, n, m, p, scratch);
        }
    }
    fill_negative(p, child);
}

/// Coefficient (n, m) of the local expansion `local` shifted by d, with Υ(d) in `y`.
#[inline]
fn shifted(local: &[C], n: usize, m: isize, p: usize, y: &[C]) -> C {
    let mut acc = C::new(0.0, 0.0);
    for l in n..=p {
        let ln = (l - n) as isize;
        let (lo, hi) = ((-(l as isize)).max(m - ln), (l as isize).min(m + ln));
        for k in lo..=hi {
            acc += local[idx(l, k)] * y[idx(l - n, k - m)].conj();
        }
    }
    acc
}

/// The velocity u = −∇Φ at offset h from the centre of the local expansion; `scratch`
/// holds p(p + 1)/2 coefficients.
///
/// From ∂_z Υ_n^m = Υ_{n−1}^m and (∂_x − i∂_y) Υ_n^m = −Υ_{n−1}^{m−1} (the addition
/// theorem to first order) and the symmetry X^{−m} = (−1)^m conj(X^m), with the orders
/// m ≥ 0 of Υ up to degree p − 1 only:
///
/// ```text
///   ∂_z Φ = Σ_{n≥1} [L_n^0 Υ_{n−1}^0 + 2 Σ_{m≥1} Re(L_n^m conj Υ_{n−1}^m)],
///   (∂_x + i∂_y) Φ = −Σ_{n≥1} [Σ_{m≥1} L_n^m conj Υ_{n−1}^{m−1} − Σ_{m≥0} conj(L_n^m) Υ_{n−1}^{m+1}].
/// ```
pub fn l2p(local: &[C], h: [f64; 3], p: usize, scratch: &mut [C]) -> [f64; 3] {
    if p == 0 {
        return [0.0; 3];
    }
    regular_half(h, p - 1, scratch);
    let (mut dz, mut g) = (0.0, C::new(0.0, 0.0));
    for n in 1..=p {
        let (l, y) = (
            &local[n * n + n..=n * n + 2 * n],
            &scratch[(n - 1) * n / 2..][..n],
        );
        let mut zsum = 0.0;
        for m in 1..n {
            zsum += (l[m] * y[m].conj()).re;
        }
        dz += l[0].re * y[0].re + 2.0 * zsum;
        for m in 1..=n {
            g += l[m] * y[m - 1].conj();
        }
        for m in 0..n.saturating_sub(1) {
            g -= l[m].conj() * y[m + 1];
        }
    }
    [g.re, g.im, -dz]
}

/// The potential Φ of a local expansion at offset h (for tests).
pub fn local_potential(local: &[C], h: [f64; 3], p: usize, scratch: &mut [C]) -> f64 {
    regular(h, p, scratch);
    shifted(local, 0, 0, p, scratch).re
}

/// The potential Φ of a multipole at offset r from its centre (for tests).
pub fn multipole_potential(mult: &[C], r: [f64; 3], p: usize, scratch: &mut [C]) -> f64 {
    irregular(r, p, scratch);
    mult.iter()
        .zip(scratch.iter())
        .map(|(a, b)| (a * b).re)
        .sum()
}

#[cfg(test)]
mod tests {
    //! Each operator against the exact potential or velocity of point charges
    //! (1/|x − y| and (x − y)/|x − y|³): the addition theorems are the reference.
    use super::*;

    fn charges() -> Vec<([f64; 3], f64)> {
        vec![
            ([0.1, -0.2, 0.05], 1.0),
            ([-0.15, 0.1, 0.2], -1.0),
            ([0.2, 0.15, -0.1], 0.7),
            ([-0.05, -0.1, -0.2], -0.4),
        ]
    }

    fn exact(x: [f64; 3]) -> (f64, [f64; 3]) {
        let (mut phi, mut u) = (0.0, [0.0; 3]);
        for (y, q) in charges() {
            let s = [x[0] - y[0], x[1] - y[1], x[2] - y[2]];
            let r2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
            phi += q / r2.sqrt();
            for k in 0..3 {
                u[k] += q * s[k] / (r2 * r2.sqrt());
            }
        }
        (phi, u)
    }

    fn multipole(c: [f64; 3], p: usize) -> Vec<C> {
        let mut m = vec![C::new(0.0, 0.0); len(p)];
        let mut s = vec![C::new(0.0, 0.0); len(p)];
        for (y, q) in charges() {
            p2m(
                [y[0] - c[0], y[1] - c[1], y[2] - c[2]],
                q,
                p,
                &mut m,
                &mut s,
            );
        }
        fill_negative(p, &mut m);
        m
    }

    #[test]
    fn multipole_then_m2m_reproduce_the_far_potential() {
        let p = 14;
        let mut s = vec![C::new(0.0, 0.0); len(p)];
        let m = multipole([0.0; 3], p);
        let x = [2.0, -1.5, 1.0];
        let phi = multipole_potential(&m, x, p, &mut s);
        assert!((phi - exact(x).0).abs() < 1e-11, "{phi} vs {}", exact(x).0);
        // Move the multipole to a new centre and evaluate there.
        let c2 = [0.3, 0.2, -0.25];
        let mut m2 = vec![C::new(0.0, 0.0); len(p)];
        m2m(&m, [-c2[0], -c2[1], -c2[2]], p, &mut m2, &mut s);
        let direct = multipole(c2, p);
        for (a, b) in m2.iter().zip(&direct) {
            assert!((a - b).norm() < 1e-13, "{a} vs {b}");
        }
    }

    #[test]
    fn m2l_l2l_l2p_reproduce_potential_and_velocity() {
        let p = 16;
        let mut s = vec![C::new(0.0, 0.0); len(p)];
        let m = multipole([0.0; 3], p);
        let ct = [3.0, 2.0, -2.5];
        let mut loc = vec![C::new(0.0, 0.0); len(p)];
        m2l(&m, ct, p, &mut loc, &mut s);
        let h = [0.2, -0.1, 0.15];
        let x = [ct[0] + h[0], ct[1] + h[1], ct[2] + h[2]];
        let (phi, u) = exact(x);
        assert!((local_potential(&loc, h, p, &mut s) - phi).abs() < 1e-11);
        let v = l2p(&loc, h, p, &mut s);
        for k in 0..3 {
            assert!((v[k] - u[k]).abs() < 1e-11, "{k}: {} vs {}", v[k], u[k]);
        }
        // Shift the local expansion to a child centre.
        let d = [0.1, 0.1, -0.1];
        let mut child = vec![C::new(0.0, 0.0); len(p)];
        l2l(&loc, d, p, &mut child, &mut s);
        let h2 = [h[0] - d[0], h[1] - d[1], h[2] - d[2]];
        let v2 = l2p(&child, h2, p, &mut s);
        for k in 0..3 {
            assert!((v2[k] - u[k]).abs() < 1e-11, "{k}: {} vs {}", v2[k], u[k]);
        }
    }
}
