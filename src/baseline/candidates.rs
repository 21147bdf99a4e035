//! The baseline's discretisation: the closed-chain path as a list of path points, the
//! relaxed values as candidates, and the value grids they come from.

use nalgebra::{Matrix3, Rotation3, Vector3};

use super::IkOptions;
use crate::task::FoldTask;

/// Fine sampling of each phase (grasp, fold, release) from which the path points are
/// picked: the fold's path curves, so it is sampled 20 times finer than the straight
/// slides. Fine enough that no picked step exceeds the position and angle steps by more
/// than a sample's share.
pub const FINE_SAMPLES: [usize; 3] = [400, 8000, 400];

/// A point of the closed-chain path: phase 0 grasp, 1 fold, 2 release; u in [0, 1].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPoint {
    /// 0 grasp, 1 fold, 2 release.
    pub phase: u8,
    /// Progress within the phase, 0..1.
    pub u: f64,
}

impl PathPoint {
    /// The task's progress coordinates (d_f, p) at this point.
    pub fn df_p(self) -> (f64, f64) {
        match self.phase {
            0 => (self.u, 0.0),
            1 => (1.0, self.u),
            _ => (1.0 - self.u, 1.0),
        }
    }

    /// The phase's name.
    pub fn phase_name(self) -> &'static str {
        ["the grasp", "the fold", "the release"][usize::from(self.phase.min(2))]
    }

    /// "the fold at p = 0.42".
    pub fn describe(self) -> String {
        match self.phase {
            0 => format!("the grasp at d_f = {:.2}", self.u),
            1 => format!("the fold at p = {:.2}", self.u),
            _ => format!("the release at d_f = {:.2}", 1.0 - self.u),
        }
    }
}

/// C2 smootherstep on [0, 1], clamped outside.
pub fn smootherstep(t: f64) -> f64 {
    let t = t.clamp(0.0, 1.0);
    t * t * t * (10.0 - 15.0 * t + 6.0 * t * t)
}

/// One arm's relaxed values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmCandidate {
    /// Azimuth over grasp, fold and release, rad.
    pub azimuth: f64,
    /// Elevation after the ramp, rad.
    pub elevation: f64,
}

impl ArmCandidate {
    /// The elevation at a path point: 0 in the grasp, ramped C2-smoothly to the candidate
    /// over the first `ramp` of the fold, then held.
    pub fn elevation_at(&self, pt: PathPoint, ramp: f64) -> f64 {
        match pt.phase {
            0 => 0.0,
            1 => self.elevation * smootherstep(pt.u / ramp),
            _ => self.elevation,
        }
    }
}

/// One arm's virtual joints along the path: its azimuth (constant over grasp, fold and
/// release) and its elevation at every path point.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmVirtual {
    /// Azimuth, rad.
    pub azimuth: f64,
    /// Elevation per path point, rad.
    pub elevation: Vec<f64>,
}

impl ArmCandidate {
    /// The candidate's virtual joints at every one of `points`.
    pub fn along(&self, points: &[PathPoint], ramp: f64) -> ArmVirtual {
        ArmVirtual {
            azimuth: self.azimuth,
            elevation: points.iter().map(|&p| self.elevation_at(p, ramp)).collect(),
        }
    }
}

/// The path points of grasp, fold and release: consecutive gripper poses differ by at most
/// the position and angle steps, for every arm and any elevation up to `max_elevation`.
pub fn discretise(task: &FoldTask, opts: &IkOptions, max_elevation: f64) -> Vec<PathPoint> {
    let ng = task.gripper_count();
    let n = task.coordinates().len();
    let mut out = Vec::new();
    for (phase, fine) in [
        (0u8, FINE_SAMPLES[0]),
        (1, FINE_SAMPLES[1]),
        (2, FINE_SAMPLES[2]),
    ] {
        let pose = |u: f64| -> Vec<(Vector3<f64>, Matrix3<f64>)> {
            let mut x = vec![0.0; n];
            let (df, p) = PathPoint { phase, u }.df_p();
            x[task.grasp_index()] = df;
            x[task.fold_index()] = p;
            (0..ng)
                .map(|k| {
                    let t = task.task_pose(k, &x);
                    (t.position, t.rotation)
                })
                .collect()
        };
        let ramp = |u: f64| {
            if phase == 1 {
                max_elevation * smootherstep(u / opts.elevation_ramp)
            } else {
                0.0
            }
        };
        let mut prev = pose(0.0);
        let mut acc = 0.0;
        out.push(PathPoint { phase, u: 0.0 });
        for j in 1..=fine {
            let (u0, u1) = ((j - 1) as f64 / fine as f64, j as f64 / fine as f64);
            let cur = pose(u1);
            let de = (ramp(u1) - ramp(u0)).abs();
            let c = prev
                .iter()
                .zip(&cur)
                .map(|((p0, r0), (p1, r1))| {
                    let ang = Rotation3::from_matrix_unchecked(r1 * r0.transpose()).angle();
                    ((p1 - p0).norm() / opts.position_step).max((ang + de) / opts.angle_step)
                })
                .fold(0.0, f64::max);
            if acc + c > 1.0 && j > 1 {
                out.push(PathPoint { phase, u: u0 });
                acc = 0.0;
            }
            acc += c;
            prev = cur;
        }
        out.push(PathPoint { phase, u: 1.0 });
    }
    out
}

/// Evenly spaced values in [-h, h], zero first, then by size (positive first).
pub fn value_grid(h: f64, n: usize) -> Vec<f64> {
    let mut v: Vec<f64> = if n <= 1 || h == 0.0 {
        vec![0.0]
    } else {
        (0..n)
            .map(|i| -h + 2.0 * h * i as f64 / (n - 1) as f64)
            .collect()
    };
    v.sort_by(|a, b| a.abs().total_cmp(&b.abs()).then(b.total_cmp(a)));
    v.dedup();
    v
}
