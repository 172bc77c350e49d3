//! Hydrodynamic milling: a ring of N identical swimmers chasing each other round a
//! circle, as a relative equilibrium of the N-swimmer field in the co-rotating frame.
//!
//! The ring: swimmer k at angle φ_k = 2πk/N on the circle of radius R, its heading
//! tilted by ψ from the tangent towards the centre (swimmer 0 at (R, 0) with
//! n₀ = (−sin ψ, cos ψ)); the N-fold symmetry makes every swimmer's velocity the
//! rotated copy of swimmer 0's, so the ring turns rigidly at Ω iff swimmer 0 has no
//! radial velocity and turns at the rate its tangential speed carries it round:
//!
//! ```text
//!   G(R, ψ) = (v₀ₓ, v₀ᵧ − ω₀ R) = 0,     Ω = ω₀,  period T = 2π/Ω,
//! ```
//!
//! solved by Newton's method (`cohesion_analysis::newton`, central-difference
//! Jacobian of G). Stability: the eigenvalues of the Jacobian of the field in the
//! co-rotating frame, F(x) − Ω J x (central differences), at the ring. Each
//! eigenvector is sorted by its symmetry: the cyclic shift S (swimmer k → k + 1 with
//! every vector rotated by 2π/N) commutes with the linearisation, so eigenvectors are
//! Bloch modes S v = e^{2πi m/N} v; m = 0 keeps the ring's symmetry, m ≠ 0 breaks it.
//! The rotation of the whole ring gives λ = 0 (m = 0), the translations λ = ±iΩ
//! (m = ±1), and each swimmer's |n| a zero (conserved).

use anyhow::{Context, Result, bail};
use cohesion_analysis::{NewtonOptions, newton, stability};
use cohesion_model::{FreeSwimmers, Kernel, Kernel2d, Kernel3d, Map, ModelKind, VectorField};
use plotters::style::RGBColor;

use cohesion_plot::chart::{Axes, Panel, Series, panels};

/// Arguments of `cohesion milling`.
#[derive(Clone, Debug, clap::Args)]
pub struct MillingArgs {
    /// Model: 3d (planar motion of 3D swimmers) or 2d.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Ring sizes, `lo:hi` (every N) or one N.
    #[arg(long, default_value = "3:24")]
    pub n: String,
    /// Compute the eigenvalues (O(N³); up to N = 200).
    #[arg(long)]
    pub stability: bool,
    /// Write the states as CSV.
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
    /// Plot R, Ω and the growth rates against N.
    #[arg(long)]
    pub plot: Option<std::path::PathBuf>,
}

/// The flat state of the ring (N, R, ψ), D = 2.
pub fn ring_state(n: usize, r: f64, psi: f64) -> Vec<f64> {
    let mut x = Vec::with_capacity(4 * n);
    let (sp, cp) = psi.sin_cos();
    for k in 0..n {
        let (s, c) = (std::f64::consts::TAU * k as f64 / n as f64).sin_cos();
        let (nx, ny) = (-sp, cp);
        x.extend([r * c, r * s, c * nx - s * ny, s * nx + c * ny]);
    }
    x
}

struct Condition<K: Kernel> {
    n: usize,
    field: FreeSwimmers<K, 2>,
}

impl<K: Kernel> Condition<K> {
    /// (v₀ₓ, v₀ᵧ − ω₀R) and ω₀.
    fn g(&self, r: f64, psi: f64) -> ([f64; 2], f64) {
        let x = ring_state(self.n, r, psi);
        let mut f = vec![0.0; x.len()];
        self.field.eval(0.0, &x, &mut f);
        // ω = ṅ · J n with J n = (−n_y, n_x).
        let omega = f[2] * (-x[3]) + f[3] * x[2];
        ([f[0], f[1] - omega * r], omega)
    }
}

impl<K: Kernel> Map for Condition<K> {
    fn inputs(&self) -> usize {
        2
    }
    fn outputs(&self) -> usize {
        2
    }
    fn eval(&self, z: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&self.g(z[0], z[1]).0);
    }
    fn jacobian(&self, z: &[f64], jac: &mut [f64]) {
        for j in 0..2 {
            let h = 1e-6 * (1.0 + z[j].abs());
            let (mut p, mut m) = ([z[0], z[1]], [z[0], z[1]]);
            p[j] += h;
            m[j] -= h;
            let (gp, gm) = (self.g(p[0], p[1]).0, self.g(m[0], m[1]).0);
            for i in 0..2 {
                jac[i + 2 * j] = (gp[i] - gm[i]) / (2.0 * h);
            }
        }
    }
}

