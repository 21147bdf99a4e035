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
//! like h^4 under refinement, which the tests check.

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
    let (m, v, t) = (y[MOM], y[SHEAR], y[TENSION]);
    [eta * m, v, -c + eta * m * t, s - eta * m * v, c, s]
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
    for _ in 0..steps {
        let k1 = rhs(eta, &y);
        let k2 = rhs(eta, &axpy(&y, 0.5 * h, &k1));
        let k3 = rhs(eta, &axpy(&y, 0.5 * h, &k2));
        let k4 = rhs(eta, &axpy(&y, h, &k3));
        for i in 0..6 {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        if let Some(s) = samples.as_deref_mut() {
            s.push(y);
        }
    }
    y
}

/// Sensitivity of the 6 state components with respect to the 7 shooting unknowns
/// `[theta, M, V, T, x, z, p]` (6 x 7, row-major), p being the length parameter.
pub type Stm = [[f64; 7]; 6];

#[inline]
fn var_rhs(eta: f64, y: &State, phi: &Stm, len: f64, dlen_dp: f64) -> (State, Stm) {
    let f = rhs(eta, y);
    let (s, c) = y[THETA].sin_cos();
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
    for _ in 0..steps {
        let (k1, p1) = var_rhs(eta, &y, &phi, len, dlen_dp);
        let (y2, q2) = comb(&y, &phi, 0.5 * h, &k1, &p1);
        let (k2, p2) = var_rhs(eta, &y2, &q2, len, dlen_dp);
        let (y3, q3) = comb(&y, &phi, 0.5 * h, &k2, &p2);
        let (k3, p3) = var_rhs(eta, &y3, &q3, len, dlen_dp);
        let (y4, q4) = comb(&y, &phi, h, &k3, &p3);
        let (k4, p4) = var_rhs(eta, &y4, &q4, len, dlen_dp);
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
}
