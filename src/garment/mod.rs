//! Garment model: linear, circular and physics-based fold paths (GARMENT-MODEL.md): the
//! elastica BVP, the folded state and h_m <-> eta, the four folding phases, the fold paths,
//! the displacement analysis and material designs, and the state of a garment folded
//! several times (sequence).
//!
//! Owns the garment's mechanics and nothing else: it imports no other module of the crate
//! (robots, tasks and planners use it, never the reverse) and draws no pictures (the CLI
//! does).

pub mod band;
pub mod branch;
pub mod branch_diagram;
pub mod bvp;
pub mod elastica;
pub mod error;
pub mod folded;
pub mod strip;

pub use error::GarmentError;
pub use folded::{estimate_eta, hm, FoldedState};
pub use strip::Strip;
pub mod continuation;
pub mod phases;
pub use phases::{FoldPhases, Phase, PhaseState};
pub mod path;
pub use path::{
    resample_by_arc_length, CircularPath, FoldPath, LinearPath, PathModel, PathPose, PhysicsPath,
    RaisedLanding,
};
pub mod displacement;
pub mod landing;
pub use displacement::{displacement, displacement_detail, displacement_table, Design, Execution};
pub mod design;
pub use design::{design_for_hm, design_for_range, DesignChoice};
pub mod sequence;
pub use sequence::{FoldLoop, GarmentFold, GarmentStack, LayerModel, MovingPart};
