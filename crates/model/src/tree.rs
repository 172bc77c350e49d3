//! Barnes–Hut summation of the 3D swimmer field (J. Barnes & P. Hut, "A hierarchical
//! O(N log N) force-calculation algorithm", Nature 324 (1986) 446–449), with
//! quadrupole moments (the multipole expansion of the Laplace potential; e.g.
//! J. K. Salmon, PhD thesis, Caltech 1991, ch. 3).
//!
//! Each swimmer is a +1 charge at its source and a −1 charge at its sink, and the
//! velocity a charge q at y induces at p is q (p − y)/|p − y|³ = −∇_p q/|p − y|: the
//! field of a Laplace potential. An octree over the 2N charges (leaves of at most
//! [`LEAF`] charges) stores per cell the monopole M = Σq, dipole d = Σ q s and
//! quadrupole Q = Σ q (3 s sᵀ − |s|² I) about its centre c (s = y − c); a cell of
//! side ℓ seen from p at distance r = |p − c| with ℓ/r < θ contributes
//!
//! ```text
//!   u = M R/r³ − d/r³ + 3(d·R)R/r⁵ − Q R/r⁵ + (5/2)(Rᵀ Q R) R/r⁷,   R = p − c,
//! ```
//!
//! otherwise its children are opened (leaves are summed directly). A swimmer's own
//! charges are excluded exactly: a cell that contains the partner charge of the
//! target is always opened. The error of an accepted cell is O(θ³) of its field (the
//! first neglected term is the octupole). Summed over a random school, where a
//! cell's mean neglected moment vanishes and only the fluctuations add up, the RMS
//! error falls faster, like θ^3.5 (about θ⁴ measured between θ = 0.8 and 0.4, and
//! faster below, where few cells are accepted); `crates/model/tests/school.rs`
//! (`tree_sum_converges_to_the_direct_sum`) measures it against the direct sum.
//!
//! The moments are linear in the charges, so unequal swimmers
//! ([`crate::species`]) need nothing but their charges ±sᵢ at ±(ℓᵢ/2) **n**ᵢ
//! ([`TreeSwimmers::with_species`]; `crates/model/tests/unequal.rs` checks them
//! against the direct sum).

use nalgebra::{Matrix3, Vector3};
use rayon::prelude::*;

use std::sync::Arc;

use crate::dynamics::VectorField;
use crate::kernel::Kernel3d;
use crate::species::{Bodies, BodyTable, Identical, Species};

/// Largest number of charges in a leaf.
pub const LEAF: usize = 16;

struct Cell {
    centre: Vector3<f64>,
    half: f64,
    /// Range of the charges (in tree order).
    start: usize,
    end: usize,
    /// Children (indices into the cell list), empty for a leaf.
    children: Vec<usize>,
    m: f64,
    d: Vector3<f64>,
    q: Matrix3<f64>,
}

/// An octree over charges.
pub struct Tree {
    cells: Vec<Cell>,
    pos: Vec<Vector3<f64>>,
    charge: Vec<f64>,
    /// Owner (swimmer index) of each charge, in tree order.
    owner: Vec<usize>,
}

impl Tree {
    /// Builds the tree over `pos` with charges `charge` and owners `owner`.
    pub fn new(pos: Vec<Vector3<f64>>, charge: Vec<f64>, owner: Vec<usize>) -> Self {
        let n = pos.len();
        let (mut lo, mut hi) = (
            Vector3::repeat(f64::INFINITY),
            Vector3::repeat(f64::NEG_INFINITY),
        );
        for p in &pos {
            lo = lo.inf(p);
            hi = hi.sup(p);
        }
        let centre = (lo + hi) * 0.5;
        let half = 0.5 * (hi - lo).max() * (1.0 + 1e-12) + 1e-12;
        let mut t = Tree {
            cells: Vec::new(),
            pos,
            charge,
            owner,
        };
        let mut order: Vec<usize> = (0..n).collect();
        t.build(&mut order, 0, n, centre, half, 0);
        let (p, c, o) = (
            order.iter().map(|&i| t.pos[i]).collect(),
            order.iter().map(|&i| t.charge[i]).collect(),
            order.iter().map(|&i| t.owner[i]).collect(),
        );
        t.pos = p;
        t.charge = c;
        t.owner = o;
        t.moments(0);
        t
    }

    fn build(
        &mut self,
        order: &mut [usize],
        start: usize,
        end: usize,
        centre: Vector3<f64>,
        half: f64,
        depth: usize,
    ) -> usize {
        let id = self.cells.len();
        self.cells.push(Cell {
            centre,
            half,
            start,
            end,
            children: Vec::new(),
            m: 0.0,
            d: Vector3::zeros(),
            q: Matrix3::zeros(),
        });
        if end - start <= LEAF || depth > 40 {
            return id;
        }
        // Partition the range into the eight octants.
        let slice = &mut order[start..end];
        let oct = |p: &Vector3<f64>| {
            usize::from(p.x > centre.x)
                | (usize::from(p.y > centre.y) << 1)
                | (usize::from(p.z > centre.z) << 2)
        };
        slice.sort_by_key(|&i| oct(&self.pos[i]));
        let mut bounds = [start; 9];
        let mut k = start;
        for (o, b) in bounds.iter_mut().enumerate().skip(1) {
            while k < end && oct(&self.pos[order[k]]) < o {
                k += 1;
            }
            *b = k;
        }
        bounds[8] = end;
        let mut children = Vec::new();
        for o in 0..8 {
            let (a, b) = (bounds[o], bounds[o + 1]);
            if a == b {
                continue;
            }
            let h = 0.5 * half;
            let c = centre
                + Vector3::new(
                    if o & 1 == 1 { h } else { -h },
                    if o & 2 == 2 { h } else { -h },
                    if o & 4 == 4 { h } else { -h },
                );
            children.push(self.build(order, a, b, c, h, depth + 1));
        }
        self.cells[id].children = children;
        id
    }

