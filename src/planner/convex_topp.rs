//! Time-optimal path parametrisation as a convex programme (D. Verscheure, B. Demeulenaere,
//! J. Swevers, J. De Schutter and M. Diehl, "Time-optimal path tracking for robots: a
//! convex optimization approach", IEEE TAC 54(10), 2009), solved as a second-order cone
//! programme by the interior-point solver Clarabel (the `clarabel` crate).
//!
//! It solves the discrete problem of [`super::toppra`] on the same [`PathGrid`] and
//! [`JointBounds`], so that the two durations compare. With b_i = sdot^2 at grid point i
//! and a_i = sddot constant on interval i (ds_i = s_{i+1} - s_i):
//! - b_{i+1} = b_i + 2 ds_i a_i, b_0 = sd_start^2, b_N = sd_end^2;
//! - velocity: b_i <= (v_j / |q'_j(s_i)|)^2 for every joint, and b_i <= sd_max_i^2;
//! - acceleration: |q'_j(s_i) a_i + q''_j(s_i) b_i| <= a_j * acceleration_scale_i, and with
//!   [`Scheme::Interpolation`] also |q'_j(s_{i+1}) a_i + q''_j(s_{i+1}) b_{i+1}| <=
//!   a_j * acceleration_scale_{i+1} (b_{i+1} is b_i + 2 ds_i a_i); the last grid point
//!   must admit some sddot under its own acceleration limits, as in TOPP-RA;
//! - b_i >= 0, implied by the cone below.
//!
//! The duration sum_i 2 ds_i / (sqrt(b_i) + sqrt(b_{i+1})) is the exact time of a motion
//! whose b is linear in s on each interval. It is convex in b and becomes linear with two
//! auxiliary variables per point and interval (the paper's section IV):
//! - c_i <= sqrt(b_i), the rotated cone c_i^2 <= b_i written as the second-order cone
//!   ||(2 c_i, b_i - 1)|| <= b_i + 1;
//! - d_i >= 1 / (c_i + c_{i+1}), i.e. d_i (c_i + c_{i+1}) >= 1, written as
//!   ||(2, c_i + c_{i+1} - d_i)|| <= c_i + c_{i+1} + d_i;
//! - minimise sum_i 2 ds_i d_i. At the optimum every cone is tight, so the objective is
//!   the duration.
//!
//! A limit that is infinite gives no row; where no velocity limit binds, b keeps
//! TOPP-RA's cap [`X_CAP`] (so that the problem stays TOPP-RA's, and bounded). The known
//! b_0, b_N and their c (= sdot) are constants, not variables, so that a rest-to-rest
//! problem keeps a strictly feasible interior; a row left without a variable is checked
//! directly. On an interval whose two b are variables, the acceleration rows are
//! half-planes in (a_i, b_i) (b_{i+1} being b_i + 2 ds_i a_i), and only those that bound
//! the polygon they cut from the velocity bounds are passed: the others are implied.
//! On the 13-joint grids of `benches/timing.rs` this leaves about 6 of the 52 rows per
//! interval (13 joints, two signs, two ends), and the solve takes a quarter of the time.
//!
//! For the interior-point method the variables are scaled: b and a by beta, the median
//! over the grid of the bounds on b, c by sqrt(beta), d by 1 / sqrt(beta), which leaves
//! both cones as they are; each acceleration row is divided by its limit, the objective
//! by the path length. A solver status other than solved is an error:
//! [`ToppError::Infeasible`] where the solver certifies that no motion exists,
//! [`ToppError::Solver`] otherwise.
//!
//! Knows nothing of robots: joints are columns.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};

use super::toppra::{
    check, check_speeds, JointBounds, Parametrisation, PathGrid, Scheme, ToppError, X_CAP,
};

/// Relative slack of the constant rows checked without the solver (the rounding of the
/// inputs; the same order as TOPP-RA's).
const SLACK: f64 = 1e-9;

/// A term of a row: a scaled variable, or a known value standing in for one.
#[derive(Clone, Copy)]
enum Term {
    Var(usize),
    Known(f64),
}

/// The rows of A x + s = rhs, s in the cones, pushed in cone order: a row is the slack
/// s = constant + sum coef * term, so A takes -coef and rhs the constant.
struct Rows {
    i: Vec<usize>,
    j: Vec<usize>,
    v: Vec<f64>,
    rhs: Vec<f64>,
}

