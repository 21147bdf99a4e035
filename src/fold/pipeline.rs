//! The whole fold: approach, grasp, fold, release, planned, time-stamped and verified.
//!
//! The closed-chain steps are planned by continuation along their progress coordinate
//! ([`super::continuation`]) from seeded start states of the grasp and, backwards, from
//! seeded states at the end of the fold; the approach is a free-space motion from the
//! home configuration. An attempt whose chain cannot be followed through is dropped and
//! the next tried, until one plan passes [`super::verify()`] or the budget is spent.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};
use std::time::Instant;

use super::approach::free_motion;
use super::continuation::{follow, follow_coordinate, FollowFailure};
use super::failure::{
    AttemptFailure, BudgetStop, Direction, FoldFailure, FoldPlanFailure, FoldPlanStats, FollowPart,
};
use super::fold_step::fold_on_manifold;
use super::options::{FoldMethod, FoldPlanOptions, END_SEED_STRIDE, START_SEED_STRIDE};
use super::plan::Plan;
use super::shorten::{shorten_step, ShortenOptions};
use super::trajectory::{timed_plan, StepStates};
use super::verify::VerifyReport;
use crate::planner::geodesic::dist;
use crate::planner::postprocess::{thin_indices, Scan};
use crate::planner::{max_abs_diff, Budget, Deadline};
use crate::task::{Endpoint, FoldTask, StepKind};

/// A verified plan, what the search did, and verify's report.
pub type Planned = (Plan, FoldPlanStats, VerifyReport);

