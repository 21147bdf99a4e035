//! torus: a point on a torus (R = 2, r = 1) through a maze (optional problem of
//! PEER-PROBLEMS.md). The reference maze image is third-party data that this
//! project does not ship, so the maze here is generated procedurally: a seeded
//! depth-first maze on an 8 x 8 cell grid that wraps in both torus angles,
//! rendered as 16 x 16 blocks (cells, passages, walls, pillars; about half black).
use super::PeerProblem;
use crate::manifold::{Constraint, Workspace};
use crate::planner::Space;
use nalgebra::DMatrix;
use std::f64::consts::TAU;
use std::sync::Arc;

/// Outer radius R.
pub const OUTER: f64 = 2.0;
/// Inner radius r.
pub const INNER: f64 = 1.0;

/// f(x) = ||x - R (x_0, x_1, 0) / ||(x_0, x_1)|| || - r; J = (x - c)^T / ||x - c||
/// with c the nearest point of the core circle (1 x 3).
pub struct TorusConstraint;

fn core(x: &[f64]) -> [f64; 3] {
    let rho = (x[0] * x[0] + x[1] * x[1]).sqrt().max(1e-12);
    [OUTER * x[0] / rho, OUTER * x[1] / rho, 0.0]
}

impl Constraint for TorusConstraint {
    fn ambient_dim(&self) -> usize {
        3
    }
    fn codim(&self) -> usize {
        1
    }
    fn eval(&self, x: &[f64], out: &mut [f64], _ws: &mut Workspace) {
        let c = core(x);
        let d = ((x[0] - c[0]).powi(2) + (x[1] - c[1]).powi(2) + (x[2] - c[2]).powi(2)).sqrt();
        out[0] = d - INNER;
    }
    fn jacobian(&self, x: &[f64], out: &mut DMatrix<f64>, _ws: &mut Workspace) {
        let c = core(x);
        let d = [x[0] - c[0], x[1] - c[1], x[2] - c[2]];
        let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        for j in 0..3 {
            out[(0, j)] = d[j] / n;
        }
    }
}

/// A wrapped maze image: `blocks x blocks`, true = black.
pub struct Maze {
    blocks: usize,
    black: Vec<bool>,
}

impl Maze {
    /// Generates a maze on `cells x cells` cells (wrapping) from `seed`.
    pub fn generate(cells: usize, seed: u64) -> Self {
        let b = 2 * cells;
        let mut black = vec![true; b * b];
        let mut state = seed ^ 0x2545_F491_4F6C_DD1D;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut seen = vec![false; cells * cells];
        let mut stack = vec![(0usize, 0usize)];
        seen[0] = true;
        black[0] = false;
        while let Some(&(i, j)) = stack.last() {
            let nb: Vec<(usize, usize, usize, usize)> =
                [(1isize, 0isize), (-1, 0), (0, 1), (0, -1)]
                    .iter()
                    .map(|&(di, dj)| {
                        let ni = (i as isize + di).rem_euclid(cells as isize) as usize;
                        let nj = (j as isize + dj).rem_euclid(cells as isize) as usize;
                        // passage block between the two cells (wrapping)
                        let wi = ((2 * i) as isize + di).rem_euclid(b as isize) as usize;
                        let wj = ((2 * j) as isize + dj).rem_euclid(b as isize) as usize;
                        (ni, nj, wi, wj)
                    })
                    .filter(|&(ni, nj, _, _)| !seen[ni * cells + nj])
                    .collect();
            if nb.is_empty() {
                stack.pop();
                continue;
            }
            let (ni, nj, wi, wj) = nb[(next() % nb.len() as u64) as usize];
            seen[ni * cells + nj] = true;
            black[wi * b + wj] = false;
            black[(2 * ni) * b + 2 * nj] = false;
            stack.push((ni, nj));
        }
        Self { blocks: b, black }
    }

    /// Fraction of black blocks.
    pub fn density(&self) -> f64 {
        self.black.iter().filter(|&&k| k).count() as f64 / self.black.len() as f64
    }

    /// True if (u, v) in [0, 1)^2 (wrapped) is black.
    pub fn is_black(&self, u: f64, v: f64) -> bool {
        let iu = ((u.rem_euclid(1.0)) * self.blocks as f64) as usize % self.blocks;
        let iv = ((v.rem_euclid(1.0)) * self.blocks as f64) as usize % self.blocks;
        self.black[iu * self.blocks + iv]
    }
}

/// Torus angles (u, v) in [0, 1) of a point: u around the tube, v around the axis.
pub fn angles(x: &[f64]) -> (f64, f64) {
    let rho = (x[0] * x[0] + x[1] * x[1]).sqrt();
    let u = (x[2].atan2(rho - OUTER) / TAU).rem_euclid(1.0);
    let v = (x[1].atan2(x[0]) / TAU).rem_euclid(1.0);
    (u, v)
}

/// The point with torus angles (u, v).
pub fn point(u: f64, v: f64) -> Vec<f64> {
    let (a, b) = (TAU * u, TAU * v);
    vec![
        (OUTER + INNER * a.cos()) * b.cos(),
        (OUTER + INNER * a.cos()) * b.sin(),
        INNER * a.sin(),
    ]
}

/// The torus problem with an 8 x 8 generated maze (seed 1): start in cell (0, 0),
/// goal in cell (4, 4).
pub fn problem() -> PeerProblem {
    let cells = 8;
    let maze = Arc::new(Maze::generate(cells, 1));
    let centre = |i: usize| (2 * i) as f64 / (2 * cells) as f64 + 0.5 / (2 * cells) as f64;
    let start = point(centre(0), centre(0));
    let goal = point(centre(cells / 2), centre(cells / 2));
    let m = maze.clone();
    let space = Space::builder(Arc::new(TorusConstraint))
        .bounds(vec![-3.0; 3], vec![3.0; 3])
        .validity(move |x: &[f64]| {
            let (u, v) = angles(x);
            !m.is_black(u, v)
        })
        .build()
        .expect("the torus space is well formed");
    PeerProblem {
        name: "torus",
        space,
        start,
        goal,
    }
}
