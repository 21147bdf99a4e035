//! Following a closed-chain step along its progress coordinate: continuation on the
//! manifold. Each increment moves the progress coordinate by h and projects the previous
//! state (Newton, minimum-norm steps weighted so the redundant coordinates change as
//! little as possible) with the step's locks and the new progress held; the increment
//! adapts h to keep the joint step, the interpolation error and the collision checks
//! within bounds. Between increments the self-motion ([`super::self_motion`]) moves the
//! state at constant progress away from collisions, singularities and range ends.

use std::fmt;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use crate::manifold::{
    project_centred, project_weighted, BoundedOptions, Constraint, ProjectOptions, ProjectScratch,
    ProjectStop, WithLocks,
};
use crate::planner::{max_abs_diff, Deadline, SegmentWalk};
use crate::task::{FoldTask, Step, TaskScratch};

use super::self_motion::improve;

/// Weight of the virtual coordinates in the continuation's minimum-norm steps (joints 1):
/// relaxations cost more to move than joints, so the continuation uses them where the
/// joints cannot follow. Set in the first tranche; no measurement of it was recorded.
pub const VIRTUAL_WEIGHT: f64 = 0.02;

/// Iteration limit of the weighted Newton projection of each increment.
pub const PROJECT_ITERATIONS: usize = 30;

/// Largest Newton step of the increments' projections (|dx|).
pub const PROJECT_MAX_STEP: f64 = 0.2;

/// Iteration limit of the null-space pull back into range.
pub const PULL_BACK_ITERATIONS: usize = 60;

/// Largest step of the null-space pull back into range.
pub const PULL_BACK_MAX_STEP: f64 = 0.05;

/// Factor by which an accepted increment grows the next one.
pub const STEP_GROWTH: f64 = 1.5;

/// Largest progress increment (progress runs 0..1, so at least 20 increments a step).
pub const MAX_PROGRESS_STEP: f64 = 0.05;

/// Share of the joint step ([`FollowOptions::max_joint_step`]) the next increment is sized
/// for, from the joint motion per progress of the last accepted one.
pub const JOINT_STEP_SHARE: f64 = 0.8;

/// Default first progress increment ([`FollowOptions::initial_step`]).
pub const INITIAL_PROGRESS_STEP: f64 = 0.02;

/// Default smallest progress increment before the continuation gives up
/// ([`FollowOptions::min_step`]).
pub const MIN_PROGRESS_STEP: f64 = 1e-4;

/// Default clearance the continuation keeps, m ([`FollowOptions::clearance_margin`]):
/// 0.10 m, raised from 0.05 m in the first tranche because the usual failure of a
/// backward attempt was arm-arm contact near p = 0.05, which the wider margin moves the
/// arms away from in time (docs/benchmarks.md, the main job).
pub const CLEARANCE_MARGIN: f64 = 0.10;

/// Share of the segment tolerance the continuation allows on its own segments: verify
/// samples the segments at other points, where ||F|| may be a little higher.
pub const SEGMENT_SAFETY: f64 = 0.9;

/// Smallest number of parts the continuation cuts a segment into for its chord check, so
/// that a short segment is sampled at more points than its midpoint (verify samples at
/// other points, where ||F|| may be a little higher; [`SEGMENT_SAFETY`] is the margin for
/// that). The value is the first tranche's; no measurement of it was recorded.
pub const CHORD_MIN_PARTS: usize = 5;

/// The chord is checked at this fraction of the collision check resolution: verify's
/// resolution ([`super::options::VERIFY_RESOLUTION_FACTOR`]), so the continuation looks at
/// the chord where verify will.
pub const CHORD_RESOLUTION_FACTOR: f64 = super::options::VERIFY_RESOLUTION_FACTOR;

