//! The IK-based baseline planner (FOLD-TASK.md 5): the established way to execute a fold,
//! on the same task, with the same result types as [`crate::fold::plan_fold`].
//!
//! 1. The closed-chain part of the task (grasp d_f 0 -> 1, fold p 0 -> 1, release d_f
//!    1 -> 0) is discretised once so that consecutive gripper poses differ by at most
//!    [`IkOptions::position_step`] and [`IkOptions::angle_step`] (for every elevation the
//!    grid can ramp to).
//! 2. With [`IkOptions::profiles`] (the default) the torso and every arm's elevation are
//!    sampled at every path point ([`profile()`]'s reach maps per arm and azimuth, the
//!    cheapest profile through their common cells, arm-arm collisions checked lazily),
//!    and each azimuth combination's profile is followed by every arm's ladder. Without,
//!    the relaxed quantities become candidates: the torso angle (constant over the task),
//!    per arm the azimuth (constant over grasp, fold and release) and the elevation (0 in
//!    the grasp, ramped C2-smoothly from 0 to the candidate over the first
//!    [`IkOptions::elevation_ramp`] of the fold, then constant, held in the release). A
//!    quantity the task's relaxation case fixes has one value, the fixed one.
//! 3. The arms are laddered one after the other (given the torso they are independent but
//!    for arm-arm collisions): arm 1 on its own (arm 2's links left out of its collision
//!    checks: it is not placed yet), then arm 2 against arm 1's path at the same path
//!    points (without profiles, for each surviving arm-1 path, up to
//!    [`IkOptions::survivors_per_arm`]). Each arm's path comes from a *ladder graph*:
//!    nodes the IK solutions ([`crate::robot::ik`]) at each path point (branches from
//!    several seeds at the first point, each continued from its predecessor, plus
//!    [`IkOptions::seeds_per_step`] fresh seeds per point), edges between consecutive
//!    points when the largest joint jump is at most [`IkOptions::max_joint_jump`] and the
//!    straight segment is free of the collisions checked for this arm, and dynamic
//!    programming for the shortest joint-space path through the ladder. A cheap
//!    pre-screen (an IK solution at the end of the fold and of the release) drops
//!    hopeless ladders before they are built.
//! 4. Once every arm has a path, the combined path is bisected with further IK solutions
//!    until joint steps and chord residuals pass verify's limits, checked for every
//!    collision (arm-arm, links-table) at verify's resolution, given the approach (a
//!    free-space motion from home, [`crate::fold::approach`]), thinned and time-stamped like
//!    [`crate::fold::plan_fold`]'s, and the first plan that [`crate::fold::verify()`] accepts is
//!    returned. Candidates are tried zeros first (torso, then azimuth and elevation).
//!
//! Files: `candidates` (path points, relaxed values), `context` (what the search shares),
//! `ladder` (one arm's ladder graph), `combine` (the combined path, bisection, final
//! checks), `search` (the depth-first search over arms). Builds on [`crate::fold`] (plan
//! assembly, verify) and the layers below; it must never import [`crate::sweep`] or the
//! CLI, and the manifold planners do not depend on it.

use std::cell::RefCell;
use std::collections::HashSet;
use std::fmt;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Instant;

mod candidates;
mod combine;
mod context;
mod ladder;
mod profile;
mod search;

pub use candidates::ArmVirtual;
pub use candidates::{smootherstep, value_grid, PathPoint, FINE_SAMPLES};
pub use combine::{CombineFailure, CHORD_PROBES, MAX_BISECTIONS};
pub use context::SearchStop;
pub use ladder::{ArmStop, LADDER_RESOLUTION_FACTOR};
pub use profile::{
    elevation_grid, profile, reach_rows, torso_grid, Profile, ProfileGrids, ReachMap,
    FIRST_ROW_STRIDE, NEAR_SEED_ITERATIONS, REACH_STRIDE,
};

use candidates::{discretise, ArmCandidate};
use context::Ctx;
use search::{Drops, Search};

