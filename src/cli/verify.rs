//! `fold-plan verify PLAN --robot URDF [--problem FILE]`: the independent check of a plan
//! file (FOLD-TASK.md 4), recomputing kinematics, closure and collisions from the states.
//!
//! The check itself, and the limits it owns, are the library's
//! ([`fold_plan::fold::plan_file::check_plan_file`]); this command reads the files and
//! prints the verdict.

use std::path::PathBuf;
use std::sync::atomic::Ordering;

use fold_plan::fold::plan_file::{check_plan_file, CheckAgainst, Owned, PlanFileError};
use fold_plan::fold::sequence_file::{check_sequence_file, is_sequence_file};
use fold_plan::fold::VerifyOptions;
use fold_plan::robot::{Robot, Srdf};
use fold_plan::task::validate::num;
use fold_plan::task::FoldSpec;

use super::fold::CANCEL;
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
    /// Problem file whose [planner] limits (and geometry) to check against (default: the
    /// default problem's limits, the geometry echoed in the plan file).
    #[arg(long, value_name = "FILE")]
    pub problem: Option<PathBuf>,
    /// Joint-space resolution of the segment checks, rad: from 1e-4 up to verify's own
    /// (half the problem's check_resolution, its default).
    #[arg(long, allow_hyphen_values = true)]
    pub resolution: Option<f64>,
    /// Print the report as one JSON object.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &VerifyArgs) -> Result<(), CliError> {
    let text = std::fs::read_to_string(&args.plan).map_err(|e| {
        CliError::Io(format!(
            "cannot read plan file {}: {e}",
            args.plan.display()
        ))
    })?;
    let problem = match &args.problem {
        Some(p) => Some((
            FoldSpec::from_file(p).map_err(bad)?,
            p.display().to_string(),
        )),
        None => None,
    };
    let (robot, srdf) = load_robot(&args.robot, &args.files)?;
    let robot_name = format!("robot {}", args.robot.display());
    let _ = ctrlc::set_handler(|| CANCEL.store(true, Ordering::SeqCst));
    if is_sequence_file(&text) {
        return run_sequence(args, &text, robot, &srdf, &robot_name, problem);
    }
    let checked = check_plan_file(
        &text,
        &args.plan.display().to_string(),
        std::sync::Arc::new(robot),
        &robot_name,
        &srdf,
        CheckAgainst {
            problem,
            resolution: args.resolution,
        },
        &|| CANCEL.load(Ordering::Relaxed),
    )
    .map_err(|e| match e {
        PlanFileError::BadInput(w) => CliError::BadInput(w),
        PlanFileError::Stopped => {
            CliError::Interrupted("interrupted: verify stopped, no verdict".into())
        }
    })?;
    let (report, opts, owned) = (checked.report, checked.options, checked.owned);
    if args.json {
        let mut doc = serde_json::to_value(&report).expect("report serialises");
        doc["limits_source"] = serde_json::json!(owned.source);
        outln!("{doc}");
    } else {
        outln!(
            "{}: {} ({} states, {} segment checks at {} rad; max ||F|| {:.1e} at states, {:.1e} along segments; max joint step {:.4} rad)",
            args.plan.display(),
            if report.valid { "valid" } else { "INVALID" },
            report.states,
            report.segment_checks,
            num(opts.resolution),
            report.max_residual,
            report.max_segment_residual,
            report.max_joint_step
        );
        outln!("{}", limits_line(&opts, &owned, args.resolution.is_some()));
        for v in &report.violations {
            outln!(
                "  state {}: {}: {} (by {:.3e})",
                v.state,
                v.what,
                v.detail,
                v.amount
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

fn file_error(e: PlanFileError) -> CliError {
    match e {
        PlanFileError::BadInput(w) => CliError::BadInput(w),
        PlanFileError::Stopped => {
            CliError::Interrupted("interrupted: verify stopped, no verdict".into())
        }
    }
}

/// verify on a fold sequence's plan file: each fold on its own, against its problem as
/// the sequence's problem makes it; valid when every fold is.
fn run_sequence(
    args: &VerifyArgs,
    text: &str,
    robot: Robot,
    srdf: &Srdf,
    robot_name: &str,
    problem: Option<(FoldSpec, String)>,
) -> Result<(), CliError> {
    let checked = check_sequence_file(
        text,
        &args.plan.display().to_string(),
        std::sync::Arc::new(robot),
        robot_name,
        srdf,
        CheckAgainst {
            problem,
            resolution: args.resolution,
        },
        &|| CANCEL.load(Ordering::Relaxed),
    )
    .map_err(file_error)?;
    let count = checked.len();
    let invalid: usize = checked.iter().map(|c| c.report.violations.len()).sum();
    if args.json {
        let folds: Vec<serde_json::Value> = checked
            .iter()
            .map(|c| {
                let mut doc = serde_json::to_value(&c.report).expect("report serialises");
                doc["limits_source"] = serde_json::json!(c.owned.source);
                doc
            })
            .collect();
        outln!(
            "{}",
            serde_json::json!({"valid": checked.iter().all(|c| c.report.valid), "folds": folds})
        );
    } else {
        let all = checked.iter().all(|c| c.report.valid);
        outln!(
            "{}: {} (a fold sequence of {count} folds, each checked on its own)",
            args.plan.display(),
            if all { "valid" } else { "INVALID" }
        );
        for (k, c) in checked.iter().enumerate() {
            let r = &c.report;
            outln!(
                "fold {}: {} ({} states, {} segment checks; max ||F|| {:.1e} at states, {:.1e} along segments; max joint step {:.4} rad)",
                k + 1,
                if r.valid { "valid" } else { "INVALID" },
                r.states,
                r.segment_checks,
                r.max_residual,
                r.max_segment_residual,
                r.max_joint_step
            );
            for v in &r.violations {
                outln!(
                    "  state {}: {}: {} (by {:.3e})",
                    v.state,
                    v.what,
                    v.detail,
                    v.amount
                );
            }
        }
        if let Some(c) = checked.first() {
            outln!(
                "{}",
                limits_line(&c.options, &c.owned, args.resolution.is_some())
            );
        }
    }
    if invalid == 0 && checked.iter().all(|c| c.report.valid) {
        Ok(())
    } else {
        Err(CliError::NoResult(format!("{invalid} violation(s)")))
    }
}

/// The one line of limits verify checked against, and where they came from.
fn limits_line(opts: &VerifyOptions, owned: &Owned, resolution_given: bool) -> String {
    format!(
        "limits (from {}{}): ||F|| <= {} at states, <= {} along segments checked every {} rad; joint step <= {} rad; dynamics within {} % of the robot's limits (URDF, joint_limits.yaml)",
        owned.source,
        if resolution_given {
            ", resolution from --resolution"
        } else {
            ""
        },
        num(opts.tolerance),
        num(opts.segment_tolerance),
        num(opts.resolution),
        num(opts.max_joint_step),
        num(opts.dynamics_slack * 100.0)
    )
}
