//! Derivatives by finite differences for the defining systems and normal forms.
//!
//! * [`FdMap`]: a [`Map`] from a residual alone, its Jacobian by central differences
//!   with steps h = 6·10⁻⁶ (1 + |zₖ|) ≈ ε^{1/3} (error ~10⁻¹⁰ relative, which only
//!   slows Newton's quadratic convergence to a fast linear one; the root, set by the
//!   residual, is unaffected);
//! * [`bilinear`], [`trilinear`]: the multilinear forms B(u, v) = D²F(x)[u, v] and
//!   C(u, v, w) = D³F(x)[u, v, w] from central differences of the *analytic*
//!   Jacobian along v (and w), with one Richardson extrapolation (steps h and 2h,
//!   error O(h⁴)): B with h = 10⁻³, C with h = 2·10⁻³ (Kuznetsov, *Elements of
//!   Applied Bifurcation Theory*, 3rd ed., §10.2, on evaluating normal-form
//!   coefficients with difference approximations of the multilinear forms).
//!   Complex arguments are expanded by multilinearity into real ones.

use cohesion_model::Map;
use nalgebra::DVector;

use super::field::ParameterField;

/// A square or rectangular system given by its residual; Jacobian by central
/// differences.
pub struct FdMap<R> {
    /// Number of unknowns.
    pub inputs: usize,
    /// Number of equations.
    pub outputs: usize,
    /// The residual.
    pub residual: R,
}

impl<R: Fn(&[f64]) -> Vec<f64>> Map for FdMap<R> {
    fn inputs(&self) -> usize {
        self.inputs
    }
    fn outputs(&self) -> usize {
        self.outputs
    }
    fn eval(&self, z: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&(self.residual)(z));
    }
    fn jacobian(&self, z: &[f64], jac: &mut [f64]) {
        let m = self.outputs;
        let mut zp = z.to_vec();
        for k in 0..self.inputs {
            let h = 6e-6 * (1.0 + z[k].abs());
            zp[k] = z[k] + h;
            let gp = (self.residual)(&zp);
            zp[k] = z[k] - h;
            let gm = (self.residual)(&zp);
            zp[k] = z[k];
            for i in 0..m {
                jac[i + m * k] = (gp[i] - gm[i]) / (2.0 * h);
            }
        }
    }
}

/// A complex vector as its real and imaginary parts.
pub type CVec = (DVector<f64>, DVector<f64>);

fn jac_times<P: ParameterField + ?Sized>(
    f: &P,
    x: &DVector<f64>,
    mu: f64,
    u: &DVector<f64>,
) -> DVector<f64> {
    let n = f.dim();
    let mut j = vec![0.0; n * n];
    f.jacobian(x.as_slice(), mu, &mut j);
    nalgebra::DMatrix::from_column_slice(n, n, &j) * u
}

fn real_b<P: ParameterField + ?Sized>(
    f: &P,
    x: &DVector<f64>,
    mu: f64,
    u: &DVector<f64>,
    v: &DVector<f64>,
) -> DVector<f64> {
    let d = |h: f64| {
        (jac_times(f, &(x + v * h), mu, u) - jac_times(f, &(x - v * h), mu, u)) / (2.0 * h)
    };
    let h = 1e-3;
    (d(h) * 4.0 - d(2.0 * h)) / 3.0
}

fn real_c<P: ParameterField + ?Sized>(
    f: &P,
    x: &DVector<f64>,
    mu: f64,
    [u, v, w]: [&DVector<f64>; 3],
) -> DVector<f64> {
    let d = |h: f64| {
        let jp = |a: f64, b: f64| jac_times(f, &(x + v * a + w * b), mu, u);
        (jp(h, h) - jp(h, -h) - jp(-h, h) + jp(-h, -h)) / (4.0 * h * h)
    };
    let h = 2e-3;
    (d(h) * 4.0 - d(2.0 * h)) / 3.0
}

/// i^k as (re, im).
fn i_pow(k: usize) -> (f64, f64) {
    [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)][k % 4]
}

/// Σ over the real/imaginary parts of each argument, with the factor i^(number of
/// imaginary parts taken): a real multilinear form extended to complex arguments.
fn expand(args: &[&CVec], form: impl Fn(&[&DVector<f64>]) -> DVector<f64>) -> CVec {
    let n = args[0].0.len();
    let (mut re, mut im) = (DVector::zeros(n), DVector::zeros(n));
    for bits in 0..(1usize << args.len()) {
        let parts: Vec<&DVector<f64>> = (args.iter().enumerate())
            .map(|(k, a)| if bits >> k & 1 == 1 { &a.1 } else { &a.0 })
            .collect();
        let (cr, ci) = i_pow(bits.count_ones() as usize);
        let val = form(&parts);
        re += &val * cr;
        im += &val * ci;
    }
    (re, im)
}

/// B(u, v) = D²_x F(x, μ)[u, v] for complex u, v.
pub fn bilinear<P: ParameterField + ?Sized>(
    f: &P,
    x: &DVector<f64>,
    mu: f64,
    u: &CVec,
    v: &CVec,
) -> CVec {
    expand(&[u, v], |p| real_b(f, x, mu, p[0], p[1]))
}

/// C(u, v, w) = D³_x F(x, μ)[u, v, w] for complex u, v, w.
pub fn trilinear<P: ParameterField + ?Sized>(
    f: &P,
    x: &DVector<f64>,
    mu: f64,
    u: &CVec,
    v: &CVec,
    w: &CVec,
) -> CVec {
    expand(&[u, v, w], |p| real_c(f, x, mu, [p[0], p[1], p[2]]))
}
