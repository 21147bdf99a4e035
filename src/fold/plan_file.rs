//! The versioned JSON plan file (`fold-plan --out plan.json`, the Python package's
//! `Plan.to_json()`): the plan's states with their timing, the problem it solves, the
//! planner's statistics and verify's report; and [`check_plan_file`], verify's reading of
//! such a file.
//!
//! The check's thresholds are verify's own, never the plan file's (issue 14): the
//! `[planner]` table of the problem verify is given, else of the crate's default problem
//! (problems/towel.toml, the one `fold-plan` plans without `--problem`), turned into verify
//! options by [`FoldPlanOptions::from_task`] as the planner's own verify gets them. A plan
//! that declares looser thresholds than those is refused before its states are read, and
//! its `robot_joints` and `coordinates` must be the robot's and the task's names in order,
//! because a consumer maps values to joints by those names. Only the geometry (garment,
//! table, fold) may come from the plan's embedded problem: the plan says what it folds.

use std::sync::Arc;

use serde::Deserialize;
use serde_json::json;

use super::failure::FoldPlanStats;
use super::options::FoldPlanOptions;
use super::plan::{Plan, PlanState};
use super::verify::{verify_until, VerifyOptions, VerifyReport, MIN_RESOLUTION};
use crate::robot::{Robot, Srdf};
use crate::task::validate::num;
use crate::task::{build_path, FoldSpec, FoldTask, PlannerSpec};

/// Schema name and version of the JSON plan file.
pub const PLAN_SCHEMA: &str = "fold-plan/plan";
/// See [`PLAN_SCHEMA`].
pub const PLAN_VERSION: u32 = 2;

/// The JSON plan document.
pub fn plan_json(
    plan: &Plan,
    spec: &FoldSpec,
    seed: u64,
    stats: &FoldPlanStats,
    planner: &str,
    verify: &VerifyReport,
) -> serde_json::Value {
    json!({
        "schema": PLAN_SCHEMA,
        "version": PLAN_VERSION,
        "tool_version": env!("CARGO_PKG_VERSION"),
        "seed": seed,
        "problem": spec,
        "coordinates": plan.coordinates,
        "robot_joints": plan.robot_joints,
        "states": plan.states,
        "timing": plan.timing,
        "planner": {
            "name": planner,
            "method": stats.planner,
            "planning_seconds": stats.planning_seconds,
            "sampling_seconds": stats.sampling_seconds,
            "verify_seconds": stats.verify_seconds,
            "timing_seconds": stats.timing_seconds,
            "start_samples": stats.start_samples,
            "start_valid": stats.start_valid,
            "end_samples": stats.end_samples,
            "end_valid": stats.end_valid,
            "starts_tried": stats.starts_tried,
            "dropped": stats.dropped,
            "states": plan.states.len(),
        },
        "verify": verify,
    })
}

/// A plan file as verify reads it: what it says of itself, and its states.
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
#[derive(Debug, Clone)]
pub struct Owned {
    /// The `[planner]` table.
    pub planner: PlannerSpec,
    /// Where it comes from (a file, or the default problem).
    pub source: String,
}

/// The `[planner]` of the given problem (its spec and where it came from), else the
/// default problem's (one source: the table `fold-plan` itself plans with when given no
/// problem).
fn owned_limits(problem: Option<(FoldSpec, String)>) -> (Owned, Option<FoldSpec>) {
    match problem {
        Some((spec, source)) => (
            Owned {
                planner: spec.planner.clone(),
                source,
            },
            Some(spec),
        ),
        None => (
            Owned {
                planner: FoldSpec::towel().planner,
                source: "problems/towel.toml, the default problem".into(),
            },
            None,
        ),
    }
}

/// Refuses a plan whose embedded `problem.planner` is looser than the owned one (or not a
/// positive number): a file that could loosen the check it is judged by would be judged
/// by itself. Tighter values are fine; the owned ones are used either way.
fn refuse_looser(plan: &str, declared: &PlannerSpec, owned: &Owned) -> Result<(), String> {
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
            return Err(format!(
                "plan file {plan}: problem.planner.{key} = {}: expected a positive number",
                num(file)
            ));
        }
        if file > used {
            return Err(format!(
                "plan file {plan}: problem.planner.{key} = {} is looser than the {}{unit} verify checks against (from {}; give --problem FILE to check against another problem's limits)",
                num(file),
                num(used),
                owned.source
            ));
        }
    }
    Ok(())
}

/// `--resolution` within [`MIN_RESOLUTION`] (finer makes verify run for hours) and the
/// owned resolution (coarser would loosen the check).
fn check_resolution(r: f64, owned: f64) -> Result<(), String> {
    let lo = MIN_RESOLUTION.min(owned);
    if r.is_finite() && (lo..=owned).contains(&r) {
        return Ok(());
    }
    Err(format!(
        "--resolution {}: expected a joint-space step in [{}, {}] rad (finer takes too long; coarser than verify's own {} rad would loosen the check)",
        num(r),
        num(lo),
        num(owned),
        num(owned)
    ))
}

