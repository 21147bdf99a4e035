//! Workspace sweeps (FOLD-TASK.md 6): for every folding-line position x_f (and, in a 2D
//! sweep, a second quantity: the fold line's yaw or the garment's distance from the
//! robot) and every relaxation case, whether the complete fold can be planned.
//!
//! A cell is one (x_f, second value, case). Cells are independent: each builds its own
//! task and runs the planner with a seed derived from the sweep seed and nothing else, so
//! the outcome of a cell does not depend on the thread that ran it, on the shard, or on
//! the other cells. A cell whose set-up or planner fails is recorded with the error, not
//! dropped; a panic inside a planner is caught and recorded the same way.
//!
//! Owns: grids and shards, cells and their budgets, the parallel run, the records (CSV,
//! feasible ranges), and the volume of the feasible set over (x_f, near side, yaw) by
//! adaptive refinement ([`volume`]). It drives a planner given as a closure (the fold pipeline or the IK
//! baseline) and knows nothing of plotting or the CLI.

mod cell;
mod grid;
mod planners;
mod record;
mod run;
mod starter;
pub mod volume;
mod volume_run;

pub use cell::{cell_task, run_cell, Attempt, CellFailure, CellResult, Share, SweepSetup};
pub use grid::{
    azimuth_grid, grid, grid_values, shard, Cell, RangeError, SecondAxis, AZIMUTH_GRID_STEP,
    MAX_VALUES, MIN_STEP,
};
pub use planners::{baseline_planner, pipeline_planner, CellPlanner, SWEEP_MANIFOLD_ITERATIONS};
pub use record::{csv, feasible_ranges};
pub use run::run_sweep;
pub use starter::{starter_problem, Starter, StarterError, StarterOptions};
pub use volume_run::{shard_points, VolumeSetup};
