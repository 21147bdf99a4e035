//! `fold-plan bench constrained`: output format and refusals.
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_fold-plan"))
}

/// The one JSON object a successful run with `args` prints.
fn json_of(args: &[&str]) -> serde_json::Value {
    let out = bin().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.trim().lines().count(), 1, "{text}");
    serde_json::from_str(text.trim()).unwrap()
}

#[test]
fn json_is_one_object_with_the_documented_keys() {
    let v = json_of(&[
        "bench",
        "constrained",
        "--problem",
        "sphere",
        "--planner",
        "atlas-connect",
        "--runs",
        "3",
        "--seed",
        "5",
        "--json",
    ]);
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(|k| k.as_str()).collect();
    let mut want = vec![
        "problem",
        "planner",
        "runs",
        "solved",
        "median_ms",
        "min_ms",
        "max_ms",
        "median_charts",
        "median_nodes",
        "per_run",
    ];
    want.sort();
    let mut got = keys.clone();
    got.sort();
    assert_eq!(got, want);
    assert_eq!(v["problem"], "sphere");
    assert_eq!(v["planner"], "atlas-connect");
    assert_eq!(v["runs"], 3);
    assert_eq!(v["solved"], 3);
    assert!(v["min_ms"].as_f64().unwrap() <= v["median_ms"].as_f64().unwrap());
    // One record per run, in seed order; the summary's figures are theirs.
    let runs = v["per_run"].as_array().unwrap();
    assert_eq!(runs.len(), 3);
    let mut ms = Vec::new();
    for (i, r) in runs.iter().enumerate() {
        assert_eq!(r["seed"], 5 + i as u64);
        assert_eq!(r["solved"], true);
        assert_eq!(r["passed_check"], true);
        assert!(r["nodes"].as_u64().unwrap() >= 2, "{r}");
        assert!(r["projections"].as_u64().unwrap() > 0, "{r}");
        assert!(r["path_length"].as_f64().unwrap() >= 2.0, "{r}"); // pole to pole
        ms.push(r["ms"].as_f64().unwrap());
    }
    ms.sort_by(f64::total_cmp);
    assert_eq!(ms[1], v["median_ms"].as_f64().unwrap());
    assert_eq!(ms[0], v["min_ms"].as_f64().unwrap());
    assert_eq!(ms[2], v["max_ms"].as_f64().unwrap());
    let mut nodes: Vec<u64> = runs.iter().map(|r| r["nodes"].as_u64().unwrap()).collect();
    nodes.sort();
    assert_eq!(nodes[1] as f64, v["median_nodes"].as_f64().unwrap());
}

#[test]
fn text_output_and_bad_input() {
    let out = bin()
        .args([
            "bench",
            "constrained",
            "--problem",
            "kinematic",
            "--planner",
            "projection",
            "--runs",
            "2",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("solved 2 of 2"), "{text}");
    assert!(text.contains("median path length"), "{text}");
    for args in [
        vec!["--problem", "nope"],
        vec!["--planner", "rrt"],
        vec!["--runs", "0"],
        vec!["--time-limit", "0"],
    ] {
        let out = bin()
            .args(["bench", "constrained"])
            .args(&args)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        // One line naming the offending option or value.
        assert!(err.starts_with("fold-plan: "), "{err}");
        assert!(
            err.contains(args[1]) || err.contains(args[0].trim_start_matches('-')),
            "{args:?}: {err}"
        );
    }
}

#[test]
fn the_fold_bench_reports_its_cpu_time_per_run() {
    let v = json_of(&[
        "bench",
        "fold",
        "--robot",
        "robots/clopema.urdf",
        "--runs",
        "2",
        "--json",
    ]);
    assert_eq!(v["solved"], 2, "{v}");
    let cpu = v["cpu_s_per_run"]
        .as_f64()
        .expect("Linux has /proc/self/stat");
    let (min, max) = (v["min_s"].as_f64().unwrap(), v["max_s"].as_f64().unwrap());
    // Some thread plans all the time; no more threads than the machine's plan at once
    // (10 ms clock ticks, and a little work outside the planning time).
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()) as f64;
    assert!(cpu >= 0.5 * min - 0.01, "{cpu} s against {min} s: {v}");
    assert!(cpu <= threads * max + 0.05, "{cpu} s against {max} s: {v}");
    // The text says the same.
    let text = bin()
        .args([
            "bench",
            "fold",
            "--robot",
            "robots/clopema.urdf",
            "--runs",
            "1",
        ])
        .output()
        .unwrap();
    let text = String::from_utf8(text.stdout).unwrap();
    assert!(text.contains("mean CPU time per run"), "{text}");
}
