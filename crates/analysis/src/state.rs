//! Where an integrator keeps its state vectors: a `Vec<f64>` for a dimension known
//! only at run time, or a `[f64; N]` for one known when the program is compiled.
//!
//! The arithmetic of a step is the same code for both, component by component in
//! the same order, so the two give bit-identical solutions. With an array every
//! loop over the components has a constant trip count: the compiler unrolls it and
//! drops the bounds checks, which for the small systems of the classifiers (n = 1 on
//! the invariant line, 3 for the reduced pair, 6 with the lab frame, 18 for the
//! non-planar pair with its frame) is much of the integrator's own cost.

/// The storage of one state vector (see the module documentation).
pub trait StateStorage: AsRef<[f64]> + AsMut<[f64]> + Clone + std::fmt::Debug {
    /// The one dimension this storage holds, if it is fixed (`Some(N)` for `[f64; N]`).
    const FIXED: Option<usize>;

    /// A buffer before any dimension is set (empty, or N zeros).
    fn empty() -> Self;

    /// Sets the buffer to `n` zeros. For a fixed size `n` must be that size: the
    /// integrators check [`FIXED`](Self::FIXED) against the field's dimension before
    /// they call it (an error, not a call with another size).
    fn zeros(&mut self, n: usize);

    /// Sets the buffer to a copy of `v` (of a length [`zeros`](Self::zeros) accepts).
    fn assign(&mut self, v: &[f64]);
}

impl StateStorage for Vec<f64> {
    const FIXED: Option<usize> = None;
    fn empty() -> Self {
        Vec::new()
    }
    fn zeros(&mut self, n: usize) {
        self.clear();
        self.resize(n, 0.0);
    }
    fn assign(&mut self, v: &[f64]) {
        self.clear();
        self.extend_from_slice(v);
    }
}

impl<const N: usize> StateStorage for [f64; N] {
    const FIXED: Option<usize> = Some(N);
    fn empty() -> Self {
        [0.0; N]
    }
    fn zeros(&mut self, n: usize) {
        debug_assert_eq!(n, N);
        self.fill(0.0);
    }
    fn assign(&mut self, v: &[f64]) {
        self.copy_from_slice(v);
    }
}

#[cfg(test)]
mod tests {
    use super::StateStorage;

    #[test]
    fn both_storages_hold_what_they_are_given() {
        let mut v = <Vec<f64> as StateStorage>::empty();
        v.zeros(3);
        assert_eq!(v, [0.0; 3]);
        v.assign(&[1.0, 2.0]);
        assert_eq!(v, [1.0, 2.0]);
        let mut a = <[f64; 2]>::empty();
        a.assign(&[3.0, 4.0]);
        assert_eq!(a, [3.0, 4.0]);
        a.zeros(2);
        assert_eq!(a, [0.0; 2]);
        assert_eq!(<[f64; 2]>::FIXED, Some(2));
        assert_eq!(<Vec<f64>>::FIXED, None);
    }
}
