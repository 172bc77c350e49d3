//! `cohesion school`: N swimmers from an arrangement (or a file), integrated with the
//! paper's RK4 scheme or DOP853 on the direct N-body sum (parallel from
//! `cohesion_model::group::PARALLEL_FROM` swimmers), with the time series of the
//! group metrics (`cohesion_model::metrics`), snapshots, plots and a checkpoint to
//! resume from.
//!
//! The run advances in chunks of `--metrics-dt`; after each chunk the metrics are
//! appended (and flushed) to `metrics.csv`, and at every `--snapshot-dt` the state is
//! written to `snapshots/t<time>.csv` and to `checkpoint.json` (atomically). With
//! `--resume` a run continues from its checkpoint, dropping metric rows after it.
//! Collision policy (`--on-collision`): `stop` ends the run at the first contact of
//! two swimmers; `remove` takes the pair out and continues (every collision is in
//! `collisions.csv` with its time, the original indices, and the limiting distance;
//! the run stops when fewer than two would remain). The contact check uses a cell list
//! from `cohesion_model::contact::CELL_LIST_FROM` swimmers on.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use cohesion_analysis::{Dop853, IntegrateOptions, Rk4, Sampling, Termination, integrate};
use cohesion_model::metrics::{GroupMetrics, metrics};
use cohesion_model::school;
use cohesion_model::{Contact, FreeSwimmers, Kernel, Kernel2d, Kernel3d, ModelKind, Swimmer, pack};
use plotters::style::RGBColor;
use serde_json::json;

use crate::simulate::Scheme;
use cohesion_plot::chart::{Axes, Panel, Series, panels};

/// Arguments of `cohesion school` (also from a TOML file: `--config FILE`, see
/// [`crate::config`]).
#[derive(Clone, Debug, clap::Args, serde::Serialize)]
pub struct SchoolArgs {
    /// TOML file of options (keys: the long options); flags given here override it.
    #[arg(long, value_name = "FILE")]
    #[serde(skip)]
    pub config: Option<std::path::PathBuf>,
    /// Model: 3d or 2d.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// triangle, diamond, ring, octahedron (3D diamond lattice), sphere, or file.
    #[arg(long, default_value = "triangle")]
    pub arrangement: String,
    /// Rows of the triangle, widest row of the diamond, layers of the octahedron.
    #[arg(long, default_value_t = 3)]
    pub rows: usize,
    /// Lattice spacing (body lengths).
    #[arg(long, default_value_t = 1.5)]
    pub spacing: f64,
    /// Swimmers of the ring or the sphere.
    #[arg(long, default_value_t = 12)]
    pub n: usize,
    /// Radius of the ring.
    #[arg(long, default_value_t = 3.0)]
    pub radius: f64,
    /// Number density of the sphere (swimmers per unit volume).
    #[arg(long, default_value_t = 0.05)]
    pub density: f64,
    /// Alignment noise of the sphere (radians, per transverse component).
    #[arg(long, default_value_t = 0.0)]
    pub noise: f64,
    /// Seed of the sphere.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Swimmer file (TOML or JSON, as for `simulate --swimmers`) for `file`.
    #[arg(long)]
    pub file: Option<PathBuf>,
    /// End time.
    #[arg(long, default_value_t = 100.0)]
    pub t_end: f64,
    /// Integrator.
    #[arg(long, value_enum, default_value = "rk4")]
    pub integrator: Scheme,
    /// RK4 step.
    #[arg(long, default_value_t = 0.01)]
    pub dt: f64,
    /// DOP853 relative tolerance.
    #[arg(long, default_value_t = 1e-8)]
    pub rtol: f64,
    /// Interval of the metric rows.
    #[arg(long, default_value_t = 1.0)]
    pub metrics_dt: f64,
    /// Interval of the snapshots and checkpoints (a multiple of --metrics-dt).
    #[arg(long, default_value_t = 10.0)]
    pub snapshot_dt: f64,
    /// Summation of the induced velocities: `direct` (exact, O(N²)), `fmm` (fast
    /// multipole method, O(N), 3d, to the relative accuracy --accuracy; see
    /// `cohesion_model::fmm`) or `tree` (Barnes–Hut with quadrupoles, 3d; error ∝ θ³).
    #[arg(long, default_value = "direct", value_parser = ["direct", "fmm", "tree"])]
    pub summation: String,
    /// Relative accuracy of the induced velocities for `--summation fmm` (sets the
    /// expansion degree, see `FmmParams::for_accuracy`).
    #[arg(long, default_value_t = 1e-6)]
    pub accuracy: f64,
    /// Opening angle of the tree summation (relative field error about 1e-3 at 0.4,
    /// 2e-5 at 0.2).
    #[arg(long, default_value_t = 0.3)]
    pub theta: f64,
    /// At a collision: `stop` the run, or `remove` the colliding pair (recorded in
    /// `collisions.csv`) and continue without it.
    #[arg(long, default_value = "stop", value_parser = ["stop", "remove"])]
    pub on_collision: String,
    /// Swimmers within this distance of each other belong to one subgroup.
    #[arg(long, default_value_t = 3.0)]
    pub cohesion_distance: f64,
    /// Output directory.
    #[arg(long, default_value = "school-output")]
    pub out: PathBuf,
    /// Continue from the checkpoint in --out.
    #[arg(long)]
    #[serde(skip)]
    pub resume: bool,
    /// Stop after the first checkpoint at or beyond this time, as if killed (for
    /// testing --resume).
    #[arg(long, hide = true)]
    #[serde(skip)]
    pub stop_at: Option<f64>,
}

