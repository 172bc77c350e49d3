//! The Melnikov-type function M = ψ · ∂F/∂p along a curve of equilibria (module docs
//! of [`super`]).

use cohesion_model::{Kernel, PlanarPair};

use crate::pair::parameter::PairParameter;

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(a: [f64; 3]) -> f64 {
    a.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// A unit left null vector of a 3 × 3 matrix of rank 2 (`j[i][k] = ∂Fᵢ/∂q_k`): the
/// cross product of the two columns whose product is largest (it is orthogonal to
/// every column, hence to the range), and that product's norm, which is small where
/// the rank drops to 1 (a branch point of the curve).
pub fn left_null_vector(j: &[[f64; 3]; 3]) -> ([f64; 3], f64) {
    let col = |k: usize| [j[0][k], j[1][k], j[2][k]];
    let best = [(0, 1), (0, 2), (1, 2)]
        .map(|(a, b)| cross(col(a), col(b)))
        .into_iter()
        .max_by(|a, b| norm(*a).total_cmp(&norm(*b)))
        .unwrap_or([0.0; 3]);
    let n = norm(best);
    if n == 0.0 {
        return ([0.0; 3], 0.0);
    }
    (best.map(|v| v / n), n)
}

/// M(q) = ψ · ∂F/∂p at the identical pair for kernel `K`, with ψ the left null
/// vector of ∂F/∂q signed to agree with `reference` (ψ · reference ≥ 0); returns
/// (M, ψ, the rank measure of [`left_null_vector`]).
pub fn melnikov<K: Kernel>(
    q: &[f64; 3],
    parameter: PairParameter,
    reference: Option<[f64; 3]>,
) -> (f64, [f64; 3], f64) {
    let (_, jac, dp) = PlanarPair::<K>::new().field_and_parameter_derivatives(q);
    let (mut psi, rank) = left_null_vector(&jac);
    if let Some(r) = reference
        && psi.iter().zip(r).map(|(a, b)| a * b).sum::<f64>() < 0.0
    {
        psi = psi.map(|v| -v);
    }
    let d = dp[parameter.index()];
    (psi.iter().zip(d).map(|(a, b)| a * b).sum(), psi, rank)
}
