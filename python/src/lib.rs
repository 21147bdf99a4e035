//! `fold_plan._native`: the Rust side of the Python package (python/fold_plan wraps it
//! with numpy arrays and classes). Every function takes what the CLI takes, goes through
//! the same library calls, and raises `FoldPlanError` with the CLI's sentence for bad
//! input (the CLI's exit 2) and `NoPlanError` for a fold that cannot be planned (exit 1).

use std::path::PathBuf;
use std::sync::Arc;

use fold_plan::fold::plan_file::{check_plan_file, plan_json, CheckAgainst, PlanFileError};
use fold_plan::fold::sequence_file::{check_sequence_file, is_sequence_file};
use fold_plan::fold::{plan_fold as plan, FoldPlanOptions};
use fold_plan::garment::{CircularPath, FoldPath, LinearPath, PhysicsPath, Strip};
use fold_plan::robot::RobotFileSet;
use fold_plan::sweep::{
    grid, grid_values, pipeline_planner, run_sweep, shard as shard_of, SecondAxis, SweepSetup,
};
use fold_plan::task::{build_path, FoldSpec, FoldTask, PathKind, RelaxCase};
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

pyo3::create_exception!(
    _native,
    FoldPlanError,
    PyException,
    "Bad input: a file, key or value at fault (the CLI's exit 2)."
);
pyo3::create_exception!(
    _native,
    NoPlanError,
    PyException,
    "No plan: the fold could not be planned, with the reason (the CLI's exit 1)."
);

fn bad(e: impl std::fmt::Display) -> PyErr {
    FoldPlanError::new_err(e.to_string())
}

fn robot_files(
    robot: PathBuf,
    srdf: Option<PathBuf>,
    joint_limits: Option<PathBuf>,
    package_paths: Vec<PathBuf>,
) -> RobotFileSet {
    RobotFileSet {
        urdf: robot,
        srdf,
        joint_limits,
        package_paths,
    }
}

/// The problem file's spec (or the towel's) with the overrides applied; a fold sequence
/// only where `sequence` (its lines checked on the garment).
fn spec_of(
    problem: Option<PathBuf>,
    x_f: Option<f64>,
    path: Option<String>,
    eta: Option<f64>,
    sequence: bool,
) -> PyResult<FoldSpec> {
    let mut spec = match &problem {
        Some(p) => FoldSpec::from_file(p).map_err(bad)?,
        None => FoldSpec::towel(),
    };
    if sequence && !spec.later_folds.is_empty() {
        fold_plan::fold::sequence::stacks(&spec)
            .map_err(|f| bad(format!("problem '{}': {f}", spec.name)))?;
    } else if !spec.later_folds.is_empty() {
        return Err(bad(format!(
            "problem '{}' holds a fold sequence of {} [[fold]] tables; plan_fold plans single folds (the command plans sequences: fold-plan --robot ... --problem ...; sweep and verify take them)",
            spec.name,
            1 + spec.later_folds.len()
        )));
    }
    if let Some(v) = x_f {
        spec.fold.x_f = v;
    }
    if let Some(p) = path {
        spec.fold.path = p
            .parse::<PathKind>()
            .map_err(|e| bad(format!("path: {e}")))?;
    }
    if let Some(e) = eta {
        if spec.fold.path != PathKind::Physics {
            return Err(bad(format!(
                "eta = {e}: the {} path does not use eta; only the physics path does (path='physics')",
                spec.fold.path
            )));
        }
        spec.garment.eta = e;
    }
    Ok(spec)
}

/// Plans the fold; returns the plan file document (JSON text, as `fold-plan --out`).
#[pyfunction]
#[pyo3(signature = (robot, problem=None, x_f=None, path=None, eta=None, seed=None,
    time_limit=None, rate=None, srdf=None, joint_limits=None, package_paths=Vec::new()))]
