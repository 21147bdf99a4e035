//! Start and goal sets: valid states at the start of the grasp and at the end of the fold,
//! found by projecting seeded random samples onto the manifold (FOLD-TASK.md 3).

use std::collections::BTreeMap;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::Serialize;

use super::fold_task::FoldTask;
use super::queries::TaskScratch;
use super::steps::{Lock, StepKind};
use crate::manifold::{
    project_bounded, project_centred, BoundedOptions, Constraint, Fixed, ProjectStop,
};

/// Which end of the closed-chain part of the task to sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Endpoint {
    /// d_f = 0, p = 0: the finger on the table outside the edge.
    GraspStart,
    /// d_f = 1, p = 0: the finger under the edge.
    GraspEnd,
    /// d_f = 1, p = 1: the edge laid over.
    FoldEnd,
}

/// Why a sample did not become a valid state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SampleFailure {
    /// Newton projection reached its iteration limit.
    NoConvergence,
    /// The closure Jacobian lost rank on the way.
    Singular,
    /// A value became NaN or infinite.
    NonFinite,
    /// Projected onto the manifold, but a joint or virtual joint is out of its range.
    JointLimit,
    /// On the manifold and in range, but colliding.
    Collision,
}

impl SampleFailure {
    /// The failure's name in reports (`no_convergence`, `collision`, ...).
    pub fn name(self) -> &'static str {
        match self {
            SampleFailure::NoConvergence => "no_convergence",
            SampleFailure::Singular => "singular",
            SampleFailure::NonFinite => "non_finite",
            SampleFailure::JointLimit => "joint_limit",
            SampleFailure::Collision => "collision",
        }
    }
}

/// How a batch of samples went.
#[derive(Debug, Clone, Serialize)]
pub struct SampleReport {
    /// Samples drawn.
    pub tries: usize,
    /// Of which valid.
    pub valid: usize,
    /// Failures by kind ([`SampleFailure::name`]).
    pub failures: BTreeMap<String, usize>,
    /// The valid states found, in the order found.
    #[serde(skip)]
    pub states: Vec<Vec<f64>>,
    /// For joint-limit failures: how often each coordinate was the offender.
    pub limit_offenders: BTreeMap<String, usize>,
    /// For collision failures: how often each pair collided.
    pub collision_pairs: BTreeMap<String, usize>,
}

/// Random arm configurations tried per gripper when seeding a sample (best of them kept;
/// the first tranche's choice).
pub const SEED_CANDIDATES: usize = 48;

/// Weight of the orientation error against the position error when seeding, m per rad
/// (the first tranche's choice; no measurement of it was recorded).
pub const SEED_METRES_PER_RADIAN: f64 = 0.3;

impl FoldTask {
    /// Moves revolute joints whose range spans at least a full turn by multiples of 2 pi
    /// into their range (the same pose); returns whether x was changed.
    pub fn wrap_joints(&self, x: &mut [f64]) {
        for (i, j) in self.robot().active_joints().enumerate() {
            let (lo, hi) = (j.lower, j.upper);
            if hi - lo >= std::f64::consts::TAU && lo.is_finite() && hi.is_finite() {
                while x[i] > hi {
                    x[i] -= std::f64::consts::TAU;
                }
                while x[i] < lo {
                    x[i] += std::f64::consts::TAU;
                }
            }
        }
    }

    /// The locks that define an endpoint: the step's locks plus the progress values.
    pub fn endpoint_locks(&self, which: Endpoint) -> Vec<(usize, f64)> {
        let (kind, df, p) = match which {
            Endpoint::GraspStart => (StepKind::Grasp, 0.0, 0.0),
            Endpoint::GraspEnd => (StepKind::Grasp, 1.0, 0.0),
            Endpoint::FoldEnd => (StepKind::Fold, 1.0, 1.0),
        };
        let step = self.step(kind);
        let mut locks: Vec<(usize, f64)> = step
            .locks
            .iter()
            .enumerate()
            .filter_map(|(i, l)| match l {
                Lock::At(v) => Some((i, *v)),
                // At an endpoint sample an inherited value is whatever the sample has.
                Lock::Inherited | Lock::Free => None,
            })
            .filter(|(i, _)| *i != self.grasp_index() && *i != self.fold_index())
            .collect();
        locks.push((self.grasp_index(), df));
        locks.push((self.fold_index(), p));
        locks
    }