impl Rows {
    /// Pushes the slack `constant + sum coef * term`; false if it has no variable (and
    /// then pushes nothing). Zero coefficients are left out.
    fn push(&mut self, mut constant: f64, terms: &[(Term, f64)]) -> bool {
        let row = self.rhs.len();
        let mut any = false;
        for &(t, coef) in terms {
            match t {
                Term::Var(k) if coef != 0.0 => {
                    self.i.push(row);
                    self.j.push(k);
                    self.v.push(-coef);
                    any = true;
                }
                Term::Var(_) => {}
                Term::Known(x) => constant += coef * x,
            }
        }
        if any {
            self.rhs.push(constant);
        }
        any
    }

    /// The slack's value without variables (for a row `push` refused).
    fn constant(terms: &[(Term, f64)], constant: f64) -> f64 {
        terms.iter().fold(constant, |acc, &(t, coef)| match t {
            Term::Known(x) => acc + coef * x,
            Term::Var(_) => acc,
        })
    }

    /// A row `slack >= 0` (the nonnegative cone), checked directly if it has no variable.
    fn nonneg(
        &mut self,
        constant: f64,
        terms: &[(Term, f64)],
        what: impl FnOnce() -> String,
    ) -> Result<(), ToppError> {
        if !self.push(constant, terms) {
            let s = Self::constant(terms, constant);
            if s < -SLACK * (1.0 + constant.abs()) {
                return Err(ToppError::Infeasible(what()));
            }
        }
        Ok(())
    }
}

/// The bound on b = sdot^2 at grid point i from the joint velocities and `sd_max`, and
/// TOPP-RA's cap [`X_CAP`] where none binds (so that the problem stays TOPP-RA's, and
/// bounded).
fn velocity_bound(path: &PathGrid, lim: &JointBounds, i: usize) -> f64 {
    let mut x = path.sd_max.get(i).map_or(X_CAP, |s| (s * s).min(X_CAP));
    for (j, &v) in lim.velocity.iter().enumerate() {
        let d = path.dq[i][j];
        if d != 0.0 && v.is_finite() {
            x = x.min((v / d).powi(2));
        }
    }
    x
}

/// Which of the half-planes alpha a + beta b <= 1 of `rows` touch the polygon they cut
/// from the parallelogram 0 <= b <= `x0`, 0 <= b + `ds2` a <= `x1` (an interval's (a_i,
/// b_i) with both velocity bounds): the others are implied by these and the bounds, so
/// leaving them out keeps the problem. A row within a relative 1e-6 of the polygon is
/// kept; if the polygon is empty, every row is.
fn touching(rows: &[(f64, f64)], ds2: f64, x0: f64, x1: f64) -> Vec<bool> {
    let mut poly = vec![
        (0.0, 0.0),
        (x1 / ds2, 0.0),
        ((x1 - x0) / ds2, x0),
        (-x0 / ds2, x0),
    ];
    let mut next = Vec::with_capacity(poly.len() + 1);
    for &(al, be) in rows {
        let h = |p: (f64, f64)| al * p.0 + be * p.1 - 1.0;
        next.clear();
        for k in 0..poly.len() {
            let (p, q) = (poly[k], poly[(k + 1) % poly.len()]);
            let (hp, hq) = (h(p), h(q));
            if hp <= 0.0 {
                next.push(p);
            }
            if (hp < 0.0 && hq > 0.0) || (hp > 0.0 && hq < 0.0) {
                let w = hp / (hp - hq);
                next.push((p.0 + w * (q.0 - p.0), p.1 + w * (q.1 - p.1)));
            }
        }
        std::mem::swap(&mut poly, &mut next);
        if poly.is_empty() {
            return vec![true; rows.len()];
        }
    }
    rows.iter()
        .map(|&(al, be)| {
            poly.iter().any(|&(a, b)| {
                let (ta, tb) = (al * a, be * b);
                ta + tb >= 1.0 - 1e-6 * (1.0 + ta.abs() + tb.abs())
            })
        })
        .collect()
}

/// The acceleration limit of joint j at grid point i (infinite for none).
fn accel_limit(path: &PathGrid, lim: &JointBounds, i: usize, j: usize) -> f64 {
    lim.acceleration[j] * path.acceleration_scale.get(i).copied().unwrap_or(1.0)
}

/// Whether some sddot keeps every acceleration limit of grid point i at b = `x`: the
/// intersection of one interval of sddot per joint.
fn admits_some_sddot(path: &PathGrid, lim: &JointBounds, i: usize, x: f64) -> bool {
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for j in 0..lim.acceleration.len() {
        let a = accel_limit(path, lim, i, j);
        if !a.is_finite() {
            continue;
        }
        let (d, dd) = (path.dq[i][j], path.ddq[i][j]);
        let slack = SLACK * (a + (dd * x).abs());
        if d == 0.0 {
            if (dd * x).abs() > a + slack {
                return false;
            }
        } else {
            let (u1, u2) = ((-a - slack - dd * x) / d, (a + slack - dd * x) / d);
            lo = lo.max(u1.min(u2));
            hi = hi.min(u1.max(u2));
        }
    }
    lo <= hi
}

