//! The two planners as a sweep runs them: the fold pipeline under a deterministic budget
//! of sample batches, and the IK baseline.

use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use super::cell::{Attempt, Share};
use crate::baseline::{IkBaseline, IkOptions};
use crate::fold::sequence::plan_sequence;
use crate::fold::{plan_fold, FoldPlanOptions};
use crate::task::FoldTask;

/// Iterations per manifold-planner attempt in a sweep cell: a deterministic budget in
/// place of the main job's 0.25 s (the cell's time limit is only a safety cap). The first
/// tranche's choice; no sweep of it was recorded.
pub const SWEEP_MANIFOLD_ITERATIONS: usize = 400;

/// A planner as a sweep runs it.
pub type CellPlanner = Box<dyn Fn(&Arc<FoldTask>, Share) -> Attempt + Sync>;

/// The fold pipeline as a sweep cell's planner: its share of `batches` sample batches and
/// of the safety `time_limit` (s), every cell with `seed`.
pub fn pipeline_planner(
    batches: u64,
    time_limit: f64,
    seed: u64,
    cancel: Option<&'static AtomicBool>,
) -> CellPlanner {
    Box::new(move |task: &Arc<FoldTask>, share: Share| {
        let mut opts = FoldPlanOptions::from_task(task).with_seed(seed);
        opts.max_batches = Some(share.of(batches));
        opts.time_limit = time_limit * share.fraction();
        // Deterministic manifold attempts: an iteration budget; the only clock is the
        // attempt's time limit, which plan_fold names when it stops the search.
        opts.manifold_iterations = SWEEP_MANIFOLD_ITERATIONS;
        opts.manifold_seconds = opts.time_limit;
        if !task.spec().later_folds.is_empty() {
            // A fold sequence: every fold with the budget of a single fold; feasible when
            // every fold plans, the reason naming the fold that does not.
            let each = |_: &FoldTask| opts.clone();
            let (robot, srdf) = task.given();
            return plan_sequence(robot.clone(), srdf, task.spec(), &each, cancel)
                .map(|p| p.plan.states.len())
                .map_err(|f| f.to_string());
        }
        match plan_fold(task, &opts, cancel) {
            Ok((plan, ..)) => Ok(plan.states.len()),
            Err(f) => Err(f.reason.to_string()),
        }
    })
}

/// The IK baseline as a sweep cell's planner (deterministic: its grids are fixed and the
/// same whatever the share, a fixed azimuth being one value of the grid; the time limit
/// is only a safety cap).
pub fn baseline_planner(
    time_limit: f64,
    seed: u64,
    cancel: Option<&'static AtomicBool>,
) -> CellPlanner {
    Box::new(move |task: &Arc<FoldTask>, share: Share| {
        let mut o = IkOptions::from_task(task);
        o.seed = seed;
        o.time_limit = time_limit * share.fraction();
        match IkBaseline::new(o).plan(task, cancel) {
            Ok((plan, ..)) => Ok(plan.states.len()),
            Err(f) => Err(f.reason.to_string()),
        }
    })
}
