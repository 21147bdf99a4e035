//! The IK-based baseline planner (FOLD-TASK.md 5): the established way to execute a fold,
//! on the same task, with the same result types as [`super::plan_fold`].
//!
//! 1. The closed-chain part of the task (grasp d_f 0 -> 1, fold p 0 -> 1, release d_f
//!    1 -> 0) is discretised once so that consecutive gripper poses differ by at most
//!    [`IkOptions::position_step`] and [`IkOptions::angle_step`] (for every elevation the
//!    grid can ramp to).
//! 2. The relaxed quantities become candidates: the torso angle (constant over the task),
//!    per arm the azimuth (constant over grasp, fold and release) and the elevation (0 in
//!    the grasp, ramped C2-smoothly from 0 to the candidate over the first
//!    [`IkOptions::elevation_ramp`] of the fold, then constant, held in the release). A
//!    quantity the task's relaxation case fixes has one value, the fixed one.
//! 3. Given the torso the two arms are independent but for arm-arm collisions, so they are
//!    searched one after the other: arm 1's (azimuth, elevation) candidates on their own
//!    (arm 2's links left out of its collision checks: it is not placed yet), then, for
//!    each surviving arm-1 path (up to [`IkOptions::survivors_per_arm`]), arm 2's
//!    candidates against that path at the same path points. Each candidate is a *ladder
//!    graph*: nodes the IK solutions ([`super::ik`]) at each path point (branches from
//!    several seeds at the first point, each continued from its predecessor, plus
//!    [`IkOptions::seeds_per_step`] fresh seeds per point), edges between consecutive
//!    points when the largest joint jump is at most [`IkOptions::max_joint_jump`] and the
//!    straight segment is free of the collisions checked for this arm, and dynamic
//!    programming for the shortest joint-space path through the ladder. A cheap
//!    pre-screen (an IK solution at the end of the fold and of the release) drops hopeless
//!    candidates before their ladder is built.
//! 4. Once every arm has a path, the combined path is bisected with further IK solutions
//!    until joint steps and chord residuals pass verify's limits, checked for every
//!    collision (arm-arm, links-table) at verify's resolution, given the approach (a
//!    free-space motion from home, [`super::free`]), thinned and time-stamped like
//!    [`super::plan_fold`]'s, and the first plan that [`super::verify()`] accepts is
//!    returned. Candidates are tried zeros first (torso, then azimuth and elevation).

use std::collections::{BTreeMap, HashSet};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

use nalgebra::{Matrix3, Rotation3, Vector3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::fold::{assemble, FoldPlanFailure, FoldPlanOptions, FoldPlanStats};
use super::ik::{
    fixed_arm_seeds, solve_arm_ik_matrix, ArmChain, IkScratch, IkSolveOptions, IkStop, ARM_DOF,
};
use super::max_abs_diff;
use super::types::Plan;
use super::verify::{verify, VerifyReport};
use crate::task::FoldTask;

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
    /// Torso angles tried when the case frees the torso, rad, in this order.
    pub torso_grid: Vec<f64>,
    /// Number of azimuth values in the task's azimuth range when it is relaxed.
    pub azimuth_values: usize,
    /// Number of elevation values in the task's elevation range when it is relaxed.
    pub elevation_values: usize,
    /// Fraction of the fold over which the elevation ramps from 0 to its candidate.
    pub elevation_ramp: f64,
    /// Surviving paths collected per arm and torso angle before combining.
    pub survivors_per_arm: usize,
    /// Wall-clock limit, s.
    pub time_limit: f64,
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

    /// Checks the values; the error says which one is wrong.
    pub fn validate(&self) -> Result<(), String> {
        for (k, v) in [
            ("position_step", self.position_step),
            ("angle_step", self.angle_step),
            ("max_joint_jump", self.max_joint_jump),
            ("distinct", self.distinct),
            ("time_limit", self.time_limit),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{k} = {v}: expected a positive finite number"));
            }
        }
        if !(self.elevation_ramp > 0.0 && self.elevation_ramp <= 1.0) {
            return Err(format!(
                "elevation_ramp = {}: expected a fraction in (0, 1]",
                self.elevation_ramp
            ));
        }
        if self.max_branches == 0 || self.survivors_per_arm == 0 {
            return Err("max_branches and survivors_per_arm must be at least 1".into());
        }
        if self.azimuth_values == 0 || self.elevation_values == 0 {
            return Err("azimuth_values and elevation_values must be at least 1".into());
        }
        if self.torso_grid.is_empty() || self.torso_grid.iter().any(|t| !t.is_finite()) {
            return Err("torso_grid must hold at least one finite angle".into());
        }
        Ok(())
    }
}

