//! `FoldTask`: the closed chain robot + garment path + virtual joints as a
//! [`Constraint`] (FOLD-TASK.md 1-4).

use std::sync::{Arc, Mutex};

use nalgebra::{DMatrix, Matrix3, Rotation3, UnitQuaternion, Vector3};

use super::chain::{GripperChain, TaskGeometry};
use super::spec::{Corner, FoldSpec};
use super::TaskError;
use crate::collision::{AllowedPairs, CollisionModel, CollisionScratch, EnvObject, Exceptions};
use crate::garment::FoldPath;
use crate::manifold::Constraint;
use crate::robot::so3::{inverse_left_jacobian, log_so3};
use crate::robot::{FkData, FrameId, Robot};

/// How far below the table top the tool centre point may be while the finger's table
/// contact is excepted, m (the finger is pressed on the table, not through it).
pub const FINGER_BELOW_TOP: f64 = 0.005;

/// The steps of a fold (FOLD-TASK.md 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum StepKind {
    /// Free-space motion to the start of the grasp slide.
    Approach,
    /// d_f 0 -> 1: the finger slides under the edge.
    Grasp,
    /// p 0 -> 1 along the fold path.
    Fold,
    /// d_f 1 -> 0 at p = 1: the finger withdraws from under the laid edge.
    Release,
}

impl StepKind {
    pub fn name(self) -> &'static str {
        match self {
            StepKind::Approach => "approach",
            StepKind::Grasp => "grasp",
            StepKind::Fold => "fold",
            StepKind::Release => "release",
        }
    }
}

/// How a coordinate behaves within a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Lock {
    /// Free within the step's range.
    Free,
    /// Held at this value.
    At(f64),
    /// Held at the value it has at the start of the step (the azimuth during the fold).
    Inherited,
}

/// One step: ranges and locks of every coordinate, and the progress coordinate that must
/// move monotonically (grasp: d_f up; fold: p up; release: d_f down).
#[derive(Debug, Clone)]
pub struct Step {
    pub kind: StepKind,
    pub lower: Vec<f64>,
    pub upper: Vec<f64>,
    pub locks: Vec<Lock>,
    /// Index of the monotone progress coordinate, if any.
    pub progress: Option<usize>,
    /// Whether the progress coordinate increases (else it decreases).
    pub increasing: bool,
    /// Whether the closure constraint applies (grasp, fold and release; the approach is a
    /// free-space motion of the robot joints).
    pub closed: bool,
}

impl Step {
    /// (index, value) of every lock for a step that starts at `start`.
    pub fn lock_values(&self, start: &[f64]) -> Vec<(usize, f64)> {
        self.locks
            .iter()
            .enumerate()
            .filter_map(|(i, l)| match l {
                Lock::Free => None,
                Lock::At(v) => Some((i, *v)),
                Lock::Inherited => Some((i, start[i])),
            })
            .collect()
    }
}

