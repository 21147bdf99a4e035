//! The steps of a fold (FOLD-TASK.md 3): which coordinates each step holds, lets move
//! and follows.

/// The steps of a fold (FOLD-TASK.md 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum StepKind {
    /// Free-space motion to the start of the grasp slide.
    Approach,
    /// d_f 0 -> 1: the finger slides under the edge.
    Grasp,
    /// p 0 -> 1 along the fold path.
    Fold,
    /// d_f 1 -> 0 at p = 1: the finger withdraws from under the laid edge.
    Release,
}

impl StepKind {
    /// The step's name (`approach`, `grasp`, `fold`, `release`).
    pub fn name(self) -> &'static str {
        match self {
            StepKind::Approach => "approach",
            StepKind::Grasp => "grasp",
            StepKind::Fold => "fold",
            StepKind::Release => "release",
        }
    }
}

/// How a coordinate behaves within a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Lock {
    /// Free within the step's range.
    Free,
    /// Held at this value.
    At(f64),
    /// Held at the value it has at the start of the step (the azimuth during the fold).
    Inherited,
}

/// One step: ranges and locks of every coordinate, and the progress coordinate that must
/// move monotonically (grasp: d_f up; fold: p up; release: d_f down).
#[derive(Debug, Clone)]
pub struct Step {
    /// Which step.
    pub kind: StepKind,
    /// Lower bound of every coordinate in this step.
    pub lower: Vec<f64>,
    /// Upper bound of every coordinate in this step.
    pub upper: Vec<f64>,
    /// How each coordinate behaves in this step.
    pub locks: Vec<Lock>,
    /// Index of the monotone progress coordinate, if any.
    pub progress: Option<usize>,
    /// Whether the progress coordinate increases (else it decreases).
    pub increasing: bool,
    /// Whether the closure constraint applies (grasp, fold and release; the approach is a
    /// free-space motion of the robot joints).
    pub closed: bool,
}

impl Step {
    /// (index, value) of every lock for a step that starts at `start`.
    pub fn lock_values(&self, start: &[f64]) -> Vec<(usize, f64)> {
        self.locks
            .iter()
            .enumerate()
            .filter_map(|(i, l)| match l {
                Lock::Free => None,
                Lock::At(v) => Some((i, *v)),
                Lock::Inherited => Some((i, start[i])),
            })
            .collect()
    }
}
