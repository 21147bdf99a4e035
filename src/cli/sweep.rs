//! `fold-plan sweep`: the workspace sweep over folding-line positions and relaxation
//! cases (FOLD-TASK.md 6), as a CSV, a summary table and a picture.

use std::path::PathBuf;
use std::sync::atomic::Ordering;

use fold_plan::sweep::{
    baseline_planner, csv, feasible_ranges, grid, pipeline_planner, run_sweep, shard, CellPlanner,
    CellResult, SecondAxis, SweepSetup,
};
use fold_plan::task::RelaxCase;

use super::files::{write_output, Outputs};
use super::fold::CANCEL;
use super::problem::ProblemArgs;
use super::syntax::{parse_cases, parse_range, parse_shard, shard_from_env};
use super::CliError;

#[derive(Debug, Clone, clap::Args)]
pub struct SweepArgs {
    /// `merge`: join the CSVs of a sharded sweep; `volume`: the feasible set's volume.
    #[command(subcommand)]
    pub sub: Option<Box<SweepSub>>,
    #[command(flatten)]
    pub problem: ProblemArgs,
    #[command(flatten)]
    pub grid: GridArgs,
    #[command(flatten)]
    pub cells: CellArgs,
    /// Write the CSV here (default: print it).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Draw the feasible ranges (or, in a 2D sweep, the feasibility maps) into this SVG.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// No progress bar and no summary.
    #[arg(long)]
    pub quiet: bool,
}

/// How each cell is planned, on how many threads, and which shard (a sweep's and a
/// volume run's, whose points are cells).
#[derive(Debug, Clone, clap::Args)]
pub struct CellArgs {
    /// Planner: atlas (continuation and AtlasRRT-Connect, as the main job) or ik (the
    /// IK-based baseline).
    #[arg(long, default_value = "atlas")]
    pub planner: String,
    /// Threads (default: all cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Run only shard i of n (1-based), e.g. 2/8: a deterministic slice of the grid (in
    /// `sweep volume`, of the next round's points, after which the run stops); `auto`
    /// takes i and n from a Slurm job array or a Kubernetes Indexed Job (docs/cluster.md).
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Sample batches per cell (a volume run's point is a cell) (the atlas planner's budget of work; deterministic). Case 2
    /// shares them out over its fixed azimuths (at least one batch each).
    #[arg(long, default_value_t = 5)]
    pub batches: u64,
    /// Safety wall-clock limit per cell, s (case 2 shares it over its fixed azimuths; a
    /// cell that hits it says so in its reason, and only such a cell can differ between
    /// runs).
    #[arg(long, default_value_t = 20.0)]
    pub time_limit: f64,
    /// Sweep seed (default: the problem's planner seed); every cell uses it.
    #[arg(long, allow_hyphen_values = true, value_parser = super::syntax::parse_seed)]
    pub seed: Option<u64>,
}

impl CellArgs {
    /// Checks the planner's name, the budget and the time limit (exit 2 naming the flag),
    /// and gives the number of threads.
    pub fn check(&self) -> Result<usize, CliError> {
        let _ = cell_planner(&self.planner, 1, 1.0, 0)?;
        if self.batches == 0 {
            return Err(CliError::BadInput("--batches must be at least 1".into()));
        }
        if !(self.time_limit.is_finite() && self.time_limit > 0.0) {
            return Err(CliError::BadInput(format!(
                "--time-limit {}: expected a positive number of seconds",
                self.time_limit
            )));
        }
        match self.jobs {
            Some(0) => Err(CliError::BadInput("--jobs must be at least 1".into())),
            Some(j) => Ok(j),
            None => Ok(std::thread::available_parallelism().map_or(1, |n| n.get())),
        }
    }

