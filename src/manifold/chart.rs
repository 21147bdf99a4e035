//! A tangent chart of the manifold (Jaillet and Porta 2013, section III).
//!
//! A chart C_c is centred at x_c on the manifold with an orthonormal tangent basis
//! Phi_c (n x k, the null space of J(x_c); sphere: 3 x 2). Tangent coordinates u
//! (k entries) map to the tangent plane by phi(u) = x_c + Phi_c u and to the
//! manifold by psi(u), the point x with F(x) = 0 and Phi_c^T (x - x_c) = u
//! (projection along the normal space of the chart, eq. 3 of the paper).
//! psi_inverse(x) = Phi_c^T (x - x_c). The chart's domain is bounded by the
//! half-spaces that separate it from its neighbours (the polytope P_c).
use super::constraint::{Constraint, Workspace};
use super::error::ChartError;
use super::linalg::{householder_qr, lu_solve, min_norm_solve, q_column};
use super::project::{ProjectOptions, ProjectOutcome, ProjectStop};
use nalgebra::DMatrix;

/// Half-space { u : normal . u <= offset } of a chart, separating it from a
/// neighbour whose centre has tangent coordinates `normal` (offset = |normal|^2 / 2:
/// the bisector in tangent coordinates).
#[derive(Debug, Clone, PartialEq)]
pub struct Halfspace {
    /// Index of the neighbouring chart in the atlas arena.
    pub neighbour: usize,
    /// psi_inverse of the neighbour's centre (k entries).
    pub normal: Vec<f64>,
    /// |normal|^2 / 2.
    pub offset: f64,
}

/// A tangent chart; see the module doc.
#[derive(Debug, Clone)]
pub struct Chart {
    centre: Vec<f64>,
    basis: DMatrix<f64>,
    halfspaces: Vec<Halfspace>,
    /// Householder factors of J(x_c)^T (n x m, see `linalg::householder_qr`).
    normal_qr: Vec<f64>,
    beta: Vec<f64>,
    rdiag: Vec<f64>,
}

/// A chord step of [`Chart::psi`] must shrink ||F|| at least by this factor; once one
/// does not, the remaining iterations are full Newton steps.
pub const CHORD_CONTRACTION: f64 = 0.5;

/// Buffers for [`Chart::psi`] (n = ambient, m = codim of the constraint).
pub struct ChartScratch {
    n: usize,
    m: usize,
    f: Vec<f64>,
    jac: DMatrix<f64>,
    a: Vec<f64>,
    b: Vec<f64>,
    /// -F (m), the right-hand side of a chord step.
    rhs: Vec<f64>,
    /// The step (n).
    dx: Vec<f64>,
    ws: Workspace,
}

impl ChartScratch {
    /// Buffers for ambient dimension n and codimension m (the constraint's workspace is
    /// made on first use).
    pub fn new(n: usize, m: usize) -> Self {
        Self {
            n,
            m,
            f: vec![0.0; m],
            jac: DMatrix::zeros(m, n),
            a: vec![0.0; n * n],
            b: vec![0.0; n],
            rhs: vec![0.0; m],
            dx: vec![0.0; n],
            ws: Workspace::new(),
        }
    }
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|a| a * a).sum::<f64>().sqrt()
}

/// Householder QR of J^T (J m x n, m <= n) into `a` (n x m, column-major: column i is
/// row i of J), `beta` and `rdiag`, as [`householder_qr`] leaves them; the buffers are
/// resized. Returns (the smallest |R_ii|, the largest |J_ij|).
fn factor_transpose(
    jac: &DMatrix<f64>,
    a: &mut Vec<f64>,
    beta: &mut Vec<f64>,
    rdiag: &mut Vec<f64>,
) -> (f64, f64) {
    let (m, n) = (jac.nrows(), jac.ncols());
    a.resize(n * m, 0.0);
    beta.resize(m, 0.0);
    rdiag.resize(m, 0.0);
    let mut scale: f64 = 0.0;
    for i in 0..m {
        for r in 0..n {
            let v = jac[(i, r)];
            a[i * n + r] = v;
            scale = scale.max(v.abs());
        }
    }
    (householder_qr(n, m, a, beta, rdiag), scale)
}

