//! Workspace sweeps (FOLD-TASK.md 6): for every folding-line position x_f (and, in a 2D
//! sweep, a second quantity: the fold line's yaw or the garment's distance from the
//! robot) and every relaxation case, whether the complete fold can be planned.
//!
//! A cell is one (x_f, second value, case). Cells are independent: each builds its own
//! task and runs the planner with a seed derived from the sweep seed and nothing else, so
//! the outcome of a cell does not depend on the thread that ran it, on the shard, or on
//! the other cells. A cell whose set-up or planner fails is recorded with the error, not
//! dropped; a panic inside a planner is caught and recorded the same way.

use std::fmt::Write as _;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

use rayon::prelude::*;

use crate::collision::AllowedPairs;
use crate::garment::FoldPath;
use crate::robot::Robot;
use crate::task::{build_path, FoldSpec, FoldTask};

/// The second axis of a 2D sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SecondAxis {
    /// The fold line's yaw, rad (`fold.yaw`).
    Yaw,
    /// The garment's near side from the torso axis, m (`garment.near_side`).
    NearSide,
}

impl SecondAxis {
    /// Column name in the CSV.
    pub fn name(self) -> &'static str {
        match self {
            SecondAxis::Yaw => "yaw_rad",
            SecondAxis::NearSide => "near_side",
        }
    }

    fn apply(self, spec: &mut FoldSpec, v: f64) {
        match self {
            SecondAxis::Yaw => spec.fold.yaw = v,
            SecondAxis::NearSide => spec.garment.near_side = v,
        }
    }
}

/// One cell of a sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cell {
    /// Position in the whole (unsharded) grid.
    pub index: usize,
    pub x_f: f64,
    /// Value on the second axis (2D sweeps).
    pub second: Option<f64>,
    /// Relaxation case 0..=3 (FOLD-TASK.md 3).
    pub case: u8,
}

/// What a planner made of one task: the number of plan states, or why there is no plan.
pub type Attempt = Result<usize, String>;

/// One attempt's part of a cell's budget: attempt `index` of `count` (case 2 makes one
/// attempt per fixed azimuth; the other cases one).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Share {
    pub index: usize,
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

/// The outcome of one cell.
#[derive(Debug, Clone, PartialEq)]
pub struct CellResult {
    pub cell: Cell,
    pub planner: String,
    pub feasible: bool,
    /// Why not (infeasible), or which fixed azimuth worked (case 2); empty otherwise.
    pub reason: String,
    /// Planning time of the cell, s (all fixed azimuths tried, in case 2).
    pub seconds: f64,
    /// Plan states (0 when infeasible).
    pub states: usize,
}

/// The cells of a grid, x_f outermost, then the second axis, then the case.
pub fn grid(x_f: &[f64], second: Option<&[f64]>, cases: &[u8]) -> Vec<Cell> {
    let seconds: Vec<Option<f64>> = match second {
        Some(v) => v.iter().map(|s| Some(*s)).collect(),
        None => vec![None],
    };
    let mut out = Vec::new();
    for &x in x_f {
        for &s in &seconds {
            for &case in cases {
                out.push(Cell {
                    index: out.len(),
                    x_f: x,
                    second: s,
                    case,
                });
            }
        }
    }
    out
}

/// Shard `i` of `n` (1-based): every n-th cell starting at the i-th, so each shard gets a
/// share of the expensive and the cheap regions of the grid. The shards of one grid are
/// disjoint and together hold every cell; their CSVs (header once), concatenated and
/// sorted by x_f, second value and case, are the whole sweep's.
pub fn shard(cells: Vec<Cell>, i: usize, n: usize) -> Vec<Cell> {
    cells.into_iter().filter(|c| c.index % n == i - 1).collect()
}

