//! `fold-plan sweep volume` as a user runs it, on a small box of the towel problem: a
//! point's outcome is the same in every run (the full grid, the adaptive run, a resumed
//! run, shards), the finer run's bounds lie inside the coarser run's, a resumed run plans
//! nothing new, shards merged by --resume give the unsharded result, bad input is exit 2.

mod common;

use std::collections::BTreeMap;

use common::{run_fold_plan, tmp};

/// x_f 0.3..0.5 m, near side 0.8..0.9 m, yaw 0..15 deg, the towel, 2 sample batches a
/// point (the budget is part of a point's outcome; a small one keeps the test short).
const BOX: [&str; 15] = [
    "sweep",
    "volume",
    "--robot",
    "robots/clopema.urdf",
    "--x-f",
    "0.3:0.5",
    "--near-side",
    "0.8:0.9",
    "--yaw",
    "0:15",
    "--batches",
    "2",
    "--jobs",
    "2",
    "--quiet",
];

fn volume(extra: &[&str]) -> (String, String) {
    let args: Vec<&str> = BOX.iter().chain(extra).copied().collect();
    let (code, out, err) = run_fold_plan(&args);
    assert_eq!(code, 0, "{args:?}: {out} {err}");
    (out, err)
}

/// (lower, upper, queries) of case 3 from the summary table.
fn bounds(summary: &str) -> (f64, f64, usize) {
    let row = summary
        .lines()
        .find(|l| l.starts_with("| 3 |"))
        .unwrap_or_else(|| panic!("no case 3 row: {summary}"));
    let cols: Vec<&str> = row.split('|').map(str::trim).collect();
    (
        cols[2].parse().unwrap(),
        cols[3].parse().unwrap(),
        cols[7].parse().unwrap(),
    )
}

/// The CSV's rows as (x_f, near_side, yaw_rad, case) -> (feasible, plan states) (the
/// reasons can name a planner's seconds).
fn points(file: &std::path::Path) -> BTreeMap<(String, String, String, String), (String, String)> {
    let mut r = csv::Reader::from_path(file).unwrap();
    let h = r.headers().unwrap().clone();
    assert_eq!(
        h.iter().collect::<Vec<_>>(),
        [
            "x_f",
            "near_side",
            "yaw_rad",
            "case",
            "planner",
            "feasible",
            "reason",
            "seconds",
            "states"
        ]
    );
    r.records()
        .map(|rec| {
            let rec = rec.unwrap();
            (
                (rec[0].into(), rec[1].into(), rec[2].into(), rec[3].into()),
                (rec[5].into(), rec[8].into()),
            )
        })
        .collect()
}

