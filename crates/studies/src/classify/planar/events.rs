//! The event functions of the planar classifier: contact, divergence, crossings of a
//! reversor's fixed set, and their restrictions to the invariant co-linear line.

use cohesion_model::symmetry::FixedSet;
use cohesion_model::{Contact, Direction, EventFunction, PairModel, VectorField};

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

/// Crossings of a reversor's fixed set: recorded, and terminal at the `.1`-th
/// crossing (the second return, which proves periodicity, counting those before this
/// integration).
pub(super) struct Section(pub(super) FixedSet, pub(super) usize);
impl EventFunction for Section {
    fn name(&self) -> &str {
        match self.0 {
            FixedSet::R => "Fix(R)",
            FixedSet::MR => "Fix(MR)",
        }
    }
    fn terminal_occurrence(&self) -> usize {
        self.1
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        self.0.sigma(x).0
    }
}

/// The motion on the invariant co-linear line Δx = 0, Δθ = π: y' = F_y(0, y, π).
pub(super) struct ColinearOpposed<P>(pub(super) P);
impl<P: PairModel> VectorField for ColinearOpposed<P> {
    fn dim(&self) -> usize {
        1
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        dxdt[0] = self.0.field(&[0.0, x[0], std::f64::consts::PI])[1];
    }
}

/// Convergence to the facing equilibrium: |F| below the tolerance.
pub(super) struct Converged<'a, P>(pub(super) &'a ColinearOpposed<P>, pub(super) f64);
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

/// Contact on the co-linear line (the state is Δy).
pub(super) struct LineCollision<P>(pub(super) Contact, pub(super) P);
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

/// Divergence on the co-linear line: |Δy| above the radius.
pub(super) struct LineDivergence(pub(super) f64);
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
