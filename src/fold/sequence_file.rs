//! `fold-plan verify` on the plan file of a fold sequence: every fold cut out of the
//! joined plan and checked as a single fold ([`check_plan_file`]) against its problem,
//! which is recomputed from the sequence's problem ([`fold_specs`]), never read from the
//! file's `sequence` section.
//!
//! A later fold's plan starts at the join: the robot where the fold before it ended, at
//! rest, with the fold's own virtual coordinates (held through its approach, so those of
//! its first state in the file).

use std::sync::Arc;

use serde_json::{json, Value};

use super::plan_file::{check_plan_file, CheckAgainst, CheckedPlan, PlanFileError};
use super::sequence::fold_specs;
use crate::robot::{Robot, Srdf};
use crate::task::FoldSpec;

/// Whether the plan file `text` holds a fold sequence (its problem has later folds).
pub fn is_sequence_file(text: &str) -> bool {
    serde_json::from_str::<Value>(text)
        .ok()
        .and_then(|v| v.get("problem").cloned())
        .and_then(|p| serde_json::from_value::<FoldSpec>(p).ok())
        .is_some_and(|p| !p.later_folds.is_empty())
}

/// Checks every fold of the sequence plan file `text` (module doc): one checked plan per
/// fold, in order. The states must say their fold (1, 2, ... in order, each fold's states
/// together).
pub fn check_sequence_file(
    text: &str,
    name: &str,
    robot: Arc<Robot>,
    robot_name: &str,
    srdf: &Srdf,
    against: CheckAgainst,
    stop: &(dyn Fn() -> bool + Sync),
) -> Result<Vec<CheckedPlan>, PlanFileError> {
    let bad = PlanFileError::BadInput;
    let doc: Value =
        serde_json::from_str(text).map_err(|e| bad(format!("plan file {name}: {e}")))?;
    let file_problem: FoldSpec = serde_json::from_value(doc["problem"].clone())
        .map_err(|e| bad(format!("plan file {name}: problem: {e}")))?;
    let sequence = match &against.problem {
        Some((p, _)) => p.clone(),
        None => file_problem,
    };
    let count = 1 + sequence.later_folds.len();
    let states = doc["states"]
        .as_array()
        .ok_or_else(|| bad(format!("plan file {name}: states: expected an array")))?;
    // Each fold's states: a run of consecutive states with its number.
    let mut runs: Vec<(usize, usize)> = Vec::new();
    for (i, s) in states.iter().enumerate() {
        let k = s["fold"].as_u64().ok_or_else(|| {
            bad(format!(
                "plan file {name}: state {i}: no \"fold\" (a sequence's states say their fold)"
            ))
        })? as usize;
        let next = runs.len() + 1;
        match runs.last_mut() {
            Some((fold, end)) if *fold == k => *end = i + 1,
            _ if k == next => runs.push((k, i + 1)),
            _ => {
                return Err(bad(format!(
                    "plan file {name}: state {i}: fold {k} where fold {} or {next} was expected (each fold's states together, in order)",
                    next - 1
                )))
            }
        }
    }
    if runs.len() != count {
        return Err(bad(format!(
            "plan file {name}: its states hold {} folds, its problem {count}",
            runs.len()
        )));
    }
    let n = robot.dof();
    let joints = |i: usize| -> Result<Vec<f64>, PlanFileError> {
        states[i]["x"]
            .as_array()
            .filter(|x| x.len() >= n)
            .map(|x| {
                x[..n]
                    .iter()
                    .filter_map(Value::as_f64)
                    .collect::<Vec<f64>>()
            })
            .filter(|q| q.len() == n)
            .ok_or_else(|| {
                bad(format!(
                    "plan file {name}: state {i}: x: expected {n} robot joints first"
                ))
            })
    };
    let homes = runs[..count - 1]
        .iter()
        .map(|&(_, end)| joints(end - 1))
        .collect::<Result<Vec<_>, _>>()?;
    let specs = fold_specs(&robot, srdf, &sequence, &homes)
        .map_err(|e| bad(format!("plan file {name}: {e}")))?;
    let mut out = Vec::with_capacity(count);
    let mut from = 0;
    for (k, &(_, to)) in runs.iter().enumerate() {
        let mut own: Vec<Value> = Vec::with_capacity(to - from + 1);
        if k > 0 {
            let mut start = states[from].clone();
            let join = &states[from - 1];
            for j in 0..n {
                start["x"][j] = join["x"][j].clone();
            }
            for key in ["t", "v", "a"] {
                start[key] = join[key].clone();
            }
            own.push(start);
        }
        own.extend(states[from..to].iter().cloned());
        let t0 = own[0]["t"].as_f64().unwrap_or(0.0);
        for s in &mut own {
            let t = s["t"].as_f64().unwrap_or(f64::NAN);
            s["t"] = json!(t - t0);
            if let Some(o) = s.as_object_mut() {
                o.remove("fold");
            }
        }
        let mut single = doc.clone();
        single["problem"] = serde_json::to_value(&specs[k]).expect("a spec serialises");
        single["states"] = Value::Array(own);
        if let Some(o) = single.as_object_mut() {
            o.remove("sequence");
        }
        let fold_against = CheckAgainst {
            problem: against
                .problem
                .as_ref()
                .map(|(_, src)| (specs[k].clone(), format!("{src}, fold {}", k + 1))),
            resolution: against.resolution,
        };
        let text = serde_json::to_string(&single).expect("serialises");
        out.push(check_plan_file(
            &text,
            &format!("{name} (fold {} of {count})", k + 1),
            robot.clone(),
            robot_name,
            srdf,
            fold_against,
            stop,
        )?);
        from = to;
    }
    Ok(out)
}
