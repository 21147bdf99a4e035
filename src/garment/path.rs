//! Fold paths: the gripper pose as a function of fold progress p (GARMENT-MODEL.md 1-4).
//!
//! **Frame.** Fold plane: x along the folding direction (from the grasped edge towards the
//! folding line), z up, table top at z = 0, folding line at `x = x_f`.
//!
//! **Angle convention.** `PathPose::angle` is the direction of the held garment at the
//! gripper, pointing *from the gripper into the garment* (towards the folding line along
//! the material), measured from +x towards +z, radians, unwrapped (continuous in p):
//!
//! * p = 0, edge lying flat on the table, garment towards +x: angle = 0;
//! * garment hanging straight down from the gripper: angle = -pi/2;
//! * p = 1, edge laid on the fixed part, garment pointing back (-x): angle = -pi.
//!
//! With the string tangent theta of GARMENT-MODEL.md 4.1 (arc length running from the
//! table towards the gripper) this is `angle = theta(gripper) - pi`. The robot's tool
//! frame (FOLD-TASK.md 2: tool z along the held garment towards the folding line at the
//! grasp) is the rotation of the grasp frame by `angle` about the fold frame's -y axis
//! (so that +x turns towards +z for positive angle).
//!
//! **Progress outside [0, 1]** is the caller's bug; nothing clamps, nothing returns NaN:
//! the linear path extends its first/second straight segment, the circular path
//! continues on its circle, the physics path extrapolates linearly with its end
//! derivative.

use super::error::GarmentError;
use super::phases::FoldPhases;
use super::strip::Strip;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Gripper pose in the fold plane: position (metres) and held-edge angle (radians).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PathPose {
    /// x, metres.
    pub x: f64,
    /// z, metres.
    pub z: f64,
    /// Held-edge angle, radians (module doc).
    pub angle: f64,
}

/// A fold path: pose, its derivative with respect to progress p, and the moving length.
pub trait FoldPath: Send + Sync {
    /// Pose at progress p in [0, 1] (outside: see the module doc; never NaN).
    fn pose(&self, p: f64) -> PathPose;
    /// d(pose)/dp at p, same struct holding the derivative components.
    fn derivative(&self, p: f64) -> PathPose;
    /// [`FoldPath::pose`] and [`FoldPath::derivative`] at p together (a path that can
    /// share work between them overrides this; the closure needs both at every call).
    fn pose_and_derivative(&self, p: f64) -> (PathPose, PathPose) {
        (self.pose(p), self.derivative(p))
    }
    /// Length L of the moving part, metres.
    fn length_moving(&self) -> f64;
    /// Which model made the path, with its material parameter (so that a task can check
    /// that its path is the one its problem asks for).
    fn model(&self) -> PathModel;
    /// The whole garment in the fold plane at progress p, as a polyline from the far end of
    /// the fixed part along the lower layer, round the fold, to the held edge, where the
    /// model knows the garment's shape (the physics path: the solved equilibrium nearest to
    /// the path at p); `None` where it only knows the edge's path (linear, circular).
    fn garment_shape(&self, _p: f64) -> Option<Vec<(f64, f64)>> {
        None
    }
}

/// The model of a [`FoldPath`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathModel {
    /// [`LinearPath`].
    Linear,
    /// [`CircularPath`].
    Circular,
    /// [`PhysicsPath`] for the weight-to-stiffness ratio eta, m^-3.
    Physics {
        /// eta, m^-3.
        eta: f64,
    },
}

fn check_xf_l(x_f: f64, l: f64) -> Result<(), GarmentError> {
    if !x_f.is_finite() {
        return Err(GarmentError::InvalidInput {
            name: "x_f",
            value: x_f,
            requirement: "finite",
        });
    }
    super::error::positive("L", l).map(|_| ())
}

/// Gravity-based fold ("g-fold", GARMENT-MODEL.md 2): two straight segments
/// (x_f - L, 0) -> (x_f, L) -> (x_f + L, 0), p proportional to arc length (apex at
/// p = 1/2). The held edge hangs straight down: angle = -pi/2 for every p (the ideal
/// model's flat end poses, 0 and -pi, are single points and are not part of the curve).
/// At p = 1/2 the path has a corner; `derivative` returns the second segment's value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearPath {
    x_f: f64,
    l: f64,
}

impl LinearPath {
    /// Linear path for folding line `x_f` and moving length `l`.
    pub fn new(x_f: f64, l: f64) -> Result<Self, GarmentError> {
        check_xf_l(x_f, l)?;
        Ok(Self { x_f, l })
    }
}

