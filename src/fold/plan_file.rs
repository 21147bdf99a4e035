//! The versioned JSON plan file (`fold-plan --out plan.json`, the Python package's
//! `Plan.to_json()`): the plan's states with their timing, the problem it solves, the
//! planner's statistics and verify's report.

use serde_json::json;

use super::failure::FoldPlanStats;
use super::plan::Plan;
use super::verify::VerifyReport;
use crate::task::FoldSpec;

/// Schema name and version of the JSON plan file.
pub const PLAN_SCHEMA: &str = "fold-plan/plan";
/// See [`PLAN_SCHEMA`].
pub const PLAN_VERSION: u32 = 2;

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
        "timing": plan.timing,
        "planner": {
            "name": planner,
            "method": stats.planner,
            "planning_seconds": stats.planning_seconds,
            "sampling_seconds": stats.sampling_seconds,
            "verify_seconds": stats.verify_seconds,
            "timing_seconds": stats.timing_seconds,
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
