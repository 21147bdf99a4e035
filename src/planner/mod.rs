//! Generic constrained planning on a [`Space`]: AtlasRRT (single tree and connect,
//! Jaillet and Porta, T-RO 2013), a projection RRT-Connect (CBiRRT-like; Berenson et
//! al., ICRA 2009), post-processing that keeps paths on the manifold, and an independent
//! path check.
//!
//! Owns: the planning space (constraint, bounds, locks, wrapped and monotone
//! coordinates, validity, metric), the search trees, the planners, their options and
//! typed failures. Knows nothing of robots, garments or folds: it must never import
//! `task`, `robot`, `garment`, `collision`, `fold`, `baseline`, `sweep` or the CLI
//! (`tests/architecture.rs` enforces this). Its only dependency inside the crate is
//! [`crate::manifold`].
// Numeric kernels index several arrays in lockstep, and `!(a <= b)` is the
// deliberate NaN-rejecting form of a tolerance test.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]
pub mod atlas_rrt;
pub mod convex_topp;
pub mod geodesic;
pub mod motion;
pub mod path_check;
pub mod postprocess;
pub mod projection_rrt;
mod rrt;
pub mod space;
pub mod spline;
pub mod stats;
pub mod toppra;
mod tree;

pub use atlas_rrt::AtlasRrt;
pub use motion::{max_abs_diff, segment_interior, segment_parts, SegmentWalk};
pub use path_check::{check_path, check_query, CheckOptions, CheckReport, Violation};
pub use projection_rrt::ProjectionRrt;
pub use space::{
    EuclideanMetric, Metric, Space, SpaceBuilder, SpaceError, SpaceScratch, StateValidity,
};
pub use stats::{PlannerStats, StopReason};

use crate::manifold::{AtlasParams, ChartError, ParamsError};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use std::time::{Duration, Instant};
use thiserror::Error;

/// A set of goal states: a predicate and a sampler of valid on-manifold goals.
pub trait GoalSet: Send + Sync {
    /// True if `x` reaches the goal.
    fn is_satisfied(&self, x: &[f64]) -> bool;
    /// Writes a goal state into `out`; false if this attempt produced none.
    /// States that are off the manifold or invalid are discarded by the planner.
    fn sample(&self, rng: &mut ChaCha8Rng, out: &mut [f64]) -> bool;
}

/// What to reach.
#[derive(Clone)]
pub enum Goal {
    /// One goal state.
    State(Vec<f64>),
    /// A goal set (several goal roots are sampled).
    Set(Arc<dyn GoalSet>),
}

/// When long work must stop: a moment on the monotonic clock, or never. Loops look at
/// it and give up once it has passed; it only ever stops work, never changes a result
/// found before it.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Deadline(Option<Instant>);

impl Deadline {
    /// No deadline.
    pub const NEVER: Deadline = Deadline(None);

    /// `seconds` from `start` (never, if that is beyond the clock's range or not finite).
    pub fn after(start: Instant, seconds: f64) -> Deadline {
        Deadline(
            Duration::try_from_secs_f64(seconds)
                .ok()
                .and_then(|d| start.checked_add(d)),
        )
    }

    /// True once the deadline has passed.
    pub fn passed(&self) -> bool {
        self.0.is_some_and(|t| Instant::now() >= t)
    }

    /// Seconds left (0 once passed, infinite without a deadline).
    pub fn remaining(&self) -> f64 {
        self.0.map_or(f64::INFINITY, |t| {
            t.saturating_duration_since(Instant::now()).as_secs_f64()
        })
    }
}

/// Limits of one planning run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Budget {
    /// Wall-clock limit in seconds (only ever stops the search; never changes the path).
    pub seconds: f64,
    /// Maximum iterations.
    pub iterations: usize,
    /// Maximum number of charts (atlas planners).
    pub max_charts: usize,
}

impl Default for Budget {
    fn default() -> Self {
        Self {
            seconds: 5.0,
            iterations: 1_000_000,
            max_charts: 20_000,
        }
    }
}

/// Default [`PlannerOptions::goal_bias`]: OMPL's RRT default (0.05).
pub const GOAL_BIAS: f64 = 0.05;

/// Default [`PlannerOptions::goal_samples`]: goal roots drawn from a goal set before the
/// search (a few roots spread the goal tree; the first tranche's choice).
pub const GOAL_SAMPLES: usize = 4;