use crate::fold::{FoldPlanFailure, FoldPlanOptions, FoldPlanStats, Plan, VerifyReport};
use crate::robot::ik::{ArmChain, ArmChainError, IkScratch, IkSolveOptions};
use crate::robot::FrameId;
use crate::task::{FoldTask, Unreachable};

/// Settings of [`IkBaseline`].
#[derive(Debug, Clone, PartialEq)]
pub struct IkOptions {
    /// Largest tool-centre-point displacement between consecutive path points, m.
    pub position_step: f64,
    /// Largest tool rotation between consecutive path points, rad.
    pub angle_step: f64,
    /// Largest joint change along a ladder edge, rad (a larger one is a branch flip).
    pub max_joint_jump: f64,
    /// Random seeds at the first path point, besides the fixed ones.
    pub start_seeds: usize,
    /// Fresh random seeds at every later path point (besides continuing each branch).
    pub seeds_per_step: usize,
    /// Most IK branches kept per path point (lowest cost first).
    pub max_branches: usize,
    /// Solutions closer than this in every joint are one branch, rad.
    pub distinct: f64,
    /// Sample the torso and every arm's elevation at every path point (profiles, the
    /// reach maps and shortest path of [`profile()`]), rather than one constant torso
    /// angle of [`IkOptions::torso_grid`] per search and one ramped elevation per
    /// candidate.
    pub profiles: bool,
    /// Sample the timed plan at this controller rate, Hz (None: at the timing's grid).
    pub rate: Option<f64>,
    /// Spacing of the profiles' torso angles, rad; a profile moves at most one step per
    /// row of [`REACH_STRIDE`] path points.
    pub torso_step: f64,
    /// Constant torso angles tried, in this order, when the case frees the torso and
    /// [`IkOptions::profiles`] is off, rad.
    pub torso_grid: Vec<f64>,
    /// Number of azimuth values in the task's azimuth range when it is relaxed.
    pub azimuth_values: usize,
    /// Number of elevation values in the task's elevation range when it is relaxed (the
    /// profiles' grid gets one more if this is even, for the zero).
    pub elevation_values: usize,
    /// Fraction of the fold over which the elevation ramps from 0 to its candidate.
    pub elevation_ramp: f64,
    /// Surviving paths collected per arm and torso angle before combining.
    pub survivors_per_arm: usize,
    /// Wall-clock limit, s.
    pub time_limit: f64,
    /// Seed of the random IK seeds.
    pub seed: u64,
    /// The IK solver's settings.
    pub solve: IkSolveOptions,
}

impl Default for IkOptions {
    fn default() -> Self {
        // Every 15 deg over the CloPeMa torso range (+-115 deg): the folds near the torso
        // axis need it turned far (ROBOT-DATA.md); angles outside a robot's limits are
        // dropped when the grid is used.
        let mut torso_grid: Vec<f64> = (-7..=7).map(|i| (15.0 * i as f64).to_radians()).collect();
        // Zeros first, then outwards, positive before negative at equal size.
        torso_grid.sort_by(|a, b| a.abs().total_cmp(&b.abs()).then(b.total_cmp(a)));
        IkOptions {
            position_step: 0.005,
            angle_step: 2f64.to_radians(),
            max_joint_jump: 0.3,
            // 10 deg per row (2 cm of tool travel) lets the torso turn a right angle
            // within 18 cm of the fold.
            profiles: true,
            rate: None,
            torso_step: 10f64.to_radians(),
            start_seeds: 12,
            seeds_per_step: 0,
            max_branches: 8,
            distinct: 1e-3,
            torso_grid,
            azimuth_values: 5,
            elevation_values: 7,
            elevation_ramp: 0.1,
            survivors_per_arm: 2,
            time_limit: 60.0,
            seed: 0,
            solve: IkSolveOptions::default(),
        }
    }
}

