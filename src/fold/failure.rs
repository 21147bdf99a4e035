//! Why the fold pipeline found no plan, and why it dropped an attempt: typed reasons whose
//! `Display` is the one-line text of messages, plan files and sweep CSVs.

use std::collections::BTreeMap;
use std::fmt;
use std::time::Instant;

use serde::Serialize;

use super::approach::ApproachFailure;
use super::continuation::{FollowFailure, StepRefusal};
use super::fold_step::FoldStepFailure;
use crate::task::{StepKind, Unreachable};

/// What the pipeline did (also filled in by the IK baseline).
#[derive(Debug, Clone, Default, Serialize)]
pub struct FoldPlanStats {
    /// Planner name.
    pub planner: String,
    /// Wall-clock time of the search, s.
    pub planning_seconds: f64,
    /// Grasp-start samples drawn.
    pub start_samples: usize,
    /// Of which valid.
    pub start_valid: usize,
    /// Fold-end samples drawn.
    pub end_samples: usize,
    /// Of which valid.
    pub end_valid: usize,
    /// Attempts made (starts tried, or candidates for the IK baseline).
    pub starts_tried: usize,
    /// Time spent drawing and projecting start and end samples, s.
    pub sampling_seconds: f64,
    /// Time spent in the independent verify of finished attempts, s.
    pub verify_seconds: f64,
    /// Time spent building and timing the smooth paths (verify's share not included), s.
    #[serde(default)]
    pub timing_seconds: f64,
    /// Why earlier attempts were dropped, one line each.
    pub dropped: Vec<String>,
    /// States of the plan.
    pub states: usize,
}

/// No plan, why, and what the search did. `R` is the planner's reason type
/// ([`FoldFailure`] for the pipeline).
#[derive(Debug, Clone, Serialize)]
pub struct FoldPlanFailure<R = FoldFailure> {
    /// Why no plan came out.
    pub reason: R,
    /// What the search did.
    pub stats: Box<FoldPlanStats>,
}

impl<R> FoldPlanFailure<R> {
    /// The same failure with its reason mapped (to text, say).
    pub fn map_reason<S>(self, f: impl FnOnce(R) -> S) -> FoldPlanFailure<S> {
        FoldPlanFailure {
            reason: f(self.reason),
            stats: self.stats,
        }
    }

    /// A failure whose stats carry the planning time since `started`.
    pub fn after(reason: R, mut stats: FoldPlanStats, started: Instant) -> FoldPlanFailure<R> {
        stats.planning_seconds = started.elapsed().as_secs_f64();
        FoldPlanFailure {
            reason,
            stats: Box::new(stats),
        }
    }
}

/// Which budget stopped a search.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum BudgetStop {
    /// The wall-clock limit, s (it can cut a batch short, so a run on a slower machine
    /// may differ).
    TimeLimit(f64),
    /// The batch budget (the same on any machine).
    Batches(u64),
}

impl fmt::Display for BudgetStop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BudgetStop::TimeLimit(s) => write!(f, "the {s} s time limit"),
            BudgetStop::Batches(b) => write!(f, "{b} batch{}", if *b == 1 { "" } else { "es" }),
        }
    }
}

/// Why the pipeline found no plan.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum FoldFailure {
    /// A cheap geometric bound proves that no state exists.
    #[serde(serialize_with = "as_text")]
    Unreachable(Unreachable),
    /// Stopped by the caller.
    Cancelled,
    /// Nothing could be tried: no sample was valid.
    NoValidStart {
        /// Grasp-start samples drawn.
        start_samples: usize,
        /// Their failures by kind.
        failures: BTreeMap<String, usize>,
        /// Valid fold-end samples (0: neither end had one).
        end_valid: usize,
        /// Fold-end samples drawn.
        end_samples: usize,
        /// What stopped the search.
        budget: BudgetStop,
    },
    /// The budget was spent on attempts, none of which completed the fold.
    BudgetSpent {
        /// What stopped the search.
        budget: BudgetStop,
        /// Valid grasp-start samples.
        start_valid: usize,
        /// Grasp-start samples drawn.
        start_samples: usize,
        /// Valid fold-end samples.
        end_valid: usize,
        /// Fold-end samples drawn.
        end_samples: usize,
        /// Attempts made.
        attempts: usize,
        /// Why the last attempt was dropped.
        last: Option<String>,
        /// How often each cause ([`AttemptFailure::cause`]) dropped an attempt.
        causes: BTreeMap<String, usize>,
    },
}

/// "; most often: a (3), b (2), c (1)" for the three most frequent causes, or "".
fn top_causes(causes: &BTreeMap<String, usize>) -> String {
    if causes.is_empty() {
        return String::new();
    }
    let mut v: Vec<(&String, &usize)> = causes.iter().collect();
    v.sort_by(|a, b| b.1.cmp(a.1).then(a.0.cmp(b.0)));
    let top: Vec<String> = v
        .iter()
        .take(3)
        .map(|(k, n)| format!("{k} ({n})"))
        .collect();
    format!("; most often: {}", top.join(", "))
}

fn as_text<T: fmt::Display, S: serde::Serializer>(v: &T, s: S) -> Result<S::Ok, S::Error> {
    s.collect_str(v)
}

