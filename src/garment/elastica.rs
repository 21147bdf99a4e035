//! The elastica equations of GARMENT-MODEL.md 4.1 and a fixed-step RK4 integrator with
//! its variational (state-transition) twin.
//!
//! State along arc length s: `y = [theta, M, V, T, x, z]` (tangent angle from +x,
//! moment, shear and tension normalised by rho_A b g, position):
//!
//! ```text
//! theta' = eta M,  M' = V,  V' = -cos(theta) + eta M T,
//! T' = sin(theta) - eta M V,  x' = cos(theta),  z' = sin(theta).
//! ```
//!
//! A fixed-step classical RK4 is used on purpose: the multiple-shooting residual is then
//! an exactly differentiable function of the unknowns (the variational equations are
//! integrated by the same RK4, so the Jacobian is the exact derivative of the discrete
//! map), continuation along a phase sees no step-size jitter, and the error decreases
//! like h^4 under refinement, which the tests check. Within a segment, each step's sine
//! and cosine of theta come from the previous step's by angle addition
//! (`sin_cos_from`); only the segment's start calls `sin_cos`.

// Index loops over small fixed-size state arrays read like the equations.
#![allow(clippy::needless_range_loop)]

/// Index of theta in the state.
pub const THETA: usize = 0;
/// Index of the normalised moment M.
pub const MOM: usize = 1;
/// Index of the normalised shear V.
pub const SHEAR: usize = 2;
/// Index of the normalised tension T.
pub const TENSION: usize = 3;
/// Index of x.
pub const X: usize = 4;
/// Index of z.
pub const Z: usize = 5;

/// State of the string at one arc length.
pub type State = [f64; 6];

/// Right-hand side dy/ds of the elastica equations.
#[inline]
pub fn rhs(eta: f64, y: &State) -> State {
    let (s, c) = y[THETA].sin_cos();
    rhs_sc(eta, y, s, c)
}

/// [`rhs`] with sin(theta) and cos(theta) given.
#[inline(always)]
fn rhs_sc(eta: f64, y: &State, s: f64, c: f64) -> State {
    let (m, v, t) = (y[MOM], y[SHEAR], y[TENSION]);
    [eta * m, v, -c + eta * m * t, s - eta * m * v, c, s]
}

/// Largest |theta - theta0| for which [`sin_cos_from`] uses its series.
const SHIFT_SERIES: f64 = 0.1;

/// sin and cos of `theta` from those of a nearby `theta0` (s0, c0): the angle-addition
/// formulas with sin and cos of d = theta - theta0 by their Taylor series to d^9 and
/// d^10 (truncation below 3e-19 for |d| < 0.1); `sin_cos` itself beyond that.
///
/// The RK4 stages of one step lie within a small angle of the step's start, so a step
/// needs one `sin_cos` instead of four. glibc's `sincos` was 36 % of the instructions of
/// a 60-state physics path, the once-per-process seed included (callgrind, self cost).
#[inline(always)]
fn sin_cos_from(theta0: f64, s0: f64, c0: f64, theta: f64) -> (f64, f64) {
    let d = theta - theta0;
    // NaN fails the comparison too and goes to sin_cos.
    if d.abs().partial_cmp(&SHIFT_SERIES) != Some(std::cmp::Ordering::Less) {
        return theta.sin_cos();
    }
    let d2 = d * d;
    let sd = d * (1.0 - d2 / 6.0 * (1.0 - d2 / 20.0 * (1.0 - d2 / 42.0 * (1.0 - d2 / 72.0))));
    let cd = 1.0
        - d2 / 2.0 * (1.0 - d2 / 12.0 * (1.0 - d2 / 30.0 * (1.0 - d2 / 56.0 * (1.0 - d2 / 90.0))));
    (s0 * cd + c0 * sd, c0 * cd - s0 * sd)
}

/// The first integral E = eta M^2 / 2 + T - z, constant along a free string.
#[inline]
pub fn energy(eta: f64, y: &State) -> f64 {
    0.5 * eta * y[MOM] * y[MOM] + y[TENSION] - y[Z]
}

#[inline]
fn axpy(y: &State, a: f64, k: &State) -> State {
    let mut o = *y;
    for i in 0..6 {
        o[i] += a * k[i];
    }
    o
}

