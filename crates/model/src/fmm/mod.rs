//! Fast multipole summation of the 3D swimmer field.
//!
//! Each swimmer is a +1 Laplace charge at its source and a −1 charge at its sink, and
//! a charge q at y induces q (x − y)/|x − y|³ = −∇ q/|x − y| at x ([`crate::kernel`]).
//! The induced velocity at all 2N charges is the gradient of a Laplace potential, which
//! the fast multipole method of L. Greengard & V. Rokhlin ("A fast algorithm for
//! particle simulations", J. Comput. Phys. 73 (1987) 325–348) evaluates in O(N):
//!
//! 1. an adaptive octree over the charges ([`octree`]);
//! 2. upward pass: multipoles of the leaves (P2M), moved to the parents (M2M);
//! 3. dual tree traversal ([`traverse`](mod@traverse), Dehnen 2002) pairing cells either through
//!    a multipole-to-local translation (M2L) or directly (P2P);
//! 4. downward pass: local expansions moved to the children (L2L) and evaluated with
//!    their gradient at the charges (L2P), plus the direct sums.
//!
//! The expansions are complex solid harmonics of degree ≤ p ([`harmonics`]). For a
//! well-separated pair with (r_A + r_B)/|c_A − c_B| < θ the truncation error of one
//! interaction is O(θ^{p+1}); [`FmmParams::for_accuracy`] chooses p from a requested
//! relative accuracy, and the tests measure the error against the direct sum.
//!
//! Pairs of leaves that the traversal lists both ways are summed once, acting on
//! both charges ([`mutual`], `near.rs`); the M2L of a subtree are grouped by
//! displacement (`translate.rs`).
//!
//! Work is split over the cores (rayon) level by level in the upward pass and by
//! target subtrees in the traversal and downward pass (each subtree owns the local
//! expansions of its cells and the velocities of its charges, and returns its mutual
//! sums for other subtrees' charges, added afterwards in subtree order, so no locks
//! are needed). The result does not depend on the number of threads.

pub mod harmonics;
pub mod kernels;
pub mod mutual;
mod near;
pub mod octree;
pub mod rotation;
mod translate;
pub mod traverse;

use std::collections::HashMap;
use std::sync::Arc;

use nalgebra::Vector3;
use rayon::prelude::*;

use crate::dynamics::VectorField;
use crate::hash::CellHash;
use crate::kernel::Kernel3d;
use crate::species::{Bodies, BodyTable, Identical, Species};
use harmonics::{C, idx, len};
use kernels::Sources;
use octree::Octree;
use traverse::{Lists, traverse};

/// Parameters of the FMM.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FmmParams {
    /// Expansion degree p.
    pub order: usize,
    /// Acceptance parameter θ of the well-separation criterion (r_A + r_B < θ d).
    pub theta: f64,
    /// Largest number of charges in a leaf.
    pub leaf: usize,
    /// Newton steps after the hardware estimate of 1/r in the mutual direct sums
    /// ([`mutual::p2p_mutual`], AVX-512): 1 (relative error < 1.7e-8 per pair) or 2
    /// (round-off).
    pub newton: usize,
}

/// θ of [`FmmParams::for_accuracy`].
pub const RULE_THETA: f64 = 0.55;
/// The prefactor a of [`FmmParams::for_accuracy`]'s rule a · b^p ≤ ε.
pub const RULE_PREFACTOR: f64 = 0.04;
/// The rate b of [`FmmParams::for_accuracy`]'s rule a · b^p ≤ ε.
pub const RULE_RATE: f64 = 0.48;

/// From this requested accuracy on, [`FmmParams::for_accuracy`] asks for one Newton
/// step in the direct sums.
pub const NEWTON_ONCE_FROM: f64 = 1e-7;

