//! The scan of the curves of identical-swimmer equilibria for zeros of M, their
//! refinement, and the check of each at the perturbed ratios (module docs of
//! [`super`]).

use cohesion_model::{Contact, Kernel, Kernel2d, Kernel3d, ModelKind, PairModel, PlanarPair};
use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};

use super::melnikov::melnikov;
use super::types::{Persistence, PersistenceOptions, Persistent, Perturbed};
use crate::error::{Result, StudyError};
use crate::pair::boundary::{BoundaryOptions, boundary};
use crate::pair::parameter::PairParameter;

/// The persistent points of the in-line line and of the Δθ = 0 locus of `model` (3d
/// or 2d) when `parameter` moves away from 1.
pub fn persistence(
    model: ModelKind,
    parameter: PairParameter,
    o: &PersistenceOptions,
) -> Result<Persistence> {
    o.validate()?;
    let (points, samples) = match model {
        ModelKind::ThreeD => scan::<Kernel3d>(model, parameter, o)?,
        ModelKind::TwoD => scan::<Kernel2d>(model, parameter, o)?,
        ModelKind::Ring => {
            let why = "3d or 2d (the ring pair has no speed or length ratio)";
            return Err(StudyError::invalid("model", "ring", why));
        }
    };
    Ok(Persistence {
        model,
        parameter,
        options: *o,
        points,
        samples,
    })
}

fn scan<K: Kernel>(
    model: ModelKind,
    parameter: PairParameter,
    o: &PersistenceOptions,
) -> Result<(Vec<Persistent>, usize)> {
    let mut found = Vec::new();
    let b = boundary(
        model,
        &BoundaryOptions {
            max_separation: o.max_separation,
        },
    )?;
    let (line, mut samples) = in_line::<K>(parameter, o, &b.branch_points);
    found.extend(line.into_iter().map(|q| ("in-line".to_string(), q)));
    for br in &b.branches {
        let pts: Vec<[f64; 3]> = br.points.iter().map(|p| [p.dx, p.dy, 0.0]).collect();
        samples += pts.len();
        for q in on_branch::<K>(parameter, &pts) {
            found.push((br.name.clone(), q));
        }
    }
    let points = found
        .into_iter()
        .map(|(curve, q)| check::<K>(parameter, o.epsilon, curve, q))
        .collect::<Result<Vec<_>>>()?;
    Ok((points, samples))
}

/// Zeros of M on the in-line line q = (0, y, 0), |y| from contact to the maximum
/// separation, away from the branch points `avoid` (where the rank of J drops).
fn in_line<K: Kernel>(
    parameter: PairParameter,
    o: &PersistenceOptions,
    avoid: &[[f64; 2]],
) -> (Vec<[f64; 3]>, usize) {
    let pair = PlanarPair::<K>::new();
    let contact = Contact::default();
    let (mut roots, mut samples) = (Vec::new(), 0);
    for sign in [1.0, -1.0] {
        let mut y0 = 1.0;
        while pair.gap(&contact, &[0.0, sign * y0, 0.0]) <= 0.0 {
            y0 += 1e-3;
        }
        let n = ((o.max_separation - y0) * o.samples_per_length as f64).ceil() as usize;
        let at = |k: usize| sign * (y0 + (o.max_separation - y0) * k as f64 / n as f64);
        let mut prev = melnikov::<K>(&[0.0, at(0), 0.0], parameter, None);
        for k in 1..=n {
            let (y, ya) = (at(k), at(k - 1));
            let cur = melnikov::<K>(&[0.0, y, 0.0], parameter, Some(prev.1));
            samples += 1;
            let near_bp = avoid
                .iter()
                .any(|p| (p[1] - y).abs() < 1e-2 || (p[1] - ya).abs() < 1e-2);
            if prev.0 * cur.0 < 0.0 && !near_bp {
                roots.push([0.0, bisect::<K>(parameter, ya, y, prev.1), 0.0]);
            }
            prev = cur;
        }
    }
    (roots, samples)
}

/// Bisection for M(0, y, 0) = 0 on [a, b] (M changes sign there), ψ signed by `psi`.
fn bisect<K: Kernel>(parameter: PairParameter, mut a: f64, mut b: f64, psi: [f64; 3]) -> f64 {
    let m = |y: f64| melnikov::<K>(&[0.0, y, 0.0], parameter, Some(psi)).0;
    let ma = m(a);
    for _ in 0..200 {
        let c = 0.5 * (a + b);
        if c == a || c == b {
            break;
        }
        if (m(c) > 0.0) == (ma > 0.0) {
            a = c;
        } else {
            b = c;
        }
    }
    0.5 * (a + b)
}

