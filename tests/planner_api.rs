//! The planning API on a fold-like problem (locks, monotone progress, goal sets),
//! typed failures, determinism and post-processing.
mod planner_common;

use fold_plan::manifold::{Atlas, AtlasParams, Constraint};
use fold_plan::peer;
use fold_plan::planner::check_query;
use fold_plan::planner::postprocess::{resample, shortcut, time_scale};
use fold_plan::planner::{
    check_path, AtlasRrt, Budget, CheckOptions, Goal, PlanError, PlannerKind, PlannerOptions,
    ProjectionRrt, StopReason, Violation,
};
use planner_common::*;

const KINDS: [PlannerKind; 3] = [
    PlannerKind::AtlasConnect,
    PlannerKind::Atlas,
    PlannerKind::Projection,
];

fn opts(seed: u64) -> PlannerOptions {
    PlannerOptions {
        seed,
        budget: Budget {
            seconds: 120.0,
            iterations: 100_000,
            max_charts: 20_000,
        },
        ..Default::default()
    }
}

#[test]
fn fold_like_paths_respect_locks_monotone_and_validity() {
    let space = fold_space();
    assert_eq!(space.manifold_dim(), 2);
    let check = CheckOptions::for_space(&space);
    for kind in KINDS {
        for seed in 0..8 {
            let res = kind
                .plan(
                    &space,
                    &fold_start(),
                    &Goal::State(fold_goal()),
                    &opts(seed),
                )
                .unwrap_or_else(|e| panic!("{} seed {seed}: {e}", kind.name()));
            let rep = check_query(&space, &res.path, &fold_start(), Some(&fold_goal()), &check);
            assert!(
                rep.ok(),
                "{} seed {seed}: {:?}",
                kind.name(),
                rep.violations
            );
            // The wall forces the path through b < -0.3 while p increases.
            assert!(res.path.iter().any(|x| x[1] < -0.3));
            for w in res.path.windows(2) {
                assert!(w[1][4] >= w[0][4]);
                assert_eq!(w[1][3], LOCK);
            }
        }
    }
}

#[test]
fn goal_sets_are_reached() {
    let space = fold_space();
    let check = CheckOptions::for_space(&space);
    for kind in KINDS {
        for seed in 0..4 {
            let res = kind
                .plan(&space, &fold_start(), &fold_goal_set(), &opts(seed))
                .unwrap_or_else(|e| panic!("{} seed {seed}: {e}", kind.name()));
            let last = res.path.last().unwrap();
            assert!(
                last[4] >= 1.0 - 1e-9,
                "{}: ends at p = {}",
                kind.name(),
                last[4]
            );
            let rep = check_path(&space, &res.path, &check);
            assert!(
                rep.ok(),
                "{} seed {seed}: {:?} {:?}",
                kind.name(),
                fold_plan::planner::postprocess::refine(&space, &res.path, None).err(),
                &rep.violations[..3.min(rep.violations.len())]
            );
        }
    }
}

#[test]
fn same_seed_same_path_different_seed_different_path() {
    for name in ["sphere", "kinematic"] {
        let p = peer::problem(name).unwrap();
        for kind in KINDS {
            let a = kind.plan(&p.space, &p.start, &p.goal(), &opts(3)).unwrap();
            let b = kind.plan(&p.space, &p.start, &p.goal(), &opts(3)).unwrap();
            let c = kind.plan(&p.space, &p.start, &p.goal(), &opts(4)).unwrap();
            assert_eq!(a.path, b.path, "{name} {}", kind.name());
            assert_eq!(a.stats.nodes, b.stats.nodes);
            assert_eq!(a.stats.charts, b.stats.charts);
            assert_ne!(a.path, c.path, "{name} {}", kind.name());
        }
    }
}

