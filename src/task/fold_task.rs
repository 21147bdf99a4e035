//! `FoldTask`: the closed chain robot + garment path + virtual joints as a
//! [`Constraint`] (FOLD-TASK.md 1-4).

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use nalgebra::{Cholesky, DMatrix, Matrix3, Rotation3, UnitQuaternion, Vector3};

use super::attempts::FirstAttempts;
use super::chain::{GripperChain, TaskGeometry};
use super::queries::TaskScratch;
use super::spec::{Corner, FoldSpec, PathKind};
use super::steps::{Lock, Step, StepKind};
use super::TaskError;
use crate::collision::{AllowedPairs, CollisionModel};
use crate::garment::{FoldPath, PathModel};
use crate::manifold::{Constraint, Workspace};
use crate::robot::so3::{inverse_left_jacobian, log_so3};
use crate::robot::Srdf;
use crate::robot::{FrameId, Robot};

/// Refuses a fold path that is not the one `spec` describes: another model, another
/// moving length, or (physics) another eta.
fn check_path(spec: &FoldSpec, path: &dyn FoldPath) -> Result<(), TaskError> {
    let mismatch = |what: String| TaskError::PathMismatch {
        origin: spec.name.clone(),
        what,
    };
    let model = path.model();
    let same_kind = matches!(
        (spec.fold.path, model),
        (PathKind::Linear, PathModel::Linear)
            | (PathKind::Circular, PathModel::Circular)
            | (PathKind::Physics, PathModel::Physics { .. })
    );
    if !same_kind {
        return Err(mismatch(format!(
            "fold.path = {} but the path is {model:?}",
            spec.fold.path
        )));
    }
    let (l, want) = (path.length_moving(), spec.moving_length());
    if (l - want).abs() > 1e-9 * want.max(1.0) {
        return Err(mismatch(format!(
            "the moving length is {want} m but the path's is {l} m"
        )));
    }
    if let PathModel::Physics { eta } = model {
        let want = spec.garment.eta;
        if (eta - want).abs() > 1e-12 * want {
            return Err(mismatch(format!(
                "garment.eta = {want} m^-3 but the path was solved for eta = {eta} m^-3"
            )));
        }
    }
    Ok(())
}

/// The home configuration: the SRDF group state `name` (default "home" if the SRDF has
/// it), joints it does not name at zero; without a state, all zeros. Every value must lie
/// within the joint limits; `robot.home_joints` are set over the state.
pub fn home_configuration(
    robot: &Robot,
    srdf: &Srdf,
    spec: &super::spec::RobotSpec,
) -> Result<Vec<f64>, String> {
    let mut q = vec![0.0; robot.dof()];
    let name = spec.home.as_deref();
    let chosen = name.or_else(|| srdf.named_state("home").map(|_| "home"));
    if let Some(n) = chosen {
        let values = srdf.named_state(n).ok_or_else(|| {
            let known = srdf.state_names();
            format!(
                "robot.home = '{n}' is not a group_state of {} (its states: {})",
                srdf.origin,
                if known.is_empty() {
                    "none".to_string()
                } else {
                    known.join(", ")
                }
            )
        })?;
        for (i, v) in values {
            q[i] = v;
        }
    }
    for (joint, &v) in &spec.home_joints {
        let i = robot.joint_index(joint).map_err(|_| {
            format!(
                "robot.home_joints names '{joint}', which is not a moving joint of robot '{}'",
                robot.name()
            )
        })?;
        if !v.is_finite() {
            return Err(format!(
                "robot.home_joints.{joint} = {v}: expected a finite number"
            ));
        }
        q[i] = v;
    }
    let names = robot.joint_names();
    for (i, j) in robot.active_joints().enumerate() {
        if q[i] < j.lower || q[i] > j.upper {
            return Err(format!(
                "the home configuration puts joint '{}' at {} outside its limits [{}, {}]; name an SRDF group_state that sets it with robot.home",
                names[i], q[i], j.lower, j.upper
            ));
        }
    }
    Ok(q)
}

