//! The state space of a pair (paper Fig. 11b): relative periodic orbits of a family,
//! the Δθ = 0 locus of relative equilibria and a heteroclinic connection between two
//! of its points, in (Δx, Δy, Δθ).
//!
//! The orbits are members of the family through [`StateSpaceOptions::from`]
//! ([`crate::orbit::family_pair`], every [`StateSpaceOptions::stride`]-th member with
//! its sampled path); the study adds the locus (branches I and II up to |Δy| = 3,
//! |Δx| < 5) and the first connection from the source at Δy. [`state_space_pair`]
//! takes the orbits as an input instead.

use cohesion_model::{Jacobian, ModelKind, PairModel};

use crate::error::{Result, at_least, positive};
use crate::orbit::{FamilyOptions, family_pair, orbit_points_pair};
use crate::pair::boundary::{BoundaryOptions, compute};
use crate::pair::heteroclinic::{Connection, ConnectionOutcome, connections};

/// Options of the state-space study.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StateSpaceOptions {
    /// Δy of the source of the heteroclinic connection drawn.
    pub dy: f64,
    /// Starting guess of the orbit family; `None`: [`StateSpaceOptions::default_from`].
    pub from: Option<[f64; 3]>,
    /// About how many members of the family to draw (at least 1).
    pub orbits: usize,
}

impl Default for StateSpaceOptions {
    fn default() -> Self {
        StateSpaceOptions {
            dy: 1.0,
            from: None,
            orbits: 6,
        }
    }
}

impl StateSpaceOptions {
    /// Checks the options.
    pub fn validate(&self) -> Result<()> {
        positive("dy", self.dy)?;
        at_least("orbits", self.orbits, 1)?;
        Ok(())
    }

    /// The default start of the family: the Fig. 8c braid (1, 1, 0) for swimmers, the
    /// oscillation (2, 0.3, 0) for rings.
    pub fn default_from(model: ModelKind) -> [f64; 3] {
        if model == ModelKind::Ring {
            [2.0, 0.3, 0.0]
        } else {
            [1.0, 1.0, 0.0]
        }
    }

    /// The stride through a family of `members` orbits that draws about
    /// [`StateSpaceOptions::orbits`] of them (members 0, k, 2k, …).
    pub fn stride(&self, members: usize) -> usize {
        members.div_ceil(self.orbits.max(1)).max(1)
    }
}

/// One relative periodic orbit drawn.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct OrbitCurve {
    /// Its initial state (Δx, Δy, Δθ).
    pub state: [f64; 3],
    /// Its period.
    pub period: f64,
    /// Samples of one period, (Δx, Δy, Δθ).
    pub points: Vec<[f64; 3]>,
}

/// One branch of the locus drawn.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LocusCurve {
    /// The branch's quadrant ("I" or "II").
    pub branch: String,
    /// Its points (Δx, Δy, 0) with |Δx| < 5.
    pub points: Vec<[f64; 3]>,
}

/// The state space of Fig. 11b.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StateSpace {
    /// Model.
    pub model: ModelKind,
    /// The orbits drawn.
    pub orbits: Vec<OrbitCurve>,
    /// Branches I and II of the Δθ = 0 locus.
    pub locus: Vec<LocusCurve>,
    /// The first branch from the source at Δy that connects, if any.
    pub connection: Option<Connection>,
}

/// The state space of `pair` around the given `orbits`.
pub fn state_space_pair<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    orbits: Vec<OrbitCurve>,
    options: &StateSpaceOptions,
) -> Result<StateSpace> {
    options.validate()?;
    let (_, conns) = connections(model, pair, options.dy, None)?;
    let b = compute(
        model,
        pair,
        &BoundaryOptions {
            max_separation: 3.0,
        },
    )?;
    let locus = b
        .branches
        .iter()
        .filter(|br| br.name == "I" || br.name == "II")
        .map(|br| LocusCurve {
            branch: br.name.clone(),
            points: br
                .points
                .iter()
                .filter(|p| p.dx.abs() < 5.0)
                .map(|p| [p.dx, p.dy, 0.0])
                .collect(),
        })
        .collect();
    Ok(StateSpace {
        model,
        orbits,
        locus,
        connection: conns
            .into_iter()
            .find(|c| c.outcome == ConnectionOutcome::Connection),
    })
}

/// The family drawn: 40 members, step 0.03 along the fixed set, half periods up to
/// 200, rtol 1e-10 (coarser than `orbit-family`'s defaults: the figure needs paths,
/// not multipliers).
pub const FAMILY: FamilyOptions = FamilyOptions {
    points: 40,
    step: 0.03,
    max_half_period: 200.0,
    rtol: 1e-10,
    multipliers: false,
};

/// The state space of `pair` around the family through `options.from`.
pub fn state_space_with_family<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    options: &StateSpaceOptions,
) -> Result<StateSpace> {
    options.validate()?;
    let from = options
        .from
        .unwrap_or_else(|| StateSpaceOptions::default_from(model));
    let members = family_pair(model, pair, from, &FAMILY)?.members;
    let orbits = members
        .iter()
        .step_by(options.stride(members.len()))
        .map(|m| {
            Ok(OrbitCurve {
                state: m.state,
                period: m.period,
                points: orbit_points_pair(pair, m.state, m.period)?,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    state_space_pair(model, pair, orbits, options)
}

/// [`state_space_with_family`] for a run-time model choice.
pub fn state_space(model: ModelKind, options: &StateSpaceOptions) -> Result<StateSpace> {
    crate::with_pair!(model, pair => state_space_with_family(model, pair, options))
}
