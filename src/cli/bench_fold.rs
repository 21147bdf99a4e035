//! `fold-plan bench fold`: the main job's planning time over seeds.

use std::sync::Arc;

use fold_plan::fold::{plan_fold, FoldPlanOptions};
use serde_json::json;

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
    let task = Arc::new(args.problem.task()?);
    let mut times = Vec::new();
    let mut failures = Vec::new();
    for seed in 1..=args.runs {
        let mut opts = FoldPlanOptions::from_task(&task);
        opts.seed = seed;
        opts.approach.seed = seed;
        opts.method = method;
        if let Some(t) = args.time_limit {
            opts.time_limit = t;
        }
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
    let mut sorted = times.clone();
    sorted.sort_by(|a, b| a.total_cmp(b));
    let median = if sorted.len() % 2 == 1 {
        sorted[sorted.len() / 2]
    } else {
        0.5 * (sorted[sorted.len() / 2 - 1] + sorted[sorted.len() / 2])
    };
    let solved = args.runs as usize - failures.len();
    if args.json {
        println!(
            "{}",
            json!({"runs": args.runs, "solved": solved, "median_s": median, "min_s": sorted[0], "max_s": sorted[sorted.len() - 1], "planner": args.planner, "failures": failures})
        );
    } else {
        println!(
            "fold '{}' x_f = {}: solved {solved} of {} (failures counted at the time limit); planning time median {:.3} s, min {:.3} s, max {:.3} s ({})",
            task.spec().name,
            task.spec().fold.x_f,
            args.runs,
            median,
            sorted[0],
            sorted[sorted.len() - 1],
            args.planner
        );
        for f in &failures {
            println!("  {f}");
        }
    }
    Ok(())
}
