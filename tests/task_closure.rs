//! The fold task's closure constraint: analytic Jacobian against central finite
//! differences, rank and tangent dimension, projection speed, start and goal sets.

mod common;

use std::sync::Arc;

use fold_plan::manifold::{
    project, Constraint, ProjectOptions, ProjectScratch, ProjectStop, WithLocks,
};
use fold_plan::task::{
    build_path, Endpoint, FoldSpec, FoldTask, PathKind, SampleFailure, StepKind,
};
use nalgebra::DMatrix;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn towel(path: PathKind) -> FoldTask {
    let robot = Arc::new(common::clopema());
    let allowed = common::clopema_srdf(&robot);
    let mut spec = FoldSpec::towel();
    spec.fold.path = path;
    let path = build_path(&spec).unwrap();
    FoldTask::new(robot, &allowed, spec, path).unwrap()
}

/// States on the manifold and inside the step ranges (collision not required), found
/// from seeded random samples, for each endpoint and for fold states in between.
fn manifold_states(task: &FoldTask, seed: u64) -> Vec<(StepKind, Vec<f64>)> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = Vec::new();
    for which in [Endpoint::GraspStart, Endpoint::GraspEnd, Endpoint::FoldEnd] {
        let mut found = 0;
        for _ in 0..200 {
            let mut x = task.random_state(which, &mut rng);
            match task.project_endpoint(which, &mut x, &mut task.scratch()) {
                Ok(()) | Err(SampleFailure::Collision) => {
                    let kind = if which == Endpoint::FoldEnd {
                        StepKind::Fold
                    } else {
                        StepKind::Grasp
                    };
                    out.push((kind, x.clone()));
                    found += 1;
                    if which == Endpoint::FoldEnd {
                        // Fold states in between: the same state moved to p = 0.37 (off the
                        // gravity fold's corner at p = 0.5, where the path has no derivative), projected
                        // with the fold step's locks and p held.
                        let mut y = x.clone();
                        y[task.fold_index()] = 0.37;
                        let mut locks = task.step(StepKind::Fold).lock_values(&x);
                        locks.push((task.fold_index(), 0.37));
                        let c = WithLocks::new(task, &locks);
                        let mut s = ProjectScratch::for_constraint(&c);
                        let o = project(
                            &c,
                            &mut y,
                            &ProjectOptions {
                                tolerance: 1e-10,
                                ..Default::default()
                            },
                            &mut s,
                        );
                        if o.converged() {
                            out.push((StepKind::Fold, y));
                        }
                    }
                }
                Err(_) => {}
            }
            if found >= 4 {
                break;
            }
        }
        assert!(
            found >= 2,
            "{which:?}: only {found} manifold states from 200 seeds"
        );
    }
    out
}

fn fd_jacobian(c: &dyn Constraint, x: &[f64]) -> DMatrix<f64> {
    let (m, n) = (c.codim(), c.ambient_dim());
    let mut j = DMatrix::zeros(m, n);
    let (mut fp, mut fm) = (vec![0.0; m], vec![0.0; m]);
    let mut ws = c.workspace();
    // 1e-7: at p = 0 the paths continue linearly below 0 (C1, not C2), and a central
    // difference straddling that join has an error of order h * curvature.
    let h = 1e-7;
    for i in 0..n {
        let mut y = x.to_vec();
        y[i] = x[i] + h;
        c.eval(&y, &mut fp, &mut ws);
        y[i] = x[i] - h;
        c.eval(&y, &mut fm, &mut ws);
        for r in 0..m {
            j[(r, i)] = (fp[r] - fm[r]) / (2.0 * h);
        }
    }
    j
}

#[test]
fn dimensions_and_coordinate_names() {
    let task = towel(PathKind::Circular);
    assert_eq!(task.ambient_dim(), 19);
    assert_eq!(task.codim(), 12);
    assert_eq!(task.manifold_dim(), 7);
    let names = task.coordinates();
    assert_eq!(names[0], "ext_axis");
    assert_eq!(
        &names[13..],
        [
            "r1_azimuth",
            "r2_azimuth",
            "r1_elevation",
            "r2_elevation",
            "grasp",
            "fold"
        ]
    );
}