#[allow(clippy::too_many_arguments)]
fn plan_fold(
    py: Python<'_>,
    robot: PathBuf,
    problem: Option<PathBuf>,
    x_f: Option<f64>,
    path: Option<String>,
    eta: Option<f64>,
    seed: Option<u64>,
    time_limit: Option<f64>,
    rate: Option<f64>,
    srdf: Option<PathBuf>,
    joint_limits: Option<PathBuf>,
    package_paths: Vec<PathBuf>,
) -> PyResult<String> {
    let spec = spec_of(problem, x_f, path, eta, false)?;
    let (robot, srdf) = robot_files(robot, srdf, joint_limits, package_paths)
        .load()
        .map_err(bad)?;
    let fold_path = build_path(&spec).map_err(bad)?;
    let task = Arc::new(FoldTask::new(Arc::new(robot), &srdf, spec, fold_path).map_err(bad)?);
    let mut opts = FoldPlanOptions::from_task(&task);
    if let Some(s) = seed {
        opts = opts.with_seed(s);
    }
    if let Some(t) = time_limit {
        if !(t.is_finite() && t > 0.0) {
            return Err(bad(format!(
                "time_limit = {t}: expected a positive number of seconds"
            )));
        }
        opts.time_limit = t;
    }
    if let Some(r) = rate {
        if !(r.is_finite() && r > 0.0) {
            return Err(bad(format!("rate = {r}: expected a positive rate in Hz")));
        }
    }
    opts.timing.rate = rate;
    let outcome = py.detach(|| plan(&task, &opts, None));
    match outcome {
        Ok((fold, stats, report)) => Ok(plan_json(
            &fold,
            task.spec(),
            opts.seed,
            &stats,
            "atlas-connect",
            &report,
        )
        .to_string()),
        Err(f) => Err(NoPlanError::new_err(format!(
            "no plan: {} (planner atlas-connect, {:.2} s)",
            f.reason, f.stats.planning_seconds
        ))),
    }
}

/// Checks a plan file document (JSON text) as `fold-plan verify` does; returns the report
/// (JSON text) with `limits_source`.
#[pyfunction]
#[pyo3(signature = (plan, robot, problem=None, resolution=None, srdf=None,
    joint_limits=None, package_paths=Vec::new()))]
#[allow(clippy::too_many_arguments)]
fn verify(
    py: Python<'_>,
    plan: &str,
    robot: PathBuf,
    problem: Option<PathBuf>,
    resolution: Option<f64>,
    srdf: Option<PathBuf>,
    joint_limits: Option<PathBuf>,
    package_paths: Vec<PathBuf>,
) -> PyResult<String> {
    let against = CheckAgainst {
        problem: match &problem {
            Some(p) => Some((
                FoldSpec::from_file(p).map_err(bad)?,
                p.display().to_string(),
            )),
            None => None,
        },
        resolution,
    };
    let name = format!("robot {}", robot.display());
    let (robot, srdf) = robot_files(robot, srdf, joint_limits, package_paths)
        .load()
        .map_err(bad)?;
    let robot = Arc::new(robot);
    let file_error = |e| match e {
        PlanFileError::BadInput(w) => bad(w),
        PlanFileError::Stopped => bad("verify stopped"),
    };
    if is_sequence_file(plan) {
        // A fold sequence: each fold on its own (as `fold-plan verify --json` reports it),
        // and the violations of all, each with its fold (its state index is within the
        // fold's cut, which starts at the join for a later fold).
        let checked = py
            .detach(|| {
                check_sequence_file(plan, "(given)", robot, &name, &srdf, against, &|| false)
            })
            .map_err(file_error)?;
        let mut folds = Vec::new();
        let mut violations = Vec::new();
        for (k, c) in checked.iter().enumerate() {
            let mut doc = serde_json::to_value(&c.report).map_err(bad)?;
            doc["limits_source"] = serde_json::json!(c.owned.source);
            if let Some(list) = doc["violations"].as_array() {
                for v in list {
                    let mut v = v.clone();
                    v["fold"] = serde_json::json!(k + 1);
                    violations.push(v);
                }
            }
            folds.push(doc);
        }
        let doc = serde_json::json!({
            "valid": checked.iter().all(|c| c.report.valid),
            "folds": folds,
            "violations": violations,
        });
        return Ok(doc.to_string());
    }
    let checked = py
        .detach(|| check_plan_file(plan, "(given)", robot, &name, &srdf, against, &|| false))
        .map_err(file_error)?;
    let mut doc = serde_json::to_value(&checked.report).map_err(bad)?;
    doc["limits_source"] = serde_json::json!(checked.owned.source);
    Ok(doc.to_string())
}

