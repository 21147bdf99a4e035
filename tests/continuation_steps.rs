//! Issue 18: the continuation sizes each increment for the joint step from the joint motion
//! per progress of the last one, instead of finding the size by refusals and halvings.

mod common;

use fold_plan::fold::continuation::{follow_counted, FollowCounts};
use fold_plan::fold::FoldPlanOptions;
use fold_plan::planner::max_abs_diff;
use fold_plan::task::{build_path, Endpoint, FoldSpec, FoldTask, StepKind};

#[test]
fn increments_fit_the_joint_step_without_refusals() {
    let robot = std::sync::Arc::new(common::clopema());
    let allowed = common::clopema_srdf(&robot);
    let file = format!("{}/problems/towel.toml", env!("CARGO_MANIFEST_DIR"));
    let mut spec = FoldSpec::from_file(file).unwrap();
    spec.fold.x_f = 0.4;
    let path = build_path(&spec).unwrap();
    let task = FoldTask::new(robot, &allowed, spec, path).unwrap();
    let opts = FoldPlanOptions::from_task(&task).follow;
    let nr = task.robot().dof();
    let ends = task.sample_endpoint(Endpoint::FoldEnd, 20, 1).states;
    assert!(ends.len() >= 3, "{} valid fold ends", ends.len());
    let mut counts = FollowCounts::default();
    let mut folds = 0;
    let step = task.step(StepKind::Fold);
    for end in &ends {
        // The fold followed back from its end to p = 0 (the main job's backward attempt).
        let before = counts;
        let Ok(states) = follow_counted(
            &task,
            step,
            end,
            task.fold_index(),
            0.0,
            &[],
            &opts,
            &mut counts,
        ) else {
            continue;
        };
        assert_eq!(counts.accepted - before.accepted, states.len() - 1);
        for w in states.windows(2) {
            let jump = max_abs_diff(&w[0][..nr], &w[1][..nr]);
            assert!(jump <= opts.max_joint_step, "a joint step of {jump}");
        }
        folds += 1;
    }
    assert!(folds >= 1, "no fold completed from {} ends", ends.len());
    // Halving until an increment fits refused about one increment in three for the joint
    // step (the main job of seed 1: 187 refusals to 602 increments).
    assert!(
        counts.joint_step * 10 <= counts.accepted,
        "{counts:?}: more than one joint-step refusal in ten increments"
    );
}
