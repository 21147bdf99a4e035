//! The `fold-plan` binary: a thin layer over the `fold_plan` library.

mod cli;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Plans robotic garment folds for a dual-arm robot on closed-chain manifolds.
///
/// Units: metres and radians everywhere, except where an option says degrees.
#[derive(Debug, Parser)]
#[command(name = "fold-plan", version, about, arg_required_else_help = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Robot model summary, or a frame's pose and collision verdict for a configuration.
    Robot(cli::robot::RobotArgs),
    /// The fold task: dimensions, steps with ranges and locks, start and goal sampling.
    Task(cli::task::TaskArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Robot(args) => cli::robot::run(args),
        Command::Task(args) => cli::task::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fold-plan: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
