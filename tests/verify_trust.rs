//! `fold-plan verify` trusts nothing a plan file says about how strictly to check it
//! (issue 14, root cause 2): its thresholds come from the problem file given with
//! `--problem` or from the crate's default problem, never from the plan's embedded
//! `problem.planner`; a plan that asks for looser thresholds is refused; `robot_joints`
//! and `coordinates` must name the robot's joints and the task's coordinates in order; and
//! `--resolution` is bounded so that a check cannot run for hours. Each test runs the
//! built binary on a copy of the denim strip's plan (tests/common, seed 3) edited as a
//! careless or hostile writer might.

use std::time::{Duration, Instant};

use serde_json::{json, Value};

mod common;

use common::{denim_plan, run_fold_plan, run_fold_plan_within, tmp, write_json};

/// `fold-plan verify` of `doc` (written to a file called `name`) on CloPeMa, with `extra`
/// arguments: (exit code, stdout, stderr).
fn verify(name: &str, doc: &Value, extra: &[&str]) -> (i32, String, String) {
    let p = tmp(name);
    write_json(&p, doc);
    let args = [
        &[
            "verify",
            p.to_str().unwrap(),
            "--robot",
            "robots/clopema.urdf",
        ][..],
        extra,
    ]
    .concat();
    run_fold_plan(&args)
}

/// Largest change of any of the 13 robot joints between two states, rad.
fn jump(a: &Value, b: &Value) -> f64 {
    (0..13)
        .map(|j| (a["x"][j].as_f64().unwrap() - b["x"][j].as_f64().unwrap()).abs())
        .fold(0.0, f64::max)
}

/// The plan with every other interior state of its open-chain steps (approach, release)
/// deleted, again and again, until some joint moves more than 0.05 rad (the default
/// `max_joint_step`) between consecutive states. The open-chain steps have no closure to
/// break along the longer segments, so on the denim plan nothing but the joint step is
/// violated (two rounds: 0.077 rad), which a file that also declares max_joint_step = 10
/// hid from verify before issue 14.
fn thinned(v: &Value) -> Value {
    let mut doc = v.clone();
    for _round in 0..4 {
        let states = doc["states"].as_array().unwrap().clone();
        let n = states.len();
        let kept: Vec<Value> = states
            .iter()
            .enumerate()
            .filter(|&(i, s)| {
                let open = s["step"] == "approach" || s["step"] == "release";
                let first = i == 0 || states[i - 1]["step"] != s["step"];
                let last = i + 1 == n || states[i + 1]["step"] != s["step"];
                !open || first || last || i % 2 == 0
            })
            .map(|(_, s)| s.clone())
            .collect();
        let worst = kept
            .windows(2)
            .map(|w| jump(&w[0], &w[1]))
            .fold(0.0, f64::max);
        doc["states"] = Value::Array(kept);
        if worst > 0.05 {
            return doc;
        }
    }
    panic!("four rounds of thinning left every joint step within 0.05 rad");
}

/// (a) Half the states gone and max_joint_step = 10 declared: exit 2, because the file's
/// thresholds are compared with the owned ones before any state is read; the same states
/// with the key left alone exit 1 for the joint step, so the deletion itself is caught
/// by the owned 0.05 rad too.
#[test]
fn deleted_states_with_a_declared_joint_step_of_10_are_not_valid() {
    let (_, v) = denim_plan();
    let mut doc = thinned(v);
    assert!(doc["states"].as_array().unwrap().len() < v["states"].as_array().unwrap().len());
    doc["problem"]["planner"]["max_joint_step"] = json!(10.0);
    let (code, out, err) = verify("thinned-10.json", &doc, &[]);
    assert_eq!(code, 2, "the looser key is bad input: {out}\n{err}");
    assert!(
        err.contains("problem.planner.max_joint_step = 10")
            && err.contains("looser")
            && err.contains("0.05 rad"),
        "names the key, the file's value and the value used: {err}"
    );
    assert!(err.contains("thinned-10.json"), "names the file: {err}");
    doc["problem"]["planner"]["max_joint_step"] = v["problem"]["planner"]["max_joint_step"].clone();
    let (code, out, err) = verify("thinned.json", &doc, &[]);
    assert_eq!(code, 1, "{out}\n{err}");
    assert!(
        out.contains("INVALID") && out.contains("joint step"),
        "{out}"
    );
}