#[test]
fn bad_start_and_goal_are_reported_not_searched() {
    let p = peer::problem("sphere").unwrap();
    let o = opts(0);
    for kind in KINDS {
        let off = kind.plan(&p.space, &[0.0, 0.0, -1.1], &p.goal(), &o);
        assert!(
            matches!(off, Err(PlanError::StartOffManifold { .. })),
            "{off:?}"
        );
        // On the sphere, inside the first wall band (-0.8 < z < -0.6), off the slit.
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let inside = [0.0, h, -h];
        assert!(!peer::sphere::is_valid(&inside));
        let bad = kind.plan(&p.space, &inside, &p.goal(), &o);
        assert!(matches!(bad, Err(PlanError::StartInvalid)), "{bad:?}");
        let g = kind.plan(&p.space, &p.start, &Goal::State(vec![0.0, 0.0, 2.0]), &o);
        assert!(matches!(g, Err(PlanError::GoalOffManifold { .. })), "{g:?}");
        let g = kind.plan(&p.space, &p.start, &Goal::State(inside.to_vec()), &o);
        assert!(matches!(g, Err(PlanError::GoalInvalid)), "{g:?}");
        let d = kind.plan(&p.space, &[0.0, 1.0], &p.goal(), &o);
        assert!(matches!(d, Err(PlanError::DimensionMismatch { .. })));
        let e = off.unwrap_err().to_string();
        assert!(
            e.starts_with("the start is off the manifold") && e.ends_with('.'),
            "{e}"
        );
    }
    // A locked coordinate off its value is off the (augmented) manifold.
    let space = fold_space();
    let mut s = fold_start();
    s[3] = 0.5;
    let r = PlannerKind::AtlasConnect.plan(&space, &s, &Goal::State(fold_goal()), &o);
    assert!(matches!(r, Err(PlanError::StartOffManifold { .. })));
    // A goal behind the start in a monotone coordinate.
    let r = PlannerKind::AtlasConnect.plan(&space, &fold_goal(), &Goal::State(fold_start()), &o);
    assert!(
        matches!(r, Err(PlanError::GoalBehindStart { coord: 4 })),
        "{r:?}"
    );
}

#[test]
fn bad_parameters_are_refused_with_a_sentence() {
    let p = peer::problem("sphere").unwrap();
    let mut o = opts(0);
    o.params = AtlasParams {
        rho: -1.0,
        ..AtlasParams::default()
    };
    for kind in [
        PlannerKind::AtlasConnect,
        PlannerKind::Atlas,
        PlannerKind::Projection,
    ] {
        let e = kind.plan(&p.space, &p.start, &p.goal(), &o).unwrap_err();
        assert!(matches!(e, PlanError::Params(_)));
        assert!(e.to_string().contains("rho must be positive."), "{e}");
    }
    o.params = AtlasParams {
        epsilon: 0.3,
        ..AtlasParams::default()
    };
    let e = AtlasRrt::connect(o.clone())
        .plan(&p.space, &p.start, &p.goal())
        .unwrap_err();
    assert!(e.to_string().contains("epsilon must be smaller than rho."));
}

#[test]
fn budgets_stop_with_counts() {
    let p = peer::problem("sphere").unwrap();
    let mut o = opts(0);
    o.budget.max_charts = 3;
    match AtlasRrt::connect(o.clone()).plan(&p.space, &p.start, &p.goal()) {
        Err(PlanError::ChartLimit { stats }) => {
            assert_eq!(stats.stop, StopReason::ChartLimit);
            assert!(stats.charts <= 3);
        }
        other => panic!("{other:?}"),
    }
    let mut o = opts(0);
    o.budget.iterations = 5;
    match ProjectionRrt::new(o).plan(&p.space, &p.start, &p.goal()) {
        Err(PlanError::BudgetExhausted { stats }) => {
            assert_eq!(stats.stop, StopReason::IterationLimit);
            assert_eq!(stats.iterations, 5);
            assert!(stats.nodes >= 2);
        }
        other => panic!("{other:?}"),
    }
    let mut o = opts(0);
    o.budget.seconds = 0.0;
    match AtlasRrt::single(o).plan(&p.space, &p.start, &p.goal()) {
        Err(PlanError::BudgetExhausted { stats }) => assert_eq!(stats.stop, StopReason::TimeLimit),
        other => panic!("{other:?}"),
    }
}