#[test]
fn analytic_jacobian_equals_central_differences_in_every_step() {
    for path in [PathKind::Circular, PathKind::Linear, PathKind::Physics] {
        let task = towel(path);
        let states = manifold_states(&task, 5);
        let mut ts = task.scratch();
        let mut ws = task.workspace();
        let mut seen = std::collections::HashSet::new();
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        for (kind, x) in &states {
            seen.insert(*kind);
            assert!(task.residual(x, &mut ts) < 1e-8, "state on the manifold");
            // At the state, and at a perturbed (off-manifold) state: the Jacobian is exact
            // everywhere, not only on the manifold.
            let mut xp = x.clone();
            for v in xp.iter_mut().take(17) {
                *v += rng.random_range(-0.05..0.05);
            }
            for y in [x, &xp] {
                let mut j = DMatrix::zeros(12, 19);
                task.jacobian(y, &mut j, &mut ws);
                let fd = fd_jacobian(&task, y);
                let rel = (&j - &fd).norm() / j.norm();
                assert!(
                    rel <= 1e-6,
                    "{path:?} {kind:?}: relative error {rel:e} at p = {}, d_f = {}",
                    y[18],
                    y[17]
                );
            }
        }
        assert!(seen.contains(&StepKind::Grasp) && seen.contains(&StepKind::Fold));
    }
}

#[test]
fn full_row_rank_and_tangent_dimension() {
    let task = towel(PathKind::Circular);
    for (kind, x) in manifold_states(&task, 6) {
        let mut j = DMatrix::zeros(12, 19);
        task.jacobian(&x, &mut j, &mut task.workspace());
        let sv = j.clone().svd(false, false).singular_values;
        let rank = sv.iter().filter(|s| **s > 1e-8 * sv[0]).count();
        assert_eq!(rank, 12, "{kind:?}: singular values {sv:?}");
        assert_eq!(19 - rank, 7);
        // With the step's locks the tangent space shrinks by one per lock.
        let step = task.step(kind);
        let locks = step.lock_values(&x);
        let c = WithLocks::new(&task, &locks);
        let mut jl = DMatrix::zeros(c.codim(), 19);
        c.jacobian(&x, &mut jl, &mut c.workspace());
        let svl = jl.svd(false, false).singular_values;
        let rank_l = svl.iter().filter(|s| **s > 1e-8 * svl[0]).count();
        assert_eq!(rank_l, 12 + locks.len(), "{kind:?}");
        // Grasp: p and both elevations locked -> 4; fold: d_f and both azimuths -> 4.
        assert_eq!(19 - rank_l, 4, "{kind:?}: locks {locks:?}");
    }
}

#[test]
fn fixed_relaxations_lock_more_coordinates() {
    let robot = Arc::new(common::clopema());
    let mut spec = FoldSpec::towel();
    spec.fold.path = PathKind::Circular;
    spec.set_case(fold_plan::task::RelaxCase::None);
    let path = build_path(&spec).unwrap();
    let task = FoldTask::new(robot, &fold_plan::robot::Srdf::empty("test"), spec, path).unwrap();
    let x = vec![0.0; 19];
    // Case 0: torso, azimuths and elevations all held: 1 + 2 + 2 locks plus progress.
    let grasp = task.step(StepKind::Grasp).lock_values(&x);
    assert_eq!(grasp.len(), 6, "{grasp:?}");
    let fold = task.step(StepKind::Fold).lock_values(&x);
    assert_eq!(fold.len(), 6, "{fold:?}");
}

