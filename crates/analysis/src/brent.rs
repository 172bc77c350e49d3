//! Brent's method for a root of a scalar function on a bracketing interval.
//!
//! Reference: R. P. Brent, *Algorithms for Minimization without Derivatives*,
//! Prentice-Hall 1973, ch. 4 (procedure `zero`): inverse quadratic interpolation and
//! secant steps safeguarded by bisection, converging superlinearly and never slower
//! than bisection.
//!
//! Written here rather than taken from argmin's `BrentRoot` because event location
//! runs inside the integrator's step loop on a borrowed interpolant: this version
//! takes a `FnMut`, allocates nothing and stops at the resolution of the abscissa.

/// A root of `f` in the interval with end points `a`, `b`, where `f(a) = fa` and
/// `f(b) = fb` have opposite signs (or one is zero). Converges to within
/// `4 ε |x| + tol` of a sign change.
pub fn brent_root(
    mut f: impl FnMut(f64) -> f64,
    mut a: f64,
    mut b: f64,
    mut fa: f64,
    mut fb: f64,
    tol: f64,
) -> f64 {
    if fa == 0.0 {
        return a;
    }
    if fb == 0.0 {
        return b;
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let m = 0.5 * (c - b);
        if m.abs() <= tol1 || fb == 0.0 {
            return b;
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol1 * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = d;
            }
        } else {
            d = m;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(m) };
        fb = f(b);
    }
    b
}

#[cfg(test)]
mod tests {
    use super::brent_root;

    #[test]
    fn finds_sqrt2_to_machine_precision() {
        let f = |x: f64| x * x - 2.0;
        let r = brent_root(f, 0.0, 2.0, f(0.0), f(2.0), 0.0);
        assert!((r - 2f64.sqrt()).abs() <= 4.0 * f64::EPSILON);
    }

    #[test]
    fn reversed_bracket_and_flat_function() {
        let f = |x: f64| (x - 0.3).powi(3);
        let r = brent_root(f, 1.0, -1.0, f(1.0), f(-1.0), 0.0);
        assert!((r - 0.3).abs() < 1e-5, "{r}");
    }
}
