//! Bad input is exit 2 with a message naming the key or flag and the allowed range, found
//! before any work (issue 14, root causes 4-6; the garment off the table, root cause 3, is
//! in tests/task_input.rs), and a time limit that holds inside an attempt. Each case here
//! was accepted, hung, overflowed, overran or was blamed on the wrong thing before the
//! checks of src/task/validate.rs, the CLI's parsers and the attempts' deadline.

mod common;

use std::io::Read;
use std::time::{Duration, Instant};

/// Runs fold-plan with `args`, killed after 20 s (a hang, as the unbounded resolution
/// was, fails the test rather than stalling it): (exit code, stderr).
fn run_within(args: &[&str]) -> (Option<i32>, String) {
    let mut child = common::fold_plan()
        .args(args)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("fold-plan runs");
    let start = Instant::now();
    let code = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status.code();
        }
        if start.elapsed() > Duration::from_secs(20) {
            child.kill().unwrap();
            child.wait().unwrap();
            break None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    (code, err)
}

/// The towel problem with `from` replaced by `to`, in a temporary file.
fn towel_with(from: &str, to: &str) -> tempfile::TempPath {
    let text = std::fs::read_to_string("problems/towel.toml").unwrap();
    assert!(text.contains(from), "problems/towel.toml has '{from}'");
    let file = tempfile::Builder::new().suffix(".toml").tempfile().unwrap();
    std::fs::write(file.path(), text.replacen(from, to, 1)).unwrap();
    file.into_temp_path()
}

/// Runs the main job with `args`, asserting exit 2 within 10 s and a message with every
/// needle; returns the message.
fn refused(args: &[&str], needles: &[&str]) -> String {
    let start = Instant::now();
    let (code, err) = run_within(args);
    assert_eq!(code, Some(2), "{args:?} (None: killed after 20 s): {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: '{n}' not in: {err}");
    }
    assert!(
        start.elapsed() < Duration::from_secs(10),
        "{args:?}: refused only after {:?}",
        start.elapsed()
    );
    err
}

#[test]
fn an_unbounded_check_resolution_is_refused_at_once() {
    // At 1e-9 rad the run ignored its 5 s time limit and SIGINT for over a minute.
    let p = towel_with("check_resolution = 0.01 ", "check_resolution = 1e-9 ");
    let err = refused(
        &[
            "--robot",
            "robots/clopema.urdf",
            "--problem",
            p.to_str().unwrap(),
        ],
        &["planner.check_resolution", "1e-9", "[1e-4, 0.05]"],
    );
    assert!(err.len() < 300, "a short message: {err}");
    for (from, to, key) in [
        (
            "tolerance = 1e-6 ",
            "tolerance = 1e-30 ",
            "planner.tolerance",
        ),
        (
            "max_joint_step = 0.05 ",
            "max_joint_step = 5.0 ",
            "planner.max_joint_step",
        ),
        (
            "time_limit = 5.0 ",
            "time_limit = 1e9 ",
            "planner.time_limit",
        ),
    ] {
        let p = towel_with(from, to);
        refused(
            &[
                "--robot",
                "robots/clopema.urdf",
                "--problem",
                p.to_str().unwrap(),
            ],
            &[key],
        );
    }
}

#[test]
fn a_urdf_velocity_that_would_overflow_the_time_stamps_is_refused() {
    // A velocity of 1e-300 was accepted and gave ROS secs of 2^63 - 1 at every point.
    let text = std::fs::read_to_string("robots/clopema.urdf").unwrap();
    let slow = text.replacen("velocity=\"", "velocity=\"1e-300\" was=\"", 1);
    assert_ne!(slow, text);
    let dir = tempfile::tempdir().unwrap();
    let urdf = dir.path().join("slow.urdf");
    std::fs::write(&urdf, slow).unwrap();
    let err = refused(
        &["--robot", urdf.to_str().unwrap(), "--fold", "x_f=0.4"],
        &["slow.urdf", "<limit velocity>", "1e-300", "0.001"],
    );
    assert!(!err.contains("0000000000"), "no 300-digit number: {err}");
}

