#![warn(missing_docs)]
//! fold-plan: plans robotic garment folds for a (dual-arm) robot as paths on the manifold
//! of a closed kinematic chain (robot + garment path + virtual relaxation joints).
//!
//! Modules follow the data flow of `docs/` (DESIGN): [`robot`] (URDF, kinematics),
//! [`collision`] (parry3d shapes, state and segment checks).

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
