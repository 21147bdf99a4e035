//! implicitchain: a chain of spherical joints with unit links whose tip lies on a
//! sphere (OMPL `ConstrainedPlanningImplicitChain`, links = 5, obstacles = 0,
//! extra = 1).
use super::PeerProblem;
use crate::manifold::{Constraint, Workspace};
use crate::planner::Space;
use nalgebra::DMatrix;
use std::sync::Arc;

/// Joint radius used by the validity check (L-infinity).
pub const JOINT_RADIUS: f64 = 0.2;

/// Constraints on the joint positions p_1..p_links (p_0 = origin):
/// ||p_i - p_{i-1}|| - 1 = 0 for each link and ||p_links|| - (links - 2) = 0
/// (extra = 1). n = 3 links, m = links + 1; for 5 links J is 6 x 15.
pub struct ImplicitChain {
    links: usize,
}

impl ImplicitChain {
    /// A chain of `links` (>= 3) unit links.
    pub fn new(links: usize) -> Self {
        assert!(links >= 3, "at least 3 links");
        Self { links }
    }
    fn radius(&self) -> f64 {
        self.links as f64 - 2.0
    }
}

fn joint(x: &[f64], i: usize) -> [f64; 3] {
    if i == 0 {
        [0.0; 3]
    } else {
        [x[3 * (i - 1)], x[3 * (i - 1) + 1], x[3 * (i - 1) + 2]]
    }
}

impl Constraint for ImplicitChain {
    fn ambient_dim(&self) -> usize {
        3 * self.links
    }
    fn codim(&self) -> usize {
        self.links + 1
    }
    fn eval(&self, x: &[f64], out: &mut [f64], _ws: &mut Workspace) {
        for i in 1..=self.links {
            let (a, b) = (joint(x, i - 1), joint(x, i));
            let d = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2) + (b[2] - a[2]).powi(2)).sqrt();
            out[i - 1] = d - 1.0;
        }
        let t = joint(x, self.links);
        out[self.links] = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt() - self.radius();
    }
    fn jacobian(&self, x: &[f64], out: &mut DMatrix<f64>, _ws: &mut Workspace) {
        out.fill(0.0);
        for i in 1..=self.links {
            let (a, b) = (joint(x, i - 1), joint(x, i));
            let d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            let r = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            for k in 0..3 {
                out[(i - 1, 3 * (i - 1) + k)] = d[k] / r;
                if i >= 2 {
                    out[(i - 1, 3 * (i - 2) + k)] = -d[k] / r;
                }
            }
        }
        let t = joint(x, self.links);
        let r = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
        for k in 0..3 {
            out[(self.links, 3 * (self.links - 1) + k)] = t[k] / r;
        }
    }
}

fn linf(a: &[f64], b: &[f64]) -> f64 {
    (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max)
}

/// Every joint z >= 0; joints 1..links-1 at L-infinity >= 0.2 from the origin and
/// from every later joint.
pub fn is_valid(x: &[f64], links: usize) -> bool {
    for i in 0..links {
        if x[3 * i + 2] < 0.0 {
            return false;
        }
    }
    let o = [0.0; 3];
    for i in 0..links - 1 {
        let a = &x[3 * i..3 * i + 3];
        if linf(a, &o) < JOINT_RADIUS {
            return false;
        }
        for j in (i + 1)..links {
            if linf(a, &x[3 * j..3 * j + 3]) < JOINT_RADIUS {
                return false;
            }
        }
    }
    true
}

/// The implicit chain problem (5 links): bounds [-(i+1), i+1] on x, y and
/// [0, i+1] on z for joint i (0-based, as the reference `createSpace`).
pub fn problem() -> PeerProblem {
    let links = 5;
    let mut lo = Vec::new();
    let mut hi = Vec::new();
    for i in 0..links {
        let b = (i + 1) as f64;
        lo.extend_from_slice(&[-b, -b, 0.0]);
        hi.extend_from_slice(&[b, b, b]);
    }
    let space = Space::builder(Arc::new(ImplicitChain::new(links)))
        .bounds(lo, hi)
        .validity(move |x: &[f64]| is_valid(x, links))
        .build()
        .expect("the implicit chain space is well formed");
    let start = vec![
        1.0, 0.0, 0.0, 2.0, 0.0, 0.0, 2.0, -1.0, 0.0, 3.0, -1.0, 0.0, 3.0, 0.0, 0.0,
    ];
    let goal = vec![
        -1.0, 0.0, 0.0, -2.0, 0.0, 0.0, -2.0, 1.0, 0.0, -3.0, 1.0, 0.0, -3.0, 0.0, 0.0,
    ];
    PeerProblem {
        name: "implicitchain",
        space,
        start,
        goal,
    }
}