/// The time-optimal parametrisation of `path` under `lim`, from sdot = `sd_start` to
/// sdot = `sd_end`, by the second-order cone programme of the module docs: the problem
/// [`super::toppra::parametrise`] solves, by another method.
pub fn parametrise_socp(
    path: &PathGrid,
    lim: &JointBounds,
    sd_start: f64,
    sd_end: f64,
) -> Result<Parametrisation, ToppError> {
    check_speeds(sd_start, sd_end)?;
    check(path, lim)?;
    let np = path.s.len();
    let n = np - 1; // intervals
    let nj = lim.velocity.len();
    let xmax: Vec<f64> = (0..np).map(|i| velocity_bound(path, lim, i)).collect();
    let (x0, xn) = (sd_start * sd_start, sd_end * sd_end);
    for (x, i, what) in [(x0, 0, "start"), (xn, n, "end")] {
        if x > xmax[i] * (1.0 + SLACK) {
            return Err(ToppError::Infeasible(format!(
                "the {what} speed {} is above the velocity bound {} at grid point {i}",
                x.sqrt(),
                xmax[i].sqrt()
            )));
        }
    }
    // One interval from rest to rest: d_0 >= 1 / 0 is infeasible without a certificate
    // (the cone and the affine set only meet at infinity), which the solver cannot tell.
    if n == 1 && x0 == 0.0 && xn == 0.0 {
        return Err(ToppError::Stalled { at: 0 });
    }
    if !admits_some_sddot(path, lim, n, xn) {
        return Err(ToppError::NotControllable { at: n });
    }
    // Scale of b: the median velocity bound.
    let mut sorted = xmax.clone();
    sorted.sort_by(f64::total_cmp);
    let beta = sorted[np / 2];
    let rb = beta.sqrt();
    // Variables: b and c at the interior grid points, a per interval, d per interval.
    let m = n - 1;
    let (ia, id) = (2 * m, 2 * m + n);
    let nv = 2 * m + 2 * n;
    let b = |i: usize| match i {
        0 => Term::Known(x0 / beta),
        _ if i == n => Term::Known(xn / beta),
        _ => Term::Var(i - 1),
    };
    let c = |i: usize| match i {
        0 => Term::Known(sd_start / rb),
        _ if i == n => Term::Known(sd_end / rb),
        _ => Term::Var(m + i - 1),
    };
    let a = |i: usize| Term::Var(ia + i);
    let d = |i: usize| Term::Var(id + i);
    let mut rows = Rows {
        i: Vec::new(),
        j: Vec::new(),
        v: Vec::new(),
        rhs: Vec::new(),
    };
    // b_{i+1} - b_i - 2 ds_i a_i = 0 (a_i is always a variable).
    for i in 0..n {
        let ds2 = 2.0 * (path.s[i + 1] - path.s[i]);
        rows.push(0.0, &[(b(i + 1), 1.0), (b(i), -1.0), (a(i), -ds2)]);
    }
    let zero = rows.rhs.len();
    for i in 1..n {
        rows.push(xmax[i] / beta, &[(b(i), -1.0)]);
    }
    // 1 -+ (beta / limit) (q' a + q'' b) >= 0 at the interval's ends; in the interval's own
    // (a_i, b_i), with b_{i+1} = b_i + 2 ds_i a_i, the row is alpha a_i + beta b_i <= 1.
    let mut ends = vec![0usize];
    if lim.scheme == Scheme::Interpolation {
        ends.push(1);
    }
    let mut cand: Vec<(usize, usize, f64, f64)> = Vec::new();
    let mut planar: Vec<(f64, f64)> = Vec::new();
    for i in 0..n {
        let ds2 = 2.0 * (path.s[i + 1] - path.s[i]);
        cand.clear();
        planar.clear();
        for &at in &ends {
            let p = i + at;
            for j in 0..nj {
                let alim = accel_limit(path, lim, p, j);
                let (dq, ddq) = (path.dq[p][j], path.ddq[p][j]);
                if !alim.is_finite() || (dq == 0.0 && ddq == 0.0) {
                    continue;
                }
                let g = beta / alim;
                for sign in [-1.0, 1.0] {
                    let (ca, cb) = (sign * g * dq, sign * g * ddq);
                    // The slack 1 + ca a + cb b >= 0 is -ca a - cb b <= 1.
                    cand.push((at, j, ca, cb));
                    planar.push((-(ca + at as f64 * ds2 * cb), -cb));
                }
            }
        }
        // Interior intervals: only the rows that bound the interval's polygon.
        let keep = if i >= 1 && i + 1 < n {
            touching(&planar, ds2, xmax[i] / beta, xmax[i + 1] / beta)
        } else {
            vec![true; planar.len()]
        };
        for (&(at, j, ca, cb), k) in cand.iter().zip(keep) {
            if k {
                let terms = [(a(i), ca), (b(i + at), cb)];
                rows.nonneg(1.0, &terms, || {
                    format!("joint {j}'s acceleration limit at grid point {}", i + at)
                })?;
            }
        }
    }
    let nonneg = rows.rhs.len() - zero;
    // (b_i + 1, 2 c_i, b_i - 1) and (c_i + c_{i+1} + d_i, 2, c_i + c_{i+1} - d_i).
    for i in 1..n {
        rows.push(1.0, &[(b(i), 1.0)]);
        rows.push(0.0, &[(c(i), 2.0)]);
        rows.push(-1.0, &[(b(i), 1.0)]);
    }
    let mut cones = vec![SupportedConeT::ZeroConeT(zero)];
    if nonneg > 0 {
        cones.push(SupportedConeT::NonnegativeConeT(nonneg));
    }
    cones.extend((1..n).map(|_| SupportedConeT::SecondOrderConeT(3)));
    for i in 0..n {
        let (ci, cj) = (c(i), c(i + 1));
        rows.push(0.0, &[(ci, 1.0), (cj, 1.0), (d(i), 1.0)]);
        // The constant row 2: pushed by hand (it has no variable).
        rows.rhs.push(2.0);
        rows.push(0.0, &[(ci, 1.0), (cj, 1.0), (d(i), -1.0)]);
        cones.push(SupportedConeT::SecondOrderConeT(3));
    }
    let len = path.s[n] - path.s[0];
    let mut q = vec![0.0; nv];
    for i in 0..n {
        q[id + i] = 2.0 * (path.s[i + 1] - path.s[i]) / len;
    }
    let nr = rows.rhs.len();
    let amat = CscMatrix::new_from_triplets(nr, nv, rows.i, rows.j, rows.v);
    let pmat = CscMatrix::zeros((nv, nv));
    let settings = DefaultSettings {
        verbose: false,
        ..DefaultSettings::default()
    };
    let mut solver = DefaultSolver::new(&pmat, &q, &amat, &rows.rhs, &cones, settings)
        .map_err(|e| ToppError::Solver(format!("clarabel refused the problem: {e}")))?;
    solver.solve();
    let sol = &solver.solution;
    match sol.status {
        SolverStatus::Solved => {}
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
            return Err(ToppError::Infeasible(format!(
                "clarabel certifies the cone programme infeasible ({:?})",
                sol.status
            )))
        }
        SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => {
            return Err(ToppError::Solver(format!(
                "clarabel finds the duration unbounded below ({:?})",
                sol.status
            )))
        }
        other => {
            return Err(ToppError::Solver(format!(
                "clarabel stopped with status {other:?} after {} iterations",
                sol.iterations
            )))
        }
    }
    let bx: Vec<f64> = (0..np)
        .map(|i| match b(i) {
            Term::Known(v) => v * beta,
            Term::Var(k) => (sol.x[k] * beta).max(0.0),
        })
        .collect();
    let sd: Vec<f64> = bx.iter().map(|x| x.sqrt()).collect();
    let mut sdd = Vec::with_capacity(n);
    let mut t = Vec::with_capacity(np);
    t.push(0.0);
    for i in 0..n {
        let ds2 = 2.0 * (path.s[i + 1] - path.s[i]);
        sdd.push((bx[i + 1] - bx[i]) / ds2);
        let denom = sd[i] + sd[i + 1];
        if denom <= 0.0 {
            return Err(ToppError::Stalled { at: i });
        }
        t.push(t[i] + ds2 / denom);
    }
    Ok(Parametrisation { sd, sdd, t })
}

