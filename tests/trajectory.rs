//! The timed plan as a robot controller receives it: the `--format ros` file read the way
//! a trajectory controller reads a trajectory_msgs/JointTrajectory, with the limits taken
//! straight from the robot's own files (the URDF's `<limit velocity>` through urdf-rs,
//! MoveIt's joint_limits.yaml through serde-saphyr), not from fold-plan's model of them.
//!
//! Checked per plan: every point well formed (a position, velocity and acceleration per joint;
//! time_from_start with int32 secs and 0 <= nsecs < 1e9, strictly increasing), finite
//! differences of the positions within the velocity and acceleration limits (3 % of
//! numerical slack), the stated velocities and accelerations within the limits and the
//! stated velocities those of the positions.
//!
//! Not asserted, only measured (docs/planner.md): the quintic a controller interpolates
//! between two points from their positions, velocities and accelerations. TOPP-RA's
//! acceleration jumps at its switching points, and no single acceleration per point
//! represents a jump, so the quintic overshoots there.

use std::collections::BTreeMap;

mod common;

/// Relative slack of every limit check here.
const SLACK: f64 = 0.03;

struct Limits {
    velocity: Vec<f64>,
    acceleration: Vec<f64>,
}

/// A robot's own files, relative to the repository, and its joint count.
struct RobotFiles {
    urdf: &'static str,
    joint_limits: &'static str,
    joints: usize,
}

const CLOPEMA: RobotFiles = RobotFiles {
    urdf: "robots/clopema.urdf",
    joint_limits: "robots/clopema.joint_limits.yaml",
    joints: 13,
};

const DUAL_PANDA: RobotFiles = RobotFiles {
    urdf: "robots/dual_panda/dual_panda.urdf",
    joint_limits: "robots/dual_panda/dual_panda.joint_limits.yaml",
    joints: 16,
};

/// The limits of `names` from the robot's URDF and joint_limits.yaml.
fn limits(robot: &RobotFiles, names: &[String]) -> Limits {
    let root = env!("CARGO_MANIFEST_DIR");
    let urdf = urdf_rs::read_file(format!("{root}/{}", robot.urdf)).expect("the URDF parses");
    let velocity: BTreeMap<String, f64> = urdf
        .joints
        .iter()
        .map(|j| (j.name.clone(), j.limit.velocity))
        .collect();
    let yaml = std::fs::read_to_string(format!("{root}/{}", robot.joint_limits)).unwrap();
    #[derive(serde::Deserialize)]
    struct Entry {
        has_acceleration_limits: bool,
        max_acceleration: Option<f64>,
    }
    #[derive(serde::Deserialize)]
    struct File {
        joint_limits: BTreeMap<String, Entry>,
    }
    let file: File = serde_saphyr::from_str(&yaml).expect("joint_limits.yaml parses");
    Limits {
        velocity: names.iter().map(|n| velocity[n]).collect(),
        acceleration: names
            .iter()
            .map(|n| match &file.joint_limits[n] {
                // The Panda's fingers: held still by the plan.
                e if !e.has_acceleration_limits => f64::INFINITY,
                e => e.max_acceleration.unwrap(),
            })
            .collect(),
    }
}

struct Point {
    q: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    t: f64,
}

/// The points of a JointTrajectory file, checked for form.
fn read_ros(path: &std::path::Path, joints: usize) -> (Vec<String>, Vec<Point>) {
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let names: Vec<String> = v["joint_names"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap().to_string())
        .collect();
    assert_eq!(names.len(), joints);
    let list = |p: &serde_json::Value, key: &str| -> Vec<f64> {
        let a = p[key].as_array().unwrap_or_else(|| panic!("no {key}"));
        assert_eq!(a.len(), joints, "{key}");
        a.iter().map(|x| x.as_f64().unwrap()).collect()
    };
    let mut points = Vec::new();
    for p in v["points"].as_array().unwrap() {
        let secs = p["time_from_start"]["secs"].as_i64().unwrap();
        let nsecs = p["time_from_start"]["nsecs"].as_i64().unwrap();
        assert!((0..=i32::MAX as i64).contains(&secs), "secs {secs}");
        assert!((0..1_000_000_000).contains(&nsecs), "nsecs {nsecs}");
        points.push(Point {
            q: list(p, "positions"),
            v: list(p, "velocities"),
            a: list(p, "accelerations"),
            t: secs as f64 + nsecs as f64 * 1e-9,
        });
    }
    assert!(points.len() > 100, "{} points", points.len());
    assert_eq!(points[0].t, 0.0);
    for w in points.windows(2) {
        assert!(w[1].t > w[0].t, "time does not increase at {} s", w[0].t);
    }
    (names, points)
}

