//! The main job and `fold-plan verify` as a user runs them: a verified plan on the denim
//! strip, reproducibility, failure paths, tampered plans.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Duration;

mod common;

fn bin() -> Command {
    common::fold_plan()
}

fn run(args: &[&str]) -> (i32, String, String) {
    common::run_fold_plan(args)
}

use common::{denim_plan, tmp, write_json, DENIM};

#[test]
fn plan_file_has_the_documented_fields() {
    let (_, v) = denim_plan();
    assert_eq!(v["schema"], "fold-plan/plan");
    assert_eq!(v["version"], 2);
    assert_eq!(v["seed"], 3);
    assert_eq!(v["problem"]["name"], "denim-strip");
    assert_eq!(v["coordinates"].as_array().unwrap().len(), 17);
    assert_eq!(v["robot_joints"].as_array().unwrap().len(), 13);
    let states = v["states"].as_array().unwrap();
    assert!(states.len() > 20);
    assert_eq!(states[0]["step"], "approach");
    assert_eq!(states.last().unwrap()["step"], "release");
    assert!(v["planner"]["planning_seconds"].as_f64().unwrap() > 0.0);
    assert_eq!(v["verify"]["valid"], true);
}

#[test]
fn verify_passes_the_plan_and_fails_tampered_copies() {
    let (path, v) = denim_plan();
    let (code, out, err) = run(&[
        "verify",
        path.to_str().unwrap(),
        "--robot",
        "robots/clopema.urdf",
    ]);
    assert_eq!(code, 0, "{out} {err}");
    assert!(out.contains("valid"), "{out}");
    let states = v["states"].as_array().unwrap();
    let fold: Vec<usize> = (0..states.len())
        .filter(|&i| states[i]["step"] == "fold")
        .collect();
    let mid = fold[fold.len() / 2];
    // 1. One joint nudged by 0.05 rad mid-fold.
    let mut a = v.clone();
    let x = a["states"][mid]["x"][3].as_f64().unwrap();
    a["states"][mid]["x"][3] = serde_json::json!(x + 0.05);
    // 2. Fold states deleted after mid until a joint moves more than the joint step (0.05
    // rad) to the next one left.
    let mut b = v.clone();
    let jump = |a: &serde_json::Value, b: &serde_json::Value| -> f64 {
        (0..13)
            .map(|j| (a["x"][j].as_f64().unwrap() - b["x"][j].as_f64().unwrap()).abs())
            .fold(0.0, f64::max)
    };
    while jump(&b["states"][mid], &b["states"][mid + 1]) <= 0.06 {
        b["states"].as_array_mut().unwrap().remove(mid + 1);
    }
    // 3. The azimuth changed mid-fold (coordinate 13 is r1_azimuth).
    assert_eq!(v["coordinates"][13], "r1_azimuth");
    let mut c = v.clone();
    for &i in fold.iter().filter(|&&i| i >= mid) {
        let az = c["states"][i]["x"][13].as_f64().unwrap();
        c["states"][i]["x"][13] = serde_json::json!(az + 0.05);
    }
    // 4. The plan run 30 % faster: every time stamp scaled by 0.7 (accelerations 2 times
    // the timing's).
    let mut d = v.clone();
    for s in d["states"].as_array_mut().unwrap() {
        let t = s["t"].as_f64().unwrap();
        s["t"] = serde_json::json!(0.7 * t);
    }
    for (name, doc, needle) in [
        ("nudged", a, "closure"),
        ("deleted", b, "joint step"),
        ("azimuth", c, "lock"),
        ("faster", d, "acceleration"),
    ] {
        let p = tmp(&format!("tampered-{name}.json"));
        write_json(&p, &doc);
        let (code, out, _) = run(&[
            "verify",
            p.to_str().unwrap(),
            "--robot",
            "robots/clopema.urdf",
        ]);
        assert_eq!(code, 1, "{name}: {out}");
        assert!(
            out.contains("INVALID") && out.contains(needle),
            "{name}: {out}"
        );
    }
}