impl IkOptions {
    /// Defaults with the seed and the time limit of the task's planner section.
    pub fn from_task(task: &FoldTask) -> IkOptions {
        IkOptions {
            seed: task.spec().planner.seed,
            time_limit: task.spec().planner.time_limit,
            ..Default::default()
        }
    }

    /// Checks the values; the error names the one that is wrong.
    pub fn validate(&self) -> Result<(), IkOptionsError> {
        let bad = |key: &'static str, value: String, expected: &'static str| {
            Err(IkOptionsError {
                key,
                value,
                expected,
            })
        };
        for (k, v) in [
            ("position_step", self.position_step),
            ("angle_step", self.angle_step),
            ("max_joint_jump", self.max_joint_jump),
            ("distinct", self.distinct),
            ("torso_step", self.torso_step),
            ("time_limit", self.time_limit),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return bad(k, v.to_string(), "a positive finite number");
            }
        }
        if !(self.elevation_ramp > 0.0 && self.elevation_ramp <= 1.0) {
            return bad(
                "elevation_ramp",
                self.elevation_ramp.to_string(),
                "a fraction in (0, 1]",
            );
        }
        for (k, v) in [
            ("max_branches", self.max_branches),
            ("survivors_per_arm", self.survivors_per_arm),
            ("azimuth_values", self.azimuth_values),
            ("elevation_values", self.elevation_values),
        ] {
            if v == 0 {
                return bad(k, v.to_string(), "at least 1");
            }
        }
        if self.torso_grid.is_empty() || self.torso_grid.iter().any(|t| !t.is_finite()) {
            return bad(
                "torso_grid",
                format!("{:?}", self.torso_grid),
                "at least one finite angle",
            );
        }
        Ok(())
    }
}

/// The combined path's segments are bisected until their chord residual is within this
/// fraction of verify's segment tolerance (half: a margin for verify's other sample
/// points).
pub const CHORD_TOLERANCE_FACTOR: f64 = 0.5;

fn finish(mut stats: FoldPlanStats, drops: &Drops) -> FoldPlanStats {
    stats.dropped = drops.lines();
    stats
}

/// An [`IkOptions`] value out of range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{key} = {value}: expected {expected}")]
pub struct IkOptionsError {
    /// The option.
    pub key: &'static str,
    /// Its value, as text.
    pub value: String,
    /// What was expected.
    pub expected: &'static str,
}

/// Why the IK baseline found no plan.
#[derive(Debug, Clone, PartialEq)]
pub enum BaselineFailure {
    /// The options are out of range.
    InvalidOptions(IkOptionsError),
    /// A cheap geometric bound proves that no state exists.
    Unreachable(Unreachable),
    /// A gripper's arm cannot be solved by the arm IK.
    Arm {
        /// The gripper.
        gripper: String,
        /// Why.
        error: ArmChainError,
    },
    /// Stopped (cancel or time limit) before every candidate was tried.
    Stopped {
        /// Why.
        stop: SearchStop,
        /// Arm candidates tried (azimuth combinations, with profiles).
        candidates: usize,
        /// The constant torso angle reached (1-based) and their number; `None` with
        /// profiles.
        torso: Option<(usize, usize)>,
        /// Which arm got how far.
        summary: String,
    },
    /// Some arm has no surviving candidate.
    NoBranch {
        /// Which arm got how far.
        summary: String,
    },
    /// Every combination of surviving arm paths failed its final checks.
    FinalChecks {
        /// Combinations tried.
        combos: usize,
        /// The last one's failure.
        last: Option<Box<CombineFailure>>,
        /// Which arm got how far.
        summary: String,
    },
}

