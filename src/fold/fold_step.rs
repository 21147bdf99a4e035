//! The fold step planned on its manifold by the generic planners (AtlasRRT, projection
//! RRT-Connect): the task becomes a [`Space`] (the fold step's ranges, its locks, the
//! monotone progress p, collision validity) and the end of the fold a [`GoalSet`].

use std::fmt;
use std::sync::Arc;

use rand_chacha::ChaCha8Rng;

use crate::manifold::{
    project, project_centred, BoundedOptions, Constraint, Fixed, ProjectOptions, ProjectScratch,
};
use crate::planner::postprocess::{resample, PostError};
use crate::planner::{
    Budget, Goal, GoalSet, PlanError, PlannerKind, PlannerOptions, Space, SpaceError,
};
use crate::task::{Endpoint, FoldTask, StepKind};

use super::validity::CollisionFree;

/// ||F|| the generic planners keep along their straight segments for the fold task (the
/// reference setting of the standard problems, PEER-PROBLEMS.md); the returned states are
/// then projected to the plan tolerance.
pub const ATLAS_TOLERANCE: f64 = 1e-4;

/// Tolerance of the projection of a goal sample onto the fold end (tighter than the
/// plan's: the goal is a state of the plan).
pub const GOAL_TOLERANCE: f64 = 1e-9;

/// Iteration limit of that projection (it starts from a random state).
pub const GOAL_ITERATIONS: usize = 80;

/// Largest Newton step of that projection.
pub const GOAL_MAX_STEP: f64 = 0.3;

/// Iteration limit of the final tightening of each state to the plan tolerance (from a
/// state within [`ATLAS_TOLERANCE`]: a few iterations suffice).
pub const TIGHTEN_ITERATIONS: usize = 30;

/// Why the fold step could not be planned on its manifold.
#[derive(Debug, Clone, PartialEq)]
pub enum FoldStepFailure {
    /// The fold step's space could not be built.
    Space(SpaceError),
    /// The planner found no path.
    Planner {
        /// Which planner.
        kind: PlannerKind,
        /// Why.
        error: PlanError,
    },
    /// Its path could not be resampled to the joint step.
    Resample {
        /// Which planner.
        kind: PlannerKind,
        /// Why.
        error: PostError,
    },
    /// A state of its path did not tighten to the plan tolerance.
    Tighten {
        /// Which planner.
        kind: PlannerKind,
        /// The tolerance.
        tolerance: f64,
    },
}

impl fmt::Display for FoldStepFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FoldStepFailure::Space(e) => write!(f, "fold space: {e}"),
            FoldStepFailure::Planner { kind, error } => write!(f, "{} fold: {error}", kind.name()),
            FoldStepFailure::Resample { kind, error } => {
                write!(f, "{} fold: resampling: {error}", kind.name())
            }
            FoldStepFailure::Tighten { kind, tolerance } => write!(
                f,
                "{} fold: a state did not tighten to {tolerance:e}",
                kind.name()
            ),
        }
    }
}

impl std::error::Error for FoldStepFailure {}

/// States at the end of the fold with the given locks (the azimuths of the grasp).
struct FoldEnd {
    task: Arc<FoldTask>,
    locks: Vec<(usize, f64)>,
    lower: Vec<f64>,
    upper: Vec<f64>,
}

impl GoalSet for FoldEnd {
    fn is_satisfied(&self, x: &[f64]) -> bool {
        (x[self.task.fold_index()] - 1.0).abs() < 1e-9
    }
    fn sample(&self, rng: &mut ChaCha8Rng, out: &mut [f64]) -> bool {
        let mut x = self.task.random_state(Endpoint::FoldEnd, rng);
        for &(i, v) in &self.locks {
            x[i] = v;
        }
        let mut locks = self.locks.clone();
        locks.retain(|(i, _)| *i != self.task.fold_index());
        locks.push((self.task.fold_index(), 1.0));
        // The held coordinates dropped, not locked by rows (`Fixed`): the same steps on a
        // smaller system.
        let c = Fixed::new(self.task.as_ref(), &locks);
        let (lo, hi) = (c.reduce(&self.lower), c.reduce(&self.upper));
        let opts = BoundedOptions {
            tolerance: GOAL_TOLERANCE,
            max_iterations: GOAL_ITERATIONS,
            max_step: GOAL_MAX_STEP,
        };
        let mut xr = c.reduce(&x);
        let converged = project_centred(&c, &mut xr, &lo, &hi, &opts).converged();
        c.expand(&xr, &mut x);
        if !converged {
            return false;
        }
        self.task.wrap_joints(&mut x);
        if self
            .task
            .range_violation(self.task.step(StepKind::Fold), &x)
            .is_some()
            || !self.task.collision_free(&x, &mut self.task.scratch())
        {
            return false;
        }
        out.copy_from_slice(&x);
        true
    }
}

/// Plans the fold step from `start` (a grasp end) with `kind`; returns states from
/// `start` to p = 1, every joint step at most `max_joint_step`, every state projected to
/// `tolerance`.
pub fn fold_on_manifold(
    task: &Arc<FoldTask>,
    kind: PlannerKind,
    start: &[f64],
    budget: Budget,
    seed: u64,
    max_joint_step: f64,
    tolerance: f64,
) -> Result<Vec<Vec<f64>>, FoldStepFailure> {
    let step = task.step(StepKind::Fold).clone();
    let locks = step.lock_values(start);
    let validity = CollisionFree { task: task.clone() };
    let mut builder = Space::builder(task.clone() as Arc<dyn Constraint>)
        .bounds(step.lower.clone(), step.upper.clone())
        .monotone(task.fold_index())
        .validity(validity)
        .resolution(task.spec().planner.check_resolution)
        .tolerance(ATLAS_TOLERANCE);
    for &(i, v) in &locks {
        builder = builder.lock(i, v);
    }
    let space = builder.build().map_err(FoldStepFailure::Space)?;
    let goal = Goal::Set(Arc::new(FoldEnd {
        task: task.clone(),
        locks: locks.clone(),
        lower: step.lower.clone(),
        upper: step.upper.clone(),
    }));
    let opts = PlannerOptions {
        seed,
        budget,
        ..PlannerOptions::default()
    };
    let result = kind
        .plan(&space, start, &goal, &opts)
        .map_err(|error| FoldStepFailure::Planner { kind, error })?;
    let path = resample(&space, &result.path, max_joint_step)
        .map_err(|error| FoldStepFailure::Resample { kind, error })?;
    // Tighten every state to the plan tolerance with p held.
    let popts = ProjectOptions {
        tolerance,
        max_iterations: TIGHTEN_ITERATIONS,
        ..ProjectOptions::default()
    };
    let mut out = Vec::with_capacity(path.len());
    for mut x in path {
        let mut l = locks.clone();
        l.push((task.fold_index(), x[task.fold_index()]));
        let c = Fixed::new(task.as_ref(), &l);
        let mut s = ProjectScratch::for_constraint(&c);
        let mut xr = c.reduce(&x);
        if !project(&c, &mut xr, &popts, &mut s).converged() {
            return Err(FoldStepFailure::Tighten { kind, tolerance });
        }
        c.expand(&xr, &mut x);
        out.push(x);
    }
    Ok(out)
}
