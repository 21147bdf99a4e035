//! The main job on a fold sequence (a problem with several `[[fold]]` tables): plans it
//! with [`fold_plan::fold::sequence::plan_sequence`], prints a summary per fold and the
//! garment after it, and writes the joined plan (JSON, with the fold of every state).

use std::sync::atomic::Ordering;
use std::sync::Arc;

use fold_plan::fold::sequence::{corner_height, plan_sequence, stacks, SequencePlan};
use fold_plan::robot::{Robot, Srdf};
use fold_plan::task::FoldSpec;
use serde_json::json;

use super::files::write_output;
use super::fold::{fold_options, parse_method, FoldArgs, CANCEL};
use super::output::{plan_csv, plan_ros, Format};
use super::CliError;

pub fn run(
    args: &FoldArgs,
    robot: Arc<Robot>,
    srdf: &Srdf,
    spec: &FoldSpec,
) -> Result<(), CliError> {
    if args.planner == "ik" {
        return Err(CliError::BadInput(format!(
            "--planner ik: not for a fold sequence ({} [[fold]] tables in the problem): the IK baseline plans single folds; a sequence is planned by the atlas planners or continuation",
            1 + spec.later_folds.len()
        )));
    }
    let method = parse_method(&args.planner)?;
    let opts = |task: &fold_plan::task::FoldTask| {
        fold_options(task, method, args.seed, args.time_limit, args.rate)
    };
    let seed = args.seed.unwrap_or(spec.planner.seed);
    let planned = match plan_sequence(robot, srdf, spec, &opts, Some(&CANCEL)) {
        Ok(p) => p,
        Err(_) if CANCEL.load(Ordering::SeqCst) => {
            return Err(CliError::Interrupted(
                "interrupted: planning stopped, nothing written".into(),
            ));
        }
        Err(f) if f.bad_input => {
            return Err(CliError::BadInput(format!("problem '{}': {f}", spec.name)))
        }
        Err(f) => {
            return Err(CliError::NoResult(format!(
                "no plan: {f} (planner {})",
                args.planner
            )))
        }
    };
    if let Some(out) = &args.out {
        let text = match args.format {
            Format::Json => {
                let doc = document(&planned, spec, seed, &args.planner);
                serde_json::to_string_pretty(&doc).expect("serialises") + "\n"
            }
            Format::Csv => {
                let folds: Vec<_> = planned.folds.iter().map(|f| f.states.clone()).collect();
                plan_csv(&planned.plan, Some(&folds))
            }
            Format::Ros => {
                serde_json::to_string_pretty(&plan_ros(&planned.plan)?).expect("serialises") + "\n"
            }
        };
        write_output("--out", out, text.as_bytes())?;
    }
    if let Some(svg) = &args.svg {
        let stacks = stacks(spec)
            .map_err(|f| CliError::BadInput(format!("problem '{}': {f}", spec.name)))?;
        super::sequence_picture::draw(&planned, spec, &stacks, svg)?;
    }
    if let Some(html) = &args.html {
        let line = format!(
            "{} folds, {} states over {:.2} s; planner {}, seed {seed}; verify: {} fold by fold",
            planned.folds.len(),
            planned.plan.states.len(),
            planned.plan.duration(),
            args.planner,
            if planned.folds.iter().all(|f| f.report.valid) {
                "valid"
            } else {
                "INVALID"
            }
        );
        super::viewer::write_sequence(&planned, &line, html)?;
    }
    if !args.quiet {
        out!("{}", summary(&planned, spec));
        if let Some(p) = &args.out {
            outln!("plan written to {}", p.display());
        }
    }
    Ok(())
}

