//! The robot: an immutable kinematic model loaded from URDF (meshes reduced to convex
//! hulls, mimic joints followed) and its MoveIt SRDF, forward kinematics of every
//! link in one pass into caller-owned scratch, geometric frame Jacobians, the SO(3) maps
//! of the pose residual and numerical arm inverse kinematics.
//!
//! The model ([`Robot`]) is shared and never changes after loading; the per-thread
//! scratch ([`FkData`]) holds the link poses of one configuration. This is the
//! model/data split of Pinocchio (`forwardKinematics(model, data, q)`).
//!
//! The bottom layer: it imports no other module of the crate.

mod error;
mod files;
pub mod ik;
mod kinematics;
pub mod limits;
mod load;
pub mod mesh;
mod model;
pub mod so3;
pub mod srdf;

pub use error::RobotError;
pub use files::{RobotFileSet, RobotFilesError};
pub use kinematics::FkData;
pub use limits::JointLimitsFile;
pub use mesh::{ConvexMesh, PackagePaths};
pub use model::{CollisionElement, FrameId, Geometry, Joint, JointKind, Link, Mimic, Robot};
pub use srdf::{Srdf, SrdfError};