    /// Projects x onto the endpoint's manifold and classifies the result.
    pub fn project_endpoint(
        &self,
        which: Endpoint,
        x: &mut [f64],
        s: &mut TaskScratch,
    ) -> Result<(), SampleFailure> {
        let locks = self.endpoint_locks(which);
        // The held coordinates are dropped rather than locked by extra rows: the same
        // Newton and null-space steps (a step of minimal norm with the held coordinates
        // unmoved), on a smaller system.
        let c = Fixed::new(self, &locks);
        let kind = match which {
            Endpoint::FoldEnd => StepKind::Fold,
            _ => StepKind::Grasp,
        };
        let mut step = self.step(kind).clone();
        if kind == StepKind::Fold {
            // The fold step inherits the azimuth; its admissible values are the grasp's.
            let g = self.step(StepKind::Grasp);
            for k in 0..self.gripper_count() {
                let i = self.azimuth_index(k);
                step.lower[i] = g.lower[i];
                step.upper[i] = g.upper[i];
            }
        }
        let opts = BoundedOptions {
            tolerance: self.spec().planner.tolerance.min(1e-9),
            ..BoundedOptions::default()
        };
        // Newton with a null-space pull towards mid-range (most seeds converge inside the
        // ranges); joints wrapped by full turns; then, if still out of range, the
        // active-set bounded projection from there.
        let (lower, upper) = (c.reduce(&step.lower), c.reduce(&step.upper));
        let copts = BoundedOptions {
            max_iterations: 80,
            ..opts.clone()
        };
        let mut xr = c.reduce(x);
        let first = project_centred(&c, &mut xr, &lower, &upper, &copts);
        c.expand(&xr, x);
        self.wrap_joints(x);
        let out = if first.converged() && self.range_violation(&step, x).is_none() {
            first
        } else {
            let mut xr = c.reduce(x);
            let out = project_bounded(&c, &mut xr, &lower, &upper, &opts);
            c.expand(&xr, x);
            out
        };
        match out.reason {
            ProjectStop::Converged => {}
            ProjectStop::OutOfRange => return Err(SampleFailure::JointLimit),
            ProjectStop::IterationLimit => return Err(SampleFailure::NoConvergence),
            ProjectStop::Singular => return Err(SampleFailure::Singular),
            ProjectStop::NonFinite => return Err(SampleFailure::NonFinite),
        }
        self.wrap_joints(x);
        for &(i, v) in &locks {
            x[i] = v;
        }
        if self.range_violation(&step, x).is_some() {
            return Err(SampleFailure::JointLimit);
        }
        if !self.collision_free(x, s) {
            return Err(SampleFailure::Collision);
        }
        Ok(())
    }

    /// A seeded random state for `which`: robot joints uniform within limits (torso at its
    /// fixed value when not relaxed), free virtual joints uniform in range.
    pub fn random_state(&self, which: Endpoint, rng: &mut ChaCha8Rng) -> Vec<f64> {
        let n = self.ambient_dim();
        let g = self.step(StepKind::Grasp);
        let f = self.step(StepKind::Fold);
        let mut x = vec![0.0; n];
        let joints: Vec<_> = self.robot().active_joints().collect();
        for (i, xi) in x.iter_mut().enumerate() {
            let (a, b) = match joints.get(i) {
                Some(j) => j.sampling_range(),
                None => (-std::f64::consts::PI, std::f64::consts::PI),
            };
            let (lo, hi) = (g.lower[i].max(a), g.upper[i].min(b));
            *xi = if hi > lo {
                rng.random_range(lo..hi)
            } else {
                lo
            };
        }
        for (i, v) in self.endpoint_locks(which) {
            x[i] = v;
        }
        if which == Endpoint::FoldEnd {
            for k in 0..self.gripper_count() {
                let i = self.elevation_index(k);
                x[i] = match f.locks[i] {
                    Lock::At(v) => v,
                    _ if f.upper[i] > f.lower[i] => rng.random_range(f.lower[i]..f.upper[i]),
                    _ => f.lower[i],
                };
            }
        }
        self.improve_seed(&mut x, rng);
        x
    }

