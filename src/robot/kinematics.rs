//! Forward kinematics and geometric Jacobians.

use nalgebra::{DMatrix, Isometry3, Translation3, UnitQuaternion, Vector3};

use super::model::{FrameId, JointKind, Robot};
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
            let parent = data.poses[joint.parent];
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
            data.poses[joint.child] = pose;
        }
        Ok(())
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
}