/// The IK-based baseline planner.
#[derive(Debug, Clone, Default)]
pub struct IkBaseline {
    pub options: IkOptions,
}

/// A point of the closed-chain path: phase 0 grasp, 1 fold, 2 release; u in [0, 1].
#[derive(Debug, Clone, Copy, PartialEq)]
struct PathPoint {
    phase: u8,
    u: f64,
}

impl PathPoint {
    fn df_p(self) -> (f64, f64) {
        match self.phase {
            0 => (self.u, 0.0),
            1 => (1.0, self.u),
            _ => (1.0 - self.u, 1.0),
        }
    }
    fn describe(self) -> String {
        match self.phase {
            0 => format!("the grasp at d_f = {:.2}", self.u),
            1 => format!("the fold at p = {:.2}", self.u),
            _ => format!("the release at d_f = {:.2}", 1.0 - self.u),
        }
    }
}

/// C2 smootherstep on [0, 1], clamped outside.
fn smootherstep(t: f64) -> f64 {
    let t = t.clamp(0.0, 1.0);
    t * t * t * (10.0 - 15.0 * t + 6.0 * t * t)
}

/// One arm's relaxed values.
#[derive(Debug, Clone, Copy, PartialEq)]
struct ArmCandidate {
    azimuth: f64,
    elevation: f64,
}

impl ArmCandidate {
    fn elevation_at(&self, pt: PathPoint, ramp: f64) -> f64 {
        match pt.phase {
            0 => 0.0,
            1 => self.elevation * smootherstep(pt.u / ramp),
            _ => self.elevation,
        }
    }
}

/// A surviving arm path: joint values per path point.
#[derive(Debug, Clone)]
struct ArmPath {
    cand: ArmCandidate,
    q: Vec<[f64; ARM_DOF]>,
}

/// Why an arm candidate failed, and where.
#[derive(Debug, Clone)]
struct ArmFail {
    /// The path point where it failed.
    at: usize,
    /// How far its ladder got (0 for a pre-screen failure).
    reached: usize,
    why: String,
}

struct Ctx<'a> {
    task: &'a FoldTask,
    opts: &'a IkOptions,
    arms: Vec<ArmChain>,
    /// Per arm: names of the links of the arms placed after it (left out of its checks).
    others: Vec<HashSet<String>>,
    torso: Option<usize>,
    points: Vec<PathPoint>,
    resolution: f64,
    /// Largest ||F|| allowed inside a segment before it is bisected (half verify's).
    chord_tolerance: f64,
    clock: Instant,
    cancel: Option<&'a AtomicBool>,
}

impl Ctx<'_> {
    fn stop(&self) -> Option<String> {
        if self.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            return Some("cancelled".into());
        }
        (self.clock.elapsed().as_secs_f64() >= self.opts.time_limit)
            .then(|| format!("time limit of {} s reached", self.opts.time_limit))
    }

    /// Full state at path point i with the torso at `torso`, the arms placed before arm k
    /// on their paths, arm k's joints `q`, the arms after it at zero (left out of the
    /// collision checks), and the virtual coordinates of every placed arm and of `cand`.
    #[allow(clippy::too_many_arguments)]
    fn arm_state(
        &self,
        k: usize,
        torso: f64,
        q: &[f64; ARM_DOF],
        cand: &ArmCandidate,
        i: usize,
        placed: &[ArmPath],
    ) -> Vec<f64> {
        let mut x = vec![0.0; self.task.coordinates().len()];
        if let Some(t) = self.torso {
            x[t] = torso;
        }
        for (m, p) in placed.iter().enumerate() {
            self.arms[m].set(&mut x, &p.q[i]);
            self.set_virtual(&mut x, m, &p.cand, self.points[i]);
        }
        self.arms[k].set(&mut x, q);
        self.set_virtual(&mut x, k, cand, self.points[i]);
        x
    }

    fn set_virtual(&self, x: &mut [f64], k: usize, cand: &ArmCandidate, pt: PathPoint) {
        let (df, p) = pt.df_p();
        x[self.task.grasp_index()] = df;
        x[self.task.fold_index()] = p;
        x[self.task.azimuth_index(k)] = cand.azimuth;
        x[self.task.elevation_index(k)] = cand.elevation_at(pt, self.opts.elevation_ramp);
    }

    fn target(&self, k: usize, cand: &ArmCandidate, pt: PathPoint) -> (Vector3<f64>, Matrix3<f64>) {
        let mut x = vec![0.0; self.task.coordinates().len()];
        self.set_virtual(&mut x, k, cand, pt);
        let t = self.task.task_pose(k, &x);
        (t.position, t.rotation)
    }

    /// Collisions of state x that involve arm k (pairs with another arm's links ignored).
    fn arm_collision(&self, k: usize, x: &[f64]) -> Option<String> {
        if self.task.collision_free(x) {
            return None;
        }
        self.task
            .colliding_pairs(x)
            .into_iter()
            .find(|(a, b)| !self.others[k].contains(a) && !self.others[k].contains(b))
            .map(|(a, b)| format!("collision {a} <-> {b}"))
    }

    /// Interior points of the straight segment a -> b at the given resolution.
    fn segment_collision(
        &self,
        a: &[f64],
        b: &[f64],
        resolution: f64,
        check: &dyn Fn(&[f64]) -> Option<String>,
    ) -> Option<String> {
        let nr = self.task.robot().dof();
        let n = ((max_abs_diff(&a[..nr], &b[..nr]) / resolution).ceil() as usize).max(1);
        let mut z = a.to_vec();
        for m in 1..n {
            let t = m as f64 / n as f64;
            for (zi, (p, q)) in z.iter_mut().zip(a.iter().zip(b)) {
                *zi = p + (q - p) * t;
            }
            if let Some(w) = check(&z) {
                return Some(w);
            }
        }
        None
    }
}

