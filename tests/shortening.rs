//! Issue 13: the fold step shortened on its manifold (random shortcuts, then the waypoint
//! relaxation with a free end) moves the joints less than the fold as planned, and the
//! shortened plan still passes verify, also at twice its resolution, and keeps its
//! clearance.

mod common;

use std::sync::Arc;

use fold_plan::fold::shorten::SHORTEN_CLEARANCE;
use fold_plan::fold::{plan_fold, verify, FoldPlanOptions, Plan, VerifyOptions};
use fold_plan::task::{build_path, FoldSpec, FoldTask, StepKind};

fn towel() -> Arc<FoldTask> {
    let robot = Arc::new(common::clopema());
    let allowed = common::clopema_srdf(&robot);
    let spec = FoldSpec::towel();
    let path = build_path(&spec).unwrap();
    Arc::new(FoldTask::new(robot, &allowed, spec, path).unwrap())
}

/// Joint-space length of the fold and release steps (what the shortening changes).
fn fold_and_release(task: &FoldTask, plan: &Plan) -> f64 {
    let nr = task.robot().dof();
    let mut len = 0.0;
    for w in plan.states.windows(2) {
        let moved = |s: StepKind| matches!(s, StepKind::Fold | StepKind::Release);
        if moved(w[0].step) && moved(w[1].step) {
            len += w[0].x[..nr]
                .iter()
                .zip(&w[1].x[..nr])
                .map(|(a, b)| (a - b) * (a - b))
                .sum::<f64>()
                .sqrt();
        }
    }
    len
}

/// The smallest clearance of the fold step's states, m.
fn fold_clearance(task: &FoldTask, plan: &Plan) -> f64 {
    let mut s = task.scratch();
    plan.step_states(StepKind::Fold)
        .map(|(_, st)| task.clearance(&st.x, &mut s).distance)
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn shortening_the_fold_keeps_every_check_and_moves_less() {
    let t = towel();
    let plan_with = |shortcuts: usize, sweeps: usize| {
        let mut opts = FoldPlanOptions::from_task(&t).with_seed(1);
        // A budget of work, not time: the same attempt on a slow build.
        opts.max_batches = Some(10);
        opts.time_limit = 600.0;
        opts.shortcuts = shortcuts;
        opts.relax_sweeps = sweeps;
        let (plan, _, report) = plan_fold(&t, &opts, None)
            .unwrap_or_else(|f| panic!("{shortcuts} shortcuts, {sweeps} sweeps: {}", f.reason));
        assert!(report.valid, "{:?}", report.violations);
        let finer = VerifyOptions {
            resolution: opts.verify.resolution / 2.0,
            ..opts.verify.clone()
        };
        let again = verify(&t, &plan, &finer);
        assert!(again.valid, "finer: {:?}", again.violations);
        (fold_and_release(&t, &plan), fold_clearance(&t, &plan))
    };
    let (planned, clear) = plan_with(0, 0);
    let (shortcut, clear_shortcut) = plan_with(200, 0);
    let (relaxed, clear_relaxed) = plan_with(200, 30);
    eprintln!(
        "fold and release: {planned:.3} rad as planned, {shortcut:.3} with shortcuts, \
         {relaxed:.3} relaxed too; the fold's clearance {clear:.4}, {clear_shortcut:.4}, \
         {clear_relaxed:.4} m"
    );
    // The floor holds at the shortened states; the plan's states are the timing's spline
    // samples between them, which may come a little closer: 1 mm allowed for that.
    let floor = SHORTEN_CLEARANCE.min(clear) - 1e-3;
    assert!(clear_shortcut >= floor, "{clear_shortcut} against {floor}");
    assert!(clear_relaxed >= floor, "{clear_relaxed} against {floor}");
    assert!(shortcut < 0.9 * planned, "{shortcut} against {planned}");
    assert!(relaxed < shortcut, "{relaxed} against {shortcut}");
}

/// With a free end, `at_end` runs on the relaxed last state beside the last joins: it is
/// given exactly the state the shortened fold ends at whenever that end moved, its result
/// comes back with that state, and the shortened states are those of a no-op `at_end`.
#[test]
fn the_step_after_a_moved_end_starts_where_the_shortened_fold_ends() {
    use fold_plan::fold::shorten::{shorten_step, ShortenOptions};
    let t = towel();
    let mut opts = FoldPlanOptions::from_task(&t).with_seed(2);
    opts.max_batches = Some(10);
    opts.time_limit = 600.0;
    opts.shortcuts = 0;
    opts.relax_sweeps = 0;
    let (plan, _, _) = plan_fold(&t, &opts, None).expect("the towel plans");
    let fold: Vec<Vec<f64>> = plan
        .step_states(StepKind::Fold)
        .map(|(_, s)| s.x.clone())
        .collect();
    let mut moved = 0;
    for seed in 0..4 {
        let o = ShortenOptions {
            attempts: 50,
            sweeps: 30,
            free_end: true,
            max_joint_step: opts.verify.max_joint_step,
            tolerance: opts.follow.tolerance,
            seed,
        };
        let (plain, none) = shorten_step(&t, StepKind::Fold, fold.clone(), &o, &|| false, |_| ());
        let (short, ahead) = shorten_step(&t, StepKind::Fold, fold.clone(), &o, &|| false, |e| {
            e.to_vec()
        });
        assert_eq!(plain, short, "seed {seed}: at_end changes nothing");
        assert_eq!(
            none.map(|(e, ())| e),
            ahead.as_ref().map(|(e, _)| e.clone())
        );
        let end = short.last().unwrap();
        if end != fold.last().unwrap() {
            moved += 1;
            let (e, given) = ahead.expect("a moved end runs at_end");
            assert_eq!((&e, &given), (end, end), "seed {seed}");
        }
    }
    assert!(moved > 0, "the relaxation moved no end in four seeds");
}