/// Plans the complete fold of `task`. `cancel`, when set, stops the search promptly.
pub fn plan_fold(
    task: &Arc<FoldTask>,
    opts: &FoldPlanOptions,
    cancel: Option<&AtomicBool>,
) -> Result<Planned, FoldPlanFailure> {
    let clock = Instant::now();
    let opts = &opts.clone().until(Deadline::after(clock, opts.time_limit));
    let mut stats = FoldPlanStats {
        planner: "continuation".into(),
        ..Default::default()
    };
    let fail = |reason: FoldFailure, stats: FoldPlanStats| {
        Err(FoldPlanFailure::after(reason, stats, clock))
    };
    if let Some(why) = task.unreachable() {
        return fail(FoldFailure::Unreachable(why), stats);
    }
    let cancelled = || cancel.is_some_and(|c| c.load(Ordering::Relaxed));
    let out_of_time = || clock.elapsed().as_secs_f64() >= opts.time_limit || cancelled();
    let mut batch = 0u64;
    let mut failures = BTreeMap::<String, usize>::new();
    let mut last: Option<AttemptFailure> = None;
    let mut causes: std::collections::BTreeMap<String, usize> = Default::default();
    // A planned attempt is returned only if verify accepts it; otherwise why is recorded.
    let mut accept = |attempt: Result<(Plan, VerifyReport), AttemptFailure>,
                      direction: Direction,
                      stats: &mut FoldPlanStats|
     -> Option<Planned> {
        let why = match attempt {
            Ok((plan, report)) => {
                if let Some(t) = &plan.timing {
                    stats.timing_seconds += t.seconds - t.verify_seconds;
                    stats.verify_seconds += t.verify_seconds;
                }
                if report.valid {
                    stats.planning_seconds = clock.elapsed().as_secs_f64();
                    stats.states = plan.states.len();
                    return Some((plan, stats.clone(), report));
                }
                let first = &report.violations[0];
                AttemptFailure::Verify {
                    direction,
                    state: first.state,
                    step: plan.states[first.state.min(plan.states.len() - 1)].step,
                    what: first.what.clone(),
                    detail: first.detail.clone(),
                }
            }
            Err(why) => why,
        };
        stats.dropped.push(why.to_string());
        *causes.entry(why.cause()).or_insert(0) += 1;
        last = Some(why);
        None
    };
    let batches_left = |batch: u64| opts.max_batches.is_none_or(|m| batch < m);
    while clock.elapsed().as_secs_f64() < opts.time_limit && batches_left(batch) {
        if cancelled() {
            return fail(FoldFailure::Cancelled, stats);
        }
        // Backward: from seeded states at the end of the fold, nearest the home
        // configuration first ([`nearest_first`]). The attempts in that order, each its
        // release first (it needs only its end) and then its fold; on the other thread
        // while one follows its fold, its release and then, once an attempt has failed,
        // the next one's release and fold (used only if this attempt fails; given up once
        // its fold succeeds, so that the rest of the attempt has both threads): the plan
        // is the sequential order's.
        let t = Instant::now();
        let end_seed = opts.seed.wrapping_mul(END_SEED_STRIDE).wrapping_add(batch);
        batch += 1;
        let ends = task.sample_endpoint(Endpoint::FoldEnd, opts.end_batch, end_seed);
        stats.sampling_seconds += t.elapsed().as_secs_f64();
        stats.end_samples += ends.tries;
        stats.end_valid += ends.valid;
        let tried = nearest_first(&ends.states, task.home(), opts.backward_per_batch);
        let mut ahead: Option<Ahead> = None;
        for (k, end) in tried.iter().enumerate() {
            if out_of_time() {
                break;
            }
            stats.starts_tried += 1;
            // A release or fold followed ahead that failed ends its attempt here: joined
            // with the next end's fold, it would leave one thread idle while the other
            // follows; the next two ends' folds are then followed together instead.
            let known = ahead.take();
            if let Some(Err(why)) = known.as_ref().map(Ahead::outcome) {
                accept(Err(why), Direction::Backward, &mut stats);
                continue;
            }
            let release = OnceLock::new();
            let fold = known.and_then(|a| {
                let _ = release.set(a.release);
                a.fold
            });
            let cancel = Arc::new(AtomicBool::new(false));
            let spec = stopped_by(opts, &cancel);
            let doomed = Arc::new(AtomicBool::new(false));
            // The next end's fold is followed ahead, which pays where this attempt fails,
            // once an attempt of this plan has failed, or in a plan's first attempt where
            // more than a third of this task's first attempts failed after their release.
            // Otherwise the other thread helps this attempt's fold (its increments' checks
            // and its self-motion's gradients run beside the rest): the towel's first end
            // is the one planned about four times in five, the denim strip's about half
            // the time (docs/benchmarks.md). Either way the plan is the same.
            let first = stats.starts_tried == 1;
            let ahead_wanted = !first || task.first_attempts().often_fail();
            let (attempt, next) = rayon::join(
                || attempt(task, end, fold, &release, &doomed, &cancel, opts),
                || {
                    if release
                        .get_or_init(|| follow_release(task, end, opts))
                        .is_err()
                    {
                        doomed.store(true, Ordering::Relaxed);
                        return None;
                    }
                    if !ahead_wanted {
                        return None;
                    }
                    follow_ahead(task, tried.get(k + 1)?, &cancel, opts, &spec)
                },
            );
            let released = matches!(release.get(), Some(Ok(_)));
            let done = accept(attempt, Direction::Backward, &mut stats);
            if first && released {
                task.first_attempts().record(done.is_none());
            }
            if let Some(done) = done {
                return Ok(done);
            }
            ahead = next;
        }
        if out_of_time() {
            break;
        }
        // Forward: from seeded grasp starts.
        let t = Instant::now();
        let report = task.sample_endpoint(
            Endpoint::GraspStart,
            opts.start_batch,
            opts.seed
                .wrapping_mul(START_SEED_STRIDE)
                .wrapping_add(batch),
        );
        stats.sampling_seconds += t.elapsed().as_secs_f64();
        stats.start_samples += report.tries;
        stats.start_valid += report.valid;
        for (k, c) in &report.failures {
            *failures.entry(k.clone()).or_insert(0) += c;
        }
        for start in report.states {
            if out_of_time() {
                break;
            }
            stats.starts_tried += 1;
            let seed = opts.seed.wrapping_add(stats.starts_tried as u64);
            let attempt = plan_from(task, &start, opts, seed);
            if let Some(done) = accept(attempt, Direction::Forward, &mut stats) {
                return Ok(done);
            }
        }
    }
    if cancelled() {
        return fail(FoldFailure::Cancelled, stats);
    }
    let budget = if clock.elapsed().as_secs_f64() >= opts.time_limit {
        BudgetStop::TimeLimit(opts.time_limit)
    } else {
        BudgetStop::Batches(batch)
    };
    // "No valid start" only when nothing could be tried from either end; once attempts
    // ran (backward ones need no grasp start), the budget was spent on them.
    let reason = if stats.starts_tried == 0 {
        FoldFailure::NoValidStart {
            start_samples: stats.start_samples,
            failures,
            end_valid: stats.end_valid,
            end_samples: stats.end_samples,
            budget,
        }
    } else {
        FoldFailure::BudgetSpent {
            budget,
            start_valid: stats.start_valid,
            start_samples: stats.start_samples,
            end_valid: stats.end_valid,
            end_samples: stats.end_samples,
            attempts: stats.starts_tried,
            last: last.map(|l| l.to_string()),
            causes,
        }
    };
    fail(reason, stats)
}