/// (b) A closure tolerance of 1.0 declared in the plan: refused, naming the key and the
/// 1e-6 verify checks against. With --problem the owned value is that file's.
#[test]
fn a_declared_tolerance_of_1_is_refused() {
    let (_, v) = denim_plan();
    let mut doc = v.clone();
    doc["problem"]["planner"]["tolerance"] = json!(1.0);
    for extra in [&[][..], &["--problem", "problems/denim-strip.toml"][..]] {
        let (code, out, err) = verify("tolerance-1.json", &doc, extra);
        assert_eq!(code, 2, "{extra:?}: {out}\n{err}");
        assert!(
            err.contains("problem.planner.tolerance = 1 ")
                && err.contains("looser")
                && err.contains("1e-6"),
            "{extra:?}: {err}"
        );
    }
    // A looser check resolution is refused the same way.
    let mut doc = v.clone();
    doc["problem"]["planner"]["check_resolution"] = json!(0.5);
    let (code, _, err) = verify("resolution-0.5.json", &doc, &[]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("problem.planner.check_resolution = 0.5") && err.contains("0.01 rad"),
        "{err}"
    );
}

/// (b2) A planner key verify does not check by, made invalid (time_limit = 0; found by
/// `fuzz_inputs::cli_verify_refuses_mutated_plans`): the plan's record of its problem is
/// no problem, so the file is bad input (exit 2) naming the file and the key, with or
/// without --problem, where it was judged valid before.
#[test]
fn an_invalid_planner_key_the_check_does_not_use_is_refused() {
    let (_, v) = denim_plan();
    let mut doc = v.clone();
    doc["problem"]["planner"]["time_limit"] = json!(0.0);
    for extra in [&[][..], &["--problem", "problems/denim-strip.toml"][..]] {
        let (code, out, err) = verify("time-limit-0.json", &doc, extra);
        assert_eq!(code, 2, "{extra:?}: {out}\n{err}");
        assert!(
            err.contains("time-limit-0.json") && err.contains("planner.time_limit"),
            "{extra:?}: names the file and the key: {err}"
        );
    }
}

/// (c) Two robot joints swapped in `robot_joints` (the states untouched): a consumer that
/// maps values by name would drive r1_joint_u with r1_joint_r's values. Exit 2 naming both.
#[test]
fn swapped_robot_joints_are_refused_naming_both() {
    let (_, v) = denim_plan();
    assert_eq!(v["robot_joints"][3], "r1_joint_u");
    assert_eq!(v["robot_joints"][4], "r1_joint_r");
    let mut doc = v.clone();
    doc["robot_joints"][3] = json!("r1_joint_r");
    doc["robot_joints"][4] = json!("r1_joint_u");
    let (code, out, err) = verify("swapped.json", &doc, &[]);
    assert_eq!(code, 2, "{out}\n{err}");
    assert!(
        err.contains("robot_joints[3]")
            && err.contains("'r1_joint_r'")
            && err.contains("'r1_joint_u'"),
        "{err}"
    );
    // The same swap in `coordinates` is bad input too (it was a violation, exit 1).
    let mut doc = v.clone();
    doc["coordinates"][3] = json!("r1_joint_r");
    doc["coordinates"][4] = json!("r1_joint_u");
    let (code, _, err) = verify("swapped-coordinates.json", &doc, &[]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("coordinates[3]")
            && err.contains("'r1_joint_r'")
            && err.contains("'r1_joint_u'"),
        "{err}"
    );
}

