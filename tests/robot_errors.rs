//! Bad input to the robot model: each error names the offender and what was expected.

mod common;

use fold_plan::collision::{AllowedPairs, CollisionModel};
use fold_plan::robot::{FkData, Robot};

fn urdf(body: &str) -> String {
    format!("<?xml version=\"1.0\"?><robot name=\"t\">{body}</robot>")
}

fn revolute(name: &str, parent: &str, child: &str) -> String {
    format!(
        "<joint name=\"{name}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"{child}\"/>\
         <axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>"
    )
}

fn err_of(text: &str) -> String {
    Robot::from_urdf_str(text, "test.urdf")
        .unwrap_err()
        .to_string()
}

#[test]
fn missing_file_names_the_path() {
    let e = Robot::from_urdf_file("robots/does-not-exist.urdf")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("robots/does-not-exist.urdf") && e.contains("cannot read"),
        "{e}"
    );
}

#[test]
fn malformed_xml_names_the_file() {
    let e = err_of("<robot name=\"t\"><link name=\"a\"></robot>");
    assert!(
        e.contains("test.urdf") && e.contains("not valid URDF XML"),
        "{e}"
    );
}

#[test]
fn joint_naming_a_missing_link() {
    let e = err_of(&urdf(&format!(
        "<link name=\"a\"/>{}",
        revolute("j1", "a", "ghost")
    )));
    assert!(
        e.contains("'j1'") && e.contains("child link 'ghost'"),
        "{e}"
    );
}

#[test]
fn link_with_two_parents() {
    let e = err_of(&urdf(&format!(
        "<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>{}{}",
        revolute("j1", "a", "c"),
        revolute("j2", "b", "c")
    )));
    assert!(
        e.contains("'c'") && e.contains("two parents") && e.contains("j1") && e.contains("j2"),
        "{e}"
    );
}

#[test]
fn cycle_is_refused() {
    // root r, and b <-> c form a loop detached from it.
    let e = err_of(&urdf(&format!(
        "<link name=\"r\"/><link name=\"b\"/><link name=\"c\"/>{}{}",
        revolute("j1", "b", "c"),
        revolute("j2", "c", "b")
    )));
    assert!(e.contains("cycle"), "{e}");
    // Every link with a parent: no root at all.
    let e = err_of(&urdf(&format!(
        "<link name=\"b\"/><link name=\"c\"/>{}{}",
        revolute("j1", "b", "c"),
        revolute("j2", "c", "b")
    )));
    assert!(e.contains("cycle"), "{e}");
}

#[test]
fn unsupported_joint_types() {
    for kind in ["floating", "planar"] {
        let e = err_of(&urdf(&format!(
            "<link name=\"a\"/><link name=\"b\"/><joint name=\"free\" type=\"{kind}\"><parent link=\"a\"/><child link=\"b\"/></joint>"
        )));
        assert!(
            e.contains("'free'") && e.contains(kind) && e.contains("expected revolute"),
            "{e}"
        );
    }
    // A mimic joint is followed (tests/robot_description.rs), but a mimic of a mimic is
    // refused with both names.
    let e = err_of(&urdf(&format!(
        "<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/><link name=\"d\"/>{}\
         <joint name=\"m\" type=\"revolute\"><parent link=\"b\"/><child link=\"c\"/><mimic joint=\"j1\"/>\
         <limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>\
         <joint name=\"mm\" type=\"revolute\"><parent link=\"c\"/><child link=\"d\"/><mimic joint=\"m\"/>\
         <limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>",
        revolute("j1", "a", "b")
    )));
    assert!(
        e.contains("'mm'") && e.contains("'m'") && e.contains("itself a mimic joint"),
        "{e}"
    );
}

#[test]
fn revolute_without_limits_is_refused() {
    let e = err_of(&urdf(
        "<link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint>",
    ));
    assert!(e.contains("'j'") && e.contains("lower < upper"), "{e}");
}

#[test]
fn prismatic_and_continuous_joints_work() {
    let text = urdf(
        "<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\
         <joint name=\"p\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 2\"/>\
         <limit lower=\"0\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>\
         <joint name=\"c\" type=\"continuous\"><parent link=\"b\"/><child link=\"c\"/><origin xyz=\"1 0 0\"/><axis xyz=\"0 0 1\"/></joint>",
    );
    let robot = Robot::from_urdf_str(&text, "t").unwrap();
    assert_eq!(robot.dof(), 2);
    let pose = robot
        .frame_pose(
            &[0.5, std::f64::consts::FRAC_PI_2],
            robot.frame("c").unwrap(),
        )
        .unwrap();
    assert!((pose.translation.vector - nalgebra::Vector3::new(1.0, 0.0, 0.5)).norm() < 1e-12);
    assert!(robot.upper_limits()[1].is_infinite());
}

#[test]
fn unknown_frame_lists_the_known_ones() {
    let robot = common::clopema();
    let e = robot.frame("r3_ee").unwrap_err().to_string();
    assert!(e.contains("'r3_ee'") && e.contains("r1_ee"), "{e}");
}

#[test]
fn wrong_joint_count_and_nan_values() {
    let robot = common::clopema();
    let mut fk = FkData::new(&robot);
    let e = robot
        .forward_kinematics(&[0.0; 12], &mut fk)
        .unwrap_err()
        .to_string();
    assert!(e.contains("expected 13") && e.contains("got 12"), "{e}");
    let mut q = vec![0.0; 13];
    q[4] = f64::NAN;
    let e = robot.check_configuration(&q).unwrap_err().to_string();
    assert!(
        e.contains("r1_joint_r") && e.contains("not a finite number"),
        "{e}"
    );
    q[4] = 9.0;
    let e = robot.check_configuration(&q).unwrap_err().to_string();
    assert!(
        e.contains("r1_joint_r") && e.contains("outside its limits"),
        "{e}"
    );
}

#[test]
fn a_mesh_that_cannot_be_read_names_link_and_uri() {
    let text = urdf(
        "<link name=\"a\"><collision><geometry><mesh filename=\"package://x/arm.stl\"/></geometry></collision></link>",
    );
    let e = err_of(&text);
    assert!(
        e.contains("'a'") && e.contains("package://x/arm.stl") && e.contains("not found"),
        "{e}"
    );
    // A file of another format is refused by its extension.
    let dir = std::env::temp_dir().join(format!("fold-plan-ply-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("arm.ply"), "ply\n").unwrap();
    let text = urdf(
        "<link name=\"a\"><collision><geometry><mesh filename=\"arm.ply\"/></geometry></collision></link>",
    );
    let e = Robot::from_urdf_str_with(
        &text,
        "t",
        Some(&dir),
        &fold_plan::robot::PackagePaths::only(vec![]),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("arm.ply") && e.contains("expected .stl, .dae or .obj"),
        "{e}"
    );
    let _ = CollisionModel::new(
        &Robot::from_urdf_str(&urdf("<link name=\"a\"/>"), "t").unwrap(),
        &AllowedPairs::none(),
        vec![],
    )
    .unwrap();
}

#[test]
fn non_positive_box_size_is_refused() {
    let text = urdf(
        "<link name=\"a\"><collision><geometry><box size=\"1 0 1\"/></geometry></collision></link>",
    );
    let e = err_of(&text);
    assert!(e.contains("'a'") && e.contains("box size y"), "{e}");
}