struct Scratch {
    fk: FkData,
    /// The robot configuration whose kinematics `fk` holds (projection evaluates F and J
    /// at the same x: the second call reuses the first's forward kinematics).
    fk_q: Vec<f64>,
    jac: DMatrix<f64>,
    col: CollisionScratch,
}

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
    grippers: Vec<(String, FrameId, usize, GripperChain)>,
    names: Vec<String>,
    steps: Vec<Step>,
    table: usize,
    scratch: Mutex<Scratch>,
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
    /// Builds the task from a checked spec, the robot, its allowed collision pairs and the
    /// fold path (in the fold plane, folding line at x = 0).
    pub fn new(
        robot: Arc<Robot>,
        allowed: &AllowedPairs,
        spec: FoldSpec,
        path: Arc<dyn FoldPath>,
    ) -> Result<FoldTask, TaskError> {
        spec.validate().map_err(|what| TaskError::Invalid {
            origin: spec.name.clone(),
            what,
        })?;
        let t = &spec.table;
        let table = EnvObject::table(
            "table",
            t.centre[0],
            t.centre[1],
            t.top_z,
            t.size[0],
            t.size[1],
            t.yaw,
        )?;
        let collision = CollisionModel::new(&robot, allowed, vec![table])?;
        let g = &spec.garment;
        // Garment centre line: the near side lies `near_side` from the torso axis along -y.
        let y_c = -(g.near_side + g.width / 2.0) + spec.fold.offset;
        let geometry = TaskGeometry {
            pose_world_fold: TaskGeometry::fold_frame(spec.fold.x_f, y_c, t.top_z, spec.fold.yaw),
            rot_path_tool: Rotation3::from(UnitQuaternion::from_euler_angles(
                spec.tool.align_rpy[0],
                spec.tool.align_rpy[1],
                spec.tool.align_rpy[2],
            )),
            grasp_depth: spec.tool.grasp_depth,
            approach_gap: spec.tool.approach_gap,
        };
        let mut grippers = Vec::new();
        for gr in &spec.grippers {
            let frame = robot.frame(&gr.frame).map_err(|source| TaskError::Frame {
                gripper: gr.name.clone(),
                source,
            })?;
            let finger = robot
                .frame(&gr.finger_link)
                .map_err(|source| TaskError::Frame {
                    gripper: gr.name.clone(),
                    source,
                })?;
            let corner_y = match gr.corner {
                Corner::Near => g.width / 2.0,
                Corner::Far => -g.width / 2.0,
                Corner::Middle => 0.0,
            };
            grippers.push((gr.name.clone(), frame, finger.0, GripperChain { corner_y }));
        }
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
        let scratch = Mutex::new(Scratch {
            fk: FkData::new(&robot),
            fk_q: Vec::new(),
            jac: DMatrix::zeros(6, robot.dof()),
            col: collision.scratch(),
        });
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
            scratch,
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
        let torso = self.robot.joint_index("ext_axis").ok();
        let base = |kind: StepKind, closed: bool| {
            let mut lower = self.robot.lower_limits();
            let mut upper = self.robot.upper_limits();
            lower.resize(n, 0.0);
            upper.resize(n, 0.0);
            let mut locks = vec![Lock::Free; n];
            if let (Some(t), false) = (torso, r.torso) {
                locks[t] = Lock::At(r.torso_fixed);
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

    pub fn robot(&self) -> &Robot {
        &self.robot
    }
    pub fn robot_arc(&self) -> Arc<Robot> {
        self.robot.clone()
    }
    pub fn collision(&self) -> &CollisionModel {
        &self.collision
    }
    pub fn spec(&self) -> &FoldSpec {
        &self.spec
    }
    pub fn path(&self) -> &dyn FoldPath {
        self.path.as_ref()
    }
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

    fn closure(&self, x: &[f64], out: &mut [f64], mut jac: Option<&mut DMatrix<f64>>) {
        let nr = self.robot.dof();
        let mut guard = self.scratch.lock().unwrap_or_else(|e| e.into_inner());
        let s = &mut *guard;
        if !self.cached_fk(s, x) {
            out.fill(f64::NAN);
            return;
        }
        if let Some(j) = jac.as_deref_mut() {
            j.fill(0.0);
        }
        let (idf, ip) = (self.grasp_index(), self.fold_index());
        for (k, (_, frame, _, chain)) in self.grippers.iter().enumerate() {
            let t = self.geometry.pose(
                self.path.as_ref(),
                chain,
                x[idf],
                x[ip],
                x[self.elevation_index(k)],
                x[self.azimuth_index(k)],
            );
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

    /// ||F(x)||.
    pub fn residual(&self, x: &[f64]) -> f64 {
        let mut f = vec![0.0; self.codim()];
        self.eval(x, &mut f);
        f.iter().map(|v| v * v).sum::<f64>().sqrt()
    }

    /// Collision exceptions for the kinematics in `fk`: a gripper's finger link may touch
    /// the table while its tool centre point (by forward kinematics, so this holds on and
    /// off the manifold) is within `tool.table_contact_height` of the table top.
    fn exceptions_fk(&self, fk: &FkData) -> Exceptions {
        let mut ex = Exceptions::none();
        let pose_fold_world = self.geometry.pose_world_fold.inverse();
        for (_, frame, finger, _) in &self.grippers {
            let p = nalgebra::Point3::from(fk.pose(*frame).translation.vector);
            let h = (pose_fold_world * p).z;
            // Only near the top, not below it: a tool centre point under the table top is a
            // gripper through the table, and that collision counts.
            if h < self.spec.tool.table_contact_height && h > -FINGER_BELOW_TOP {
                ex.ignore.push((*finger, self.table));
            }
        }
        ex
    }

    /// Whether the robot part of state x is free of collision. The finger links may
    /// touch the table while their tool centre point is within
    /// `tool.table_contact_height` of the table top (the grasp slide, the start and end of
    /// the fold, the release).
    pub fn collision_free(&self, x: &[f64]) -> bool {
        let nr = self.robot.dof();
        let mut guard = self.scratch.lock().unwrap_or_else(|e| e.into_inner());
        let s = &mut *guard;
        if self.robot.forward_kinematics(&x[..nr], &mut s.fk).is_err() {
            return false;
        }
        s.fk_q.clear();
        s.fk_q.extend_from_slice(&x[..nr]);
        let ex = self.exceptions_fk(&s.fk);
        self.collision.is_free(&s.fk, &ex, &mut s.col)
    }

    /// Whether the robot part of state x is free of collision in `model`, a variant of the
    /// task's own collision model (a padded one: [`CollisionModel::padded`]), with the
    /// task's exceptions.
    pub fn collision_free_in(&self, model: &CollisionModel, x: &[f64]) -> bool {
        let nr = self.robot.dof();
        let mut guard = self.scratch.lock().unwrap_or_else(|e| e.into_inner());
        let s = &mut *guard;
        if self.robot.forward_kinematics(&x[..nr], &mut s.fk).is_err() {
            return false;
        }
        s.fk_q.clear();
        s.fk_q.extend_from_slice(&x[..nr]);
        let ex = self.exceptions_fk(&s.fk);
        model.is_free(&s.fk, &ex, &mut s.col)
    }

    /// The colliding pairs of state x (with its exceptions), by name.
    pub fn colliding_pairs(&self, x: &[f64]) -> Vec<(String, String)> {
        let nr = self.robot.dof();
        let mut guard = self.scratch.lock().unwrap_or_else(|e| e.into_inner());
        let s = &mut *guard;
        if self.robot.forward_kinematics(&x[..nr], &mut s.fk).is_err() {
            return vec![];
        }
        s.fk_q.clear();
        s.fk_q.extend_from_slice(&x[..nr]);
        let ex = self.exceptions_fk(&s.fk);
        self.collision.colliding_pairs(&s.fk, &ex, &mut s.col)
    }

    /// Minimum clearance of state x (with its exceptions), m.
    pub fn clearance(&self, x: &[f64]) -> crate::collision::Clearance {
        let nr = self.robot.dof();
        let mut guard = self.scratch.lock().unwrap_or_else(|e| e.into_inner());
        let s = &mut *guard;
        s.fk_q.clear();
        if self.robot.forward_kinematics(&x[..nr], &mut s.fk).is_ok() {
            s.fk_q.extend_from_slice(&x[..nr]);
        }
        let ex = self.exceptions_fk(&s.fk);
        self.collision.clearance(&s.fk, &ex, &mut s.col)
    }

    /// Brings the scratch's forward kinematics to the robot part of x (computing it only
    /// if x's joints differ from the cached ones); false if FK fails.
    fn cached_fk(&self, s: &mut Scratch, x: &[f64]) -> bool {
        let nr = self.robot.dof();
        if s.fk_q.as_slice() != &x[..nr] {
            s.fk_q.clear();
            if self.robot.forward_kinematics(&x[..nr], &mut s.fk).is_err() {
                return false;
            }
            s.fk_q.extend_from_slice(&x[..nr]);
        }
        true
    }

    /// min(clearance, cap) at state x, m (see [`CollisionModel::clearance_within`]).
    pub fn clearance_within(&self, x: &[f64], cap: f64) -> f64 {
        let mut guard = self.scratch.lock().unwrap_or_else(|e| e.into_inner());
        let s = &mut *guard;
        if !self.cached_fk(s, x) {
            return 0.0;
        }
        let ex = self.exceptions_fk(&s.fk);
        self.collision.clearance_within(&s.fk, &ex, &mut s.col, cap)
    }

    /// min(clearance, cap) at state x and its gradient with respect to the robot joints
    /// (written to `grad[..dof]`; the rest of `grad` is zeroed): the derivative of the
    /// distance between the closest points of the nearest pair, n . (J_b - J_a) with n the
    /// unit vector from a's point to b's. Zero gradient when every pair is beyond the cap
    /// or the nearest pair overlaps.
    pub fn clearance_gradient(&self, x: &[f64], cap: f64, grad: &mut [f64]) -> f64 {
        grad.fill(0.0);
        let nr = self.robot.dof();
        let mut guard = self.scratch.lock().unwrap_or_else(|e| e.into_inner());
        let s = &mut *guard;
        if !self.cached_fk(s, x) {
            return 0.0;
        }
        let ex = self.exceptions_fk(&s.fk);
        let Some(w) = self.collision.nearest_points(&s.fk, &ex, &mut s.col, cap) else {
            return cap;
        };
        let Some((pa, pb)) = w.points else {
            return w.distance;
        };
        let gap = pb - pa;
        if gap.norm() < 1e-12 {
            return w.distance;
        }
        let n = gap / gap.norm();
        for (link, point, sign) in [(Some(w.link), pa, -1.0), (w.other_link, pb, 1.0)] {
            let Some(l) = link else { continue };
            if self
                .robot
                .point_jacobian(&s.fk, FrameId(l), &point, &mut s.jac)
                .is_err()
            {
                continue;
            }
            for (c, g) in grad.iter_mut().enumerate().take(nr) {
                let v = s.jac.fixed_view::<3, 1>(0, c);
                *g += sign * n.dot(&v);
            }
        }
        w.distance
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

    /// Whether state x is valid in `step`: inside its ranges and collision free.
    pub fn is_valid(&self, step: &Step, x: &[f64]) -> bool {
        self.range_violation(step, x).is_none() && self.collision_free(x)
    }
}

impl Constraint for FoldTask {
    fn ambient_dim(&self) -> usize {
        self.names.len()
    }
    fn codim(&self) -> usize {
        6 * self.grippers.len()
    }
    fn eval(&self, x: &[f64], out: &mut [f64]) {
        self.closure(x, out, None);
    }
    /// J = dF/dx, codim x ambient (CloPeMa with two grippers: 12 x 19).
    fn jacobian(&self, x: &[f64], out: &mut DMatrix<f64>) {
        let mut f = [0.0; 12];
        let m = self.codim();
        if m <= 12 {
            self.closure(x, &mut f[..m], Some(out));
        } else {
            let mut v = vec![0.0; m];
            self.closure(x, &mut v, Some(out));
        }
    }
}
