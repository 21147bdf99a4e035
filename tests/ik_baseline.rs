//! The arm IK (round trips, unreachable poses, distinct branches) and the IK-based
//! baseline planner on the towel (FOLD-TASK.md 5): its plans pass verify, a tampered copy
//! does not, and an out-of-reach fold is an error with a reason.

mod common;

use std::sync::Arc;
use std::time::Instant;

use fold_plan::baseline::{BaselineFailure, IkBaseline, IkOptions, SearchStop};
use fold_plan::fold::{verify, FoldPlanOptions};
use fold_plan::robot::ik::{arm_ik_branches, solve_arm_ik, ArmChain, IkScratch, IkSolveOptions};
use fold_plan::robot::Robot;
use fold_plan::task::{build_path, FoldSpec, FoldTask, RelaxCase, StepKind};
use nalgebra::{Isometry3, Translation3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn arms(robot: &Robot) -> Vec<ArmChain> {
    let torso = robot.joint_index("ext_axis").unwrap();
    ["r1_ee", "r2_ee"]
        .iter()
        .map(|f| ArmChain::new(robot, robot.frame(f).unwrap(), &[torso]).unwrap())
        .collect()
}

/// Position error (m) and rotation angle (rad) between FK of `q` and `pose`.
fn pose_error(robot: &Robot, arm: &ArmChain, q: &[f64], pose: &Isometry3<f64>) -> (f64, f64) {
    let got = robot.frame_pose(q, arm.frame()).unwrap();
    let d = (got.translation.vector - pose.translation.vector).norm();
    let a = (got.rotation * pose.rotation.inverse()).angle();
    (d, a)
}

fn inside_limits(robot: &Robot, q: &[f64]) -> bool {
    robot.check_configuration(q).is_ok()
}

#[test]
fn ik_round_trip_on_random_reachable_poses() {
    let robot = common::clopema();
    let opts = IkSolveOptions::default();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for arm in arms(&robot) {
        let configs = common::random_configs(&robot, 60, 11 + arm.joints()[0] as u64);
        let (mut solved, mut direct) = (0, 0);
        for q_ref in &configs {
            let pose = robot.frame_pose(q_ref, arm.frame()).unwrap();
            // A different seed: the reference moved by up to 0.6 rad per arm joint, torso
            // and other arm as in the reference (held).
            let mut seed = q_ref.clone();
            for &j in arm.joints() {
                seed[j] += rng.random_range(-0.6..0.6);
            }
            let mut found = solve_arm_ik(&robot, &arm, &pose, &seed, &opts);
            if found.is_some() {
                direct += 1;
            } else {
                // Far from the reference a local method may need another seed; the
                // fixed-and-random branch search is the fallback the planner uses.
                let mut s = IkScratch::new(&robot);
                found = arm_ik_branches(&robot, &arm, &pose, &seed, 8, 3, 1e-3, &opts, &mut s)
                    .into_iter()
                    .next();
            }
            let q = found.expect("a pose from FK within the limits has an IK solution");
            let (d, a) = pose_error(&robot, &arm, &q, &pose);
            assert!(d <= 1e-9 && a <= 1e-9, "FK(IK) off by {d:e} m, {a:e} rad");
            assert!(
                inside_limits(&robot, &q),
                "solution outside the limits: {q:?}"
            );
            for j in 0..robot.dof() {
                if !arm.joints().contains(&j) {
                    assert_eq!(q[j], seed[j], "held joint {j} moved");
                }
            }
            solved += 1;
        }
        assert_eq!(solved, 60);
        eprintln!(
            "arm {:?}: {direct} of 60 solved from the perturbed seed directly",
            arm.frame()
        );
        // Up to 0.6 rad per joint off, the local solver itself finds most of them.
        assert!(
            direct >= 54,
            "only {direct} of 60 converged from the perturbed seed"
        );
    }
}

#[test]
fn ik_from_a_nearby_seed_converges_directly() {
    // Warm starts as along a path: 50 random poses, seed 0.05 rad away: solve_arm_ik alone.
    let robot = common::clopema();
    let opts = IkSolveOptions::default();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for arm in arms(&robot) {
        for q_ref in common::random_configs(&robot, 50, 23) {
            let pose = robot.frame_pose(&q_ref, arm.frame()).unwrap();
            let mut seed = q_ref.clone();
            for &j in arm.joints() {
                seed[j] = (seed[j] + rng.random_range(-0.05..0.05))
                    .clamp(robot.lower_limits()[j], robot.upper_limits()[j]);
            }
            let q = solve_arm_ik(&robot, &arm, &pose, &seed, &opts).expect("warm start converges");
            let (d, a) = pose_error(&robot, &arm, &q, &pose);
            assert!(d <= 1e-9 && a <= 1e-9, "FK(IK) off by {d:e} m, {a:e} rad");
        }
    }
}

#[test]
fn unreachable_pose_gives_none() {
    let robot = common::clopema();
    let opts = IkSolveOptions::default();
    let zero = vec![0.0; robot.dof()];
    for arm in arms(&robot) {
        let reachable = robot.frame_pose(&zero, arm.frame()).unwrap();
        // The zero pose moved 4 m further out from the base: more than 2 m beyond the
        // arm's 1.43 m reach to the wrist (ROBOT-DATA.md).
        let dir = reachable.translation.vector.normalize();
        let far = Isometry3::from_parts(
            Translation3::from(reachable.translation.vector + dir * 4.0),
            reachable.rotation,
        );
        assert!(solve_arm_ik(&robot, &arm, &far, &zero, &opts).is_none());
        let mut s = IkScratch::new(&robot);
        assert!(arm_ik_branches(&robot, &arm, &far, &zero, 8, 1, 1e-3, &opts, &mut s).is_empty());
        // A seed of the wrong length is no solution either, not a panic.
        assert!(solve_arm_ik(&robot, &arm, &reachable, &zero[..5], &opts).is_none());
    }
}

#[test]
fn several_seeds_give_distinct_branches() {
    let robot = common::clopema();
    let opts = IkSolveOptions::default();
    let mut s = IkScratch::new(&robot);
    for arm in arms(&robot) {
        // A configuration inside the limits whose pose has a flipped-wrist twin (R + pi,
        // B mirrored) inside them too; many do not, the B limit -0.785 rad cuts the flip.
        let mut q_ref = vec![0.0; robot.dof()];
        let j = arm.joints();
        for (i, v) in [1.54, -0.35, 0.28, -1.09, 0.89, -1.45].iter().enumerate() {
            q_ref[j[i]] = *v;
        }
        let pose = robot.frame_pose(&q_ref, arm.frame()).unwrap();
        let branches = arm_ik_branches(&robot, &arm, &pose, &q_ref, 24, 9, 1e-3, &opts, &mut s);
        assert!(
            branches.len() >= 2,
            "only {} distinct branches",
            branches.len()
        );
        for (a, qa) in branches.iter().enumerate() {
            let (d, ang) = pose_error(&robot, &arm, qa, &pose);
            assert!(d <= 1e-9 && ang <= 1e-9);
            assert!(inside_limits(&robot, qa));
            for qb in &branches[..a] {
                let diff = j.iter().map(|&i| (qa[i] - qb[i]).abs()).fold(0.0, f64::max);
                assert!(diff > 1e-3, "branches {a} duplicates an earlier one");
            }
        }
    }
}

fn problem(name: &str, x_f: f64, case: u8) -> Arc<FoldTask> {
    let robot = Arc::new(common::clopema());
    let allowed = common::clopema_srdf(&robot);
    let mut spec = match name {
        "towel" => FoldSpec::towel(),
        _ => FoldSpec::from_file(format!(
            "{}/problems/{name}.toml",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap(),
    };
    spec.fold.x_f = x_f;
    if x_f.abs() > 1.0 {
        // Far folds (out of reach) on a table long enough to hold the garment.
        spec.table.size[0] = 8.0;
    }
    spec.set_case(RelaxCase::from_number(case).unwrap());
    if std::env::var("IK_SWAP").is_ok() {
        spec.grippers.reverse();
    }
    let path = build_path(&spec).unwrap();
    Arc::new(FoldTask::new(robot, &allowed, spec, path).unwrap())
}

/// The baseline plans the denim strip (one gripper, physics path) at x_f = 0.4 with all
/// relaxations: a plan verify accepts; the same plan with one of the gripper arm's joints
/// nudged by 0.05 rad in the middle of the fold fails. The baseline's search is deterministic given the time to finish it; the problem files'
/// 5 s is a wall-clock budget that a loaded 2-core test machine can exceed (the tests run
/// in parallel), so the tests that expect a plan give it 120 s.
fn unhurried(task: &FoldTask) -> IkOptions {
    IkOptions {
        time_limit: 120.0,
        ..IkOptions::from_task(task)
    }
}

#[test]
fn baseline_plans_the_denim_strip_and_verify_catches_a_tampered_copy() {
    let task = problem("denim-strip", 0.4, 3);
    let clock = Instant::now();
    let (plan, stats, report) = IkBaseline::new(unhurried(&task))
        .plan(&task, None)
        .unwrap_or_else(|f| panic!("no plan: {}", f.reason));
    eprintln!(
        "ik baseline denim strip x_f = 0.4 case 3: {:.2} s, {} states, {} candidates",
        clock.elapsed().as_secs_f64(),
        stats.states,
        stats.starts_tried,
    );
    assert_eq!(stats.planner, "ik");
    assert_eq!(stats.states, plan.states.len());
    assert!(stats.starts_tried >= 1);
    assert!(report.valid);
    let v = FoldPlanOptions::from_task(&task).verify;
    assert!(
        verify(&task, &plan, &v).valid,
        "an independent verify agrees"
    );
    // The plan has every step, and the fold really runs p 0 -> 1.
    let folds: Vec<usize> = plan.step_states(StepKind::Fold).map(|(i, _)| i).collect();
    assert!(folds.len() >= 3);
    assert_eq!(plan.states[folds[0]].x[task.fold_index()], 0.0);
    assert_eq!(
        plan.states[*folds.last().unwrap()].x[task.fold_index()],
        1.0
    );
    let robot = task.robot();
    let (_, frame) = &task.gripper_frames()[0];
    let joint = robot.chain_of(*frame).nth(2).unwrap();
    let mid = folds[folds.len() / 2];
    let mut bad = plan.clone();
    bad.states[mid].x[joint] += 0.05;
    let r = verify(&task, &bad, &v);
    assert!(
        !r.valid,
        "a joint nudged by 0.05 rad mid-fold must fail verify"
    );
    assert!(r
        .violations
        .iter()
        .any(|x| x.state == mid && x.what == "closure"));
}

/// The two-gripper towel at x_f = 0.4, all relaxations, which no constant torso angle
/// and no constant elevation reach (docs/planner.md, "IK baseline"): with the torso and
/// the elevations sampled per path point the baseline plans it; the torso turns during
/// the fold, each elevation is zero through the grasp and takes several values in the
/// fold, held in the release; an independent verify agrees.
#[test]
fn baseline_plans_the_towel_along_a_torso_and_elevation_profile() {
    let task = problem("towel", 0.4, 3);
    assert!(
        IkOptions::from_task(&task).profiles,
        "profiles are the default"
    );
    let (plan, _, report) = IkBaseline::new(unhurried(&task))
        .plan(&task, None)
        .unwrap_or_else(|f| panic!("no plan: {}", f.reason));
    assert!(report.valid);
    let v = FoldPlanOptions::from_task(&task).verify;
    assert!(
        verify(&task, &plan, &v).valid,
        "an independent verify agrees"
    );
    let t = task.torso_joint().expect("CloPeMa has a torso");
    let fold: Vec<&[f64]> = plan
        .step_states(StepKind::Fold)
        .map(|(_, s)| s.x.as_slice())
        .collect();
    let (lo, hi) = fold
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(x[t]), b.max(x[t])));
    assert!(
        hi - lo > 20f64.to_radians(),
        "the torso turns during the fold: {:.1}..{:.1} deg",
        lo.to_degrees(),
        hi.to_degrees()
    );
    for k in 0..task.gripper_count() {
        let e = task.elevation_index(k);
        for (_, s) in plan.step_states(StepKind::Grasp) {
            assert_eq!(s.x[e], 0.0, "elevation {k} is zero in the grasp");
        }
        let mut values: Vec<f64> = fold.iter().map(|x| x[e]).collect();
        values.sort_by(f64::total_cmp);
        values.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        assert!(
            values.len() >= 3,
            "elevation {k} varies in the fold: {values:?}"
        );
        let release: Vec<f64> = plan
            .step_states(StepKind::Release)
            .map(|(_, s)| s.x[e])
            .collect();
        assert!(
            release.iter().all(|r| (r - release[0]).abs() < 1e-12),
            "elevation {k} is held in the release: {release:?}"
        );
    }
}

#[test]
fn baseline_is_deterministic() {
    let task = problem("denim-strip", 0.2, 2);
    let planner = IkBaseline::new(unhurried(&task));
    let (a, ..) = planner.plan(&task, None).map_err(|f| f.reason).unwrap();
    let (b, ..) = planner.plan(&task, None).map_err(|f| f.reason).unwrap();
    assert_eq!(a.states.len(), b.states.len());
    for (sa, sb) in a.states.iter().zip(&b.states) {
        assert_eq!(sa.x, sb.x);
        assert_eq!(sa.step, sb.step);
    }
}

#[test]
fn out_of_reach_fold_is_an_error_with_a_reason() {
    let task = problem("towel", 3.0, 3);
    let f = IkBaseline::new(IkOptions::from_task(&task))
        .plan(&task, None)
        .expect_err("x_f = 3 is out of reach");
    assert!(
        matches!(f.reason, BaselineFailure::Unreachable(_)),
        "{}",
        f.reason
    );
    let text = f.reason.to_string();
    assert!(text.contains("out of reach"), "{text}");
    assert!(!text.contains('\n'));
    assert_eq!(f.stats.planner, "ik");
}

/// Without relaxations the strip's fold end is out of the arm's workspace (FOLD-TASK.md 3,
/// ROBOT-DATA.md: the relaxations buy reach): an error that names the arm and the place.
#[test]
fn infeasible_fold_names_the_arm_and_where_it_failed() {
    let task = problem("denim-strip", 0.4, 0);
    let f = IkBaseline::new(IkOptions::from_task(&task))
        .plan(&task, None)
        .expect_err("case 0 does not reach the fold end");
    assert!(
        matches!(f.reason, BaselineFailure::NoBranch { .. }),
        "{}",
        f.reason
    );
    let text = f.reason.to_string();
    assert!(text.contains("r1"), "{text}");
    assert!(text.contains(" at "), "{text}");
    assert!(!text.contains('\n'));
    assert!(!f.stats.dropped.is_empty() && f.stats.dropped.len() < 20);
    assert_eq!(f.stats.starts_tried, 1, "case 0 has exactly one candidate");
}

#[test]
fn cancel_stops_the_search() {
    let task = problem("denim-strip", 0.4, 3);
    let stop = std::sync::atomic::AtomicBool::new(true);
    let f = IkBaseline::new(IkOptions::from_task(&task))
        .plan(&task, Some(&stop))
        .expect_err("cancelled before the first candidate");
    assert!(
        matches!(
            f.reason,
            BaselineFailure::Stopped {
                stop: SearchStop::Cancelled,
                ..
            }
        ),
        "{}",
        f.reason
    );
    assert!(f.reason.to_string().contains("cancelled"), "{}", f.reason);
}

#[test]
fn invalid_options_are_refused_with_a_sentence() {
    let task = problem("denim-strip", 0.4, 3);
    let opts = IkOptions {
        position_step: -1.0,
        ..IkOptions::from_task(&task)
    };
    let f = IkBaseline::new(opts).plan(&task, None).unwrap_err();
    match &f.reason {
        BaselineFailure::InvalidOptions(e) => assert_eq!(e.key, "position_step"),
        other => panic!("not an options error: {other}"),
    }
    assert!(
        f.reason.to_string().contains("position_step"),
        "{}",
        f.reason
    );
}

/// Figures for docs/planner.md: release build,
/// `cargo test --release --test ik_baseline -- --ignored --nocapture`. Environment knobs:
/// `IK_PROBLEM=denim-strip` (default the towel), `IK_CASES=3,0`, `IK_XF=0,0.2,0.4,0.6`,
/// `IK_SWAP=1` (grippers in the other order, so the other arm is laddered first).
#[test]
#[ignore]
fn figures_feasibility_over_x_f_and_cases() {
    let cases: Vec<u8> = std::env::var("IK_CASES")
        .map(|v| v.split(',').filter_map(|c| c.parse().ok()).collect())
        .unwrap_or(vec![3, 0]);
    let xs: Vec<f64> = std::env::var("IK_XF")
        .map(|v| v.split(',').filter_map(|c| c.parse().ok()).collect())
        .unwrap_or(vec![0.0, 0.2, 0.4, 0.6]);
    for &case in &cases {
        for &x_f in &xs {
            let name = std::env::var("IK_PROBLEM").unwrap_or("towel".into());
            let task = problem(&name, x_f, case);
            let clock = Instant::now();
            let r = IkBaseline::new(IkOptions::from_task(&task)).plan(&task, None);
            let secs = clock.elapsed().as_secs_f64();
            match r {
                Ok((plan, stats, report)) => eprintln!(
                    "case {case} x_f {x_f}: PLAN {secs:.2} s, {} states, {} candidates, valid {}",
                    plan.states.len(),
                    stats.starts_tried,
                    report.valid
                ),
                Err(f) => eprintln!(
                    "case {case} x_f {x_f}: NONE {secs:.2} s, {} candidates: {}\n  dropped: {:#?}",
                    f.stats.starts_tried, f.reason, f.stats.dropped
                ),
            }
        }
    }
}

/// The same round trip on the 7-joint arms of the shipped Panda and YuMi (redundant:
/// the solver takes the damped least-squares step in the 7-joint space): FK(IK(pose))
/// equals the pose to 1e-9, inside the limits, every other joint untouched.
#[test]
fn ik_round_trip_on_seven_joint_arms() {
    let dir = env!("CARGO_MANIFEST_DIR");
    for (urdf, frames) in [
        (
            "robots/dual_panda/dual_panda.urdf",
            ["panda_1_hand_tcp", "panda_2_hand_tcp"],
        ),
        ("robots/yumi/yumi.urdf", ["yumi_link_7_r", "yumi_link_7_l"]),
    ] {
        let robot = Robot::from_urdf_file(format!("{dir}/{urdf}")).unwrap();
        let opts = IkSolveOptions::default();
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        // The fingers (prismatic, not on the arm's way to the frame) are held anyway.
        for f in frames {
            let arm = ArmChain::new(&robot, robot.frame(f).unwrap(), &[]).unwrap();
            assert_eq!(arm.dof(), 7, "{urdf} {f}");
            let mut s = IkScratch::new(&robot);
            for q_ref in common::random_configs(&robot, 40, 21) {
                let pose = robot.frame_pose(&q_ref, arm.frame()).unwrap();
                let mut seed = q_ref.clone();
                for &j in arm.joints() {
                    seed[j] += rng.random_range(-0.5..0.5);
                }
                let q = solve_arm_ik(&robot, &arm, &pose, &seed, &opts)
                    .or_else(|| {
                        arm_ik_branches(&robot, &arm, &pose, &seed, 16, 3, 1e-3, &opts, &mut s)
                            .into_iter()
                            .next()
                    })
                    .unwrap_or_else(|| panic!("{urdf} {f}: no IK for a pose from FK"));
                let (d, a) = pose_error(&robot, &arm, &q, &pose);
                assert!(
                    d <= 1e-9 && a <= 1e-9,
                    "{urdf} {f}: off by {d:e} m, {a:e} rad"
                );
                assert!(inside_limits(&robot, &q), "{urdf} {f}: outside the limits");
                for j in 0..robot.dof() {
                    if !arm.joints().contains(&j) {
                        assert_eq!(q[j], seed[j], "{urdf} {f}: held joint {j} moved");
                    }
                }
            }
        }
    }
}