    /// The shard (i, n) of --shard: given, or from the scheduler's environment (`auto`).
    pub fn shard(&self) -> Result<Option<(usize, usize)>, CliError> {
        match &self.shard {
            None => Ok(None),
            Some(s) if s.trim() == "auto" => Ok(Some(
                shard_from_env(&|k| std::env::var(k).ok()).map_err(CliError::BadInput)?,
            )),
            Some(s) => Ok(Some(parse_shard(s).map_err(CliError::BadInput)?)),
        }
    }

    /// The cell planner with `seed`, or the problem's seed when --seed is not given.
    pub fn planner(&self, problem_seed: u64) -> Result<CellPlanner, CliError> {
        let seed = self.seed.unwrap_or(problem_seed);
        cell_planner(&self.planner, self.batches, self.time_limit, seed)
    }
}

/// The grid of a sweep (and of `sweep merge`, which is given the sweep's).
#[derive(Debug, Clone, clap::Args)]
pub struct GridArgs {
    /// Folding-line positions, m: start:stop:step (inclusive), e.g. -1.0:1.0:0.02.
    #[arg(
        long = "x-f",
        value_name = "RANGE",
        allow_hyphen_values = true,
        required = true
    )]
    pub x_f: Option<String>,
    /// Relaxation cases (FOLD-TASK.md 3): 0 none, 1 elevation + azimuth, 2 elevation +
    /// torso with the azimuth fixed (the first of 0, +-15, +-30 deg that plans), 3 all.
    #[arg(long, default_value = "0,1,2,3")]
    pub cases: String,
    /// 2D sweep: the fold line's yaw, degrees, start:stop:step (the CSV's yaw_rad column
    /// is in radians).
    #[arg(
        long,
        value_name = "RANGE",
        allow_hyphen_values = true,
        conflicts_with = "near_side"
    )]
    pub yaw: Option<String>,
    /// 2D sweep: the garment's near side from the torso axis, m, start:stop:step.
    #[arg(long, value_name = "RANGE", allow_hyphen_values = true)]
    pub near_side: Option<String>,
}

/// A grid's axes, parsed.
pub struct Axes {
    /// Folding-line positions, m.
    pub x_f: Vec<f64>,
    /// Relaxation cases.
    pub cases: Vec<RelaxCase>,
    /// The second axis of a 2D sweep.
    pub second: Option<SecondAxis>,
    /// Its values (yaw in radians).
    pub second_values: Option<Vec<f64>>,
}

impl GridArgs {
    /// `--x-f` as given (clap requires it unless `merge` is given).
    pub fn x_f_text(&self) -> &str {
        self.x_f.as_deref().unwrap_or_default()
    }

    /// The axes, each flag checked (exit 2 naming it).
    pub fn axes(&self) -> Result<Axes, CliError> {
        let bad_range = |opt: &str, e: String| CliError::BadInput(format!("--{opt} {e}"));
        let x_f = parse_range(self.x_f_text()).map_err(|e| bad_range("x-f", e))?;
        let cases = parse_cases(&self.cases).map_err(CliError::BadInput)?;
        let (second, second_values) = match (&self.yaw, &self.near_side) {
            (Some(y), _) => {
                let v = parse_range(y).map_err(|e| bad_range("yaw", e))?;
                (
                    Some(SecondAxis::Yaw),
                    Some(v.iter().map(|d| d.to_radians()).collect::<Vec<_>>()),
                )
            }
            (None, Some(n)) => (
                Some(SecondAxis::NearSide),
                Some(parse_range(n).map_err(|e| bad_range("near-side", e))?),
            ),
            (None, None) => (None, None),
        };
        Ok(Axes {
            x_f,
            cases,
            second,
            second_values,
        })
    }
}

/// `fold-plan sweep` subcommands.
#[derive(Debug, Clone, clap::Subcommand)]
pub enum SweepSub {
    /// Join the CSVs of a sharded sweep into the whole sweep's CSV, checking that they
    /// are shards of one grid (the same --x-f, --cases and second axis) and cover it.
    Merge(Box<super::sweep_merge::MergeArgs>),
    /// The volume of the feasible set over (x_f, near side, yaw) per case, by adaptive
    /// refinement: lower and upper bounds, queries spent, ratios and nesting of the cases.
    Volume(Box<super::sweep_volume::VolumeArgs>),
}