impl FoldPath for LinearPath {
    fn pose(&self, p: f64) -> PathPose {
        let (x, z) = if p < 0.5 {
            (self.x_f - self.l + 2.0 * p * self.l, 2.0 * p * self.l)
        } else {
            (
                self.x_f + (2.0 * p - 1.0) * self.l,
                2.0 * (1.0 - p) * self.l,
            )
        };
        PathPose {
            x,
            z,
            angle: -0.5 * PI,
        }
    }
    fn derivative(&self, p: f64) -> PathPose {
        let dz = if p < 0.5 { 2.0 * self.l } else { -2.0 * self.l };
        PathPose {
            x: 2.0 * self.l,
            z: dz,
            angle: 0.0,
        }
    }
    fn length_moving(&self) -> f64 {
        self.l
    }
    fn model(&self) -> PathModel {
        PathModel::Linear
    }
}

/// Rigid fold about a hinge in the folding line (GARMENT-MODEL.md 3): half circle of
/// radius L about (x_f, 0), polar angle a = pi (1 - p), held edge along the radius:
/// angle = -pi p. Outside [0, 1] the formula continues on the circle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CircularPath {
    x_f: f64,
    l: f64,
}

impl CircularPath {
    /// Circular path for folding line `x_f` and moving length `l`.
    pub fn new(x_f: f64, l: f64) -> Result<Self, GarmentError> {
        check_xf_l(x_f, l)?;
        Ok(Self { x_f, l })
    }
}

impl FoldPath for CircularPath {
    fn pose(&self, p: f64) -> PathPose {
        let a = PI * (1.0 - p);
        PathPose {
            x: self.x_f + self.l * a.cos(),
            z: self.l * a.sin(),
            angle: -PI * p,
        }
    }
    fn derivative(&self, p: f64) -> PathPose {
        let a = PI * (1.0 - p);
        PathPose {
            x: PI * self.l * a.sin(),
            z: -PI * self.l * a.cos(),
            angle: -PI,
        }
    }
    fn length_moving(&self) -> f64 {
        self.l
    }
    fn model(&self) -> PathModel {
        PathModel::Circular
    }
}

/// C1 piecewise cubic Hermite interpolant through (t_i, y_i) with three-point tangents.
#[derive(Debug, Clone)]
struct Hermite {
    t: Vec<f64>,
    y: Vec<f64>,
    m: Vec<f64>,
}

impl Hermite {
    /// `corners`: knots where the tangent is set to zero (phase junctions).
    fn new(t: Vec<f64>, y: Vec<f64>, corners: &[bool]) -> Self {
        debug_assert_eq!(t.len(), corners.len());
        let n = t.len();
        let mut m = vec![0.0; n];
        if n == 2 {
            let d = (y[1] - y[0]) / (t[1] - t[0]);
            m = vec![d, d];
        } else {
            for i in 1..n - 1 {
                let (h0, h1) = (t[i] - t[i - 1], t[i + 1] - t[i]);
                let (d0, d1) = ((y[i] - y[i - 1]) / h0, (y[i + 1] - y[i]) / h1);
                m[i] = (h1 * d0 + h0 * d1) / (h0 + h1);
            }
            let end =
                |h0: f64, h1: f64, d0: f64, d1: f64| ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
            m[0] = end(
                t[1] - t[0],
                t[2] - t[1],
                (y[1] - y[0]) / (t[1] - t[0]),
                (y[2] - y[1]) / (t[2] - t[1]),
            );
            let k = n - 1;
            m[k] = end(
                t[k] - t[k - 1],
                t[k - 1] - t[k - 2],
                (y[k] - y[k - 1]) / (t[k] - t[k - 1]),
                (y[k - 1] - y[k - 2]) / (t[k - 1] - t[k - 2]),
            );
        }
        for (mi, &c) in m.iter_mut().zip(corners) {
            if c {
                *mi = 0.0;
            }
        }
        Self { t, y, m }
    }

    /// (value, derivative) at t; linear extrapolation outside the knots.
    fn eval(&self, t: f64) -> (f64, f64) {
        self.eval_on(self.interval(t), t)
    }

    /// Where t lies: `None` before the first knot, `Some(n - 1)` after the last, else
    /// `Some(i)` with t in [t_i, t_{i+1}). Splines on the same knots share it.
    fn interval(&self, t: f64) -> Option<usize> {
        let n = self.t.len();
        if t <= self.t[0] {
            None
        } else if t >= self.t[n - 1] {
            Some(n - 1)
        } else {
            Some(self.t.partition_point(|&v| v <= t).clamp(1, n - 1) - 1)
        }
    }

