//! scratch
use cohesion_model::VectorField;
use cohesion_model::fmm::{FmmParams, FmmSwimmers};
use std::time::Instant;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args[1].parse().unwrap();
    let x = cohesion_model::pack(&cohesion_model::school::sphere(n, 0.05, 1.05, 0.2, 1).unwrap());
    let f = FmmSwimmers {
        n,
        params: FmmParams::for_accuracy(1e-6),
    };
    for _ in 0..2 {
        let t = Instant::now();
        let w = f.induced(&x);
        let t1 = t.elapsed().as_secs_f64();
        let mut o = vec![0.0; x.len()];
        let t = Instant::now();
        f.eval(0.0, &x, &mut o);
        let t2 = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let g = cohesion_model::Contact::default().gap::<3>(&x);
        let t3 = t.elapsed().as_secs_f64();
        println!(
            "induced {t1:.3} eval {t2:.3} gap {t3:.3} ({} {})",
            w.len(),
            g.value
        );
    }
}