impl fmt::Display for BaselineFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BaselineFailure::InvalidOptions(e) => write!(f, "invalid IK options: {e}"),
            BaselineFailure::Unreachable(u) => write!(f, "{u}"),
            BaselineFailure::Arm { gripper, error } => write!(f, "gripper {gripper}: {error}"),
            BaselineFailure::Stopped {
                stop,
                candidates,
                torso,
                summary,
            } => match torso {
                Some((i, n)) => write!(
                    f,
                    "{stop} after {candidates} arm candidates at torso angle {i} of {n}; {summary}"
                ),
                None => write!(
                    f,
                    "{stop} after {candidates} azimuth combinations with profiles; {summary}"
                ),
            },
            BaselineFailure::NoBranch { summary } => f.write_str(summary),
            BaselineFailure::FinalChecks {
                combos,
                last,
                summary,
            } => {
                let last = last.as_ref().map(|l| l.to_string()).unwrap_or_default();
                write!(
                    f,
                    "{combos} complete paths of both arms all failed the final check (last: {last}); {summary}"
                )
            }
        }
    }
}

impl std::error::Error for BaselineFailure {}

/// The IK-based baseline planner.
#[derive(Debug, Clone, Default)]
pub struct IkBaseline {
    /// Its settings.
    pub options: IkOptions,
}

impl IkBaseline {
    /// The planner with these options.
    pub fn new(options: IkOptions) -> IkBaseline {
        IkBaseline { options }
    }

