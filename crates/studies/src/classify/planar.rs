//! The motion classifier of a planar pair (paper §III): `collision`, `divergence`,
//! `following`, `braid`, `complex-braid`, `orbit`, `complex-orbit`, `overlap` (the
//! configuration starts in contact) or `undetermined`.
//!
//! # Criteria (thresholds are [`ClassifyOptions`], documented in `docs/classifier.md`)
//! 1. **overlap**: the start is in contact (`Contact`), no motion is computed.
//! 2. **following**: |F(q₀)| ≤ `equilibrium_tol` (a relative equilibrium: the co-linear
//!    line or the Δθ = 0 locus). On the invariant line Δx = 0, Δθ = π (fixed by the
//!    mirror) the motion is one-dimensional and is integrated as such; converging to
//!    the facing equilibrium (|F| ≤ `equilibrium_tol`) is `following`.
//! 3. The reduced field is integrated (DOP853) with three events: **collision**
//!    (contact), **divergence** (separation above max(`divergence_radius`,
//!    `divergence_factor` · |d₀|) and growing) and crossings of the fixed set
//!    of the reversors' fixed sets (below).
//! 4. **Periodicity by reversibility**: an orbit meeting the fixed set of a reversor
//!    twice, at t_a and t_b, is a symmetric periodic orbit of period
//!    T = 2(t_b − t_a) (t_a = 0 when q₀ lies on it). Two reversors have
//!    two-dimensional fixed sets: R = E∘T (Δθ ∈ 2πℤ) and M∘R
//!    (Δx cos(Δθ/2) + Δy sin(Δθ/2) = 0); braids are R-symmetric, the rotating orbits
//!    of the Δθ ≠ 0 slices M∘R-symmetric. This is a proof, up to the integration
//!    tolerance, not a guess.
//! 5. For a periodic orbit, the lab-frame motion over [0, 2T] is reconstructed
//!    (`ReconstructedPair`): the heading change per period φ decides translating
//!    (|φ mod 2π| ≤ `rotation_tol`: **braid**) from rotating (**orbit**); a braid
//!    whose swimmer path intersects itself is a **complex-braid**; an orbit in which
//!    dθ/dt changes sign for each swimmer is a **complex-orbit**.
//! 6. Anything else within `t_max` is **undetermined**.

use super::{ClassifyOptions, MotionClass};
use crate::error::Result;
use cohesion_analysis::{Dop853, IntegrateOptions, Sampling, Termination, integrate};
use cohesion_model::pair::wrap_angle;
use cohesion_model::symmetry::FixedSet;
use cohesion_model::{
    Contact, Direction, EventFunction, Kernel, PairModel, PlanarPair, ReconstructedPair,
    VectorField,
};

/// A classification with its evidence.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Classification {
    /// The class.
    pub class: MotionClass,
    /// Time of the deciding event: collision, divergence, the second crossing of
    /// Fix(R), or convergence to an equilibrium.
    pub t_event: Option<f64>,
    /// Period of the relative periodic orbit.
    pub period: Option<f64>,
    /// Times of the crossings of Fix(R) used as proof of periodicity.
    pub crossings: Vec<f64>,
    /// Heading change of each swimmer over one period, in turns (winding numbers).
    pub windings: Option<[f64; 2]>,
    /// Heading change per period, wrapped to (−π, π]: 0 for braids.
    pub rotation: Option<f64>,
    /// Displacement of swimmer 1 over one period (lab frame, in its initial body frame).
    pub translation: Option<[f64; 2]>,
    /// Self-intersections of each swimmer's path over two periods.
    pub self_intersections: Option<[usize; 2]>,
    /// Sign changes of dθ/dt of each swimmer over one period.
    pub heading_reversals: Option<[usize; 2]>,
    /// Crossings of one swimmer's path with the other's over two periods.
    pub mutual_crossings: Option<usize>,
    /// |F(q₀)|.
    pub residual: f64,
    /// Right-hand-side evaluations spent (reduced and reconstruction fields).
    pub evaluations: usize,
    /// A one-line explanation.
    pub reason: String,
}

impl Classification {
    fn simple(class: MotionClass, t_event: Option<f64>, residual: f64, reason: String) -> Self {
        Classification {
            class,
            t_event,
            period: None,
            crossings: Vec::new(),
            windings: None,
            rotation: None,
            translation: None,
            self_intersections: None,
            heading_reversals: None,
            mutual_crossings: None,
            residual,
            evaluations: 0,
            reason,
        }
    }
}