/// The path points of grasp, fold and release: consecutive gripper poses differ by at most
/// the position and angle steps, for every arm and any elevation up to `max_elevation`.
fn discretise(task: &FoldTask, opts: &IkOptions, max_elevation: f64) -> Vec<PathPoint> {
    let ng = task.gripper_count();
    let n = task.coordinates().len();
    let mut out = Vec::new();
    for (phase, fine) in [(0u8, 400usize), (1, 8000), (2, 400)] {
        let pose = |u: f64| -> Vec<(Vector3<f64>, Matrix3<f64>)> {
            let mut x = vec![0.0; n];
            let (df, p) = PathPoint { phase, u }.df_p();
            x[task.grasp_index()] = df;
            x[task.fold_index()] = p;
            (0..ng)
                .map(|k| {
                    let t = task.task_pose(k, &x);
                    (t.position, t.rotation)
                })
                .collect()
        };
        let ramp = |u: f64| {
            if phase == 1 {
                max_elevation * smootherstep(u / opts.elevation_ramp)
            } else {
                0.0
            }
        };
        let mut prev = pose(0.0);
        let mut acc = 0.0;
        out.push(PathPoint { phase, u: 0.0 });
        for j in 1..=fine {
            let (u0, u1) = ((j - 1) as f64 / fine as f64, j as f64 / fine as f64);
            let cur = pose(u1);
            let de = (ramp(u1) - ramp(u0)).abs();
            let c = prev
                .iter()
                .zip(&cur)
                .map(|((p0, r0), (p1, r1))| {
                    let ang = Rotation3::from_matrix_unchecked(r1 * r0.transpose()).angle();
                    ((p1 - p0).norm() / opts.position_step).max((ang + de) / opts.angle_step)
                })
                .fold(0.0, f64::max);
            if acc + c > 1.0 && j > 1 {
                out.push(PathPoint { phase, u: u0 });
                acc = 0.0;
            }
            acc += c;
            prev = cur;
        }
        out.push(PathPoint { phase, u: 1.0 });
    }
    out
}

/// Evenly spaced values in [-h, h], zero first, then by size (positive first).
fn grid(h: f64, n: usize) -> Vec<f64> {
    let mut v: Vec<f64> = if n <= 1 || h == 0.0 {
        vec![0.0]
    } else {
        (0..n)
            .map(|i| -h + 2.0 * h * i as f64 / (n - 1) as f64)
            .collect()
    };
    v.sort_by(|a, b| a.abs().total_cmp(&b.abs()).then(b.total_cmp(a)));
    v.dedup();
    v
}

/// Counts of dropped candidates by reason, with one example each.
#[derive(Default)]
struct Drops(BTreeMap<String, (usize, String)>);

impl Drops {
    fn add(&mut self, key: String, example: String) {
        let e = self.0.entry(key).or_insert((0, example));
        e.0 += 1;
    }
    fn lines(&self) -> Vec<String> {
        self.0
            .iter()
            .map(|(k, (c, ex))| format!("{c} x {k} (e.g. {ex})"))
            .collect()
    }
}

impl IkBaseline {
    /// The planner with these options.
    pub fn new(options: IkOptions) -> IkBaseline {
        IkBaseline { options }
    }

