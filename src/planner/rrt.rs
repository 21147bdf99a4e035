//! The search loops shared by the atlas and projection planners: single-tree RRT
//! with goal bias and RRT-Connect (Kuffner and LaValle, ICRA 2000). A `Steer`
//! supplies sampling and extension; everything else (validation of the query,
//! budget, path assembly, densification) lives here.
use super::postprocess;
use super::space::Space;
use super::space::SpaceScratch;
use super::stats::{PlannerStats, StopReason};
use super::tree::Tree;
use super::{Goal, PlanError, PlanResult, PlannerOptions};
use crate::manifold::{project, residual_norm, ProjectOptions, ProjectScratch};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::time::Instant;

/// Outcome of one extension.
pub(crate) enum Extend {
    /// Nothing added.
    Trapped,
    /// Nodes added; the last is given.
    Advanced(usize),
    /// Reached the target: for a state target, the given node joins it by a
    /// checked straight segment; for a sample, the given node is the last added.
    Reached(usize),
}

pub(crate) trait Steer {
    /// Adds `x` as a root of `tree` (the atlas gives it a chart).
    fn root(&mut self, tree: &mut Tree, x: &[f64], what: &'static str) -> Result<usize, PlanError>;
    /// Draws a target into `out` for the tree to be extended towards it: the start tree
    /// if `forward`, else the goal tree.
    fn sample(&mut self, rng: &mut ChaCha8Rng, out: &mut [f64], forward: bool);
    /// Extends `tree` from node `from` towards `target`.
    fn extend(
        &mut self,
        tree: &mut Tree,
        from: usize,
        target: &[f64],
        target_is_state: bool,
        max_len: f64,
    ) -> Extend;
    fn charts(&self) -> usize;
    fn chart_limit_hit(&self) -> bool;
    fn projections(&self) -> usize;
}

/// Whether a tree grown in direction `forward` may join `from` to `to`: the progress
/// coordinates move the right way and the motion is valid: the straight segment, or,
/// when the planner densifies, the refined segment the final refinement will put in its
/// place ([`postprocess::Refiner::segment_ok`]), or with the refiner deferring, the
/// straight segment at the refined pieces' check points
/// ([`postprocess::Refiner::segment_plausible`]); in path order.
pub(crate) fn edge_ok(
    space: &Space,
    scratch: &mut SpaceScratch,
    refiner: &mut Option<postprocess::Refiner<'_>>,
    from: &[f64],
    to: &[f64],
    forward: bool,
) -> bool {
    space.monotone_ok(from, to, forward)
        && match refiner {
            None => space.segment_valid(from, to, scratch),
            Some(r) => {
                let (a, b) = if forward { (from, to) } else { (to, from) };
                if r.defers() {
                    r.segment_plausible(a, b)
                } else {
                    r.segment_ok(a, b)
                }
            }
        }
}

/// Plans by `run(deferred)`: deferring the split edges' refined checks where `opts` asks
/// for it ([`PlannerOptions::defer_refinement`] with `densify`), and if that run's path
/// fails its refinement, again with the checks made as edges are added (the result then
/// says `replanned`). `run` builds the planner's steer afresh, from the seed, and a [`Run`]
/// with the given `deferred` and the first run's clock.
pub(crate) fn plan_deferring(
    opts: &PlannerOptions,
    mut run: impl FnMut(bool) -> Result<Option<PlanResult>, PlanError>,
) -> Result<PlanResult, PlanError> {
    let defer = opts.densify && opts.defer_refinement;
    if let Some(result) = run(defer)? {
        return Ok(result);
    }
    let mut result = run(false)?.expect("a run that does not defer returns the path it finds");
    result.stats.replanned = true;
    Ok(result)
}

/// Draws from a goal set per goal root wanted before giving up (a goal set whose samples
/// fail 49 times in 50 still gives its roots).
const GOAL_TRIES_PER_SAMPLE: usize = 50;

/// Checks a start or goal state; returns the typed reason it cannot be used.
fn validate_state(
    space: &Space,
    x: &[f64],
    is_start: bool,
    scratch: &mut SpaceScratch,
) -> Result<(), PlanError> {
    let what = if is_start { "start" } else { "goal" };
    if x.len() != space.dim() {
        return Err(PlanError::DimensionMismatch {
            what,
            expected: space.dim(),
            got: x.len(),
        });
    }
    let r = residual_norm(&space.system(), x);
    if !(r <= space.tolerance()) {
        return Err(if is_start {
            PlanError::StartOffManifold { residual: r }
        } else {
            PlanError::GoalOffManifold { residual: r }
        });
    }
    if let Some(i) = space.out_of_bounds(x) {
        return Err(if is_start {
            PlanError::StartOutOfBounds {
                coord: i,
                value: x[i],
            }
        } else {
            PlanError::GoalOutOfBounds {
                coord: i,
                value: x[i],
            }
        });
    }
    if !space.is_valid(x, scratch) {
        return Err(if is_start {
            PlanError::StartInvalid
        } else {
            PlanError::GoalInvalid
        });
    }
    Ok(())
}

/// Draws goal states from a goal set: each sample is projected, checked, and kept
/// if on the manifold, valid and not behind the start in a monotone coordinate.
fn sample_goals(
    space: &Space,
    set: &dyn super::GoalSet,
    start: &[f64],
    rng: &mut ChaCha8Rng,
    wanted: usize,
    tries: usize,
) -> Vec<Vec<f64>> {
    let sys = space.system();
    let mut ps = ProjectScratch::for_constraint(&sys);
    let popts = ProjectOptions {
        tolerance: space.tolerance(),
        ..Default::default()
    };
    let mut out = Vec::new();
    let mut x = vec![0.0; space.dim()];
    let mut scratch = space.scratch();
    for _ in 0..tries {
        if out.len() >= wanted {
            break;
        }
        if !set.sample(rng, &mut x) {
            continue;
        }
        if !project(&sys, &mut x, &popts, &mut ps).converged() {
            continue;
        }
        if space.state_ok(&x, &mut scratch)
            && space.monotone_ok(start, &x, true)
            && set.is_satisfied(&x)
        {
            out.push(x.clone());
        }
    }
    out
}

pub(crate) struct Run<'a> {
    pub space: &'a Space,
    pub opts: &'a PlannerOptions,
    pub clock: Instant,
    /// The steer's refiner defers the refined checks of split edges: a path found is
    /// returned only if its refinement succeeds (else `None`).
    pub deferred: bool,
}

