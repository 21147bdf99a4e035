//! Collision checking with parry3d (f64): shapes from the URDF collision elements, the
//! environment (the table as a box), self-collision filtered by an allowed-pair matrix,
//! per-task exceptions, state and straight-segment checks, and clearance.
//!
//! A bounding-sphere pre-test in world coordinates rejects far pairs before any narrow
//! phase query, so a collision-free state costs little more than one sphere test per pair.

mod allowed;
mod error;
mod model;
mod query;

pub use allowed::AllowedPairs;
pub use error::{CollisionError, PaddingError};
pub use model::{CollisionModel, EnvObject, Exceptions};
pub use query::{Clearance, CollisionScratch, SegmentCheck, Witness};
