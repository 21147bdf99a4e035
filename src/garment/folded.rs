//! The folded state (GARMENT-MODEL.md 4.3), the loop height h_m(eta) and its inverse,
//! the free fold test [`estimate_eta`].
//!
//! String 1 leaves the table at x_t heading back (theta = pi, M = 0, z = h/2) and lands on
//! the lower layer heading forward (theta = 0, M = 0, z = 3h/2): six conditions plus one
//! unknown length l1. x enters no other equation, so the shape is solved with x(0) = 0
//! and then shifted: conservation of length with the edge above the far end,
//! `(x_far - x_t) + l1 + (x_far - x_land) = 2 L`, gives `x_t = x_f + (l1 - dx) / 2` where
//! `dx = x_land - x_t`.
//!
//! Horizontal force balance of the loop and the first integral E give the end tensions
//! exactly: `T(0) = -h/2`, `T(l1) = +h/2` (normalised). With h = 0 the equations are
//! scale free under `s -> s eta^(-1/3)`, so `h_m = c eta^(-1/3)` exactly; the mesh is
//! laid in those scaled units, which keeps h_m(eta) a smooth function (no remeshing
//! jumps) and makes the inverse well posed.

use super::bvp::{Cond, Coupling, NewtonOptions, Problem, StringMesh, StringShape, P};
use super::elastica::{rk4, State, MOM, SHEAR, TENSION, THETA, X, Z};
use super::error::GarmentError;
use super::strip::{check_eta, Strip};
use std::f64::consts::PI;
use std::sync::OnceLock;

/// Mesh of the folded-state solve (segments over the loop, RK4 steps per segment).
#[derive(Debug, Clone, Copy)]
pub struct FoldedMesh {
    /// Shooting segments over string 1.
    pub segments: usize,
    /// RK4 steps per segment.
    pub steps: usize,
}

impl Default for FoldedMesh {
    fn default() -> Self {
        Self {
            segments: 8,
            steps: 24,
        }
    }
}

/// The solved folded state of a strip folded in the middle at x_f.
#[derive(Debug, Clone)]
pub struct FoldedState {
    /// Weight-to-stiffness ratio, m^-3.
    pub eta: f64,
    /// The strip.
    pub strip: Strip,
    /// Folding line position.
    pub x_f: f64,
    /// Where string 1 leaves the table (x_t).
    pub x_touchdown: f64,
    /// Where string 1 lands on the lower layer.
    pub x_land: f64,
    /// Length of string 1 (the loop), metres.
    pub l1: f64,
    /// Maximal height of the neutral axis of the loop, metres.
    pub h_m: f64,
    /// String 1 in the fold frame (x includes x_touchdown).
    pub shape: StringShape,
    /// Newton iterations of the final solve.
    pub iterations: usize,
    /// Shooting unknowns of string 1 (fold frame), reused by phases 3 and 4.
    pub(crate) nodes: Vec<[f64; 7]>,
    /// Mesh the loop was solved on.
    pub(crate) mesh: FoldedMesh,
}

/// Universal seed: the h = 0 loop at eta = 1. One-dimensional shooting on V(0) (T(0) = 0
/// is exact) gives the lowest point after the top at height `M^2 / 2 >= 0` (from E), so
/// the loop is where that lowest point just ceases to exist: the edge of the family, found
/// by a scan in steps of 0.25 and bisection on existence to 0.25 / 2^24 (the shooting's
/// own step error is larger); the BVP solve then polishes it (two Newton iterations).
/// Returns (V(0), l1). It is computed once per process; before this bracket the scan went
/// in steps of 0.05 with a shooting step of 0.005 and bisected 50 times, 86e6
/// instructions of a main job's 1.6e9 (callgrind), for the same polished loop to 5e-12.
fn universal_seed() -> (f64, f64) {
    static SEED: OnceLock<(f64, f64)> = OnceLock::new();
    *SEED.get_or_init(|| {
        let g = |v0: f64| loop_landing(1.0, 0.0, v0);
        let mut v = -0.2;
        let mut invalid = v;
        while v > -8.0 && g(v).is_none() {
            invalid = v;
            v -= 0.25;
        }
        let (mut a, mut b) = (invalid, v); // a: no landing, b: landing
        for _ in 0..24 {
            let m = 0.5 * (a + b);
            if g(m).is_some() {
                b = m;
            } else {
                a = m;
            }
        }
        let (_, l_low) = g(b).unwrap_or((0.0, 4.4));
        let prob = folded_problem(1.0, 0.0, FoldedMesh::default());
        let guess = prob.shoot_guess([PI, 0.0, b, 0.0, 0.0, 0.0, l_low]);
        match prob.solve(guess, &NewtonOptions::default()) {
            Ok(sol) => (sol.nodes[0][SHEAR], sol.nodes[0][P]),
            Err(_) => (b, l_low),
        }
    })
}