/// Default [`PlannerOptions::ambient_fraction`].
pub const AMBIENT_FRACTION: f64 = 0.25;

/// Settings shared by the planners.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlannerOptions {
    /// epsilon, rho, alpha, delta, lambda, exploration.
    pub params: AtlasParams,
    /// Time, iterations, charts.
    pub budget: Budget,
    /// RNG seed: the same seed gives the same path.
    pub seed: u64,
    /// Longest extension towards a random sample (geodesic length); infinity = until
    /// reached or blocked.
    pub range: f64,
    /// Probability of steering towards the goal (single-tree planners).
    pub goal_bias: f64,
    /// Goal roots sampled from a goal set at the start (connect planners).
    pub goal_samples: usize,
    /// Insert projected points so that every straight segment of the returned
    /// path meets the tolerance at the check resolution.
    pub densify: bool,
    /// Atlas planners: fraction of targets drawn uniformly in the bounds (as the
    /// projection planner does) instead of from a chart. Ambient targets restore
    /// the Voronoi bias of RRT towards unexplored regions, which chart sampling
    /// loses in higher dimensions; 0 (with `adaptive_targets` off) is the paper's
    /// sampling.
    pub ambient_fraction: f64,
    /// Atlas connect planner: targets drawn where the extensions towards them have
    /// advanced. (1) A chart target drawn from a chart that holds no node of the extending
    /// tree (one that pulls this tree into the other's region) is kept with probability
    /// (advanced + 1) / (tried + 1), the observed rate at which the extensions towards such
    /// targets added a node, and otherwise drawn again from the extending tree's own
    /// charts: where the trees see each other such targets advance and are all kept;
    /// where obstacles part the trees (the sphere's walls) most are trapped at once and
    /// each tree grows its own frontier instead. (2) The share of ambient targets is
    /// `ambient_fraction` weighted by the rates at which the extensions towards ambient and
    /// towards chart targets advanced, each starting from 20 pseudo-extensions that did
    /// (so it moves only once evidence accumulates). False draws the targets as before:
    /// `ambient_fraction` of them in the bounds, the rest from the whole atlas (the
    /// paper's and OMPL's chart sampler).
    #[serde(default = "adaptive_targets_default")]
    pub adaptive_targets: bool,
    /// With `densify`: an edge that needs a split is taken if its straight segment is
    /// valid at twice the parts it is otherwise checked at (the points where the refined
    /// pieces are checked, to within the chord's distance from the manifold), and its
    /// refined motion (projected midpoints and the pieces between them) is checked once,
    /// on the path found; an edge that needs no split is checked as without this option.
    /// If the path's refinement then fails, the planner plans again from the same seed,
    /// within what is left of the time budget, checking each split edge's refined motion
    /// as it is added (the path is then that run's, and its statistics say so). False
    /// checks every split edge's refined motion as it is added.
    #[serde(default = "defer_refinement_default")]
    pub defer_refinement: bool,
}

/// Default of [`PlannerOptions::defer_refinement`] (also for options serialised before
/// the field existed).
fn defer_refinement_default() -> bool {
    true
}

/// Default of [`PlannerOptions::adaptive_targets`] (also for options serialised before
/// the field existed).
fn adaptive_targets_default() -> bool {
    true
}

impl Default for PlannerOptions {
    fn default() -> Self {
        Self {
            params: AtlasParams::default(),
            budget: Budget::default(),
            seed: 0,
            range: f64::INFINITY,
            goal_bias: GOAL_BIAS,
            goal_samples: GOAL_SAMPLES,
            densify: true,
            ambient_fraction: AMBIENT_FRACTION,
            adaptive_targets: adaptive_targets_default(),
            defer_refinement: defer_refinement_default(),
        }
    }
}

/// A solved query.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanResult {
    /// States from start to goal (wrapped angles in range).
    pub path: Vec<Vec<f64>>,
    /// What the search did.
    pub stats: PlannerStats,
}

