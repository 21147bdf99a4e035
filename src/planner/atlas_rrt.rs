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
//! towards them have advanced, draws the rest from the extending tree's own charts, and
//! weights the share of ambient targets by how the extensions towards each kind advanced.
use super::geodesic::{dist, sample_bounds};
use super::postprocess::Refiner;
use super::rrt::{edge_ok, plan_deferring, Extend, Run, Steer};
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
        // The adaptive targets are the connect planner's (a single tree has all charts).
        let adaptive = self.bidirectional && self.opts.adaptive_targets;
        plan_deferring(&self.opts, |deferred| {
            let mut steer = AtlasSteer::new(space, &system, &self.opts, adaptive, deferred)?;
            let run = Run {
                space,
                opts: &self.opts,
                clock,
                deferred,
            };
            if self.bidirectional {
                run.connect(&mut steer, start, goal)
            } else {
                run.single(&mut steer, start, goal)
            }
        })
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
    /// The step unew - u.
    du: Vec<f64>,
    x_prev: Vec<f64>,
    x_new: Vec<f64>,
    target: Vec<f64>,
    phi: Vec<f64>,
    /// Which tree holds nodes in which chart and how the extensions towards each kind of
    /// target have fared; None when the targets are drawn as the paper and OMPL draw them.
    record: Option<TargetRecord>,
}

/// Pseudo-extensions, all of them advancing, that the ambient and the chart targets each
/// start with in the mix of [`PlannerOptions::adaptive_targets`], so that the share of
/// ambient targets moves from [`PlannerOptions::ambient_fraction`] only once evidence has
/// accumulated. Over seeds 0-399 (docs/benchmarks.md, tenth increment) 5, 10, 20 and 50 took
/// the sphere's nodes down by 14-17 % and moved the kinematic chain's by +1.2 to +2.0 %
/// (about one standard error); with Laplace's estimate, (advanced + 1) / (tried + 2), the
/// kinematic chain's rose by 6.6 %, its runs ending within 8-12 iterations while the
/// estimates are mostly noise.
const TARGET_MIX_PRIOR: f64 = 20.0;

/// How the extensions towards one kind of target have fared.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Outcomes {
    tried: usize,
    /// Of those, the extensions that added a node.
    advanced: usize,
}

impl Outcomes {
    fn record(&mut self, advanced: bool) {
        self.tried += 1;
        self.advanced += usize::from(advanced);
    }

    /// (advanced + prior) / (tried + prior): 1 before any was tried.
    fn rate(&self, prior: f64) -> f64 {
        (self.advanced as f64 + prior) / (self.tried as f64 + prior)
    }
}

/// Where the current target came from.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Source {
    Ambient,
    /// From a chart; `other`: one without a node of the extending tree, kept.
    Chart {
        other: bool,
    },
}

/// Which tree holds nodes in each chart, and how the extensions towards each kind of
/// target have fared ([`PlannerOptions::adaptive_targets`]).
#[derive(Debug, Default)]
struct TargetRecord {
    /// Per chart: bit 0 the start tree has a node in it, bit 1 the goal tree.
    bits: Vec<u8>,
    /// The charts holding nodes of the start tree [0] and of the goal tree [1].
    of_tree: [Vec<usize>; 2],
    /// Extensions (not connections) towards ambient targets, towards chart targets, and
    /// towards the chart targets kept in charts without a node of the extending tree.
    ambient: Outcomes,
    chart: Outcomes,
    other: Outcomes,
    /// The source of the current target.
    current: Option<Source>,
}

impl TargetRecord {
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

    /// The probability of keeping a chart target in a chart without a node of the
    /// extending tree: (advanced + 1) / (tried + 1) of such targets, 1 before any was tried.
    /// (A prior as strong as the mix's, [`TARGET_MIX_PRIOR`], kept them longer and cost
    /// the sphere 7 % more nodes over seeds 0-399.)
    fn keep_other(&self) -> f64 {
        self.other.rate(1.0)
    }

    /// The share of ambient targets: `fraction` of them, weighted by the rates at which the
    /// extensions towards ambient and towards chart targets advanced (with the prior
    /// [`TARGET_MIX_PRIOR`]), after the adaptive hybrid sampling of Hsu, Sanchez-Ante and
    /// Sun (ICRA 2005).
    fn ambient_share(&self, fraction: f64) -> f64 {
        let ambient = fraction * self.ambient.rate(TARGET_MIX_PRIOR);
        ambient / (ambient + (1.0 - fraction) * self.chart.rate(TARGET_MIX_PRIOR))
    }

