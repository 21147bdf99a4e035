//! The fold task's collision checks as validity predicates of the generic planners: each
//! keeps its task scratch in the planner's workspace, so nothing is locked or shared.

use std::sync::Arc;

use crate::collision::CollisionModel;
use crate::manifold::Workspace;
use crate::planner::StateValidity;
use crate::task::{FoldTask, TaskScratch};

/// A state of the task's coordinates is valid if it is collision free
/// ([`FoldTask::collision_free`]).
pub struct CollisionFree {
    /// The task.
    pub task: Arc<FoldTask>,
}

impl StateValidity for CollisionFree {
    fn workspace(&self) -> Workspace {
        Workspace::with(self.task.scratch())
    }
    fn is_valid(&self, x: &[f64], ws: &mut Workspace) -> bool {
        let s = ws.get(|| self.task.scratch());
        self.task.collision_free(x, s)
    }
}

/// A robot configuration (the robot joints only) is valid if, completed by fixed
/// virtual coordinates, it is free in a variant of the task's collision model (a padded
/// one).
pub struct FreeInModel {
    /// The task.
    pub task: Arc<FoldTask>,
    /// The collision model to check in.
    pub model: CollisionModel,
    /// The virtual coordinates appended to every configuration.
    pub tail: Vec<f64>,
}

/// The workspace of [`FreeInModel`]: the task scratch and the completed state.
struct FreeWork {
    task: TaskScratch,
    state: Vec<f64>,
}

impl FreeInModel {
    fn work(&self) -> FreeWork {
        FreeWork {
            task: self.task.scratch(),
            state: Vec::new(),
        }
    }
}

impl StateValidity for FreeInModel {
    fn workspace(&self) -> Workspace {
        Workspace::with(self.work())
    }
    fn is_valid(&self, q: &[f64], ws: &mut Workspace) -> bool {
        let w = ws.get(|| self.work());
        w.state.clear();
        w.state.extend_from_slice(q);
        w.state.extend_from_slice(&self.tail);
        self.task
            .collision_free_in(&self.model, &w.state, &mut w.task)
    }
}