    /// Plans the complete fold of `task` (approach, grasp, fold, release) the IK way;
    /// the plan returned passes [`verify()`] with the task's own options
    /// ([`FoldPlanOptions::from_task`]). `cancel`, when set, stops the search promptly.
    pub fn plan(
        &self,
        task: &Arc<FoldTask>,
        cancel: Option<&AtomicBool>,
    ) -> Result<(Plan, FoldPlanStats, VerifyReport), FoldPlanFailure> {
        let clock = Instant::now();
        let opts = &self.options;
        let stats = FoldPlanStats {
            planner: "ik".into(),
            ..Default::default()
        };
        let fail = |reason: String, stats: FoldPlanStats| {
            Err(FoldPlanFailure::after(reason, stats, clock))
        };
        if let Err(e) = opts.validate() {
            return fail(format!("invalid IK options: {e}"), stats);
        }
        if let Some(why) = task.unreachable() {
            return fail(why, stats);
        }
        let robot = task.robot();
        let ng = task.gripper_count();
        let torso = robot.joint_index("ext_axis").ok();
        let held: Vec<usize> = torso.into_iter().collect();
        let frames = task.gripper_frames();
        let mut arms = Vec::new();
        for (name, frame) in &frames {
            match ArmChain::new(robot, *frame, &held) {
                Ok(a) => arms.push(a),
                Err(e) => return fail(format!("gripper {name}: {e}"), stats),
            }
        }
        let others: Vec<HashSet<String>> = (0..ng)
            .map(|k| {
                // Arms are placed in order: the ones after k are not placed yet.
                let other_joints: HashSet<usize> = (k + 1..ng)
                    .flat_map(|m| arms[m].joints().iter().copied())
                    .collect();
                robot
                    .links()
                    .iter()
                    .enumerate()
                    .filter(|(l, _)| {
                        robot
                            .chain_of(crate::robot::FrameId(*l))
                            .any(|j| other_joints.contains(&j))
                    })
                    .map(|(_, link)| link.name.clone())
                    .collect()
            })
            .collect();
        let r = &task.spec().relax;
        let torsos: Vec<f64> = if r.torso && torso.is_some() {
            let (lo, hi) = torso
                .map(|t| (robot.lower_limits()[t], robot.upper_limits()[t]))
                .unwrap_or((0.0, 0.0));
            opts.torso_grid
                .iter()
                .copied()
                .filter(|t| (lo..=hi).contains(t))
                .collect()
        } else {
            vec![r.torso_fixed]
        };
        let azimuths = if r.azimuth {
            grid(r.azimuth_half_range, opts.azimuth_values)
        } else {
            vec![r.azimuth_fixed]
        };
        let elevations = if r.elevation {
            grid(r.elevation_half_range, opts.elevation_values)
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
            f.free.seed = opts.seed;
            f
        };
        let ctx = Ctx {
            task,
            opts,
            arms,
            others,
            torso,
            points: discretise(task, opts, max_elevation),
            resolution: fopts.verify.resolution,
            chord_tolerance: 0.5 * fopts.verify.segment_tolerance,
            clock,
            cancel,
        };
        let mut search = Search {
            ctx: &ctx,
            cands: &cands,
            fopts: &fopts,
            frames: &frames,
            stats,
            drops: Drops::default(),
            farthest: vec![None; ng],
            survived: vec![0; ng],
            tried: vec![0; ng],
            combos: 0,
            scratch: IkScratch::new(robot),
        };
        for (ti, &t) in torsos.iter().enumerate() {
            let mut placed = Vec::new();
            match search.arm(0, ti, t, &mut placed) {
                Ok(Some((plan, report))) => {
                    let mut stats = finish(search.stats, &search.drops);
                    stats.planning_seconds = clock.elapsed().as_secs_f64();
                    stats.states = plan.states.len();
                    return Ok((plan, stats, report));
                }
                Ok(None) => {}
                Err(why) => {
                    let reason = format!(
                        "{why} after {} arm candidates at torso angle {} of {}; {}",
                        search.stats.starts_tried,
                        ti + 1,
                        torsos.len(),
                        summary(
                            &ctx,
                            &search.farthest,
                            &search.survived,
                            &search.tried,
                            torsos.len()
                        )
                    );
                    return fail(reason, finish(search.stats, &search.drops));
                }
            }
        }
        let reason = if search.combos == 0 {
            summary(
                &ctx,
                &search.farthest,
                &search.survived,
                &search.tried,
                torsos.len(),
            )
        } else {
            format!(
                "{} complete paths of both arms all failed the final check (last: {}); {}",
                search.combos,
                search.last_combined(),
                summary(
                    &ctx,
                    &search.farthest,
                    &search.survived,
                    &search.tried,
                    torsos.len()
                )
            )
        };
        fail(reason, finish(search.stats, &search.drops))
    }
}

