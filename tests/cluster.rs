//! Sweeps on cluster schedulers (issue 16, item 3): the shipped Slurm array script and
//! Kubernetes Indexed Job manifest (docs/cluster/), run here with the variables the
//! schedulers set, give shards that `fold-plan sweep merge` joins to exactly the CSV of the
//! unsharded sweep, apart from its timing column.

mod common;

use std::path::Path;
use std::process::Command;

const X_F: &str = "0.2:0.5:0.1";
const CASES: &str = "0,3";

fn repo(p: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(p)
        .to_str()
        .unwrap()
        .to_string()
}

/// PATH with the fold-plan under test first.
fn path_with_binary() -> String {
    let bin = Path::new(env!("CARGO_BIN_EXE_fold-plan")).parent().unwrap();
    format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    )
}

/// The unsharded sweep's CSV.
fn whole() -> String {
    let (code, out, err) = common::run_fold_plan(&[
        "sweep",
        "--robot",
        &repo("robots/clopema.urdf"),
        "--problem",
        &repo("problems/towel.toml"),
        "--x-f",
        X_F,
        "--cases",
        CASES,
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    out
}

/// `sweep merge` of `files` (in the order given), as text.
fn merge(files: &[String]) -> (i32, String, String) {
    let mut args = vec!["sweep", "merge"];
    args.extend(files.iter().map(String::as_str));
    args.extend(["--x-f", X_F, "--cases", CASES]);
    common::run_fold_plan(&args)
}

#[test]
fn the_slurm_array_script_shards_merge_to_the_whole_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let script = repo("docs/cluster/sweep.sbatch");
    for id in 1..=3 {
        let out = Command::new("bash")
            .arg(&script)
            .current_dir(dir.path())
            .env("PATH", path_with_binary())
            .env("X_F", X_F)
            .env("CASES", CASES)
            .env("ROBOT", repo("robots/clopema.urdf"))
            .env("PROBLEM", repo("problems/towel.toml"))
            .env("SLURM_ARRAY_TASK_ID", id.to_string())
            .env("SLURM_ARRAY_TASK_MIN", "1")
            .env("SLURM_ARRAY_TASK_COUNT", "3")
            .env("SLURM_CPUS_PER_TASK", "1")
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "task {id}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    // Shards in an order other than the array's.
    let files: Vec<String> = [3, 1, 2]
        .iter()
        .map(|i| {
            let p = dir.path().join(format!("shards/sweep-{i}.csv"));
            p.to_str().unwrap().to_string()
        })
        .collect();
    let (code, merged, err) = merge(&files);
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        common::without_seconds(&merged),
        common::without_seconds(&whole())
    );
    assert!(err.contains("8 cells from 3 shards"), "{err}");

    // A missing shard, a shard given twice and a grid the shards are not of are refused.
    let (code, _, err) = merge(&files[..2]);
    assert_eq!(code, 2);
    assert!(err.contains("do not cover the grid"), "{err}");
    let twice = [&files[..], &files[..1]].concat();
    let (code, _, err) = merge(&twice);
    assert_eq!(code, 2);
    assert!(err.contains("is also in"), "{err}");
    let (code, _, err) = common::run_fold_plan(&[
        "sweep", "merge", &files[0], &files[1], &files[2], "--x-f", X_F, "--cases", "0",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("is not in the grid"), "{err}");
}

#[test]
fn the_kubernetes_indexed_job_shards_merge_to_the_whole_sweep() {
    let text = std::fs::read_to_string(repo("docs/cluster/sweep-job.yaml")).unwrap();
    let job: serde_json::Value = serde_saphyr::from_str(&text).unwrap();
    let spec = &job["spec"];
    assert_eq!(spec["completionMode"], "Indexed");
    let completions = spec["completions"].as_u64().unwrap();
    let container = &spec["template"]["spec"]["containers"][0];
    let shards = container["env"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["name"] == "FOLD_PLAN_SHARDS")
        .expect("FOLD_PLAN_SHARDS is set")["value"]
        .as_str()
        .unwrap()
        .to_string();
    assert_eq!(
        shards,
        completions.to_string(),
        "FOLD_PLAN_SHARDS = completions"
    );
    assert_eq!(container["command"][0], "sh");
    let command = container["args"][0].as_str().unwrap();
    // The manifest's command on a smaller grid, the shared volume a temporary folder.
    let dir = tempfile::tempdir().unwrap();
    let small = command
        .replace("-1.0:1.0:0.05", X_F)
        .replace("--cases 0,1,2,3", &format!("--cases {CASES}"))
        .replace("/shards/", &format!("{}/", dir.path().display()));
    assert!(small.contains(X_F) && small.contains(CASES) && !small.contains("/shards/"));
    for index in 0..completions {
        let out = Command::new("sh")
            .args(["-c", &small])
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .env("PATH", path_with_binary())
            .env("FOLD_PLAN_SHARDS", &shards)
            .env("JOB_COMPLETION_INDEX", index.to_string())
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "index {index}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let files: Vec<String> = (0..completions)
        .map(|i| {
            let p = dir.path().join(format!("sweep-{i}.csv"));
            p.to_str().unwrap().to_string()
        })
        .collect();
    let (code, merged, err) = merge(&files);
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        common::without_seconds(&merged),
        common::without_seconds(&whole())
    );
}

/// `--shard auto` without a scheduler's variables, or with bad ones, is bad input.
#[test]
fn shard_auto_needs_a_scheduler() {
    let run = |vars: &[(&str, &str)]| {
        let mut c = Command::new(env!("CARGO_BIN_EXE_fold-plan"));
        c.args([
            "sweep",
            "--robot",
            &repo("robots/clopema.urdf"),
            "--x-f",
            X_F,
            "--shard",
            "auto",
            "--quiet",
        ]);
        for k in [
            "SLURM_ARRAY_TASK_ID",
            "SLURM_ARRAY_TASK_MIN",
            "SLURM_ARRAY_TASK_COUNT",
            "SLURM_ARRAY_TASK_STEP",
            "JOB_COMPLETION_INDEX",
            "FOLD_PLAN_SHARDS",
        ] {
            c.env_remove(k);
        }
        c.envs(vars.iter().copied());
        let out = c.output().unwrap();
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    };
    let (code, err) = run(&[]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("no shard in the environment"), "{err}");
    let (code, err) = run(&[("JOB_COMPLETION_INDEX", "0")]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("FOLD_PLAN_SHARDS is not set"), "{err}");
}
