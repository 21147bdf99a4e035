//! The plan that leaves the tool: states with their step and time stamp.

use serde::{Deserialize, Serialize};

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

/// Time stamps under joint velocity limits: each segment takes the longest of
/// |dq_i| / (fraction * v_max_i) over the robot joints (trapezoid-free, constant speed per
/// segment: slow enough that garment dynamics can be neglected).
pub fn time_stamps(states: &mut [PlanState], n_robot: usize, v_max: &[f64], fraction: f64) {
    let mut t = 0.0;
    for i in 0..states.len() {
        if i > 0 {
            let dt = (0..n_robot)
                .map(|j| (states[i].x[j] - states[i - 1].x[j]).abs() / (fraction * v_max[j]))
                .fold(0.0, f64::max);
            t += dt.max(1e-3);
        }
        states[i].t = t;
    }
}