/// Refuses a garment that does not lie on the table top: every corner of its flat
/// footprint (fold frame x from -L to length - L, y across its width) must be on it.
fn check_on_table(spec: &FoldSpec, geometry: &TaskGeometry) -> Result<(), TaskError> {
    let g = &spec.garment;
    let l = spec.moving_length();
    let mut worst = (0.0, [0.0, 0.0]);
    for (x, y) in [
        (-l, -g.width / 2.0),
        (-l, g.width / 2.0),
        (g.length - l, -g.width / 2.0),
        (g.length - l, g.width / 2.0),
    ] {
        let p = geometry.pose_world_fold * nalgebra::Point3::new(x, y, 0.0);
        let miss = spec.table.miss_distance(p.x, p.y);
        if miss > worst.0 {
            worst = (miss, [p.x, p.y]);
        }
    }
    if worst.0 > 0.0 {
        return Err(TaskError::Invalid {
            origin: spec.name.clone(),
            what: format!(
                "the garment is not on the table: its corner at ({:.3}, {:.3}) m lies {:.3} m outside the table top (table.centre, table.size, table.yaw); move the fold (fold.x_f, fold.offset, fold.yaw, garment.near_side) or the table",
                worst.1[0], worst.1[1], worst.0
            ),
        });
    }
    Ok(())
}

/// "a, b, c", or "none".
fn names_or_none<'a>(names: impl Iterator<Item = &'a str>) -> String {
    let v: Vec<&str> = names.collect();
    if v.is_empty() {
        "none".into()
    } else {
        v.join(", ")
    }
}

/// Source of [`FoldTask`] ids.
static NEXT_TASK_ID: AtomicU64 = AtomicU64::new(1);

/// How far below the table top the tool centre point may be while the finger's table
/// contact is excepted, m (the finger is pressed on the table, not through it).
pub const FINGER_BELOW_TOP: f64 = 0.005;

/// The fold task: variables, steps, closure F(x) = 0 with analytic Jacobian, validity.
///
/// Coordinates (CloPeMa, two grippers: 19): the robot joints in plan order (13), then
/// `<g>_azimuth` per gripper, `<g>_elevation` per gripper, `grasp` (d_f) and `fold` (p).
/// F stacks, per gripper, 3 position and 3 orientation residuals (the rotation vector of
/// R_fk R_task^T), so F: R^19 -> R^12 and J is 12 x 19.
pub struct FoldTask {
    robot: Arc<Robot>,
    collision: CollisionModel,
    path: Arc<dyn FoldPath>,
    spec: FoldSpec,
    geometry: TaskGeometry,
    grippers: Vec<(String, FrameId, Vec<usize>, GripperChain)>,
    names: Vec<String>,
    steps: Vec<Step>,
    table: usize,
    /// The robot configuration every plan starts from (the SRDF home state).
    home: Vec<f64>,
    /// Configuration index of the torso joint (`relax.torso_joint`), if any.
    torso: Option<usize>,
    /// Robot joints that no gripper needs (on no gripper chain, or passive in the SRDF):
    /// held at their home value in every step, never sampled or moved.
    held: Vec<usize>,
    /// The robot and its semantic description as the task was given them (before the
    /// grippers' tool frames were added): a fold sequence builds its later folds' tasks
    /// from them.
    given: (Arc<Robot>, Srdf),
    /// Unique per task: a scratch made for another task is rebuilt, never misread.
    id: u64,
    /// How the first backward attempts of this task's plans went.
    first_attempts: FirstAttempts,
}

impl std::fmt::Debug for FoldTask {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FoldTask")
            .field("spec", &self.spec.name)
            .field("ambient_dim", &self.names.len())
            .finish()
    }
}