/// Collision of the reduced planar pair (the model's contact function at q).
pub struct CollisionEv<P>(pub Contact, pub P);
impl<P: PairModel> EventFunction for CollisionEv<P> {
    fn name(&self) -> &str {
        "collision"
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        self.1.gap(&self.0, &[x[0], x[1], x[2]])
    }
    fn direction(&self) -> Direction {
        Direction::Decreasing
    }
}

/// Divergence of a reduced pair: the separation |d| (the first `.1` components of the
/// state: 2 planar, 3 non-planar) above the radius `.0`, growing.
pub struct DivergenceEv(pub f64, pub usize);
impl EventFunction for DivergenceEv {
    fn name(&self) -> &str {
        "divergence"
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        x[..self.1].iter().map(|v| v * v).sum::<f64>().sqrt() - self.0
    }
    fn direction(&self) -> Direction {
        Direction::Increasing
    }
}

/// Crossings of a reversor's fixed set (recorded, not terminal).
struct Section(FixedSet);
impl EventFunction for Section {
    fn name(&self) -> &str {
        match self.0 {
            FixedSet::R => "Fix(R)",
            FixedSet::MR => "Fix(MR)",
        }
    }
    fn terminal(&self) -> bool {
        false
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        self.0.sigma(x).0
    }
}

/// The motion on the invariant co-linear line Δx = 0, Δθ = π: y' = F_y(0, y, π).
struct ColinearOpposed<P>(P);
impl<P: PairModel> VectorField for ColinearOpposed<P> {
    fn dim(&self) -> usize {
        1
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        dxdt[0] = self.0.field(&[0.0, x[0], std::f64::consts::PI])[1];
    }
}

struct Converged<'a, P>(&'a ColinearOpposed<P>, f64);
impl<P: PairModel> EventFunction for Converged<'_, P> {
    fn name(&self) -> &str {
        "equilibrium"
    }
    fn value(&self, t: f64, x: &[f64]) -> f64 {
        let mut f = [0.0];
        self.0.eval(t, x, &mut f);
        f[0].abs() - self.1
    }
    fn direction(&self) -> Direction {
        Direction::Decreasing
    }
}

/// Classifies the motion from the reduced planar state `q0` for kernel `K`.
pub fn classify<K: Kernel>(q0: [f64; 3], o: &ClassifyOptions) -> Result<Classification> {
    classify_pair(&PlanarPair::<K>::new(), q0, o)
}

