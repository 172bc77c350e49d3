//! The symmetry orbits of a planar point list: [`super::sweep_planar`] classifies one
//! point of each orbit (the smallest index) and fills the others exactly from it.
//!
//! # The symmetries (q = (Δx, Δy, Δθ), `cohesion_model::symmetry`)
//! Swimmer 1 is at the origin heading +y (n = (−sin θ, cos θ)), swimmer 2 at
//! **d** = (Δx, Δy) with heading Δθ. The reduced field F has
//! * the mirror M(q) = (−Δx, Δy, −Δθ), a symmetry, F(Mq) = M F(q): the orbit of Mq₀
//!   is M q(t), the lab motion mirrored, (X, Y, θ) → (−X, Y, −θ) for both swimmers;
//! * the reversors T(q) = (−Δx, −Δy, Δθ) and R = E∘T, Fix(R) = {Δθ = 0}. A product of
//!   two reversors is a symmetry, and T∘R = T∘E∘T = E, the exchange (E and T commute).
//!   For q₀ ∈ Fix(R), T q₀ = T R q₀ = E q₀: the orbit of T q₀ is E q(t), the same
//!   motion seen from swimmer 2, whose initial frame is swimmer 1's moved by **d₀**.
//!
//! So a slice Δθ ≠ 0 has the images {q, Mq} and the slice Δθ = 0 the images
//! {q, Mq, Tq, MTq}, MT(q) = (Δx, −Δy, 0). The classifier sees the same events on an
//! image: the contact gap is invariant (identical, mirror-symmetric swimmers; the
//! rings' points φⱼ = 2πj/M are mapped onto themselves, φ → π − φ, with the reversed
//! sense of circulation a reflection of the Biot–Savart law needs), the divergence
//! test |**d**| is invariant, and both sections, σ_R = sin(Δθ/2) and
//! σ_MR = Δx cos(Δθ/2) + Δy sin(Δθ/2), change sign under M and are mapped onto
//! themselves by E (which commutes with R and M∘R). Crossing times, period, event
//! time, class and reason are those of the representative.
//!
//! # The evidence ([`Classification`])
//! Over one period T of a relative periodic orbit the pair moves rigidly:
//! X₁(T) = **b** (`translation`), X₂(T) = **b** + R(φ) **d₀**, φ = θ₁(T) − θ₁(0)
//! (`rotation`, R(φ) counter-clockwise), so swimmer 2 moves by **b** + (R(φ) − 1) **d₀**.
//!
//! | field | M | T on Δθ = 0 (the exchange) |
//! |---|---|---|
//! | `windings` [w₁, w₂] | [−w₁, −w₂] | [w₂, w₁] |
//! | `rotation` φ ∈ (−π, π] | −φ (π stays π) | φ (Δθ returns after a period) |
//! | `translation` **b** | (−b_x, b_y) | **b** + (R(φ) − 1) **d₀** |
//! | `self_intersections`, `heading_reversals` | same | the pair swapped |
//! | `mutual_crossings` | same | same |
//! | `cycle.point` (unequal swimmers) | M(point) | (not used) |
//! | `residual` | \|F(q)\| recomputed at the point | \|F(q)\| recomputed (E is not an isometry) |
//! | `evaluations` | the representative's | the representative's |
//!
//! MT is the composition. `evaluations` is the work that decided the point (an
//! integration of the image itself would step differently). A failed
//! representative's error is its images' error.
//!
//! # Unequal swimmers
//! For u, λ ≠ 1 (`ClassifyOptions::pair`) the exchange E is not a symmetry: T is
//! still a reversor, but the image T q₀ = E q₀ of a point on Δθ = 0 is no longer the
//! same motion, so only the mirror M is used (it maps the section of the maxima of
//! the separation onto itself, and the events, period and evidence as in the table).
//!
//! # Images in the list
//! An image is found by exact equality: Δx, Δy and Δθ bitwise, except that −0.0 is
//! 0.0 and Δθ = −π is π (the classifier's own π: its invariant line Δx = 0, Δθ = π is
//! the mirror's fixed line); non-finite points are their own representatives.
//! An axis symmetric about 0 has exact images ([`super::Axis`]). Each point's
//! representative is the smallest index of its orbit, with the first image (in the
//! order q, Mq, Tq, MTq) that maps it there.

use std::collections::HashMap;
use std::f64::consts::PI;

use cohesion_model::{ModelKind, PairParameters};

use super::orbits::Orbits;
use crate::classify::Classification;

/// The image of a point under one element of the group.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Image {
    /// The point itself (or a duplicate of it).
    Same,
    /// M(q) = (−Δx, Δy, −Δθ).
    Mirror,
    /// T(q) = (−Δx, −Δy, Δθ), on Δθ = 0 only.
    Reversal,
    /// MT(q) = (Δx, −Δy, −Δθ), on Δθ = 0 only.
    MirrorReversal,
}