/// Zeros of M along the sampled boundary branch `pts`, each refined by Newton on
/// {F_θ(Δx, Δy, 0) = 0, M = 0}.
fn on_branch<K: Kernel>(parameter: PairParameter, pts: &[[f64; 3]]) -> Vec<[f64; 3]> {
    let mut out = Vec::new();
    // Leave out the first points, next to the branch point on the in-line line.
    let start = pts.len().min(3);
    let Some(first) = pts.get(start) else {
        return out;
    };
    let mut prev = melnikov::<K>(first, parameter, None);
    for w in pts[start..].windows(2) {
        let cur = melnikov::<K>(&w[1], parameter, Some(prev.1));
        if prev.0 * cur.0 < 0.0 {
            let t = prev.0 / (prev.0 - cur.0);
            let guess = [
                w[0][0] + t * (w[1][0] - w[0][0]),
                w[0][1] + t * (w[1][1] - w[0][1]),
            ];
            if let Some(q) = refine::<K>(parameter, guess, prev.1) {
                out.push(q);
            }
        }
        prev = cur;
    }
    out
}

/// Newton on {G = F_θ(Δx, Δy, 0), M} with a central-difference Jacobian.
fn refine<K: Kernel>(parameter: PairParameter, mut x: [f64; 2], psi: [f64; 3]) -> Option<[f64; 3]> {
    let pair = PlanarPair::<K>::new();
    let g = |x: [f64; 2]| {
        let q = [x[0], x[1], 0.0];
        Vector2::new(pair.field(&q)[2], melnikov::<K>(&q, parameter, Some(psi)).0)
    };
    for _ in 0..30 {
        let r = g(x);
        if r.norm() < 1e-13 {
            return Some([x[0], x[1], 0.0]);
        }
        let h = 1e-7;
        let mut j = Matrix2::zeros();
        for k in 0..2 {
            let (mut a, mut b) = (x, x);
            a[k] += h;
            b[k] -= h;
            j.set_column(k, &((g(a) - g(b)) / (2.0 * h)));
        }
        let step = j.lu().solve(&(-r))?;
        x = [x[0] + step[0], x[1] + step[1]];
    }
    let r = g(x);
    (r.norm() < 1e-10).then_some([x[0], x[1], 0.0])
}

/// The persistent point with its equilibria at 1 − ε and 1 + ε.
fn check<K: Kernel>(
    parameter: PairParameter,
    eps: f64,
    curve: String,
    q: [f64; 3],
) -> Result<Persistent> {
    let residual = melnikov::<K>(&q, parameter, None).0.abs();
    let mut perturbed = Vec::new();
    for ratio in [1.0 - eps, 1.0 + eps] {
        let params = parameter.with(&Default::default(), ratio)?;
        let pair = PlanarPair::<K>::with_parameters(params);
        if let Some(root) = newton(&pair, q) {
            let (_, jac) = pair.field_and_jacobian(&root);
            let flat: Vec<f64> = (0..9).map(|k| jac[k % 3][k / 3]).collect();
            let st = cohesion_analysis::stability(&flat, 3, 1e-9)?;
            let distance = (0..3).map(|i| (root[i] - q[i]).powi(2)).sum::<f64>().sqrt();
            perturbed.push(Perturbed {
                ratio,
                state: root,
                distance,
                eigenvalues: st.eigenvalues,
                stability: st.class,
            });
        }
    }
    Ok(Persistent {
        curve,
        state: q,
        residual,
        perturbed,
    })
}

/// Newton's method on F(q) = 0 from `q` (to |F| < 1e-13; None if it does not converge).
fn newton<K: Kernel>(pair: &PlanarPair<K>, mut q: [f64; 3]) -> Option<[f64; 3]> {
    for _ in 0..50 {
        let (f, jac) = pair.field_and_jacobian(&q);
        let f = Vector3::from(f);
        if f.norm() < 1e-13 {
            return Some(q);
        }
        let j = Matrix3::from_fn(|r, c| jac[r][c]);
        let step = j.lu().solve(&(-f))?;
        q = [q[0] + step[0], q[1] + step[1], q[2] + step[2]];
        if !q.iter().all(|v| v.is_finite()) {
            return None;
        }
    }
    None
}
