//! The task's queries at a state: ||F||, collision (with the finger's table contact
//! excepted while it grasps), clearance and its gradient. They write into a caller-owned
//! [`TaskScratch`] (one per thread), as the robot's kinematics write into `FkData`.

use nalgebra::DMatrix;

use super::chain::TaskPose;
use super::fold_task::{FoldTask, FINGER_BELOW_TOP};
use crate::collision::{Clearance, CollisionModel, CollisionScratch, Exceptions};
use crate::manifold::{Constraint, Workspace};
use crate::robot::{FkData, FrameId};

/// Per-thread scratch of a [`FoldTask`]'s queries: the forward kinematics of the last
/// robot configuration (projection evaluates F and J at the same x: the second call
/// reuses the first's kinematics), a 6 x dof Jacobian and the collision scratch. Made by
/// [`FoldTask::scratch`]; a scratch made for another task is rebuilt on first use.
#[derive(Debug, Clone)]
pub struct TaskScratch {
    task: u64,
    pub(crate) fk: FkData,
    /// The robot configuration whose kinematics `fk` holds.
    pub(crate) fk_q: Vec<f64>,
    pub(crate) jac: DMatrix<f64>,
    pub(crate) col: CollisionScratch,
    /// Per gripper, the task pose last computed and its four coordinates (their bits).
    pub(crate) task_poses: Vec<Option<([u64; 4], TaskPose)>>,
    /// [`FoldTask::manipulability_gradient`]'s G (then W) and G G^T (then its factor).
    pub(crate) manip_g: DMatrix<f64>,
    pub(crate) manip_a: DMatrix<f64>,
}

impl FoldTask {
    /// Scratch for this task's queries (one per thread).
    pub fn scratch(&self) -> TaskScratch {
        let robot = self.robot();
        TaskScratch {
            task: self.id(),
            fk: FkData::new(robot),
            fk_q: Vec::new(),
            jac: DMatrix::zeros(6, robot.dof()),
            col: self.collision().scratch(),
            task_poses: Vec::new(),
            manip_g: DMatrix::zeros(0, 0),
            manip_a: DMatrix::zeros(0, 0),
        }
    }