/// The first `count` of `ends` by the Euclidean distance of their robot joints (the first
/// `home.len()` coordinates) from `home`, nearest first (ties in the order given). Folds
/// followed back from the ends nearer the task's home configuration succeed far more
/// often: towel, x_f = 0.4, seeds 1-100, the 221 ends tried in the order drawn
/// (2026-12-25): 91 % and 80 % of those in the nearer two quarters of that distance
/// (2.87-3.27 rad) gave a fold, 15 % and 14 % of those in the farther two (3.29-5.71 rad:
/// arm configurations far from home, such as a turned-over wrist, whose folds run the arms
/// into each other near p = 0.05 or while the elevations are flattened).
fn nearest_first<'a>(ends: &'a [Vec<f64>], home: &[f64], count: usize) -> Vec<&'a [f64]> {
    let nr = home.len();
    let mut order: Vec<(f64, &[f64])> = ends
        .iter()
        .map(|x| (dist(&x[..nr], home), x.as_slice()))
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0));
    order.into_iter().take(count).map(|(_, x)| x).collect()
}

/// One backward attempt from `end`: its release from `end` (`release`, where the other
/// thread has followed it or is following it, else followed here), which fails the
/// attempt if it fails; its fold (`fold`, if followed ahead, else followed now; stopped
/// once `doomed` is set, which the other thread does when the release fails), then
/// [`complete_from_end`]. `cancel` is set once the release and the fold are known to
/// succeed, which stops the next end's fold followed ahead ([`follow_ahead`]).
fn attempt(
    task: &Arc<FoldTask>,
    end: &[f64],
    fold: Option<Result<States, AttemptFailure>>,
    release: &OnceLock<Result<States, AttemptFailure>>,
    doomed: &Arc<AtomicBool>,
    cancel: &AtomicBool,
    opts: &FoldPlanOptions,
) -> Result<(Plan, VerifyReport), AttemptFailure> {
    let fold = fold.unwrap_or_else(|| fold_from_end(task, end, &stopped_by(opts, doomed)));
    // The release's outcome first: a fold stopped because the release failed is never
    // the reason, and the reason does not depend on which thread knew it first.
    let release = release
        .get_or_init(|| follow_release(task, end, opts))
        .clone();
    cancel.store(fold.is_ok() && release.is_ok(), Ordering::Relaxed);
    let release = release?;
    fold.and_then(|fold| complete_from_end(task, fold, release, opts))
}

/// A backward attempt's release and fold, followed ahead ([`follow_ahead`]); no fold
/// where the release failed.
struct Ahead {
    release: Result<States, AttemptFailure>,
    fold: Option<Result<States, AttemptFailure>>,
}

impl Ahead {
    /// Its failure, the release's first; Ok where both succeeded.
    fn outcome(&self) -> Result<(), AttemptFailure> {
        self.release.as_ref().map_err(Clone::clone)?;
        match &self.fold {
            Some(Err(why)) => Err(why.clone()),
            _ => Ok(()),
        }
    }
}

