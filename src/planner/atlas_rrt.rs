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
//!
//! Targets: a share drawn uniformly in the bounds, the rest from the atlas (a chart, then a
//! point of its ball inside its polytope). With two trees on one atlas, a chart target in a
//! chart that holds no node of the extending tree pulls that tree into the other's region;
//! [`PlannerOptions::adaptive_targets`] keeps such targets at the rate at which extensions
//! towards them have advanced, and draws the rest from the extending tree's own charts.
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
    /// Which tree holds nodes in which chart; None when every chart target is drawn from
    /// the whole atlas.
    holders: Option<ChartHolders>,
}

/// Which tree holds nodes in each chart, and how the extensions towards chart targets
/// drawn from charts without a node of the extending tree have fared
/// ([`PlannerOptions::adaptive_targets`]).
#[derive(Debug, Default)]
struct ChartHolders {
    /// Per chart: bit 0 the start tree has a node in it, bit 1 the goal tree.
    bits: Vec<u8>,
    /// The charts holding nodes of the start tree [0] and of the goal tree [1].
    of_tree: [Vec<usize>; 2],
    /// Extensions towards such targets (not counting connections), and how many added a
    /// node.
    tried: usize,
    advanced: usize,
    /// The current target is such a target.
    pending: bool,
}

impl ChartHolders {
    fn bit(forward: bool) -> u8 {
        if forward {
            1
        } else {
            2
        }
    }

    /// Records that the start tree (`forward`) or the goal tree has a node in chart `c`.
    fn hold(&mut self, c: usize, forward: bool) {
        if self.bits.len() <= c {
            self.bits.resize(c + 1, 0);
        }
        let bit = Self::bit(forward);
        if self.bits[c] & bit == 0 {
            self.bits[c] |= bit;
            self.of_tree[usize::from(!forward)].push(c);
        }
    }

    /// Whether chart `c` holds a node of the start tree (`forward`) or the goal tree.
    fn holds(&self, c: usize, forward: bool) -> bool {
        self.bits
            .get(c)
            .is_some_and(|b| b & Self::bit(forward) != 0)
    }

    /// The probability of keeping a target that pulls a tree into the other's region:
    /// (advanced + 1) / (tried + 1), 1 before any was tried.
    fn keep(&self) -> f64 {
        (self.advanced + 1) as f64 / (self.tried + 1) as f64
    }

