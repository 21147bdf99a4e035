//! Forward kinematics of robots/clopema.urdf against an independent computation from the
//! MA1400 standard DH table of ROBOT-DATA.md (CloPeMa kinematics code), written here with
//! explicit 4 x 4 matrices and nothing from the crate but the joint values.

mod common;

use std::f64::consts::{FRAC_PI_2, PI};

use fold_plan::robot::{FkData, Robot};
use nalgebra::{Matrix3, Matrix4, Vector3};

fn rz(t: f64) -> Matrix4<f64> {
    let (s, c) = t.sin_cos();
    Matrix4::new(c, -s, 0., 0., s, c, 0., 0., 0., 0., 1., 0., 0., 0., 0., 1.)
}
fn rx(t: f64) -> Matrix4<f64> {
    let (s, c) = t.sin_cos();
    Matrix4::new(1., 0., 0., 0., 0., c, -s, 0., 0., s, c, 0., 0., 0., 0., 1.)
}
fn tr(x: f64, y: f64, z: f64) -> Matrix4<f64> {
    Matrix4::new(1., 0., 0., x, 0., 1., 0., y, 0., 0., 1., z, 0., 0., 0., 1.)
}

/// Standard DH: Rz(theta) Tz(d) Tx(a) Rx(alpha), lengths in mm converted to m.
fn dh(theta: f64, d_mm: f64, a_mm: f64, alpha: f64) -> Matrix4<f64> {
    rz(theta) * tr(0., 0., d_mm / 1000.) * tr(a_mm / 1000., 0., 0.) * rx(alpha)
}

/// (alpha, a, theta offset, d) rows of ROBOT-DATA.md, mm and rad.
const DH: [(f64, f64, f64, f64); 6] = [
    (-FRAC_PI_2, 150., 0., 450.),
    (PI, 614., 3. * FRAC_PI_2, 0.),
    (-FRAC_PI_2, 200., 0., 0.),
    (FRAC_PI_2, 0., 0., -640.),
    (FRAC_PI_2, 30., 3. * FRAC_PI_2, 0.),
    (0., 0., 0., 200.),
];

/// Pose of arm `arm` (1 or 2) link_1 in base_link for torso angle `torso`.
fn base_to_link1(torso: f64, arm: usize) -> Matrix4<f64> {
    let sign = if arm == 1 { -1.0 } else { 1.0 };
    tr(0., 0., 0.51) * rz(-FRAC_PI_2) * rz(torso) * tr(0., 0.25 * sign, 0.16) * rx(-sign * 0.261799)
}

fn dh_tip(q_arm: &[f64]) -> Matrix4<f64> {
    let mut t = Matrix4::identity();
    for (i, &(alpha, a, off, d)) in DH.iter().enumerate() {
        t *= dh(q_arm[i] + off, d, a, alpha);
    }
    t
}

fn tip_to_ee() -> Matrix4<f64> {
    tr(0., 0., 0.04775) * rz(PI) * tr(0.0025, 0., 0.295)
}

fn compare(robot: &Robot, fk: &FkData, frame: &str, expected: &Matrix4<f64>) {
    let pose = fk.pose(robot.frame(frame).unwrap());
    let m = pose.to_homogeneous();
    let dp = (m.fixed_view::<3, 1>(0, 3) - expected.fixed_view::<3, 1>(0, 3)).norm();
    let r: Matrix3<f64> = m.fixed_view::<3, 3>(0, 0).into();
    let re: Matrix3<f64> = expected.fixed_view::<3, 3>(0, 0).into();
    let rel = r.transpose() * re;
    // Rotation angle of R^T Re by atan2(sin, cos), accurate near zero (acos is not).
    let sin = 0.5
        * Vector3::new(
            rel[(2, 1)] - rel[(1, 2)],
            rel[(0, 2)] - rel[(2, 0)],
            rel[(1, 0)] - rel[(0, 1)],
        )
        .norm();
    let angle = sin.atan2((rel.trace() - 1.0) / 2.0);
    assert!(dp < 1e-9, "{frame}: position differs from DH by {dp:e} m");
    assert!(
        angle < 1e-9,
        "{frame}: orientation differs from DH by {angle:e} rad"
    );
}

#[test]
fn fk_matches_dh_table_at_random_configurations() {
    let robot = common::clopema();
    let mut fk = FkData::new(&robot);
    for q in common::random_configs(&robot, 200, 7) {
        robot.forward_kinematics(&q, &mut fk).unwrap();
        for arm in [1usize, 2] {
            let q_arm = &q[1 + 6 * (arm - 1)..7 + 6 * (arm - 1)];
            let tip = base_to_link1(q[0], arm) * dh_tip(q_arm);
            compare(&robot, &fk, &format!("r{arm}_tip_link"), &tip);
            compare(&robot, &fk, &format!("r{arm}_ee"), &(tip * tip_to_ee()));
        }
    }
}

