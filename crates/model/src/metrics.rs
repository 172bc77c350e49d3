//! Group structure of a school: cohesive subgroups and order parameters.
//!
//! * Subgroups: the connected components of the graph linking swimmers whose centres
//!   are within the cohesion distance (union–find over the pairs found with a cell
//!   list of that size: O(N) for bounded density; Tarjan 1975 for the union–find).
//! * Diverged fraction: 1 − (size of the largest subgroup)/N.
//! * Polarisation P = |Σ nᵢ| / N (1: all aligned, ≈ 0: disordered or milling).
//! * Milling order M = |Σ (rᵢ − r̄)/|rᵢ − r̄| × nᵢ| / N about the centroid r̄ (1 for a
//!   ring of swimmers all tangent to it, 0 for a polarised school); in 2D the cross
//!   product is the scalar z-component.

use std::collections::HashMap;

use nalgebra::SVector;

/// The metrics of one state.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct GroupMetrics {
    /// Subgroup sizes, largest first.
    pub sizes: Vec<usize>,
    /// Subgroup label of every swimmer (0 = the largest subgroup).
    pub labels: Vec<usize>,
    /// 1 − largest/N.
    pub diverged_fraction: f64,
    /// |Σ n| / N.
    pub polarisation: f64,
    /// |Σ r̂ × n| / N about the centroid.
    pub milling: f64,
}

fn find(parent: &mut [usize], mut i: usize) -> usize {
    while parent[i] != i {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    i
}

/// The metrics of a flat state `x` ([c₁, n₁, c₂, n₂, …], `D` components each) with
/// cohesion distance `cohesion`.
pub fn metrics<const D: usize>(x: &[f64], cohesion: f64) -> GroupMetrics {
    let n = x.len() / (2 * D);
    let centre = |i: usize| SVector::<f64, D>::from_column_slice(&x[2 * D * i..2 * D * i + D]);
    let orient = |i: usize| {
        SVector::<f64, D>::from_column_slice(&x[2 * D * i + D..2 * D * (i + 1)]).normalize()
    };
    let mut parent: Vec<usize> = (0..n).collect();
    let key = |p: &SVector<f64, D>| {
        let mut k = [0i64; 3];
        for d in 0..D.min(3) {
            k[d] = (p[d] / cohesion).floor() as i64;
        }
        k
    };
    let mut cells: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
    for i in 0..n {
        cells.entry(key(&centre(i))).or_default().push(i);
    }
    let offsets: Vec<[i64; 3]> = (-1..=1)
        .flat_map(|a| (-1..=1).flat_map(move |b| (-1..=1).map(move |c| [a, b, c])))
        .filter(|o| D == 3 || o[2] == 0)
        .collect();
    for i in 0..n {
        let (ci, k) = (centre(i), key(&centre(i)));
        for o in &offsets {
            if let Some(js) = cells.get(&[k[0] + o[0], k[1] + o[1], k[2] + o[2]]) {
                for &j in js {
                    if j > i && (centre(j) - ci).norm() <= cohesion {
                        let (a, b) = (find(&mut parent, i), find(&mut parent, j));
                        if a != b {
                            parent[a.max(b)] = a.min(b);
                        }
                    }
                }
            }
        }
    }
    let mut count: HashMap<usize, usize> = HashMap::new();
    let roots: Vec<usize> = (0..n).map(|i| find(&mut parent, i)).collect();
    for &r in &roots {
        *count.entry(r).or_insert(0) += 1;
    }
    // Order subgroups by size (largest first), ties by their smallest member.
    let mut groups: Vec<(usize, usize)> = count.into_iter().collect();
    groups.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    let rank: HashMap<usize, usize> = groups.iter().enumerate().map(|(k, g)| (g.0, k)).collect();
    let labels: Vec<usize> = roots.iter().map(|r| rank[r]).collect();
    let sizes: Vec<usize> = groups.iter().map(|g| g.1).collect();
    let mean = (0..n).fold(SVector::<f64, D>::zeros(), |a, i| a + centre(i)) / n as f64;
    let polar = (0..n).fold(SVector::<f64, D>::zeros(), |a, i| a + orient(i));
    let mut mill = [0.0f64; 3];
    for i in 0..n {
        let r = centre(i) - mean;
        let len = r.norm();
        if len == 0.0 {
            continue;
        }
        let (r, o) = (r / len, orient(i));
        let z = r[0] * o[1] - r[1] * o[0];
        if D == 3 {
            mill[0] += r[1] * o[2] - r[2] * o[1];
            mill[1] += r[2] * o[0] - r[0] * o[2];
        }
        mill[2] += z;
    }
    GroupMetrics {
        diverged_fraction: 1.0 - sizes.first().copied().unwrap_or(0) as f64 / n.max(1) as f64,
        sizes,
        labels,
        polarisation: polar.norm() / n as f64,
        milling: (mill[0] * mill[0] + mill[1] * mill[1] + mill[2] * mill[2]).sqrt() / n as f64,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::school::{ring, triangle};
    use crate::swimmer::pack;

    /// A tangent ring mills perfectly and has no polarisation; a lattice of aligned
    /// swimmers is polarised and does not mill; two lattices far apart are two
    /// subgroups.
    #[test]
    fn order_parameters_of_known_arrangements() {
        let r = metrics::<2>(&pack(&ring::<2>(12, 3.0).unwrap()), 2.0);
        assert!((r.milling - 1.0).abs() < 1e-12 && r.polarisation < 1e-12);
        assert_eq!(r.sizes, vec![12]);
        let t = pack(&triangle::<3>(4, 1.5).unwrap());
        let m = metrics::<3>(&t, 2.0);
        assert!((m.polarisation - 1.0).abs() < 1e-12 && m.milling < 1e-12);
        let mut two = t.clone();
        let mut far = t.clone();
        for i in 0..far.len() / 6 {
            far[6 * i] += 100.0;
        }
        two.extend(far);
        let m = metrics::<3>(&two, 2.0);
        assert_eq!(m.sizes, vec![10, 10]);
        assert!((m.diverged_fraction - 0.5).abs() < 1e-15);
        assert_eq!(m.labels[0], 0);
        assert_eq!(m.labels[10], 1);
    }
}
