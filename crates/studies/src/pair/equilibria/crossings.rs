//! Crossings of the traced families with each other and with the isolated roots: the
//! closest approach of the sample polylines (segment–segment distance, angles
//! wrapped) below `absorb_tol`. A zero-eigenvalue change of a family within
//! 10 · `absorb_tol` of a crossing is a branch point, and the crossing is put at it.

use cohesion_model::pair::wrap_angle;

use super::field::{distance, segment_distance, segments_distance};
use super::types::{ChangeKind, Crossing, Family, Root};

/// Whether `p` is within `tol` of the polyline of `states`.
pub fn near(states: &[[f64; 3]], p: &[f64; 3], tol: f64) -> bool {
    if states.len() == 1 {
        return distance(&states[0], p) < tol;
    }
    states
        .windows(2)
        .any(|w| segment_distance(p, &w[0], &w[1]) < tol)
}

/// The closest approach of two polylines, if closer than `tol`.
fn meet(a: &[[f64; 3]], b: &[[f64; 3]], tol: f64) -> Option<[f64; 3]> {
    let mut best: Option<(f64, [f64; 3])> = None;
    for u in a.windows(2) {
        for v in b.windows(2) {
            let (d, p) = segments_distance(&u[0], &u[1], &v[0], &v[1]);
            if d < tol && best.is_none_or(|(e, _)| d < e) {
                best = Some((d, [p[0], p[1], wrap_angle(p[2])]));
            }
        }
    }
    best.map(|(_, p)| p)
}

/// Crossings of families with each other and with isolated roots; a zero-eigenvalue
/// change at a crossing becomes a branch point.
pub fn crossings(families: &mut [Family], roots: &[Root], tol: f64) -> Vec<Crossing> {
    let poly: Vec<Vec<[f64; 3]>> = families
        .iter()
        .map(|f| f.points.iter().map(|p| p.state).collect())
        .collect();
    let mut out = Vec::new();
    for (i, pi) in poly.iter().enumerate() {
        for (j, pj) in poly.iter().enumerate().skip(i + 1) {
            if let Some(p) = meet(pi, pj, tol) {
                out.push(Crossing {
                    family: i,
                    other_family: Some(j),
                    root: None,
                    state: p,
                });
            }
        }
        for (k, r) in roots.iter().enumerate() {
            if near(pi, &r.state, tol) {
                out.push(Crossing {
                    family: i,
                    other_family: None,
                    root: Some(k),
                    state: r.state,
                });
            }
        }
    }
    for f in families.iter_mut() {
        for c in &mut f.changes {
            let met = out
                .iter_mut()
                .find(|x| distance(&x.state, &c.state) < 10.0 * tol);
            if let Some(x) = met
                && c.kind == ChangeKind::ZeroEigenvalue
            {
                c.kind = ChangeKind::BranchPoint;
                x.state = c.state;
            }
        }
    }
    out
}
