//! Following a closed-chain step along its progress coordinate: continuation on the
//! manifold. Each step moves the progress coordinate by h and projects the previous state
//! (Newton, minimum-norm steps, so the redundant coordinates change as little as
//! possible) with the step's locks and the new progress held; the step adapts h to keep
//! the joint step, the interpolation error and the collision checks within bounds.

use crate::manifold::{
    project, project_centred, project_weighted, BoundedOptions, Constraint, ProjectOptions,
    ProjectScratch, WithLocks,
};
use nalgebra::{DMatrix, DVector};

use crate::task::{FoldTask, Step};

/// Weight of the virtual coordinates in the continuation's minimum-norm steps (joints 1).
pub const VIRTUAL_WEIGHT: f64 = 0.02;

/// Settings of [`follow`].
#[derive(Debug, Clone)]
pub struct FollowOptions {
    /// Closure tolerance at each state.
    pub tolerance: f64,
    /// Largest joint step between consecutive states, rad.
    pub max_joint_step: f64,
    /// Largest ||F|| at the midpoint of a straight segment between consecutive states.
    pub segment_tolerance: f64,
    /// Joint-space resolution of segment collision checks, rad.
    pub check_resolution: f64,
    /// First and smallest progress increments.
    pub initial_step: f64,
    pub min_step: f64,
    /// Clearance the continuation tries to keep, m: below it the state is moved in the
    /// self-motion of the chain (progress held) to increase clearance and stay off limits.
    pub clearance_margin: f64,
}

/// Why following stopped short.
#[derive(Debug, Clone, PartialEq)]
pub struct FollowFailure {
    /// Progress reached.
    pub progress: f64,
    /// What blocked the next increment.
    pub reason: String,
}

/// Follows `step` from `start` to the end of its progress range; returns the states,
/// `start` first.
pub fn follow(
    task: &FoldTask,
    step: &Step,
    start: &[f64],
    opts: &FollowOptions,
) -> Result<Vec<Vec<f64>>, FollowFailure> {
    let Some(i) = step.progress else {
        return Err(FollowFailure {
            progress: 0.0,
            reason: "the step has no progress coordinate".into(),
        });
    };
    let end = if step.increasing { 1.0 } else { 0.0 };
    follow_coordinate(task, step, start, i, end, &[], opts)
}

/// Follows the manifold of `step` (its locks held at their values in `start`) while
/// coordinate `i` moves from its value in `start` to `end`; returns the states, `start`
/// first. With `i` the step's progress this is [`follow`]; with another coordinate it is
/// a self-motion at constant progress (an elevation brought back to zero, say).
/// `extra_locks` holds further coordinates (already flattened elevations).
pub fn follow_coordinate(
    task: &FoldTask,
    step: &Step,
    start: &[f64],
    i: usize,
    end: f64,
    extra_locks: &[(usize, f64)],
    opts: &FollowOptions,
) -> Result<Vec<Vec<f64>>, FollowFailure> {
    let dir = if end >= start[i] { 1.0 } else { -1.0 };
    let mut base = step.lock_values(start);
    for &(j, v) in extra_locks {
        if j != i && !base.iter().any(|(k, _)| *k == j) {
            base.push((j, v));
        }
    }
    // A locked progress coordinate stays; the coordinate being followed is not locked.
    if let Some(pi) = step.progress {
        if pi != i && !base.iter().any(|(j, _)| *j == pi) {
            base.push((pi, start[pi]));
        }
    }
    let nr = task.robot().dof();
    let mut x = start.to_vec();
    let mut path = vec![x.clone()];
    let mut h = opts.initial_step;
    let copts = BoundedOptions {
        tolerance: opts.tolerance,
        max_iterations: 60,
        max_step: 0.05,
    };
    // Relaxations cost more to move than joints (weight VIRTUAL_WEIGHT): the
    // continuation uses them where the joints cannot follow.
    let weights: Vec<f64> = (0..start.len())
        .map(|j| if j < nr { 1.0 } else { VIRTUAL_WEIGHT })
        .collect();
    let wopts = ProjectOptions {
        tolerance: opts.tolerance,
        max_iterations: 30,
        max_step: 0.2,
        ..ProjectOptions::default()
    };
    // Every increment holds the same locks (the step's, and the followed coordinate), so
    // one scratch serves the whole continuation.
    base.retain(|(j, _)| *j != i);
    let mut scratch = ProjectScratch::new(task.ambient_dim(), task.codim() + base.len() + 1);
    while (end - x[i]) * dir > 1e-12 {
        let next = if (end - x[i]) * dir <= h {
            end
        } else {
            x[i] + dir * h
        };
        let mut locks = base.clone();
        locks.push((i, next));
        let c = WithLocks::new(task, &locks);
        let mut y = x.clone();
        y[i] = next;
        let out = project_weighted(&c, &mut y, &weights, &wopts, &mut scratch);
        let mut ok = out.converged();
        let mut why_not = format!(
            "no projection onto the manifold at this progress ({:?})",
            out.reason
        );
        if ok && opts.clearance_margin > 0.0 {
            ok = improve(task, step, &locks, &x, &mut y, opts, &mut scratch);
        }
        if ok && task.range_violation(step, &y).is_some() {
            // Out of range: pull back inside through the null space.
            let (mut lo, mut hi) = (step.lower.clone(), step.upper.clone());
            for &(j, v) in &locks {
                lo[j] = v;
                hi[j] = v;
            }
            if let Some((j, v, lo_j, hi_j)) = task.range_violation(step, &y) {
                why_not = format!(
                    "{} = {v:.4} leaves [{lo_j:.4}, {hi_j:.4}] and cannot be pulled back",
                    task.coordinates()[j]
                );
            }
            ok = project_centred(&c, &mut y, &lo, &hi, &copts).converged();
        }
        if ok {
            // Locked values exactly (Newton leaves them within rounding, e.g. -1e-21).
            for &(j, v) in &locks {
                y[j] = v;
            }
        }
        let verdict = if !ok {
            Some(why_not.clone())
        } else if let Some((j, v, lo, hi)) = task.range_violation(step, &y) {
            Some(format!(
                "{} = {v:.4} outside [{lo:.4}, {hi:.4}]",
                task.coordinates()[j]
            ))
        } else {
            let jump = super::max_abs_diff(&x[..nr], &y[..nr]);
            if jump > opts.max_joint_step {
                Some(format!(
                    "joint step {jump:.4} rad exceeds {}",
                    opts.max_joint_step
                ))
            } else {
                let dev = segment_residual(task, &x, &y, opts.check_resolution / 2.0);
                if dev > SEGMENT_SAFETY * opts.segment_tolerance {
                    Some(format!(
                        "interpolation error {dev:.2e} exceeds {:.1e}",
                        SEGMENT_SAFETY * opts.segment_tolerance
                    ))
                } else {
                    segment_collision(task, &x, &y, opts.check_resolution)
                }
            }
        };
        match verdict {
            None => {
                path.push(y.clone());
                x = y;
                h = (h * 1.5).min(0.05);
            }
            Some(reason) => {
                h *= 0.5;
                if h < opts.min_step {
                    return Err(FollowFailure {
                        progress: x[i],
                        reason,
                    });
                }
            }
        }
    }
    Ok(path)
}

