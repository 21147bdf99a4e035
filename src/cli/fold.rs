//! The main job: `fold-plan --robot robots/clopema.urdf --fold x_f=0.4` plans the whole
//! fold, verifies it, prints a summary and writes the plan.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use fold_plan::baseline::{IkBaseline, IkOptions};
use fold_plan::fold::{
    plan_fold, FoldMethod, FoldPlanFailure, FoldPlanOptions, Plan, Planned, VerifyReport,
};
use fold_plan::planner::PlannerKind;
use fold_plan::robot::FkData;
use fold_plan::task::{FoldTask, StepKind};

use super::files::{write_output, Outputs};
use super::output::{plan_csv, plan_json, plan_ros, Format};
use super::problem::ProblemArgs;
use super::CliError;

#[derive(Debug, Clone, clap::Args)]
pub struct FoldArgs {
    #[command(flatten)]
    pub problem: ProblemArgs,
    /// Planner: atlas-connect, atlas or projection (continuation first, then this
    /// manifold planner on the fold step where continuation stops), continuation alone,
    /// or ik (the IK-based baseline: Cartesian path, IK per step, ladder graph).
    #[arg(long, default_value = "atlas-connect")]
    pub planner: String,
    /// Random seed (default: the problem's planner seed).
    #[arg(long, allow_hyphen_values = true, value_parser = super::syntax::parse_seed)]
    pub seed: Option<u64>,
    /// Planning time limit, s (default: the problem's).
    #[arg(long)]
    pub time_limit: Option<f64>,
    /// Write the plan to this file.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Format of --out.
    #[arg(long, value_enum, default_value = "json")]
    pub format: Format,
    /// Sample the timed plan at this controller rate, Hz (default: the timing's own grid,
    /// a state every 0.02 rad of joint motion).
    #[arg(long, value_name = "HZ")]
    pub rate: Option<f64>,
    /// Draw the fold (side view, top view, joint trajectories) into this SVG file.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Write a 3D viewer of the plan into this HTML file: one self-contained page (no
    /// network access) with the robot's collision geometry, the table, the garment and
    /// both gripper paths, a time slider and play/pause; orbit and zoom with the mouse.
    #[arg(long, value_name = "FILE")]
    pub html: Option<PathBuf>,
    /// Print nothing but errors.
    #[arg(long)]
    pub quiet: bool,
}

/// `--planner`: a manifold planner (after continuation) or continuation alone.
pub fn parse_method(name: &str) -> Result<FoldMethod, CliError> {
    Ok(match name {
        "continuation" => FoldMethod::Continuation,
        other => FoldMethod::Manifold(PlannerKind::parse(other).ok_or_else(|| {
            CliError::BadInput(format!(
                "--planner '{other}': expected atlas-connect, atlas, projection, continuation or ik"
            ))
        })?),
    })
}

/// Set by SIGINT: planning stops at the next check and nothing is written.
pub static CANCEL: AtomicBool = AtomicBool::new(false);

/// Plans `task` with the named planner: "ik" (the IK baseline) or a fold method of
/// [`parse_method`]; `seed` and `time_limit` override the problem's.
pub fn plan_with(
    task: &Arc<FoldTask>,
    planner: &str,
    seed: Option<u64>,
    time_limit: Option<f64>,
    rate: Option<f64>,
) -> Result<PlanOutcome, CliError> {
    if planner == "ik" {
        let mut o = IkOptions::from_task(task);
        o.rate = rate;
        if let Some(s) = seed {
            o.seed = s;
        }
        if let Some(t) = time_limit {
            o.time_limit = t;
        }
        let seed = o.seed;
        let outcome = IkBaseline::new(o).plan(task, Some(&CANCEL));
        return Ok((outcome.map_err(|f| f.map_reason(|r| r.to_string())), seed));
    }
    let opts = fold_options(task, parse_method(planner)?, seed, time_limit, rate);
    let outcome = plan_fold(task, &opts, Some(&CANCEL));
    Ok((
        outcome.map_err(|f| f.map_reason(|r| r.to_string())),
        opts.seed,
    ))
}

/// The fold pipeline's options for `task` with the command's overrides: the method, and
/// the seed, time limit (s) and controller rate (Hz) where given.
pub fn fold_options(
    task: &FoldTask,
    method: FoldMethod,
    seed: Option<u64>,
    time_limit: Option<f64>,
    rate: Option<f64>,
) -> FoldPlanOptions {
    let mut opts = FoldPlanOptions::from_task(task);
    opts.method = method;
    if let Some(s) = seed {
        opts = opts.with_seed(s);
    }
    if let Some(t) = time_limit {
        opts.time_limit = t;
    }
    opts.timing.rate = rate;
    opts
}