    /// Counts the extension towards the current target, if it was such a target.
    fn settle(&mut self, advanced: bool) {
        if std::mem::take(&mut self.pending) {
            self.tried += 1;
            self.advanced += usize::from(advanced);
        }
    }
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
            holders: opts.adaptive_targets.then(ChartHolders::default),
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
        if let Some(h) = &mut self.holders {
            h.hold(c, tree.forward);
        }
        Ok(tree.add(self.space, x, ROOT, c))
    }

    fn sample(&mut self, rng: &mut ChaCha8Rng, out: &mut [f64], forward: bool) {
        if let Some(h) = &mut self.holders {
            h.pending = false;
        }
        if self.ambient_fraction > 0.0 && rng.random::<f64>() < self.ambient_fraction {
            sample_bounds(self.space, rng, out);
            return;
        }
        let c = self.atlas.sample(rng, out, &mut self.unew);
        let Some(h) = &mut self.holders else {
            return;
        };
        if h.holds(c, forward) {
            return;
        }
        if rng.random::<f64>() < h.keep() {
            h.pending = true;
            return;
        }
        // Every tree has its root's chart, so its list is not empty.
        let own = &h.of_tree[usize::from(!forward)];
        self.atlas.sample_among(rng, out, &mut self.unew, own);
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
            if let Some(h) = &mut self.holders {
                h.hold(c, tree.forward);
            }
            last = tree.add(space, &self.x_new, last, c);
            advanced = true;
            std::mem::swap(&mut self.x_prev, &mut self.x_new);
            if final_step && !target_is_state {
                if let Some(h) = &mut self.holders {
                    h.settle(true);
                }
                return Extend::Reached(last);
            }
            if travelled >= max_len {
                break;
            }
        }
        if let (Some(h), false) = (&mut self.holders, target_is_state) {
            h.settle(advanced);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::peer::sphere;
    use rand::SeedableRng;

    #[test]
    fn chart_holders_keep_at_the_observed_rate_and_count_only_their_targets() {
        let mut h = ChartHolders::default();
        assert_eq!(h.keep(), 1.0);
        h.hold(3, true);
        h.hold(3, true);
        h.hold(1, false);
        h.hold(3, false);
        assert!(h.holds(3, true) && h.holds(3, false) && h.holds(1, false));
        assert!(!h.holds(1, true) && !h.holds(0, true) && !h.holds(9, false));
        assert_eq!(h.of_tree, [vec![3], vec![1, 3]]);
        // An extension towards any other target is not counted.
        h.settle(false);
        assert_eq!((h.tried, h.advanced), (0, 0));
        for advanced in [false, false, true, false] {
            h.pending = true;
            h.settle(advanced);
        }
        assert_eq!((h.tried, h.advanced), (4, 1));
        assert!((h.keep() - 2.0 / 5.0).abs() < 1e-15);
        assert!(!h.pending);
    }

    /// Targets drawn for the start tree of the sphere with a start chart at the south pole
    /// and a goal chart at the north pole: how many fall in the northern hemisphere, where
    /// only the goal tree has a chart.
    fn northern_targets(tried: usize, advanced: usize, adaptive: bool) -> usize {
        let prob = sphere::problem();
        let opts = PlannerOptions {
            ambient_fraction: 0.0,
            adaptive_targets: adaptive,
            ..PlannerOptions::default()
        };
        let system = prob.space.system();
        let mut steer = AtlasSteer::new(&prob.space, &system, &opts).unwrap();
        let (mut ts, mut tg) = (Tree::new(&prob.space, true), Tree::new(&prob.space, false));
        steer.root(&mut ts, &prob.start, "start").unwrap();
        steer.root(&mut tg, &prob.goal, "goal").unwrap();
        assert_eq!(steer.charts(), 2);
        if let Some(h) = &mut steer.holders {
            (h.tried, h.advanced) = (tried, advanced);
        }
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let mut x = [0.0; 3];
        (0..2000)
            .filter(|_| {
                steer.sample(&mut rng, &mut x, true);
                x[2] > 0.0
            })
            .count()
    }

    #[test]
    fn targets_in_the_other_trees_charts_are_kept_at_the_rate_they_advanced() {
        // Never tried, or always advancing: the whole atlas, half of the targets each.
        for (tried, advanced) in [(0, 0), (50, 50)] {
            let n = northern_targets(tried, advanced, true);
            assert!((850..=1150).contains(&n), "{tried}/{advanced}: {n} of 2000");
        }
        // 1 in 1001 kept: about one in 2000 (half of the draws, kept 1 in 1001).
        let n = northern_targets(1000, 0, true);
        assert!(n <= 10, "{n} of 2000 targets in the goal tree's chart");
        // With one in four advancing (kept 2 in 5): about a fifth.
        let n = northern_targets(4, 1, true);
        assert!((300..=500).contains(&n), "{n} of 2000");
        // Without the adaptation the record is not kept, and the whole atlas is sampled.
        let n = northern_targets(1000, 0, false);
        assert!((850..=1150).contains(&n), "{n} of 2000");
    }

    #[test]
    fn adaptive_targets_take_fewer_iterations_on_the_sphere() {
        let prob = sphere::problem();
        let goal = prob.goal();
        let iterations = |adaptive: bool| -> usize {
            (0..10)
                .map(|seed| {
                    let opts = PlannerOptions {
                        seed,
                        adaptive_targets: adaptive,
                        budget: super::super::Budget {
                            seconds: 1e9,
                            ..Default::default()
                        },
                        ..PlannerOptions::default()
                    };
                    let r = AtlasRrt::connect(opts)
                        .plan(&prob.space, &prob.start, &goal)
                        .unwrap();
                    r.stats.iterations
                })
                .sum()
        };
        let (whole, adaptive) = (iterations(false), iterations(true));
        // Seeds 0-9 took 24,061 and 7,197 iterations when this was written (over seeds
        // 0-399 the mean fell by 31 %, docs/benchmarks.md).
        assert!(
            (adaptive as f64) < 0.8 * whole as f64,
            "adaptive {adaptive}, whole atlas {whole}"
        );
    }
}
