//! The task side of the closure (FOLD-TASK.md 2): the pose each gripper's tool frame must
//! have, and its derivatives with respect to the virtual joints.
//!
//! ```text
//! T_task = T_world_fold * T_corner * T_path(d_f, p) * Ry(epsilon) * Rz(alpha) * T_align
//! ```
//!
//! Fold frame: origin on the folding line at the garment's centre line, on the table top;
//! x along the folding direction, y along the folding line, z up. The path frame has its
//! origin at the tool centre point and turns with the held garment about the fold y axis
//! by beta = -a, where a is the held-edge angle of the fold path (garment::PathPose: the
//! direction from the gripper into the garment, 0 while it lies flat, -pi once laid over).
//!
//! The gripper holds the edge flat during the grasp (a = 0) and lays it flat at the end
//! (a = -pi). Over the first and last [`ANGLE_BLEND`] of progress the orientation is a
//! convex C2 (smootherstep) blend of the flat value and the path's own angle: the ideal
//! gravity fold hangs the edge straight down from the first instant, and the physics path
//! turns its edge by tens of degrees in the first centimetre; neither can be followed by
//! a gripper that slid in flat without a jump or a whip of the wrist.

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};

use crate::garment::FoldPath;

/// Fraction of fold progress at each end over which the gripper orientation blends from
/// flat into the path's own angle (see the module doc).
pub const ANGLE_BLEND: f64 = 0.1;

/// The constant geometry of one gripper's chain.
#[derive(Debug, Clone)]
pub struct GripperChain {
    /// Offset of the held corner along the folding line (fold y), m.
    pub corner_y: f64,
    /// This gripper's tool frame relative to the path frame (T_align).
    pub rot_path_tool: Rotation3<f64>,
    /// Fraction of the held edge's turn the tool follows: 1 for an edge grasp (the tool
    /// turns over with the cloth), less for a pinch grasp that holds the tool's
    /// orientation partly (0: not at all); the elevation relaxation covers the rest.
    pub follow: f64,
}

/// Shared constant geometry of the task chain.
#[derive(Debug, Clone)]
pub struct TaskGeometry {
    /// Fold frame in base_link.
    pub pose_world_fold: Isometry3<f64>,
    /// Finger tip depth under the garment past its edge, m.
    pub grasp_depth: f64,
    /// Start of the grasp slide outside the edge, m.
    pub approach_gap: f64,
}

/// Task pose of one gripper and its derivatives (all in base_link).
#[derive(Debug, Clone)]
pub struct TaskPose {
    /// Tool centre point in base_link, m.
    pub position: Vector3<f64>,
    /// Tool orientation in base_link.
    pub rotation: Matrix3<f64>,
    /// d position / d p, d position / d d_f.
    pub dpos_dp: Vector3<f64>,
    /// d position / d d_f.
    pub dpos_ddf: Vector3<f64>,
    /// Angular velocity of the task frame per unit p, epsilon, alpha.
    pub w_p: Vector3<f64>,
    /// Angular velocity of the task frame per unit elevation.
    pub w_elevation: Vector3<f64>,
    /// Angular velocity of the task frame per unit azimuth.
    pub w_azimuth: Vector3<f64>,
    /// Height of the tool centre point above the table top, m.
    pub height: f64,
}

impl TaskGeometry {
    /// The orientation angle a_b(p) (the path angle blended into the flat end values) and
    /// its derivative.
    pub fn blended_angle(path: &dyn FoldPath, p: f64) -> (f64, f64) {
        let (e, de) = path.pose_and_derivative(p);
        Self::blend(e.angle, de.angle, p)
    }

