//! SO(3) maps shared by the task closure and the arm IK: the log map (rotation vector of
//! a rotation matrix) and the inverse of the left Jacobian, through which an angular
//! velocity becomes the rate of change of the rotation vector (Sola, Deray and
//! Atchuthan, "A micro Lie theory for state estimation in robotics", 2018, the SO(3)
//! Jacobians of its appendix).

use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

/// Rotation vector of R (the SO(3) log map), accurate near the identity.
pub fn log_so3(r: &Matrix3<f64>) -> Vector3<f64> {
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r));
    let (mut w, mut v) = (q.w, q.imag());
    if w < 0.0 {
        w = -w;
        v = -v;
    }
    let s = v.norm();
    if s < 1e-12 {
        return v * (2.0 / w);
    }
    v * (2.0 * s.atan2(w) / s)
}

/// Inverse of the left Jacobian of SO(3) at rotation vector e:
/// `d log(exp([w]x) R) = J_l^{-1}(log R) w`.
pub fn inverse_left_jacobian(e: &Vector3<f64>) -> Matrix3<f64> {
    let th = e.norm();
    let k = e.cross_matrix();
    let c = if th < 1e-4 {
        1.0 / 12.0 + th * th / 720.0
    } else {
        1.0 / (th * th) - (1.0 + th.cos()) / (2.0 * th * th.sin())
    };
    Matrix3::identity() - 0.5 * k + c * k * k
}
