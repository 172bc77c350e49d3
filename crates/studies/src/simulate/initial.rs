//! Initial configurations: a planar pair (paper §III.A), a non-planar pair (paper
//! §III.D) or a list of N swimmers, packed into the flat state of the integrator
//! (`cohesion_model::pack`: per swimmer its centre, then its orientation).

use cohesion_model::nalgebra::SVector;
use cohesion_model::{
    ModelError, ModelKind, PairParameters, Species, Swimmer, nonplanar_pair, pack, planar_pair,
};

use crate::error::{Result, StudyError};

/// One swimmer as given by a caller (a file, a notebook): centre and orientation
/// (from sink to source), 2 or 3 components each; the orientation is normalised.
/// Optional speed U and length ℓ in units of the reference swimmer (default 1;
/// `docs/model.md`, "Unequal swimmers").
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SwimmerSpec {
    /// Centre position.
    pub centre: Vec<f64>,
    /// Orientation (from sink to source).
    pub orientation: Vec<f64>,
    /// Self-propelled speed U (default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed: Option<f64>,
    /// Length ℓ (default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length: Option<f64>,
}

/// An initial configuration, ready to integrate.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Initial {
    /// Model.
    pub model: ModelKind,
    /// Spatial dimension of the integration (2: planar, 3: space).
    pub dim: usize,
    /// Number of swimmers.
    pub count: usize,
    /// Flat initial state.
    pub x0: Vec<f64>,
    /// The reduced planar state `[dx, dy, dtheta]`, for planar pairs.
    pub reduced: Option<[f64; 3]>,
    /// A one-line description of the configuration.
    pub label: String,
    /// Per-swimmer speed and length, when any swimmer is not the reference one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub species: Option<Vec<Species>>,
}

impl Initial {
    /// A planar pair from reduced coordinates (paper §III.A convention). Rings are
    /// integrated in space (their normals in the plane z = 0).
    pub fn planar(model: ModelKind, q: [f64; 3]) -> Result<Self> {
        let (dim, x0) = if model == ModelKind::Ring {
            (3, pack(&planar_pair::<3>(q)?))
        } else {
            (2, pack(&planar_pair::<2>(q)?))
        };
        Ok(Initial {
            model,
            dim,
            count: 2,
            x0,
            reduced: Some(q),
            species: None,
            label: format!(
                "{model}: Δx = {}, Δy = {}, Δθ = {}",
                q[0],
                q[1],
                six_digits(q[2])
            ),
        })
    }

    /// A non-planar pair (paper §III.D convention, angles in degrees as the paper
    /// states them).
    pub fn nonplanar(model: ModelKind, d: [f64; 3], alpha_deg: f64, beta_deg: f64) -> Result<Self> {
        if model == ModelKind::TwoD {
            return Err(StudyError::invalid(
                "model",
                model,
                "3d or ring: the 2d model is planar, and a non-planar pair (dz, dalpha_deg, dbeta_deg) lives in space",
            ));
        }
        Ok(Initial {
            model,
            dim: 3,
            count: 2,
            x0: pack(&nonplanar_pair(d[0], d[1], d[2], alpha_deg, beta_deg)?),
            reduced: None,
            species: None,
            label: format!(
                "{model}: Δx = {}, Δy = {}, Δz = {}, Δα = {alpha_deg}°, Δβ = {beta_deg}°",
                d[0], d[1], d[2]
            ),
        })
    }

    /// The pair with swimmer 2 of speed ratio u and length ratio λ (`p`; swimmer 1
    /// is the reference, `docs/model.md`, "Unequal swimmers"). Identical ratios leave
    /// the configuration as it is; other ratios need a 3d or 2d pair.
    pub fn with_pair(self, p: PairParameters) -> Result<Self> {
        if p.is_identical() {
            return Ok(self);
        }
        if self.model == ModelKind::Ring || self.count != 2 || self.species.is_some() {
            return Err(StudyError::invalid(
                "pair parameters",
                format!("u = {}, λ = {}", p.speed_ratio, p.length_ratio),
                "a 3d or 2d pair of reference swimmers (the ring model takes no speed or length; an N-swimmer file gives its own)",
            ));
        }
        let other = Species::new(1, p.speed_ratio, p.length_ratio)?;
        let label = format!(
            "{}, u = {}, λ = {}",
            self.label, p.speed_ratio, p.length_ratio
        );
        Ok(Initial {
            species: Some(vec![Species::UNIT, other]),
            label,
            ..self
        })
    }