/// Orthonormal basis of the null space of J (m x n, m < n), without allocating once the
/// buffers have their size: a Householder QR of J^T (n x m) and the last n - m columns of
/// its Q, into `basis` (n - m vectors of n). Returns the smallest |R_ii| relative to the
/// largest |J_ij| (0 for a zero J); below about 1e-10 J has lost rank and the basis
/// misses directions of the null space (use an eigen decomposition of J^T J there).
pub fn null_space_into(jac: &DMatrix<f64>, a: &mut Vec<f64>, basis: &mut Vec<Vec<f64>>) -> f64 {
    let (m, n) = (jac.nrows(), jac.ncols());
    assert!(m < n, "null_space_into: J must be wider than tall");
    let (mut beta, mut rdiag) = (Vec::new(), Vec::new());
    let (pivot, scale) = factor_transpose(jac, a, &mut beta, &mut rdiag);
    basis.resize_with(n - m, Vec::new);
    for (k, z) in basis.iter_mut().enumerate() {
        z.resize(n, 0.0);
        q_column(n, m, a, &beta, m + k, z);
    }
    if scale > 0.0 {
        pivot / scale
    } else {
        0.0
    }
}

impl Chart {
    /// Creates a chart centred at `centre` (which must satisfy ||F|| <= `tolerance`).
    ///
    /// The tangent basis and the chart's normal space come from one Householder QR of
    /// J(x_c)^T: its first m columns of Q span the normal space (kept, as reflectors,
    /// for the chord steps of [`Chart::psi`]) and the last n - m are Phi_c.
    pub fn new(c: &dyn Constraint, centre: &[f64], tolerance: f64) -> Result<Chart, ChartError> {
        let (n, m) = (c.ambient_dim(), c.codim());
        if m >= n {
            return Err(ChartError::NoTangentSpace {
                ambient: n,
                codim: m,
            });
        }
        let mut f = vec![0.0; m];
        let mut ws = c.workspace();
        c.eval(centre, &mut f, &mut ws);
        let residual = norm(&f);
        if !(residual <= tolerance) {
            return Err(ChartError::OffManifold { residual });
        }
        let mut jac = DMatrix::zeros(m, n);
        c.jacobian(centre, &mut jac, &mut ws);
        let (mut normal_qr, mut beta, mut rdiag) = (Vec::new(), Vec::new(), Vec::new());
        let (pivot, scale) = factor_transpose(&jac, &mut normal_qr, &mut beta, &mut rdiag);
        if !(pivot > 1e-10 * scale.max(1e-300)) {
            return Err(ChartError::Singular { pivot });
        }
        let mut basis = DMatrix::zeros(n, n - m);
        for (k, col) in basis.as_mut_slice().chunks_exact_mut(n).enumerate() {
            q_column(n, m, &normal_qr, &beta, m + k, col);
        }
        Ok(Chart {
            centre: centre.to_vec(),
            basis,
            halfspaces: Vec::new(),
            normal_qr,
            beta,
            rdiag,
        })
    }

    /// Centre x_c (n entries).
    pub fn centre(&self) -> &[f64] {
        &self.centre
    }

    /// Tangent basis Phi_c (n x k, orthonormal columns).
    pub fn basis(&self) -> &DMatrix<f64> {
        &self.basis
    }

    /// Manifold dimension k.
    pub fn dim(&self) -> usize {
        self.basis.ncols()
    }

    /// The half-spaces bounding this chart's polytope.
    pub fn halfspaces(&self) -> &[Halfspace] {
        &self.halfspaces
    }

