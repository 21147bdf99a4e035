//! The `fold-plan` binary: a thin layer over the `fold_plan` library.

mod cli;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Plans robotic garment folds for a dual-arm robot on closed-chain manifolds.
///
/// Units: metres and radians everywhere, except where an option says degrees.
#[derive(Debug, Parser)]
///
/// Without a command it runs the main job: plan, verify and summarise a whole fold
/// (`fold-plan --robot robots/clopema.urdf --fold x_f=0.4`).
#[command(
    name = "fold-plan",
    version,
    about,
    arg_required_else_help = true,
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    main: cli::fold::FoldArgs,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Robot model summary, or a frame's pose and collision verdict for a configuration.
    Robot(cli::robot::RobotArgs),
    /// Write a starter fold problem for a robot (grippers from its SRDF, a table and a
    /// garment placed where it can fold them).
    Init(cli::init::InitArgs),
    /// The garment model: h_m and eta, fold paths, displacement, material designs.
    Garment(cli::garment::GarmentArgs),
    /// The fold task: dimensions, steps with ranges and locks, start and goal sampling.
    Task(cli::task::TaskArgs),
    /// Workspace sweep: which folding-line positions can be planned, per relaxation case.
    #[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
    Sweep(cli::sweep::SweepArgs),
    /// Check a plan file independently (closure, ranges, locks, progress, collisions).
    Verify(cli::verify::VerifyArgs),
    /// Benchmarks.
    #[command(subcommand)]
    Bench(Bench),
}

#[derive(Debug, Subcommand)]
enum Bench {
    /// The standard constrained-planning problems (PEER-PROBLEMS.md) with the manifold
    /// planners.
    Constrained(cli::bench::BenchConstrainedArgs),
    /// The main job's planning time over seeds 1..=runs.
    Fold(cli::bench_fold::BenchFoldArgs),
    /// The manifold planner against the IK-based baseline on one sweep grid.
    IkVsAtlas(cli::bench_ik::BenchIkArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        None => cli::fold::run(&cli.main),
        Some(Command::Robot(args)) => cli::robot::run(args),
        Some(Command::Init(args)) => cli::init::run(args),
        Some(Command::Task(args)) => cli::task::run(args),
        Some(Command::Garment(args)) => cli::garment::run(args),
        Some(Command::Verify(args)) => cli::verify::run(args),
        Some(Command::Sweep(args)) => cli::sweep::run(args),
        Some(Command::Bench(Bench::Constrained(args))) => cli::bench::run_constrained(args),
        Some(Command::Bench(Bench::Fold(args))) => cli::bench_fold::run(args),
        Some(Command::Bench(Bench::IkVsAtlas(args))) => cli::bench_ik::run(args),
    };
    match result {
        Ok(()) if cli::stdout_failed() => ExitCode::from(2),
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fold-plan: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
