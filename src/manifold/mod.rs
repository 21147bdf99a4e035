//! Implicit manifolds {x : F(x) = 0}: the [`Constraint`] trait, Newton
//! projection, tangent charts and the atlas that collects them.
//!
//! After Jaillet and Porta, "Path planning under kinematic constraints by rapidly
//! exploring manifolds", IEEE T-RO 29(1), 2013, and Kingston, Moll and Kavraki,
//! "Exploring implicit spaces for constrained sampling-based planning", IJRR 2019.
//!
//! Owns: the constraint abstraction and its caller-owned [`Workspace`], the projections,
//! charts, the atlas and the nearest-neighbour index. It imports no other module of the
//! crate: robots, tasks and planners build on it.
// Numeric kernels index several arrays in lockstep, and `!(a <= b)` is the
// deliberate NaN-rejecting form of a tolerance test.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]
pub mod atlas;
pub mod bounded;
pub mod chart;
pub mod constraint;
pub mod error;
pub mod index;
pub mod kdtree;
mod linalg;
pub mod params;
pub mod project;

pub use atlas::Atlas;
pub use bounded::{project_bounded, project_centred, project_weighted, BoundedOptions, Scaled};
pub use chart::{null_space_into, Chart, ChartScratch, Halfspace};
pub use constraint::{
    fd_jacobian, fd_jacobian_into, residual_norm, Constraint, Fixed, Unconstrained, WithLocks,
    Workspace,
};
pub use error::{ChartError, ParamsError};
pub use index::PointIndex;
pub use linalg::{gram, mul, mul_transpose};
pub use params::AtlasParams;
pub use project::{project, ProjectOptions, ProjectOutcome, ProjectScratch, ProjectStop};
