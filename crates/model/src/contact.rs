//! Collision and divergence: the singular events of the swimmer dynamics.
//!
//! The induced velocity is singular at every source and sink, so an integration
//! must stop *before* two swimmers meet. We detect, as zeros of continuous event
//! functions of the state:
//!
//! * **collision**: a charge (source or sink) of one swimmer comes within
//!   `charge_distance` of a charge of another, *or* the two bodies (the segments from
//!   sink to source) come within `body_distance` of each other, which covers bodies
//!   that cross away from their charges. The event function is
//!   `g = min over pairs of min(d_charge − charge_distance, d_body − body_distance)`,
//!   decreasing through zero. Defaults: [`Contact::DEFAULT_CHARGE`] and
//!   [`Contact::DEFAULT_BODY`] body lengths.
//! * **divergence**: the largest centre-to-centre distance in the group exceeds
//!   `radius` while growing (event function `max |x_i − x_j| − radius`, increasing).
//!   Default [`Divergence::DEFAULT_RADIUS`] body lengths.
//!
//! Unequal lengths ([`Contact::gap_of`], [`Contact::check_of`], [`Contact::event_of`]):
//! each body is the segment from its own sink to its own source (ℓᵢ long), the
//! charges are its ends, and the two distances are the same (in units of the
//! reference length), whatever the lengths.
//!
//! The segment distance is the classical closest-point computation between two
//! segments (C. Ericson, *Real-Time Collision Detection*, 2005, §5.1.9).

use std::collections::HashMap;

use nalgebra::SVector;
use rayon::prelude::*;

use crate::dynamics::{Direction, EventFunction};
use crate::error::ModelError;
use crate::hash::CellHash;
use crate::swimmer::{Swimmer, swimmer_at};

/// Distance between the segments [p1, q1] and [p2, q2] (Ericson 2005, §5.1.9).
pub fn segment_distance<const D: usize>(
    p1: &SVector<f64, D>,
    q1: &SVector<f64, D>,
    p2: &SVector<f64, D>,
    q2: &SVector<f64, D>,
) -> f64 {
    let d1 = q1 - p1;
    let d2 = q2 - p2;
    let r = p1 - p2;
    let a = d1.norm_squared();
    let e = d2.norm_squared();
    let f = d2.dot(&r);
    let c = d1.dot(&r);
    let b = d1.dot(&d2);
    let denom = a * e - b * b;
    let mut s = if denom > 1e-14 * a * e {
        ((b * f - c * e) / denom).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let mut t = (b * s + f) / e;
    if t < 0.0 {
        t = 0.0;
        s = (-c / a).clamp(0.0, 1.0);
    } else if t > 1.0 {
        t = 1.0;
        s = ((b - c) / a).clamp(0.0, 1.0);
    }
    ((p1 + d1 * s) - (p2 + d2 * t)).norm()
}

/// From this many swimmers on, [`Contact::gap`] uses a cell list.
pub const CELL_LIST_FROM: usize = 64;

/// Contact distances defining a collision.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Contact {
    /// Minimum allowed distance between charges of different swimmers (body lengths).
    pub charge_distance: f64,
    /// Minimum allowed distance between the bodies (segments) of different swimmers.
    pub body_distance: f64,
}

impl Default for Contact {
    fn default() -> Self {
        Contact {
            charge_distance: Self::DEFAULT_CHARGE,
            body_distance: Self::DEFAULT_BODY,
        }
    }
}

/// The closest approach found by [`Contact::gap`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gap {
    /// The event-function value (negative: in contact).
    pub value: f64,
    /// First swimmer of the closest pair.
    pub i: usize,
    /// Second swimmer of the closest pair.
    pub j: usize,
    /// Whether the limiting distance is charge-to-charge (`"charge"`) or body (`"body"`).
    pub what: &'static str,
    /// The limiting distance itself.
    pub distance: f64,
}

impl Contact {
    /// Default charge-to-charge contact distance, 0.05 body lengths.
    pub const DEFAULT_CHARGE: f64 = 0.05;
    /// Default body-to-body contact distance, 0.01 body lengths.
    pub const DEFAULT_BODY: f64 = 0.01;

