//! Workspace sweeps: grids and ranges, shards, recorded errors, and `fold-plan sweep` as a
//! user runs it (deterministic CSV, shards that concatenate to the whole, bad input).

mod common;

use std::sync::Arc;

use fold_plan::sweep::{
    azimuth_grid, csv, feasible_ranges, grid, grid_values, run_cell, shard, CellFailure,
    CellResult, RangeError, SecondAxis, Share, SweepSetup,
};
use fold_plan::task::{FoldSpec, RelaxCase};

fn setup(second: Option<SecondAxis>) -> SweepSetup {
    let robot = Arc::new(common::clopema());
    let allowed = common::clopema_srdf(&robot);
    SweepSetup::new(robot, allowed, FoldSpec::towel(), second, "test").unwrap()
}

#[test]
fn grid_values_do_not_drift_and_bad_ranges_are_typed() {
    let v = grid_values(-1.0, 1.0, 0.02).unwrap();
    assert_eq!(v.len(), 101);
    assert_eq!(v[0], -1.0);
    assert_eq!(v[50], 0.0);
    assert_eq!(v[65], 0.3);
    assert_eq!(v[100], 1.0);
    assert_eq!(grid_values(0.4, 0.4, 0.1).unwrap(), vec![0.4]);
    assert!(matches!(
        grid_values(0.0, 1.0, 0.3),
        Err(RangeError::NotDivisible { .. })
    ));
    assert_eq!(grid_values(1.0, 0.0, 0.1), Err(RangeError::Empty));
    assert_eq!(grid_values(0.0, 1.0, -0.1), Err(RangeError::Empty));
    assert_eq!(grid_values(0.0, 0.0, -1.0), Err(RangeError::Empty));
    assert_eq!(grid_values(1e-10, 1e-9, 1e-10), Err(RangeError::Empty));
    assert!(matches!(
        grid_values(0.0, 10.0, 1e-5),
        Err(RangeError::TooMany { .. })
    ));
    assert_eq!(grid_values(0.0, f64::NAN, 0.1), Err(RangeError::NotFinite));
    let e = grid_values(0.0, 1.0, 0.3).unwrap_err().to_string();
    assert!(e.contains("does not divide"), "{e}");
}

#[test]
fn shards_partition_the_grid() {
    let x = grid_values(0.0, 1.0, 0.1).unwrap();
    let second = [0.0, 0.1, 0.2];
    let cells = grid(&x, Some(&second), &[RelaxCase::None, RelaxCase::All]);
    assert_eq!(cells.len(), 11 * 3 * 2);
    assert!(cells.iter().enumerate().all(|(i, c)| c.index == i));
    let mut seen = vec![0; cells.len()];
    for i in 1..=4 {
        let part = shard(cells.clone(), i, 4);
        assert!(part.len() >= cells.len() / 4);
        for c in part {
            seen[c.index] += 1;
        }
    }
    assert!(seen.iter().all(|n| *n == 1), "{seen:?}");
}

fn result(x_f: f64, case: RelaxCase, feasible: bool) -> CellResult {
    CellResult {
        cell: fold_plan::sweep::Cell {
            index: 0,
            x_f,
            second: None,
            case,
        },
        planner: "test".into(),
        feasible,
        failure: (!feasible).then(|| CellFailure::NoPlan("no \"plan\"".into())),
        azimuth: None,
        seconds: 0.5,
        states: if feasible { 10 } else { 0 },
    }
}

#[test]
fn feasible_ranges_are_maximal_runs_and_the_csv_has_every_cell() {
    let feas = [false, true, true, false, true, false, false, true];
    let results: Vec<CellResult> = feas
        .iter()
        .enumerate()
        .map(|(i, f)| result(i as f64 * 0.1, RelaxCase::All, *f))
        .rev() // order must not matter
        .collect();
    let x: Vec<f64> = (0..8).map(|i| i as f64 * 0.1).collect();
    let r = feasible_ranges(&results, &x, RelaxCase::All, None);
    assert_eq!(r.len(), 3);
    assert!((r[0].0 - 0.1).abs() < 1e-12 && (r[0].1 - 0.2).abs() < 1e-12);
    assert!((r[1].0 - 0.4).abs() < 1e-12 && (r[1].1 - 0.4).abs() < 1e-12);
    assert!((r[2].0 - 0.7).abs() < 1e-12);
    assert!(feasible_ranges(&results, &x, RelaxCase::None, None).is_empty());
    // A grid value without a result (another shard's cell) breaks a run.
    let partial: Vec<CellResult> = results
        .iter()
        .filter(|r| (r.cell.x_f - 0.1).abs() > 1e-9)
        .cloned()
        .collect();
    let r = feasible_ranges(&partial, &x, RelaxCase::All, None);
    assert!(
        (r[0].0 - 0.2).abs() < 1e-12 && (r[0].1 - 0.2).abs() < 1e-12,
        "{r:?}"
    );
    let text = csv(&results, None, true);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "x_f,case,planner,feasible,reason,seconds,states");
    assert_eq!(lines.len(), 1 + results.len());
    // Quotes inside a reason cannot break the quoted field.
    assert!(lines.iter().any(|l| l.contains("\"no 'plan'\"")), "{text}");
}