#[test]
fn same_seed_gives_the_same_plan_file_apart_from_timing() {
    let (_, first) = denim_plan();
    let out = tmp("denim-again.json");
    let (code, _, err) = run(&[
        &DENIM[..],
        &["--seed", "3", "--out", out.to_str().unwrap(), "--quiet"],
    ]
    .concat());
    assert_eq!(code, 0, "{err}");
    let second: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(without_timing(first.clone()), without_timing(second));
}

/// The plan file with its timing figures zeroed.
fn without_timing(mut v: serde_json::Value) -> String {
    for timing in [
        "planning_seconds",
        "sampling_seconds",
        "verify_seconds",
        "timing_seconds",
    ] {
        v["planner"][timing] = serde_json::json!(0);
    }
    for timing in ["seconds", "verify_seconds"] {
        v["timing"][timing] = serde_json::json!(0);
    }
    serde_json::to_string(&v).unwrap()
}

/// The main job's plan file for the towel at x_f = 0.4, `seed`, on `threads` threads.
fn towel_plan(seed: &str, threads: &str) -> serde_json::Value {
    let out = tmp(&format!("towel-seed-{seed}-threads-{threads}.json"));
    let status = bin()
        .env("RAYON_NUM_THREADS", threads)
        .args([
            "--robot",
            "robots/clopema.urdf",
            "--fold",
            "x_f=0.4",
            "--seed",
            seed,
            "--time-limit",
            "60",
            "--quiet",
            "--out",
            out.to_str().unwrap(),
        ])
        .status()
        .expect("fold-plan runs");
    assert!(
        status.success(),
        "seed {seed}, {threads} thread(s): {status}"
    );
    serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap()
}

/// The search works on several threads (end samples projected in parallel, an attempt's
/// release and the next backward attempt's release and fold followed while one follows
/// its fold, the two halves of an attempt side by side): the plan must be the same on one
/// thread as on three. Towel seed 3: its first backward attempt fails in its release and
/// its second while flattening the elevations, so the attempt that succeeds is one
/// followed ahead, and the failures recorded come from both threads. Seed 1 plans at its
/// first end, whose fold is followed with the other thread helping: each increment
/// checked beside the next one, which is dropped where the check refuses (its fold
/// refuses dozens of increments), and the self-motion's gradients side by side.
#[test]
fn the_plan_does_not_depend_on_the_number_of_threads() {
    for (seed, tried) in [("3", 3), ("1", 1)] {
        let plans: Vec<serde_json::Value> = ["1", "2", "3"]
            .iter()
            .map(|threads| towel_plan(seed, threads))
            .collect();
        assert_eq!(plans[0]["planner"]["starts_tried"], tried, "seed {seed}");
        let first = without_timing(plans[0].clone());
        for (plan, threads) in plans[1..].iter().zip(["2", "3"]) {
            assert!(
                first == without_timing(plan.clone()),
                "seed {seed}: the plans on 1 and {threads} threads differ"
            );
        }
    }
}

/// A backward attempt's release needs only its end, so it comes first: where it fails,
/// the attempt is dropped for it, and the fold followed from the same end on the other
/// thread meanwhile is stopped. Towel seed 27: the releases of its first three ends fail
/// (their folds, followed to the end, ran the arms into each other near p = 0.04, which
/// is what was recorded before); the reasons are the same on one thread as on three.
#[test]
fn an_attempt_whose_release_fails_is_dropped_for_its_release() {
    let dropped: Vec<Vec<String>> = ["1", "3"]
        .iter()
        .map(|threads| {
            let plan = towel_plan("27", threads);
            let list = plan["planner"]["dropped"].as_array().unwrap();
            list.iter()
                .map(|d| d.as_str().unwrap().to_string())
                .collect()
        })
        .collect();
    assert_eq!(
        dropped[0], dropped[1],
        "the reasons differ with the threads"
    );
    assert_eq!(dropped[0].len(), 3, "{:?}", dropped[0]);
    for why in &dropped[0] {
        assert!(why.starts_with("release stopped"), "{why}");
    }
}