#[cfg(test)]
mod tests {
    use super::super::spline::CubicSpline;
    use super::super::toppra::parametrise;
    use super::*;
    use rand::{RngExt, SeedableRng};

    fn lim(v: &[f64], a: &[f64], scheme: Scheme) -> JointBounds {
        JointBounds {
            velocity: v.to_vec(),
            acceleration: a.to_vec(),
            scheme,
        }
    }

    /// q(s) = k s in one joint, s in [0, len], on `n` uniform intervals.
    fn line(k: f64, len: f64, n: usize) -> PathGrid {
        PathGrid {
            s: (0..=n).map(|i| len * i as f64 / n as f64).collect(),
            dq: vec![vec![k]; n + 1],
            ddq: vec![vec![0.0]; n + 1],
            sd_max: vec![],
            acceleration_scale: vec![],
        }
    }

    /// The largest relative violation by `p` of any row of the discrete problem (module
    /// docs), computed from the rows themselves: velocity and sd_max per grid point,
    /// acceleration at each interval's first point (and far end with interpolation),
    /// b_{i+1} = b_i + 2 ds sdd_i, the end speeds, and the times.
    fn worst_violation(
        path: &PathGrid,
        lim: &JointBounds,
        p: &Parametrisation,
        ends: (f64, f64),
    ) -> f64 {
        let np = path.s.len();
        assert_eq!((p.sd.len(), p.sdd.len(), p.t.len()), (np, np - 1, np));
        let mut worst: f64 = 0.0;
        let mut see = |v: f64| worst = worst.max(v);
        see((p.sd[0] - ends.0).abs());
        see((p.sd[np - 1] - ends.1).abs());
        for i in 0..np {
            assert!(p.sd[i] >= 0.0);
            for j in 0..lim.velocity.len() {
                see((path.dq[i][j] * p.sd[i]).abs() / lim.velocity[j] - 1.0);
            }
            if let Some(&m) = path.sd_max.get(i) {
                see(p.sd[i] / m - 1.0);
            }
        }
        let scale = |i: usize| path.acceleration_scale.get(i).copied().unwrap_or(1.0);
        for i in 0..np - 1 {
            let ds = path.s[i + 1] - path.s[i];
            let (b0, b1) = (p.sd[i].powi(2), p.sd[i + 1].powi(2));
            see((b1 - b0 - 2.0 * ds * p.sdd[i]).abs() / (1.0 + b0.max(b1)));
            let dt = 2.0 * ds / (p.sd[i] + p.sd[i + 1]);
            see(((p.t[i + 1] - p.t[i]) - dt).abs() / dt);
            for j in 0..lim.acceleration.len() {
                let first = path.dq[i][j] * p.sdd[i] + path.ddq[i][j] * b0;
                see(first.abs() / (lim.acceleration[j] * scale(i)) - 1.0);
                if lim.scheme == Scheme::Interpolation {
                    let far = path.dq[i + 1][j] * p.sdd[i] + path.ddq[i + 1][j] * b1;
                    see(far.abs() / (lim.acceleration[j] * scale(i + 1)) - 1.0);
                }
            }
        }
        worst
    }

