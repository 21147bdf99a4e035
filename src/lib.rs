#![warn(missing_docs)]
//! fold-plan: plans robotic garment folds for a (dual-arm) robot as paths on the manifold
//! of a closed kinematic chain (robot + garment path + virtual relaxation joints).
//!
//! The modules, bottom up (each names only the ones before it; `tests/architecture.rs`
//! checks it):
//!
//! - [`robot`]: URDF loading, the immutable kinematic model, forward kinematics and
//!   Jacobians into caller-owned scratch, SO(3) maps, arm IK.
//! - [`collision`]: parry3d shapes, allowed pairs, environment, padding, state, segment
//!   and clearance queries.
//! - [`garment`]: the elastic strip, folded states, h_m <-> eta, fold paths, displacement.
//! - [`manifold`]: the `Constraint` abstraction with its workspace, projections, charts,
//!   the atlas.
//! - [`planner`]: generic constrained planning on a `Space` (AtlasRRT, projection
//!   RRT-Connect, the one motion rule, post-processing, the path check). Knows nothing of
//!   robots, garments or folds.
//! - [`peer`]: the standard constrained-planning problems the planner is measured on.
//! - [`task`]: the fold problem (`FoldSpec`) and the fold task as a closed chain
//!   (`FoldTask`: closure, steps, queries, sampling).
//! - [`fold`]: the fold pipeline (continuation, fold step, approach), the `Plan`, `verify`.
//! - [`baseline`]: the IK-based baseline planner.
//! - [`sweep`]: workspace sweeps over fold-line positions and relaxation cases.
//!
//! The command line (`src/cli/`, in the binary) parses text, writes files and draws
//! pictures; the library takes typed values.

pub mod collision;
pub mod garment;
pub mod manifold;
pub mod peer;
pub mod planner;
pub mod robot;
pub mod task;

pub mod baseline;
pub mod fold;
pub mod sweep;
