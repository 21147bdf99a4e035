//! Bad fold problems and overrides: each a clear error naming the key or value.

mod common;

use std::sync::Arc;

use fold_plan::task::{build_path, FoldSpec, FoldTask, PathKind, TOWEL_TOML};

fn parse_err(text: &str) -> String {
    FoldSpec::from_toml_str(text, "bad.toml")
        .unwrap_err()
        .to_string()
}

#[test]
fn shipped_problems_parse() {
    let towel = FoldSpec::towel();
    assert_eq!(towel.grippers.len(), 2);
    assert_eq!(towel.garment.length, 0.59);
    let dir = env!("CARGO_MANIFEST_DIR");
    let denim = FoldSpec::from_file(format!("{dir}/problems/denim-strip.toml")).unwrap();
    assert_eq!(denim.grippers.len(), 1);
    assert_eq!(
        (denim.garment.length, denim.garment.width, denim.garment.eta),
        (0.525, 0.11, 3e4)
    );
}

#[test]
fn malformed_toml_names_file_line_and_column() {
    let e = parse_err("name = \"x\"\n[table\ncentre = [0, 0]\n");
    assert!(e.contains("bad.toml") && e.contains("line 2"), "{e}");
}

#[test]
fn unknown_key_names_file_line_and_column() {
    let text = TOWEL_TOML.replace("top_z = 0.777", "top_z = 0.777\nheight = 1.0");
    let e = parse_err(&text);
    assert!(
        e.contains("bad.toml")
            && e.contains("height")
            && e.contains("line")
            && e.contains("column"),
        "{e}"
    );
}

#[test]
fn negative_sizes_and_non_positive_eta_are_refused() {
    for (from, to, key) in [
        ("length = 0.59", "length = -0.59", "garment.length"),
        ("width = 0.36", "width = 0", "garment.width"),
        ("eta = 5.8e4", "eta = 0.0", "garment.eta"),
        ("eta = 5.8e4", "eta = -3.0", "garment.eta"),
        ("size = [2.4, 0.9]", "size = [2.4, -0.9]", "table.size[1]"),
        ("thickness = 0.001", "thickness = 0.2", "garment.thickness"),
        ("tolerance = 1e-6", "tolerance = 0.0", "planner.tolerance"),
        (
            "azimuth_fixed = 0.0",
            "azimuth_fixed = 3.0",
            "relax.azimuth_fixed",
        ),
    ] {
        assert!(TOWEL_TOML.contains(from), "{from}");
        let e = parse_err(&TOWEL_TOML.replacen(from, to, 1));
        assert!(e.contains(key) && e.contains("bad.toml"), "{to}: {e}");
    }
}

#[test]
fn command_line_overrides_are_checked_and_eta_needs_the_physics_path() {
    // The text syntax itself is unit-tested beside the parser (src/cli/syntax.rs); here,
    // that a bad override stops the command with exit 2 and names the option.
    let run = common::run_fold_plan;
    let base = ["task", "--robot", "robots/clopema.urdf", "--tries", "1"];
    for (extra, needles) in [
        (
            &["--fold", "x_f=abc"][..],
            &["--fold", "'abc' is not a number"][..],
        ),
        (&["--relax", "azimuth,twist"], &["--relax", "'twist'"]),
        (&["--eta", "-1"], &["--eta", "garment.eta"]),
        (
            &["--path", "linear", "--eta", "3e4"],
            &["--eta 3e4", "linear path does not use eta"],
        ),
        (&["--path", "spline"], &["--path", "'spline'"]),
    ] {
        let (code, _, err) = run(&[&base[..], extra].concat());
        assert_eq!(code, 2, "{extra:?}: {err}");
        for n in needles {
            assert!(err.contains(n), "{extra:?}: {err}");
        }
    }
    assert_eq!("circular".parse::<PathKind>(), Ok(PathKind::Circular));
    assert!("spline"
        .parse::<PathKind>()
        .unwrap_err()
        .contains("'spline'"));
}

#[test]
fn gripper_frame_missing_from_urdf() {
    let robot = Arc::new(common::clopema());
    let text = TOWEL_TOML.replace("frame = \"r1_ee\"", "frame = \"r1_tcp\"");
    let mut spec = FoldSpec::from_toml_str(&text, "t.toml").unwrap();
    spec.fold.path = PathKind::Circular;
    let path = build_path(&spec).unwrap();
    let e = FoldTask::new(robot, &fold_plan::robot::Srdf::empty("test"), spec, path)
        .unwrap_err()
        .to_string();
    assert!(e.contains("gripper 'r1'") && e.contains("'r1_tcp'"), "{e}");
}

#[test]
fn task_command_exit_codes() {
    let run = common::run_fold_plan;
    let base = [
        "task",
        "--robot",
        "robots/clopema.urdf",
        "--path",
        "circular",
        "--tries",
        "20",
    ];
    let (code, _, err) = run(&[&base[..], &["--fold", "x_f=0.4,foo=1"]].concat());
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("unknown key 'foo'"), "{err}");
    let (code, _, err) = run(&[&base[..], &["--problem", "problems/nope.toml"]].concat());
    assert_eq!(code, 2);
    assert!(err.contains("problems/nope.toml"), "{err}");
    // Out of reach: a table 8 m long, so that the garment at x_f = 3 m still lies on it.
    let long = common::on_long_table(fold_plan::task::TOWEL_TOML, "long.toml");
    let (code, out, err) = run(&[
        &base[..],
        &[
            "--problem",
            long.to_str().unwrap(),
            "--fold",
            "x_f=3.0",
            "--json",
        ],
    ]
    .concat());
    assert_eq!(code, 1, "{out} {err}");
    assert!(
        err.contains("no valid start") && err.contains("out of reach"),
        "{err}"
    );
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["ambient_dim"], 19);
    assert_eq!(v["manifold_dim"], 7);
    assert_eq!(v["start"]["valid"], 0);
    assert_eq!(v["start"]["tries"], 20);
    assert_eq!(v["steps"].as_array().unwrap().len(), 4);
    assert_eq!(v["steps"][2]["name"], "fold");
    assert!(v["steps"][2]["locked"]
        .as_array()
        .unwrap()
        .iter()
        .any(|n| n == "r1_azimuth"));
}