    /// Best-of-N seeding: for each gripper, tries [`SEED_CANDIDATES`] random values of the
    /// joints that move only that gripper and keeps the one whose tool frame is closest to
    /// the task pose (position error plus 0.3 m per radian of orientation error). Newton
    /// then starts near a solution instead of anywhere in joint space.
    fn improve_seed(&self, x: &mut [f64], rng: &mut ChaCha8Rng) {
        let robot = self.robot();
        let nr = robot.dof();
        let frames = self.gripper_frames();
        let chains: Vec<Vec<usize>> = frames
            .iter()
            .map(|(_, f)| robot.chain_of(*f).collect())
            .collect();
        let ranges: Vec<(f64, f64)> = robot.active_joints().map(|j| j.sampling_range()).collect();
        for (k, (_, frame)) in frames.iter().enumerate() {
            let own: Vec<usize> = chains[k]
                .iter()
                .copied()
                .filter(|j| !self.held_joints().contains(j))
                .filter(|j| {
                    chains
                        .iter()
                        .enumerate()
                        .all(|(o, c)| o == k || !c.contains(j))
                })
                .collect();
            let target = self.task_pose(k, x);
            let mut best = (f64::INFINITY, x[..nr].to_vec());
            let mut q = x[..nr].to_vec();
            // The links above the first one the candidates move keep their poses: composed
            // once, each candidate's pose composed on from there (bit for bit the same).
            let from = robot.first_link_moved_by(*frame, &own);
            let Ok(base) = robot.chain_pose(&q, from) else {
                continue;
            };
            for _ in 0..SEED_CANDIDATES {
                for &j in &own {
                    let (a, b) = ranges[j];
                    q[j] = rng.random_range(a..b);
                }
                let Some(pose) = robot.chain_pose_from(&q, *frame, from, &base) else {
                    continue;
                };
                let dp = (pose.translation.vector - target.position).norm();
                // The score is dp plus a term >= 0: a candidate whose position error alone
                // is no less than the best score cannot beat it.
                if dp.is_nan() || dp >= best.0 {
                    continue;
                }
                let r =
                    pose.rotation.to_rotation_matrix().into_inner() * target.rotation.transpose();
                let da = crate::robot::so3::log_so3(&r).norm();
                let score = dp + SEED_METRES_PER_RADIAN * da;
                if score < best.0 {
                    best = (score, q.clone());
                }
            }
            for &j in &own {
                x[j] = best.1[j];
            }
        }
    }

    /// Tries `tries` seeded samples of `which` and reports how many became valid states
    /// and why the others failed. The random states are drawn in order from one stream and
    /// projected in parallel (a projection depends on its state alone), so the report is
    /// the same on any number of threads.
    pub fn sample_endpoint(&self, which: Endpoint, tries: usize, seed: u64) -> SampleReport {
        let drawn = self.draw_endpoint(which, tries, seed);
        let projected: Vec<(Vec<f64>, Result<(), SampleFailure>)> = drawn
            .into_par_iter()
            .map_init(
                || self.scratch(),
                |scratch, mut x| {
                    let r = self.project_endpoint(which, &mut x, scratch);
                    (x, r)
                },
            )
            .collect();
        self.endpoint_report(which, projected)
    }