/// The largest ratio to its limit of each quantity: (finite-difference velocity,
/// finite-difference acceleration, stated velocity, stated acceleration, controller's
/// quintic acceleration), and the largest mismatch of a stated velocity with the
/// positions, relative to the joint's velocity limit.
fn ratios(points: &[Point], lim: &Limits) -> [f64; 6] {
    let mut r = [0.0f64; 6];
    let n = lim.velocity.len();
    for w in points.windows(2) {
        let h = w[1].t - w[0].t;
        for j in 0..n {
            let v = (w[1].q[j] - w[0].q[j]) / h;
            r[0] = r[0].max(v.abs() / lim.velocity[j]);
            // The controller's quintic between the two points, at 20 interior instants.
            for k in 1..20 {
                let a = quintic_acceleration(&w[0], &w[1], j, k as f64 / 20.0);
                r[4] = r[4].max(a.abs() / lim.acceleration[j]);
            }
        }
    }
    for w in points.windows(3) {
        let (h1, h2) = (w[1].t - w[0].t, w[2].t - w[1].t);
        for j in 0..n {
            let (v1, v2) = ((w[1].q[j] - w[0].q[j]) / h1, (w[2].q[j] - w[1].q[j]) / h2);
            let a = 2.0 * (v2 - v1) / (h1 + h2);
            r[1] = r[1].max(a.abs() / lim.acceleration[j]);
            // The derivative at the middle point to second order, against the stated one,
            // allowing what the acceleration limit lets the velocity change in a step.
            let fd = (h2 * v1 + h1 * v2) / (h1 + h2);
            let allowed = lim.acceleration[j] * h1.max(h2);
            let miss = ((w[1].v[j] - fd).abs() - allowed).max(0.0);
            r[5] = r[5].max(miss / lim.velocity[j]);
        }
    }
    for p in points {
        for j in 0..n {
            r[2] = r[2].max(p.v[j].abs() / lim.velocity[j]);
            r[3] = r[3].max(p.a[j].abs() / lim.acceleration[j]);
        }
    }
    r
}

/// The acceleration of joint j at tau (0..1) of the quintic that meets both points'
/// position, velocity and acceleration.
fn quintic_acceleration(a: &Point, b: &Point, j: usize, tau: f64) -> f64 {
    let h = b.t - a.t;
    // q(tau) = sum c_k tau^k with q, q', q'' matching at tau = 0 and 1 (derivatives in tau).
    let (p0, v0, a0) = (a.q[j], a.v[j] * h, a.a[j] * h * h);
    let (p1, v1, a1) = (b.q[j], b.v[j] * h, b.a[j] * h * h);
    let c3 = 10.0 * (p1 - p0) - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1;
    let c4 = -15.0 * (p1 - p0) + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1;
    let c5 = 6.0 * (p1 - p0) - 3.0 * v0 - 3.0 * v1 - 0.5 * a0 + 0.5 * a1;
    let d2 = a0 + 6.0 * c3 * tau + 12.0 * c4 * tau * tau + 20.0 * c5 * tau.powi(3);
    d2 / (h * h)
}

fn plan_ros(args: &[&str], joints: usize) -> (Vec<String>, Vec<Point>) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("plan-ros.json");
    let (code, stdout, err) = common::run_fold_plan(
        &[
            args,
            &["--format", "ros", "--out", out.to_str().unwrap(), "--quiet"],
        ]
        .concat(),
    );
    assert_eq!(code, 0, "{args:?}: {stdout}\n{err}");
    read_ros(&out, joints)
}