/// A sweep of a fold sequence: the atlas planner (the IK baseline plans single folds), and
/// every line checked on the garment before any cell is planned.
pub fn check_sequence(spec: &fold_plan::task::FoldSpec, planner: &str) -> Result<(), CliError> {
    if spec.later_folds.is_empty() {
        return Ok(());
    }
    if planner == "ik" {
        return Err(CliError::BadInput(format!(
            "--planner ik: problem '{}' holds a fold sequence of {} folds; the IK baseline plans single folds, a sequence sweep uses --planner atlas",
            spec.name,
            1 + spec.later_folds.len()
        )));
    }
    fold_plan::fold::sequence::stacks(spec)
        .map_err(|f| CliError::BadInput(format!("problem '{}': {f}", spec.name)))?;
    Ok(())
}

/// A sweep cell's planner by name.
pub fn cell_planner(
    name: &str,
    batches: u64,
    time_limit: f64,
    seed: u64,
) -> Result<CellPlanner, CliError> {
    match name {
        "atlas" => Ok(pipeline_planner(batches, time_limit, seed, Some(&CANCEL))),
        "ik" => Ok(baseline_planner(time_limit, seed, Some(&CANCEL))),
        other => Err(CliError::BadInput(format!(
            "--planner '{other}': expected atlas or ik"
        ))),
    }
}

pub fn run(args: &SweepArgs) -> Result<(), CliError> {
    if let Some(sub) = &args.sub {
        return match sub.as_ref() {
            SweepSub::Merge(m) => super::sweep_merge::run(m),
            SweepSub::Volume(v) => super::sweep_volume::run(v),
        };
    }
    let Axes {
        x_f,
        cases,
        second,
        second_values,
    } = args.grid.axes()?;
    // Checked before any work.
    let jobs = args.cells.check()?;
    let mut cells = grid(&x_f, second_values.as_deref(), &cases);
    let whole = cells.len();
    if let Some((i, n)) = args.cells.shard()? {
        cells = shard(cells, i, n);
    }
    Outputs::new()
        .inputs(args.problem.input_files())
        .output("--out", args.out.as_deref())
        .output("--svg", args.svg.as_deref())
        .check()?;
    let (robot, srdf, spec) = args.problem.load_any()?;
    check_sequence(&spec, &args.cells.planner)?;
    let planner = args.cells.planner(spec.planner.seed)?;
    let setup =
        SweepSetup::new(robot, srdf, spec, second, &args.cells.planner).map_err(super::bad)?;
    let _ = ctrlc::set_handler(|| CANCEL.store(true, Ordering::SeqCst));
    let bar = if args.quiet {
        indicatif::ProgressBar::hidden()
    } else {
        // Draws only on a terminal (indicatif hides itself otherwise).
        let b = indicatif::ProgressBar::new(cells.len() as u64);
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} cells, {elapsed} elapsed, eta {eta} {msg}",
        ) {
            b.set_style(style);
        }
        b
    };
    let feasible = std::sync::atomic::AtomicUsize::new(0);
    let progress = |r: &CellResult| {
        if r.feasible {
            feasible.fetch_add(1, Ordering::Relaxed);
        }
        bar.set_message(format!("({} feasible)", feasible.load(Ordering::Relaxed)));
        bar.inc(1);
    };
    let clock = std::time::Instant::now();
    let results = run_sweep(&setup, &cells, jobs, &planner, &progress, Some(&CANCEL))
        .map_err(|e| CliError::BadInput(format!("--jobs {jobs}: cannot start the threads: {e}")))?;
    bar.finish_and_clear();
    let Some(results) = results else {
        return Err(CliError::Interrupted(
            "interrupted: the sweep stopped; no CSV was written".into(),
        ));
    };
    let wall = clock.elapsed().as_secs_f64();
    let text = csv(&results, second, true);
    match &args.out {
        Some(p) => write_output("--out", p, text.as_bytes())?,
        None => out!("{text}"),
    }
    if let Some(svg) = &args.svg {
        super::sweep_picture::draw(&setup, &results, &x_f, second_values.as_deref(), svg)?;
    }
    if !args.quiet {
        eprintln!(
            "{} of {whole} cells on {jobs} threads in {wall:.1} s ({} feasible)",
            results.len(),
            results.iter().filter(|r| r.feasible).count()
        );
        if args.cells.shard.is_some() {
            eprintln!("(one shard: a range spans only this shard's consecutive cells; concatenate the shards for the sweep's ranges)");
        }
        eprint!(
            "{}",
            summary(&results, &x_f, &cases, second_values.as_deref(), second)
        );
        if let Some(p) = &args.out {
            eprintln!("CSV written to {}", p.display());
        }
        if let Some(p) = &args.svg {
            eprintln!("picture written to {}", p.display());
        }
    }
    Ok(())
}

