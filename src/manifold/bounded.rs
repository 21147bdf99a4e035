//! Newton projection that keeps every coordinate inside box bounds (an active-set
//! projected Newton method): coordinates at a bound whose step would leave the box are
//! frozen for that iteration, the minimum-norm step is taken in the others, and the
//! result is clipped to the box. Used where a projection must respect joint limits, e.g.
//! when sampling start and goal states of a closed chain (inverse kinematics with limits).

use nalgebra::{Cholesky, DMatrix, DVector};

use super::linalg::{gram, mul, mul_transpose};
use super::{
    project, Constraint, ProjectOptions, ProjectOutcome, ProjectScratch, ProjectStop, Workspace,
};

/// Values this close outside a range count as inside (rounding of locked coordinates).
pub const RANGE_SLACK: f64 = 1e-9;

/// Iterations a projection may go without halving its residual while clearly off the
/// manifold (||F|| > 1e-6) before it gives up: a target out of reach leaves the residual
/// on a plateau, and the iterations left would only spend time.
pub const STALL_ITERATIONS: usize = 15;

/// Iterations [`project_centred`] may spend on the manifold without shrinking the largest
/// range violation by 1 % before it stops with `OutOfRange`: a coordinate the null space
/// cannot move stays out by the same amount (in a two-cell sweep 473 of 1,367 calls ended
/// on the manifold but out of range at their limit of 80; those printed had the same
/// violation, to three digits, from about iteration 15 on).
pub const RANGE_STALL_ITERATIONS: usize = 15;

/// Tracks progress of a projection off the manifold (see [`STALL_ITERATIONS`]).
struct Stall {
    best: f64,
    since: usize,
}

impl Stall {
    fn new() -> Stall {
        Stall {
            best: f64::INFINITY,
            since: 0,
        }
    }
    /// Whether the projection is stuck, given this iteration's residual.
    fn stuck(&mut self, residual: f64) -> bool {
        if residual <= 1e-6 || residual < 0.5 * self.best {
            self.best = self.best.min(residual);
            self.since = 0;
            return false;
        }
        self.since += 1;
        self.since >= STALL_ITERATIONS
    }
}

/// Options of [`project_bounded`].
#[derive(Debug, Clone)]
pub struct BoundedOptions {
    /// Tolerance on ||F(x)||.
    pub tolerance: f64,
    /// Iteration limit.
    pub max_iterations: usize,
    /// Largest |dx|_inf per iteration.
    pub max_step: f64,
}

impl Default for BoundedOptions {
    fn default() -> Self {
        BoundedOptions {
            tolerance: 1e-9,
            max_iterations: 100,
            max_step: 0.3,
        }
    }
}

/// The buffers of [`normal_solve`]: J J^T, its factor, and the right-hand side.
struct Normal {
    jjt: DMatrix<f64>,
    w: DVector<f64>,
}

impl Normal {
    fn new(m: usize) -> Normal {
        Normal {
            jjt: DMatrix::zeros(m, m),
            w: DVector::zeros(m),
        }
    }
}

/// y = J^T (J J^T + d I)^-1 r for the m x n column-major J in `j`, d = 1e-12 times the
/// largest diagonal entry of J J^T (at least 1e-300): the minimum-norm solution of J y = r,
/// damped against a rank loss. Bit for bit what nalgebra gives for it (its product J J^T,
/// the damping added as a scaled identity, its Cholesky `solve`, and `j.transpose() * w`),
/// without the allocations. False where the Cholesky factorisation fails.
fn normal_solve(nb: &mut Normal, j: &[f64], r: &[f64], y: &mut [f64]) -> bool {
    let (m, n) = (nb.w.len(), y.len());
    gram(m, n, j, &mut nb.jjt);
    // nalgebra's `diagonal().max()` (from the first entry, f64::max; 0 when empty), without
    // its vector.
    let scale = (0..m)
        .map(|i| nb.jjt[(i, i)])
        .reduce(f64::max)
        .unwrap_or(0.0)
        .max(1e-300);
    let d = 1e-12 * scale;
    if d.is_finite() {
        // x + 0 d = x off the diagonal (J J^T holds no -0: its sums start from +0).
        for i in 0..m {
            nb.jjt[(i, i)] += d;
        }
    } else {
        nb.jjt = &nb.jjt + DMatrix::identity(m, m) * d;
    }
    let Some(chol) = Cholesky::new(std::mem::replace(&mut nb.jjt, DMatrix::zeros(0, 0))) else {
        return false;
    };
    nb.w.copy_from_slice(&r[..m]);
    chol.solve_mut(&mut nb.w);
    nb.jjt = chol.unpack_dirty();
    mul_transpose(m, n, j, nb.w.as_slice(), y);
    true
}