fn check(label: &str, points: &[Point], names: &[String], robot: &RobotFiles) -> [f64; 6] {
    let lim = limits(robot, names);
    let r = ratios(points, &lim);
    let what = [
        "finite-difference velocity",
        "finite-difference acceleration",
        "stated velocity",
        "stated acceleration",
    ];
    for (k, w) in what.iter().enumerate() {
        assert!(
            r[k] <= 1.0 + SLACK,
            "{label}: {w} at {:.3} of its limit",
            r[k]
        );
    }
    assert!(
        r[5] <= SLACK,
        "{label}: a stated velocity misses its positions by {:.3} of the limit",
        r[5]
    );
    r
}

/// The main job, seeds 1 to 5, at the timing's own grid.
#[test]
fn the_main_job_is_within_the_limits_as_a_controller_reads_it() {
    for seed in 1..=5 {
        let s = seed.to_string();
        let (names, points) = plan_ros(
            &[
                "--robot",
                "robots/clopema.urdf",
                "--fold",
                "x_f=0.4",
                "--seed",
                &s,
            ],
            CLOPEMA.joints,
        );
        let r = check(&format!("seed {seed}"), &points, &names, &CLOPEMA);
        eprintln!(
            "seed {seed}: {} points, ratios to the limits: fd v {:.3}, fd a {:.3}, stated v {:.3}, stated a {:.3}, controller quintic a {:.3}",
            points.len(), r[0], r[1], r[2], r[3], r[4]
        );
        // The timing uses the limits: some joint comes near its acceleration limit.
        assert!(
            r[1] > 0.8,
            "seed {seed}: accelerations reach only {:.2} of the limit",
            r[1]
        );
    }
}

/// The dual Panda's towel fold with MoveIt's Panda acceleration limits, found beside its
/// URDF: within them as a controller reads the file (without the file its plan's
/// finite-difference accelerations reached 279 rad/s^2).
#[test]
fn the_dual_panda_is_within_moveit_s_limits() {
    let (names, points) = plan_ros(
        &[
            "--robot",
            DUAL_PANDA.urdf,
            "--problem",
            "problems/panda-towel.toml",
        ],
        DUAL_PANDA.joints,
    );
    let r = check("dual Panda", &points, &names, &DUAL_PANDA);
    eprintln!(
        "dual Panda: {} points, ratios to the limits: fd v {:.3}, fd a {:.3}",
        points.len(),
        r[0],
        r[1]
    );
    assert!(
        r[1] > 0.8,
        "accelerations reach only {:.2} of the limit",
        r[1]
    );
}

/// The denim strip (circular path) at the timing's grid, and the towel sampled at 100 Hz:
/// within each step the points are 10 ms apart.
#[test]
fn the_denim_strip_and_a_controller_rate_are_within_the_limits() {
    let (names, points) = plan_ros(
        &[&common::DENIM[..], &["--seed", "3"]].concat(),
        CLOPEMA.joints,
    );
    check("denim", &points, &names, &CLOPEMA);
    let (names, points) = plan_ros(
        &[
            "--robot",
            "robots/clopema.urdf",
            "--fold",
            "x_f=0.4",
            "--seed",
            "1",
            "--rate",
            "100",
        ],
        CLOPEMA.joints,
    );
    check("towel at 100 Hz", &points, &names, &CLOPEMA);
    let steps: Vec<f64> = points.windows(2).map(|w| w[1].t - w[0].t).collect();
    let at_rate = steps.iter().filter(|&&h| (h - 0.01).abs() < 1e-8).count();
    // Only a step's last interval is shorter (each step ends at its own time).
    assert!(
        at_rate + 4 >= steps.len(),
        "{at_rate} of {} steps are 10 ms",
        steps.len()
    );
    assert!(steps.iter().all(|&h| h <= 0.01 + 1e-8));
}

/// Bad rates are refused with exit 2, naming the option.
#[test]
fn a_rate_that_is_not_positive_is_refused() {
    for bad in ["0", "-5", "nan", "inf"] {
        let rate = format!("--rate={bad}");
        let (code, _, err) =
            common::run_fold_plan(&["--robot", "robots/clopema.urdf", "--fold", "x_f=0.4", &rate]);
        assert_eq!(code, 2, "--rate {bad}: {err}");
        assert!(err.contains("--rate"), "{err}");
    }
}
