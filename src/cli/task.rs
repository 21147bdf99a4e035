//! `fold-plan task`: the task's dimensions, its steps with ranges and locks, and how
//! start and goal sampling goes.

use fold_plan::manifold::Constraint;
use fold_plan::task::{Endpoint, FoldTask, Lock, SampleReport};
use serde_json::json;

use super::problem::ProblemArgs;
use super::CliError;

#[derive(Debug, clap::Args)]
pub struct TaskArgs {
    #[command(flatten)]
    pub problem: ProblemArgs,
    /// Seeded samples to project for each of the start and the goal set.
    #[arg(long, default_value_t = 500)]
    pub tries: usize,
    /// Random seed of the sampling (default: the problem's planner seed).
    #[arg(long, allow_hyphen_values = true, value_parser = super::syntax::parse_seed)]
    pub seed: Option<u64>,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

fn report_json(r: &SampleReport) -> serde_json::Value {
    json!({"tries": r.tries, "valid": r.valid, "failures": r.failures,
        "collision_pairs": r.collision_pairs, "limit_offenders": r.limit_offenders})
}

fn steps_json(task: &FoldTask) -> Vec<serde_json::Value> {
    task.steps()
        .iter()
        .map(|s| {
            let ranges: Vec<[f64; 2]> = s.lower.iter().zip(&s.upper).map(|(a, b)| [*a, *b]).collect();
            let locked: Vec<&str> = s
                .locks
                .iter()
                .enumerate()
                .filter(|(_, l)| !matches!(l, Lock::Free))
                .map(|(i, _)| task.coordinates()[i].as_str())
                .collect();
            json!({"name": s.kind.name(), "ranges": ranges, "locked": locked, "closed_chain": s.closed})
        })
        .collect()
}

pub fn run(args: &TaskArgs) -> Result<(), CliError> {
    if args.tries == 0 {
        return Err(CliError::BadInput(
            "--tries 0: expected at least 1 sample per end".into(),
        ));
    }
    let task = args.problem.task()?;
    let seed = args.seed.unwrap_or(task.spec().planner.seed);
    let unreachable = task.unreachable().map(|u| u.to_string());
    let (start, goal) = (
        task.sample_endpoint(Endpoint::GraspStart, args.tries, seed),
        task.sample_endpoint(Endpoint::FoldEnd, args.tries, seed.wrapping_add(1)),
    );
    if args.json {
        outln!(
            "{}",
            json!({
                "ambient_dim": task.ambient_dim(),
                "manifold_dim": task.manifold_dim(),
                "coordinates": task.coordinates(),
                "steps": steps_json(&task),
                "start": report_json(&start),
                "goal": report_json(&goal),
                "unreachable": unreachable,
            })
        );
    } else {
        let spec = task.spec();
        outln!(
            "fold task '{}': x_f = {} m, path {}, {} gripper(s), relaxations: azimuth {}, elevation {}, torso {}",
            spec.name,
            spec.fold.x_f,
            spec.fold.path,
            task.gripper_count(),
            spec.relax.azimuth,
            spec.relax.elevation,
            spec.relax.torso
        );
        outln!(
            "ambient dimension {}, {} closure equations, manifold dimension {}",
            task.ambient_dim(),
            task.codim(),
            task.manifold_dim()
        );
        outln!("coordinates: {}", task.coordinates().join(", "));
        for s in task.steps() {
            let locked: Vec<String> = s
                .locks
                .iter()
                .enumerate()
                .filter_map(|(i, l)| match l {
                    Lock::Free => None,
                    Lock::At(v) => Some(format!("{} = {v:.4}", task.coordinates()[i])),
                    Lock::Inherited => Some(format!(
                        "{} (held from the step before)",
                        task.coordinates()[i]
                    )),
                })
                .collect();
            outln!(
                "step {:<8} {}; locked: {}",
                s.kind.name(),
                if s.closed {
                    "closed chain"
                } else {
                    "free-space motion"
                },
                if locked.is_empty() {
                    "none".into()
                } else {
                    locked.join(", ")
                }
            );
            let free: Vec<String> = (0..s.lower.len())
                .filter(|i| matches!(s.locks[*i], Lock::Free) && *i >= task.robot().dof())
                .map(|i| {
                    format!(
                        "{} [{:.4}, {:.4}]",
                        task.coordinates()[i],
                        s.lower[i],
                        s.upper[i]
                    )
                })
                .collect();
            if !free.is_empty() {
                outln!("         free virtual joints: {}", free.join(", "));
            }
        }
        for (what, r) in [
            ("start (grasp begins)", &start),
            ("goal (fold ends)", &goal),
        ] {
            let failures: Vec<String> =
                r.failures.iter().map(|(k, v)| format!("{k} {v}")).collect();
            outln!(
                "{what}: {} valid of {} seeded samples; failures: {}",
                r.valid,
                r.tries,
                if failures.is_empty() {
                    "none".into()
                } else {
                    failures.join(", ")
                }
            );
            // The most frequent offenders, so that a new robot's problem can be fixed.
            let top = |m: &std::collections::BTreeMap<String, usize>| -> String {
                let mut v: Vec<(&String, &usize)> = m.iter().collect();
                v.sort_by(|a, b| b.1.cmp(a.1).then(a.0.cmp(b.0)));
                v.iter()
                    .take(5)
                    .map(|(k, n)| format!("{k} ({n})"))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            if !r.collision_pairs.is_empty() {
                outln!("  colliding pairs: {}", top(&r.collision_pairs));
            }
            if !r.limit_offenders.is_empty() {
                outln!("  out of range: {}", top(&r.limit_offenders));
            }
        }
        if let Some(why) = &unreachable {
            outln!("{why}");
        }
    }
    if start.valid == 0 || goal.valid == 0 {
        let which = if start.valid == 0 { "start" } else { "goal" };
        let why = unreachable.unwrap_or_else(|| {
            format!(
                "none of {} seeded samples projected to a valid state",
                args.tries
            )
        });
        return Err(CliError::NoResult(format!("no valid {which} state: {why}")));
    }
    Ok(())
}
