//! The cohesion boundary: the locus of relative equilibria at Δθ = 0 (paper eqs.
//! 13–14, Figs. 9 and 13), by pseudo-arclength continuation of
//! G(Δx, Δy) = F_θ(Δx, Δy, 0) (see `cohesion_model::locus` for why this is well
//! posed; `cohesion_analysis::continuation` for the method, Keller 1977).
//!
//! 1. The co-linear line Δx = 0 is itself a curve of zeros of G. The boundary curve
//!    crosses it where ∂G/∂Δx changes sign: branch points (0, ±y*) (the source–sink
//!    models), located by Brent's method on a grid of Δy.
//! 2. At each branch point the algebraic bifurcation equation gives the boundary's
//!    tangent (branch switching); the boundary is continued both ways from there, one
//!    branch per quadrant, until |Δy| reaches the maximum separation (so the
//!    separation is at least that), located exactly on the bound. Where the curve
//!    crosses the side-by-side axis Δy = 0 instead (the rings: G changes sign there),
//!    it is continued from the crossing.
//! 3. Along every branch the eigenvalues of the 3 × 3 Jacobian of F are computed
//!    (one is zero along the locus; reversibility pairs the other two as ±λ).

use cohesion_analysis::{
    ContinuationOptions, SpecialKind, branch_directions, continue_curve, stability,
};
use cohesion_model::{AlignedEquilibria, Jacobian, Map, ModelKind, PairModel};

use crate::error::{Result, StudyError};
use seeds::{axis_grid, quadrant, roots, traced};

pub mod edge;
mod seeds;
mod types;

pub use types::{
    Boundary, BoundaryOptions, Branch, LocusPoint, StartKind, asymptotic_slope, slope_source,
};

/// A seed of the continuation: what it is, where, the tangent, and the offset of the
/// first point along it.
type Seed = (StartKind, [f64; 2], [f64; 2], f64);

/// The seeds with the branch points and axis crossings they come from.
struct Seeds {
    branch_points: Vec<[f64; 2]>,
    axis_crossings: Vec<[f64; 2]>,
    seeds: Vec<Seed>,
}

/// The seeds on the two symmetry axes (see [`compute`]).
fn seeds<P: PairModel + Jacobian>(
    map: &AlignedEquilibria<P>,
    max_separation: f64,
) -> Result<Seeds> {
    let g = |x: f64, y: f64| {
        let mut v = [0.0];
        map.eval(&[x, y], &mut v);
        v[0]
    };
    let dg = |x: f64, y: f64| {
        let mut j = [0.0; 2];
        map.jacobian(&[x, y], &mut j);
        j
    };
    let grid = axis_grid(max_separation.min(10.0));
    let branch_points: Vec<[f64; 2]> = roots(|y| dg(0.0, y)[0], &grid)
        .into_iter()
        .map(|y| [0.0, y])
        .collect();
    let axis_crossings: Vec<[f64; 2]> = roots(|x| g(x, 0.0), &grid)
        .into_iter()
        .filter(|x| x.abs() > 1e-9)
        .map(|x| [x, 0.0])
        .collect();
    let mut seeds = Vec::new();
    for bp in &branch_points {
        // At a branch point the algebraic bifurcation equation gives the tangent of
        // the boundary curve (the other direction is the line itself).
        let dirs = branch_directions(map, bp)?;
        let across = dirs
            .iter()
            .max_by(|a, b| a[0].abs().total_cmp(&b[0].abs()))
            .ok_or_else(|| StudyError::failed("branch switching", "no direction"))?;
        seeds.push((StartKind::BranchPoint, *bp, [across[0], across[1]], 1e-3));
    }
    for c in &axis_crossings {
        let j = dg(c[0], c[1]);
        let n = j[0].hypot(j[1]);
        seeds.push((StartKind::AxisCrossing, *c, [-j[1] / n, j[0] / n], 0.0));
    }
    Ok(Seeds {
        branch_points,
        axis_crossings,
        seeds,
    })
}