#[test]
fn projection_from_perturbations_converges_fast_and_says_why() {
    let task = towel(PathKind::Circular);
    let states = manifold_states(&task, 7);
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let mut iterations = Vec::new();
    for (kind, x) in &states {
        let locks = task.step(*kind).lock_values(x);
        let c = WithLocks::new(&task, &locks);
        let mut s = ProjectScratch::for_constraint(&c);
        for _ in 0..10 {
            let mut y = x.clone();
            for v in y.iter_mut().take(17) {
                *v += rng.random_range(-0.05..0.05);
            }
            let o = project(
                &c,
                &mut y,
                &ProjectOptions {
                    tolerance: 1e-10,
                    ..Default::default()
                },
                &mut s,
            );
            assert!(
                matches!(o.reason, ProjectStop::Converged),
                "{kind:?}: stopped {:?} after {}",
                o.reason,
                o.iterations
            );
            assert!(task.residual(&y, &mut task.scratch()) < 1e-10);
            iterations.push(o.iterations);
        }
    }
    iterations.sort();
    let median = iterations[iterations.len() / 2];
    assert!(median <= 6, "median {median} iterations: {iterations:?}");
}

#[test]
fn towel_at_0_4_has_valid_start_and_goal_states() {
    let task = towel(PathKind::Circular);
    assert!(task.unreachable().is_none());
    let start = task.sample_endpoint(Endpoint::GraspStart, 1500, 1);
    assert!(start.valid >= 1, "start: {start:?}");
    let goal = task.sample_endpoint(Endpoint::FoldEnd, 300, 1);
    assert!(goal.valid >= 1, "goal: {goal:?}");
    let mut ts = task.scratch();
    for x in start.states.iter().chain(&goal.states) {
        assert!(task.residual(x, &mut ts) <= 1e-9);
        assert!(task.collision_free(x, &mut ts));
    }
    assert_eq!(start.tries, 1500);
    assert_eq!(start.valid + start.failures.values().sum::<usize>(), 1500);
}

#[test]
fn fold_out_of_reach_is_reported_not_searched() {
    let robot = Arc::new(common::clopema());
    let mut spec = FoldSpec::towel();
    spec.fold.path = PathKind::Circular;
    spec.fold.x_f = 3.0;
    // A table long enough that the garment still lies on it.
    spec.table.size = [8.0, 0.9];
    let path = build_path(&spec).unwrap();
    let task = FoldTask::new(robot, &fold_plan::robot::Srdf::empty("test"), spec, path).unwrap();
    let why = task.unreachable().expect("x_f = 3 is out of reach");
    // The first gripper's first end point is already beyond its bound.
    assert_eq!(
        (why.gripper.as_str(), why.point),
        ("r1", "grasp start"),
        "{why}"
    );
    assert!(why.distance > why.bound, "{why}");
    let text = why.to_string();
    assert!(
        text.contains("out of reach") && text.contains("reach bound"),
        "{text}"
    );
    // Sampling still terminates and reports failures, none valid.
    let r = task.sample_endpoint(Endpoint::GraspStart, 20, 1);
    assert_eq!(r.valid, 0);
    assert_eq!(r.failures.values().sum::<usize>(), 20);
}

/// The clearance gradient (closest points of the nearest pair through the point
/// Jacobians) against central differences of the capped clearance itself, at seeded random
/// configurations whose nearest pair is apart. The clearance is a minimum over pairs and
/// over box features, so it has kinks where the nearest pair or feature switches; a
/// configuration within 1e-6 rad of a kink disagrees, which is why 90 %, not all, must
/// match.
#[test]
fn clearance_gradient_equals_central_differences() {
    let task = towel(PathKind::Circular);
    let nr = task.robot().dof();
    let cap = 0.3;
    let configs = common::random_configs(task.robot(), 400, 77);
    let (mut tried, mut matched) = (0, 0);
    let mut worst = Vec::new();
    let mut ts = task.scratch();
    for q in configs {
        let mut x = vec![0.0; task.ambient_dim()];
        x[..nr].copy_from_slice(&q);
        let mut g = vec![0.0; x.len()];
        let d = task.clearance_gradient(&x, cap, &mut g, &mut ts);
        assert!(
            (d - task.clearance_within(&x, cap, &mut ts)).abs() < 1e-12,
            "value differs from clearance_within"
        );
        if !(0.01..cap - 0.01).contains(&d) {
            continue;
        }
        tried += 1;
        let h = 1e-6;
        let mut err = 0.0f64;
        for j in 0..nr {
            let (mut a, mut b) = (x.clone(), x.clone());
            a[j] += h;
            b[j] -= h;
            let fd = (task.clearance_within(&a, cap, &mut ts)
                - task.clearance_within(&b, cap, &mut ts))
                / (2.0 * h);
            err = err.max((fd - g[j]).abs());
        }
        assert!(g[nr..].iter().all(|v| *v == 0.0));
        if err < 1e-5 {
            matched += 1;
        } else {
            worst.push(err);
        }
        if tried == 60 {
            break;
        }
    }
    assert!(
        tried >= 30,
        "only {tried} configurations with a clearance in range"
    );
    assert!(
        matched * 10 >= tried * 9,
        "{matched} of {tried} gradients match central differences (misses: {worst:?})"
    );
}

