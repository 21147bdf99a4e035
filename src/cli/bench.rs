//! `fold-plan bench constrained`: runs a planner on a standard problem many times
//! with consecutive seeds and prints success rate, times, charts, nodes and path
//! length (failures counted at the time limit, as in the reference runs).
use super::CliError;
use fold_plan::peer;
use fold_plan::planner::{check_path, Budget, CheckOptions, PlannerKind, PlannerOptions};

/// Arguments of `bench constrained`.
#[derive(clap::Args, Debug, Clone)]
pub struct BenchConstrainedArgs {
    /// Problem: sphere, kinematic, implicitchain, parallel or torus.
    #[arg(long, default_value = "sphere")]
    pub problem: String,
    /// Planner: atlas, atlas-connect or projection.
    #[arg(long, default_value = "atlas-connect")]
    pub planner: String,
    /// Number of runs (seeds seed, seed + 1, ...).
    #[arg(long, default_value_t = 50)]
    pub runs: usize,
    /// First seed.
    #[arg(long, default_value_t = 0, allow_hyphen_values = true, value_parser = super::syntax::parse_seed)]
    pub seed: u64,
    /// Time limit per run in seconds.
    #[arg(long, default_value_t = 5.0)]
    pub time_limit: f64,
    /// Print one JSON object instead of text: the summary, and `per_run` with each
    /// run's seed, time, counters, path length and check.
    #[arg(long)]
    pub json: bool,
}

/// The `--json` object, keys in this order.
#[derive(serde::Serialize)]
struct BenchRecord<'a> {
    problem: &'a str,
    planner: &'a str,
    runs: usize,
    solved: usize,
    median_ms: f64,
    min_ms: f64,
    max_ms: f64,
    median_charts: f64,
    median_nodes: f64,
    /// One entry per run, in seed order.
    per_run: Vec<RunRecord>,
}

/// One run of `--json`'s `per_run`: its counters are deterministic per seed, its time
/// is not.
#[derive(serde::Serialize)]
struct RunRecord {
    seed: u64,
    solved: bool,
    /// Wall milliseconds (the time limit for a run that failed).
    ms: f64,
    charts: usize,
    nodes: usize,
    iterations: usize,
    projections: usize,
    /// The path's length in the problem's metric (null if not solved).
    path_length: Option<f64>,
    /// The solved path passed the independent check.
    passed_check: bool,
}

/// The median of `v` (sorted in place; NaN when empty).
pub(super) fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(|a, b| a.total_cmp(b));
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// CPU seconds (user + system) of this process so far, from /proc (Linux);
/// None elsewhere. Lets the report separate contention from cost.
pub(super) fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    let rest = &stat[stat.rfind(')')? + 2..];
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

/// Runs the benchmark; see the module doc.
pub fn run_constrained(args: &BenchConstrainedArgs) -> Result<(), CliError> {
    let kind = PlannerKind::parse(&args.planner).ok_or_else(|| {
        CliError::BadInput(format!(
            "unknown planner {:?}; expected atlas, atlas-connect or projection.",
            args.planner
        ))
    })?;
    if args.runs == 0 {
        return Err(CliError::BadInput("--runs must be at least 1.".into()));
    }
    if !(args.time_limit > 0.0 && args.time_limit.is_finite()) {
        return Err(CliError::BadInput(format!(
            "--time-limit must be a positive number of seconds, got {}.",
            args.time_limit
        )));
    }
    let prob = peer::problem(&args.problem).map_err(|e| CliError::BadInput(e.to_string()))?;
    let goal = prob.goal();
    let check = CheckOptions::for_space(&prob.space);
    let (mut ms, mut charts, mut nodes, mut lengths) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let (mut solved, mut checked) = (0, 0);
    let mut per_run = Vec::with_capacity(args.runs);
    let cpu0 = cpu_seconds();
    for r in 0..args.runs {
        let seed = args.seed + r as u64;
        let opts = PlannerOptions {
            seed,
            budget: Budget {
                seconds: args.time_limit,
                ..Budget::default()
            },
            ..PlannerOptions::default()
        };
        let t = std::time::Instant::now();
        let out = kind.plan(&prob.space, &prob.start, &goal, &opts);
        let elapsed = t.elapsed().as_secs_f64() * 1e3;
        match out {
            Ok(res) => {
                solved += 1;
                ms.push(elapsed);
                charts.push(res.stats.charts as f64);
                nodes.push(res.stats.nodes as f64);
                let len: f64 = res
                    .path
                    .windows(2)
                    .map(|w| prob.space.segment_length(&w[0], &w[1]))
                    .sum();
                lengths.push(len);
                let passed = check_path(&prob.space, &res.path, &check).ok();
                if passed {
                    checked += 1;
                }
                per_run.push(RunRecord {
                    seed,
                    solved: true,
                    ms: elapsed,
                    charts: res.stats.charts,
                    nodes: res.stats.nodes,
                    iterations: res.stats.iterations,
                    projections: res.stats.projections,
                    path_length: Some(len),
                    passed_check: passed,
                });
            }
            Err(fold_plan::planner::PlanError::BudgetExhausted { stats })
            | Err(fold_plan::planner::PlanError::ChartLimit { stats }) => {
                let at_limit = args.time_limit.max(elapsed / 1e3) * 1e3;
                ms.push(at_limit);
                charts.push(stats.charts as f64);
                nodes.push(stats.nodes as f64);
                per_run.push(RunRecord {
                    seed,
                    solved: false,
                    ms: at_limit,
                    charts: stats.charts,
                    nodes: stats.nodes,
                    iterations: stats.iterations,
                    projections: stats.projections,
                    path_length: None,
                    passed_check: false,
                });
            }
            Err(e) => return Err(CliError::NoResult(e.to_string())),
        }
    }
    let cpu = cpu_seconds()
        .zip(cpu0)
        .map(|(b, a)| (b - a) * 1e3 / args.runs as f64);
    let min = ms.iter().cloned().fold(f64::INFINITY, f64::min);
    let max = ms.iter().cloned().fold(0.0, f64::max);
    let med = median(&mut ms);
    let med_charts = median(&mut charts);
    let med_nodes = median(&mut nodes);
    let med_len = median(&mut lengths);
    if args.json {
        let v = BenchRecord {
            problem: &args.problem,
            planner: kind.name(),
            runs: args.runs,
            solved,
            median_ms: med,
            min_ms: min,
            max_ms: max,
            median_charts: med_charts,
            median_nodes: med_nodes,
            per_run,
        };
        let v = serde_json::to_string(&v).map_err(|e| CliError::Io(e.to_string()))?;
        outln!("{v}");
    } else {
        outln!(
            "problem {} planner {} runs {}",
            args.problem,
            kind.name(),
            args.runs
        );
        outln!(
            "solved {solved} of {} ({:.0} %), paths passing the check: {checked} of {solved}",
            args.runs,
            100.0 * solved as f64 / args.runs as f64
        );
        outln!(
            "time ms: median {med:.2}  min {min:.2}  max {max:.2} (failures counted at the limit)"
        );
        outln!("median charts {med_charts:.0}  median nodes {med_nodes:.0}  median path length {med_len:.3}");
        if let Some(c) = cpu {
            outln!("mean CPU time per run {c:.1} ms (10 ms clock ticks; includes the path check)");
        }
    }
    if solved == 0 {
        return Err(CliError::NoResult(format!(
            "no run of {} on {} found a path.",
            kind.name(),
            args.problem
        )));
    }
    Ok(())
}
