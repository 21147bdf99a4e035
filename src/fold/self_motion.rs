//! The continuation's self-motion: at constant progress, the redundant coordinates of the
//! chain are moved along the null space of the locked closure to increase clearance, keep
//! the robot part away from singular configurations and keep coordinates off the ends of
//! their ranges (gradient ascent on [`objective`]).

use std::sync::atomic::{AtomicBool, Ordering};

use nalgebra::{DMatrix, DVector};

use super::continuation::{FollowOptions, FollowScratch};
use crate::manifold::{gram, null_space_into, project, Constraint, ProjectOptions, WithLocks};
use crate::planner::max_abs_diff;
use crate::task::{FoldTask, Step, TaskScratch};

/// Weight of the manipulability term of the objective (the clearance term has weight 1).
/// Set in the first tranche; no measurement of the choice was recorded.
pub const MANIPULABILITY_WEIGHT: f64 = 0.2;

/// Weight of the range penalty of the objective.
pub const RANGE_WEIGHT: f64 = 0.5;

/// Where the range penalty starts, in half-ranges from the centre of a range (0.8: the
/// outer tenth of the range at either end).
pub const RANGE_PENALTY_START: f64 = 0.8;

/// Manipulability assigned to a singular robot Jacobian (log scale: far below any
/// regular configuration's, so a move away from it is always an improvement).
pub const SINGULAR_MANIPULABILITY: f64 = -10.0;

/// Gradient steps of one self-motion (the rest happens over the following increments).
pub const SELF_MOTION_STEPS: usize = 3;

/// Length of one gradient step, in joint steps (its largest joint change).
pub const SELF_MOTION_STEP: f64 = 0.2;

/// The self-motion keeps within this many joint steps of the previous state, so that the
/// increment still passes the joint-step check.
pub const SELF_MOTION_REACH: f64 = 0.9;

/// Relative eigenvalue threshold below which a direction of J^T J is in its null space.
pub const NULL_SPACE_THRESHOLD: f64 = 1e-10;

/// Newton settings of the re-projection after each move (as the continuation's).
fn reprojection(opts: &FollowOptions) -> ProjectOptions {
    ProjectOptions {
        tolerance: opts.tolerance,
        max_iterations: super::continuation::PROJECT_ITERATIONS,
        max_step: super::continuation::PROJECT_MAX_STEP,
        ..ProjectOptions::default()
    }
}

/// Objective of the self-motion: clearance up to the margin, plus the log of the robot
/// part's manipulability (keeps the arms away from singular wrists, where following needs
/// huge joint motions), minus a penalty for coordinates near the ends of their ranges.
/// Returns the value; `grad` gets the analytic gradient of the clearance and range terms
/// (the clearance's from the closest points of the nearest pair), `grad_m` (length dof)
/// the manipulability's in the robot joints, zero where its Jacobian is singular.
///
/// The manipulability is that of the grippers' geometric Jacobians
/// ([`FoldTask::manipulability_gradient`]), which on the manifold agrees with the
/// closure's ([`manipulability`]) to first order in the residual: its gradient comes with
/// it, so a move taken needs no second evaluation at its state.
pub fn objective(
    task: &FoldTask,
    step: &Step,
    x: &[f64],
    margin: f64,
    grad: &mut [f64],
    grad_m: &mut [f64],
    (s, helper): (&mut TaskScratch, &mut TaskScratch),
) -> f64 {
    // The clearance's and the manipulability's gradients side by side, each with its own
    // buffers.
    let (d, m) = rayon::join(
        || task.clearance_gradient(x, margin, grad, s),
        || {
            grad_m.fill(0.0);
            task.manipulability_gradient(x, grad_m, helper)
        },
    );
    if d < margin {
        grad.iter_mut().for_each(|v| *v /= margin);
    } else {
        grad.fill(0.0);
    }
    let pen = range_penalty(step, x, Some((grad, -RANGE_WEIGHT)));
    let m = m.unwrap_or(SINGULAR_MANIPULABILITY);
    d / margin + MANIPULABILITY_WEIGHT * m - RANGE_WEIGHT * pen
}

