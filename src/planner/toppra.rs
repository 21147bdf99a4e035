//! Time-optimal path parametrisation by reachability analysis (TOPP-RA; H. Pham and
//! Q.-C. Pham, "A new approach to time-optimal path parameterization based on
//! reachability analysis", IEEE T-RO 34(3), 2018), under joint velocity and acceleration
//! limits.
//!
//! The geometric path q(s), s in [s_0, s_N], is given on a grid by q'(s_i) and q''(s_i).
//! With x = sdot^2 and u = sddot, the joint velocity is q' sdot and the acceleration
//! q' u + q'' x, so on grid point i every limit is linear in (u, x):
//! - velocity: x <= (v_j / |q'_j|)^2 for every joint;
//! - acceleration: -a_j <= q'_j u + q''_j x <= a_j;
//! - and x >= 0. Between grid points, x_{i+1} = x_i + 2 (s_{i+1} - s_i) u_i (u constant
//!   on an interval: the first-order interpolation of the paper).
//!
//! A backward pass computes the controllable sets K_i = [lo_i, hi_i]: the x_i from which
//! some admissible u_i leads into K_{i+1}, starting from K_N = {x_end}; each bound is a
//! two-variable linear programme, solved exactly by enumerating the vertices of its
//! polygon. The forward pass then takes, from x_0, the largest admissible u_i that stays
//! in K_{i+1} (greedy, which the paper proves time-optimal over the grid's constraints).
//! Durations follow from dt_i = 2 (s_{i+1} - s_i) / (sqrt(x_i) + sqrt(x_{i+1})).
//!
//! Knows nothing of robots: joints are columns.

use std::fmt;

use rayon::prelude::*;

/// A path sampled on a grid: s increasing, and per grid point the derivatives q'(s) and
/// q''(s) (one value per joint).
#[derive(Debug, Clone, PartialEq)]
pub struct PathGrid {
    /// Path parameter at the grid points, strictly increasing.
    pub s: Vec<f64>,
    /// dq/ds per grid point.
    pub dq: Vec<Vec<f64>>,
    /// d2q/ds2 per grid point.
    pub ddq: Vec<Vec<f64>>,
    /// An upper bound on sdot per grid point besides the joints' (a tool-speed limit, for
    /// example); empty for none.
    pub sd_max: Vec<f64>,
    /// A factor in (0, 1] on every acceleration limit per grid point (a stricter limit
    /// where the caller found the grid too coarse); empty for 1 everywhere.
    pub acceleration_scale: Vec<f64>,
}

/// Per-joint limits; `f64::INFINITY` where a joint has none.
#[derive(Debug, Clone, PartialEq)]
pub struct JointBounds {
    /// Velocity limits, > 0.
    pub velocity: Vec<f64>,
    /// Acceleration limits, > 0.
    pub acceleration: Vec<f64>,
    /// Where the acceleration limits are imposed.
    pub scheme: Scheme,
}

/// Where the acceleration limits of an interval are imposed (toppra's
/// `discretization_scheme`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scheme {
    /// At its first grid point only (the paper's collocation).
    Collocation,
    /// At both of its grid points, with u constant on it: the acceleration at the far end
    /// is q'_{i+1} u + q''_{i+1} (x_i + 2 ds u), still linear in (u, x_i). Limits then
    /// hold along the whole interval up to the curvature of q', where collocation lets the
    /// far end exceed them.
    Interpolation,
}

/// The time-optimal parametrisation on the grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Parametrisation {
    /// sdot at each grid point.
    pub sd: Vec<f64>,
    /// sddot on each interval (N values for N + 1 grid points).
    pub sdd: Vec<f64>,
    /// Time at each grid point, from 0.
    pub t: Vec<f64>,
}

impl Parametrisation {
    /// The duration, s.
    pub fn duration(&self) -> f64 {
        self.t.last().copied().unwrap_or(0.0)
    }
}