/// Settings of [`follow`].
#[derive(Debug, Clone)]
pub struct FollowOptions {
    /// Closure tolerance at each state.
    pub tolerance: f64,
    /// Largest joint step between consecutive states, rad.
    pub max_joint_step: f64,
    /// Largest ||F|| on the straight segment between consecutive states.
    pub segment_tolerance: f64,
    /// Joint-space resolution of segment collision checks, rad.
    pub check_resolution: f64,
    /// First progress increment.
    pub initial_step: f64,
    /// Smallest progress increment: below it the continuation stops.
    pub min_step: f64,
    /// Clearance the continuation tries to keep, m: below it the state is moved in the
    /// self-motion of the chain (progress held) to increase clearance and stay off limits.
    pub clearance_margin: f64,
    /// When to give up (the time limit of the search this continuation is part of).
    pub deadline: Deadline,
    /// Set by another thread when this continuation is no longer needed (the search's
    /// fold followed ahead for the next attempt, once the current one has its fold); the
    /// continuation then stops with [`StepRefusal::Cancelled`].
    pub cancel: Option<Arc<AtomicBool>>,
}

/// The continuation's scratch: its projections' and the task's.
pub struct FollowScratch {
    /// Buffers of the increments' projections.
    pub project: ProjectScratch,
    /// The task's queries.
    pub task: TaskScratch,
    /// The task's queries of the self-motion's manipulability gradient, taken beside the
    /// clearance's (on the other thread, where it is free).
    pub helper: TaskScratch,
}

/// An increment of the continuation up to its checks: the progress value it goes to, the
/// state it reached (projected, moved in the self-motion, pulled back into range, the
/// locks set exactly), the joint motion the increment itself needed (before the
/// self-motion), and why it was refused if it was before the checks.
struct Proposal {
    next: f64,
    y: Vec<f64>,
    followed: f64,
    refusal: Option<StepRefusal>,
}

/// What every increment of one continuation shares.
struct Increments<'a> {
    task: &'a FoldTask,
    step: &'a Step,
    /// The coordinate followed, the value it goes to, and the direction (+1 or -1).
    i: usize,
    end: f64,
    dir: f64,
    /// The locks held (without the followed coordinate).
    base: Vec<(usize, f64)>,
    weights: Vec<f64>,
    wopts: ProjectOptions,
    copts: BoundedOptions,
    opts: &'a FollowOptions,
}

impl Increments<'_> {
    /// The increment of `h` from `x` up to its checks ([`Proposal`]).
    fn propose(
        &self,
        x: &[f64],
        h: f64,
        scratch: &mut FollowScratch,
        stop: &AtomicBool,
    ) -> Proposal {
        let (task, step, i, opts) = (self.task, self.step, self.i, self.opts);
        let nr = task.robot().dof();
        let next = if (self.end - x[i]) * self.dir <= h {
            self.end
        } else {
            x[i] + self.dir * h
        };
        if stop.load(Ordering::Relaxed) {
            // Not wanted (the increment before it was refused; one thread runs the check
            // first): never used.
            return Proposal {
                next,
                y: x.to_vec(),
                followed: 0.0,
                refusal: Some(StepRefusal::Cancelled),
            };
        }
        let mut locks = self.base.clone();
        locks.push((i, next));
        let c = WithLocks::new(task, &locks);
        let mut y = x.to_vec();
        y[i] = next;
        let out = project_weighted(&c, &mut y, &self.weights, &self.wopts, &mut scratch.project);
        let mut refusal = (!out.converged()).then_some(StepRefusal::NoProjection(out.reason));
        // The joint motion the increment itself needs (before the self-motion, which keeps
        // within SELF_MOTION_REACH joint steps of x on its own).
        let followed = max_abs_diff(&x[..nr], &y[..nr]);
        if refusal.is_none() && opts.clearance_margin > 0.0 {
            improve(task, step, &locks, x, &mut y, opts, scratch, stop);
        }
        if stop.load(Ordering::Relaxed) {
            // Not wanted any more: whatever it holds is never used.
            refusal = Some(StepRefusal::Cancelled);
        }
        if refusal.is_none() {
            if let Some(why) = range_refusal(task, step, &y, cannot_pull_back) {
                // Out of range: pull back inside through the null space.
                let (mut lo, mut hi) = (step.lower.clone(), step.upper.clone());
                for &(j, v) in &locks {
                    lo[j] = v;
                    hi[j] = v;
                }
                if !project_centred(&c, &mut y, &lo, &hi, &self.copts).converged() {
                    refusal = Some(why);
                }
            }
        }
        if refusal.is_none() {
            // Locked values exactly (Newton leaves them within rounding, e.g. -1e-21).
            for &(j, v) in &locks {
                y[j] = v;
            }
        }
        Proposal {
            next,
            y,
            followed,
            refusal,
        }
    }

    /// The increment after `p` from `x` with `h`, if `p` is accepted: grown by
    /// [`STEP_GROWTH`] up to [`MAX_PROGRESS_STEP`], and kept within [`JOINT_STEP_SHARE`]
    /// of the joint step at the rate of joint motion per progress `p` needed.
    fn grown(&self, x: &[f64], h: f64, p: &Proposal) -> f64 {
        let moved = (p.next - x[self.i]).abs();
        let mut h = (h * STEP_GROWTH).min(MAX_PROGRESS_STEP);
        if p.followed > 0.0 {
            // At the rate of joint motion per progress just seen, an increment of h would
            // need followed * h / moved; keep it within a share of the joint step instead
            // of finding out by a refusal.
            let fits = JOINT_STEP_SHARE * self.opts.max_joint_step * moved / p.followed;
            h = h.min(fits.max(self.opts.min_step));
        }
        h
    }

    /// Whether the continuation has reached its end at `x`.
    fn done(&self, x: &[f64]) -> bool {
        (self.end - x[self.i]) * self.dir <= 1e-12
    }
}

