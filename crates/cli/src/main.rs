//! `cohesion`: the command-line tool of the cohesion toolkit.
//!
//! Every command validates its input and fails with a one-line message and exit
//! code 2 on bad input (never a panic); see `docs/cli.md`.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

use cohesion_cli::{
    bench, boundary, classify, continuation, demo, ensemble, equilibria, figure, heteroclinic,
    milling, orbit, phase, report, school, simulate, slurm, speed, streamlines,
};

/// Dynamics of hydrodynamically interacting inertial swimmers (Mabrouk & Floryan's
/// far-field source–sink model). Lengths in body lengths ℓ, velocities in the
/// self-propelled speed U, times in ℓ/U.
#[derive(Parser, Debug)]
#[command(name = "cohesion", version, about, long_about = None, propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// The memory a command may plan to use (bytes, or with K, M, G, T), instead of
    /// the machine's available memory; a request estimated above it is refused
    /// before any work (docs/cli.md, "Limits").
    #[arg(long, global = true, value_name = "SIZE", value_parser = cohesion_cli::limits::parse_size)]
    max_memory: Option<u128>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Integrate a pair (planar or non-planar) or a group of swimmers.
    #[command(allow_negative_numbers = true)]
    Simulate(Box<simulate::SimulateArgs>),
    /// Classify the motion from one planar configuration (collision, braid, orbit, ...).
    #[command(allow_negative_numbers = true)]
    Classify(Box<classify::ClassifyArgs>),
    /// Phase diagram: classify a grid (or a list) of planar configurations, in parallel.
    #[command(allow_negative_numbers = true)]
    Phase(Box<phase::PhaseArgs>),
    /// The cohesive volume: a voxel sweep over (Δx, Δy, Δθ).
    #[command(allow_negative_numbers = true)]
    Volume(Box<phase::VolumeArgs>),
    /// Join the outputs of sharded sweeps (--shard K/N) into one file.
    Merge(phase::MergeArgs),
    /// Refine a relative periodic orbit (braid or orbit): period, Floquet multipliers, drift.
    #[command(allow_negative_numbers = true)]
    Orbit(Box<orbit::OrbitArgs>),
    /// Continue a family of relative periodic orbits.
    #[command(allow_negative_numbers = true)]
    OrbitFamily(Box<orbit::FamilyCommand>),
    /// Heteroclinic connections from a relative equilibrium of the Δθ = 0 locus.
    #[command(allow_negative_numbers = true)]
    Heteroclinic(heteroclinic::HeteroclinicArgs),
    /// The state space of the pair: orbits, the locus and a connection (paper Fig. 11b).
    #[command(allow_negative_numbers = true)]
    StateSpace(heteroclinic::StateSpaceArgs),
    /// Relative equilibria of the reduced pair field, with eigenvalues and stability.
    #[command(allow_negative_numbers = true)]
    Equilibria(equilibria::EquilibriaArgs),
    /// The Δθ = 0 locus of relative equilibria (cohesion boundary), by continuation.
    #[command(allow_negative_numbers = true)]
    Boundary(boundary::BoundaryArgs),
    /// Continue a relative equilibrium or orbit in the speed or length ratio, with its bifurcations.
    #[command(name = "continue", allow_negative_numbers = true)]
    Continue(Box<continuation::ContinueArgs>),
    /// In-line speed of a co-linear pair against separation, with its asymptotes.
    #[command(allow_negative_numbers = true)]
    Speed(speed::SpeedArgs),
    /// Streamlines of the flow of one swimmer or ring (paper Figs. 1 and 2).
    #[command(allow_negative_numbers = true)]
    Streamlines(streamlines::StreamlinesArgs),
    /// Speed measurements (configurations per second, share of time in the field).
    #[command(allow_negative_numbers = true)]
    Bench(bench::BenchArgs),
    /// Regenerate a figure of the paper (or all of them) from the model: SVG, CSV, notes.
    Figure(figure::FigureArgs),
    /// A stability report (equilibria, boundary, orbits, connections, volume fractions).
    #[command(allow_negative_numbers = true)]
    Report(report::ReportArgs),
    /// Milling rings of N swimmers: the relative equilibrium, its rotation and stability.
    #[command(allow_negative_numbers = true)]
    Milling(milling::MillingArgs),
    /// Simulate a school of swimmers with its group metrics, snapshots and checkpoints.
    #[command(args_override_self = true, allow_negative_numbers = true)]
    School(Box<school::SchoolArgs>),
    /// Many school runs (group sizes × seeds), shardable (--shard K/N) and resumable.
    #[command(args_override_self = true, allow_negative_numbers = true)]
    Ensemble(Box<ensemble::EnsembleArgs>),
    /// Join the shard directories of an ensemble into one CSV with statistics.
    EnsembleMerge(ensemble::EnsembleMergeArgs),
    /// Write (and with --submit, submit) a Slurm job array of a sweep or an ensemble
    /// and the merge job after it.
    Slurm(slurm::SlurmArgs),
    /// Run the demonstration: the paper's figures as SVG plots and CSV data.
    Demo(demo::DemoArgs),
}