    /// phi(u) = x_c + Phi_c u (the tangent-plane point), into `out` (n).
    pub fn phi(&self, u: &[f64], out: &mut [f64]) {
        self.moved(&self.centre, u, out);
    }

    /// x + Phi_c du, into `out` (n): a point moved in the chart's tangent directions.
    pub fn moved(&self, x: &[f64], du: &[f64], out: &mut [f64]) {
        let n = self.centre.len();
        out[..n].copy_from_slice(&x[..n]);
        for (col, &dj) in self.basis.as_slice().chunks_exact(n).zip(du) {
            for (o, c) in out[..n].iter_mut().zip(col) {
                *o += c * dj;
            }
        }
    }

    /// psi_inverse(x) = Phi_c^T (x - x_c), into `u` (k).
    pub fn psi_inverse(&self, x: &[f64], u: &mut [f64]) {
        let n = self.centre.len();
        for (uj, col) in u.iter_mut().zip(self.basis.as_slice().chunks_exact(n)) {
            let mut s = 0.0;
            for ((c, xi), ci) in col.iter().zip(&x[..n]).zip(&self.centre) {
                s += c * (xi - ci);
            }
            *uj = s;
        }
    }

    /// psi(u): the point x with F(x) = 0 and Phi_c^T (x - x_c) = u, starting at
    /// phi(u), into `x` (n). Converged when ||F|| and the tangent residual are both
    /// <= `opts.tolerance`.
    ///
    /// The iteration solves the square system [F(x); Phi_c^T (x - x_c) - u] = 0. Its
    /// first steps are chord steps, with J(x) replaced by the chart's J(x_c): then the
    /// step splits into a tangent part -Phi_c t (t the tangent residual) and the
    /// minimum-norm solution of J(x_c) d = -F(x), which the chart's QR gives in O(n m)
    /// without evaluating J. While the centre's Jacobian is close to J(x) that contracts
    /// quickly; once a chord step shrinks ||F|| by less than [`CHORD_CONTRACTION`], the
    /// remaining steps are Newton steps on the full system (J(x) and an LU).
    pub fn psi(
        &self,
        c: &dyn Constraint,
        u: &[f64],
        x: &mut [f64],
        opts: &ProjectOptions,
        s: &mut ChartScratch,
    ) -> ProjectOutcome {
        self.phi(u, x);
        self.psi_from(c, u, x, opts, s)
    }

