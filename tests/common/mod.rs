#![allow(dead_code)]
//! Shared helpers of the integration tests.

use fold_plan::robot::Robot;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

pub const URDF: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/clopema.urdf");
pub const SRDF: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/clopema.srdf");

/// The denim strip's main job as a user types it (one gripper, circular path, x_f = 0.4).
pub const DENIM: [&str; 8] = [
    "--robot",
    "robots/clopema.urdf",
    "--problem",
    "problems/denim-strip.toml",
    "--path",
    "circular",
    "--fold",
    "x_f=0.4",
];

/// CloPeMa as the tool loads it: robots/clopema.urdf with robots/clopema.joint_limits.yaml.
pub fn clopema() -> Robot {
    let robot = Robot::from_urdf_file(URDF).expect("robots/clopema.urdf loads");
    let limits = fold_plan::robot::JointLimitsFile::load(
        &robot,
        std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/robots/clopema.joint_limits.yaml"
        )),
    )
    .expect("robots/clopema.joint_limits.yaml loads");
    robot.with_joint_limits(&limits)
}

/// CloPeMa's SRDF, robots/clopema.srdf.
pub fn clopema_srdf(robot: &Robot) -> fold_plan::robot::Srdf {
    fold_plan::robot::Srdf::from_file(SRDF, robot).expect("robots/clopema.srdf loads")
}

/// `problem` (TOML text) on a table 8 m long instead of 2.4 m, written to a temporary
/// file whose name ends in `name` (removed when the returned path is dropped): folds far along x still lie on the table, so they fail by reach.
pub fn on_long_table(problem: &str, name: &str) -> tempfile::TempPath {
    let text = problem.replace("size = [2.4, 0.9]", "size = [8.0, 0.9]");
    assert!(
        text.contains("[8.0, 0.9]"),
        "the problem has the shipped 2.4 m table"
    );
    let file = tempfile::Builder::new()
        .prefix("fold-plan-")
        .suffix(&format!("-{name}"))
        .tempfile()
        .unwrap();
    std::fs::write(file.path(), text).unwrap();
    file.into_temp_path()
}

/// Seeded random configurations inside the joint limits.
pub fn random_configs(robot: &Robot, n: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (lo, hi) = (robot.lower_limits(), robot.upper_limits());
    (0..n)
        .map(|_| {
            lo.iter()
                .zip(&hi)
                .map(|(a, b)| rng.random_range(*a..*b))
                .collect()
        })
        .collect()
}

/// The fold-plan binary of this build, run from the crate root.
pub fn fold_plan() -> std::process::Command {
    let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_fold-plan"));
    c.current_dir(env!("CARGO_MANIFEST_DIR"));
    c
}

/// Runs fold-plan with `args`: (exit code, stdout, stderr).
pub fn run_fold_plan(args: &[&str]) -> (i32, String, String) {
    let out = fold_plan().args(args).output().expect("fold-plan runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Sends SIGINT to `child` and waits for it to exit; panics if it takes longer than
/// `within`. Returns its exit code.
pub fn interrupt(child: &mut std::process::Child, within: std::time::Duration) -> Option<i32> {
    let sent = std::time::Instant::now();
    let status = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(status.success());
    loop {
        if let Some(s) = child.try_wait().expect("child status") {
            return s.code();
        }
        assert!(
            sent.elapsed() < within,
            "did not stop within {within:?} of SIGINT"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
}

/// A file called `name` in this test process's own temporary folder.
pub fn tmp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("fold-plan-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// One plan file of the denim strip ([`DENIM`], seed 3) and its JSON, planned once per
/// test binary.
pub fn denim_plan() -> &'static (std::path::PathBuf, serde_json::Value) {
    static PLAN: std::sync::OnceLock<(std::path::PathBuf, serde_json::Value)> =
        std::sync::OnceLock::new();
    PLAN.get_or_init(|| {
        let out = tmp("denim.json");
        let (code, stdout, err) =
            run_fold_plan(&[&DENIM[..], &["--seed", "3", "--out", out.to_str().unwrap()]].concat());
        assert_eq!(code, 0, "{stdout}\n{err}");
        assert!(stdout.contains("verify: valid"), "{stdout}");
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
        (out, v)
    })
}

/// Writes `v` as pretty JSON to `path`.
pub fn write_json(path: &std::path::Path, v: &serde_json::Value) {
    std::fs::write(path, serde_json::to_string_pretty(v).unwrap()).unwrap();
}

/// Runs fold-plan with `args` like [`run_fold_plan`], but kills it and panics if it has
/// not exited within `within` (a hung command fails its test instead of stalling the
/// suite). Its output is read as it comes, so a full pipe cannot stall it.
pub fn run_fold_plan_within(args: &[&str], within: std::time::Duration) -> (i32, String, String) {
    use std::io::Read;
    let mut child = fold_plan()
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("fold-plan runs");
    let reader = |mut r: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut s = String::new();
            let _ = r.read_to_string(&mut s);
            s
        })
    };
    let out = reader(Box::new(child.stdout.take().unwrap()));
    let err = reader(Box::new(child.stderr.take().unwrap()));
    let started = std::time::Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("child status") {
            break s;
        }
        if started.elapsed() > within {
            let _ = child.kill();
            let _ = child.wait();
            panic!("fold-plan {args:?} did not exit within {within:?}");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    (
        status.code().unwrap_or(-1),
        out.join().unwrap(),
        err.join().unwrap(),
    )
}

/// The rows of a sweep CSV without its seconds column (x_f,case,planner,feasible,"reason",
/// seconds,states[,second]): the one machine-dependent field.
pub fn without_seconds(csv: &str) -> Vec<String> {
    csv.lines()
        .map(|l| {
            let (head, tail) = l.rsplit_once(',').unwrap();
            let (head, _) = head.rsplit_once(',').unwrap();
            format!("{head},{tail}")
        })
        .collect()
}