/// Classifies the motion from `q0` for any pair model (source–sink or vortex ring).
///
/// ```
/// use cohesion_model::{Kernel3d, PlanarPair};
/// use cohesion_studies::classify::{ClassifyOptions, MotionClass, classify_pair};
/// // The paper's Fig. 8c start: a braid, with its period as evidence.
/// let c = classify_pair(&PlanarPair::<Kernel3d>::new(), [1.0, 1.0, 0.0], &ClassifyOptions::default())?;
/// assert_eq!(c.class, MotionClass::Braid);
/// assert!(c.period.unwrap() > 0.0);
/// # Ok::<(), cohesion_studies::StudyError>(())
/// ```
pub fn classify_pair<P: PairModel>(
    model: &P,
    q0: [f64; 3],
    o: &ClassifyOptions,
) -> Result<Classification> {
    for (name, v) in [("dx", q0[0]), ("dy", q0[1]), ("dtheta", q0[2])] {
        crate::error::finite(name, v)?;
    }
    let contact = Contact::new(o.charge_contact, o.body_contact)?;
    let field = *model;
    let f0 = field.field(&q0);
    let residual = f0.iter().map(|v| v * v).sum::<f64>().sqrt();
    let g0 = field.gap(&contact, &q0);
    if g0 <= 0.0 {
        return Ok(Classification::simple(
            MotionClass::Overlap,
            None,
            residual,
            "the swimmers are in contact at the start".into(),
        ));
    }
    if residual <= o.equilibrium_tol {
        return Ok(Classification::simple(
            MotionClass::Following,
            Some(0.0),
            residual,
            "a relative equilibrium".into(),
        ));
    }
    let radius = o
        .divergence_radius
        .max(o.divergence_factor * q0[0].hypot(q0[1]));
    let solver = || Dop853::with_tolerances(o.rtol, o.rtol * 1e-2);
    let iopts = IntegrateOptions {
        max_steps: 2_000_000,
        sampling: Sampling::Ends,
    };
    // The invariant line Δx = 0, Δθ = π (the mirror's fixed set): one-dimensional motion.
    if q0[0] == 0.0 && wrap_angle(q0[2]).abs() == std::f64::consts::PI {
        let line = ColinearOpposed(field);
        let conv = Converged(&line, o.equilibrium_tol);
        let col = LineCollision(contact, field);
        let div = LineDivergence(radius);
        let tr = integrate(
            &line,
            &mut solver()?,
            0.0,
            &[q0[1]],
            o.t_max,
            &[&col, &div, &conv],
            iopts,
        )?;
        let evaluations = tr.stats.evaluations;
        return Ok(Classification {
            evaluations,
            ..match tr.termination {
                Termination::Event(0) => Classification::simple(
                    MotionClass::Collision,
                    Some(tr.t_final()),
                    residual,
                    "co-linear, opposed: the swimmers meet".into(),
                ),
                Termination::Event(1) => Classification::simple(
                    MotionClass::Divergence,
                    Some(tr.t_final()),
                    residual,
                    "co-linear, opposed: the swimmers separate".into(),
                ),
                Termination::Event(_) => Classification::simple(
                    MotionClass::Following,
                    Some(tr.t_final()),
                    residual,
                    "co-linear, opposed: converges to the facing equilibrium".into(),
                ),
                Termination::EndTime => Classification::simple(
                    MotionClass::Undetermined,
                    None,
                    residual,
                    "co-linear, opposed: no event before t_max".into(),
                ),
            }
        });
    }
    let events: [&dyn EventFunction; 4] = [
        &CollisionEv(contact, field),
        &DivergenceEv(radius, 2),
        &Section(FixedSet::R),
        &Section(FixedSet::MR),
    ];
    // Crossings of the fixed set of each reversor; two of the same one prove periodicity.
    // The section events are not terminal: the integration runs in growing chunks and
    // never restarts on a section (where the sign of the event function is ambiguous).
    let mut hits: [Vec<f64>; 2] = [Vec::new(), Vec::new()];
    for (k, ev) in [
        &Section(FixedSet::R) as &dyn EventFunction,
        &Section(FixedSet::MR),
    ]
    .iter()
    .enumerate()
    {
        if ev.value(0.0, &q0) == 0.0 {
            hits[k].push(0.0);
        }
    }
    let (mut t, mut q) = (0.0, q0);
    let mut evals = 0;
    let mut chunk = 10.0;
    let which = loop {
        if let Some(k) = (0..2).find(|&k| hits[k].len() >= 2) {
            break k;
        }
        if t >= o.t_max {
            let crossings: Vec<f64> = hits.iter().flatten().copied().collect();
            return Ok(Classification { crossings, evaluations: evals, ..Classification::simple(MotionClass::Undetermined, None, residual, "no collision, divergence or second return to the fixed set of a reversor before t_max".into()) });
        }
        let t_end = (t + chunk).min(o.t_max);
        chunk *= 1.5;
        let tr = integrate(&field, &mut solver()?, t, &q, t_end, &events, iopts)?;
        evals += tr.stats.evaluations;
        for e in tr.events.iter().filter(|e| e.index >= 2) {
            hits[e.index - 2].push(e.t);
        }
        let crossings: Vec<f64> = hits.iter().flatten().copied().collect();
        match tr.termination {
            Termination::Event(0) => {
                return Ok(Classification {
                    crossings,
                    evaluations: evals,
                    ..Classification::simple(
                        MotionClass::Collision,
                        Some(tr.t_final()),
                        residual,
                        "contact".into(),
                    )
                });
            }
            Termination::Event(_) => {
                return Ok(Classification {
                    crossings,
                    evaluations: evals,
                    ..Classification::simple(
                        MotionClass::Divergence,
                        Some(tr.t_final()),
                        residual,
                        format!("separation above {radius} and growing"),
                    )
                });
            }
            Termination::EndTime => {
                q = [
                    tr.final_state()[0],
                    tr.final_state()[1],
                    tr.final_state()[2],
                ];
                t = tr.t_final();
            }
        }
    };
    let crossings = hits[which].clone();
    let period = 2.0 * (crossings[1] - crossings[0]);
    let mut c = evidence(field, q0, period, crossings, residual, o)?;
    c.evaluations += evals;
    // The paper's name for the rings' braid-like motion whose paths do not cross
    // (§III.E): `oscillatory`.
    if field.name() == "ring" && c.class == MotionClass::Braid && c.mutual_crossings == Some(0) {
        c.class = MotionClass::Oscillatory;
        c.reason = "periodic (two returns to a reversor's fixed set), translating, the paths do not cross (oscillatory)".into();
    }
    Ok(c)
}