/// The initial swimmers of the arrangement in `D` dimensions.
pub fn arrangement<const D: usize>(a: &SchoolArgs) -> Result<Vec<Swimmer<D>>> {
    let three =
        |v: Result<Vec<Swimmer<3>>, cohesion_model::ModelError>| -> Result<Vec<Swimmer<D>>> {
            if D != 3 {
                bail!(
                    "the {} arrangement is three-dimensional: use --model 3d",
                    a.arrangement
                );
            }
            Ok(v?
                .into_iter()
                .map(|s| {
                    let mut c = cohesion_model::nalgebra::SVector::<f64, D>::zeros();
                    let mut o = c;
                    for k in 0..D {
                        c[k] = s.centre[k];
                        o[k] = s.orientation[k];
                    }
                    Swimmer {
                        centre: c,
                        orientation: o,
                    }
                })
                .collect())
        };
    Ok(match a.arrangement.as_str() {
        "triangle" => school::triangle::<D>(a.rows, a.spacing)?,
        "diamond" => school::diamond::<D>(a.rows, a.spacing)?,
        "ring" => school::ring::<D>(a.n, a.radius)?,
        "octahedron" => three(school::octahedron(a.rows, a.spacing))?,
        "sphere" => three(school::sphere(a.n, a.density, 1.5, a.noise, a.seed))?,
        "file" => {
            let path = a.file.as_ref().context("--arrangement file needs --file")?;
            let f = crate::swimmer_file::read(path)?;
            f.swimmers
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    if s.centre.len() != D || s.orientation.len() != D {
                        bail!("swimmer {i} of {} is not {D}-dimensional", path.display());
                    }
                    Ok(Swimmer::new(
                        i,
                        cohesion_model::nalgebra::SVector::from_column_slice(&s.centre),
                        cohesion_model::nalgebra::SVector::from_column_slice(&s.orientation),
                    )?)
                })
                .collect::<Result<_>>()?
        }
        other => bail!(
            "unknown arrangement {other:?}: triangle, diamond, ring, octahedron, sphere or file"
        ),
    })
}

/// `cohesion school`.
pub fn run(a: &SchoolArgs) -> Result<()> {
    for (name, v) in [
        ("--t-end", a.t_end),
        ("--dt", a.dt),
        ("--rtol", a.rtol),
        ("--metrics-dt", a.metrics_dt),
        ("--snapshot-dt", a.snapshot_dt),
        ("--cohesion-distance", a.cohesion_distance),
    ] {
        if !(v.is_finite() && v > 0.0) {
            bail!("{name} must be positive and finite, got {v}");
        }
    }
    if !(a.theta.is_finite() && a.theta > 0.0 && a.theta < 1.0) {
        bail!("--theta must lie in (0, 1), got {}", a.theta);
    }
    if !(a.accuracy.is_finite() && a.accuracy > 0.0 && a.accuracy < 1.0) {
        bail!("--accuracy must lie in (0, 1), got {}", a.accuracy);
    }
    if a.summation != "direct" && a.model != ModelKind::ThreeD {
        bail!(
            "--summation {} is for the 3d model, got --model {}",
            a.summation,
            a.model
        );
    }
    match a.model {
        ModelKind::ThreeD => go::<Kernel3d, 3>(a),
        ModelKind::TwoD => go::<Kernel2d, 2>(a),
        ModelKind::Ring => bail!("schools of vortex rings are not available: use --model 3d or 2d"),
    }
}

