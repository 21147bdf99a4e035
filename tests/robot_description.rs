//! Robots described the way the ecosystem describes them: URDF meshes reduced to convex
//! hulls, `package://` resolution, mimic joints, the MoveIt SRDF (home state, joints no
//! gripper needs), relaxation joints named by the problem.

use std::path::PathBuf;
use std::sync::Arc;

use fold_plan::fold::{plan_fold, FoldPlanOptions};
use fold_plan::robot::mesh::resolve_uri;
use fold_plan::robot::{FkData, Geometry, PackagePaths, Robot, Srdf};
use fold_plan::task::{build_path, FoldSpec, FoldTask, PathKind};
use nalgebra::{DMatrix, Point3};
use parry3d_f64::query::PointQuery;

mod common;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn yumi() -> Robot {
    Robot::from_urdf_file_with(
        root().join("robots/yumi/yumi.urdf"),
        &PackagePaths::only(vec![root().join("robots/yumi")]),
    )
    .expect("the published YuMi loads")
}

/// Every vertex of every collision mesh, read again with mesh-loader, lies in the hull
/// parry built from the loaded model grown by its margin (micrometres), and the hull's vertices are mesh
/// vertices (the hull is the tightest convex set, not an inflated one).
#[test]
fn mesh_hulls_contain_their_meshes() {
    let robot = yumi();
    let mut checked = 0;
    let mut decomposed = 0;
    for link in robot.links() {
        for c in &link.collision {
            let Geometry::Mesh(m) = &c.geometry else {
                continue;
            };
            let scene = mesh_loader::Loader::default().load(&m.path).unwrap();
            let raw: Vec<Point3<f64>> = scene
                .meshes
                .iter()
                .flat_map(|mesh| mesh.vertices.iter())
                .map(|v| Point3::new(v[0] as f64, v[1] as f64, v[2] as f64))
                .collect();
            assert_eq!(raw.len(), m.mesh_vertices, "{}", m.uri);
            let pts: Vec<parry3d_f64::math::Vector> = m
                .hull
                .iter()
                .map(|p| parry3d_f64::math::Vector::new(p.x, p.y, p.z))
                .collect();
            // The collision shape is the hull grown by its margin (a rounded hull): a mesh
            // vertex is inside when its distance to the bare hull is within the margin.
            let hull = parry3d_f64::shape::ConvexPolyhedron::from_convex_hull(&pts).unwrap();
            let pose = parry3d_f64::math::Pose::identity();
            // The hull is built from one vertex per HULL_GRID cell: it lies within a cell
            // diagonal of the exact hull, and the margin grows it back over every vertex.
            let bound = 3f64.sqrt() * fold_plan::robot::mesh::HULL_GRID + 1e-6;
            assert!(m.margin <= bound, "{}: margin {} m", m.uri, m.margin);
            // (For a decomposed mesh the parts are the shape: checked below.)
            for p in raw.iter().filter(|_| m.parts.is_empty()) {
                let d = hull.distance_to_point(
                    &pose,
                    parry3d_f64::math::Vector::new(p.x, p.y, p.z),
                    true,
                );
                assert!(
                    d <= m.margin + 1e-12,
                    "{}: vertex {p:?} is {d} m outside its hull (margin {})",
                    m.uri,
                    m.margin
                );
            }
            // And the shape the collision model uses holds them (parry's own test): the
            // rounded hull, or for a concave mesh the union of its rounded parts.
            let shapes: Vec<parry3d_f64::shape::SharedShape> = if m.parts.is_empty() {
                vec![
                    parry3d_f64::shape::SharedShape::round_convex_hull(&pts, m.margin.max(1e-15))
                        .unwrap(),
                ]
            } else {
                decomposed += 1;
                m.parts
                    .iter()
                    .map(|part| {
                        let pp: Vec<_> = part
                            .iter()
                            .map(|p| parry3d_f64::math::Vector::new(p.x, p.y, p.z))
                            .collect();
                        parry3d_f64::shape::SharedShape::round_convex_hull(&pp, m.margin.max(1e-15))
                            .unwrap()
                    })
                    .collect()
            };
            for p in raw.iter().step_by(7) {
                let q = parry3d_f64::math::Vector::new(p.x, p.y, p.z);
                let d = shapes
                    .iter()
                    .map(|sh| sh.distance_to_point(&pose, q, true))
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    d <= 1e-12,
                    "{}: {p:?} is {d} m outside the collision shape",
                    m.uri
                );
            }
            // A decomposition is used only where the hull is too coarse.
            let (mesh_v, hull_v) = m.volumes;
            assert_eq!(
                !m.parts.is_empty(),
                hull_v > fold_plan::robot::mesh::HULL_VOLUME_RATIO * mesh_v,
                "{}",
                m.uri
            );
            for h in m.hull.iter() {
                let nearest = raw
                    .iter()
                    .map(|p| (p - h).norm())
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    nearest < 1e-6,
                    "{}: hull vertex {h:?} is no mesh vertex",
                    m.uri
                );
            }
            assert!(m.hull.len() <= raw.len() && m.hull.len() >= 4);
            checked += 1;
        }
    }
    assert_eq!(checked, 21, "YuMi has 21 collision meshes");
    // YuMi's body is concave (the stowed arms sit in its hull): it alone is decomposed.
    assert_eq!(decomposed, 1);
}