#[test]
fn points_agree_between_runs_and_the_bounds_nest() {
    // The full grid at 0.1 m x 0.1 m x 15 deg (levels 0: every point is a corner).
    let full = tmp("volume-full.csv");
    let (out_full, _) = volume(&[
        "--cases",
        "3",
        "--tolerance",
        "0.1,0.1,15",
        "--levels",
        "0",
        "--out",
        full.to_str().unwrap(),
    ]);
    let all = points(&full);
    assert_eq!(all.len(), 3 * 2 * 2);
    // The adaptive run at the same resolution from first cells of 0.2 m x 0.2 m x 30 deg:
    // each of its points as in the full grid, and no more points than the full grid.
    let adaptive = tmp("volume-adaptive.csv");
    let page = tmp("volume-adaptive.html");
    let (out_a, _) = volume(&[
        "--cases",
        "3",
        "--tolerance",
        "0.1,0.1,15",
        "--levels",
        "1",
        "--out",
        adaptive.to_str().unwrap(),
        "--html",
        page.to_str().unwrap(),
    ]);
    // The 3D page: self-contained, its boundary cells those of the summary and its points
    // those of the CSV.
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(!html.contains(" src=") && !html.contains("<link"));
    let open = "<script type=\"application/json\" id=\"fold-plan-scene\">";
    let start = html.find(open).unwrap() + open.len();
    let end = start + html[start..].find("</script>").unwrap();
    let scene: serde_json::Value = serde_json::from_str(&html[start..end]).unwrap();
    assert_eq!(scene["kind"], "volume");
    let case = &scene["cases"][0];
    let boundary: usize = out_a
        .lines()
        .find(|l| l.starts_with("| 3 |"))
        .unwrap()
        .split('|')
        .nth(6)
        .unwrap()
        .trim()
        .parse()
        .unwrap();
    assert_eq!(case["boundary"].as_array().unwrap().len(), 6 * boundary);
    let some = points(&adaptive);
    for (k, v) in &some {
        assert_eq!(all.get(k), Some(v), "point {k:?}");
    }
    assert_eq!(case["points"].as_array().unwrap().len(), 4 * some.len());
    let (lo_f, up_f, q_f) = bounds(&out_full);
    let (lo_a, up_a, q_a) = bounds(&out_a);
    assert_eq!(q_f, 12);
    assert!(q_a <= 12 && q_a == some.len(), "{q_a} {}", some.len());
    assert!(lo_f <= up_f && lo_a <= up_a);
    // The coarser resolution (0.2 m in x_f; the same first cells): its bounds contain the
    // finer run's.
    let (out_c, _) = volume(&["--cases", "3", "--tolerance", "0.2,0.1,15", "--levels", "0"]);
    let (lo_c, up_c, _) = bounds(&out_c);
    assert!(
        lo_c <= lo_a + 1e-12 && up_a <= up_c + 1e-12,
        "coarse {lo_c}..{up_c}, fine {lo_a}..{up_a}"
    );

    // Resumed from its own CSV: nothing planned, the same bounds.
    let (out_r, _) = volume(&[
        "--cases",
        "3",
        "--tolerance",
        "0.1,0.1,15",
        "--levels",
        "1",
        "--resume",
        adaptive.to_str().unwrap(),
    ]);
    assert!(out_r.contains("0 points planned"), "{out_r}");
    assert_eq!(bounds(&out_r), (lo_a, up_a, q_a));

    // Two shards, round by round, as on a cluster: both shards of a round read the CSVs
    // of the round before (--resume) and write their own; the last round reports the
    // volume, which is the unsharded result.
    let flags = ["--cases", "3", "--tolerance", "0.1,0.1,15", "--levels", "1"];
    let mut previous: Vec<std::path::PathBuf> = Vec::new();
    let mut done = None;
    for round in 0..4 {
        let mut written = Vec::new();
        for i in ["1/2", "2/2"] {
            let f = tmp(&format!("volume-round{round}-shard{}.csv", &i[..1]));
            let mut args: Vec<&str> = flags.to_vec();
            args.extend(["--shard", i, "--out", f.to_str().unwrap()]);
            for g in &previous {
                args.extend(["--resume", g.to_str().unwrap()]);
            }
            let (out, _) = volume(&args);
            if out.contains("| 3 |") {
                done = Some(out);
            }
            written.push(f);
        }
        if done.is_some() {
            break;
        }
        previous = written;
    }
    let done = done.expect("the shards finish within four rounds");
    assert_eq!(bounds(&done), (lo_a, up_a, q_a));
}

#[test]
fn bad_volume_input_is_exit_2_naming_the_flag() {
    let base: Vec<&str> = BOX[..BOX.len() - 1].to_vec();
    let csv_path = tmp("volume-bad.csv");
    std::fs::write(
        &csv_path,
        "x_f,near_side,yaw_rad,case,planner,feasible,reason,seconds,states\n0.3,0.8,0,3,ik,true,\"\",0.1,10\n",
    )
    .unwrap();
    for (extra, needle) in [
        (vec!["--tolerance", "0.07,0.1,15"], "--x-f"),
        (vec!["--tolerance", "0.1,0.1"], "--tolerance"),
        (vec!["--yaw", "a:b"], "--yaw"),
        (vec!["--levels", "11"], "--levels"),
        (vec!["--resume", csv_path.to_str().unwrap()], "planner 'ik'"),
        (vec!["--resume", "no/such.csv"], "--resume"),
    ] {
        let mut args = base.clone();
        if extra[0] != "--tolerance" {
            args.extend(["--tolerance", "0.1,0.1,15"]);
        }
        args.extend(extra.iter().copied());
        let (code, out, err) = run_fold_plan(&args);
        assert_eq!(code, 2, "{extra:?}: {out} {err}");
        assert!(err.contains(needle), "{extra:?}: {err}");
    }
}