/// Shoot from the table (theta = pi, M = 0, T = -h/2, z = h/2) with shear v0 until theta
/// returns upwards through 0 (the lowest point after the top); returns
/// (z there - 3h/2, arc length there), or None when that never happens.
fn loop_landing(eta: f64, h: f64, v0: f64) -> Option<(f64, f64)> {
    let lam = eta.powf(-1.0 / 3.0);
    let ds = 0.02 * lam;
    let mut y: State = [PI, 0.0, v0, -0.5 * h, 0.0, 0.5 * h];
    let mut s = 0.0;
    let mut passed_top = false;
    while s < 10.0 * lam {
        let yn = rk4(eta, &y, ds, 1, None);
        if !passed_top && yn[THETA] < 0.0 {
            passed_top = true;
        } else if passed_top && yn[THETA] >= 0.0 {
            // Locate theta = 0 inside the step by secant on the sub-step length.
            let (mut a, mut b) = (0.0, ds);
            let (mut fa, mut fb) = (y[THETA], yn[THETA]);
            let mut t = b;
            for _ in 0..40 {
                t = if fb != fa {
                    b - fb * (b - a) / (fb - fa)
                } else {
                    0.5 * (a + b)
                };
                let ft = rk4(eta, &y, t, 1, None)[THETA];
                if ft.abs() < 1e-15 {
                    break;
                }
                if ft.signum() == fa.signum() {
                    a = t;
                    fa = ft;
                } else {
                    b = t;
                    fb = ft;
                }
            }
            let ye = rk4(eta, &y, t, 1, None);
            return Some((ye[Z] - 1.5 * h, s + t));
        }
        if yn[Z] < -2.0 * lam
            || !yn[THETA].is_finite()
            || yn[THETA] > 1.5 * PI
            || yn[THETA] < -0.75 * PI
        {
            return None;
        }
        y = yn;
        s += ds;
    }
    None
}

/// The folded-state BVP for given eta, thickness h: unknown p = l1, x(0) = 0.
pub(crate) fn folded_problem(eta: f64, h: f64, mesh: FoldedMesh) -> Problem {
    Problem {
        eta,
        strings: vec![StringMesh {
            a: 0.0,
            b: 1.0,
            segments: mesh.segments,
            steps: mesh.steps,
        }],
        start: vec![
            Cond::fix(THETA, PI),
            Cond::fix(MOM, 0.0),
            Cond::fix(Z, 0.5 * h),
            Cond::fix(X, 0.0),
        ],
        junction: vec![],
        jump: [0.0; 7],
        coupling: Coupling::default(),
        end: vec![
            Cond::fix(THETA, 0.0),
            Cond::fix(MOM, 0.0),
            Cond::fix(Z, 1.5 * h),
        ],
    }
}

/// Solve the loop (x(0) = 0) for eta and thickness h; returns the problem and nodes.
pub(crate) fn solve_loop(
    eta: f64,
    h: f64,
    mesh: FoldedMesh,
) -> Result<(Problem, Vec<[f64; 7]>, usize), GarmentError> {
    let lam = eta.powf(-1.0 / 3.0);
    let (v_hat, l_hat) = universal_seed();
    let opt = NewtonOptions::default();
    let fail = |reason, hh: f64| GarmentError::NotConverged {
        phase: "folded state",
        control_name: "thickness continuation h",
        control: hh,
        reason,
    };
    let seed =
        |hh: f64, v0: f64, l1: f64| -> [f64; 7] { [PI, 0.0, v0, -0.5 * hh, 0.0, 0.5 * hh, l1] };
    // Direct attempt from the scaled universal seed, then thickness continuation.
    let prob = folded_problem(eta, h, mesh);
    let guess = prob.shoot_guess(seed(h, v_hat * lam, l_hat * lam));
    if let Ok(sol) = prob.solve(guess, &opt) {
        if sane_loop(&prob, &sol.nodes) {
            return Ok((prob, sol.nodes, sol.iterations));
        }
    }
    let mut k = 8;
    while k <= 256 {
        let mut nodes =
            folded_problem(eta, 0.0, mesh).shoot_guess(seed(0.0, v_hat * lam, l_hat * lam));
        let mut ok = true;
        let mut iters = 0;
        for i in 0..=k {
            let hh = h * i as f64 / k as f64;
            let pr = folded_problem(eta, hh, mesh);
            match pr.solve(nodes.clone(), &opt) {
                Ok(sol) => {
                    nodes = sol.nodes;
                    iters = sol.iterations;
                }
                Err(reason) => {
                    if k == 256 {
                        return Err(fail(reason, hh));
                    }
                    ok = false;
                    break;
                }
            }
        }
        if ok && sane_loop(&prob, &nodes) {
            return Ok((prob, nodes, iters));
        }
        k *= 4;
    }
    Err(fail(super::bvp::StopReason::IterationLimit, h))
}

