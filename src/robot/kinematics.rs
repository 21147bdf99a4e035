//! Forward kinematics and geometric Jacobians.

use nalgebra::{DMatrix, Isometry3, Translation3, UnitQuaternion, Vector3};

use super::model::{FrameId, Joint, JointKind, Robot};
use super::RobotError;

/// Per-thread scratch of forward kinematics: the pose of every link in the root frame
/// for the configuration last passed to [`Robot::forward_kinematics`].
#[derive(Debug, Clone)]
pub struct FkData {
    /// `poses[l]` is `pose_root_link` of link `l` (topological order, as [`Robot::links`]).
    pub poses: Vec<Isometry3<f64>>,
}

impl FkData {
    /// Scratch sized for `robot`, all poses at identity.
    pub fn new(robot: &Robot) -> FkData {
        FkData {
            poses: vec![Isometry3::identity(); robot.links.len()],
        }
    }

    /// The pose of `frame` in the root frame (base_link for CloPeMa).
    pub fn pose(&self, frame: FrameId) -> &Isometry3<f64> {
        &self.poses[frame.0]
    }
}

/// The pose of `joint`'s child link from its parent link's pose and the configuration.
#[inline(always)]
fn child_pose(joint: &Joint, parent: &Isometry3<f64>, q: &[f64]) -> Isometry3<f64> {
    let mut pose = parent * joint.origin;
    match (joint.kind, joint.value(q)) {
        (JointKind::Revolute | JointKind::Continuous, Some(v)) => {
            pose.rotation *= UnitQuaternion::from_axis_angle(&joint.axis, v);
        }
        (JointKind::Prismatic, Some(v)) => {
            pose *= Translation3::from(joint.axis.into_inner() * v);
        }
        _ => {}
    }
    pose
}

impl Robot {
    /// Forward kinematics of every link in one pass: fills `data.poses` with the pose of
    /// each link in the root frame for configuration `q` (length [`Robot::dof`], in
    /// configuration order). Only the length is checked here (hot path); check user input
    /// with [`Robot::check_configuration`].
    pub fn forward_kinematics(&self, q: &[f64], data: &mut FkData) -> Result<(), RobotError> {
        if q.len() != self.dof() {
            return Err(RobotError::JointCount {
                expected: self.dof(),
                got: q.len(),
            });
        }
        if data.poses.len() != self.links.len() {
            data.poses.resize(self.links.len(), Isometry3::identity());
        }
        data.poses[0] = Isometry3::identity();
        // Links are in topological order and joints in the order of their child links,
        // so joint i moves link i + 1 and its parent pose is already known.
        for joint in &self.joints {
            data.poses[joint.child] = child_pose(joint, &data.poses[joint.parent], q);
        }
        Ok(())
    }

    /// The pose of `frame` alone for configuration `q`: only the joints from the root to
    /// the frame's link, each composed as [`Robot::forward_kinematics`] composes it and in
    /// the same order, so bit for bit the pose that gives, at the cost of the frame's
    /// chain rather than the whole tree.
    pub fn chain_pose(&self, q: &[f64], frame: FrameId) -> Result<Isometry3<f64>, RobotError> {
        if q.len() != self.dof() {
            return Err(RobotError::JointCount {
                expected: self.dof(),
                got: q.len(),
            });
        }
        // Joint i moves link i + 1 (links in topological order, joints in the order of
        // their child links): the joints up from the frame's link, then root first.
        const DEPTH: usize = 64;
        let mut up = [0usize; DEPTH];
        let (mut k, mut l) = (0, frame.0);
        while l != 0 {
            if k == DEPTH {
                return self.frame_pose(q, frame);
            }
            let j = l - 1;
            debug_assert_eq!(self.joints[j].child, l);
            up[k] = j;
            k += 1;
            l = self.joints[j].parent;
        }
        let mut pose = Isometry3::identity();
        for &j in up[..k].iter().rev() {
            pose = child_pose(&self.joints[j], &pose, q);
        }
        Ok(pose)
    }