/// Projects `x` onto {F = 0} inside `[lower, upper]` (both of length ambient_dim).
pub fn project_bounded(
    c: &dyn Constraint,
    x: &mut [f64],
    lower: &[f64],
    upper: &[f64],
    opts: &BoundedOptions,
) -> ProjectOutcome {
    let (n, m) = (c.ambient_dim(), c.codim());
    let mut f = vec![0.0; m];
    let mut j = DMatrix::zeros(m, n);
    let mut jf = DMatrix::zeros(m, n);
    let mut normal = Normal::new(m);
    let mut frozen = vec![false; n];
    let mut dx = DVector::zeros(n);
    let mut ws = c.workspace();
    for (v, (lo, hi)) in x.iter_mut().zip(lower.iter().zip(upper)) {
        *v = v.clamp(*lo, *hi);
    }
    let mut iterations = 0;
    let mut stall = Stall::new();
    loop {
        c.eval(x, &mut f, &mut ws);
        let residual = f.iter().map(|v| v * v).sum::<f64>().sqrt();
        if !residual.is_finite() {
            return ProjectOutcome {
                reason: ProjectStop::NonFinite,
                iterations,
                residual,
            };
        }
        if residual <= opts.tolerance {
            return ProjectOutcome {
                reason: ProjectStop::Converged,
                iterations,
                residual,
            };
        }
        if iterations >= opts.max_iterations || stall.stuck(residual) {
            return ProjectOutcome {
                reason: ProjectStop::IterationLimit,
                iterations,
                residual,
            };
        }
        iterations += 1;
        c.jacobian(x, &mut j, &mut ws);
        frozen.fill(false);
        for _ in 0..=n {
            jf.copy_from(&j);
            for (col, &fr) in frozen.iter().enumerate() {
                if fr {
                    jf.column_mut(col).fill(0.0);
                }
            }
            if !normal_solve(&mut normal, jf.as_slice(), &f, dx.as_mut_slice()) {
                return ProjectOutcome {
                    reason: ProjectStop::Singular,
                    iterations,
                    residual,
                };
            }
            dx.neg_mut();
            let mut changed = false;
            for i in 0..n {
                if frozen[i] {
                    continue;
                }
                let at_lo = x[i] <= lower[i] + 1e-12 && dx[i] < 0.0;
                let at_hi = x[i] >= upper[i] - 1e-12 && dx[i] > 0.0;
                if at_lo || at_hi {
                    frozen[i] = true;
                    changed = true;
                }
            }
            if !changed {
                break;
            }
        }
        let big = dx.amax();
        if !big.is_finite() {
            return ProjectOutcome {
                reason: ProjectStop::NonFinite,
                iterations,
                residual,
            };
        }
        if big < 1e-15 {
            // Every useful direction is blocked by a bound.
            return ProjectOutcome {
                reason: ProjectStop::OutOfRange,
                iterations,
                residual,
            };
        }
        let s = if big > opts.max_step {
            opts.max_step / big
        } else {
            1.0
        };
        for i in 0..n {
            x[i] = (x[i] + s * dx[i]).clamp(lower[i], upper[i]);
        }
    }
}

