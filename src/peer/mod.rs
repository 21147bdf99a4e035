//! The standard constrained-planning problems of PEER-PROBLEMS.md (the OMPL 1.5.2
//! demos in `demos/constraint/`), defined exactly as there: sphere, kinematic,
//! implicitchain, parallel, and torus (with a procedurally generated maze).
//!
//! Builds only on [`crate::manifold`] and [`crate::planner`]: the standard problems are
//! what the generic planner is measured on, with no robot or garment in sight.
// Numeric kernels index several arrays in lockstep, and `!(a <= b)` is the
// deliberate NaN-rejecting form of a tolerance test.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]
pub mod implicitchain;
pub mod kinematic;
pub mod parallel;
pub mod sphere;
pub mod torus;

use crate::planner::{Goal, Space};
use thiserror::Error;

/// A planning query: a space, a start and a goal.
pub struct PeerProblem {
    /// Problem name (`sphere`, `kinematic`, ...).
    pub name: &'static str,
    /// The space (constraint, bounds, validity, metric).
    pub space: Space,
    /// Start state.
    pub start: Vec<f64>,
    /// Goal state.
    pub goal: Vec<f64>,
}

impl PeerProblem {
    /// The goal as a [`Goal`].
    pub fn goal(&self) -> Goal {
        Goal::State(self.goal.clone())
    }
}

/// Names accepted by [`problem`].
pub const NAMES: [&str; 5] = ["sphere", "kinematic", "implicitchain", "parallel", "torus"];

/// An unknown problem name.
#[derive(Debug, Clone, PartialEq, Error)]
#[error(
    "unknown problem {0:?}; expected one of sphere, kinematic, implicitchain, parallel, torus."
)]
pub struct UnknownProblem(pub String);

/// Builds a standard problem by name.
pub fn problem(name: &str) -> Result<PeerProblem, UnknownProblem> {
    match name {
        "sphere" => Ok(sphere::problem()),
        "kinematic" => Ok(kinematic::problem()),
        "implicitchain" => Ok(implicitchain::problem()),
        "parallel" => Ok(parallel::problem()),
        "torus" => Ok(torus::problem()),
        other => Err(UnknownProblem(other.to_string())),
    }
}