/// A fold path sampled at `states` equally spaced progress values: (x, z, angle) rows in
/// the fold plane (x along the folding direction, the folding line at `x_f`).
#[pyfunction]
#[pyo3(signature = (model, eta=None, length=1.0, states=60, thickness=1e-3, width=1.0, x_f=0.0))]
fn fold_path(
    model: &str,
    eta: Option<f64>,
    length: f64,
    states: usize,
    thickness: f64,
    width: f64,
    x_f: f64,
) -> PyResult<Vec<(f64, f64, f64)>> {
    if states < 2 {
        return Err(bad(format!("states = {states}: expected at least 2")));
    }
    let strip = Strip::new(length, width, thickness).map_err(bad)?;
    let l = strip.moving_length();
    let path: Box<dyn FoldPath> = match (model, eta) {
        ("linear", None) => Box::new(LinearPath::new(x_f, l).map_err(bad)?),
        ("circular", None) => Box::new(CircularPath::new(x_f, l).map_err(bad)?),
        ("physics", Some(e)) => Box::new(PhysicsPath::solve(&strip, e, x_f, states).map_err(bad)?),
        ("physics", None) => return Err(bad("the physics path needs eta")),
        ("linear" | "circular", Some(_)) => {
            return Err(bad(format!(
                "eta: the {model} path has no material parameter"
            )))
        }
        (other, _) => {
            return Err(bad(format!(
                "model '{other}': expected linear, circular or physics"
            )))
        }
    };
    Ok((0..states)
        .map(|k| {
            let q = path.pose(k as f64 / (states - 1) as f64);
            (q.x, q.z, q.angle)
        })
        .collect())
}

/// A workspace sweep over folding-line positions (`start`, `stop`, `step`, m, inclusive)
/// and relaxation cases, as `fold-plan sweep` runs it (its budget of sample batches per
/// cell, so the same rows on any machine apart from the seconds); one row per cell, JSON.
#[pyfunction]
#[pyo3(signature = (robot, x_f, cases=vec![0, 1, 2, 3], problem=None, jobs=None, batches=5,
    time_limit=20.0, seed=None, shard=None, srdf=None, joint_limits=None,
    package_paths=Vec::new(), yaw=None, near_side=None))]