#[test]
fn package_uris_resolve_through_paths_and_the_urdf_ancestors() {
    let uri = "package://yumi_description/meshes/coarse/body.stl";
    let want = root().join("robots/yumi/yumi_description/meshes/coarse/body.stl");
    // Through a package path that holds the package folder.
    let p = resolve_uri(
        uri,
        None,
        &PackagePaths::only(vec![root().join("robots/yumi")]),
    );
    assert_eq!(p.unwrap(), want);
    // One level down (a workspace folder holding package folders).
    let p = resolve_uri(uri, None, &PackagePaths::only(vec![root().join("robots")]));
    assert_eq!(p.unwrap(), want);
    // Without any package path: the URDF's own folder is an ancestor holding the package.
    let p = resolve_uri(
        uri,
        Some(&root().join("robots/yumi")),
        &PackagePaths::only(vec![]),
    );
    assert_eq!(p.unwrap(), want);
    // A package nobody has: the error lists where it looked.
    let tried = resolve_uri(
        "package://no_such_pkg/m.stl",
        Some(&root().join("robots/yumi")),
        &PackagePaths::only(vec![root().join("robots")]),
    )
    .unwrap_err();
    assert!(tried
        .iter()
        .any(|t| t.starts_with(root().join("robots")) && t.ends_with("no_such_pkg/m.stl")));
    // Relative paths are relative to the URDF.
    let p = resolve_uri(
        "yumi_description/meshes/coarse/body.stl",
        Some(&root().join("robots/yumi")),
        &PackagePaths::only(vec![]),
    );
    assert_eq!(p.unwrap(), want);
}

