//! Planning the points of a volume run ([`super::volume`]): one sweep setup per yaw of
//! the lattice, each point planned as a sweep cell (x_f, near side as the second axis, the
//! case) with the sweep's budget and seed, a round of points on a thread pool.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use super::cell::{run_cell, Attempt, CellResult, Share, SweepSetup};
use super::grid::{Cell, SecondAxis};
use super::volume::{refine, CaseVolume, Known, Point, Refinement, VolumeBox};
use crate::task::{FoldTask, RelaxCase};

/// What a volume run needs besides its known points.
pub struct VolumeSetup {
    /// The box and its resolution.
    pub bx: VolumeBox,
    /// The cases measured.
    pub cases: Vec<RelaxCase>,
    /// One per yaw lattice value.
    setups: Vec<SweepSetup>,
}

impl VolumeSetup {
    /// A run over `bx` for `cases` from a sweep setup (its second axis becomes the near
    /// side; the yaw is set per point).
    pub fn new(base: &SweepSetup, bx: VolumeBox, cases: Vec<RelaxCase>) -> VolumeSetup {
        let mut base = base.clone();
        base.second = Some(SecondAxis::NearSide);
        let setups = (0..=bx.axes[2].steps)
            .map(|k| base.with_yaw(bx.axes[2].value(k)))
            .collect();
        VolumeSetup { bx, cases, setups }
    }

    /// The robot's name.
    pub fn robot_name(&self) -> &str {
        self.setups[0].robot.name()
    }

    /// The planner name of the run's rows.
    pub fn planner(&self) -> &str {
        &self.setups[0].planner
    }

    /// Plans one point of one case (a sweep cell: errors and panics are recorded, not
    /// raised).
    pub fn plan_point<P>(&self, case: RelaxCase, p: Point, plan: &P) -> CellResult
    where
        P: Fn(&Arc<FoldTask>, Share) -> Attempt + Sync,
    {
        let [x_f, near, _] = self.bx.coordinates(p);
        let cell = Cell {
            index: 0,
            x_f,
            second: Some(near),
            case,
        };
        run_cell(&self.setups[p[2]], &cell, plan)
    }

    /// The points the cases' trees need next that `known` lacks, in a fixed order (by
    /// case, then point): empty when every tree is complete.
    pub fn needed(&self, known: &Known) -> Vec<(RelaxCase, Point)> {
        let mut out = Vec::new();
        for &case in &self.cases {
            if let Refinement::Needs(points) = refine(&self.bx, &|p| known.get(&(case, p)).copied())
            {
                out.extend(points.into_iter().map(|p| (case, p)));
            }
        }
        out
    }

    /// The volume of every case, once no point is needed.
    pub fn volumes(&self, known: &Known) -> Option<Vec<CaseVolume>> {
        self.cases
            .iter()
            .map(
                |&case| match refine(&self.bx, &|p| known.get(&(case, p)).copied()) {
                    Refinement::Done(leaves) => Some(CaseVolume::new(&self.bx, case, leaves)),
                    Refinement::Needs(_) => None,
                },
            )
            .collect()
    }

    /// Plans `points` on `jobs` threads; `progress` after each. The results in order,
    /// `None` for the points skipped once `cancel` was set.
    pub fn plan_points<P, F>(
        &self,
        points: &[(RelaxCase, Point)],
        jobs: usize,
        plan: &P,
        progress: &F,
        cancel: Option<&AtomicBool>,
    ) -> Result<Vec<Option<CellResult>>, rayon::ThreadPoolBuildError>
    where
        P: Fn(&Arc<FoldTask>, Share) -> Attempt + Sync,
        F: Fn(&CellResult) + Sync,
    {
        let results = super::run::on_threads(points, jobs, cancel, |&(case, p)| {
            let r = self.plan_point(case, p, plan);
            // A point planned after the stop may have been cut short: not kept.
            if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return None;
            }
            progress(&r);
            Some(r)
        })?;
        Ok(results.into_iter().map(Option::flatten).collect())
    }
}

/// Shard i of n (1-based) of a round's points: every n-th from the i-th.
pub fn shard_points(points: &[(RelaxCase, Point)], i: usize, n: usize) -> Vec<(RelaxCase, Point)> {
    points
        .iter()
        .enumerate()
        .filter(|(k, _)| k % n == i - 1)
        .map(|(_, p)| *p)
        .collect()
}
