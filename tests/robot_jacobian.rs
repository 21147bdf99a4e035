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