/// Why the smallest increment was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum StepRefusal {
    /// The step has no progress coordinate to follow.
    NoProgress,
    /// Newton did not reach the manifold at the new progress.
    NoProjection(ProjectStop),
    /// A coordinate left the step's range and the null-space pull could not bring it
    /// back.
    CannotPullBack {
        /// Coordinate name.
        coordinate: String,
        /// Its value.
        value: f64,
        /// The step's range.
        lower: f64,
        /// The step's range.
        upper: f64,
    },
    /// A coordinate outside the step's range.
    OutOfRange {
        /// Coordinate name.
        coordinate: String,
        /// Its value.
        value: f64,
        /// The step's range.
        lower: f64,
        /// The step's range.
        upper: f64,
    },
    /// A joint moves more than the joint step.
    JointStep {
        /// The largest joint change, rad.
        step: f64,
        /// The limit, rad.
        limit: f64,
    },
    /// The straight segment leaves the manifold by more than allowed.
    ChordError {
        /// Largest ||F|| on the segment.
        error: f64,
        /// The limit.
        limit: f64,
    },
    /// A collision at the new state or on the segment to it.
    Collision {
        /// The colliding pairs, by name.
        pairs: Vec<(String, String)>,
    },
    /// The search's time limit passed ([`FollowOptions::deadline`]).
    TimeLimit,
    /// The search no longer needed this continuation ([`FollowOptions::cancel`]).
    Cancelled,
}

/// "a <-> b, c <-> d".
pub fn pair_list(pairs: &[(String, String)]) -> String {
    let names: Vec<String> = pairs.iter().map(|(p, q)| format!("{p} <-> {q}")).collect();
    names.join(", ")
}

impl fmt::Display for StepRefusal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StepRefusal::NoProgress => f.write_str("the step has no progress coordinate"),
            StepRefusal::NoProjection(stop) => write!(
                f,
                "no projection onto the manifold at this progress ({stop:?})"
            ),
            StepRefusal::CannotPullBack {
                coordinate,
                value,
                lower,
                upper,
            } => write!(
                f,
                "{coordinate} = {value:.4} leaves [{lower:.4}, {upper:.4}] and cannot be pulled back"
            ),
            StepRefusal::OutOfRange {
                coordinate,
                value,
                lower,
                upper,
            } => write!(f, "{coordinate} = {value:.4} outside [{lower:.4}, {upper:.4}]"),
            StepRefusal::JointStep { step, limit } => {
                write!(f, "joint step {step:.4} rad exceeds {limit}")
            }
            StepRefusal::ChordError { error, limit } => {
                write!(f, "interpolation error {error:.2e} exceeds {limit:.1e}")
            }
            StepRefusal::Collision { pairs } => write!(f, "collision {}", pair_list(pairs)),
            StepRefusal::TimeLimit => f.write_str("the time limit was reached"),
            StepRefusal::Cancelled => f.write_str("the search no longer needed it"),
        }
    }
}