impl fmt::Display for FoldFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FoldFailure::Unreachable(u) => write!(f, "no valid start: {u}"),
            FoldFailure::Cancelled => f.write_str("cancelled"),
            FoldFailure::NoValidStart {
                start_samples,
                failures,
                end_valid,
                end_samples,
                budget,
            } => {
                let kinds: Vec<String> = failures.iter().map(|(k, c)| format!("{k} {c}")).collect();
                let which = if *end_valid == 0 {
                    "start or goal"
                } else {
                    "start"
                };
                write!(
                    f,
                    "no valid {which}: none of {start_samples} seeded grasp-start samples was valid ({}), {end_valid} of {end_samples} fold-end samples, within the budget ({budget})",
                    kinds.join(", ")
                )
            }
            FoldFailure::BudgetSpent {
                budget,
                start_valid,
                start_samples,
                end_valid,
                end_samples,
                attempts,
                last,
                causes,
            } => write!(
                f,
                "budget spent: {budget}, {start_valid} valid of {start_samples} grasp-start and {end_valid} valid of {end_samples} fold-end samples, {attempts} attempts, none completed the fold{} (last: {})",
                top_causes(causes),
                last.as_deref().unwrap_or_default()
            ),
        }
    }
}

impl std::error::Error for FoldFailure {}

/// Which direction an attempt was planned in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// From a grasp start forwards.
    Forward,
    /// From a fold end backwards.
    Backward,
}

impl fmt::Display for Direction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Direction::Forward => "forward",
            Direction::Backward => "backward",
        })
    }
}

/// Which continuation of an attempt stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FollowPart {
    /// The grasp (d_f), in the given direction.
    Grasp(Direction),
    /// The fold (p), in the given direction.
    Fold(Direction),
    /// The backward attempt's self-motion at p = 0 that flattens gripper k's elevation.
    Flatten(usize),
    /// The release (d_f back to 0).
    Release,
}

/// Why one attempt (one start) was dropped.
#[derive(Debug, Clone, PartialEq)]
pub enum AttemptFailure {
    /// A continuation stopped.
    Follow {
        /// Which one.
        part: FollowPart,
        /// Where and why.
        failure: FollowFailure,
    },
    /// The forward fold's continuation stopped and the manifold planner found no way on.
    FoldStep {
        /// Where the continuation stopped.
        continuation: FollowFailure,
        /// Why the planner failed.
        planner: Box<FoldStepFailure>,
    },
    /// No free-space approach from home.
    Approach(Box<ApproachFailure>),
    /// The states could not be timed (which step, why).
    Timing(String),
    /// The search's time limit passed during the attempt.
    TimeLimit,
    /// A finished plan that verify refused (its first violation).
    Verify {
        /// Direction of the attempt.
        direction: Direction,
        /// The violating state.
        state: usize,
        /// Its step.
        step: StepKind,
        /// Violation kind.
        what: String,
        /// Violation detail.
        detail: String,
    },
}

fn follow_text(f: &mut fmt::Formatter<'_>, part: FollowPart, x: &FollowFailure) -> fmt::Result {
    let (p, why) = (x.progress, &x.reason);
    match part {
        FollowPart::Grasp(Direction::Forward) => write!(f, "grasp stopped at d_f = {p:.3}: {why}"),
        FollowPart::Grasp(Direction::Backward) => {
            write!(f, "grasp (backward) stopped at d_f = {p:.3}: {why}")
        }
        FollowPart::Fold(Direction::Forward) => write!(f, "fold stopped at p = {p:.3}: {why}"),
        FollowPart::Fold(Direction::Backward) => {
            write!(f, "fold (backward) stopped at p = {p:.3}: {why}")
        }
        FollowPart::Flatten(k) => write!(
            f,
            "flattening the elevation of gripper {k} stopped at {p:.3}: {why}"
        ),
        FollowPart::Release => write!(f, "release stopped at d_f = {p:.3}: {why}"),
    }
}

impl AttemptFailure {
    /// A short class of the failure for tallies: the coordinate that left its range, the
    /// first colliding pair, `joint step`, `no approach from home`, `verify: WHAT`, ...
    pub fn cause(&self) -> String {
        fn refusal(r: &StepRefusal) -> String {
            match r {
                StepRefusal::NoProgress => "no progress coordinate".into(),
                StepRefusal::NoProjection(_) => "no projection".into(),
                StepRefusal::CannotPullBack { coordinate, .. }
                | StepRefusal::OutOfRange { coordinate, .. } => {
                    format!("{coordinate} out of range")
                }
                StepRefusal::JointStep { .. } => "joint step".into(),
                StepRefusal::ChordError { .. } => "chord error".into(),
                StepRefusal::Collision { pairs } => match pairs.first() {
                    Some((a, b)) => format!("collision {a} <-> {b}"),
                    None => "collision".into(),
                },
                StepRefusal::TimeLimit => "time limit".into(),
                StepRefusal::Cancelled => "cancelled".into(),
            }
        }
        match self {
            AttemptFailure::Follow { failure, .. } => refusal(&failure.reason),
            AttemptFailure::FoldStep { continuation, .. } => refusal(&continuation.reason),
            AttemptFailure::Approach(_) => "no approach from home".into(),
            AttemptFailure::Timing(_) => "timing".into(),
            AttemptFailure::TimeLimit => "time limit".into(),
            AttemptFailure::Verify { what, .. } => format!("verify: {what}"),
        }
    }
}

impl fmt::Display for AttemptFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AttemptFailure::Follow { part, failure } => follow_text(f, *part, failure),
            AttemptFailure::FoldStep {
                continuation,
                planner,
            } => {
                follow_text(f, FollowPart::Fold(Direction::Forward), continuation)?;
                write!(f, "; then {planner}")
            }
            AttemptFailure::Approach(e) => write!(f, "approach: {e}"),
            AttemptFailure::Timing(w) => write!(f, "timing: {w}"),
            AttemptFailure::TimeLimit => f.write_str("the time limit was reached"),
            AttemptFailure::Verify {
                direction,
                state,
                step,
                what,
                detail,
            } => write!(
                f,
                "verify ({direction}): state {state} ({}) {what}: {detail}",
                step.name()
            ),
        }
    }
}

impl std::error::Error for AttemptFailure {}