/// (d) A joint name the robot does not have: exit 2 naming it (and the one it replaced,
/// which is then missing).
#[test]
fn an_unknown_joint_name_is_refused() {
    let (_, v) = denim_plan();
    let mut doc = v.clone();
    doc["robot_joints"][0] = json!("torso_joint");
    let (code, out, err) = verify("unknown.json", &doc, &[]);
    assert_eq!(code, 2, "{out}\n{err}");
    assert!(
        err.contains("robot_joints") && err.contains("'torso_joint'") && err.contains("'ext_axis'"),
        "{err}"
    );
    // One name too few.
    let mut doc = v.clone();
    doc["robot_joints"].as_array_mut().unwrap().pop();
    let (code, _, err) = verify("short.json", &doc, &[]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("robot_joints") && err.contains("'r2_joint_t'"),
        "{err}"
    );
}

/// (e) The untouched plan verifies, and the limits printed are the owned ones: the plan's
/// embedded thresholds are made *tighter* (accepted), and the printed values are still the
/// default problem's, not the file's.
#[test]
fn an_untouched_plan_verifies_against_the_owned_limits() {
    let (path, v) = denim_plan();
    let (code, out, err) = run_fold_plan(&[
        "verify",
        path.to_str().unwrap(),
        "--robot",
        "robots/clopema.urdf",
    ]);
    assert_eq!(code, 0, "{out}\n{err}");
    let limits: Vec<&str> = out.lines().filter(|l| l.starts_with("limits")).collect();
    assert_eq!(limits.len(), 1, "one line of limits: {out}");
    for needle in [
        "problems/towel.toml",
        "1e-6",
        "1e-3",
        "0.005 rad",
        "0.05 rad",
    ] {
        assert!(limits[0].contains(needle), "{needle}: {}", limits[0]);
    }
    let mut doc = v.clone();
    doc["problem"]["planner"]["tolerance"] = json!(1e-7);
    doc["problem"]["planner"]["max_joint_step"] = json!(0.04);
    doc["problem"]["planner"]["check_resolution"] = json!(0.008);
    let (code, out, err) = verify("tighter.json", &doc, &[]);
    assert_eq!(code, 0, "{out}\n{err}");
    assert!(
        out.lines()
            .any(|l| l.starts_with("limits") && l.contains("0.05 rad")),
        "{out}"
    );
    let (code, out, err) = verify("tighter.json", &doc, &["--json"]);
    assert_eq!(code, 0, "{out}\n{err}");
    let report: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(report["valid"], true);
    assert_eq!(report["options"]["tolerance"], 1e-6);
    assert_eq!(report["options"]["max_joint_step"], 0.05);
    assert_eq!(report["options"]["resolution"], 0.005);
    assert_eq!(report["options"]["segment_tolerance"], 1e-3);
    assert!(
        report["limits_source"]
            .as_str()
            .unwrap()
            .contains("problems/towel.toml"),
        "{out}"
    );
    // With --problem, that file is the source (the denim strip as planned: its circular
    // path, since --problem gives the geometry too).
    let text = std::fs::read_to_string("problems/denim-strip.toml").unwrap();
    let circular = text.replace("path = \"physics\"", "path = \"circular\"");
    assert_ne!(text, circular, "the shipped denim strip has a physics path");
    let problem = tmp("denim-circular.toml");
    std::fs::write(&problem, circular).unwrap();
    let problem = problem.to_str().unwrap();
    let (code, out, err) = verify("tighter.json", &doc, &["--problem", problem]);
    assert_eq!(code, 0, "{out}\n{err}");
    assert!(
        out.lines()
            .any(|l| l.starts_with("limits") && l.contains(problem)),
        "{out}"
    );
}

