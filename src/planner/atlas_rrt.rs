//! AtlasRRT (Jaillet and Porta, "Path planning under kinematic constraints by
//! rapidly exploring manifolds", IEEE T-RO 29(1), 2013), single tree and connect.
//!
//! Extension (the paper's Algorithm 2): from a node in chart C, step delta in C's
//! tangent coordinates towards psi_inverse_C(target), map the step to the manifold
//! with psi_C, and check it: the step may not exceed lambda * delta, the geodesic
//! may not exceed lambda times the straight distance, the state must be in bounds,
//! valid, monotone, and the segment valid. When the new point leaves C's validity
//! region (epsilon, alpha, rho, or C's polytope) the extension moves to the chart
//! that owns the point, or creates a chart there.
use super::geodesic::{dist, sample_bounds};
use super::postprocess::Refiner;
use super::rrt::{edge_ok, Extend, Run, Steer};
use super::space::{Space, SpaceScratch};
use super::tree::{Tree, ROOT};
use super::{Goal, PlanError, PlanResult, PlannerOptions};
use crate::manifold::{Atlas, ChartScratch, Constraint, ProjectOptions, WithLocks};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use std::time::Instant;

/// The atlas planners; see the module doc.
pub struct AtlasRrt {
    opts: PlannerOptions,
    bidirectional: bool,
}

impl AtlasRrt {
    /// Single-tree AtlasRRT with goal bias.
    pub fn single(opts: PlannerOptions) -> Self {
        Self {
            opts,
            bidirectional: false,
        }
    }

    /// Bidirectional AtlasRRT (RRT-Connect on one shared atlas).
    pub fn connect(opts: PlannerOptions) -> Self {
        Self {
            opts,
            bidirectional: true,
        }
    }

    /// Plans from `start` to `goal` in `space`.
    pub fn plan(&self, space: &Space, start: &[f64], goal: &Goal) -> Result<PlanResult, PlanError> {
        let clock = Instant::now();
        let system = space.system();
        let mut steer = AtlasSteer::new(space, &system, &self.opts)?;
        let run = Run {
            space,
            opts: &self.opts,
            clock,
        };
        if self.bidirectional {
            run.connect(&mut steer, start, goal)
        } else {
            run.single(&mut steer, start, goal)
        }
    }
}

struct AtlasSteer<'a> {
    space: &'a Space,
    system: &'a WithLocks<'a>,
    atlas: Atlas,
    delta: f64,
    lambda: f64,
    popts: ProjectOptions,
    cs: ChartScratch,
    max_charts: usize,
    ambient_fraction: f64,
    limit_hit: bool,
    projections: usize,
    refiner: Option<Refiner<'a>>,
    scratch: SpaceScratch,
    u: Vec<f64>,
    ut: Vec<f64>,
    unew: Vec<f64>,
    x_prev: Vec<f64>,
    x_new: Vec<f64>,
    target: Vec<f64>,
    phi: Vec<f64>,
}

impl<'a> AtlasSteer<'a> {
    fn new(
        space: &'a Space,
        system: &'a WithLocks<'a>,
        opts: &PlannerOptions,
    ) -> Result<Self, PlanError> {
        let n = space.dim();
        let m = system.codim();
        let k = n.saturating_sub(m);
        let atlas = Atlas::new(n, k, opts.params, space.tolerance())?;
        Ok(Self {
            space,
            system,
            atlas,
            delta: opts.params.delta,
            lambda: opts.params.lambda,
            popts: ProjectOptions {
                tolerance: space.tolerance(),
                ..Default::default()
            },
            cs: ChartScratch::new(n, m),
            max_charts: opts.budget.max_charts,
            ambient_fraction: opts.ambient_fraction,
            limit_hit: false,
            projections: 0,
            refiner: opts.densify.then(|| Refiner::new(space, None)),
            scratch: space.scratch(),
            u: vec![0.0; k],
            ut: vec![0.0; k],
            unew: vec![0.0; k],
            x_prev: vec![0.0; n],
            x_new: vec![0.0; n],
            target: vec![0.0; n],
            phi: vec![0.0; n],
        })
    }