fn main() -> ExitCode {
    use clap::{CommandFactory, FromArgMatches};
    let known = |name: &str| -> Vec<String> {
        Cli::command()
            .find_subcommand(name)
            .map(|c| {
                c.get_arguments()
                    .filter_map(|a| a.get_long().map(String::from))
                    .collect()
            })
            .unwrap_or_default()
    };
    let args = match cohesion_cli::config::expand(
        std::env::args().collect(),
        &["school", "ensemble"],
        &known,
    ) {
        Ok(a) => a,
        Err(e) => {
            eprintln!("error: {}", format!("{e:#}").replace('\n', " "));
            return ExitCode::from(2);
        }
    };
    let parsed = Cli::command()
        .try_get_matches_from(args)
        .and_then(|m| Cli::from_arg_matches(&m).map(|cli| (cli, m)));
    let (cli, matches) = match parsed {
        Ok(parsed) => parsed,
        Err(e) if !e.use_stderr() => e.exit(), // --help, --version
        Err(e) => {
            eprintln!("{}", one_line(&e.render().to_string()));
            return ExitCode::from(2);
        }
    };
    if let Some(bytes) = cli.max_memory {
        cohesion_cli::limits::set_max_memory(bytes);
    }
    // A failed command removes the files it created (docs/cli.md, "Output files");
    // a school run or an ensemble keeps its files for --resume.
    let result = match &cli.command {
        Command::School(_) | Command::Ensemble(_) => dispatch(&cli.command),
        Command::Slurm(a) => {
            let sub = matches
                .subcommand_matches("slurm")
                .expect("the slurm command");
            slurm::run(a, sub, cli.max_memory)
        }
        other => cohesion_cli::files::transaction(|| dispatch(other)),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let interrupted = e
                .chain()
                .any(|c| c.is::<cohesion_cli::interrupt::Interrupted>());
            // A study names the option at fault by its field name: say the flag, and
            // keep the context the command added ("figure 9: …").
            // A model error (a bad `dx`) is named as a study's would be.
            let study = e.chain().find_map(|c| {
                c.downcast_ref::<cohesion_studies::StudyError>()
                    .cloned()
                    .or_else(|| {
                        c.downcast_ref::<cohesion_model::ModelError>()
                            .map(|m| cohesion_studies::StudyError::Model(m.clone()))
                    })
            });
            let e = match study {
                Some(se) => {
                    let mapped = cohesion_cli::flags::to_cli(se.clone()).to_string();
                    let se = &se;
                    let text = format!("{e:#}").replace(&se.to_string(), &mapped);
                    anyhow::anyhow!(text)
                }
                None => e,
            };
            eprintln!("error: {}", format!("{e:#}").replace('\n', " "));
            ExitCode::from(if interrupted {
                cohesion_cli::interrupt::EXIT_CODE
            } else {
                2
            })
        }
    }
}

/// Runs a command.
fn dispatch(command: &Command) -> anyhow::Result<()> {
    match command {
        Command::Simulate(a) => simulate::run(a),
        Command::Classify(a) => classify::run(a),
        Command::Phase(a) => phase::run_phase(a),
        Command::Volume(a) => phase::run_volume(a),
        Command::Merge(a) => phase::run_merge(a),
        Command::EnsembleMerge(a) => ensemble::merge(a),
        Command::Orbit(a) => orbit::run(a),
        Command::OrbitFamily(a) => orbit::run_family_command(a),
        Command::Heteroclinic(a) => heteroclinic::run(a),
        Command::StateSpace(a) => heteroclinic::run_state_space(a),
        Command::Equilibria(a) => equilibria::run(a),
        Command::Boundary(a) => boundary::run(a),
        Command::Continue(a) => continuation::run(a),
        Command::Speed(a) => speed::run(a),
        Command::Streamlines(a) => streamlines::run(a),
        Command::Bench(a) => bench::run(a),
        Command::Figure(a) => figure::run(a),
        Command::Report(a) => report::run(a),
        Command::Milling(a) => milling::run(a),
        Command::Demo(a) => demo::run(a),
        Command::School(a) => school::run(a),
        Command::Ensemble(a) => ensemble::run(a),
        Command::Slurm(_) => anyhow::bail!("cohesion slurm runs with its matches (main)"),
    }
}

/// A clap message on one line: its lines up to the usage, joined.
fn one_line(message: &str) -> String {
    message
        .lines()
        .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"))
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
}
