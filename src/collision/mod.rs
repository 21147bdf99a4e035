//! Collision checking with parry3d (f64): shapes from the URDF collision elements, the
//! environment (the table as a box), self-collision filtered by an allowed-pair matrix,
//! per-task exceptions, state and straight-segment checks, and clearance.
//!
//! A bounding-sphere pre-test in world coordinates rejects far pairs before any narrow
//! phase query, so a collision-free state costs little more than one sphere test per pair;
//! where the spheres overlap, bounding capsules (and, against the environment, the
//! separation along the object's axes) reject most of the rest (the `capsule` module).
//!
//! Owns: collision shapes, allowed pairs, environment objects, padding, the queries, the
//! shapes as triangle meshes for drawing. Reads
//! link poses from [`crate::robot`] and walks segments by the one motion rule
//! ([`crate::planner::motion`], a leaf); it must never import the task, the garment, the
//! planners or anything above them.

mod allowed;
mod capsule;
mod error;
mod model;
mod query;
mod render;

pub use allowed::AllowedPairs;
pub use error::{CollisionError, PaddingError};
pub use model::{CollisionModel, EnvObject, Exceptions};
pub use query::{Clearance, CollisionScratch, SegmentCheck, Witness};
pub use render::TriangleMesh;
