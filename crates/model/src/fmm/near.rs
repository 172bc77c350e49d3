//! The near field of one target subtree: the mutual direct sums of leaf pairs
//! ([`super::mutual::p2p_mutual`]).
//!
//! A pair of leaves (A, B) summed mutually writes to the charges of both. The
//! subtree that owns A adds to its own charges directly and returns the sums for
//! leaves of other subtrees, which are added after all subtrees are done, in
//! subtree order — so the result does not depend on the number of threads.

use std::collections::BTreeMap;
use std::ops::Range;

use super::kernels::Sources;
use super::mutual::{Acc, p2p_mutual};
use super::octree::Octree;

/// Velocity sums of the charges of leaves outside a subtree, by leaf: x, y, z.
pub type Foreign = BTreeMap<usize, [Vec<f64>; 3]>;

/// The mutual direct sums ([`p2p_mutual`]) of the leaf pairs `pairs` (the first
/// leaf of each in the subtree whose charges start at `start` and whose velocities
/// are `out`): contributions to the subtree's own charges are added to `out`, those
/// to leaves of other subtrees returned.
pub fn near(
    tree: &Octree,
    src: Sources<'_>,
    start: usize,
    pairs: &[(usize, usize)],
    newton: usize,
    out: &mut [[f64; 3]],
) -> Foreign {
    let own = start..start + out.len();
    let [mut ux, mut uy, mut uz] = [0, 1, 2].map(|_| vec![0.0; out.len()]);
    let mut foreign = Foreign::new();
    let charges = |r: &Range<usize>| Sources {
        x: &src.x[r.clone()],
        y: &src.y[r.clone()],
        z: &src.z[r.clone()],
        q: &src.q[r.clone()],
    };
    for &(a, b) in pairs {
        let (ca, cb) = (&tree.cells[a], &tree.cells[b]);
        let (sa, sb) = (charges(&(ca.start..ca.end)), charges(&(cb.start..cb.end)));
        // Accumulator ranges relative to the subtree.
        let ra = ca.start - start..ca.end - start;
        if own.contains(&cb.start) {
            let rb = cb.start - start..cb.end - start;
            let (xa, xb) = disjoint(&mut ux, &ra, &rb);
            let (ya, yb) = disjoint(&mut uy, &ra, &rb);
            let (za, zb) = disjoint(&mut uz, &ra, &rb);
            let (ua, ub) = (acc(xa, ya, za), acc(xb, yb, zb));
            p2p_mutual(sa, ua, sb, ub, newton);
        } else {
            let [fx, fy, fz] = foreign
                .entry(b)
                .or_insert_with(|| [0, 1, 2].map(|_| vec![0.0; cb.count()]));
            let ua = acc(&mut ux[ra.clone()], &mut uy[ra.clone()], &mut uz[ra]);
            p2p_mutual(sa, ua, sb, acc(fx, fy, fz), newton);
        }
    }
    for (k, o) in out.iter_mut().enumerate() {
        *o = [o[0] + ux[k], o[1] + uy[k], o[2] + uz[k]];
    }
    foreign
}

fn acc<'v>(x: &'v mut [f64], y: &'v mut [f64], z: &'v mut [f64]) -> Acc<'v> {
    Acc { x, y, z }
}

/// Two disjoint ranges of one slice, mutably.
fn disjoint<'v>(
    v: &'v mut [f64],
    a: &Range<usize>,
    b: &Range<usize>,
) -> (&'v mut [f64], &'v mut [f64]) {
    assert!(a.end <= b.start || b.end <= a.start, "ranges overlap");
    if a.start < b.start {
        let (lo, hi) = v.split_at_mut(b.start);
        (&mut lo[a.clone()], &mut hi[..b.len()])
    } else {
        let (lo, hi) = v.split_at_mut(a.start);
        (&mut hi[..a.len()], &mut lo[b.clone()])
    }
}