/// Projects `x` onto {F = 0} with a secondary objective in the null space of J that pulls
/// every bounded coordinate towards the middle of its range (gradient redundancy
/// resolution). Stops when ||F|| <= tolerance and every coordinate lies in its range;
/// a result on the manifold but out of range after the iteration limit, or after
/// [`RANGE_STALL_ITERATIONS`] iterations on the manifold without progress towards the
/// range, is `OutOfRange`.
pub fn project_centred(
    c: &dyn Constraint,
    x: &mut [f64],
    lower: &[f64],
    upper: &[f64],
    opts: &BoundedOptions,
) -> ProjectOutcome {
    let (n, m) = (c.ambient_dim(), c.codim());
    let mut f = vec![0.0; m];
    let mut j = DMatrix::zeros(m, n);
    let mut normal = Normal::new(m);
    let (mut dx, mut g, mut jg) = (DVector::zeros(n), vec![0.0; n], vec![0.0; m]);
    let mut ws = c.workspace();
    let mut iterations = 0;
    let mut stall = Stall::new();
    // The smallest largest-range-violation seen on the manifold, and since when.
    let (mut best_violation, mut violation_since) = (f64::INFINITY, 0);
    let violation = |x: &[f64]| {
        x.iter()
            .zip(lower.iter().zip(upper))
            .map(|(v, (lo, hi))| (lo - v).max(v - hi).max(0.0))
            .fold(0.0f64, f64::max)
    };
    let in_range = |x: &[f64]| {
        x.iter()
            .zip(lower.iter().zip(upper))
            .all(|(v, (lo, hi))| *v >= *lo - RANGE_SLACK && *v <= *hi + RANGE_SLACK)
    };
    loop {
        c.eval(x, &mut f, &mut ws);
        let residual = f.iter().map(|v| v * v).sum::<f64>().sqrt();
        if !residual.is_finite() {
            return ProjectOutcome {
                reason: ProjectStop::NonFinite,
                iterations,
                residual,
            };
        }
        let on = residual <= opts.tolerance;
        if on && in_range(x) {
            return ProjectOutcome {
                reason: ProjectStop::Converged,
                iterations,
                residual,
            };
        }
        let range_stuck = on && {
            let v = violation(x);
            if v < 0.99 * best_violation {
                best_violation = v;
                violation_since = 0;
            } else {
                violation_since += 1;
            }
            violation_since >= RANGE_STALL_ITERATIONS
        };
        if iterations >= opts.max_iterations || (!on && stall.stuck(residual)) || range_stuck {
            let reason = if on {
                ProjectStop::OutOfRange
            } else {
                ProjectStop::IterationLimit
            };
            return ProjectOutcome {
                reason,
                iterations,
                residual,
            };
        }
        iterations += 1;
        c.jacobian(x, &mut j, &mut ws);
        // Off the manifold: a Newton step. On it but out of range: a step in the null space
        // of J that pulls bounded coordinates towards mid-range; the next iterations
        // correct the second-order drift with Newton again.
        let solved = if !on {
            let ok = normal_solve(&mut normal, j.as_slice(), &f, dx.as_mut_slice());
            dx.neg_mut();
            ok
        } else {
            g.fill(0.0);
            for i in 0..n {
                let (lo, hi) = (lower[i], upper[i]);
                if lo.is_finite() && hi.is_finite() && hi > lo {
                    let mid = 0.5 * (lo + hi);
                    let half = 0.5 * (hi - lo);
                    let u = (x[i] - mid) / half;
                    let w = if u.abs() > 0.9 {
                        u - 0.9 * u.signum()
                    } else {
                        0.0
                    };
                    g[i] = -w * half;
                }
            }
            mul(m, n, j.as_slice(), &g, &mut jg);
            let ok = normal_solve(&mut normal, j.as_slice(), &jg, dx.as_mut_slice());
            for (d, gi) in dx.iter_mut().zip(&g) {
                *d = gi - *d;
            }
            ok
        };
        if !solved {
            return ProjectOutcome {
                reason: ProjectStop::Singular,
                iterations,
                residual,
            };
        }
        let big = dx.amax();
        if !big.is_finite() {
            return ProjectOutcome {
                reason: ProjectStop::NonFinite,
                iterations,
                residual,
            };
        }
        if big < 1e-14 {
            let reason = if on {
                ProjectStop::OutOfRange
            } else {
                ProjectStop::Singular
            };
            return ProjectOutcome {
                reason,
                iterations,
                residual,
            };
        }
        let s = if big > opts.max_step {
            opts.max_step / big
        } else {
            1.0
        };
        for i in 0..n {
            x[i] += s * dx[i];
        }
    }
}

