//! A pair model that counts its evaluations, for `cohesion bench`: the reduced field
//! (the integration of the classifier), the field with the kinematics (the lab-frame
//! reconstruction) and the kinematics alone (the heading reversals), each of which
//! has its own cost ([`crate::fieldcost`]).
//!
//! The counts are kept per thread (a [`Cell`] increment per call, no shared cache
//! line); [`Counts::of_this_thread`] read before and after a classification gives
//! its counts.

use std::cell::Cell;

use cohesion_model::{Contact, PairKinematics, PairModel, VectorField};

/// Calls of each kind.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counts {
    /// Calls of `field` (and of `eval`, the integrator's call of it).
    pub field: u64,
    /// Calls of `field_and_kinematics`.
    pub field_and_kinematics: u64,
    /// Calls of `kinematics`.
    pub kinematics: u64,
}

thread_local! {
    static COUNTS: Cell<Counts> = const { Cell::new(Counts { field: 0, field_and_kinematics: 0, kinematics: 0 }) };
}

fn bump(f: impl FnOnce(&mut Counts)) {
    COUNTS.with(|c| {
        let mut v = c.get();
        f(&mut v);
        c.set(v);
    });
}

impl Counts {
    /// The counts of the calling thread so far.
    pub fn of_this_thread() -> Counts {
        COUNTS.with(Cell::get)
    }

    /// The calls made since `before`.
    pub fn since(self, before: Counts) -> Counts {
        Counts {
            field: self.field - before.field,
            field_and_kinematics: self.field_and_kinematics - before.field_and_kinematics,
            kinematics: self.kinematics - before.kinematics,
        }
    }
}

/// `P`, counting its calls.
#[derive(Clone, Copy, Debug)]
pub struct Counted<P>(pub P);

impl<P: PairModel> VectorField for Counted<P> {
    fn dim(&self) -> usize {
        3
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        dxdt.copy_from_slice(&self.field(&[x[0], x[1], x[2]]));
    }
}

impl<P: PairModel> PairModel for Counted<P> {
    fn name(&self) -> &'static str {
        self.0.name()
    }
    fn field(&self, q: &[f64; 3]) -> [f64; 3] {
        bump(|c| c.field += 1);
        self.0.field(q)
    }
    fn kinematics(&self, q: &[f64; 3]) -> PairKinematics {
        bump(|c| c.kinematics += 1);
        self.0.kinematics(q)
    }
    fn field_and_kinematics(&self, q: &[f64; 3]) -> ([f64; 3], PairKinematics) {
        bump(|c| c.field_and_kinematics += 1);
        self.0.field_and_kinematics(q)
    }
    fn gap(&self, contact: &Contact, q: &[f64; 3]) -> f64 {
        self.0.gap(contact, q)
    }
}
