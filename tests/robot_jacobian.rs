//! Frame Jacobians against central finite differences of forward kinematics.

mod common;

use fold_plan::robot::FkData;
use nalgebra::{DMatrix, UnitQuaternion};

#[test]
fn frame_jacobians_equal_central_differences() {
    let robot = common::clopema();
    let n = robot.dof();
    let mut fk = FkData::new(&robot);
    let mut j = DMatrix::zeros(6, n);
    let h = 1e-6;
    for frame_name in ["r1_ee", "r2_ee", "r1_tip_link", "r2_link_5"] {
        let frame = robot.frame(frame_name).unwrap();
        for q in common::random_configs(&robot, 50, 3) {
            robot.forward_kinematics(&q, &mut fk).unwrap();
            robot.frame_jacobian(&fk, frame, &mut j).unwrap();
            let mut fd = DMatrix::zeros(6, n);
            for i in 0..n {
                let mut qp = q.clone();
                let mut qm = q.clone();
                qp[i] += h;
                qm[i] -= h;
                let pp = robot.frame_pose(&qp, frame).unwrap();
                let pm = robot.frame_pose(&qm, frame).unwrap();
                let dp = (pp.translation.vector - pm.translation.vector) / (2.0 * h);
                // Angular velocity in root coordinates: log(R+ R-^T) / 2h.
                let dr: UnitQuaternion<f64> = pp.rotation * pm.rotation.inverse();
                let w = dr.scaled_axis() / (2.0 * h);
                for r in 0..3 {
                    fd[(r, i)] = dp[r];
                    fd[(r + 3, i)] = w[r];
                }
            }
            let rel = (&j - &fd).norm() / j.norm();
            assert!(rel <= 1e-6, "{frame_name}: relative error {rel:e} at {q:?}");
        }
    }
}

#[test]
fn torso_column_moves_both_arms_and_arm_columns_only_their_own() {
    let robot = common::clopema();
    let mut fk = FkData::new(&robot);
    let mut j = DMatrix::zeros(6, robot.dof());
    let q = common::random_configs(&robot, 1, 5).remove(0);
    robot.forward_kinematics(&q, &mut fk).unwrap();
    robot
        .frame_jacobian(&fk, robot.frame("r1_ee").unwrap(), &mut j)
        .unwrap();
    assert!(j.column(0).norm() > 0.1, "torso column of r1_ee");
    for c in 1..7 {
        assert!(j.column(c).norm() > 1e-3, "r1 column {c}");
    }
    for c in 7..13 {
        assert_eq!(j.column(c).norm(), 0.0, "r2 column {c} of r1_ee");
    }
}

#[test]
fn jacobian_buffer_shape_is_checked() {
    let robot = common::clopema();
    let fk = FkData::new(&robot);
    let mut wrong = DMatrix::zeros(6, 12);
    let err = robot
        .frame_jacobian(&fk, robot.frame("r1_ee").unwrap(), &mut wrong)
        .unwrap_err();
    assert!(err.to_string().contains("6 x 13"), "{err}");
}

/// A chain with every kind of joint before and after the others: a revolute joint, one
/// that mimics it with a multiplier, a prismatic joint, then a revolute one.
const MIXED: &str = r#"<robot name="mixed">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="tip"/>
  <joint name="a" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <joint name="b" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.4 0 0" rpy="0.2 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" velocity="1" effort="1"/>
    <mimic joint="a" multiplier="-1.5" offset="0.25"/></joint>
  <joint name="c" type="prismatic"><parent link="l2"/><child link="l3"/>
    <origin xyz="0.2 0 0.1" rpy="0 0.3 0"/><axis xyz="1 0 0"/><limit lower="0" upper="0.5" velocity="1" effort="1"/></joint>
  <joint name="d" type="revolute"><parent link="l3"/><child link="tip"/>
    <origin xyz="0.1 0.05 0" rpy="0.4 0 0.2"/><axis xyz="0.6 0 0.8"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
</robot>"#;

/// sum W .* J(q) for `frame`.
fn contraction(robot: &fold_plan::robot::Robot, q: &[f64], frame: &str, w: &DMatrix<f64>) -> f64 {
    let mut fk = FkData::new(robot);
    let mut j = DMatrix::zeros(6, robot.dof());
    robot.forward_kinematics(q, &mut fk).unwrap();
    robot
        .frame_jacobian(&fk, robot.frame(frame).unwrap(), &mut j)
        .unwrap();
    j.component_mul(w).sum()
}

