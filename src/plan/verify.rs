//! The independent validity check of a plan (FOLD-TASK.md 4). It trusts nothing the
//! planner computed: closure residuals, ranges, locks, progress, collisions and joint steps
//! are recomputed from the states alone, with the task's own kinematics and collision
//! model, at a resolution finer than the planner's.

use serde::{Deserialize, Serialize};

use super::types::Plan;
use crate::task::{FoldTask, Lock, StepKind};

/// What verify checks against.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct VerifyOptions {
    /// ||F|| at every state of a closed-chain step.
    pub tolerance: f64,
    /// ||F|| anywhere on the straight segment between consecutive states.
    pub segment_tolerance: f64,
    /// Joint-space resolution of segment checks, rad.
    pub resolution: f64,
    /// Largest joint step between consecutive states, rad.
    pub max_joint_step: f64,
}

/// One violation: which state (or the segment from it to the next), what, by how much.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VerifyViolation {
    pub state: usize,
    pub what: String,
    pub detail: String,
    pub amount: f64,
}

/// The verdict and its evidence.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct VerifyReport {
    pub valid: bool,
    pub states: usize,
    pub segment_checks: usize,
    pub max_residual: f64,
    pub max_segment_residual: f64,
    pub max_joint_step: f64,
    pub min_clearance: f64,
    pub options: VerifyOptions,
    pub violations: Vec<VerifyViolation>,
}

fn order(k: StepKind) -> u8 {
    match k {
        StepKind::Approach => 0,
        StepKind::Grasp => 1,
        StepKind::Fold => 2,
        StepKind::Release => 3,
    }
}

/// Into how many parts a straight segment a -> b is cut for its checks: its largest
/// change in any coordinate (robot joints in rad, virtual joints in rad, progress in
/// units of its 0..1 range) over `resolution`, rounded up to an even number of at least
/// 2, so the midpoint is always looked at. Counting the virtual coordinates matters: the joints can barely move while
/// the fold progress, and with it the prescribed pose, runs on (near a rest point of the
/// physics path), and the chord then leaves the manifold between two close joint states.
pub fn segment_points(a: &[f64], b: &[f64], resolution: f64) -> usize {
    let span = super::max_abs_diff(a, b);
    let k = ((span / resolution).ceil() as usize).max(2);
    // Even, so that t = 1/2 is one of the points.
    k + k % 2
}

/// Calls `check(t, z)` at the interior points z = a + t (b - a) of the straight segment
/// a -> b, cut into [`segment_points`] parts (at least `min_parts`), in order, until a
/// check returns false; returns whether every check passed. Verify, the thinning of plans
/// and the continuation all sample segments through this, so they look at the same points.
pub fn segment_interior(
    a: &[f64],
    b: &[f64],
    resolution: f64,
    min_parts: usize,
    mut check: impl FnMut(f64, &[f64]) -> bool,
) -> bool {
    let k = segment_points(a, b, resolution).max(min_parts);
    let mut z = a.to_vec();
    for m in 1..k {
        let t = m as f64 / k as f64;
        for (zi, (p, q)) in z.iter_mut().zip(a.iter().zip(b)) {
            *zi = p + (q - p) * t;
        }
        if !check(t, &z) {
            return false;
        }
    }
    true
}

