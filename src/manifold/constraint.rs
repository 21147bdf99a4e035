//! The implicit constraint F: R^n -> R^m whose zero set is the manifold, and the
//! caller-owned [`Workspace`] its evaluations use.
use nalgebra::DMatrix;
use std::any::Any;

/// Caller-owned scratch of a constraint's evaluations (what Pinocchio calls `Data`): a
/// constraint is an immutable model shared between threads, and whatever it needs to
/// evaluate F and J (cached forward kinematics, buffers of a wrapped constraint) lives in
/// a workspace that each thread owns and passes in. Type-erased, so that `dyn Constraint`
/// works; a constraint that needs nothing ignores it.
#[derive(Default)]
pub struct Workspace(Option<Box<dyn Any + Send>>);

impl std::fmt::Debug for Workspace {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.0.is_some() {
            "Workspace(..)"
        } else {
            "Workspace(empty)"
        })
    }
}

impl Workspace {
    /// An empty workspace (filled on first use).
    pub fn new() -> Self {
        Self(None)
    }

    /// A workspace holding `value`.
    pub fn with<T: Any + Send>(value: T) -> Self {
        Self(Some(Box::new(value)))
    }

    /// The scratch of type `T`, made by `init` if the workspace is empty or holds another
    /// type (so a workspace is never misread: at worst it is rebuilt).
    pub fn get<T: Any + Send>(&mut self, init: impl FnOnce() -> T) -> &mut T {
        if !self.0.as_ref().is_some_and(|b| b.is::<T>()) {
            self.0 = Some(Box::new(init()));
        }
        self.0
            .as_mut()
            .and_then(|b| b.downcast_mut::<T>())
            .expect("the workspace holds a T")
    }
}

/// An implicit constraint F(x) = 0 with F: R^n -> R^m (n = ambient, m = codim).
///
/// The manifold {x : F(x) = 0} has dimension k = n - m where J has full row rank.
/// Example: the unit sphere in R^3 is n = 3, m = 1, k = 2, J is 1 x 3; the fold task
/// for CloPeMa with two grippers is n = 19, m = 12, k = 7, J is 12 x 19.
///
/// The constraint is immutable; `eval` and `jacobian` take the caller's [`Workspace`]
/// (from [`Constraint::workspace`], or an empty one, which they fill on first use).
pub trait Constraint: Send + Sync {
    /// Ambient dimension n (length of a state).
    fn ambient_dim(&self) -> usize;
    /// Number of scalar equations m.
    fn codim(&self) -> usize;
    /// Manifold dimension k = n - m.
    fn manifold_dim(&self) -> usize {
        self.ambient_dim() - self.codim()
    }
    /// A fresh workspace for this constraint (default: empty).
    fn workspace(&self) -> Workspace {
        Workspace::new()
    }
    /// F(x) into `out` (`out.len() == codim`).
    fn eval(&self, x: &[f64], out: &mut [f64], ws: &mut Workspace);
    /// J(x) = dF/dx into `out`, an m x n matrix pre-sized by the caller
    /// (sphere: 1 x 3). Constraints without an analytic Jacobian call
    /// [`fd_jacobian_into`].
    fn jacobian(&self, x: &[f64], out: &mut DMatrix<f64>, ws: &mut Workspace);
}

/// ||F(x)|| with a fresh workspace (allocates; for checks and tests, not inner loops).
pub fn residual_norm(c: &dyn Constraint, x: &[f64]) -> f64 {
    let mut f = vec![0.0; c.codim()];
    c.eval(x, &mut f, &mut c.workspace());
    f.iter().map(|a| a * a).sum::<f64>().sqrt()
}

/// Relative finite-difference step used by [`fd_jacobian_into`].
pub const FD_STEP: f64 = 1e-6;

/// Central finite-difference Jacobian, in place: `out` is m x n; `xbuf` (n),
/// `fplus` and `fminus` (m) are caller-owned scratch, so nothing is allocated.
///
/// Column j is (F(x + h e_j) - F(x - h e_j)) / 2h with h = FD_STEP * max(1, |x_j|).
pub fn fd_jacobian_into<E: Fn(&[f64], &mut [f64]) + ?Sized>(
    eval: &E,
    x: &[f64],
    out: &mut DMatrix<f64>,
    xbuf: &mut [f64],
    fplus: &mut [f64],
    fminus: &mut [f64],
) {
    let n = x.len();
    let m = fplus.len();
    debug_assert_eq!(out.nrows(), m);
    debug_assert_eq!(out.ncols(), n);
    xbuf[..n].copy_from_slice(x);
    for j in 0..n {
        let h = FD_STEP * x[j].abs().max(1.0);
        xbuf[j] = x[j] + h;
        eval(&xbuf[..n], fplus);
        xbuf[j] = x[j] - h;
        eval(&xbuf[..n], fminus);
        xbuf[j] = x[j];
        let inv = 0.5 / h;
        for i in 0..m {
            out[(i, j)] = (fplus[i] - fminus[i]) * inv;
        }
    }
}

