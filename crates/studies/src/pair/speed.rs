//! In-line speed of a co-linear pair against separation (paper Figs. 7 and 12),
//! computed from the model (the N-swimmer field of two aligned swimmers one behind
//! the other), with the paper's asymptotes of the excess speed v − 1: near contact
//! 1/(2(|Δy| − 1)²) (3D) or 1/(2(|Δy| − 1)) (2D), far away 2/|Δy|³ (3D) or 1/Δy²
//! (2D). For coaxial rings the far-field asymptote is that of the ring's dipole,
//! Γa²/(2|Δy|³), and there is no near-contact formula. The separations are
//! logarithmically spaced in the gap |Δy| − 1 between the bodies.

use cohesion_model::{
    FreeSwimmers, Kernel, Kernel2d, Kernel3d, ModelKind, VectorField, pack, planar_pair,
};

use crate::error::{Result, StudyError, at_least};

/// Options of the speed study.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SpeedOptions {
    /// Smallest separation |Δy| (above 1).
    pub min_separation: f64,
    /// Largest separation |Δy| (above `min_separation`).
    pub max_separation: f64,
    /// Number of separations (at least 2).
    pub points: usize,
}

impl Default for SpeedOptions {
    fn default() -> Self {
        SpeedOptions {
            min_separation: 1.001,
            max_separation: 100.0,
            points: 200,
        }
    }
}

impl SpeedOptions {
    /// The most separations of one curve.
    pub const MAX_POINTS: usize = 10_000_000;

    /// Checks the options.
    pub fn validate(&self) -> Result<()> {
        let (min, max) = (self.min_separation, self.max_separation);
        if !(min.is_finite() && min > 1.0) {
            return Err(StudyError::invalid(
                "min_separation",
                min,
                "finite and above 1",
            ));
        }
        if !(max.is_finite() && max > min) {
            return Err(StudyError::invalid(
                "max_separation",
                max,
                format!("finite and above min_separation = {min}"),
            ));
        }
        at_least("points", self.points, 2)?;
        if self.points > Self::MAX_POINTS {
            return Err(StudyError::TooLarge {
                option: "points",
                value: self.points.to_string(),
                requested: self.points as u128,
                unit: "points",
                limit: Self::MAX_POINTS as u128,
            });
        }
        Ok(())
    }
}

/// One sample of the in-line speed.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SpeedSample {
    /// Separation Δy.
    pub dy: f64,
    /// Speed of the pair (from the model).
    pub speed: f64,
    /// Near-contact asymptote of v − 1 (none for rings).
    pub near: Option<f64>,
    /// Far-field asymptote of v − 1.
    pub far: f64,
}

/// The in-line speed curve.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SpeedCurve {
    /// Model.
    pub model: ModelKind,
    /// The samples, by increasing separation.
    pub samples: Vec<SpeedSample>,
}

fn sample<K: Kernel>(dy: f64) -> Result<f64> {
    let x = pack(&planar_pair::<2>([0.0, dy, 0.0])?);
    let mut f = vec![0.0; 8];
    FreeSwimmers::<K, 2>::new(2).eval(0.0, &x, &mut f);
    Ok(f[1])
}

/// The speed and the asymptotes at separation `dy`.
fn at(model: ModelKind, dy: f64) -> Result<SpeedSample> {
    let (speed, near, far) = match model {
        ModelKind::ThreeD => (
            sample::<Kernel3d>(dy)?,
            Some(0.5 / (dy - 1.0).powi(2)),
            2.0 / dy.powi(3),
        ),
        ModelKind::TwoD => (
            sample::<Kernel2d>(dy)?,
            Some(0.5 / (dy - 1.0)),
            1.0 / (dy * dy),
        ),
        ModelKind::Ring => {
            // Coaxial rings; far field of a dipole of moment Γπa² on its axis:
            // u = 2m/(4π Δy³) = Γa²/(2Δy³). No near-contact asymptote.
            let ring = crate::ring_pair();
            let a = ring.model.radius;
            (
                ring.kinematics(&[0.0, dy, 0.0]).v1.y,
                None,
                ring.model.circulation * a * a / (2.0 * dy.powi(3)),
            )
        }
    };
    Ok(SpeedSample {
        dy,
        speed,
        near,
        far,
    })
}

/// The in-line speed at `points` separations between the bounds.
///
/// ```
/// use cohesion_model::ModelKind;
/// use cohesion_studies::pair::speed::{SpeedOptions, speed};
/// // Two 3D swimmers in line at separation d move at 1 + 2d/(d² − 1)² (paper, Fig. 7).
/// let o = SpeedOptions { min_separation: 1.5, max_separation: 20.0, points: 8 };
/// for s in speed(ModelKind::ThreeD, &o)?.samples {
///     let d = s.dy.abs();
///     assert!((s.speed - (1.0 + 2.0 * d / (d * d - 1.0).powi(2))).abs() < 1e-12);
/// }
/// # Ok::<(), cohesion_studies::StudyError>(())
/// ```
pub fn speed(model: ModelKind, options: &SpeedOptions) -> Result<SpeedCurve> {
    options.validate()?;
    let (a, b) = (
        (options.min_separation - 1.0).ln(),
        (options.max_separation - 1.0).ln(),
    );
    let n = options.points;
    let samples = (0..n)
        .map(|k| at(model, 1.0 + (a + (b - a) * k as f64 / (n - 1) as f64).exp()))
        .collect::<Result<_>>()?;
    Ok(SpeedCurve { model, samples })
}
