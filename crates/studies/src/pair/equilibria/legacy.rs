//! The list of relative equilibria of the symmetric sets (the form read by
//! `cohesion report`, the demo and the Python package), as before the complete search
//! ([`super::search`]):
//!
//! * The isolated ones by Newton's method from a grid of starting points
//!   (Δx, Δy ∈ [−3, 3] step 0.5, Δθ ∈ (−π, π] step π/6; starts in contact are
//!   skipped), deduplicated; each with the eigenvalues of the Jacobian ∂F/∂q.
//! * The continua, which Newton's method cannot isolate (their Jacobian is singular):
//!   the co-linear in-line family (Δx = 0, Δθ = 0, |Δy| > 1) and the boundary locus
//!   at Δθ = 0 (see [`crate::pair::boundary`]), reported by representatives, with the
//!   branch points of the locus (which lie where the bodies overlap). Each
//!   representative is listed only if |F| vanishes there and ∂F/∂q is singular.

use cohesion_analysis::{Equilibria, NewtonOptions, NewtonStop, newton_report, stability};
use cohesion_model::pair::wrap_angle;
use cohesion_model::{Contact, Jacobian, Kernel, ModelKind, PairModel, PlanarPair};

use crate::error::Result;
use crate::pair::boundary::{BoundaryOptions, compute};

use super::kinds::{Equilibrium, EquilibriumKind};

fn describe<P: PairModel + Jacobian>(
    pair: &P,
    kind: EquilibriumKind,
    q: [f64; 3],
    isolated: bool,
    note: &str,
) -> Result<Equilibrium> {
    let v = pair.field(&q);
    let mut flat = vec![0.0; 9];
    pair.jacobian(0.0, &q, &mut flat);
    let st = stability(&flat, 3, 1e-9)?;
    let overlapping = pair.gap(&Contact::new(1e-9, 1e-9)?, &q) <= 0.0;
    Ok(Equilibrium {
        kind,
        state: q,
        eigenvalues: st.eigenvalues,
        stability: st.class,
        zero_eigenvalues: st.zero,
        isolated,
        overlapping,
        residual: v.iter().map(|c| c * c).sum::<f64>().sqrt(),
        note: note.to_string(),
    })
}

/// The starting points of [`isolated`]: Δx, Δy ∈ [−3, 3] step 0.5, Δθ ∈ (−π, π]
/// step π/6.
fn start_grid() -> impl Iterator<Item = [f64; 3]> {
    (0..=12).flat_map(|i| {
        (0..=12).flat_map(move |j| {
            (0..12).map(move |k| {
                [
                    -3.0 + 0.5 * i as f64,
                    -3.0 + 0.5 * j as f64,
                    -std::f64::consts::PI + (k as f64 + 1.0) * std::f64::consts::PI / 6.0,
                ]
            })
        })
    })
}

/// Isolated equilibria found by Newton's method from the start grid, sorted by Δy
/// then Δx.
pub fn isolated<P: PairModel + Jacobian>(pair: P) -> Result<Vec<[f64; 3]>> {
    let problem = Equilibria(pair);
    let contact = Contact::default();
    let mut found: Vec<[f64; 3]> = Vec::new();
    let opts = NewtonOptions {
        max_iter: 60,
        ..NewtonOptions::default()
    };
    for q0 in start_grid() {
        if pair.gap(&contact, &q0) <= 0.0 {
            continue;
        }
        let Ok(r) = newton_report(&problem, &q0, opts) else {
            continue;
        };
        if r.stop != NewtonStop::Converged && r.stop != NewtonStop::StepConverged {
            continue;
        }
        let q = [r.x[0], r.x[1], wrap_angle(r.x[2])];
        if !q.iter().all(|v| v.is_finite()) || q[0].abs() > 50.0 || q[1].abs() > 50.0 {
            continue;
        }
        // Isolated: non-singular Jacobian (members of the continua are not).
        let mut flat = [0.0; 9];
        pair.jacobian(0.0, &q, &mut flat);
        let jac: [[f64; 3]; 3] = std::array::from_fn(|r| std::array::from_fn(|c| flat[r + 3 * c]));
        if det3(&jac).abs() < 1e-8 {
            continue;
        }
        let d = |a: &[f64; 3]| {
            (a[0] - q[0]).abs() + (a[1] - q[1]).abs() + wrap_angle(a[2] - q[2]).abs()
        };
        if !found.iter().any(|a| d(a) < 1e-7) {
            found.push(q);
        }
    }
    found.sort_by(|a, b| a[1].total_cmp(&b[1]).then(a[0].total_cmp(&b[0])));
    Ok(found)
}

