//! The whole fold: approach, grasp, fold, release, planned, time-stamped and verified.
//!
//! The closed-chain steps are planned by continuation along their progress coordinate
//! ([`super::follow`]) from seeded start states of the grasp; the approach is a free-space
//! motion from the home configuration. A start whose chain cannot be followed through is
//! dropped and the next tried, until one plan passes [`super::verify`] or the time limit.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

use serde::Serialize;

use super::fold_atlas::fold_on_manifold;
use super::follow::{follow, follow_coordinate, FollowOptions};
use super::free::{free_motion, FreeOptions};
use super::types::{time_stamps, Plan, PlanState};
use super::verify::{verify, VerifyOptions, VerifyReport};
use super::{Budget, PlannerKind};
use crate::task::{Endpoint, FoldTask, StepKind};

/// How the fold step is planned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FoldMethod {
    /// Continuation only.
    Continuation,
    /// Continuation first; where it stops, the given manifold planner (with
    /// [`FoldPlanOptions::manifold_seconds`] per attempt).
    Manifold(PlannerKind),
}

/// Settings of [`plan_fold`].
#[derive(Debug, Clone)]
pub struct FoldPlanOptions {
    pub seed: u64,
    pub method: FoldMethod,
    /// Time per manifold-planner attempt on the fold step, s.
    pub manifold_seconds: f64,
    /// Iterations per manifold-planner attempt (the deterministic budget of a sweep; the
    /// seconds above still cap it).
    pub manifold_iterations: usize,
    /// Stop after this many sample batches: a budget of work rather than time, so the
    /// outcome does not depend on the machine's speed (sweeps). `None`: time limit only.
    pub max_batches: Option<u64>,
    /// Fold-end states per batch tried backwards.
    pub backward_per_batch: usize,
    /// Wall-clock limit, s.
    pub time_limit: f64,
    /// Fold-end samples drawn per batch (tried backwards).
    pub end_batch: usize,
    /// Grasp-start samples drawn per batch (tried forwards).
    pub start_batch: usize,
    pub follow: FollowOptions,
    pub free: FreeOptions,
    /// Fraction of each joint's velocity limit used by the time stamps.
    pub velocity_fraction: f64,
    pub verify: VerifyOptions,
}

impl FoldPlanOptions {
    /// The settings of a task's spec (planner section).
    pub fn from_task(task: &FoldTask) -> FoldPlanOptions {
        let p = &task.spec().planner;
        FoldPlanOptions {
            seed: p.seed,
            method: FoldMethod::Manifold(PlannerKind::AtlasConnect),
            manifold_seconds: 0.25,
            manifold_iterations: Budget::default().iterations,
            max_batches: None,
            backward_per_batch: 4,
            time_limit: p.time_limit,
            end_batch: 20,
            start_batch: 10,
            follow: FollowOptions {
                tolerance: p.tolerance * 1e-2,
                max_joint_step: p.max_joint_step,
                segment_tolerance: SEGMENT_TOLERANCE,
                check_resolution: p.check_resolution,
                initial_step: 0.02,
                min_step: 1e-4,
                clearance_margin: 0.10,
            },
            free: FreeOptions {
                check_resolution: p.check_resolution,
                max_joint_step: p.max_joint_step,
                seed: p.seed,
                iterations: 2000,
            },
            velocity_fraction: 0.25,
            verify: VerifyOptions {
                tolerance: p.tolerance,
                segment_tolerance: SEGMENT_TOLERANCE,
                resolution: p.check_resolution / 2.0,
                max_joint_step: p.max_joint_step,
            },
        }
    }
}

/// Largest ||F|| (m, rad) allowed on the straight segment between two plan states: the
/// robot interpolates joints linearly, so the grippers leave the fold path by up to this
/// much between states (1 mm).
pub const SEGMENT_TOLERANCE: f64 = 1e-3;

/// What the planner did.
#[derive(Debug, Clone, Default, Serialize)]
pub struct FoldPlanStats {
    pub planner: String,
    pub planning_seconds: f64,
    pub start_samples: usize,
    pub start_valid: usize,
    pub end_samples: usize,
    pub end_valid: usize,
    pub starts_tried: usize,
    /// Time spent drawing and projecting start and end samples, s.
    pub sampling_seconds: f64,
    /// Time spent in the independent verify of finished attempts, s.
    pub verify_seconds: f64,
    /// Why earlier starts were dropped ("grasp at d_f = 0.42: collision ...").
    pub dropped: Vec<String>,
    pub states: usize,
}

