//! The stages of a DOP853 step, the starting step and the three extra stages of the
//! dense output (HNW I, §II.10 and `dop853.f`), for either state storage: the same
//! arithmetic, component by component in the same order.

use cohesion_model::VectorField;

use super::Dop853;
use crate::dop853_tableau::*;
use crate::state::StateStorage;

/// `dop_stage!(f, t, h, x, k, tmp; dst, c, [(a, j), …])`: stage `dst` of a step of
/// size h from (t, x), k_dst = f(t + c h, x + h Σ a k_j), the sum in the order given
/// (`tmp` holds the argument).
macro_rules! dop_stage {
    ($f:ident, $t:ident, $h:ident, $x:ident, $k:ident, $tmp:ident;
     $dst:expr, $c:expr, [$(($a:expr, $j:expr)),*]) => {{
        for i in 0..$x.len() {
            $tmp[i] = $x[i] + $h * (0.0 $(+ $a * $k[$j].as_ref()[i])*);
        }
        $f.eval($t + $c * $h, $tmp, $k[$dst].as_mut());
    }};
}

impl<S: StateStorage> Dop853<S> {
    /// Starting step (HNW I, §II.4, as in `dop853.f`'s `hinit`).
    pub(super) fn initial_step<F: VectorField + ?Sized>(
        &mut self,
        f: &F,
        dir: f64,
        span: f64,
    ) -> f64 {
        let (x0, f0) = (self.x.as_ref(), self.k[0].as_ref());
        let n = x0.len();
        let (mut dnf, mut dny) = (0.0, 0.0);
        for i in 0..n {
            let sk = self.opts.atol + self.opts.rtol * x0[i].abs();
            dnf += (f0[i] / sk).powi(2);
            dny += (x0[i] / sk).powi(2);
        }
        let h_max = self.opts.h_max.min(span);
        let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
            1e-6
        } else {
            (dny / dnf).sqrt() * 0.01
        };
        h = h.min(h_max);
        let tmp = self.tmp.as_mut();
        for i in 0..n {
            tmp[i] = x0[i] + dir * h * f0[i];
        }
        // Stage 2's storage is free before the first step.
        let f1 = self.k[1].as_mut();
        f.eval(self.t + dir * h, tmp, f1);
        self.stats.evaluations += 1;
        let (f1, f0) = (self.k[1].as_ref(), self.k[0].as_ref());
        let mut der2 = 0.0;
        for i in 0..n {
            let sk = self.opts.atol + self.opts.rtol * x0[i].abs();
            der2 += ((f1[i] - f0[i]) / sk).powi(2);
        }
        let der2 = der2.sqrt() / h;
        let der12 = der2.abs().max(dnf.sqrt());
        let h1 = if !der12.is_finite() {
            h * 1e-3
        } else if der12 <= 1e-15 {
            1e-6_f64.max(h * 1e-3)
        } else {
            (0.01 / der12).powf(1.0 / 8.0)
        };
        (100.0 * h).min(h1).min(h_max)
    }

    /// The twelve stages of a step of size `h` from `(t, x)`; writes the new point
    /// into `tmp` and returns the error measure.
    // Long: the twelve stages of the Dormand–Prince 8(5,3) tableau, written out as in
    // Hairer, Nørsett & Wanner; a loop over the tableau would hide the structure.
    pub(super) fn attempt<F: VectorField + ?Sized>(&mut self, f: &F, h: f64) -> f64 {
        let t = self.t;
        let x = self.x.as_ref();
        let n = x.len();
        let k = &mut self.k;
        let tmp = self.tmp.as_mut();
        macro_rules! stage {
            ($($stage:tt)*) => { dop_stage!(f, t, h, x, k, tmp; $($stage)*) };
        }
        stage!(1, C2, [(A21, 0)]);
        stage!(2, C3, [(A31, 0), (A32, 1)]);
        stage!(3, C4, [(A41, 0), (A43, 2)]);
        stage!(4, C5, [(A51, 0), (A53, 2), (A54, 3)]);
        stage!(5, C6, [(A61, 0), (A64, 3), (A65, 4)]);
        stage!(6, C7, [(A71, 0), (A74, 3), (A75, 4), (A76, 5)]);
        stage!(7, C8, [(A81, 0), (A84, 3), (A85, 4), (A86, 5), (A87, 6)]);
        stage!(
            8,
            C9,
            [(A91, 0), (A94, 3), (A95, 4), (A96, 5), (A97, 6), (A98, 7)]
        );
        stage!(
            9,
            C10,
            [
                (A101, 0),
                (A104, 3),
                (A105, 4),
                (A106, 5),
                (A107, 6),
                (A108, 7),
                (A109, 8)
            ]
        );
        stage!(
            10,
            C11,
            [
                (A111, 0),
                (A114, 3),
                (A115, 4),
                (A116, 5),
                (A117, 6),
                (A118, 7),
                (A119, 8),
                (A1110, 9)
            ]
        );
        stage!(
            11,
            1.0,
            [
                (A121, 0),
                (A124, 3),
                (A125, 4),
                (A126, 5),
                (A127, 6),
                (A128, 7),
                (A129, 8),
                (A1210, 9),
                (A1211, 10)
            ]
        );
        self.stats.evaluations += 11;
        let k = k.each_ref().map(|v| v.as_ref());
        let (mut err5, mut err3) = (0.0, 0.0);
        for i in 0..n {
            let b = B1 * k[0][i]
                + B6 * k[5][i]
                + B7 * k[6][i]
                + B8 * k[7][i]
                + B9 * k[8][i]
                + B10 * k[9][i]
                + B11 * k[10][i]
                + B12 * k[11][i];
            tmp[i] = x[i] + h * b;
            let e3 = b - BHH1 * k[0][i] - BHH2 * k[8][i] - BHH3 * k[11][i];
            let e5 = ER1 * k[0][i]
                + ER6 * k[5][i]
                + ER7 * k[6][i]
                + ER8 * k[7][i]
                + ER9 * k[8][i]
                + ER10 * k[9][i]
                + ER11 * k[10][i]
                + ER12 * k[11][i];
            let sk = self.opts.atol + self.opts.rtol * x[i].abs().max(tmp[i].abs());
            err3 += (e3 / sk).powi(2);
            err5 += (e5 / sk).powi(2);
        }
        if self.opts.fixed_step.is_some() {
            return if tmp.iter().all(|v| v.is_finite()) {
                0.0
            } else {
                f64::NAN
            };
        }
        let mut deno = err5 + 0.01 * err3;
        if deno <= 0.0 {
            deno = 1.0;
        }
        h.abs() * err5 * (1.0 / (n as f64 * deno)).sqrt()
    }

    pub(super) fn prepare_dense<F: VectorField + ?Sized>(&mut self, f: &F) {
        let (t, h) = (self.t_prev, self.h_did);
        let x = self.x_prev.as_ref();
        let n = x.len();
        let k = &mut self.k;
        let tmp = self.tmp.as_mut();
        macro_rules! stage {
            ($($stage:tt)*) => { dop_stage!(f, t, h, x, k, tmp; $($stage)*) };
        }
        stage!(
            13,
            C14,
            [
                (A141, 0),
                (A147, 6),
                (A148, 7),
                (A149, 8),
                (A1410, 9),
                (A1411, 10),
                (A1412, 11),
                (A1413, 12)
            ]
        );
        stage!(
            14,
            C15,
            [
                (A151, 0),
                (A156, 5),
                (A157, 6),
                (A158, 7),
                (A1511, 10),
                (A1512, 11),
                (A1513, 12),
                (A1514, 13)
            ]
        );
        stage!(
            15,
            C16,
            [
                (A161, 0),
                (A166, 5),
                (A167, 6),
                (A168, 7),
                (A169, 8),
                (A1613, 12),
                (A1614, 13),
                (A1615, 14)
            ]
        );
        self.stats.evaluations += 3;
        const STAGES: [usize; 12] = [0, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15];
        let k = k.each_ref().map(|v| v.as_ref());
        let x_new = self.x.as_ref();
        let cont = self.cont.each_mut().map(|c| c.as_mut());
        for i in 0..n {
            let ydiff = x_new[i] - x[i];
            let bspl = h * k[0][i] - ydiff;
            cont[0][i] = x[i];
            cont[1][i] = ydiff;
            cont[2][i] = bspl;
            cont[3][i] = ydiff - h * k[12][i] - bspl;
        }
        // cont[4 + r] = h Σ_j D[r][j] k[STAGES[j]], summed in the order of j for each
        // component (a loop over the components innermost).
        for (r, row) in D.iter().enumerate() {
            let c = &mut cont[4 + r][..n];
            c.fill(0.0);
            for (w, &j) in row.iter().zip(STAGES.iter()) {
                for (ci, kj) in c.iter_mut().zip(&k[j][..n]) {
                    *ci += w * kj;
                }
            }
            c.iter_mut().for_each(|ci| *ci *= h);
        }
        self.dense_ready = true;
    }
}