/// Why no path is returned. Budget and chart-limit failures carry the counters.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlanError {
    /// Bad planner parameters.
    #[error(transparent)]
    Params(#[from] ParamsError),
    /// A state has the wrong length.
    #[error("the {what} has {got} coordinates but the space has {expected}.")]
    DimensionMismatch {
        /// "start" or "goal".
        what: &'static str,
        /// Space dimension.
        expected: usize,
        /// Length given.
        got: usize,
    },
    /// The start is not on the manifold.
    #[error("the start is off the manifold: ||F|| = {residual:e} exceeds the tolerance.")]
    StartOffManifold {
        /// ||F(start)|| (including locks).
        residual: f64,
    },
    /// The start violates a bound.
    #[error("the start has coordinate {coord} = {value} outside its bounds.")]
    StartOutOfBounds {
        /// Coordinate.
        coord: usize,
        /// Value.
        value: f64,
    },
    /// The start is not valid.
    #[error("the start state is invalid (in collision or otherwise refused).")]
    StartInvalid,
    /// The goal is not on the manifold.
    #[error("the goal is off the manifold: ||F|| = {residual:e} exceeds the tolerance.")]
    GoalOffManifold {
        /// ||F(goal)||.
        residual: f64,
    },
    /// The goal violates a bound.
    #[error("the goal has coordinate {coord} = {value} outside its bounds.")]
    GoalOutOfBounds {
        /// Coordinate.
        coord: usize,
        /// Value.
        value: f64,
    },
    /// The goal is not valid.
    #[error("the goal state is invalid (in collision or otherwise refused).")]
    GoalInvalid,
    /// A monotone coordinate would have to decrease.
    #[error("monotone coordinate {coord} is larger at the start than at the goal.")]
    GoalBehindStart {
        /// Coordinate.
        coord: usize,
    },
    /// The goal set gave no valid on-manifold state.
    #[error("the goal set produced no valid goal state in {tries} tries.")]
    NoGoalSample {
        /// Attempts made.
        tries: usize,
    },
    /// No chart could be made at the start or goal.
    #[error("no chart at the {what}: {source}")]
    Chart {
        /// "start" or "goal".
        what: &'static str,
        /// Why.
        source: ChartError,
    },
    /// Time or iterations ran out.
    #[error("no path within the budget ({} iterations, {} nodes, {} charts, {:.3} s, stopped by {:?}).", stats.iterations, stats.nodes, stats.charts, stats.seconds, stats.stop)]
    BudgetExhausted {
        /// Counters at the stop.
        stats: PlannerStats,
    },
    /// The atlas reached its chart limit.
    #[error("the atlas reached its limit of {} charts without a path ({} nodes).", stats.charts, stats.nodes)]
    ChartLimit {
        /// Counters at the stop.
        stats: PlannerStats,
    },
}

/// A planner on a [`Space`]: what the fold task and the benches call.
pub trait Planner {
    /// Plans from `start` to `goal`; a failure is a typed [`PlanError`].
    fn plan(&self, space: &Space, start: &[f64], goal: &Goal) -> Result<PlanResult, PlanError>;
}

impl Planner for AtlasRrt {
    fn plan(&self, space: &Space, start: &[f64], goal: &Goal) -> Result<PlanResult, PlanError> {
        AtlasRrt::plan(self, space, start, goal)
    }
}

impl Planner for ProjectionRrt {
    fn plan(&self, space: &Space, start: &[f64], goal: &Goal) -> Result<PlanResult, PlanError> {
        ProjectionRrt::plan(self, space, start, goal)
    }
}

/// The planners by name (CLI, benches).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum PlannerKind {
    /// Single-tree AtlasRRT with goal bias.
    Atlas,
    /// Bidirectional AtlasRRT (RRT-Connect on the atlas).
    AtlasConnect,
    /// Projection RRT-Connect.
    Projection,
}

impl PlannerKind {
    /// Parses "atlas", "atlas-connect" or "projection".
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "atlas" => Some(Self::Atlas),
            "atlas-connect" => Some(Self::AtlasConnect),
            "projection" => Some(Self::Projection),
            _ => None,
        }
    }

    /// The CLI name.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Atlas => "atlas",
            Self::AtlasConnect => "atlas-connect",
            Self::Projection => "projection",
        }
    }

    /// Plans with this planner.
    pub fn plan(
        &self,
        space: &Space,
        start: &[f64],
        goal: &Goal,
        opts: &PlannerOptions,
    ) -> Result<PlanResult, PlanError> {
        match self {
            Self::Atlas => AtlasRrt::single(opts.clone()).plan(space, start, goal),
            Self::AtlasConnect => AtlasRrt::connect(opts.clone()).plan(space, start, goal),
            Self::Projection => ProjectionRrt::new(opts.clone()).plan(space, start, goal),
        }
    }
}
