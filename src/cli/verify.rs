//! `fold-plan verify PLAN --robot URDF [--problem FILE]`: the independent check of a plan
//! file (FOLD-TASK.md 4), recomputing kinematics, closure and collisions from the states.
//!
//! The check's thresholds are verify's own, never the plan file's (issue 14): the
//! `[planner]` table of `--problem`, else of the crate's default problem
//! (problems/towel.toml, the one `fold-plan` plans without `--problem`), turned into verify
//! options by [`FoldPlanOptions::from_task`] as the planner's own verify gets them. A plan
//! that declares looser thresholds than those is refused before its states are read, and
//! its `robot_joints` and `coordinates` must be the robot's and the task's names in order,
//! because a consumer maps values to joints by those names. Only the geometry (garment,
//! table, fold) may come from the plan's embedded problem: the plan says what it folds.

use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;

use fold_plan::fold::verify::{verify_cancellable, MIN_RESOLUTION};
use fold_plan::fold::{FoldPlanOptions, Plan, PlanState, VerifyOptions};
use fold_plan::task::validate::num;
use fold_plan::task::{FoldSpec, PlannerSpec};
use serde::Deserialize;

use super::fold::CANCEL;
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

#[derive(Deserialize)]
struct PlanFile {
    schema: String,
    version: u32,
    problem: FoldSpec,
    coordinates: Vec<String>,
    robot_joints: Vec<String>,
    states: Vec<PlanState>,
}

/// The limits verify owns: the `[planner]` table they come from and where that is.
struct Owned {
    planner: PlannerSpec,
    source: String,
}

/// The `[planner]` of `--problem` with that file's spec, else the default problem's
/// (one source: the table `fold-plan` itself plans with when given no problem).
fn owned_limits(problem: Option<&Path>) -> Result<(Owned, Option<FoldSpec>), CliError> {
    Ok(match problem {
        Some(p) => {
            let spec = FoldSpec::from_file(p).map_err(bad)?;
            let owned = Owned {
                planner: spec.planner.clone(),
                source: p.display().to_string(),
            };
            (owned, Some(spec))
        }
        None => {
            let owned = Owned {
                planner: FoldSpec::towel().planner,
                source: "problems/towel.toml, the default problem".into(),
            };
            (owned, None)
        }
    })
}

/// Refuses a plan whose embedded `problem.planner` is looser than the owned one (or not a
/// positive number): a file that could loosen the check it is judged by would be judged
/// by itself. Tighter values are fine; the owned ones are used either way.
fn refuse_looser(plan: &Path, declared: &PlannerSpec, owned: &Owned) -> Result<(), CliError> {
    let keys = [
        ("tolerance", declared.tolerance, owned.planner.tolerance, ""),
        (
            "max_joint_step",
            declared.max_joint_step,
            owned.planner.max_joint_step,
            " rad",
        ),
        (
            "check_resolution",
            declared.check_resolution,
            owned.planner.check_resolution,
            " rad",
        ),
    ];
    for (key, file, used, unit) in keys {
        if !(file.is_finite() && file > 0.0) {
            return Err(CliError::BadInput(format!(
                "plan file {}: problem.planner.{key} = {}: expected a positive number",
                plan.display(),
                num(file)
            )));
        }
        if file > used {
            return Err(CliError::BadInput(format!(
                "plan file {}: problem.planner.{key} = {} is looser than the {}{unit} verify checks against (from {}; give --problem FILE to check against another problem's limits)",
                plan.display(),
                num(file),
                num(used),
                owned.source
            )));
        }
    }
    Ok(())
}

/// `--resolution` within [`MIN_RESOLUTION`] (finer makes verify run for hours) and the
/// owned resolution (coarser would loosen the check).
fn check_resolution(r: f64, owned: f64) -> Result<(), CliError> {
    let lo = MIN_RESOLUTION.min(owned);
    if r.is_finite() && (lo..=owned).contains(&r) {
        return Ok(());
    }
    Err(CliError::BadInput(format!(
        "--resolution {}: expected a joint-space step in [{}, {}] rad (finer takes too long; coarser than verify's own {} rad would loosen the check)",
        num(r),
        num(lo),
        num(owned),
        num(owned)
    )))
}