/// Mean log of the singular values of the robot columns of J (log det(J_r J_r^T) / 2m);
/// `j` is codim x ambient scratch (12 x 19 for CloPeMa with two grippers).
pub fn manipulability(
    task: &FoldTask,
    x: &[f64],
    j: &mut DMatrix<f64>,
    s: &mut TaskScratch,
) -> f64 {
    let nr = task.robot().dof();
    let m = task.codim();
    task.jacobian_with(x, j, s);
    // J_r J_r^T of the first nr columns (bit for bit nalgebra's product).
    let mut jjt = DMatrix::zeros(m, m);
    gram(m, nr, j.as_slice(), &mut jjt);
    match jjt.cholesky() {
        Some(ch) => ch.l_dirty().diagonal().iter().map(|d| d.ln()).sum::<f64>() / m as f64,
        None => SINGULAR_MANIPULABILITY,
    }
}

/// Sum over coordinates with a finite range of ((u - u0) / (1 - u0))^2 where u > u0, u the
/// distance from the range's centre in half-ranges and u0 = [`RANGE_PENALTY_START`];
/// `grad = Some((g, w))` adds w times its gradient to g.
pub fn range_penalty(step: &Step, x: &[f64], mut grad: Option<(&mut [f64], f64)>) -> f64 {
    let u0 = RANGE_PENALTY_START;
    let width = 1.0 - u0;
    let mut pen = 0.0;
    for (k, v) in x.iter().enumerate() {
        let (lo, hi) = (step.lower[k], step.upper[k]);
        if lo.is_finite() && hi.is_finite() && hi > lo {
            let s = 2.0 * (v - lo) / (hi - lo) - 1.0;
            let u = s.abs();
            if u > u0 {
                let e = (u - u0) / width;
                pen += e * e;
                if let Some((g, w)) = grad.as_mut() {
                    let d = 2.0 * e / width * s.signum() * 2.0 / (hi - lo);
                    g[k] += *w * d;
                }
            }
        }
    }
    pen
}

/// An orthonormal basis of the null space of `jc`: by a QR of its transpose, or where
/// that finds `jc` close to losing rank (relative pivot below [`QR_RANK_THRESHOLD`]), by
/// the eigenvectors of J^T J whose eigenvalues are below [`NULL_SPACE_THRESHOLD`] times the
/// largest (which then include the directions of the lost rank).
pub fn null_space(jc: &DMatrix<f64>) -> Vec<DVector<f64>> {
    if jc.nrows() < jc.ncols() {
        let (mut a, mut basis) = (Vec::new(), Vec::new());
        if null_space_into(jc, &mut a, &mut basis) > QR_RANK_THRESHOLD {
            return basis.into_iter().map(DVector::from_vec).collect();
        }
    }
    let n = jc.ncols();
    let eig = (jc.transpose() * jc).symmetric_eigen();
    let scale = eig.eigenvalues.max().max(1e-300);
    (0..n)
        .filter(|&k| eig.eigenvalues[k] <= NULL_SPACE_THRESHOLD * scale)
        .map(|k| eig.eigenvectors.column(k).into_owned())
        .collect()
}

/// Smallest relative pivot of the QR of J^T at which [`null_space`] trusts the QR's basis
/// (1e-5: the square root of [`NULL_SPACE_THRESHOLD`], the eigenvalues of J^T J being the
/// squares of J's singular values).
pub const QR_RANK_THRESHOLD: f64 = 1e-5;