/// Parses an inclusive range "start:stop:step" into its values. The values are
/// start + k * step (not accumulated, so no drift), k = 0..=round((stop - start) / step),
/// rounded to 1e-9; `stop` must be reached to within 1e-6 of a step, and the step must be
/// at least 1e-6 (so rounding cannot merge two values).
pub fn parse_range(text: &str) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = text.split(':').collect();
    let [a, b, s] = parts.as_slice() else {
        return Err(format!(
            "'{text}': expected start:stop:step, e.g. -1.0:1.0:0.02"
        ));
    };
    let num = |t: &str, what: &str| -> Result<f64, String> {
        t.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("'{text}': {what} '{t}' is not a finite number"))
    };
    let (a, b, s) = (num(a, "start")?, num(b, "stop")?, num(s, "step")?);
    if s < 1e-6 || b < a {
        return Err(format!(
            "'{text}': expected start <= stop and a step of at least 1e-6"
        ));
    }
    if a == b {
        return Ok(vec![a]);
    }
    let k = (b - a) / s;
    if k > 100_000.0 {
        return Err(format!(
            "'{text}': {:.0} values; at most 100001",
            k.floor() + 1.0
        ));
    }
    let n = k.round();
    if (k - n).abs() > 1e-6 {
        return Err(format!(
            "'{text}': the step {s} does not divide stop - start = {} (that is {k:.4} steps)",
            b - a
        ));
    }
    Ok((0..=n as usize)
        .map(|k| {
            let v = a + k as f64 * s;
            // Print-friendly values: 0.30000000000000004 -> 0.3.
            (v * 1e9).round() / 1e9
        })
        .collect())
}

/// The fixed azimuths case 2 tries, in order (0 first, then growing in size, positive
/// before negative), within the half range: every 15 degrees.
pub fn azimuth_grid(half_range: f64) -> Vec<f64> {
    let step = 15f64.to_radians();
    let mut out = vec![0.0];
    let mut k = 1.0;
    while k * step <= half_range + 1e-12 {
        out.push(k * step);
        out.push(-k * step);
        k += 1.0;
    }
    out
}

/// What one sweep needs besides its cells.
pub struct SweepSetup {
    pub robot: Arc<Robot>,
    pub allowed: AllowedPairs,
    /// The base problem; each cell changes x_f, the second axis and the case.
    pub spec: FoldSpec,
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
        allowed: AllowedPairs,
        spec: FoldSpec,
        second: Option<SecondAxis>,
        planner: &str,
    ) -> Result<SweepSetup, String> {
        let path = build_path(&spec).map_err(|e| e.to_string())?;
        Ok(SweepSetup {
            robot,
            allowed,
            spec,
            second,
            planner: planner.to_string(),
            path,
        })
    }
}

/// The task of a cell with the fixed azimuth `azimuth` (case 2), or why it cannot be set
/// up (e.g. a garment moved off the table).
pub fn cell_task(setup: &SweepSetup, cell: &Cell, azimuth: f64) -> Result<FoldTask, String> {
    let mut spec = setup.spec.clone();
    spec.fold.x_f = cell.x_f;
    if let (Some(axis), Some(v)) = (setup.second, cell.second) {
        axis.apply(&mut spec, v);
    }
    spec.set_case(cell.case).map_err(|e| e.to_string())?;
    spec.relax.azimuth_fixed = azimuth;
    spec.validate()?;
    FoldTask::new(
        setup.robot.clone(),
        &setup.allowed,
        spec,
        setup.path.clone(),
    )
    .map_err(|e| e.to_string())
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
    let azimuths = if cell.case == 2 {
        azimuth_grid(setup.spec.relax.azimuth_half_range)
    } else {
        vec![0.0]
    };
    let mut reasons = Vec::new();
    let mut outcome = None;
    for (index, &a) in azimuths.iter().enumerate() {
        let share = Share {
            index,
            count: azimuths.len(),
        };
        let attempt = match cell_task(setup, cell, a) {
            Err(e) => Err(format!("error: {e}")),
            Ok(task) => {
                let task = Arc::new(task);
                match catch_unwind(AssertUnwindSafe(|| plan(&task, share))) {
                    Ok(r) => r,
                    Err(p) => {
                        let msg = p
                            .downcast_ref::<String>()
                            .cloned()
                            .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                            .unwrap_or_else(|| "unknown".into());
                        Err(format!("error: the planner panicked: {msg}"))
                    }
                }
            }
        };
        match attempt {
            Ok(states) => {
                outcome = Some((states, a));
                break;
            }
            Err(why) => {
                let setup_error = why.starts_with("error: ");
                reasons.push((a, why));
                if setup_error {
                    break;
                }
            }
        }
    }
    let seconds = clock.elapsed().as_secs_f64();
    let (feasible, reason, states) = match outcome {
        Some((states, a)) => {
            let reason = if cell.case == 2 {
                format!("azimuth fixed at {:.0} deg", a.to_degrees())
            } else {
                String::new()
            };
            (true, reason, states)
        }
        None if reasons.iter().any(|(_, r)| r.starts_with("error: ")) && cell.case == 2 => {
            let (a, r) = reasons
                .iter()
                .find(|(_, r)| r.starts_with("error: "))
                .expect("checked");
            (
                false,
                format!("{r} (with the azimuth fixed at {:.0} deg)", a.to_degrees()),
                0,
            )
        }
        None if cell.case == 2 && reasons.len() > 1 => {
            let tried: Vec<String> = reasons
                .iter()
                .map(|(a, _)| format!("{:.0}", a.to_degrees()))
                .collect();
            (
                false,
                format!(
                    "no fixed azimuth of {{{}}} deg plans; at 0: {}",
                    tried.join(", "),
                    reasons[0].1
                ),
                0,
            )
        }
        None => (false, reasons.pop().map(|r| r.1).unwrap_or_default(), 0),
    };
    CellResult {
        cell: *cell,
        planner: setup.planner.clone(),
        feasible,
        reason,
        seconds,
        states,
    }
}

