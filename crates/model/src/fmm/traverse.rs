//! Dual tree traversal: which cell pairs interact through M2L and which directly.
//!
//! W. Dehnen, "A hierarchical O(N) force calculation algorithm", J. Comput. Phys.
//! 179 (2002) 27–42, §3: a target cell A and a source cell B interact through their
//! expansions when they are well separated,
//!
//! ```text
//!   r_A + r_B < θ |c_A − c_B|      (r: the radius of the cell's charges about its centre),
//! ```
//!
//! otherwise the larger of the two is split; two leaves that are not well separated
//! interact directly. A well-separated pair with a leaf target and so few charges that
//! the direct sum is cheaper than one M2L is summed directly as well.

use super::octree::Octree;

/// The interaction lists of one target subtree.
#[derive(Default, Debug)]
pub struct Lists {
    /// (target, source) pairs for M2L.
    pub m2l: Vec<(usize, usize)>,
    /// (target leaf, source cell) pairs summed directly.
    pub p2p: Vec<(usize, usize)>,
}

/// Collects the interactions of target cell `a` with source cell `b`.
pub fn traverse(
    tree: &Octree,
    a: usize,
    b: usize,
    theta: f64,
    direct_below: usize,
    out: &mut Lists,
) {
    let (ca, cb) = (&tree.cells[a], &tree.cells[b]);
    let d = [0, 1, 2].map(|k| ca.centre[k] - cb.centre[k]);
    let dist = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    if a != b && ca.radius + cb.radius < theta * dist {
        if ca.is_leaf() && ca.count() * cb.count() <= direct_below {
            out.p2p.push((a, b));
        } else {
            out.m2l.push((a, b));
        }
    } else if ca.is_leaf() && cb.is_leaf() {
        out.p2p.push((a, b));
    } else if cb.is_leaf() || (!ca.is_leaf() && ca.radius >= cb.radius) {
        for c in ca.kids() {
            traverse(tree, c, b, theta, direct_below, out);
        }
    } else {
        for c in cb.kids() {
            traverse(tree, a, c, theta, direct_below, out);
        }
    }
}