/// Moves y in the null space of the locked closure (progress held) by gradient ascent on
/// [`objective`]: the clearance and range terms by their analytic gradients, the
/// manipulability by its analytic gradient in the robot joints
/// ([`FoldTask::manipulability_gradient`]), each taken along the null-space basis.
/// Re-projects after every move and keeps within [`SELF_MOTION_REACH`] joint steps of
/// `prev`; a move that does not improve the objective, does not re-project or reaches too
/// far is not taken. Once `stop` is set (the increment is no longer wanted), returns at
/// its next move with y as it then is.
///
/// The null space and the objective at y, and the objective's clearance and
/// manipulability gradients, are computed side by side (rayon joins, with
/// `scratch.helper` for the second of each pair): the same values as one after the other.
#[allow(clippy::too_many_arguments)]
pub fn improve(
    task: &FoldTask,
    step: &Step,
    locks: &[(usize, f64)],
    prev: &[f64],
    y: &mut Vec<f64>,
    opts: &FollowOptions,
    scratch: &mut FollowScratch,
    stop: &AtomicBool,
) {
    if stop.load(Ordering::Relaxed) {
        return;
    }
    let ts = &mut scratch.task;
    let margin = opts.clearance_margin;
    let c = WithLocks::new(task, locks);
    let (m, n) = (c.codim(), c.ambient_dim());
    let popts = reprojection(opts);
    let mut jc = DMatrix::zeros(m, n);
    let mut jt = DMatrix::zeros(task.codim(), n);
    // The null space of the locked closure at y (it turns little over the few small moves
    // below; each move is projected back anyway): J of the task, then a unit row per lock.
    task.jacobian_with(y, &mut jt, ts);
    let mt = task.codim();
    jc.view_mut((0, 0), (mt, n)).copy_from(&jt);
    for (r, &(i, _)) in locks.iter().enumerate() {
        jc[(mt + r, i)] = 1.0;
    }
    let nr = task.robot().dof();
    let mut g = vec![0.0; n];
    let mut g1 = vec![0.0; n];
    let mut grad = DVector::zeros(n);
    let (mut gm, mut gm1) = (vec![0.0; nr], vec![0.0; nr]);
    // The null space and the objective at y side by side.
    let hs = &mut scratch.helper;
    let (basis, mut f0) = rayon::join(
        || null_space(&jc),
        || objective(task, step, y, margin, &mut g, &mut gm, (ts, hs)),
    );
    if basis.is_empty() {
        return;
    }
    for _ in 0..SELF_MOTION_STEPS {
        if stop.load(Ordering::Relaxed) {
            return;
        }
        grad.fill(0.0);
        for t in &basis {
            let dm = t.iter().zip(&gm).map(|(a, b)| a * b).sum::<f64>();
            let along =
                t.iter().zip(&g).map(|(a, b)| a * b).sum::<f64>() + MANIPULABILITY_WEIGHT * dm;
            grad.axpy(along, t, 1.0);
        }
        let norm = grad.amax();
        if norm < 1e-9 {
            return;
        }
        let alpha = (SELF_MOTION_STEP * opts.max_joint_step) / norm;
        let mut z = y.clone();
        for (zi, gi) in z.iter_mut().zip(grad.iter()) {
            *zi += alpha * gi;
        }
        if !project(&c, &mut z, &popts, &mut scratch.project).converged() {
            return;
        }
        // Stay within one joint step of the previous state: the rest of the self-motion
        // happens over the following increments. (Checked before the objective, the
        // costlier test; a move failing either is not taken.)
        let jump = max_abs_diff(&prev[..nr], &z[..nr]);
        if jump > SELF_MOTION_REACH * opts.max_joint_step {
            return;
        }
        let f1 = objective(
            task,
            step,
            &z,
            margin,
            &mut g1,
            &mut gm1,
            (ts, &mut scratch.helper),
        );
        if f1 <= f0 {
            return;
        }
        *y = z;
        f0 = f1;
        std::mem::swap(&mut g, &mut g1);
        std::mem::swap(&mut gm, &mut gm1);
    }
}
