//! Following a closed-chain step along its progress coordinate: continuation on the
//! manifold. Each step moves the progress coordinate by h and projects the previous state
//! (Newton, minimum-norm steps, so the redundant coordinates change as little as
//! possible) with the step's locks and the new progress held; the step adapts h to keep
//! the joint step, the interpolation error and the collision checks within bounds.

use crate::manifold::{
    project, project_centred, project_weighted, BoundedOptions, Constraint, ProjectOptions,
    ProjectScratch, WithLocks,
};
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
            let mut held = locks.clone();
            held.retain(|(j, _)| *j != i);
            held.push((i, next));
            ok = improve(task, step, &held, &x, &mut y, opts);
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
            let jump = x[..nr]
                .iter()
                .zip(&y[..nr])
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            if jump > opts.max_joint_step {
                Some(format!(
                    "joint step {jump:.4} rad exceeds {}",
                    opts.max_joint_step
                ))
            } else {
                let mid: Vec<f64> = x.iter().zip(&y).map(|(a, b)| 0.5 * (a + b)).collect();
                let dev = task.residual(&mid);
                if dev > opts.segment_tolerance {
                    Some(format!(
                        "interpolation error {dev:.2e} exceeds {:.1e}",
                        opts.segment_tolerance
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

/// The first collision on the straight segment a -> b at the resolution, if any.
pub fn segment_collision(task: &FoldTask, a: &[f64], b: &[f64], resolution: f64) -> Option<String> {
    let nr = task.robot().dof();
    let span = a[..nr]
        .iter()
        .zip(&b[..nr])
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max);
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
fn objective(task: &FoldTask, step: &Step, x: &[f64], margin: f64) -> f64 {
    use nalgebra::DMatrix;
    let c = task.clearance(x).distance.min(margin) / margin;
    let mut pen = 0.0;
    for (j, v) in x.iter().enumerate() {
        let (lo, hi) = (step.lower[j], step.upper[j]);
        if lo.is_finite() && hi.is_finite() && hi > lo {
            let u = (2.0 * (v - lo) / (hi - lo) - 1.0).abs();
            if u > 0.8 {
                pen += ((u - 0.8) / 0.2).powi(2);
            }
        }
    }
    let nr = task.robot().dof();
    let m = task.codim();
    let mut j = DMatrix::zeros(m, x.len());
    task.jacobian(x, &mut j);
    let jr = j.columns(0, nr);
    let manip = match (jr * jr.transpose()).cholesky() {
        Some(ch) => ch.l().diagonal().iter().map(|d| d.ln()).sum::<f64>() / m as f64,
        None => -10.0,
    };
    c + MANIPULABILITY_WEIGHT * manip - 0.5 * pen
}

/// Weight of the manipulability term of the continuation's self-motion objective.
pub const MANIPULABILITY_WEIGHT: f64 = 0.2;

/// Moves y in the null space of the locked closure (progress held) by finite-difference
/// gradient ascent on [`objective`] while the clearance is below the margin; re-projects
/// after every move, and keeps within 0.9 joint steps of `prev`. Always succeeds (a move
/// that does not help is not taken).
fn improve(
    task: &FoldTask,
    step: &Step,
    locks: &[(usize, f64)],
    prev: &[f64],
    y: &mut Vec<f64>,
    opts: &FollowOptions,
) -> bool {
    use nalgebra::DMatrix;
    let margin = opts.clearance_margin;
    let c = WithLocks::new(task, locks);
    let (m, n) = (c.codim(), c.ambient_dim());
    let popts = ProjectOptions {
        tolerance: opts.tolerance,
        max_iterations: 30,
        max_step: 0.2,
        ..ProjectOptions::default()
    };
    let mut scratch = ProjectScratch::for_constraint(&c);
    let mut j = DMatrix::zeros(m, n);
    for _ in 0..3 {
        let f0 = objective(task, step, y, margin);
        c.jacobian(y, &mut j);
        let jtj = j.transpose() * &j;
        let eig = jtj.symmetric_eigen();
        let scale = eig.eigenvalues.max().max(1e-300);
        let h = 1e-3;
        let mut grad = nalgebra::DVector::zeros(n);
        let mut any = false;
        for k in 0..n {
            if eig.eigenvalues[k] > 1e-10 * scale {
                continue;
            }
            let t = eig.eigenvectors.column(k);
            let plus: Vec<f64> = y.iter().zip(t.iter()).map(|(a, b)| a + h * b).collect();
            let minus: Vec<f64> = y.iter().zip(t.iter()).map(|(a, b)| a - h * b).collect();
            let g = (objective(task, step, &plus, margin) - objective(task, step, &minus, margin))
                / (2.0 * h);
            grad += t * g;
            any = true;
        }
        let norm = grad.amax();
        if !any || norm < 1e-9 {
            return true;
        }
        let alpha = (0.2 * opts.max_joint_step) / norm;
        let mut z = y.clone();
        for (zi, g) in z.iter_mut().zip(grad.iter()) {
            *zi += alpha * g;
        }
        if !project(&c, &mut z, &popts, &mut scratch).converged() {
            return true;
        }
        if objective(task, step, &z, margin) <= f0 {
            return true;
        }
        // Stay within one joint step of the previous state: the rest of the self-motion
        // happens over the following increments.
        let nr = task.robot().dof();
        let jump = prev[..nr]
            .iter()
            .zip(&z[..nr])
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        if jump > 0.9 * opts.max_joint_step {
            return true;
        }
        *y = z;
    }
    true
}