impl FoldTask {
    /// Builds the task from a checked spec, the robot, its semantic description (the
    /// collision matrix, the home pose) and the fold path (in the fold plane, folding line
    /// at x = 0).
    pub fn new(
        robot: Arc<Robot>,
        srdf: &Srdf,
        spec: FoldSpec,
        path: Arc<dyn FoldPath>,
    ) -> Result<FoldTask, TaskError> {
        spec.validate().map_err(|what| TaskError::Invalid {
            origin: spec.name.clone(),
            what,
        })?;
        check_path(&spec, path.as_ref())?;
        let g = &spec.garment;
        let geometry = TaskGeometry {
            pose_world_fold: spec.fold_frame(),
            grasp_depth: spec.tool.grasp_depth,
            approach_gap: spec.tool.approach_gap,
        };
        check_on_table(&spec, &geometry)?;
        let given_robot = robot.clone();
        let mut robot = robot;
        let mut grippers = Vec::new();
        for gr in &spec.grippers {
            let bad_gripper = |what: String| TaskError::Robot {
                origin: spec.name.clone(),
                what: format!("gripper '{}': {what}", gr.name),
            };
            let frame_error = |source| TaskError::Frame {
                gripper: gr.name.clone(),
                source: Box::new(source),
            };
            let base = match (&gr.frame, &gr.end_effector, &gr.group) {
                (Some(f), ..) => robot.frame(f).map_err(frame_error)?,
                (None, Some(e), _) => {
                    srdf.end_effector(e)
                        .ok_or_else(|| {
                            bad_gripper(format!(
                                "end_effector '{e}' is not one of {} (its end effectors: {})",
                                srdf.origin,
                                names_or_none(srdf.end_effectors.iter().map(|e| e.name.as_str()))
                            ))
                        })?
                        .parent_link
                }
                (None, None, Some(name)) => srdf
                    .group(name)
                    .and_then(|grp| grp.chain.map(|(_, tip)| tip))
                    .ok_or_else(|| {
                        bad_gripper(format!(
                            "group '{name}' is not a chain group of {} (its chain groups: {})",
                            srdf.origin,
                            names_or_none(
                                srdf.groups
                                    .iter()
                                    .filter(|g| g.chain.is_some())
                                    .map(|g| g.name.as_str())
                            )
                        ))
                    })?,
                _ => return Err(bad_gripper("names no frame".into())),
            };
            let frame = match &gr.tcp {
                Some(t) => {
                    let name = format!("{}_tcp", gr.name);
                    let origin = nalgebra::Isometry3::from_parts(
                        nalgebra::Translation3::new(t.xyz[0], t.xyz[1], t.xyz[2]),
                        UnitQuaternion::from_euler_angles(t.rpy[0], t.rpy[1], t.rpy[2]),
                    );
                    robot = Arc::new(
                        robot
                            .with_tool_frame(&name, base, origin)
                            .map_err(frame_error)?,
                    );
                    robot.frame(&name).map_err(frame_error)?
                }
                None => base,
            };
            let mut contacts = Vec::new();
            for l in gr.contact_links() {
                contacts.push(robot.frame(l).map_err(frame_error)?.0);
            }
            let corner_y = match gr.corner {
                Corner::Near => g.width / 2.0,
                Corner::Far => -g.width / 2.0,
                Corner::Middle => 0.0,
            };
            let rpy = gr.align_rpy.unwrap_or(spec.tool.align_rpy);
            let rot_path_tool =
                Rotation3::from(UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]));
            grippers.push((
                gr.name.clone(),
                frame,
                contacts,
                GripperChain {
                    corner_y,
                    rot_path_tool,
                    follow: gr.follow.unwrap_or(1.0),
                },
            ));
        }
        if grippers.len() == 2 && grippers[0].1 == grippers[1].1 {
            return Err(TaskError::Robot {
                origin: spec.name.clone(),
                what: format!(
                    "grippers '{}' and '{}' resolve to the same frame '{}'; each gripper needs its own",
                    grippers[0].0,
                    grippers[1].0,
                    robot.frame_name(grippers[0].1)
                ),
            });
        }
        let table = spec.table.objects()?;
        let allowed = AllowedPairs::from_srdf(srdf, &robot);
        let collision = CollisionModel::new(&robot, &allowed, table)?;
        let mut names: Vec<String> = robot.joint_names().iter().map(|s| s.to_string()).collect();
        for (n, ..) in &grippers {
            names.push(format!("{n}_azimuth"));
        }
        for (n, ..) in &grippers {
            names.push(format!("{n}_elevation"));
        }
        names.push("grasp".into());
        names.push("fold".into());
        let table_index = collision.object_index("table").expect("table was added");
        let bad_robot = |what: String| TaskError::Robot {
            origin: spec.name.clone(),
            what,
        };
        let torso = match &spec.relax.torso_joint {
            Some(name) => Some(robot.joint_index(name).map_err(|_| {
                bad_robot(format!(
                    "relax.torso_joint = '{name}' is not a moving joint of robot '{}' (its joints: {})",
                    robot.name(),
                    robot.joint_names().join(", ")
                ))
            })?),
            None => None,
        };
        let home = home_configuration(&robot, srdf, &spec.robot).map_err(bad_robot)?;
        let mut needed = vec![false; robot.dof()];
        for (_, frame, ..) in &grippers {
            for q in robot.chain_of(*frame) {
                needed[q] = true;
            }
        }
        for &q in &srdf.passive_joints {
            needed[q] = false;
        }
        if let Some(t) = torso {
            needed[t] = true;
        }
        let held: Vec<usize> = (0..robot.dof()).filter(|&q| !needed[q]).collect();
        {
            let mut fk = crate::robot::FkData::new(&robot);
            robot
                .forward_kinematics(&home, &mut fk)
                .map_err(|e| bad_robot(e.to_string()))?;
            // The rule of every state (queries.rs, exceptions_fk): a finger may touch the
            // table while its tool centre point is at the table top. A fold of a sequence
            // starts where the fold before it released the garment, fingers on the table.
            let mut ex = crate::collision::Exceptions::none();
            let fold_from_world = geometry.pose_world_fold.inverse();
            for (_, frame, fingers, _) in &grippers {
                let p = nalgebra::Point3::from(fk.pose(*frame).translation.vector);
                let h = (fold_from_world * p).z;
                if h < spec.tool.table_contact_height && h > -FINGER_BELOW_TOP {
                    for &f in fingers {
                        ex.ignore.push((f, table_index));
                    }
                }
            }
            let pairs = collision.colliding_pairs(&fk, &ex, &mut collision.scratch());
            if !pairs.is_empty() {
                return Err(bad_robot(format!(
                    "the home configuration collides ({}); every plan starts there, so it must be free: name another SRDF group_state with robot.home",
                    pairs
                        .iter()
                        .map(|(a, b)| format!("{a} <-> {b}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                )));
            }
        }
        let mut task = FoldTask {
            robot,
            collision,
            path,
            spec,
            geometry,
            grippers,
            names,
            steps: Vec::new(),
            table: table_index,
            home,
            torso,
            held,
            given: (given_robot, srdf.clone()),
            id: NEXT_TASK_ID.fetch_add(1, Ordering::Relaxed),
            first_attempts: FirstAttempts::default(),
        };
        task.steps = task.build_steps();
        Ok(task)
    }

    fn build_steps(&self) -> Vec<Step> {
        let n = self.names.len();
        let nr = self.robot.dof();
        let ng = self.grippers.len();
        let r = &self.spec.relax;
        let (az0, el0, df, p) = (nr, nr + ng, nr + 2 * ng, nr + 2 * ng + 1);
        let torso = self.torso;
        let base = |kind: StepKind, closed: bool| {
            let mut lower = self.robot.lower_limits();
            let mut upper = self.robot.upper_limits();
            lower.resize(n, 0.0);
            upper.resize(n, 0.0);
            let mut locks = vec![Lock::Free; n];
            if let (Some(t), false) = (torso, r.torso) {
                locks[t] = Lock::At(r.torso_fixed);
            }
            for &q in &self.held {
                locks[q] = Lock::At(self.home[q]);
            }
            for k in 0..ng {
                let a = r.azimuth_half_range;
                lower[az0 + k] = -a;
                upper[az0 + k] = a;
                let e = r.elevation_half_range;
                lower[el0 + k] = -e;
                upper[el0 + k] = e;
            }
            lower[df] = 0.0;
            upper[df] = 1.0;
            lower[p] = 0.0;
            upper[p] = 1.0;
            Step {
                kind,
                lower,
                upper,
                locks,
                progress: None,
                increasing: true,
                closed,
            }
        };
        let mut approach = base(StepKind::Approach, false);
        let mut grasp = base(StepKind::Grasp, true);
        let mut fold = base(StepKind::Fold, true);
        let mut release = base(StepKind::Release, true);
        for k in 0..ng {
            // Azimuth: free in the grasp if relaxed, then held; elevation: flat during the
            // grasp, free in the fold if relaxed.
            grasp.locks[az0 + k] = if r.azimuth {
                Lock::Free
            } else {
                Lock::At(r.azimuth_fixed)
            };
            fold.locks[az0 + k] = if r.azimuth {
                Lock::Inherited
            } else {
                Lock::At(r.azimuth_fixed)
            };
            grasp.locks[el0 + k] = Lock::At(0.0);
            fold.locks[el0 + k] = if r.elevation {
                Lock::Free
            } else {
                Lock::At(0.0)
            };
            for s in [&mut approach, &mut release] {
                s.locks[az0 + k] = Lock::Inherited;
                s.locks[el0 + k] = Lock::Inherited;
            }
            // The approach ends where the grasp starts: its virtual joints are those of
            // the grasp start (held, not searched).
        }
        grasp.locks[p] = Lock::At(0.0);
        grasp.progress = Some(df);
        fold.locks[df] = Lock::At(1.0);
        fold.progress = Some(p);
        approach.locks[df] = Lock::At(0.0);
        approach.locks[p] = Lock::At(0.0);
        release.locks[p] = Lock::At(1.0);
        release.progress = Some(df);
        release.increasing = false;
        vec![approach, grasp, fold, release]
    }

    /// The robot configuration every plan starts from and returns towards (the SRDF
    /// home state).
    pub fn home(&self) -> &[f64] {
        &self.home
    }

    /// How the first backward attempts of this task's plans went ([`FirstAttempts`]).
    pub fn first_attempts(&self) -> &FirstAttempts {
        &self.first_attempts
    }

    /// The robot as the task was given it (without the tool frames its grippers' `tcp`
    /// added) and its semantic description: what a sibling task (another fold of a
    /// sequence) is built from.
    pub fn given(&self) -> (&Arc<Robot>, &Srdf) {
        (&self.given.0, &self.given.1)
    }

    /// Configuration index of the torso joint the torso relaxation frees, if any.
    pub fn torso_joint(&self) -> Option<usize> {
        self.torso
    }

    /// Robot joints held at their home value throughout (on no gripper chain, or
    /// passive).
    pub fn held_joints(&self) -> &[usize] {
        &self.held
    }

    /// This task's id (scratch made for it carries it).
    pub(crate) fn id(&self) -> u64 {
        self.id
    }
    /// Index of the table among the collision model's environment objects.
    pub(crate) fn table_index(&self) -> usize {
        self.table
    }
    /// The grippers: name, tool frame, the links that may touch the table, chain.
    pub(crate) fn grippers(&self) -> &[(String, FrameId, Vec<usize>, GripperChain)] {
        &self.grippers
    }
    /// The robot.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }
    /// The robot, shared.
    pub fn robot_arc(&self) -> Arc<Robot> {
        self.robot.clone()
    }
    /// The collision model (robot, table, allowed pairs).
    pub fn collision(&self) -> &CollisionModel {
        &self.collision
    }
    /// The problem the task was built from.
    pub fn spec(&self) -> &FoldSpec {
        &self.spec
    }
    /// The fold path (fold plane, folding line at x = 0).
    pub fn path(&self) -> &dyn FoldPath {
        self.path.as_ref()
    }
    /// The constant geometry of the task chain.
    pub fn geometry(&self) -> &TaskGeometry {
        &self.geometry
    }
    /// Names of all coordinates in order.
    pub fn coordinates(&self) -> &[String] {
        &self.names
    }
    /// The steps, in order: approach, grasp, fold, release.
    pub fn steps(&self) -> &[Step] {
        &self.steps
    }
    /// The step of kind `kind`.
    pub fn step(&self, kind: StepKind) -> &Step {
        self.steps
            .iter()
            .find(|s| s.kind == kind)
            .expect("every kind has a step")
    }
    /// Number of grippers.
    pub fn gripper_count(&self) -> usize {
        self.grippers.len()
    }
    /// Gripper names and their tool frames.
    pub fn gripper_frames(&self) -> Vec<(String, FrameId)> {
        self.grippers
            .iter()
            .map(|(n, f, ..)| (n.clone(), *f))
            .collect()
    }
    /// Index of the grasp progress d_f.
    pub fn grasp_index(&self) -> usize {
        self.names.len() - 2
    }
    /// Index of the fold progress p.
    pub fn fold_index(&self) -> usize {
        self.names.len() - 1
    }
    /// Index of gripper k's azimuth.
    pub fn azimuth_index(&self, k: usize) -> usize {
        self.robot.dof() + k
    }
    /// Index of gripper k's elevation.
    pub fn elevation_index(&self, k: usize) -> usize {
        self.robot.dof() + self.grippers.len() + k
    }

    /// The task pose of gripper k at state x.
    pub fn task_pose(&self, k: usize, x: &[f64]) -> super::chain::TaskPose {
        let (d_f, p) = (x[self.grasp_index()], x[self.fold_index()]);
        self.geometry.pose(
            self.path.as_ref(),
            &self.grippers[k].3,
            d_f,
            p,
            x[self.elevation_index(k)],
            x[self.azimuth_index(k)],
        )
    }

    pub(crate) fn closure(
        &self,
        x: &[f64],
        out: &mut [f64],
        mut jac: Option<&mut DMatrix<f64>>,
        s: &mut TaskScratch,
    ) {
        let nr = self.robot.dof();
        if !self.cached_fk(s, x) {
            out.fill(f64::NAN);
            return;
        }
        if let Some(j) = jac.as_deref_mut() {
            j.fill(0.0);
        }
        let (idf, ip) = (self.grasp_index(), self.fold_index());
        for (k, (_, frame, _, chain)) in self.grippers.iter().enumerate() {
            // The task pose depends on four coordinates; a Jacobian usually follows a
            // residual at the same state (Newton), so the last one is kept per gripper.
            let key = [
                x[idf],
                x[ip],
                x[self.elevation_index(k)],
                x[self.azimuth_index(k)],
            ]
            .map(f64::to_bits);
            if s.task_poses.len() <= k {
                s.task_poses.resize(k + 1, None);
            }
            let t = match &s.task_poses[k] {
                Some((kept, t)) if *kept == key => t,
                _ => {
                    let [d_f, p, elevation, azimuth] = key.map(f64::from_bits);
                    let t =
                        self.geometry
                            .pose(self.path.as_ref(), chain, d_f, p, elevation, azimuth);
                    &s.task_poses[k].insert((key, t)).1
                }
            };
            let pose = s.fk.pose(*frame);
            let r_fk: Matrix3<f64> = pose.rotation.to_rotation_matrix().into_inner();
            let r_err = r_fk * t.rotation.transpose();
            let e = log_so3(&r_err);
            let dp = pose.translation.vector - t.position;
            let row = 6 * k;
            out[row..row + 3].copy_from_slice(dp.as_slice());
            out[row + 3..row + 6].copy_from_slice(e.as_slice());
            let Some(j) = jac.as_deref_mut() else {
                continue;
            };
            let _ = self.robot.frame_jacobian(&s.fk, *frame, &mut s.jac);
            let jinv = inverse_left_jacobian(&e);
            // Robot columns: linear rows as they are, angular rows through J_l^{-1}.
            for c in 0..nr {
                let lin = s.jac.fixed_view::<3, 1>(0, c);
                let ang: Vector3<f64> = jinv * s.jac.fixed_view::<3, 1>(3, c);
                for r in 0..3 {
                    j[(row + r, c)] = lin[r];
                    j[(row + 3 + r, c)] = ang[r];
                }
            }
            // Virtual columns: -d(task position), -J_l^{-1} R_err w_task.
            let mut put = |c: usize, dpos: Vector3<f64>, w: Vector3<f64>| {
                let ang = -(jinv * (r_err * w));
                for r in 0..3 {
                    j[(row + r, c)] = -dpos[r];
                    j[(row + 3 + r, c)] = ang[r];
                }
            };
            put(ip, t.dpos_dp, t.w_p);
            put(idf, t.dpos_ddf, Vector3::zeros());
            put(self.elevation_index(k), Vector3::zeros(), t.w_elevation);
            put(self.azimuth_index(k), Vector3::zeros(), t.w_azimuth);
        }
    }

    /// The manipulability of the robot part at x, the mean log of the singular values of
    /// G, the grippers' geometric Jacobians stacked (log det(G G^T) / 2m, m = 6 per
    /// gripper), and its gradient in the robot joints, added to `grad` (length dof).
    /// None (and `grad` as it was) where G G^T is singular.
    ///
    /// G is the robot columns of the closure's Jacobian with the angular rows taken as
    /// they are rather than through the inverse left Jacobian of the closure's rotation
    /// error, with which they agree on the manifold (to first order in the residual). The
    /// gradient is analytic: d/dq_b = <(G G^T)^{-1} G, dG/dq_b> / m, the contraction's
    /// gradient from [`Robot::jacobian_contraction_gradient`].
    pub fn manipulability_gradient(
        &self,
        x: &[f64],
        grad: &mut [f64],
        s: &mut TaskScratch,
    ) -> Option<f64> {
        let s = self.fit(s);
        let nr = self.robot.dof();
        let m = self.codim();
        if !self.cached_fk(s, x) {
            return None;
        }
        // G, then W = (G G^T)^{-1} G / m, in the scratch's buffers.
        let g = &mut s.manip_g;
        if g.shape() != (m, nr) {
            *g = DMatrix::zeros(m, nr);
        }
        for (k, (_, frame, _, _)) in self.grippers.iter().enumerate() {
            self.robot.frame_jacobian(&s.fk, *frame, &mut s.jac).ok()?;
            g.view_mut((6 * k, 0), (6, nr)).copy_from(&s.jac);
        }
        crate::manifold::gram(m, nr, g.as_slice(), &mut s.manip_a);
        let ch = Cholesky::new(std::mem::replace(&mut s.manip_a, DMatrix::zeros(0, 0)))?;
        let l = ch.l_dirty();
        let value = (0..m).map(|i| l[(i, i)].ln()).sum::<f64>() / m as f64;
        ch.solve_mut(g);
        s.manip_a = ch.unpack_dirty();
        *g /= m as f64;
        for (k, (_, frame, _, _)) in self.grippers.iter().enumerate() {
            let w = g.rows(6 * k, 6);
            self.robot
                .jacobian_contraction_gradient(&s.fk, *frame, &w, grad)
                .ok()?;
        }
        Some(value)
    }

    /// The first coordinate of x outside the ranges of `step`, as (index, value, lower,
    /// upper).
    pub fn range_violation(&self, step: &Step, x: &[f64]) -> Option<(usize, f64, f64, f64)> {
        (0..x.len()).find_map(|i| {
            let (lo, hi) = (step.lower[i], step.upper[i]);
            let slack = crate::manifold::bounded::RANGE_SLACK;
            (!(x[i] >= lo - slack && x[i] <= hi + slack)).then_some((i, x[i], lo, hi))
        })
    }
}

impl Constraint for FoldTask {
    fn ambient_dim(&self) -> usize {
        self.names.len()
    }
    fn codim(&self) -> usize {
        6 * self.grippers.len()
    }
    /// A [`TaskScratch`].
    fn workspace(&self) -> Workspace {
        Workspace::with(self.scratch())
    }
    fn eval(&self, x: &[f64], out: &mut [f64], ws: &mut Workspace) {
        self.closure(x, out, None, self.scratch_in(ws));
    }
    /// J = dF/dx, codim x ambient (CloPeMa with two grippers: 12 x 19).
    fn jacobian(&self, x: &[f64], out: &mut DMatrix<f64>, ws: &mut Workspace) {
        let mut f = [0.0; 12];
        let m = self.codim();
        let s = self.scratch_in(ws);
        if m <= 12 {
            self.closure(x, &mut f[..m], Some(out), s);
        } else {
            let mut v = vec![0.0; m];
            self.closure(x, &mut v, Some(out), s);
        }
    }
}
