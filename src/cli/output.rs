//! Plan files: the versioned JSON plan, CSV, and the ROS trajectory_msgs/JointTrajectory
//! layout; written atomically (a temporary file beside the target, then a rename), so a
//! failure or an interruption never leaves a partial file.

use std::io::Write;
use std::path::Path;

use fold_plan::fold::{FoldPlanStats, Plan, VerifyReport};
use fold_plan::task::FoldSpec;
use serde_json::json;

use super::CliError;

/// Schema name and version of the JSON plan file.
pub const PLAN_SCHEMA: &str = "fold-plan/plan";
pub const PLAN_VERSION: u32 = 1;

/// Output formats of a plan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    Json,
    Csv,
    Ros,
}

/// The JSON plan document.
pub fn plan_json(
    plan: &Plan,
    spec: &FoldSpec,
    seed: u64,
    stats: &FoldPlanStats,
    planner: &str,
    verify: &VerifyReport,
) -> serde_json::Value {
    json!({
        "schema": PLAN_SCHEMA,
        "version": PLAN_VERSION,
        "tool_version": env!("CARGO_PKG_VERSION"),
        "seed": seed,
        "problem": spec,
        "coordinates": plan.coordinates,
        "robot_joints": plan.robot_joints,
        "states": plan.states,
        "planner": {
            "name": planner,
            "method": stats.planner,
            "planning_seconds": stats.planning_seconds,
            "sampling_seconds": stats.sampling_seconds,
            "verify_seconds": stats.verify_seconds,
            "start_samples": stats.start_samples,
            "start_valid": stats.start_valid,
            "end_samples": stats.end_samples,
            "end_valid": stats.end_valid,
            "starts_tried": stats.starts_tried,
            "dropped": stats.dropped,
            "states": plan.states.len(),
        },
        "verify": verify,
    })
}

/// CSV: `step,t,<coordinates...>`, one row per state.
pub fn plan_csv(plan: &Plan) -> String {
    let mut out = String::from("step,t");
    for c in &plan.coordinates {
        out.push(',');
        out.push_str(c);
    }
    out.push('\n');
    for s in &plan.states {
        out.push_str(s.step.name());
        out.push_str(&format!(",{}", s.t));
        for v in &s.x {
            out.push_str(&format!(",{v}"));
        }
        out.push('\n');
    }
    out
}

/// trajectory_msgs/JointTrajectory of the robot joints: positions, velocities (central
/// differences in time, zero at both ends) and time_from_start {secs, nsecs}.
pub fn plan_ros(plan: &Plan) -> serde_json::Value {
    let n = plan.robot_joints.len();
    let k = plan.states.len();
    let points: Vec<_> = (0..k)
        .map(|i| {
            let s = &plan.states[i];
            let vel: Vec<f64> = (0..n)
                .map(|j| {
                    if i == 0 || i + 1 == k {
                        return 0.0;
                    }
                    let (a, b) = (&plan.states[i - 1], &plan.states[i + 1]);
                    let dt = b.t - a.t;
                    if dt > 0.0 {
                        (b.x[j] - a.x[j]) / dt
                    } else {
                        0.0
                    }
                })
                .collect();
            let secs = s.t.floor();
            json!({
                "positions": &s.x[..n],
                "velocities": vel,
                "time_from_start": {"secs": secs as i64, "nsecs": ((s.t - secs) * 1e9).round() as i64},
            })
        })
        .collect();
    json!({"joint_names": plan.robot_joints, "points": points})
}

/// Writes `contents` to `path` atomically.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), CliError> {
    let io = |e: std::io::Error| CliError::Io(format!("cannot write {}: {e}", path.display()));
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .ok_or_else(|| CliError::BadInput(format!("{} is not a file path", path.display())))?;
    let tmp = dir.join(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(contents)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(io(e));
    }
    Ok(())
}