    /// Counts the extension towards the current target.
    fn settle(&mut self, advanced: bool) {
        match self.current.take() {
            Some(Source::Ambient) => self.ambient.record(advanced),
            Some(Source::Chart { other }) => {
                self.chart.record(advanced);
                if other {
                    self.other.record(advanced);
                }
            }
            None => {}
        }
    }
}

impl<'a> AtlasSteer<'a> {
    /// The steering of `space`'s atlas planner; `adaptive`: with
    /// [`PlannerOptions::adaptive_targets`]' record.
    fn new(
        space: &'a Space,
        system: &'a WithLocks<'a>,
        opts: &PlannerOptions,
        adaptive: bool,
        deferred: bool,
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
            refiner: opts
                .densify
                .then(|| Refiner::new(space, None).deferring(deferred)),
            scratch: space.scratch(),
            u: vec![0.0; k],
            ut: vec![0.0; k],
            unew: vec![0.0; k],
            du: vec![0.0; k],
            x_prev: vec![0.0; n],
            x_new: vec![0.0; n],
            target: vec![0.0; n],
            phi: vec![0.0; n],
            record: adaptive.then(TargetRecord::default),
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
        if let Some(r) = &mut self.record {
            r.hold(c, tree.forward);
        }
        Ok(tree.add(self.space, x, ROOT, c))
    }

