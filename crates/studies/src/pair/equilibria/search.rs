//! The complete search for the zeros of F in a box (see the parent module): one pass
//! ([`super::pass`]) on the seed grid, then the refinement: the pass repeated on the
//! grid refined by 2 per axis, its new roots and families added, until a refinement
//! finds nothing new (the search is then complete at that refinement), or
//! `max_refinements` levels or the budget of Newton iterations
//! ([`MAX_NEWTON_ITERATIONS`]) are reached (it is then not shown complete, and says
//! so). This is a deterministic form of the stopping rules of multi-start methods
//! (Boender & Rinnooy Kan, "Bayesian stopping rules for multistart global
//! optimization methods", Math. Program. 37, 1987: stop when more starts find no new
//! solution), with a grid of halved spacing in place of more random starts; it is
//! evidence of completeness, not a proof (a basin thinner than the last spacing can
//! be missed by every level).

use cohesion_model::{
    Jacobian, Kernel2d, Kernel3d, ModelKind, PairModel, PairParameters, PlanarPair,
};

use crate::error::{Result, StudyError};

use super::crossings::{crossings, near};
use super::field::{PairField, SearchField, distance};
use super::options::{MAX_NEWTON_ITERATIONS, SearchOptions, cost, refined};
use super::pass::{Pass, pass, sort};
use super::types::{Refinement, Search};

/// Roots of a refined pass farther than this from every root found before are new.
pub const SAME_ROOT: f64 = 1e-6;

/// Adds to `acc` the roots and families of `fine` it does not have; their counts.
fn absorb(acc: &mut Pass, fine: Pass, o: &SearchOptions) -> (usize, usize) {
    let new_roots: Vec<_> = fine
        .roots
        .into_iter()
        .filter(|r| {
            acc.roots
                .iter()
                .all(|s| distance(&r.state, &s.state) > SAME_ROOT)
        })
        .collect();
    let old: Vec<Vec<[f64; 3]>> = acc
        .families
        .iter()
        .map(|f| f.points.iter().map(|p| p.state).collect())
        .collect();
    let new_families: Vec<_> = fine
        .families
        .into_iter()
        .filter(|f| {
            let mid = f.points[f.points.len() / 2].state;
            !old.iter().any(|s| near(s, &mid, o.absorb_tol))
        })
        .collect();
    let counts = (new_roots.len(), new_families.len());
    acc.roots.extend(new_roots);
    acc.families.extend(new_families);
    counts
}

fn grid(s: [usize; 3]) -> String {
    format!("{} × {} × {}", s[0], s[1], s[2])
}

/// Every zero of `field` found in the box of `o` (see the module).
pub fn search<F: SearchField>(field: &F, o: &SearchOptions) -> Result<Search> {
    o.validate()?;
    let mut acc = pass(field, o, o.seeds)?;
    let first = acc.coverage.clone();
    let (mut levels, mut seeds, mut spent) = (Vec::<Refinement>::new(), o.seeds, cost(o, o.seeds));
    let mut complete = false;
    let verdict = loop {
        if !o.refine {
            break "not checked: no refinement was run (--no-refine)".to_string();
        }
        let next = refined(seeds);
        let still = |l: &Refinement| {
            format!(
                "not shown complete: the refinement to seeds {} still found {} new roots and {} new families",
                grid(l.coverage.seeds),
                l.new_roots,
                l.new_families
            )
        };
        if let Some(last) = levels.last() {
            if levels.len() >= o.max_refinements {
                break format!(
                    "{}, and max_refinements = {} was reached",
                    still(last),
                    o.max_refinements
                );
            }
            if spent + cost(o, next) > MAX_NEWTON_ITERATIONS {
                break format!(
                    "{}, and the next refinement (seeds {}) would pass the budget of {MAX_NEWTON_ITERATIONS} Newton iterations",
                    still(last),
                    grid(next)
                );
            }
        }
        let fine = pass(field, o, next)?;
        spent += cost(o, next);
        let coverage = fine.coverage.clone();
        let (new_roots, new_families) = absorb(&mut acc, fine, o);
        levels.push(Refinement {
            coverage,
            new_roots,
            new_families,
        });
        seeds = next;
        if new_roots + new_families == 0 {
            complete = true;
            break format!(
                "complete at the stated refinement: the search on the seed grid {} (the last grid refined by 2 per axis) found no new root or family",
                grid(next)
            );
        }
    };
    sort(&mut acc.roots);
    acc.families
        .iter_mut()
        .enumerate()
        .for_each(|(k, f)| f.index = k);
    let crossings = crossings(&mut acc.families, &acc.roots, o.absorb_tol);
    Ok(Search {
        options: o.clone(),
        deflation: format!(
            "M(q) = Π_r (1/|q − r|^{} + {}) over the isolated roots found before each batch of {} starts, each start first run on F itself (undeflated)",
            o.deflation[0],
            o.deflation[1],
            super::roots::BATCH
        ),
        roots: acc.roots,
        families: acc.families,
        crossings,
        coverage: first,
        refinement: levels.last().cloned(),
        refinements: levels,
        complete,
        verdict,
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
