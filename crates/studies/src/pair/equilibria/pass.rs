//! One pass of the complete search on one seed grid (see the parent module): the
//! multi-start deflated Newton of [`super::roots`], the families it reached traced
//! (later points within `absorb_tol` of a traced family absorbed), the roots with
//! their spectra, the families with their stability along them.

use cohesion_model::pair::wrap_angle;

use crate::error::Result;

use super::changes::changes;
use super::crossings::near;
use super::field::{SearchField, norm, singular};
use super::options::{SearchOptions, seed_grid};
use super::roots::multistart;
use super::spectrum::spectrum;
use super::trace::{Traced, trace};
use super::types::{Coverage, Family, FamilyPoint, Root};

/// Orders roots by Δθ, then Δy, then Δx.
pub fn sort(roots: &mut [Root]) {
    roots.sort_by(|a, b| {
        let (p, q) = (a.state, b.state);
        p[2].total_cmp(&q[2])
            .then(p[1].total_cmp(&q[1]))
            .then(p[0].total_cmp(&q[0]))
    });
}

/// One pass of the search on one seed grid (crossings not yet computed).
pub struct Pass {
    /// The isolated roots, ordered by Δθ, Δy, Δx.
    pub roots: Vec<Root>,
    /// The families traced.
    pub families: Vec<Family>,
    /// The counts.
    pub coverage: Coverage,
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

/// One pass: the multi-start on the grid of `seeds`, families traced and absorbed,
/// stability along them.
pub fn pass<F: SearchField>(field: &F, o: &SearchOptions, seeds: [usize; 3]) -> Result<Pass> {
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
    sort(&mut roots);
    let families = traced
        .into_iter()
        .enumerate()
        .map(|(id, t)| family(field, o, id, t))
        .collect::<Result<Vec<_>>>()?;
    let mut coverage = found.coverage;
    coverage.seeds = seeds;
    Ok(Pass {
        roots,
        families,
        coverage,
    })
}
