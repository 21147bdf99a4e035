//! The robot: an immutable kinematic model loaded from URDF, forward kinematics of every
//! link in one pass into caller-owned scratch, and geometric frame Jacobians.
//!
//! The model ([`Robot`]) is shared and never changes after loading; the per-thread
//! scratch ([`FkData`]) holds the link poses of one configuration. This is the
//! model/data split of Pinocchio (`forwardKinematics(model, data, q)`).

mod error;
mod kinematics;
mod load;
mod model;

pub use error::RobotError;
pub use kinematics::FkData;
pub use model::{CollisionElement, FrameId, Geometry, Joint, JointKind, Link, Robot};