    fn sample(&mut self, rng: &mut ChaCha8Rng, out: &mut [f64], forward: bool) {
        let share = match &mut self.record {
            Some(r) if self.ambient_fraction > 0.0 => r.ambient_share(self.ambient_fraction),
            _ => self.ambient_fraction,
        };
        if share > 0.0 && rng.random::<f64>() < share {
            sample_bounds(self.space, rng, out);
            if let Some(r) = &mut self.record {
                r.current = Some(Source::Ambient);
            }
            return;
        }
        let c = self.atlas.sample(rng, out, &mut self.unew);
        let Some(r) = &mut self.record else {
            return;
        };
        let other = !r.holds(c, forward);
        if !other || rng.random::<f64>() < r.keep_other() {
            r.current = Some(Source::Chart { other });
            return;
        }
        r.current = Some(Source::Chart { other: false });
        // Every tree has its root's chart, so its list is not empty.
        let own = &r.of_tree[usize::from(!forward)];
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
        // The chart whose coordinates `ut` holds: the target's change with the chart only.
        let mut ut_chart = usize::MAX;
        loop {
            let chart = self.atlas.chart(c);
            chart.psi_inverse(&self.x_prev, &mut self.u);
            if ut_chart != c {
                chart.psi_inverse(&self.target, &mut self.ut);
                ut_chart = c;
            }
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
                self.du[i] = s * (self.ut[i] - self.u[i]);
                self.unew[i] = self.u[i] + self.du[i];
            }
            self.projections += 1;
            // From the last state moved along the chart: it keeps that state's offset
            // from the tangent plane, closer to the manifold than phi(unew).
            chart.moved(&self.x_prev, &self.du, &mut self.x_new);
            let out = chart.psi_from(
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
            if let Some(r) = &mut self.record {
                r.hold(c, tree.forward);
            }
            last = tree.add(space, &self.x_new, last, c);
            advanced = true;
            std::mem::swap(&mut self.x_prev, &mut self.x_new);
            if final_step && !target_is_state {
                if let Some(r) = &mut self.record {
                    r.settle(true);
                }
                return Extend::Reached(last);
            }
            if travelled >= max_len {
                break;
            }
        }
        if let (Some(r), false) = (&mut self.record, target_is_state) {
            r.settle(advanced);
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
    use crate::planner::{check_path, CheckOptions};
    use rand::SeedableRng;
    use std::sync::Arc;

    #[test]
    fn the_record_counts_each_extension_under_its_target_source() {
        let mut r = TargetRecord::default();
        assert_eq!(r.keep_other(), 1.0);
        assert!((r.ambient_share(0.25) - 0.25).abs() < 1e-15);
        r.hold(3, true);
        r.hold(3, true);
        r.hold(1, false);
        r.hold(3, false);
        assert!(r.holds(3, true) && r.holds(3, false) && r.holds(1, false));
        assert!(!r.holds(1, true) && !r.holds(0, true) && !r.holds(9, false));
        assert_eq!(r.of_tree, [vec![3], vec![1, 3]]);
        // A connection (no current source) is not counted.
        r.settle(false);
        assert_eq!(r.chart, Outcomes::default());
        for (source, advanced) in [
            (Source::Chart { other: true }, false),
            (Source::Chart { other: true }, false),
            (Source::Chart { other: true }, true),
            (Source::Chart { other: true }, false),
            (Source::Chart { other: false }, true),
            (Source::Ambient, false),
            (Source::Ambient, true),
        ] {
            r.current = Some(source);
            r.settle(advanced);
            assert_eq!(r.current, None);
        }
        let o = |tried, advanced| Outcomes { tried, advanced };
        assert_eq!((r.other, r.chart, r.ambient), (o(4, 1), o(5, 2), o(2, 1)));
        assert!((r.keep_other() - 2.0 / 5.0).abs() < 1e-15);
        // Rates with the prior of 20: ambient 21 / 22, charts 22 / 25.
        let (a, c) = (0.25 * 21.0 / 22.0, 0.75 * 22.0 / 25.0);
        assert!((r.ambient_share(0.25) - a / (a + c)).abs() < 1e-15);
    }

    /// 2,000 targets drawn for the start tree of the sphere, with a start chart at the
    /// south pole and a goal chart at the north pole, after the record was set by `set`:
    /// how many lie in the goal tree's chart (the northern one) and how many in neither
    /// chart (ambient targets).
    fn targets(
        ambient_fraction: f64,
        adaptive: bool,
        set: impl Fn(&mut TargetRecord),
    ) -> (usize, usize) {
        let prob = sphere::problem();
        let opts = PlannerOptions {
            ambient_fraction,
            ..PlannerOptions::default()
        };
        let system = prob.space.system();
        let mut steer = AtlasSteer::new(&prob.space, &system, &opts, adaptive, false).unwrap();
        let (mut ts, mut tg) = (Tree::new(&prob.space, true), Tree::new(&prob.space, false));
        steer.root(&mut ts, &prob.start, "start").unwrap();
        steer.root(&mut tg, &prob.goal, "goal").unwrap();
        assert_eq!(steer.charts(), 2);
        if let Some(r) = &mut steer.record {
            set(r);
        }
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let mut x = [0.0; 3];
        let (mut north, mut off) = (0, 0);
        for _ in 0..2000 {
            steer.sample(&mut rng, &mut x, true);
            // A chart target is phi(u), in the tangent plane of a pole: z = -1 or 1.
            if (x[2].abs() - 1.0).abs() > 1e-9 {
                off += 1;
            } else if x[2] > 0.0 {
                north += 1;
            }
        }
        (north, off)
    }

    #[test]
    fn targets_in_the_other_trees_charts_are_kept_at_the_rate_they_advanced() {
        let other =
            |tried, advanced| move |r: &mut TargetRecord| r.other = Outcomes { tried, advanced };
        // Never tried, or always advancing: the whole atlas, half of the targets each.
        for (tried, advanced) in [(0, 0), (50, 50)] {
            let (n, _) = targets(0.0, true, other(tried, advanced));
            assert!((850..=1150).contains(&n), "{tried}/{advanced}: {n} of 2000");
        }
        // 1 in 1001 kept: about one in 2000 (half of the draws, kept 1 in 1001).
        let (n, _) = targets(0.0, true, other(1000, 0));
        assert!(n <= 10, "{n} of 2000 targets in the goal tree's chart");
        // With one in four advancing (kept 2 in 5): about a fifth.
        let (n, _) = targets(0.0, true, other(4, 1));
        assert!((300..=500).contains(&n), "{n} of 2000");
        // Without the adaptation there is no record, and the whole atlas is sampled.
        let (n, _) = targets(0.0, false, other(1000, 0));
        assert!((850..=1150).contains(&n), "{n} of 2000");
    }

    #[test]
    fn the_share_of_ambient_targets_follows_the_rates_they_advanced_at() {
        let set = |ambient: (usize, usize), chart: (usize, usize)| {
            move |r: &mut TargetRecord| {
                r.ambient = Outcomes {
                    tried: ambient.0,
                    advanced: ambient.1,
                };
                r.chart = Outcomes {
                    tried: chart.0,
                    advanced: chart.1,
                };
            }
        };
        // No record yet, or both always advancing: a quarter (500 of 2000).
        for rates in [((0, 0), (0, 0)), ((300, 300), (900, 900))] {
            let (_, off) = targets(0.25, true, set(rates.0, rates.1));
            assert!((420..=580).contains(&off), "{rates:?}: {off} of 2000");
        }
        // Ambient targets never advancing in 1,000 tries, chart targets always: rate
        // 20 / 1020 against 1, a share of 0.0065 (13 of 2000).
        let (_, off) = targets(0.25, true, set((1000, 0), (1000, 1000)));
        assert!(off <= 40, "{off} of 2000");
        // Chart targets never advancing: a share of 0.944 (1,888 of 2000).
        let (_, off) = targets(0.25, true, set((1000, 1000), (1000, 0)));
        assert!(off >= 1800, "{off} of 2000");
        // Without the adaptation: the set fraction, whatever the record would say.
        let (_, off) = targets(0.25, false, set((1000, 0), (1000, 1000)));
        assert!((420..=580).contains(&off), "{off} of 2000");
        // No ambient targets asked for, none drawn.
        let (_, off) = targets(0.0, true, set((1000, 1000), (1000, 0)));
        assert_eq!(off, 0);
    }

    fn sphere_runs(
        kind: fn(PlannerOptions) -> AtlasRrt,
        adaptive: bool,
        seeds: std::ops::Range<u64>,
    ) -> Vec<PlanResult> {
        let prob = sphere::problem();
        let goal = prob.goal();
        seeds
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
                kind(opts).plan(&prob.space, &prob.start, &goal).unwrap()
            })
            .collect()
    }