impl Image {
    /// The images a point has: all four on Δθ = 0 (identical swimmers), the mirror
    /// elsewhere and for unequal swimmers.
    fn of(q: [f64; 3], identical: bool) -> &'static [Image] {
        if q[2] == 0.0 && identical {
            &[
                Image::Same,
                Image::Mirror,
                Image::Reversal,
                Image::MirrorReversal,
            ]
        } else {
            &[Image::Same, Image::Mirror]
        }
    }

    /// The image of `q`.
    pub fn apply(self, q: [f64; 3]) -> [f64; 3] {
        let [x, y, t] = q;
        match self {
            Image::Same => q,
            Image::Mirror => [-x, y, -t],
            Image::Reversal => [-x, -y, t],
            Image::MirrorReversal => [x, -y, -t],
        }
    }

    /// The classification at the image of `q` from the classification `c` at `q`
    /// (the table of the module doc; the residual is left to the caller).
    pub fn map(self, q: [f64; 3], c: &Classification) -> Classification {
        let mut c = c.clone();
        if matches!(self, Image::Reversal | Image::MirrorReversal) {
            exchange(&mut c, q);
        }
        if matches!(self, Image::Mirror | Image::MirrorReversal) {
            mirror(&mut c);
        }
        c
    }
}

/// The evidence of the mirror image.
fn mirror(c: &mut Classification) {
    c.windings = c.windings.map(|[a, b]| [-a, -b]);
    c.rotation = c.rotation.map(|r| if r == PI { PI } else { -r });
    c.translation = c.translation.map(|[x, y]| [-x, y]);
    if let Some(cycle) = c.cycle.as_mut() {
        cycle.point = [-cycle.point[0], cycle.point[1], -cycle.point[2]];
    }
}

/// The evidence of the exchanged swimmers, from a point `q` on Δθ = 0.
fn exchange(c: &mut Classification, q: [f64; 3]) {
    c.windings = c.windings.map(|[a, b]| [b, a]);
    c.self_intersections = c.self_intersections.map(|[a, b]| [b, a]);
    c.heading_reversals = c.heading_reversals.map(|[a, b]| [b, a]);
    if let (Some([bx, by]), Some(phi)) = (c.translation, c.rotation) {
        let (s, co) = phi.sin_cos();
        let (dx, dy) = (q[0], q[1]);
        c.translation = Some([bx + (co - 1.0) * dx - s * dy, by + s * dx + (co - 1.0) * dy]);
    }
}

/// A point as compared: −0.0 as 0.0, Δθ = −π as π.
fn key(q: [f64; 3]) -> [u64; 3] {
    let t = if q[2] == -PI { PI } else { q[2] };
    [q[0], q[1], t].map(|v| (v + 0.0).to_bits())
}

/// The orbits of a planar point list under {1, M} (and T, MT on Δθ = 0).
pub struct PlanarOrbits<'a> {
    points: &'a [[f64; 3]],
    model: ModelKind,
    pair: PairParameters,
    /// Each point's representative and the image that maps the representative to it.
    reps: Vec<(usize, Image)>,
}

impl<'a> PlanarOrbits<'a> {
    /// The orbits of `points` of `model` (whose field gives the filled residuals).
    pub fn new(model: ModelKind, points: &'a [[f64; 3]]) -> Self {
        Self::with_parameters(model, PairParameters::IDENTICAL, points)
    }

    /// The orbits of `points` of `model` with swimmer 2's ratios `pair`: under
    /// {1, M} only when the swimmers differ.
    pub fn with_parameters(model: ModelKind, pair: PairParameters, points: &'a [[f64; 3]]) -> Self {
        let identical = pair.is_identical();
        let mut first: HashMap<[u64; 3], usize> = HashMap::with_capacity(points.len());
        for (i, &q) in points.iter().enumerate() {
            first.entry(key(q)).or_insert(i);
        }
        let reps = points
            .iter()
            .enumerate()
            .map(|(i, &q)| representative(&first, i, q, identical))
            .collect();
        PlanarOrbits {
            points,
            model,
            pair,
            reps,
        }
    }

    /// The representative of point `i` and the image that maps it to point `i`.
    pub fn of(&self, i: usize) -> (usize, Image) {
        self.reps[i]
    }

    /// The number of orbits (of points computed by a full sweep).
    pub fn count(&self) -> usize {
        self.reps
            .iter()
            .enumerate()
            .filter(|(i, r)| r.0 == *i)
            .count()
    }
}

/// The smallest index of the orbit of point `i` (`q`), with its image.
fn representative(
    first: &HashMap<[u64; 3], usize>,
    i: usize,
    q: [f64; 3],
    identical: bool,
) -> (usize, Image) {
    if !q.iter().all(|v| v.is_finite()) {
        return (i, Image::Same);
    }
    Image::of(q, identical)
        .iter()
        .filter_map(|&g| first.get(&key(g.apply(q))).map(|&j| (j, g)))
        .min_by_key(|&(j, _)| j)
        .unwrap_or((i, Image::Same))
}

impl Orbits<Classification> for PlanarOrbits<'_> {
    fn representative(&self, index: usize) -> usize {
        self.reps[index].0
    }

    fn fill(&self, index: usize, representative: &Classification) -> Classification {
        let (rep, image) = self.reps[index];
        let mut c = image.map(self.points[rep], representative);
        c.residual = residual(self.model, self.pair, self.points[index]);
        c
    }
}

/// |F(q)|, as the classifier computes it.
fn residual(model: ModelKind, params: PairParameters, q: [f64; 3]) -> f64 {
    let f = crate::with_pair!(model, params, pair => pair.field(&q));
    f.iter().map(|v| v * v).sum::<f64>().sqrt()
}