    /// The chart for a new point: the owner among existing charts, else a new one.
    fn chart_for(&mut self, x: &[f64]) -> Option<usize> {
        if let Some(c) = self.atlas.owning_chart(x, &mut self.u, &mut self.phi) {
            return Some(c);
        }
        if self.atlas.len() >= self.max_charts {
            self.limit_hit = true;
            return None;
        }
        self.atlas.create_chart(self.system, x).ok()
    }
}

impl Steer for AtlasSteer<'_> {
    fn root(&mut self, tree: &mut Tree, x: &[f64], what: &'static str) -> Result<usize, PlanError> {
        let c = match self.atlas.owning_chart(x, &mut self.u, &mut self.phi) {
            Some(c) => c,
            None => self
                .atlas
                .create_chart(self.system, x)
                .map_err(|source| PlanError::Chart { what, source })?,
        };
        Ok(tree.add(self.space, x, ROOT, c))
    }

    fn sample(&mut self, rng: &mut ChaCha8Rng, out: &mut [f64]) {
        if self.ambient_fraction > 0.0 && rng.random::<f64>() < self.ambient_fraction {
            sample_bounds(self.space, rng, out);
        } else {
            self.atlas.sample(rng, out, &mut self.unew);
        }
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
        let d0 = dist(&self.x_prev, &self.target);
        let limit = lambda * d0;
        let mut c = tree.chart(from);
        let mut last = from;
        let mut advanced = false;
        let mut travelled = 0.0;
        loop {
            let chart = self.atlas.chart(c);
            chart.psi_inverse(&self.x_prev, &mut self.u);
            chart.psi_inverse(&self.target, &mut self.ut);
            let mut nd = 0.0;
            for i in 0..self.u.len() {
                nd += (self.ut[i] - self.u[i]).powi(2);
            }
            let nd = nd.sqrt();
            if target_is_state {
                let gap = dist(&self.x_prev, &self.target);
                if gap <= delta || (nd <= delta && gap <= lambda * delta) {
                    let ok = edge_ok(
                        space,
                        &mut self.scratch,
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
            }
            if nd < 1e-12 {
                break;
            }
            let final_step = nd <= delta;
            let s = if final_step { 1.0 } else { delta / nd };
            for i in 0..self.u.len() {
                self.unew[i] = self.u[i] + s * (self.ut[i] - self.u[i]);
            }
            self.projections += 1;
            let out = chart.psi(
                self.system,
                &self.unew,
                &mut self.x_new,
                &self.popts,
                &mut self.cs,
            );
            if !out.converged() {
                break;
            }
            let step = dist(&self.x_prev, &self.x_new);
            if !(step > 1e-12 && step <= lambda * delta) {
                break;
            }
            travelled += step;
            if travelled > limit {
                break;
            }
            if !space.state_ok(&self.x_new, &mut self.scratch)
                || !edge_ok(
                    space,
                    &mut self.scratch,
                    &mut self.refiner,
                    &self.x_prev,
                    &self.x_new,
                    tree.forward,
                )
            {
                break;
            }
            if self
                .atlas
                .leaves_chart(c, &self.u, &self.unew, &self.x_new, step, &mut self.phi)
            {
                let x_new = std::mem::take(&mut self.x_new);
                let next = self.chart_for(&x_new);
                self.x_new = x_new;
                match next {
                    Some(nc) => c = nc,
                    None => break,
                }
            }
            last = tree.add(space, &self.x_new, last, c);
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
        self.atlas.len()
    }

    fn chart_limit_hit(&self) -> bool {
        self.limit_hit
    }

    fn projections(&self) -> usize {
        self.projections
    }
}
