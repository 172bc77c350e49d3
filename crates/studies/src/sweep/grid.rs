//! The points of a sweep: planar grids (Δx, Δy, Δθ) and slices of the non-planar
//! phase space in the paper's parameters (§III.D).
//!
//! Order of the points (their indices in files): Δθ outermost, then Δx, then Δy,
//! for planar grids; the first varied parameter outer, the second inner, for
//! non-planar slices.

use super::axis::{Axis, describe, product};
use super::engine::SweepItem;
use crate::Budget;
use crate::classify::{Classification, NonPlanarClassification, PaperParameters};
use crate::error::{Result, StudyError, at_least, finite};

/// The memory a sweep holds per point of type `P` with results `R`: an upper
/// estimate, counting the point, its result item twice (the engine gathers the
/// results before returning them in order), the heap of a result (its reason and
/// crossing times, ~256 bytes), the index lists and the symmetry orbits of a planar
/// sweep (a hash of the points while they are grouped, then a representative per
/// point: 96 bytes).
pub fn bytes_per_point<P, R>() -> u128 {
    (std::mem::size_of::<P>() + 2 * std::mem::size_of::<SweepItem<P, R>>() + 256 + 32 + 96) as u128
}

/// The number of points of a planar grid of `dtheta` slices of `dx` × `dy`, checked
/// for overflow ([`product`]) and against `budget` (at [`bytes_per_point`]); both
/// errors name the option `grid`. Call it before building the Δθ values or the
/// points.
pub fn planar_size(dx: &Axis, dy: &Axis, dtheta: usize, budget: &Budget) -> Result<usize> {
    let (names, sizes) = (["dx", "dy", "dtheta"], [dx.count, dy.count, dtheta]);
    let n = product("grid", &names, &sizes)?;
    let each = bytes_per_point::<[f64; 3], Classification>();
    budget.check("grid", describe(&names, &sizes), n as u128, each)?;
    Ok(n)
}

/// A planar grid: the Δx and Δy axes at each of the Δθ values (radians).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PlanarGrid {
    /// Δx axis.
    pub dx: Axis,
    /// Δy axis.
    pub dy: Axis,
    /// The Δθ values, radians (the slices of the diagram).
    pub dtheta: Vec<f64>,
}

impl PlanarGrid {
    /// Checks the axes, the Δθ values and the size of the grid; returns the number
    /// of points.
    pub fn validate(&self) -> Result<usize> {
        self.validate_within(&Budget::UNLIMITED)
    }

    /// [`PlanarGrid::validate`], with the memory of the sweep checked against
    /// `budget` ([`planar_size`]).
    pub fn validate_within(&self, budget: &Budget) -> Result<usize> {
        self.dx.validate("dx")?;
        self.dy.validate("dy")?;
        at_least("dtheta", self.dtheta.len(), 1)?;
        for &t in &self.dtheta {
            finite("dtheta", t)?;
        }
        planar_size(&self.dx, &self.dy, self.dtheta.len(), budget)
    }

    /// The points [Δx, Δy, Δθ]: Δθ outermost, then Δx, then Δy.
    pub fn points(&self) -> Result<Vec<[f64; 3]>> {
        self.points_within(&Budget::UNLIMITED)
    }

    /// [`PlanarGrid::points`] if the sweep of the grid fits in `budget`.
    pub fn points_within(&self, budget: &Budget) -> Result<Vec<[f64; 3]>> {
        let mut v = Vec::with_capacity(self.validate_within(budget)?);
        let (xs, ys) = (self.dx.values(), self.dy.values());
        for &t in &self.dtheta {
            for &x in &xs {
                for &y in &ys {
                    v.push([x, y, t]);
                }
            }
        }
        Ok(v)
    }
}

/// The Δθ slices kπ/n, k = 1..n (the appendix figures of the paper).
pub fn dtheta_slices(n: usize) -> Result<Vec<f64>> {
    at_least("dtheta_slices", n, 1)?;
    Ok((1..=n)
        .map(|k| k as f64 * std::f64::consts::PI / n as f64)
        .collect())
}

/// A parameter of a non-planar slice: one value or a grid axis.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SliceParameter {
    /// Held at this value.
    Value(f64),
    /// Varied along this axis.
    Grid(Axis),
}

