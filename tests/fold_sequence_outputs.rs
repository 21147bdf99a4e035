//! Fold sequences beyond the plan file: `--fold` repeated builds the same sequence as the
//! problem file; the joined plan as CSV (with each state's fold) and as a ROS trajectory
//! equals the JSON plan; the SVG and the 3D viewer draw every fold (the viewer's garment in
//! each fold's frame meets the grippers); a sweep of a sequence agrees with the sweep of its
//! first fold cell by cell; the bench reports each fold; a three-fold sequence plans on YuMi,
//! its third grasp on the first fold's loop turned over by the second.

mod common;

use common::{run_fold_plan, tmp};
use fold_plan::garment::{hm, Strip};
use nalgebra::{Isometry3, Point3, Quaternion, Translation3, UnitQuaternion};
use serde_json::Value;

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

fn json_file(path: &std::path::Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

const QUARTERS: [&str; 4] = [
    "--robot",
    "robots/clopema.urdf",
    "--problem",
    "problems/towel-quarters.toml",
];

/// The towel-quarters plan (seed 1) as JSON, once per test binary.
fn quarters() -> &'static Value {
    static PLAN: std::sync::OnceLock<Value> = std::sync::OnceLock::new();
    PLAN.get_or_init(|| {
        let out = tmp("quarters.json");
        let (code, stdout, err) =
            run_fold_plan(&[&QUARTERS[..], &["--out", out.to_str().unwrap()]].concat());
        assert_eq!(code, 0, "{stdout} {err}");
        json_file(&out)
    })
}

