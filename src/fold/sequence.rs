//! A fold sequence as one plan: the garment state tracked through the folds
//! ([`crate::garment::GarmentStack`]), each fold planned as a whole fold on the stack the
//! folds before it left, from the configuration the fold before it ended in, and the
//! plans joined on one time line.
//!
//! Fold k + 1's problem is the first fold's problem with the garment replaced by the
//! moving part of the stack as a strip: the moving part and as much again of the part that
//! stays (the physics path folds a strip in its middle), its width along the line, n h
//! thick for n layers, eta by the problem's layer model; the fold frame on the folding line
//! at the middle of the footprint's extent along it; the robot's home the last
//! configuration of fold k. Each fold's plan passes the independent verify of its own task
//! (dynamics included), and the joints are checked at the joins: each fold ends and the
//! next starts at the same configuration, at rest.

use std::ops::Range;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use nalgebra::Point3;

use super::failure::FoldPlanStats;
use super::options::FoldPlanOptions;
use super::pipeline::plan_fold;
use super::plan::Plan;
use super::verify::VerifyReport;
use crate::garment::{GarmentFold, GarmentStack, MovingPart};
use crate::robot::{Robot, Srdf};
use crate::task::{build_path, Corner, FoldSpec, FoldTask, PathKind};

/// One fold of a planned sequence.
#[derive(Debug, Clone)]
pub struct SequenceFold {
    /// The fold's own problem (the stack's moving part as its garment).
    pub spec: FoldSpec,
    /// Its task (the problem on the robot, with its fold path).
    pub task: Arc<FoldTask>,
    /// The moving part it folded, with the stack's heights at its grasped corners.
    pub moving: MovingPart,
    /// Its folding line in the garment's frame (the first fold's).
    pub line: GarmentFold,
    /// Its states in the joined plan.
    pub states: Range<usize>,
    /// Its planner's statistics.
    pub stats: FoldPlanStats,
    /// Its verify report, on its own task.
    pub report: VerifyReport,
}

/// A planned sequence.
#[derive(Debug, Clone)]
pub struct SequencePlan {
    /// All folds' states on one time line.
    pub plan: Plan,
    /// The folds, in order.
    pub folds: Vec<SequenceFold>,
    /// The garment after the last fold.
    pub stack: GarmentStack,
}

/// Why a sequence has no plan: the fold (1-based) and the reason.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("fold {fold} of {count}: {reason}")]
pub struct SequenceFailure {
    /// The fold that failed, 1-based.
    pub fold: usize,
    /// The sequence's folds.
    pub count: usize,
    /// Why.
    pub reason: String,
    /// Whether the reason is the input's (bad input) rather than planning's.
    pub bad_input: bool,
}

impl SequenceFailure {
    /// Fold `fold` of `count` is bad input, for `reason`.
    fn input(fold: usize, count: usize, reason: String) -> SequenceFailure {
        SequenceFailure {
            fold,
            count,
            reason,
            bad_input: true,
        }
    }
}

/// Largest joint difference at a join, rad (the joined states are copies).
const JOIN_TOLERANCE: f64 = 1e-9;

/// The line of fold `k` (0-based, k >= 1) of `first`'s sequence in the garment's frame
/// `pose0` (the first fold's), or why it is not parallel to an edge.
fn later_line(
    first: &FoldSpec,
    k: usize,
    pose0: &nalgebra::Isometry3<f64>,
) -> Result<GarmentFold, String> {
    let l = &first.later_folds[k - 1];
    let local = pose0.inverse() * Point3::new(l.x_f, l.y_f, pose0.translation.vector.z);
    let yaw = l.yaw - first.fold.yaw;
    GarmentFold::from_line([local.x, local.y], yaw).ok_or_else(|| {
        format!(
            "yaw {:.2} deg is not parallel to an edge of the footprint (the first fold's yaw {:.2} deg plus a multiple of 90 deg): folds along other lines would make the footprint a polygon",
            l.yaw.to_degrees(),
            first.fold.yaw.to_degrees()
        )
    })
}

