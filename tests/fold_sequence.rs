//! Fold sequences as a user runs them: problems/towel-quarters.toml plans as one plan on
//! CloPeMa; each fold, cut out of the joined plan file with its own problem, passes
//! `fold-plan verify` as a single fold; the plan is continuous and at rest at the join;
//! the second fold's grasped corners stand on the first fold's loop; `fold-plan verify`
//! checks the joined file fold by fold and finds a tampered fold; a sequence that does not
//! plan names the fold; bad sequences are exit 2.

mod common;

use common::{run_fold_plan, tmp};
use fold_plan::garment::{hm, Strip};
use serde_json::{json, Value};

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

#[test]
fn towel_quarters_plans_and_each_fold_verifies_on_its_own() {
    let out = tmp("quarters.json");
    let (code, stdout, err) = run_fold_plan(&[
        "--robot",
        "robots/clopema.urdf",
        "--problem",
        "problems/towel-quarters.toml",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stdout} {err}");
    assert!(stdout.contains("fold 2:"), "{stdout}");
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let states = doc["states"].as_array().unwrap();
    let seq = doc["sequence"].as_array().unwrap();
    assert_eq!(seq.len(), 2);
    let n = doc["robot_joints"].as_array().unwrap().len();
    let mut previous_end = 0;
    for (k, fold) in seq.iter().enumerate() {
        let (from, to) = (
            fold["states"][0].as_u64().unwrap() as usize,
            fold["states"][1].as_u64().unwrap() as usize,
        );
        assert_eq!(from, previous_end);
        previous_end = to;
        assert!(states[from..to].iter().all(|s| s["fold"] == json!(k + 1)));
        assert_eq!(fold["verify"]["valid"], true);
        // The fold on its own: its states (from the join state on, times from there)
        // with its own problem, as a single-fold plan file, through `fold-plan verify`.
        // A later fold's first state is the join: the robot where the fold before it
        // ended, the fold's own virtual coordinates (held through its approach, so those
        // of its next state).
        let mut own: Vec<Value> = Vec::new();
        if k > 0 {
            let mut start = states[from].clone();
            for j in 0..n {
                start["x"][j] = states[from - 1]["x"][j].clone();
            }
            start["t"] = states[from - 1]["t"].clone();
            start["v"] = states[from - 1]["v"].clone();
            start["a"] = states[from - 1]["a"].clone();
            own.push(start);
        }
        own.extend(states[from..to].iter().cloned());
        let t0 = f(&own[0]["t"]);
        for s in &mut own {
            s["t"] = json!(f(&s["t"]) - t0);
            s.as_object_mut().unwrap().remove("fold");
        }
        let mut single = doc.clone();
        single["problem"] = fold["problem"].clone();
        single["states"] = Value::Array(own);
        single.as_object_mut().unwrap().remove("sequence");
        let file = tmp(&format!("quarters-fold{}.json", k + 1));
        std::fs::write(&file, serde_json::to_string(&single).unwrap()).unwrap();
        let (code, vout, verr) = run_fold_plan(&[
            "verify",
            file.to_str().unwrap(),
            "--robot",
            "robots/clopema.urdf",
        ]);
        assert_eq!(code, 0, "fold {}: {vout} {verr}", k + 1);
        assert!(vout.contains("valid"), "{vout}");
    }
    assert_eq!(previous_end, states.len());
    // At the join the robot is at rest, and time runs on.
    let join = seq[1]["states"][0].as_u64().unwrap() as usize - 1;
    assert!(states[join]["v"]
        .as_array()
        .unwrap()
        .iter()
        .all(|v| f(v) == 0.0));
    assert!(f(&states[join + 1]["t"]) > f(&states[join]["t"]));
    let step = (0..n)
        .map(|j| (f(&states[join + 1]["x"][j]) - f(&states[join]["x"][j])).abs())
        .fold(0.0, f64::max);
    assert!(step <= 0.05 + 1e-9, "joint step {step} at the join");
    // The second fold: the first fold's half with its loop, two layers of 1 mm, its grasped
    // edge the first fold's loop, whose height is h_m of the towel folded in half.
    let m = &seq[1]["moving_part"];
    assert_eq!(m["layers"], 2);
    assert!((f(&m["thickness"]) - 0.002).abs() < 1e-12);
    assert!((f(&m["length"]) - 0.1475).abs() < 1e-9 && (f(&m["width"]) - 0.36).abs() < 1e-9);
    let loop1 = hm(5.8e4, &Strip::new(0.59, 0.36, 0.001).unwrap()).unwrap();
    assert!((f(&seq[0]["moving_part"]["h_m"]) - loop1).abs() < 1e-12);
    for c in m["grasp_corners"].as_array().unwrap() {
        assert!((f(&c["stack_height"]) - loop1).abs() < 1e-12, "{c}");
        assert!(f(&c["at"][0]).abs() < 1e-9, "on the first fold's line: {c}");
    }
    // Its problem: a strip of twice its moving length, two layers thick, at the new line.
    let p2 = &seq[1]["problem"];
    assert!((f(&p2["garment"]["length"]) - 0.295).abs() < 1e-9);
    assert!((f(&p2["garment"]["thickness"]) - 0.002).abs() < 1e-12);
    assert!((f(&p2["fold"]["x_f"]) - 0.5475).abs() < 1e-9);
    // verify on the joined file: each fold on its own, against its problem recomputed from
    // the sequence's problem (the file's copies in "sequence" are not read).
    let (code, vout, verr) = run_fold_plan(&[
        "verify",
        out.to_str().unwrap(),
        "--robot",
        "robots/clopema.urdf",
    ]);
    assert_eq!(code, 0, "{vout} {verr}");
    assert!(vout.contains("valid (a fold sequence of 2 folds"), "{vout}");
    let verify_with = |doc: &Value, name: &str| {
        let file = tmp(name);
        std::fs::write(&file, serde_json::to_string(doc).unwrap()).unwrap();
        run_fold_plan(&[
            "verify",
            file.to_str().unwrap(),
            "--robot",
            "robots/clopema.urdf",
        ])
    };
    // The file's own copy of fold 2's problem is not trusted: changing it changes nothing.
    let mut copy = doc.clone();
    copy["sequence"][1]["problem"]["garment"]["thickness"] = json!(0.05);
    assert_eq!(verify_with(&copy, "quarters-copy.json").0, 0);
    // A joint nudged mid fold 2, or fold 2's line moved in the problem: fold 2 is invalid.
    let mid = (seq[1]["states"][0].as_u64().unwrap() + seq[1]["states"][1].as_u64().unwrap()) / 2;
    let mut nudged = doc.clone();
    let x = f(&nudged["states"][mid as usize]["x"][3]);
    nudged["states"][mid as usize]["x"][3] = json!(x + 0.05);
    let (code, vout, _) = verify_with(&nudged, "quarters-nudged.json");
    assert_eq!(code, 1, "{vout}");
    assert!(
        vout.contains("fold 1: valid") && vout.contains("fold 2: INVALID"),
        "{vout}"
    );
    let mut moved = doc.clone();
    moved["problem"]["later_folds"][0]["x_f"] = json!(0.54);
    let (code, vout, _) = verify_with(&moved, "quarters-moved.json");
    assert_eq!(code, 1, "{vout}");
    assert!(vout.contains("fold 2: INVALID"), "{vout}");
    // States that do not say their fold are refused.
    let mut unmarked = doc.clone();
    unmarked["states"][3]
        .as_object_mut()
        .unwrap()
        .remove("fold");
    let (code, _, verr) = verify_with(&unmarked, "quarters-unmarked.json");
    assert_eq!(code, 2);
    assert!(verr.contains("state 3: no \"fold\""), "{verr}");
}

fn quarters_with(second: &str) -> std::path::PathBuf {
    let text = std::fs::read_to_string("problems/towel-quarters.toml").unwrap();
    let start = text.find("[[fold]]\n# In half again").unwrap();
    let end = start + text[start..].find("\n\n").unwrap();
    let changed = format!("{}{second}{}", &text[..start], &text[end..]);
    let file = tmp(&format!("quarters-{}.toml", second.len()));
    std::fs::write(&file, changed).unwrap();
    file
}

#[test]
fn a_sequence_that_cannot_plan_names_its_fold_and_bad_ones_are_exit_2() {
    // Across the first fold (yaw 90 deg, the corners swapped so the arms do not cross):
    // CloPeMa cannot fold the towel along base y here.
    let across = quarters_with(
        "[[fold]]\nx_f = 0.5475\ny_f = -0.98\nyaw = 1.5707963267948966\ncorners = [\"near\", \"far\"]",
    );
    let (code, _, err) = run_fold_plan(&[
        "--robot",
        "robots/clopema.urdf",
        "--problem",
        across.to_str().unwrap(),
        "--time-limit",
        "2",
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("no plan: fold 2 of 2:"), "{err}");
    // A command that takes one fold says so instead of folding only the first.
    let (code, _, err) = run_fold_plan(&[
        "task",
        "--robot",
        "robots/clopema.urdf",
        "--problem",
        "problems/towel-quarters.toml",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("holds a fold sequence of 2"), "{err}");
    for (second, needle) in [
        (
            "[[fold]]\nx_f = 0.5475\ny_f = -0.98\nyaw = 0.3",
            "not parallel to an edge",
        ),
        (
            "[[fold]]\nx_f = 0.62\ny_f = -0.98\nyaw = 0.0",
            "longer than the part that stays",
        ),
        (
            "[[fold]]\nx_f = 0.9\ny_f = -0.98\nyaw = 0.0",
            "inside the footprint",
        ),
        (
            "[[fold]]\nx_f = 0.5475\ny_f = -0.98\nyaw = 0.0\nside = 1",
            "unknown field `side`",
        ),
        (
            "[[fold]]\nx_f = 0.5475\ny_f = -0.98\nyaw = 0.0\ncorners = [\"near\"]",
            "one per [[grippers]]",
        ),
    ] {
        let file = quarters_with(second);
        let (code, _, err) = run_fold_plan(&[
            "--robot",
            "robots/clopema.urdf",
            "--problem",
            file.to_str().unwrap(),
        ]);
        assert_eq!(code, 2, "{second}: {err}");
        assert!(err.contains(needle), "{second}: {err}");
    }
}
