//! Newton projection onto {x : F(x) = 0} with minimum-norm steps.
//!
//! Each iteration solves J(x) dx = -F(x) for the dx of least norm,
//! dx = -J^+ F = -Q R^{-T} F from a Householder QR of J^T (Kingston et al., IJRR
//! 2019, eq. 5; the same step as OMPL's `Constraint::project`), limits |dx|, and
//! stops with a typed reason. Nothing is allocated inside the loop.
use super::constraint::{Constraint, Workspace};
use super::linalg::{householder_qr, min_norm_solve};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

/// Default tolerance on ||F|| (reference setting of PEER-PROBLEMS.md).
pub const DEFAULT_TOLERANCE: f64 = 1e-4;
/// Default iteration limit (reference setting).
pub const DEFAULT_MAX_ITERATIONS: usize = 50;

/// Why a projection stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ProjectStop {
    /// ||F(x)|| <= tolerance (and inside the bounds, if given).
    Converged,
    /// The iteration limit was reached first.
    IterationLimit,
    /// J(x) lost row rank (smallest pivot of the QR below the threshold).
    Singular,
    /// F or the step became NaN or infinite.
    NonFinite,
    /// Converged, but outside the given bounds.
    OutOfRange,
}

/// Result of [`project`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProjectOutcome {
    /// Why it stopped.
    pub reason: ProjectStop,
    /// Newton iterations taken (Jacobian evaluations).
    pub iterations: usize,
    /// ||F(x)|| at the returned x.
    pub residual: f64,
}

impl ProjectOutcome {
    /// True if the point is on the manifold (and in range).
    pub fn converged(&self) -> bool {
        self.reason == ProjectStop::Converged
    }
}

/// Options of [`project`].
#[derive(Debug, Clone, PartialEq)]
pub struct ProjectOptions {
    /// Tolerance on ||F(x)||.
    pub tolerance: f64,
    /// Maximum number of Newton iterations.
    pub max_iterations: usize,
    /// Largest allowed |dx| per iteration (step limiting); infinity disables it.
    pub max_step: f64,
    /// Optional per-coordinate bounds (lower, upper) the result must respect.
    pub bounds: Option<(Vec<f64>, Vec<f64>)>,
    /// Relative pivot threshold below which J is declared singular.
    pub singular_threshold: f64,
}

impl Default for ProjectOptions {
    fn default() -> Self {
        Self {
            tolerance: DEFAULT_TOLERANCE,
            max_iterations: DEFAULT_MAX_ITERATIONS,
            max_step: f64::INFINITY,
            bounds: None,
            singular_threshold: 1e-10,
        }
    }
}

/// Caller-owned buffers for [`project`] (one per thread).
pub struct ProjectScratch {
    n: usize,
    m: usize,
    f: Vec<f64>,
    jac: DMatrix<f64>,
    a: Vec<f64>,
    beta: Vec<f64>,
    rdiag: Vec<f64>,
    dx: Vec<f64>,
    neg_f: Vec<f64>,
    ws: Workspace,
}

impl ProjectScratch {
    /// Buffers for a constraint of ambient dimension `n` and codimension `m` (the
    /// constraint's workspace is made on first use).
    pub fn new(n: usize, m: usize) -> Self {
        Self {
            n,
            m,
            f: vec![0.0; m],
            jac: DMatrix::zeros(m, n),
            a: vec![0.0; n * m],
            beta: vec![0.0; m],
            rdiag: vec![0.0; m],
            dx: vec![0.0; n],
            neg_f: vec![0.0; m],
            ws: Workspace::new(),
        }
    }

    /// Buffers sized for `c`, with its workspace.
    pub fn for_constraint(c: &dyn Constraint) -> Self {
        let mut s = Self::new(c.ambient_dim(), c.codim());
        s.ws = c.workspace();
        s
    }
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|a| a * a).sum::<f64>().sqrt()
}

