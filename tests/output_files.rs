//! Nothing a user names is destroyed (issue 14, root cause 1): an output is a new path or
//! a regular file (a link to one is followed), never a device node or FIFO, an input of the
//! run or another output of it; a replaced file keeps its permissions. Each test failed on
//! the writer before this one (a rename over whatever was at the path).

mod common;

use common::run_fold_plan;
use std::path::Path;

/// The main job writing its plan as CSV to `out`.
fn plan_to(out: &Path) -> (i32, String, String) {
    run_fold_plan(&[
        "--robot",
        "robots/clopema.urdf",
        "--fold",
        "x_f=0.4",
        "--quiet",
        "--format",
        "csv",
        "--out",
        out.to_str().unwrap(),
    ])
}

#[cfg(unix)]
fn file_type(p: &Path) -> std::fs::FileType {
    std::fs::symlink_metadata(p).unwrap().file_type()
}

#[cfg(unix)]
#[test]
fn a_fifo_at_the_output_path_is_refused_and_left_in_place() {
    // A FIFO stands for every node that is not a regular file: the old writer renamed its
    // temporary file over /dev/null when run as root. /dev/null itself is not used here,
    // so that a regression cannot damage the machine running the tests.
    use std::os::unix::fs::FileTypeExt;
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("plan.csv");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap();
    assert!(made.success());
    let (code, _, err) = plan_to(&fifo);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--out") && err.contains("FIFO"), "{err}");
    assert!(file_type(&fifo).is_fifo(), "the FIFO is still there");
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn an_output_naming_an_input_is_refused_and_the_input_kept() {
    let dir = tempfile::tempdir().unwrap();
    let problem = dir.path().join("towel.toml");
    std::fs::copy("problems/towel.toml", &problem).unwrap();
    let before = std::fs::read(&problem).unwrap();
    let p = problem.to_str().unwrap();
    for flag in ["--out", "--svg"] {
        let (code, _, err) = run_fold_plan(&[
            "--robot",
            "robots/clopema.urdf",
            "--problem",
            p,
            "--fold",
            "x_f=0.4",
            flag,
            p,
        ]);
        assert_eq!(code, 2, "{err}");
        assert!(err.contains(flag) && err.contains("--problem"), "{err}");
    }
    // The robot's companion files count as inputs too.
    let (code, _, err) = run_fold_plan(&[
        "--robot",
        "robots/clopema.urdf",
        "--fold",
        "x_f=0.4",
        "--out",
        "robots/clopema.joint_limits.yaml",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--joint-limits"), "{err}");
    assert_eq!(std::fs::read(&problem).unwrap(), before);
}

#[test]
fn two_outputs_naming_one_file_are_refused_before_the_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sweep.csv");
    let o = out.to_str().unwrap();
    let (code, _, err) = run_fold_plan(&[
        "sweep",
        "--robot",
        "robots/clopema.urdf",
        "--x-f",
        "0.3:0.4:0.1",
        "--out",
        o,
        "--svg",
        o,
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--svg") && err.contains("--out"), "{err}");
    assert!(!out.exists(), "nothing written");
}

#[cfg(unix)]
#[test]
fn a_linked_output_replaces_the_target_and_keeps_the_link_and_permissions() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("real.csv");
    std::fs::write(&target, "old\n").unwrap();
    std::fs::set_permissions(&target, std::fs::Permissions::from_mode(0o600)).unwrap();
    let link = dir.path().join("link.csv");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let (code, _, err) = plan_to(&link);
    assert_eq!(code, 0, "{err}");
    assert!(file_type(&link).is_symlink(), "the link stays a link");
    let text = std::fs::read_to_string(&target).unwrap();
    assert!(text.starts_with("step,t,"), "{text}");
    let mode = std::fs::metadata(&target).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o600, "permissions kept");
    assert!(err.contains("symbolic link"), "{err}");
    // A dangling link is refused, and stays as it was.
    let dangling = dir.path().join("dangling.csv");
    std::os::unix::fs::symlink(dir.path().join("nowhere"), &dangling).unwrap();
    let (code, _, err) = plan_to(&dangling);
    assert_eq!(code, 2, "{err}");
    assert!(file_type(&dangling).is_symlink());
    assert!(!dir.path().join("nowhere").exists());
    // Only the three names: no temporary file left behind.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 3);
}