#[test]
fn postprocessing_keeps_the_path_on_the_manifold() {
    let space = fold_space();
    let res = PlannerKind::AtlasConnect
        .plan(&space, &fold_start(), &Goal::State(fold_goal()), &opts(1))
        .unwrap();
    let check = CheckOptions::for_space(&space);
    let short = shortcut(&space, &res.path, 200, 0.05, 2.0, 7).unwrap();
    let len = |p: &[Vec<f64>]| -> f64 {
        p.windows(2)
            .map(|w| space.segment_length(&w[0], &w[1]))
            .sum()
    };
    assert!(len(&short) <= len(&res.path) + 1e-9);
    let rep = check_query(&space, &short, &fold_start(), Some(&fold_goal()), &check);
    assert!(rep.ok(), "{:?}", rep.violations);
    let fine = resample(&space, &short, 0.01).unwrap();
    let strict = CheckOptions {
        max_step: Some(0.01),
        ..check
    };
    let rep = check_query(&space, &fine, &fold_start(), Some(&fold_goal()), &strict);
    assert!(rep.ok(), "{:?}", rep.violations);
    // The raw path has steps of about delta, so it fails the 0.01 step limit.
    let raw = check_path(&space, &res.path, &strict);
    assert!(raw
        .violations
        .iter()
        .any(|v| matches!(v, Violation::StepTooLarge { .. })));
    let vmax = [1.0, 0.5, 0.5, 1.0, 0.2];
    let traj = time_scale(&space, &fine, &vmax).unwrap();
    assert_eq!(traj.times.len(), fine.len());
    for k in 1..fine.len() {
        let dt = traj.times[k] - traj.times[k - 1];
        assert!(dt > 0.0);
        for i in 0..5 {
            assert!((fine[k][i] - fine[k - 1][i]).abs() / dt <= vmax[i] * (1.0 + 1e-9));
        }
    }
    assert!(time_scale(&space, &fine, &[1.0; 4]).is_err());
    assert!(time_scale(&space, &fine, &[1.0, 1.0, 0.0, 1.0, 1.0]).is_err());
}

#[test]
fn check_catches_broken_paths() {
    let space = fold_space();
    let res = PlannerKind::AtlasConnect
        .plan(&space, &fold_start(), &Goal::State(fold_goal()), &opts(2))
        .unwrap();
    let check = CheckOptions::for_space(&space);
    let mut p = res.path.clone();
    let k = p.len() / 2;
    p[k][0] += 0.01;
    let rep = check_path(&space, &p, &check);
    assert!(rep
        .violations
        .iter()
        .any(|v| matches!(v, Violation::OffManifold { state, .. } if *state == k)));
    let mut p = res.path.clone();
    p[k][3] = LOCK + 0.01;
    assert!(check_path(&space, &p, &check)
        .violations
        .iter()
        .any(|v| matches!(v, Violation::LockMoved { coord: 3, .. })));
    let mut p = res.path.clone();
    p.swap(k, k + 1);
    assert!(check_path(&space, &p, &check)
        .violations
        .iter()
        .any(|v| matches!(v, Violation::NotMonotone { coord: 4, .. })));
    // Dropping states leaves long chords off the manifold.
    let sparse: Vec<Vec<f64>> = res.path.iter().step_by(10).cloned().collect();
    assert!(!check_path(&space, &sparse, &check).ok());
}

#[test]
fn nearest_chart_with_locked_coordinates_and_duplicates() {
    let space = fold_space();
    let sys = space.system();
    let mut atlas = Atlas::new(5, sys.manifold_dim(), AtlasParams::default(), 1e-6).unwrap();
    assert_eq!(sys.manifold_dim(), 2);
    let mut ids = Vec::new();
    // 400 chart centres on the fold-like manifold, all with d = LOCK (a constant
    // axis), many sharing p (and so c) exactly.
    for i in 0..400 {
        let p = (i % 20) as f64 / 19.0 * 0.9 + 0.05;
        let c = 1.6 * (p - 0.5);
        let r = (1.0 - c * c).sqrt();
        let t = (i / 20) as f64 * 0.31;
        let x = [r * t.cos(), r * t.sin(), c, LOCK, p];
        ids.push((atlas.create_chart(&sys, &x).unwrap(), x));
    }
    assert_eq!(atlas.len(), 400);
    let (mut u, mut phi) = ([0.0; 2], [0.0; 5]);
    for (id, x) in &ids {
        assert_eq!(
            atlas.owning_chart(x, &mut u, &mut phi),
            Some(*id),
            "chart {id} lost"
        );
    }
    // Every chart's basis has no component along the locked axis.
    for (id, _) in &ids {
        let b = atlas.chart(*id).basis();
        assert!(b.row(3).amax() < 1e-12);
    }
}

