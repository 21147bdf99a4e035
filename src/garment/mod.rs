//! Garment fold paths (interim: the circular path only, until the garment model lands).

/// Gripper pose in the fold plane: x along the folding direction, z up, table top at 0;
/// `angle` is the tangent of the held edge at the gripper, from +x (GARMENT-MODEL.md 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPose {
    pub x: f64,
    pub z: f64,
    pub angle: f64,
}

/// A fold path: gripper pose over progress p in [0, 1] and its derivative.
pub trait FoldPath: Send + Sync {
    fn pose(&self, p: f64) -> PathPose;
    fn derivative(&self, p: f64) -> PathPose;
    fn length_moving(&self) -> f64;
}

/// Rigid hinge at the folding line (GARMENT-MODEL.md 3): half circle of radius L.
#[derive(Debug, Clone)]
pub struct CircularPath {
    pub x_f: f64,
    pub l: f64,
}

impl CircularPath {
    pub fn new(x_f: f64, l: f64) -> CircularPath {
        CircularPath { x_f, l }
    }
}

impl FoldPath for CircularPath {
    fn pose(&self, p: f64) -> PathPose {
        let th = std::f64::consts::PI * (1.0 - p);
        PathPose {
            x: self.x_f + self.l * th.cos(),
            z: self.l * th.sin(),
            angle: th - std::f64::consts::PI,
        }
    }
    fn derivative(&self, p: f64) -> PathPose {
        let th = std::f64::consts::PI * (1.0 - p);
        let dth = -std::f64::consts::PI;
        PathPose {
            x: -self.l * th.sin() * dth,
            z: self.l * th.cos() * dth,
            angle: dth,
        }
    }
    fn length_moving(&self) -> f64 {
        self.l
    }
}
