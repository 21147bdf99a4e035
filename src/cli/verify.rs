//! `fold-plan verify PLAN --robot URDF [--problem FILE]`: the independent check of a plan
//! file (FOLD-TASK.md 4), recomputing kinematics, closure and collisions from the states.

use std::path::PathBuf;

use fold_plan::fold::{verify, FoldPlanOptions, Plan, PlanState};
use fold_plan::task::FoldSpec;
use serde::Deserialize;

use super::problem::build_task;
use super::{bad, load_robot, CliError, RobotFiles};

#[derive(Debug, clap::Args)]
pub struct VerifyArgs {
    /// The plan file (JSON, as written by `fold-plan --out`).
    pub plan: PathBuf,
    /// The robot's URDF file.
    #[arg(long, value_name = "URDF")]
    pub robot: PathBuf,
    #[command(flatten)]
    pub files: RobotFiles,
    /// Problem file to check against (default: the problem echoed in the plan file).
    #[arg(long, value_name = "FILE")]
    pub problem: Option<PathBuf>,
    /// Joint-space resolution of the segment checks, rad (default: half the problem's
    /// check resolution).
    #[arg(long)]
    pub resolution: Option<f64>,
    /// Print the report as one JSON object.
    #[arg(long)]
    pub json: bool,
}

#[derive(Deserialize)]
struct PlanFile {
    schema: String,
    version: u32,
    problem: FoldSpec,
    coordinates: Vec<String>,
    robot_joints: Vec<String>,
    states: Vec<PlanState>,
}

pub fn run(args: &VerifyArgs) -> Result<(), CliError> {
    let text = std::fs::read_to_string(&args.plan).map_err(|e| {
        CliError::Io(format!(
            "cannot read plan file {}: {e}",
            args.plan.display()
        ))
    })?;
    let file: PlanFile = serde_json::from_str(&text)
        .map_err(|e| CliError::BadInput(format!("plan file {}: {e}", args.plan.display())))?;
    if file.schema != super::output::PLAN_SCHEMA || file.version != super::output::PLAN_VERSION {
        return Err(CliError::BadInput(format!(
            "plan file {}: schema {} version {}, expected {} version {}",
            args.plan.display(),
            file.schema,
            file.version,
            super::output::PLAN_SCHEMA,
            super::output::PLAN_VERSION
        )));
    }
    let spec = match &args.problem {
        Some(p) => FoldSpec::from_file(p).map_err(bad)?,
        None => {
            file.problem.validate().map_err(|w| {
                CliError::BadInput(format!("plan file {}: problem: {w}", args.plan.display()))
            })?;
            file.problem
        }
    };
    let (robot, srdf) = load_robot(&args.robot, &args.files)?;
    let task = build_task(std::sync::Arc::new(robot), &srdf, spec)?;
    // The pipeline's own verify options (one source), the resolution overridable.
    let mut opts = FoldPlanOptions::from_task(&task).verify;
    if let Some(r) = args.resolution {
        opts.resolution = r;
    }
    let resolution = opts.resolution;
    if !(resolution.is_finite() && resolution > 0.0) {
        return Err(CliError::BadInput(format!(
            "--resolution {resolution}: expected a positive number of radians"
        )));
    }
    let plan = Plan {
        coordinates: file.coordinates,
        robot_joints: file.robot_joints,
        states: file.states,
        // What the file says of its timing is not trusted: verify reads the states only.
        timing: None,
    };
    let report = verify(&task, &plan, &opts);
    if args.json {
        println!(
            "{}",
            serde_json::to_string(&report).expect("report serialises")
        );
    } else {
        println!(
            "{}: {} ({} states, {} segment checks at {resolution} rad; max ||F|| {:.1e} at states, {:.1e} along segments; max joint step {:.4} rad)",
            args.plan.display(),
            if report.valid { "valid" } else { "INVALID" },
            report.states,
            report.segment_checks,
            report.max_residual,
            report.max_segment_residual,
            report.max_joint_step
        );
        for v in &report.violations {
            println!(
                "  state {}: {}: {} (by {:.3e})",
                v.state, v.what, v.detail, v.amount
            );
        }
    }
    if report.valid {
        Ok(())
    } else {
        Err(CliError::NoResult(format!(
            "{} violation(s)",
            report.violations.len()
        )))
    }
}