/// Share of the segment tolerance the continuation allows on its own segments: verify
/// samples the segments at other points, where ||F|| may be a little higher.
pub const SEGMENT_SAFETY: f64 = 0.9;

/// The largest ||F|| on the straight segment a -> b, sampled as verify samples it
/// ([`super::verify::segment_points`]) and at no fewer than 4 interior points.
pub fn segment_residual(task: &FoldTask, a: &[f64], b: &[f64], resolution: f64) -> f64 {
    let mut worst = 0.0f64;
    super::verify::segment_interior(a, b, resolution, 5, |_, z| {
        worst = worst.max(task.residual(z));
        true
    });
    worst
}

/// The first collision on the straight segment a -> b at the resolution, if any.
pub fn segment_collision(task: &FoldTask, a: &[f64], b: &[f64], resolution: f64) -> Option<String> {
    let nr = task.robot().dof();
    let span = super::max_abs_diff(&a[..nr], &b[..nr]);
    let n = ((span / resolution).ceil() as usize).max(1);
    let mut z = a.to_vec();
    for k in 1..=n {
        let t = k as f64 / n as f64;
        for (zi, (p, q)) in z.iter_mut().zip(a.iter().zip(b)) {
            *zi = p + (q - p) * t;
        }
        if !task.collision_free(&z) {
            let pairs = task.colliding_pairs(&z);
            let names: Vec<String> = pairs.iter().map(|(p, q)| format!("{p} <-> {q}")).collect();
            return Some(format!("collision {}", names.join(", ")));
        }
    }
    None
}

/// Objective of the self-motion: clearance up to the margin, plus the log of the robot
/// part's manipulability (keeps the arms away from singular wrists, where following needs
/// huge joint motions), minus a penalty for coordinates near the ends of their ranges.
/// Returns the value; `grad` gets the analytic gradient of the clearance and range terms
/// (the clearance's from the closest points of the nearest pair; the manipulability's is
/// left to the caller).
fn objective(
    task: &FoldTask,
    step: &Step,
    x: &[f64],
    margin: f64,
    j: &mut DMatrix<f64>,
    grad: &mut [f64],
) -> f64 {
    let d = task.clearance_gradient(x, margin, grad);
    if d < margin {
        grad.iter_mut().for_each(|v| *v /= margin);
    } else {
        grad.fill(0.0);
    }
    let pen = range_penalty(step, x, Some((grad, -0.5)));
    d / margin + MANIPULABILITY_WEIGHT * manipulability(task, x, j) - 0.5 * pen
}

