//! Projection RRT-Connect: ambient samples, steps of delta towards the target
//! each projected onto the manifold by Newton with minimum-norm steps (CBiRRT,
//! Berenson, Srinivasa, Ferguson and Kuffner, ICRA 2009; OMPL
//! `ProjectedStateSpace`). The baseline the atlas planners are measured against.
use super::geodesic::{dist, geodesic_step, sample_bounds, StepScratch};
use super::postprocess::Refiner;
use super::rrt::{edge_ok, plan_deferring, Extend, Run, Steer};
use super::space::{Space, SpaceScratch};
use super::tree::{Tree, ROOT};
use super::{Goal, PlanError, PlanResult, PlannerOptions};
use crate::manifold::WithLocks;
use rand_chacha::ChaCha8Rng;
use std::time::Instant;

/// The projection planner (bidirectional); see the module doc.
pub struct ProjectionRrt {
    opts: PlannerOptions,
}

impl ProjectionRrt {
    /// A projection RRT-Connect with these options (delta, lambda and the budget
    /// are used; the chart parameters are ignored).
    pub fn new(opts: PlannerOptions) -> Self {
        Self { opts }
    }

    /// Plans from `start` to `goal` in `space`.
    pub fn plan(&self, space: &Space, start: &[f64], goal: &Goal) -> Result<PlanResult, PlanError> {
        let clock = Instant::now();
        let system = space.system();
        plan_deferring(&self.opts, |deferred| {
            let mut steer = ProjectionSteer::new(space, &system, &self.opts, deferred);
            let run = Run {
                space,
                opts: &self.opts,
                clock,
                deferred,
            };
            run.connect(&mut steer, start, goal)
        })
    }
}

struct ProjectionSteer<'a> {
    space: &'a Space,
    system: &'a WithLocks<'a>,
    delta: f64,
    lambda: f64,
    scratch: StepScratch,
    projections: usize,
    refiner: Option<Refiner<'a>>,
    space_scratch: SpaceScratch,
    x_prev: Vec<f64>,
    x_new: Vec<f64>,
    target: Vec<f64>,
}

impl<'a> ProjectionSteer<'a> {
    fn new(
        space: &'a Space,
        system: &'a WithLocks<'a>,
        opts: &PlannerOptions,
        deferred: bool,
    ) -> Self {
        let n = space.dim();
        Self {
            space,
            system,
            delta: opts.params.delta,
            lambda: opts.params.lambda,
            scratch: StepScratch::new(space),
            projections: 0,
            refiner: opts
                .densify
                .then(|| Refiner::new(space, None).deferring(deferred)),
            space_scratch: space.scratch(),
            x_prev: vec![0.0; n],
            x_new: vec![0.0; n],
            target: vec![0.0; n],
        }
    }
}

impl Steer for ProjectionSteer<'_> {
    fn root(
        &mut self,
        tree: &mut Tree,
        x: &[f64],
        _what: &'static str,
    ) -> Result<usize, PlanError> {
        Ok(tree.add(self.space, x, ROOT, 0))
    }

    fn sample(&mut self, rng: &mut ChaCha8Rng, out: &mut [f64], _forward: bool) {
        sample_bounds(self.space, rng, out);
    }

    fn extend(
        &mut self,
        tree: &mut Tree,
        from: usize,
        target_in: &[f64],
        target_is_state: bool,
        max_len: f64,
    ) -> Extend {
        let space = self.space;
        let (delta, lambda) = (self.delta, self.lambda);
        self.x_prev.copy_from_slice(tree.state(from));
        space.unwrap_near(&self.x_prev, target_in, &mut self.target);
        let limit = lambda * dist(&self.x_prev, &self.target);
        let mut last = from;
        let mut advanced = false;
        let mut travelled = 0.0;
        loop {
            let gap = dist(&self.x_prev, &self.target);
            if target_is_state && gap <= delta {
                let ok = edge_ok(
                    space,
                    &mut self.space_scratch,
                    &mut self.refiner,
                    &self.x_prev,
                    &self.target,
                    tree.forward,
                );
                return if ok {
                    Extend::Reached(last)
                } else if advanced {
                    Extend::Advanced(last)
                } else {
                    Extend::Trapped
                };
            }
            let final_step = gap <= delta;
            self.projections += 1;
            let Some(step) = geodesic_step(
                self.system,
                &self.x_prev,
                &self.target,
                delta,
                lambda,
                &mut self.x_new,
                &mut self.scratch,
            ) else {
                break;
            };
            travelled += step;
            if travelled > limit
                || !space.state_ok(&self.x_new, &mut self.space_scratch)
                || !edge_ok(
                    space,
                    &mut self.space_scratch,
                    &mut self.refiner,
                    &self.x_prev,
                    &self.x_new,
                    tree.forward,
                )
            {
                break;
            }
            last = tree.add(space, &self.x_new, last, 0);
            advanced = true;
            std::mem::swap(&mut self.x_prev, &mut self.x_new);
            if final_step && !target_is_state {
                return Extend::Reached(last);
            }
            if travelled >= max_len {
                break;
            }
        }
        if advanced {
            Extend::Advanced(last)
        } else {
            Extend::Trapped
        }
    }

    fn charts(&self) -> usize {
        0
    }

    fn chart_limit_hit(&self) -> bool {
        false
    }

    fn projections(&self) -> usize {
        self.projections
    }
}