impl FmmParams {
    /// The parameters for a requested relative accuracy `eps` (L2 norm over all
    /// charges) of the induced velocities: θ = 0.55, leaves of 256 charges, and the
    /// smallest degree p with 0.04 · 0.48^p ≤ eps (at least 2, at most 30).
    ///
    /// The rule is a calibration, not a bound: the worst-case error of one accepted
    /// interaction is O(θ^{p+1}) (Dehnen 2002, §2), but the errors of the many
    /// interactions that add up at a charge partly cancel. `cohesion bench fmm`
    /// measures the error of two random spherical groups (N = 3 000, density 0.05)
    /// for p = 2 … 20 and fits 0.0054 · 0.465^p (1.9e-3 at p = 2, 2.4e-6 at p = 10,
    /// 1.2e-7 at p = 14, 1.5e-9 at p = 20; the rule is 5× above at p = 2 and 10–11.5×
    /// from p = 8 on); the error grows slowly with N, and at N = 10⁶
    /// (`cohesion bench school`) it is 1.5e-7 at p = 15 (ε = 1e-6). `tests/fmm.rs`
    /// checks the requested accuracy on other groups (denser, a lattice, an elongated
    /// cluster) for 1e-3, 1e-6 and 1e-9. θ = 0.55 balances the O(p³) rotated M2L
    /// against the direct sums (`docs/methods.md`).
    pub fn for_accuracy(eps: f64) -> Self {
        let p = ((eps / RULE_PREFACTOR).ln() / RULE_RATE.ln())
            .ceil()
            .clamp(2.0, 30.0) as usize;
        FmmParams {
            order: p,
            theta: RULE_THETA,
            leaf: 256,
            newton: if eps >= NEWTON_ONCE_FROM { 1 } else { 2 },
        }
    }
}

/// The velocity Σ_{k ≠ i} q_k (x_i − x_k)/|x_i − x_k|³ at every charge x_i
/// (coincident charges contribute nothing to each other).
pub fn velocities(pos: &[[f64; 3]], q: &[f64], prm: &FmmParams) -> Vec<[f64; 3]> {
    let n = pos.len();
    if n == 0 {
        return Vec::new();
    }
    let tree = Octree::new(pos, prm.leaf.max(1));
    let xs: Vec<[f64; 3]> = tree.order.iter().map(|&i| pos[i]).collect();
    let qs: Vec<f64> = tree.order.iter().map(|&i| q[i]).collect();
    let soa = [0, 1, 2].map(|k| xs.iter().map(|x| x[k]).collect::<Vec<f64>>());
    let p = prm.order;
    let nc = len(p);
    let mult = upward(&tree, &xs, &qs, p);
    // The orders m ≥ 0 (the others follow by symmetry), half layout, split re/im.
    let positive = |part: fn(&C) -> f64| -> Vec<f64> {
        mult.par_chunks(nc)
            .flat_map_iter(|m| {
                (0..=p).flat_map(move |n| (0..=n).map(move |k| part(&m[idx(n, k as isize)])))
            })
            .collect()
    };
    let (mre, mim) = (positive(|c| c.re), positive(|c| c.im));
    drop(mult);
    let frontier = frontier(&tree, FRONTIER);
    let src = Sources {
        x: &soa[0],
        y: &soa[1],
        z: &soa[2],
        q: &qs,
    };
    let work = plan(&tree, &frontier, prm);
    let parts: Vec<Part> = frontier
        .par_iter()
        .zip(work)
        .map(|(&f, work)| {
            let local = translate::translate(&tree, &work.m2l, &mre, &mim, p);
            let mut down = Down {
                tree: &tree,
                local,
                direct: work.direct,
                xs: &xs,
                src,
                p,
                start: tree.cells[f].start,
                scratch: vec![C::new(0.0, 0.0); nc],
                gathered: Default::default(),
            };
            let mut out = vec![[0.0; 3]; tree.cells[f].count()];
            down.run(f, None, &mut out);
            let foreign = near::near(
                &tree,
                src,
                tree.cells[f].start,
                &work.mutual,
                prm.newton,
                &mut out,
            );
            Part {
                start: down.start,
                out,
                foreign,
            }
        })
        .collect();
    let mut u = vec![[0.0; 3]; n];
    for part in &parts {
        for (k, v) in part.out.iter().enumerate() {
            u[tree.order[part.start + k]] = *v;
        }
    }
    // Contributions to charges of other subtrees, added in subtree order (the order
    // of the sums does not depend on the number of threads).
    for part in &parts {
        for (&b, [vx, vy, vz]) in &part.foreign {
            let first = tree.cells[b].start;
            for k in 0..vx.len() {
                let v = &mut u[tree.order[first + k]];
                *v = [v[0] + vx[k], v[1] + vy[k], v[2] + vz[k]];
            }
        }
    }
    u
}