#[test]
fn ros_and_csv_formats() {
    let ros = tmp("denim-ros.json");
    let (code, _, err) = run(&[
        &DENIM[..],
        &[
            "--seed",
            "3",
            "--format",
            "ros",
            "--out",
            ros.to_str().unwrap(),
            "--quiet",
        ],
    ]
    .concat());
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&ros).unwrap()).unwrap();
    assert_eq!(v["joint_names"].as_array().unwrap().len(), 13);
    let p = &v["points"][5];
    assert_eq!(p["positions"].as_array().unwrap().len(), 13);
    assert_eq!(p["velocities"].as_array().unwrap().len(), 13);
    assert!(p["time_from_start"]["secs"].is_i64() && p["time_from_start"]["nsecs"].is_i64());
    let csv = tmp("denim.csv");
    let (code, _, _) = run(&[
        &DENIM[..],
        &[
            "--seed",
            "3",
            "--format",
            "csv",
            "--out",
            csv.to_str().unwrap(),
            "--quiet",
        ],
    ]
    .concat());
    assert_eq!(code, 0);
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(
        text.starts_with("step,t,ext_axis,r1_joint_s"),
        "{}",
        &text[..60]
    );
}

#[test]
fn out_of_reach_exits_1_with_the_reason() {
    // The denim strip on a table 8 m long, so that at x_f = 3 m it still lies on it.
    let long = common::on_long_table(
        &std::fs::read_to_string("problems/denim-strip.toml").unwrap(),
        "denim-long.toml",
    );
    let (code, out, err) = run(&[
        "--robot",
        "robots/clopema.urdf",
        "--problem",
        long.to_str().unwrap(),
        "--path",
        "circular",
        "--fold",
        "x_f=3.0",
    ]);
    assert_eq!(code, 1, "{out}");
    assert!(
        err.contains("no plan") && err.contains("out of reach"),
        "{err}"
    );
    assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
}

#[test]
fn malformed_fold_exits_2_naming_the_key_or_value() {
    for (arg, needle) in [("x_f=0.4,depth=1", "'depth'"), ("x_f=near", "'near'")] {
        let (code, _, err) = run(&["--robot", "robots/clopema.urdf", "--fold", arg]);
        assert_eq!(code, 2, "{err}");
        assert!(err.contains(needle), "{err}");
    }
}

#[test]
fn unwritable_out_leaves_no_file() {
    let out = Path::new("/nonexistent-fold-plan-dir/plan.json");
    let (code, _, err) = run(&[&DENIM[..], &["--out", out.to_str().unwrap()]].concat());
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("does not exist"),
        "refused before planning: {err}"
    );
    assert!(!out.exists());
    // A directory given as --out is refused before planning.
    let (code, _, err) = run(&[
        &DENIM[..],
        &["--out", std::env::temp_dir().to_str().unwrap()],
    ]
    .concat());
    assert_eq!(code, 2, "{err}");
}

#[test]
fn sigint_during_planning_exits_promptly_without_a_file() {
    // Without relaxations the towel at x_f = 0.2 has no valid start: the planner keeps
    // sampling for its whole time limit.
    let out = tmp("interrupted.json");
    let mut child = bin()
        .args([
            "--robot",
            "robots/clopema.urdf",
            "--path",
            "circular",
            "--fold",
            "x_f=0.2",
            "--relax",
            "none",
            "--time-limit",
            "30",
            "--out",
            out.to_str().unwrap(),
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(1500));
    let code = common::interrupt(&mut child, Duration::from_secs(5));
    assert_eq!(code, Some(130));
    assert!(!out.exists(), "no partial file");
}

#[test]
fn svg_picture_is_written() {
    let svg = tmp("denim.svg");
    let (code, _, err) = run(&[
        &DENIM[..],
        &["--seed", "3", "--svg", svg.to_str().unwrap(), "--quiet"],
    ]
    .concat());
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.starts_with("<svg") || text.contains("<svg"),
        "an SVG document"
    );
    for title in ["side view", "top view", "joint trajectories"] {
        assert!(text.contains(title), "panel '{title}'");
    }
}