#[test]
fn a_missing_mesh_is_an_error_naming_link_uri_and_places() {
    let dir = tempfile::tempdir().unwrap();
    let urdf = dir.path().join("m.urdf");
    std::fs::write(
        &urdf,
        r#"<robot name="m"><link name="a"/><link name="b"><collision><geometry><mesh filename="package://ghost/b.stl"/></geometry></collision></link>
        <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint></robot>"#,
    )
    .unwrap();
    let e = Robot::from_urdf_file_with(&urdf, &PackagePaths::only(vec![]))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("link 'b'") && e.contains("package://ghost/b.stl") && e.contains("looked in"),
        "{e}"
    );
    let (code, _, err) = common::run_fold_plan(&[
        "robot",
        "--robot",
        urdf.to_str().unwrap(),
        "--package-path",
        "no/such/dir",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("--package-path no/such/dir"), "{err}");
    let (code, _, err) = common::run_fold_plan(&["robot", "--robot", urdf.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("package://ghost/b.stl"), "{err}");
}

const MIMIC: &str = r#"<robot name="mimic">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="tip"/>
  <joint name="a" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <joint name="b" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.4 0 0" rpy="0.2 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" velocity="1" effort="1"/>
    <mimic joint="a" multiplier="-1.5" offset="0.25"/></joint>
  <joint name="c" type="prismatic"><parent link="l2"/><child link="tip"/>
    <origin xyz="0.2 0 0.1"/><axis xyz="1 0 0"/><limit lower="0" upper="0.5" velocity="1" effort="1"/></joint>
</robot>"#;

/// The same chain with `b` an ordinary joint: the mimic robot at (a, c) must equal it at
/// (a, -1.5 a + 0.25, c).
const FREE: &str = r#"<robot name="free">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="tip"/>
  <joint name="a" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <joint name="b" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.4 0 0" rpy="0.2 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="c" type="prismatic"><parent link="l2"/><child link="tip"/>
    <origin xyz="0.2 0 0.1"/><axis xyz="1 0 0"/><limit lower="0" upper="0.5" velocity="1" effort="1"/></joint>
</robot>"#;

#[test]
fn mimic_joints_follow_their_joint_in_fk_and_jacobian() {
    let mimic = Robot::from_urdf_str(MIMIC, "mimic").unwrap();
    let free = Robot::from_urdf_str(FREE, "free").unwrap();
    assert_eq!(mimic.dof(), 2, "the mimic joint is not a coordinate");
    assert_eq!(mimic.joint_names(), vec!["a", "c"]);
    let tip = mimic.frame("tip").unwrap();
    assert_eq!(mimic.chain_of(tip).collect::<Vec<_>>(), vec![0, 1]);
    let mut fk = FkData::new(&mimic);
    let mut j = DMatrix::zeros(6, 2);
    for &(a, c) in &[(0.3, 0.1), (-1.1, 0.45), (1.7, 0.0)] {
        let pm = mimic.frame_pose(&[a, c], tip).unwrap();
        let pf = free
            .frame_pose(&[a, -1.5 * a + 0.25, c], free.frame("tip").unwrap())
            .unwrap();
        assert!((pm.translation.vector - pf.translation.vector).norm() < 1e-12);
        assert!(pm.rotation.angle_to(&pf.rotation) < 1e-12);
        // Jacobian against central differences.
        mimic.forward_kinematics(&[a, c], &mut fk).unwrap();
        mimic.frame_jacobian(&fk, tip, &mut j).unwrap();
        let h = 1e-6;
        for col in 0..2 {
            let mut qp = [a, c];
            let mut qm = [a, c];
            qp[col] += h;
            qm[col] -= h;
            let (p1, p0) = (
                mimic.frame_pose(&qp, tip).unwrap(),
                mimic.frame_pose(&qm, tip).unwrap(),
            );
            let dv = (p1.translation.vector - p0.translation.vector) / (2.0 * h);
            let dw = (p1.rotation * p0.rotation.inverse()).scaled_axis() / (2.0 * h);
            for r in 0..3 {
                assert!(
                    (j[(r, col)] - dv[r]).abs() < 1e-6,
                    "linear {r},{col}: {} vs {}",
                    j[(r, col)],
                    dv[r]
                );
                assert!((j[(r + 3, col)] - dw[r]).abs() < 1e-6, "angular {r},{col}");
            }
        }
    }
    // Mimicking a missing or a fixed joint is refused with the names.
    let bad = MIMIC.replace(r#"<mimic joint="a""#, r#"<mimic joint="zz""#);
    let e = Robot::from_urdf_str(&bad, "m.urdf")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("'b'") && e.contains("'zz'") && e.contains("no joint"),
        "{e}"
    );
}

#[test]
fn the_shipped_robots_load_from_their_published_files() {
    for (urdf, dof, meshes) in [
        ("robots/yumi/yumi.urdf", 16, 21),
        ("robots/dual_panda/dual_panda.urdf", 16, 18),
    ] {
        let (code, out, err) = common::run_fold_plan(&["robot", "--robot", urdf, "--json"]);
        assert_eq!(code, 0, "{urdf}: {err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["dof"], dof, "{urdf}");
        assert_eq!(v["mesh_hulls"].as_array().unwrap().len(), meshes, "{urdf}");
        assert_eq!(v["mimic_joints"].as_array().unwrap().len(), 2, "{urdf}");
        assert!(v["srdf"]["groups"].as_array().unwrap().len() >= 2, "{urdf}");
    }
    // The Panda's SRDF "ready" state is collision free; its all-zero pose is outside
    // joint 4's limits and refused.
    let robot = Robot::from_urdf_file(root().join("robots/dual_panda/dual_panda.urdf")).unwrap();
    let srdf = Srdf::from_file(root().join("robots/dual_panda/dual_panda.srdf"), &robot).unwrap();
    let ready = srdf.named_state("ready").unwrap();
    assert_eq!(ready.len(), 14, "both arms");
    let mut q = vec![0.0; robot.dof()];
    for (i, v) in ready {
        q[i] = v;
    }
    let allowed = fold_plan::collision::AllowedPairs::from_srdf(&srdf, &robot);
    let model = fold_plan::collision::CollisionModel::new(&robot, &allowed, vec![]).unwrap();
    let mut fk = FkData::new(&robot);
    robot.forward_kinematics(&q, &mut fk).unwrap();
    let pairs = model.colliding_pairs(
        &fk,
        &fold_plan::collision::Exceptions::none(),
        &mut model.scratch(),
    );
    assert!(pairs.is_empty(), "{pairs:?}");
    assert!(robot.check_configuration(&vec![0.0; robot.dof()]).is_err());
}

fn denim_task(srdf: &Srdf, robot: Arc<Robot>) -> Result<FoldTask, fold_plan::task::TaskError> {
    let mut spec = FoldSpec::from_file(root().join("problems/denim-strip.toml")).unwrap();
    spec.fold.path = PathKind::Circular;
    spec.fold.x_f = 0.4;
    // The SRDF's "home" state (the problem file parks r2 with another).
    spec.robot = Default::default();
    let path = build_path(&spec).unwrap();
    FoldTask::new(robot, srdf, spec, path)
}

/// robots/clopema.srdf with some joints of its "home" state set to other values.
fn clopema_with_home(robot: &Robot, values: &[(&str, &str)]) -> Srdf {
    let mut text = std::fs::read_to_string(common::SRDF).unwrap();
    for (joint, value) in values {
        let zero = format!(r#"<joint name="{joint}" value="0"/>"#);
        assert!(text.contains(&zero), "{joint} is in the home state");
        text = text.replace(
            &zero,
            &format!(r#"<joint name="{joint}" value="{value}"/>"#),
        );
    }
    Srdf::from_str(&text, "home.srdf", robot).unwrap()
}

/// The denim strip is held by r1 alone: r2's joints are on no gripper chain, so every
/// state of the plan keeps them at the SRDF home, which here is not zero; the plan
/// starts at home.
#[test]
fn joints_no_gripper_needs_stay_at_the_srdf_home() {
    let robot = Arc::new(common::clopema());
    let srdf = clopema_with_home(&robot, &[("r2_joint_s", "0.6"), ("r2_joint_u", "-0.3")]);
    let task = Arc::new(denim_task(&srdf, robot.clone()).unwrap());
    let home = task.home().to_vec();
    let s = robot.joint_index("r2_joint_s").unwrap();
    let u = robot.joint_index("r2_joint_u").unwrap();
    assert_eq!((home[s], home[u]), (0.6, -0.3));
    let r2: Vec<usize> = (7..13).collect();
    assert_eq!(task.held_joints(), &r2[..]);
    let mut opts = FoldPlanOptions::from_task(&task);
    opts.seed = 3;
    let (plan, _, report) =
        plan_fold(&task, &opts, None).unwrap_or_else(|f| panic!("{}", f.reason));
    assert!(report.valid, "{:?}", report.violations);
    let first = &plan.states[0].x;
    for (i, h) in home.iter().enumerate() {
        assert_eq!(first[i], *h, "the plan starts at home (joint {i})");
    }
    for st in &plan.states {
        for &q in &r2 {
            assert_eq!(st.x[q], home[q], "joint {q} moved");
        }
    }
}

#[test]
fn a_colliding_or_unknown_home_and_an_absent_torso_joint_are_bad_input() {
    let robot = Arc::new(common::clopema());
    // Forearm folded into the pedestal (tests/collision.rs): the home must be free.
    let srdf = clopema_with_home(&robot, &[("r1_joint_l", "2.7"), ("r1_joint_u", "1.6")]);
    let e = denim_task(&srdf, robot.clone()).unwrap_err().to_string();
    assert!(
        e.contains("home configuration collides") && e.contains("<->"),
        "{e}"
    );

    let dir = tempfile::tempdir().unwrap();
    let towel = std::fs::read_to_string(root().join("problems/towel.toml")).unwrap();
    // The towel problem with `text` for its file: refused with exit 2; the message.
    let refused = |name: &str, text: String| -> String {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        let (code, _, err) = common::run_fold_plan(&[
            "--robot",
            "robots/clopema.urdf",
            "--problem",
            p.to_str().unwrap(),
        ]);
        assert_eq!(code, 2, "{err}");
        err
    };
    let err = refused(
        "torso.toml",
        towel.replace(r#"torso_joint = "ext_axis""#, r#"torso_joint = "waist""#),
    );
    assert!(
        err.contains("relax.torso_joint = 'waist'") && err.contains("ext_axis"),
        "{err}"
    );
    let err = refused(
        "no-torso.toml",
        towel.replace(r#"torso_joint = "ext_axis""#, ""),
    );
    assert!(err.contains("relax.torso_joint is not given"), "{err}");
    let err = refused(
        "home.toml",
        towel.replacen("[table]", "[robot]\nhome = \"ready\"\n\n[table]", 1),
    );
    assert!(
        err.contains("robot.home = 'ready'") && err.contains("home"),
        "{err}"
    );
}

/// Two-gripper folds on the shipped robots besides CloPeMa plan and verify (the plan file
/// checked again by `verify`, which trusts nothing in it).
fn plans_and_verifies(urdf: &str, problem: &str) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("plan.json");
    let (code, stdout, err) = common::run_fold_plan(&[
        "--robot",
        urdf,
        "--problem",
        problem,
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{urdf} {problem}: {stdout}\n{err}");
    assert!(stdout.contains("verify: valid"), "{stdout}");
    let (code, stdout, err) =
        common::run_fold_plan(&["verify", out.to_str().unwrap(), "--robot", urdf]);
    assert_eq!(code, 0, "{stdout}\n{err}");
    let plan: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(
        plan["coordinates"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|c| c.as_str().unwrap().ends_with("_azimuth"))
            .count(),
        2,
        "two grippers"
    );
}

#[test]
fn the_dual_panda_folds_the_towel() {
    plans_and_verifies(
        "robots/dual_panda/dual_panda.urdf",
        "problems/panda-towel.toml",
    );
}

#[test]
fn yumi_folds_the_napkin() {
    plans_and_verifies("robots/yumi/yumi.urdf", "problems/yumi-napkin.toml");
}

/// `fold-plan init` writes a starter problem for the dual Panda that plans as it stands,
/// and never writes over an input or an existing file without --force.
#[test]
fn init_writes_a_problem_that_plans() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("panda.toml");
    let urdf = "robots/dual_panda/dual_panda.urdf";
    let (code, stdout, err) =
        common::run_fold_plan(&["init", "--robot", urdf, "--out", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{stdout}\n{err}");
    let spec = FoldSpec::from_file(&out).unwrap();
    assert_eq!(spec.grippers.len(), 2);
    assert_eq!(spec.robot.home.as_deref(), Some("ready"));
    let (code, stdout, err) =
        common::run_fold_plan(&["--robot", urdf, "--problem", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{stdout}\n{err}");
    assert!(stdout.contains("verify: valid"), "{stdout}");
    // An existing file is kept unless --force; an input is never the output.
    let (code, _, err) =
        common::run_fold_plan(&["init", "--robot", urdf, "--out", out.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("exists") && err.contains("--force"), "{err}");
    let (code, _, err) = common::run_fold_plan(&[
        "init",
        "--robot",
        urdf,
        "--out",
        "robots/dual_panda/dual_panda.srdf",
        "--force",
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("never replaces an input") && err.contains("--srdf"),
        "{err}"
    );
}

/// A fold that cannot be planned says what stopped the attempts most often, not only the
/// last one.
#[test]
fn a_failed_fold_tallies_its_causes() {
    let (code, _, err) = common::run_fold_plan(&[
        "--robot",
        "robots/dual_panda/dual_panda.urdf",
        "--problem",
        "problems/panda-towel.toml",
        "--fold",
        "x_f=0.55",
        "--time-limit",
        "2",
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("none completed the fold; most often: ") && err.contains("(last: "),
        "{err}"
    );
}

/// robots/clopema.joint_limits.yaml loads against robots/clopema.urdf: every active joint
/// gets its acceleration limit, the URDF's velocity limits stand (the file leaves them),
/// and no joint gets a jerk limit. A file naming a joint the robot lacks is refused with
/// the file and the joint named.
#[test]
fn the_shipped_joint_limits_load_against_their_urdf() {
    use fold_plan::robot::JointLimitsFile;
    let robot = common::clopema();
    let path = root().join("robots/clopema.joint_limits.yaml");
    let limits = JointLimitsFile::load(&robot, &path).unwrap();
    assert_eq!(limits.velocity, robot.velocity_limits());
    assert_eq!(limits.acceleration, vec![Some(5.0); robot.dof()]);
    assert!(limits.jerk.iter().all(|j| j.is_none()));
    let limited = robot.with_joint_limits(&limits);
    assert_eq!(limited.acceleration_limits(), vec![Some(5.0); robot.dof()]);
    let yumi = yumi();
    let e = JointLimitsFile::load(&yumi, &path).unwrap_err().to_string();
    assert!(
        e.contains("clopema.joint_limits.yaml") && e.contains("ext_axis"),
        "{e}"
    );
}
