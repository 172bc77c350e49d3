//! The vector field of N freely moving swimmers (paper §II.B).
//!
//! Each bead (source at **x**_f, sink at **x**_b) moves with the self-propelled
//! velocity **n** plus the velocity induced by every *other* swimmer:
//!
//! ```text
//!   v_f = n + Σ_{j≠i} w_j(x_f),   v_b = n + Σ_{j≠i} w_j(x_b),
//!   w_j(p) = u(p − x_f,j) − u(p − x_b,j)         (u: the kernel, a source minus a sink)
//! ```
//!
//! and the rigid-length constraint gives (paper eqs. 9–10, ℓ = 1)
//!
//! ```text
//!   dx_c/dt = (v_f + v_b) / 2,
//!   dn/dt   = (v_f − v_b) − [(v_f − v_b)·n] n .
//! ```
//!
//! The exact flow keeps |**n**| = 1, but that invariant manifold is not attracting:
//! where the body is compressed on average ((v_f − v_b)·**n** < 0) an error in |**n**|
//! grows exponentially. The field is therefore evaluated with the unit vector
//! **n̂** = **n**/|**n**| in place of **n** (bead positions, self-propulsion and the
//! projection), which leaves it unchanged on the manifold and makes |**n**| an exact
//! first integral everywhere (d|**n**|²/dt = 2**n**·(Δ − (Δ·**n̂**)**n̂**) = 0), so integration
//! errors off the manifold no longer grow (cf. Hairer, Lubich & Wanner, *Geometric
//! Numerical Integration*, 2nd ed., §IV.4, on invariants that are not attracting).
//!
//! The same code serves the three-dimensional model (`D = 3`, or `D = 2` for planar
//! motion of three-dimensional swimmers, which is an invariant subspace) and the
//! two-dimensional model (`Kernel2d`, `D = 2`).
//!
//! Cost: each unordered pair needs the four displacements source–source,
//! source–sink, sink–source and sink–sink; oddness of the kernel gives the reverse
//! interaction for free, so a field evaluation costs 4·N(N−1)/2 kernel calls. From
//! [`PARALLEL_FROM`] swimmers on the sum runs in parallel over the receivers.

use std::marker::PhantomData;

use nalgebra::SVector;

use crate::dynamics::VectorField;
use crate::kernel::Kernel;
use crate::swimmer::{Swimmer, swimmer_at};

/// N swimmers interacting through kernel `K` in `D` dimensions.
#[derive(Clone, Copy, Debug)]
pub struct FreeSwimmers<K: Kernel, const D: usize> {
    n: usize,
    _kernel: PhantomData<K>,
}

impl<K: Kernel, const D: usize> FreeSwimmers<K, D> {
    /// A group of `n` swimmers.
    pub fn new(n: usize) -> Self {
        FreeSwimmers {
            n,
            _kernel: PhantomData,
        }
    }

    /// Number of swimmers.
    pub fn count(&self) -> usize {
        self.n
    }

    /// The unconstrained bead velocities of every swimmer (self-propulsion included),
    /// written in the flat layout: `out[2Di..2Di+D] = v_f,i`, `out[2Di+D..2D(i+1)] = v_b,i`.
    pub fn bead_velocities(&self, x: &[f64], out: &mut [f64]) {
        debug_assert_eq!(x.len(), self.dim());
        debug_assert_eq!(out.len(), self.dim());
        for i in 0..self.n {
            let o = 2 * D * i;
            let n = unit_orientation::<D>(x, i);
            out[o..o + D].copy_from_slice(n.as_slice());
            out[o + D..o + 2 * D].copy_from_slice(n.as_slice());
        }
        for i in 0..self.n {
            let si = unit_swimmer_at::<D>(x, i);
            let (fi, bi) = (si.source(), si.sink());
            let (mut vfi, mut vbi) = (SVector::<f64, D>::zeros(), SVector::<f64, D>::zeros());
            for j in (i + 1)..self.n {
                let sj = unit_swimmer_at::<D>(x, j);
                let (fj, bj) = (sj.source(), sj.sink());
                let kff = K::velocity(&(fi - fj));
                let kfb = K::velocity(&(fi - bj));
                let kbf = K::velocity(&(bi - fj));
                let kbb = K::velocity(&(bi - bj));
                // Induced by j on i: w_j(p) = u(p − f_j) − u(p − b_j).
                vfi += kff - kfb;
                vbi += kbf - kbb;
                // Induced by i on j, using oddness u(−r) = −u(r):
                // w_i(f_j) = −u(f_i − f_j) + u(b_i − f_j), w_i(b_j) = −u(f_i − b_j) + u(b_i − b_j).
                add(&mut out[2 * D * j..2 * D * j + D], &(kbf - kff));
                add(&mut out[2 * D * j + D..2 * D * (j + 1)], &(kbb - kfb));
            }
            add(&mut out[2 * D * i..2 * D * i + D], &vfi);
            add(&mut out[2 * D * i + D..2 * D * (i + 1)], &vbi);
        }
    }
}