/// Continues the locus from `seed` in the direction `v` (one branch).
fn trace<P: PairModel + Jacobian>(
    map: &AlignedEquilibria<P>,
    pair: &P,
    seed: &Seed,
    v: [f64; 2],
    max_separation: f64,
) -> Result<Branch> {
    let (kind, start, _, delta) = *seed;
    let x0 = [start[0] + delta * v[0], start[1] + delta * v[1]];
    let opts = ContinuationOptions {
        step: 0.005,
        max_step: 2.0,
        max_turn: 0.15,
        lower: vec![-4.0 * max_separation, -max_separation],
        upper: vec![4.0 * max_separation, max_separation],
        branch_points: true,
        ..Default::default()
    };
    let curve = continue_curve(map, &x0, &v, &opts)
        .map_err(|e| StudyError::failed("continuing the boundary", e))?;
    let point = |dx: f64, dy: f64, arclength: f64| -> Result<LocusPoint> {
        let mut flat = [0.0; 9];
        pair.jacobian(0.0, &[dx, dy, 0.0], &mut flat);
        let st = stability(&flat, 3, 1e-9)?;
        Ok(LocusPoint {
            dx,
            dy,
            arclength,
            eigenvalues: st.eigenvalues,
            stability: st.class,
        })
    };
    let mut points = Vec::with_capacity(curve.points.len() + 1);
    if delta > 0.0 {
        points.push(point(start[0], start[1], 0.0)?);
    }
    for p in &curve.points {
        points.push(point(p.x[0], p.x[1], p.s + delta)?);
    }
    let last = points
        .last()
        .ok_or_else(|| StudyError::failed("continuing the boundary", "no point"))?;
    Ok(Branch {
        name: quadrant(last.dx, last.dy).to_string(),
        start,
        start_kind: kind,
        end_slope: last.dy.abs() / last.dx.abs(),
        end_separation: last.dx.hypot(last.dy),
        special: curve
            .special
            .iter()
            .filter(|s| !matches!(s.kind, SpecialKind::Boundary { .. }))
            .map(|s| [s.x[0], s.x[1]])
            .collect(),
        stop: curve.stop,
        points,
    })
}

/// Computes the locus of `pair` up to |Δy| = `max_separation`.
///
/// The seeds are found on the two symmetry axes. On the co-linear line Δx = 0, G
/// vanishes identically (in-line equilibria) and the boundary curve crosses it where
/// ∂G/∂Δx changes sign: branch points (the source–sink models). On the side-by-side
/// axis Δy = 0 the boundary curve crosses where G changes sign (the rings). Each
/// seed's curve is continued both ways to the box |Δy| ≤ `max_separation`,
/// |Δx| ≤ 4 `max_separation`; a seed that lies on an already traced branch is skipped.
pub fn compute<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    options: &BoundaryOptions,
) -> Result<Boundary> {
    options.validate()?;
    let max_separation = options.max_separation;
    let map = AlignedEquilibria::new(pair);
    let Seeds {
        branch_points,
        axis_crossings,
        seeds,
    } = seeds(&map, max_separation)?;
    let mut branches: Vec<Branch> = Vec::new();
    for seed in &seeds {
        if seed.0 == StartKind::AxisCrossing && traced(&branches, seed.1) {
            continue;
        }
        for s in [1.0, -1.0] {
            let v = [s * seed.2[0], s * seed.2[1]];
            branches.push(trace(&map, &pair, seed, v, max_separation)?);
        }
    }
    if branches.is_empty() {
        return Err(StudyError::failed(
            "boundary",
            format!(
                "no branch of the Δθ = 0 locus found for the {model} model: no branch point on Δx = 0 and no crossing of Δy = 0 within |Δx|, |Δy| ≤ {}",
                max_separation.min(10.0)
            ),
        ));
    }
    branches.sort_by_key(|b| ["I", "II", "III", "IV"].iter().position(|q| *q == b.name));
    Ok(Boundary {
        model,
        branch_points,
        axis_crossings,
        branches,
        paper_slope: asymptotic_slope(model),
    })
}

/// The locus for a run-time model choice.
///
/// ```
/// use cohesion_model::ModelKind;
/// use cohesion_studies::pair::{BoundaryOptions, boundary::boundary};
/// // Far from the swimmers the 2D locus has the slope |Δy|/|Δx| → 1/√3 (paper, §III.C).
/// let b = boundary(ModelKind::TwoD, &BoundaryOptions::default())?;
/// assert!((b.branches[0].end_slope - 1.0 / 3f64.sqrt()).abs() < 1e-3);
/// # Ok::<(), cohesion_studies::StudyError>(())
/// ```
pub fn boundary(model: ModelKind, options: &BoundaryOptions) -> Result<Boundary> {
    crate::with_pair!(model, pair => compute(model, pair, options))
}
