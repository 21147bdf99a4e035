//! `fold-plan init --robot URDF [--srdf FILE] --out P.toml`: a starter problem for a robot,
//! searched by [`fold_plan::sweep::starter_problem`] and written as a problem file that
//! plans as it stands (`fold-plan --robot URDF --problem P.toml`).

use std::path::PathBuf;
use std::sync::Arc;

use fold_plan::sweep::{starter_problem, StarterOptions};

use super::files::{write_output, Outputs};
use super::{load_robot, CliError, RobotFiles};

#[derive(Debug, clap::Args)]
pub struct InitArgs {
    /// The robot's URDF file.
    #[arg(long, value_name = "URDF")]
    pub robot: PathBuf,
    #[command(flatten)]
    pub files: RobotFiles,
    /// The problem file to write (TOML).
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
    /// Replace --out if it exists.
    #[arg(long)]
    pub force: bool,
    /// Seed of the planning tries (and of the problem).
    #[arg(long, default_value_t = 1, allow_hyphen_values = true, value_parser = super::syntax::parse_seed)]
    pub seed: u64,
    /// Time limit of one planning try, s.
    #[arg(long, default_value_t = 10.0)]
    pub seconds: f64,
}

pub fn run(args: &InitArgs) -> Result<(), CliError> {
    if !(args.seconds.is_finite() && args.seconds > 0.0) {
        return Err(CliError::BadInput(format!(
            "--seconds {}: expected a positive number of seconds",
            args.seconds
        )));
    }
    Outputs::new()
        .inputs(args.files.inputs(&args.robot))
        .output("--out", Some(&args.out))
        .check()?;
    if args.out.exists() && !args.force {
        return Err(CliError::BadInput(format!(
            "--out {} exists; pass --force to replace it",
            args.out.display()
        )));
    }
    let (robot, srdf) = load_robot(&args.robot, &args.files)?;
    let opts = StarterOptions {
        seed: args.seed,
        seconds_per_plan: args.seconds,
        ..StarterOptions::default()
    };
    let found = starter_problem(Arc::new(robot), &srdf, &opts)
        .map_err(|e| CliError::NoResult(format!("init: {e}")))?;
    let body = toml::to_string(&found.spec)
        .map_err(|e| CliError::Io(format!("cannot write the problem as TOML: {e}")))?;
    let g = &found.spec.garment;
    let header = format!(
        "# Starter fold problem for {} ({}), written by `fold-plan init`.\n\
         # A {:.2} x {:.2} m garment on a table {:.2} m from the root's z axis, found after\n\
         # screening {} placements and planning {} (the successful plan took {:.2} s).\n\
         # SI units (m, rad, m^-3). Plan with:\n\
         #   fold-plan --robot {} --problem {}\n\n",
        found.spec.name,
        args.robot.display(),
        g.length,
        g.width,
        found.spec.table.centre[0].hypot(found.spec.table.centre[1]),
        found.screened,
        found.planned,
        found.seconds,
        args.robot.display(),
        args.out.display()
    );
    write_output("--out", &args.out, format!("{header}{body}").as_bytes())?;
    outln!(
        "wrote {}: {} gripper(s), a {:.2} x {:.2} m garment; {} placements screened, {} planned",
        args.out.display(),
        found.spec.grippers.len(),
        g.length,
        g.width,
        found.screened,
        found.planned
    );
    outln!(
        "plan it with: fold-plan --robot {} --problem {}",
        args.robot.display(),
        args.out.display()
    );
    Ok(())
}