    #[test]
    fn adaptive_targets_take_fewer_iterations_on_the_sphere() {
        let iterations = |adaptive| -> usize {
            sphere_runs(AtlasRrt::connect, adaptive, 0..10)
                .iter()
                .map(|r| r.stats.iterations)
                .sum()
        };
        let (whole, adaptive) = (iterations(false), iterations(true));
        // Seeds 0-9 took 24,061 and 11,039 iterations when this was written (over seeds
        // 0-399 the mean fell by 36 %, docs/benchmarks.md).
        assert!(
            (adaptive as f64) < 0.8 * whole as f64,
            "adaptive {adaptive}, whole atlas {whole}"
        );
    }

    #[test]
    fn the_single_tree_planner_ignores_the_adaptive_targets() {
        let on = sphere_runs(AtlasRrt::single, true, 0..2);
        let off = sphere_runs(AtlasRrt::single, false, 0..2);
        for (a, b) in on.iter().zip(&off) {
            assert_eq!(a.path, b.path);
            let (mut sa, sb) = (a.stats, &b.stats);
            sa.seconds = sb.seconds;
            assert_eq!(&sa, sb);
        }
    }

    /// The unit sphere with a wall along its equator that only its surface has (within 2e-4
    /// of radius 1, |z| < 0.01) and a gap where x < -0.5. An edge of the default step across
    /// the wall has valid ends and a chord 2.3e-4 to 3.1e-4 inside the sphere at its checked
    /// points, so the deferred check takes it; its projected midpoint or a refined piece's
    /// point is on the wall, so its refinement fails.
    fn walled_sphere() -> Space {
        Space::builder(Arc::new(sphere::SphereConstraint))
            .bounds(vec![-2.0; 3], vec![2.0; 3])
            .validity(|x: &[f64]| {
                let r = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
                !((r - 1.0).abs() < 2e-4 && x[2].abs() < 0.01 && x[0] > -0.5)
            })
            .build()
            .unwrap()
    }

    #[test]
    fn a_path_whose_deferred_refinement_fails_is_planned_again_with_the_refined_checks() {
        let space = walled_sphere();
        let goal = Goal::State(vec![0.0, 0.0, 1.0]);
        let start = [0.0, 0.0, -1.0];
        let plan = |seed, defer_refinement| {
            let opts = PlannerOptions {
                seed,
                defer_refinement,
                budget: super::super::Budget {
                    seconds: 1e9,
                    ..Default::default()
                },
                ..PlannerOptions::default()
            };
            AtlasRrt::connect(opts).plan(&space, &start, &goal).unwrap()
        };
        let mut replanned = 0;
        for seed in 0..6 {
            let (deferred, eager) = (plan(seed, true), plan(seed, false));
            assert!(!eager.stats.replanned);
            // Whichever run it came from, the path passes the independent check.
            let check = check_path(&space, &deferred.path, &CheckOptions::for_space(&space));
            assert!(check.ok(), "seed {seed}: {:?}", check.violations);
            if deferred.stats.replanned {
                replanned += 1;
                // The second run is the planner without deferral, from the same seed.
                assert_eq!(deferred.path, eager.path, "seed {seed}");
                assert_eq!(deferred.stats.iterations, eager.stats.iterations);
            }
        }
        assert!(
            replanned > 0,
            "no seed crossed the wall with a deferred check"
        );
    }
}
