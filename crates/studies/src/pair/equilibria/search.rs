//! The complete search for the zeros of F in a box (see the parent module): one pass
//! (multi-start deflated Newton, families traced and absorbed, stability along them,
//! crossings) on the seed grid, and the same pass on the grid refined by 2 per axis
//! as a check.

use cohesion_model::pair::wrap_angle;
use cohesion_model::{
    Jacobian, Kernel2d, Kernel3d, ModelKind, PairModel, PairParameters, PlanarPair,
};

use crate::error::{Result, StudyError};

use super::changes::changes;
use super::crossings::{crossings, near};
use super::field::{PairField, SearchField, distance, norm, singular};
use super::options::{SearchOptions, refined, seed_grid};
use super::roots::multistart;
use super::spectrum::spectrum;
use super::trace::{Traced, trace};
use super::types::{Coverage, Crossing, Family, FamilyPoint, Refinement, Root, Search};

/// Roots of the refined pass farther than this from every root of the first are new.
pub const SAME_ROOT: f64 = 1e-6;

/// One pass of the search on one seed grid.
struct Pass {
    roots: Vec<Root>,
    families: Vec<Family>,
    crossings: Vec<Crossing>,
    coverage: Coverage,
}

fn states(t: &Traced) -> Vec<[f64; 3]> {
    t.nodes.iter().map(|n| n.q).collect()
}

fn root<F: SearchField>(
    field: &F,
    o: &SearchOptions,
    (q, starts): ([f64; 3], usize),
) -> Result<Root> {
    let (f, j) = field.field_and_jacobian(&q);
    let (s, _) = singular(&j);
    Ok(Root {
        state: q,
        spectrum: spectrum(&j, o.neutral_tol)?,
        residual: norm(&f),
        conditioning: s[2] / s[0].max(1.0),
        starts,
    })
}

fn shape(points: &[FamilyPoint]) -> &'static str {
    let all = |f: &dyn Fn(&[f64; 3]) -> bool| points.iter().all(|p| f(&p.state));
    if all(&|q| q[0].abs() < 1e-8 && q[2].abs() < 1e-8) {
        "in-line (Δx = 0, Δθ = 0)"
    } else if all(&|q| q[2].abs() < 1e-8) {
        "aligned (Δθ = 0)"
    } else {
        "general"
    }
}

fn family<F: SearchField>(
    field: &F,
    o: &SearchOptions,
    id: usize,
    (t, absorbed): (Traced, usize),
) -> Result<Family> {
    let mut spectra = Vec::with_capacity(t.nodes.len());
    let mut points = Vec::with_capacity(t.nodes.len());
    for n in &t.nodes {
        let (f, j) = field.field_and_jacobian(&n.q);
        let sp = spectrum(&j, o.neutral_tol)?;
        points.push(FamilyPoint {
            state: [n.q[0], n.q[1], wrap_angle(n.q[2])],
            arclength: n.s,
            spectrum: sp.clone(),
            residual: norm(&f),
        });
        spectra.push(sp);
    }
    Ok(Family {
        index: id,
        changes: changes(field, o, &t.nodes, &spectra),
        length: t.nodes.last().map_or(0.0, |n| n.s),
        ends: t.ends,
        absorbed,
        shape: shape(&points).to_string(),
        points,
    })
}

fn pass<F: SearchField>(field: &F, o: &SearchOptions, seeds: [usize; 3]) -> Result<Pass> {
    let found = multistart(field, &seed_grid(o, seeds), o);
    let mut traced: Vec<(Traced, usize)> = Vec::new();
    let mut polylines: Vec<Vec<[f64; 3]>> = Vec::new();
    for p in &found.family_points {
        match polylines.iter().position(|s| near(s, p, o.absorb_tol)) {
            Some(k) => traced[k].1 += 1,
            None => {
                let t = trace(field, o, *p);
                polylines.push(states(&t));
                traced.push((t, 1));
            }
        }
    }
    let mut roots = found
        .roots
        .iter()
        .map(|r| root(field, o, *r))
        .collect::<Result<Vec<_>>>()?;
    roots.sort_by(|a, b| {
        let (p, q) = (a.state, b.state);
        p[2].total_cmp(&q[2])
            .then(p[1].total_cmp(&q[1]))
            .then(p[0].total_cmp(&q[0]))
    });
    let mut families = traced
        .into_iter()
        .enumerate()
        .map(|(id, t)| family(field, o, id, t))
        .collect::<Result<Vec<_>>>()?;
    let crossings = crossings(&mut families, &roots, o.absorb_tol);
    let mut coverage = found.coverage;
    coverage.seeds = seeds;
    Ok(Pass {
        roots,
        families,
        crossings,
        coverage,
    })
}

/// Every zero of `field` found in the box of `o` (see the parent module).
pub fn search<F: SearchField>(field: &F, o: &SearchOptions) -> Result<Search> {
    o.validate()?;
    let first = pass(field, o, o.seeds)?;
    let refinement = if o.refine {
        let fine = pass(field, o, refined(o.seeds))?;
        let new_roots = fine
            .roots
            .iter()
            .filter(|r| {
                first
                    .roots
                    .iter()
                    .all(|s| distance(&r.state, &s.state) > SAME_ROOT)
            })
            .count();
        let old: Vec<Vec<[f64; 3]>> = first
            .families
            .iter()
            .map(|f| f.points.iter().map(|p| p.state).collect())
            .collect();
        let new_families = fine
            .families
            .iter()
            .filter(|f| {
                let mid = f.points[f.points.len() / 2].state;
                !old.iter().any(|s| near(s, &mid, o.absorb_tol))
            })
            .count();
        Some(Refinement {
            coverage: fine.coverage,
            new_roots,
            new_families,
        })
    } else {
        None
    };
    Ok(Search {
        options: o.clone(),
        deflation: format!(
            "M(q) = Π_r (1/|q − r|^{} + {}) over the isolated roots found before each batch of {} starts",
            o.deflation[0],
            o.deflation[1],
            super::roots::BATCH
        ),
        roots: first.roots,
        families: first.families,
        crossings: first.crossings,
        coverage: first.coverage,
        refinement,
    })
}

/// The search for a pair model (contact: [`cohesion_model::Contact::default`]).
pub fn search_pair<P: PairModel + Jacobian>(pair: P, o: &SearchOptions) -> Result<Search> {
    search(&PairField::new(pair), o)
}

/// The search for the source–sink pair of `model` with swimmer 2's `parameters`.
/// The ring model is not searched (its list is [`super::legacy::equilibria`]).
pub fn search_model(
    model: ModelKind,
    parameters: PairParameters,
    o: &SearchOptions,
) -> Result<Search> {
    match model {
        ModelKind::ThreeD => search_pair(PlanarPair::<Kernel3d>::with_parameters(parameters), o),
        ModelKind::TwoD => search_pair(PlanarPair::<Kernel2d>::with_parameters(parameters), o),
        ModelKind::Ring => Err(StudyError::invalid(
            "model",
            "ring",
            "3d or 2d (the complete search is for source–sink pairs)",
        )),
    }
}
