//! The `fold-plan robot` command as a user runs it: output, JSON shape, exit codes.

use std::process::Command;

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_fold-plan"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(args)
        .output()
        .expect("binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn summary_json_lists_thirteen_joints_in_plan_order() {
    let (code, out, err) = run(&["robot", "--robot", "robots/clopema.urdf", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["dof"], 13);
    let joints = v["joints"].as_array().unwrap();
    assert_eq!(joints.len(), 13);
    assert_eq!(joints[0]["name"], "ext_axis");
    assert_eq!(joints[7]["name"], "r2_joint_s");
    assert_eq!(joints[0]["upper"], 2.0071);
    assert_eq!(joints[12]["velocity"], 10.647);
    // robots/clopema.joint_limits.yaml is read beside the URDF.
    assert_eq!(joints[12]["acceleration"], 5.0);
    assert!(joints[12]["jerk"].is_null());
    let frames: Vec<&str> = v["frames"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap())
        .collect();
    assert!(frames.contains(&"r1_ee") && frames.contains(&"r2_ee"));
}

#[test]
fn pose_json_at_zero_is_free_and_matches_robot_data() {
    let zeros = vec!["0"; 13].join(",");
    let (code, out, err) = run(&[
        "robot",
        "--robot",
        "robots/clopema.urdf",
        "--joints",
        &zeros,
        "--frame",
        "r1_tip_link",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["frame"], "r1_tip_link");
    assert_eq!(v["collision"]["colliding"], false);
    let p: Vec<f64> = v["position"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let q: Vec<f64> = v["quaternion"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(p.len(), 3);
    assert!((q.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-12);
    // The flange is 1.064 m above link_1 (ROBOT-DATA.md) and link_1 sits 0.67 m up, tilted
    // 15 degrees: the flange is roughly 1.7 m above the floor.
    assert!(p[2] > 1.6 && p[2] < 1.8, "{p:?}");
    assert_eq!(v["rpy"].as_array().unwrap().len(), 3);
}

#[test]
fn colliding_pose_names_the_pair() {
    let q = "0,-0.7,1.3,-1.0,-0.6,-0.7,1.0,1.4,-0.4,0.5,-0.1,0.4,0.4";
    let (code, out, _) = run(&[
        "robot",
        "--robot",
        "robots/clopema.urdf",
        "--joints",
        q,
        "--json",
    ]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["collision"]["colliding"], true);
    assert_eq!(
        v["collision"]["pairs"][0],
        serde_json::json!(["r750_base", "r1_link_5"])
    );
    // Text output says the same.
    let (code, out, _) = run(&["robot", "--robot", "robots/clopema.urdf", "--joints", q]);
    assert_eq!(code, 0);
    assert!(out.contains("r750_base <-> r1_link_5"), "{out}");
}

#[test]
fn bad_input_exits_2_with_the_offender_named() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["robot", "--robot", "robots/missing.urdf"],
            "robots/missing.urdf",
        ),
        (
            &[
                "robot",
                "--robot",
                "robots/clopema.urdf",
                "--joints",
                "0,0,0",
            ],
            "expected 13",
        ),
        (
            &[
                "robot",
                "--robot",
                "robots/clopema.urdf",
                "--joints",
                "0,0,0,0,0,0,0,0,0,0,0,0,x",
            ],
            "'x'",
        ),
        (
            &[
                "robot",
                "--robot",
                "robots/clopema.urdf",
                "--joints",
                "0,0,0,0,0,0,0,0,0,0,0,0,NaN",
            ],
            "r2_joint_t",
        ),
        (
            &[
                "robot",
                "--robot",
                "robots/clopema.urdf",
                "--joints",
                "0,0,0,0,0,0,0,0,0,0,0,0,0",
                "--frame",
                "r3_ee",
            ],
            "'r3_ee'",
        ),
        (
            &[
                "robot",
                "--robot",
                "robots/clopema.urdf",
                "--joints",
                "9,0,0,0,0,0,0,0,0,0,0,0,0",
            ],
            "ext_axis",
        ),
        (&["robot", "--robot", "Cargo.toml"], "not valid URDF"),
    ];
    for (args, needle) in cases {
        let (code, out, err) = run(args);
        assert_eq!(code, 2, "{args:?}: {out} {err}");
        assert!(
            err.contains(needle),
            "{args:?}: stderr {err:?} lacks {needle:?}"
        );
        assert!(!err.contains("panicked"), "{err}");
    }
}

/// A joint_limits.yaml that names a joint the robot lacks, or that does not exist, is bad
/// input (exit 2) naming the file; a file that lowers a velocity is taken.
#[test]
fn joint_limits_files_are_checked_and_applied() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.yaml");
    std::fs::write(
        &bad,
        "joint_limits:\n  elbow:\n    has_velocity_limits: false\n",
    )
    .unwrap();
    let bad = bad.to_str().unwrap();
    let (code, _, err) = run(&[
        "robot",
        "--robot",
        "robots/clopema.urdf",
        "--joint-limits",
        bad,
        "--json",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("bad.yaml") && err.contains("'elbow'"), "{err}");
    let (code, _, err) = run(&[
        "robot",
        "--robot",
        "robots/clopema.urdf",
        "--joint-limits",
        "/nonexistent/x.yaml",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("/nonexistent/x.yaml"), "{err}");
    let slow = dir.path().join("slow.yaml");
    std::fs::write(
        &slow,
        "joint_limits:\n  r2_joint_t:\n    has_velocity_limits: true\n    max_velocity: 1.5\n",
    )
    .unwrap();
    let (code, out, err) = run(&[
        "robot",
        "--robot",
        "robots/clopema.urdf",
        "--joint-limits",
        slow.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["joints"][12]["velocity"], 1.5);
    assert!(
        v["joints"][12]["acceleration"].is_null(),
        "the given file replaces the default one"
    );
}

/// A reader that leaves early (`fold-plan robot ... | head -1`) closes the pipe: the
/// output stops without a panic and the exit code is the command's (0). Against a full
/// disk the output is an I/O error: one line on standard error and exit 2.
#[test]
fn closed_or_full_standard_output_does_not_panic() {
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_fold-plan"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["robot", "--robot", "robots/clopema.urdf"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("binary runs");
    // The read end closed before the command writes a line.
    drop(child.stdout.take());
    let out = child.wait_with_output().expect("the command ends");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(err.is_empty(), "a closed pipe is not reported: {err}");
    if std::path::Path::new("/dev/full").exists() {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .expect("/dev/full opens");
        let out = Command::new(env!("CARGO_BIN_EXE_fold-plan"))
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .args(["robot", "--robot", "robots/clopema.urdf"])
            .stdout(full)
            .output()
            .expect("binary runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{err}");
        assert!(!err.contains("panicked"), "{err}");
        assert!(err.contains("cannot write to standard output"), "{err}");
    }
}