#[test]
fn weak_inputs_are_refused_with_the_key_and_range() {
    let urdf = "robots/clopema.urdf";
    // Duplicate keys took the last value silently; a yaw of 1000 degrees was accepted.
    refused(
        &["--robot", urdf, "--fold", "x_f=0.4,x_f=0.5"],
        &["--fold", "x_f is given twice"],
    );
    refused(
        &["--robot", urdf, "--fold", "x_f=0.4,yaw=1000"],
        &["yaw=1000", "[-180, 180]"],
    );
    // An eta the model cannot solve blamed the BVP (and was exit 1 in `garment hm`).
    for eta in ["1e-300", "1e300"] {
        refused(
            &["--robot", urdf, "--eta", eta],
            &["--eta", eta, "[1, 1e8]"],
        );
        refused(&["garment", "hm", "--eta", eta], &["--eta", "[1, 1e8]"]);
    }
    let p = towel_with("eta = ", "eta = 1e12 # ");
    refused(
        &["--robot", urdf, "--problem", p.to_str().unwrap()],
        &["garment.eta = 1e12"],
    );
    // A 3-element table size was truncated to its first two.
    let p = towel_with("size = [2.4, 0.9]", "size = [2.4, 0.9, 3.0]");
    refused(
        &["--robot", urdf, "--problem", p.to_str().unwrap()],
        &["invalid length 3", "2 numbers"],
    );
    // --tries 0 was "no result" (exit 1); --seed -1 was clap's "unexpected argument".
    refused(&["task", "--robot", urdf, "--tries", "0"], &["--tries 0"]);
    refused(
        &["--robot", urdf, "--seed", "-1"],
        &["--seed", "expected a whole number"],
    );
    // Truncated XML said "No elements found".
    let text = std::fs::read_to_string(urdf).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let cut = dir.path().join("cut.urdf");
    std::fs::write(&cut, &text[..text.len() / 2]).unwrap();
    refused(
        &["--robot", cut.to_str().unwrap()],
        &["cut.urdf", "truncated"],
    );
    // Extreme values are printed in scientific notation, not as 300 digits.
    let p = towel_with("length = 0.59", "length = 1e300");
    let err = refused(
        &["--robot", urdf, "--problem", p.to_str().unwrap()],
        &["garment.length = 1e300"],
    );
    assert!(!err.contains("0000000000"), "{err}");
}

/// A robot whose every collision check is slow (CloPeMa with 5,000 small boxes on fixed
/// links far from it) keeps `--time-limit`: the limit was looked at only between
/// attempts, so one attempt ran on and a 5 s limit became 15.8 s, and a plan found after
/// the limit was returned. Now every long loop of an attempt stops at the limit.
#[test]
fn the_time_limit_holds_inside_an_attempt() {
    let dir = tempfile::tempdir().unwrap();
    let links: String = (0..5000)
        .map(|i| {
            format!(
                r#"<link name="junk_{i}"><collision><origin xyz="{} {} 0"/><geometry><box size="0.005 0.005 0.005"/></geometry></collision></link><joint name="junk_joint_{i}" type="fixed"><parent link="base_link"/><child link="junk_{i}"/></joint>"#,
                3.0 + 0.01 * (i % 50) as f64,
                3.0 + 0.01 * (i / 50) as f64
            )
        })
        .collect();
    let urdf = std::fs::read_to_string("robots/clopema.urdf").unwrap();
    let urdf = urdf.replacen("</robot>", &format!("{links}</robot>"), 1);
    let path = dir.path().join("boxes.urdf");
    std::fs::write(&path, urdf).unwrap();
    for ext in ["srdf", "joint_limits.yaml"] {
        std::fs::copy(
            format!("robots/clopema.{ext}"),
            dir.path().join(format!("boxes.{ext}")),
        )
        .unwrap();
    }
    let limit = 1.0;
    let (code, out, err) = common::run_fold_plan_within(
        &[
            "--robot",
            path.to_str().unwrap(),
            "--fold",
            "x_f=0.4",
            "--time-limit",
            "1",
        ],
        Duration::from_secs(60),
    );
    // Its planning time, as the summary (a plan) or the failure (none) reports it.
    let seconds = |text: &str, before: &str, after: &str| -> Option<f64> {
        let rest = &text[text.find(before)? + before.len()..];
        rest[..rest.find(after)?].trim().parse().ok()
    };
    let planning = match code {
        0 => seconds(&out, "planning time:", " s"),
        1 => seconds(&err, "(planner atlas-connect,", " s)"),
        _ => panic!("exit {code}: {err}"),
    }
    .unwrap_or_else(|| panic!("no planning time in: {out}{err}"));
    // One shortcut or relaxation sweep may finish after the limit (0.08 s here, where
    // the run stopped at 2.24 s before the fix; an attempt takes ~15 s on this robot).
    assert!(
        planning <= limit + 0.5,
        "planning took {planning} s against --time-limit {limit}: {err}"
    );
    if code == 1 {
        assert!(err.contains("time limit"), "{err}");
    }
}