/// `opts` with continuations that stop once `cancel` is set (a fold followed ahead, whose
/// attempt before it has its fold; an attempt's fold, whose release failed).
fn stopped_by(opts: &FoldPlanOptions, cancel: &Arc<AtomicBool>) -> FoldPlanOptions {
    let mut spec = opts.clone();
    spec.follow.cancel = Some(cancel.clone());
    spec
}

/// The release (with `opts`) and then, if the release succeeds, the fold (with `spec`,
/// which stops once `cancel` is set) from `next` followed ahead, while the attempt before
/// it runs on the other thread: not begun once that attempt has its fold (`cancel` set; a
/// busy pool runs this late), and not kept if its fold was cancelled on the way.
fn follow_ahead(
    task: &FoldTask,
    next: &[f64],
    cancel: &AtomicBool,
    opts: &FoldPlanOptions,
    spec: &FoldPlanOptions,
) -> Option<Ahead> {
    if cancel.load(Ordering::Relaxed) {
        return None;
    }
    let release = follow_release(task, next, opts);
    if release.is_err() {
        return Some(Ahead {
            release,
            fold: None,
        });
    }
    let fold = fold_from_end(task, next, spec);
    (fold.is_ok() || !cancel.load(Ordering::Relaxed)).then_some(Ahead {
        release,
        fold: Some(fold),
    })
}

fn follow_failure(part: FollowPart) -> impl Fn(FollowFailure) -> AttemptFailure {
    move |failure| AttemptFailure::Follow { part, failure }
}

/// The first part of an attempt backwards from a state at the end of the fold: the fold
/// followed back to p = 0 and the elevations brought to zero there (the grasp holds the
/// finger flat); the states run from the grasp's end to `end`. [`complete_from_end`]
/// does the rest.
fn fold_from_end(
    task: &FoldTask,
    end: &[f64],
    opts: &FoldPlanOptions,
) -> Result<States, AttemptFailure> {
    let fold_step = task.step(StepKind::Fold);
    let mut fold = follow_coordinate(
        task,
        fold_step,
        end,
        task.fold_index(),
        0.0,
        &[],
        &opts.follow,
    )
    .map_err(follow_failure(FollowPart::Fold(Direction::Backward)))?;
    fold.reverse();
    // At p = 0: each elevation to zero, as a self-motion at constant progress. The states
    // run from the fold's first state to a state with flat elevations; reversed, they
    // lead from the grasp end into the fold.
    let mut x = fold[0].clone();
    let mut flatten: Vec<Vec<f64>> = vec![x.clone()];
    let mut flat: Vec<(usize, f64)> = Vec::new();
    for k in 0..task.gripper_count() {
        let i = task.elevation_index(k);
        if x[i].abs() > 1e-12 {
            let part = follow_coordinate(task, fold_step, &x, i, 0.0, &flat, &opts.follow)
                .map_err(follow_failure(FollowPart::Flatten(k)))?;
            x = part.last().cloned().expect("follow returns the start");
            flatten.extend(part.into_iter().skip(1));
        }
        flat.push((i, 0.0));
    }
    flatten.reverse();
    flatten.pop();
    flatten.extend(fold);
    Ok(flatten)
}

/// The rest of an attempt backwards from the fold's end, once its fold ([`fold_from_end`])
/// and its release (`release`, from the fold's end) are known: the grasp followed back to
/// d_f = 0, then the approach ([`complete`]).
fn complete_from_end(
    task: &Arc<FoldTask>,
    fold: States,
    release: States,
    opts: &FoldPlanOptions,
) -> Result<(Plan, VerifyReport), AttemptFailure> {
    let grasp_end = fold[0].clone();
    // The grasp, followed back to d_f = 0.
    let grasp = || {
        let mut grasp = follow_coordinate(
            task,
            task.step(StepKind::Grasp),
            &grasp_end,
            task.grasp_index(),
            0.0,
            &[],
            &opts.follow,
        )
        .map_err(follow_failure(FollowPart::Grasp(Direction::Backward)))?;
        grasp.reverse();
        Ok(grasp)
    };
    complete(task, fold, move |_: &[Vec<f64>]| Ok(release), opts, grasp)
}

