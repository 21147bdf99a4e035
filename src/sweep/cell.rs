//! One cell of a sweep: its task, its share of the budget, and its recorded outcome.

use std::fmt;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Arc;
use std::time::Instant;

use super::grid::{azimuth_grid, Cell, SecondAxis};
use crate::garment::FoldPath;
use crate::robot::Robot;
use crate::robot::Srdf;
use crate::task::{build_path, FoldSpec, FoldTask, TaskError};

/// What a planner made of one task: the number of plan states, or why there is no plan
/// (the planner's own reason, as text: the sweep records it and never branches on it).
pub type Attempt = Result<usize, String>;

/// One attempt's part of a cell's budget: attempt `index` of `count` (case 2 makes one
/// attempt per fixed azimuth; the other cases one).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Share {
    /// This attempt, 0-based.
    pub index: usize,
    /// Attempts sharing the cell's budget.
    pub count: usize,
}

impl Share {
    /// The whole budget.
    pub const WHOLE: Share = Share { index: 0, count: 1 };

    /// This attempt's part of `total` whole units (sample batches): total / count, one
    /// more for the first total % count attempts, and at least one; the parts add up to
    /// `total` whenever total >= count.
    pub fn of(self, total: u64) -> u64 {
        let n = self.count.max(1) as u64;
        (total / n + u64::from((self.index as u64) < total % n)).max(1)
    }

    /// This attempt's part of a continuous budget (seconds).
    pub fn fraction(self) -> f64 {
        1.0 / self.count.max(1) as f64
    }
}

/// Why a cell has no plan.
#[derive(Debug, Clone, PartialEq)]
pub enum CellFailure {
    /// The cell's task could not be built (a garment moved off the table, a value out of
    /// range); `azimuth` is case 2's fixed azimuth it was built with.
    Setup {
        /// The task error's sentence.
        error: String,
        /// Case 2's fixed azimuth, rad.
        azimuth: Option<f64>,
    },
    /// The planner panicked (caught, so the sweep goes on).
    Panic {
        /// The panic message.
        message: String,
        /// Case 2's fixed azimuth, rad.
        azimuth: Option<f64>,
    },
    /// The planner ran and found no plan.
    NoPlan(String),
    /// Case 2: no fixed azimuth of the grid plans; the reason at azimuth 0.
    NoFixedAzimuth {
        /// The fixed azimuths tried, rad.
        tried: Vec<f64>,
        /// The planner's reason at azimuth 0.
        at_zero: String,
    },
}

impl CellFailure {
    /// A set-up error or a panic (an error of the cell, not a planning outcome).
    pub fn is_error(&self) -> bool {
        matches!(self, CellFailure::Setup { .. } | CellFailure::Panic { .. })
    }
}

fn with_azimuth(f: &mut fmt::Formatter<'_>, azimuth: Option<f64>) -> fmt::Result {
    match azimuth {
        Some(a) => write!(f, " (with the azimuth fixed at {:.0} deg)", a.to_degrees()),
        None => Ok(()),
    }
}

impl fmt::Display for CellFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CellFailure::Setup { error, azimuth } => {
                write!(f, "error: {error}")?;
                with_azimuth(f, *azimuth)
            }
            CellFailure::Panic { message, azimuth } => {
                write!(f, "error: the planner panicked: {message}")?;
                with_azimuth(f, *azimuth)
            }
            CellFailure::NoPlan(reason) => f.write_str(reason),
            CellFailure::NoFixedAzimuth { tried, at_zero } => {
                let tried: Vec<String> = tried
                    .iter()
                    .map(|a| format!("{:.0}", a.to_degrees()))
                    .collect();
                write!(
                    f,
                    "no fixed azimuth of {{{}}} deg plans; at 0: {at_zero}",
                    tried.join(", ")
                )
            }
        }
    }
}

/// The outcome of one cell.
#[derive(Debug, Clone, PartialEq)]
pub struct CellResult {
    /// The cell.
    pub cell: Cell,
    /// Planner name (the CSV's column).
    pub planner: String,
    /// Whether a verified plan was found.
    pub feasible: bool,
    /// Why not, when infeasible.
    pub failure: Option<CellFailure>,
    /// Case 2: the fixed azimuth that planned, rad.
    pub azimuth: Option<f64>,
    /// Planning time of the cell, s (all fixed azimuths tried, in case 2).
    pub seconds: f64,
    /// Plan states (0 when infeasible).
    pub states: usize,
}

impl CellResult {
    /// The CSV's reason: why not (infeasible), which fixed azimuth worked (case 2), or
    /// empty.
    pub fn reason(&self) -> String {
        match (&self.failure, self.azimuth) {
            (Some(f), _) => f.to_string(),
            (None, Some(a)) => format!("azimuth fixed at {:.0} deg", a.to_degrees()),
            (None, None) => String::new(),
        }
    }
}