/// `file` must be `expected` exactly: names unknown to `owner`, then missing ones, then
/// the first out of order, are named.
fn same_names(
    plan: &Path,
    key: &str,
    owner: &str,
    file: &[String],
    expected: &[&str],
) -> Result<(), CliError> {
    let at = |what: String| -> Result<(), CliError> {
        Err(CliError::BadInput(format!(
            "plan file {}: {key} {what}",
            plan.display()
        )))
    };
    let quoted = |v: Vec<&str>| {
        v.iter()
            .map(|s| format!("'{s}'"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let unknown: Vec<&str> = file
        .iter()
        .map(String::as_str)
        .filter(|n| !expected.contains(n))
        .collect();
    if !unknown.is_empty() {
        return at(format!(
            "names {}, which {owner} does not have (expected {})",
            quoted(unknown),
            quoted(expected.to_vec())
        ));
    }
    let missing: Vec<&str> = expected
        .iter()
        .copied()
        .filter(|n| !file.iter().any(|f| f == n))
        .collect();
    if !missing.is_empty() {
        return at(format!("lacks {} of {owner}", quoted(missing)));
    }
    // Every name known and none missing: a longer list repeats one.
    if let Some(i) = (0..file.len()).find(|&i| file[..i].contains(&file[i])) {
        return at(format!(
            "repeats '{}' at {key}[{i}] ({} names, {owner} has {})",
            file[i],
            file.len(),
            expected.len()
        ));
    }
    if let Some(i) = (0..file.len().min(expected.len())).find(|&i| file[i] != expected[i]) {
        return at(format!(
            "does not follow the order of {owner}: {key}[{i}] is '{}', expected '{}'",
            file[i], expected[i]
        ));
    }
    if file.len() != expected.len() {
        return at(format!(
            "has {} names, {owner} has {}",
            file.len(),
            expected.len()
        ));
    }
    Ok(())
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
    let (owned, given) = owned_limits(args.problem.as_deref())?;
    refuse_looser(&args.plan, &file.problem.planner, &owned)?;
    let spec = match given {
        Some(spec) => spec,
        None => {
            // The plan's geometry under the owned limits.
            let mut spec = file.problem;
            spec.planner = owned.planner.clone();
            spec.validate().map_err(|w| {
                CliError::BadInput(format!("plan file {}: problem: {w}", args.plan.display()))
            })?;
            spec
        }
    };
    let (robot, srdf) = load_robot(&args.robot, &args.files)?;
    let robot_name = format!("robot {}", args.robot.display());
    same_names(
        &args.plan,
        "robot_joints",
        &robot_name,
        &file.robot_joints,
        &robot.joint_names(),
    )?;
    let task = build_task(std::sync::Arc::new(robot), &srdf, spec)?;
    // The pipeline's own verify options from the owned limits (one source), the
    // resolution overridable within its range.
    let mut opts = FoldPlanOptions::from_task(&task).verify;
    if let Some(r) = args.resolution {
        check_resolution(r, opts.resolution)?;
        opts.resolution = r;
    }
    let coordinates: Vec<&str> = task.coordinates().iter().map(String::as_str).collect();
    same_names(
        &args.plan,
        "coordinates",
        "the task",
        &file.coordinates,
        &coordinates,
    )?;
    let plan = Plan {
        coordinates: file.coordinates,
        robot_joints: file.robot_joints,
        states: file.states,
        // What the file says of its timing is not trusted: verify reads the states only.
        timing: None,
    };
    let _ = ctrlc::set_handler(|| CANCEL.store(true, Ordering::SeqCst));
    let Some(report) = verify_cancellable(&task, &plan, &opts, Some(&CANCEL)) else {
        return Err(CliError::Interrupted(
            "interrupted: verify stopped, no verdict".into(),
        ));
    };
    if args.json {
        let mut doc = serde_json::to_value(&report).expect("report serialises");
        doc["limits_source"] = serde_json::json!(owned.source);
        println!("{doc}");
    } else {
        println!(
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
        println!("{}", limits_line(&opts, &owned, args.resolution.is_some()));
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