#[test]
fn zero_pose_facts_of_robot_data() {
    let robot = common::clopema();
    let q = vec![0.0; robot.dof()];
    let mut fk = FkData::new(&robot);
    robot.forward_kinematics(&q, &mut fk).unwrap();
    for arm in ["r1", "r2"] {
        let l1 = *fk.pose(robot.frame(&format!("{arm}_link_1")).unwrap());
        let local =
            |name: &str| l1.inverse() * fk.pose(robot.frame(&format!("{arm}_{name}")).unwrap());
        let close = |v: Vector3<f64>, e: [f64; 3], what: &str| {
            assert!(
                (v - Vector3::from(e)).norm() < 1e-9,
                "{arm} {what}: {v:?} != {e:?}"
            );
        };
        // L axis (joint_l frame = link_3 origin), B axis (link_6), flange (tip_link).
        close(
            local("link_3").translation.vector,
            [0.15, 0.0, 0.45],
            "L axis",
        );
        close(
            local("link_6").translation.vector,
            [0.79, 0.0, 1.264],
            "B axis",
        );
        let flange = local("tip_link");
        close(flange.translation.vector, [0.82, 0.0, 1.064], "flange");
        close(
            flange.rotation * Vector3::z(),
            [0.0, 0.0, -1.0],
            "flange pointing down",
        );
        // Upper arm vertical: L axis to U axis along link_1 z.
        let u = local("link_4").translation.vector - local("link_3").translation.vector;
        close(u, [0.0, 0.0, 0.614], "upper arm vertical");
    }
    // At ext_axis = 0 the robot faces base -y; r1 is the right arm (on -x when facing -y).
    let r1 = fk.pose(robot.frame("r1_ee").unwrap()).translation.vector;
    let r2 = fk.pose(robot.frame("r2_ee").unwrap()).translation.vector;
    assert!(
        r1.y < -0.5 && r2.y < -0.5,
        "arms reach towards -y: {r1:?} {r2:?}"
    );
    assert!(
        r1.x < 0.0 && r2.x > 0.0,
        "r1 is the right arm: {r1:?} {r2:?}"
    );
}

#[test]
fn reach_to_the_wrist_is_1434_5_mm() {
    // ROBOT-DATA.md: reach to the wrist 150 + 614 + sqrt(640^2 + 200^2) = 1434.5 mm
    // (datasheet 1434 mm). The L-to-B distance is largest when the U joint aligns the
    // forearm with the upper arm; search U on a fine grid with the other joints at zero.
    let robot = common::clopema();
    let mut fk = FkData::new(&robot);
    let (l, b) = (
        robot.frame("r1_link_3").unwrap(),
        robot.frame("r1_link_6").unwrap(),
    );
    let u = robot.joint_index("r1_joint_u").unwrap();
    let (lo, hi) = (robot.lower_limits()[u], robot.upper_limits()[u]);
    let mut q = vec![0.0; robot.dof()];
    let mut best = 0.0f64;
    let n = 300_000;
    for k in 0..=n {
        q[u] = lo + (hi - lo) * k as f64 / n as f64;
        robot.forward_kinematics(&q, &mut fk).unwrap();
        best = best.max((fk.pose(b).translation.vector - fk.pose(l).translation.vector).norm());
    }
    let reach_mm = (0.150 + best) * 1000.0;
    assert!((reach_mm - 1434.5).abs() < 0.05, "reach {reach_mm} mm");
}

#[test]
fn joint_order_limits_and_frames() {
    let robot = common::clopema();
    assert_eq!(robot.dof(), 13);
    let names = robot.joint_names();
    let mut expected = vec!["ext_axis".to_string()];
    for arm in ["r1", "r2"] {
        for j in ["s", "l", "u", "r", "b", "t"] {
            expected.push(format!("{arm}_joint_{j}"));
        }
    }
    assert_eq!(names, expected);
    let lo = robot.lower_limits();
    let hi = robot.upper_limits();
    let v = robot.velocity_limits();
    assert_eq!((lo[0], hi[0], v[0]), (-2.0071, 2.0071, 2.845));
    // The L limit is -1.5708 as written in the URDF (ROBOT-DATA.md), not exactly -pi/2.
    #[allow(clippy::approx_constant)]
    let l_lower = -1.5708;
    assert_eq!((lo[2], hi[2], v[2]), (l_lower, 2.7053, 3.491));
    assert_eq!((lo[12], hi[12], v[12]), (-3.4732, 3.4732, 10.647));
    for f in ["base_link", "r1_ee", "r2_ee", "r1_tip_link", "r2_gripper"] {
        assert!(robot.frame(f).is_ok(), "frame {f}");
    }
}