/// A planner's result (its reason as text) and the seed it used.
pub type PlanOutcome = (Result<Planned, FoldPlanFailure<String>>, u64);

pub fn run(args: &FoldArgs) -> Result<(), CliError> {
    if args.planner != "ik" {
        parse_method(&args.planner)?;
    }
    if let Some(t) = args.time_limit {
        if !(t.is_finite() && t > 0.0) {
            return Err(CliError::BadInput(format!(
                "--time-limit {t}: expected a positive number of seconds"
            )));
        }
    }
    if let Some(r) = args.rate {
        if !(r.is_finite() && r > 0.0) {
            return Err(CliError::BadInput(format!(
                "--rate {r}: expected a positive number of samples per second (Hz)"
            )));
        }
    }
    Outputs::new()
        .inputs(args.problem.input_files())
        .output("--out", args.out.as_deref())
        .output("--svg", args.svg.as_deref())
        .output("--html", args.html.as_deref())
        .check()?;
    let _ = ctrlc::set_handler(|| CANCEL.store(true, Ordering::SeqCst));
    let (robot, srdf, spec) = args.problem.load_any()?;
    if !spec.later_folds.is_empty() {
        return super::sequence::run(args, robot, &srdf, &spec);
    }
    let task = Arc::new(super::problem::build_task(robot, &srdf, spec)?);
    let (outcome, seed) = plan_with(&task, &args.planner, args.seed, args.time_limit, args.rate)?;
    let (plan, stats, report) = match outcome {
        Ok(r) => r,
        Err(f) => {
            if CANCEL.load(Ordering::SeqCst) {
                return Err(CliError::Interrupted(
                    "interrupted: planning stopped, nothing written".into(),
                ));
            }
            return Err(CliError::NoResult(format!(
                "no plan: {} (planner {}, {:.2} s)",
                f.reason, args.planner, f.stats.planning_seconds
            )));
        }
    };
    if let Some(out) = &args.out {
        let bytes = match args.format {
            Format::Json => {
                let doc = plan_json(&plan, task.spec(), seed, &stats, &args.planner, &report);
                serde_json::to_string_pretty(&doc).expect("plan serialises") + "\n"
            }
            Format::Csv => plan_csv(&plan, None),
            Format::Ros => {
                serde_json::to_string_pretty(&plan_ros(&plan)?).expect("serialises") + "\n"
            }
        };
        write_output("--out", out, bytes.as_bytes())?;
    }
    if let Some(svg) = &args.svg {
        super::picture::draw(&task, &plan, svg)?;
    }
    if let Some(html) = &args.html {
        let summary = format!(
            "{} states over {:.2} s; planner {}, seed {seed}; verify: {}, minimum clearance {:.3} m",
            plan.states.len(),
            plan.duration(),
            args.planner,
            if report.valid { "valid" } else { "INVALID" },
            report.min_clearance
        );
        super::viewer::write(&task, &plan, &summary, html)?;
    }
    if !args.quiet {
        print_summary(
            &task,
            &plan,
            &report,
            stats.planning_seconds,
            &args.planner,
            args.out.as_ref(),
        );
    }
    Ok(())
}

