//! `fold-plan bench ik-vs-atlas`: the manifold planner and the IK-based baseline on the
//! same sweep grid and cases; per case and planner the feasible x_f ranges and the median
//! and largest planning time per cell, as a markdown table (the one in
//! docs/benchmarks.md), plus each planner's wall-clock time for the whole grid.

use std::sync::atomic::Ordering;

use fold_plan::sweep::{grid, run_sweep, CellResult, SweepSetup};

use super::fold::CANCEL;
use super::problem::ProblemArgs;
use super::sweep::{cell_planner, summary};
use super::syntax::{parse_cases, parse_range};
use super::CliError;

#[derive(Debug, Clone, clap::Args)]
pub struct BenchIkArgs {
    #[command(flatten)]
    pub problem: ProblemArgs,
    /// Folding-line positions, m: start:stop:step.
    #[arg(
        long = "x-f",
        value_name = "RANGE",
        allow_hyphen_values = true,
        default_value = "-1.0:1.0:0.1"
    )]
    pub x_f: String,
    /// Relaxation cases.
    #[arg(long, default_value = "0,1,2,3")]
    pub cases: String,
    /// Threads (default: all cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Sample batches per cell of the atlas planner (as `sweep --batches`).
    #[arg(long, default_value_t = 5)]
    pub batches: u64,
    /// Safety wall-clock limit per cell, s.
    #[arg(long, default_value_t = 60.0)]
    pub time_limit: f64,
    /// Seed of both planners (default: the problem's).
    #[arg(long, allow_hyphen_values = true, value_parser = super::syntax::parse_seed)]
    pub seed: Option<u64>,
    /// Also print every cell as CSV.
    #[arg(long)]
    pub csv: bool,
}

pub fn run(args: &BenchIkArgs) -> Result<(), CliError> {
    let x_f = parse_range(&args.x_f).map_err(|e| CliError::BadInput(format!("--x-f {e}")))?;
    let cases = parse_cases(&args.cases).map_err(CliError::BadInput)?;
    let jobs = match args.jobs {
        Some(0) => return Err(CliError::BadInput("--jobs must be at least 1".into())),
        Some(j) => j,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    if !(args.time_limit.is_finite() && args.time_limit > 0.0) || args.batches == 0 {
        return Err(CliError::BadInput(
            "--time-limit must be positive and --batches at least 1".into(),
        ));
    }
    let _ = ctrlc::set_handler(|| CANCEL.store(true, Ordering::SeqCst));
    let (robot, srdf, spec) = args.problem.load()?;
    let seed = args.seed.unwrap_or(spec.planner.seed);
    let cells = grid(&x_f, None, &cases);
    let mut all: Vec<CellResult> = Vec::new();
    let mut walls = Vec::new();
    for name in ["atlas", "ik"] {
        let setup = SweepSetup::new(robot.clone(), srdf.clone(), spec.clone(), None, name)
            .map_err(super::bad)?;
        let planner = cell_planner(name, args.batches, args.time_limit, seed)?;
        let clock = std::time::Instant::now();
        let results = run_sweep(
            &setup,
            &cells,
            jobs,
            &planner,
            &|_r: &CellResult| {},
            Some(&CANCEL),
        )
        .map_err(|e| CliError::BadInput(format!("--jobs {jobs}: cannot start the threads: {e}")))?
        .ok_or_else(|| CliError::Interrupted("interrupted: the benchmark stopped".into()))?;
        walls.push((name, clock.elapsed().as_secs_f64()));
        all.extend(results);
    }
    outln!(
        "'{}', x_f {} ({} values), cases {}, {jobs} threads, atlas budget {} batches per cell, seed {seed}",
        spec.name,
        args.x_f,
        x_f.len(),
        args.cases,
        args.batches
    );
    outln!();
    out!("{}", summary(&all, &x_f, &cases, None, None));
    outln!();
    for (name, wall) in walls {
        outln!("{name}: {} cells in {wall:.1} s wall-clock", cells.len());
    }
    if args.csv {
        outln!();
        out!("{}", fold_plan::sweep::csv(&all, None, true));
    }
    Ok(())
}
