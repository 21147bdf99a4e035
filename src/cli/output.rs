//! Plan files: the versioned JSON plan, CSV, and the ROS trajectory_msgs/JointTrajectory
//! layout (written by [`super::files::write_output`]).

use std::ops::Range;

use fold_plan::fold::Plan;
use serde_json::json;

use super::CliError;

pub use fold_plan::fold::plan_file::plan_json;

/// Output formats of a plan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    Json,
    Csv,
    Ros,
}

/// CSV: `step,t,<coordinates...>,<joint>.v...,<joint>.a...`, one row per state:
/// positions of every coordinate, then the robot joints' velocities and accelerations.
/// A fold sequence's plan (`folds`: each fold's states) has a first column `fold_number`
/// (1-based; `fold` is the fold-progress coordinate);
/// the join state belongs to the fold it ends.
pub fn plan_csv(plan: &Plan, folds: Option<&[Range<usize>]>) -> String {
    let fold_of =
        |i: usize| folds.and_then(|f| f.iter().position(|r| r.contains(&i)).map(|k| k + 1));
    let mut out = String::from(if folds.is_some() {
        "fold_number,step,t"
    } else {
        "step,t"
    });
    for c in &plan.coordinates {
        out.push(',');
        out.push_str(c);
    }
    for suffix in ["v", "a"] {
        for j in &plan.robot_joints {
            out.push_str(&format!(",{j}.{suffix}"));
        }
    }
    out.push('\n');
    let n = plan.robot_joints.len();
    for (i, s) in plan.states.iter().enumerate() {
        if folds.is_some() {
            out.push_str(&format!("{},", fold_of(i).unwrap_or(0)));
        }
        out.push_str(s.step.name());
        out.push_str(&format!(",{}", s.t));
        for v in &s.x {
            out.push_str(&format!(",{v}"));
        }
        for list in [&s.v, &s.a] {
            for j in 0..n {
                out.push_str(&format!(",{}", list.get(j).copied().unwrap_or(0.0)));
            }
        }
        out.push('\n');
    }
    out
}

/// `time_from_start` as ROS's {secs, nsecs}: whole seconds and the nanoseconds left,
/// 0 <= nsecs < 1e9, both within int32 (None past 2^31 s).
pub fn ros_duration(t: f64) -> Option<(i32, i32)> {
    if !(t.is_finite() && t >= 0.0) {
        return None;
    }
    let total = (t * 1e9).round();
    let secs = (total / 1e9).floor();
    let nsecs = total - secs * 1e9;
    if secs > i32::MAX as f64 {
        return None;
    }
    Some((secs as i32, nsecs as i32))
}

/// trajectory_msgs/JointTrajectory of the robot joints: positions, velocities and
/// accelerations of the timed plan, and time_from_start {secs, nsecs}. A controller needs
/// strictly increasing times, so a state at the same instant as the one before it (the
/// boundary of two steps, where the robot rests) is one point.
pub fn plan_ros(plan: &Plan) -> Result<serde_json::Value, CliError> {
    let n = plan.robot_joints.len();
    let mut points = Vec::with_capacity(plan.states.len());
    let mut last: Option<(i32, i32)> = None;
    for s in &plan.states {
        let stamp = ros_duration(s.t).ok_or_else(|| {
            CliError::BadInput(format!(
                "time {} s cannot be a ROS duration (int32 seconds)",
                s.t
            ))
        })?;
        if last == Some(stamp) {
            continue;
        }
        last = Some(stamp);
        let pick = |list: &[f64]| -> Vec<f64> {
            (0..n)
                .map(|j| list.get(j).copied().unwrap_or(0.0))
                .collect()
        };
        points.push(json!({
            "positions": &s.x[..n],
            "velocities": pick(&s.v),
            "accelerations": pick(&s.a),
            "time_from_start": {"secs": stamp.0, "nsecs": stamp.1},
        }));
    }
    Ok(json!({"joint_names": plan.robot_joints, "points": points}))
}