/// The rest of an attempt once its fold is known, on two threads: the grasp states
/// (`grasp`, d_f = 0 first), the release (`release`, given the fold) and the approach to
/// the grasp on one; the fold's shortening on the other (it needs the release only where
/// the shortened fold ends where the fold did). A failure on the first side stops the
/// shortening; the failures come in the sequential order: the grasp's, the release's, then
/// the approach's. Then [`finish`].
fn complete(
    task: &Arc<FoldTask>,
    fold: States,
    release: impl FnOnce(&[Vec<f64>]) -> Result<States, AttemptFailure> + Send,
    opts: &FoldPlanOptions,
    grasp: impl FnOnce() -> Result<States, AttemptFailure> + Send,
) -> Result<(Plan, VerifyReport), AttemptFailure> {
    let abandon = &AtomicBool::new(false);
    let (front, shortened) = rayon::join(
        || {
            let grasp = abandoning(grasp(), abandon)?;
            let release = abandoning(release(&fold), abandon)?;
            let approach = abandoning(approach_to(task, &grasp[0], opts), abandon)?;
            Ok((grasp, release, approach))
        },
        || shorten_fold(task, &fold, opts, abandon),
    );
    let (grasp, release, approach) = front?;
    let shortened = shortened.map(|(short, again)| {
        let release = again.unwrap_or_else(|| release.clone());
        (short, release)
    });
    let fold = FoldParts {
        fold,
        release,
        shortened,
    };
    finish(
        task,
        Parts {
            approach,
            grasp,
            fold,
        },
        opts,
    )
}

fn plan_from(
    task: &Arc<FoldTask>,
    start: &[f64],
    opts: &FoldPlanOptions,
    seed: u64,
) -> Result<(Plan, VerifyReport), AttemptFailure> {
    let grasp = follow(task, task.step(StepKind::Grasp), start, &opts.follow)
        .map_err(follow_failure(FollowPart::Grasp(Direction::Forward)))?;
    let fold_start = grasp.last().cloned().expect("follow returns the start");
    let fold = match follow(task, task.step(StepKind::Fold), &fold_start, &opts.follow) {
        Ok(f) => f,
        Err(continuation) => match opts.method {
            FoldMethod::Continuation => {
                return Err(AttemptFailure::Follow {
                    part: FollowPart::Fold(Direction::Forward),
                    failure: continuation,
                })
            }
            FoldMethod::Manifold(kind) => fold_on_manifold(
                task,
                kind,
                &fold_start,
                Budget {
                    seconds: opts.manifold_seconds.min(opts.deadline.remaining()),
                    iterations: opts.manifold_iterations,
                    ..Budget::default()
                },
                seed,
                opts.follow.max_joint_step,
                opts.follow.tolerance,
            )
            .map_err(|planner| AttemptFailure::FoldStep {
                continuation,
                planner: Box::new(planner),
            })?,
        },
    };
    let release = |fold: &[Vec<f64>]| release_from(task, fold, opts);
    complete(task, fold, release, opts, || Ok(grasp))
}

/// `r`, with `abandon` set if it is a failure (the other thread of the attempt then stops
/// what it can).
fn abandoning<T>(r: Result<T, AttemptFailure>, abandon: &AtomicBool) -> Result<T, AttemptFailure> {
    if r.is_err() {
        abandon.store(true, Ordering::Relaxed);
    }
    r
}

/// A step's states.
type States = Vec<Vec<f64>>;

/// The fold as planned with its release, and the shortened fold with the release
/// followed from its end (None where the shortening changed nothing usable).
#[derive(Debug, Clone)]
struct FoldParts {
    fold: Vec<Vec<f64>>,
    release: Vec<Vec<f64>>,
    shortened: Option<(States, States)>,
}

/// Every part of an attempt's plan, before timing.
struct Parts {
    approach: Vec<Vec<f64>>,
    grasp: Vec<Vec<f64>>,
    fold: FoldParts,
}

