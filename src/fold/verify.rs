//! The independent validity check of a plan (FOLD-TASK.md 4). It trusts nothing the
//! planner computed: closure residuals, ranges, locks, progress, collisions and joint steps
//! are recomputed from the states alone, with the task's own kinematics and collision
//! model, at a resolution finer than the planner's. Segments are looked at at the points
//! of the one motion rule ([`crate::planner::motion`]).

use std::sync::atomic::{AtomicBool, Ordering};

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::continuation::pair_list;
use super::plan::{Plan, PlanState};
use crate::planner::{max_abs_diff, SegmentWalk};
use crate::task::{FoldTask, Lock, StepKind, TaskScratch};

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
    /// Relative slack of the dynamics checks ([`DYNAMICS_SLACK`]).
    #[serde(default = "default_dynamics_slack")]
    pub dynamics_slack: f64,
}

/// Relative slack of the checks of velocity, acceleration and jerk by finite differences:
/// a difference quotient over a sampled smooth motion is an average over its interval,
/// which differs from the motion's values at the samples (where the timing keeps the
/// limits) by the change of the derivative over the interval; 2 % covers that at the
/// timing's grid and at controller rates of 50 Hz and up.
pub const DYNAMICS_SLACK: f64 = 0.02;

/// The finest segment resolution a caller should ask of verify, rad. The work of the
/// segment checks grows as 1 / resolution: on CloPeMa's towel plan (seed 1, 523 states)
/// verify took 0.09 s at the default 0.005 rad, 0.53-0.61 s at 1e-4 and 1.7 s at 3e-5;
/// on the denim strip's (seed 3, 368 states) 0.04, 0.33-0.36 and 1.1 s; on the denim
/// strip sampled at 5000 Hz (35 989 states) 1.3 s at 1e-4 (release build, 2026-12-17,
/// the 2-core development machine). 1e-4 rad, 50 times finer than the default, keeps a
/// plan's check within about a second; `fold-plan verify --resolution` refuses finer
/// values (issue 14: 1e-12 ran past 60 s).
pub const MIN_RESOLUTION: f64 = 1e-4;

fn default_dynamics_slack() -> f64 {
    DYNAMICS_SLACK
}

/// One violation: which state (or the segment from it to the next), what, by how much.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VerifyViolation {
    /// The state (or the first state of the segment).
    pub state: usize,
    /// The kind of check ("closure", "segment collision", ...).
    pub what: String,
    /// What was found.
    pub detail: String,
    /// By how much the limit is exceeded (0 where there is no amount).
    pub amount: f64,
}

/// The verdict and its evidence.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct VerifyReport {
    /// No violation.
    pub valid: bool,
    /// States checked.
    pub states: usize,
    /// Segment points checked.
    pub segment_checks: usize,
    /// Largest ||F|| at a closed-chain state.
    pub max_residual: f64,
    /// Largest ||F|| inside a closed-chain segment.
    pub max_segment_residual: f64,
    /// Largest joint step between consecutive states, rad.
    pub max_joint_step: f64,
    /// Smallest clearance over the collision-free states, m.
    pub min_clearance: f64,
    /// Largest joint speed by finite differences, as a fraction of the joint's limit.
    #[serde(default)]
    pub max_velocity_ratio: f64,
    /// Largest joint acceleration by finite differences, as a fraction of the joint's
    /// limit (0 where the robot gives none).
    #[serde(default)]
    pub max_acceleration_ratio: f64,
    /// The options checked against.
    pub options: VerifyOptions,
    /// Everything wrong.
    pub violations: Vec<VerifyViolation>,
}

/// States or segments one checker goes through in a row before the report is merged
/// ([`Checker::in_chunks`]).
const CHUNK: usize = 32;

/// A check stopped by its caller.
struct Stopped;

/// The steps in plan order.
const STEPS: [StepKind; 4] = [
    StepKind::Approach,
    StepKind::Grasp,
    StepKind::Fold,
    StepKind::Release,
];

fn order(k: StepKind) -> usize {
    STEPS.iter().position(|s| *s == k).unwrap_or(0)
}