/// Why no parametrisation exists.
#[derive(Debug, Clone, PartialEq)]
pub enum ToppError {
    /// The grid, the derivatives or the limits are malformed (what is wrong).
    BadInput(String),
    /// No admissible motion reaches the end from grid point `at` (controllable set empty).
    NotControllable {
        /// The grid point.
        at: usize,
    },
    /// The start velocity lies outside the controllable set of the first grid point.
    StartNotControllable {
        /// sdot asked for.
        sd: f64,
        /// The largest controllable sdot.
        max: f64,
    },
    /// The path cannot move on interval `at` (sdot is zero at both of its ends).
    Stalled {
        /// The interval.
        at: usize,
    },
    /// A numerical solver certified that no admissible motion exists (what it found).
    Infeasible(String),
    /// A numerical solver stopped without a solution or a certificate (why).
    Solver(String),
}

impl fmt::Display for ToppError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ToppError::BadInput(w) => write!(f, "time parametrisation: {w}"),
            ToppError::NotControllable { at } => write!(
                f,
                "time parametrisation: no admissible motion reaches the end from grid point {at}"
            ),
            ToppError::StartNotControllable { sd, max } => write!(
                f,
                "time parametrisation: the start speed {sd} is above the largest controllable {max}"
            ),
            ToppError::Stalled { at } => {
                write!(f, "time parametrisation: the path stops on interval {at}")
            }
            ToppError::Infeasible(w) => {
                write!(f, "time parametrisation: no admissible motion ({w})")
            }
            ToppError::Solver(w) => write!(f, "time parametrisation: the solver failed ({w})"),
        }
    }
}

impl std::error::Error for ToppError {}

/// Upper bound on x = sdot^2 where no velocity limit binds (a path point where every
/// q' vanishes): large, finite, so that every linear programme stays bounded.
pub const X_CAP: f64 = 1e12;

/// Relative slack of the feasibility tests of the linear programmes.
const SLACK: f64 = 1e-9;

/// A half-plane a u + b x <= c.
#[derive(Debug, Clone, Copy)]
struct Half {
    a: f64,
    b: f64,
    c: f64,
}

/// The limits of grid point i as half-planes in (u, x), with 0 <= x <= the velocity bound.
fn point_constraints(path: &PathGrid, lim: &JointBounds, i: usize, out: &mut Vec<Half>) {
    out.clear();
    let mut xmax = X_CAP;
    if let Some(&sd) = path.sd_max.get(i) {
        xmax = xmax.min(sd * sd);
    }
    for j in 0..lim.velocity.len() {
        let d = path.dq[i][j];
        if d != 0.0 && lim.velocity[j].is_finite() {
            xmax = xmax.min((lim.velocity[j] / d).powi(2));
        }
        let a = lim.acceleration[j] * path.acceleration_scale.get(i).copied().unwrap_or(1.0);
        if a.is_finite() {
            let dd = path.ddq[i][j];
            out.push(Half { a: d, b: dd, c: a });
            out.push(Half {
                a: -d,
                b: -dd,
                c: a,
            });
        }
    }
    if lim.scheme == Scheme::Interpolation && i + 1 < path.s.len() {
        let d2 = 2.0 * (path.s[i + 1] - path.s[i]);
        for j in 0..lim.acceleration.len() {
            let scale = path.acceleration_scale.get(i + 1).copied().unwrap_or(1.0);
            let a = lim.acceleration[j] * scale;
            if a.is_finite() {
                let (d, dd) = (path.dq[i + 1][j], path.ddq[i + 1][j]);
                out.push(Half {
                    a: d + d2 * dd,
                    b: dd,
                    c: a,
                });
                out.push(Half {
                    a: -(d + d2 * dd),
                    b: -dd,
                    c: a,
                });
            }
        }
    }
    out.push(Half {
        a: 0.0,
        b: 1.0,
        c: xmax,
    });
    out.push(Half {
        a: 0.0,
        b: -1.0,
        c: 0.0,
    });
}

/// The range [min, max] of x over the polygon of `hs` (None if it is empty), by
/// eliminating u (Fourier-Motzkin): a half-plane with a > 0 bounds u above by a line in
/// x, one with a < 0 bounds it below, one with a = 0 bounds x itself; an x is feasible
/// when every lower bound of u lies below every upper bound, one linear inequality in x
/// per pair. Exact, and quadratic in the number of half-planes.
fn x_range(hs: &[Half]) -> Option<(f64, f64)> {
    XRange::of(hs).get()
}

