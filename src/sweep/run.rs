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
    let results = on_threads(cells, jobs, cancel, |cell| {
        let r = run_cell(setup, cell, plan);
        progress(&r);
        r
    })?;
    if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
        return Ok(None);
    }
    Ok(results.into_iter().collect())
}

/// `work` on every item on `jobs` threads, the results in the items' order; once
/// `cancel` is set, the items not yet started are skipped (`None`).
pub(crate) fn on_threads<T, R, W>(
    items: &[T],
    jobs: usize,
    cancel: Option<&AtomicBool>,
    work: W,
) -> Result<Vec<Option<R>>, rayon::ThreadPoolBuildError>
where
    T: Sync,
    R: Send,
    W: Fn(&T) -> R + Sync,
{
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()?;
    Ok(pool.install(|| {
        items
            .par_iter()
            .map(|item| {
                if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                    return None;
                }
                Some(work(item))
            })
            .collect()
    }))
}