#[test]
fn a_failing_cell_is_recorded_with_its_error_not_dropped() {
    let s = setup(Some(SecondAxis::NearSide));
    let cells = grid(&[0.4], Some(&[f64::NAN]), &[RelaxCase::All]);
    // A garment distance that is not a number: a set-up error, recorded.
    let r = run_cell(
        &s,
        &cells[0],
        &|_t: &Arc<fold_plan::task::FoldTask>, _s: Share| Ok(1),
    );
    assert!(!r.feasible);
    assert!(
        matches!(r.failure, Some(CellFailure::Setup { .. })),
        "{:?}",
        r.failure
    );
    assert!(r.reason().starts_with("error: "), "{}", r.reason());
    // A planner that panics: recorded too.
    let cells = grid(&[0.4], None, &[RelaxCase::All]);
    let s = setup(None);
    let r = run_cell(
        &s,
        &cells[0],
        &|_t: &Arc<fold_plan::task::FoldTask>, _s: Share| panic!("boom"),
    );
    assert!(!r.feasible);
    assert!(
        matches!(&r.failure, Some(CellFailure::Panic { message, .. }) if message == "boom"),
        "{:?}",
        r.failure
    );
    assert!(r.reason().contains("panicked: boom"), "{}", r.reason());
}

#[test]
fn case_2_tries_every_fixed_azimuth_and_each_task_holds_it() {
    let grid_deg: Vec<i64> = azimuth_grid(30f64.to_radians())
        .iter()
        .map(|a| a.to_degrees().round() as i64)
        .collect();
    assert_eq!(grid_deg, vec![0, 15, -15, 30, -30]);
    let s = setup(None);
    let cells = grid(&[0.4], None, &[RelaxCase::ElevationTorso]);
    let seen = std::sync::Mutex::new(Vec::new());
    let r = run_cell(
        &s,
        &cells[0],
        &|t: &Arc<fold_plan::task::FoldTask>, share: Share| {
            assert_eq!(share.count, 5);
            let spec = t.spec();
            assert!(!spec.relax.azimuth && spec.relax.torso && spec.relax.elevation);
            seen.lock().unwrap().push(spec.relax.azimuth_fixed);
            if spec.relax.azimuth_fixed < -0.1 {
                Ok(7)
            } else {
                Err("no".into())
            }
        },
    );
    assert_eq!(seen.lock().unwrap().len(), 3);
    assert!(r.feasible && r.states == 7);
    assert_eq!(r.reason(), "azimuth fixed at -15 deg");
}

fn sweep(args: &[&str]) -> (i32, String, String) {
    let base = ["sweep", "--robot", "robots/clopema.urdf", "--quiet"];
    common::run_fold_plan(&[&base[..], args].concat())
}

#[test]
fn sweep_csv_is_reproducible_and_shards_concatenate_to_it() {
    // The towel on a table 8 m long, so that at x_f = 3 m it lies on the table and the
    // reason is the reach (on the shipped table it is "not on the table").
    let long = common::on_long_table(fold_plan::task::TOWEL_TOML, "sweep-long.toml");
    let long = long.to_str().unwrap().to_string();
    let args = [
        "--problem",
        &long,
        "--x-f",
        "0.4:3.0:2.6",
        "--cases",
        "0,3",
        "--jobs",
        "2",
    ];
    let (code, first, err) = sweep(&args);
    assert_eq!(code, 0, "{err}");
    let rows = common::without_seconds(&first);
    assert_eq!(rows.len(), 1 + 4, "{first}");
    // Case 3 plans the default fold; x_f = 3 is out of reach, with the reason.
    assert!(rows[2].starts_with("0.4,3,atlas,true,"), "{first}");
    assert!(
        rows[3].starts_with("3,0,atlas,false,") && rows[3].contains("bound"),
        "{first}"
    );
    let (_, again, _) = sweep(&args);
    assert_eq!(rows, common::without_seconds(&again));
    let mut joined = vec![rows[0].clone()];
    for i in 1..=3 {
        let s = format!("{i}/3");
        let (code, part, err) = sweep(&[&args[..], &["--shard", &s]].concat());
        assert_eq!(code, 0, "{err}");
        joined.extend(common::without_seconds(&part).into_iter().skip(1));
    }
    let mut a = rows[1..].to_vec();
    let mut b = joined[1..].to_vec();
    a.sort();
    b.sort();
    assert_eq!(a, b);
}

