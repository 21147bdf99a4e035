//! Issue 6: verified plans for folding-line positions across the feasible range and for
//! every path model. The planner's budget is counted in sample batches, not seconds, so the
//! outcome is the same on a slow debug build as on a release build. The x_f values lie
//! inside each path's range as measured with the same budget (`fold-plan sweep --path P
//! --x-f 0.2:0.5:0.02 --cases 3 --batches 10`: linear 0.40..0.46, circular 0.20..0.44,
//! physics 0.24..0.46 for the towel; docs/benchmarks.md has the denim strip's).

mod common;

use std::sync::Arc;

use fold_plan::fold::{plan_fold, verify, BudgetStop, FoldFailure, FoldPlanOptions, VerifyOptions};
use fold_plan::task::{build_path, FoldSpec, FoldTask, PathKind, RelaxCase, StepKind};

fn task(problem: Option<&str>, path: PathKind, x_f: f64) -> Arc<FoldTask> {
    let robot = Arc::new(common::clopema());
    let allowed = common::clopema_srdf(&robot);
    let mut spec = match problem {
        Some(p) => FoldSpec::from_file(format!("{}/{p}", env!("CARGO_MANIFEST_DIR"))).unwrap(),
        None => FoldSpec::towel(),
    };
    spec.fold.path = path;
    spec.fold.x_f = x_f;
    let path = build_path(&spec).unwrap();
    Arc::new(FoldTask::new(robot, &allowed, spec, path).unwrap())
}

fn plans_and_verifies(problem: Option<&str>, path: PathKind, x_f: f64) {
    let t = task(problem, path, x_f);
    let mut opts = FoldPlanOptions::from_task(&t);
    opts.max_batches = Some(10);
    opts.time_limit = 600.0;
    opts.manifold_iterations = 400;
    opts.manifold_seconds = 60.0;
    let name = format!("{problem:?} {path:?} x_f = {x_f}");
    let (plan, _, report) = plan_fold(&t, &opts, None).unwrap_or_else(|f| {
        panic!(
            "{name}: no plan: {}; dropped: {:#?}",
            f.reason, f.stats.dropped
        )
    });
    assert!(report.valid, "{name}: {:?}", report.violations);
    // Checked again at twice verify's resolution: the closure along every segment, ranges,
    // locks, progress, collisions.
    let finer = VerifyOptions {
        resolution: opts.verify.resolution / 2.0,
        ..opts.verify.clone()
    };
    let again = verify(&t, &plan, &finer);
    assert!(
        again.valid,
        "{name} at the finer resolution: {:?}",
        again.violations
    );
    // The plan folds: p runs from 0 to 1 and the release ends with the finger out.
    let p: Vec<f64> = plan
        .step_states(StepKind::Fold)
        .map(|(_, s)| s.x[t.fold_index()])
        .collect();
    assert!(
        p[0].abs() < 1e-9 && (p[p.len() - 1] - 1.0).abs() < 1e-9,
        "{name}"
    );
    let last = plan.states.last().unwrap();
    assert_eq!(last.step, StepKind::Release);
    assert!(last.x[t.grasp_index()].abs() < 1e-9, "{name}");
}

#[test]
fn towel_linear_path_across_its_range() {
    for x_f in [0.4, 0.44] {
        plans_and_verifies(None, PathKind::Linear, x_f);
    }
}

#[test]
fn towel_circular_path_across_its_range() {
    for x_f in [0.22, 0.42] {
        plans_and_verifies(None, PathKind::Circular, x_f);
    }
}

#[test]
fn towel_physics_path_across_its_range() {
    for x_f in [0.26, 0.44] {
        plans_and_verifies(None, PathKind::Physics, x_f);
    }
}

#[test]
fn denim_strip_physics_path_across_its_range() {
    for x_f in [-0.8, 0.0, 0.6] {
        plans_and_verifies(Some("problems/denim-strip.toml"), PathKind::Physics, x_f);
    }
}

/// A budget of batches stops the search after that many batches, whatever the clock,
/// and the reason names it.
#[test]
fn a_batch_budget_stops_the_search_and_is_named() {
    let robot = Arc::new(common::clopema());
    let allowed = common::clopema_srdf(&robot);
    let mut spec = FoldSpec::towel();
    spec.fold.path = PathKind::Circular;
    spec.set_case(RelaxCase::None);
    let path = build_path(&spec).unwrap();
    let t = Arc::new(FoldTask::new(robot, &allowed, spec, path).unwrap());
    for batches in [1, 2] {
        let mut opts = FoldPlanOptions::from_task(&t);
        opts.max_batches = Some(batches);
        opts.time_limit = 600.0;
        let f = plan_fold(&t, &opts, None).expect_err("case 0 has no towel plan");
        let name = if batches == 1 {
            "1 batch)"
        } else {
            "2 batches)"
        };
        assert!(f.reason.to_string().contains(name), "{}", f.reason);
        let budget = match &f.reason {
            FoldFailure::NoValidStart { budget, .. } | FoldFailure::BudgetSpent { budget, .. } => {
                *budget
            }
            other => panic!("not a budget stop: {other}"),
        };
        assert_eq!(budget, BudgetStop::Batches(batches));
        assert_eq!(f.stats.end_samples, batches as usize * opts.end_batch);
        assert_eq!(f.stats.start_samples, batches as usize * opts.start_batch);
    }
}