/// Central finite-difference Jacobian of `c` at `x` (allocating convenience;
/// `out` is codim x ambient and pre-sized).
pub fn fd_jacobian(c: &dyn Constraint, x: &[f64], out: &mut DMatrix<f64>) {
    let n = c.ambient_dim();
    let m = c.codim();
    let mut xbuf = vec![0.0; n];
    let mut fp = vec![0.0; m];
    let mut fm = vec![0.0; m];
    let ws = std::cell::RefCell::new(c.workspace());
    let eval = |y: &[f64], o: &mut [f64]| c.eval(y, o, &mut ws.borrow_mut());
    fd_jacobian_into(&eval, x, out, &mut xbuf, &mut fp, &mut fm);
}

/// The constraint of free space: no equation (codim 0), so every state lies on the
/// manifold and a straight segment stays on it. Lets the generic planners plan free-space
/// motions (the fold's approach) on the same [`Space`](crate::planner::Space) machinery.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Unconstrained {
    n: usize,
}

impl Unconstrained {
    /// Free space of dimension `n`.
    pub fn new(n: usize) -> Self {
        Self { n }
    }
}

impl Constraint for Unconstrained {
    fn ambient_dim(&self) -> usize {
        self.n
    }
    fn codim(&self) -> usize {
        0
    }
    fn eval(&self, _x: &[f64], _out: &mut [f64], _ws: &mut Workspace) {}
    /// J is 0 x n.
    fn jacobian(&self, _x: &[f64], _out: &mut DMatrix<f64>, _ws: &mut Workspace) {}
}

/// A constraint augmented with locked coordinates: `x[i] - v_i = 0` for each lock.
///
/// Locks are how the planner holds a coordinate constant (the azimuth during the
/// fold): they become extra rows e_i^T of the Jacobian, so the tangent space has
/// no component along a locked axis and Newton projection restores a locked value
/// exactly in one step (the equation is linear). Dimensions: m + l rows, n columns.
pub struct WithLocks<'a> {
    inner: &'a dyn Constraint,
    locks: Vec<(usize, f64)>,
}

/// The workspace of [`WithLocks`]: the wrapped constraint's, and its Jacobian (m x n).
struct LockedWork {
    inner: Workspace,
    jac: DMatrix<f64>,
}

impl<'a> WithLocks<'a> {
    /// Wraps `inner` with the given (index, value) locks.
    pub fn new(inner: &'a dyn Constraint, locks: &[(usize, f64)]) -> Self {
        Self {
            inner,
            locks: locks.to_vec(),
        }
    }

    fn work<'w>(&self, ws: &'w mut Workspace) -> &'w mut LockedWork {
        let (m, n) = (self.inner.codim(), self.inner.ambient_dim());
        let w = ws.get(|| LockedWork {
            inner: self.inner.workspace(),
            jac: DMatrix::zeros(m, n),
        });
        if w.jac.shape() != (m, n) {
            w.jac = DMatrix::zeros(m, n);
        }
        w
    }

    /// The wrapped constraint.
    pub fn inner(&self) -> &dyn Constraint {
        self.inner
    }

    /// The locks as (index, value).
    pub fn locks(&self) -> &[(usize, f64)] {
        &self.locks
    }

    /// Changes the value of lock number `r` (in the order given to `new`).
    pub fn set_lock_value(&mut self, r: usize, value: f64) {
        self.locks[r].1 = value;
    }
}

