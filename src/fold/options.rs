//! The settings of the fold pipeline and their named defaults, each with what chose it.

use super::approach::{ApproachOptions, APPROACH_ITERATIONS};
use super::continuation::{
    FollowOptions, CLEARANCE_MARGIN, INITIAL_PROGRESS_STEP, MIN_PROGRESS_STEP,
};
use super::shorten::RELAX_SWEEPS;
use super::trajectory::{TimingOptions, SAMPLE_STEP, TIMING_REFINEMENTS};
use super::verify::{VerifyOptions, DYNAMICS_SLACK};
use crate::planner::{Budget, Deadline, PlannerKind};
use crate::task::FoldTask;

/// Largest ||F|| (m, rad) allowed on the straight segment between two plan states: the
/// robot interpolates joints linearly, so the grippers leave the fold path by up to this
/// much between states (1 mm).
pub const SEGMENT_TOLERANCE: f64 = 1e-3;

/// Fold-end samples drawn per batch (tried backwards) and grasp-start samples drawn per
/// batch (tried forwards): 20 and 10 replaced one batch of 40 starts in the first tranche
/// (commit 827c78a: the towel's physics fold 20 of 20 solved, median 1.35 s then).
pub const END_BATCH: usize = 20;

/// See [`END_BATCH`].
pub const START_BATCH: usize = 10;

/// Fold-end states of a batch tried backwards (the rest of the batch's valid ends are
/// not used): the first tranche's value, with the backward attempts introduced in commit
/// 4f97db6.
pub const BACKWARD_PER_BATCH: usize = 4;

/// Time per manifold-planner attempt on the fold step, s: the first tranche's choice
/// (every towel plan so far came from the backward attempts, docs/fold-task.md, and the
/// forward attempts' fold steps rarely finish); no sweep of it was recorded.
pub const MANIFOLD_SECONDS: f64 = 0.25;

/// The continuation's closure tolerance as a fraction of the plan's: its states are
/// projected two orders of magnitude tighter than verify requires of a state (the first
/// tranche's choice; no measurement of it was recorded).
pub const FOLLOW_TOLERANCE_FACTOR: f64 = 1e-2;

/// Verify's segment resolution as a fraction of the planner's check resolution: verify
/// looks at twice as many points as the planner did, so it is the stricter check.
pub const VERIFY_RESOLUTION_FACTOR: f64 = 0.5;

/// Shortcut attempts on the fold step: the towel's fold step at x_f = 0.4 (seeds 1-3,
/// 2026-12-17, before pairs were filtered by their chord) moved 12.3-12.8 rad without
/// shortcuts, 8.6-10.1 with 40 attempts, 8.1-8.6 with 200 and 8.0-8.7 with 400 (seeds
/// 1-5). With the waypoint relaxation after them, the whole plans' joint paths (seeds 1-5)
/// had medians 13.86 rad with 200 attempts, 14.01 with 100, 14.05 with 50 and 14.30 with
/// none; 200 attempts took 121 ms of the main job's planning time and 50 took 28 ms,
/// and 200 take 93-95 ms since their segment walks were deferred to the end.
pub const SHORTCUTS: usize = 200;

/// Seed streams of the pipeline: the fold-end samples of batch b use
/// seed * END_SEED_STRIDE + b, the grasp-start samples seed * START_SEED_STRIDE + b
/// (two primes, so the streams of different seeds and batches do not coincide).
pub const END_SEED_STRIDE: u64 = 2_000_003;

/// See [`END_SEED_STRIDE`].
pub const START_SEED_STRIDE: u64 = 1_000_003;

/// How the fold step is planned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FoldMethod {
    /// Continuation only.
    Continuation,
    /// Continuation first; where it stops, the given manifold planner (with
    /// [`FoldPlanOptions::manifold_seconds`] per attempt).
    Manifold(PlannerKind),
}

/// Settings of [`super::plan_fold`].
#[derive(Debug, Clone)]
pub struct FoldPlanOptions {
    /// Seed of the whole search (samples, manifold planner, approach).
    pub seed: u64,
    /// How the fold step is planned.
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
    /// The continuation's settings.
    pub follow: FollowOptions,
    /// The approach's settings.
    pub approach: ApproachOptions,
    /// The timing of the states.
    pub timing: TimingOptions,
    /// Shortcut attempts on the fold step ([`crate::fold::shorten`]); 0 for none.
    pub shortcuts: usize,
    /// Sweeps of the fold step's waypoint relaxation after them; 0 for none.
    pub relax_sweeps: usize,
    /// What verify checks against.
    pub verify: VerifyOptions,
    /// When an attempt gives up (set by [`FoldPlanOptions::until`]; `plan_fold` sets it
    /// from [`FoldPlanOptions::time_limit`]).
    pub deadline: Deadline,
}

impl FoldPlanOptions {
    /// The settings of a task's spec (planner section) with the named defaults.
    pub fn from_task(task: &FoldTask) -> FoldPlanOptions {
        let p = &task.spec().planner;
        FoldPlanOptions {
            seed: p.seed,
            method: FoldMethod::Manifold(PlannerKind::AtlasConnect),
            manifold_seconds: MANIFOLD_SECONDS,
            manifold_iterations: Budget::default().iterations,
            max_batches: None,
            backward_per_batch: BACKWARD_PER_BATCH,
            time_limit: p.time_limit,
            end_batch: END_BATCH,
            start_batch: START_BATCH,
            follow: FollowOptions {
                tolerance: p.tolerance * FOLLOW_TOLERANCE_FACTOR,
                max_joint_step: p.max_joint_step,
                segment_tolerance: SEGMENT_TOLERANCE,
                check_resolution: p.check_resolution,
                initial_step: INITIAL_PROGRESS_STEP,
                min_step: MIN_PROGRESS_STEP,
                clearance_margin: CLEARANCE_MARGIN,
                deadline: Deadline::NEVER,
                cancel: None,
            },
            approach: ApproachOptions {
                check_resolution: p.check_resolution,
                max_joint_step: p.max_joint_step,
                seed: p.seed,
                iterations: APPROACH_ITERATIONS,
                deadline: Deadline::NEVER,
            },
            shortcuts: SHORTCUTS,
            relax_sweeps: RELAX_SWEEPS,
            timing: TimingOptions {
                sample_step: SAMPLE_STEP,
                tool_speed: task.spec().garment.max_tool_speed,
                rate: None,
                refinements: TIMING_REFINEMENTS,
                tolerance: p.tolerance * FOLLOW_TOLERANCE_FACTOR,
                deadline: Deadline::NEVER,
            },
            verify: VerifyOptions {
                tolerance: p.tolerance,
                segment_tolerance: SEGMENT_TOLERANCE,
                resolution: p.check_resolution * VERIFY_RESOLUTION_FACTOR,
                max_joint_step: p.max_joint_step,
                dynamics_slack: DYNAMICS_SLACK,
            },
            deadline: Deadline::NEVER,
        }
    }

    /// The options with every long loop of an attempt (continuations, approach, manifold
    /// planner, shortening, timing) stopping at `deadline`.
    pub fn until(mut self, deadline: Deadline) -> FoldPlanOptions {
        self.deadline = deadline;
        self.follow.deadline = deadline;
        self.approach.deadline = deadline;
        self.timing.deadline = deadline;
        self
    }

    /// Sets the seed of the whole search (the samples, the manifold planner and the
    /// approach).
    pub fn with_seed(mut self, seed: u64) -> FoldPlanOptions {
        self.seed = seed;
        self.approach.seed = seed;
        self
    }
}