#[test]
fn sweep_bad_input_exits_2_naming_it() {
    for (args, needle) in [
        (vec!["--x-f", "0:1"], "--x-f"),
        (
            vec!["--x-f", "0:1:0.5", "--cases", "0,5"],
            "'5' is not a case",
        ),
        (vec!["--x-f", "0:1:0.5", "--shard", "3/2"], "--shard '3/2'"),
        (
            vec!["--x-f", "0:1:0.5", "--planner", "magic"],
            "--planner 'magic'",
        ),
        (vec!["--x-f", "0:1:0.5", "--jobs", "0"], "--jobs"),
    ] {
        let (code, _, err) = sweep(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

#[test]
fn bench_ik_vs_atlas_reports_both_planners_per_case() {
    let out = common::fold_plan()
        .args([
            "bench",
            "ik-vs-atlas",
            "--robot",
            "robots/clopema.urdf",
            "--problem",
            "problems/denim-strip.toml",
            "--x-f",
            "0.4:0.4:0.1",
            "--cases",
            "0,3",
            "--jobs",
            "2",
            "--csv",
        ])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{text}");
    // Both planners plan the denim strip at 0.4 with every relaxation, neither without.
    for planner in ["atlas", "ik"] {
        assert!(
            text.contains(&format!("| 3 | {planner} | 0.40 | 1 of 1 |")),
            "{text}"
        );
        assert!(
            text.contains(&format!("| 0 | {planner} | none | 0 of 1 |")),
            "{text}"
        );
        assert!(text.contains(&format!("0.4,3,{planner},true,")), "{text}");
    }
}

#[test]
fn a_2d_sweep_adds_its_axis_and_draws_one_map_per_case() {
    let dir = std::env::temp_dir().join(format!("fold-plan-sweep2d-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (csv_path, svg_path) = (dir.join("s.csv"), dir.join("s.svg"));
    let (code, _, err) = sweep(&[
        "--problem",
        "problems/denim-strip.toml",
        "--x-f",
        "0.4:0.4:0.1",
        "--yaw",
        "-10:10:20",
        "--cases",
        "0,3",
        "--jobs",
        "2",
        "--out",
        csv_path.to_str().unwrap(),
        "--svg",
        svg_path.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&csv_path).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "x_f,case,planner,feasible,reason,seconds,states,yaw_rad"
    );
    assert_eq!(lines.len(), 1 + 4, "{text}");
    // The yaw column is in radians, -10 and +10 degrees.
    let yaws: Vec<f64> = lines[1..]
        .iter()
        .map(|l| l.rsplit(',').next().unwrap().parse().unwrap())
        .collect();
    // Grid order: x_f, then yaw (-10 deg before +10 deg), then case.
    let r = 10f64.to_radians();
    for (y, want) in yaws.iter().zip([-r, -r, r, r]) {
        assert!((y - want).abs() < 1e-9, "{yaws:?}");
    }
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    assert!(svg.contains("case 0: no relaxation: feasible cells") && svg.contains("case 3: all"));
}

#[test]
fn sigint_stops_a_sweep_promptly_without_a_csv() {
    use std::time::Duration;
    let out = std::env::temp_dir().join(format!("fold-plan-sweep-int-{}.csv", std::process::id()));
    let mut child = common::fold_plan()
        .args([
            "sweep",
            "--robot",
            "robots/clopema.urdf",
            "--x-f",
            "-1.0:1.0:0.01",
            "--jobs",
            "2",
            "--out",
            out.to_str().unwrap(),
        ])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(1500));
    let code = common::interrupt(&mut child, Duration::from_secs(10));
    assert_eq!(code, Some(130));
    assert!(!out.exists(), "no partial CSV");
}

#[test]
fn shares_of_a_batch_budget_add_up_to_it() {
    for total in [1u64, 5, 7, 8, 12] {
        for count in [1usize, 2, 5] {
            let parts: Vec<u64> = (0..count)
                .map(|index| Share { index, count }.of(total))
                .collect();
            assert!(parts.iter().all(|p| *p >= 1));
            if total >= count as u64 {
                assert_eq!(
                    parts.iter().sum::<u64>(),
                    total,
                    "{total} over {count}: {parts:?}"
                );
                assert!(parts.iter().max().unwrap() - parts.iter().min().unwrap() <= 1);
            }
        }
    }
    assert_eq!(Share::WHOLE.of(5), 5);
}

#[test]
fn a_sweep_with_an_unwritable_output_stops_before_any_work() {
    for opt in ["--out", "--svg"] {
        let start = std::time::Instant::now();
        let (code, _, err) = sweep(&["--x-f", "-1:1:0.02", opt, "/nonexistent-dir/x"]);
        assert_eq!(code, 2, "{opt}: {err}");
        assert!(err.contains(opt) && err.contains("does not exist"), "{err}");
        assert!(
            start.elapsed() < std::time::Duration::from_secs(5),
            "{opt}: checked late"
        );
    }
}
