//! kinematic: a planar 5-link chain whose tip stays on the line y = L
//! (OMPL `ConstrainedPlanningKinematicChain` with `KinematicChainSpace`).
use super::PeerProblem;
use crate::manifold::{fd_jacobian_into, Constraint, Workspace};
use crate::planner::{Metric, Space};
use nalgebra::DMatrix;
use std::f64::consts::PI;
use std::sync::Arc;

/// Number of links.
pub const LINKS: usize = 5;
/// Link length L = 1 / 5.
pub const LINK_LENGTH: f64 = 0.2;
const MAX_LINKS: usize = 16;

/// f(theta) = sum_i L sin(theta_1 + ... + theta_i) - L (codim 1). No analytic
/// Jacobian, as in the reference: central finite differences (1 x links).
pub struct ChainConstraint {
    links: usize,
    length: f64,
}

impl ChainConstraint {
    /// A chain of `links` (<= 16) links of `length`.
    pub fn new(links: usize, length: f64) -> Self {
        assert!(links <= MAX_LINKS && links > 0, "1..=16 links");
        Self { links, length }
    }
}

impl Constraint for ChainConstraint {
    fn ambient_dim(&self) -> usize {
        self.links
    }
    fn codim(&self) -> usize {
        1
    }
    fn eval(&self, x: &[f64], out: &mut [f64], _ws: &mut Workspace) {
        let mut phi = 0.0;
        let mut y = 0.0;
        for &t in &x[..self.links] {
            phi += t;
            y += self.length * phi.sin();
        }
        out[0] = y - self.length;
    }
    fn jacobian(&self, x: &[f64], out: &mut DMatrix<f64>, _ws: &mut Workspace) {
        let mut xb = [0.0; MAX_LINKS];
        let (mut fp, mut fm) = ([0.0; 1], [0.0; 1]);
        let eval = |y: &[f64], o: &mut [f64]| self.eval(y, o, &mut Workspace::new());
        fd_jacobian_into(&eval, x, out, &mut xb[..self.links], &mut fp, &mut fm);
    }
}

/// The reference distance: d(a, b) = sum_i ||P_i(a) - P_i(b)|| over the joint and
/// tip positions P_i (workspace, metres). Features: the 2 x links positions.
pub struct ChainMetric {
    links: usize,
    length: f64,
}

impl ChainMetric {
    /// Metric of a chain of `links` links of `length`.
    pub fn new(links: usize, length: f64) -> Self {
        Self { links, length }
    }
}

impl Metric for ChainMetric {
    fn feature_dim(&self) -> usize {
        2 * self.links
    }
    fn features(&self, x: &[f64], out: &mut [f64]) {
        let (mut phi, mut px, mut py) = (0.0, 0.0, 0.0);
        for i in 0..self.links {
            phi += x[i];
            let (sin, cos) = phi.sin_cos();
            px += self.length * cos;
            py += self.length * sin;
            out[2 * i] = px;
            out[2 * i + 1] = py;
        }
    }
    fn distance(&self, fa: &[f64], fb: &[f64]) -> f64 {
        (0..self.links)
            .map(|i| {
                ((fa[2 * i] - fb[2 * i]).powi(2) + (fa[2 * i + 1] - fb[2 * i + 1]).powi(2)).sqrt()
            })
            .sum()
    }
}

/// Segment-segment intersection with the reference's float-epsilon tolerances
/// (touching end points of adjacent links do not count).
fn segments_intersect(s0: [f64; 4], s1: [f64; 4]) -> bool {
    let feps = f32::EPSILON as f64;
    let (s10x, s10y) = (s0[2] - s0[0], s0[3] - s0[1]);
    let (s32x, s32y) = (s1[2] - s1[0], s1[3] - s1[1]);
    let denom = s10x * s32y - s32x * s10y;
    if denom.abs() < f64::EPSILON {
        return false;
    }
    let pos = denom > 0.0;
    let (s02x, s02y) = (s0[0] - s1[0], s0[1] - s1[1]);
    let s_numer = s10x * s02y - s10y * s02x;
    if (s_numer < feps) == pos {
        return false;
    }
    let t_numer = s32x * s02y - s32y * s02x;
    if (t_numer < feps) == pos {
        return false;
    }
    if ((s_numer - denom > -feps) == pos) || ((t_numer - denom > feps) == pos) {
        return false;
    }
    true
}

/// No self-intersection among the links plus a 0.001 stub at the tip.
pub fn is_valid_chain(x: &[f64], length: f64) -> bool {
    let n = x.len().min(MAX_LINKS);
    let mut segs = [[0.0; 4]; MAX_LINKS + 1];
    let (mut th, mut px, mut py) = (0.0, 0.0, 0.0);
    let (mut sin, mut cos) = (0.0, 1.0);
    for i in 0..n {
        th += x[i];
        (sin, cos) = th.sin_cos();
        let (nx, ny) = (px + cos * length, py + sin * length);
        segs[i] = [px, py, nx, ny];
        px = nx;
        py = ny;
    }
    segs[n] = [px, py, px + cos * 0.001, py + sin * 0.001];
    for i in 0..=n {
        for j in (i + 1)..=n {
            if segments_intersect(segs[i], segs[j]) {
                return false;
            }
        }
    }
    true
}

/// The kinematic problem: theta in [-pi, pi]^5 (wrapping), start
/// (0, 0, 0, 0, pi/2), goal (pi, 0, 0, 0, -pi/2).
pub fn problem() -> PeerProblem {
    let mut b = Space::builder(Arc::new(ChainConstraint::new(LINKS, LINK_LENGTH)))
        .bounds(vec![-PI; LINKS], vec![PI; LINKS])
        .metric(Arc::new(ChainMetric::new(LINKS, LINK_LENGTH)))
        .validity(|x: &[f64]| is_valid_chain(x, LINK_LENGTH));
    for i in 0..LINKS {
        b = b.wrap(i);
    }
    let space = b.build().expect("the kinematic space is well formed");
    // pi wraps to -pi in [-pi, pi): use the wrapped representative.
    PeerProblem {
        name: "kinematic",
        space,
        start: vec![0.0, 0.0, 0.0, 0.0, PI / 2.0],
        goal: vec![-PI, 0.0, 0.0, 0.0, -PI / 2.0],
    }
}