/// A garment error of a fold on `stack` (values in the garment's frame `pose0`) with the
/// footprint in the robot's base frame, where the problem gives its lines.
fn in_base_frame(
    stack: &GarmentStack,
    pose0: &nalgebra::Isometry3<f64>,
    e: &crate::garment::GarmentError,
) -> String {
    let [x, y] = stack.footprint();
    let corners = [(x[0], y[0]), (x[1], y[0]), (x[0], y[1]), (x[1], y[1])]
        .map(|(a, b)| pose0 * Point3::new(a, b, 0.0));
    let (x0, x1, y0, y1) = corners
        .iter()
        .fold((f64::MAX, f64::MIN, f64::MAX, f64::MIN), |m, p| {
            (m.0.min(p.x), m.1.max(p.x), m.2.min(p.y), m.3.max(p.y))
        });
    format!(
        "{e} (in the garment's frame, origin on the first folding line); the footprint before this fold is x {x0:.4}..{x1:.4} m, y {y0:.4}..{y1:.4} m in the base frame, {:.4} m x {:.4} m",
        x[1] - x[0],
        y[1] - y[0]
    )
}

/// The stack's height at the corner `corner` of `moving`'s grasped edge (folded along
/// `line`), m: the fold frame's +y side is "near", so which end of the edge that is
/// depends on the folding direction in the garment's frame.
pub fn corner_height(moving: &MovingPart, line: &GarmentFold, corner: Corner) -> f64 {
    // Fold frame y = z x (folding direction): along the edge's axis, +1 or -1.
    let sign = if line.axis == 0 {
        line.direction
    } else {
        -line.direction
    };
    let near = usize::from(sign > 0.0);
    let [a, b] = moving.grasp_corners.map(|c| c.1);
    match corner {
        Corner::Near => [a, b][near],
        Corner::Far => [a, b][1 - near],
        Corner::Middle => a.max(b),
    }
}

/// Why a gripper of `spec` cannot take the stack at its corner (its opening given and no
/// wider than the stack there), if one cannot.
fn too_narrow(spec: &FoldSpec, moving: &MovingPart, line: &GarmentFold) -> Option<String> {
    spec.grippers.iter().find_map(|g| {
        let opening = g.opening?;
        let h = corner_height(moving, line, g.corner);
        (h >= opening).then(|| {
            format!(
                "gripper '{}' opens {:.1} mm (grippers.opening) and the stack at its {} corner is {:.1} mm high ({} layer(s), or an earlier fold's loop there): its fingers cannot take it",
                g.name,
                opening * 1e3,
                format!("{:?}", g.corner).to_lowercase(),
                h * 1e3,
                moving.layers
            )
        })
    })
}

/// The flat garment of `spec` in the first fold's frame (the folding line at x = 0).
fn flat_stack(spec: &FoldSpec) -> GarmentStack {
    let g = &spec.garment;
    GarmentStack::flat(
        -spec.moving_length(),
        -g.width / 2.0,
        g.length,
        g.width,
        g.thickness,
        g.eta,
        g.layers,
    )
}

/// The first fold of every sequence, in its own frame.
const FIRST_LINE: GarmentFold = GarmentFold {
    axis: 0,
    at: 0.0,
    direction: 1.0,
};

/// The garment of `spec`'s sequence flat and after each fold, in the first fold's frame
/// ([`FoldSpec::fold_frame`]): `[flat, after fold 1, ..., after fold n]`. Only the folding
/// lines are checked (parallel to an edge, not past the middle, on the footprint); nothing
/// is planned. For pictures of a problem or a sweep.
pub fn stacks(spec: &FoldSpec) -> Result<Vec<GarmentStack>, SequenceFailure> {
    let count = 1 + spec.later_folds.len();
    let fail = |fold: usize, reason: String| SequenceFailure::input(fold, count, reason);
    let pose0 = spec.fold_frame();
    let mut stack = flat_stack(spec);
    let mut out = vec![stack.clone()];
    for k in 0..count {
        let line = if k == 0 {
            FIRST_LINE
        } else {
            later_line(spec, k, &pose0).map_err(|r| fail(k + 1, r))?
        };
        let before = stack.clone();
        stack
            .fold(line)
            .map_err(|e| fail(k + 1, in_base_frame(&before, &pose0, &e)))?;
        out.push(stack.clone());
    }
    Ok(out)
}