/// Why following stopped short.
#[derive(Debug, Clone, PartialEq)]
pub struct FollowFailure {
    /// Value of the followed coordinate reached.
    pub progress: f64,
    /// What blocked the next increment.
    pub reason: StepRefusal,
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
            reason: StepRefusal::NoProgress,
        });
    };
    let end = if step.increasing { 1.0 } else { 0.0 };
    follow_coordinate(task, step, start, i, end, &[], opts)
}

/// The first coordinate of `x` outside the ranges of `step`, as a refusal built by `make`.
fn range_refusal(
    task: &FoldTask,
    step: &Step,
    x: &[f64],
    make: fn(String, f64, f64, f64) -> StepRefusal,
) -> Option<StepRefusal> {
    task.range_violation(step, x)
        .map(|(j, v, lo, hi)| make(task.coordinates()[j].clone(), v, lo, hi))
}

fn cannot_pull_back(coordinate: String, value: f64, lower: f64, upper: f64) -> StepRefusal {
    StepRefusal::CannotPullBack {
        coordinate,
        value,
        lower,
        upper,
    }
}

fn out_of_range(coordinate: String, value: f64, lower: f64, upper: f64) -> StepRefusal {
    StepRefusal::OutOfRange {
        coordinate,
        value,
        lower,
        upper,
    }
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
    let mut counts = FollowCounts::default();
    follow_counted(task, step, start, i, end, extra_locks, opts, &mut counts)
}

/// How many increments a continuation took and refused, by reason.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct FollowCounts {
    /// Increments taken (the states after the start).
    pub accepted: usize,
    /// Increments refused for the joint step.
    pub joint_step: usize,
    /// Increments refused for the chord error.
    pub chord_error: usize,
    /// Increments refused for any other reason (projection, range, collision).
    pub other: usize,
}

