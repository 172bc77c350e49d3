//! The field whose zeros are searched: F: ℝ² × S¹ → ℝ³, q = (Δx, Δy, Δθ) with Δθ an
//! angle, with its Jacobian and a contact function. The pair models implement it
//! through [`PairField`]; a test field with known zeros can implement it directly and
//! run through the same search.

use cohesion_model::pair::wrap_angle;
use cohesion_model::{Contact, Jacobian, Map, PairModel};
use nalgebra::Matrix3;

/// A 3 × 3 Jacobian, row-major: `j[i][k]` = ∂F_i/∂q_k.
pub type Jac3 = [[f64; 3]; 3];

/// A field on (Δx, Δy, Δθ) whose zeros [`super::search::search`] finds.
pub trait SearchField: Sync {
    /// F(q) and ∂F/∂q.
    fn field_and_jacobian(&self, q: &[f64; 3]) -> ([f64; 3], Jac3);
    /// Positive where the configuration is physical, ≤ 0 in contact.
    fn gap(&self, q: &[f64; 3]) -> f64;
}

/// A planar pair model as a [`SearchField`], with the contact distances of
/// [`Contact::default`] (a root with `gap` ≤ 0 is in contact).
#[derive(Clone, Copy, Debug)]
pub struct PairField<P> {
    /// The pair model.
    pub pair: P,
    /// Its contact distances.
    pub contact: Contact,
}

impl<P> PairField<P> {
    /// `pair` with the default contact distances.
    pub fn new(pair: P) -> Self {
        PairField {
            pair,
            contact: Contact::default(),
        }
    }
}

impl<P: PairModel + Jacobian> SearchField for PairField<P> {
    fn field_and_jacobian(&self, q: &[f64; 3]) -> ([f64; 3], Jac3) {
        let mut flat = [0.0; 9];
        self.pair.jacobian(0.0, q, &mut flat);
        let j = std::array::from_fn(|r| std::array::from_fn(|c| flat[r + 3 * c]));
        (self.pair.field(q), j)
    }
    fn gap(&self, q: &[f64; 3]) -> f64 {
        self.pair.gap(&self.contact, q)
    }
}

/// A [`SearchField`] as the square [`Map`] Newton's method solves.
#[derive(Debug)]
pub struct AsMap<'a, F: ?Sized>(pub &'a F);

impl<F: SearchField + ?Sized> Map for AsMap<'_, F> {
    fn inputs(&self) -> usize {
        3
    }
    fn outputs(&self) -> usize {
        3
    }
    fn eval(&self, x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&self.0.field_and_jacobian(&[x[0], x[1], x[2]]).0);
    }
    fn jacobian(&self, x: &[f64], jac: &mut [f64]) {
        let j = self.0.field_and_jacobian(&[x[0], x[1], x[2]]).1;
        for (c, col) in jac.chunks_exact_mut(3).enumerate() {
            for (r, v) in col.iter_mut().enumerate() {
                *v = j[r][c];
            }
        }
    }
}

/// The Euclidean norm.
pub fn norm(v: &[f64; 3]) -> f64 {
    v.iter().map(|c| c * c).sum::<f64>().sqrt()
}

/// The difference a − b with the angle difference wrapped into (−π, π].
pub fn diff(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], wrap_angle(a[2] - b[2])]
}

/// The distance on ℝ² × S¹ (angle difference wrapped).
pub fn distance(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    norm(&diff(a, b))
}

/// The distance from `p` to the segment [a, b] (b taken as a + diff(b, a)).
pub fn segment_distance(p: &[f64; 3], a: &[f64; 3], b: &[f64; 3]) -> f64 {
    let (ab, ap) = (diff(b, a), diff(p, a));
    let l2: f64 = ab.iter().map(|c| c * c).sum();
    let t = if l2 > 0.0 {
        (ab.iter().zip(&ap).map(|(u, v)| u * v).sum::<f64>() / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    norm(&std::array::from_fn(|k| ap[k] - t * ab[k]))
}

/// Singular values (decreasing) and the right singular vector of the smallest, a
/// unit null vector where the Jacobian is rank-deficient.
pub fn singular(j: &Jac3) -> ([f64; 3], [f64; 3]) {
    let m = Matrix3::from_fn(|r, c| j[r][c]);
    let svd = m.svd(false, true);
    let v_t = svd.v_t.expect("requested");
    let mut idx = [0, 1, 2];
    idx.sort_by(|&a, &b| svd.singular_values[b].total_cmp(&svd.singular_values[a]));
    let s = idx.map(|k| svd.singular_values[k]);
    let n = std::array::from_fn(|c| v_t[(idx[2], c)]);
    (s, n)
}

/// The closest points of the segments [a, b] and [c, d] (angles unwrapped about a)
/// and their distance (Ericson, *Real-Time Collision Detection*, 2005, §5.1.9).
pub fn segments_distance(
    a: &[f64; 3],
    b: &[f64; 3],
    c: &[f64; 3],
    d: &[f64; 3],
) -> (f64, [f64; 3]) {
    let dot = |u: &[f64; 3], v: &[f64; 3]| (0..3).map(|k| u[k] * v[k]).sum::<f64>();
    let (u, v, w) = (diff(b, a), diff(d, c), diff(a, c));
    let (uu, vv, uv, uw, vw) = (
        dot(&u, &u),
        dot(&v, &v),
        dot(&u, &v),
        dot(&u, &w),
        dot(&v, &w),
    );
    let den = uu * vv - uv * uv;
    let mut s = if den > 1e-300 {
        ((uv * vw - vv * uw) / den).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let mut t = if vv > 1e-300 {
        ((uv * s + vw) / vv).clamp(0.0, 1.0)
    } else {
        0.0
    };
    if uu > 1e-300 {
        s = ((uv * t - uw) / uu).clamp(0.0, 1.0);
        t = if vv > 1e-300 {
            ((uv * s + vw) / vv).clamp(0.0, 1.0)
        } else {
            0.0
        };
    }
    let p: [f64; 3] = std::array::from_fn(|k| a[k] + s * u[k]);
    let q: [f64; 3] = std::array::from_fn(|k| a[k] - w[k] + t * v[k]);
    (
        distance(&p, &q),
        std::array::from_fn(|k| 0.5 * (p[k] + q[k])),
    )
}