#[test]
fn out_of_bounds_and_empty_goal_sets_are_reported() {
    use fold_plan::planner::GoalSet;
    use rand_chacha::ChaCha8Rng;
    let space = fold_space();
    let o = opts(0);
    // On the manifold and at the lock, but p = -0.1 is below its bound 0.
    let c: f64 = 1.6 * (-0.1 - 0.5);
    let s = vec![(1.0 - c * c).sqrt(), 0.0, c, LOCK, -0.1];
    let r = PlannerKind::AtlasConnect.plan(&space, &s, &Goal::State(fold_goal()), &o);
    assert!(
        matches!(r, Err(PlanError::StartOutOfBounds { coord: 4, .. })),
        "{r:?}"
    );
    struct Nothing;
    impl GoalSet for Nothing {
        fn is_satisfied(&self, _: &[f64]) -> bool {
            false
        }
        fn sample(&self, _: &mut ChaCha8Rng, _: &mut [f64]) -> bool {
            false
        }
    }
    for kind in KINDS {
        let r = kind.plan(
            &space,
            &fold_start(),
            &Goal::Set(std::sync::Arc::new(Nothing)),
            &o,
        );
        assert!(matches!(r, Err(PlanError::NoGoalSample { .. })), "{r:?}");
    }
}

/// Outside a disc of radius 0.5 at the origin (the obstacle of the partial-shortcut test).
struct OutsideDisc;

impl fold_plan::planner::StateValidity for OutsideDisc {
    fn is_valid(&self, x: &[f64], _: &mut fold_plan::manifold::Workspace) -> bool {
        x[0] * x[0] + x[1] * x[1] > 0.25
    }
}

#[test]
fn partial_shortcuts_cut_corners_down_to_the_shortest_way_round() {
    use fold_plan::manifold::Unconstrained;
    use fold_plan::planner::postprocess::partial_shortcut;
    use fold_plan::planner::Space;
    use std::sync::Arc;
    let space = Space::builder(Arc::new(Unconstrained::new(2)))
        .bounds(vec![-2.0; 2], vec![2.0; 2])
        .validity(OutsideDisc)
        .resolution(0.002)
        .build()
        .unwrap();
    // From (-1, 0) to (1, 0) the long way: up, across, down (length 4). Its three
    // states are its corners, so no shortcut between states can shorten it.
    let path = vec![
        vec![-1.0, 0.0],
        vec![-1.0, 1.0],
        vec![1.0, 1.0],
        vec![1.0, 0.0],
    ];
    let len = |p: &[Vec<f64>]| -> f64 {
        p.windows(2)
            .map(|w| space.segment_length(&w[0], &w[1]))
            .sum()
    };
    let mut scratch = space.scratch();
    let short = partial_shortcut(&space, &path, 300, 0.0, 3, |a, b| {
        space.segment_valid(a, b, &mut scratch)
    });
    assert_eq!(short.first(), path.first());
    assert_eq!(short.last(), path.last());
    for w in short.windows(2) {
        assert!(space.segment_valid(&w[0], &w[1], &mut scratch), "{w:?}");
    }
    // The shortest way round: two tangents of length sqrt(1 - r^2) and the arc between
    // their points, r (pi - 2 acos r), for r = 0.5: 2.2556. No valid path is shorter;
    // 300 attempts come within 2 % of it (0.5 % for this seed).
    let r: f64 = 0.5;
    let shortest = 2.0 * (1.0 - r * r).sqrt() + r * (std::f64::consts::PI - 2.0 * r.acos());
    let l = len(&short);
    eprintln!("partial shortcuts: {l:.4} from 4, the shortest way round {shortest:.4}");
    assert!(l >= shortest - 1e-9, "{l} below the shortest {shortest}");
    assert!(l <= 1.02 * shortest, "{l} against the shortest {shortest}");
    // Same seed, same path.
    let again = partial_shortcut(&space, &path, 300, 0.0, 3, |a, b| {
        space.segment_valid(a, b, &mut scratch)
    });
    assert_eq!(short, again);
}