/// Issue 18: the self-motion's manipulability gradient is analytic. Against central
/// differences of its value in the robot joints, and its value against the manipulability
/// of the closure Jacobian's robot columns, with which it agrees on the manifold.
#[test]
fn manipulability_gradient_equals_central_differences() {
    let task = towel(PathKind::Circular);
    let nr = task.robot().dof();
    let mut ts = task.scratch();
    let value = |x: &[f64], ts: &mut fold_plan::task::TaskScratch| {
        task.manipulability_gradient(x, &mut vec![0.0; nr], ts)
            .unwrap()
    };
    for q in common::random_configs(task.robot(), 30, 5) {
        let mut x = vec![0.0; task.ambient_dim()];
        x[..nr].copy_from_slice(&q);
        let mut g = vec![0.0; nr];
        let v = task.manipulability_gradient(&x, &mut g, &mut ts).unwrap();
        assert!(v.is_finite());
        let h = 1e-6;
        for b in 0..nr {
            let (mut xp, mut xm) = (x.clone(), x.clone());
            xp[b] += h;
            xm[b] -= h;
            let fd = (value(&xp, &mut ts) - value(&xm, &mut ts)) / (2.0 * h);
            assert!(
                (g[b] - fd).abs() <= 1e-6 * (1.0 + fd.abs()),
                "joint {b}: {} against {fd}",
                g[b]
            );
        }
    }
    let mut j = DMatrix::zeros(task.codim(), task.ambient_dim());
    let mut compared = 0;
    for (_, x) in manifold_states(&task, 3) {
        if task.residual(&x, &mut ts) > 1e-8 {
            continue;
        }
        let closure = fold_plan::fold::self_motion::manipulability(&task, &x, &mut j, &mut ts);
        let v = value(&x, &mut ts);
        assert!((closure - v).abs() < 1e-7, "{closure} against {v}");
        compared += 1;
    }
    assert!(compared >= 5, "only {compared} states on the manifold");
}

/// Issue 18: the closure keeps each gripper's last task pose in the scratch. Residuals
/// and Jacobians from one scratch, visiting states that differ in one coordinate at a
/// time, are bit for bit those from fresh scratches.
#[test]
fn kept_task_poses_give_the_fresh_results() {
    let task = towel(PathKind::Physics);
    let mut kept = task.workspace();
    let (m, n) = (task.codim(), task.ambient_dim());
    let nr = task.robot().dof();
    let mut compared = 0;
    for (_, x) in manifold_states(&task, 11).into_iter().take(8) {
        for i in [nr, task.grasp_index(), task.fold_index(), n - 1, 0] {
            for dx in [0.0, 1e-3, -1e-3, 0.0] {
                let mut y = x.clone();
                y[i] += dx;
                let (mut f1, mut f2) = (vec![0.0; m], vec![0.0; m]);
                let (mut j1, mut j2) = (DMatrix::zeros(m, n), DMatrix::zeros(m, n));
                task.eval(&y, &mut f1, &mut kept);
                task.jacobian(&y, &mut j1, &mut kept);
                task.eval(&y, &mut f2, &mut task.workspace());
                task.jacobian(&y, &mut j2, &mut task.workspace());
                assert_eq!(f1, f2, "coordinate {i} moved {dx}");
                assert_eq!(j1, j2, "coordinate {i} moved {dx}");
                compared += 1;
            }
        }
    }
    assert!(compared >= 40);
}