/// The release followed from the end of `fold`.
fn release_from(
    task: &FoldTask,
    fold: &[Vec<f64>],
    opts: &FoldPlanOptions,
) -> Result<Vec<Vec<f64>>, AttemptFailure> {
    follow_release(task, fold.last().expect("follow returns the start"), opts)
}

/// The release followed from `end`, a state at the end of the fold.
fn follow_release(
    task: &FoldTask,
    end: &[f64],
    opts: &FoldPlanOptions,
) -> Result<Vec<Vec<f64>>, AttemptFailure> {
    follow(task, task.step(StepKind::Release), end, &opts.follow)
        .map_err(follow_failure(FollowPart::Release))
}

/// The free-space approach from the task's home configuration to `grasp_start`.
fn approach_to(
    task: &Arc<FoldTask>,
    grasp_start: &[f64],
    opts: &FoldPlanOptions,
) -> Result<Vec<Vec<f64>>, AttemptFailure> {
    let nr = task.robot().dof();
    let mut home = grasp_start.to_vec();
    home[..nr].copy_from_slice(task.home());
    free_motion(task, &home, grasp_start, &opts.approach)
        .map_err(|e| AttemptFailure::Approach(Box::new(e)))
}

/// The fold shortened on its manifold ([`shorten_step`]), with the release followed
/// again from where the shortened fold ends if that is not where the fold ended (None
/// there: the fold's release serves); None where there is no shortening or the release
/// from the new end fails. `abandon` stops the shortening early (its result is then not
/// used).
fn shorten_fold(
    task: &FoldTask,
    fold: &[Vec<f64>],
    opts: &FoldPlanOptions,
    abandon: &AtomicBool,
) -> Option<(States, Option<States>)> {
    if opts.shortcuts == 0 && opts.relax_sweeps == 0 {
        return None;
    }
    let o = ShortenOptions {
        attempts: opts.shortcuts,
        sweeps: opts.relax_sweeps,
        free_end: true,
        max_joint_step: opts.verify.max_joint_step,
        tolerance: opts.follow.tolerance,
        seed: opts.seed,
    };
    let release = |end: &[f64]| follow(task, task.step(StepKind::Release), end, &opts.follow);
    // The release from a moved end is followed beside the relaxation's last joins.
    let stop = || abandon.load(Ordering::Relaxed) || opts.deadline.passed();
    let (short, ahead) = shorten_step(task, StepKind::Fold, fold.to_vec(), &o, &stop, release);
    let end = short.last().expect("a step has states");
    if Some(end) == fold.last() {
        return Some((short, None));
    }
    let release = match ahead {
        Some((e, r)) if e == *end => r,
        _ => release(end),
    };
    Some((short, Some(release.ok()?)))
}

/// The plan from its closed-chain parts, timed and verified: the approach from the task's
/// home configuration to the first grasp state, the fold step shortened on its manifold
/// ([`shorten_step`]), each step's states thinned to the knots of its smooth path
/// (`thin_knots`), then [`timed_plan`]; if the shortened fold cannot be timed into a plan
/// that verifies, the fold as planned. The report is verify's on the returned plan. The
/// approach and the shortening run on two threads.
pub fn assemble(
    task: &Arc<FoldTask>,
    grasp: Vec<Vec<f64>>,
    fold: Vec<Vec<f64>>,
    release: Vec<Vec<f64>>,
    opts: &FoldPlanOptions,
) -> Result<(Plan, VerifyReport), AttemptFailure> {
    complete(
        task,
        fold,
        move |_: &[Vec<f64>]| Ok(release),
        opts,
        || Ok(grasp),
    )
}