fn print_summary(
    task: &FoldTask,
    plan: &Plan,
    report: &VerifyReport,
    seconds: f64,
    planner: &str,
    out: Option<&PathBuf>,
) {
    let spec = task.spec();
    outln!(
        "fold '{}' at x_f = {} m, {} path, relaxations: azimuth {}, elevation {}, torso {}",
        spec.name,
        spec.fold.x_f,
        spec.fold.path,
        spec.relax.azimuth,
        spec.relax.elevation,
        spec.relax.torso
    );
    let counts: Vec<String> = [
        StepKind::Approach,
        StepKind::Grasp,
        StepKind::Fold,
        StepKind::Release,
    ]
    .iter()
    .map(|k| format!("{} {}", k.name(), plan.step_states(*k).count()))
    .collect();
    outln!(
        "plan: {} states ({}), duration {:.2} s",
        plan.states.len(),
        counts.join(", "),
        plan.duration()
    );
    // Gripper path lengths by forward kinematics.
    let robot = task.robot();
    let nr = robot.dof();
    let mut fk = FkData::new(robot);
    let frames = task.gripper_frames();
    let mut lengths = vec![0.0; frames.len()];
    let mut prev: Option<Vec<nalgebra::Vector3<f64>>> = None;
    for s in &plan.states {
        if robot.forward_kinematics(&s.x[..nr], &mut fk).is_err() {
            continue;
        }
        let now: Vec<_> = frames
            .iter()
            .map(|(_, f)| fk.pose(*f).translation.vector)
            .collect();
        if let Some(p) = &prev {
            for (k, (a, b)) in p.iter().zip(&now).enumerate() {
                lengths[k] += (b - a).norm();
            }
        }
        prev = Some(now);
    }
    let grippers: Vec<String> = frames
        .iter()
        .zip(&lengths)
        .map(|((n, _), l)| format!("{n} {l:.3} m"))
        .collect();
    outln!(
        "path length: joint space {:.3} rad; grippers {}",
        plan.joint_path_length(),
        grippers.join(", ")
    );
    outln!("planning time: {seconds:.3} s ({planner})");
    if let Some(timing) = &plan.timing {
        let steps: Vec<String> = timing
            .steps
            .iter()
            .map(|s| format!("{} {:.2} s", s.step.name(), s.duration))
            .collect();
        let rate = timing
            .rate
            .map(|r| format!(", states at {r} Hz"))
            .unwrap_or_default();
        outln!(
            "timing: time-optimal under the joint limits and a tool speed of {} m/s while holding ({}{rate})",
            timing.tool_speed,
            steps.join(", ")
        );
        let names = robot.joint_names();
        let peak = |pick: fn(&fold_plan::fold::PlanState) -> &Vec<f64>, limits: &[Option<f64>]| {
            let mut best: Option<(f64, usize)> = None;
            for s in &plan.states {
                for (j, v) in pick(s).iter().enumerate() {
                    if let Some(l) = limits.get(j).copied().flatten() {
                        let r = v.abs() / l;
                        if best.is_none_or(|(b, _)| r > b) {
                            best = Some((r, j));
                        }
                    }
                }
            }
            best.map(|(r, j)| format!("{:.0} % ({})", 100.0 * r, names[j]))
                .unwrap_or_else(|| "no limits given".into())
        };
        let v_lim: Vec<Option<f64>> = robot.velocity_limits().into_iter().map(Some).collect();
        outln!(
            "peak joint speed {} of its limit, peak acceleration {} (finite differences: {:.0} % and {:.0} %)",
            peak(|s| &s.v, &v_lim),
            peak(|s| &s.a, &robot.acceleration_limits()),
            100.0 * report.max_velocity_ratio,
            100.0 * report.max_acceleration_ratio
        );
    }
    let fold: Vec<&Vec<f64>> = plan
        .step_states(StepKind::Fold)
        .map(|(_, s)| &s.x)
        .collect();
    let mut used = Vec::new();
    for (k, (name, _)) in frames.iter().enumerate() {
        let (ia, ie) = (task.azimuth_index(k), task.elevation_index(k));
        let az = fold.first().map(|x| x[ia]).unwrap_or(0.0);
        let (emin, emax) = fold
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                (a.min(x[ie]), b.max(x[ie]))
            });
        used.push(format!(
            "{}: azimuth {:.1} deg, elevation {:.1}..{:.1} deg",
            name,
            az.to_degrees(),
            emin.to_degrees(),
            emax.to_degrees()
        ));
    }
    let torso = match task.torso_joint() {
        Some(t) => {
            let (tmin, tmax) = plan
                .states
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), s| {
                    (a.min(s.x[t]), b.max(s.x[t]))
                });
            format!(
                "; torso ({}) {:.1}..{:.1} deg",
                task.robot().joint_names()[t],
                tmin.to_degrees(),
                tmax.to_degrees()
            )
        }
        None => String::new(),
    };
    outln!("relaxations used: {}{torso}", used.join("; "));
    outln!(
        "minimum clearance: {:.3} m; verify: {} (max ||F|| {:.1e} at states, {:.1e} along segments, {} segment checks)",
        report.min_clearance,
        if report.valid { "valid" } else { "INVALID" },
        report.max_residual,
        report.max_segment_residual,
        report.segment_checks
    );
    if let Some(p) = out {
        outln!("plan written to {}", p.display());
    }
}