/// The bounds on x that half-planes give, gathered one inequality alpha x <= beta at a
/// time ([`x_range`]). Each bound is a min or a max, exact in any order, so the bounds of
/// a set of half-planes can be gathered in parts.
#[derive(Debug, Clone, Copy)]
struct XRange {
    lo: f64,
    hi: f64,
}

impl XRange {
    /// The bounds of `hs` on their own.
    fn of(hs: &[Half]) -> XRange {
        let mut r = XRange {
            lo: f64::NEG_INFINITY,
            hi: f64::INFINITY,
        };
        for h in hs.iter().filter(|h| h.a == 0.0) {
            r.bound(h.b, h.c, 1.0 + h.c.abs());
        }
        for l in hs.iter().filter(|h| h.a < 0.0) {
            for u in hs.iter().filter(|h| h.a > 0.0) {
                r.pair(l, u);
            }
        }
        r
    }

    /// alpha x <= beta, with a relative slack for rounding.
    fn bound(&mut self, alpha: f64, beta: f64, size: f64) {
        let beta = beta + SLACK * size;
        if alpha > 0.0 {
            self.hi = self.hi.min(beta / alpha);
        } else if alpha < 0.0 {
            self.lo = self.lo.max(beta / alpha);
        } else if beta < 0.0 {
            self.hi = f64::NEG_INFINITY;
        }
    }

    /// The bound of a lower bound of u (`l`, a < 0) against an upper one (`u`, a > 0).
    fn pair(&mut self, l: &Half, u: &Half) {
        // u >= (c_l - b_l x) / a_l and u <= (c_u - b_u x) / a_u, so
        // (c_l - b_l x) / a_l <= (c_u - b_u x) / a_u; multiplied by a_u (-a_l) > 0:
        // -a_u c_l + a_u b_l x <= -a_l c_u + a_l b_u x.
        let alpha = u.a * l.b - l.a * u.b;
        let beta = l.a * (-u.c) + u.a * l.c;
        let size = 1.0 + (u.a * l.c).abs() + (l.a * u.c).abs();
        self.bound(alpha, beta, size);
    }

    /// [`XRange::of`] the half-planes `hs` and `extra` together, from the bounds of `hs`
    /// alone (`self`): the pairs that involve `extra` added.
    fn with(mut self, hs: &[Half], extra: &[Half]) -> XRange {
        for h in extra.iter().filter(|h| h.a == 0.0) {
            self.bound(h.b, h.c, 1.0 + h.c.abs());
        }
        for e in extra {
            if e.a < 0.0 {
                for u in hs.iter().chain(extra).filter(|h| h.a > 0.0) {
                    self.pair(e, u);
                }
            } else if e.a > 0.0 {
                for l in hs.iter().filter(|h| h.a < 0.0) {
                    self.pair(l, e);
                }
            }
        }
        self
    }

    /// [lo, hi], or None if empty.
    fn get(self) -> Option<(f64, f64)> {
        (self.lo <= self.hi).then_some((self.lo, self.hi))
    }
}

/// Grid points a thread takes at least when the stages' own bounds are gathered on
/// several threads ([`controllable_sets`]; a choice to keep the splits few, not measured
/// against other values).
const STAGE_CHUNK: usize = 64;

/// Checks the start and end speeds: finite and >= 0 (shared with [`super::convex_topp`]).
pub(super) fn check_speeds(sd_start: f64, sd_end: f64) -> Result<(), ToppError> {
    if !(sd_start >= 0.0 && sd_end >= 0.0 && sd_start.is_finite() && sd_end.is_finite()) {
        return Err(ToppError::BadInput(
            "start and end speeds must be finite and >= 0".into(),
        ));
    }
    Ok(())
}