/// Runs `cells` on `jobs` threads; `progress` is called after each cell (from any
/// thread). Results come back in the order of `cells`. `cancel` stops the sweep: the cells
/// not yet started are skipped and `None` is returned.
pub fn run_sweep<P, F>(
    setup: &SweepSetup,
    cells: &[Cell],
    jobs: usize,
    plan: &P,
    progress: &F,
    cancel: Option<&AtomicBool>,
) -> Result<Option<Vec<CellResult>>, String>
where
    P: Fn(&Arc<FoldTask>, Share) -> Attempt + Sync,
    F: Fn(&CellResult) + Sync,
{
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
        .map_err(|e| format!("cannot start {jobs} threads: {e}"))?;
    let results: Vec<Option<CellResult>> = pool.install(|| {
        cells
            .par_iter()
            .map(|cell| {
                if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                    return None;
                }
                let r = run_cell(setup, cell, plan);
                progress(&r);
                Some(r)
            })
            .collect()
    });
    if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
        return Ok(None);
    }
    Ok(results.into_iter().collect())
}

/// The CSV of a sweep: `x_f,case,planner,feasible,reason,seconds,states` (then the second
/// axis's column in a 2D sweep: `yaw_rad` or `near_side`), one row per cell, in grid
/// order. Reasons are quoted, on one line, with `"` turned into `'`.
pub fn csv(results: &[CellResult], second: Option<SecondAxis>, header: bool) -> String {
    let mut out = String::new();
    if header {
        out.push_str("x_f,case,planner,feasible,reason,seconds,states");
        if let Some(a) = second {
            out.push(',');
            out.push_str(a.name());
        }
        out.push('\n');
    }
    for r in results {
        let _ = write!(
            out,
            "{},{},{},{},\"{}\",{:.4},{}",
            r.cell.x_f,
            r.cell.case,
            r.planner,
            r.feasible,
            r.reason.replace('"', "'").replace(['\n', '\r'], " "),
            r.seconds,
            r.states
        );
        if let Some(v) = r.cell.second {
            let _ = write!(out, ",{v}");
        }
        out.push('\n');
    }
    out
}

/// The feasible x_f intervals of one case (and second-axis value) over the grid `x_f`:
/// maximal runs of consecutive grid values whose cells were run and are feasible, as
/// (first, last). A grid value without a result (another shard's) breaks a run.
pub fn feasible_ranges(
    results: &[CellResult],
    x_f: &[f64],
    case: u8,
    second: Option<f64>,
) -> Vec<(f64, f64)> {
    let feasible = |x: f64| {
        results.iter().any(|r| {
            r.feasible && r.cell.case == case && r.cell.second == second && r.cell.x_f == x
        })
    };
    let mut out: Vec<(f64, f64)> = Vec::new();
    let mut open: Option<(f64, f64)> = None;
    for &x in x_f {
        match (feasible(x), open) {
            (true, None) => open = Some((x, x)),
            (true, Some((a, _))) => open = Some((a, x)),
            (false, Some(o)) => {
                out.push(o);
                open = None;
            }
            (false, None) => {}
        }
    }
    out.extend(open);
    out
}