impl Run<'_> {
    fn stats(&self, it: usize, nodes: usize, steer: &dyn Steer, stop: StopReason) -> PlannerStats {
        PlannerStats {
            iterations: it,
            nodes,
            charts: steer.charts(),
            projections: steer.projections(),
            seconds: self.clock.elapsed().as_secs_f64(),
            stop,
            replanned: false,
        }
    }

    /// Returns the stop reason if the budget is spent.
    fn spent(&self, it: usize, steer: &dyn Steer) -> Option<StopReason> {
        if steer.chart_limit_hit() {
            Some(StopReason::ChartLimit)
        } else if it >= self.opts.budget.iterations {
            Some(StopReason::IterationLimit)
        } else if self.clock.elapsed().as_secs_f64() >= self.opts.budget.seconds {
            Some(StopReason::TimeLimit)
        } else {
            None
        }
    }

    fn fail(&self, stats: PlannerStats) -> PlanError {
        if stats.stop == StopReason::ChartLimit {
            PlanError::ChartLimit { stats }
        } else {
            PlanError::BudgetExhausted { stats }
        }
    }

    /// The path found, refined when densifying; `None` if its edges' refined checks
    /// were deferred and its refinement fails (a midpoint does not project, is invalid or
    /// out of order, or a refined piece is invalid).
    fn finish(&self, mut path: Vec<Vec<f64>>, stats: PlannerStats) -> Option<PlanResult> {
        for x in path.iter_mut() {
            self.space.wrap(x);
        }
        path.dedup_by(|a, b| a == b);
        if self.opts.densify {
            match postprocess::refine(self.space, &path, None) {
                Ok(p) => path = p,
                Err(_) if self.deferred => return None,
                // Every edge's refined motion was checked as it was added, so this does
                // not happen; were it to, the unrefined path is returned and the
                // independent check reports which segment leaves the tolerance.
                Err(_) => {}
            }
        }
        let mut stats = stats;
        stats.seconds = self.clock.elapsed().as_secs_f64();
        Some(PlanResult { path, stats })
    }

    /// Validates start and goal, and returns the goal roots.
    fn prepare(
        &self,
        start: &[f64],
        goal: &Goal,
        rng: &mut ChaCha8Rng,
    ) -> Result<Vec<Vec<f64>>, PlanError> {
        self.opts.params.validate()?;
        let mut scratch = self.space.scratch();
        validate_state(self.space, start, true, &mut scratch)?;
        match goal {
            Goal::State(g) => {
                validate_state(self.space, g, false, &mut scratch)?;
                for &i in self.space.monotone() {
                    if g[i] < start[i] {
                        return Err(PlanError::GoalBehindStart { coord: i });
                    }
                }
                Ok(vec![g.clone()])
            }
            Goal::Set(set) => {
                let tries = GOAL_TRIES_PER_SAMPLE * self.opts.goal_samples.max(1);
                let g = sample_goals(
                    self.space,
                    &**set,
                    start,
                    rng,
                    self.opts.goal_samples.max(1),
                    tries,
                );
                if g.is_empty() {
                    return Err(PlanError::NoGoalSample { tries });
                }
                Ok(g)
            }
        }
    }

    /// RRT-Connect: alternate trees; extend one towards a sample, then connect the
    /// other to the new node. `None`: a path was found but its deferred refinement
    /// failed ([`Run::finish`]).
    pub fn connect(
        &self,
        steer: &mut dyn Steer,
        start: &[f64],
        goal: &Goal,
    ) -> Result<Option<PlanResult>, PlanError> {
        let space = self.space;
        let mut rng = ChaCha8Rng::seed_from_u64(self.opts.seed);
        let goals = self.prepare(start, goal, &mut rng)?;
        let mut ts = Tree::new(space, true);
        let mut tg = Tree::new(space, false);
        steer.root(&mut ts, start, "start")?;
        let goal_set = match goal {
            Goal::Set(s) => Some(s.clone()),
            Goal::State(_) => None,
        };
        if let Some(set) = &goal_set {
            if set.is_satisfied(start) {
                let st = self.stats(0, 1, steer, StopReason::Solved);
                return Ok(self.finish(vec![start.to_vec()], st));
            }
        }
        for g in &goals {
            steer.root(&mut tg, g, "goal")?;
        }
        let mut target = vec![0.0; space.dim()];
        let mut it = 0;
        let mut a_is_start = true;
        loop {
            if let Some(stop) = self.spent(it, steer) {
                let st = self.stats(it, ts.len() + tg.len(), steer, stop);
                return Err(self.fail(st));
            }
            it += 1;
            steer.sample(&mut rng, &mut target, a_is_start);
            let (ta, tb) = if a_is_start {
                (&mut ts, &mut tg)
            } else {
                (&mut tg, &mut ts)
            };
            let na = ta.nearest(space, &target);
            let before_a = ta.len();
            let r = steer.extend(ta, na, &target, false, self.opts.range);
            let n = match r {
                Extend::Trapped => None,
                Extend::Advanced(n) | Extend::Reached(n) => Some(n),
            };
            if let Some(n) = n {
                if let (Some(set), true) = (&goal_set, a_is_start) {
                    if let Some(i) = (before_a..ta.len()).find(|&i| set.is_satisfied(ta.state(i))) {
                        let st = self.stats(it, ta.len() + tb.len(), steer, StopReason::Solved);
                        return Ok(self.finish(ta.branch(i), st));
                    }
                }
                let q = ta.state(n).to_vec();
                let nb = tb.nearest(space, &q);
                let before_b = tb.len();
                if let Extend::Reached(m) = steer.extend(tb, nb, &q, true, f64::INFINITY) {
                    let st = self.stats(it, ta.len() + tb.len(), steer, StopReason::Solved);
                    let (mut path, mut rest) = if a_is_start {
                        (ta.branch(n), tb.branch(m))
                    } else {
                        (tb.branch(m), ta.branch(n))
                    };
                    rest.reverse();
                    path.extend(rest);
                    return Ok(self.finish(path, st));
                }
                if let (Some(set), false) = (&goal_set, a_is_start) {
                    if let Some(i) = (before_b..tb.len()).find(|&i| set.is_satisfied(tb.state(i))) {
                        let st = self.stats(it, ta.len() + tb.len(), steer, StopReason::Solved);
                        return Ok(self.finish(tb.branch(i), st));
                    }
                }
            }
            a_is_start = !a_is_start;
        }
    }

    /// Single-tree RRT with goal bias: with probability `goal_bias` steer towards
    /// a goal state (a goal root for goal sets), else towards a sample. `None` as for
    /// [`Run::connect`].
    pub fn single(
        &self,
        steer: &mut dyn Steer,
        start: &[f64],
        goal: &Goal,
    ) -> Result<Option<PlanResult>, PlanError> {
        let space = self.space;
        let mut rng = ChaCha8Rng::seed_from_u64(self.opts.seed);
        let goals = self.prepare(start, goal, &mut rng)?;
        let goal_set = match goal {
            Goal::Set(s) => Some(s.clone()),
            Goal::State(_) => None,
        };
        let mut ts = Tree::new(space, true);
        steer.root(&mut ts, start, "start")?;
        if let Some(set) = &goal_set {
            if set.is_satisfied(start) {
                let st = self.stats(0, 1, steer, StopReason::Solved);
                return Ok(self.finish(vec![start.to_vec()], st));
            }
        }
        let mut target = vec![0.0; space.dim()];
        let mut it = 0;
        loop {
            if let Some(stop) = self.spent(it, steer) {
                let st = self.stats(it, ts.len(), steer, stop);
                return Err(self.fail(st));
            }
            it += 1;
            let to_goal = rng.random::<f64>() < self.opts.goal_bias;
            let gi = if to_goal {
                let gi = rng.random_range(0..goals.len());
                target.copy_from_slice(&goals[gi]);
                Some(gi)
            } else {
                steer.sample(&mut rng, &mut target, true);
                None
            };
            let near = ts.nearest(space, &target);
            let before = ts.len();
            let r = steer.extend(&mut ts, near, &target, gi.is_some(), self.opts.range);
            if let (Extend::Reached(n), Some(gi)) = (&r, gi) {
                let st = self.stats(it, ts.len(), steer, StopReason::Solved);
                let mut path = ts.branch(*n);
                let mut g = goals[gi].clone();
                if let Some(last) = path.last() {
                    let mut u = vec![0.0; g.len()];
                    space.unwrap_near(last, &goals[gi], &mut u);
                    g = u;
                }
                path.push(g);
                return Ok(self.finish(path, st));
            }
            if let Some(set) = &goal_set {
                if let Some(i) = (before..ts.len()).find(|&i| set.is_satisfied(ts.state(i))) {
                    let st = self.stats(it, ts.len(), steer, StopReason::Solved);
                    return Ok(self.finish(ts.branch(i), st));
                }
            } else if before < ts.len() {
                // A state goal reached by chance while extending towards a sample.
                let g = &goals[0];
                if let Some(i) =
                    (before..ts.len()).find(|&i| space.segment_length(ts.state(i), g) < 1e-9)
                {
                    let st = self.stats(it, ts.len(), steer, StopReason::Solved);
                    return Ok(self.finish(ts.branch(i), st));
                }
            }
        }
    }
}