/// What one target subtree computed: the velocities of its charges (tree order from
/// `start`) and the mutual contributions to leaves of other subtrees.
struct Part {
    start: usize,
    out: Vec<[f64; 3]>,
    foreign: near::Foreign,
}

/// Multipoles of every cell (leaves by P2M, the rest by M2M), level by level.
fn upward(tree: &Octree, xs: &[[f64; 3]], qs: &[f64], p: usize) -> Vec<C> {
    let nc = len(p);
    let mut mult = vec![C::new(0.0, 0.0); tree.cells.len() * nc];
    for level in tree.levels.iter().rev() {
        let (head, tail) = mult.split_at_mut(level.end * nc);
        let base = level.end;
        head[level.start * nc..]
            .par_chunks_mut(nc)
            .enumerate()
            .for_each_init(
                || vec![C::new(0.0, 0.0); nc],
                |scratch, (i, m)| {
                    let cell = &tree.cells[level.start + i];
                    if cell.is_leaf() {
                        for k in cell.start..cell.end {
                            let s = [0, 1, 2].map(|j| xs[k][j] - cell.centre[j]);
                            harmonics::p2m(s, qs[k], p, m, scratch);
                        }
                        harmonics::fill_negative(p, m);
                    } else {
                        for c in cell.kids() {
                            let d = [0, 1, 2].map(|j| tree.cells[c].centre[j] - cell.centre[j]);
                            let child = &tail[(c - base) * nc..(c - base + 1) * nc];
                            harmonics::m2m(child, d, p, m, scratch);
                        }
                    }
                },
            );
    }
    mult
}

/// Target subtrees of the parallel traversal: a fixed number (not one per thread)
/// keeps the result independent of the number of threads; 16 subtrees or more
/// (level 2 of a full tree) balance two to a few dozen threads (64 was 12 % slower
/// at N = 10⁶).
const FRONTIER: usize = 16;

/// The interactions of one target subtree.
struct Work {
    /// (target, source) cell pairs for M2L.
    m2l: Vec<(usize, usize)>,
    /// Source cells summed directly into each target leaf, one way.
    direct: HashMap<usize, Vec<usize>, CellHash>,
    /// Leaf pairs (A, B), A in the subtree, summed mutually.
    mutual: Vec<(usize, usize)>,
}

/// The interactions of the target subtrees `frontier` with the whole tree (dual tree
/// traversal). Pairs of distinct leaves listed both ways (A ← B and B ← A) are
/// summed once, mutually, by the subtree holding the one with the smaller index.
fn plan(tree: &Octree, frontier: &[usize], prm: &FmmParams) -> Vec<Work> {
    // Small accepted pairs go direct (exact). With the O(p³) M2L a threshold of
    // (p + 1)³ is cheaper in time but tripled the FMM/direct trajectory differences
    // at N = 2 000 (tests/fmm.rs), and at N = 10⁶ leaf pairs (≈ 117² charges) lie above
    // both thresholds: kept.
    let direct_below = (prm.order + 1).pow(4) / 8;
    let lists: Vec<Lists> = frontier
        .par_iter()
        .map(|&f| {
            let mut lists = Lists::default();
            traverse(tree, f, 0, prm.theta, direct_below, &mut lists);
            lists
        })
        .collect();
    let leaf = |c: usize| tree.cells[c].is_leaf();
    let mut both: Vec<(usize, usize)> = lists
        .iter()
        .flat_map(|l| l.p2p.iter().copied())
        .filter(|&(a, b)| a != b && leaf(a) && leaf(b))
        .collect();
    both.par_sort_unstable();
    let listed = |a: usize, b: usize| both.binary_search(&(a, b)).is_ok();
    lists
        .into_par_iter()
        .map(|lists| {
            let mut direct: HashMap<usize, Vec<usize>, CellHash> = HashMap::default();
            let mut mutual = Vec::new();
            for &(a, b) in &lists.p2p {
                if a == b || !leaf(a) || !leaf(b) || !listed(b, a) {
                    direct.entry(a).or_default().push(b);
                } else if a < b {
                    mutual.push((a, b));
                }
            }
            Work {
                m2l: lists.m2l,
                direct,
                mutual,
            }
        })
        .collect()
}

