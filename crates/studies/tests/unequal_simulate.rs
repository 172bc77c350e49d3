//! `simulate` of an unequal pair: the lab-frame run of the N-swimmer field with
//! per-swimmer strengths, reduced to (Δx, Δy, Δθ), against the reduced pair field of
//! `PlanarPair::with_parameters` integrated directly — two independent codings of
//! the same model (`docs/model.md`, "Unequal swimmers").

use cohesion_analysis::{Dop853, IntegrateOptions, Sampling, integrate};
use cohesion_model::{Kernel2d, Kernel3d, ModelKind, PairParameters, PlanarPair};
use cohesion_studies::simulate::{Initial, RunOptions, simulate};

fn reduced_at(model: ModelKind, p: PairParameters, q0: [f64; 3], t: f64) -> [f64; 3] {
    let mut s = Dop853::with_tolerances(1e-12, 1e-13).unwrap();
    let opts = IntegrateOptions {
        max_steps: 1_000_000,
        sampling: Sampling::Ends,
    };
    let tr = match model {
        ModelKind::ThreeD => integrate(
            &PlanarPair::<Kernel3d>::with_parameters(p),
            &mut s,
            0.0,
            &q0,
            t,
            &[],
            opts,
        ),
        _ => integrate(
            &PlanarPair::<Kernel2d>::with_parameters(p),
            &mut s,
            0.0,
            &q0,
            t,
            &[],
            opts,
        ),
    }
    .unwrap();
    let e = tr.final_state();
    [e[0], e[1], e[2]]
}

#[test]
fn the_lab_run_of_an_unequal_pair_reduces_to_the_reduced_field() {
    let q0 = [1.5, 2.0, 0.3];
    let t = 3.0;
    for model in [ModelKind::ThreeD, ModelKind::TwoD] {
        for (u, l) in [(1.1, 1.0), (1.0, 0.8), (0.7, 1.3)] {
            let p = PairParameters::new(u, l).unwrap();
            let init = Initial::planar(model, q0).unwrap().with_pair(p).unwrap();
            let run = RunOptions {
                t_end: t,
                rtol: 1e-12,
                atol: 1e-13,
                no_divergence: true,
                ..RunOptions::default()
            };
            let out = simulate(init, &run).unwrap();
            assert_eq!(
                out.traj.t.last().copied(),
                Some(t),
                "{model} {u} {l}: ended early"
            );
            let lab = *out.reduced_series().unwrap().last().unwrap();
            let direct = reduced_at(model, p, q0, t);
            let identical = reduced_at(model, PairParameters::IDENTICAL, q0, t);
            for k in 0..3 {
                assert!(
                    (lab[k] - direct[k]).abs() < 1e-8,
                    "{model} u={u} λ={l}: {lab:?} vs {direct:?}"
                );
            }
            // The ratios matter: the identical pair ends elsewhere.
            let moved: f64 = (0..3).map(|k| (lab[k] - identical[k]).abs()).sum();
            assert!(moved > 1e-3, "{model} u={u} λ={l}: no effect ({moved})");
        }
    }
}

#[test]
fn ratios_are_refused_where_they_have_no_meaning() {
    let p = PairParameters::new(1.1, 1.0).unwrap();
    let ring = Initial::planar(ModelKind::Ring, [1.0, 1.0, 0.0]).unwrap();
    let e = ring.with_pair(p).unwrap_err().to_string();
    assert!(e.contains("u = 1.1"), "{e}");
    // Identical ratios change nothing.
    let a = Initial::planar(ModelKind::ThreeD, [1.0, 1.0, 0.0]).unwrap();
    assert_eq!(a.clone().with_pair(PairParameters::IDENTICAL).unwrap(), a);
}
