//! Shared fixtures of the integration tests.
#![allow(dead_code)]
use fold_plan::manifold::{Constraint, Workspace};
use fold_plan::planner::{Goal, GoalSet, Space};
use nalgebra::DMatrix;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use std::sync::Arc;

/// A small stand-in for the fold task: x = (a, b, c, d, p) in R^5 with
/// F1 = a^2 + b^2 + c^2 - 1 (the sphere) and F2 = c - 1.6 (p - 0.5) (the fold
/// progress p drives the height c). d is locked, p is monotone. 2 x 5 Jacobian.
pub struct FoldLike;

impl Constraint for FoldLike {
    fn ambient_dim(&self) -> usize {
        5
    }
    fn codim(&self) -> usize {
        2
    }
    fn eval(&self, x: &[f64], out: &mut [f64], _ws: &mut Workspace) {
        out[0] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] - 1.0;
        out[1] = x[2] - 1.6 * (x[4] - 0.5);
    }
    fn jacobian(&self, x: &[f64], out: &mut DMatrix<f64>, _ws: &mut Workspace) {
        out.fill(0.0);
        out[(0, 0)] = 2.0 * x[0];
        out[(0, 1)] = 2.0 * x[1];
        out[(0, 2)] = 2.0 * x[2];
        out[(1, 2)] = 1.0;
        out[(1, 4)] = -1.6;
    }
}

pub const LOCK: f64 = 0.3;

/// A wall at |c| < 0.1 except where b < -0.3.
pub fn fold_valid(x: &[f64]) -> bool {
    !(x[2].abs() < 0.1 && x[1] > -0.3)
}

pub fn fold_space() -> Space {
    Space::builder(Arc::new(FoldLike))
        .bounds(
            vec![-1.5, -1.5, -1.5, -1.0, 0.0],
            vec![1.5, 1.5, 1.5, 1.0, 1.0],
        )
        .lock(3, LOCK)
        .monotone(4)
        .validity(fold_valid)
        .build()
        .unwrap()
}

pub fn fold_start() -> Vec<f64> {
    vec![0.6, 0.0, -0.8, LOCK, 0.0]
}

pub fn fold_goal() -> Vec<f64> {
    vec![-0.6, 0.0, 0.8, LOCK, 1.0]
}

/// The end of the fold: p = 1, any position on the circle c = 0.8.
pub struct FoldEnd;

impl GoalSet for FoldEnd {
    fn is_satisfied(&self, x: &[f64]) -> bool {
        x[4] >= 1.0 - 1e-9
    }
    fn sample(&self, rng: &mut ChaCha8Rng, out: &mut [f64]) -> bool {
        let t: f64 = rng.random_range(0.0..std::f64::consts::TAU);
        out.copy_from_slice(&[0.6 * t.cos(), 0.6 * t.sin(), 0.8, LOCK, 1.0]);
        true
    }
}

pub fn fold_goal_set() -> Goal {
    Goal::Set(Arc::new(FoldEnd))
}