/// Target subtrees for the parallel traversal: the cells of the first level with at
/// least `want` cells (or the deepest), with the leaves above that level.
fn frontier(tree: &Octree, want: usize) -> Vec<usize> {
    let depth = tree
        .levels
        .iter()
        .position(|l| l.len() >= want)
        .unwrap_or(tree.levels.len() - 1);
    let mut f: Vec<usize> = tree.levels[depth].clone().collect();
    for level in &tree.levels[..depth] {
        f.extend(level.clone().filter(|&c| tree.cells[c].is_leaf()));
    }
    f
}

/// The downward pass of one target subtree.
struct Down<'a> {
    tree: &'a Octree,
    local: HashMap<usize, Vec<C>, CellHash>,
    direct: HashMap<usize, Vec<usize>, CellHash>,
    xs: &'a [[f64; 3]],
    src: Sources<'a>,
    p: usize,
    /// First charge of the subtree.
    start: usize,
    scratch: Vec<C>,
    /// Gathered direct-sum sources (x, y, z, q) of the current leaf.
    gathered: [Vec<f64>; 4],
}

impl Down<'_> {
    /// Moves the local expansions down the subtree of `cell` and evaluates them, with
    /// the direct sums, at its charges (written to `out[k − start]`).
    fn run(&mut self, cell: usize, parent: Option<(&[C], [f64; 3])>, out: &mut [[f64; 3]]) {
        let (tree, p) = (self.tree, self.p);
        let c = &tree.cells[cell];
        let mut l = self.local.remove(&cell);
        if let Some((pl, pc)) = parent {
            let d = [0, 1, 2].map(|k| c.centre[k] - pc[k]);
            let l = l.get_or_insert_with(|| vec![C::new(0.0, 0.0); len(p)]);
            harmonics::l2l(pl, d, p, l, &mut self.scratch);
        }
        if c.is_leaf() {
            // The sources of the direct sums, gathered into one contiguous block.
            let g = &mut self.gathered;
            g.iter_mut().for_each(Vec::clear);
            for &b in self.direct.get(&cell).map(Vec::as_slice).unwrap_or(&[]) {
                let r = tree.cells[b].start..tree.cells[b].end;
                g[0].extend_from_slice(&self.src.x[r.clone()]);
                g[1].extend_from_slice(&self.src.y[r.clone()]);
                g[2].extend_from_slice(&self.src.z[r.clone()]);
                g[3].extend_from_slice(&self.src.q[r]);
            }
            let src = Sources {
                x: &g[0],
                y: &g[1],
                z: &g[2],
                q: &g[3],
            };
            let mut k = c.start;
            while k < c.end {
                // TARGETS charges at a time (the last group padded with a repeat).
                let group: [usize; kernels::TARGETS] =
                    std::array::from_fn(|j| (k + j).min(c.end - 1));
                let w = kernels::p2p_many(&group.map(|i| self.xs[i]), src);
                for (j, &i) in group.iter().enumerate() {
                    if i == k + j {
                        let x = self.xs[i];
                        let v = match &l {
                            Some(l) => harmonics::l2p(
                                l,
                                [0, 1, 2].map(|j| x[j] - c.centre[j]),
                                p,
                                &mut self.scratch,
                            ),
                            None => [0.0; 3],
                        };
                        out[i - self.start] = [v[0] + w[j][0], v[1] + w[j][1], v[2] + w[j][2]];
                    }
                }
                k += kernels::TARGETS;
            }
        } else {
            for k in c.kids() {
                self.run(k, l.as_deref().map(|l| (l, c.centre)), out);
            }
        }
    }
}

/// The N-swimmer field of the 3D model (state layout of
/// [`crate::group::FreeSwimmers`], D = 3) with the induced velocities summed by the
/// FMM; a swimmer's own pair is removed exactly after the sum. Unequal swimmers
/// ([`FmmSwimmers::with_species`]) are charges ±sᵢ at ±(ℓᵢ/2) **n**ᵢ: the expansions
/// are linear in the charges.
#[derive(Clone, Debug)]
pub struct FmmSwimmers {
    /// Number of swimmers.
    pub n: usize,
    /// FMM parameters.
    pub params: FmmParams,
    /// Per-swimmer numbers; `None`: identical swimmers.
    pub table: Option<Arc<BodyTable>>,
}