impl Constraint for WithLocks<'_> {
    fn ambient_dim(&self) -> usize {
        self.inner.ambient_dim()
    }
    fn codim(&self) -> usize {
        self.inner.codim() + self.locks.len()
    }
    /// Without locks the wrapper is the inner constraint: its workspace is the inner
    /// one, and `eval` and `jacobian` pass straight through.
    fn workspace(&self) -> Workspace {
        if self.locks.is_empty() {
            return self.inner.workspace();
        }
        Workspace::with(LockedWork {
            inner: self.inner.workspace(),
            jac: DMatrix::zeros(self.inner.codim(), self.inner.ambient_dim()),
        })
    }
    fn eval(&self, x: &[f64], out: &mut [f64], ws: &mut Workspace) {
        if self.locks.is_empty() {
            self.inner.eval(x, out, ws);
            return;
        }
        let m = self.inner.codim();
        // The inner workspace only: the Jacobian buffer's shape is checked where it is used.
        let w = ws.get(|| LockedWork {
            inner: self.inner.workspace(),
            jac: DMatrix::zeros(m, self.inner.ambient_dim()),
        });
        self.inner.eval(x, &mut out[..m], &mut w.inner);
        for (r, &(i, v)) in self.locks.iter().enumerate() {
            out[m + r] = x[i] - v;
        }
    }
    fn jacobian(&self, x: &[f64], out: &mut DMatrix<f64>, ws: &mut Workspace) {
        if self.locks.is_empty() {
            self.inner.jacobian(x, out, ws);
            return;
        }
        let m = self.inner.codim();
        let w = self.work(ws);
        self.inner.jacobian(x, &mut w.jac, &mut w.inner);
        out.fill(0.0);
        out.view_mut((0, 0), (m, x.len())).copy_from(&w.jac);
        for (r, &(i, _)) in self.locks.iter().enumerate() {
            out[(m + r, i)] = 1.0;
        }
    }
}

/// A constraint with some coordinates fixed, seen over the others only: ambient
/// dimension n - l, the same m equations. Where [`WithLocks`] adds a row per held
/// coordinate (m + l rows, n columns), this drops the coordinates, so a projection that
/// holds many coordinates (an endpoint sample, with the held joints, the progress and the
/// fixed relaxations) solves an m x (n - l) system instead of an (m + l) x n one.
/// [`Fixed::reduce`] and [`Fixed::expand`] convert states.
pub struct Fixed<'a> {
    inner: &'a dyn Constraint,
    /// The full state with the fixed values in place (the free entries are overwritten).
    template: Vec<f64>,
    /// Indices of the free coordinates, increasing.
    free: Vec<usize>,
}

/// The workspace of [`Fixed`]: the wrapped constraint's, a full state and a full Jacobian.
struct FixedWork {
    inner: Workspace,
    x: Vec<f64>,
    jac: DMatrix<f64>,
}

impl<'a> Fixed<'a> {
    /// `inner` with coordinate i held at v for each (i, v) of `fixed` (indices in range;
    /// a repeated index keeps its last value).
    pub fn new(inner: &'a dyn Constraint, fixed: &[(usize, f64)]) -> Self {
        let n = inner.ambient_dim();
        let mut template = vec![0.0; n];
        let mut held = vec![false; n];
        for &(i, v) in fixed {
            template[i] = v;
            held[i] = true;
        }
        let free = (0..n).filter(|&i| !held[i]).collect();
        Self {
            inner,
            template,
            free,
        }
    }

    /// The free coordinates of a full state.
    pub fn reduce(&self, x: &[f64]) -> Vec<f64> {
        self.free.iter().map(|&i| x[i]).collect()
    }

    /// [`Fixed::reduce`] into `out` (resized), for loops that reduce state after state.
    pub fn reduce_into(&self, x: &[f64], out: &mut Vec<f64>) {
        out.clear();
        out.extend(self.free.iter().map(|&i| x[i]));
    }

    /// Writes the free coordinates `xr` and the fixed values into the full state `x`.
    pub fn expand(&self, xr: &[f64], x: &mut [f64]) {
        x.copy_from_slice(&self.template);
        for (&i, &v) in self.free.iter().zip(xr) {
            x[i] = v;
        }
    }

    /// Holds coordinate `i`, which must be one of the held ones, at `v` from now on (a
    /// projection that moves along a held coordinate, the progress of a path, needs no new
    /// `Fixed` per point).
    pub fn hold(&mut self, i: usize, v: f64) {
        debug_assert!(!self.free.contains(&i), "coordinate {i} is free");
        self.template[i] = v;
    }

    /// Indices of the free coordinates in the full state.
    pub fn free(&self) -> &[usize] {
        &self.free
    }

    fn work<'w>(&self, ws: &'w mut Workspace) -> &'w mut FixedWork {
        let (m, n) = (self.inner.codim(), self.inner.ambient_dim());
        ws.get(|| FixedWork {
            inner: self.inner.workspace(),
            x: self.template.clone(),
            jac: DMatrix::zeros(m, n),
        })
    }
}

