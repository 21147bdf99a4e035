//! The combination of every arm's path into one plan: bisected with further IK solutions
//! until joint steps and chord residuals pass verify's limits, checked for every
//! collision, given the approach, thinned, time-stamped and verified.

use std::fmt;
use std::sync::Arc;

use super::candidates::PathPoint;
use super::context::{Ctx, Pair};
use super::ladder::ArmPath;
use crate::fold::continuation::pair_list;
use crate::fold::pipeline::assemble;
use crate::fold::{AttemptFailure, FoldPlanOptions, Plan, VerifyReport};
use crate::planner::max_abs_diff;
use crate::robot::ik::{joint_distance, solve_arm_ik_matrix, IkScratch, IkStop};
use crate::task::FoldTask;

/// Deepest bisection of one segment between path points (2^8 parts).
pub const MAX_BISECTIONS: usize = 8;

/// Interior points at which a bisected segment's chord residual is measured.
pub const CHORD_PROBES: [f64; 3] = [0.25, 0.5, 0.75];

/// Why a combined path failed its final checks.
#[derive(Debug, Clone, PartialEq)]
pub enum CombineFailure {
    /// A segment could not be bisected within the joint step and chord tolerance.
    Bisect {
        /// The path point the segment ends at ("the fold at p = 0.42").
        before: String,
        /// The joint-step limit, rad.
        max_step: f64,
        /// The chord tolerance.
        chord_tolerance: f64,
        /// The segment's joint step, rad.
        jump: f64,
        /// Its chord residual.
        chord: f64,
    },
    /// No IK solution at a bisection point.
    BisectNoIk {
        /// The point.
        at: String,
    },
    /// A bisection point's solution is on another branch.
    BranchFlip {
        /// The point.
        at: String,
        /// The gripper whose arm flipped.
        gripper: String,
    },
    /// A collision at a state or inside the segment before it.
    Collision {
        /// The colliding pairs.
        pairs: Vec<Pair>,
        /// The path point.
        at: String,
        /// Inside the segment before the point (else at the point).
        inside: bool,
    },
    /// The assembled plan could not be finished (no approach).
    Assemble(Box<AttemptFailure>),
    /// The plan failed verify (its first violation).
    Verify {
        /// The violating state.
        state: usize,
        /// Violation kind.
        what: String,
        /// Violation detail.
        detail: String,
    },
}

impl CombineFailure {
    /// The kind of failure without its data (the key under which drops are counted).
    pub fn kind(&self) -> &'static str {
        match self {
            CombineFailure::Bisect { .. } => "a segment cannot be bisected",
            CombineFailure::BisectNoIk { .. } => "no IK solution when bisecting",
            CombineFailure::BranchFlip { .. } => "branch flip when bisecting",
            CombineFailure::Collision { .. } => "collision",
            CombineFailure::Assemble(_) => "approach",
            CombineFailure::Verify { .. } => "verify",
        }
    }
}

impl fmt::Display for CombineFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CombineFailure::Bisect {
                before,
                max_step,
                chord_tolerance,
                jump,
                chord,
            } => write!(
                f,
                "the segment before {before} cannot be bisected below {max_step} rad and ||F|| {chord_tolerance:.1e} (joint step {jump:.3} rad, ||F|| {chord:.2e})"
            ),
            CombineFailure::BisectNoIk { at } => write!(f, "no IK solution when bisecting at {at}"),
            CombineFailure::BranchFlip { at, gripper } => {
                write!(f, "branch flip when bisecting at {at} (arm {gripper})")
            }
            CombineFailure::Collision { pairs, at, inside } => write!(
                f,
                "collision {} {} {at}",
                pair_list(pairs),
                if *inside { "before" } else { "at" }
            ),
            CombineFailure::Assemble(e) => write!(f, "{e}"),
            CombineFailure::Verify {
                state,
                what,
                detail,
            } => write!(f, "verify: state {state} {what}: {detail}"),
        }
    }
}

/// Builds the full states of the combined arm paths, bisects joint steps above the plan's
/// maximum with further IK solutions, checks every collision, adds the approach, thins,
/// and verifies.
pub(crate) fn combine(
    ctx: &Ctx,
    task: &Arc<FoldTask>,
    torso: &[f64],
    paths: &[&ArmPath],
    fopts: &FoldPlanOptions,
    s: &mut IkScratch,
) -> Result<(Plan, VerifyReport), CombineFailure> {
    let n = task.coordinates().len();
    let max_step = fopts.verify.max_joint_step;
    let state = |pt: PathPoint, torso: f64, elevations: &[f64], qs: &[Vec<f64>]| -> Vec<f64> {
        let mut x = ctx.home_state();
        debug_assert_eq!(x.len(), n);
        if let Some(t) = ctx.torso {
            x[t] = torso;
        }
        for (k, p) in paths.iter().enumerate() {
            ctx.arms[k].set(&mut x, &qs[k]);
            ctx.set_virtual(&mut x, k, p.virt.azimuth, elevations[k], pt);
        }
        x
    };
    let mut pts: Vec<(PathPoint, Vec<f64>)> = Vec::new();
    for (i, &pt) in ctx.points.iter().enumerate() {
        let qs: Vec<Vec<f64>> = paths.iter().map(|p| p.q[i].clone()).collect();
        let elevations: Vec<f64> = paths.iter().map(|p| p.virt.elevation[i]).collect();
        let x = state(pt, torso[i], &elevations, &qs);
        if let Some((ppt, px)) = pts.last().cloned() {
            if ppt.phase == pt.phase {
                let mut b = Bisection {
                    ctx,
                    paths,
                    state: &state,
                    max_step,
                    out: &mut pts,
                    s: &mut *s,
                };
                b.refine((ppt, &px), (pt, &x), 0)?;
            }
        }
        pts.push((pt, x));
    }
    // Every collision, states and segments, at verify's resolution.
    for (i, (pt, x)) in pts.iter().enumerate() {
        if let Some(pairs) = ctx.any_collision(x) {
            return Err(CombineFailure::Collision {
                pairs,
                at: pt.describe(),
                inside: false,
            });
        }
        if i > 0 {
            if let Some(pairs) =
                ctx.segment_check(&pts[i - 1].1, x, ctx.resolution, |z| ctx.any_collision(z))
            {
                return Err(CombineFailure::Collision {
                    pairs,
                    at: pt.describe(),
                    inside: true,
                });
            }
        }
    }
    let part = |phase: u8| -> Vec<Vec<f64>> {
        pts.iter()
            .filter(|(p, _)| p.phase == phase)
            .map(|(_, x)| x.clone())
            .collect()
    };
    let (grasp, fold, release) = (part(0), part(1), part(2));
    let (plan, report) = assemble(task, grasp, fold, release, fopts)
        .map_err(|e| CombineFailure::Assemble(Box::new(e)))?;
    if report.valid {
        return Ok((plan, report));
    }
    let first = &report.violations[0];
    Err(CombineFailure::Verify {
        state: first.state,
        what: first.what.clone(),
        detail: first.detail.clone(),
    })
}