/// A task is built from its spec and a fold path; a path made for another model, another
/// moving length or another eta is refused, not silently used.
#[test]
fn a_fold_path_that_is_not_the_problems_is_refused() {
    let robot = Arc::new(common::clopema());
    let allowed = fold_plan::robot::Srdf::empty("test");
    let spec = FoldSpec::towel();
    assert_eq!(spec.fold.path, PathKind::Physics);
    let right = build_path(&spec).unwrap();
    assert!(FoldTask::new(robot.clone(), &allowed, spec.clone(), right.clone()).is_ok());
    // The same physics path for a garment of another eta.
    let mut other = spec.clone();
    other.garment.eta *= 2.0;
    let e = FoldTask::new(robot.clone(), &allowed, other, right.clone())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("garment.eta") && e.contains("solved for eta"),
        "{e}"
    );
    // A circular path for a problem that asks for the physics one.
    let mut circular = spec.clone();
    circular.fold.path = PathKind::Circular;
    let wrong_kind = build_path(&circular).unwrap();
    let e = FoldTask::new(robot.clone(), &allowed, spec.clone(), wrong_kind)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("fold.path = physics") && e.contains("Circular"),
        "{e}"
    );
    // A circular path of another moving length.
    let mut longer = circular.clone();
    longer.fold.moving_length = Some(0.2);
    let short = build_path(&longer).unwrap();
    let e = FoldTask::new(robot, &allowed, circular, short)
        .unwrap_err()
        .to_string();
    assert!(e.contains("moving length"), "{e}");
}

#[test]
fn the_table_is_a_slab_at_any_height_with_optional_legs() {
    // A pedestal robot: the table top 0.2 m below the root frame, 4 cm thick, with legs.
    let text = TOWEL_TOML.replace(
        "top_z = 0.777",
        "top_z = -0.2\nthickness = 0.04\nlegs = { width = 0.06, floor_z = -0.9, inset = 0.02 }",
    );
    let spec = FoldSpec::from_toml_str(&text, "slab.toml").unwrap();
    let objects = spec.table.objects().unwrap();
    assert_eq!(objects.len(), 5);
    assert_eq!(objects[0].name, "table");
    let top = &objects[0].pose_root_shape.translation.vector;
    assert!((top.z - (-0.22)).abs() < 1e-12, "{top:?}");
    // Legs under the corners: centred 2 cm + 3 cm inside each edge, from the slab's
    // underside (-0.24) down to -0.9.
    for leg in &objects[1..] {
        let p = leg.pose_root_shape.translation.vector;
        assert!((p.x.abs() - (1.2 - 0.05)).abs() < 1e-12, "{p:?}");
        assert!(((p.y + 1.2).abs() - (0.45 - 0.05)).abs() < 1e-12, "{p:?}");
        assert!((p.z - (-0.24 - 0.9) / 2.0).abs() < 1e-12, "{p:?}");
    }
    // The fold frame sits on the top.
    let path = build_path(&spec).unwrap();
    let task = FoldTask::new(
        Arc::new(common::clopema()),
        &fold_plan::robot::Srdf::empty("test"),
        spec,
        path,
    );
    // The table's five objects are the task's environment; the fingers' object is the top.
    let task = task.unwrap();
    assert_eq!(task.collision().environment().len(), 5);
    assert_eq!(task.collision().object_index("table"), Some(0));
    // A top at or below z = 0 needs its thickness; legs must reach below the slab.
    let e = parse_err(&TOWEL_TOML.replace("top_z = 0.777", "top_z = -0.2"));
    assert!(e.contains("table.thickness"), "{e}");
    let e = parse_err(&TOWEL_TOML.replace(
        "top_z = 0.777",
        "top_z = 0.777\nlegs = { width = 0.06, floor_z = 0.9 }",
    ));
    assert!(e.contains("table.legs.floor_z = 0.9"), "{e}");
}

#[test]
fn a_garment_off_the_table_is_bad_input() {
    // Folding line 1 m along x: the towel's far half hangs 9.5 cm past the table's end.
    let (code, _, err) = common::run_fold_plan(&[
        "task",
        "--robot",
        "robots/clopema.urdf",
        "--fold",
        "x_f=1.0",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("not on the table") && err.contains("0.095 m outside"),
        "{err}"
    );
    // The table moved 3 m away (the garment in mid-air).
    let text = TOWEL_TOML.replace("centre = [0.0, -1.2]", "centre = [0.0, -4.2]");
    let spec = FoldSpec::from_toml_str(&text, "far.toml").unwrap();
    let path = build_path(&spec).unwrap();
    let e = FoldTask::new(
        Arc::new(common::clopema()),
        &common::clopema_srdf(&common::clopema()),
        spec,
        path,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("not on the table"), "{e}");
    // On the table at the default fold: fine.
    let spec = FoldSpec::towel();
    let path = build_path(&spec).unwrap();
    assert!(FoldTask::new(
        Arc::new(common::clopema()),
        &common::clopema_srdf(&common::clopema()),
        spec,
        path
    )
    .is_ok());
}