/// Integrate over an arc length `len` (may be 0) with `steps` RK4 steps.
/// When `samples` is given, every step end is pushed (the start is not).
pub fn rk4(
    eta: f64,
    y0: &State,
    len: f64,
    steps: usize,
    mut samples: Option<&mut Vec<State>>,
) -> State {
    let h = len / steps as f64;
    let mut y = *y0;
    let (mut th, (mut s0, mut c0)) = (y[THETA], y[THETA].sin_cos());
    for step in 0..steps {
        if step > 0 {
            (s0, c0) = sin_cos_from(th, s0, c0, y[THETA]);
            th = y[THETA];
        }
        let at = |z: State| {
            let (s, c) = sin_cos_from(th, s0, c0, z[THETA]);
            rhs_sc(eta, &z, s, c)
        };
        let k1 = rhs_sc(eta, &y, s0, c0);
        let k2 = at(axpy(&y, 0.5 * h, &k1));
        let k3 = at(axpy(&y, 0.5 * h, &k2));
        let k4 = at(axpy(&y, h, &k3));
        for i in 0..6 {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        if let Some(s) = samples.as_deref_mut() {
            s.push(y);
        }
    }
    y
}

/// [`rk4`] of `N` independent strings in lockstep (the same number of steps, lengths of
/// their own), each with exactly the arithmetic of [`rk4`]: one string's steps are a
/// chain of dependent operations, and side by side the processor overlaps the chains.
pub fn rk4_lanes<const N: usize>(
    eta: f64,
    y0: [State; N],
    len: [f64; N],
    steps: usize,
) -> [State; N] {
    let h = len.map(|l| l / steps as f64);
    let mut y = y0;
    let mut th = y.map(|y| y[THETA]);
    let mut sc = th.map(f64::sin_cos);
    for step in 0..steps {
        let mut k1 = [[0.0; 6]; N];
        let mut k2 = [[0.0; 6]; N];
        let mut k3 = [[0.0; 6]; N];
        let mut k4 = [[0.0; 6]; N];
        for n in 0..N {
            if step > 0 {
                sc[n] = sin_cos_from(th[n], sc[n].0, sc[n].1, y[n][THETA]);
                th[n] = y[n][THETA];
            }
            k1[n] = rhs_sc(eta, &y[n], sc[n].0, sc[n].1);
        }
        let at = |n: usize, z: State| {
            let (s, c) = sin_cos_from(th[n], sc[n].0, sc[n].1, z[THETA]);
            rhs_sc(eta, &z, s, c)
        };
        for n in 0..N {
            k2[n] = at(n, axpy(&y[n], 0.5 * h[n], &k1[n]));
        }
        for n in 0..N {
            k3[n] = at(n, axpy(&y[n], 0.5 * h[n], &k2[n]));
        }
        for n in 0..N {
            k4[n] = at(n, axpy(&y[n], h[n], &k3[n]));
        }
        for n in 0..N {
            for i in 0..6 {
                y[n][i] += h[n] / 6.0 * (k1[n][i] + 2.0 * k2[n][i] + 2.0 * k3[n][i] + k4[n][i]);
            }
        }
    }
    y
}

/// Sensitivity of the 6 state components with respect to the 7 shooting unknowns
/// `[theta, M, V, T, x, z, p]` (6 x 7, row-major), p being the length parameter.
pub type Stm = [[f64; 7]; 6];

#[inline(always)]
fn var_rhs(eta: f64, y: &State, sc: (f64, f64), phi: &Stm, len: f64, dlen_dp: f64) -> (State, Stm) {
    let (s, c) = sc;
    let f = rhs_sc(eta, y, s, c);
    let (m, v, t) = (y[MOM], y[SHEAR], y[TENSION]);
    let mut d = [[0.0; 7]; 6];
    // Column X (4) is the constant unit vector e_x: x enters no right-hand side.
    for j in [0, 1, 2, 3, 5, 6] {
        let (pth, pm, pv, pt) = (phi[THETA][j], phi[MOM][j], phi[SHEAR][j], phi[TENSION][j]);
        d[THETA][j] = len * eta * pm;
        d[MOM][j] = len * pv;
        d[SHEAR][j] = len * (s * pth + eta * t * pm + eta * m * pt);
        d[TENSION][j] = len * (c * pth - eta * v * pm - eta * m * pv);
        d[X][j] = -len * s * pth;
        d[Z][j] = len * c * pth;
    }
    for i in 0..6 {
        d[i][6] += dlen_dp * f[i];
    }
    let mut dy = f;
    for v in dy.iter_mut() {
        *v *= len;
    }
    (dy, d)
}

/// Integrate the string and its state-transition matrix over the unit interval of the
/// rescaled coordinate e (s = e * len), `len` being the segment length and `dlen_dp`
/// its derivative with respect to the length parameter p. Returns the end state and
/// d(end state)/d(start unknowns, p), a 6 x 7 matrix.
pub fn rk4_var(eta: f64, y0: &State, len: f64, dlen_dp: f64, steps: usize) -> (State, Stm) {
    let h = 1.0 / steps as f64;
    let mut y = *y0;
    let mut phi = [[0.0; 7]; 6];
    for (i, row) in phi.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    let comb = |y: &State, phi: &Stm, a: f64, ky: &State, kp: &Stm| -> (State, Stm) {
        let mut yo = *y;
        let mut po = *phi;
        for i in 0..6 {
            yo[i] += a * ky[i];
            for j in [0, 1, 2, 3, 5, 6] {
                po[i][j] += a * kp[i][j];
            }
        }
        (yo, po)
    };
    let (mut th, mut sc0) = (y[THETA], y[THETA].sin_cos());
    for step in 0..steps {
        // The stages' and steps' sines and cosines as in rk4, so that this is the
        // derivative of the same discrete map.
        if step > 0 {
            sc0 = sin_cos_from(th, sc0.0, sc0.1, y[THETA]);
            th = y[THETA];
        }
        let sc = |z: &State| sin_cos_from(th, sc0.0, sc0.1, z[THETA]);
        let (k1, p1) = var_rhs(eta, &y, sc0, &phi, len, dlen_dp);
        let (y2, q2) = comb(&y, &phi, 0.5 * h, &k1, &p1);
        let (k2, p2) = var_rhs(eta, &y2, sc(&y2), &q2, len, dlen_dp);
        let (y3, q3) = comb(&y, &phi, 0.5 * h, &k2, &p2);
        let (k3, p3) = var_rhs(eta, &y3, sc(&y3), &q3, len, dlen_dp);
        let (y4, q4) = comb(&y, &phi, h, &k3, &p3);
        let (k4, p4) = var_rhs(eta, &y4, sc(&y4), &q4, len, dlen_dp);
        for i in 0..6 {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            for j in [0, 1, 2, 3, 5, 6] {
                phi[i][j] += h / 6.0 * (p1[i][j] + 2.0 * p2[i][j] + 2.0 * p3[i][j] + p4[i][j]);
            }
        }
    }
    (y, phi)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shifted sine and cosine against libm's, over the circle and shifts either
    /// side of the series' bound.
    #[test]
    fn shifted_sin_cos_matches_libm() {
        let mut worst: f64 = 0.0;
        for i in 0..200 {
            let th0 = -7.0 + 0.07 * i as f64;
            let (s0, c0) = th0.sin_cos();
            for d in [
                -0.2, -0.0999, -0.05, -1e-3, 0.0, 1e-9, 0.003, 0.07, 0.0999, 0.1, 0.3,
            ] {
                let (s, c) = sin_cos_from(th0, s0, c0, th0 + d);
                let (sr, cr) = (th0 + d).sin_cos();
                worst = worst.max((s - sr).abs()).max((c - cr).abs());
            }
        }
        assert!(worst < 1e-15, "worst {worst:e}");
    }

    /// The variational RK4 is the exact derivative of the plain RK4 map: compare with
    /// central finite differences.
    #[test]
    fn stm_matches_finite_differences() {
        let eta = 3e3;
        let y0 = [2.5, -1e-3, -0.02, 0.05, 0.1, 0.03];
        let (a, b) = (0.01, 0.7); // len = (a + b p), p = 0.04
        let p = 0.04;
        let (_, phi) = rk4_var(eta, &y0, a + b * p, b, 9);
        let end = |y: &State, p: f64| rk4(eta, y, a + b * p, 9, None);
        for j in 0..7 {
            let hstep = 1e-6;
            let (mut yp, mut ym) = (y0, y0);
            let (mut pp, mut pm) = (p, p);
            if j < 6 {
                yp[j] += hstep;
                ym[j] -= hstep;
            } else {
                pp += hstep;
                pm -= hstep;
            }
            let (ep, em) = (end(&yp, pp), end(&ym, pm));
            for i in 0..6 {
                let fd = (ep[i] - em[i]) / (2.0 * hstep);
                assert!(
                    (fd - phi[i][j]).abs() < 1e-6 * (1.0 + fd.abs()),
                    "({i},{j}) fd {fd} stm {}",
                    phi[i][j]
                );
            }
        }
    }
    /// Strings integrated side by side give each string's `rk4` bit for bit, over a
    /// curl whose angle moves more than the shifted sine's bound in some steps.
    #[test]
    fn strings_side_by_side_are_each_rk4_bit_for_bit() {
        let eta = 5.8e4;
        let a = [2.5, -1e-3, -0.02, 0.05, 0.1, 0.03];
        let b = [0.3, 4e-4, 0.3, -0.2, -0.05, 0.01];
        let (la, lb) = (0.03, 0.045);
        for steps in [1, 4, 10] {
            let pair = rk4_lanes(eta, [a, b], [la, lb], steps);
            let one = rk4_lanes(eta, [b], [lb], steps);
            let (ra, rb) = (rk4(eta, &a, la, steps, None), rk4(eta, &b, lb, steps, None));
            for i in 0..6 {
                assert_eq!(
                    pair[0][i].to_bits(),
                    ra[i].to_bits(),
                    "steps {steps} a[{i}]"
                );
                assert_eq!(
                    pair[1][i].to_bits(),
                    rb[i].to_bits(),
                    "steps {steps} b[{i}]"
                );
                assert_eq!(
                    one[0][i].to_bits(),
                    rb[i].to_bits(),
                    "steps {steps} one[{i}]"
                );
            }
            // The curl is strong enough to leave the series' range in a step.
            let theta_moves = (ra[THETA] - a[THETA]).abs() / steps as f64;
            assert!(steps > 1 || theta_moves > SHIFT_SERIES, "{theta_moves}");
        }
    }
}
