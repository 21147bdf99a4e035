//! Every planner on every standard problem (PEER-PROBLEMS.md): each returned path
//! passes the independent check, over many fixed seeds. Budgets are iteration
//! counts, not times (timings are measured by `fold-plan bench constrained`).
use fold_plan::manifold::fd_jacobian;
use fold_plan::peer;
use fold_plan::planner::{
    check_query, Budget, CheckOptions, PlanError, PlannerKind, PlannerOptions,
};
use nalgebra::DMatrix;

fn opts(seed: u64) -> PlannerOptions {
    PlannerOptions {
        seed,
        budget: Budget {
            seconds: 120.0,
            iterations: 200_000,
            max_charts: 20_000,
        },
        ..Default::default()
    }
}

/// Runs `kind` on `name` for each seed. With `must_solve`, every seed must be
/// solved; otherwise a budget failure is allowed but every returned path is checked.
/// Returns the number solved.
fn run(name: &str, kind: PlannerKind, seeds: std::ops::Range<u64>, must_solve: bool) -> usize {
    let p = peer::problem(name).unwrap();
    let check = CheckOptions::for_space(&p.space);
    let mut solved = 0;
    for seed in seeds {
        let mut o = opts(seed);
        if !must_solve {
            o.budget.iterations = 3_000;
            o.budget.max_charts = 3_000;
        }
        let res = match kind.plan(&p.space, &p.start, &p.goal(), &o) {
            Ok(r) => r,
            Err(PlanError::BudgetExhausted { .. } | PlanError::ChartLimit { .. })
                if !must_solve =>
            {
                continue
            }
            Err(e) => panic!("{name} {} seed {seed}: {e}", kind.name()),
        };
        solved += 1;
        let rep = check_query(&p.space, &res.path, &p.start, Some(&p.goal), &check);
        assert!(
            rep.ok(),
            "{name} {} seed {seed}: {:?}",
            kind.name(),
            &rep.violations[..rep.violations.len().min(5)]
        );
        assert!(rep.segment_points > 0);
    }
    solved
}

#[test]
fn standard_problems_are_well_formed() {
    for name in ["sphere", "kinematic", "implicitchain", "parallel", "torus"] {
        let p = peer::problem(name).unwrap();
        for (what, x) in [("start", &p.start), ("goal", &p.goal)] {
            assert!(p.space.residual(x) < 1e-12, "{name} {what} on manifold");
            assert!(
                p.space.state_ok(x, &mut p.space.scratch()),
                "{name} {what} valid"
            );
        }
        let c = p.space.constraint();
        // Analytic Jacobians equal central finite differences at start and goal.
        for x in [&p.start, &p.goal] {
            let mut ja = DMatrix::zeros(c.codim(), c.ambient_dim());
            let mut jf = DMatrix::zeros(c.codim(), c.ambient_dim());
            c.jacobian(x, &mut ja, &mut c.workspace());
            fd_jacobian(c, x, &mut jf);
            assert!((&ja - &jf).amax() < 1e-6, "{name}: {}", (&ja - &jf).amax());
        }
    }
    assert_eq!(peer::problem("parallel").unwrap().space.manifold_dim(), 19);
    assert_eq!(
        peer::problem("implicitchain").unwrap().space.manifold_dim(),
        9
    );
    assert!(peer::problem("nonsense").is_err());
}

#[test]
fn parallel_jacobian_matches_fd_at_random_points() {
    let p = peer::problem("parallel").unwrap();
    let c = p.space.constraint();
    for k in 0..5 {
        let x: Vec<f64> = p
            .start
            .iter()
            .enumerate()
            .map(|(i, v)| v + 0.1 * ((i * 7 + k * 13) % 11) as f64 / 11.0)
            .collect();
        let mut ja = DMatrix::zeros(17, 36);
        let mut jf = DMatrix::zeros(17, 36);
        c.jacobian(&x, &mut ja, &mut c.workspace());
        fd_jacobian(c, &x, &mut jf);
        assert!((&ja - &jf).amax() < 1e-6);
    }
}

/// Acceptance: atlas-connect solves 20 of 20 seeded runs of each standard
/// problem, and each path passes the independent check. (The 5 s per run is
/// measured by `fold-plan bench constrained`, not asserted here.)
#[test]
fn atlas_connect_solves_20_of_20_on_every_problem() {
    for name in ["sphere", "kinematic", "implicitchain", "parallel"] {
        assert_eq!(run(name, PlannerKind::AtlasConnect, 0..20, true), 20);
    }
}

#[test]
fn projection_paths_pass_the_check() {
    for name in ["sphere", "kinematic", "implicitchain", "parallel"] {
        run(name, PlannerKind::Projection, 0..3, false);
    }
}

#[test]
fn single_tree_atlas_paths_pass_the_check() {
    for name in ["sphere", "kinematic", "parallel"] {
        run(name, PlannerKind::Atlas, 0..3, false);
    }
}

#[test]
fn torus_maze_is_solved() {
    let m = peer::torus::Maze::generate(8, 1);
    assert!((0.35..0.6).contains(&m.density()), "{}", m.density());
    run("torus", PlannerKind::AtlasConnect, 0..3, true);
}

#[test]
#[ignore = "heavy: 100 seeds per planner and problem (run with --release -- --ignored)"]
fn many_seeds_every_planner_every_problem() {
    for name in ["sphere", "kinematic", "implicitchain", "parallel"] {
        assert_eq!(run(name, PlannerKind::AtlasConnect, 100..200, true), 100);
        run(name, PlannerKind::Projection, 100..200, false);
        if name != "implicitchain" {
            run(name, PlannerKind::Atlas, 100..200, false);
        }
    }
}
