//! The plan that leaves the tool: states with their step and time stamp.

use serde::{Deserialize, Serialize};

use super::trajectory::TimingReport;
use crate::task::StepKind;

/// One state of a plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanState {
    /// The step the state belongs to.
    pub step: StepKind,
    /// All planning coordinates, in the order of [`Plan::coordinates`].
    pub x: Vec<f64>,
    /// Time from the start of the plan, s.
    pub t: f64,
    /// Velocity of each robot joint, rad/s (m/s for a prismatic joint); empty in a plan
    /// that is not timed.
    #[serde(default)]
    pub v: Vec<f64>,
    /// Acceleration of each robot joint, rad/s^2 (m/s^2).
    #[serde(default)]
    pub a: Vec<f64>,
}

/// A complete fold plan: approach, grasp, fold, release.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    /// Names of all planning coordinates in order (robot joints, then virtual joints).
    pub coordinates: Vec<String>,
    /// The robot joint names (the first `robot_joints.len()` coordinates).
    pub robot_joints: Vec<String>,
    /// The states, in order.
    pub states: Vec<PlanState>,
    /// How the states were timed (None in a plan from elsewhere that says nothing of it).
    #[serde(default)]
    pub timing: Option<TimingReport>,
}

impl Plan {
    /// The states of one step.
    pub fn step_states(&self, step: StepKind) -> impl Iterator<Item = (usize, &PlanState)> {
        self.states
            .iter()
            .enumerate()
            .filter(move |(_, s)| s.step == step)
    }

    /// Path length in joint space (robot joints only, Euclidean), rad.
    pub fn joint_path_length(&self) -> f64 {
        let n = self.robot_joints.len();
        self.states
            .windows(2)
            .map(|w| {
                w[0].x[..n]
                    .iter()
                    .zip(&w[1].x[..n])
                    .map(|(a, b)| (b - a) * (b - a))
                    .sum::<f64>()
                    .sqrt()
            })
            .sum()
    }

    /// Duration, s.
    pub fn duration(&self) -> f64 {
        self.states.last().map(|s| s.t).unwrap_or(0.0)
    }
}