    /// Contact distances, both positive and finite.
    pub fn new(charge_distance: f64, body_distance: f64) -> Result<Self, ModelError> {
        for (name, v) in [
            ("charge contact distance", charge_distance),
            ("body contact distance", body_distance),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(ModelError::BadParameter { name, value: v });
            }
        }
        Ok(Contact {
            charge_distance,
            body_distance,
        })
    }

    fn pair_gap<const D: usize>(
        &self,
        (a, ha): (&Swimmer<D>, f64),
        (b, hb): (&Swimmer<D>, f64),
    ) -> (f64, &'static str, f64) {
        let (fa, ba) = (a.centre + a.orientation * ha, a.centre - a.orientation * ha);
        let (fb, bb) = (b.centre + b.orientation * hb, b.centre - b.orientation * hb);
        let dc = [fa - fb, fa - bb, ba - fb, ba - bb]
            .iter()
            .map(|r| r.norm())
            .fold(f64::INFINITY, f64::min);
        let ds = segment_distance(&ba, &fa, &bb, &fb);
        let gc = dc - self.charge_distance;
        let gs = ds - self.body_distance;
        if gc <= gs {
            (gc, "charge", dc)
        } else {
            (gs, "body", ds)
        }
    }

    /// The collision event function over all pairs of a flat state, with the pair
    /// that attains it. From [`CELL_LIST_FROM`] swimmers on, only pairs whose centres
    /// are within the reach 1.5 + (largest contact distance) are examined (a cell list
    /// of that size, O(N)); when no pair is, the value returned is ½, a lower bound of
    /// the gap, which keeps the event's sign.
    pub fn gap<const D: usize>(&self, x: &[f64]) -> Gap {
        self.gap_with::<D>(x, |_| 0.5, 1.0)
    }

    /// [`Contact::gap`] for swimmers of lengths `lengths` (the reach of the cell
    /// list is then ℓ_max + ½ + the largest contact distance).
    pub fn gap_of<const D: usize>(&self, x: &[f64], lengths: &[f64]) -> Gap {
        let longest = lengths.iter().copied().fold(0.0, f64::max);
        self.gap_with::<D>(x, |i| 0.5 * lengths[i], longest)
    }

    fn gap_with<const D: usize>(
        &self,
        x: &[f64],
        half: impl Fn(usize) -> f64 + Sync,
        longest: f64,
    ) -> Gap {
        if x.len() / (2 * D) >= CELL_LIST_FROM {
            return self.gap_cells::<D>(x, half, longest);
        }
        self.gap_all::<D>(x, half)
    }

    fn gap_cells<const D: usize>(
        &self,
        x: &[f64],
        half: impl Fn(usize) -> f64 + Sync,
        longest: f64,
    ) -> Gap {
        let n = x.len() / (2 * D);
        // Centres farther apart than ℓ_max + d + ½ put every charge and body more
        // than d + ½ apart: their gap exceeds ½, the bound returned when no pair is
        // nearer.
        let d = self.charge_distance.max(self.body_distance);
        let reach = longest + 0.5 + d;
        let best = Gap {
            value: 0.5,
            i: 0,
            j: 1,
            what: "none within reach",
            distance: f64::INFINITY,
        };
        let key = |s: &Swimmer<D>| {
            let mut k = [0i64; 3];
            for c in 0..D.min(3) {
                k[c] = (s.centre[c] / reach).floor() as i64;
            }
            k
        };
        // A cell list in sorted form: the swimmers ordered by cell (x, y, z); the
        // cells of one (x, y) column are then one contiguous run, ordered by z, and a
        // small table finds the run of a column.
        let mut sw: Vec<([i64; 3], usize, Swimmer<D>)> = (0..n)
            .into_par_iter()
            .map(|i| {
                let s = swimmer_at::<D>(x, i);
                (key(&s), i, s)
            })
            .collect();
        sw.par_sort_unstable_by_key(|e| (e.0, e.1));
        let mut columns: HashMap<[i64; 2], (usize, usize), CellHash> = HashMap::default();
        let mut s = 0;
        while s < n {
            let c = [sw[s].0[0], sw[s].0[1]];
            let e = s + sw[s..].partition_point(|t| [t.0[0], t.0[1]] == c);
            columns.insert(c, (s, e));
            s = e;
        }
        // In parallel over the swimmers, each pair once (the later one in cell
        // order); ties are broken by (i, j), so the result does not depend on the
        // number of threads.
        let order = |g: &Gap| (g.value, g.i, g.j);
        (0..n)
            .into_par_iter()
            .map(|s| {
                let (k, i, si) = &sw[s];
                let mut best = best;
                for a in -1..=1i64 {
                    for b in -1..=1i64 {
                        let Some(&(lo, hi)) = columns.get(&[k[0] + a, k[1] + b]) else {
                            continue;
                        };
                        let column = &sw[lo..hi];
                        let from = lo + column.partition_point(|t| t.0[2] < k[2] - 1);
                        for t in from.max(s + 1)..hi {
                            let (kt, j, sj) = &sw[t];
                            if kt[2] > k[2] + 1 {
                                break;
                            }
                            if (sj.centre - si.centre).norm() > reach {
                                continue;
                            }
                            let (value, what, distance) =
                                self.pair_gap((si, half(*i)), (sj, half(*j)));
                            let g = Gap {
                                value,
                                i: (*i).min(*j),
                                j: (*i).max(*j),
                                what,
                                distance,
                            };
                            if order(&g) < order(&best) {
                                best = g;
                            }
                        }
                    }
                }
                best
            })
            .reduce(|| best, |p, q| if order(&q) < order(&p) { q } else { p })
    }

    fn gap_all<const D: usize>(&self, x: &[f64], half: impl Fn(usize) -> f64) -> Gap {
        let n = x.len() / (2 * D);
        let mut best = Gap {
            value: f64::INFINITY,
            i: 0,
            j: 0,
            what: "charge",
            distance: f64::INFINITY,
        };
        for i in 0..n {
            let si = swimmer_at::<D>(x, i);
            for j in (i + 1)..n {
                let sj = swimmer_at::<D>(x, j);
                let (value, what, distance) = self.pair_gap((&si, half(i)), (&sj, half(j)));
                if value < best.value {
                    best = Gap {
                        value,
                        i,
                        j,
                        what,
                        distance,
                    };
                }
            }
        }
        best
    }

    /// An error if the swimmers of `x` are in contact (used to reject initial
    /// configurations that overlap).
    pub fn check<const D: usize>(&self, x: &[f64]) -> Result<(), ModelError> {
        self.refuse(self.gap::<D>(x))
    }

    /// [`Contact::check`] for swimmers of lengths `lengths`.
    pub fn check_of<const D: usize>(&self, x: &[f64], lengths: &[f64]) -> Result<(), ModelError> {
        self.refuse(self.gap_of::<D>(x, lengths))
    }

    fn refuse(&self, g: Gap) -> Result<(), ModelError> {
        if g.value <= 0.0 {
            let limit = if g.what == "charge" {
                self.charge_distance
            } else {
                self.body_distance
            };
            return Err(ModelError::Overlap {
                i: g.i,
                j: g.j,
                what: g.what,
                distance: g.distance,
                limit,
            });
        }
        Ok(())
    }

    /// The collision event for states of dimension `D`.
    pub fn event<const D: usize>(self) -> Collision<D> {
        Collision { contact: self }
    }

    /// The collision event of swimmers of lengths `lengths`.
    pub fn event_of<const D: usize>(self, lengths: Vec<f64>) -> UnequalCollision<D> {
        UnequalCollision {
            contact: self,
            lengths,
        }
    }
}