    /// A sufficient condition for TOPP-RA's greedy forward pass to be optimal on the
    /// grid: on every interval, the largest x_{i+1} an acceleration row allows,
    /// x_i + 2 ds (c - beta x_i) / alpha for a row alpha u + beta x <= c with alpha > 0, does
    /// not decrease as x_i grows (1 - 2 ds beta / alpha >= 0). Then the greedy x_i, the
    /// largest at every point, dominates every admissible profile and the duration (which
    /// decreases in every x_i) is least. A joint that nearly stops (small |q'|, large q'' of
    /// the same sign) breaks it: a faster x_i forces a slower x_{i+1}.
    fn greedy_is_optimal(path: &PathGrid, lim: &JointBounds) -> bool {
        (0..path.s.len() - 1).all(|i| {
            let ds2 = 2.0 * (path.s[i + 1] - path.s[i]);
            (0..lim.acceleration.len()).all(|j| {
                let (d, dd) = (path.dq[i][j], path.ddq[i][j]);
                let mut rows = vec![(d, dd), (-d, -dd)];
                if lim.scheme == Scheme::Interpolation {
                    let (d1, dd1) = (path.dq[i + 1][j], path.ddq[i + 1][j]);
                    rows.extend([(d1 + ds2 * dd1, dd1), (-(d1 + ds2 * dd1), -dd1)]);
                }
                rows.iter()
                    .all(|&(alpha, beta)| alpha <= 0.0 || 1.0 - ds2 * beta / alpha >= 0.0)
            })
        })
    }