/// The depth-first search over arms: arm k's candidates are laddered against the paths of
/// the arms placed before it; once every arm has a path, the combination is checked.
struct Search<'a> {
    ctx: &'a Ctx<'a>,
    cands: &'a [(usize, usize, ArmCandidate)],
    fopts: &'a FoldPlanOptions,
    frames: &'a [(String, crate::robot::FrameId)],
    stats: FoldPlanStats,
    drops: Drops,
    farthest: Vec<Option<ArmFail>>,
    /// Per arm: candidates whose ladder survived, and candidates tried.
    survived: Vec<usize>,
    tried: Vec<usize>,
    combos: usize,
    scratch: IkScratch,
}

impl Search<'_> {
    fn last_combined(&self) -> String {
        self.drops
            .0
            .iter()
            .filter(|(k, _)| k.starts_with("combined"))
            .map(|(_, (_, ex))| ex.clone())
            .next_back()
            .unwrap_or_default()
    }

    /// Ok(Some) a verified plan, Ok(None) nothing with these placed arms, Err a stop.
    fn arm(
        &mut self,
        k: usize,
        ti: usize,
        t: f64,
        placed: &mut Vec<ArmPath>,
    ) -> Result<Option<(Plan, VerifyReport)>, String> {
        let ctx = self.ctx;
        let ng = ctx.arms.len();
        if k == ng {
            if let Some(why) = ctx.stop() {
                return Err(why);
            }
            self.combos += 1;
            let paths: Vec<&ArmPath> = placed.iter().collect();
            return match combine(ctx, t, &paths, self.fopts, &mut self.scratch) {
                Ok(done) => Ok(Some(done)),
                Err(why) => {
                    self.drops.add(
                        format!(
                            "combined path: {}",
                            why.split(':').next().unwrap_or("").trim()
                        ),
                        format!("torso {:.0} deg: {why}", t.to_degrees()),
                    );
                    Ok(None)
                }
            };
        }
        let mut survivors = 0;
        for (ai, ei, cand) in self.cands {
            if let Some(why) = ctx.stop() {
                return Err(why);
            }
            self.stats.starts_tried += 1;
            self.tried[k] += 1;
            let rng_seed = ctx
                .opts
                .seed
                .wrapping_mul(0x9E37_79B9_7F4A_7C15)
                .wrapping_add((((ti * 4 + k) * 64 + ai) * 64 + ei) as u64)
                .wrapping_add(1_000_003 * placed.len() as u64);
            match arm_ladder(ctx, k, t, cand, placed, rng_seed, &mut self.scratch) {
                Ok(path) => {
                    self.survived[k] += 1;
                    placed.push(path);
                    let r = self.arm(k + 1, ti, t, placed)?;
                    placed.pop();
                    if r.is_some() {
                        return Ok(r);
                    }
                    survivors += 1;
                    if survivors >= ctx.opts.survivors_per_arm {
                        return Ok(None);
                    }
                }
                Err(f) => {
                    if f.why.starts_with("stopped") {
                        if let Some(why) = ctx.stop() {
                            return Err(why);
                        }
                    }
                    let kind = f.why.split(" <-> ").next().unwrap_or("").to_string();
                    let phase =
                        ["the grasp", "the fold", "the release"][ctx.points[f.at].phase as usize];
                    self.drops.add(
                        format!("{} in {phase}: {kind}", self.frames[k].0),
                        format!(
                            "torso {:.0} deg, azimuth {:.0} deg, elevation {:.0} deg: {} at {}",
                            t.to_degrees(),
                            cand.azimuth.to_degrees(),
                            cand.elevation.to_degrees(),
                            f.why,
                            ctx.points[f.at].describe()
                        ),
                    );
                    if self.farthest[k]
                        .as_ref()
                        .is_none_or(|b| f.reached > b.reached)
                    {
                        self.farthest[k] = Some(f);
                    }
                }
            }
        }
        Ok(None)
    }
}

fn finish(mut stats: FoldPlanStats, drops: &Drops) -> FoldPlanStats {
    stats.dropped = drops.lines();
    stats
}