/// Checks the grid, its derivatives and the limits for form (shared with
/// [`super::convex_topp`], which solves the same problem).
pub(super) fn check(path: &PathGrid, lim: &JointBounds) -> Result<(), ToppError> {
    let bad = |w: String| Err(ToppError::BadInput(w));
    let n = lim.velocity.len();
    if path.s.len() < 2 {
        return bad(format!("{} grid points: expected at least 2", path.s.len()));
    }
    if path.dq.len() != path.s.len() || path.ddq.len() != path.s.len() {
        return bad("q' and q'' need one row per grid point".into());
    }
    if !path.sd_max.is_empty()
        && (path.sd_max.len() != path.s.len() || path.sd_max.iter().any(|v| !(*v > 0.0)))
    {
        return bad("sd_max needs one positive value per grid point (or none)".into());
    }
    if !path.acceleration_scale.is_empty()
        && (path.acceleration_scale.len() != path.s.len()
            || path
                .acceleration_scale
                .iter()
                .any(|v| !(*v > 0.0 && *v <= 1.0)))
    {
        return bad("acceleration_scale needs one value in (0, 1] per grid point (or none)".into());
    }
    if lim.acceleration.len() != n {
        return bad("one acceleration limit per joint is needed".into());
    }
    if lim
        .velocity
        .iter()
        .chain(&lim.acceleration)
        .any(|v| v.is_nan() || *v <= 0.0)
    {
        return bad("every limit must be positive (infinite for none)".into());
    }
    if path.s.windows(2).any(|w| !(w[1] > w[0])) || path.s.iter().any(|s| !s.is_finite()) {
        return bad("the grid's s must be finite and strictly increasing".into());
    }
    for (r, row) in path.dq.iter().chain(&path.ddq).enumerate() {
        if row.len() != n || row.iter().any(|v| !v.is_finite()) {
            return bad(format!("derivative row {r}: expected {n} finite values"));
        }
    }
    Ok(())
}

/// The controllable sets K_i = [lo_i, hi_i] of x = sdot^2, ending at `x_end`.
pub fn controllable_sets(
    path: &PathGrid,
    lim: &JointBounds,
    x_end: f64,
) -> Result<Vec<(f64, f64)>, ToppError> {
    check(path, lim)?;
    let n = path.s.len();
    let mut k = vec![(0.0, 0.0); n];
    let mut hs = Vec::new();
    point_constraints(path, lim, n - 1, &mut hs);
    // The end must itself be admissible for some u.
    let mut end = hs.clone();
    end.push(Half {
        a: 0.0,
        b: 1.0,
        c: x_end,
    });
    end.push(Half {
        a: 0.0,
        b: -1.0,
        c: -x_end,
    });
    if x_range(&with_u_box(&end)).is_none() {
        return Err(ToppError::NotControllable { at: n - 1 });
    }
    k[n - 1] = (x_end, x_end);
    // The bounds each grid point's own limits give do not depend on K_{i+1}: gathered
    // for every point first, on both threads; the backward pass adds the pairs with the
    // two half-planes of the transition (the same bounds as all pairs at once).
    let own: Vec<XRange> = (0..n - 1)
        .into_par_iter()
        .with_min_len(STAGE_CHUNK)
        .map_init(Vec::new, |hs, i| {
            point_constraints(path, lim, i, hs);
            XRange::of(hs)
        })
        .collect();
    for i in (0..n - 1).rev() {
        let d2 = 2.0 * (path.s[i + 1] - path.s[i]);
        point_constraints(path, lim, i, &mut hs);
        let (lo, hi) = k[i + 1];
        // lo <= x + d2 u <= hi.
        let transition = [
            Half {
                a: d2,
                b: 1.0,
                c: hi,
            },
            Half {
                a: -d2,
                b: -1.0,
                c: -lo,
            },
        ];
        match own[i].with(&hs, &transition).get() {
            Some((a, b)) => k[i] = (a.max(0.0), b),
            None => return Err(ToppError::NotControllable { at: i }),
        }
    }
    Ok(k)
}

/// Adds a generous box on u, so that an end point's polygon (no transition constraint)
/// is bounded.
fn with_u_box(hs: &[Half]) -> Vec<Half> {
    let mut out = hs.to_vec();
    out.push(Half {
        a: 1.0,
        b: 0.0,
        c: X_CAP,
    });
    out.push(Half {
        a: -1.0,
        b: 0.0,
        c: X_CAP,
    });
    out
}

