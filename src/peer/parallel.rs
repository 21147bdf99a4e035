//! parallel: 4 chains of 3 unit links closed through a platform (OMPL
//! `ConstrainedPlanningImplicitParallel`, links = 3, chains = 4).
use super::PeerProblem;
use crate::manifold::{Constraint, Workspace};
use crate::planner::Space;
use nalgebra::{DMatrix, Rotation3, Unit, Vector3};
use std::f64::consts::PI;
use std::sync::Arc;

/// Joint radius of the validity check (L-infinity).
pub const JOINT_RADIUS: f64 = 0.2;

/// n = 3 links chains (36), m = links chains + chains + 1 (17), k = 19.
/// Rows: ||q_1^c - b^c|| = 1 and ||q_i^c - q_{i-1}^c|| = 1 (12); ||t^c - m|| = 1
/// with m the centroid of the tips t^c = q_3^c (4); coplanarity
/// (t_3 - t_0) . ((t_1 - t_0) x (t_2 - t_0)) = 0 (1). Analytic J (17 x 36).
pub struct ParallelConstraint {
    links: usize,
    chains: usize,
    bases: Vec<Vector3<f64>>,
}

impl ParallelConstraint {
    /// `chains` (= 4 for the coplanarity row) chains of `links` links.
    pub fn new(links: usize, chains: usize) -> Self {
        assert!(chains == 4 && links >= 1, "4 chains");
        let bases = (0..chains)
            .map(|c| {
                let a = 2.0 * PI * c as f64 / chains as f64;
                Vector3::new(a.cos(), a.sin(), 0.0)
            })
            .collect();
        Self {
            links,
            chains,
            bases,
        }
    }
    fn q(&self, x: &[f64], c: usize, i: usize) -> Vector3<f64> {
        let o = 3 * (c * self.links + i);
        Vector3::new(x[o], x[o + 1], x[o + 2])
    }
    fn col(&self, c: usize, i: usize) -> usize {
        3 * (c * self.links + i)
    }
    /// Base of chain c.
    pub fn base(&self, c: usize) -> Vector3<f64> {
        self.bases[c]
    }
}

impl Constraint for ParallelConstraint {
    fn ambient_dim(&self) -> usize {
        3 * self.links * self.chains
    }
    fn codim(&self) -> usize {
        self.links * self.chains + self.chains + 1
    }
    fn eval(&self, x: &[f64], out: &mut [f64], _ws: &mut Workspace) {
        let mut r = 0;
        for c in 0..self.chains {
            let mut prev = self.bases[c];
            for i in 0..self.links {
                let q = self.q(x, c, i);
                out[r] = (q - prev).norm() - 1.0;
                r += 1;
                prev = q;
            }
        }
        let t: Vec<Vector3<f64>> = (0..self.chains)
            .map(|c| self.q(x, c, self.links - 1))
            .collect();
        let m = t.iter().sum::<Vector3<f64>>() / self.chains as f64;
        for tc in &t {
            out[r] = (tc - m).norm() - 1.0;
            r += 1;
        }
        out[r] = (t[3] - t[0]).dot(&(t[1] - t[0]).cross(&(t[2] - t[0])));
    }
    fn jacobian(&self, x: &[f64], out: &mut DMatrix<f64>, _ws: &mut Workspace) {
        out.fill(0.0);
        let mut r = 0;
        for c in 0..self.chains {
            let mut prev = self.bases[c];
            for i in 0..self.links {
                let q = self.q(x, c, i);
                let d = q - prev;
                let u = d / d.norm();
                for k in 0..3 {
                    out[(r, self.col(c, i) + k)] = u[k];
                    if i > 0 {
                        out[(r, self.col(c, i - 1) + k)] = -u[k];
                    }
                }
                r += 1;
                prev = q;
            }
        }
        let last = self.links - 1;
        let t: Vec<Vector3<f64>> = (0..self.chains).map(|c| self.q(x, c, last)).collect();
        let nc = self.chains as f64;
        let m = t.iter().sum::<Vector3<f64>>() / nc;
        for c in 0..self.chains {
            let d = t[c] - m;
            let u = d / d.norm();
            for j in 0..self.chains {
                let w = if j == c { 1.0 - 1.0 / nc } else { -1.0 / nc };
                for k in 0..3 {
                    out[(r, self.col(j, last) + k)] = w * u[k];
                }
            }
            r += 1;
        }
        let (a, b, d) = (t[1] - t[0], t[2] - t[0], t[3] - t[0]);
        let ga = b.cross(&d); // d/da of d . (a x b) = b x d
        let gb = d.cross(&a); // d/db = d x a
        let gd = a.cross(&b); // d/dd = a x b
        let g0 = -(ga + gb + gd);
        for (j, g) in [(0, g0), (1, ga), (2, gb), (3, gd)] {
            for k in 0..3 {
                out[(r, self.col(j, last) + k)] = g[k];
            }
        }
    }
}

fn linf(a: &[f64], b: &[f64]) -> f64 {
    (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max)
}

/// All joints z >= 0; all joints pairwise L-infinity >= 0.2 and >= 0.2 from the origin.
pub fn is_valid(x: &[f64]) -> bool {
    let joints = x.len() / 3;
    let o = [0.0; 3];
    for i in 0..joints {
        let a = &x[3 * i..3 * i + 3];
        if a[2] < 0.0 || linf(a, &o) < JOINT_RADIUS {
            return false;
        }
        for j in (i + 1)..joints {
            if linf(a, &x[3 * j..3 * j + 3]) < JOINT_RADIUS {
                return false;
            }
        }
    }
    true
}

/// The parallel problem: bounds [-(i+2), i+2] per coordinate of joint i (0-based)
/// of any chain; start with the chains bent by a = pi/16 about h^c = Rz(pi/2) b^c,
/// goal with the platform centred at (0, 0, 1).
pub fn problem() -> PeerProblem {
    let (links, chains) = (3, 4);
    let c = ParallelConstraint::new(links, chains);
    let mut lo = Vec::new();
    let mut hi = Vec::new();
    for _ in 0..chains {
        for i in 0..links {
            let b = (i + 2) as f64;
            lo.extend_from_slice(&[-b; 3]);
            hi.extend_from_slice(&[b; 3]);
        }
    }
    let z = Vector3::z();
    let a = PI / 16.0;
    let mut start = Vec::new();
    let mut goal = Vec::new();
    for ch in 0..chains {
        let b = c.base(ch);
        let h = Unit::new_normalize(Rotation3::from_axis_angle(&Vector3::z_axis(), PI / 2.0) * b);
        let q1 = b + Rotation3::from_axis_angle(&h, a) * z;
        let q2 = q1 + z;
        let q3 = q2 + Rotation3::from_axis_angle(&h, -a) * z;
        for q in [q1, q2, q3] {
            start.extend_from_slice(q.as_slice());
        }
        for q in [2.0 * b, 2.0 * b + z, b + z] {
            goal.extend_from_slice(q.as_slice());
        }
    }
    let space = Space::builder(Arc::new(c))
        .bounds(lo, hi)
        .validity(is_valid)
        .build()
        .expect("the parallel space is well formed");
    PeerProblem {
        name: "parallel",
        space,
        start,
        goal,
    }
}
