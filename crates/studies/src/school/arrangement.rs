//! The initial group of a school: a lattice, a ring, a random ball or a list of
//! swimmers (`cohesion_model::school`), packed into the flat state.

use cohesion_model::nalgebra::SVector;
use cohesion_model::{Contact, ModelError, ModelKind, Swimmer, pack, school};

use crate::error::{Result, StudyError};
use crate::simulate::SwimmerSpec;

/// The smallest centre distance of the random ball (body lengths).
pub const SPHERE_MIN_DISTANCE: f64 = 1.5;

/// Where the swimmers of a school start.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Arrangement {
    /// The planar triangle of `rows` rows, pointing along +y.
    Triangle {
        /// Rows.
        rows: usize,
        /// Lattice spacing.
        spacing: f64,
    },
    /// The planar diamond whose widest row has `rows` swimmers.
    Diamond {
        /// Widest row.
        rows: usize,
        /// Lattice spacing.
        spacing: f64,
    },
    /// `n` swimmers tangent to the circle of `radius` (milling).
    Ring {
        /// Swimmers.
        n: usize,
        /// Radius.
        radius: f64,
    },
    /// The 3D diamond lattice of `layers` layers.
    Octahedron {
        /// Layers.
        layers: usize,
        /// Lattice spacing.
        spacing: f64,
    },
    /// `n` swimmers in a ball of number `density`, centres at least
    /// [`SPHERE_MIN_DISTANCE`] apart, headings +y with `noise` (radians per
    /// transverse component), seeded.
    Sphere {
        /// Swimmers.
        n: usize,
        /// Swimmers per unit volume.
        density: f64,
        /// Alignment noise.
        noise: f64,
        /// Seed.
        seed: u64,
    },
    /// A list of swimmers.
    Swimmers {
        /// The swimmers, in order (swimmer 1 first).
        swimmers: Vec<SwimmerSpec>,
    },
}

impl Arrangement {
    /// The name (`"triangle"`, …, `"swimmers"`).
    pub fn name(&self) -> &'static str {
        match self {
            Arrangement::Triangle { .. } => "triangle",
            Arrangement::Diamond { .. } => "diamond",
            Arrangement::Ring { .. } => "ring",
            Arrangement::Octahedron { .. } => "octahedron",
            Arrangement::Sphere { .. } => "sphere",
            Arrangement::Swimmers { .. } => "swimmers",
        }
    }
}

/// The flat initial state of `arrangement` for `model` (3d: D = 3, 2d: D = 2);
/// checked to have swimmers, none in contact (`Contact::default`).
pub fn initial_group(model: ModelKind, arrangement: &Arrangement) -> Result<Vec<f64>> {
    match model {
        ModelKind::ThreeD => group::<3>(model, arrangement),
        ModelKind::TwoD => group::<2>(model, arrangement),
        ModelKind::Ring => Err(StudyError::invalid(
            "model",
            model,
            "3d or 2d (schools of vortex rings are not available)",
        )),
    }
}

fn group<const D: usize>(model: ModelKind, a: &Arrangement) -> Result<Vec<f64>> {
    let x = pack(&swimmers::<D>(model, a)?);
    if x.is_empty() {
        return Err(StudyError::invalid(
            "arrangement",
            a.name(),
            "an arrangement with swimmers",
        ));
    }
    Contact::default().check::<D>(&x)?;
    Ok(x)
}

/// The swimmers of the arrangement in `D` dimensions.
fn swimmers<const D: usize>(model: ModelKind, a: &Arrangement) -> Result<Vec<Swimmer<D>>> {
    let three = |v: Result<Vec<Swimmer<3>>, ModelError>| -> Result<Vec<Swimmer<D>>> {
        if D != 3 {
            return Err(StudyError::invalid(
                "arrangement",
                a.name(),
                format!(
                    "planar for the {model} model (the {} arrangement is three-dimensional)",
                    a.name()
                ),
            ));
        }
        Ok(v?
            .into_iter()
            .map(|s| {
                let mut c = SVector::<f64, D>::zeros();
                let mut o = c;
                for k in 0..D {
                    c[k] = s.centre[k];
                    o[k] = s.orientation[k];
                }
                Swimmer {
                    centre: c,
                    orientation: o,
                }
            })
            .collect())
    };
    Ok(match a {
        &Arrangement::Triangle { rows, spacing } => school::triangle::<D>(rows, spacing)?,
        &Arrangement::Diamond { rows, spacing } => school::diamond::<D>(rows, spacing)?,
        &Arrangement::Ring { n, radius } => {
            crate::error::at_least("n", n, 2)?;
            school::ring::<D>(n, radius)?
        }
        &Arrangement::Octahedron { layers, spacing } => three(school::octahedron(layers, spacing))?,
        &Arrangement::Sphere {
            n,
            density,
            noise,
            seed,
        } => three(school::sphere(n, density, SPHERE_MIN_DISTANCE, noise, seed))?,
        Arrangement::Swimmers { swimmers } => swimmers
            .iter()
            .enumerate()
            .map(|(i, s)| {
                if s.centre.len() != D || s.orientation.len() != D {
                    return Err(ModelError::WrongLength {
                        name: format!("swimmer {}", i + 1),
                        got: s.centre.len(),
                        expected: format!("{D} components (the {model} model)"),
                    }
                    .into());
                }
                Ok(Swimmer::new(
                    i,
                    SVector::from_column_slice(&s.centre),
                    SVector::from_column_slice(&s.orientation),
                )?)
            })
            .collect::<Result<_>>()?,
    })
}