/// The time-optimal parametrisation of `path` under `lim`, from sdot = `sd_start` to
/// sdot = `sd_end` (module docs).
pub fn parametrise(
    path: &PathGrid,
    lim: &JointBounds,
    sd_start: f64,
    sd_end: f64,
) -> Result<Parametrisation, ToppError> {
    check_speeds(sd_start, sd_end)?;
    let k = controllable_sets(path, lim, sd_end * sd_end)?;
    let n = path.s.len();
    let mut x = sd_start * sd_start;
    if x > k[0].1 * (1.0 + 1e-9) + 1e-12 || x < k[0].0 * (1.0 - 1e-9) - 1e-12 {
        return Err(ToppError::StartNotControllable {
            sd: sd_start,
            max: k[0].1.sqrt(),
        });
    }
    let mut sd = Vec::with_capacity(n);
    let mut sdd = Vec::with_capacity(n - 1);
    let mut t = Vec::with_capacity(n);
    let mut hs = Vec::new();
    t.push(0.0);
    for i in 0..n - 1 {
        sd.push(x.sqrt());
        let d2 = 2.0 * (path.s[i + 1] - path.s[i]);
        point_constraints(path, lim, i, &mut hs);
        let (lo, hi) = k[i + 1];
        // Bounds on u from every half-plane at this x, and from K_{i+1}.
        let (mut umin, mut umax) = ((lo - x) / d2, (hi - x) / d2);
        for h in &hs {
            let r = h.c - h.b * x;
            if h.a > 0.0 {
                umax = umax.min(r / h.a);
            } else if h.a < 0.0 {
                umin = umin.max(r / h.a);
            }
        }
        // Controllability guarantees umin <= umax up to rounding; take the largest u.
        let u = if umax >= umin {
            umax
        } else {
            0.5 * (umin + umax)
        };
        let next = (x + d2 * u).clamp(lo, hi).max(0.0);
        let u = (next - x) / d2;
        let denom = x.sqrt() + next.sqrt();
        if denom <= 0.0 {
            return Err(ToppError::Stalled { at: i });
        }
        t.push(t[i] + d2 / denom);
        sdd.push(u);
        x = next;
    }
    sd.push(x.sqrt());
    Ok(Parametrisation { sd, sdd, t })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn half() -> impl Strategy<Value = Half> {
        // Some a = 0 (bounds on x alone), zeros among b and c, and the rest of all sizes.
        let value = prop_oneof![Just(0.0), -10.0..10.0f64, -1e4..1e4f64];
        (value.clone(), value.clone(), value).prop_map(|(a, b, c)| Half { a, b, c })
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 2000, failure_persistence: None, ..ProptestConfig::default() })]

        /// A stage's own bounds gathered first, then those that pair with the transition's
        /// two half-planes (the backward pass of `controllable_sets`): bit for bit the
        /// bounds of all the half-planes at once.
        #[test]
        fn bounds_gathered_in_parts_are_those_of_all_at_once(
            own in prop::collection::vec(half(), 0..30),
            d2 in 1e-4..1.0f64,
            lo in prop_oneof![Just(0.0), 0.0..10.0f64],
            width in prop_oneof![Just(0.0), 0.0..10.0f64],
        ) {
            let transition = [
                Half { a: d2, b: 1.0, c: lo + width },
                Half { a: -d2, b: -1.0, c: -lo },
            ];
            let all: Vec<Half> = own.iter().chain(&transition).copied().collect();
            let whole = XRange::of(&all);
            let parts = XRange::of(&own).with(&own, &transition);
            prop_assert_eq!(whole.lo.to_bits(), parts.lo.to_bits());
            prop_assert_eq!(whole.hi.to_bits(), parts.hi.to_bits());
        }
    }

    /// A straight joint-space line q(s) = s d, s in [0, len], on `n` grid intervals.
    fn line(d: &[f64], len: f64, n: usize) -> PathGrid {
        PathGrid {
            s: (0..=n).map(|i| len * i as f64 / n as f64).collect(),
            dq: vec![d.to_vec(); n + 1],
            ddq: vec![vec![0.0; d.len()]; n + 1],
            sd_max: vec![],
            acceleration_scale: vec![],
        }
    }

    /// Rest to rest on a straight line is bang-coast-bang: with effective limits V and A
    /// (the tightest joint's, scaled by its share of the direction) the duration is
    /// len/V + V/A when the line is long enough to reach V, 2 sqrt(len/A) otherwise.
    #[test]
    fn a_straight_line_takes_the_trapezoid_time() {
        let d = [0.6, -0.8];
        let lim = JointBounds {
            velocity: vec![1.2, 2.0],
            acceleration: vec![3.0, 2.0],
            scheme: Scheme::Collocation,
        };
        // Effective: V = min(1.2/0.6, 2.0/0.8) = 2.0, A = min(3/0.6, 2/0.8) = 2.5.
        let (v, a): (f64, f64) = (2.0, 2.5);
        for len in [0.5, 3.0, 10.0] {
            let exact = if len >= v * v / a {
                len / v + v / a
            } else {
                2.0 * (len / a).sqrt()
            };
            let p = parametrise(&line(&d, len, 2000), &lim, 0.0, 0.0).unwrap();
            let rel = (p.duration() - exact).abs() / exact;
            assert!(
                rel < 2e-3,
                "len {len}: {} s against {exact} s",
                p.duration()
            );
            assert!(p.sd[0] == 0.0 && p.sd.last().unwrap().abs() < 1e-9);
        }
    }

    /// On a curved path every grid point keeps every joint's velocity and acceleration
    /// limit, and each interval's sddot is as large as it may be (the greedy choice that
    /// makes the result time-optimal): some joint's acceleration limit is tight, or the
    /// next sdot is at the top of its controllable set. The durations match the reference
    /// implementation's on the same grids, and a finer grid gives nearly the same one.
    #[test]
    fn a_curved_path_keeps_every_limit_and_converges_with_the_grid() {
        let curve = |n: usize| {
            let s: Vec<f64> = (0..=n).map(|i| 3.0 * i as f64 / n as f64).collect();
            PathGrid {
                dq: s
                    .iter()
                    .map(|&s| vec![-s.sin(), s.cos(), 0.5 * s])
                    .collect(),
                ddq: s.iter().map(|&s| vec![-s.cos(), -s.sin(), 0.5]).collect(),
                s,
                sd_max: vec![],
                acceleration_scale: vec![],
            }
        };
        let lim = JointBounds {
            velocity: vec![1.0, 0.8, 1.5],
            acceleration: vec![2.0, 2.0, 1.0],
            scheme: Scheme::Collocation,
        };
        let path = curve(1500);
        let p = parametrise(&path, &lim, 0.0, 0.0).unwrap();
        let k = controllable_sets(&path, &lim, 0.0).unwrap();
        for i in 0..path.s.len() - 1 {
            let tight_acc = (0..3).any(|j| {
                let acc = path.dq[i][j] * p.sdd[i] + path.ddq[i][j] * p.sd[i].powi(2);
                acc.abs() >= lim.acceleration[j] * (1.0 - 1e-6)
            });
            let top = p.sd[i + 1].powi(2) >= k[i + 1].1 * (1.0 - 1e-9) - 1e-12;
            assert!(tight_acc || top, "interval {i} is not at a bound");
        }
        for i in 0..path.s.len() {
            for j in 0..3 {
                let v = path.dq[i][j] * p.sd[i];
                assert!(v.abs() <= lim.velocity[j] * (1.0 + 1e-6), "v {i} {j}: {v}");
                // The acceleration on the interval starting at i (u constant there).
                if i + 1 < path.s.len() {
                    let acc = path.dq[i][j] * p.sdd[i] + path.ddq[i][j] * p.sd[i].powi(2);
                    assert!(
                        acc.abs() <= lim.acceleration[j] * (1.0 + 1e-6),
                        "a {i} {j}: {acc}"
                    );
                }
            }
        }
        let finer = parametrise(&curve(3000), &lim, 0.0, 0.0).unwrap();
        // The reference implementation, PyPI toppra 0.6.10 with collocated acceleration
        // constraints on the same grids (benches/toppra_reference/curve.py), gives
        // 3.845455 s and 3.845875 s.
        for (ours, theirs) in [(p.duration(), 3.845455), (finer.duration(), 3.845875)] {
            assert!(
                (ours - theirs).abs() < 1e-5,
                "{ours} s against toppra's {theirs} s"
            );
        }
        let rel = (finer.duration() - p.duration()).abs() / finer.duration();
        assert!(rel < 2e-3, "{} s and {} s", p.duration(), finer.duration());
        // With the interpolation scheme the far end of every interval keeps the limits
        // too, at a cost in time that vanishes with the grid.
        let coarse = curve(150);
        let both = JointBounds {
            scheme: Scheme::Interpolation,
            ..lim.clone()
        };
        let c = parametrise(&coarse, &lim, 0.0, 0.0).unwrap();
        let q = parametrise(&coarse, &both, 0.0, 0.0).unwrap();
        let far = |p: &Parametrisation, i: usize, j: usize| {
            coarse.dq[i + 1][j] * p.sdd[i] + coarse.ddq[i + 1][j] * p.sd[i + 1].powi(2)
        };
        let worst = |p: &Parametrisation| {
            (0..coarse.s.len() - 1)
                .flat_map(|i| (0..3).map(move |j| (i, j)))
                .map(|(i, j)| far(p, i, j).abs() / lim.acceleration[j])
                .fold(0.0, f64::max)
        };
        assert!(worst(&q) <= 1.0 + 1e-6, "interpolation: {}", worst(&q));
        assert!(worst(&c) > 1.0 + 1e-3, "collocation: {}", worst(&c));
        assert!(q.duration() >= c.duration() && q.duration() < c.duration() * 1.02);
        assert!(p.duration() > 0.0 && p.t.windows(2).all(|w| w[1] > w[0]));
    }

    /// A per-point sdot cap below every joint's bound is a lower cruise speed: the
    /// trapezoid with v = 0.5 over a length 2 path at a = 1 takes 2 / 0.5 + 0.5 = 4.5 s.
    #[test]
    fn an_sdot_cap_lowers_the_cruise_speed() {
        let lim = JointBounds {
            velocity: vec![1.0],
            acceleration: vec![1.0],
            scheme: Scheme::Collocation,
        };
        let mut path = line(&[1.0], 2.0, 4000);
        path.sd_max = vec![0.5; path.s.len()];
        let p = parametrise(&path, &lim, 0.0, 0.0).unwrap();
        assert!((p.duration() - 4.5).abs() < 5e-3, "{} s", p.duration());
        assert!(p.sd.iter().all(|&v| v <= 0.5 * (1.0 + 1e-8)));
        path.sd_max = vec![0.5; 3];
        assert!(matches!(
            parametrise(&path, &lim, 0.0, 0.0),
            Err(ToppError::BadInput(_))
        ));
    }

    #[test]
    fn impossible_requests_are_errors() {
        let lim = JointBounds {
            velocity: vec![1.0],
            acceleration: vec![1.0],
            scheme: Scheme::Collocation,
        };
        // Too fast a start: from sdot 10 nothing stops within 0.1.
        let e = parametrise(&line(&[1.0], 0.1, 100), &lim, 10.0, 0.0).unwrap_err();
        assert!(matches!(e, ToppError::StartNotControllable { .. }), "{e}");
        let e = parametrise(&line(&[1.0], 0.1, 100), &lim, 0.0, 5.0).unwrap_err();
        assert!(matches!(e, ToppError::NotControllable { .. }), "{e}");
        let mut bad = line(&[1.0], 1.0, 10);
        bad.s[5] = bad.s[4];
        assert!(matches!(
            parametrise(&bad, &lim, 0.0, 0.0),
            Err(ToppError::BadInput(_))
        ));
        let nan = JointBounds {
            velocity: vec![f64::NAN],
            acceleration: vec![1.0],
            scheme: Scheme::Collocation,
        };
        assert!(parametrise(&line(&[1.0], 1.0, 10), &nan, 0.0, 0.0).is_err());
    }
}
