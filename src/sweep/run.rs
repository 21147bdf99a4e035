//! Cells run in parallel (rayon), each independent of the thread that runs it.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use rayon::prelude::*;

use super::cell::{run_cell, Attempt, CellResult, Share, SweepSetup};
use super::grid::Cell;
use crate::task::FoldTask;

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
) -> Result<Option<Vec<CellResult>>, rayon::ThreadPoolBuildError>
where
    P: Fn(&Arc<FoldTask>, Share) -> Attempt + Sync,
    F: Fn(&CellResult) + Sync,
{
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()?;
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