    /// [`TaskGeometry::blended_angle`] from the path's angle `a` and its derivative `da`
    /// at p.
    fn blend(a: f64, da: f64, p: f64) -> (f64, f64) {
        let (flat0, flat1) = (0.0, -std::f64::consts::PI);
        let smooth = |t: f64| -> (f64, f64) {
            if !(0.0..=1.0).contains(&t) {
                return (t.clamp(0.0, 1.0), 0.0);
            }
            // Smootherstep: zero first and second derivatives at both ends (C2 joins).
            (
                t * t * t * (10.0 - 15.0 * t + 6.0 * t * t),
                30.0 * t * t * (1.0 - t) * (1.0 - t),
            )
        };
        let b = ANGLE_BLEND;
        // w0: 1 at p = 0 falling to 0 at p = b; w1: 0 at 1 - b rising to 1 at p = 1.
        let (s0, ds0) = smooth(p / b);
        let (w0, dw0) = (1.0 - s0, -ds0 / b);
        let (s1, ds1) = smooth((p - (1.0 - b)) / b);
        let (w1, dw1) = (s1, ds1 / b);
        // Convex blend: near the ends the flat value dominates, so a path whose own angle
        // turns fast there (the physics path leaves the table with its edge turning by
        // tens of degrees per centimetre) is followed smoothly.
        (
            (1.0 - w0 - w1) * a + w0 * flat0 + w1 * flat1,
            (1.0 - w0 - w1) * da + dw0 * (flat0 - a) + dw1 * (flat1 - a),
        )
    }

    /// Tool centre point in the fold plane (x, z) and its derivatives for progress values
    /// (d_f, p): the held point sits `grasp_depth` inside the edge along the garment; the
    /// grasp slide comes in from `approach_gap` outside the edge, the release goes back out.
    #[allow(clippy::type_complexity)]
    fn tcp(
        &self,
        path: &dyn FoldPath,
        d_f: f64,
        p: f64,
    ) -> ([f64; 2], [f64; 2], [f64; 2], f64, f64) {
        let (e, de) = path.pose_and_derivative(p);
        let (a, da) = Self::blend(e.angle, de.angle, p);
        let g = self.grasp_depth;
        let slide = self.approach_gap + g;
        let (s, c) = a.sin_cos();
        // Inward direction u = (cos a, sin a). The held point is at edge + g u; the finger
        // slides along u: it is `slide` short of that at d_f = 0 (before the grasp, and
        // again once it has withdrawn after the release).
        let r = g - (1.0 - d_f) * slide;
        let x = e.x + r * c;
        let z = e.z + r * s;
        let dx_dp = de.x - r * s * da;
        let dz_dp = de.z + r * c * da;
        ([x, z], [dx_dp, dz_dp], [slide * c, slide * s], a, da)
    }

    /// The task pose of a gripper at (d_f, p, elevation, azimuth).
    pub fn pose(
        &self,
        path: &dyn FoldPath,
        chain: &GripperChain,
        d_f: f64,
        p: f64,
        elevation: f64,
        azimuth: f64,
    ) -> TaskPose {
        let ([x, z], [dx, dz], [sx, sz], a, da) = self.tcp(path, d_f, p);
        let r_wf = self.pose_world_fold.rotation.to_rotation_matrix();
        let o = self.pose_world_fold.translation.vector;
        let position = o + r_wf * Vector3::new(x, chain.corner_y, z);
        let beta = -chain.follow * a;
        let r_turn = Rotation3::from_axis_angle(&Vector3::y_axis(), beta + elevation);
        let r_az = Rotation3::from_axis_angle(&Vector3::z_axis(), azimuth);
        let rotation = (r_wf * r_turn * r_az * chain.rot_path_tool).into_inner();
        let y_world = r_wf * Vector3::y();
        TaskPose {
            position,
            rotation,
            dpos_dp: r_wf * Vector3::new(dx, 0.0, dz),
            dpos_ddf: r_wf * Vector3::new(sx, 0.0, sz),
            w_p: -y_world * (chain.follow * da),
            w_elevation: y_world,
            w_azimuth: (r_wf * r_turn) * Vector3::z(),
            height: z,
        }
    }

    /// Fold frame: origin at (x_f, y_c, top_z) with the given yaw about z.
    pub fn fold_frame(x_f: f64, y_c: f64, top_z: f64, yaw: f64) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::new(x_f, y_c, top_z),
            UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
        )
    }
}
