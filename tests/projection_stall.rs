//! The projections' stall exits (manifold::bounded::STALL_ITERATIONS off the manifold,
//! RANGE_STALL_ITERATIONS on it but out of range): a target with no solution stops after
//! about that many iterations instead of the iteration limit, and a projection that makes
//! steady progress from far away is not cut off.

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

/// The range-stall exit of project_centred (manifold::bounded::RANGE_STALL_ITERATIONS):
/// the box asks for x >= 2, which no point of the unit sphere meets; the null-space pull
/// makes no progress, and the projection says `OutOfRange` after about that many
/// iterations, not at its limit (500 here).
#[test]
fn a_range_the_null_space_cannot_reach_stops_at_the_range_stall() {
    let c = Sphere { r2: 1.0 };
    let opts = BoundedOptions {
        max_iterations: 500,
        ..BoundedOptions::default()
    };
    let lower = [2.0, -10.0, -10.0];
    let upper = [3.0, 10.0, 10.0];
    let mut x = [0.9, 0.3, 0.2];
    let out = project_centred(&c, &mut x, &lower, &upper, &opts);
    assert_eq!(out.reason, ProjectStop::OutOfRange, "{out:?}");
    assert!(
        out.iterations < 40,
        "{} iterations: the range stall did not fire",
        out.iterations
    );
    let r = x.iter().map(|v| v * v).sum::<f64>().sqrt();
    assert!((r - 1.0).abs() < 1e-9, "it stays on the manifold");
}

/// A range the pull reaches by many small steps is not cut off by the range stall: on the
/// unit sphere from a point far outside a narrow band of x, the pull walks it in.
#[test]
fn a_range_the_pull_reaches_slowly_still_converges() {
    let c = Sphere { r2: 1.0 };
    let opts = BoundedOptions {
        max_iterations: 500,
        ..BoundedOptions::default()
    };
    let lower = [-0.05, -10.0, -10.0];
    let upper = [0.05, 10.0, 10.0];
    for start in [[0.95, 0.3, 0.1], [-0.6, -0.8, 0.0], [0.3, 0.1, -0.95]] {
        let mut x = start;
        let out = project_centred(&c, &mut x, &lower, &upper, &opts);
        assert_eq!(
            out.reason,
            ProjectStop::Converged,
            "from {start:?}: {out:?}"
        );
        assert!(x[0].abs() <= 0.05 + 1e-9, "{x:?}");
        let r = x.iter().map(|v| v * v).sum::<f64>().sqrt();
        assert!((r - 1.0).abs() < 1e-9);
    }
}