    /// The `tries` random states of [`FoldTask::sample_endpoint`], drawn in order from one
    /// stream.
    fn draw_endpoint(&self, which: Endpoint, tries: usize, seed: u64) -> Vec<Vec<f64>> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        (0..tries)
            .map(|_| self.random_state(which, &mut rng))
            .collect()
    }

    /// The report of projected samples, in the order drawn.
    fn endpoint_report(
        &self,
        which: Endpoint,
        projected: Vec<(Vec<f64>, Result<(), SampleFailure>)>,
    ) -> SampleReport {
        let mut scratch = self.scratch();
        let mut report = SampleReport {
            tries: projected.len(),
            valid: 0,
            failures: BTreeMap::new(),
            states: Vec::new(),
            limit_offenders: BTreeMap::new(),
            collision_pairs: BTreeMap::new(),
        };
        for (x, outcome) in projected {
            match outcome {
                Ok(()) => {
                    report.valid += 1;
                    report.states.push(x);
                }
                Err(reason) => {
                    *report
                        .failures
                        .entry(reason.name().to_string())
                        .or_insert(0) += 1;
                    if reason == SampleFailure::JointLimit {
                        let step = self.step(if which == Endpoint::FoldEnd {
                            StepKind::Fold
                        } else {
                            StepKind::Grasp
                        });
                        if let Some((i, ..)) = self.range_violation(step, &x) {
                            *report
                                .limit_offenders
                                .entry(self.coordinates()[i].clone())
                                .or_insert(0) += 1;
                        }
                    }
                    if reason == SampleFailure::Collision {
                        for (a, b) in self.colliding_pairs(&x, &mut scratch) {
                            *report
                                .collision_pairs
                                .entry(format!("{a} <-> {b}"))
                                .or_insert(0) += 1;
                        }
                    }
                }
            }
        }
        report
    }
}

/// Proof that no state of a task exists: a gripper's end point beyond its arm's reach.
#[derive(Debug, Clone, PartialEq)]
pub struct Unreachable {
    /// The gripper.
    pub gripper: String,
    /// Which end point: "grasp start", "grasp end" or "fold end".
    pub point: &'static str,
    /// Its distance from the anchor, m.
    pub distance: f64,
    /// The link the arm hangs from.
    pub anchor: String,
    /// The arm's reach bound from the anchor, m.
    pub bound: f64,
}

impl std::fmt::Display for Unreachable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "the fold is out of reach: gripper {}'s {} lies {:.3} m from {} (the link its arm hangs from), beyond the arm's reach bound of {:.3} m",
            self.gripper, self.point, self.distance, self.anchor, self.bound
        )
    }
}

impl FoldTask {
    /// Why no state of the task can exist, if a cheap geometric bound proves it: a
    /// gripper's grasp or fold end point lies beyond the reach bound of its arm
    /// ([`crate::robot::Robot::reach_bound`]).
    pub fn unreachable(&self) -> Option<Unreachable> {
        let robot = self.robot();
        let mut fk = crate::robot::FkData::new(robot);
        let zero = vec![0.0; robot.dof()];
        robot.forward_kinematics(&zero, &mut fk).ok()?;
        let mut x = vec![0.0; self.ambient_dim()];
        for (k, (name, frame)) in self.gripper_frames().iter().enumerate() {
            let (anchor, bound) = robot.reach_bound(*frame)?;
            let centre = fk.pose(anchor).translation.vector;
            for (what, df, p) in [
                ("grasp start", 0.0, 0.0),
                ("grasp end", 1.0, 0.0),
                ("fold end", 1.0, 1.0),
            ] {
                x[self.grasp_index()] = df;
                x[self.fold_index()] = p;
                let target = self.task_pose(k, &x).position;
                let d = (target - centre).norm();
                if d > bound {
                    return Some(Unreachable {
                        gripper: name.clone(),
                        point: what,
                        distance: d,
                        anchor: robot.frame_name(anchor).to_string(),
                        bound,
                    });
                }
            }
        }
        None
    }
}