/// A loop is the physical one when its length is positive and it rises above the layers.
fn sane_loop(prob: &Problem, nodes: &[[f64; 7]]) -> bool {
    let l1 = nodes[0][P];
    if l1.is_nan() || l1 <= 0.0 {
        return false;
    }
    let sh = &prob.shapes(nodes)[0];
    sh.q.iter().all(|q| q[Z].is_finite() && q[Z] >= 0.0) && max_z(sh) > sh.q[0][Z]
}

/// Maximum of z over a dense shape, refined by a parabola through the top three samples.
pub(crate) fn max_z(sh: &StringShape) -> f64 {
    let (i, _) =
        sh.q.iter()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |(bi, bz), (i, q)| {
                if q[Z] > bz {
                    (i, q[Z])
                } else {
                    (bi, bz)
                }
            });
    if i == 0 || i + 1 >= sh.q.len() {
        return sh.q[i][Z];
    }
    let (s0, s1, s2) = (sh.s[i - 1], sh.s[i], sh.s[i + 1]);
    let (z0, z1, z2) = (sh.q[i - 1][Z], sh.q[i][Z], sh.q[i + 1][Z]);
    // z' = sin(theta) is known exactly at the samples: use a cubic Hermite on the
    // bracketing interval where sin(theta) changes sign, solved for z' = 0.
    let (a, b, za, zb, da, db) = if sh.q[i][THETA] > 0.0 {
        (
            s1,
            s2,
            z1,
            z2,
            sh.q[i][THETA].sin(),
            sh.q[i + 1][THETA].sin(),
        )
    } else {
        (
            s0,
            s1,
            z0,
            z1,
            sh.q[i - 1][THETA].sin(),
            sh.q[i][THETA].sin(),
        )
    };
    let hlen = b - a;
    if hlen <= 0.0 {
        return z1;
    }
    // Root of the derivative of the Hermite cubic: bisection on t in [0, 1].
    let dh = |t: f64| {
        let (h00, h10, h01, h11) = (
            6.0 * t * t - 6.0 * t,
            3.0 * t * t - 4.0 * t + 1.0,
            -6.0 * t * t + 6.0 * t,
            3.0 * t * t - 2.0 * t,
        );
        h00 * za + h10 * hlen * da + h01 * zb + h11 * hlen * db
    };
    let (mut lo, mut hi) = (0.0, 1.0);
    if dh(lo).signum() == dh(hi).signum() {
        return z1.max(z0).max(z2);
    }
    for _ in 0..60 {
        let m = 0.5 * (lo + hi);
        if dh(m).signum() == dh(lo).signum() {
            lo = m;
        } else {
            hi = m;
        }
    }
    let t = 0.5 * (lo + hi);
    let (h00, h10, h01, h11) = (
        2.0 * t * t * t - 3.0 * t * t + 1.0,
        t * t * t - 2.0 * t * t + t,
        -2.0 * t * t * t + 3.0 * t * t,
        t * t * t - t * t,
    );
    h00 * za + h10 * hlen * da + h01 * zb + h11 * hlen * db
}

impl FoldedState {
    /// Solve the folded state of `strip` folded in the middle at `x_f`.
    pub fn solve(strip: &Strip, eta: f64, x_f: f64) -> Result<Self, GarmentError> {
        Self::solve_with_mesh(strip, eta, x_f, FoldedMesh::default())
    }

