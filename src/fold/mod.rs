//! The fold pipeline (FOLD-TASK.md 3-4): a whole fold (approach, grasp, fold, release)
//! planned on a [`crate::task::FoldTask`], time-stamped and checked by the independent
//! [`verify()`].
//!
//! Owns: the continuation along a step's progress coordinate and its self-motion, the fold
//! step on the generic manifold planners, the free-space approach, the [`Plan`] type, the
//! pipeline that tries seeded starts until a plan verifies, its typed failures, and
//! `verify`. Builds on [`crate::planner`] (generic planners, the one motion rule),
//! [`crate::task`] and [`crate::manifold`]; it must never import [`crate::baseline`],
//! [`crate::sweep`] or the CLI (`tests/architecture.rs` enforces this), and it knows no
//! file format.
pub mod approach;
pub mod continuation;
pub mod failure;
pub mod fold_step;
pub mod options;
pub mod pipeline;
pub mod plan;
pub mod plan_file;
pub mod scene;
pub mod self_motion;
pub mod sequence;
pub mod sequence_file;
pub mod shorten;
pub mod trajectory;
pub mod validity;
pub mod verify;

pub use failure::{
    AttemptFailure, BudgetStop, Direction, FoldFailure, FoldPlanFailure, FoldPlanStats, FollowPart,
};
pub use options::{FoldMethod, FoldPlanOptions, SEGMENT_TOLERANCE};
pub use pipeline::{plan_fold, Planned};
pub use plan::{Plan, PlanState};
pub use trajectory::{TimingOptions, TimingReport};
pub use verify::{verify, VerifyOptions, VerifyReport, VerifyViolation};