#[derive(serde::Serialize, serde::Deserialize)]
struct Checkpoint {
    t: f64,
    state: Vec<f64>,
    /// Original indices of the swimmers still in the run.
    ids: Vec<usize>,
    args: serde_json::Value,
}

fn metrics_row(t: f64, m: &GroupMetrics) -> String {
    let sizes: Vec<String> = m.sizes.iter().map(|s| s.to_string()).collect();
    format!(
        "{t},{},{},{},{},{},{},{}",
        m.labels.len(),
        m.sizes.len(),
        m.sizes.first().copied().unwrap_or(0),
        m.diverged_fraction,
        m.polarisation,
        m.milling,
        sizes.join(" ")
    )
}

fn go<K: Kernel, const D: usize>(a: &SchoolArgs) -> Result<()> {
    std::fs::create_dir_all(a.out.join("snapshots"))
        .with_context(|| format!("cannot create {}", a.out.display()))?;
    let args_json = serde_json::to_value(a)?;
    let ckpt_path = a.out.join("checkpoint.json");
    let metrics_path = a.out.join("metrics.csv");
    let header = "t,alive,subgroups,largest,diverged_fraction,polarisation,milling,sizes";
    let collisions_path = a.out.join("collisions.csv");
    let (mut t, mut x, mut ids) = if a.resume {
        let c: Checkpoint = serde_json::from_str(
            &std::fs::read_to_string(&ckpt_path)
                .with_context(|| format!("--resume: cannot read {}", ckpt_path.display()))?,
        )
        .context("--resume: malformed checkpoint")?;
        if c.args != args_json {
            bail!(
                "--resume: {} belongs to a run with other options",
                ckpt_path.display()
            );
        }
        // Keep the metric rows up to the checkpoint.
        let old = std::fs::read_to_string(&metrics_path).unwrap_or_default();
        let mut kept = String::from(header);
        kept.push('\n');
        for l in old.lines().skip(1) {
            if l.split(',')
                .next()
                .and_then(|v| v.parse::<f64>().ok())
                .is_some_and(|v| v <= c.t + 1e-9)
            {
                kept.push_str(l);
                kept.push('\n');
            }
        }
        std::fs::write(&metrics_path, kept)?;
        (c.t, c.state, c.ids)
    } else {
        let sw = arrangement::<D>(a)?;
        if sw.is_empty() {
            bail!("the arrangement has no swimmers");
        }
        let x = pack(&sw);
        Contact::default().check::<D>(&x)?;
        let m = metrics::<D>(&x, a.cohesion_distance);
        std::fs::write(
            &metrics_path,
            format!("{header}\n{}\n", metrics_row(0.0, &m)),
        )?;
        let ids: Vec<usize> = (0..sw.len()).collect();
        write_snapshot(&a.out, 0.0, &x, &ids, &m, D)?;
        std::fs::write(&collisions_path, "t,swimmer_a,swimmer_b,what,distance\n")?;
        (0.0, x, ids)
    };
    let n = x.len() / (2 * D);
    let contact = Contact::default().event::<D>();
    let mut file = std::fs::OpenOptions::new()
        .append(true)
        .open(&metrics_path)?;
    let chunks = ((a.t_end - t) / a.metrics_dt).ceil().max(0.0) as u64;
    let bar = indicatif::ProgressBar::new(chunks);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} t = {msg} ({eta} left)")
            .expect("template"),
    );
    let every = (a.snapshot_dt / a.metrics_dt).round().max(1.0) as u64;
    let mut k = 0u64;
    let mut stop = None;
    while t < a.t_end - 1e-12 {
        let t1 = (t + a.metrics_dt).min(a.t_end);
        let opts = IntegrateOptions {
            max_steps: 100_000_000,
            sampling: Sampling::Ends,
        };
        // One chunk; with `remove`, each collision inside it takes out the pair and
        // the chunk goes on from the collision time.
        while t < t1 - 1e-12 && stop.is_none() {
            let count = x.len() / (2 * D);
            let tr = if a.summation == "fmm" {
                let field = cohesion_model::fmm::FmmSwimmers {
                    n: count,
                    params: cohesion_model::fmm::FmmParams::for_accuracy(a.accuracy),
                };
                step(a, &field, t, &x, t1, &contact, opts)?
            } else if a.summation == "tree" {
                let field = cohesion_model::tree::TreeSwimmers {
                    n: count,
                    theta: a.theta,
                };
                step(a, &field, t, &x, t1, &contact, opts)?
            } else {
                step(
                    a,
                    &FreeSwimmers::<K, D>::new(count),
                    t,
                    &x,
                    t1,
                    &contact,
                    opts,
                )?
            };
            x = tr.final_state().to_vec();
            t = tr.t_final();
            if matches!(tr.termination, Termination::Event(_)) {
                let g = Contact::default().gap::<D>(&x);
                let (ia, ib) = (ids[g.i], ids[g.j]);
                let mut f = std::fs::OpenOptions::new()
                    .append(true)
                    .create(true)
                    .open(&collisions_path)?;
                writeln!(f, "{t},{ia},{ib},{},{}", g.what, g.distance)?;
                if a.on_collision == "stop" || x.len() / (2 * D) <= 3 {
                    stop = Some(format!(
                        "collision of swimmers {ia} and {ib} at t = {t:.6} ({} distance {:.3e})",
                        g.what, g.distance
                    ));
                } else {
                    for i in [g.i.max(g.j), g.i.min(g.j)] {
                        x.drain(2 * D * i..2 * D * (i + 1));
                        ids.remove(i);
                    }
                }
            }
        }
        let m = metrics::<D>(&x, a.cohesion_distance);
        writeln!(file, "{}", metrics_row(t, &m))?;
        file.flush()?;
        k += 1;
        bar.inc(1);
        bar.set_message(format!("{t:.2}"));
        if stop.is_some() {
            write_snapshot(&a.out, t, &x, &ids, &m, D)?;
            break;
        }
        if k.is_multiple_of(every) || t >= a.t_end - 1e-12 {
            write_snapshot(&a.out, t, &x, &ids, &m, D)?;
            let text = serde_json::to_string(&Checkpoint {
                t,
                state: x.clone(),
                ids: ids.clone(),
                args: args_json.clone(),
            })?;
            let tmp = ckpt_path.with_extension("json.tmp");
            std::fs::write(&tmp, text)?;
            std::fs::rename(&tmp, &ckpt_path)?;
            if a.stop_at.is_some_and(|s| t >= s - 1e-12) && t < a.t_end - 1e-12 {
                bar.finish_and_clear();
                bail!("stopped at t = {t} as asked (--stop-at); continue with --resume");
            }
        }
    }
    bar.finish_and_clear();
    let m = metrics::<D>(&x, a.cohesion_distance);
    plot(&a.out, &metrics_path, &x, &m, D)?;
    let summary = json!({
        "swimmers": n,
        "alive": ids.len(),
        "peak_memory_kib": peak_memory_kib(),
        "t_final": t,
        "stopped": stop,
        "final": {"subgroups": m.sizes, "diverged_fraction": m.diverged_fraction,
                  "polarisation": m.polarisation, "milling": m.milling},
    });
    std::fs::write(
        a.out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?,
    )?;
    eprintln!(
        "{} swimmers ({} left) to t = {t:.3}{}: {} subgroup(s) {:?}, diverged fraction {:.3}, polarisation {:.3}, milling {:.3}; wrote {}",
        n,
        ids.len(),
        stop.as_ref().map_or(String::new(), |s| format!(" ({s})")),
        m.sizes.len(),
        &m.sizes[..m.sizes.len().min(8)],
        m.diverged_fraction,
        m.polarisation,
        m.milling,
        a.out.display()
    );
    Ok(())
}