    /// The pose of `frame` for `q`, composed on from `base`, the pose of `from` (a link on
    /// the path from the root to the frame's link): the joints below `from` only, each
    /// composed as [`Robot::chain_pose`] composes it and in the same order, so bit for bit
    /// the pose that gives when `base` is its pose of `from`. For poses that vary only
    /// joints below `from` ([`Robot::first_link_moved_by`]), the part above is then
    /// composed once. `None` if `q` has the wrong length or `from` is not on the path.
    pub fn chain_pose_from(
        &self,
        q: &[f64],
        frame: FrameId,
        from: FrameId,
        base: &Isometry3<f64>,
    ) -> Option<Isometry3<f64>> {
        if q.len() != self.dof() {
            return None;
        }
        const DEPTH: usize = 64;
        let mut up = [0usize; DEPTH];
        let (mut k, mut l) = (0, frame.0);
        while l != from.0 {
            if l == 0 {
                return None;
            }
            if k == DEPTH {
                // Deeper than the buffer: the whole tree's pose (the same pose), if `from`
                // is on the path.
                while l != from.0 && l != 0 {
                    l = self.joints[l - 1].parent;
                }
                return (l == from.0)
                    .then(|| self.frame_pose(q, frame).ok())
                    .flatten();
            }
            let j = l - 1;
            up[k] = j;
            k += 1;
            l = self.joints[j].parent;
        }
        let mut pose = *base;
        for &j in up[..k].iter().rev() {
            pose = child_pose(&self.joints[j], &pose, q);
        }
        Some(pose)
    }

    /// The highest link on the path from the root to `frame` whose pose varies with a
    /// configuration coordinate in `coords` (the parent link of the first joint driven by
    /// one of them, mimic joints included), or the frame's own link if none drives a joint
    /// on the path: the `from` of [`Robot::chain_pose_from`] for poses that vary `coords`.
    pub fn first_link_moved_by(&self, frame: FrameId, coords: &[usize]) -> FrameId {
        self.chain[frame.0]
            .iter()
            .find(|(c, _)| coords.contains(c))
            .map_or(frame, |&(_, j)| FrameId(self.joints[j].parent))
    }

    /// Allocating convenience: the pose of `frame` for configuration `q`.
    pub fn frame_pose(&self, q: &[f64], frame: FrameId) -> Result<Isometry3<f64>, RobotError> {
        let mut data = FkData::new(self);
        self.forward_kinematics(q, &mut data)?;
        Ok(*data.pose(frame))
    }

    /// Geometric Jacobian of `frame` with respect to the active joints, in the root frame,
    /// evaluated at the configuration whose kinematics `data` holds.
    ///
    /// `out` is 6 x dof (for CloPeMa 6 x 13): rows 0..3 the linear velocity of the frame
    /// origin, rows 3..6 the angular velocity, both in root coordinates; column `i` is
    /// joint `i` of the configuration. Joints that do not move the frame give zero columns
    /// (for `r1_ee`, the seven r2 columns).
    pub fn frame_jacobian(
        &self,
        data: &FkData,
        frame: FrameId,
        out: &mut DMatrix<f64>,
    ) -> Result<(), RobotError> {
        let p_frame = data.poses[frame.0].translation.vector;
        self.point_jacobian(data, frame, &p_frame, out)
    }

    /// The 6 x dof Jacobian of a point fixed to `frame`, at `point` (root coordinates):
    /// rows 0..3 its linear velocity, rows 3..6 the frame's angular velocity.
    pub fn point_jacobian(
        &self,
        data: &FkData,
        frame: FrameId,
        point: &Vector3<f64>,
        out: &mut DMatrix<f64>,
    ) -> Result<(), RobotError> {
        if out.nrows() != 6 || out.ncols() != self.dof() {
            return Err(RobotError::JacobianShape {
                rows: out.nrows(),
                cols: out.ncols(),
                expected: self.dof(),
            });
        }
        out.fill(0.0);
        let p_frame = *point;
        // A mimic joint adds its motion, times its multiplier, to the column of the joint
        // it follows (which may itself be in the chain), so columns are summed.
        for &(a, j) in &self.chain[frame.0] {
            let joint = &self.joints[j];
            let k = joint.mimic.map_or(1.0, |m| m.multiplier);
            let child = &data.poses[joint.child];
            let z = child.rotation * joint.axis.into_inner();
            match joint.kind {
                JointKind::Prismatic => {
                    let mut col = out.fixed_view_mut::<3, 1>(0, a);
                    col += z * k;
                }
                _ => {
                    let lin = z.cross(&(p_frame - child.translation.vector));
                    let mut col = out.fixed_view_mut::<3, 1>(0, a);
                    col += lin * k;
                    let mut col = out.fixed_view_mut::<3, 1>(3, a);
                    col += z * k;
                }
            }
        }
        Ok(())
    }

