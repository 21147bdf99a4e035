//! Planning: the fold pipeline (continuation on the task manifold, free-space approach),
//! the plan type with time stamps, and the independent verify.

pub mod fold;
pub mod follow;
pub mod free;
pub mod types;
pub mod verify;

pub use fold::{plan_fold, FoldPlanFailure, FoldPlanOptions, FoldPlanStats, SEGMENT_TOLERANCE};
pub use types::{Plan, PlanState};
pub use verify::{verify, VerifyOptions, VerifyReport, Violation};