/// The plan file of a sequence: the plan file of its joined plan (the problem with all its
/// folds), every state with its fold (1-based), and per fold its problem, moving part,
/// planner figures and verify report.
fn document(p: &SequencePlan, spec: &FoldSpec, seed: u64, planner: &str) -> serde_json::Value {
    let first = &p.folds[0];
    let mut doc = fold_plan::fold::plan_file::plan_json(
        &p.plan,
        spec,
        seed,
        &first.stats,
        planner,
        &first.report,
    );
    if let Some(states) = doc["states"].as_array_mut() {
        for (k, fold) in p.folds.iter().enumerate() {
            // The join state belongs to the fold it ends.
            for s in states[fold.states.clone()].iter_mut() {
                s["fold"] = json!(k + 1);
            }
        }
    }
    doc["planner"]["planning_seconds"] = json!(p
        .folds
        .iter()
        .map(|f| f.stats.planning_seconds)
        .sum::<f64>());
    doc["verify"]["valid"] = json!(p.folds.iter().all(|f| f.report.valid));
    doc["sequence"] = json!(p
        .folds
        .iter()
        .enumerate()
        .map(|(k, f)| json!({
            "fold": k + 1,
            "states": [f.states.start, f.states.end],
            "problem": f.spec,
            "moving_part": {
                "length": f.moving.length,
                "width": f.moving.width,
                "layers": f.moving.layers,
                "thickness": f.moving.strip.thickness,
                "eta": f.moving.eta,
                "h_m": f.moving.h_m,
                "grasp_corners": f.moving.grasp_corners.iter().map(|(c, h)| json!({"at": c, "stack_height": h})).collect::<Vec<_>>(),
                "grippers": f.spec.grippers.iter().map(|g| json!({
                    "name": g.name,
                    "corner": g.corner,
                    "stack_height": corner_height(&f.moving, &f.line, g.corner),
                    "opening": g.opening,
                })).collect::<Vec<_>>(),
                "landing_layers": f.moving.landing_layers,
                "landing_height": f.spec.fold.landing_height,
            },
            "planning_seconds": f.stats.planning_seconds,
            "verify": f.report,
        }))
        .collect::<Vec<_>>());
    doc
}

fn summary(p: &SequencePlan, spec: &FoldSpec) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "fold sequence '{}': {} folds, layers {} ({} layers bend as one strip of n h, eta {})",
        spec.name,
        p.folds.len(),
        spec.garment.layers.name(),
        spec.garment.layers.name(),
        match spec.garment.layers {
            fold_plan::garment::LayerModel::Sliding => "unchanged",
            fold_plan::garment::LayerModel::Bonded => "/ n^2",
        }
    );
    for (k, f) in p.folds.iter().enumerate() {
        let m = &f.moving;
        let states = &p.plan.states[f.states.clone()];
        let (t0, t1) = (
            states.first().map_or(0.0, |s| s.t),
            states.last().map_or(0.0, |s| s.t),
        );
        let corners: Vec<String> = m
            .grasp_corners
            .iter()
            .map(|(_, h)| format!("{:.1} mm", h * 1e3))
            .collect();
        let _ = writeln!(
            s,
            "fold {}: x_f {:.4} m, yaw {:.1} deg; moving part {:.3} m x {:.3} m, {} layer(s), {:.1} mm thick, eta {:.3e}; stack at the grasped corners {}; laid on {} layer(s) ({:+.1} mm on its path's landing); loop h_m {:.1} mm",
            k + 1,
            f.spec.fold.x_f,
            f.spec.fold.yaw.to_degrees(),
            m.length,
            m.width,
            m.layers,
            m.strip.thickness * 1e3,
            m.eta,
            corners.join(" and "),
            m.landing_layers,
            f.spec.fold.landing_height * 1e3,
            m.h_m * 1e3
        );
        let _ = writeln!(
            s,
            "  {} states, t {:.2}..{:.2} s, planning {:.3} s; verify: {} (minimum clearance {:.3} m)",
            f.states.len(),
            t0,
            t1,
            f.stats.planning_seconds,
            if f.report.valid { "valid" } else { "INVALID" },
            f.report.min_clearance
        );
    }
    let [x, y] = p.stack.footprint();
    let _ = writeln!(
        s,
        "garment after the sequence: footprint {:.3} m x {:.3} m (in the first fold's frame x {:.3}..{:.3}, y {:.3}..{:.3}), {} layers at most; plan: {} states, duration {:.2} s",
        x[1] - x[0],
        y[1] - y[0],
        x[0],
        x[1],
        y[0],
        y[1],
        p.stack.max_layers(),
        p.plan.states.len(),
        p.plan.duration()
    );
    s
}
