//! The far field of one target subtree: its multipole-to-local translations.
//!
//! M2L (Greengard & Rokhlin 1987; complex solid harmonics as in W. Dehnen, "A fast
//! multipole method for stellar dynamics", Comput. Astrophys. Cosmol. 1 (2014) 1,
//! §2): `L_A[l, k] += (−1)^l Σ_{n ≤ p − l} Σ_m M_B[n, m] Θ_{n+l}^{m+k}(c_A − c_B)`,
//! computed by rotation to the axis of c_A − c_B, an axial translation and the
//! rotation back ([`super::rotation`]), in O(p³) per translation.

use std::collections::HashMap;

use super::harmonics::{C, fill_negative, idx, len};
use super::kernels::{self, BATCH, M2lLanes};
use super::octree::Octree;
use super::rotation::Rotation;
use crate::hash::CellHash;

/// The local expansions (full layout) of the targets of `m2l` pairs, from the
/// multipoles `mre`, `mim` (orders m ≥ 0, half layout n(n + 1)/2 + m, cell by cell).
/// The pairs are grouped by their displacement D = c_A − c_B (cell-centre differences are integer
/// multiples of the smallest half-side, so they repeat: a few thousand distinct
/// displacements serve hundreds of thousands of pairs); the rotation for D is computed
/// once per group and shared by the [`BATCH`] translations of a batch, one per
/// vector lane.
pub fn translate(
    tree: &Octree,
    m2l: &[(usize, usize)],
    mre: &[f64],
    mim: &[f64],
    p: usize,
) -> HashMap<usize, Vec<C>, CellHash> {
    let nc = len(p);
    let half = (p + 1) * (p + 2) / 2;
    let displacement =
        |a: usize, b: usize| [0, 1, 2].map(|k| tree.cells[a].centre[k] - tree.cells[b].centre[k]);
    let mut targets: Vec<usize> = m2l.iter().map(|&(a, _)| a).collect();
    targets.sort_unstable();
    targets.dedup();
    let slot = |a: usize| targets.binary_search(&a).expect("every target is listed");
    let mut keyed: Vec<([i64; 3], usize, usize)> = m2l
        .iter()
        .map(|&(a, b)| {
            let key = displacement(a, b).map(|v| (v / tree.quantum).round() as i64);
            (key, slot(a), b)
        })
        .collect();
    keyed.sort_unstable();
    let (mut sre, mut sim) = (
        vec![0.0; targets.len() * half],
        vec![0.0; targets.len() * half],
    );
    let mut lanes = M2lLanes::new(p);
    let zeros = vec![0.0; half];
    for group in keyed.chunk_by(|x, y| x.0 == y.0) {
        let (_, a, b) = group[0];
        let rot = Rotation::new(displacement(targets[a], b), p);
        for batch in group.chunks(BATCH) {
            let w = &mut lanes;
            for j in 0..BATCH {
                // Unused lanes: a zero multipole.
                let (r, i) = match batch.get(j) {
                    Some(&(_, _, b)) => (&mre[b * half..][..half], &mim[b * half..][..half]),
                    None => (&zeros[..], &zeros[..]),
                };
                for h in 0..half {
                    (w.mre[h][j], w.mim[h][j]) = (r[h], i[h]);
                }
            }
            kernels::m2l(&rot, w);
            for (j, &(_, a, _)) in batch.iter().enumerate() {
                let (or, oi) = (
                    &mut sre[a * half..(a + 1) * half],
                    &mut sim[a * half..(a + 1) * half],
                );
                for h in 0..half {
                    or[h] += w.lre[h][j];
                    oi[h] += w.lim[h][j];
                }
            }
        }
    }
    let mut out = HashMap::default();
    for (t, &a) in targets.iter().enumerate() {
        let mut l = vec![C::new(0.0, 0.0); nc];
        for j in 0..=p {
            for k in 0..=j {
                let h = j * (j + 1) / 2 + k;
                l[idx(j, k as isize)] = C::new(sre[t * half + h], sim[t * half + h]);
            }
        }
        fill_negative(p, &mut l);
        out.insert(a, l);
    }
    out
}