/// [`follow_coordinate`], adding to `counts` the increments it takes and refuses.
#[allow(clippy::too_many_arguments)]
pub fn follow_counted(
    task: &FoldTask,
    step: &Step,
    start: &[f64],
    i: usize,
    end: f64,
    extra_locks: &[(usize, f64)],
    opts: &FollowOptions,
    counts: &mut FollowCounts,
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
        max_iterations: PULL_BACK_ITERATIONS,
        max_step: PULL_BACK_MAX_STEP,
    };
    let weights: Vec<f64> = (0..start.len())
        .map(|j| if j < nr { 1.0 } else { VIRTUAL_WEIGHT })
        .collect();
    let wopts = ProjectOptions {
        tolerance: opts.tolerance,
        max_iterations: PROJECT_ITERATIONS,
        max_step: PROJECT_MAX_STEP,
        ..ProjectOptions::default()
    };
    let chord_limit = SEGMENT_SAFETY * opts.segment_tolerance;
    // Every increment holds the same locks (the step's, and the followed coordinate), so
    // one scratch serves the whole continuation.
    base.retain(|(j, _)| *j != i);
    let mut scratch = FollowScratch {
        project: ProjectScratch::new(task.ambient_dim(), task.codim() + base.len() + 1),
        task: task.scratch(),
        helper: task.scratch(),
    };
    // The checks' own buffers: they run beside the next increment.
    let mut checks = (task.scratch(), SegmentWalk::new(task.ambient_dim()));
    let inc = Increments {
        task,
        step,
        i,
        end,
        dir,
        base,
        weights,
        wopts,
        copts,
        opts,
    };
    let cancelled = || {
        opts.cancel
            .as_ref()
            .is_some_and(|c| c.load(Ordering::Relaxed))
    };
    // The next increment from the last state taken, proposed while that state's checks ran
    // (on the other thread where it is free): each increment is proposed from the state
    // and step the one before leaves if it is accepted, and dropped if it is refused, so
    // the states are those of one increment at a time.
    let mut ahead: Option<Proposal> = None;
    while !inc.done(&x) {
        if opts.deadline.passed() {
            return Err(FollowFailure {
                progress: x[i],
                reason: StepRefusal::TimeLimit,
            });
        }
        if cancelled() {
            return Err(FollowFailure {
                progress: x[i],
                reason: StepRefusal::Cancelled,
            });
        }
        let p = match ahead.take() {
            Some(p) => p,
            None => inc.propose(&x, h, &mut scratch, &AtomicBool::new(false)),
        };
        let grown = inc.grown(&x, h, &p);
        let refusal = match p.refusal {
            Some(why) => Some(why),
            None => {
                let (s, w) = (&mut checks.0, &mut checks.1);
                // A refusal stops the next increment at its next stage.
                let refused = AtomicBool::new(false);
                let (refusal, next) = rayon::join(
                    || {
                        let r = check_increment(task, step, &x, &p.y, opts, nr, chord_limit, s, w);
                        refused.store(r.is_some(), Ordering::Relaxed);
                        r
                    },
                    || {
                        (!inc.done(&p.y) && !opts.deadline.passed() && !cancelled())
                            .then(|| inc.propose(&p.y, grown, &mut scratch, &refused))
                    },
                );
                if refusal.is_none() {
                    ahead = next;
                }
                refusal
            }
        };
        match refusal {
            None => {
                counts.accepted += 1;
                path.push(p.y.clone());
                x = p.y;
                h = grown;
            }
            Some(reason) => {
                match reason {
                    StepRefusal::JointStep { .. } => counts.joint_step += 1,
                    StepRefusal::ChordError { .. } => counts.chord_error += 1,
                    _ => counts.other += 1,
                }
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

/// The checks of one increment x -> y, in order: range, joint step, chord error, then
/// collision at y and at the interior points of the segment.
#[allow(clippy::too_many_arguments)]
fn check_increment(
    task: &FoldTask,
    step: &Step,
    x: &[f64],
    y: &[f64],
    opts: &FollowOptions,
    nr: usize,
    chord_limit: f64,
    s: &mut TaskScratch,
    w: &mut SegmentWalk,
) -> Option<StepRefusal> {
    if let Some(why) = range_refusal(task, step, y, out_of_range) {
        return Some(why);
    }
    let jump = max_abs_diff(&x[..nr], &y[..nr]);
    if jump > opts.max_joint_step {
        return Some(StepRefusal::JointStep {
            step: jump,
            limit: opts.max_joint_step,
        });
    }
    let error = segment_residual(
        task,
        x,
        y,
        opts.check_resolution * CHORD_RESOLUTION_FACTOR,
        s,
        w,
    );
    if error > chord_limit {
        return Some(StepRefusal::ChordError {
            error,
            limit: chord_limit,
        });
    }
    if !task.collision_free(y, s) {
        return Some(StepRefusal::Collision {
            pairs: task.colliding_pairs(y, s),
        });
    }
    segment_collision(task, x, y, opts.check_resolution, s, w)
        .map(|pairs| StepRefusal::Collision { pairs })
}

/// The largest ||F|| on the straight segment a -> b at the points of the one motion rule
/// ([`crate::planner::motion`]) at `resolution`, in at least [`CHORD_MIN_PARTS`] parts.
pub fn segment_residual(
    task: &FoldTask,
    a: &[f64],
    b: &[f64],
    resolution: f64,
    s: &mut TaskScratch,
    w: &mut SegmentWalk,
) -> f64 {
    let mut worst = 0.0f64;
    w.interior(a, b, resolution, CHORD_MIN_PARTS, |_, z| {
        worst = worst.max(task.residual(z, s));
        true
    });
    worst
}

/// The first collision at the interior points of the straight segment a -> b (the one
/// motion rule at `resolution`), as the colliding pairs.
pub fn segment_collision(
    task: &FoldTask,
    a: &[f64],
    b: &[f64],
    resolution: f64,
    s: &mut TaskScratch,
    w: &mut SegmentWalk,
) -> Option<Vec<(String, String)>> {
    let mut hit = None;
    w.interior(a, b, resolution, 2, |_, z| {
        if task.collision_free(z, s) {
            return true;
        }
        hit = Some(task.colliding_pairs(z, s));
        false
    });
    hit
}