    /// A natural cubic spline through 7 knots in 3 joints, every joint increasing at every
    /// knot (`increasing`) or anywhere in [-1, 1] (so that joints reverse), sampled on `n`
    /// uniform intervals.
    fn spline_path(rng: &mut rand_chacha::ChaCha8Rng, n: usize, increasing: bool) -> PathGrid {
        let mut s = vec![0.0];
        let mut y = vec![vec![0.0; 3]];
        for k in 1..7 {
            s.push(s[k - 1] + rng.random_range(0.5..1.0));
            let row = (0..3)
                .map(|j| match increasing {
                    true => y[k - 1][j] + rng.random_range(0.4..0.8),
                    false => rng.random_range(-1.0..1.0),
                })
                .collect();
            y.push(row);
        }
        let spline = CubicSpline::natural(s.clone(), y).unwrap();
        let end = s[6];
        let grid: Vec<f64> = (0..=n).map(|i| end * i as f64 / n as f64).collect();
        let (mut y, mut d1, mut d2) = (vec![0.0; 3], vec![0.0; 3], vec![0.0; 3]);
        let (mut dq, mut ddq) = (Vec::new(), Vec::new());
        for &g in &grid {
            spline.eval(g, &mut y, &mut d1, &mut d2);
            dq.push(d1.clone());
            ddq.push(d2.clone());
        }
        PathGrid {
            s: grid,
            dq,
            ddq,
            sd_max: vec![],
            acceleration_scale: vec![],
        }
    }

    /// The discrete optimum of a straight line in closed form, and the continuous one.
    /// With q'' = 0 both schemes give |sddot| <= A and sdot <= V (A, V the joint's limits
    /// over |q'|), so every admissible b has b_i <= 2 A s_i, b_i <= 2 A (len - s_i) and
    /// b_i <= V^2; their minimum is itself admissible (its slope is at most 2 A), hence the
    /// optimum. The duration sum is the exact time of a b linear on each interval, so it
    /// equals the continuous trapezoid's (len / V + V / A, or 2 sqrt(len / A) if V is not
    /// reached) but on the intervals that hold a kink of min(...): there the grid's chord
    /// lies below the profile, slower by at most ds (1 / sqrt(b_lo) - 1 / sqrt(b_hi)), with
    /// b_lo the lower end value and b_hi the profile's peak on the interval.
    #[test]
    fn a_straight_line_takes_the_trapezoid_time() {
        let k = 0.5;
        let (v, a) = (1.0, 2.0);
        let (vs, as_) = (v / k, a / k); // sdot and sddot limits: 2, 4
                                        // Kinks off the grid: V is reached at s = V^2 / (2 A) = 0.5, the triangle peaks at
                                        // len / 2 = 0.3; neither is a multiple of len / 1001.
        for (len, n) in [(3.0, 1001), (0.6, 1001)] {
            let path = line(k, len, n);
            let ds = len / n as f64;
            let peak = (vs * vs).min(as_ * len);
            let b: Vec<f64> = path
                .s
                .iter()
                .map(|&s| (2.0 * as_ * s).min(vs * vs).min(2.0 * as_ * (len - s)))
                .collect();
            let discrete: f64 = (0..n)
                .map(|i| 2.0 * ds / (b[i].sqrt() + b[i + 1].sqrt()))
                .sum();
            let exact = if len >= vs * vs / as_ {
                len / vs + vs / as_
            } else {
                2.0 * (len / as_).sqrt()
            };
            let reach = vs * vs / (2.0 * as_);
            let at = if len >= 2.0 * reach {
                vec![reach, len - reach]
            } else {
                vec![len / 2.0]
            };
            let kink = |i: usize| at.iter().any(|&x| x > path.s[i] && x < path.s[i + 1]);
            let bound: f64 = (0..n)
                .filter(|&i| kink(i))
                .map(|i| ds * (1.0 / b[i].min(b[i + 1]).sqrt() - 1.0 / peak.sqrt()))
                .sum();
            assert!(
                discrete >= exact && discrete - exact <= bound,
                "{discrete} {exact} {bound}"
            );
            assert!(bound < 1e-5 * exact, "the kinks cost {bound} s");
            for scheme in [Scheme::Collocation, Scheme::Interpolation] {
                let p = parametrise_socp(&path, &lim(&[v], &[a], scheme), 0.0, 0.0).unwrap();
                // The solver's relative duality gap is 1e-8.
                let rel = (p.duration() - discrete).abs() / discrete;
                assert!(
                    rel < 2e-8,
                    "{scheme:?} len {len}: {} s against {discrete} s",
                    p.duration()
                );
                assert!(p.duration() >= exact - 2e-8 * exact);
                assert!(p.duration() - exact <= bound + 2e-8 * exact);
                assert!(p.sd[0] == 0.0 && p.sd[n] == 0.0);
            }
        }
    }

