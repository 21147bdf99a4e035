//! What a planning run did and why it stopped.
use serde::{Deserialize, Serialize};

/// Why a planner stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum StopReason {
    /// A path was found.
    Solved,
    /// The time budget was spent.
    TimeLimit,
    /// The iteration budget was spent.
    IterationLimit,
    /// The atlas reached its maximum number of charts.
    ChartLimit,
}

/// Counters of one planning run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PlannerStats {
    /// Iterations (samples drawn).
    pub iterations: usize,
    /// Tree nodes, both trees.
    pub nodes: usize,
    /// Charts in the atlas (0 for the projection planner).
    pub charts: usize,
    /// Newton solves (psi or projection).
    pub projections: usize,
    /// Wall-clock seconds.
    pub seconds: f64,
    /// Why it stopped.
    pub stop: StopReason,
    /// The path of a first run failed its refinement and this is a second run's
    /// ([`super::PlannerOptions::defer_refinement`]); the counters are the second run's,
    /// the seconds both runs'.
    #[serde(default)]
    pub replanned: bool,
}