/// The problem of fold `k` (0-based, k >= 1) of `first`'s sequence on `stack`, whose fold
/// frame is `pose0` (the first fold's), starting from `home`.
fn later_spec(
    first: &FoldSpec,
    k: usize,
    stack: &mut GarmentStack,
    pose0: &nalgebra::Isometry3<f64>,
    robot: &Robot,
    home: &[f64],
) -> Result<(FoldSpec, MovingPart, GarmentFold), String> {
    let l = &first.later_folds[k - 1];
    let fold = later_line(first, k, pose0)?;
    let before = stack.clone();
    let moving = stack
        .fold(fold)
        .map_err(|e| in_base_frame(&before, pose0, &e))?
        .clone();
    let o = 1 - fold.axis;
    let [olo, ohi] = stack.footprint()[o];
    let mut p = [0.0; 2];
    p[fold.axis] = fold.at;
    p[o] = 0.5 * (olo + ohi);
    let origin = pose0 * Point3::new(p[0], p[1], 0.0);
    let mut spec = first.clone();
    spec.name = format!("{} (fold {})", first.name, k + 1);
    spec.later_folds.clear();
    spec.garment.length = 2.0 * moving.length;
    spec.garment.width = moving.width;
    spec.garment.thickness = moving.strip.thickness;
    spec.garment.eta = moving.eta;
    spec.garment.near_side = -origin.y - moving.width / 2.0;
    spec.fold.x_f = origin.x;
    spec.fold.offset = 0.0;
    spec.fold.yaw = l.yaw;
    spec.fold.moving_length = None;
    if let Some(path) = l.path {
        spec.fold.path = path;
    }
    // The edge lands on the stack's top: the rise the path does not make itself (the
    // physics path lays its n h strip on its own thickness, the others at the grasp's
    // height).
    let laid = match spec.fold.path {
        PathKind::Physics => moving.strip.thickness,
        PathKind::Linear | PathKind::Circular => 0.0,
    };
    spec.fold.landing_height = moving.landing_rise(stack.thickness) - laid;
    if let Some(states) = l.states {
        spec.fold.states = states;
    }
    if let Some(corners) = &l.corners {
        if corners.len() != spec.grippers.len() {
            return Err(format!(
                "corners: {} given for {} grippers; expected one per [[grippers]] entry",
                corners.len(),
                spec.grippers.len()
            ));
        }
        for (g, c) in spec.grippers.iter_mut().zip(corners) {
            g.corner = *c;
        }
    }
    spec.robot.home_joints = robot
        .joint_names()
        .iter()
        .zip(home)
        .map(|(n, v)| (n.to_string(), *v))
        .collect();
    Ok((spec, moving, fold))
}

/// The garment after the first fold of `spec`'s sequence, that fold's moving part, its
/// problem (the later folds dropped) and its task, whose fold frame is the garment's
/// frame for every later fold.
fn first_fold(
    robot: &Arc<Robot>,
    srdf: &Srdf,
    spec: &FoldSpec,
) -> Result<(GarmentStack, MovingPart, FoldTask), String> {
    let mut stack = flat_stack(spec);
    let moving = stack.fold(FIRST_LINE).map_err(|e| e.to_string())?.clone();
    let mut first = spec.clone();
    first.later_folds.clear();
    let path = build_path(&first).map_err(|e| e.to_string())?;
    let task = FoldTask::new(robot.clone(), srdf, first, path).map_err(|e| e.to_string())?;
    Ok((stack, moving, task))
}