/// One line: which arm got how far.
fn summary(
    ctx: &Ctx,
    farthest: &[Option<ArmFail>],
    survived: &[usize],
    tried: &[usize],
    torsos: usize,
) -> String {
    let frames = ctx.task.gripper_frames();
    let mut parts = Vec::new();
    for (k, f) in farthest.iter().enumerate() {
        let name = &frames[k].0;
        match (f, survived[k]) {
            (_, s) if s > 0 => parts.push(format!(
                "{name}: {s} of {} candidates survived",
                tried[k]
            )),
            (Some(f), _) => parts.push(format!(
                "no IK branch for {name} survives {} ({}) for any of {} candidates over {torsos} torso angles",
                ctx.points[f.at].describe(),
                f.why,
                tried[k]
            )),
            (None, _) => {}
        }
    }
    if parts.is_empty() {
        "no candidate was tried".into()
    } else {
        parts.join("; ")
    }
}

/// The ladder of one arm and candidate: IK branches at every path point, edges with
/// bounded joint jumps and collision-free segments, the shortest joint-space path.
fn arm_ladder(
    ctx: &Ctx,
    k: usize,
    torso: f64,
    cand: &ArmCandidate,
    placed: &[ArmPath],
    rng_seed: u64,
    s: &mut IkScratch,
) -> Result<ArmPath, ArmFail> {
    let robot = ctx.task.robot();
    let arm = &ctx.arms[k];
    let opts = ctx.opts;
    let n = ctx.points.len();
    let mut q = vec![0.0; robot.dof()];
    if let Some(t) = ctx.torso {
        q[t] = torso;
    }
    let base = q.clone();
    let mut rng = ChaCha8Rng::seed_from_u64(rng_seed);
    let solve = |q: &mut Vec<f64>, i: usize, s: &mut IkScratch| -> bool {
        let (pos, rot) = ctx.target(k, cand, ctx.points[i]);
        solve_arm_ik_matrix(robot, arm, &pos, &rot, q, &opts.solve, s) == IkStop::Converged
    };
    let random_arm = |rng: &mut ChaCha8Rng| -> [f64; ARM_DOF] {
        let (lo, hi) = arm.limits();
        std::array::from_fn(|i| rng.random_range(lo[i]..hi[i]))
    };
    // Pre-screen: an IK solution must exist at the ends of the fold and of the release.
    let mut screen_seeds = fixed_arm_seeds(arm, &base);
    for _ in 0..opts.start_seeds {
        screen_seeds.push(random_arm(&mut rng));
    }
    for i in [
        ctx.points
            .iter()
            .rposition(|p| p.phase == 1)
            .unwrap_or(n - 1),
        n - 1,
    ] {
        let ok = screen_seeds.iter().any(|sd| {
            q.copy_from_slice(&base);
            arm.set(&mut q, sd);
            solve(&mut q, i, s)
        });
        if !ok {
            return Err(ArmFail {
                at: i,
                reached: 0,
                why: "no IK solution".into(),
            });
        }
    }
    // Layers: (joint values, cost, back pointer).
    let mut layers: Vec<Vec<([f64; ARM_DOF], f64, usize)>> = Vec::with_capacity(n);
    let mut first = Vec::new();
    let mut seeds = fixed_arm_seeds(arm, &base);
    for _ in 0..opts.start_seeds {
        seeds.push(random_arm(&mut rng));
    }
    let mut last_why = "no IK solution".to_string();
    for sd in &seeds {
        q.copy_from_slice(&base);
        arm.set(&mut q, sd);
        if !solve(&mut q, 0, s) {
            continue;
        }
        let v = arm.get(&q);
        if first
            .iter()
            .any(|(o, _, _): &([f64; ARM_DOF], f64, usize)| max_abs_diff(o, &v) <= opts.distinct)
        {
            continue;
        }
        let x = ctx.arm_state(k, torso, &v, cand, 0, placed);
        if let Some(w) = ctx.arm_collision(k, &x) {
            last_why = w;
            continue;
        }
        first.push((v, 0.0, 0));
    }
    if first.is_empty() {
        return Err(ArmFail {
            at: 0,
            reached: 0,
            why: last_why,
        });
    }
    first.truncate(opts.max_branches);
    layers.push(first);
    for i in 1..n {
        if i % 32 == 0 && ctx.stop().is_some() {
            return Err(ArmFail {
                at: i,
                reached: i,
                why: "stopped: time limit or cancel".into(),
            });
        }
        let prev = &layers[i - 1];
        let mut found: Vec<[f64; ARM_DOF]> = Vec::new();
        let mut try_seed = |sd: &[f64; ARM_DOF], s: &mut IkScratch| {
            q.copy_from_slice(&base);
            arm.set(&mut q, sd);
            if solve(&mut q, i, s) {
                let v = arm.get(&q);
                if found.iter().all(|o| max_abs_diff(o, &v) > opts.distinct) {
                    found.push(v);
                }
            }
        };
        for (pq, _, _) in prev {
            try_seed(pq, s);
        }
        for _ in 0..opts.seeds_per_step {
            let sd = random_arm(&mut rng);
            try_seed(&sd, s);
        }
        let mut layer = Vec::new();
        let mut why = if found.is_empty() {
            "no IK solution".to_string()
        } else {
            format!("joint jump above {} rad", opts.max_joint_jump)
        };
        for v in found {
            let mut preds: Vec<(f64, usize)> = prev
                .iter()
                .enumerate()
                .filter(|(_, (pq, _, _))| max_abs_diff(pq, &v) <= opts.max_joint_jump)
                .map(|(j, (pq, c, _))| {
                    let d: f64 = pq.iter().zip(&v).map(|(a, b)| (a - b) * (a - b)).sum();
                    (c + d.sqrt(), j)
                })
                .collect();
            if preds.is_empty() {
                continue;
            }
            let x = ctx.arm_state(k, torso, &v, cand, i, placed);
            if let Some(w) = ctx.arm_collision(k, &x) {
                why = w;
                continue;
            }
            preds.sort_by(|a, b| a.0.total_cmp(&b.0));
            for (c, j) in preds {
                let xa = ctx.arm_state(k, torso, &prev[j].0, cand, i - 1, placed);
                let seg = ctx
                    .segment_collision(&xa, &x, ctx.resolution * 2.0, &|z| ctx.arm_collision(k, z));
                match seg {
                    None => {
                        layer.push((v, c, j));
                        break;
                    }
                    Some(w) => why = w,
                }
            }
        }
        if layer.is_empty() {
            return Err(ArmFail {
                at: i,
                reached: i,
                why,
            });
        }
        layer.sort_by(|a, b| a.1.total_cmp(&b.1));
        layer.truncate(opts.max_branches);
        layers.push(layer);
    }
    // Back-track the cheapest path.
    let mut out = vec![[0.0; ARM_DOF]; n];
    let last = &layers[n - 1];
    let mut j = (0..last.len())
        .min_by(|&a, &b| last[a].1.total_cmp(&last[b].1))
        .unwrap_or(0);
    for i in (0..n).rev() {
        out[i] = layers[i][j].0;
        j = layers[i][j].2;
    }
    Ok(ArmPath {
        cand: *cand,
        q: out,
    })
}

