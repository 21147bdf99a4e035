//! The fold task as a closed kinematic chain (FOLD-TASK.md): the problem spec, the task
//! chain with its virtual joints, the closure constraint F(x) = 0 with its analytic
//! Jacobian, the steps with their ranges and locks, the state queries (collision with the
//! finger's table exception, clearance) into a caller-owned [`TaskScratch`], and
//! start/goal sampling.
//!
//! Builds on [`crate::robot`], [`crate::collision`], [`crate::garment`] and
//! [`crate::manifold`]; it must never import the planners, the fold pipeline, the baseline,
//! the sweeps or the CLI (the task says what a fold is, not how to search for one), and
//! it parses no command-line text.

mod attempts;
mod chain;
mod error;
mod fold_task;
mod queries;
mod sample;
mod spec;
mod steps;
pub mod validate;

use std::sync::Arc;

pub use attempts::FirstAttempts;
pub use chain::{TaskGeometry, TaskPose};
pub use error::TaskError;
pub use fold_task::{home_configuration, FoldTask, FINGER_BELOW_TOP};
pub use queries::TaskScratch;
pub use sample::{Endpoint, SampleFailure, SampleReport, Unreachable};
pub use spec::{
    Corner, FoldLineSpec, FoldSpec, GarmentSpec, GripperSpec, LaterFoldSpec, LegsSpec, PathKind,
    PlannerSpec, RelaxCase, RelaxSpec, RobotSpec, TableSpec, TcpSpec, ToolSpec, TOWEL_TOML,
};
pub use steps::{Lock, Step, StepKind};

use crate::garment::{CircularPath, FoldPath, LinearPath, PhysicsPath, Strip};

/// The fold path of a spec, in the fold plane with the folding line at x = 0 (the physics
/// path is solved here: GARMENT-MODEL.md 4.4).
pub fn build_path(spec: &FoldSpec) -> Result<Arc<dyn FoldPath>, TaskError> {
    // The values first: an eta the model cannot solve is named as garment.eta, not blamed
    // on the BVP.
    spec.validate().map_err(|what| TaskError::Invalid {
        origin: spec.name.clone(),
        what,
    })?;
    let l = spec.moving_length();
    let err = |e: crate::garment::GarmentError| TaskError::Path(e.to_string());
    let path: Arc<dyn FoldPath> = match spec.fold.path {
        PathKind::Linear => Arc::new(LinearPath::new(0.0, l).map_err(err)?),
        PathKind::Circular => Arc::new(CircularPath::new(0.0, l).map_err(err)?),
        PathKind::Physics => {
            let g = &spec.garment;
            if (l - g.length / 2.0).abs() > 1e-12 {
                return Err(TaskError::Path(format!(
                    "fold.moving_length = {l}: the physics path folds the garment in the middle (moving length {} = garment.length / 2)",
                    g.length / 2.0
                )));
            }
            let strip = Strip::new(g.length, g.width, g.thickness).map_err(err)?;
            Arc::new(PhysicsPath::solve(&strip, g.eta, 0.0, spec.fold.states).map_err(err)?)
        }
    };
    Ok(if spec.fold.landing_height != 0.0 {
        Arc::new(crate::garment::RaisedLanding::new(
            path,
            spec.fold.landing_height,
        ))
    } else {
        path
    })
}
