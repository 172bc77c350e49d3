//! The test problems' analytic derivatives F_x and F_μ against central differences
//! of F (step 1e-6: truncation ~1e-12, rounding ~1e-10), at points off their
//! special sets.

use cohesion_analysis::bifurcation::ParameterField;
use cohesion_analysis::bifurcation::problems::{
    Bautin, FoldNormalForm, NeutralSaddle, PitchforkNormalForm, QuadraticHopf, QuarticFold,
};
use cohesion_analysis::bifurcation::tubes::{RotatingTube, TwistedTube};

fn check<P: ParameterField>(name: &str, f: &P, x: &[f64], mu: f64) {
    let n = f.dim();
    let h = 1e-6;
    let eval = |x: &[f64], mu: f64| {
        let mut v = vec![0.0; n];
        f.eval(x, mu, &mut v);
        v
    };
    let (mut jac, mut dmu) = (vec![0.0; n * n], vec![0.0; n]);
    f.jacobian(x, mu, &mut jac);
    f.parameter_derivative(x, mu, &mut dmu);
    for c in 0..=n {
        let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
        let (mut mp, mut mm) = (mu, mu);
        if c < n {
            xp[c] += h;
            xm[c] -= h;
        } else {
            mp += h;
            mm -= h;
        }
        let (fp, fm) = (eval(&xp, mp), eval(&xm, mm));
        for r in 0..n {
            let fd = (fp[r] - fm[r]) / (2.0 * h);
            let an = if c < n { jac[r + n * c] } else { dmu[r] };
            assert!(
                (fd - an).abs() < 1e-7 * (1.0 + an.abs()),
                "{name}: ∂F{r}/∂z{c}: {an} vs {fd}"
            );
        }
    }
}

#[test]
fn analytic_derivatives_match_differences() {
    check("fold", &FoldNormalForm, &[0.7], 0.3);
    check("pitchfork", &PitchforkNormalForm, &[-0.4], 0.2);
    let centre = [[0.3, -0.2], [0.5, 0.25], [-0.7, 0.4]];
    let bautin = Bautin {
        omega: 2.0,
        a: -1.0,
        b: 0.3,
        mu_h: 0.12,
        k: 0.8,
        centre,
    };
    check("bautin", &bautin, &[0.5, -0.6], 0.2);
    check("quartic fold", &QuarticFold { beta: 0.7 }, &[0.6, 0.2], 0.1);
    check("neutral saddle", &NeutralSaddle, &[0.6, 0.2], 0.1);
    let qh = QuadraticHopf {
        omega: 1.5,
        p: [0.8, -1.1, 0.4, 0.3, -0.6],
        q: [-0.5, 0.9, 1.2, 0.7, -0.2],
    };
    check("quadratic hopf", &qh, &[0.3, -0.45], 0.1);
    check("twisted tube", &TwistedTube, &[0.9, 0.6, -0.2], 0.15);
    check(
        "rotating tube",
        &RotatingTube { beta: 0.3 },
        &[-0.9, 0.6, 0.2],
        -0.15,
    );
}