/// Orientation of swimmer `i` normalised to unit length.
#[inline]
fn unit_orientation<const D: usize>(x: &[f64], i: usize) -> SVector<f64, D> {
    let o = 2 * D * i + D;
    SVector::<f64, D>::from_column_slice(&x[o..o + D]).normalize()
}

/// Swimmer `i` with its orientation normalised to unit length.
#[inline]
fn unit_swimmer_at<const D: usize>(x: &[f64], i: usize) -> Swimmer<D> {
    let mut s = swimmer_at::<D>(x, i);
    s.orientation = s.orientation.normalize();
    s
}

#[inline]
fn add<const D: usize>(dst: &mut [f64], v: &SVector<f64, D>) {
    dst.iter_mut().zip(v.iter()).for_each(|(d, s)| *d += s);
}

/// The motion of a rigid swimmer of unit length and unit orientation `n` whose
/// source and sink would move at `vf` and `vb` (paper eqs. 9–10):
/// (dx_c/dt, dn/dt) = ((v_f + v_b)/2, (v_f − v_b) − [(v_f − v_b)·n] n). Shared by the
/// direct, tree and FMM fields.
#[inline]
pub fn rigid_motion<const D: usize>(
    n: &SVector<f64, D>,
    vf: &SVector<f64, D>,
    vb: &SVector<f64, D>,
) -> (SVector<f64, D>, SVector<f64, D>) {
    let dv = vf - vb;
    ((vf + vb) * 0.5, dv - n * dv.dot(n))
}

/// From this many swimmers on, [`FreeSwimmers`] sums in parallel (rayon).
pub const PARALLEL_FROM: usize = 256;

impl<K: Kernel, const D: usize> FreeSwimmers<K, D> {
    /// The bead velocities as [`FreeSwimmers::bead_velocities`], computed in parallel
    /// over the receiving swimmers, each summing over all the others (twice the
    /// kernel calls of the pair-symmetric serial sum, but the work splits over the
    /// cores; the result does not depend on the number of threads).
    pub fn bead_velocities_parallel(&self, x: &[f64], out: &mut [f64]) {
        use rayon::prelude::*;
        let swimmers: Vec<Swimmer<D>> = (0..self.n).map(|i| unit_swimmer_at::<D>(x, i)).collect();
        let beads: Vec<(SVector<f64, D>, SVector<f64, D>)> =
            swimmers.iter().map(|s| (s.source(), s.sink())).collect();
        out.par_chunks_mut(2 * D).enumerate().for_each(|(i, o)| {
            let (fi, bi) = beads[i];
            let n = swimmers[i].orientation;
            let (mut vf, mut vb) = (n, n);
            for (j, &(fj, bj)) in beads.iter().enumerate() {
                if j != i {
                    vf += K::velocity(&(fi - fj)) - K::velocity(&(fi - bj));
                    vb += K::velocity(&(bi - fj)) - K::velocity(&(bi - bj));
                }
            }
            o[..D].copy_from_slice(vf.as_slice());
            o[D..].copy_from_slice(vb.as_slice());
        });
    }
}

impl<K: Kernel, const D: usize> VectorField for FreeSwimmers<K, D> {
    fn dim(&self) -> usize {
        2 * D * self.n
    }

    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        // Bead velocities first, then transformed in place into (dx_c/dt, dn/dt).
        if self.n >= PARALLEL_FROM {
            self.bead_velocities_parallel(x, dxdt);
        } else {
            self.bead_velocities(x, dxdt);
        }
        for i in 0..self.n {
            let o = 2 * D * i;
            let n = unit_orientation::<D>(x, i);
            let vf = SVector::<f64, D>::from_column_slice(&dxdt[o..o + D]);
            let vb = SVector::<f64, D>::from_column_slice(&dxdt[o + D..o + 2 * D]);
            let (v, dn) = rigid_motion(&n, &vf, &vb);
            dxdt[o..o + D].copy_from_slice(v.as_slice());
            dxdt[o + D..o + 2 * D].copy_from_slice(dn.as_slice());
        }
    }

    fn project(&self, x: &mut [f64]) {
        for i in 0..self.n {
            let o = 2 * D * i + D;
            let len = x[o..o + D].iter().map(|v| v * v).sum::<f64>().sqrt();
            if len > 0.0 {
                x[o..o + D].iter_mut().for_each(|v| *v /= len);
            }
        }
    }
}

/// The velocity induced by a set of swimmers at a point `p` (the flow field, without
/// any self-propulsion): `u(p) = Σ_j [u(p − x_f,j) − u(p − x_b,j)]`.
///
/// Singular at the sources and sinks; used for streamline plots.
pub fn flow_velocity<K: Kernel, const D: usize>(
    swimmers: &[Swimmer<D>],
    p: &SVector<f64, D>,
) -> SVector<f64, D> {
    swimmers.iter().fold(SVector::zeros(), |acc, s| {
        acc + K::velocity(&(p - s.source())) - K::velocity(&(p - s.sink()))
    })
}