/// Checks `plan` against `task`.
pub fn verify(task: &FoldTask, plan: &Plan, opts: &VerifyOptions) -> VerifyReport {
    let mut v: Vec<VerifyViolation> = Vec::new();
    let mut add = |state: usize, what: &str, detail: String, amount: f64| {
        v.push(VerifyViolation {
            state,
            what: what.to_string(),
            detail,
            amount,
        })
    };
    let n = task.coordinates().len();
    let nr = task.robot().dof();
    let mut report = VerifyReport {
        valid: false,
        states: plan.states.len(),
        segment_checks: 0,
        max_residual: 0.0,
        max_segment_residual: 0.0,
        max_joint_step: 0.0,
        min_clearance: f64::INFINITY,
        options: opts.clone(),
        violations: vec![],
    };
    if plan.coordinates != task.coordinates() {
        add(
            0,
            "coordinates",
            format!(
                "the plan's coordinates {:?} are not the task's {:?}",
                plan.coordinates,
                task.coordinates()
            ),
            0.0,
        );
        report.violations = v;
        return report;
    }
    if plan.states.is_empty() {
        add(0, "empty", "the plan has no states".into(), 0.0);
        report.violations = v;
        return report;
    }
    for (i, s) in plan.states.iter().enumerate() {
        if s.x.len() != n || s.x.iter().any(|x| !x.is_finite()) {
            add(
                i,
                "state",
                format!("expected {n} finite coordinates, got {} values", s.x.len()),
                0.0,
            );
            report.violations = v;
            return report;
        }
    }
    // Step order and presence.
    for w in plan.states.windows(2).enumerate() {
        let (i, w) = w;
        if order(w[1].step) < order(w[0].step) || order(w[1].step) > order(w[0].step) + 1 {
            add(
                i + 1,
                "step order",
                format!("{} follows {}", w[1].step.name(), w[0].step.name()),
                0.0,
            );
        }
    }
    for kind in [
        StepKind::Approach,
        StepKind::Grasp,
        StepKind::Fold,
        StepKind::Release,
    ] {
        if plan.step_states(kind).next().is_none() {
            add(
                0,
                "missing step",
                format!("the plan has no {} states", kind.name()),
                0.0,
            );
        }
    }
    let v_max = task.robot().velocity_limits();
    let mut prev_last: Option<Vec<f64>> = None;
    for kind in [
        StepKind::Approach,
        StepKind::Grasp,
        StepKind::Fold,
        StepKind::Release,
    ] {
        let step = task.step(kind);
        let idx: Vec<usize> = plan.step_states(kind).map(|(i, _)| i).collect();
        let Some(&first) = idx.first() else { continue };
        let last = *idx.last().unwrap();
        let x0 = &plan.states[first].x;
        // Locks: held values, and inherited values equal to the end of the step before.
        let mut reference = x0.clone();
        for (j, l) in step.locks.iter().enumerate() {
            if let (Lock::Inherited, Some(p)) = (l, &prev_last) {
                reference[j] = p[j];
            }
        }
        let locks = step.lock_values(&reference);
        for &i in &idx {
            let x = &plan.states[i].x;
            for &(j, val) in &locks {
                let d = (x[j] - val).abs();
                if d > 1e-9 {
                    add(
                        i,
                        "lock",
                        format!(
                            "{} = {} in the {} step, held at {val}",
                            task.coordinates()[j],
                            x[j],
                            kind.name()
                        ),
                        d,
                    );
                }
            }
            if let Some((j, val, lo, hi)) = task.range_violation(step, x) {
                add(
                    i,
                    "range",
                    format!(
                        "{} = {val} outside [{lo}, {hi}] in the {} step",
                        task.coordinates()[j],
                        kind.name()
                    ),
                    (val - val.clamp(lo, hi)).abs(),
                );
            }
            if step.closed {
                let r = task.residual(x);
                report.max_residual = report.max_residual.max(r);
                if r > opts.tolerance {
                    add(
                        i,
                        "closure",
                        format!("||F|| = {r:.3e} exceeds {:.1e}", opts.tolerance),
                        r,
                    );
                }
            }
            if !task.collision_free(x) {
                let pairs: Vec<String> = task
                    .colliding_pairs(x)
                    .iter()
                    .map(|(a, b)| format!("{a} <-> {b}"))
                    .collect();
                add(i, "collision", pairs.join(", "), 0.0);
            } else {
                report.min_clearance = report.min_clearance.min(task.clearance(x).distance);
            }
        }
        // Progress: monotone, and the step's end values reached.
        if let Some(p) = step.progress {
            for w in idx.windows(2) {
                let d = plan.states[w[1]].x[p] - plan.states[w[0]].x[p];
                if (step.increasing && d < -1e-12) || (!step.increasing && d > 1e-12) {
                    add(
                        w[1],
                        "progress",
                        format!(
                            "{} moves {} by {d:.3e} in the {} step",
                            task.coordinates()[p],
                            if step.increasing { "back" } else { "forward" },
                            kind.name()
                        ),
                        d.abs(),
                    );
                }
            }
            let (s0, s1) = if step.increasing {
                (0.0, 1.0)
            } else {
                (1.0, 0.0)
            };
            for (i, want, what) in [(first, s0, "starts"), (last, s1, "ends")] {
                let d = (plan.states[i].x[p] - want).abs();
                if d > 1e-9 {
                    add(
                        i,
                        "progress",
                        format!(
                            "the {} step {what} at {} = {}, expected {want}",
                            kind.name(),
                            task.coordinates()[p],
                            plan.states[i].x[p]
                        ),
                        d,
                    );
                }
            }
        }
        prev_last = Some(plan.states[last].x.clone());
    }
    // Segments: joint step, closure along the segment, collision, time and velocity.
    for i in 0..plan.states.len().saturating_sub(1) {
        let (a, b) = (&plan.states[i], &plan.states[i + 1]);
        let jump = super::max_abs_diff(&a.x[..nr], &b.x[..nr]);
        report.max_joint_step = report.max_joint_step.max(jump);
        if jump > opts.max_joint_step + 1e-9 {
            add(
                i,
                "joint step",
                format!(
                    "a joint moves {jump:.4} rad to state {}, more than {}",
                    i + 1,
                    opts.max_joint_step
                ),
                jump,
            );
        }
        let dt = b.t - a.t;
        if dt < 0.0 {
            add(
                i + 1,
                "time",
                format!("time goes back by {:.3e} s", -dt),
                -dt,
            );
        } else {
            for j in 0..nr {
                let speed = (b.x[j] - a.x[j]).abs() / dt.max(1e-300);
                if speed > v_max[j] * (1.0 + 1e-9) && (b.x[j] - a.x[j]).abs() > 1e-12 {
                    add(
                        i,
                        "velocity",
                        format!(
                            "{} moves at {speed:.3} rad/s, limit {}",
                            task.coordinates()[j],
                            v_max[j]
                        ),
                        speed - v_max[j],
                    );
                }
            }
        }
        let closed = task.step(b.step).closed && task.step(a.step).closed;
        segment_interior(&a.x, &b.x, opts.resolution, 2, |t, z| {
            report.segment_checks += 1;
            if closed {
                let r = task.residual(z);
                report.max_segment_residual = report.max_segment_residual.max(r);
                if r > opts.segment_tolerance {
                    add(i, "segment closure", format!("||F|| = {r:.3e} at t = {t:.3} of the segment to state {}, exceeds {:.1e}", i + 1, opts.segment_tolerance), r);
                    return false;
                }
            }
            if !task.collision_free(z) {
                let pairs: Vec<String> = task
                    .colliding_pairs(z)
                    .iter()
                    .map(|(p, q)| format!("{p} <-> {q}"))
                    .collect();
                add(
                    i,
                    "segment collision",
                    format!(
                        "at t = {t:.3} of the segment to state {}: {}",
                        i + 1,
                        pairs.join(", ")
                    ),
                    0.0,
                );
                return false;
            }
            true
        });
    }
    report.valid = v.is_empty();
    report.violations = v;
    report
}
