//! Tracing a family of zeros of F from one of its points by pseudo-arclength
//! continuation (Keller 1977; Allgower & Georg 2003, ch. 2): tangent the null vector
//! of ∂F/∂q (oriented along the previous one), predictor x + h t, the corrector of
//! [`super::corrector`]. A step is retried with h/2 when the corrector fails, lands
//! farther than h/2 from the predictor or turns the tangent by more than
//! [`MAX_TURN`]; after an easy step (≤ 3 iterations) h grows by 1.5 up to
//! `max_step`, and near contact it is at most max(gap/2, 10⁻³). Each direction from the start ends on the box's edge or at contact
//! (located by Brent's method on h, each evaluation a corrector solve), where the
//! rank drops to 1 (two families cross), at the step minimum or the point limit;
//! a family that returns to its start is closed.

use cohesion_analysis::brent::brent_root;

use super::corrector::{correct, second_singular, tangent};
use super::field::{SearchField, distance, singular};
use super::options::SearchOptions;
use super::types::FamilyEnd;

/// Largest turn of the tangent per step (radians): with `max_step` 0.05 the chord
/// of a step is within 0.05 · 0.1 / 8 ≈ 6e-4 of the curve.
pub const MAX_TURN: f64 = 0.1;
/// The smallest step limit near contact (see [`step`]).
pub const CONTACT_STEP: f64 = 1e-3;
/// Smallest step.
pub const MIN_STEP: f64 = 1e-7;
/// Largest number of points per direction.
pub const MAX_POINTS: usize = 20_000;
/// σ₂/σ₁ below this: rank 1, a branch point.
pub const RANK_ONE: f64 = 1e-6;

/// A traced point: state (Δθ continuous along the family), unit tangent, arclength.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Node {
    /// (Δx, Δy, Δθ), Δθ not wrapped.
    pub q: [f64; 3],
    /// The oriented unit tangent.
    pub t: [f64; 3],
    /// Arclength (sum of chords) from the first point.
    pub s: f64,
}

/// A traced family.
#[derive(Clone, Debug, PartialEq)]
pub struct Traced {
    /// The points in order.
    pub nodes: Vec<Node>,
    /// How the first and last ends.
    pub ends: [FamilyEnd; 2],
}

fn inside<F: SearchField>(field: &F, o: &SearchOptions, y: &[f64; 3]) -> f64 {
    (o.dx_max - y[0].abs())
        .min(o.dy_max - y[1].abs())
        .min(field.gap(y))
}

/// The point where the step from `x` (tangent t) leaves the box or meets contact.
fn exit<F: SearchField>(field: &F, o: &SearchOptions, x: &Node, h: f64) -> ([f64; 3], FamilyEnd) {
    let phi =
        |a: f64| correct(field, &x.q, &x.t, a, o.tol).map_or(-1e-300, |c| inside(field, o, &c.y));
    let (fa, fb) = (inside(field, o, &x.q), phi(h));
    let a = brent_root(phi, 0.0, h, fa, fb, 1e-14 * (1.0 + h));
    let y = correct(field, &x.q, &x.t, a, o.tol).map_or(x.q, |c| c.y);
    let end = if (o.dx_max - y[0].abs()).abs() < 1e-9 {
        FamilyEnd::Box { coordinate: 0 }
    } else if (o.dy_max - y[1].abs()).abs() < 1e-9 {
        FamilyEnd::Box { coordinate: 1 }
    } else {
        FamilyEnd::Contact
    };
    (y, end)
}

/// One accepted step from `x` with step `h`, or `None` below [`MIN_STEP`]. Near
/// contact the step is at most max(gap/2, [`CONTACT_STEP`]), so that no contact region
/// wider than that is stepped over.
fn step<F: SearchField>(field: &F, o: &SearchOptions, x: &Node, h: &mut f64) -> Option<Node> {
    *h = h.min((0.5 * field.gap(&x.q)).max(CONTACT_STEP));
    while *h >= MIN_STEP {
        let pred: [f64; 3] = std::array::from_fn(|k| x.q[k] + *h * x.t[k]);
        if let Some(c) = correct(field, &x.q, &x.t, *h, o.tol) {
            let t = tangent(field, &c.y, &x.t);
            let turn = (0..3)
                .map(|k| t[k] * x.t[k])
                .sum::<f64>()
                .clamp(-1.0, 1.0)
                .acos();
            if distance(&c.y, &pred) <= 0.5 * *h && turn <= MAX_TURN {
                let s = x.s + distance(&c.y, &x.q);
                if c.iterations <= 3 {
                    *h = (1.5 * *h).min(o.max_step);
                }
                return Some(Node { q: c.y, t, s });
            }
        }
        *h *= 0.5;
    }
    None
}

/// Walks from `start` along `t0` until an end (see the module).
fn walk<F: SearchField>(
    field: &F,
    o: &SearchOptions,
    start: [f64; 3],
    t0: [f64; 3],
) -> (Vec<Node>, FamilyEnd) {
    let mut nodes = vec![Node {
        q: start,
        t: t0,
        s: 0.0,
    }];
    let mut h = 0.2 * o.max_step;
    while nodes.len() < MAX_POINTS {
        let x = *nodes.last().expect("start");
        let Some(y) = step(field, o, &x, &mut h) else {
            return (nodes, FamilyEnd::StepTooSmall);
        };
        if inside(field, o, &y.q) <= 0.0 {
            let hx = (0..3).map(|k| x.t[k] * (y.q[k] - x.q[k])).sum::<f64>();
            let (q, end) = exit(field, o, &x, hx);
            let t = tangent(field, &q, &x.t);
            nodes.push(Node {
                q,
                t,
                s: x.s + distance(&q, &x.q),
            });
            return (nodes, end);
        }
        if y.s > 3.0 * o.max_step && distance(&y.q, &start) < 1.5 * o.max_step {
            return (nodes, FamilyEnd::Closed);
        }
        nodes.push(y);
        if second_singular(field, &y.q) < RANK_ONE {
            return (nodes, FamilyEnd::BranchPoint);
        }
    }
    (nodes, FamilyEnd::MaxPoints)
}

/// The family through `seed` (a zero with rank-deficient ∂F/∂q), traced both ways
/// and ordered from one end to the other.
pub fn trace<F: SearchField>(field: &F, o: &SearchOptions, seed: [f64; 3]) -> Traced {
    let (_, j) = field.field_and_jacobian(&seed);
    let (_, t) = singular(&j);
    let (fwd, end_f) = walk(field, o, seed, t);
    if end_f == FamilyEnd::Closed {
        let mut nodes = fwd;
        let first = nodes[0];
        let last = *nodes.last().expect("points");
        nodes.push(Node {
            s: last.s + distance(&first.q, &last.q),
            ..first
        });
        return Traced {
            nodes,
            ends: [FamilyEnd::Closed; 2],
        };
    }
    let (back, end_b) = walk(field, o, seed, t.map(|v| -v));
    let total = back.last().map_or(0.0, |n| n.s);
    let mut nodes: Vec<Node> = back
        .iter()
        .rev()
        .map(|n| Node {
            q: n.q,
            t: n.t.map(|v| -v),
            s: total - n.s,
        })
        .collect();
    nodes.extend(fwd.iter().skip(1).map(|n| Node {
        s: total + n.s,
        ..*n
    }));
    Traced {
        nodes,
        ends: [end_b, end_f],
    }
}