#[test]
fn repeated_fold_flags_make_the_problem_files_sequence() {
    // The towel problem and a second --fold give the towel-quarters sequence: the same
    // states (the plan is a function of the problem and the seed).
    let out = tmp("flags.json");
    let (code, stdout, err) = run_fold_plan(&[
        "--robot",
        "robots/clopema.urdf",
        "--problem",
        "problems/towel.toml",
        "--fold",
        "x_f=0.4",
        "--fold",
        "x_f=0.5475,y_f=-0.98",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stdout} {err}");
    let flags = json_file(&out);
    assert_eq!(flags["states"], quarters()["states"]);
    assert_eq!(
        flags["problem"]["later_folds"],
        quarters()["problem"]["later_folds"]
    );
    // A --fold overrides the problem's fold of its place (here into a fold past the
    // middle); a new fold needs its point; keys belong to their folds.
    for (folds, needle) in [
        (
            &["x_f=0.4", "x_f=0.62"][..],
            "longer than the part that stays",
        ),
        (&["x_f=0.4", "yaw=17"][..], "not parallel to an edge"),
        (
            &["x_f=0.4", "x_f=0.5475", "x_f=0.6"][..],
            "--fold 'x_f=0.6' (fold 3 of the sequence): a new fold needs x_f and y_f",
        ),
        (&["x_f=0.4,y_f=0.1"][..], "y_f is a later fold's key"),
        (
            &["x_f=0.4", "x_f=0.5,y_f=-0.98,offset=0.1"][..],
            "offset is the first fold's key",
        ),
        (&["x_f=0.4", "x_f=0.5,z=1"][..], "unknown key 'z'"),
    ] {
        let mut args: Vec<&str> = QUARTERS.to_vec();
        for fold in folds {
            args.extend(["--fold", fold]);
        }
        let (code, _, err) = run_fold_plan(&args);
        assert_eq!(code, 2, "{folds:?}: {err}");
        assert!(err.contains(needle), "{folds:?}: {err}");
    }
    // A command that takes one fold refuses a sequence made by flags too.
    let (code, _, err) = run_fold_plan(&[
        "task",
        "--robot",
        "robots/clopema.urdf",
        "--fold",
        "x_f=0.4",
        "--fold",
        "x_f=0.5475,y_f=-0.98",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("holds a fold sequence of 2"), "{err}");
}

#[test]
fn a_sequence_as_csv_and_ros_is_its_json_plan() {
    let plan = quarters();
    let states = plan["states"].as_array().unwrap();
    let joints = plan["robot_joints"].as_array().unwrap().len();
    let csv_file = tmp("quarters.csv");
    let ros_file = tmp("quarters.ros.json");
    for (file, format) in [(&csv_file, "csv"), (&ros_file, "ros")] {
        let (code, stdout, err) = run_fold_plan(
            &[
                &QUARTERS[..],
                &[
                    "--out",
                    file.to_str().unwrap(),
                    "--format",
                    format,
                    "--quiet",
                ],
            ]
            .concat(),
        );
        assert_eq!(code, 0, "{format}: {stdout} {err}");
    }
    // CSV: a row per state, its fold first, then the state's step, time and coordinates.
    let text = std::fs::read_to_string(&csv_file).unwrap();
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(&header[..3], ["fold_number", "step", "t"]);
    let coordinates = plan["coordinates"].as_array().unwrap();
    assert_eq!(header.len(), 3 + coordinates.len() + 2 * joints);
    let rows: Vec<csv::StringRecord> = reader.records().map(|r| r.unwrap()).collect();
    assert_eq!(rows.len(), states.len());
    for (row, s) in rows.iter().zip(states) {
        assert_eq!(row[0].parse::<u64>().unwrap(), s["fold"].as_u64().unwrap());
        assert_eq!(&row[1], s["step"].as_str().unwrap());
        assert_eq!(row[2].parse::<f64>().unwrap(), f(&s["t"]));
        for (k, x) in s["x"].as_array().unwrap().iter().enumerate() {
            assert_eq!(row[3 + k].parse::<f64>().unwrap(), f(x));
        }
    }
    // ROS: one trajectory over both folds, strictly increasing times, each point the
    // robot joints of the state at that time.
    let ros = json_file(&ros_file);
    let points = ros["points"].as_array().unwrap();
    let mut previous = -1.0;
    let mut k = 0;
    for p in points {
        let t = f(&p["time_from_start"]["secs"]) + 1e-9 * f(&p["time_from_start"]["nsecs"]);
        assert!(t > previous, "times increase: {t} after {previous}");
        previous = t;
        while (f(&states[k]["t"]) - t).abs() > 2e-9 {
            k += 1;
        }
        for j in 0..joints {
            assert_eq!(f(&p["positions"][j]), f(&states[k]["x"][j]));
        }
    }
    let duration = f(&states[states.len() - 1]["t"]);
    assert!(
        (previous - duration).abs() < 2e-9,
        "{previous} of {duration}"
    );
}

fn scene_of(page: &str) -> Value {
    let open = "<script type=\"application/json\" id=\"fold-plan-scene\">";
    let start = page.find(open).unwrap() + open.len();
    let len = page[start..].find("</script>").unwrap();
    serde_json::from_str(&page[start..start + len]).unwrap()
}

/// How much higher each gripper (the scene's tool centre points, by the robot's
/// kinematics) ends fold `k`'s fold step than it began it, m.
fn rises(plan: &Value, scene: &Value, k: usize) -> Vec<f64> {
    let states = plan["states"].as_array().unwrap();
    let r = &plan["sequence"][k]["states"];
    let (a, b) = (
        r[0].as_u64().unwrap() as usize,
        r[1].as_u64().unwrap() as usize,
    );
    let fold: Vec<usize> = (a..b).filter(|&i| states[i]["step"] == "fold").collect();
    let (first, last) = (fold[0], fold[fold.len() - 1]);
    scene["grippers"]
        .as_array()
        .unwrap()
        .iter()
        .map(|gr| f(&gr["path"][last][2]) - f(&gr["path"][first][2]))
        .collect()
}

fn frame(v: &Value) -> Isometry3<f64> {
    let ff: Vec<f64> = v.as_array().unwrap().iter().map(f).collect();
    Isometry3::from_parts(
        Translation3::new(ff[0], ff[1], ff[2]),
        UnitQuaternion::from_quaternion(Quaternion::new(ff[6], ff[3], ff[4], ff[5])),
    )
}

#[test]
fn the_pictures_of_a_sequence_draw_every_fold() {
    let svg = tmp("quarters.svg");
    let html = tmp("quarters.html");
    let (code, stdout, err) = run_fold_plan(
        &[
            &QUARTERS[..],
            &[
                "--svg",
                svg.to_str().unwrap(),
                "--html",
                html.to_str().unwrap(),
                "--quiet",
            ],
        ]
        .concat(),
    );
    assert_eq!(code, 0, "{stdout} {err}");
    let picture = std::fs::read_to_string(&svg).unwrap();
    for text in [
        "flat: 0.590 x 0.360 m",
        "after fold 1: 0.295 x 0.360 m, 2 layers",
        "after fold 2: 0.148 x 0.360 m, 4 layers",
        "fold 1 of 2",
        "fold 2 of 2",
    ] {
        assert!(picture.contains(text), "the picture has no '{text}'");
    }
    // The viewer: the plan's time line, fold 2's garment from its first state in its own
    // frame, on its folding line; along fold 2 its held edge meets both grippers.
    let plan = quarters();
    let states = plan["states"].as_array().unwrap();
    let scene = scene_of(&std::fs::read_to_string(&html).unwrap());
    let times = scene["times"].as_array().unwrap();
    assert_eq!(times.len(), states.len());
    let g = &scene["garment"];
    let later = g["later"].as_array().unwrap();
    assert_eq!(later.len(), 1);
    let from = later[0]["from"].as_u64().unwrap() as usize;
    assert_eq!(
        from as u64,
        plan["sequence"][1]["states"][0].as_u64().unwrap()
    );
    let f2 = frame(&later[0]["fold_frame"]);
    assert!((f2.translation.x - 0.5475).abs() < 1e-9 && (f2.translation.y + 0.98).abs() < 1e-9);
    let half = f(&later[0]["width"]) / 2.0;
    let n = g["points"].as_u64().unwrap() as usize;
    let mut worst: f64 = 0.0;
    let mut checked = 0;
    for (i, s) in states.iter().enumerate().skip(from) {
        if s["step"] != "fold" {
            continue;
        }
        let row: Vec<f64> = g["frames"][i].as_array().unwrap().iter().map(f).collect();
        let (x, z) = (row[2 * n - 2], row[2 * n - 1]);
        for gr in scene["grippers"].as_array().unwrap() {
            let tcp: Vec<f64> = gr["path"][i].as_array().unwrap().iter().map(f).collect();
            let local = f2.inverse() * Point3::new(tcp[0], tcp[1], tcp[2]);
            let y = local.y.clamp(-half, half);
            worst = worst.max((local - Point3::new(x, y, z)).norm());
            checked += 1;
        }
    }
    assert!(checked > 100, "{checked}");
    assert!(
        worst < 0.03,
        "a gripper is {worst:.3} m from fold 2's held edge"
    );
    // Each fold's grippers (by the robot's kinematics) end the fold step higher than they
    // began it by the layers beneath the landing (the strip's middle surface grasped on the
    // table, laid on the stack's top): 1 mm for fold 1, 2 mm for fold 2. Fold 2's physics
    // path lays its 2 mm strip on its own thickness, so it needs no further rise.
    assert_eq!(plan["sequence"][1]["moving_part"]["landing_layers"], 2);
    assert_eq!(
        f(&plan["sequence"][1]["moving_part"]["landing_height"]),
        0.0
    );
    for (k, expected) in [(0, 0.001), (1, 0.002)] {
        for r in rises(plan, &scene, k) {
            assert!(
                (r - expected).abs() < 2e-5,
                "fold {}: the grippers rise {r} m",
                k + 1
            );
        }
    }
}

#[test]
fn a_sweep_of_a_sequence_agrees_with_the_sweep_of_its_first_fold() {
    let grid = ["--x-f", "0.2:0.5:0.1", "--cases", "3", "--jobs", "2"];
    let sweep = |problem: &str, name: &str, extra: &[&str]| {
        let out = tmp(name);
        let (code, _, err) = run_fold_plan(
            &[
                &[
                    "sweep",
                    "--robot",
                    "robots/clopema.urdf",
                    "--problem",
                    problem,
                ][..],
                &grid,
                &["--out", out.to_str().unwrap()],
                extra,
            ]
            .concat(),
        );
        assert_eq!(code, 0, "{err}");
        let text = std::fs::read_to_string(&out).unwrap();
        csv::Reader::from_reader(text.as_bytes())
            .records()
            .map(|r| r.unwrap())
            .collect::<Vec<_>>()
    };
    let svg = tmp("sequence-sweep.svg");
    let seq = sweep(
        "problems/towel-quarters.toml",
        "sequence-sweep.csv",
        &["--svg", svg.to_str().unwrap()],
    );
    let single = sweep("problems/towel.toml", "single-sweep.csv", &[]);
    assert_eq!(seq.len(), single.len());
    let mut feasible = 0;
    for (a, b) in seq.iter().zip(&single) {
        assert_eq!(&a[0], &b[0]);
        // The first fold of each cell is the single fold's task with the same budget and
        // seed: where it fails, the sequence fails at fold 1 for the same reason; where the
        // sequence plans, so does the single fold, with fewer states.
        if &b[3] == "false" {
            assert_eq!(&a[3], "false");
            assert_eq!(&a[4], format!("fold 1 of 2: {}", &b[4]), "x_f {}", &a[0]);
        }
        if &a[3] == "true" {
            feasible += 1;
            assert_eq!(&b[3], "true");
            assert!(a[6].parse::<u64>().unwrap() > b[6].parse::<u64>().unwrap());
        } else {
            assert!(a[4].starts_with("fold "), "{}", &a[4]);
        }
    }
    // The problem's own line plans (the main job's figure).
    let at = seq.iter().find(|r| &r[0] == "0.4").unwrap();
    assert_eq!(&at[3], "true", "{}", &at[4]);
    assert!(feasible >= 1);
    let picture = std::fs::read_to_string(&svg).unwrap();
    assert!(picture.contains("after fold 2: 0.148 x 0.360 m, 4 layers"));
    // The volume of a sequence: its point at the problem's near side and yaw is that cell
    // of the sweep (the same task, budget and seed); a yawed point turns every line.
    let points = tmp("sequence-volume.csv");
    let (code, _, err) = run_fold_plan(&[
        "sweep",
        "volume",
        "--robot",
        "robots/clopema.urdf",
        "--problem",
        "problems/towel-quarters.toml",
        "--x-f",
        "0.4:0.5",
        "--near-side",
        "0.8:0.85",
        "--yaw",
        "0:7.5",
        "--tolerance",
        "0.1,0.05,7.5",
        "--levels",
        "0",
        "--cases",
        "3",
        "--out",
        points.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&points).unwrap();
    let rows: Vec<csv::StringRecord> = csv::Reader::from_reader(text.as_bytes())
        .records()
        .map(|r| r.unwrap())
        .collect();
    assert_eq!(rows.len(), 8);
    let here = rows
        .iter()
        .find(|r| &r[0] == "0.4" && &r[1] == "0.8" && r[2].parse::<f64>().unwrap() == 0.0)
        .unwrap();
    assert_eq!((&here[5], &here[6], &here[8]), (&at[3], &at[4], &at[6]));
    for r in &rows {
        assert!(&r[5] == "true" || r[6].starts_with("fold "), "{:?}", r);
    }
    // The IK baseline plans single folds only.
    let (code, _, err) = run_fold_plan(&[
        "sweep",
        "--robot",
        "robots/clopema.urdf",
        "--problem",
        "problems/towel-quarters.toml",
        "--x-f",
        "0.4:0.4:0.1",
        "--planner",
        "ik",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("the IK baseline plans single folds"), "{err}");
}

#[test]
fn the_bench_times_each_fold() {
    let (code, stdout, err) = run_fold_plan(
        &[
            &["bench", "fold"][..],
            &QUARTERS,
            &["--runs", "2", "--json"],
        ]
        .concat(),
    );
    assert_eq!(code, 0, "{stdout} {err}");
    let v: Value = serde_json::from_str(stdout.trim()).unwrap();
    assert_eq!(v["solved"], 2, "{v}");
    let folds = v["folds"].as_array().unwrap();
    assert_eq!(folds.len(), 2);
    let mut total = [0.0; 2];
    for fold in folds {
        assert_eq!(fold["runs"], 2);
        assert!(f(&fold["min_s"]) > 0.0 && f(&fold["min_s"]) <= f(&fold["max_s"]));
        total[0] += f(&fold["min_s"]);
        total[1] += f(&fold["max_s"]);
    }
    // Each run's whole time is the sum of its folds' times.
    assert!(
        f(&v["min_s"]) >= total[0] - 1e-9 && f(&v["max_s"]) <= total[1] + 1e-9,
        "{v}"
    );
}

#[test]
fn three_folds_plan_on_yumi_and_the_third_grasps_the_turned_over_loop() {
    let out = tmp("eighths.json");
    let html = tmp("eighths.html");
    let (code, stdout, err) = run_fold_plan(&[
        "--robot",
        "robots/yumi/yumi.urdf",
        "--problem",
        "problems/yumi-napkin-eighths.toml",
        "--out",
        out.to_str().unwrap(),
        "--html",
        html.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stdout} {err}");
    let (code, vout, verr) = run_fold_plan(&[
        "verify",
        out.to_str().unwrap(),
        "--robot",
        "robots/yumi/yumi.urdf",
    ]);
    assert_eq!(code, 0, "{vout} {verr}");
    assert!(vout.contains("valid (a fold sequence of 3 folds"), "{vout}");
    let doc = json_file(&out);
    let seq = doc["sequence"].as_array().unwrap();
    let layers: Vec<u64> = seq
        .iter()
        .map(|s| s["moving_part"]["layers"].as_u64().unwrap())
        .collect();
    assert_eq!(layers, [1, 2, 4]);
    // Fold 1's loop: h_m of the 0.40 m napkin. Fold 2 (across) grasps the edge y = -0.12,
    // one corner on that loop, one on two layers. Fold 3 grasps the loop where fold 2 laid
    // it: turned over onto the two layers that stayed, 2 mm higher.
    let loop1 = hm(5.8e4, &Strip::new(0.40, 0.24, 0.001).unwrap()).unwrap();
    let heights = |k: usize| -> Vec<f64> {
        seq[k]["moving_part"]["grasp_corners"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| f(&c["stack_height"]))
            .collect()
    };
    let mut h2 = heights(1);
    h2.sort_by(f64::total_cmp);
    assert!(
        (h2[0] - 0.002).abs() < 1e-12 && (h2[1] - loop1).abs() < 1e-12,
        "{h2:?}"
    );
    for h in heights(2) {
        assert!((h - (loop1 + 0.002)).abs() < 1e-12, "{h}");
    }
    // Each gripper's corner: in fold 2 the gripper that grasps nearer the body (smaller
    // base x, by the robot's kinematics at its first grasp state) takes fold 1's loop
    // (x = 0.38 m), the other the two layers at x = 0.58 m.
    let scene = scene_of(&std::fs::read_to_string(&html).unwrap());
    let states = doc["states"].as_array().unwrap();
    let from = seq[1]["states"][0].as_u64().unwrap() as usize;
    let grasp = (from..states.len())
        .find(|&i| states[i]["step"] == "grasp")
        .unwrap();
    let grippers = seq[1]["moving_part"]["grippers"].as_array().unwrap();
    let mut by_x: Vec<(f64, f64)> = grippers
        .iter()
        .map(|g| {
            let track = scene["grippers"]
                .as_array()
                .unwrap()
                .iter()
                .find(|t| t["name"] == g["name"])
                .unwrap();
            (f(&track["path"][grasp][0]), f(&g["stack_height"]))
        })
        .collect();
    by_x.sort_by(|a, b| a.0.total_cmp(&b.0));
    assert!(
        (by_x[0].0 - 0.38).abs() < 0.02 && (by_x[1].0 - 0.58).abs() < 0.02,
        "{by_x:?}"
    );
    assert!(
        (by_x[0].1 - loop1).abs() < 1e-12 && (by_x[1].1 - 0.002).abs() < 1e-12,
        "{by_x:?}"
    );
}

#[test]
fn a_gripper_that_opens_less_than_the_stack_cannot_take_it() {
    // towel-quarters with a gripper opening: fold 2 grasps fold 1's loop, 24.0 mm high.
    let text = std::fs::read_to_string("problems/towel-quarters.toml").unwrap();
    let with = |opening: &str| {
        let t = text.replace(
            "corner = \"far\"\n",
            &format!("corner = \"far\"\nopening = {opening}\n"),
        );
        let file = tmp(&format!("quarters-opening-{opening}.toml"));
        std::fs::write(&file, t).unwrap();
        file
    };
    let run = |file: &std::path::Path, out: &std::path::Path| {
        run_fold_plan(&[
            "--robot",
            "robots/clopema.urdf",
            "--problem",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
    };
    // 20 mm: fold 2 is infeasible before anything is planned, and nothing is written.
    let out = tmp("opening-20.json");
    let (code, _, err) = run(&with("0.02"), &out);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("fold 2 of 2: gripper 'r1' opens 20.0 mm")
            && err.contains("far corner is 24.0 mm high"),
        "{err}"
    );
    assert!(!out.exists());
    // 30 mm: it plans, and the file says what each gripper took.
    let out = tmp("opening-30.json");
    let (code, stdout, err) = run(&with("0.03"), &out);
    assert_eq!(code, 0, "{stdout} {err}");
    let doc = json_file(&out);
    let loop1 = hm(5.8e4, &Strip::new(0.59, 0.36, 0.001).unwrap()).unwrap();
    for g in doc["sequence"][1]["moving_part"]["grippers"]
        .as_array()
        .unwrap()
    {
        assert!((f(&g["stack_height"]) - loop1).abs() < 1e-12, "{g}");
    }
    // Narrower than the garment itself: bad input.
    let (code, _, err) = run(&with("0.0005"), &tmp("opening-05.json"));
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("no wider than the garment"), "{err}");
}

#[test]
fn a_linear_or_circular_later_fold_is_raised_onto_the_stack() {
    // Fold 2 on the circular path, which lays the edge at its grasp's height: its landing
    // is raised by the two layers beneath, and the grippers end 2 mm up.
    let text = std::fs::read_to_string("problems/towel-quarters.toml").unwrap();
    let text = text.replace(
        "x_f = 0.5475\ny_f = -0.98\nyaw = 0.0\n",
        "x_f = 0.5475\ny_f = -0.98\nyaw = 0.0\npath = \"circular\"\n",
    );
    assert!(text.contains("path = \"circular\""));
    let problem = tmp("quarters-circular.toml");
    std::fs::write(&problem, text).unwrap();
    let (out, html) = (tmp("circular.json"), tmp("circular.html"));
    let (code, stdout, err) = run_fold_plan(&[
        "--robot",
        "robots/clopema.urdf",
        "--problem",
        problem.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--html",
        html.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stdout} {err}");
    let plan = json_file(&out);
    assert_eq!(plan["sequence"][1]["problem"]["fold"]["path"], "circular");
    assert!((f(&plan["sequence"][1]["moving_part"]["landing_height"]) - 0.002).abs() < 1e-12);
    let scene = scene_of(&std::fs::read_to_string(&html).unwrap());
    for r in rises(&plan, &scene, 1) {
        assert!((r - 0.002).abs() < 2e-5, "the grippers rise {r} m");
    }
    // The joined file verifies with the landing recomputed from the problem.
    let (code, vout, verr) = run_fold_plan(&[
        "verify",
        out.to_str().unwrap(),
        "--robot",
        "robots/clopema.urdf",
    ]);
    assert_eq!(code, 0, "{vout} {verr}");
}

#[test]
fn a_moved_sequence_keeps_its_lines_on_the_garment() {
    use fold_plan::fold::sequence::stacks;
    use fold_plan::task::FoldSpec;
    let spec = FoldSpec::from_file("problems/towel-quarters.toml").unwrap();
    let base = stacks(&spec).unwrap();
    let close = |a: &[fold_plan::garment::GarmentStack]| {
        a.len() == base.len()
            && a.iter().zip(&base).all(|(s, b)| {
                s.layers == b.layers
                    && (0..2).all(|k| {
                        s.cuts[k].len() == b.cuts[k].len()
                            && s.cuts[k]
                                .iter()
                                .zip(&b.cuts[k])
                                .all(|(x, y)| (x - y).abs() < 1e-12)
                    })
            })
    };
    // As a sweep cell moves it: the line, the near side, the yaw, and all three.
    let moves: [&dyn Fn(&mut FoldSpec); 4] = [
        &|s| s.fold.x_f += 0.1,
        &|s| s.garment.near_side += 0.05,
        &|s| s.fold.yaw = 0.3,
        &|s| {
            s.fold.x_f -= 0.2;
            s.garment.near_side -= 0.03;
            s.fold.yaw = -0.5;
        },
    ];
    for (k, change) in moves.iter().enumerate() {
        let mut moved = spec.clone();
        let before = moved.fold_frame();
        change(&mut moved);
        let mut carried = moved.clone();
        carried.carry_later_folds(&before);
        assert!(close(&stacks(&carried).unwrap()), "move {k}");
        // The same garment in the garment's frame, so the moved lines are where they were on
        // it; left in place instead, they fold another garment or none (except along their
        // own direction: moving the towel along y leaves fold 2's line x = 0.5475 m on it,
        // and the carried point moves with the towel).
        if k == 1 {
            let (a, b) = (&spec.later_folds[0], &carried.later_folds[0]);
            assert!((b.y_f - (a.y_f - 0.05)).abs() < 1e-12 && (b.x_f - a.x_f).abs() < 1e-12);
            continue;
        }
        let left = stacks(&moved);
        assert!(left.is_err() || !close(&left.unwrap()), "move {k}");
    }
}