/// `file` must be `expected` exactly: names unknown to `owner`, then missing ones, then
/// the first out of order, are named.
fn same_names(
    plan: &str,
    key: &str,
    owner: &str,
    file: &[String],
    expected: &[&str],
) -> Result<(), String> {
    let at =
        |what: String| -> Result<(), String> { Err(format!("plan file {plan}: {key} {what}")) };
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

/// Why a plan file could not be checked.
#[derive(Debug, Clone, PartialEq)]
pub enum PlanFileError {
    /// The file, the problem or an option is bad input (the sentence names it).
    BadInput(String),
    /// `stop` said so before the check was done: no verdict.
    Stopped,
}

/// A plan file's verdict and what it was judged by.
#[derive(Debug, Clone)]
pub struct CheckedPlan {
    /// verify's report.
    pub report: VerifyReport,
    /// The options it checked with.
    pub options: VerifyOptions,
    /// The limits they came from.
    pub owned: Owned,
}

/// What a plan file is checked against besides the robot.
#[derive(Debug, Clone, Default)]
pub struct CheckAgainst {
    /// A problem's spec and where it came from: its `[planner]` limits and its geometry
    /// (None: the default problem's limits and the plan's own geometry).
    pub problem: Option<(FoldSpec, String)>,
    /// verify's segment resolution, within [`MIN_RESOLUTION`] and its own (None: its own).
    pub resolution: Option<f64>,
}

/// Checks the plan file `text` (called `name` in messages) on `robot` (`robot_name` in
/// messages) against the limits of `against` (module doc). `stop` is looked at as
/// [`verify_until`] does.
pub fn check_plan_file(
    text: &str,
    name: &str,
    robot: Arc<Robot>,
    robot_name: &str,
    srdf: &Srdf,
    against: CheckAgainst,
    stop: &(dyn Fn() -> bool + Sync),
) -> Result<CheckedPlan, PlanFileError> {
    let CheckAgainst {
        problem,
        resolution,
    } = against;
    let bad = PlanFileError::BadInput;
    let file: PlanFile =
        serde_json::from_str(text).map_err(|e| bad(format!("plan file {name}: {e}")))?;
    if file.schema != PLAN_SCHEMA || file.version != PLAN_VERSION {
        return Err(bad(format!(
            "plan file {name}: schema {} version {}, expected {PLAN_SCHEMA} version {PLAN_VERSION}",
            file.schema, file.version
        )));
    }
    if !file.problem.later_folds.is_empty() {
        return Err(bad(format!(
            "plan file {name} holds a fold sequence of {} folds: check it with fold::sequence_file::check_sequence_file (fold-plan verify does), which checks each fold on its own",
            1 + file.problem.later_folds.len()
        )));
    }
    let (owned, given) = owned_limits(problem);
    refuse_looser(name, &file.problem.planner, &owned).map_err(bad)?;
    // The plan's record of its problem must be a problem, whatever of it is then used.
    file.problem
        .validate()
        .map_err(|w| bad(format!("plan file {name}: problem: {w}")))?;
    let spec = match given {
        Some(spec) => spec,
        None => {
            // The plan's geometry under the owned limits.
            let mut spec = file.problem;
            spec.planner = owned.planner.clone();
            spec.validate()
                .map_err(|w| bad(format!("plan file {name}: problem: {w}")))?;
            spec
        }
    };
    let joints = robot.joint_names();
    same_names(
        name,
        "robot_joints",
        robot_name,
        &file.robot_joints,
        &joints,
    )
    .map_err(bad)?;
    let path = build_path(&spec).map_err(|e| bad(e.to_string()))?;
    let task = FoldTask::new(robot, srdf, spec, path).map_err(|e| bad(e.to_string()))?;
    // The pipeline's own verify options from the owned limits (one source), the
    // resolution overridable within its range.
    let mut options = FoldPlanOptions::from_task(&task).verify;
    if let Some(r) = resolution {
        check_resolution(r, options.resolution).map_err(bad)?;
        options.resolution = r;
    }
    let coordinates: Vec<&str> = task.coordinates().iter().map(String::as_str).collect();
    same_names(
        name,
        "coordinates",
        "the task",
        &file.coordinates,
        &coordinates,
    )
    .map_err(bad)?;
    let plan = Plan {
        coordinates: file.coordinates,
        robot_joints: file.robot_joints,
        states: file.states,
        // What the file says of its timing is not trusted: verify reads the states only.
        timing: None,
    };
    let report = verify_until(&task, &plan, &options, stop).ok_or(PlanFileError::Stopped)?;
    Ok(CheckedPlan {
        report,
        options,
        owned,
    })
}