/// A milling state with its stability.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Milling {
    /// Number of swimmers.
    pub n: usize,
    /// Radius R.
    pub radius: f64,
    /// Tilt ψ of the headings towards the centre, radians.
    pub tilt: f64,
    /// Rotation rate Ω.
    pub omega: f64,
    /// Period 2π/Ω.
    pub period: f64,
    /// |G| at the solution.
    pub residual: f64,
    /// Largest real part among the ring-symmetric modes (m = 0), trivial zeros excluded.
    pub growth_symmetric: Option<f64>,
    /// Largest real part among the symmetry-breaking modes (m ≠ 0), the translations
    /// (±iΩ) and |n| zeros excluded.
    pub growth_asymmetric: Option<f64>,
    /// The Bloch index m of the fastest-growing mode.
    pub fastest_mode: Option<usize>,
}

/// The milling state of `n` swimmers (Newton from a list of radii).
pub fn solve<K: Kernel>(n: usize) -> Result<Milling> {
    if n < 3 {
        bail!("a milling ring needs at least 3 swimmers, got {n}");
    }
    let cond = Condition::<K> {
        n,
        field: FreeSwimmers::new(n),
    };
    let circumference_per = [1.2, 1.6, 2.0, 1.0, 2.5, 3.0];
    let mut last = None;
    for s in circumference_per {
        let r0 = s * n as f64 / std::f64::consts::TAU;
        match newton(
            &cond,
            &[r0, 0.0],
            NewtonOptions {
                residual_tol: 1e-12,
                ..Default::default()
            },
        ) {
            Ok(rep)
                if rep.x[0] > 0.0
                    && cohesion_model::Contact::default()
                        .gap::<2>(&ring_state(n, rep.x[0], rep.x[1]))
                        .value
                        > 0.0 =>
            {
                let (g, omega) = cond.g(rep.x[0], rep.x[1]);
                return Ok(Milling {
                    n,
                    radius: rep.x[0],
                    tilt: rep.x[1],
                    omega,
                    period: std::f64::consts::TAU / omega.abs(),
                    residual: g[0].hypot(g[1]),
                    growth_symmetric: None,
                    growth_asymmetric: None,
                    fastest_mode: None,
                });
            }
            Ok(_) => {}
            Err(e) => last = Some(e),
        }
    }
    Err(anyhow::anyhow!(
        "no milling state found for N = {n}{}",
        last.map_or(String::new(), |e| format!(": {e}"))
    ))
}

/// The eigen-analysis of `m` in the co-rotating frame.
pub fn stability_of<K: Kernel>(m: &mut Milling) -> Result<()> {
    let n = m.n;
    let x = ring_state(n, m.radius, m.tilt);
    let field = FreeSwimmers::<K, 2>::new(n);
    let rot = |y: &[f64]| {
        let mut f = vec![0.0; y.len()];
        field.eval(0.0, y, &mut f);
        for c in 0..2 * n {
            let (a, b) = (y[2 * c], y[2 * c + 1]);
            f[2 * c] += m.omega * b;
            f[2 * c + 1] -= m.omega * a;
        }
        f
    };
    let dim = 4 * n;
    let mut jac = vec![0.0; dim * dim];
    for j in 0..dim {
        let h = 1e-6 * (1.0 + x[j].abs());
        let (mut p, mut q) = (x.clone(), x.clone());
        p[j] += h;
        q[j] -= h;
        let (fp, fq) = (rot(&p), rot(&q));
        for i in 0..dim {
            jac[i + dim * j] = (fp[i] - fq[i]) / (2.0 * h);
        }
    }
    let st = stability(&jac, dim, 1e-7)?;
    let (sr, cr) = (std::f64::consts::TAU / n as f64).sin_cos();
    let tol = 1e-5 * (1.0 + m.omega.abs());
    let (mut sym, mut asym, mut fastest): (Option<f64>, Option<f64>, Option<(f64, usize)>) =
        (None, None, None);
    for (lam, v) in st.eigenvalues.iter().zip(&st.eigenvectors) {
        // Bloch index: (S v)_k = R v_{k−1}; compare with v through the overlap.
        let mut num = [0.0, 0.0];
        for k in 0..n {
            let prev = (k + n - 1) % n;
            for b in 0..2 {
                let (vx, vy) = (v[4 * prev + 2 * b], v[4 * prev + 2 * b + 1]);
                // Rotate the complex 2-vector (vx, vy) by 2π/N.
                let rx = [cr * vx[0] - sr * vy[0], cr * vx[1] - sr * vy[1]];
                let ry = [sr * vx[0] + cr * vy[0], sr * vx[1] + cr * vy[1]];
                let (ux, uy) = (v[4 * k + 2 * b], v[4 * k + 2 * b + 1]);
                // num += conj(u) · Sv
                num[0] += ux[0] * rx[0] + ux[1] * rx[1] + uy[0] * ry[0] + uy[1] * ry[1];
                num[1] += ux[0] * rx[1] - ux[1] * rx[0] + uy[0] * ry[1] - uy[1] * ry[0];
            }
        }
        let phase = num[1].atan2(num[0]).rem_euclid(std::f64::consts::TAU);
        let mode = ((phase / std::f64::consts::TAU * n as f64).round() as usize) % n;
        let trivial = lam[0].abs() < tol
            && (lam[1].abs() < tol || (lam[1].abs() - m.omega.abs()).abs() < tol);
        if trivial {
            continue;
        }
        let slot = if mode == 0 { &mut sym } else { &mut asym };
        *slot = Some(slot.map_or(lam[0], |s: f64| s.max(lam[0])));
        if fastest.is_none_or(|(g, _)| lam[0] > g) {
            fastest = Some((lam[0], mode.min(n - mode)));
        }
    }
    m.growth_symmetric = sym;
    m.growth_asymmetric = asym;
    m.fastest_mode = fastest.map(|f| f.1);
    Ok(())
}