/// (f) `--resolution 1e-12` ran past 60 s before issue 14; it is refused at once, naming
/// the flag and the allowed range. A resolution coarser than verify's own is refused too,
/// and one inside the range is used.
#[test]
fn resolution_out_of_range_is_refused_quickly() {
    let (path, _) = denim_plan();
    let p = path.to_str().unwrap();
    let started = Instant::now();
    let (code, out, err) = run_fold_plan_within(
        &[
            "verify",
            p,
            "--robot",
            "robots/clopema.urdf",
            "--resolution",
            "1e-12",
        ],
        Duration::from_secs(20),
    );
    assert_eq!(code, 2, "{out}\n{err}");
    assert!(
        started.elapsed() < Duration::from_secs(5),
        "{:?}",
        started.elapsed()
    );
    assert!(
        err.contains("--resolution 1e-12") && err.contains("1e-4") && err.contains("0.005"),
        "{err}"
    );
    for r in ["0.02", "0", "-1", "NaN", "inf"] {
        let flag = format!("--resolution={r}");
        let (code, _, err) = run_fold_plan_within(
            &["verify", p, "--robot", "robots/clopema.urdf", &flag],
            Duration::from_secs(20),
        );
        assert_eq!(code, 2, "{r}: {err}");
        assert!(err.contains("--resolution"), "{r}: {err}");
    }
    let (code, out, err) = run_fold_plan_within(
        &[
            "verify",
            p,
            "--robot",
            "robots/clopema.urdf",
            "--resolution",
            "0.001",
        ],
        Duration::from_secs(20),
    );
    assert_eq!(code, 0, "{out}\n{err}");
    assert!(
        out.lines()
            .any(|l| l.starts_with("limits") && l.contains("every 1e-3 rad")),
        "{out}"
    );
}

/// Verify checks the states and the segments in chunks on several threads and merges
/// their reports: the violations of a plan nudged at states spread over many chunks must
/// come back in the order of the states, each where it was made, and the report must be
/// the same on one thread as on three.
#[test]
fn violations_over_many_chunks_come_back_in_order_on_any_number_of_threads() {
    let (_, v) = denim_plan();
    let mut doc = v.clone();
    let states = doc["states"].as_array().unwrap().len();
    let fold: Vec<usize> = (0..states)
        .filter(|&i| doc["states"][i]["step"] == "fold")
        .collect();
    // Every fifth fold state (a joint nudged by 0.02 rad: a closure error of about 1 cm,
    // and segment errors on both sides).
    let nudged: Vec<usize> = fold.iter().copied().step_by(5).collect();
    assert!(nudged.len() >= 8, "{} fold states", fold.len());
    for &i in &nudged {
        let x = doc["states"][i]["x"][3].as_f64().unwrap();
        doc["states"][i]["x"][3] = json!(x + 0.02);
    }
    let reports: Vec<Value> = ["1", "3"]
        .iter()
        .map(|threads| {
            let p = tmp(&format!("nudged-{threads}.json"));
            write_json(&p, &doc);
            let out = common::fold_plan()
                .env("RAYON_NUM_THREADS", threads)
                .args([
                    "verify",
                    p.to_str().unwrap(),
                    "--robot",
                    "robots/clopema.urdf",
                    "--json",
                ])
                .output()
                .expect("fold-plan runs");
            assert_eq!(out.status.code(), Some(1), "{threads} thread(s)");
            serde_json::from_slice(&out.stdout).expect("a JSON report")
        })
        .collect();
    assert!(reports[0] == reports[1], "the reports differ");
    let violations = reports[0]["violations"].as_array().unwrap();
    let closure: Vec<usize> = violations
        .iter()
        .filter(|x| x["what"] == "closure")
        .map(|x| x["state"].as_u64().unwrap() as usize)
        .collect();
    assert_eq!(
        closure, nudged,
        "closure violations where the states were nudged"
    );
    // The state checks come first (step by step), then the segments, each in order.
    let segments: Vec<usize> = violations
        .iter()
        .filter(|x| x["what"] == "segment closure")
        .map(|x| x["state"].as_u64().unwrap() as usize)
        .collect();
    assert!(segments.windows(2).all(|w| w[0] < w[1]), "{segments:?}");
    assert!(segments
        .iter()
        .all(|s| nudged.contains(s) || nudged.contains(&(s + 1))));
}