    /// The gradient of the contraction `sum_{r,c} W[r,c] J[r,c](q)` of `frame`'s geometric
    /// Jacobian J ([`Robot::frame_jacobian`]) with a weight W held fixed: `out[b]` gets
    /// d/dq_b of it added, at the configuration whose kinematics `data` holds. `w` is 6 x
    /// dof (rows as J's: linear, then angular).
    ///
    /// The derivatives of J's columns are those of the kinematic Hessian of a serial
    /// chain: a revolute joint b before joint c in the chain turns c's column about b's
    /// axis (d J_c / d q_b = z_b x J_c, both halves); a joint b at or after c moves the
    /// frame's origin, which changes the linear half of a revolute c's column by
    /// z_c x v_b, v_b the linear half of b's column (see Haviland and Corke, "Manipulator
    /// differential kinematics, part I", IEEE RAM 2023). The contraction turns each
    /// double sum over the chain into a prefix or suffix sum, so the cost is linear in the
    /// chain's length and nothing is allocated. Mimic joints count with their multiplier,
    /// as in [`Robot::point_jacobian`].
    pub fn jacobian_contraction_gradient(
        &self,
        data: &FkData,
        frame: FrameId,
        w: &nalgebra::DMatrixView<'_, f64>,
        out: &mut [f64],
    ) -> Result<(), RobotError> {
        if w.nrows() != 6 || w.ncols() != self.dof() || out.len() != self.dof() {
            return Err(RobotError::JacobianShape {
                rows: w.nrows(),
                cols: w.ncols(),
                expected: self.dof(),
            });
        }
        let p = data.poses[frame.0].translation.vector;
        let chain = &self.chain[frame.0];
        // A chain joint's axis, its column's halves (unscaled), multiplier, and whether it
        // turns.
        let column = |j: usize| {
            let joint = &self.joints[j];
            let k = joint.mimic.map_or(1.0, |m| m.multiplier);
            let child = &data.poses[joint.child];
            let z = child.rotation * joint.axis.into_inner();
            match joint.kind {
                JointKind::Prismatic => (z, z, Vector3::zeros(), k, false),
                _ => (z, z.cross(&(p - child.translation.vector)), z, k, true),
            }
        };
        let w_lin = |a: usize| Vector3::new(w[(0, a)], w[(1, a)], w[(2, a)]);
        let w_ang = |a: usize| Vector3::new(w[(3, a)], w[(4, a)], w[(5, a)]);
        // Joints b at or after c: sum over c <= b of k_c (W_lin[c] x z_c) (revolute c),
        // dotted with k_b v_b.
        let mut prefix = Vector3::zeros();
        for &(a, j) in chain {
            let (z, lin, _, k, turns) = column(j);
            if turns {
                prefix += w_lin(a).cross(&z) * k;
            }
            out[a] += k * lin.dot(&prefix);
        }
        // Revolute b before c: sum over c > b of k_c (J_c x W[c]) (both halves), dotted with
        // k_b z_b.
        let mut suffix = Vector3::zeros();
        for &(a, j) in chain.iter().rev() {
            let (z, lin, ang, k, turns) = column(j);
            if turns {
                out[a] += k * z.dot(&suffix);
            }
            suffix += (lin.cross(&w_lin(a)) + ang.cross(&w_ang(a))) * k;
        }
        Ok(())
    }
}