/// Collision event of swimmers of unequal lengths (terminal, decreasing through zero).
#[derive(Clone, Debug)]
pub struct UnequalCollision<const D: usize> {
    /// The contact distances.
    pub contact: Contact,
    /// The swimmers' lengths.
    pub lengths: Vec<f64>,
}

impl<const D: usize> EventFunction for UnequalCollision<D> {
    fn name(&self) -> &str {
        "collision"
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        self.contact.gap_of::<D>(x, &self.lengths).value
    }
    fn direction(&self) -> Direction {
        Direction::Decreasing
    }
}

/// Collision event (terminal, decreasing through zero).
#[derive(Clone, Copy, Debug)]
pub struct Collision<const D: usize> {
    /// The contact distances.
    pub contact: Contact,
}

impl<const D: usize> EventFunction for Collision<D> {
    fn name(&self) -> &str {
        "collision"
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        self.contact.gap::<D>(x).value
    }
    fn direction(&self) -> Direction {
        Direction::Decreasing
    }
}

/// Divergence event (terminal, increasing through zero): the group's largest
/// centre-to-centre distance exceeds `radius`.
#[derive(Clone, Copy, Debug)]
pub struct Divergence<const D: usize> {
    /// Separation radius in body lengths.
    pub radius: f64,
}

impl<const D: usize> Divergence<D> {
    /// Default divergence radius, 20 body lengths.
    pub const DEFAULT_RADIUS: f64 = 20.0;

    /// A divergence event with the given radius (positive, finite).
    pub fn new(radius: f64) -> Result<Self, ModelError> {
        if !(radius.is_finite() && radius > 0.0) {
            return Err(ModelError::BadParameter {
                name: "divergence radius",
                value: radius,
            });
        }
        Ok(Divergence { radius })
    }

    /// Largest centre-to-centre distance of a flat state.
    pub fn diameter(x: &[f64]) -> f64 {
        let n = x.len() / (2 * D);
        let mut m: f64 = 0.0;
        for i in 0..n {
            let ci = swimmer_at::<D>(x, i).centre;
            for j in (i + 1)..n {
                m = m.max((ci - swimmer_at::<D>(x, j).centre).norm());
            }
        }
        m
    }
}

impl<const D: usize> EventFunction for Divergence<D> {
    fn name(&self) -> &str {
        "divergence"
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        Self::diameter(x) - self.radius
    }
    fn direction(&self) -> Direction {
        Direction::Increasing
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    fn v(x: f64, y: f64) -> Vector2<f64> {
        Vector2::new(x, y)
    }

    #[test]
    fn segment_distances_by_hand() {
        // Parallel, offset by 2.
        assert!(
            (segment_distance(&v(0., 0.), &v(1., 0.), &v(0., 2.), &v(1., 2.)) - 2.0).abs() < 1e-15
        );
        // Crossing.
        assert!(segment_distance(&v(-1., 0.), &v(1., 0.), &v(0., -1.), &v(0., 1.)) < 1e-15);
        // Endpoint to interior: (0.5, 1) above the segment [0,1]x{0}.
        assert!(
            (segment_distance(&v(0., 0.), &v(1., 0.), &v(0.5, 1.), &v(0.5, 3.)) - 1.0).abs()
                < 1e-15
        );
        // Collinear, gap 0.5.
        assert!(
            (segment_distance(&v(0., 0.), &v(1., 0.), &v(1.5, 0.), &v(2.5, 0.)) - 0.5).abs()
                < 1e-15
        );
    }
}
