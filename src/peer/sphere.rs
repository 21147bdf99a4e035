//! sphere: a point on S^2 through three slits (OMPL `ConstrainedPlanningSphere`).
use super::PeerProblem;
use crate::manifold::{Constraint, Workspace};
use crate::planner::Space;
use nalgebra::DMatrix;
use std::sync::Arc;

/// F(x) = ||x|| - 1 on R^3 (codim 1, k = 2); J = x^T / ||x|| (1 x 3).
pub struct SphereConstraint;

impl Constraint for SphereConstraint {
    fn ambient_dim(&self) -> usize {
        3
    }
    fn codim(&self) -> usize {
        1
    }
    fn eval(&self, x: &[f64], out: &mut [f64], _ws: &mut Workspace) {
        out[0] = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt() - 1.0;
    }
    fn jacobian(&self, x: &[f64], out: &mut DMatrix<f64>, _ws: &mut Workspace) {
        let r = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
        for j in 0..3 {
            out[(0, j)] = x[j] / r;
        }
    }
}

/// The three walls with one slit each (PEER-PROBLEMS.md, problem 1).
pub fn is_valid(x: &[f64]) -> bool {
    let (px, py, pz) = (x[0], x[1], x[2]);
    if -0.80 < pz && pz < -0.60 {
        return py.abs() < 0.05 && px > 0.0;
    }
    if -0.10 < pz && pz < 0.10 {
        return px.abs() < 0.05 && py < 0.0;
    }
    if 0.60 < pz && pz < 0.80 {
        return py.abs() < 0.05 && px < 0.0;
    }
    true
}

/// The sphere problem: bounds [-2, 2]^3, start (0, 0, -1), goal (0, 0, 1).
pub fn problem() -> PeerProblem {
    let space = Space::builder(Arc::new(SphereConstraint))
        .bounds(vec![-2.0; 3], vec![2.0; 3])
        .validity(is_valid)
        .build()
        .expect("the sphere space is well formed");
    PeerProblem {
        name: "sphere",
        space,
        start: vec![0.0, 0.0, -1.0],
        goal: vec![0.0, 0.0, 1.0],
    }
}