/// The process's peak resident memory (`VmHWM` of /proc/self/status, Linux), KiB.
pub fn peak_memory_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    status
        .lines()
        .find(|l| l.starts_with("VmHWM:"))?
        .split_whitespace()
        .nth(1)?
        .parse()
        .ok()
}

/// One chunk of the integration with the chosen scheme.
fn step<F: cohesion_model::VectorField>(
    a: &SchoolArgs,
    field: &F,
    t: f64,
    x: &[f64],
    t1: f64,
    contact: &dyn cohesion_model::EventFunction,
    opts: IntegrateOptions,
) -> Result<cohesion_analysis::Trajectory> {
    Ok(match a.integrator {
        Scheme::Rk4 => integrate(field, &mut Rk4::new(a.dt)?, t, x, t1, &[contact], opts)?,
        Scheme::Dop853 => integrate(
            field,
            &mut Dop853::with_tolerances(a.rtol, a.rtol * 1e-2)?,
            t,
            x,
            t1,
            &[contact],
            opts,
        )?,
    })
}

fn write_snapshot(
    dir: &Path,
    t: f64,
    x: &[f64],
    ids: &[usize],
    m: &GroupMetrics,
    d: usize,
) -> Result<()> {
    let mut s = String::from(if d == 3 {
        "swimmer,x,y,z,nx,ny,nz,subgroup\n"
    } else {
        "swimmer,x,y,nx,ny,subgroup\n"
    });
    for (i, c) in x.chunks(2 * d).enumerate() {
        let v: Vec<String> = c.iter().map(|v| v.to_string()).collect();
        writeln!(s, "{},{},{}", ids[i], v.join(","), m.labels[i])?;
    }
    std::fs::write(dir.join("snapshots").join(format!("t{t:010.3}.csv")), s)
        .context("cannot write a snapshot")
}

