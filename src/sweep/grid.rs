//! The grid of a sweep: its cells (x_f, second-axis value, relaxation case), inclusive
//! value ranges without drift, shards, and the fixed azimuths of case 2.

use thiserror::Error;

use crate::task::{FoldSpec, RelaxCase};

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

    /// Sets this axis's quantity of `spec` to `v` (rad or m).
    pub fn apply(self, spec: &mut FoldSpec, v: f64) {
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
    /// Folding-line position, m.
    pub x_f: f64,
    /// Value on the second axis (2D sweeps).
    pub second: Option<f64>,
    /// Relaxation case (FOLD-TASK.md 3).
    pub case: RelaxCase,
}

/// The cells of a grid, x_f outermost, then the second axis, then the case.
pub fn grid(x_f: &[f64], second: Option<&[f64]>, cases: &[RelaxCase]) -> Vec<Cell> {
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

/// Smallest step of [`grid_values`]: smaller steps could be merged by its rounding.
pub const MIN_STEP: f64 = 1e-6;

/// Most values [`grid_values`] returns.
pub const MAX_VALUES: usize = 100_001;

/// Why [`grid_values`] refused a range.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RangeError {
    /// A bound or the step is not finite.
    #[error("start, stop and step must be finite numbers")]
    NotFinite,
    /// stop < start or the step is below [`MIN_STEP`].
    #[error("expected start <= stop and a step of at least 1e-6")]
    Empty,
    /// More than [`MAX_VALUES`] values.
    #[error("{values:.0} values; at most 100001")]
    TooMany {
        /// How many values the range would have.
        values: f64,
    },
    /// The step does not divide the span.
    #[error("the step {step} does not divide stop - start = {span} (that is {steps:.4} steps)")]
    NotDivisible {
        /// The step.
        step: f64,
        /// stop - start.
        span: f64,
        /// span / step.
        steps: f64,
    },
}

/// The values of the inclusive range start, start + step, ..., stop: start + k * step (not
/// accumulated, so no drift), k = 0..=round((stop - start) / step), rounded to 1e-9.
/// `stop` must be reached to within 1e-6 of a step, and the step must be at least
/// [`MIN_STEP`] (so rounding cannot merge two values).
pub fn grid_values(start: f64, stop: f64, step: f64) -> Result<Vec<f64>, RangeError> {
    if !(start.is_finite() && stop.is_finite() && step.is_finite()) {
        return Err(RangeError::NotFinite);
    }
    if step < MIN_STEP || stop < start {
        return Err(RangeError::Empty);
    }
    if start == stop {
        return Ok(vec![start]);
    }
    let k = (stop - start) / step;
    if k > (MAX_VALUES - 1) as f64 {
        return Err(RangeError::TooMany {
            values: k.floor() + 1.0,
        });
    }
    let n = k.round();
    if (k - n).abs() > 1e-6 {
        return Err(RangeError::NotDivisible {
            step,
            span: stop - start,
            steps: k,
        });
    }
    Ok((0..=n as usize)
        .map(|k| {
            let v = start + k as f64 * step;
            // Print-friendly values: 0.30000000000000004 -> 0.3.
            (v * 1e9).round() / 1e9
        })
        .collect())
}

/// Spacing of the fixed azimuths case 2 tries, rad (15 deg: five values over the CloPeMa
/// finger's +-30 deg azimuth range, each a whole planning attempt).
pub const AZIMUTH_GRID_STEP: f64 = 15.0 * std::f64::consts::PI / 180.0;

/// The fixed azimuths case 2 tries, in order (0 first, then growing in size, positive
/// before negative), within the half range: every [`AZIMUTH_GRID_STEP`].
pub fn azimuth_grid(half_range: f64) -> Vec<f64> {
    let mut out = vec![0.0];
    let mut k = 1.0;
    while k * AZIMUTH_GRID_STEP <= half_range + 1e-12 {
        out.push(k * AZIMUTH_GRID_STEP);
        out.push(-k * AZIMUTH_GRID_STEP);
        k += 1.0;
    }
    out
}