    /// As [`FoldedState::solve`] with an explicit mesh (for refinement studies).
    pub fn solve_with_mesh(
        strip: &Strip,
        eta: f64,
        x_f: f64,
        mesh: FoldedMesh,
    ) -> Result<Self, GarmentError> {
        strip.validate()?;
        check_eta(eta)?;
        if !x_f.is_finite() {
            return Err(GarmentError::InvalidInput {
                name: "x_f",
                value: x_f,
                requirement: "finite",
            });
        }
        let h = strip.thickness;
        let (prob, mut nodes, iterations) = solve_loop(eta, h, mesh)?;
        let mut shape = prob.shapes(&nodes).remove(0);
        let l1 = nodes[0][P];
        let dx = shape.end()[X] - shape.q[0][X];
        let needed = l1 + dx.abs();
        if needed > strip.length {
            return Err(GarmentError::StripTooShort {
                eta,
                length: strip.length,
                needed,
            });
        }
        let x_t = x_f + 0.5 * (l1 - dx);
        for q in shape.q.iter_mut() {
            q[X] += x_t;
        }
        for y in nodes.iter_mut() {
            y[X] += x_t;
        }
        let h_m = max_z(&shape);
        if !h_m.is_finite() {
            return Err(GarmentError::NotConverged {
                phase: "folded state",
                control_name: "eta",
                control: eta,
                reason: super::bvp::StopReason::NonFinite,
            });
        }
        Ok(Self {
            eta,
            strip: *strip,
            x_f,
            x_touchdown: x_t,
            x_land: x_t + dx,
            l1,
            h_m,
            shape,
            iterations,
            nodes,
            mesh,
        })
    }

    /// Shear at the start of string 1 (table side) and at its landing point.
    pub fn end_shears(&self) -> (f64, f64) {
        (self.shape.q[0][SHEAR], self.shape.end()[SHEAR])
    }

    /// Tension at the landing point (h/2 in normalised units, see module doc).
    pub fn landing_tension(&self) -> f64 {
        self.shape.end()[TENSION]
    }
}

/// Maximal loop height h_m of the folded state (metres), neutral axis, with the h/2 and
/// 3h/2 offsets included. Depends on eta and the thickness; the strip length only
/// decides whether the loop fits ([`GarmentError::StripTooShort`]).
pub fn hm(eta: f64, strip: &Strip) -> Result<f64, GarmentError> {
    Ok(FoldedState::solve(strip, eta, 0.0)?.h_m)
}

/// Range of eta searched by [`estimate_eta`], m^-3.
pub const ETA_SEARCH: (f64, f64) = (1e0, 1e10);

/// The free fold test: the eta whose folded loop has height `h_m` (inverse of [`hm`]).
/// Newton (secant) iteration on log eta from the h = 0 law `eta = (c / h_m)^3`.
pub fn estimate_eta(h_m: f64, strip: &Strip) -> Result<f64, GarmentError> {
    super::error::positive("h_m", h_m)?;
    strip.validate()?;
    if h_m <= 1.5 * strip.thickness {
        return Err(GarmentError::InvalidInput {
            name: "h_m",
            value: h_m,
            requirement: "above the upper layer (> 1.5 x thickness)",
        });
    }
    let no = || GarmentError::NoEtaForHm {
        h_m,
        eta_lo: ETA_SEARCH.0,
        eta_hi: ETA_SEARCH.1,
    };
    let c = hm(
        1.0,
        &Strip {
            thickness: 0.0,
            length: 1e3,
            width: 1.0,
        },
    )?;
    let f = |le: f64| -> Result<f64, GarmentError> { Ok(hm(le.exp(), strip)?.ln() - h_m.ln()) };
    let mut x0 = (3.0 * (c / h_m).ln()).clamp(ETA_SEARCH.0.ln(), ETA_SEARCH.1.ln());
    let mut f0 = f(x0).map_err(|_| no())?;
    let mut x1 = x0 - 3.0 * f0; // slope of ln h_m in ln eta is about -1/3
    for _ in 0..60 {
        x1 = x1.clamp(ETA_SEARCH.0.ln(), ETA_SEARCH.1.ln());
        let f1 = f(x1).map_err(|_| no())?;
        if f1.abs() < 1e-13 {
            return Ok(x1.exp());
        }
        let slope = if (x1 - x0).abs() > 0.0 {
            (f1 - f0) / (x1 - x0)
        } else {
            -1.0 / 3.0
        };
        if slope.is_nan() || slope >= 0.0 {
            return Err(no());
        }
        let x2 = x1 - f1 / slope;
        x0 = x1;
        f0 = f1;
        x1 = x2;
        if (x1 - x0).abs() < 1e-14 {
            return Ok(x1.exp());
        }
    }
    Err(no())
}