/// The charges of a packed 3D swimmer state: the source (+1) and sink (−1) of
/// swimmer i at indices 2i and 2i + 1 (orientations normalised).
pub fn charges(x: &[f64]) -> (Vec<[f64; 3]>, Vec<f64>) {
    charges_of(x, &Identical)
}

/// The charges of unequal swimmers: the source (+sᵢ) and sink (−sᵢ) of swimmer i,
/// ℓᵢ/2 ahead of and behind its centre, at indices 2i and 2i + 1.
pub fn charges_of<B: Bodies>(x: &[f64], bodies: &B) -> (Vec<[f64; 3]>, Vec<f64>) {
    let pos = x
        .chunks(6)
        .enumerate()
        .flat_map(|(i, s)| {
            let c = Vector3::new(s[0], s[1], s[2]);
            let nh = Vector3::new(s[3], s[4], s[5]).normalize();
            let h = nh * bodies.half_length(i);
            let (f, b) = (c + h, c - h);
            [[f.x, f.y, f.z], [b.x, b.y, b.z]]
        })
        .collect::<Vec<_>>();
    let q = (0..pos.len())
        .map(|k| {
            let s = bodies.strength(k / 2);
            if k % 2 == 0 { s } else { -s }
        })
        .collect();
    (pos, q)
}

impl FmmSwimmers {
    /// `n` identical swimmers.
    pub fn new(n: usize, params: FmmParams) -> Self {
        FmmSwimmers {
            n,
            params,
            table: None,
        }
    }

    /// Swimmers of the given speeds and lengths.
    pub fn with_species(species: &[Species], params: FmmParams) -> Self {
        FmmSwimmers {
            n: species.len(),
            params,
            table: Some(Arc::new(BodyTable::new::<Kernel3d>(species))),
        }
    }

    /// The induced velocities (without self-propulsion) at the sources and sinks,
    /// `[v_f,0, v_b,0, v_f,1, …]`.
    pub fn induced(&self, x: &[f64]) -> Vec<Vector3<f64>> {
        let (pos, q) = match self.table.as_deref() {
            None => charges(x),
            Some(t) => charges_of(x, t),
        };
        let u = velocities(&pos, &q, &self.params);
        (0..2 * self.n)
            .map(|k| {
                let (me, other) = (Vector3::from(pos[k]), Vector3::from(pos[k ^ 1]));
                let s = me - other;
                // The partner charge q[k ^ 1] at distance ℓ, removed exactly.
                Vector3::from(u[k]) - s * (q[k ^ 1] / s.norm().powi(3))
            })
            .collect()
    }

    fn eval_with<B: Bodies>(&self, bodies: &B, x: &[f64], dxdt: &mut [f64]) {
        let w = self.induced(x);
        dxdt.par_chunks_mut(6).enumerate().for_each(|(i, o)| {
            let nh = Vector3::new(x[6 * i + 3], x[6 * i + 4], x[6 * i + 5]).normalize();
            let u = nh * bodies.speed(i);
            let (vf, vb) = (u + w[2 * i], u + w[2 * i + 1]);
            let (v, dn) = crate::group::rigid_motion_of(&nh, &vf, &vb, bodies.length(i));
            o[..3].copy_from_slice(v.as_slice());
            o[3..].copy_from_slice(dn.as_slice());
        });
    }
}

impl VectorField for FmmSwimmers {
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

/// Counts of one evaluation (for tuning): cells, M2L translations, direct pair
/// interactions listed by the traversal, and those computed (a pair summed
/// mutually counts once).
pub fn census(pos: &[[f64; 3]], prm: &FmmParams) -> (usize, usize, usize, usize) {
    let tree = Octree::new(pos, prm.leaf.max(1));
    let work = plan(&tree, &frontier(&tree, FRONTIER), prm);
    let size = |a: usize, b: usize| tree.cells[a].count() * tree.cells[b].count();
    let (mut m2l, mut listed, mut computed) = (0, 0, 0);
    for w in &work {
        m2l += w.m2l.len();
        let one: usize = w
            .direct
            .iter()
            .map(|(&a, bs)| bs.iter().map(|&b| size(a, b)).sum::<usize>())
            .sum();
        let both: usize = w.mutual.iter().map(|&(a, b)| size(a, b)).sum();
        (listed, computed) = (listed + one + 2 * both, computed + one + both);
    }
    (tree.cells.len(), m2l, listed, computed)
}
