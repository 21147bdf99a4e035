//! The records of a sweep: the CSV and the feasible x_f intervals per case.

use std::fmt::Write as _;

use super::cell::CellResult;
use super::grid::SecondAxis;
use crate::task::RelaxCase;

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
            r.reason().replace('"', "'").replace(['\n', '\r'], " "),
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
    case: RelaxCase,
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