    /// `s`, rebuilt if it was made for another task.
    pub(crate) fn fit<'s>(&self, s: &'s mut TaskScratch) -> &'s mut TaskScratch {
        if s.task != self.id() {
            *s = self.scratch();
        }
        s
    }

    /// The task scratch held by a constraint workspace (made on first use).
    pub(crate) fn scratch_in<'w>(&self, ws: &'w mut Workspace) -> &'w mut TaskScratch {
        let s = ws.get(|| self.scratch());
        self.fit(s)
    }

    /// J(x) into `out` (codim x ambient, 12 x 19 for CloPeMa with two grippers) with the
    /// caller's task scratch: [`Constraint::jacobian`] without a workspace.
    pub fn jacobian_with(&self, x: &[f64], out: &mut DMatrix<f64>, s: &mut TaskScratch) {
        let m = self.codim();
        let mut f = [0.0; 12];
        let s = self.fit(s);
        if m <= 12 {
            self.closure(x, &mut f[..m], Some(out), s);
        } else {
            let mut v = vec![0.0; m];
            self.closure(x, &mut v, Some(out), s);
        }
    }

    /// ||F(x)||.
    pub fn residual(&self, x: &[f64], s: &mut TaskScratch) -> f64 {
        let m = self.codim();
        let mut f = [0.0; 12];
        if m <= 12 {
            let s = self.fit(s);
            self.closure(x, &mut f[..m], None, s);
            f[..m].iter().map(|v| v * v).sum::<f64>().sqrt()
        } else {
            let mut v = vec![0.0; m];
            let s = self.fit(s);
            self.closure(x, &mut v, None, s);
            v.iter().map(|v| v * v).sum::<f64>().sqrt()
        }
    }

    /// Collision exceptions for the kinematics in `fk`: a gripper's finger link may touch
    /// the table while its tool centre point (by forward kinematics, so this holds on and
    /// off the manifold) is within `tool.table_contact_height` of the table top.
    fn exceptions_fk(&self, fk: &FkData) -> Exceptions {
        let mut ex = Exceptions::none();
        let pose_fold_world = self.geometry().pose_world_fold.inverse();
        for (_, frame, fingers, _) in self.grippers() {
            let p = nalgebra::Point3::from(fk.pose(*frame).translation.vector);
            let h = (pose_fold_world * p).z;
            // Only near the top, not below it: a tool centre point under the table top is a
            // gripper through the table, and that collision counts.
            if h < self.spec().tool.table_contact_height && h > -FINGER_BELOW_TOP {
                for &f in fingers {
                    ex.ignore.push((f, self.table_index()));
                }
            }
        }
        ex
    }

    /// Whether the robot part of state x is free of collision. The finger links may
    /// touch the table while their tool centre point is within
    /// `tool.table_contact_height` of the table top (the grasp slide, the start and end of
    /// the fold, the release).
    pub fn collision_free(&self, x: &[f64], s: &mut TaskScratch) -> bool {
        let s = self.fit(s);
        if !self.cached_fk(s, x) {
            return false;
        }
        let ex = self.exceptions_fk(&s.fk);
        self.collision().is_free(&s.fk, &ex, &mut s.col)
    }

    /// Whether the robot part of state x is free of collision in `model`, a variant of the
    /// task's own collision model (a padded one: [`CollisionModel::padded`]), with the
    /// task's exceptions.
    pub fn collision_free_in(
        &self,
        model: &CollisionModel,
        x: &[f64],
        s: &mut TaskScratch,
    ) -> bool {
        let s = self.fit(s);
        if !self.cached_fk(s, x) {
            return false;
        }
        let ex = self.exceptions_fk(&s.fk);
        model.is_free(&s.fk, &ex, &mut s.col)
    }

    /// The colliding pairs of state x (with its exceptions), by name.
    pub fn colliding_pairs(&self, x: &[f64], s: &mut TaskScratch) -> Vec<(String, String)> {
        let s = self.fit(s);
        if !self.cached_fk(s, x) {
            return vec![];
        }
        let ex = self.exceptions_fk(&s.fk);
        self.collision().colliding_pairs(&s.fk, &ex, &mut s.col)
    }

    /// Minimum clearance of state x (with its exceptions), m.
    pub fn clearance(&self, x: &[f64], s: &mut TaskScratch) -> Clearance {
        let s = self.fit(s);
        if !self.cached_fk(s, x) {
            return Clearance {
                distance: 0.0,
                between: (String::new(), String::new()),
            };
        }
        let ex = self.exceptions_fk(&s.fk);
        self.collision().clearance(&s.fk, &ex, &mut s.col)
    }

    /// Brings the scratch's forward kinematics to the robot part of x (computing it only
    /// if x's joints differ from the cached ones); false if FK fails.
    pub(crate) fn cached_fk(&self, s: &mut TaskScratch, x: &[f64]) -> bool {
        let nr = self.robot().dof();
        if s.fk_q.as_slice() != &x[..nr] {
            s.fk_q.clear();
            if self
                .robot()
                .forward_kinematics(&x[..nr], &mut s.fk)
                .is_err()
            {
                return false;
            }
            s.fk_q.extend_from_slice(&x[..nr]);
        }
        true
    }

    /// min(clearance, cap) at state x, m (see [`CollisionModel::clearance_within`]).
    pub fn clearance_within(&self, x: &[f64], cap: f64, s: &mut TaskScratch) -> f64 {
        let s = self.fit(s);
        if !self.cached_fk(s, x) {
            return 0.0;
        }
        let ex = self.exceptions_fk(&s.fk);
        self.collision()
            .clearance_within(&s.fk, &ex, &mut s.col, cap)
    }

    /// min(clearance, cap) at state x and its gradient with respect to the robot joints
    /// (written to `grad[..dof]`; the rest of `grad` is zeroed): the derivative of the
    /// distance between the closest points of the nearest pair, n . (J_b - J_a) with n the
    /// unit vector from a's point to b's. Zero gradient when every pair is beyond the cap
    /// or the nearest pair overlaps.
    pub fn clearance_gradient(
        &self,
        x: &[f64],
        cap: f64,
        grad: &mut [f64],
        s: &mut TaskScratch,
    ) -> f64 {
        grad.fill(0.0);
        let nr = self.robot().dof();
        let s = self.fit(s);
        if !self.cached_fk(s, x) {
            return 0.0;
        }
        let ex = self.exceptions_fk(&s.fk);
        let Some(w) = self.collision().nearest_points(&s.fk, &ex, &mut s.col, cap) else {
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
                .robot()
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
}