/// What one sweep needs besides its cells.
#[derive(Clone)]
pub struct SweepSetup {
    /// The robot.
    pub robot: Arc<Robot>,
    /// Its semantic description (collision matrix, home pose).
    pub srdf: Srdf,
    /// The base problem; each cell changes x_f, the second axis and the case.
    pub spec: FoldSpec,
    /// The second axis of a 2D sweep.
    pub second: Option<SecondAxis>,
    /// Planner name for the CSV.
    pub planner: String,
    /// The fold path in the fold plane: it depends on the garment and the path model,
    /// not on where the fold line lies or on the case, so one serves every cell.
    path: Arc<dyn FoldPath>,
}

impl SweepSetup {
    /// Solves the base problem's fold path once.
    pub fn new(
        robot: Arc<Robot>,
        srdf: Srdf,
        spec: FoldSpec,
        second: Option<SecondAxis>,
        planner: &str,
    ) -> Result<SweepSetup, TaskError> {
        let path = build_path(&spec)?;
        Ok(SweepSetup {
            robot,
            srdf,
            spec,
            second,
            planner: planner.to_string(),
            path,
        })
    }

    /// The same setup with the fold line's yaw set to `yaw` (rad), for a sweep over a
    /// third axis: the fold path lies in the fold plane and does not depend on it.
    pub fn with_yaw(&self, yaw: f64) -> SweepSetup {
        let mut s = self.clone();
        let before = s.spec.fold_frame();
        s.spec.fold.yaw = yaw;
        // A fold sequence turns as a whole: its later lines keep their places on the garment.
        s.spec.carry_later_folds(&before);
        s
    }
}

/// The task of a cell with the fixed azimuth `azimuth` (case 2), or why it cannot be set
/// up (e.g. a garment moved off the table).
pub fn cell_task(setup: &SweepSetup, cell: &Cell, azimuth: f64) -> Result<FoldTask, TaskError> {
    let mut spec = setup.spec.clone();
    let before = spec.fold_frame();
    spec.fold.x_f = cell.x_f;
    if let (Some(axis), Some(v)) = (setup.second, cell.second) {
        axis.apply(&mut spec, v);
    }
    // A fold sequence moves as a whole: its later lines keep their places on the garment.
    spec.carry_later_folds(&before);
    spec.set_case(cell.case);
    spec.relax.azimuth_fixed = azimuth;
    FoldTask::new(setup.robot.clone(), &setup.srdf, spec, setup.path.clone())
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<String>()
        .cloned()
        .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_else(|| "unknown".into())
}

/// Runs one cell: builds its task(s) and calls `plan` (case 2: once per fixed azimuth of
/// [`azimuth_grid`] until one plans). `plan` gets the task and its [`Share`] of the cell's
/// budget (the whole, or one part per fixed azimuth in case 2, so that every case spends
/// the same effort per cell). Errors and panics become infeasible cells whose reason says
/// so (in case 2 the first error is the reason, with its azimuth).
pub fn run_cell<P>(setup: &SweepSetup, cell: &Cell, plan: &P) -> CellResult
where
    P: Fn(&Arc<FoldTask>, Share) -> Attempt + Sync,
{
    let clock = Instant::now();
    let fixed = cell.case.fixes_azimuth();
    let azimuths = if fixed {
        azimuth_grid(setup.spec.relax.azimuth_half_range)
    } else {
        vec![0.0]
    };
    let label = |a: f64| fixed.then_some(a);
    let mut failures: Vec<CellFailure> = Vec::new();
    let mut planned = None;
    for (index, &a) in azimuths.iter().enumerate() {
        let share = Share {
            index,
            count: azimuths.len(),
        };
        let failure = match cell_task(setup, cell, a) {
            Err(e) => CellFailure::Setup {
                error: e.to_string(),
                azimuth: label(a),
            },
            Ok(task) => {
                let task = Arc::new(task);
                match catch_unwind(AssertUnwindSafe(|| plan(&task, share))) {
                    Ok(Ok(states)) => {
                        planned = Some((states, a));
                        break;
                    }
                    Ok(Err(reason)) => CellFailure::NoPlan(reason),
                    Err(p) => CellFailure::Panic {
                        message: panic_message(p.as_ref()),
                        azimuth: label(a),
                    },
                }
            }
        };
        let stop = failure.is_error();
        failures.push(failure);
        if stop {
            break;
        }
    }
    let seconds = clock.elapsed().as_secs_f64();
    let (feasible, failure, azimuth, states) = match planned {
        Some((states, a)) => (true, None, label(a), states),
        None => {
            let failure = if let Some(i) = failures.iter().position(CellFailure::is_error) {
                failures.swap_remove(i)
            } else if failures.len() > 1 {
                CellFailure::NoFixedAzimuth {
                    tried: azimuths[..failures.len()].to_vec(),
                    at_zero: failures[0].to_string(),
                }
            } else {
                failures
                    .pop()
                    .unwrap_or_else(|| CellFailure::NoPlan(String::new()))
            };
            (false, Some(failure), None, 0)
        }
    };
    CellResult {
        cell: *cell,
        planner: setup.planner.clone(),
        feasible,
        failure,
        azimuth,
        seconds,
        states,
    }
}