fn plot(dir: &Path, metrics_csv: &Path, x: &[f64], m: &GroupMetrics, d: usize) -> Result<()> {
    let text = std::fs::read_to_string(metrics_csv)?;
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| {
            l.split(',')
                .take(7)
                .filter_map(|v| v.parse().ok())
                .collect()
        })
        .filter(|r: &Vec<f64>| r.len() == 7)
        .collect();
    let line = |k: usize, name: &str, c: RGBColor| Series {
        name: name.into(),
        points: rows.iter().map(|r| (r[0], r[k])).collect(),
        colour: c,
        dashed: false,
        markers: false,
    };
    crate::files::write_svg(
        &dir.join("metrics.svg"),
        panels(
            "group metrics against time",
            &[
                Panel {
                    title: "order parameters and the diverged fraction".into(),
                    labels: ("t / (ℓ/U)".into(), "".into()),
                    series: vec![
                        line(5, "polarisation", RGBColor(0, 114, 178)),
                        line(6, "milling", RGBColor(0, 158, 115)),
                        line(4, "diverged fraction", RGBColor(213, 60, 60)),
                    ],
                    axes: Axes::Linear(false),
                },
                Panel {
                    title: "subgroups".into(),
                    labels: ("t / (ℓ/U)".into(), "count / size".into()),
                    series: vec![
                        line(2, "number of subgroups", RGBColor(90, 90, 90)),
                        line(3, "largest subgroup", RGBColor(213, 94, 0)),
                        line(1, "swimmers left", RGBColor(0, 114, 178)),
                    ],
                    axes: Axes::Linear(false),
                },
            ],
            (1300, 520),
        ),
    )?;
    let palette = crate::plot::PALETTE;
    let groups = m.sizes.len().min(palette.len());
    let proj = |pa: usize, pb: usize| -> Vec<Series> {
        (0..groups)
            .map(|g| Series {
                name: if g + 1 == palette.len() && m.sizes.len() > palette.len() {
                    "other subgroups".into()
                } else {
                    format!("subgroup {} ({})", g + 1, m.sizes[g])
                },
                points: x
                    .chunks(2 * d)
                    .enumerate()
                    .filter(|(i, _)| m.labels[*i].min(palette.len() - 1) == g)
                    .map(|(_, c)| (c[pa], c[pb]))
                    .collect(),
                colour: palette[g],
                dashed: false,
                markers: true,
            })
            .collect()
    };
    let mut ps = vec![Panel {
        title: "x–y".into(),
        labels: ("x / ℓ".into(), "y / ℓ".into()),
        series: proj(0, 1),
        axes: Axes::Linear(true),
    }];
    if d == 3 {
        ps.push(Panel {
            title: "x–z".into(),
            labels: ("x / ℓ".into(), "z / ℓ".into()),
            series: proj(0, 2),
            axes: Axes::Linear(true),
        });
    }
    crate::files::write_svg(
        &dir.join("snapshot.svg"),
        panels(
            "final positions by cohesive subgroup",
            &ps,
            (if d == 3 { 1300 } else { 700 }, 620),
        ),
    )
}