impl SliceParameter {
    /// The first (or only) value.
    pub fn first(&self) -> f64 {
        match self {
            SliceParameter::Value(v) => *v,
            SliceParameter::Grid(a) => a.value(0),
        }
    }

    /// The values.
    pub fn values(&self) -> Vec<f64> {
        match self {
            SliceParameter::Value(v) => vec![*v],
            SliceParameter::Grid(a) => a.values(),
        }
    }

    fn validate(&self, option: &'static str) -> Result<usize> {
        match self {
            SliceParameter::Value(v) => finite(option, *v).map(|_| 1),
            SliceParameter::Grid(a) => a.validate(option).map(|_| a.count),
        }
    }
}

/// A slice of the non-planar phase space (3D model, paper §III.D convention:
/// swimmer 1 at the origin along +x, swimmer 2's centre at (Δx, Δy, Δz),
/// n₂ = R_z(Δα) R_y(Δβ) n₁): exactly two of Δx, Δy, Δα, Δβ are grids, the others
/// and Δz single values. Angles in degrees, as the paper states them.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NonPlanarSlice {
    /// Δx.
    pub dx: SliceParameter,
    /// Δy.
    pub dy: SliceParameter,
    /// Δz (a single value).
    pub dz: f64,
    /// Δα, degrees.
    pub dalpha_deg: SliceParameter,
    /// Δβ, degrees.
    pub dbeta_deg: SliceParameter,
}

impl NonPlanarSlice {
    /// The names of the four slice parameters, in the order of [`NonPlanarSlice::parameters`].
    pub const NAMES: [&'static str; 4] = ["dx", "dy", "dalpha_deg", "dbeta_deg"];

    /// Δx, Δy, Δα, Δβ.
    pub fn parameters(&self) -> [SliceParameter; 4] {
        [self.dx, self.dy, self.dalpha_deg, self.dbeta_deg]
    }

    /// Checks the parameters; returns the two varied ones (indices into
    /// [`NonPlanarSlice::parameters`]).
    pub fn varied(&self) -> Result<[usize; 2]> {
        self.varied_within(&Budget::UNLIMITED)
    }

    /// [`NonPlanarSlice::varied`], with the memory of the sweep checked against
    /// `budget` (at [`bytes_per_point`]; the error names the option `slice`).
    pub fn varied_within(&self, budget: &Budget) -> Result<[usize; 2]> {
        finite("dz", self.dz)?;
        let params = self.parameters();
        let mut sizes = [1; 4];
        for k in 0..4 {
            sizes[k] = params[k].validate(Self::NAMES[k])?;
        }
        let varied: Vec<usize> = (0..4)
            .filter(|&k| matches!(params[k], SliceParameter::Grid(_)))
            .collect();
        if varied.len() != 2 {
            return Err(StudyError::invalid(
                "slice",
                format!("{} grids", varied.len()),
                "a grid in exactly two of dx, dy, dalpha_deg, dbeta_deg (start:stop:count), the others single values",
            ));
        }
        let n = product("slice", &Self::NAMES, &sizes)?;
        let each = bytes_per_point::<PaperParameters, NonPlanarClassification>();
        budget.check("slice", describe(&Self::NAMES, &sizes), n as u128, each)?;
        Ok([varied[0], varied[1]])
    }

    /// The points: the first varied parameter outer, the second inner.
    pub fn points(&self) -> Result<Vec<PaperParameters>> {
        self.points_within(&Budget::UNLIMITED)
    }

    /// [`NonPlanarSlice::points`] if the sweep of the slice fits in `budget`.
    pub fn points_within(&self, budget: &Budget) -> Result<Vec<PaperParameters>> {
        let [u, v] = self.varied_within(budget)?;
        let params = self.parameters();
        let first = params.map(|p| p.first());
        let (us, vs) = (params[u].values(), params[v].values());
        let mut points = Vec::with_capacity(us.len() * vs.len());
        for &pu in &us {
            for &pv in &vs {
                let mut q = first;
                q[u] = pu;
                q[v] = pv;
                points.push(PaperParameters::from([q[0], q[1], self.dz, q[2], q[3]]));
            }
        }
        Ok(points)
    }
}