/// Builds the full state at a path point from the torso angle, every arm's elevation and
/// every arm's joint values.
type StateFn<'a> = dyn Fn(PathPoint, f64, &[f64], &[Vec<f64>]) -> Vec<f64> + 'a;

/// The bisection of the combined path's segments.
struct Bisection<'a, 'b> {
    ctx: &'a Ctx<'a>,
    paths: &'a [&'a ArmPath],
    state: &'a StateFn<'a>,
    max_step: f64,
    out: &'b mut Vec<(PathPoint, Vec<f64>)>,
    s: &'b mut IkScratch,
}

impl Bisection<'_, '_> {
    /// Inserts IK states between `a` and `b` (same phase) until no joint moves more than
    /// the joint step between consecutive states and the chord residual is within the
    /// tolerance; each new state is solved for every arm from the linear interpolation of
    /// its neighbours.
    fn refine(
        &mut self,
        a: (PathPoint, &[f64]),
        b: (PathPoint, &[f64]),
        depth: usize,
    ) -> Result<(), CombineFailure> {
        let ctx = self.ctx;
        let nr = ctx.task.robot().dof();
        let max_step = self.max_step;
        let jump = max_abs_diff(&a.1[..nr], &b.1[..nr]);
        // The straight joint-space segment leaves the task path between the states (the
        // gripper path is curved and its speed in p varies): its residual at interior
        // points.
        let chord = if jump <= max_step {
            let mut z = a.1.to_vec();
            let mut worst = 0.0f64;
            for t in CHORD_PROBES {
                for (zi, (p, q)) in z.iter_mut().zip(a.1.iter().zip(b.1)) {
                    *zi = p + (q - p) * t;
                }
                worst = worst.max(ctx.residual(&z));
            }
            worst
        } else {
            f64::INFINITY
        };
        if chord <= ctx.chord_tolerance {
            return Ok(());
        }
        if depth > MAX_BISECTIONS {
            return Err(CombineFailure::Bisect {
                before: b.0.describe(),
                max_step,
                chord_tolerance: ctx.chord_tolerance,
                jump,
                chord,
            });
        }
        let mid = PathPoint {
            phase: a.0.phase,
            u: 0.5 * (a.0.u + b.0.u),
        };
        let robot = ctx.task.robot();
        let mut qs = Vec::new();
        // The torso and the elevations move linearly between path points (constants stay
        // constant).
        let torso_mid = ctx.torso.map_or(0.0, |t| 0.5 * (a.1[t] + b.1[t]));
        let elevations: Vec<f64> = (0..self.paths.len())
            .map(|k| {
                let e = ctx.task.elevation_index(k);
                0.5 * (a.1[e] + b.1[e])
            })
            .collect();
        for (k, p) in self.paths.iter().enumerate() {
            let arm = &ctx.arms[k];
            let mut q: Vec<f64> = a.1[..nr]
                .iter()
                .zip(&b.1[..nr])
                .map(|(x, y)| 0.5 * (x + y))
                .collect();
            let (pos, rot) = ctx.target(k, p.virt.azimuth, elevations[k], mid);
            if solve_arm_ik_matrix(robot, arm, &pos, &rot, &mut q, &ctx.opts.solve, self.s)
                != IkStop::Converged
            {
                return Err(CombineFailure::BisectNoIk { at: mid.describe() });
            }
            qs.push(arm.get(&q));
        }
        let xm = (self.state)(mid, torso_mid, &elevations, &qs);
        for k in 0..self.paths.len() {
            let arm = &ctx.arms[k];
            let (va, vm, vb) = (arm.get(a.1), arm.get(&xm), arm.get(b.1));
            let bound = jump.max(max_step);
            if joint_distance(&va, &vm) > bound || joint_distance(&vm, &vb) > bound {
                return Err(CombineFailure::BranchFlip {
                    at: mid.describe(),
                    gripper: ctx.task.gripper_frames()[k].0.clone(),
                });
            }
        }
        self.refine(a, (mid, &xm), depth + 1)?;
        self.out.push((mid, xm.clone()));
        self.refine((mid, &xm), b, depth + 1)
    }
}
