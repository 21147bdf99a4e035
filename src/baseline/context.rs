//! What every part of the baseline's search shares: the task, the arms, the path points,
//! the clock, and the states and checks built from them.

use std::cell::RefCell;
use std::collections::HashSet;
use std::fmt;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use nalgebra::{Matrix3, Vector3};

use super::candidates::{ArmVirtual, PathPoint};
use super::ladder::ArmPath;
use super::IkOptions;
use crate::planner::segment_interior;
use crate::robot::ik::ArmChain;
use crate::task::{FoldTask, TaskScratch};

/// Why the search stopped before it had tried every candidate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SearchStop {
    /// Stopped by the caller.
    Cancelled,
    /// The time limit (s) was reached.
    TimeLimit(f64),
}

impl fmt::Display for SearchStop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SearchStop::Cancelled => f.write_str("cancelled"),
            SearchStop::TimeLimit(s) => write!(f, "time limit of {s} s reached"),
        }
    }
}

/// A colliding pair, by name.
pub type Pair = (String, String);

pub(crate) struct Ctx<'a> {
    pub task: &'a FoldTask,
    pub opts: &'a IkOptions,
    pub arms: Vec<ArmChain>,
    /// Per arm: names of the links of the arms placed after it (left out of its checks).
    pub others: Vec<HashSet<String>>,
    /// Per arm: names of the links every other arm moves (left out of the torso
    /// profile's reach checks, which place one arm alone).
    pub foreign: Vec<HashSet<String>>,
    pub torso: Option<usize>,
    pub points: Vec<PathPoint>,
    pub resolution: f64,
    /// Largest ||F|| allowed inside a segment before it is bisected (half verify's).
    pub chord_tolerance: f64,
    pub clock: Instant,
    pub cancel: Option<&'a AtomicBool>,
    /// The task's scratch (the search is single-threaded; a cell so that the checks can
    /// take `&self`).
    pub scratch: RefCell<TaskScratch>,
}

impl Ctx<'_> {
    pub fn stop(&self) -> Option<SearchStop> {
        if self.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            return Some(SearchStop::Cancelled);
        }
        (self.clock.elapsed().as_secs_f64() >= self.opts.time_limit)
            .then_some(SearchStop::TimeLimit(self.opts.time_limit))
    }

    /// Full state at path point i with the torso at `torso`, the arms placed before arm k
    /// on their paths, arm k's joints `q`, the arms after it at zero (left out of the
    /// collision checks), and the virtual coordinates of every placed arm and of `virt`.
    pub fn arm_state(
        &self,
        k: usize,
        torso: f64,
        q: &[f64],
        virt: &ArmVirtual,
        i: usize,
        placed: &[ArmPath],
    ) -> Vec<f64> {
        let mut x = self.home_state();
        if let Some(t) = self.torso {
            x[t] = torso;
        }
        let pt = self.points[i];
        for (m, p) in placed.iter().enumerate() {
            self.arms[m].set(&mut x, &p.q[i]);
            self.set_virtual(&mut x, m, p.virt.azimuth, p.virt.elevation[i], pt);
        }
        self.arms[k].set(&mut x, q);
        self.set_virtual(&mut x, k, virt.azimuth, virt.elevation[i], pt);
        x
    }

    /// A full state with every robot joint at home (joints no arm sets stay there) and
    /// the virtual joints at zero.
    pub fn home_state(&self) -> Vec<f64> {
        let mut x = vec![0.0; self.task.coordinates().len()];
        let home = self.task.home();
        x[..home.len()].copy_from_slice(home);
        x
    }

    /// Sets the path coordinates of `pt` and arm k's azimuth and elevation in x.
    pub fn set_virtual(
        &self,
        x: &mut [f64],
        k: usize,
        azimuth: f64,
        elevation: f64,
        pt: PathPoint,
    ) {
        let (df, p) = pt.df_p();
        x[self.task.grasp_index()] = df;
        x[self.task.fold_index()] = p;
        x[self.task.azimuth_index(k)] = azimuth;
        x[self.task.elevation_index(k)] = elevation;
    }

    /// Arm k's gripper pose at `pt` with these virtual joint values.
    pub fn target(
        &self,
        k: usize,
        azimuth: f64,
        elevation: f64,
        pt: PathPoint,
    ) -> (Vector3<f64>, Matrix3<f64>) {
        let mut x = vec![0.0; self.task.coordinates().len()];
        self.set_virtual(&mut x, k, azimuth, elevation, pt);
        let t = self.task.task_pose(k, &x);
        (t.position, t.rotation)
    }

    /// The first collision of state x that involves arm k (pairs with the links of arms
    /// not placed yet ignored).
    pub fn arm_collision(&self, k: usize, x: &[f64]) -> Option<Pair> {
        let s = &mut self.scratch.borrow_mut();
        if self.task.collision_free(x, s) {
            return None;
        }
        self.task
            .colliding_pairs(x, s)
            .into_iter()
            .find(|(a, b)| !self.others[k].contains(a) && !self.others[k].contains(b))
    }

    /// Whether state x collides in a pair that involves no link another arm moves (arm k
    /// alone with the robot's fixed and torso links, the table and itself).
    pub fn alone_collision(&self, k: usize, x: &[f64]) -> bool {
        let s = &mut self.scratch.borrow_mut();
        if self.task.collision_free(x, s) {
            return false;
        }
        self.task
            .colliding_pairs(x, s)
            .iter()
            .any(|(a, b)| !self.foreign[k].contains(a) && !self.foreign[k].contains(b))
    }

    /// ||F(x)||.
    pub fn residual(&self, x: &[f64]) -> f64 {
        self.task.residual(x, &mut self.scratch.borrow_mut())
    }

    /// Every colliding pair of state x, if any.
    pub fn any_collision(&self, x: &[f64]) -> Option<Vec<Pair>> {
        let s = &mut self.scratch.borrow_mut();
        (!self.task.collision_free(x, s)).then(|| self.task.colliding_pairs(x, s))
    }

    /// The first finding of `check` at the interior points of the straight segment
    /// a -> b (the one motion rule at `resolution`).
    pub fn segment_check<T>(
        &self,
        a: &[f64],
        b: &[f64],
        resolution: f64,
        check: impl Fn(&[f64]) -> Option<T>,
    ) -> Option<T> {
        let mut found = None;
        segment_interior(a, b, resolution, 2, |_, z| {
            found = check(z);
            found.is_none()
        });
        found
    }
}