/// The report under construction.
struct Checker<'a> {
    task: &'a FoldTask,
    plan: &'a Plan,
    opts: &'a VerifyOptions,
    report: VerifyReport,
    scratch: TaskScratch,
    walk: SegmentWalk,
}

impl<'a> Checker<'a> {
    /// A checker of `plan` with an empty report.
    fn new(task: &'a FoldTask, plan: &'a Plan, opts: &'a VerifyOptions) -> Self {
        Checker {
            task,
            plan,
            opts,
            report: VerifyReport {
                valid: false,
                states: plan.states.len(),
                segment_checks: 0,
                max_residual: 0.0,
                max_segment_residual: 0.0,
                max_joint_step: 0.0,
                min_clearance: f64::INFINITY,
                max_velocity_ratio: 0.0,
                max_acceleration_ratio: 0.0,
                options: opts.clone(),
                violations: vec![],
            },
            scratch: task.scratch(),
            walk: SegmentWalk::new(task.coordinates().len()),
        }
    }

    /// `each` of `items`, in chunks of [`CHUNK`] on the pool's threads, each chunk by a
    /// checker of its own whose report is then added to this one, in the order of the
    /// items: the report is the one checker's going through them in order (the same
    /// violations in the same order, the same extremes and counts). False if `cancelled`
    /// (looked at before each item) stopped it.
    fn in_chunks(
        &mut self,
        items: &[usize],
        cancelled: &(dyn Fn() -> bool + Sync),
        each: &(dyn Fn(&mut Checker<'a>, usize) + Sync),
    ) -> bool {
        let (task, plan, opts) = (self.task, self.plan, self.opts);
        let parts: Vec<Option<VerifyReport>> = items
            .par_chunks(CHUNK)
            .map(|chunk| {
                let mut c = Checker::new(task, plan, opts);
                for &i in chunk {
                    if cancelled() {
                        return None;
                    }
                    each(&mut c, i);
                }
                Some(c.report)
            })
            .collect();
        for part in parts {
            let Some(part) = part else { return false };
            let r = &mut self.report;
            r.segment_checks += part.segment_checks;
            r.max_residual = r.max_residual.max(part.max_residual);
            r.max_segment_residual = r.max_segment_residual.max(part.max_segment_residual);
            r.max_joint_step = r.max_joint_step.max(part.max_joint_step);
            r.min_clearance = r.min_clearance.min(part.min_clearance);
            r.max_velocity_ratio = r.max_velocity_ratio.max(part.max_velocity_ratio);
            r.max_acceleration_ratio = r.max_acceleration_ratio.max(part.max_acceleration_ratio);
            r.violations.extend(part.violations);
        }
        true
    }

    fn add(&mut self, state: usize, what: &str, detail: String, amount: f64) {
        self.report.violations.push(VerifyViolation {
            state,
            what: what.to_string(),
            detail,
            amount,
        });
    }

    fn name(&self, j: usize) -> &str {
        &self.task.coordinates()[j]
    }

    /// The plan's coordinates are the task's and every state has that many finite values;
    /// false stops the check (nothing else can be read).
    fn shape(&mut self) -> bool {
        let task = self.task;
        if self.plan.coordinates != task.coordinates() {
            let detail = format!(
                "the plan's coordinates {:?} are not the task's {:?}",
                self.plan.coordinates,
                task.coordinates()
            );
            self.add(0, "coordinates", detail, 0.0);
            return false;
        }
        // A consumer maps values to joints by these names: they must be the robot's.
        let joints = task.robot().joint_names();
        if self.plan.robot_joints != joints {
            let detail = format!(
                "the plan's robot joints {:?} are not the robot's {joints:?}",
                self.plan.robot_joints
            );
            self.add(0, "robot joints", detail, 0.0);
            return false;
        }
        if self.plan.states.is_empty() {
            self.add(0, "empty", "the plan has no states".into(), 0.0);
            return false;
        }
        let n = task.coordinates().len();
        for (i, s) in self.plan.states.iter().enumerate() {
            if s.x.len() != n || s.x.iter().any(|x| !x.is_finite()) {
                let detail = format!("expected {n} finite coordinates, got {} values", s.x.len());
                self.add(i, "state", detail, 0.0);
                return false;
            }
        }
        true
    }

    /// Steps in order, each present.
    fn step_order(&mut self) {
        let plan = self.plan;
        for (i, w) in plan.states.windows(2).enumerate() {
            let (a, b) = (order(w[0].step), order(w[1].step));
            if b < a || b > a + 1 {
                let detail = format!("{} follows {}", w[1].step.name(), w[0].step.name());
                self.add(i + 1, "step order", detail, 0.0);
            }
        }
        for kind in STEPS {
            if plan.step_states(kind).next().is_none() {
                let detail = format!("the plan has no {} states", kind.name());
                self.add(0, "missing step", detail, 0.0);
            }
        }
    }

    /// Locks, ranges, closure and collision at every state of `kind`, and its progress;
    /// returns the step's last state (what the next step inherits), if it has states, or
    /// `Err` if `cancelled` stopped it.
    fn step(
        &mut self,
        kind: StepKind,
        prev_last: Option<&[f64]>,
        cancelled: &(dyn Fn() -> bool + Sync),
    ) -> Result<Option<usize>, Stopped> {
        let (task, plan) = (self.task, self.plan);
        let step = task.step(kind);
        let idx: Vec<usize> = plan.step_states(kind).map(|(i, _)| i).collect();
        let (Some(&first), Some(&last)) = (idx.first(), idx.last()) else {
            return Ok(None);
        };
        // Locks: held values, and inherited values equal to the end of the step before.
        let mut reference = plan.states[first].x.clone();
        for (j, l) in step.locks.iter().enumerate() {
            if let (Lock::Inherited, Some(p)) = (l, prev_last) {
                reference[j] = p[j];
            }
        }
        let locks = step.lock_values(&reference);
        if !self.in_chunks(&idx, cancelled, &|c, i| c.state(kind, i, &locks)) {
            return Err(Stopped);
        }
        if let Some(p) = step.progress {
            self.progress(kind, &idx, p, step.increasing);
        }
        Ok(Some(last))
    }

    fn state(&mut self, kind: StepKind, i: usize, locks: &[(usize, f64)]) {
        let task = self.task;
        let step = task.step(kind);
        let x = &self.plan.states[i].x;
        for &(j, val) in locks {
            let d = (x[j] - val).abs();
            if d > 1e-9 {
                let detail = format!(
                    "{} = {} in the {} step, held at {val}",
                    self.name(j),
                    x[j],
                    kind.name()
                );
                self.add(i, "lock", detail, d);
            }
        }
        if let Some((j, val, lo, hi)) = task.range_violation(step, x) {
            let detail = format!(
                "{} = {val} outside [{lo}, {hi}] in the {} step",
                self.name(j),
                kind.name()
            );
            self.add(i, "range", detail, (val - val.clamp(lo, hi)).abs());
        }
        if step.closed {
            let r = task.residual(x, &mut self.scratch);
            self.report.max_residual = self.report.max_residual.max(r);
            if r > self.opts.tolerance {
                let detail = format!("||F|| = {r:.3e} exceeds {:.1e}", self.opts.tolerance);
                self.add(i, "closure", detail, r);
            }
        }
        if task.collision_free(x, &mut self.scratch) {
            let c = task.clearance(x, &mut self.scratch).distance;
            self.report.min_clearance = self.report.min_clearance.min(c);
        } else {
            let pairs = task.colliding_pairs(x, &mut self.scratch);
            self.add(i, "collision", pair_list(&pairs), 0.0);
        }
    }

    /// Progress monotone, and the step's end values reached.
    fn progress(&mut self, kind: StepKind, idx: &[usize], p: usize, increasing: bool) {
        let states = &self.plan.states;
        for w in idx.windows(2) {
            let d = states[w[1]].x[p] - states[w[0]].x[p];
            if (increasing && d < -1e-12) || (!increasing && d > 1e-12) {
                let detail = format!(
                    "{} moves {} by {d:.3e} in the {} step",
                    self.name(p),
                    if increasing { "back" } else { "forward" },
                    kind.name()
                );
                self.add(w[1], "progress", detail, d.abs());
            }
        }
        let (s0, s1) = if increasing { (0.0, 1.0) } else { (1.0, 0.0) };
        let (first, last) = (idx[0], idx[idx.len() - 1]);
        for (i, want, what) in [(first, s0, "starts"), (last, s1, "ends")] {
            let value = states[i].x[p];
            let d = (value - want).abs();
            if d > 1e-9 {
                let detail = format!(
                    "the {} step {what} at {} = {value}, expected {want}",
                    kind.name(),
                    self.name(p)
                );
                self.add(i, "progress", detail, d);
            }
        }
    }

    /// Joint step, time and velocity, closure and collision along the segment i -> i + 1.
    fn segment(&mut self, i: usize, v_max: &[f64]) {
        let (task, opts) = (self.task, self.opts);
        let nr = task.robot().dof();
        let (a, b): (&PlanState, &PlanState) = (&self.plan.states[i], &self.plan.states[i + 1]);
        let jump = max_abs_diff(&a.x[..nr], &b.x[..nr]);
        self.report.max_joint_step = self.report.max_joint_step.max(jump);
        if jump > opts.max_joint_step + 1e-9 {
            let detail = format!(
                "a joint moves {jump:.4} rad to state {}, more than {}",
                i + 1,
                opts.max_joint_step
            );
            self.add(i, "joint step", detail, jump);
        }
        let dt = b.t - a.t;
        if dt < 0.0 || !dt.is_finite() {
            self.add(
                i + 1,
                "time",
                format!("time goes from {} s to {} s", a.t, b.t),
                (-dt).max(0.0),
            );
        } else {
            for (j, &limit) in v_max.iter().enumerate().take(nr) {
                let d = (b.x[j] - a.x[j]).abs();
                if d <= 1e-12 {
                    continue;
                }
                let speed = d / dt.max(1e-300);
                self.report.max_velocity_ratio = self.report.max_velocity_ratio.max(speed / limit);
                if speed > limit * (1.0 + opts.dynamics_slack) {
                    let detail =
                        format!("{} moves at {speed:.3} rad/s, limit {limit}", self.name(j));
                    self.add(i, "velocity", detail, speed - limit);
                }
            }
        }
        // A segment longer than the joint step is not a motion the robot may make, and
        // it is already reported; walking it would cost span / resolution checks, which a
        // hostile file can make unbounded (a 6 rad jump at 1e-4 rad: 60 000 points).
        if jump > opts.max_joint_step + 1e-9 {
            return;
        }
        let closed = task.step(b.step).closed && task.step(a.step).closed;
        let mut found: Option<(&str, String, f64)> = None;
        let (report, scratch) = (&mut self.report, &mut self.scratch);
        self.walk.interior(&a.x, &b.x, opts.resolution, 2, |t, z| {
            report.segment_checks += 1;
            if closed {
                let r = task.residual(z, scratch);
                report.max_segment_residual = report.max_segment_residual.max(r);
                if r > opts.segment_tolerance {
                    found = Some((
                        "segment closure",
                        format!(
                            "||F|| = {r:.3e} at t = {t:.3} of the segment to state {}, exceeds {:.1e}",
                            i + 1,
                            opts.segment_tolerance
                        ),
                        r,
                    ));
                    return false;
                }
            }
            if !task.collision_free(z, scratch) {
                found = Some((
                    "segment collision",
                    format!(
                        "at t = {t:.3} of the segment to state {}: {}",
                        i + 1,
                        pair_list(&task.colliding_pairs(z, scratch))
                    ),
                    0.0,
                ));
                return false;
            }
            true
        });
        if let Some((what, detail, amount)) = found {
            self.add(i, what, detail, amount);
        }
    }

    /// Accelerations and jerks by finite differences of the positions and times (where the
    /// robot gives limits), and the stated velocities and accelerations: within the limits,
    /// and the velocities consistent with the positions. States at the same instant (a
    /// step's last state and the next step's first) are one sample.
    fn dynamics(&mut self, v_max: &[f64]) {
        let (task, plan, opts) = (self.task, self.plan, self.opts);
        let nr = task.robot().dof();
        let a_max = task.robot().acceleration_limits();
        let j_max = task.robot().jerk_limits();
        let slack = 1.0 + opts.dynamics_slack;
        let states = &plan.states;
        // One index per distinct instant (the last state at that instant).
        let mut idx: Vec<usize> = Vec::with_capacity(states.len());
        for (i, s) in states.iter().enumerate() {
            match idx.last() {
                Some(&p) if s.t == states[p].t => *idx.last_mut().expect("not empty") = i,
                _ => idx.push(i),
            }
        }
        // Velocity on each interval between distinct instants.
        let vel = |w: &[usize], j: usize| {
            (states[w[1]].x[j] - states[w[0]].x[j]) / (states[w[1]].t - states[w[0]].t)
        };
        let mut acc: Vec<Vec<f64>> = Vec::new();
        for w in idx.windows(3) {
            let (t0, t1, t2) = (states[w[0]].t, states[w[1]].t, states[w[2]].t);
            let row: Vec<f64> = (0..nr)
                .map(|j| 2.0 * (vel(&w[1..], j) - vel(&w[..2], j)) / (t2 - t0))
                .collect();
            for (j, &a) in row.iter().enumerate() {
                if let Some(limit) = a_max[j] {
                    self.report.max_acceleration_ratio =
                        self.report.max_acceleration_ratio.max(a.abs() / limit);
                    if a.abs() > limit * slack {
                        let detail = format!(
                            "{} accelerates at {:.3} rad/s^2 at t = {t1:.3} s, limit {limit}",
                            self.name(j),
                            a.abs()
                        );
                        self.add(w[1], "acceleration", detail, a.abs() - limit);
                    }
                }
            }
            acc.push(row);
        }
        // Jerk between the accelerations of consecutive instants.
        for (k, w) in acc.windows(2).enumerate() {
            let (ta, tb) = (states[idx[k + 1]].t, states[idx[k + 2]].t);
            for j in 0..nr {
                if let Some(limit) = j_max[j] {
                    let jerk = (w[1][j] - w[0][j]) / (tb - ta);
                    if jerk.abs() > limit * slack {
                        let detail = format!(
                            "{} has a jerk of {:.3} rad/s^3 at t = {tb:.3} s, limit {limit}",
                            self.name(j),
                            jerk.abs()
                        );
                        self.add(idx[k + 2], "jerk", detail, jerk.abs() - limit);
                    }
                }
            }
        }
        // The stated velocities and accelerations, where the plan states them.
        if states.iter().all(|s| s.v.is_empty() && s.a.is_empty()) {
            return;
        }
        for (p, &i) in idx.iter().enumerate() {
            let s = &states[i];
            if s.v.len() != nr || s.a.len() != nr || s.v.iter().chain(&s.a).any(|v| !v.is_finite())
            {
                let detail = format!("expected {nr} finite velocities and accelerations");
                self.add(i, "stated dynamics", detail, 0.0);
                continue;
            }
            // The difference quotients on both sides, weighted to second order.
            let before = (p > 0).then(|| (idx[p - 1], i));
            let after = (p + 1 < idx.len()).then(|| (i, idx[p + 1]));
            for j in 0..nr {
                let lim_a = a_max[j].unwrap_or(f64::INFINITY);
                if s.v[j].abs() > v_max[j] * slack {
                    let detail = format!(
                        "{} is stated to move at {:.3} rad/s, limit {}",
                        self.name(j),
                        s.v[j],
                        v_max[j]
                    );
                    self.add(i, "stated velocity", detail, s.v[j].abs() - v_max[j]);
                }
                if s.a[j].abs() > lim_a * slack {
                    let detail = format!(
                        "{} is stated to accelerate at {:.3} rad/s^2, limit {lim_a}",
                        self.name(j),
                        s.a[j]
                    );
                    self.add(i, "stated acceleration", detail, s.a[j].abs() - lim_a);
                }
                let q = |a: usize, b: usize| {
                    (states[b].x[j] - states[a].x[j]) / (states[b].t - states[a].t)
                };
                let (fd, dt) = match (before, after) {
                    (Some((a, b)), Some((c, d))) => {
                        let (h1, h2) = (states[b].t - states[a].t, states[d].t - states[c].t);
                        let (v1, v2) = (q(a, b), q(c, d));
                        ((h2 * v1 + h1 * v2) / (h1 + h2), h1.max(h2))
                    }
                    (Some((a, b)), None) | (None, Some((a, b))) => {
                        (q(a, b), states[b].t - states[a].t)
                    }
                    (None, None) => continue,
                };
                // The velocity changes by up to a_max dt over an interval. Without an
                // acceleration limit it may jump (a step that starts from rest starts at
                // speed), and no velocity is implied by the positions.
                if !lim_a.is_finite() {
                    continue;
                }
                let scale = lim_a * dt;
                let tol = opts.dynamics_slack * v_max[j] + scale;
                if (s.v[j] - fd).abs() > tol {
                    let detail = format!(
                        "{} is stated to move at {:.4} rad/s where its positions give {fd:.4} rad/s (tolerance {tol:.2e})",
                        self.name(j),
                        s.v[j]
                    );
                    self.add(i, "stated velocity", detail, (s.v[j] - fd).abs());
                }
            }
        }
    }
}

/// Checks `plan` against `task`: the shape of the plan (its coordinates the task's, its
/// robot joints the robot's), the order of its steps, every state (locks, ranges,
/// closure, collision, progress) and every segment (joint step, time and velocity, closure
/// and collision at the points of the one motion rule; a segment over the joint step is
/// reported and not walked).
pub fn verify(task: &FoldTask, plan: &Plan, opts: &VerifyOptions) -> VerifyReport {
    check(task, plan, opts, &|| false).0
}

/// [`verify()`] that stops when `cancel` is set (looked at before each state and
/// before each segment, so within milliseconds), for a command a user can interrupt:
/// `None` when it was stopped, since a partial report is no verdict.
pub fn verify_cancellable(
    task: &FoldTask,
    plan: &Plan,
    opts: &VerifyOptions,
    cancel: Option<&AtomicBool>,
) -> Option<VerifyReport> {
    verify_until(task, plan, opts, &|| {
        cancel.is_some_and(|c| c.load(Ordering::Relaxed))
    })
}

/// [`verify()`] that stops once `stop` says so (looked at as by [`verify_cancellable`]):
/// `None` when it was stopped.
pub fn verify_until(
    task: &FoldTask,
    plan: &Plan,
    opts: &VerifyOptions,
    stop: &(dyn Fn() -> bool + Sync),
) -> Option<VerifyReport> {
    let (report, stopped) = check(task, plan, opts, stop);
    (!stopped).then_some(report)
}

/// The check of [`verify()`]; true beside the report when `cancelled` stopped it.
fn check(
    task: &FoldTask,
    plan: &Plan,
    opts: &VerifyOptions,
    cancelled: &(dyn Fn() -> bool + Sync),
) -> (VerifyReport, bool) {
    let mut c = Checker::new(task, plan, opts);
    if c.shape() {
        c.step_order();
        let mut prev_last: Option<usize> = None;
        for kind in STEPS {
            if cancelled() {
                return (c.report, true);
            }
            let prev = prev_last.map(|i| plan.states[i].x.as_slice());
            match c.step(kind, prev, cancelled) {
                Ok(Some(last)) => prev_last = Some(last),
                Ok(None) => {}
                Err(Stopped) => return (c.report, true),
            }
        }
        let v_max = task.robot().velocity_limits();
        let segments: Vec<usize> = (0..plan.states.len().saturating_sub(1)).collect();
        if !c.in_chunks(&segments, cancelled, &|c, i| c.segment(i, &v_max)) {
            return (c.report, true);
        }
        c.dynamics(&v_max);
    }
    c.report.valid = c.report.violations.is_empty();
    (c.report, false)
}
