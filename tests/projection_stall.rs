//! The projections' stall exit (manifold::bounded::STALL_ITERATIONS): a target with no
//! solution stops after about that many iterations instead of the iteration limit, and a
//! projection that makes steady progress from far away is not cut off.

use fold_plan::manifold::{
    project_bounded, project_centred, BoundedOptions, Constraint, ProjectStop, Workspace,
};
use nalgebra::DMatrix;

/// |x|^2 - r2 = 0 in R^3: a sphere for r2 > 0, no solution for r2 < 0.
struct Sphere {
    r2: f64,
}

impl Constraint for Sphere {
    fn ambient_dim(&self) -> usize {
        3
    }
    fn codim(&self) -> usize {
        1
    }
    fn eval(&self, x: &[f64], out: &mut [f64], _ws: &mut Workspace) {
        out[0] = x.iter().map(|v| v * v).sum::<f64>() - self.r2;
    }
    fn jacobian(&self, x: &[f64], out: &mut DMatrix<f64>, _ws: &mut Workspace) {
        for i in 0..3 {
            out[(0, i)] = 2.0 * x[i];
        }
    }
}

const BIG: [f64; 3] = [10.0, 10.0, 10.0];

#[test]
fn no_solution_stops_at_the_stall_not_the_iteration_limit() {
    let c = Sphere { r2: -1.0 };
    let opts = BoundedOptions {
        max_iterations: 500,
        ..BoundedOptions::default()
    };
    let neg = BIG.map(|v| -v);
    for project in [project_centred, project_bounded] {
        let mut x = [0.7, -0.2, 0.4];
        let out = project(&c, &mut x, &neg, &BIG, &opts);
        assert_eq!(out.reason, ProjectStop::IterationLimit, "{out:?}");
        assert!(
            out.iterations < 100,
            "{} iterations: the stall exit did not fire",
            out.iterations
        );
        assert!(out.residual >= 1.0 - 1e-9);
    }
}

#[test]
fn steady_progress_from_far_away_still_converges() {
    // From 3 m out with 0.3 steps the residual falls by less than half on some
    // iterations, but halves within a few: no stall.
    let c = Sphere { r2: 1.0 };
    let neg = BIG.map(|v| -v);
    for start in [[3.0, 0.0, 0.0], [2.0, -2.0, 1.0], [0.05, 0.0, 0.0]] {
        for project in [project_centred, project_bounded] {
            let mut x = start;
            let out = project(&c, &mut x, &neg, &BIG, &BoundedOptions::default());
            assert_eq!(
                out.reason,
                ProjectStop::Converged,
                "from {start:?}: {out:?}"
            );
            let r = x.iter().map(|v| v * v).sum::<f64>().sqrt();
            assert!((r - 1.0).abs() < 1e-9);
        }
    }
}