    /// [`Chart::psi`] started from a point near the manifold whose tangent coordinates
    /// are `u` (a point on the manifold moved by `Phi_c du`, for example): the same
    /// system and root as from phi(u), with a smaller first residual. The start is read
    /// from `x`, and the point is written there.
    pub fn psi_from(
        &self,
        c: &dyn Constraint,
        u: &[f64],
        x: &mut [f64],
        opts: &ProjectOptions,
        s: &mut ChartScratch,
    ) -> ProjectOutcome {
        let (n, m) = (s.n, s.m);
        let k = n - m;
        let mut iterations = 0;
        let mut chord = true;
        let mut last_rf = f64::INFINITY;
        loop {
            c.eval(x, &mut s.f, &mut s.ws);
            let rf = norm(&s.f);
            let mut rt2 = 0.0;
            for (j, col) in self.basis.as_slice().chunks_exact(n).take(k).enumerate() {
                let mut t = -u[j];
                for ((c, xi), ci) in col.iter().zip(&x[..n]).zip(&self.centre) {
                    t += c * (xi - ci);
                }
                s.b[m + j] = -t;
                rt2 += t * t;
            }
            if !rf.is_finite() || !rt2.is_finite() {
                return ProjectOutcome {
                    reason: ProjectStop::NonFinite,
                    iterations,
                    residual: rf,
                };
            }
            if rf <= opts.tolerance && rt2.sqrt() <= opts.tolerance {
                return ProjectOutcome {
                    reason: ProjectStop::Converged,
                    iterations,
                    residual: rf,
                };
            }
            if iterations >= opts.max_iterations {
                return ProjectOutcome {
                    reason: ProjectStop::IterationLimit,
                    iterations,
                    residual: rf,
                };
            }
            iterations += 1;
            if chord && rf > CHORD_CONTRACTION * last_rf {
                chord = false;
            }
            last_rf = rf;
            if chord {
                for (r, f) in s.rhs.iter_mut().zip(&s.f) {
                    *r = -f;
                }
                min_norm_solve(
                    n,
                    m,
                    &self.normal_qr,
                    &self.beta,
                    &self.rdiag,
                    &s.rhs,
                    &mut s.dx,
                );
                for (j, col) in self.basis.as_slice().chunks_exact(n).take(k).enumerate() {
                    let t = s.b[m + j];
                    for (d, c) in s.dx[..n].iter_mut().zip(col) {
                        *d += c * t;
                    }
                }
            } else {
                c.jacobian(x, &mut s.jac, &mut s.ws);
                for r in 0..m {
                    s.b[r] = -s.f[r];
                    for col in 0..n {
                        s.a[r * n + col] = s.jac[(r, col)];
                    }
                }
                for j in 0..k {
                    let bc = self.basis.column(j);
                    for col in 0..n {
                        s.a[(m + j) * n + col] = bc[col];
                    }
                }
                if !lu_solve(n, &mut s.a, &mut s.b) {
                    return ProjectOutcome {
                        reason: ProjectStop::Singular,
                        iterations,
                        residual: rf,
                    };
                }
                s.dx.copy_from_slice(&s.b);
            }
            let step = norm(&s.dx);
            if !step.is_finite() {
                return ProjectOutcome {
                    reason: ProjectStop::NonFinite,
                    iterations,
                    residual: rf,
                };
            }
            let scale = if step > opts.max_step {
                opts.max_step / step
            } else {
                1.0
            };
            for i in 0..n {
                x[i] += scale * s.dx[i];
            }
        }
    }

    /// True if `u` satisfies every half-space of the chart.
    pub fn in_polytope(&self, u: &[f64]) -> bool {
        self.halfspaces.iter().all(|h| {
            let d: f64 = h.normal.iter().zip(u).map(|(a, b)| a * b).sum();
            d <= h.offset
        })
    }