impl Constraint for Fixed<'_> {
    fn ambient_dim(&self) -> usize {
        self.free.len()
    }
    fn codim(&self) -> usize {
        self.inner.codim()
    }
    fn workspace(&self) -> Workspace {
        Workspace::with(FixedWork {
            inner: self.inner.workspace(),
            x: self.template.clone(),
            jac: DMatrix::zeros(self.inner.codim(), self.inner.ambient_dim()),
        })
    }
    fn eval(&self, xr: &[f64], out: &mut [f64], ws: &mut Workspace) {
        let w = self.work(ws);
        self.expand(xr, &mut w.x);
        self.inner.eval(&w.x, out, &mut w.inner);
    }
    fn jacobian(&self, xr: &[f64], out: &mut DMatrix<f64>, ws: &mut Workspace) {
        let w = self.work(ws);
        self.expand(xr, &mut w.x);
        self.inner.jacobian(&w.x, &mut w.jac, &mut w.inner);
        for (c, &i) in self.free.iter().enumerate() {
            out.set_column(c, &w.jac.column(i));
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The unit sphere of the standard problems (F = ||x|| - 1, 1 x 3 Jacobian) as the
    /// test fixture of the manifold and planner unit tests.
    pub use crate::peer::sphere::SphereConstraint as Sphere;

    #[test]
    fn fd_matches_analytic_on_sphere() {
        let x = [0.3, -0.5, 0.8];
        let mut ja = DMatrix::zeros(1, 3);
        let mut jf = DMatrix::zeros(1, 3);
        Sphere.jacobian(&x, &mut ja, &mut Workspace::new());
        fd_jacobian(&Sphere, &x, &mut jf);
        assert!((ja - jf).norm() < 1e-8);
    }

    /// A held value changed in place is the one the constraint then sees.
    #[test]
    fn a_held_value_can_be_moved() {
        let mut c = Fixed::new(&Sphere, &[(1, -0.5)]);
        c.hold(1, 0.6);
        let mut x = [9.0; 3];
        c.expand(&[0.0, 0.8], &mut x);
        assert_eq!(x, [0.0, 0.6, 0.8]);
        let mut f = [0.0];
        c.eval(&[0.0, 0.8], &mut f, &mut c.workspace());
        assert!(
            f[0].abs() < 1e-12,
            "the point (0, 0.6, 0.8) is on the sphere: {}",
            f[0]
        );
    }

    /// Fixing a coordinate drops its column: F and J of the reduced constraint are the
    /// full ones at the expanded state (J checked against finite differences too), and
    /// reduce / expand round-trip.
    #[test]
    fn fixed_coordinates_drop_their_columns() {
        let c = Fixed::new(&Sphere, &[(1, -0.5)]);
        assert_eq!((c.ambient_dim(), c.codim(), c.manifold_dim()), (2, 1, 1));
        assert_eq!(c.free(), &[0, 2]);
        let xr = [0.3, 0.8];
        let mut x = [9.0; 3];
        c.expand(&xr, &mut x);
        assert_eq!(x, [0.3, -0.5, 0.8]);
        assert_eq!(c.reduce(&x), xr.to_vec());
        let mut ws = c.workspace();
        let (mut fr, mut f) = ([0.0], [0.0]);
        c.eval(&xr, &mut fr, &mut ws);
        Sphere.eval(&x, &mut f, &mut Workspace::new());
        assert_eq!(fr, f);
        let mut jr = DMatrix::zeros(1, 2);
        c.jacobian(&xr, &mut jr, &mut ws);
        let mut j = DMatrix::zeros(1, 3);
        Sphere.jacobian(&x, &mut j, &mut Workspace::new());
        assert_eq!((jr[(0, 0)], jr[(0, 1)]), (j[(0, 0)], j[(0, 2)]));
        let mut jf = DMatrix::zeros(1, 2);
        fd_jacobian(&c, &xr, &mut jf);
        assert!((jr - jf).norm() < 1e-8);
    }

    #[test]
    fn locks_add_unit_rows() {
        let c = WithLocks::new(&Sphere, &[(2, 0.5)]);
        assert_eq!(c.codim(), 2);
        assert_eq!(c.manifold_dim(), 1);
        let x = [0.3, -0.5, 0.8];
        let mut f = [0.0; 2];
        let mut ws = c.workspace();
        c.eval(&x, &mut f, &mut ws);
        assert!((f[1] - 0.3).abs() < 1e-15);
        let mut j = DMatrix::zeros(2, 3);
        c.jacobian(&x, &mut j, &mut ws);
        assert_eq!(j[(1, 2)], 1.0);
        assert_eq!(j[(1, 0)], 0.0);
        let mut jf = DMatrix::zeros(2, 3);
        fd_jacobian(&c, &x, &mut jf);
        assert!((j - jf).norm() < 1e-8);
    }
}