    /// N swimmers (`swimmers` non-empty, every vector of one length, 2 or 3);
    /// `name` says where they come from (for the label). The 2d model takes planar
    /// swimmers (z components zero if 3 are given); the ring model needs 3.
    pub fn swimmers(model: ModelKind, swimmers: &[SwimmerSpec], name: &str) -> Result<Self> {
        let d = swimmers.first().map_or(0, |s| s.centre.len());
        if !(2..=3).contains(&d) {
            return Err(StudyError::invalid(
                "swimmers",
                format!("{d} components"),
                "2 or 3 components per vector",
            ));
        }
        let dim = match model {
            ModelKind::TwoD => 2,
            ModelKind::Ring if d != 3 => {
                return Err(StudyError::invalid(
                    "swimmers",
                    format!("{d} components"),
                    "3 components per vector: the ring model is three-dimensional",
                ));
            }
            _ => d,
        };
        let mut x0 = Vec::with_capacity(2 * dim * swimmers.len());
        for (i, s) in swimmers.iter().enumerate() {
            if s.centre.len() != d || s.orientation.len() != d {
                return Err(ModelError::WrongLength {
                    name: format!("swimmer {}", i + 1),
                    got: s.centre.len().max(s.orientation.len()),
                    expected: format!("{d} components in its centre and orientation"),
                }
                .into());
            }
            if dim == 2 && d == 3 {
                for (what, v) in [("centre", &s.centre), ("orientation", &s.orientation)] {
                    if v[2] != 0.0 {
                        return Err(ModelError::NotPlanar {
                            model: "2d",
                            name: format!("the {what} of swimmer {}", i + 1),
                            value: v[2],
                        }
                        .into());
                    }
                }
            }
            x0.extend(swimmer_values(i, &s.centre[..dim], &s.orientation[..dim])?);
        }
        let species = species_of(swimmers)?;
        if species.is_some() && model == ModelKind::Ring {
            return Err(StudyError::invalid(
                "swimmers",
                "a speed or length",
                "identical swimmers: the ring model takes no per-swimmer speed or length",
            ));
        }
        Ok(Initial {
            model,
            dim,
            count: swimmers.len(),
            x0,
            reduced: None,
            label: format!("{model}: {} swimmers from {name}", swimmers.len()),
            species,
        })
    }
}

/// The swimmers' speeds and lengths (checked by `Species::new`), `None` when every
/// swimmer is the reference one.
fn species_of(swimmers: &[SwimmerSpec]) -> Result<Option<Vec<Species>>> {
    let species = swimmers
        .iter()
        .enumerate()
        .map(|(i, s)| Species::new(i, s.speed.unwrap_or(1.0), s.length.unwrap_or(1.0)))
        .collect::<std::result::Result<Vec<_>, _>>()?;
    Ok((!species.iter().all(Species::is_unit)).then_some(species))
}

/// Checks and normalises one swimmer given as slices of length 2 or 3.
pub(crate) fn swimmer_values(i: usize, c: &[f64], n: &[f64]) -> Result<Vec<f64>> {
    Ok(match c.len() {
        2 => pack(&[Swimmer::<2>::new(
            i,
            SVector::from_column_slice(c),
            SVector::from_column_slice(n),
        )?]),
        _ => pack(&[Swimmer::<3>::new(
            i,
            SVector::from_column_slice(c),
            SVector::from_column_slice(n),
        )?]),
    })
}

/// `x` rounded to 6 significant digits, in the shortest decimal form of the rounded
/// value (0 → `0`, π/4 → `0.785398`, 1.5 → `1.5`): an angle of a label.
fn six_digits(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{}", if x == 0.0 { 0.0 } else { x });
    }
    let rounded: f64 = format!("{x:.5e}").parse().unwrap_or(x);
    format!("{rounded}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_of_labels_have_six_significant_digits_at_most() {
        assert_eq!(six_digits(0.0), "0");
        assert_eq!(six_digits(-0.0), "0");
        assert_eq!(six_digits(std::f64::consts::FRAC_PI_4), "0.785398");
        assert_eq!(six_digits(-std::f64::consts::FRAC_PI_3), "-1.0472");
        assert_eq!(six_digits(1.5), "1.5");
        assert_eq!(six_digits(1e-7), "0.0000001");
        let q = [0.5, 0.0, 0.0];
        let label = Initial::planar(ModelKind::ThreeD, q).unwrap().label;
        assert_eq!(label, "3d: Δx = 0.5, Δy = 0, Δθ = 0");
    }
}