    /// Adds the half-space separating this chart from the chart `neighbour`
    /// centred at `other_centre` (the bisector of the two centres in this chart's
    /// tangent coordinates). Ignored if already present.
    pub fn add_halfspace(&mut self, neighbour: usize, other_centre: &[f64]) {
        if self.halfspaces.iter().any(|h| h.neighbour == neighbour) {
            return;
        }
        let mut normal = vec![0.0; self.dim()];
        self.psi_inverse(other_centre, &mut normal);
        let offset = 0.5 * normal.iter().map(|a| a * a).sum::<f64>();
        if offset <= 0.0 {
            return;
        }
        self.halfspaces.push(Halfspace {
            neighbour,
            normal,
            offset,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::manifold::constraint::tests::Sphere;

    fn xyz(v: [f64; 3]) -> Vec<f64> {
        let r = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.iter().map(|a| a / r).collect()
    }

    /// The QR null space against the projector I - J^T (J J^T)^-1 J: orthonormal, J
    /// times it is zero, and it spans the same space (the projectors agree).
    #[test]
    fn null_space_matches_projector() {
        let mut seed = 7u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        for (m, n) in [(12, 19), (15, 19), (2, 3), (1, 5)] {
            let j = DMatrix::from_fn(m, n, |_, _| next());
            let (mut a, mut basis) = (Vec::new(), Vec::new());
            let pivot = null_space_into(&j, &mut a, &mut basis);
            assert!(pivot > 1e-6);
            assert_eq!(basis.len(), n - m);
            let b = DMatrix::from_fn(n, n - m, |r, c| basis[c][r]);
            assert!((b.transpose() * &b - DMatrix::identity(n - m, n - m)).amax() < 1e-12);
            assert!((&j * &b).amax() < 1e-12);
            // The null-space projector I - J^T (J J^T)^-1 J, by a Cholesky solve.
            let jjt = (&j * j.transpose())
                .cholesky()
                .expect("J has full row rank");
            let p2 = DMatrix::identity(n, n) - j.transpose() * jjt.solve(&j);
            let p1 = &b * b.transpose();
            assert!((p1 - p2).amax() < 1e-10, "projectors differ for {m} x {n}");
        }
        // A rank-deficient J: the relative pivot says so.
        let mut j = DMatrix::from_fn(3, 6, |_, _| next());
        let r0 = j.row(0).into_owned();
        j.row_mut(2).copy_from(&(r0 * 2.0));
        let (mut a, mut basis) = (Vec::new(), Vec::new());
        assert!(null_space_into(&j, &mut a, &mut basis) < 1e-12);
    }

    #[test]
    fn basis_is_orthonormal_and_tangent() {
        let x = xyz([0.2, -0.4, 0.9]);
        let chart = Chart::new(&Sphere, &x, 1e-12).unwrap();
        let b = chart.basis();
        assert_eq!(b.shape(), (3, 2));
        let gram = b.transpose() * b;
        assert!((gram - DMatrix::<f64>::identity(2, 2)).norm() < 1e-12);
        let mut j = DMatrix::zeros(1, 3);
        Sphere.jacobian(&x, &mut j, &mut Workspace::new());
        assert!((j * b).norm() < 1e-12);
    }

    #[test]
    fn psi_inverts_psi_inverse_near_centre() {
        let x = xyz([0.2, -0.4, 0.9]);
        let chart = Chart::new(&Sphere, &x, 1e-12).unwrap();
        let opts = ProjectOptions {
            tolerance: 1e-12,
            ..Default::default()
        };
        let mut s = ChartScratch::new(3, 1);
        for d in [[0.05, 0.0, 0.0], [0.0, -0.1, 0.02], [0.1, 0.1, -0.1]] {
            let y = xyz([0.2 + d[0], -0.4 + d[1], 0.9 + d[2]]);
            let mut u = [0.0; 2];
            chart.psi_inverse(&y, &mut u);
            let mut z = [0.0; 3];
            let out = chart.psi(&Sphere, &u, &mut z, &opts, &mut s);
            assert!(out.converged(), "{out:?}");
            for i in 0..3 {
                assert!((z[i] - y[i]).abs() < 1e-10, "{z:?} vs {y:?}");
            }
        }
    }

    /// psi against the closed form on the unit sphere, x = sqrt(1 - |u|^2) x_c + Phi u,
    /// out to |u| = 0.995, where J(x) is far from J(x_c): the chord steps stop
    /// contracting there and Newton steps finish.
    #[test]
    fn psi_matches_the_closed_form_far_from_the_centre() {
        let xc = xyz([0.3, 0.5, -0.8]);
        let chart = Chart::new(&Sphere, &xc, 1e-12).unwrap();
        let opts = ProjectOptions {
            tolerance: 1e-12,
            max_step: 10.0,
            ..Default::default()
        };
        let mut s = ChartScratch::new(3, 1);
        for (r, a) in [
            (0.05, 0.3),
            (0.25, 1.9),
            (0.6, 4.0),
            (0.9, 2.2),
            (0.995, 5.5),
        ] {
            let u = [r * f64::cos(a), r * f64::sin(a)];
            let mut x = [0.0; 3];
            let out = chart.psi(&Sphere, &u, &mut x, &opts, &mut s);
            assert!(out.converged(), "|u| = {r}: {out:?}");
            let h = (1.0 - r * r).sqrt();
            let b = chart.basis();
            for i in 0..3 {
                let want = h * xc[i] + b[(i, 0)] * u[0] + b[(i, 1)] * u[1];
                assert!((x[i] - want).abs() < 1e-10, "|u| = {r}: {x:?}");
            }
        }
    }

    /// psi_from, started at a manifold point moved by Phi_c du, lands on the closed
    /// form of psi(u + du) as psi does, and at the 1e-4 tolerance of the planners it
    /// takes fewer iterations: the start keeps the point's offset from the tangent
    /// plane, so its first residual is several times smaller than phi(u + du)'s.
    #[test]
    fn psi_from_a_moved_manifold_point_lands_where_psi_does_in_fewer_steps() {
        let xc = xyz([0.3, 0.5, -0.8]);
        let chart = Chart::new(&Sphere, &xc, 1e-12).unwrap();
        let mut s = ChartScratch::new(3, 1);
        let b = chart.basis().clone();
        let closed = |u: [f64; 2]| -> [f64; 3] {
            let h = (1.0 - u[0] * u[0] - u[1] * u[1]).sqrt();
            std::array::from_fn(|i| h * xc[i] + b[(i, 0)] * u[0] + b[(i, 1)] * u[1])
        };
        let (mut phi_steps, mut from_steps) = (0, 0);
        for (r, a) in [(0.1, 0.3), (0.2, 1.9), (0.25, 4.0), (0.3, 2.2)] {
            let u = [r * f64::cos(a), r * f64::sin(a)];
            let du = [0.05 * f64::cos(a + 0.7), 0.05 * f64::sin(a + 0.7)];
            let unew = [u[0] + du[0], u[1] + du[1]];
            let x = closed(u);
            for tolerance in [1e-12, 1e-4] {
                let opts = ProjectOptions {
                    tolerance,
                    ..Default::default()
                };
                let mut z = [0.0; 3];
                chart.moved(&x, &du, &mut z);
                let warm = chart.psi_from(&Sphere, &unew, &mut z, &opts, &mut s);
                let mut y = [0.0; 3];
                let cold = chart.psi(&Sphere, &unew, &mut y, &opts, &mut s);
                assert!(warm.converged() && cold.converged(), "{warm:?} {cold:?}");
                let want = closed(unew);
                for i in 0..3 {
                    assert!(
                        (z[i] - want[i]).abs() < 10.0 * tolerance,
                        "{z:?} vs {want:?}"
                    );
                    assert!(
                        (y[i] - want[i]).abs() < 10.0 * tolerance,
                        "{y:?} vs {want:?}"
                    );
                }
                if tolerance == 1e-4 {
                    phi_steps += cold.iterations;
                    from_steps += warm.iterations;
                }
            }
        }
        assert!(from_steps < phi_steps, "{from_steps} vs {phi_steps}");
    }

    #[test]
    fn singular_and_off_manifold_centres_are_refused() {
        assert!(matches!(
            Chart::new(&Sphere, &[0.0, 0.0, 1.5], 1e-4),
            Err(ChartError::OffManifold { .. })
        ));
        let c = crate::manifold::WithLocks::new(&Sphere, &[(0, 1.0)]);
        assert!(matches!(
            Chart::new(&c, &[1.0, 0.0, 0.0], 1e-4),
            Err(ChartError::Singular { .. })
        ));
    }

    #[test]
    fn halfspace_is_the_bisector() {
        let a = xyz([0.0, 0.0, 1.0]);
        let b = xyz([0.2, 0.0, 1.0]);
        let mut ca = Chart::new(&Sphere, &a, 1e-12).unwrap();
        ca.add_halfspace(1, &b);
        let mut ub = [0.0; 2];
        ca.psi_inverse(&b, &mut ub);
        let half: Vec<f64> = ub.iter().map(|v| 0.49 * v).collect();
        let beyond: Vec<f64> = ub.iter().map(|v| 0.51 * v).collect();
        assert!(ca.in_polytope(&half));
        assert!(!ca.in_polytope(&beyond));
        assert!(ca.in_polytope(&[-ub[0], -ub[1]]));
    }
}
