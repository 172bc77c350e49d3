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
//! Unequal swimmers ([`crate::species`]): swimmer j's source and sink carry the
//! strengths ±s_j and sit at ±(ℓ_j/2) **n**_j from its centre, swimmer i propels
//! itself at U_i **n**_i and turns at (1/ℓ_i) of the rate above. The sums are written
//! once, generic over [`Bodies`]; for identical swimmers ([`Identical`]: s = U = ℓ = 1,
//! ℓ/2 = ½) every extra factor is an exact 1, so the results are those of the
//! identical model to the bit (tested in `crates/model/tests/unequal.rs`).
//!
//! Cost: each unordered pair needs the four displacements source–source,
//! source–sink, sink–source and sink–sink; oddness of the kernel gives the reverse
//! interaction for free, so a field evaluation costs 4·N(N−1)/2 kernel calls. From
//! [`PARALLEL_FROM`] swimmers on the sum runs in parallel over the receivers.

use std::marker::PhantomData;
use std::sync::Arc;

use nalgebra::SVector;

use crate::dynamics::VectorField;
use crate::kernel::Kernel;
use crate::species::{Bodies, BodyTable, Identical, Species};
use crate::swimmer::{Swimmer, swimmer_at};

/// N swimmers interacting through kernel `K` in `D` dimensions.
#[derive(Clone, Debug)]
pub struct FreeSwimmers<K: Kernel, const D: usize> {
    n: usize,
    /// Per-swimmer numbers; `None`: identical swimmers.
    table: Option<Arc<BodyTable>>,
    _kernel: PhantomData<K>,
}

impl<K: Kernel, const D: usize> FreeSwimmers<K, D> {
    /// A group of `n` identical swimmers.
    pub fn new(n: usize) -> Self {
        FreeSwimmers {
            n,
            table: None,
            _kernel: PhantomData,
        }
    }

    /// A group of `species.len()` swimmers, swimmer i of speed and length
    /// `species[i]` (checked by [`Species::new`]).
    pub fn with_species(species: &[Species]) -> Self {
        FreeSwimmers {
            n: species.len(),
            table: Some(Arc::new(BodyTable::new::<K>(species))),
            _kernel: PhantomData,
        }
    }

    /// Number of swimmers.
    pub fn count(&self) -> usize {
        self.n
    }

    /// The per-swimmer numbers, `None` for identical swimmers.
    pub fn table(&self) -> Option<&BodyTable> {
        self.table.as_deref()
    }

    /// The unconstrained bead velocities of every swimmer (self-propulsion included),
    /// written in the flat layout: `out[2Di..2Di+D] = v_f,i`, `out[2Di+D..2D(i+1)] = v_b,i`.
    pub fn bead_velocities(&self, x: &[f64], out: &mut [f64]) {
        match self.table() {
            None => self.beads_serial(&Identical, x, out),
            Some(t) => self.beads_serial(t, x, out),
        }
    }