/// Builds the full states of the combined arm paths, bisects joint steps above the plan's
/// maximum with further IK solutions, checks every collision, adds the approach, thins,
/// and verifies.
fn combine(
    ctx: &Ctx,
    torso: f64,
    paths: &[&ArmPath],
    fopts: &FoldPlanOptions,
    s: &mut IkScratch,
) -> Result<(Plan, VerifyReport), String> {
    let task = ctx.task;
    let robot = task.robot();
    let nr = robot.dof();
    let n = task.coordinates().len();
    let max_step = fopts.verify.max_joint_step;
    let state = |pt: PathPoint, qs: &[[f64; ARM_DOF]]| -> Vec<f64> {
        let mut x = vec![0.0; n];
        if let Some(t) = ctx.torso {
            x[t] = torso;
        }
        for (k, p) in paths.iter().enumerate() {
            ctx.arms[k].set(&mut x, &qs[k]);
            ctx.set_virtual(&mut x, k, &p.cand, pt);
        }
        x
    };
    let mut pts: Vec<(PathPoint, Vec<f64>)> = Vec::new();
    for (i, &pt) in ctx.points.iter().enumerate() {
        let qs: Vec<[f64; ARM_DOF]> = paths.iter().map(|p| p.q[i]).collect();
        let x = state(pt, &qs);
        if let Some((ppt, px)) = pts.last().cloned() {
            if ppt.phase == pt.phase {
                refine(
                    ctx,
                    paths,
                    &state,
                    (ppt, &px),
                    (pt, &x),
                    max_step,
                    0,
                    &mut pts,
                    s,
                )?;
            }
        }
        pts.push((pt, x));
    }
    // Every collision, states and segments, at verify's resolution.
    let check = |z: &[f64]| -> Option<String> {
        if task.collision_free(z) {
            return None;
        }
        let pairs: Vec<String> = task
            .colliding_pairs(z)
            .iter()
            .map(|(a, b)| format!("{a} <-> {b}"))
            .collect();
        Some(format!("collision {}", pairs.join(", ")))
    };
    for (i, (pt, x)) in pts.iter().enumerate() {
        if let Some(w) = check(x) {
            return Err(format!("{w} at {}", pt.describe()));
        }
        if i > 0 {
            if let Some(w) = ctx.segment_collision(&pts[i - 1].1, x, ctx.resolution, &check) {
                return Err(format!("{w} before {}", pt.describe()));
            }
        }
    }
    let part = |phase: u8| -> Vec<Vec<f64>> {
        pts.iter()
            .filter(|(p, _)| p.phase == phase)
            .map(|(_, x)| x.clone())
            .collect()
    };
    let (grasp, fold, release) = (part(0), part(1), part(2));
    let start = grasp[0].clone();
    let plan = assemble(task, &start, grasp, fold, release, fopts, nr)?;
    let report = verify(task, &plan, &fopts.verify);
    if report.valid {
        return Ok((plan, report));
    }
    let first = &report.violations[0];
    Err(format!(
        "verify: state {} {}: {}",
        first.state, first.what, first.detail
    ))
}