/// Why no plan came out.
#[derive(Debug, Clone, Serialize)]
pub struct FoldPlanFailure {
    pub reason: String,
    pub stats: Box<FoldPlanStats>,
}

impl FoldPlanFailure {
    /// A failure whose stats carry the planning time since `started`.
    pub fn after(reason: String, mut stats: FoldPlanStats, started: Instant) -> FoldPlanFailure {
        stats.planning_seconds = started.elapsed().as_secs_f64();
        FoldPlanFailure {
            reason,
            stats: Box::new(stats),
        }
    }
}

/// Plans the complete fold of `task`. `cancel`, when set, stops the search promptly.
pub fn plan_fold(
    task: &Arc<FoldTask>,
    opts: &FoldPlanOptions,
    cancel: Option<&AtomicBool>,
) -> Result<(Plan, FoldPlanStats, VerifyReport), FoldPlanFailure> {
    let clock = Instant::now();
    let mut stats = FoldPlanStats {
        planner: "continuation".into(),
        ..Default::default()
    };
    let fail =
        |reason: String, stats: FoldPlanStats| Err(FoldPlanFailure::after(reason, stats, clock));
    if let Some(why) = task.unreachable() {
        return fail(format!("no valid start: {why}"), stats);
    }
    let nr = task.robot().dof();
    let mut batch = 0u64;
    let mut failures = std::collections::BTreeMap::<String, usize>::new();
    let out_of_time = || {
        clock.elapsed().as_secs_f64() >= opts.time_limit
            || cancel.is_some_and(|c| c.load(Ordering::Relaxed))
    };
    // A planned attempt is returned only if verify accepts it; otherwise why is recorded.
    let accept = |attempt: Result<Plan, String>, how: &str, stats: &mut FoldPlanStats| match attempt
    {
        Ok(plan) => {
            let t = Instant::now();
            let report = verify(task, &plan, &opts.verify);
            stats.verify_seconds += t.elapsed().as_secs_f64();
            if report.valid {
                stats.planning_seconds = clock.elapsed().as_secs_f64();
                stats.states = plan.states.len();
                return Some((plan, stats.clone(), report));
            }
            let first = &report.violations[0];
            let step = plan.states[first.state.min(plan.states.len() - 1)]
                .step
                .name();
            stats.dropped.push(format!(
                "verify ({how}): state {} ({step}) {}: {}",
                first.state, first.what, first.detail
            ));
            None
        }
        Err(why) => {
            stats.dropped.push(why);
            None
        }
    };
    let batches_left = |batch: u64| opts.max_batches.is_none_or(|m| batch < m);
    while clock.elapsed().as_secs_f64() < opts.time_limit && batches_left(batch) {
        if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            return fail("cancelled".into(), stats);
        }
        // Backward: from seeded states at the end of the fold.
        let t = Instant::now();
        let ends = task.sample_endpoint(
            Endpoint::FoldEnd,
            opts.end_batch,
            opts.seed.wrapping_mul(2_000_003).wrapping_add(batch),
        );
        batch += 1;
        stats.sampling_seconds += t.elapsed().as_secs_f64();
        stats.end_samples += ends.tries;
        stats.end_valid += ends.valid;
        for end in ends.states.iter().take(opts.backward_per_batch) {
            if out_of_time() {
                break;
            }
            stats.starts_tried += 1;
            let attempt = plan_from_end(task, end, opts, nr);
            if let Some(done) = accept(attempt, "backward", &mut stats) {
                return Ok(done);
            }
        }
        let t = Instant::now();
        let report = task.sample_endpoint(
            Endpoint::GraspStart,
            opts.start_batch,
            opts.seed.wrapping_mul(1_000_003).wrapping_add(batch),
        );
        stats.sampling_seconds += t.elapsed().as_secs_f64();
        stats.start_samples += report.tries;
        stats.start_valid += report.valid;
        for (k, c) in &report.failures {
            *failures.entry(k.clone()).or_insert(0) += c;
        }
        for start in report.states {
            if out_of_time() {
                break;
            }
            stats.starts_tried += 1;
            let seed = opts.seed.wrapping_add(stats.starts_tried as u64);
            let attempt = plan_from(task, &start, opts, nr, seed);
            if let Some(done) = accept(attempt, "forward", &mut stats) {
                return Ok(done);
            }
        }
    }
    if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
        return fail("cancelled".into(), stats);
    }
    // "No valid start" only when nothing could be tried from either end; once attempts
    // ran (backward ones need no grasp start), the budget was spent on them.
    // Name what stopped the search: the clock (which can cut a batch short, so a run on
    // a slower machine may differ) or the batch budget (the same on any machine).
    let budget = if clock.elapsed().as_secs_f64() >= opts.time_limit {
        format!("the {} s time limit", opts.time_limit)
    } else {
        format!("{batch} batch{}", if batch == 1 { "" } else { "es" })
    };
    let reason = if stats.starts_tried == 0 {
        let f: Vec<String> = failures.iter().map(|(k, c)| format!("{k} {c}")).collect();
        let which = if stats.end_valid == 0 {
            "start or goal"
        } else {
            "start"
        };
        format!(
            "no valid {which}: none of {} seeded grasp-start samples was valid ({}), {} of {} fold-end samples, within the budget ({budget})",
            stats.start_samples,
            f.join(", "),
            stats.end_valid,
            stats.end_samples,
        )
    } else {
        format!(
            "budget spent: {budget}, {} valid of {} grasp-start and {} valid of {} fold-end samples, {} attempts, none completed the fold (last: {})",
            stats.start_valid,
            stats.start_samples,
            stats.end_valid,
            stats.end_samples,
            stats.starts_tried,
            stats.dropped.last().cloned().unwrap_or_default()
        )
    };
    fail(reason, stats)
}