    fn beads_serial<B: Bodies>(&self, bodies: &B, x: &[f64], out: &mut [f64]) {
        debug_assert_eq!(x.len(), self.dim());
        debug_assert_eq!(out.len(), self.dim());
        for i in 0..self.n {
            let o = 2 * D * i;
            let v = unit_orientation::<D>(x, i) * bodies.speed(i);
            out[o..o + D].copy_from_slice(v.as_slice());
            out[o + D..o + 2 * D].copy_from_slice(v.as_slice());
        }
        for i in 0..self.n {
            let (fi, bi) = charges_of::<D>(x, i, bodies.half_length(i));
            let (qi, mut vfi, mut vbi) = (bodies.strength(i), SVector::zeros(), SVector::zeros());
            for j in (i + 1)..self.n {
                let (fj, bj) = charges_of::<D>(x, j, bodies.half_length(j));
                let qj = bodies.strength(j);
                let kff = K::velocity(&(fi - fj));
                let kfb = K::velocity(&(fi - bj));
                let kbf = K::velocity(&(bi - fj));
                let kbb = K::velocity(&(bi - bj));
                // Induced by j on i: w_j(p) = s_j [u(p − f_j) − u(p − b_j)].
                vfi += (kff - kfb) * qj;
                vbi += (kbf - kbb) * qj;
                // Induced by i on j, using oddness u(−r) = −u(r):
                // w_i(f_j) = s_i [−u(f_i − f_j) + u(b_i − f_j)], w_i(b_j) likewise.
                add(&mut out[2 * D * j..2 * D * j + D], &((kbf - kff) * qi));
                add(
                    &mut out[2 * D * j + D..2 * D * (j + 1)],
                    &((kbb - kfb) * qi),
                );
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

/// Source and sink of swimmer `i` (unit orientation), `half` from its centre.
#[inline]
fn charges_of<const D: usize>(
    x: &[f64],
    i: usize,
    half: f64,
) -> (SVector<f64, D>, SVector<f64, D>) {
    let s = swimmer_at::<D>(x, i);
    let n = s.orientation.normalize();
    (s.centre + n * half, s.centre - n * half)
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

/// [`rigid_motion`] of a swimmer of length `length`: dn/dt divided by ℓ (paper
/// eq. 10 with its own ℓ; at ℓ = 1 the same bits).
#[inline]
pub fn rigid_motion_of<const D: usize>(
    n: &SVector<f64, D>,
    vf: &SVector<f64, D>,
    vb: &SVector<f64, D>,
    length: f64,
) -> (SVector<f64, D>, SVector<f64, D>) {
    let (v, dn) = rigid_motion(n, vf, vb);
    (v, dn / length)
}

/// From this many swimmers on, [`FreeSwimmers`] sums in parallel (rayon).
pub const PARALLEL_FROM: usize = 256;

impl<K: Kernel, const D: usize> FreeSwimmers<K, D> {
    /// The bead velocities as [`FreeSwimmers::bead_velocities`], computed in parallel
    /// over the receiving swimmers, each summing over all the others (twice the
    /// kernel calls of the pair-symmetric serial sum, but the work splits over the
    /// cores; the result does not depend on the number of threads).
    pub fn bead_velocities_parallel(&self, x: &[f64], out: &mut [f64]) {
        match self.table() {
            None => self.beads_parallel(&Identical, x, out),
            Some(t) => self.beads_parallel(t, x, out),
        }
    }

    fn beads_parallel<B: Bodies>(&self, bodies: &B, x: &[f64], out: &mut [f64]) {
        use rayon::prelude::*;
        let beads: Vec<(SVector<f64, D>, SVector<f64, D>)> = (0..self.n)
            .map(|i| charges_of::<D>(x, i, bodies.half_length(i)))
            .collect();
        out.par_chunks_mut(2 * D).enumerate().for_each(|(i, o)| {
            let (fi, bi) = beads[i];
            let n = unit_orientation::<D>(x, i) * bodies.speed(i);
            let (mut vf, mut vb) = (n, n);
            for (j, &(fj, bj)) in beads.iter().enumerate() {
                if j != i {
                    let q = bodies.strength(j);
                    vf += (K::velocity(&(fi - fj)) - K::velocity(&(fi - bj))) * q;
                    vb += (K::velocity(&(bi - fj)) - K::velocity(&(bi - bj))) * q;
                }
            }
            o[..D].copy_from_slice(vf.as_slice());
            o[D..].copy_from_slice(vb.as_slice());
        });
    }

    /// Bead velocities to (dx_c/dt, dn/dt) in place.
    fn to_rigid<B: Bodies>(&self, bodies: &B, x: &[f64], dxdt: &mut [f64]) {
        for i in 0..self.n {
            let o = 2 * D * i;
            let n = unit_orientation::<D>(x, i);
            let vf = SVector::<f64, D>::from_column_slice(&dxdt[o..o + D]);
            let vb = SVector::<f64, D>::from_column_slice(&dxdt[o + D..o + 2 * D]);
            let (v, dn) = rigid_motion_of(&n, &vf, &vb, bodies.length(i));
            dxdt[o..o + D].copy_from_slice(v.as_slice());
            dxdt[o + D..o + 2 * D].copy_from_slice(dn.as_slice());
        }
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
        match self.table() {
            None => self.to_rigid(&Identical, x, dxdt),
            Some(t) => self.to_rigid(t, x, dxdt),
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

/// The velocity induced by a set of identical swimmers at a point `p` (the flow
/// field, without any self-propulsion): `u(p) = Σ_j [u(p − x_f,j) − u(p − x_b,j)]`.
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

/// The flow field of unequal swimmers: swimmer j (of `species[j]`) contributes
/// `s_j [u(p − x_f,j) − u(p − x_b,j)]` with its charges ±ℓ_j/2 from its centre.
pub fn flow_velocity_of<K: Kernel, const D: usize>(
    swimmers: &[Swimmer<D>],
    species: &[Species],
    p: &SVector<f64, D>,
) -> SVector<f64, D> {
    swimmers
        .iter()
        .zip(species)
        .fold(SVector::zeros(), |acc, (s, sp)| {
            let h = s.orientation * (0.5 * sp.length);
            let w = K::velocity(&(p - (s.centre + h))) - K::velocity(&(p - (s.centre - h)));
            acc + w * sp.strength::<K>()
        })
}