/// Builds the full state at a path point from every arm's joint values.
type StateFn<'a> = dyn Fn(PathPoint, &[[f64; ARM_DOF]]) -> Vec<f64> + 'a;

/// Inserts IK states between `a` and `b` (same phase) until no joint moves more than
/// `max_step` between consecutive states; each new state is solved for every arm from
/// the linear interpolation of its neighbours.
#[allow(clippy::too_many_arguments)]
fn refine(
    ctx: &Ctx,
    paths: &[&ArmPath],
    state: &StateFn,
    a: (PathPoint, &[f64]),
    b: (PathPoint, &[f64]),
    max_step: f64,
    depth: usize,
    out: &mut Vec<(PathPoint, Vec<f64>)>,
    s: &mut IkScratch,
) -> Result<(), String> {
    let nr = ctx.task.robot().dof();
    let jump = max_abs_diff(&a.1[..nr], &b.1[..nr]);
    // The straight joint-space segment leaves the task path between the states (the
    // gripper path is curved and its speed in p varies): its residual at interior points.
    let chord = if jump <= max_step {
        let mut z = a.1.to_vec();
        let mut worst = 0.0f64;
        for t in [0.25, 0.5, 0.75] {
            for (zi, (p, q)) in z.iter_mut().zip(a.1.iter().zip(b.1)) {
                *zi = p + (q - p) * t;
            }
            worst = worst.max(ctx.task.residual(&z));
        }
        worst
    } else {
        f64::INFINITY
    };
    if chord <= ctx.chord_tolerance {
        return Ok(());
    }
    if depth > 8 {
        return Err(format!(
            "the segment before {} cannot be bisected below {max_step} rad and ||F|| {:.1e} (joint step {jump:.3} rad, ||F|| {chord:.2e})",
            b.0.describe(),
            ctx.chord_tolerance
        ));
    }
    let mid = PathPoint {
        phase: a.0.phase,
        u: 0.5 * (a.0.u + b.0.u),
    };
    let robot = ctx.task.robot();
    let mut qs = Vec::new();
    for (k, p) in paths.iter().enumerate() {
        let arm = &ctx.arms[k];
        let mut q: Vec<f64> = a.1[..nr]
            .iter()
            .zip(&b.1[..nr])
            .map(|(x, y)| 0.5 * (x + y))
            .collect();
        let (pos, rot) = ctx.target(k, &p.cand, mid);
        if solve_arm_ik_matrix(robot, arm, &pos, &rot, &mut q, &ctx.opts.solve, s)
            != IkStop::Converged
        {
            return Err(format!(
                "no IK solution when bisecting at {}",
                mid.describe()
            ));
        }
        qs.push(arm.get(&q));
    }
    let xm = state(mid, &qs);
    for (k, _) in paths.iter().enumerate() {
        let arm = &ctx.arms[k];
        let (va, vm, vb) = (arm.get(a.1), arm.get(&xm), arm.get(b.1));
        let bound = jump.max(max_step);
        if max_abs_diff(&va, &vm) > bound || max_abs_diff(&vm, &vb) > bound {
            return Err(format!(
                "branch flip when bisecting at {} (arm {})",
                mid.describe(),
                ctx.task.gripper_frames()[k].0
            ));
        }
    }
    refine(
        ctx,
        paths,
        state,
        a,
        (mid, &xm),
        max_step,
        depth + 1,
        out,
        s,
    )?;
    out.push((mid, xm.clone()));
    refine(
        ctx,
        paths,
        state,
        (mid, &xm),
        b,
        max_step,
        depth + 1,
        out,
        s,
    )
}