fn det3(j: &[[f64; 3]; 3]) -> f64 {
    j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1])
        - j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0])
        + j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0])
}

/// Every relative equilibrium found for the source–sink pair with kernel `K`.
pub fn find<K: Kernel>(model: ModelKind) -> Result<Vec<Equilibrium>> {
    find_pair(model, PlanarPair::<K>::new())
}

/// Every relative equilibrium found for a run-time model choice.
///
/// ```
/// use cohesion_model::ModelKind;
/// use cohesion_studies::pair::equilibria::equilibria;
/// // The 2D model's facing swimmers balance at Δy = √2 (paper, §III.A).
/// let eq = equilibria(ModelKind::TwoD)?;
/// let facing = eq.iter().find(|e| e.kind == "facing").unwrap();
/// assert!((facing.state[1] - 2f64.sqrt()).abs() < 1e-12);
/// # Ok::<(), cohesion_studies::StudyError>(())
/// ```
pub fn equilibria(model: ModelKind) -> Result<Vec<Equilibrium>> {
    crate::with_pair!(model, pair => find_pair(model, pair))
}

/// |F| at most this at a listed member of a continuum ([`member`]).
pub const MEMBER_RESIDUAL: f64 = 1e-9;

/// A candidate member of a continuum of equilibria, described ([`describe`]) and
/// listed only if it is one: |F| ≤ [`MEMBER_RESIDUAL`] and ∂F/∂q has a zero
/// eigenvalue (the family's tangent). `None` otherwise.
pub fn member<P: PairModel + Jacobian>(
    pair: &P,
    kind: EquilibriumKind,
    q: [f64; 3],
    note: &str,
) -> Result<Option<Equilibrium>> {
    let e = describe(pair, kind, q, false, note)?;
    Ok((e.residual <= MEMBER_RESIDUAL && e.zero_eigenvalues >= 1).then_some(e))
}

/// Every relative equilibrium found for a pair model: the isolated ones, two
/// candidate members of the co-linear in-line family (0, ±2, 0) (paper §III.B: the
/// co-linear, aligned swimmers with |Δy| > 1 "move at equal steady speeds", a locus
/// of relative equilibria), and representatives of the Δθ = 0 locus (its branch
/// points, axis crossings and one member per branch at |Δy| ≥ 2, from
/// [`crate::pair::boundary`] up to |Δy| = 5). The members of continua are listed only
/// where the field vanishes and its Jacobian is singular there ([`member`]): a
/// model whose in-line states are not equilibria lists none.
pub fn find_pair<P: PairModel + Jacobian>(model: ModelKind, pair: P) -> Result<Vec<Equilibrium>> {
    use EquilibriumKind as K;
    let mut out = Vec::new();
    for q in isolated(pair)? {
        let colinear_opposed =
            q[0].abs() < 1e-9 && (q[2].abs() - std::f64::consts::PI).abs() < 1e-9;
        let kind = match (colinear_opposed, q[1] > 0.0) {
            (true, true) => K::Facing,
            (true, false) => K::FacingAway,
            _ => K::Other,
        };
        out.push(describe(
            &pair,
            kind,
            q,
            true,
            "Newton from the start grid",
        )?);
    }
    for dy in [2.0, -2.0] {
        out.extend(member(
            &pair,
            K::Inline,
            [0.0, dy, 0.0],
            "member of the co-linear family Δx = 0, Δθ = 0, |Δy| > 1 (|F| and ∂F/∂q checked)",
        )?);
    }
    let b = compute(
        model,
        pair,
        &BoundaryOptions {
            max_separation: 5.0,
        },
    )?;
    for bp in &b.branch_points {
        out.extend(member(
            &pair,
            K::BoundaryBranchPoint,
            [bp[0], bp[1], 0.0],
            "where the Δθ = 0 locus crosses the co-linear line",
        )?);
    }
    for c in &b.axis_crossings {
        out.extend(member(
            &pair,
            K::BoundaryAxisCrossing,
            [c[0], c[1], 0.0],
            "where the Δθ = 0 locus crosses the side-by-side axis Δy = 0",
        )?);
    }
    for br in &b.branches {
        if let Some(p) = br.points.iter().find(|p| p.dy.abs() >= 2.0) {
            out.extend(member(
                &pair,
                K::Boundary,
                [p.dx, p.dy, 0.0],
                &format!("member of the Δθ = 0 locus, branch {}", br.name),
            )?);
        }
    }
    Ok(out)
}