/// Plans the fold sequence of `spec` (its first fold and `spec.later_folds`) on `robot`;
/// `opts` makes each fold's options from its task (seed, limits).
pub fn plan_sequence(
    robot: Arc<Robot>,
    srdf: &Srdf,
    spec: &FoldSpec,
    opts: &dyn Fn(&FoldTask) -> FoldPlanOptions,
    cancel: Option<&AtomicBool>,
) -> Result<SequencePlan, SequenceFailure> {
    let count = 1 + spec.later_folds.len();
    let fail = |fold: usize, reason: String, bad_input: bool| SequenceFailure {
        fold,
        count,
        reason,
        bad_input,
    };
    let mut joined: Option<Plan> = None;
    let mut folds: Vec<SequenceFold> = Vec::new();
    let (mut stack, moving0, task0) =
        first_fold(&robot, srdf, spec).map_err(|r| fail(1, r, true))?;
    // The first fold's frame is the garment's; with it, every later fold's line is checked
    // on the stack before anything is planned (a bad fold 3 is bad input, not found after
    // planning folds 1 and 2).
    let pose0 = task0.geometry().pose_world_fold;
    // So are the grippers' openings against the stack at the corners they grasp (a
    // fold whose stack does not fit its gripper is infeasible, not bad input).
    {
        let mut dry = stack.clone();
        for k in 1..count {
            let (fold_spec, moving, line) =
                later_spec(spec, k, &mut dry, &pose0, &robot, task0.home())
                    .map_err(|r| fail(k + 1, r, true))?;
            if let Some(r) = too_narrow(&fold_spec, &moving, &line) {
                return Err(fail(k + 1, r, false));
            }
        }
    }
    let mut task0 = Some(task0);
    for k in 0..count {
        let (task, moving, line) = match task0.take() {
            Some(t) => (t, moving0.clone(), FIRST_LINE),
            None => {
                let last = joined
                    .as_ref()
                    .and_then(|p| p.states.last())
                    .expect("a fold was planned");
                let (fold_spec, moving, line) =
                    later_spec(spec, k, &mut stack, &pose0, &robot, &last.x[..robot.dof()])
                        .map_err(|r| fail(k + 1, r, true))?;
                let path = build_path(&fold_spec).map_err(|e| fail(k + 1, e.to_string(), true))?;
                let task = FoldTask::new(robot.clone(), srdf, fold_spec, path)
                    .map_err(|e| fail(k + 1, e.to_string(), true))?;
                (task, moving, line)
            }
        };
        let fold_spec = task.spec().clone();
        let task = Arc::new(task);
        let (plan, stats, report) = plan_fold(&task, &opts(&task), cancel)
            .map_err(|f| fail(k + 1, f.reason.to_string(), false))?;
        let from;
        match joined.as_mut() {
            None => {
                from = 0;
                joined = Some(plan);
            }
            Some(j) => {
                let end = j.states.last().expect("not empty").clone();
                let start = plan
                    .states
                    .first()
                    .ok_or_else(|| fail(k + 1, "an empty plan".into(), false))?;
                let n = robot.dof();
                let gap = end.x[..n]
                    .iter()
                    .zip(&start.x[..n])
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max);
                let moving_at_join = end.v.iter().chain(&start.v).any(|v| v.abs() > 1e-9);
                if gap > JOIN_TOLERANCE || moving_at_join {
                    return Err(fail(
                        k + 1,
                        format!("its plan does not start where fold {k} ended at rest (joint gap {gap:.2e} rad)"),
                        false,
                    ));
                }
                from = j.states.len();
                let t0 = end.t;
                j.states
                    .extend(plan.states.into_iter().skip(1).map(|mut s| {
                        s.t += t0;
                        s
                    }));
                if let (Some(a), Some(b)) = (j.timing.as_mut(), plan.timing) {
                    a.steps.extend(b.steps);
                }
            }
        }
        let to = joined.as_ref().map_or(0, |j| j.states.len());
        folds.push(SequenceFold {
            spec: fold_spec,
            task: task.clone(),
            moving,
            line,
            states: from..to,
            stats,
            report,
        });
    }
    Ok(SequencePlan {
        plan: joined.expect("at least one fold"),
        folds,
        stack,
    })
}

/// The problems of a sequence's folds as [`plan_sequence`] makes them from `spec`: fold
/// 1's is `spec`'s first fold; fold k's comes from the garment stack and `homes[k - 2]`,
/// the robot configuration fold k starts from (where fold k - 1 ended). A checker
/// recomputes them from the problem instead of trusting a file's copies.
pub fn fold_specs(
    robot: &Arc<Robot>,
    srdf: &Srdf,
    spec: &FoldSpec,
    homes: &[Vec<f64>],
) -> Result<Vec<FoldSpec>, SequenceFailure> {
    let count = 1 + spec.later_folds.len();
    let fail = |fold: usize, reason: String| SequenceFailure::input(fold, count, reason);
    if homes.len() + 1 != count {
        return Err(fail(
            1,
            format!("{} start configurations for {count} folds", homes.len()),
        ));
    }
    let (mut stack, _, task0) = first_fold(robot, srdf, spec).map_err(|r| fail(1, r))?;
    let pose0 = task0.geometry().pose_world_fold;
    let first = task0.spec().clone();
    let mut out = vec![first];
    for k in 1..count {
        let (s, ..) = later_spec(spec, k, &mut stack, &pose0, robot, &homes[k - 1])
            .map_err(|r| fail(k + 1, r))?;
        out.push(s);
    }
    Ok(out)
}