/// Mean log of the singular values of the robot columns of J (log det(J_r J_r^T) / 2m).
fn manipulability(task: &FoldTask, x: &[f64], j: &mut DMatrix<f64>) -> f64 {
    let nr = task.robot().dof();
    let m = task.codim();
    task.jacobian(x, j);
    let jr = j.columns(0, nr);
    match (jr * jr.transpose()).cholesky() {
        Some(ch) => ch.l().diagonal().iter().map(|d| d.ln()).sum::<f64>() / m as f64,
        None => -10.0,
    }
}

/// Sum over coordinates with a finite range of ((u - 0.8) / 0.2)^2 where u > 0.8, u the
/// distance from the range's centre in half-ranges; `grad = Some((g, w))` adds w times its
/// gradient to g.
fn range_penalty(step: &Step, x: &[f64], mut grad: Option<(&mut [f64], f64)>) -> f64 {
    let mut pen = 0.0;
    for (k, v) in x.iter().enumerate() {
        let (lo, hi) = (step.lower[k], step.upper[k]);
        if lo.is_finite() && hi.is_finite() && hi > lo {
            let s = 2.0 * (v - lo) / (hi - lo) - 1.0;
            let u = s.abs();
            if u > 0.8 {
                let e = (u - 0.8) / 0.2;
                pen += e * e;
                if let Some((g, w)) = grad.as_mut() {
                    let d = 2.0 * e / 0.2 * s.signum() * 2.0 / (hi - lo);
                    g[k] += *w * d;
                }
            }
        }
    }
    pen
}

/// Weight of the manipulability term of the continuation's self-motion objective.
pub const MANIPULABILITY_WEIGHT: f64 = 0.2;

/// Moves y in the null space of the locked closure (progress held) by gradient ascent on
/// [`objective`]: the clearance and range terms by their analytic gradients (the
/// clearance's from the closest points of the nearest pair), the manipulability by
/// central differences along the null-space basis. Re-projects after every move, and
/// keeps within 0.9 joint steps of `prev`. Always succeeds (a move that does not help is
/// not taken).
fn improve(
    task: &FoldTask,
    step: &Step,
    locks: &[(usize, f64)],
    prev: &[f64],
    y: &mut Vec<f64>,
    opts: &FollowOptions,
    scratch: &mut ProjectScratch,
) -> bool {
    let margin = opts.clearance_margin;
    let c = WithLocks::new(task, locks);
    let (m, n) = (c.codim(), c.ambient_dim());
    let popts = ProjectOptions {
        tolerance: opts.tolerance,
        max_iterations: 30,
        max_step: 0.2,
        ..ProjectOptions::default()
    };
    let mut jc = DMatrix::zeros(m, n);
    let mut jt = DMatrix::zeros(task.codim(), n);
    // The null space of the locked closure at y (it turns little over the few small moves
    // below; each move is projected back anyway).
    c.jacobian(y, &mut jc);
    let eig = (jc.transpose() * &jc).symmetric_eigen();
    let scale = eig.eigenvalues.max().max(1e-300);
    let basis: Vec<DVector<f64>> = (0..n)
        .filter(|&k| eig.eigenvalues[k] <= 1e-10 * scale)
        .map(|k| eig.eigenvectors.column(k).into_owned())
        .collect();
    if basis.is_empty() {
        return true;
    }
    let nr = task.robot().dof();
    let mut g = vec![0.0; n];
    let mut g1 = vec![0.0; n];
    let mut probe = vec![0.0; n];
    let mut grad = DVector::zeros(n);
    let mut f0 = objective(task, step, y, margin, &mut jt, &mut g);
    for _ in 0..3 {
        let h = 1e-3;
        grad.fill(0.0);
        for t in &basis {
            let mut m_at = |sign: f64| {
                for ((p, a), b) in probe.iter_mut().zip(y.iter()).zip(t.iter()) {
                    *p = a + sign * h * b;
                }
                manipulability(task, &probe, &mut jt)
            };
            let dm = (m_at(1.0) - m_at(-1.0)) / (2.0 * h);
            let along =
                t.iter().zip(&g).map(|(a, b)| a * b).sum::<f64>() + MANIPULABILITY_WEIGHT * dm;
            grad.axpy(along, t, 1.0);
        }
        let norm = grad.amax();
        if norm < 1e-9 {
            return true;
        }
        let alpha = (0.2 * opts.max_joint_step) / norm;
        let mut z = y.clone();
        for (zi, gi) in z.iter_mut().zip(grad.iter()) {
            *zi += alpha * gi;
        }
        if !project(&c, &mut z, &popts, scratch).converged() {
            return true;
        }
        let f1 = objective(task, step, &z, margin, &mut jt, &mut g1);
        if f1 <= f0 {
            return true;
        }
        // Stay within one joint step of the previous state: the rest of the self-motion
        // happens over the following increments.
        let jump = super::max_abs_diff(&prev[..nr], &z[..nr]);
        if jump > 0.9 * opts.max_joint_step {
            return true;
        }
        *y = z;
        f0 = f1;
        std::mem::swap(&mut g, &mut g1);
    }
    true
}
