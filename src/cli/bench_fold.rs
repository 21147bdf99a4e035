//! `fold-plan bench fold`: the main job's planning time over seeds.

use std::sync::Arc;

use fold_plan::fold::plan_fold;
use serde_json::json;

use super::fold::fold_options;
use super::problem::ProblemArgs;
use super::CliError;

#[derive(Debug, clap::Args)]
pub struct BenchFoldArgs {
    #[command(flatten)]
    pub problem: ProblemArgs,
    /// Fold-step planner (as for the main job).
    #[arg(long, default_value = "atlas-connect")]
    pub planner: String,
    /// Seeds 1..=runs.
    #[arg(long, default_value_t = 20)]
    pub runs: u64,
    /// Time limit per run, s (default: the problem's).
    #[arg(long)]
    pub time_limit: Option<f64>,
    /// One JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &BenchFoldArgs) -> Result<(), CliError> {
    if args.runs == 0 {
        return Err(CliError::BadInput("--runs must be at least 1".into()));
    }
    let method = super::fold::parse_method(&args.planner)?;
    let (robot, srdf, spec) = args.problem.load_any()?;
    if !spec.later_folds.is_empty() {
        return sequence(args, method, robot, &srdf, &spec);
    }
    let task = Arc::new(super::problem::build_task(robot, &srdf, spec)?);
    let mut times = Vec::new();
    let mut failures = Vec::new();
    let cpu0 = super::bench::cpu_seconds();
    for seed in 1..=args.runs {
        let opts = fold_options(&task, method, Some(seed), args.time_limit, None);
        match plan_fold(&task, &opts, None) {
            Ok((_, stats, report)) => {
                if !report.valid {
                    failures.push(format!("seed {seed}: plan failed verify"));
                }
                times.push(stats.planning_seconds);
            }
            Err(f) => {
                failures.push(format!("seed {seed}: {}", f.reason));
                times.push(opts.time_limit);
            }
        }
    }
    // The process's CPU time over the runs (every thread), per run: against the
    // planning times it separates a machine that is busy elsewhere from work done.
    let cpu = super::bench::cpu_seconds()
        .zip(cpu0)
        .map(|(b, a)| (b - a) / args.runs as f64);
    let (median, min, max) = spread(&times);
    let solved = args.runs as usize - failures.len();
    if args.json {
        outln!(
            "{}",
            json!({"runs": args.runs, "solved": solved, "median_s": median, "min_s": min, "max_s": max, "cpu_s_per_run": cpu, "planner": args.planner, "failures": failures})
        );
    } else {
        outln!(
            "fold '{}' x_f = {}: solved {solved} of {} (failures counted at the time limit); planning time median {:.3} s, min {:.3} s, max {:.3} s ({})",
            task.spec().name,
            task.spec().fold.x_f,
            args.runs,
            median,
            min,
            max,
            args.planner
        );
        if let Some(c) = cpu {
            outln!(
                "mean CPU time per run {:.3} s, all threads (10 ms clock ticks)",
                c
            );
        }
        for f in &failures {
            outln!("  {f}");
        }
    }
    Ok(())
}

/// Median, min and max of `times` (not empty).
fn spread(times: &[f64]) -> (f64, f64, f64) {
    let mut sorted = times.to_vec();
    let median = super::bench::median(&mut sorted);
    (median, sorted[0], sorted[sorted.len() - 1])
}

/// A fold sequence: each seed plans the whole sequence; the planning time of each fold
/// (solved runs only) and of the sequence (a failed run counted at the time limit of every
/// fold it did not finish, as for a single fold).
fn sequence(
    args: &BenchFoldArgs,
    method: fold_plan::fold::FoldMethod,
    robot: Arc<fold_plan::robot::Robot>,
    srdf: &fold_plan::robot::Srdf,
    spec: &fold_plan::task::FoldSpec,
) -> Result<(), CliError> {
    use fold_plan::fold::sequence::plan_sequence;
    let count = 1 + spec.later_folds.len();
    let mut per_fold: Vec<Vec<f64>> = vec![Vec::new(); count];
    let mut totals = Vec::new();
    let mut failures = Vec::new();
    for seed in 1..=args.runs {
        let opts = |task: &fold_plan::task::FoldTask| {
            fold_options(task, method, Some(seed), args.time_limit, None)
        };
        let limit = args.time_limit.unwrap_or(spec.planner.time_limit);
        match plan_sequence(robot.clone(), srdf, spec, &opts, None) {
            Ok(p) => {
                if !p.folds.iter().all(|f| f.report.valid) {
                    failures.push(format!("seed {seed}: a fold failed verify"));
                }
                for (k, f) in p.folds.iter().enumerate() {
                    per_fold[k].push(f.stats.planning_seconds);
                }
                totals.push(p.folds.iter().map(|f| f.stats.planning_seconds).sum());
            }
            Err(f) if f.bad_input => {
                return Err(CliError::BadInput(format!("problem '{}': {f}", spec.name)))
            }
            Err(f) => {
                failures.push(format!("seed {seed}: {f}"));
                totals.push(limit * (count + 1 - f.fold) as f64);
            }
        }
    }
    let solved = args.runs as usize - failures.len();
    let (median, min, max) = spread(&totals);
    let folds: Vec<serde_json::Value> = per_fold
        .iter()
        .enumerate()
        .map(|(k, t)| {
            if t.is_empty() {
                json!({"fold": k + 1, "runs": 0})
            } else {
                let (m, lo, hi) = spread(t);
                json!({"fold": k + 1, "runs": t.len(), "median_s": m, "min_s": lo, "max_s": hi})
            }
        })
        .collect();
    if args.json {
        outln!(
            "{}",
            json!({"runs": args.runs, "solved": solved, "median_s": median, "min_s": min, "max_s": max, "planner": args.planner, "folds": folds, "failures": failures})
        );
        return Ok(());
    }
    outln!(
        "fold sequence '{}' ({count} folds): solved {solved} of {} (failures counted at the time limit of each fold not planned); whole sequence median {median:.3} s, min {min:.3} s, max {max:.3} s ({})",
        spec.name, args.runs, args.planner
    );
    for f in &folds {
        match f.get("median_s") {
            Some(m) => outln!(
                "  fold {}: median {:.3} s, min {:.3} s, max {:.3} s over {} solved runs",
                f["fold"],
                m.as_f64().unwrap_or(0.0),
                f["min_s"].as_f64().unwrap_or(0.0),
                f["max_s"].as_f64().unwrap_or(0.0),
                f["runs"]
            ),
            None => outln!("  fold {}: no solved run", f["fold"]),
        }
    }
    for f in &failures {
        outln!("  {f}");
    }
    Ok(())
}