/// Plans backwards from a state at the end of the fold: the fold followed back to p = 0,
/// the elevations brought to zero there (the grasp holds the finger flat), the grasp
/// followed back to d_f = 0; then the release forwards and the approach.
fn plan_from_end(
    task: &FoldTask,
    end: &[f64],
    opts: &FoldPlanOptions,
    nr: usize,
) -> Result<Plan, String> {
    let fold_step = task.step(StepKind::Fold);
    let mut fold = follow_coordinate(
        task,
        fold_step,
        end,
        task.fold_index(),
        0.0,
        &[],
        &opts.follow,
    )
    .map_err(|f| {
        format!(
            "fold (backward) stopped at p = {:.3}: {}",
            f.progress, f.reason
        )
    })?;
    fold.reverse();
    // At p = 0: each elevation to zero, as a self-motion at constant progress. The states
    // run from the fold's first state to a state with flat elevations; reversed, they
    // lead from the grasp end into the fold.
    let mut x = fold[0].clone();
    let mut flatten: Vec<Vec<f64>> = vec![x.clone()];
    let mut flat: Vec<(usize, f64)> = Vec::new();
    for k in 0..task.gripper_count() {
        let i = task.elevation_index(k);
        if x[i].abs() > 1e-12 {
            let part = follow_coordinate(task, fold_step, &x, i, 0.0, &flat, &opts.follow)
                .map_err(|f| {
                    format!(
                        "flattening the elevation of gripper {k} stopped at {:.3}: {}",
                        f.progress, f.reason
                    )
                })?;
            x = part.last().cloned().expect("follow returns the start");
            flatten.extend(part.into_iter().skip(1));
        }
        flat.push((i, 0.0));
    }
    flatten.reverse();
    flatten.pop();
    flatten.extend(fold);
    let fold = flatten;
    let grasp_end = fold[0].clone();
    let mut grasp = follow_coordinate(
        task,
        task.step(StepKind::Grasp),
        &grasp_end,
        task.grasp_index(),
        0.0,
        &[],
        &opts.follow,
    )
    .map_err(|f| {
        format!(
            "grasp (backward) stopped at d_f = {:.3}: {}",
            f.progress, f.reason
        )
    })?;
    grasp.reverse();
    let start = grasp[0].clone();
    release_and_assemble(task, &start, grasp, fold, opts, nr)
}