    /// On paths where every joint moves forwards and the greedy is provably optimal, the
    /// two methods agree to the solvers' accuracy: the cone programme's duality gap (1e-8
    /// relative) and TOPP-RA's own slack, measured as its worst row violation eps (a
    /// profile keeping every limit times 1 + eps, slowed by 1 + eps, keeps the limits, so
    /// rest to rest the optimum is at most (1 + eps) times TOPP-RA's duration). On paths
    /// whose joints reverse, the greedy may lose time and the cone programme is shorter
    /// (never longer beyond the same bound). Every row holds at the cone programme's
    /// solution to the solver's feasibility tolerance, with sd_max and acceleration_scale
    /// as well.
    #[test]
    fn random_paths_match_toppra_where_its_greedy_is_optimal() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let mut shorter: f64 = 0.0;
        for k in 0..6 {
            let increasing = k < 3;
            let mut path = spline_path(&mut rng, 400, increasing);
            if k == 5 {
                let np = path.s.len();
                path.sd_max = (0..np)
                    .map(|i| if i > np / 3 { 0.4 } else { 3.0 })
                    .collect();
                path.acceleration_scale = (0..np)
                    .map(|i| if i % 2 == 0 { 0.7 } else { 1.0 })
                    .collect();
            }
            for scheme in [Scheme::Collocation, Scheme::Interpolation] {
                let l = lim(&[1.0, 1.5, 0.8], &[2.0, 3.0, 1.5], scheme);
                assert_eq!(greedy_is_optimal(&path, &l), increasing, "path {k}");
                let r = parametrise(&path, &l, 0.0, 0.0).unwrap();
                let p = parametrise_socp(&path, &l, 0.0, 0.0).unwrap();
                let eps_toppra = worst_violation(&path, &l, &r, (0.0, 0.0)).max(0.0);
                let eps = worst_violation(&path, &l, &p, (0.0, 0.0));
                // Within the solver's feasibility tolerance (1e-8).
                assert!(
                    eps < 1e-8,
                    "path {k} {scheme:?}: a row is exceeded by {eps}"
                );
                let rel = (p.duration() - r.duration()) / r.duration();
                assert!(rel <= 1e-8 + eps_toppra, "path {k} {scheme:?}: {rel:e}");
                if increasing {
                    // The greedy profile dominates every admissible one, so only the cone
                    // programme's own slack can make it shorter.
                    assert!(
                        rel >= -(eps.max(0.0) + 1e-12),
                        "path {k} {scheme:?}: {rel:e}"
                    );
                } else {
                    shorter = shorter.max(-rel);
                }
                // Moving ends too.
                let (a, b) = (0.05, 0.1);
                let p = parametrise_socp(&path, &l, a, b).unwrap();
                let eps = worst_violation(&path, &l, &p, (a, b));
                assert!(eps < 1e-8, "path {k} {scheme:?}, moving ends: {eps}");
            }
        }
        // On these reversing joints TOPP-RA's greedy loses measurable time somewhere.
        assert!(shorter > 1e-4, "{shorter}");
    }

    /// Four grid points in one joint that nearly stops at point 1 (q' = 0.1, q'' = 2),
    /// from and to sdot = 0.5, limits 1 rad/s and 1 rad/s^2, ds = 0.25. The best
    /// (b_1, b_2) by exhaustive search over a lattice, refined twice around the best
    /// point, with every row tested directly, is the cone programme's. TOPP-RA takes the
    /// largest controllable b_1 = 5/9 (the row at point 1 gives b_2 <= 5 - 9 b_1), which
    /// forces b_2 = 0: 0.5 (1 / (0.5 + sqrt(5/9)) + 1 / sqrt(5/9) + 1 / 0.5) s.
    #[test]
    fn where_a_joint_nearly_stops_the_optimum_is_not_the_greedy() {
        let h = 0.25;
        let path = PathGrid {
            s: vec![0.0, h, 2.0 * h, 3.0 * h],
            dq: vec![vec![1.0], vec![0.1], vec![1.0], vec![1.0]],
            ddq: vec![vec![0.0], vec![2.0], vec![0.0], vec![0.0]],
            sd_max: vec![],
            acceleration_scale: vec![],
        };
        let l = lim(&[1.0], &[1.0], Scheme::Collocation);
        let (b0, b3) = (0.25, 0.25);
        let admissible = |b: [f64; 4]| {
            (0..4).all(|i| b[i] >= 0.0 && b[i] * path.dq[i][0].powi(2) <= 1.0)
                && (0..3).all(|i| {
                    let u = (b[i + 1] - b[i]) / (2.0 * h);
                    (path.dq[i][0] * u + path.ddq[i][0] * b[i]).abs() <= 1.0
                })
        };
        let time = |b: [f64; 4]| -> f64 {
            (0..3)
                .map(|i| 2.0 * h / (b[i].sqrt() + b[i + 1].sqrt()))
                .sum()
        };
        let (mut best, mut at) = (f64::INFINITY, (0.5, 0.5));
        let mut half = 0.5; // the search box around `at`
        for _ in 0..3 {
            let (c1, c2) = at;
            for i in 0..=1000 {
                for j in 0..=1000 {
                    let b1 = c1 - half + 2.0 * half * i as f64 / 1000.0;
                    let b2 = c2 - half + 2.0 * half * j as f64 / 1000.0;
                    let b = [b0, b1, b2, b3];
                    if admissible(b) && time(b) < best {
                        (best, at) = (time(b), (b1, b2));
                    }
                }
            }
            half *= 4.0 / 1000.0;
        }
        let p = parametrise_socp(&path, &l, 0.5, 0.5).unwrap();
        assert!(
            (p.duration() - best).abs() < 1e-6 * best,
            "{} s against {best} s",
            p.duration()
        );
        assert!((p.sd[1].powi(2) - at.0).abs() < 1e-4 && (p.sd[2].powi(2) - at.1).abs() < 1e-4);
        let greedy =
            0.5 * (1.0 / (0.5 + (5.0f64 / 9.0).sqrt()) + 1.0 / (5.0f64 / 9.0).sqrt() + 2.0);
        let r = parametrise(&path, &l, 0.5, 0.5).unwrap();
        assert!(
            (r.duration() - greedy).abs() < 1e-6,
            "{} s against {greedy} s",
            r.duration()
        );
        assert!(r.duration() > 1.5 * p.duration());
    }

    #[test]
    fn impossible_requests_are_errors() {
        let l = lim(&[10.0], &[1.0], Scheme::Interpolation);
        let short = line(1.0, 0.1, 100);
        // From sdot 5 nothing stops within 0.1 at 1 rad/s^2 (it takes 12.5): the solver's
        // certificate. Above the velocity bound 10: the direct check.
        for (a, b) in [(5.0, 0.0), (0.0, 5.0), (20.0, 0.0)] {
            let e = parametrise_socp(&short, &l, a, b).unwrap_err();
            assert!(matches!(e, ToppError::Infeasible(_)), "{a} {b}: {e}");
            assert!(e.to_string().contains("no admissible motion"), "{e}");
            assert!(parametrise(&short, &l, a, b).is_err());
        }
        // One interval from rest to rest cannot move.
        let e = parametrise_socp(&line(1.0, 1.0, 1), &l, 0.0, 0.0).unwrap_err();
        assert!(matches!(e, ToppError::Stalled { at: 0 }), "{e}");
        // The end must admit some sddot: q' = 0 with q'' b above the limit.
        let mut end = line(1.0, 1.0, 10);
        (end.dq[10], end.ddq[10]) = (vec![0.0], vec![10.0]);
        let e = parametrise_socp(&end, &l, 0.0, 0.5).unwrap_err();
        assert!(matches!(e, ToppError::NotControllable { at: 10 }), "{e}");
        let mut bad = line(1.0, 1.0, 10);
        bad.s[5] = bad.s[4];
        assert!(matches!(
            parametrise_socp(&bad, &l, 0.0, 0.0),
            Err(ToppError::BadInput(_))
        ));
        let nan = lim(&[f64::NAN], &[1.0], Scheme::Collocation);
        assert!(matches!(
            parametrise_socp(&short, &nan, 0.0, 0.0),
            Err(ToppError::BadInput(_))
        ));
        assert!(matches!(
            parametrise_socp(&short, &l, -1.0, 0.0),
            Err(ToppError::BadInput(_))
        ));
    }

    /// Without any finite limit, sdot^2 takes TOPP-RA's cap at every interior point, as in
    /// TOPP-RA: the same (tiny) duration.
    #[test]
    fn no_limit_means_the_cap() {
        let free = lim(&[f64::INFINITY], &[f64::INFINITY], Scheme::Interpolation);
        let path = line(1.0, 0.1, 100);
        let p = parametrise_socp(&path, &free, 0.0, 0.0).unwrap();
        let r = parametrise(&path, &free, 0.0, 0.0).unwrap();
        // ds = 0.001: the two end intervals take 2 ds / X_CAP^(1/2) each, the 98 others
        // ds / X_CAP^(1/2).
        let exact = 0.001 * (2.0 * 2.0 + 98.0) / X_CAP.sqrt();
        for d in [p.duration(), r.duration()] {
            assert!((d - exact).abs() < 1e-6 * exact, "{d} s against {exact} s");
        }
    }
}