    fn moments(&mut self, id: usize) {
        let (c, start, end) = (
            self.cells[id].centre,
            self.cells[id].start,
            self.cells[id].end,
        );
        let (mut m, mut d, mut q) = (0.0, Vector3::zeros(), Matrix3::zeros());
        for k in start..end {
            let (s, w) = (self.pos[k] - c, self.charge[k]);
            m += w;
            d += s * w;
            q += (s * s.transpose() * 3.0 - Matrix3::identity() * s.norm_squared()) * w;
        }
        let kids = self.cells[id].children.clone();
        for k in kids {
            self.moments(k);
        }
        let cell = &mut self.cells[id];
        cell.m = m;
        cell.d = d;
        cell.q = q;
    }

    /// The velocity at `p` induced by every charge whose owner is not `skip`, with
    /// opening angle `theta`; `partner` (a point that must never sit inside an
    /// accepted cell: the target's own other charge) forces its cells open.
    pub fn velocity(
        &self,
        p: &Vector3<f64>,
        skip: usize,
        partner: &Vector3<f64>,
        theta: f64,
    ) -> Vector3<f64> {
        let mut u = Vector3::zeros();
        let mut stack = vec![0usize];
        while let Some(id) = stack.pop() {
            let cell = &self.cells[id];
            let rv = p - cell.centre;
            let r = rv.norm();
            let inside = |x: &Vector3<f64>| (x - cell.centre).amax() <= cell.half;
            if cell.children.is_empty() {
                for k in cell.start..cell.end {
                    if self.owner[k] != skip {
                        let s = p - self.pos[k];
                        let d2 = s.norm_squared();
                        u += s * (self.charge[k] / (d2 * d2.sqrt()));
                    }
                }
            } else if 2.0 * cell.half < theta * r && !inside(partner) && !inside(p) {
                let (r2, r3) = (r * r, r * r * r);
                let r5 = r3 * r2;
                let qr = cell.q * rv;
                u += rv * (cell.m / r3) - cell.d / r3 + rv * (3.0 * cell.d.dot(&rv) / r5) - qr / r5
                    + rv * (2.5 * rv.dot(&qr) / (r5 * r2));
            } else {
                stack.extend(cell.children.iter().copied());
            }
        }
        u
    }
}

/// The N-swimmer field of the 3D model (state layout of
/// [`crate::group::FreeSwimmers`], D = 3) with the induced velocities summed by
/// Barnes–Hut at opening angle `theta`.
#[derive(Clone, Debug)]
pub struct TreeSwimmers {
    /// Number of swimmers.
    pub n: usize,
    /// Opening angle θ (cell side / distance below which a cell is not opened).
    pub theta: f64,
    /// Per-swimmer numbers; `None`: identical swimmers.
    pub table: Option<Arc<BodyTable>>,
}

impl TreeSwimmers {
    /// `n` identical swimmers.
    pub fn new(n: usize, theta: f64) -> Self {
        TreeSwimmers {
            n,
            theta,
            table: None,
        }
    }

    /// Swimmers of the given speeds and lengths.
    pub fn with_species(species: &[Species], theta: f64) -> Self {
        TreeSwimmers {
            n: species.len(),
            theta,
            table: Some(Arc::new(BodyTable::new::<Kernel3d>(species))),
        }
    }

    fn eval_with<B: Bodies>(&self, bodies: &B, x: &[f64], dxdt: &mut [f64]) {
        let n = self.n;
        let nh: Vec<Vector3<f64>> = (0..n)
            .map(|i| Vector3::new(x[6 * i + 3], x[6 * i + 4], x[6 * i + 5]).normalize())
            .collect();
        let c = |i: usize| Vector3::new(x[6 * i], x[6 * i + 1], x[6 * i + 2]);
        let ends = |i: usize| {
            let h = nh[i] * bodies.half_length(i);
            (c(i) + h, c(i) - h)
        };
        let mut pos = Vec::with_capacity(2 * n);
        let mut charge = Vec::with_capacity(2 * n);
        let mut owner = Vec::with_capacity(2 * n);
        for i in 0..n {
            let (f, b) = ends(i);
            let q = bodies.strength(i);
            pos.extend([f, b]);
            charge.extend([q, -q]);
            owner.extend([i, i]);
        }
        let tree = Tree::new(pos, charge, owner);
        dxdt.par_chunks_mut(6).enumerate().for_each(|(i, o)| {
            let (f, b) = ends(i);
            let u = nh[i] * bodies.speed(i);
            let vf = u + tree.velocity(&f, i, &b, self.theta);
            let vb = u + tree.velocity(&b, i, &f, self.theta);
            let (v, dn) = crate::group::rigid_motion_of(&nh[i], &vf, &vb, bodies.length(i));
            o[..3].copy_from_slice(v.as_slice());
            o[3..].copy_from_slice(dn.as_slice());
        });
    }
}

impl VectorField for TreeSwimmers {
    fn dim(&self) -> usize {
        6 * self.n
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        match self.table.as_deref() {
            None => self.eval_with(&Identical, x, dxdt),
            Some(t) => self.eval_with(t, x, dxdt),
        }
    }
    fn project(&self, x: &mut [f64]) {
        // The same state layout and normalisation as the direct sum.
        crate::group::FreeSwimmers::<crate::kernel::Kernel3d, 3>::new(self.n).project(x);
    }
}