fn plan_from(
    task: &Arc<FoldTask>,
    start: &[f64],
    opts: &FoldPlanOptions,
    nr: usize,
    seed: u64,
) -> Result<Plan, String> {
    let grasp = follow(task, task.step(StepKind::Grasp), start, &opts.follow)
        .map_err(|f| format!("grasp stopped at d_f = {:.3}: {}", f.progress, f.reason))?;
    let fold_start = grasp.last().cloned().expect("follow returns the start");
    let fold = match follow(task, task.step(StepKind::Fold), &fold_start, &opts.follow) {
        Ok(f) => f,
        Err(f) => {
            let why = format!("fold stopped at p = {:.3}: {}", f.progress, f.reason);
            match opts.method {
                FoldMethod::Continuation => return Err(why),
                FoldMethod::Manifold(kind) => fold_on_manifold(
                    task,
                    kind,
                    &fold_start,
                    Budget {
                        seconds: opts.manifold_seconds,
                        iterations: opts.manifold_iterations,
                        ..Budget::default()
                    },
                    seed,
                    opts.follow.max_joint_step,
                    opts.follow.tolerance,
                )
                .map_err(|e| format!("{why}; then {e}"))?,
            }
        }
    };
    release_and_assemble(task, start, grasp, fold, opts, nr)
}

/// The release followed from the end of `fold`, then the whole plan assembled.
fn release_and_assemble(
    task: &FoldTask,
    start: &[f64],
    grasp: Vec<Vec<f64>>,
    fold: Vec<Vec<f64>>,
    opts: &FoldPlanOptions,
    nr: usize,
) -> Result<Plan, String> {
    let release_start = fold.last().cloned().expect("follow returns the start");
    let release = follow(
        task,
        task.step(StepKind::Release),
        &release_start,
        &opts.follow,
    )
    .map_err(|f| format!("release stopped at d_f = {:.3}: {}", f.progress, f.reason))?;
    assemble(task, start, grasp, fold, release, opts, nr)
}

pub(crate) fn assemble(
    task: &FoldTask,
    start: &[f64],
    grasp: Vec<Vec<f64>>,
    fold: Vec<Vec<f64>>,
    release: Vec<Vec<f64>>,
    opts: &FoldPlanOptions,
    nr: usize,
) -> Result<Plan, String> {
    let mut home = start.to_vec();
    home[..nr].fill(0.0);
    let approach =
        free_motion(task, &home, start, &opts.free).map_err(|e| format!("approach: {e}"))?;
    let mut states = Vec::new();
    for (kind, part) in [
        (StepKind::Approach, approach),
        (StepKind::Grasp, grasp),
        (StepKind::Fold, fold),
        (StepKind::Release, release),
    ] {
        let part = if kind == StepKind::Approach {
            part
        } else {
            thin(task, &part, &opts.verify, nr)
        };
        for x in part {
            states.push(PlanState {
                step: kind,
                x,
                t: 0.0,
            });
        }
    }
    time_stamps(
        &mut states,
        nr,
        &task.robot().velocity_limits(),
        opts.velocity_fraction,
    );
    Ok(Plan {
        coordinates: task.coordinates().to_vec(),
        robot_joints: task
            .robot()
            .joint_names()
            .iter()
            .map(|s| s.to_string())
            .collect(),
        states,
    })
}

/// Greedy thinning of a closed-chain step's states: from each kept state, the next kept
/// one is the farthest whose straight segment still passes verify's checks (joint step,
/// closure along the segment, collision). The plan gets shorter, and no interior state can
/// be dropped without breaking a check (so a deleted state is caught by verify).
fn thin(task: &FoldTask, part: &[Vec<f64>], v: &VerifyOptions, nr: usize) -> Vec<Vec<f64>> {
    if part.len() <= 2 {
        return part.to_vec();
    }
    let ok = |a: &[f64], b: &[f64]| -> bool {
        let jump = super::max_abs_diff(&a[..nr], &b[..nr]);
        if jump > v.max_joint_step {
            return false;
        }
        super::verify::segment_interior(a, b, v.resolution, 2, |_, z| {
            task.residual(z) <= v.segment_tolerance * super::follow::SEGMENT_SAFETY
                && task.collision_free(z)
        })
    };
    let mut out = vec![part[0].clone()];
    let mut i = 0;
    while i + 1 < part.len() {
        let mut j = i + 1;
        while j + 1 < part.len() && ok(&part[i], &part[j + 1]) {
            j += 1;
        }
        out.push(part[j].clone());
        i = j;
    }
    out
}