    /// (value, derivative) at t, which lies in `interval` (from [`Hermite::interval`] on
    /// these knots).
    fn eval_on(&self, interval: Option<usize>, t: f64) -> (f64, f64) {
        let n = self.t.len();
        let Some(i) = interval else {
            return (self.y[0] + self.m[0] * (t - self.t[0]), self.m[0]);
        };
        if i == n - 1 {
            return (
                self.y[n - 1] + self.m[n - 1] * (t - self.t[n - 1]),
                self.m[n - 1],
            );
        }
        let h = self.t[i + 1] - self.t[i];
        let u = (t - self.t[i]) / h;
        let (y0, y1, m0, m1) = (self.y[i], self.y[i + 1], self.m[i] * h, self.m[i + 1] * h);
        let (u2, u3) = (u * u, u * u * u);
        let v = (2.0 * u3 - 3.0 * u2 + 1.0) * y0
            + (u3 - 2.0 * u2 + u) * m0
            + (-2.0 * u3 + 3.0 * u2) * y1
            + (u3 - u2) * m1;
        let d = (6.0 * u2 - 6.0 * u) * y0
            + (3.0 * u2 - 4.0 * u + 1.0) * m0
            + (-6.0 * u2 + 6.0 * u) * y1
            + (3.0 * u2 - 2.0 * u) * m1;
        (v, d / h)
    }
}

/// Gripper spacing of the physics path's solved states is `SPACING_PER_STATE * L /
/// (states - 1)`: the physics gripper curve is about 3.4 L long (longer than the linear
/// path's 2.83 L because the bend phase turns back), so this gives about `states` states.
pub const SPACING_PER_STATE: f64 = 3.4;

/// Physics-based path (GARMENT-MODEL.md 4): the gripper poses of the solved phase states,
/// joined by C1 cubic Hermite splines in x, z and angle (three-point tangents).
/// Parametrisation: p at a state is the cumulative chord length of the gripper positions
/// up to it divided by the total (p is proportional to gripper arc length up to
/// O(spacing^2)), except next to the three phase junctions: the gripper curve has a
/// corner there (e.g. about 110 degrees between bend and roll), so the tangent is set to
/// zero at a junction state: the gripper slows to rest and turns, C1 in p, corner kept.
#[derive(Debug, Clone)]
pub struct PhysicsPath {
    l: f64,
    eta: f64,
    nodes: Vec<(f64, PathPose)>,
    junctions: Vec<f64>,
    sx: Hermite,
    sz: Hermite,
    sa: Hermite,
    phases: FoldPhases,
}

impl PhysicsPath {
    /// Solve the four phases for `strip` (folded in the middle, L = length / 2) and
    /// material `eta` at folding line `x_f`, with about `states` solved states
    /// (consecutive gripper positions about `SPACING_PER_STATE L / (states - 1)` apart).
    pub fn solve(strip: &Strip, eta: f64, x_f: f64, states: usize) -> Result<Self, GarmentError> {
        if states < 4 {
            return Err(GarmentError::InvalidInput {
                name: "states",
                value: states as f64,
                requirement: "at least 4",
            });
        }
        let l = strip.moving_length();
        let spacing = SPACING_PER_STATE * l / (states - 1) as f64;
        let phases = FoldPhases::solve(strip, eta, x_f, spacing)?;
        Ok(Self::from_phases(phases))
    }

