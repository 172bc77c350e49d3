//! Forward-mode automatic differentiation: real numbers that carry their gradient.
//!
//! A [`Dual<N>`] is v + Σₖ dₖ εₖ with εⱼεₖ = 0: arithmetic on it propagates the N
//! directional derivatives of every intermediate value by the chain rule, so a
//! function written once over [`Real`] gives, evaluated on duals seeded with the unit
//! vectors, its value and its exact Jacobian (to round-off, with no step size). This
//! is forward accumulation (A. Griewank and A. Walther, *Evaluating Derivatives*,
//! 2nd ed., SIAM 2008, §3.1). The closed-form vortex-ring field ([`crate::ring`]) is
//! written over [`Real`] for its Jacobian.
//!
//! Branches on values (iteration stopping rules, series cut-offs) use [`Real::value`];
//! within each branch the derivative is that of the formula evaluated.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// The operations a function must use to be differentiable by [`Dual`]: field
/// arithmetic, square root, sine and cosine, with `f64` constants.
pub trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Mul<f64, Output = Self>
{
    /// The constant c (zero derivative).
    fn constant(c: f64) -> Self;
    /// The value, without derivatives.
    fn value(&self) -> f64;
    /// √x.
    fn sqrt(self) -> Self;
    /// (sin x, cos x).
    fn sin_cos(self) -> (Self, Self);
}

impl Real for f64 {
    fn constant(c: f64) -> Self {
        c
    }
    fn value(&self) -> f64 {
        *self
    }
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    fn sin_cos(self) -> (Self, Self) {
        f64::sin_cos(self)
    }
}

/// A value with N directional derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<const N: usize> {
    /// The value.
    pub v: f64,
    /// The derivatives.
    pub d: [f64; N],
}

impl<const N: usize> Dual<N> {
    /// The k-th independent variable with value v: ∂/∂xₖ = 1.
    pub fn variable(v: f64, k: usize) -> Self {
        let mut d = [0.0; N];
        d[k] = 1.0;
        Dual { v, d }
    }

    /// The chain rule for a function with value f and derivative f′ at v.
    fn chain(self, f: f64, df: f64) -> Self {
        Dual {
            v: f,
            d: self.d.map(|x| df * x),
        }
    }
}

impl<const N: usize> Add for Dual<N> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Dual {
            v: self.v + o.v,
            d: std::array::from_fn(|k| self.d[k] + o.d[k]),
        }
    }
}

impl<const N: usize> Sub for Dual<N> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Dual {
            v: self.v - o.v,
            d: std::array::from_fn(|k| self.d[k] - o.d[k]),
        }
    }
}

// The product and quotient rules mix the operations (clippy's suspicion is the point).
#[allow(clippy::suspicious_arithmetic_impl)]
impl<const N: usize> Mul for Dual<N> {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Dual {
            v: self.v * o.v,
            d: std::array::from_fn(|k| self.d[k] * o.v + self.v * o.d[k]),
        }
    }
}

#[allow(clippy::suspicious_arithmetic_impl)]
impl<const N: usize> Div for Dual<N> {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        let q = self.v / o.v;
        Dual {
            v: q,
            d: std::array::from_fn(|k| (self.d[k] - q * o.d[k]) / o.v),
        }
    }
}

impl<const N: usize> Neg for Dual<N> {
    type Output = Self;
    fn neg(self) -> Self {
        Dual {
            v: -self.v,
            d: self.d.map(|x| -x),
        }
    }
}

impl<const N: usize> Add<f64> for Dual<N> {
    type Output = Self;
    fn add(self, c: f64) -> Self {
        Dual {
            v: self.v + c,
            d: self.d,
        }
    }
}

impl<const N: usize> Mul<f64> for Dual<N> {
    type Output = Self;
    fn mul(self, c: f64) -> Self {
        Dual {
            v: self.v * c,
            d: self.d.map(|x| x * c),
        }
    }
}

impl<const N: usize> Real for Dual<N> {
    fn constant(c: f64) -> Self {
        Dual { v: c, d: [0.0; N] }
    }
    fn value(&self) -> f64 {
        self.v
    }
    fn sqrt(self) -> Self {
        let r = self.v.sqrt();
        self.chain(r, 0.5 / r)
    }
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.v.sin_cos();
        (self.chain(s, c), self.chain(c, -s))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// f(x, y) = sin(x)·√(x² + y) / (1 + y): derivatives against the hand-derived ones.
    fn f<T: Real>(x: T, y: T) -> T {
        let (s, _) = x.sin_cos();
        s * (x * x + y).sqrt() / (y + 1.0)
    }

    #[test]
    fn gradient_matches_the_hand_derivative() {
        let (x, y) = (0.7, 1.3);
        let g = f(Dual::<2>::variable(x, 0), Dual::<2>::variable(y, 1));
        let r = (x * x + y).sqrt();
        let (s, c) = x.sin_cos();
        let dfdx = (c * r + s * x / r) / (1.0 + y);
        let dfdy = s * (0.5 / r / (1.0 + y) - r / (1.0 + y).powi(2));
        assert!((g.v - f(x, y)).abs() < 1e-15);
        assert!((g.d[0] - dfdx).abs() < 1e-14, "{} vs {dfdx}", g.d[0]);
        assert!((g.d[1] - dfdy).abs() < 1e-14, "{} vs {dfdy}", g.d[1]);
    }
}