/// Projects `x` onto the manifold of `c` in place by Newton iterations with
/// minimum-norm steps; see the module doc. `scratch` must be sized for `c`.
pub fn project(
    c: &dyn Constraint,
    x: &mut [f64],
    opts: &ProjectOptions,
    scratch: &mut ProjectScratch,
) -> ProjectOutcome {
    let (n, m) = (scratch.n, scratch.m);
    debug_assert_eq!(n, c.ambient_dim());
    debug_assert_eq!(m, c.codim());
    let mut iterations = 0;
    if m > n {
        c.eval(x, &mut scratch.f, &mut scratch.ws);
        return ProjectOutcome {
            reason: ProjectStop::Singular,
            iterations,
            residual: norm(&scratch.f),
        };
    }
    loop {
        c.eval(x, &mut scratch.f, &mut scratch.ws);
        let residual = norm(&scratch.f);
        if !residual.is_finite() {
            return ProjectOutcome {
                reason: ProjectStop::NonFinite,
                iterations,
                residual,
            };
        }
        if residual <= opts.tolerance {
            let mut reason = ProjectStop::Converged;
            if let Some((lo, hi)) = &opts.bounds {
                if x.iter()
                    .zip(lo.iter().zip(hi))
                    .any(|(v, (l, h))| v < l || v > h)
                {
                    reason = ProjectStop::OutOfRange;
                }
            }
            return ProjectOutcome {
                reason,
                iterations,
                residual,
            };
        }
        if iterations >= opts.max_iterations {
            return ProjectOutcome {
                reason: ProjectStop::IterationLimit,
                iterations,
                residual,
            };
        }
        iterations += 1;
        c.jacobian(x, &mut scratch.jac, &mut scratch.ws);
        // A = J^T, column-major n x m: column i is row i of J.
        let mut scale: f64 = 0.0;
        for i in 0..m {
            for r in 0..n {
                let v = scratch.jac[(i, r)];
                scratch.a[i * n + r] = v;
                scale = scale.max(v.abs());
            }
        }
        let pivot = householder_qr(n, m, &mut scratch.a, &mut scratch.beta, &mut scratch.rdiag);
        if !pivot.is_finite() || !scale.is_finite() {
            return ProjectOutcome {
                reason: ProjectStop::NonFinite,
                iterations,
                residual,
            };
        }
        if pivot <= opts.singular_threshold * scale.max(1e-300) {
            return ProjectOutcome {
                reason: ProjectStop::Singular,
                iterations,
                residual,
            };
        }
        for i in 0..m {
            scratch.neg_f[i] = -scratch.f[i];
        }
        min_norm_solve(
            n,
            m,
            &scratch.a,
            &scratch.beta,
            &scratch.rdiag,
            &scratch.neg_f,
            &mut scratch.dx,
        );
        let step = norm(&scratch.dx);
        if !step.is_finite() {
            return ProjectOutcome {
                reason: ProjectStop::NonFinite,
                iterations,
                residual,
            };
        }
        let k = if step > opts.max_step {
            opts.max_step / step
        } else {
            1.0
        };
        for (xi, di) in x.iter_mut().zip(&scratch.dx) {
            *xi += k * di;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::manifold::constraint::tests::Sphere;
    use crate::manifold::constraint::WithLocks;

    #[test]
    fn projects_onto_sphere_radially() {
        let mut x = [0.3, 0.4, 1.2];
        let mut s = ProjectScratch::for_constraint(&Sphere);
        let out = project(&Sphere, &mut x, &ProjectOptions::default(), &mut s);
        assert_eq!(out.reason, ProjectStop::Converged);
        assert!(out.residual <= 1e-4);
        // The minimum-norm step on a sphere is radial: direction is kept.
        let r = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
        assert!((x[0] / r - 0.3 / 1.3).abs() < 1e-3);
    }

    #[test]
    fn reports_singular_and_nonfinite_and_limits() {
        let mut s = ProjectScratch::for_constraint(&Sphere);
        let mut x = [f64::NAN, 0.0, 0.0];
        let out = project(&Sphere, &mut x, &ProjectOptions::default(), &mut s);
        assert_eq!(out.reason, ProjectStop::NonFinite);
        let mut x = [5.0, 0.0, 0.0];
        let opts = ProjectOptions {
            max_iterations: 1,
            max_step: 0.1,
            ..Default::default()
        };
        let out = project(&Sphere, &mut x, &opts, &mut s);
        assert_eq!(out.reason, ProjectStop::IterationLimit);
        assert!((x[0] - 4.9).abs() < 1e-12, "step limited to 0.1");
        let opts = ProjectOptions {
            bounds: Some((vec![-2.0, -2.0, -2.0], vec![0.5, 2.0, 2.0])),
            ..Default::default()
        };
        let mut x = [2.0, 0.0, 0.0];
        let out = project(&Sphere, &mut x, &opts, &mut s);
        assert_eq!(out.reason, ProjectStop::OutOfRange);
        // A lock x0 = 0.5 at (1, 0, 0): its row is parallel to the sphere's normal.
        let c = WithLocks::new(&Sphere, &[(0, 0.5)]);
        let mut s = ProjectScratch::for_constraint(&c);
        let mut x = [1.0, 0.0, 0.0];
        let out = project(&c, &mut x, &ProjectOptions::default(), &mut s);
        assert_eq!(out.reason, ProjectStop::Singular);
    }

    #[test]
    fn locks_are_restored_exactly() {
        let c = WithLocks::new(&Sphere, &[(2, 0.6)]);
        let mut s = ProjectScratch::for_constraint(&c);
        let mut x = [0.9, 0.1, 0.5];
        let out = project(&c, &mut x, &ProjectOptions::default(), &mut s);
        assert!(out.converged());
        assert!((x[2] - 0.6).abs() < 1e-14);
    }
}