#[test]
fn jacobian_contraction_gradients_equal_central_differences() {
    use rand::{RngExt, SeedableRng};
    let clopema = common::clopema();
    let mixed = fold_plan::robot::Robot::from_urdf_str(MIXED, "mixed").unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    let cases = [
        (&clopema, "r1_ee"),
        (&clopema, "r2_ee"),
        (&clopema, "r2_link_5"),
        (&mixed, "tip"),
        (&mixed, "l2"),
    ];
    let h = 1e-5;
    for (robot, frame) in cases {
        let n = robot.dof();
        let mut fk = FkData::new(robot);
        for q in common::random_configs(robot, 20, 7) {
            let w = DMatrix::from_fn(6, n, |_, _| rng.random_range(-1.0..1.0));
            robot.forward_kinematics(&q, &mut fk).unwrap();
            let mut g = vec![0.0; n];
            robot
                .jacobian_contraction_gradient(
                    &fk,
                    robot.frame(frame).unwrap(),
                    &w.as_view(),
                    &mut g,
                )
                .unwrap();
            for b in 0..n {
                let (mut qp, mut qm) = (q.clone(), q.clone());
                qp[b] += h;
                qm[b] -= h;
                let fd = (contraction(robot, &qp, frame, &w) - contraction(robot, &qm, frame, &w))
                    / (2.0 * h);
                assert!(
                    (g[b] - fd).abs() <= 1e-7 * (1.0 + fd.abs()),
                    "{frame} joint {b}: {} against {fd} at {q:?}",
                    g[b]
                );
            }
        }
    }
    // The gradient is added to what `out` holds, and shapes are checked.
    let mut fk = FkData::new(&mixed);
    mixed
        .forward_kinematics(&[0.3, 0.2, -0.4], &mut fk)
        .unwrap();
    let w = DMatrix::from_element(6, 3, 1.0);
    let tip = mixed.frame("tip").unwrap();
    let (mut g0, mut g1) = (vec![0.0; 3], vec![5.0; 3]);
    mixed
        .jacobian_contraction_gradient(&fk, tip, &w.as_view(), &mut g0)
        .unwrap();
    mixed
        .jacobian_contraction_gradient(&fk, tip, &w.as_view(), &mut g1)
        .unwrap();
    assert_eq!(g1, g0.iter().map(|v| v + 5.0).collect::<Vec<_>>());
    assert!(g0[..2].iter().all(|v| v.abs() > 1e-3), "{g0:?}");
    let wrong = DMatrix::zeros(6, 2);
    assert!(mixed
        .jacobian_contraction_gradient(&fk, tip, &wrong.as_view(), &mut g0)
        .is_err());
}

/// Issue 18: a frame's pose from its chain alone is bit for bit the whole tree's.
#[test]
fn chain_poses_are_bit_for_bit_the_whole_trees() {
    let clopema = common::clopema();
    let mixed = fold_plan::robot::Robot::from_urdf_str(MIXED, "mixed").unwrap();
    for robot in [&clopema, &mixed] {
        let mut fk = FkData::new(robot);
        for q in common::random_configs(robot, 20, 9) {
            robot.forward_kinematics(&q, &mut fk).unwrap();
            for name in robot.frame_names() {
                let frame = robot.frame(name).unwrap();
                let pose = robot.chain_pose(&q, frame).unwrap();
                assert_eq!(&pose, fk.pose(frame), "{name} at {q:?}");
            }
        }
    }
    assert!(clopema
        .chain_pose(&[0.0; 3], clopema.frame("r1_ee").unwrap())
        .is_err());
}

/// Issue 18: a pose composed on from an ancestor's pose is bit for bit the chain's, for
/// every frame and every link above it; the link `first_link_moved_by` names keeps its
/// pose when the coordinates named change, and the frame's pose then changes.
#[test]
fn chain_poses_from_an_ancestor_are_bit_for_bit_the_chains() {
    use fold_plan::robot::FrameId;
    let clopema = common::clopema();
    let mixed = fold_plan::robot::Robot::from_urdf_str(MIXED, "mixed").unwrap();
    let (mut composed, mut moved) = (0, 0);
    for robot in [&clopema, &mixed] {
        let qs = common::random_configs(robot, 10, 12);
        for (n, q) in qs.iter().enumerate() {
            for name in robot.frame_names() {
                let frame = robot.frame(name).unwrap();
                let pose = robot.chain_pose(q, frame).unwrap();
                let mut link = Some(frame.0);
                while let Some(l) = link {
                    let base = robot.chain_pose(q, FrameId(l)).unwrap();
                    let from = robot.chain_pose_from(q, frame, FrameId(l), &base);
                    assert_eq!(from, Some(pose), "{name} from link {l}");
                    composed += 1;
                    link = robot.parent_link(l);
                }
                // The coordinates of the frame's chain after its first, changed.
                let coords: Vec<usize> = robot.chain_of(frame).skip(1).collect();
                let above = robot.first_link_moved_by(frame, &coords);
                let mut q2 = q.clone();
                let other = &qs[(n + 1) % qs.len()];
                for &c in &coords {
                    q2[c] = other[c];
                }
                assert_eq!(
                    robot.chain_pose(&q2, above).unwrap(),
                    robot.chain_pose(q, above).unwrap(),
                    "{name}: link {} moved",
                    above.0
                );
                if !coords.is_empty() {
                    moved += usize::from(robot.chain_pose(&q2, frame).unwrap() != pose);
                }
            }
        }
    }
    assert!(
        composed > 500 && moved > 50,
        "{composed} composed, {moved} moved"
    );
    // Not on the path, or the wrong number of coordinates: none.
    let r1 = clopema.frame("r1_ee").unwrap();
    let r2 = clopema.frame("r2_ee").unwrap();
    let q = vec![0.0; clopema.dof()];
    let base = clopema.chain_pose(&q, r2).unwrap();
    assert_eq!(clopema.chain_pose_from(&q, r1, r2, &base), None);
    assert_eq!(clopema.chain_pose_from(&q[..3], r1, r1, &base), None);
}