/// The summary table: per case (and second-axis value), the feasible x_f ranges, the
/// number of feasible cells and the median / max time per cell.
pub fn summary(
    results: &[CellResult],
    x_f: &[f64],
    cases: &[RelaxCase],
    second_values: Option<&[f64]>,
    second: Option<SecondAxis>,
) -> String {
    let seconds: Vec<Option<f64>> = match second_values {
        Some(v) => v.iter().map(|s| Some(*s)).collect(),
        None => vec![None],
    };
    let mut out = String::new();
    out.push_str("| case | planner |");
    if let Some(a) = second {
        let label = if a == SecondAxis::Yaw {
            "yaw (deg)"
        } else {
            "near_side (m)"
        };
        out.push_str(&format!(" {label} |"));
    }
    out.push_str(" feasible x_f (m) | cells | median s/cell | max s/cell |\n");
    out.push_str("|---|---|");
    if second.is_some() {
        out.push_str("---|");
    }
    out.push_str("---|---|---|---|\n");
    let mut planners: Vec<&str> = Vec::new();
    for r in results {
        if !planners.contains(&r.planner.as_str()) {
            planners.push(&r.planner);
        }
    }
    for &case in cases {
        for &planner in &planners {
            for &s in &seconds {
                let row: Vec<CellResult> = results
                    .iter()
                    .filter(|r| r.planner == planner && r.cell.case == case && r.cell.second == s)
                    .cloned()
                    .collect();
                if row.is_empty() {
                    continue;
                }
                let ranges = feasible_ranges(&row, x_f, case, s);
                let text = if ranges.is_empty() {
                    "none".to_string()
                } else {
                    ranges
                        .iter()
                        .map(|(a, b)| {
                            if a == b {
                                format!("{a:.2}")
                            } else {
                                format!("{a:.2}..{b:.2}")
                            }
                        })
                        .collect::<Vec<_>>()
                        .join(", ")
                };
                let mut t: Vec<f64> = row.iter().map(|r| r.seconds).collect();
                t.sort_by(|a, b| a.total_cmp(b));
                let median = t[t.len() / 2];
                let max = t[t.len() - 1];
                let n_ok = row.iter().filter(|r| r.feasible).count();
                out.push_str(&format!("| {case} | {} |", row[0].planner));
                if let (Some(a), Some(v)) = (second, s) {
                    let v = if a == SecondAxis::Yaw {
                        v.to_degrees()
                    } else {
                        v
                    };
                    out.push_str(&format!(" {v:.3} |").replace(".000 |", " |"));
                }
                out.push_str(&format!(
                    " {text} | {n_ok} of {} | {median:.3} | {max:.3} |\n",
                    row.len()
                ));
            }
        }
    }
    out
}