    /// Build the path from solved phases.
    pub fn from_phases(phases: FoldPhases) -> Self {
        let grips = phases.gripper_states();
        let mut pts: Vec<PathPose> = Vec::with_capacity(grips.len());
        let mut phase_of: Vec<super::phases::Phase> = Vec::with_capacity(grips.len());
        for (ph, g) in &grips {
            let pose = PathPose {
                x: g[4],
                z: g[5],
                angle: g[0] - PI,
            };
            if let Some(last) = pts.last() {
                let d = ((pose.x - last.x).powi(2) + (pose.z - last.z).powi(2)).sqrt();
                if d < 1e-9 {
                    continue;
                }
            }
            pts.push(pose);
            phase_of.push(*ph);
        }
        // A phase junction is a corner of the gripper curve (the constraint set changes):
        // the spline stops there (zero tangent) instead of rounding it, which keeps the
        // path C1 in p and keeps the junction state exact between its neighbours.
        let corners: Vec<bool> = (0..pts.len())
            .map(|i| i + 1 < pts.len() && phase_of[i] != phase_of[i + 1])
            .collect();
        let mut cum = vec![0.0];
        for w in pts.windows(2) {
            let d = ((w[1].x - w[0].x).powi(2) + (w[1].z - w[0].z).powi(2)).sqrt();
            cum.push(cum.last().copied().unwrap_or(0.0) + d);
        }
        let total = *cum.last().unwrap_or(&1.0);
        let t: Vec<f64> = cum.iter().map(|c| c / total).collect();
        let nodes: Vec<(f64, PathPose)> = t.iter().copied().zip(pts.iter().copied()).collect();
        let junctions: Vec<f64> = t
            .iter()
            .zip(&corners)
            .filter(|(_, &c)| c)
            .map(|(&p, _)| p)
            .collect();
        let sx = Hermite::new(t.clone(), pts.iter().map(|q| q.x).collect(), &corners);
        let sz = Hermite::new(t.clone(), pts.iter().map(|q| q.z).collect(), &corners);
        let sa = Hermite::new(t, pts.iter().map(|q| q.angle).collect(), &corners);
        Self {
            l: phases.strip.moving_length(),
            eta: phases.eta,
            nodes,
            junctions,
            sx,
            sz,
            sa,
            phases,
        }
    }

    /// The solved states as (p, pose), in order (junction duplicates removed).
    pub fn nodes(&self) -> &[(f64, PathPose)] {
        &self.nodes
    }

    /// Progress of the three phase junctions (lift/bend, bend/roll, roll/lay down), where
    /// the tangent is zero.
    pub fn junctions(&self) -> &[f64] {
        &self.junctions
    }

    /// The phase solutions behind the path (shapes for plotting, contact data).
    pub fn phases(&self) -> &FoldPhases {
        &self.phases
    }

    /// Material the path was designed for.
    pub fn eta(&self) -> f64 {
        self.eta
    }
}

impl FoldPath for PhysicsPath {
    fn pose(&self, p: f64) -> PathPose {
        PathPose {
            x: self.sx.eval(p).0,
            z: self.sz.eval(p).0,
            angle: self.sa.eval(p).0,
        }
    }
    fn derivative(&self, p: f64) -> PathPose {
        PathPose {
            x: self.sx.eval(p).1,
            z: self.sz.eval(p).1,
            angle: self.sa.eval(p).1,
        }
    }
    fn pose_and_derivative(&self, p: f64) -> (PathPose, PathPose) {
        // The three splines share their knots: one search.
        let i = self.sx.interval(p);
        let ((x, dx), (z, dz), (angle, da)) = (
            self.sx.eval_on(i, p),
            self.sz.eval_on(i, p),
            self.sa.eval_on(i, p),
        );
        (
            PathPose { x, z, angle },
            PathPose {
                x: dx,
                z: dz,
                angle: da,
            },
        )
    }
    fn length_moving(&self) -> f64 {
        self.l
    }
    fn model(&self) -> PathModel {
        PathModel::Physics { eta: self.eta }
    }
    fn garment_shape(&self, p: f64) -> Option<Vec<(f64, f64)>> {
        // The solved state whose gripper is nearest to the path at p (the path
        // interpolates those states, so at a node this is the node's own equilibrium).
        let at = self.pose(p);
        let mut best: Option<(f64, usize, usize)> = None;
        for (k, ph) in self.phases.phases.iter().enumerate() {
            for (i, s) in ph.iter().enumerate() {
                let d = (s.gripper[4] - at.x).powi(2) + (s.gripper[5] - at.z).powi(2);
                if best.is_none_or(|(b, ..)| d < b) {
                    best = Some((d, k, i));
                }
            }
        }
        best.map(|(_, k, i)| self.phases.garment_polyline(k, i))
    }
}

/// Dense samples used to measure arc length in [`resample_by_arc_length`].
pub const RESAMPLE_DENSITY: usize = 4096;