struct LineCollision<P>(Contact, P);
impl<P: PairModel> EventFunction for LineCollision<P> {
    fn name(&self) -> &str {
        "collision"
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        self.1.gap(&self.0, &[0.0, x[0], std::f64::consts::PI])
    }
    fn direction(&self) -> Direction {
        Direction::Decreasing
    }
}

struct LineDivergence(f64);
impl EventFunction for LineDivergence {
    fn name(&self) -> &str {
        "divergence"
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        x[0].abs() - self.0
    }
    fn direction(&self) -> Direction {
        Direction::Increasing
    }
}

/// Lab-frame evidence over two periods and the final class of a periodic orbit.
fn evidence<P: PairModel>(
    model: P,
    q0: [f64; 3],
    period: f64,
    crossings: Vec<f64>,
    residual: f64,
    o: &ClassifyOptions,
) -> Result<Classification> {
    let ext = ReconstructedPair::new(model);
    let n = o.samples_per_period;
    let mut s = Dop853::with_tolerances(o.rtol, o.rtol * 1e-2)?;
    let tr = integrate(
        &ext,
        &mut s,
        0.0,
        &[q0[0], q0[1], q0[2], 0.0, 0.0, 0.0],
        2.0 * period,
        &[],
        IntegrateOptions {
            max_steps: 2_000_000,
            sampling: Sampling::Every(period / n as f64),
        },
    )?;
    let evaluations = tr.stats.evaluations;
    let lab: Vec<[f64; 6]> = (0..tr.len())
        .map(|k| cohesion_model::reconstruction::lab(tr.state(k)))
        .collect();
    let at_period = n.min(lab.len() - 1);
    let (l0, l1) = (lab[0], lab[at_period]);
    let windings = [
        (l1[2] - l0[2]) / std::f64::consts::TAU,
        (l1[5] - l0[5]) / std::f64::consts::TAU,
    ];
    let rotation = wrap_angle(l1[2] - l0[2]);
    let translation = [l1[0] - l0[0], l1[1] - l0[1]];
    // dθ/dt of each swimmer from the kinematics, over one period.
    let field = model;
    let mut reversals = [0usize; 2];
    let mut last = [0.0f64; 2];
    for k in 0..=at_period {
        let x = tr.state(k);
        let kin = field.kinematics(&[x[0], x[1], x[2]]);
        for (i, w) in [kin.omega1, kin.omega2].into_iter().enumerate() {
            if w.abs() > 1e-12 {
                if last[i] != 0.0 && (w > 0.0) != (last[i] > 0.0) {
                    reversals[i] += 1;
                }
                last[i] = w;
            }
        }
    }
    let path =
        |i: usize| -> Vec<(f64, f64)> { lab.iter().map(|l| (l[3 * i], l[3 * i + 1])).collect() };
    let self_intersections = [
        super::geometry::self_intersections(&path(0)),
        super::geometry::self_intersections(&path(1)),
    ];
    let mutual = super::geometry::crossings_between(&path(0), &path(1));
    let translating = rotation.abs() <= o.rotation_tol;
    let (class, reason) = if translating {
        if self_intersections.iter().any(|&c| c > 0) {
            (
                MotionClass::ComplexBraid,
                "periodic (two returns to a reversor's fixed set), translating, a swimmer's path crosses itself",
            )
        } else {
            (
                MotionClass::Braid,
                "periodic (two returns to a reversor's fixed set), translating",
            )
        }
    } else if reversals.iter().all(|&r| r > 0) {
        (
            MotionClass::ComplexOrbit,
            "periodic (two returns to a reversor's fixed set), rotating, dθ/dt changes sign for each swimmer",
        )
    } else {
        (
            MotionClass::Orbit,
            "periodic (two returns to a reversor's fixed set), rotating",
        )
    };
    Ok(Classification {
        class,
        t_event: crossings.last().copied(),
        period: Some(period),
        crossings,
        windings: Some(windings),
        rotation: Some(rotation),
        translation: Some(translation),
        self_intersections: Some(self_intersections),
        heading_reversals: Some(reversals),
        mutual_crossings: Some(mutual),
        residual,
        evaluations,
        reason: reason.to_string(),
    })
}

/// Classifies for a run-time model choice.
pub fn classify_model(
    model: cohesion_model::ModelKind,
    q: [f64; 3],
    o: &ClassifyOptions,
) -> Result<Classification> {
    crate::with_pair!(model, pair => classify_pair(&pair, q, o))
}
