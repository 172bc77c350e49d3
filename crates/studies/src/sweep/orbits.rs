//! Orbits of a sweep's points: each point is computed, or filled from the result of
//! its *representative*, a point whose result determines it exactly (its image under
//! a symmetry of the problem: [`super::symmetry`]); the engine (`run.rs`) groups the
//! points to do by representative.

/// How the points of a sweep map onto the points computed.
pub trait Orbits<R>: Sync {
    /// The point whose result determines that of point `index` (`index` itself:
    /// computed).
    fn representative(&self, index: usize) -> usize;
    /// The result of point `index` from the result of its representative.
    fn fill(&self, index: usize, representative: &R) -> R;
}

/// Every point its own representative: everything computed.
#[derive(Clone, Copy, Debug, Default)]
pub struct Identity;

impl<R: Clone> Orbits<R> for Identity {
    fn representative(&self, index: usize) -> usize {
        index
    }
    fn fill(&self, _: usize, representative: &R) -> R {
        representative.clone()
    }
}

/// The points of one group: `members[range]` are filled from `rep`.
pub(super) struct Group {
    pub rep: usize,
    pub range: std::ops::Range<usize>,
}

/// The members `todo`, sorted by (representative, index), and their groups.
pub(super) fn groups<R>(todo: &[usize], orbits: &dyn Orbits<R>) -> (Vec<usize>, Vec<Group>) {
    let mut pairs: Vec<(usize, usize)> = todo
        .iter()
        .map(|&i| (orbits.representative(i), i))
        .collect();
    pairs.sort_unstable();
    let mut groups: Vec<Group> = Vec::new();
    for (k, &(rep, _)) in pairs.iter().enumerate() {
        match groups.last_mut() {
            Some(g) if g.rep == rep => g.range.end = k + 1,
            _ => groups.push(Group {
                rep,
                range: k..k + 1,
            }),
        }
    }
    (pairs.into_iter().map(|p| p.1).collect(), groups)
}