/// Poses at equal gripper arc-length intervals of at most `spacing` metres, both ends
/// included, as (p, pose). Arc length is measured on `RESAMPLE_DENSITY` chords. A
/// spacing that is not finite and > 0 returns just the two end poses.
pub fn resample_by_arc_length(path: &dyn FoldPath, spacing: f64) -> Vec<(f64, PathPose)> {
    let n = RESAMPLE_DENSITY;
    let ps: Vec<f64> = (0..=n).map(|i| i as f64 / n as f64).collect();
    let poses: Vec<PathPose> = ps.iter().map(|&p| path.pose(p)).collect();
    let mut cum = vec![0.0; n + 1];
    for i in 1..=n {
        cum[i] = cum[i - 1]
            + ((poses[i].x - poses[i - 1].x).powi(2) + (poses[i].z - poses[i - 1].z).powi(2))
                .sqrt();
    }
    let total = cum[n];
    if !(spacing.is_finite() && spacing > 0.0) || total == 0.0 {
        return vec![(0.0, poses[0]), (1.0, poses[n])];
    }
    let k = ((total / spacing).ceil() as usize).clamp(1, 1_000_000);
    (0..=k)
        .map(|j| {
            let s = total * j as f64 / k as f64;
            let i = cum.partition_point(|&c| c < s).clamp(1, n);
            let (c0, c1) = (cum[i - 1], cum[i]);
            let u = if c1 > c0 { (s - c0) / (c1 - c0) } else { 0.0 };
            let p = if j == k {
                1.0
            } else {
                ps[i - 1] + u * (ps[i] - ps[i - 1])
            };
            (p, path.pose(p))
        })
        .collect()
}

/// A fold path whose landing is raised: the held edge is laid `rise` higher than the inner
/// path lays it (onto a stack of layers, [`crate::task::FoldLineSpec::landing_height`]). The
/// inner path's z rises by `rise p`, so the grasp (p = 0) is unchanged and the landing
/// (p = 1) is `rise` up; x and the held edge's angle are the inner path's.
#[derive(Clone)]
pub struct RaisedLanding {
    inner: std::sync::Arc<dyn FoldPath>,
    rise: f64,
}

impl RaisedLanding {
    /// `inner` with its landing `rise` m higher.
    pub fn new(inner: std::sync::Arc<dyn FoldPath>, rise: f64) -> RaisedLanding {
        RaisedLanding { inner, rise }
    }
}

impl FoldPath for RaisedLanding {
    fn pose(&self, p: f64) -> PathPose {
        let mut q = self.inner.pose(p);
        q.z += self.rise * p;
        q
    }
    fn derivative(&self, p: f64) -> PathPose {
        let mut d = self.inner.derivative(p);
        d.z += self.rise;
        d
    }
    fn pose_and_derivative(&self, p: f64) -> (PathPose, PathPose) {
        let (mut q, mut d) = self.inner.pose_and_derivative(p);
        q.z += self.rise * p;
        d.z += self.rise;
        (q, d)
    }
    fn length_moving(&self) -> f64 {
        self.inner.length_moving()
    }
    fn model(&self) -> PathModel {
        self.inner.model()
    }
    /// The inner shape, raised along its length from 0 at the far end of the part that
    /// stays to `rise p` at the held edge.
    fn garment_shape(&self, p: f64) -> Option<Vec<(f64, f64)>> {
        let mut pts = self.inner.garment_shape(p)?;
        let seg: Vec<f64> = pts
            .windows(2)
            .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
            .collect();
        let total: f64 = seg.iter().sum();
        let mut along = 0.0;
        for (k, pt) in pts.iter_mut().enumerate() {
            if k > 0 {
                along += seg[k - 1];
            }
            let s = if total > 0.0 { along / total } else { 1.0 };
            pt.1 += self.rise * p * s;
        }
        Some(pts)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_raised_landing_keeps_the_grasp_and_lifts_the_landing() {
        let inner: std::sync::Arc<dyn FoldPath> =
            std::sync::Arc::new(CircularPath::new(0.0, 0.3).unwrap());
        let raised = RaisedLanding::new(inner.clone(), 0.006);
        let (a0, b0) = (inner.pose(0.0), raised.pose(0.0));
        assert_eq!((a0.x, a0.z, a0.angle), (b0.x, b0.z, b0.angle));
        let (a1, b1) = (inner.pose(1.0), raised.pose(1.0));
        assert!((b1.z - a1.z - 0.006).abs() < 1e-15 && a1.x == b1.x);
        // The derivative against central differences, and the pair against the two.
        for p in [0.1, 0.37, 0.8] {
            let h = 1e-6;
            let (lo, hi) = (raised.pose(p - h), raised.pose(p + h));
            let d = raised.derivative(p);
            assert!(((hi.z - lo.z) / (2.0 * h) - d.z).abs() < 1e-6, "p {p}");
            assert!(((hi.x - lo.x) / (2.0 * h) - d.x).abs() < 1e-6, "p {p}");
            let (q, d2) = raised.pose_and_derivative(p);
            assert_eq!((q.z, d2.z), (raised.pose(p).z, d.z));
        }
        assert_eq!(raised.model(), inner.model());
    }
}