/// Times and verifies the parts: the shortened fold if it can be timed into a plan that
/// verifies, else the fold as planned.
fn finish(
    task: &Arc<FoldTask>,
    parts: Parts,
    opts: &FoldPlanOptions,
) -> Result<(Plan, VerifyReport), AttemptFailure> {
    if opts.deadline.passed() {
        return Err(AttemptFailure::TimeLimit);
    }
    let step = |kind: StepKind, states: Vec<Vec<f64>>| StepStates {
        kind,
        knots: thin_knots(task, kind, &states),
        states,
    };
    let Parts {
        approach,
        grasp,
        fold,
    } = parts;
    // The fold as planned and its release are thinned only if the shortened fold fails.
    let mut steps = vec![
        step(StepKind::Approach, approach),
        step(StepKind::Grasp, grasp),
    ];
    if let Some((short, release)) = fold.shortened {
        steps.push(step(StepKind::Fold, short));
        steps.push(step(StepKind::Release, release));
        if let Ok((mut plan, report, timing)) = timed_plan(task, &steps, &opts.timing, &opts.verify)
        {
            if report.valid {
                plan.timing = Some(timing);
                return Ok((plan, report));
            }
        }
        steps.truncate(2);
    }
    steps.push(step(StepKind::Fold, fold.fold));
    steps.push(step(StepKind::Release, fold.release));
    let (mut plan, report, timing) = timed_plan(task, &steps, &opts.timing, &opts.verify)?;
    plan.timing = Some(timing);
    Ok((plan, report))
}

/// The knots of a step's smooth path, by greedy thinning ([`thin_indices`], forward
/// scan). A closed-chain step keeps, from each knot, the farthest state within
/// [`KNOT_SPACING`] whose chord stays within [`KNOT_RESIDUAL`] of the manifold: the
/// spline's samples are projected back onto it, so the knots need not be close enough
/// for the chords to pass verify, and knots far apart smooth out the small wobble of the
/// continuation's states. The approach keeps all its states. Where the spline then fails a
/// check, the timing adds knots back.
fn thin_knots(task: &FoldTask, kind: StepKind, part: &[Vec<f64>]) -> Vec<usize> {
    let mut s = task.scratch();
    if kind != StepKind::Approach {
        let nr = task.robot().dof();
        let mut z = vec![0.0; task.coordinates().len()];
        return thin_indices(part, Scan::Forward, |a, b| {
            max_abs_diff(&a[..nr], &b[..nr]) <= KNOT_SPACING
                && [0.25, 0.5, 0.75].iter().all(|&u| {
                    for (k, zk) in z.iter_mut().enumerate() {
                        *zk = a[k] + u * (b[k] - a[k]);
                    }
                    task.residual(&z, &mut s) <= KNOT_RESIDUAL
                })
        });
    }
    // The approach is a polyline refined to the joint step: every state is a knot, so the
    // spline only rounds its corners. Its corners alone as knots let the spline bulge
    // between them (seed 1: the approach 5.57 rad instead of 5.18, gripper r1 travelling
    // 3.54 m instead of 2.67).
    (0..part.len()).collect()
}

/// Largest joint move between the knots of a closed-chain step's spline, rad.
pub const KNOT_SPACING: f64 = 0.25;

/// Largest ||F|| on the chord between two knots of a closed-chain step (m, rad): 1 cm,
/// so that projecting the spline's samples moves them little.
pub const KNOT_RESIDUAL: f64 = 1e-2;

#[cfg(test)]
mod tests {
    use super::nearest_first;

    /// Nearest home first by the robot joints alone (the last coordinate, a virtual one,
    /// would reverse the order), ties in the order given, at most `count`.
    #[test]
    fn fold_ends_are_tried_nearest_home_first() {
        let home = [0.0, 0.0];
        let ends = vec![
            vec![3.0, 0.0, 0.0],
            vec![0.0, 1.0, 9.0],
            vec![2.0, 0.0, 1.0],
            vec![-1.0, 0.0, 5.0],
            vec![0.0, 4.0, 2.0],
        ];
        let order = nearest_first(&ends, &home, 4);
        let expect: Vec<&[f64]> = vec![&ends[1], &ends[3], &ends[2], &ends[0]];
        assert_eq!(order, expect);
        assert_eq!(nearest_first(&ends, &home, 9).len(), 5);
        assert!(nearest_first(&[], &home, 4).is_empty());
    }
}