    /// Plans the complete fold of `task` (approach, grasp, fold, release) the IK way;
    /// the plan returned passes [`crate::fold::verify()`] with the task's own options
    /// ([`FoldPlanOptions::from_task`]). `cancel`, when set, stops the search promptly.
    pub fn plan(
        &self,
        task: &Arc<FoldTask>,
        cancel: Option<&AtomicBool>,
    ) -> Result<(Plan, FoldPlanStats, VerifyReport), FoldPlanFailure<BaselineFailure>> {
        let clock = Instant::now();
        let opts = &self.options;
        let stats = FoldPlanStats {
            planner: "ik".into(),
            ..Default::default()
        };
        let fail = |reason: BaselineFailure, stats: FoldPlanStats| {
            Err(FoldPlanFailure::after(reason, stats, clock))
        };
        if let Err(e) = opts.validate() {
            return fail(BaselineFailure::InvalidOptions(e), stats);
        }
        if let Some(why) = task.unreachable() {
            return fail(BaselineFailure::Unreachable(why), stats);
        }
        let robot = task.robot();
        let ng = task.gripper_count();
        let torso = task.torso_joint();
        let mut held: Vec<usize> = torso.into_iter().collect();
        held.extend_from_slice(task.held_joints());
        let frames = task.gripper_frames();
        let mut arms = Vec::new();
        for (name, frame) in &frames {
            match ArmChain::new(robot, *frame, &held) {
                Ok(a) => arms.push(a),
                Err(error) => {
                    return fail(
                        BaselineFailure::Arm {
                            gripper: name.clone(),
                            error,
                        },
                        stats,
                    )
                }
            }
        }
        // Names of the links that any of `joints` moves.
        let links_moved_by = |joints: HashSet<usize>| -> HashSet<String> {
            robot
                .links()
                .iter()
                .enumerate()
                .filter(|(l, _)| robot.chain_of(FrameId(*l)).any(|j| joints.contains(&j)))
                .map(|(_, link)| link.name.clone())
                .collect()
        };
        // Arms are placed in order: the ones after k are not placed yet.
        let others: Vec<HashSet<String>> = (0..ng)
            .map(|k| {
                links_moved_by(
                    (k + 1..ng)
                        .flat_map(|m| arms[m].joints().iter().copied())
                        .collect(),
                )
            })
            .collect();
        let foreign: Vec<HashSet<String>> = (0..ng)
            .map(|k| {
                links_moved_by(
                    (0..ng)
                        .filter(|&m| m != k)
                        .flat_map(|m| arms[m].joints().iter().copied())
                        .collect(),
                )
            })
            .collect();
        let r = &task.spec().relax;
        let (lo, hi) = torso
            .map(|t| (robot.lower_limits()[t], robot.upper_limits()[t]))
            .unwrap_or((0.0, 0.0));
        let profiled = opts.profiles;
        let torsos: Vec<f64> = if profiled {
            Vec::new()
        } else if r.torso && torso.is_some() {
            opts.torso_grid
                .iter()
                .copied()
                .filter(|t| (lo..=hi).contains(t))
                .collect()
        } else {
            vec![r.torso_fixed]
        };
        let azimuths = if r.azimuth {
            value_grid(r.azimuth_half_range, opts.azimuth_values)
        } else {
            vec![r.azimuth_fixed]
        };
        let elevations = if r.elevation {
            value_grid(r.elevation_half_range, opts.elevation_values)
        } else {
            vec![0.0]
        };
        let max_elevation = elevations.iter().fold(0.0f64, |m, e| m.max(e.abs()));
        let mut cands: Vec<(usize, usize, ArmCandidate)> = Vec::new();
        for (ai, &azimuth) in azimuths.iter().enumerate() {
            for (ei, &elevation) in elevations.iter().enumerate() {
                cands.push((ai, ei, ArmCandidate { azimuth, elevation }));
            }
        }
        // Most promising first: the nominal values, then growing relaxations.
        cands.sort_by_key(|(ai, ei, _)| (ai + ei, *ei));
        let fopts = {
            let mut f = FoldPlanOptions::from_task(task);
            f.approach.seed = opts.seed;
            f.timing.rate = opts.rate;
            f
        };
        let ctx = Ctx {
            task,
            opts,
            arms,
            others,
            foreign,
            torso,
            points: discretise(task, opts, max_elevation),
            resolution: fopts.verify.resolution,
            chord_tolerance: CHORD_TOLERANCE_FACTOR * fopts.verify.segment_tolerance,
            clock,
            cancel,
            scratch: RefCell::new(task.scratch()),
        };
        let mut search = Search {
            ctx: &ctx,
            task,
            cands: &cands,
            fopts: &fopts,
            frames: &frames,
            stats,
            drops: Drops::default(),
            farthest: vec![None; ng],
            survived: vec![0; ng],
            tried: vec![0; ng],
            combos: 0,
            last_combined: None,
            scratch: IkScratch::new(robot),
            profiled,
        };
        let done = |search: Search, plan: Plan, report: VerifyReport| {
            let mut stats = finish(search.stats, &search.drops);
            stats.planning_seconds = clock.elapsed().as_secs_f64();
            stats.states = plan.states.len();
            Ok((plan, stats, report))
        };
        let stopped = |search: Search, stop: SearchStop, torso: Option<(usize, usize)>| {
            let reason = BaselineFailure::Stopped {
                stop,
                candidates: search.stats.starts_tried,
                torso,
                summary: search.summary(torso.map_or(1, |t| t.1)),
            };
            fail(reason, finish(search.stats, &search.drops))
        };
        if profiled {
            let grids = ProfileGrids {
                torso: if r.torso && torso.is_some() {
                    torso_grid(lo, hi, opts.torso_step)
                } else {
                    vec![r.torso_fixed]
                },
                elevation: if r.elevation {
                    elevation_grid(r.elevation_half_range, opts.elevation_values)
                } else {
                    vec![0.0]
                },
            };
            let home_torso = torso.map_or(0.0, |t| task.home()[t]);
            match search.profiled(&grids, &azimuths, home_torso) {
                Ok(Some((plan, report))) => return done(search, plan, report),
                Ok(None) => {}
                Err(stop) => return stopped(search, stop, None),
            }
        }
        for (ti, &t) in torsos.iter().enumerate() {
            let mut placed = Vec::new();
            match search.arm(0, ti, t, &mut placed) {
                Ok(Some((plan, report))) => return done(search, plan, report),
                Ok(None) => {}
                Err(stop) => return stopped(search, stop, Some((ti + 1, torsos.len()))),
            }
        }
        let summary = search.summary(torsos.len().max(1));
        let reason = if search.combos == 0 {
            BaselineFailure::NoBranch { summary }
        } else {
            BaselineFailure::FinalChecks {
                combos: search.combos,
                last: search.last_combined.clone().map(Box::new),
                summary,
            }
        };
        fail(reason, finish(search.stats, &search.drops))
    }
}