fn range(s: &str) -> Result<(usize, usize)> {
    let parse = |t: &str| -> Result<usize> {
        t.trim()
            .parse()
            .with_context(|| format!("--n: {t:?} is not a whole number"))
    };
    let (lo, hi) = match s.split_once(':') {
        Some((a, b)) => (parse(a)?, parse(b)?),
        None => (parse(s)?, parse(s)?),
    };
    if lo < 3 || hi < lo {
        bail!("--n must be N or lo:hi with 3 ≤ lo ≤ hi, got {s:?}");
    }
    Ok((lo, hi))
}

/// `cohesion milling`.
pub fn run(a: &MillingArgs) -> Result<()> {
    let (lo, hi) = range(&a.n)?;
    if a.stability && hi > 200 {
        bail!("--stability is O(N³): at most N = 200, got {hi}");
    }
    let mut rows = Vec::new();
    if a.model == ModelKind::Ring {
        bail!("milling is for the source–sink models (--model 3d or 2d)");
    }
    for n in lo..=hi {
        let found = match a.model {
            ModelKind::ThreeD => solve::<Kernel3d>(n),
            _ => solve::<Kernel2d>(n),
        };
        let mut m = match found {
            Ok(m) => m,
            Err(e) => {
                println!("N = {n:>3}: {e:#}");
                continue;
            }
        };
        if a.stability {
            match a.model {
                ModelKind::ThreeD => stability_of::<Kernel3d>(&mut m)?,
                _ => stability_of::<Kernel2d>(&mut m)?,
            }
        }
        println!(
            "N = {n:>3}: R = {:.9}, tilt {:.6} rad, Ω = {:.9}, period {:.6}, residual {:.1e}{}",
            m.radius,
            m.tilt,
            m.omega,
            m.period,
            m.residual,
            match (m.growth_symmetric, m.growth_asymmetric) {
                (Some(s), Some(b)) => format!(
                    "; growth: symmetric {s:.4e}, symmetry-breaking {b:.4e} (fastest m = {})",
                    m.fastest_mode.unwrap_or(0)
                ),
                _ => String::new(),
            }
        );
        rows.push(m);
    }
    if rows.is_empty() {
        bail!("no milling state found for N = {lo}..{hi}");
    }
    if let Some(p) = &a.out {
        let mut s = String::from(
            "n,radius,tilt,omega,period,residual,growth_symmetric,growth_asymmetric,fastest_mode\n",
        );
        for m in &rows {
            let o = |v: Option<f64>| v.map_or(String::new(), |x| x.to_string());
            s.push_str(&format!(
                "{},{},{},{},{},{},{},{},{}\n",
                m.n,
                m.radius,
                m.tilt,
                m.omega,
                m.period,
                m.residual,
                o(m.growth_symmetric),
                o(m.growth_asymmetric),
                m.fastest_mode.map_or(String::new(), |v| v.to_string())
            ));
        }
        std::fs::write(p, s).with_context(|| format!("cannot write {}", p.display()))?;
    }
    if let Some(p) = &a.plot {
        let series = |name: &str, f: &dyn Fn(&Milling) -> Option<f64>, c: RGBColor| Series {
            name: name.into(),
            points: rows
                .iter()
                .filter_map(|m| f(m).map(|v| (m.radius, v)))
                .collect(),
            colour: c,
            dashed: false,
            markers: true,
        };
        let mut ps = vec![Panel {
            title: "rotation rate against radius (N = lo..hi)".into(),
            labels: ("R / ℓ".into(), "Ω / (U/ℓ)".into()),
            series: vec![series("Ω", &|m| Some(m.omega), RGBColor(0, 114, 178))],
            axes: Axes::Linear(false),
        }];
        if a.stability {
            ps.push(Panel {
                title: "largest growth rate by symmetry".into(),
                labels: ("R / ℓ".into(), "max Re λ".into()),
                series: vec![
                    series(
                        "ring-symmetric (m = 0)",
                        &|m| m.growth_symmetric,
                        RGBColor(0, 158, 115),
                    ),
                    series(
                        "symmetry-breaking (m ≠ 0)",
                        &|m| m.growth_asymmetric,
                        RGBColor(213, 60, 60),
                    ),
                ],
                axes: Axes::Linear(false),
            });
        }
        crate::files::write_svg(
            p,
            panels(
                &format!("{} model: hydrodynamic milling", a.model),
                &ps,
                (1300, 560),
            ),
        )?;
    }
    Ok(())
}