/// A constraint seen in scaled coordinates y with x = s * y (elementwise). Newton's
/// minimum-norm step in y is the weighted minimum-norm step in x with weights s_i^2, so
/// [`project()`] on this wrapper is a weighted projection without a second Newton loop.
/// Dimensions as the wrapped constraint.
pub struct Scaled<'a> {
    inner: &'a dyn Constraint,
    scale: Vec<f64>,
}

/// The workspace of [`Scaled`]: the wrapped constraint's, and x = s * y.
struct ScaledWork {
    inner: Workspace,
    x: Vec<f64>,
}

impl<'a> Scaled<'a> {
    /// Wraps `inner` with column weights `weights` (w_i > 0; s_i = sqrt(w_i)).
    pub fn new(inner: &'a dyn Constraint, weights: &[f64]) -> Self {
        Self {
            inner,
            scale: weights.iter().map(|w| w.sqrt()).collect(),
        }
    }

    /// x = s * y into the workspace; returns it with the wrapped constraint's workspace.
    fn unscaled<'w>(&self, y: &[f64], ws: &'w mut Workspace) -> (&'w [f64], &'w mut Workspace) {
        let w = ws.get(|| ScaledWork {
            inner: self.inner.workspace(),
            x: Vec::new(),
        });
        w.x.clear();
        w.x.extend(y.iter().zip(&self.scale).map(|(yi, si)| yi * si));
        (&w.x, &mut w.inner)
    }
}

impl Constraint for Scaled<'_> {
    fn ambient_dim(&self) -> usize {
        self.inner.ambient_dim()
    }
    fn codim(&self) -> usize {
        self.inner.codim()
    }
    fn workspace(&self) -> Workspace {
        Workspace::with(ScaledWork {
            inner: self.inner.workspace(),
            x: vec![0.0; self.scale.len()],
        })
    }
    fn eval(&self, y: &[f64], out: &mut [f64], ws: &mut Workspace) {
        let (x, inner) = self.unscaled(y, ws);
        self.inner.eval(x, out, inner);
    }
    fn jacobian(&self, y: &[f64], out: &mut DMatrix<f64>, ws: &mut Workspace) {
        let (x, inner) = self.unscaled(y, ws);
        self.inner.jacobian(x, out, inner);
        for (mut col, s) in out.column_iter_mut().zip(&self.scale) {
            col *= *s;
        }
    }
}

/// Newton projection with weighted minimum-norm steps: each step minimises
/// sum_i dx_i^2 / w_i subject to J dx = -F. A small weight makes a coordinate expensive to
/// move (a relaxation that should only be used where the joints cannot do the work).
/// [`project()`] on [`Scaled`]; `scratch` sized for `c`, no allocation.
pub fn project_weighted(
    c: &dyn Constraint,
    x: &mut [f64],
    weights: &[f64],
    opts: &ProjectOptions,
    scratch: &mut ProjectScratch,
) -> ProjectOutcome {
    let scaled = Scaled::new(c, weights);
    for (xi, s) in x.iter_mut().zip(&scaled.scale) {
        *xi /= s;
    }
    let out = project(&scaled, x, opts, scratch);
    for (xi, s) in x.iter_mut().zip(&scaled.scale) {
        *xi *= s;
    }
    out
}
