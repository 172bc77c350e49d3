//! The reduced pair field as a field F(q, μ) in one of its ratios.

use cohesion_analysis::bifurcation::ParameterField;
use cohesion_model::{Kernel, PairParameters, PlanarPair};

use crate::pair::PairParameter;

/// F(q; μ): the planar pair with `parameter` = μ and the other ratio as in `base`.
#[derive(Clone, Copy, Debug)]
pub struct PairInParameter<K: Kernel> {
    /// The ratio that is μ.
    pub parameter: PairParameter,
    /// The other ratio's value (the varied one is replaced by μ).
    pub base: PairParameters,
    _kernel: std::marker::PhantomData<K>,
}

impl<K: Kernel> PairInParameter<K> {
    /// The field in `parameter`, the other ratio from `base`.
    pub fn new(parameter: PairParameter, base: PairParameters) -> Self {
        PairInParameter {
            parameter,
            base,
            _kernel: std::marker::PhantomData,
        }
    }

    /// The pair at μ. Inside an iteration μ may leave the checked range a little;
    /// the field's formulas hold for every positive ratio, so it is not re-checked.
    pub fn pair(&self, mu: f64) -> PlanarPair<K> {
        let mut p = self.base;
        match self.parameter {
            PairParameter::SpeedRatio => p.speed_ratio = mu,
            PairParameter::LengthRatio => p.length_ratio = mu,
        }
        PlanarPair::with_parameters(p)
    }

    fn all(&self, x: &[f64], mu: f64) -> ([f64; 3], [[f64; 3]; 3], [[f64; 3]; 2]) {
        self.pair(mu)
            .field_and_parameter_derivatives(&[x[0], x[1], x[2]])
    }
}

impl<K: Kernel> ParameterField for PairInParameter<K> {
    fn dim(&self) -> usize {
        3
    }
    fn eval(&self, x: &[f64], mu: f64, f: &mut [f64]) {
        f.copy_from_slice(&self.pair(mu).field(&[x[0], x[1], x[2]]));
    }
    fn jacobian(&self, x: &[f64], mu: f64, jac: &mut [f64]) {
        let (_, j, _) = self.all(x, mu);
        for (c, col) in jac.chunks_exact_mut(3).enumerate() {
            for (r, v) in col.iter_mut().enumerate() {
                *v = j[r][c];
            }
        }
    }
    fn parameter_derivative(&self, x: &[f64], mu: f64, dmu: &mut [f64]) {
        let (_, _, dp) = self.all(x, mu);
        dmu.copy_from_slice(&dp[self.parameter.index()]);
    }
}
