//! Newton projection onto {x : F(x) = 0} with minimum-norm steps.
//!
//! Each iteration solves J(x) dx = -F(x) for the dx of least norm, dx = -J^+ F
//! (Kingston et al., IJRR 2019, eq. 5; the same step as OMPL's `Constraint::project`):
//! from the normal equations, dx = -J^T (J J^T)^-1 F by a Cholesky factorisation of
//! J J^T, where its pivots show J well conditioned ([`NORMAL_PIVOT`]), else as
//! -Q R^{-T} F from a Householder QR of J^T, which also tells a rank loss. It limits
//! |dx| and stops with a typed reason. Nothing is allocated inside the loop (but for
//! J J^T's buffer after a failed factorisation).
use super::constraint::{Constraint, Workspace};
use super::linalg::{gram, householder_qr, min_norm_solve, mul_transpose};
use nalgebra::{Cholesky, DMatrix, DVector};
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
    /// J J^T and its Cholesky factor, and the normal equations' right-hand side.
    jjt: DMatrix<f64>,
    w: DVector<f64>,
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
            jjt: DMatrix::zeros(m, m),
            w: DVector::zeros(m),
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

/// Smallest pivot of the Cholesky factor of J J^T, relative to J's largest entry, at
/// which [`project`] takes the normal equations' step. Its pivots are the QR's of J^T up
/// to rounding, which in J J^T grows with the square of J's condition: at 1e-5 it leaves
/// them about 4e-5 of their size for a 12 x 19 J, far above the QR's rank threshold
/// (`singular_threshold`, 1e-10), which the QR alone decides below this.
pub const NORMAL_PIVOT: f64 = 1e-5;

/// The minimum-norm Newton step dx = -J^T (J J^T)^-1 F into `s.dx`, if the Cholesky
/// factor of J J^T has no pivot at or below `pivot` (else false, `s.dx` unset).
fn normal_step(s: &mut ProjectScratch, pivot: f64) -> bool {
    let (n, m) = (s.n, s.m);
    gram(m, n, s.jac.as_slice(), &mut s.jjt);
    let Some(chol) = Cholesky::new(std::mem::replace(&mut s.jjt, DMatrix::zeros(0, 0))) else {
        return false;
    };
    let l = chol.l_dirty();
    if (0..m).any(|i| !(l[(i, i)] > pivot)) {
        s.jjt = chol.unpack_dirty();
        return false;
    }
    for (w, f) in s.w.iter_mut().zip(&s.f) {
        *w = -f;
    }
    chol.solve_mut(&mut s.w);
    s.jjt = chol.unpack_dirty();
    mul_transpose(m, n, s.jac.as_slice(), s.w.as_slice(), &mut s.dx);
    true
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
        let scale = scratch
            .jac
            .as_slice()
            .iter()
            .fold(0.0_f64, |s, v| s.max(v.abs()));
        if !scale.is_finite() {
            return ProjectOutcome {
                reason: ProjectStop::NonFinite,
                iterations,
                residual,
            };
        }
        // The step from the normal equations where J is well conditioned; else (and to
        // tell a rank loss) from the QR of J^T.
        if !normal_step(scratch, NORMAL_PIVOT * scale) {
            // A = J^T, column-major n x m: column i is row i of J.
            for i in 0..m {
                for r in 0..n {
                    scratch.a[i * n + r] = scratch.jac[(i, r)];
                }
            }
            let pivot = householder_qr(n, m, &mut scratch.a, &mut scratch.beta, &mut scratch.rdiag);
            if !pivot.is_finite() {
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
        }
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
    use rand::{RngExt, SeedableRng};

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

    /// The normal equations' step against the QR's on well-conditioned Jacobians, and
    /// refused (left to the QR) where J is close to losing rank.
    #[test]
    fn normal_step_equals_the_qr_step_and_leaves_near_rank_loss_to_it() {
        let (n, m) = (19, 12);
        let mut s = ProjectScratch::new(n, m);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let mut next = || rng.random_range(-0.5..0.5);
        for trial in 0..40 {
            for v in s.jac.iter_mut() {
                *v = next();
            }
            for v in s.f.iter_mut() {
                *v = next();
            }
            // Every tenth: row 0 nearly a multiple of row 1 (a singular value ~1e-9).
            if trial % 10 == 9 {
                for c in 0..n {
                    s.jac[(0, c)] = 2.0 * s.jac[(1, c)] + 1e-9 * next();
                }
            }
            let took = normal_step(&mut s, NORMAL_PIVOT * 0.5);
            assert_eq!(took, trial % 10 != 9, "trial {trial}");
            if !took {
                continue;
            }
            let mut a = vec![0.0; n * m];
            for i in 0..m {
                for r in 0..n {
                    a[i * n + r] = s.jac[(i, r)];
                }
            }
            let (mut beta, mut rdiag, mut qr) = (vec![0.0; m], vec![0.0; m], vec![0.0; n]);
            householder_qr(n, m, &mut a, &mut beta, &mut rdiag);
            let neg: Vec<f64> = s.f.iter().map(|v| -v).collect();
            min_norm_solve(n, m, &a, &beta, &rdiag, &neg, &mut qr);
            let err = qr
                .iter()
                .zip(&s.dx)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            let size = qr.iter().fold(0.0_f64, |x, v| x.max(v.abs()));
            assert!(err <= 1e-10 * size, "trial {trial}: {err:e} of {size:e}");
        }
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
