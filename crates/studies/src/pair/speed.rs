//! In-line speed of a co-linear pair against separation (paper Figs. 7 and 12),
//! computed from the model (the N-swimmer field of two aligned swimmers one behind
//! the other), with the paper's asymptotes of the excess speed v − 1: near contact
//! 1/(2(|Δy| − 1)²) (3D) or 1/(2(|Δy| − 1)) (2D), far away 2/|Δy|³ (3D) or 1/Δy²
//! (2D). For coaxial rings the far-field asymptote is that of the ring's dipole,
//! Γa²/(2|Δy|³), and there is no near-contact formula. The separations are
//! logarithmically spaced in the gap |Δy| − (1 + λ)/2 between the bodies.
//!
//! Unequal swimmers ([`speed_pair`]; `docs/model.md`, "Unequal swimmers"): swimmer 2,
//! ahead at Δy > 0, has speed ratio u and length ratio λ, so strength
//! s₂ = u λ^(p−1) (kernel r/|r|^p). The two swimmers then move at different speeds
//! and the separation changes at `speed_2 − speed`. The asymptotes are those of
//! swimmer 1's excess speed: s₂/(2g^(p−1)) at a gap g → 0 (its source facing
//! swimmer 2's sink) and (p − 1) s₂ λ/|Δy|^p far away (swimmer 2's dipole).

use cohesion_model::{
    FreeSwimmers, Kernel, Kernel2d, Kernel3d, ModelKind, PairParameters, Species, VectorField,
    pack, planar_pair,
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
    /// Speed of the pair (from the model): swimmer 1's, behind.
    pub speed: f64,
    /// Unequal swimmers: swimmer 2's speed, ahead (identical swimmers: none, it is
    /// `speed`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_2: Option<f64>,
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
    /// Swimmer 2's speed and length ratios (identical: omitted).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pair: Option<PairParameters>,
    /// The samples, by increasing separation.
    pub samples: Vec<SpeedSample>,
}

/// Swimmer 1's and swimmer 2's speeds at separation `dy` (swimmer 2 ahead).
fn sample<K: Kernel>(dy: f64, p: PairParameters) -> Result<(f64, f64)> {
    let x = pack(&planar_pair::<2>([0.0, dy, 0.0])?);
    let mut f = vec![0.0; 8];
    if p.is_identical() {
        FreeSwimmers::<K, 2>::new(2).eval(0.0, &x, &mut f);
    } else {
        let s = [
            Species::UNIT,
            Species::new(1, p.speed_ratio, p.length_ratio)?,
        ];
        FreeSwimmers::<K, 2>::with_species(&s).eval(0.0, &x, &mut f);
    }
    Ok((f[1], f[5]))
}

/// The speeds and the asymptotes at separation `dy`.
fn at(model: ModelKind, p: PairParameters, dy: f64) -> Result<SpeedSample> {
    let (sp, near, far) = match model {
        ModelKind::ThreeD => (
            sample::<Kernel3d>(dy, p)?,
            Some(near(3, p, dy)),
            far(3, p, dy),
        ),
        ModelKind::TwoD => (
            sample::<Kernel2d>(dy, p)?,
            Some(near(2, p, dy)),
            far(2, p, dy),
        ),
        ModelKind::Ring => {
            // Coaxial rings; far field of a dipole of moment Γπa² on its axis:
            // u = 2m/(4π Δy³) = Γa²/(2Δy³). No near-contact asymptote.
            let ring = crate::ring_pair();
            let a = ring.model.radius;
            let v = ring.kinematics(&[0.0, dy, 0.0]).v1.y;
            (
                (v, v),
                None,
                ring.model.circulation * a * a / (2.0 * dy.powi(3)),
            )
        }
    };
    Ok(SpeedSample {
        dy,
        speed: sp.0,
        speed_2: (!p.is_identical()).then_some(sp.1),
        near,
        far,
    })
}

/// Near contact, swimmer 1's source faces swimmer 2's sink across the gap g:
/// v₁ − 1 ≈ s₂/(2 g^(p−1)), s₂ = u λ^(p−1).
fn near(p: i32, q: PairParameters, dy: f64) -> f64 {
    let s2 = q.speed_ratio * q.length_ratio.powi(p - 1);
    let gap = dy - 0.5 * (1.0 + q.length_ratio);
    0.5 * s2 / gap.powi(p - 1)
}

/// Far away, swimmer 2's dipole of moment s₂λ: v₁ − 1 ≈ (p − 1) s₂ λ/Δy^p.
fn far(p: i32, q: PairParameters, dy: f64) -> f64 {
    let s2 = q.speed_ratio * q.length_ratio.powi(p - 1);
    f64::from(p - 1) * s2 * q.length_ratio / dy.powi(p)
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
    speed_pair(model, PairParameters::IDENTICAL, options)
}

/// The in-line speeds of swimmer 1 (behind) and swimmer 2 (ahead, ratios `p`) at
/// `points` separations between the bounds; `min_separation` must exceed contact,
/// (1 + λ)/2.
///
/// ```
/// use cohesion_model::{ModelKind, PairParameters};
/// use cohesion_studies::pair::speed::{SpeedOptions, speed_pair};
/// // Equal lengths, unequal speeds (3D): v₁ = 1 + u A/2 and v₂ = u + A/2 with
/// // A(d) = 1/(d − 1)² − 1/(d + 1)², so the separation grows at (u − 1)(1 − A/2).
/// let u = 1.2;
/// let o = SpeedOptions { min_separation: 1.5, max_separation: 20.0, points: 8 };
/// for s in speed_pair(ModelKind::ThreeD, PairParameters::new(u, 1.0)?, &o)?.samples {
///     let d = s.dy;
///     let a = 1.0 / (d - 1.0).powi(2) - 1.0 / (d + 1.0).powi(2);
///     assert!((s.speed - (1.0 + u * a / 2.0)).abs() < 1e-12);
///     assert!((s.speed_2.unwrap() - (u + a / 2.0)).abs() < 1e-12);
/// }
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn speed_pair(
    model: ModelKind,
    p: PairParameters,
    options: &SpeedOptions,
) -> Result<SpeedCurve> {
    options.validate()?;
    crate::classify::check_pair_model(model, p)?;
    let contact = 0.5 * (1.0 + p.length_ratio);
    if options.min_separation <= contact {
        return Err(StudyError::invalid(
            "min_separation",
            options.min_separation,
            format!("above contact, (1 + λ)/2 = {contact}"),
        ));
    }
    let (a, b) = (
        (options.min_separation - contact).ln(),
        (options.max_separation - contact).ln(),
    );
    let n = options.points;
    let samples = (0..n)
        .map(|k| {
            at(
                model,
                p,
                contact + (a + (b - a) * k as f64 / (n - 1) as f64).exp(),
            )
        })
        .collect::<Result<_>>()?;
    Ok(SpeedCurve {
        model,
        pair: (!p.is_identical()).then_some(p),
        samples,
    })
}
