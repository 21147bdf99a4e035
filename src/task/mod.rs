//! The fold task as a closed kinematic chain (FOLD-TASK.md): the problem spec, the task
//! chain with its virtual joints, the closure constraint F(x) = 0 with its analytic
//! Jacobian, the steps with their ranges and locks, and start/goal sampling.

mod chain;
mod error;
mod fold_task;
mod sample;
mod spec;

use std::sync::Arc;

pub use chain::{inverse_left_jacobian, log_so3, TaskGeometry, TaskPose};
pub use error::TaskError;
pub use fold_task::{FoldTask, Lock, Step, StepKind};
pub use sample::{Endpoint, SampleFailure, SampleReport};
pub use spec::{
    Corner, FoldLineSpec, FoldSpec, GarmentSpec, GripperSpec, PathKind, PlannerSpec, RelaxSpec,
    TableSpec, ToolSpec, TOWEL_TOML,
};

use crate::garment::{CircularPath, FoldPath};

/// The fold path of a spec, in the fold plane with the folding line at x = 0.
pub fn build_path(spec: &FoldSpec) -> Result<Arc<dyn FoldPath>, TaskError> {
    let l = spec.moving_length();
    match spec.fold.path {
        PathKind::Circular => Ok(Arc::new(CircularPath::new(0.0, l))),
        other => Err(TaskError::Path(format!(
            "the {other} path model is not available in this build yet"
        ))),
    }
}