#[allow(clippy::too_many_arguments)]
fn sweep(
    py: Python<'_>,
    robot: PathBuf,
    x_f: (f64, f64, f64),
    cases: Vec<u8>,
    problem: Option<PathBuf>,
    jobs: Option<usize>,
    batches: u64,
    time_limit: f64,
    seed: Option<u64>,
    shard: Option<(usize, usize)>,
    srdf: Option<PathBuf>,
    joint_limits: Option<PathBuf>,
    package_paths: Vec<PathBuf>,
    yaw: Option<(f64, f64, f64)>,
    near_side: Option<(f64, f64, f64)>,
) -> PyResult<String> {
    let values = grid_values(x_f.0, x_f.1, x_f.2).map_err(|e| bad(format!("x_f: {e}")))?;
    let (second, second_values) = match (yaw, near_side) {
        (Some(_), Some(_)) => {
            return Err(bad(
                "yaw and near_side: a 2D sweep has one second axis, give one of them",
            ))
        }
        (Some(r), None) => (
            Some(SecondAxis::Yaw),
            Some(grid_values(r.0, r.1, r.2).map_err(|e| bad(format!("yaw: {e}")))?),
        ),
        (None, Some(r)) => (
            Some(SecondAxis::NearSide),
            Some(grid_values(r.0, r.1, r.2).map_err(|e| bad(format!("near_side: {e}")))?),
        ),
        (None, None) => (None, None),
    };
    let cases = cases
        .iter()
        .map(|&c| {
            RelaxCase::from_number(c).ok_or_else(|| bad(format!("case {c}: expected 0, 1, 2 or 3")))
        })
        .collect::<PyResult<Vec<_>>>()?;
    if batches == 0 {
        return Err(bad("batches must be at least 1"));
    }
    if !(time_limit.is_finite() && time_limit > 0.0) {
        return Err(bad(format!(
            "time_limit = {time_limit}: expected a positive number of seconds"
        )));
    }
    let jobs = match jobs {
        Some(0) => return Err(bad("jobs must be at least 1")),
        Some(j) => j,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let mut cells = grid(&values, second_values.as_deref(), &cases);
    if let Some((i, n)) = shard {
        if i == 0 || n == 0 || i > n {
            return Err(bad(format!("shard ({i}, {n}): expected 1 <= i <= n")));
        }
        cells = shard_of(cells, i, n);
    }
    let spec = spec_of(problem, None, None, None, true)?;
    let seed = seed.unwrap_or(spec.planner.seed);
    let (robot, srdf) = robot_files(robot, srdf, joint_limits, package_paths)
        .load()
        .map_err(bad)?;
    let setup = SweepSetup::new(Arc::new(robot), srdf, spec, second, "atlas").map_err(bad)?;
    let planner = pipeline_planner(batches, time_limit, seed, None);
    let results = py
        .detach(|| run_sweep(&setup, &cells, jobs, &planner, &|_| {}, None))
        .map_err(|e| bad(format!("jobs = {jobs}: cannot start the threads: {e}")))?
        .ok_or_else(|| bad("the sweep stopped"))?;
    let rows: Vec<serde_json::Value> = results
        .iter()
        .map(|r| {
            let mut row = serde_json::json!({
                "x_f": r.cell.x_f,
                "case": r.cell.case.number(),
                "planner": r.planner,
                "feasible": r.feasible,
                "reason": r.reason(),
                "seconds": r.seconds,
                "states": r.states,
            });
            if let (Some(axis), Some(v)) = (second, r.cell.second) {
                row[axis.name()] = serde_json::json!(v);
            }
            row
        })
        .collect();
    Ok(serde_json::Value::from(rows).to_string())
}

/// The loop height h_m (metres) of the folded state of material `eta`.
#[pyfunction]
#[pyo3(signature = (eta, length=1.0, thickness=1e-3, width=1.0))]
fn hm(eta: f64, length: f64, thickness: f64, width: f64) -> PyResult<f64> {
    let strip = Strip::new(length, width, thickness).map_err(bad)?;
    fold_plan::garment::hm(eta, &strip).map_err(bad)
}

/// The material eta of a measured loop height `h_m` (the free fold test).
#[pyfunction]
#[pyo3(signature = (h_m, length=1.0, thickness=1e-3, width=1.0))]
fn estimate_eta(h_m: f64, length: f64, thickness: f64, width: f64) -> PyResult<f64> {
    let strip = Strip::new(length, width, thickness).map_err(bad)?;
    fold_plan::garment::estimate_eta(h_m, &strip).map_err(bad)
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("FoldPlanError", m.py().get_type::<FoldPlanError>())?;
    m.add("NoPlanError", m.py().get_type::<NoPlanError>())?;
    m.add_function(wrap_pyfunction!(plan_fold, m)?)?;
    m.add_function(wrap_pyfunction!(verify, m)?)?;
    m.add_function(wrap_pyfunction!(fold_path, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    m.add_function(wrap_pyfunction!(hm, m)?)?;
    m.add_function(wrap_pyfunction!(estimate_eta, m)?)?;
    Ok(())
}
